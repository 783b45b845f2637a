"""xi against coordination: periodic random packings from near jamming to z ~ 8, rotation free and prohibited.

The paper leaves open what xi reflects ("local asymmetry", correlated with
the contact density, Eq. 20). Here each state is a periodic cell (no walls),
jammed once by ``packing.generate`` (seeded) and brought to coordination z by
the book's radius growth g (``packing.Specimen``; rattlers, spheres with
fewer than 4 contacts, removed by ``packing.specimen_packing``). For every state,
rotation free and prohibited, and every alpha in ALPHAS, ``state`` records
the full tensor's isotropic projection (``packing_moduli``): kappa, G, nu,
G / kappa, and the xi that each of Eqs. (10)-(16) needs to give that nu and,
read off G instead, that G. Below its isostatic coordination (at alpha = 0,
z_iso = 6) a network is floppy: every strain relaxes and C is zero to
round-off (recorded as ``floppy``); a load that excites a zero-energy mode
has no equilibrium (recorded as not ``solved``, with the reason).

``rebuild_cache`` measures every state of STATES and writes
``data/cache/coordination.json`` (the book and the tests read it, never rebuild it):

    python -m derivations.coordination --rebuild-cache          # writes coordination.new.json beside the cache
    python -m derivations.coordination --rebuild-cache --replace

Does the answer depend on the specimen size? ``rebuild_size_cache`` measures
the larger periodic packings of SIZE_STATES (n = 10 000, seeds 1-3, and
n = 29 660, seed 1, each at three growths of GROWTHS, alphas SIZE_ALPHAS) in
rows of the same format and writes ``data/cache/coordination_sizes.json``
(``read_size_cache`` reads it):

    python -m derivations.coordination --rebuild-sizes --replace   # 50 minutes here (2 cores, shared)

The solver is PeriodicCell's default (direct, PARDISO) at every size, so the
zero-energy modes are searched for; a solver that searches for none
(multigrid) records their counts as None, never as 0.

>>> Z_ISO["free"], Z_ISO["prohibited"], Z_ISO["frictionless"]  # 2 x dofs per sphere / constraints per contact
(4, 2, 6)
"""
import argparse
import json
import sys
import time
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import packing, validate
from .packing_moduli import PeriodicCell
from .packing_moduli.report import isotropic_projection, xi_for_nu, xi_for_shear

__all__ = ["ALPHAS", "CACHE_FILE", "GROWTHS", "NEW_CACHE_FILE", "NEW_SIZE_CACHE_FILE", "SEEDS", "SIZE", "SIZE_ALPHAS",
           "SIZE_CACHE_FILE", "SIZE_GROWTHS", "SIZE_STATES", "STATES", "Z_ISO", "configuration", "main", "mode_count", "read_cache",
           "read_size_cache", "rebuild_cache", "rebuild_size_cache", "state"]

SIZE = 2000
SEEDS = (1, 2, 3, 4, 5)
GROWTHS = (0.0, 0.002, 0.005, 0.01, 0.02, 0.035, 0.05, 0.075, 0.1)
ALPHAS = (0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0)
STATES = tuple((seed, g) for seed in SEEDS for g in GROWTHS)
Z_ISO = {"free": 4, "prohibited": 2, "frictionless": 6}
CACHE_DIR = Path(__file__).resolve().parent / "data" / "cache"
CACHE_FILE = CACHE_DIR / "coordination.json"
NEW_CACHE_FILE = CACHE_DIR / "coordination.new.json"
CONFIG_DIR = CACHE_DIR / "coordination"
SIZE_GROWTHS = (0.005, 0.02, 0.1)  # near jamming, middle, dense: three of GROWTHS
SIZE_ALPHAS = (0.0, 0.5, 1.0, 2.0)
SIZE_STATES = tuple((n, seed, g) for n, seeds in ((10000, (1, 2, 3)), (29660, (1,))) for seed in seeds
                    for g in SIZE_GROWTHS)  # (n, seed, g)
SIZE_CACHE_FILE = CACHE_DIR / "coordination_sizes.json"
NEW_SIZE_CACHE_FILE = CACHE_DIR / "coordination_sizes.new.json"
ROTATIONS = ("free", "prohibited")
FLOPPY = 1e-9  # a tensor below this times the affine bulk modulus is round-off: the network carries no strain


def configuration(seed, *, n=SIZE, directory=CONFIG_DIR):
    """The periodic configuration of n spheres jammed with ``seed`` (made once and stored in ``directory``).

    >>> config = configuration(1)  # the committed file, read
    >>> config.name, config.n, config.container
    ('periodic-2000-s1', 2000, 'periodic')
    """
    seed = validate.integer(seed, "seed", low=1, high=2**31 - 1)
    path = Path(directory) / f"periodic-{n}-s{seed}.npz"
    if path.exists():
        return packing.read_configuration(path)
    config = packing.check_no_overlap(packing.generate(n, container="periodic", seed=seed))
    packing.save_configuration(config, directory=directory)
    return config


