"""Configurations: jammed random packings of equal spheres (spheropack, seeded), stored and reloaded.

>>> CONFIGURATIONS["box-3430-s1"]
(3430, 'box', 1)
"""
import math
import numbers
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np


__all__ = ["CONTAINERS", "SPECIMEN_DIR", "INDEX_FILE", "GROWTH_RATE", "CONFIGURATIONS", "GROWTHS",
           "check_count", "check_container", "check_growth", "check_tolerance", "Configuration", "generate",
           "save_configuration", "load_configuration"]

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


#: The protocol parameter: relative radius growth g of each specimen.
GROWTHS = (0.0, 0.005, 0.01, 0.02, 0.03, 0.05, 0.08, 0.12)


def check_count(n):
    """Return n if it is a whole number of spheres, n >= 1.

    >>> check_count(8)
    8
    """
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise ValueError(f"sphere count n = {n!r} must be an integer with n >= 1")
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
    if not growth_rate > 0:
        raise ValueError(f"growth rate Gamma = {growth_rate!r} must be positive")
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


def save_configuration(config, *, directory=SPECIMEN_DIR):
    """Write a configuration as a compressed npz (positions float64, seed, n, container, L, R0, protocol).

    >>> import tempfile
    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = save_configuration(cubic, directory=Path(folder))
    ...     path.name, load_configuration("sc-8", Path(folder)).n
    ('sc-8.npz', 8)
    """
    from importlib.metadata import version

    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{config.name}.npz"
    np.savez_compressed(
        path, spheropack_version=version("spheropack"), positions=config.positions.astype(np.float64), n=config.n, container=config.container,
        seed=config.seed, L=config.L, R0=config.R0, growth_rate=config.growth_rate, status=config.status,
        protocol=f"spheropack.pack(n, Box([1, 1, 1], periodic={config.periodic}), density='max', seed=seed, "
                 f"growth_rate={config.growth_rate}), positions scaled to R0 = 1; specimens: radii times (1 + g), "
                 "contacts at centre distance <= 2R(1 + tol) (see specimens.json)",
    )
    return path


@lru_cache(maxsize=None)
def load_configuration(name, directory=SPECIMEN_DIR):
    """A stored configuration by name (e.g. 'box-3430-s1').

    >>> config = load_configuration("box-3430-s1")
    >>> config.n, config.container, round(config.L, 6)
    (3430, 'box', 28.639082)
    """
    path = Path(directory) / f"{name}.npz"
    if not path.exists():
        raise ValueError(f"no stored configuration {name!r} in {directory}: known are {sorted(CONFIGURATIONS)}")
    with np.load(path) as f:
        return Configuration(name, int(f["n"]), str(f["container"]), int(f["seed"]), float(f["L"]),
                             f["positions"].astype(float), float(f["R0"]), float(f["growth_rate"]), str(f["status"]))
