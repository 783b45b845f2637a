"""The paper's arrays (Figs. 3 and 5): nu(alpha) of FCC and BCC n x n x n arrays, zeta fits, cached.

The sweeps are those of Section 2: uniaxial strain along x between
frictionless walls through the outer centres, lateral walls fixed, rotation
free or prohibited, 21 values of alpha in [0, 2]. They are solved on one
octant (``solve.octant_problem``) with the Krylov sweep, and stored in
``data/cache/arrays.json`` keyed by their inputs. Rebuild:

    python -m derivations.arrays --rebuild-cache

>>> from derivations import arrays
>>> round(arrays.fitted_zeta("fcc", 7), 6)  # Fig. 3: FCC n = 7, rotation free
0.994586
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

from . import contacts, lattice, response, solve, stiffness

__all__ = ["ALPHAS", "ARRAYS", "CACHE_FILE", "ROTATIONS", "VERSION", "affine_moments", "boundary_planes", "cached",
           "eq_no_rotation", "fitted_zeta", "key", "main", "pointwise_zeta", "rebuild_cache", "smallest_array_with_zeta",
           "sweep"]

CACHE_FILE = Path(__file__).with_name("data") / "cache" / "arrays.json"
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
    return f"v{VERSION}|{kind}|n={n}|x|rotation={rotation}|walls=frictionless|alphas={','.join(f'{a:g}' for a in alphas)}"


def sweep(kind, n, rotation, *, alphas=ALPHAS):
    """nu(alpha) of the n x n x n array, computed now (octant, Krylov sweep).

    >>> sweep("fcc", 1, "free", alphas=(0.0, 1.0)).round(6).tolist()  # the lone FCC cell: 1/3, then 1/14
    [0.333333, 0.071429]
    """
    return solve.octant_problem(lattice.array(kind, n), axis="x", rotation=rotation).sweep(alphas, method="krylov")


def rebuild_cache(*, path=CACHE_FILE, progress=None):
    """Compute every sweep of ``ARRAYS`` x ``ROTATIONS`` and write the cache file.

    Skipped as a doctest: it recomputes all 32 sweeps (BCC arrays up to n = 27) and rewrites the cache file.

    >>> len(rebuild_cache())  # doctest: +SKIP
    32
    """
    entries = {}
    jobs = [(kind, n, rot) for kind, sizes in ARRAYS.items() for n in sizes for rot in ROTATIONS]
    if progress is None and sys.stderr.isatty():
        from tqdm import tqdm

        jobs = tqdm(jobs, desc="array sweeps")
    for kind, n, rot in jobs:
        entries[key(kind, n, rot)] = {"kind": kind, "n": n, "rotation": rot, "alphas": list(ALPHAS),
                                      "nu": [float(x) for x in sweep(kind, n, rot)],
                                      "spheres": lattice.sphere_count(kind, n)}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"version": VERSION, "command": "python -m derivations.arrays --rebuild-cache",
                                "sweeps": entries}, indent=0) + "\n")
    return entries


def cached(kind, n, rotation, *, path=CACHE_FILE):
    """nu(alpha) of one array from the cache (KeyError naming the rebuild command if absent).

    >>> alphas, nu = cached("fcc", 2, "free")
    >>> len(alphas), float(alphas[10]), round(float(nu[10]), 6)
    (21, 1.0, 0.019612)
    """
    entries = json.loads(Path(path).read_text())["sweeps"]
    k = key(kind, n, rotation)
    if k not in entries:
        raise KeyError(f"no cached sweep {k!r}: run python -m derivations.arrays --rebuild-cache")
    e = entries[k]
    return np.array(e["alphas"]), np.array(e["nu"])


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
    keep = (alphas > 0) & (alphas <= alpha_max + 1e-12)
    return response.fit_zeta(nu[keep], alphas[keep], kind, method=method)


def smallest_array_with_zeta(kind, threshold, *, rotation="free", alpha_max=2.0):
    """The smallest cached n whose fitted zeta reaches ``threshold`` (None if none does).

    >>> smallest_array_with_zeta("bcc", 0.5), smallest_array_with_zeta("fcc", 2.0)
    (3, None)
    """
    for n in ARRAYS[kind]:
        if fitted_zeta(kind, n, rotation=rotation, alpha_max=alpha_max) >= threshold:
            return n
    return None


def boundary_planes(atoms):
    """Number of boundary planes each sphere lies on: 0 interior, 1 face, 2 edge, 3 corner.

    >>> np.bincount(boundary_planes(lattice.array("fcc", 2))).tolist()  # interior, face, edge, corner
    [13, 30, 12, 8]
    """
    g = lattice.grid_coordinates(atoms)
    return ((g == g.min(axis=0)) | (g == g.max(axis=0))).sum(axis=1)


def affine_moments(atoms, *, alpha=1.0):
    """|moment| / R on every sphere under the affine uniaxial strain u_x = -x / L with no rotation (Section 2).

    The BCC cell: 1/sqrt(6) on each corner, none on the centre (sphere 4):

    >>> affine_moments(lattice.cell("bcc")).round(6).tolist()
    [0.408248, 0.408248, 0.408248, 0.408248, 0.0, 0.408248, 0.408248, 0.408248, 0.408248]
    """
    g = lattice.grid_coordinates(atoms)
    asm = stiffness.assemble(contacts.network(atoms))
    q = np.zeros(6 * len(atoms))
    q.reshape(-1, 6)[:, 0] = -g[:, 0] / g[:, 0].max()
    f = asm.A @ q + stiffness.check_alpha(alpha) * (asm.B @ q)
    return np.linalg.norm(f.reshape(-1, 6)[:, 3:], axis=1)


def main(argv=None):
    """``python -m derivations.arrays``: without ``--rebuild-cache`` it prints its help and computes nothing.

    >>> main([])  # doctest: +ELLIPSIS
    usage: ... [-h] [--rebuild-cache]
    ...
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true", help=f"recompute every sweep into {CACHE_FILE}")
    args = parser.parse_args(argv)
    if args.rebuild_cache:
        rebuild_cache()
        print(f"wrote {CACHE_FILE}")
    else:
        parser.print_help()


if __name__ == "__main__":
    main()
