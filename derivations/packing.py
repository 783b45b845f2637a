"""Random packings of equal spheres for Section 4: generation, the compression protocol, characterisation.

The paper's six specimens (3430 and 29 660 spheres, Section 4) are not
available, so the book makes its own. A *configuration* is a jammed random
packing of equal spheres of radius R0 made by spheropack
(Lubachevsky-Stillinger, ``density="max"``, seeded), in a cube with hard
walls ("box") or periodic ("periodic"); positions are scaled so that R0 = 1.
A *specimen* is a configuration brought to a mechanical coordination by the
protocol of this module:

    every radius is scaled up by the factor 1 + g (centres fixed), R = R0 (1 + g),
    and every pair with centre distance <= 2R (1 + tol) is a linear contact
    (K_n, K_t); g = 0 is the jammed packing itself.

Walls (box only, the paper's frictionless walls through the centres of the
outermost spheres): spheropack's hard walls are at 0 and L, so the centres of
the spheres jammed against a wall lie on the plane R0 from it; these planes,
at R0 and L - R0, are the specimen's wall planes. A sphere is on a wall when
its grown sphere touches or overlaps the container wall under the same rule as
a sphere-sphere contact: centre within R (1 + tol) of the container wall.

Rattlers: a sphere that keeps fewer than ``Z_MIN`` = 4 contacts (sphere and
wall contacts together, the d + 1 rule for a frictionless sphere in 3-D) is a
rattler; the rule is applied repeatedly, because removing a rattler takes a
contact from its neighbours. Spheres outside the largest connected cluster of
the remaining contact network are set aside too. Rattlers and set-aside
spheres are REMOVED from the mechanical network (``to_atoms`` leaves them
out); they are counted and reported, never dropped silently.

    python -m derivations.packing --rebuild        # regenerate every stored configuration (minutes)
    python -m derivations.packing --statistics     # recompute data/specimens/specimens.json from the stored ones
"""
import argparse
import json
import math
import numbers
import sys
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from .contacts import Contacts

__all__ = ["CONTAINERS", "SPECIMEN_DIR", "INDEX_FILE", "CONTACT_TOLERANCE", "OVERLAP_TOLERANCE", "Z_MIN",
           "GROWTH_RATE", "CONFIGURATIONS", "GROWTHS", "check_count", "check_container", "check_growth",
           "check_tolerance", "Configuration", "generate", "save_configuration", "load_configuration", "Specimen",
           "specimen", "pairs_within", "overlaps", "check_no_overlap", "wall_planes", "wall_masks", "wall_reach",
           "specimen_wall_masks", "specimen_contacts", "rattlers", "clusters", "mechanical_network", "fabric",
           "fabric_anisotropy", "contact_density_D3", "characterise", "to_atoms", "atoms_wall_masks",
           "atoms_contacts", "boundary_spheres", "stored_specimens", "write_index", "rebuild", "main"]

CONTAINERS = ("box", "periodic")
SPECIMEN_DIR = Path(__file__).with_name("data") / "specimens"
INDEX_FILE = SPECIMEN_DIR / "specimens.json"

#: Relative contact tolerance: a contact is a centre distance <= 2R (1 + tol).
CONTACT_TOLERANCE = 1e-6
#: Relative overlap tolerance of a jammed configuration: centre distance < 2 R0 (1 - tol) is an error.
OVERLAP_TOLERANCE = 1e-6
#: Fewest contacts (sphere + wall) a sphere of the mechanical network keeps (d + 1 in 3-D).
Z_MIN = 4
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


# ------------------------------------------------------------------ input checks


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


def check_tolerance(tol, name="tol"):
    """Return a relative tolerance if 0 < tol < 0.1.

    >>> check_tolerance(1e-6)
    1e-06
    """
    if isinstance(tol, bool) or not isinstance(tol, numbers.Real) or not 0 < tol < 0.1:
        raise ValueError(f"{name} = {tol!r} must satisfy 0 < {name} < 0.1")
    return float(tol)


# ------------------------------------------------------------------ configurations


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


def generate(n, container="box", seed=1, growth_rate=GROWTH_RATE, name=None):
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