def mode_count(mechanisms):
    """How many zero-energy modes a solver found; None if it searched for none (multigrid: ``probed`` False).

    Never a 0 that was not searched for.

    >>> from derivations import lattice
    >>> from derivations.packing_moduli import PeriodicCell
    >>> mode_count(PeriodicCell(lattice.unit_cell("bcc"), solver="multigrid").mechanisms(1.0)) is None
    True
    """
    return int(mechanisms.count) if mechanisms.probed else None


def _moduli(cell, alphas):
    """Per alpha: kappa, G, nu, G/kappa and the xi of Eqs. 10-16 from nu and from G; None with the reason if unsolvable."""
    out = []
    for alpha in alphas:
        try:
            C = cell.tensor(alpha)
        except ValueError as error:  # the load excites a zero-energy mode: no equilibrium
            out.append({"alpha": alpha, "solved": False, "why": str(error).split(":")[0]})
            continue
        if np.abs(C).max() <= FLOPPY * cell.kappa_affine:  # below its isostatic z: every strain relaxes
            out.append({"alpha": alpha, "solved": True, "floppy": True, "kappa": 0.0, "G": 0.0, "nu": None,
                        "largest_entry_over_affine": float(np.abs(C).max() / cell.kappa_affine)})
            continue
        kappa, G, nu = isotropic_projection(C)
        row = {"alpha": alpha, "solved": True, "floppy": False, "kappa": kappa, "G": G, "nu": nu, "G_over_kappa": G / kappa,
               "kappa_over_affine": kappa / cell.kappa_affine}
        if alpha > 0:
            row["xi_from_nu"] = xi_for_nu(nu, alpha)
            row["xi_from_G"] = xi_for_shear(max(G, 0.0), cell.kappa_affine, alpha)
        out.append(row)
    return out


def state(seed, g, *, n=SIZE, alphas=ALPHAS, directory=CONFIG_DIR):
    """One state (seed, radius growth g): its coordination and, rotation free and prohibited, its moduli at each alpha.

    Moduli per unit K_n, lengths in the jammed radius R0 = 1.

    >>> row = state(1, 0.02, alphas=(1.0,))  # doctest: +SKIP
    >>> round(row["z"], 2)  # doctest: +SKIP
    6.3
    """
    g = validate.real(g, "g", low=0, high=0.5)
    spec = packing.Specimen(configuration(seed, n=n, directory=directory), g)
    stats = packing.characterise(spec)
    specimen = packing.specimen_packing(spec)
    row = {"seed": int(seed), "n": int(n), "g": float(g), "phi": stats["phi_grown"], "rattlers": stats["rattlers"],
           "spheres": stats["network_spheres"], "contacts": stats["network_contacts"], "z": stats["z_network"],
           "beta_D3": stats["beta_D3"], "fabric_anisotropy": stats["fabric_anisotropy"]}
    for rotation in ROTATIONS:
        cell = PeriodicCell(specimen, rotation=rotation)
        try:
            row[rotation] = {"moduli": _moduli(cell, [float(a) for a in alphas]),
                             "modes_alpha_positive": mode_count(cell.mechanisms(1.0)),
                             "modes_alpha_zero": mode_count(cell.mechanisms(0.0)), "solver": cell.solver.kind}
        finally:
            cell.free_memory()
    return row


def _measure(states, alphas, directory, progress, what):
    """``state`` of every (n, seed, g) in ``states``; the rows, each one's seconds and the total (tqdm on a terminal)."""
    from tqdm import tqdm

    rows, seconds = [], []
    start = time.perf_counter()
    for n, seed, g in tqdm(states, desc=what, disable=not progress or not sys.stderr.isatty()):
        began = time.perf_counter()
        rows.append(state(seed, g, n=n, alphas=alphas, directory=directory))
        seconds.append(round(time.perf_counter() - began, 1))
    return rows, seconds, round(time.perf_counter() - start, 1)


def _write(path, document):
    path = Path(path)
    validate.write_atomically(path, lambda out: out.write(json.dumps(document, indent=1).encode()))


def rebuild_cache(*, states=STATES, path=NEW_CACHE_FILE, progress=True, n=SIZE, alphas=ALPHAS, directory=CONFIG_DIR):
    """Measure every state and write the cache (JSON) to ``path``; returns the rows (progress bar on a terminal).

    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> rows = rebuild_cache(states=[(1, 0.05)], path=folder / "c.json", n=60, alphas=(1.0,), directory=folder)
    >>> rows[0]["n"], len(read_cache(folder / "c.json"))
    (60, 1)
    """
    rows, _, seconds = _measure([(n, seed, g) for seed, g in states], alphas, directory, progress, "coordination states")
    _write(path, {"about": "derivations.coordination: periodic random packings, seeds x radius growths, moduli per unit "
                           "K_n (R0 = 1), rotation free and prohibited", "size": n,
                  "states": [list(s) for s in states], "alphas": list(alphas), "seconds": seconds, "rows": rows})
    return rows


