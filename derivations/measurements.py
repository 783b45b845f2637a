"""Section 4 redone on our own random specimens: the measurements of every specimen, stored once and read back.

``measure`` loads one specimen along x, y and z (``loading``), rotation free
and prohibited, at every alpha, and keeps its wall forces, its rotations at
alpha = 1 (``rotations``) and their clusters; ``rebuild_cache`` does that for
every specimen and writes ``data/cache/measurements.json`` (and the per-sphere
rotations of Fig. 9 to ``rotations.npz``); ``cached``, ``measured``, ``six``
and ``box_rows`` read them back, and ``summary`` puts one specimen in numbers
(the fits of ``fitting``). The book and the tests read the cache, never
rebuild it:

    python -m derivations.measurements --rebuild-cache      # every stored specimen (about an hour)
    python -m derivations.measurements --rebuild-cache --only box-3430-s1
"""
import argparse
import json
import os
import sys
import time
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import fitting, packing
from .loading import (ALPHAS, measured_ratios, measured_ratios_at, solve_all, specimen_atoms, sweep_wall_forces,
                      uniaxial_problems)
from .rotations import clustering, max_over_rms, rotation_magnitudes

__all__ = ["CACHE_FILE", "FIG9_GROWTH", "LARGE_GROWTHS", "ROTATIONS_FILE", "SIX", "box_rows", "cached", "key", "main",
           "measure", "measured", "rebuild_cache", "six", "specimens_to_measure", "statistics", "store_rotations",
           "stored_rotations", "summary"]

CACHE_FILE = Path(__file__).with_name("data") / "cache" / "measurements.json"
ROTATIONS_FILE = Path(__file__).with_name("data") / "cache" / "rotations.npz"

#: The radius growths measured on the 29 660-sphere configurations (all eight on the 3430-sphere ones).
LARGE_GROWTHS = (0.005, 0.02, 0.05, 0.12)
#: The growth whose per-sphere rotations are stored for the picture of Fig. 9.
FIG9_GROWTH = 0.02
#: The configurations that stand for the paper's Specimens 1-6 (three of 3430 spheres, three of 29 660, in a box).
SIX = ("box-3430-s1", "box-3430-s2", "box-3430-s3", "box-29660-s1", "box-29660-s2", "box-29660-s3")


# ------------------------------------------------------------------ measuring


def measure(name, g, *, alphas=ALPHAS):
    """Everything Section 4 measures on one specimen, as a JSON-ready dict (wall forces, rotations, clusters).

    The key ``_magnitudes`` (the per-sphere |R theta| of the z load at
    alpha = 1, rotation free) is for ``store_rotations``, not the JSON cache.
    Solves 2 x 3 loads at every alpha: seconds to a minute, so the example is not run as a doctest:

    >>> measure("box-3430-s1", 0.02, alphas=(0.5, 1.0))["spheres"]  # doctest: +SKIP
    3299
    """
    atoms = specimen_atoms(name, g)
    contacts = packing.atoms_contacts(atoms)
    row = {"name": name, "g": g, "spheres": len(atoms), "contacts": len(contacts), "alphas": list(alphas)}
    unit = list(alphas).index(1.0)
    for rotation in ("free", "prohibited"):
        start = time.perf_counter()
        problems = uniaxial_problems(atoms, rotation=rotation)
        row[f"mechanisms_{rotation}"] = int(problems[0].mechanisms(1.0).count)
        solutions, failed = solve_all(problems, alphas=alphas)
        row[f"forces_{rotation}"] = sweep_wall_forces(solutions)
        row[f"alpha0_failure_{rotation}"] = failed
        if rotation == "free":  # rotations at alpha = 1: per load, and per sphere under the z load
            magnitudes = [rotation_magnitudes(solutions[k][unit]) for k in range(3)]
            row["_magnitudes"] = magnitudes[2]
            row["omega_ratio"] = [max_over_rms(m) for m in magnitudes]
            row["clusters"] = {str(f): clustering(magnitudes[2], contacts.i, contacts.j, factor=f)
                               for f in (2.0, 5.0, 10.0)}
        row[f"seconds_{rotation}"] = round(time.perf_counter() - start, 1)
    return row


def specimens_to_measure():
    """(configuration, g) of every measured specimen: every growth of 3430 spheres, ``LARGE_GROWTHS`` of 29 660.

    >>> len(specimens_to_measure()), specimens_to_measure()[0]
    (44, ('box-3430-s1', 0.0))
    """
    out = []
    for name, (n, _, _) in packing.CONFIGURATIONS.items():
        out += [(name, g) for g in (packing.GROWTHS if n < 10000 else LARGE_GROWTHS)]
    return out