def save_configuration(config, directory=SPECIMEN_DIR):
    """Write a configuration as a compressed npz (positions float64, seed, n, container, L, R0, protocol).

    >>> import tempfile
    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = save_configuration(cubic, Path(folder))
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


# ------------------------------------------------------------------ geometry of a specimen


@dataclass(frozen=True)
class Specimen:
    """A configuration with radii grown by 1 + g; contacts at centre distance <= 2R (1 + tol).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> Specimen(cubic, 0.01).name, round(Specimen(cubic, 0.01).R, 6)
    ('sc-8-g0.01', 1.01)
    """

    config: Configuration
    g: float
    tol: float = CONTACT_TOLERANCE

    @property
    def name(self):
        return f"{self.config.name}-g{self.g:g}"

    @property
    def R(self):
        """The grown radius R = R0 (1 + g)."""
        return self.config.R0 * (1 + self.g)


def specimen(name, g, tol=CONTACT_TOLERANCE):
    """The stored configuration ``name`` brought to radius growth g.

    >>> specimen("box-3430-s1", 0.01).name
    'box-3430-s1-g0.01'
    """
    return Specimen(load_configuration(name), check_growth(g), check_tolerance(tol))


def pairs_within(positions, L, periodic, cutoff):
    """Pairs (i < j) with centre distance <= cutoff and the branch vectors i -> j (minimum image if periodic).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> i, j, branch = pairs_within(cubic.positions, 4.0, False, 2.0 * (1 + 1e-6))
    >>> len(i), (int(i[0]), int(j[0])), branch[0].tolist()
    (12, (0, 1), [0.0, 0.0, 2.0])
    """
    positions = np.asarray(positions, dtype=float)
    tree = cKDTree(positions, boxsize=L if periodic else None)
    ij = tree.query_pairs(cutoff, output_type="ndarray")
    if len(ij) == 0:
        return np.zeros(0, int), np.zeros(0, int), np.zeros((0, 3))
    ij = ij[np.lexsort((ij[:, 1], ij[:, 0]))]
    i, j = ij[:, 0], ij[:, 1]
    branch = positions[j] - positions[i]
    if periodic:
        branch -= L * np.round(branch / L)
    return i, j, branch


def overlaps(positions, L, periodic, R, tol=OVERLAP_TOLERANCE):
    """Pairs whose centre distance is below 2R (1 - tol): overlaps beyond tolerance, (i, j, distance).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> len(overlaps(cubic.positions, 4.0, False, 1.0)[0]), len(overlaps(cubic.positions, 4.0, False, 1.01)[0])
    (0, 12)
    """
    i, j, b = pairs_within(positions, L, periodic, 2 * R * (1 - tol))
    d = np.linalg.norm(b, axis=1)
    keep = d < 2 * R * (1 - tol)
    return i[keep], j[keep], d[keep]


def check_no_overlap(config, tol=OVERLAP_TOLERANCE):
    """Raise ValueError naming the worst pair if the jammed configuration overlaps beyond tol.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> check_no_overlap(cubic).name
    'sc-8'
    """
    i, j, d = overlaps(config.positions, config.L, config.periodic, config.R0, tol)
    if len(d):
        k = int(np.argmin(d))
        raise ValueError(f"{config.name}: {len(d)} overlaps beyond tolerance {tol:g}; worst spheres {i[k]} and {j[k]} "
                         f"at centre distance {d[k]:.9g} < 2R0 = {2 * config.R0:g}")
    return config


def wall_planes(config):
    """The wall planes through the centres of the outermost spheres, (3, 2): R0 and L - R0 on each axis (box only).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> wall_planes(cubic).tolist()
    [[1.0, 3.0], [1.0, 3.0], [1.0, 3.0]]
    """
    if config.periodic:
        raise ValueError(f"{config.name} is periodic: it has no walls")
    return np.array([[config.R0, config.L - config.R0]] * 3)


def wall_masks(positions, planes, reach):
    """Boolean (N, 3, 2): sphere s is on the low (0) or high (1) wall of axis k, within ``reach`` of its plane.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> masks = wall_masks(cubic.positions, wall_planes(cubic), 0.0)
    >>> masks.shape, int(masks.sum())  # every sphere of the stack is on three walls
    ((8, 3, 2), 24)
    """
    positions = np.asarray(positions, dtype=float)
    planes = np.asarray(planes, dtype=float)
    if planes.shape != (3, 2) or np.any(planes[:, 0] >= planes[:, 1]):
        raise ValueError(f"wall planes {planes.tolist()!r} must be 3 (low, high) pairs with low < high")
    low = positions - planes[:, 0] <= reach
    high = planes[:, 1] - positions <= reach
    return np.stack([low, high], axis=2)


def wall_reach(spec):
    """How far from its wall plane a centre may lie and still touch the wall: R (1 + tol) - R0.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> round(wall_reach(Specimen(cubic, 0.01)), 6)
    0.010001
    """
    return spec.R * (1 + spec.tol) - spec.config.R0


def specimen_wall_masks(spec):
    """The per-sphere wall masks (N, 3, 2) of a box specimen; all False for a periodic one.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> specimen_wall_masks(Specimen(cubic, 0.0)).sum(axis=(1, 2)).tolist()
    [3, 3, 3, 3, 3, 3, 3, 3]
    """
    if spec.config.periodic:
        return np.zeros((spec.config.n, 3, 2), dtype=bool)
    return wall_masks(spec.config.positions, wall_planes(spec.config), wall_reach(spec))


def specimen_contacts(spec):
    """Sphere-sphere contacts of a specimen: pairs with centre distance <= 2R (1 + tol), overlaps allowed.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> len(specimen_contacts(Specimen(cubic, 0.0)))  # the 12 edges of the stack
    12
    """
    c = spec.config
    i, j, b = pairs_within(c.positions, c.L, c.periodic, 2 * spec.R * (1 + spec.tol))
    return Contacts(i=i, j=j, branch=b)


def rattlers(n, i, j, wall_contacts=None, z_min=Z_MIN):
    """Boolean mask of rattlers: spheres left with fewer than z_min contacts after repeated removal.

    A triangle 0-1-2 with a fourth sphere hanging from sphere 0: with z_min = 2 only sphere 3 rattles; with
    z_min = 3 removing it leaves the triangle short too.

    >>> rattlers(4, [0, 1, 2, 0], [1, 2, 0, 3], z_min=2).tolist()
    [False, False, False, True]
    >>> rattlers(4, [0, 1, 2, 0], [1, 2, 0, 3], z_min=3).tolist()
    [True, True, True, True]
    """
    if isinstance(z_min, bool) or not isinstance(z_min, numbers.Integral) or z_min < 1:
        raise ValueError(f"z_min = {z_min!r} must be an integer >= 1")
    i, j = np.asarray(i, int), np.asarray(j, int)
    walls = np.zeros(n, int) if wall_contacts is None else np.asarray(wall_contacts, int)
    out = np.zeros(n, dtype=bool)
    while True:
        live = ~(out[i] | out[j])
        z = np.bincount(i[live], minlength=n) + np.bincount(j[live], minlength=n) + walls
        new = (z < z_min) & ~out
        if not new.any():
            return out
        out |= new


def clusters(n, i, j, members):
    """Connected-cluster label of each sphere in ``members`` (others -1), and the cluster sizes, largest first.

    >>> labels, sizes = clusters(5, np.array([0, 1, 3]), np.array([1, 2, 4]), np.ones(5, bool))
    >>> labels.tolist(), sizes.tolist()
    ([0, 0, 0, 1, 1], [3, 2])
    """
    keep = members[i] & members[j]
    graph = coo_matrix((np.ones(keep.sum()), (i[keep], j[keep])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    labels = np.where(members, labels, -1)
    ids, sizes = np.unique(labels[members], return_counts=True)
    order = np.argsort(-sizes, kind="stable")
    relabel = {old: new for new, old in enumerate(ids[order])}
    return np.array([relabel.get(x, -1) for x in labels]), sizes[order]


def mechanical_network(spec):
    """The spheres of the mechanical network (non-rattlers of the largest cluster) and its contacts (mask).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> network, kept, contacts, rattler = mechanical_network(Specimen(cubic, 0.0))
    >>> int(network.sum()), int(kept.sum()), int(rattler.sum())
    (8, 12, 0)
    """
    c = specimen_contacts(spec)
    walls = specimen_wall_masks(spec).sum(axis=(1, 2))
    rattler = rattlers(spec.config.n, c.i, c.j, walls)
    labels, _ = clusters(spec.config.n, c.i, c.j, ~rattler)
    network = labels == 0
    return network, network[c.i] & network[c.j], c, rattler


def fabric(normals):
    """The fabric tensor <n n> of the contact normals (3 x 3); I/3 for an isotropic fabric.

    >>> fabric(np.eye(3)).round(6).tolist()
    [[0.333333, 0.0, 0.0], [0.0, 0.333333, 0.0], [0.0, 0.0, 0.333333]]
    """
    n = np.asarray(normals, dtype=float)
    if len(n) == 0:
        raise ValueError("the fabric of no contacts is undefined")
    return n.T @ n / len(n)


def fabric_anisotropy(normals):
    """Deviatoric norm |<n n> - I/3| and its expected value sqrt(2 / (3 N_c)) for N_c independent isotropic normals.

    >>> [round(x, 6) for x in fabric_anisotropy(np.eye(3))]  # isotropic, and sqrt(2/9)
    [0.0, 0.471405]
    """
    F = fabric(normals)
    return float(np.linalg.norm(F - np.eye(3) / 3)), math.sqrt(2 / (3 * len(normals)))


def contact_density_D3(n_contacts, volume, R):
    """beta D^3: contacts per unit volume times D^3, D = 2R (Eq. 20).

    >>> contact_density_D3(12, 8.0, 1.0)  # 12 contacts in a volume of 8 with D = 2
    12.0
    """
    return n_contacts / volume * (2 * R) ** 3


def characterise(spec):
    """The statistics of a specimen: phi, coordination, rattlers, clusters, beta D^3, fabric anisotropy.

    >>> row = characterise(specimen("box-3430-s1", 0.0))
    >>> row["n"], row["rattlers"], row["network_spheres"], round(row["z_network"], 6)
    (3430, 292, 3138, 5.24283)
    """
    cfg = spec.config
    check_no_overlap(cfg)
    network, net_contacts, c, rattler = mechanical_network(spec)
    masks = specimen_wall_masks(spec)
    z = np.bincount(c.i[net_contacts], minlength=cfg.n) + np.bincount(c.j[net_contacts], minlength=cfg.n)
    labels, sizes = clusters(cfg.n, c.i, c.j, ~rattler)
    n_net, nc_net = int(network.sum()), int(net_contacts.sum())
    if cfg.periodic:
        volume, core = cfg.L**3, np.ones(cfg.n, bool)
        core_volume = volume
    else:
        planes = wall_planes(cfg)
        volume = float(np.prod(planes[:, 1] - planes[:, 0]))
        D = 2 * spec.R
        core = np.all((cfg.positions - planes[:, 0] >= D) & (planes[:, 1] - cfg.positions >= D), axis=1)
        core_volume = float(np.prod(planes[:, 1] - planes[:, 0] - 2 * D))
    aniso, scatter = fabric_anisotropy(c.normals[net_contacts])
    return {
        "name": spec.name, "configuration": cfg.name, "n": cfg.n, "container": cfg.container, "seed": cfg.seed,
        "g": spec.g, "tol": spec.tol, "R": spec.R,
        "phi_jammed": cfg.packing_fraction, "phi_grown": cfg.packing_fraction * (1 + spec.g) ** 3,
        "contacts": len(c), "z_mean": 2 * len(c) / cfg.n,
        "wall_spheres": int(masks.any(axis=(1, 2)).sum()),
        "below_2": int((np.bincount(np.concatenate([c.i, c.j]), minlength=cfg.n) < 2).sum()),
        "rattlers": int(rattler.sum()), "clusters": int(len(sizes)), "set_aside": int((~rattler).sum() - n_net),
        "network_spheres": n_net, "network_contacts": nc_net, "z_network": 2 * nc_net / n_net,
        "beta_D3": contact_density_D3(nc_net, volume, spec.R),
        "beta_D3_core": float(contact_density_D3(0.5 * z[core & network].sum(), core_volume, spec.R)),
        "fabric_anisotropy": aniso, "fabric_scatter": scatter,
    }


# ------------------------------------------------------------------ what the solver needs


def to_atoms(spec):
    """The mechanical network of a specimen as ase Atoms (rattlers removed), with its walls in ``info``.

    info: kind='random', R, R0, g, tol, container, name, the wall planes (box),
    the per-sphere wall masks (N, 3, 2) under 'wall_masks', and the indices of
    the kept spheres in the configuration ('kept') and of the removed ones
    ('removed').

    >>> atoms = to_atoms(specimen("box-3430-s1", 0.0))
    >>> len(atoms), len(atoms.info["removed"])  # the rattlers are left out
    (3138, 292)
    """
    from ase import Atoms

    cfg = spec.config
    network, _, _, _ = mechanical_network(spec)
    kept = np.where(network)[0]
    atoms = Atoms("X" * len(kept), positions=cfg.positions[kept], cell=[cfg.L] * 3, pbc=cfg.periodic)
    atoms.info.update(kind="random", R=spec.R, R0=cfg.R0, g=spec.g, tol=spec.tol, container=cfg.container,
                      name=spec.name, kept=kept, removed=np.where(~network)[0])
    if not cfg.periodic:
        atoms.info["wall_planes"] = wall_planes(cfg)
        atoms.info["wall_masks"] = specimen_wall_masks(spec)[kept]
    return atoms


def atoms_wall_masks(atoms):
    """The wall masks (N, 3, 2) of random-specimen atoms, as ``lattice.face_masks`` gives them for a lattice.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> atoms_wall_masks(to_atoms(Specimen(cubic, 0.0))).shape
    (8, 3, 2)
    """
    if "wall_masks" not in atoms.info:
        raise ValueError(f"atoms {atoms.info.get('name', '')!r} carry no wall masks (a periodic specimen has no walls)")
    masks = np.asarray(atoms.info["wall_masks"], dtype=bool)
    if masks.shape != (len(atoms), 3, 2):
        raise ValueError(f"wall masks have shape {masks.shape}, expected ({len(atoms)}, 3, 2)")
    return masks


def atoms_contacts(atoms):
    """Contacts of random-specimen atoms: centre distance <= 2R (1 + tol), overlaps allowed (as specimen_contacts).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> len(atoms_contacts(to_atoms(Specimen(cubic, 0.0))))
    12
    """
    R, tol = float(atoms.info["R"]), float(atoms.info["tol"])
    i, j, b = pairs_within(atoms.positions, atoms.cell[0, 0], bool(atoms.pbc.all()), 2 * R * (1 + tol))
    return Contacts(i=i, j=j, branch=b)


def boundary_spheres(atoms):
    """Indices of the spheres on each wall: {('x', 'low'): array, ..., ('z', 'high'): array}.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> boundary_spheres(to_atoms(Specimen(cubic, 0.0)))["x", "low"].tolist()
    [0, 1, 2, 3]
    """
    masks = atoms_wall_masks(atoms)
    return {(axis, side): np.where(masks[:, k, s])[0] for k, axis in enumerate("xyz") for s, side in enumerate(("low", "high"))}


# ------------------------------------------------------------------ the stored specimens


def stored_specimens(index_file=INDEX_FILE):
    """The recorded statistics of every stored specimen (list of dicts, from specimens.json).

    >>> rows = stored_specimens()
    >>> len(rows), rows[0]["name"]
    (56, 'box-3430-s1-g0')
    """
    return json.loads(Path(index_file).read_text())["specimens"]


def write_index(index_file=INDEX_FILE):
    """Recompute the statistics of every stored configuration at every growth and write specimens.json.

    Skipped as a doctest: it characterises all seven stored configurations at eight growths (seconds).

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:  # doctest: +SKIP
    ...     len(write_index(Path(folder) / "specimens.json"))
    56
    """
    rows = []
    for name in _progress(list(CONFIGURATIONS), "statistics"):
        load_configuration.cache_clear()
        for g in GROWTHS:
            rows.append(characterise(specimen(name, g)))
    protocol = ("radii scaled by 1 + g about fixed centres; contact: centre distance <= 2R(1 + tol); rattlers "
                f"(< {Z_MIN} sphere + wall contacts, repeated) and spheres outside the largest cluster removed")
    Path(index_file).write_text(json.dumps({"protocol": protocol, "growths": list(GROWTHS), "specimens": rows},
                                           indent=1) + "\n")
    return rows


def _progress(items, desc):
    """tqdm progress over items when run interactively, the plain items otherwise."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(items, desc=desc)
    return items


