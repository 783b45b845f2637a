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

The command writes ``measurements.new.json`` and ``rotations.new.npz`` beside
the committed files (which it never touches unless given ``--replace``).
Every cache file is checked against its schema when read
(``validate.InvalidFile`` names the file and what is wrong).
"""
import argparse
import json
import sys
import time
from contextlib import contextmanager
from functools import lru_cache

import numpy as np

from .. import fitting, packing, validate
from ..validate import InvalidFile
from ..loading import (ALPHAS, measured_ratios, measured_ratios_at, solve_all, specimen_of, sweep_wall_forces,
                       uniaxial_problems)
from ..rotations import clustering, max_over_rms, rotation_magnitudes
from .files import (CACHE_FILE, CLUSTER_FACTORS, CLUSTER_FIELDS, FIG9_GROWTH, LARGE_GROWTHS, NEW_CACHE_FILE,
                    NEW_ROTATIONS_FILE, REBUILD, ROTATIONS_FILE, ROW_FIELDS, SIX, box_rows, cached, key, measured,
                    read_cache, six, specimens_to_measure, statistics, store_rotations, stored_rotations)

__all__ = ["CACHE_FILE", "FIG9_GROWTH", "LARGE_GROWTHS", "NEW_CACHE_FILE", "NEW_ROTATIONS_FILE", "ROTATIONS_FILE",
           "ROW_FIELDS", "SIX", "box_rows", "cached", "key", "main", "measure", "measured", "read_cache",
           "rebuild_cache", "six", "specimens_to_measure", "statistics", "store_rotations", "stored_rotations",
           "summary", "REBUILD", "CLUSTER_FIELDS", "CLUSTER_FACTORS"]


def measure(name, g, *, alphas=ALPHAS):
    """Everything Section 4 measures on one specimen, as a JSON-ready dict (wall forces, rotations, clusters).

    The key ``_magnitudes`` (the per-sphere |R theta| of the z load at
    alpha = 1, rotation free) is for ``store_rotations``, not the JSON cache.
    Solves 2 x 3 loads at every alpha: seconds to a minute, so the example is not run as a doctest:

    >>> measure("box-3430-s1", 0.02, alphas=(0.5, 1.0))["spheres"]  # doctest: +SKIP
    3299
    """
    key(name, g)  # a stored configuration and a valid growth
    if isinstance(alphas, str) or not hasattr(alphas, "__len__"):
        raise ValueError(f"alphas = {alphas!r} must be a list of stiffness ratios including alpha = 1")
    alphas = [validate.real(a, "alpha", low=0) for a in alphas]
    if 1.0 not in alphas:
        raise ValueError(f"alphas = {alphas!r} must include alpha = 1 (the rotations are measured there)")
    specimen = specimen_of(name, g)
    contacts = specimen.contacts
    row = {"name": name, "g": g, "spheres": len(specimen), "contacts": len(contacts), "alphas": list(alphas)}
    unit = list(alphas).index(1.0)
    for rotation in ("free", "prohibited"):
        start = time.perf_counter()
        problems = uniaxial_problems(specimen, rotation=rotation)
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
    if only is not None and (isinstance(only, str) or not all(isinstance(x, str) for x in only)):
        raise ValueError(f"only = {only!r} must be a list of configuration names (e.g. ['box-3430-s1']), "
                         "not a single string")
    unknown = sorted(set(only or ()) - set(packing.CONFIGURATIONS))
    if unknown:
        raise ValueError(f"unknown configurations {unknown}: stored are {', '.join(packing.CONFIGURATIONS)}")
    path = validate.file_target(path)
    rotations_path = validate.file_target(rotations_path, name="rotations_path")
    data = read_cache(path=path) if path.exists() else {"alphas": list(ALPHAS), "specimens": {}}
    if data["alphas"] != list(ALPHAS):
        raise InvalidFile(path, f"it was measured at alphas {data['alphas']}, not the package's ALPHAS: "
                                "rebuild into another file")
    todo = [(n, g) for n, g in specimens_to_measure() if not only or n in only]
    if resume:
        todo = [(n, g) for n, g in todo if key(n, g) not in data["specimens"]]
    for name, g in (progress or (lambda x: x))(todo):
        if resume and path.exists() and key(name, g) in read_cache(path=path)["specimens"]:
            continue  # another run measured it meanwhile
        row = measure(name, g)
        magnitudes = row.pop("_magnitudes")
        with _locked(path):
            if g == FIG9_GROWTH:
                store_rotations(name, g, magnitudes, path=rotations_path, spheres=row["spheres"])
            data = read_cache(path=path) if path.exists() else data  # merge with what another run wrote
            data["specimens"][key(name, g)] = row
            validate.write_atomically(path, json.dumps(data, indent=0) + "\n")
        print(f"{key(name, g)}: {data['specimens'][key(name, g)]['seconds_free']} s free", file=sys.stderr)
    return data


# ------------------------------------------------------------------ one specimen in numbers


def summary(row):
    """One specimen in numbers: beta D^3, the fits of Eqs. (10), (13), (15), (16), (19), nu at alpha = 1, rotations.

    >>> s = summary(cached("box-3430-s1", 0.02))
    >>> s["best"], round(s["fit_15"], 3), round(s["nu_1_mean"], 4)
    ('10', 0.781, 0.0662)
    """
    if not isinstance(row, dict):
        raise ValueError(f"summary takes a measurement row (a dict, e.g. cached('box-3430-s1', 0.02)), "
                         f"not {type(row).__name__}")
    missing = [f for f in ROW_FIELDS if f not in row]
    if missing:
        raise ValueError(f"summary: the measurement row lacks the fields {missing} (a row has {', '.join(ROW_FIELDS)})")
    key(row["name"], row["g"])  # a stored configuration at a valid growth
    try:
        stored = cached(row["name"], row["g"])
    except KeyError:
        stored = None
    if row is stored:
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
    """``python -m derivations.measurements``: without ``--rebuild-cache`` it prints its usage and exits with status 2.

    ``--rebuild-cache`` measures into ``NEW_CACHE_FILE`` and
    ``NEW_ROTATIONS_FILE``, beside the committed cache, unless given
    ``--replace``; ``--only`` and ``--resume`` need ``--rebuild-cache``.

    >>> main([])  # the usage goes to stderr
    2
    >>> try:
    ...     main(["--rebuild"])  # abbreviations are refused
    ... except SystemExit as stop:
    ...     stop.code
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.measurements", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true",
                        help=f"measure the stored specimens into {NEW_CACHE_FILE.name} (about an hour)")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="with --rebuild-cache: only these configurations")
    parser.add_argument("--resume", action="store_true",
                        help="with --rebuild-cache: skip specimens the file written already holds")
    parser.add_argument("--replace", action="store_true",
                        help=f"with --rebuild-cache: write into the committed {CACHE_FILE.name} and "
                             f"{ROTATIONS_FILE.name} instead of beside them")
    args = parser.parse_args(argv)
    if not args.rebuild_cache:
        for flag, given in (("--only NAME", args.only is not None), ("--resume", args.resume),
                            ("--replace", args.replace)):
            if given:
                parser.error(f"{flag} needs --rebuild-cache (without it nothing is measured)")
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --rebuild-cache (see --help)", file=sys.stderr)
        return 2
    unknown = sorted(set(args.only or ()) - set(packing.CONFIGURATIONS))
    if unknown:
        parser.error(f"--only: unknown configurations {unknown}: stored are {', '.join(packing.CONFIGURATIONS)}")
    path, rotations_path = (CACHE_FILE, ROTATIONS_FILE) if args.replace else (NEW_CACHE_FILE, NEW_ROTATIONS_FILE)
    progress = None
    if sys.stderr.isatty():
        from tqdm import tqdm

        progress = tqdm
    data = rebuild_cache(only=args.only, path=path, rotations_path=rotations_path, progress=progress,
                         resume=args.resume)
    print(f"wrote {path} ({len(data['specimens'])} specimens) and {rotations_path}"
          + ("" if args.replace else f", beside the committed {CACHE_FILE.name}, which is unchanged: compare, then "
                                     "rerun with --replace to write into the committed cache"))
    return 0



