"""Specimens: a configuration grown by 1 + g, its contacts, walls, rattlers, clusters, fabric, and its ase Atoms.

>>> Z_MIN
4
"""
import math
import numbers
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from .. import validate
from ..contacts import Contacts
from .configurations import Configuration, check_growth, check_tolerance, load_configuration

__all__ = ["CONTACT_TOLERANCE", "OVERLAP_TOLERANCE", "Z_MIN", "Specimen", "specimen", "pairs_within",
           "overlaps", "check_no_overlap", "wall_planes", "wall_masks", "wall_reach", "specimen_wall_masks",
           "specimen_contacts", "rattlers", "clusters", "mechanical_network", "fabric", "fabric_anisotropy",
           "contact_density_D3", "characterise", "to_atoms", "atoms_wall_masks", "atoms_contacts",
           "boundary_spheres"]

#: Relative contact tolerance: a contact is a centre distance <= 2R (1 + tol).
CONTACT_TOLERANCE = 1e-6


#: Relative overlap tolerance of a jammed configuration: centre distance < 2 R0 (1 - tol) is an error.
OVERLAP_TOLERANCE = 1e-6


#: Fewest contacts (sphere + wall) a sphere of the mechanical network keeps (d + 1 in 3-D).
Z_MIN = 4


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

    def __post_init__(self):
        if not isinstance(self.config, Configuration):
            raise ValueError(f"Specimen config = {self.config!r} must be a packing.Configuration "
                             "(e.g. load_configuration('box-3430-s1'))")
        check_growth(self.g)
        check_tolerance(self.tol)

    @property
    def name(self):
        return f"{self.config.name}-g{self.g:g}"

    @property
    def R(self):
        """The grown radius R = R0 (1 + g)."""
        return self.config.R0 * (1 + self.g)


def specimen(name, g, *, tol=CONTACT_TOLERANCE):
    """The stored configuration ``name`` brought to radius growth g.

    >>> specimen("box-3430-s1", 0.01).name
    'box-3430-s1-g0.01'
    """
    return Specimen(load_configuration(name), check_growth(g), check_tolerance(tol))


def _check_spec(spec, what):
    if not isinstance(spec, Specimen):
        raise ValueError(f"{what} takes a packing.Specimen (e.g. specimen('box-3430-s1', 0.02)), "
                         f"not {type(spec).__name__}")
    return spec


def _check_config(config, what):
    if not isinstance(config, Configuration):
        raise ValueError(f"{what} takes a packing.Configuration (e.g. load_configuration('box-3430-s1')), "
                         f"not {type(config).__name__}")
    return config


def _check_random_atoms(atoms, what):
    from ase import Atoms

    if not isinstance(atoms, Atoms) or atoms.info.get("kind") != "random":
        kind = atoms.info.get("kind") if isinstance(atoms, Atoms) else type(atoms).__name__
        raise ValueError(f"{what} takes the atoms of a random specimen (packing.to_atoms, info kind='random'), "
                         f"not {kind!r}: for a lattice cell use lattice.face_masks and contacts.find_contacts")
    return atoms


def pairs_within(positions, L, periodic, cutoff):
    """Pairs (i < j) with centre distance <= cutoff and the branch vectors i -> j (minimum image if periodic).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> i, j, branch = pairs_within(cubic.positions, 4.0, False, 2.0 * (1 + 1e-6))
    >>> len(i), (int(i[0]), int(j[0])), branch[0].tolist()
    (12, (0, 1), [0.0, 0.0, 2.0])
    """
    positions = validate.finite_array(positions, "positions", shape=(None, 3))
    L = validate.real(L, "box edge L", low=0, low_open=True)
    if not isinstance(periodic, (bool, np.bool_)):
        raise ValueError(f"periodic = {periodic!r} must be True or False")
    cutoff = validate.real(cutoff, "cutoff", low=0, low_open=True)
    if periodic and not cutoff < L / 2:
        raise ValueError(f"cutoff = {cutoff!r} must be below half the periodic cell, L/2 = {L / 2:g}: the minimum "
                         "image would miss pairs")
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


