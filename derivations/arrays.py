"""The paper's arrays (Figs. 3 and 5): nu(alpha) of FCC and BCC n x n x n arrays, zeta fits, cached.

The sweeps are those of Section 2: uniaxial strain along x between
frictionless walls through the outer centres, lateral walls fixed, rotation
free or prohibited, 21 values of alpha in [0, 2]. They are solved on one
octant (``solve.octant_problem``) with the Krylov sweep, and stored in
``data/cache/arrays.json`` keyed by their inputs, checked against its schema
when read (``validate.InvalidFile`` names the file and the entry). Rebuild
(into ``arrays.new.json`` beside the committed file; ``--replace`` writes over it):

    python -m derivations.arrays --rebuild-cache

>>> from derivations import arrays
>>> round(arrays.fitted_zeta("fcc", 7), 6)  # Fig. 3: FCC n = 7, rotation free
0.994586
"""
import argparse
import json
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import contacts, lattice, response, solve, stiffness, validate
from .validate import InvalidFile

__all__ = ["ALPHAS", "ARRAYS", "CACHE_FILE", "NEW_CACHE_FILE", "ROTATIONS", "VERSION", "affine_moments",
           "boundary_planes", "cached", "eq_no_rotation", "fitted_zeta", "key", "main", "pointwise_zeta", "read_cache",
           "rebuild_cache", "smallest_array_with_zeta", "sweep"]

CACHE_FILE = Path(__file__).with_name("data") / "cache" / "arrays.json"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed cache.
NEW_CACHE_FILE = CACHE_FILE.with_name("arrays.new.json")
REBUILD = "python -m derivations.arrays --rebuild-cache"
#: The paper's arrays: FCC n = 1, 2, 3, 7 (Fig. 3) and BCC n = 1, 9, 18, 27 (Fig. 5), and the sizes between.
ARRAYS = {"fcc": (1, 2, 3, 4, 5, 6, 7, 8), "bcc": (1, 2, 3, 5, 9, 12, 18, 27)}
ALPHAS = tuple(round(0.1 * k, 10) for k in range(21))
ROTATIONS = ("free", "prohibited")
VERSION = 1


def key(kind, n, rotation, *, alphas=ALPHAS):
    """The cache key of one sweep: its inputs.

    >>> key("fcc", 2, "free", alphas=(0, 1))
    'v1|fcc|n=2|x|rotation=free|walls=frictionless|alphas=0,1'
    """
    lattice.check_kind(kind)
    n = validate.integer(n, "n", low=1)
    validate.choice(rotation, "rotation", ROTATIONS)
    if isinstance(alphas, str) or not hasattr(alphas, "__len__") or len(alphas) == 0:
        raise ValueError(f"alphas = {alphas!r} must be a non-empty list of stiffness ratios alpha >= 0")
    alphas = [validate.real(a, "alpha", low=0) for a in alphas]
    return f"v{VERSION}|{kind}|n={n}|x|rotation={rotation}|walls=frictionless|alphas={','.join(f'{a:g}' for a in alphas)}"


def sweep(kind, n, rotation, *, alphas=ALPHAS):
    """nu(alpha) of the n x n x n array, computed now (octant, Krylov sweep).

    >>> sweep("fcc", 1, "free", alphas=(0.0, 1.0)).round(6).tolist()  # the lone FCC cell: 1/3, then 1/14
    [0.333333, 0.071429]
    """
    return solve.octant_problem(lattice.array(kind, n), axis="x", rotation=rotation).sweep(alphas, method="krylov")


def _check_cached(kind, n, rotation):
    """kind, n and rotation of a sweep the cache holds (``ARRAYS`` x ``ROTATIONS``), else a ValueError naming them."""
    validate.choice(kind, "kind", tuple(ARRAYS), fix="the cached arrays are FCC and BCC")
    n = validate.integer(n, "n", low=1)
    validate.choice(n, "n", ARRAYS[kind], fix=f"the cached {kind} arrays; compute another with sweep({kind!r}, {n}, ...)")
    validate.choice(rotation, "rotation", ROTATIONS)
    return kind, n, rotation


def rebuild_cache(*, path=CACHE_FILE, progress=None):
    """Compute every sweep of ``ARRAYS`` x ``ROTATIONS`` and write the cache file (atomically).

    Skipped as a doctest: it recomputes all 32 sweeps (BCC arrays up to n = 27) and rewrites the cache file.

    >>> len(rebuild_cache())  # doctest: +SKIP
    32
    """
    path = validate.file_target(path)
    entries = {}
    jobs = [(kind, n, rot) for kind, sizes in ARRAYS.items() for n in sizes for rot in ROTATIONS]
    if progress is None and sys.stderr.isatty():
        from tqdm import tqdm

        jobs = tqdm(jobs, desc="array sweeps")
    for kind, n, rot in jobs:
        entries[key(kind, n, rot)] = {"kind": kind, "n": n, "rotation": rot, "alphas": list(ALPHAS),
                                      "nu": [float(x) for x in sweep(kind, n, rot)],
                                      "spheres": lattice.sphere_count(kind, n)}
    text = json.dumps({"version": VERSION, "command": REBUILD, "sweeps": entries}, indent=0) + "\n"
    validate.write_atomically(path, text)
    return entries


