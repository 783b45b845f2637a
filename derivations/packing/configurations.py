"""Configurations: jammed random packings of equal spheres (spheropack, seeded), stored and reloaded.

>>> CONFIGURATIONS["box-3430-s1"]
(3430, 'box', 1)
>>> LARGE_CONFIGURATIONS["periodic-100000-s1"]
(100000, 'periodic', 1)
"""
import math
import numbers
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import validate
from ..lattice import MAX_SPHERES


__all__ = ["CONTAINERS", "SPECIMEN_DIR", "INDEX_FILE", "GROWTH_RATE", "CONFIGURATIONS", "LARGE_CONFIGURATIONS", "GROWTHS",
           "STORED_ARRAYS", "INDEX_ROW", "REBUILD", "STATUSES", "WALL_TOLERANCE", "check_count", "check_container",
           "check_growth", "check_name", "check_path", "check_tolerance", "Configuration", "generate"]

CONTAINERS = ("box", "periodic")


SPECIMEN_DIR = Path(__file__).resolve().parents[1] / "data" / "specimens"


INDEX_FILE = SPECIMEN_DIR / "specimens.json"


#: spheropack's dimensionless growth rate Gamma (its default).
GROWTH_RATE = 0.02


#: The stored configurations: name -> (n, container, seed).
CONFIGURATIONS = {
    "box-3430-s1": (3430, "box", 1),
    "box-3430-s2": (3430, "box", 2),
    "box-3430-s3": (3430, "box", 3),
    "periodic-3430-s1": (3430, "periodic", 1),
    "box-29660-s1": (29660, "box", 1),
    "box-29660-s2": (29660, "box", 2),
    "box-29660-s3": (29660, "box", 3),
}


#: The stored configurations too large for the book: name -> (n, container, seed). Stored, seeded and rebuilt
#: like ``CONFIGURATIONS`` (``python -m derivations.packing --rebuild --only NAME``: periodic-100000-s1 took
#: 3313 s of CPU), checked on load the same way, but in no table, index row or measurement: the chapters, the
#: index specimens.json and the measurements cache iterate over ``CONFIGURATIONS`` alone. For the benchmarks
#: (benchmarks/solvers.py, benchmarks/packing_moduli.py), through ``load_configuration``.
LARGE_CONFIGURATIONS = {
    "periodic-100000-s1": (100000, "periodic", 1),
}


#: The protocol parameter: relative radius growth g of each specimen.
GROWTHS = (0.0, 0.005, 0.01, 0.02, 0.03, 0.05, 0.08, 0.12)


#: The arrays of a stored configuration's npz (``protocol`` and ``spheropack_version`` are kept but not needed).
STORED_ARRAYS = ("positions", "n", "container", "seed", "L", "R0", "growth_rate", "status")


#: The fields of a row of specimens.json and their types ("real": a finite number; the rest as named).
INDEX_ROW = {
    "name": "str", "configuration": "str", "n": "int", "container": "str", "seed": "int", "g": "real",
    "tol": "real", "R": "real", "phi_jammed": "real", "phi_grown": "real", "contacts": "int", "z_mean": "real",
    "wall_spheres": "int", "below_2": "int", "rattlers": "int", "clusters": "int", "set_aside": "int",
    "network_spheres": "int", "network_contacts": "int", "z_network": "real", "beta_D3": "real",
    "beta_D3_core": "real", "fabric_anisotropy": "real", "fabric_scatter": "real",
}


#: The relative overlap of a sphere with the container wall a stored box configuration may show (as OVERLAP_TOLERANCE).
WALL_TOLERANCE = 1e-6


REBUILD = "python -m derivations.packing --rebuild"


#: The statuses spheropack reports for a finished packing (why it stopped); "" for a configuration built by hand.
STATUSES = ("jammed", "pressure", "stall", "collisions", "timeout", "target", "box_limit", "interrupted")


def check_path(path, what):
    """A str or os.PathLike as a Path, else a ValueError naming it.

    >>> check_path("a.npz", "path").name
    'a.npz'
    """
    if not isinstance(path, (str, os.PathLike)) or str(path) == "":
        raise ValueError(f"{what} = {path!r} must be a file path (str or pathlib.Path)")
    return Path(path)


def check_name(name):
    """A configuration name: a non-empty string with no path separator, else a ValueError naming it.

    >>> check_name("box-3430-s1")
    'box-3430-s1'
    """
    if not isinstance(name, str) or not name or "/" in name or "\\" in name or name.startswith("."):
        raise ValueError(f"configuration name {name!r} must be a non-empty string without path separators or a "
                         f"leading dot (e.g. one of {', '.join(CONFIGURATIONS)})")
    return name