def overlaps(positions, L, periodic, R, *, tol=OVERLAP_TOLERANCE):
    """Pairs whose centre distance is below 2R (1 - tol): overlaps beyond tolerance, (i, j, distance).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> len(overlaps(cubic.positions, 4.0, False, 1.0)[0]), len(overlaps(cubic.positions, 4.0, False, 1.01)[0])
    (0, 12)
    """
    R = validate.real(R, "radius R", low=0, low_open=True)
    tol = check_tolerance(tol)
    i, j, b = pairs_within(positions, L, periodic, 2 * R * (1 - tol))
    d = np.linalg.norm(b, axis=1)
    keep = d < 2 * R * (1 - tol)
    return i[keep], j[keep], d[keep]


def check_no_overlap(config, *, tol=OVERLAP_TOLERANCE):
    """Raise ValueError naming the worst pair if the jammed configuration overlaps beyond tol.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> check_no_overlap(cubic).name
    'sc-8'
    """
    _check_config(config, "check_no_overlap")
    tol = check_tolerance(tol)
    i, j, d = overlaps(config.positions, config.L, config.periodic, config.R0, tol=tol)
    if len(d):
        k = int(np.argmin(d))
        raise ValueError(f"{config.name}: {len(d)} overlaps beyond tolerance {tol:g}; worst spheres {i[k]} and {j[k]} "
                         f"overlap by {2 * config.R0 - d[k]:.6g}, at centre distance {d[k]:.9g} < 2R0 = {2 * config.R0:g}")
    return config


def wall_planes(config):
    """The wall planes through the centres of the outermost spheres, (3, 2): R0 and L - R0 on each axis (box only).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> wall_planes(cubic).tolist()
    [[1.0, 3.0], [1.0, 3.0], [1.0, 3.0]]
    """
    if _check_config(config, "wall_planes").periodic:
        raise ValueError(f"{config.name} is periodic: it has no walls")
    return np.array([[config.R0, config.L - config.R0]] * 3)


def wall_masks(positions, planes, reach):
    """Boolean (N, 3, 2): sphere s is on the low (0) or high (1) wall of axis k, within ``reach`` of its plane.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> masks = wall_masks(cubic.positions, wall_planes(cubic), 0.0)
    >>> masks.shape, int(masks.sum())  # every sphere of the stack is on three walls
    ((8, 3, 2), 24)
    """
    positions = validate.finite_array(positions, "positions", shape=(None, 3))
    planes = validate.finite_array(planes, "wall planes", shape=(3, 2))
    reach = validate.real(reach, "reach", low=0)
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
    _check_spec(spec, "wall_reach")
    return spec.R * (1 + spec.tol) - spec.config.R0


def specimen_wall_masks(spec):
    """The per-sphere wall masks (N, 3, 2) of a box specimen; all False for a periodic one.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> specimen_wall_masks(Specimen(cubic, 0.0)).sum(axis=(1, 2)).tolist()
    [3, 3, 3, 3, 3, 3, 3, 3]
    """
    if _check_spec(spec, "specimen_wall_masks").config.periodic:
        return np.zeros((spec.config.n, 3, 2), dtype=bool)
    return wall_masks(spec.config.positions, wall_planes(spec.config), wall_reach(spec))


def specimen_contacts(spec):
    """Sphere-sphere contacts of a specimen: pairs with centre distance <= 2R (1 + tol), overlaps allowed.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> len(specimen_contacts(Specimen(cubic, 0.0)))  # the 12 edges of the stack
    12
    """
    c = _check_spec(spec, "specimen_contacts").config
    i, j, b = pairs_within(c.positions, c.L, c.periodic, 2 * spec.R * (1 + spec.tol))
    return Contacts(i=i, j=j, branch=b)