def cached(kind, n, rotation, *, path=CACHE_FILE):
    """nu(alpha) of one array from the cache (KeyError naming the rebuild command if absent).

    >>> alphas, nu = cached("fcc", 2, "free")
    >>> len(alphas), float(alphas[10]), round(float(nu[10]), 6)
    (21, 1.0, 0.019612)
    """
    kind, n, rotation = _check_cached(kind, n, rotation)
    entries = read_cache(path=path)["sweeps"]
    k = key(kind, n, rotation)
    if k not in entries:
        raise KeyError(f"no cached sweep {k!r}: run python -m derivations.arrays --rebuild-cache")
    e = entries[k]
    return np.array(e["alphas"]), np.array(e["nu"])


def read_cache(*, path=CACHE_FILE):
    """The cache file of the sweeps, checked against its schema (kept while the file is unchanged).

    Checked: valid JSON; the keys version (``VERSION``), command, sweeps;
    every sweep with the fields kind, n, rotation, alphas, nu, spheres stored
    under its own ``key``, a lattice kind, a size n >= 1, a rotation of
    ``ROTATIONS``, as many finite nu as alphas. A file that fails raises
    ``validate.InvalidFile`` naming it and the sweep.

    >>> len(read_cache()["sweeps"])
    32
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run {REBUILD}")
    stat = path.stat()
    return _read_cache(str(path), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=4)
def _read_cache(path, mtime_ns, size):
    data = validate.read_json(path, keys=("version", "command", "sweeps"), fix=f"rebuild it with {REBUILD}")
    if data["version"] != VERSION:
        raise InvalidFile(path, f"version = {data['version']!r}, this package reads version {VERSION}: "
                                f"rebuild it with {REBUILD}")
    if not isinstance(data["sweeps"], dict):
        raise InvalidFile(path, f"sweeps must be an object, not {type(data['sweeps']).__name__}")
    fields = {"kind", "n", "rotation", "alphas", "nu", "spheres"}
    for name, e in data["sweeps"].items():
        if not isinstance(e, dict) or set(e) != fields:
            have = set(e) if isinstance(e, dict) else set()
            raise InvalidFile(path, f"sweep {name!r}: missing fields {sorted(fields - have)}, unknown {sorted(have - fields)}")
        problem = None
        if e["kind"] not in lattice.KINDS:
            problem = f"kind = {e['kind']!r} is not a lattice ({', '.join(lattice.KINDS)})"
        elif not (isinstance(e["n"], int) and not isinstance(e["n"], bool) and e["n"] >= 1):
            problem = f"n = {e['n']!r} must be a whole number >= 1"
        elif e["rotation"] not in ROTATIONS:
            problem = f"rotation = {e['rotation']!r} is not one of {', '.join(ROTATIONS)}"
        elif not (isinstance(e["spheres"], int) and not isinstance(e["spheres"], bool) and e["spheres"] >= 1):
            problem = f"spheres = {e['spheres']!r} must be a whole number >= 1"
        elif not (isinstance(e["alphas"], list) and e["alphas"] and all(validate.is_real(a) and a >= 0 for a in e["alphas"])):
            problem = "alphas must be a non-empty list of finite numbers >= 0"
        elif not (isinstance(e["nu"], list) and len(e["nu"]) == len(e["alphas"])):
            problem = f"it has {len(e['nu']) if isinstance(e['nu'], list) else 'no list of'} nu for " \
                      f"{len(e['alphas'])} alphas"
        elif not all(validate.is_real(x) and -1 < x <= 0.5 + 1e-9 for x in e["nu"]):
            k = next(k for k, x in enumerate(e["nu"]) if not (validate.is_real(x) and -1 < x <= 0.5 + 1e-9))
            problem = f"nu at alpha = {e['alphas'][k]} is {e['nu'][k]!r}, not a Poisson's ratio -1 < nu <= 1/2"
        elif name != key(e["kind"], e["n"], e["rotation"], alphas=e["alphas"]):
            problem = f"it is stored under the key of other inputs than its own ({key(e['kind'], e['n'], e['rotation'], alphas=e['alphas'])!r})"
        if problem:
            raise InvalidFile(path, f"sweep {name!r}: {problem}")
    return data



def eq_no_rotation(alpha, kind):
    """Eq. (4) (FCC) or Eq. (6) (BCC): nu of the lone cell with rotation prohibited.

    >>> eq_no_rotation(np.array([0.0, 1.0]), "fcc").round(6).tolist(), float(eq_no_rotation(0.5, "bcc"))
    ([0.333333, 0.0], 0.2)
    """
    return response.nu_eq4star(alpha, 1.0, kind)


def pointwise_zeta(kind, n, *, rotation="free"):
    """zeta(alpha) = (1 - c nu) / (alpha (1 + nu)) at every cached alpha > 0.

    >>> alphas, zeta = pointwise_zeta("fcc", 2)
    >>> len(alphas), float(alphas[9]), round(float(zeta[9]), 6)
    (20, 1.0, 0.923061)
    """
    alphas, nu = cached(kind, n, rotation)
    keep = alphas > 0
    return alphas[keep], response.zeta_eq4star(nu[keep], alphas[keep], kind)


def fitted_zeta(kind, n, *, rotation="free", alpha_max=2.0, method="linearised"):
    """Least-squares zeta of Eq. (4)* / (6)* over the cached alphas in (0, alpha_max] (``response.fit_zeta``).

    ``method``: "linearised" (the verdicts' fit) or "nu" (least squares in nu).

    >>> round(fitted_zeta("fcc", 2), 6), round(fitted_zeta("fcc", 2, rotation="prohibited"), 6)
    (0.920973, 1.0)
    >>> round(fitted_zeta("bcc", 9), 4), round(fitted_zeta("bcc", 9, method="nu"), 4)
    (0.8835, 0.8885)
    """
    alphas, nu = cached(kind, n, rotation)
    smallest = float(alphas[alphas > 0].min())
    alpha_max = validate.real(alpha_max, "alpha_max", low=smallest,
                              fix=f"the fit needs a cached alpha in (0, alpha_max]; the smallest is {smallest:g}")
    keep = (alphas > 0) & (alphas <= alpha_max + 1e-12)
    return response.fit_zeta(nu[keep], alphas[keep], kind, method=method)


def smallest_array_with_zeta(kind, threshold, *, rotation="free", alpha_max=2.0):
    """The smallest cached n whose fitted zeta reaches ``threshold`` (None if none does).

    >>> smallest_array_with_zeta("bcc", 0.5), smallest_array_with_zeta("fcc", 2.0)
    (3, None)
    """
    validate.choice(kind, "kind", tuple(ARRAYS), fix="the cached arrays are FCC and BCC")
    threshold = validate.real(threshold, "threshold")
    for n in ARRAYS[kind]:
        if fitted_zeta(kind, n, rotation=rotation, alpha_max=alpha_max) >= threshold:
            return n
    return None


def boundary_planes(crystal):
    """Number of boundary planes each sphere lies on: 0 interior, 1 face, 2 edge, 3 corner (``Crystal.faces``).

    >>> np.bincount(boundary_planes(lattice.array("fcc", 2))).tolist()  # interior, face, edge, corner
    [13, 30, 12, 8]
    """
    crystal = lattice.check_crystal(crystal, "boundary_planes (the faces of a lattice array)")
    if crystal.periodic:
        raise ValueError("this crystal is periodic: a periodic cell has no boundary planes; give lattice.array(kind, n) "
                         "or lattice.cell(kind)")
    return crystal.faces().any(axis=2).sum(axis=1)


def affine_moments(crystal, *, alpha=1.0):
    """|moment| / R on every sphere under the affine uniaxial strain u_x = -x / L with no rotation (Section 2).

    The BCC cell: 1/sqrt(6) on each corner, none on the centre (sphere 4):

    >>> affine_moments(lattice.cell("bcc")).round(6).tolist()
    [0.408248, 0.408248, 0.408248, 0.408248, 0.0, 0.408248, 0.408248, 0.408248, 0.408248]
    """
    g = lattice.grid_coordinates(crystal)
    asm = stiffness.assemble(contacts.network(crystal))
    q = np.zeros(6 * len(crystal))
    q.reshape(-1, 6)[:, 0] = -g[:, 0] / g[:, 0].max()
    f = asm.A @ q + stiffness.check_alpha(alpha) * (asm.B @ q)
    return np.linalg.norm(f.reshape(-1, 6)[:, 3:], axis=1)


def main(argv=None):
    """``python -m derivations.arrays``: without ``--rebuild-cache`` it prints its usage and exits with status 2.

    ``--rebuild-cache`` recomputes every sweep into ``NEW_CACHE_FILE``, beside
    the committed cache, unless given ``--replace``.

    >>> main([])  # the usage goes to stderr
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.arrays", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true", help=f"recompute every sweep into {NEW_CACHE_FILE.name}")
    parser.add_argument("--replace", action="store_true",
                        help=f"with --rebuild-cache: write over the committed {CACHE_FILE.name}")
    args = parser.parse_args(argv)
    if not args.rebuild_cache:
        if args.replace:
            parser.error("--replace needs --rebuild-cache (it says where the rebuild writes)")
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --rebuild-cache (see --help)", file=sys.stderr)
        return 2
    path = CACHE_FILE if args.replace else NEW_CACHE_FILE
    rebuild_cache(path=path)
    if args.replace:
        print(f"wrote {path}")
    else:
        same = path.read_bytes() == CACHE_FILE.read_bytes() if CACHE_FILE.exists() else False
        print(f"wrote {path}, {'identical to' if same else 'differs from'} the committed {CACHE_FILE.name} "
              "(unchanged): rerun with --replace to write over it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