def rebuild(names=None):
    """Regenerate the stored configurations (all, or the named ones) and the statistics index.

    Skipped as a doctest: it regenerates the stored configurations (minutes) and rewrites their files.

    >>> len(rebuild())  # doctest: +SKIP
    56
    """
    for name in _progress(list(names or CONFIGURATIONS), "packing"):
        n, container, seed = CONFIGURATIONS[name]
        start = time.process_time()
        config = check_no_overlap(generate(n, container, seed, name=name))
        save_configuration(config)
        print(f"{name}: phi = {config.packing_fraction:.4f}, {time.process_time() - start:.0f} s CPU", file=sys.stderr)
    load_configuration.cache_clear()
    if all((SPECIMEN_DIR / f"{name}.npz").exists() for name in CONFIGURATIONS):
        return write_index()
    return None


def main(argv=None):
    """``python -m derivations.packing``: with no option it prints its help and writes nothing.

    >>> main([])  # doctest: +ELLIPSIS
    usage: python -m derivations.packing [-h] ...
    0
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.packing", description=__doc__.splitlines()[0])
    parser.add_argument("--rebuild", action="store_true", help="regenerate every stored configuration and the index")
    parser.add_argument("--only", nargs="*", help="with --rebuild: only these configurations")
    parser.add_argument("--statistics", action="store_true", help="recompute specimens.json from the stored files")
    args = parser.parse_args(argv)
    if args.rebuild:
        rebuild(args.only)
    elif args.statistics:
        write_index()
    else:
        parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