def rebuild_size_cache(*, states=SIZE_STATES, path=NEW_SIZE_CACHE_FILE, progress=True, alphas=SIZE_ALPHAS,
                       directory=CONFIG_DIR):
    """Measure every (n, seed, g) of ``states`` and write the size check (JSON) to ``path``; returns the rows.

    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> rows = rebuild_size_cache(states=[(60, 1, 0.05)], path=folder / "s.json", alphas=(0.0,), directory=folder)
    >>> rows[0]["n"], len(read_size_cache(folder / "s.json"))
    (60, 1)
    """
    states = [(int(n), int(seed), float(g)) for n, seed, g in states]
    rows, each, seconds = _measure(states, alphas, directory, progress, "coordination sizes")
    _write(path, {"about": "derivations.coordination size check: larger periodic random packings (n, seed, radius "
                           "growth), moduli per unit K_n (R0 = 1), rotation free and prohibited",
                  "sizes": sorted({n for n, _, _ in states}), "states": [list(s) for s in states],
                  "alphas": list(alphas), "seconds": seconds, "state_seconds": each, "rows": rows})
    return rows


def _read_rows(path, required, flag):
    """The rows of a cache file, each a dict holding ``required``; else ``validate.InvalidFile`` naming the file."""
    path = Path(path)
    try:
        document = json.loads(path.read_text())
    except (OSError, ValueError) as error:
        raise validate.InvalidFile(path, f"cannot read the coordination cache ({error}); rebuild it with "
                                         f"python -m derivations.coordination {flag}") from None
    rows = document.get("rows") if isinstance(document, dict) else None
    if not isinstance(rows, list) or not rows:
        raise validate.InvalidFile(path, "no 'rows' list")
    for k, row in enumerate(rows):
        if not isinstance(row, dict):
            raise validate.InvalidFile(path, f"row {k} is not an object")
        missing = set(required) - set(row)
        if missing:
            raise validate.InvalidFile(path, f"row {k} lacks {sorted(missing)}")
    return rows


@lru_cache(maxsize=2)
def read_cache(path=CACHE_FILE):
    """The rows of the committed cache, checked (``validate.InvalidFile`` names the file and what is wrong).

    >>> rows = read_cache()
    >>> len(rows) == len(STATES), rows[0]["n"]
    (True, 2000)
    """
    return _read_rows(path, {"seed", "g", "z", "free", "prohibited"}, "--rebuild-cache")


@lru_cache(maxsize=2)
def read_size_cache(path=SIZE_CACHE_FILE):
    """The rows of the committed size check, checked as ``read_cache`` and each with its "n".

    >>> rows = read_size_cache()
    >>> len(rows) == len(SIZE_STATES), sorted({row["n"] for row in rows})
    (True, [10000, 29660])
    """
    return _read_rows(path, {"n", "seed", "g", "z", "free", "prohibited"}, "--rebuild-sizes")


def main(argv=None):
    """``python -m derivations.coordination (--rebuild-cache | --rebuild-sizes) [--replace]``; returns the exit status.

    >>> main(["--rebuild-cach"])  # doctest: +ELLIPSIS
    2
    >>> main(["--rebuild-cache", "--rebuild-sizes"])  # one of the two  # doctest: +ELLIPSIS
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.coordination", allow_abbrev=False,
                                     description="Rebuild the cache of xi against coordination (periodic packings).")
    which = parser.add_mutually_exclusive_group(required=True)
    which.add_argument("--rebuild-cache", action="store_true",
                       help=f"measure every state ({len(STATES)}) and write {NEW_CACHE_FILE.name}")
    which.add_argument("--rebuild-sizes", action="store_true",
                       help=f"measure the size check ({len(SIZE_STATES)} larger states) and write {NEW_SIZE_CACHE_FILE.name}")
    parser.add_argument("--replace", action="store_true",
                        help=f"write the committed cache itself ({CACHE_FILE.name} or {SIZE_CACHE_FILE.name})")
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:
        return int(stop.code or 0)
    start = time.perf_counter()
    if args.rebuild_sizes:
        target = SIZE_CACHE_FILE if args.replace else NEW_SIZE_CACHE_FILE
        rows = rebuild_size_cache(path=target)
    else:
        target = CACHE_FILE if args.replace else NEW_CACHE_FILE
        rows = rebuild_cache(path=target)
    print(f"{len(rows)} states written to {target} in {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