def rattlers(n, i, j, *, wall_contacts=None, z_min=Z_MIN):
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
    n, i, j = _check_graph(n, i, j)
    if wall_contacts is None:
        walls = np.zeros(n, int)
    else:
        walls = validate.finite_array(wall_contacts, "wall_contacts", shape=(n,), fix="one count per sphere")
        if not np.all((walls >= 0) & (walls == np.round(walls))):
            raise ValueError(f"wall_contacts must be whole numbers >= 0; got {walls.tolist()[:5]}")
        walls = walls.astype(int)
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
    n, i, j = _check_graph(n, i, j)
    members = np.asarray(members)
    if members.dtype != bool or members.shape != (n,):
        raise ValueError(f"members must be a boolean mask of shape (n,) = ({n},); got {members.dtype} {members.shape}")
    keep = members[i] & members[j]
    graph = coo_matrix((np.ones(keep.sum()), (i[keep], j[keep])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    labels = np.where(members, labels, -1)
    ids, sizes = np.unique(labels[members], return_counts=True)
    order = np.argsort(-sizes, kind="stable")
    relabel = {old: new for new, old in enumerate(ids[order])}
    return np.array([relabel.get(x, -1) for x in labels]), sizes[order]


def _check_graph(n, i, j):
    """n >= 0 and the contact pairs i, j as int arrays of one length with entries in [0, n)."""
    n = validate.integer(n, "sphere count n", low=0)
    pairs = []
    for name, v in (("i", i), ("j", j)):
        a = np.asarray(v)
        if a.ndim != 1 or (a.size and a.dtype.kind not in "iu"):
            raise ValueError(f"contact indices {name} must be a 1-D array of integers; got {a.dtype} {a.shape}")
        a = a.astype(int)
        bad = np.flatnonzero((a < 0) | (a >= n))
        if bad.size:
            raise ValueError(f"contact index {name}[{bad[0]}] = {a[bad[0]]} is out of range: 0 <= {name} < n = {n}")
        pairs.append(a)
    if len(pairs[0]) != len(pairs[1]):
        raise ValueError(f"contact indices i and j must have one length; got {len(pairs[0])} and {len(pairs[1])}")
    return n, pairs[0], pairs[1]


def mechanical_network(spec):
    """The spheres of the mechanical network (non-rattlers of the largest cluster) and its contacts (mask).

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> network, kept, contacts, rattler = mechanical_network(Specimen(cubic, 0.0))
    >>> int(network.sum()), int(kept.sum()), int(rattler.sum())
    (8, 12, 0)
    """
    c = specimen_contacts(_check_spec(spec, "mechanical_network"))
    walls = specimen_wall_masks(spec).sum(axis=(1, 2))
    rattler = rattlers(spec.config.n, c.i, c.j, wall_contacts=walls)
    labels, _ = clusters(spec.config.n, c.i, c.j, ~rattler)
    network = labels == 0
    return network, network[c.i] & network[c.j], c, rattler


def fabric(normals):
    """The fabric tensor <n n> of the contact normals (3 x 3); I/3 for an isotropic fabric.

    >>> fabric(np.eye(3)).round(6).tolist()
    [[0.333333, 0.0, 0.0], [0.0, 0.333333, 0.0], [0.0, 0.0, 0.333333]]
    """
    n = validate.finite_array(normals, "contact normals", shape=(None, 3))
    if len(n) == 0:
        raise ValueError("the fabric of no contacts is undefined")
    length = np.linalg.norm(n, axis=1)
    bad = np.flatnonzero(~(np.abs(length - 1) <= 1e-9))
    if bad.size:
        raise ValueError(f"contact normal {bad[0]} = {n[bad[0]].tolist()} has length {length[bad[0]]:.12g}: "
                         "normals must be unit vectors")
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
    n_contacts = validate.real(n_contacts, "n_contacts", low=0)
    volume = validate.real(volume, "volume", low=0, low_open=True)
    R = validate.real(R, "radius R", low=0, low_open=True)
    return n_contacts / volume * (2 * R) ** 3


def characterise(spec):
    """The statistics of a specimen: phi, coordination, rattlers, clusters, beta D^3, fabric anisotropy.

    >>> row = characterise(specimen("box-3430-s1", 0.0))
    >>> row["n"], row["rattlers"], row["network_spheres"], round(row["z_network"], 6)
    (3430, 292, 3138, 5.24283)
    """
    cfg = _check_spec(spec, "characterise").config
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

    cfg = _check_spec(spec, "to_atoms").config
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
    _check_random_atoms(atoms, "atoms_wall_masks")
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
    _check_random_atoms(atoms, "atoms_contacts")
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