def check_count(n):
    """Return n if it is a whole number of spheres, 1 <= n <= MAX_SPHERES.

    >>> check_count(8)
    8
    """
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or not 1 <= n <= MAX_SPHERES:
        raise ValueError(f"sphere count n = {n!r} must be an integer with 1 <= n <= {MAX_SPHERES}")
    return int(n)


def check_container(container):
    """Return ``container`` if it is 'box' (hard walls) or 'periodic'.

    >>> check_container("periodic")
    'periodic'
    """
    if container not in CONTAINERS:
        raise ValueError(f"unknown container {container!r}: allowed are {', '.join(map(repr, CONTAINERS))}")
    return container


def check_growth(g):
    """Return the radius growth g if it is a finite number with 0 <= g < 0.5.

    >>> check_growth(0.01)
    0.01
    """
    if isinstance(g, bool) or not isinstance(g, numbers.Real) or not math.isfinite(g) or not 0 <= g < 0.5:
        raise ValueError(f"radius growth g = {g!r} must be a finite number with 0 <= g < 0.5")
    return float(g)


def check_tolerance(tol, *, name="tol"):
    """Return a relative tolerance if 0 < tol < 0.1.

    >>> check_tolerance(1e-6)
    1e-06
    """
    if isinstance(tol, bool) or not isinstance(tol, numbers.Real) or not 0 < tol < 0.1:
        raise ValueError(f"{name} = {tol!r} must satisfy 0 < {name} < 0.1")
    return float(tol)


@dataclass(frozen=True)
class Configuration:
    """A jammed random packing of n equal spheres of radius R0 = 1 in a cube of edge L.

    Eight spheres stacked 2 x 2 x 2 in a cube of edge 4 (simple cubic, phi = pi/6):

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> cubic.periodic, round(cubic.packing_fraction, 6)
    (False, 0.523599)
    """

    name: str
    n: int
    container: str
    seed: int
    L: float
    positions: np.ndarray
    R0: float = 1.0
    growth_rate: float = GROWTH_RATE
    status: str = ""

    def __post_init__(self):
        check_name(self.name)
        check_count(self.n)
        check_container(self.container)
        validate.integer(self.seed, "seed", low=0)
        validate.real(self.L, "box edge L", low=0, low_open=True)
        validate.real(self.R0, "radius R0", low=0, low_open=True)
        validate.real(self.growth_rate, "growth rate Gamma", low=0, low_open=True)
        if self.status != "" and self.status not in STATUSES:
            raise ValueError(f"status = {self.status!r} is not one of spheropack's statuses "
                             f"{', '.join(map(repr, STATUSES))} (or '' for a configuration built by hand)")
        if not isinstance(self.positions, np.ndarray):
            raise ValueError(f"positions must be a numpy array of shape (n, 3), not {type(self.positions).__name__}")
        validate.finite_array(self.positions, "positions", shape=(self.n, 3),
                              fix=f"one centre per sphere: n = {self.n}")

    @property
    def periodic(self):
        """True for the periodic cube, False for the box with hard walls."""
        return self.container == "periodic"

    @property
    def packing_fraction(self):
        """Sphere volume over container volume, phi = n (4/3) pi R0^3 / L^3."""
        return self.n * 4 / 3 * math.pi * self.R0**3 / self.L**3


def generate(n, *, container="box", seed=1, growth_rate=GROWTH_RATE, name=None):
    """Jam n equal spheres by Lubachevsky-Stillinger (spheropack, density='max'), rescaled to R0 = 1.

    >>> config = generate(8)
    >>> config.n, config.status, round(config.packing_fraction, 6)
    (8, 'jammed', 0.523599)
    """
    import spheropack

    n = check_count(n)
    check_container(container)
    seed = validate.integer(seed, "seed", low=0, high=2**31 - 1)
    growth_rate = validate.real(growth_rate, "growth rate Gamma", low=0, low_open=True)
    if name is not None:
        check_name(name)
    box = spheropack.Box([1.0, 1.0, 1.0], periodic=(container == "periodic"))
    p = spheropack.pack(n, container=box, density="max", seed=int(seed), growth_rate=growth_rate, strict=True)
    r = float(p.radii[0])
    if not np.allclose(p.radii, r, rtol=1e-12):
        raise ValueError("spheropack returned unequal radii")
    positions = np.asarray(p.positions, dtype=float) / r
    L = 1.0 / r
    if container == "periodic":
        positions = np.mod(positions, L)
    return Configuration(name or f"{container}-{n}-s{seed}", n, container, int(seed), L, positions,
                         growth_rate=float(growth_rate), status=str(p.status))