def key(name, g):
    """The cache's name of configuration ``name`` at radius growth g.

    >>> key("box-3430-s1", 0.02)
    'box-3430-s1-g0.02'
    """
    return f"{name}-g{g:g}"


# ------------------------------------------------------------------ the cache files


@contextmanager
def _locked(path):
    """An exclusive lock on ``path``.lock: runs of the cache rebuild in parallel do not lose each other's updates."""
    import fcntl

    with open(f"{path}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def _replace(path, write):
    """Write through a temporary file and rename it over ``path`` (atomic: a reader never sees half a file)."""
    tmp = Path(f"{path}.tmp{os.getpid()}")
    write(tmp)
    os.replace(tmp, path)


def rebuild_cache(*, only=None, path=CACHE_FILE, rotations_path=ROTATIONS_FILE, progress=None, resume=False):
    """Measure every specimen (or the named configurations') and write the cache (merging with what is there).

    ``resume``: skip the specimens the cache already holds; ``progress``: a
    wrapper of the list of specimens (e.g. ``tqdm``); ``rotations_path``: where
    the rotations at ``FIG9_GROWTH`` go. Unknown configurations are refused
    before anything is measured or written:

    >>> rebuild_cache(only=["box-1-s9"], path="/nonexistent/m.json")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: unknown configurations ['box-1-s9']: stored are box-3430-s1, box-3430-s2, ..., box-29660-s3
    """
    path = Path(path)
    data = json.loads(path.read_text()) if path.exists() else {"alphas": list(ALPHAS), "specimens": {}}
    unknown = sorted(set(only or ()) - set(packing.CONFIGURATIONS))
    if unknown:
        raise ValueError(f"unknown configurations {unknown}: stored are {', '.join(packing.CONFIGURATIONS)}")
    todo = [(n, g) for n, g in specimens_to_measure() if not only or n in only]
    if resume:
        todo = [(n, g) for n, g in todo if key(n, g) not in data["specimens"]]
    for name, g in (progress or (lambda x: x))(todo):
        if resume and path.exists() and key(name, g) in json.loads(path.read_text())["specimens"]:
            continue  # another run measured it meanwhile
        row = measure(name, g)
        magnitudes = row.pop("_magnitudes")
        with _locked(path):
            if g == FIG9_GROWTH:
                store_rotations(name, g, magnitudes, path=rotations_path)
            data = json.loads(path.read_text()) if path.exists() else data  # merge with what another run wrote
            data["specimens"][key(name, g)] = row
            _replace(path, lambda tmp: tmp.write_text(json.dumps(data, indent=0) + "\n"))
        print(f"{key(name, g)}: {data['specimens'][key(name, g)]['seconds_free']} s free", file=sys.stderr)
    return data


def store_rotations(name, g, magnitudes, *, path=ROTATIONS_FILE):
    """Add one specimen's |R theta| (z load, alpha = 1, rotation free; float32) to the npz of Fig. 9.

    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "rotations.npz"
    >>> store_rotations("box-3430-s1", 0.02, [1.0, 2.5], path=path)
    >>> stored_rotations("box-3430-s1", 0.02, path=path)
    array([1. , 2.5])
    """
    path = Path(path)
    stored = dict(np.load(path)) if path.exists() else {}
    stored[key(name, g)] = np.asarray(magnitudes, np.float32)
    _replace(path, lambda tmp: np.savez_compressed(open(tmp, "wb"), **stored))


def stored_rotations(name, g, *, path=ROTATIONS_FILE):
    """The stored |R theta| of a specimen's spheres (z load, alpha = 1, rotation free), in ``to_atoms`` order.

    >>> stored_rotations("box-3430-s1", 0.02).shape
    (3403,)
    """
    with np.load(path) as stored:
        if key(name, g) not in stored:
            raise KeyError(f"no stored rotations for {key(name, g)!r}: stored are {sorted(stored)}")
        return stored[key(name, g)].astype(float)


@lru_cache(maxsize=None)
def _cache(path):
    """The parsed cache file, read once per path (every caller passes the path: one cache entry per file)."""
    if not Path(path).exists():
        raise FileNotFoundError(f"{path} is missing: run python -m derivations.measurements --rebuild-cache")
    return json.loads(Path(path).read_text())


def cached(name, g, *, path=CACHE_FILE):
    """The stored measurement of one specimen (KeyError naming it if it was never measured).

    >>> row = cached("box-3430-s1", 0.02)
    >>> row["spheres"], row["contacts"], len(row["alphas"])
    (3403, 10875, 21)
    """
    rows = _cache(path)["specimens"]
    if key(name, g) not in rows:
        raise KeyError(f"specimen {key(name, g)!r} is not in {Path(path).name}: measured are {sorted(rows)}")
    return rows[key(name, g)]


def measured(*, path=CACHE_FILE):
    """Every stored measurement, in the order of ``specimens_to_measure`` (those present).

    >>> len(measured())
    44
    """
    rows = _cache(path)["specimens"]
    return [rows[key(n, g)] for n, g in specimens_to_measure() if key(n, g) in rows]


def statistics(name, g):
    """The stored statistics of the specimen (beta D^3, coordination, ...) from ``packing``'s index.

    >>> round(statistics("box-3430-s1", 0.02)["beta_D3"], 3)
    4.884
    """
    for row in packing.stored_specimens():
        if row["configuration"] == name and row["g"] == g:
            return row
    raise KeyError(f"no statistics for {name} at g = {g}")


def six(*, g=FIG9_GROWTH):
    """The stored measurements of our six specimens (``SIX``) at radius growth g: the paper's Specimens 1-6 stand-ins.

    >>> [row["spheres"] for row in six()]
    [3403, 3401, 3393, 29482, 29463, 29487]
    """
    return [cached(name, g) for name in SIX]


def box_rows():
    """The measurements of every box specimen (both sizes, every growth measured).

    >>> len(box_rows())
    36
    """
    return [row for row in measured() if statistics(row["name"], row["g"])["container"] == "box"]


# ------------------------------------------------------------------ one specimen in numbers


def summary(row):
    """One specimen in numbers: beta D^3, the fits of Eqs. (10), (13), (15), (16), (19), nu at alpha = 1, rotations.

    >>> s = summary(cached("box-3430-s1", 0.02))
    >>> s["best"], round(s["fit_15"], 3), round(s["nu_1_mean"], 4)
    ('10', 0.781, 0.0662)
    """
    if row is _cache(CACHE_FILE)["specimens"].get(key(row["name"], row["g"])):
        return dict(_stored_summary(row["name"], row["g"]))  # a stored measurement: fitted once
    return _summary(row)


@lru_cache(maxsize=None)
def _stored_summary(name, g):
    return _summary(cached(name, g))


def _summary(row):
    stats = statistics(row["name"], row["g"])
    out = {"name": row["name"], "g": row["g"], "spheres": row["spheres"], "size": stats["n"],
           "beta_D3": stats["beta_D3"], "beta_D3_core": stats["beta_D3_core"], "z": stats["z_network"]}
    for eq, (value, rms) in fitting.fits(row).items():
        out[f"fit_{eq}"], out[f"rms_{eq}"] = value, rms
    out["best"] = min(fitting.CURVES, key=lambda eq: out[f"rms_{eq}"])
    a, nu = measured_ratios(row)
    at_1 = measured_ratios_at(row, 1.0)
    out["nu_1_mean"], out["nu_1_min"] = float(at_1.mean()), float(at_1.min())
    out["nu_1_spread"] = float(at_1.max() - at_1.min())
    out["nu_spread"] = float(np.max(nu.max(axis=0) - nu.min(axis=0)))
    out["nu12_gap"] = float(np.max(np.abs(nu[0::2] - nu[1::2])))
    out["omega_ratio"] = float(row["omega_ratio"][2])
    return out


# ------------------------------------------------------------------ the command line


def main(argv=None):
    """``python -m derivations.measurements``: without ``--rebuild-cache`` it prints its help and writes nothing.

    >>> try:
    ...     main(["--rebuild"])  # abbreviations are refused
    ... except SystemExit as stop:
    ...     stop.code
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.measurements", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true", help="measure the stored specimens into the cache")
    parser.add_argument("--only", nargs="*", help="with --rebuild-cache: only these configurations")
    parser.add_argument("--resume", action="store_true", help="with --rebuild-cache: skip specimens already cached")
    args = parser.parse_args(argv)
    if not args.rebuild_cache:
        parser.print_help()
        return 0
    progress = None
    if sys.stderr.isatty():
        from tqdm import tqdm

        progress = tqdm
    rebuild_cache(only=args.only, progress=progress, resume=args.resume)
    return 0


if __name__ == "__main__":
    sys.exit(main())
