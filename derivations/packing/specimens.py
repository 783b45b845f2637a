"""Specimens: a configuration grown by 1 + g, its contacts, walls, rattlers and clusters, and its packing.

>>> specimen("box-3430-s1", 0.02).name
'box-3430-s1-g0.02'
"""
from dataclasses import dataclass

import numpy as np

from .. import spheres
from ..spheres import CONTACT_TOLERANCE, Contacts
from .configurations import Configuration, check_growth, check_tolerance
from .statistics import OVERLAP_TOLERANCE, clusters, contact_density_D3, fabric_anisotropy, overlaps, pairs_within, rattlers
from .storage import load_configuration

__all__ = ["CONTACT_TOLERANCE", "Specimen", "specimen", "check_no_overlap", "wall_planes", "wall_reach",
           "specimen_wall_masks", "specimen_contacts", "mechanical_network", "characterise", "specimen_packing",
           "boundary_spheres"]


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
    return spheres.wall_masks(spec.config.positions, wall_planes(spec.config), wall_reach(spec))


def specimen_contacts(spec):
    """Sphere-sphere contacts of a specimen: pairs with centre distance <= 2R (1 + tol), overlaps allowed.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> len(specimen_contacts(Specimen(cubic, 0.0)))  # the 12 edges of the stack
    12
    """
    c = _check_spec(spec, "specimen_contacts").config
    i, j, b = pairs_within(c.positions, c.L, c.periodic, 2 * spec.R * (1 + spec.tol))
    return Contacts(i=i, j=j, branch=b)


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


def specimen_packing(spec):
    """The mechanical network of a specimen as a ``spheres.Packing`` (rattlers removed), with its walls.

    The walls (box) are the planes through the centres of the jammed outermost
    spheres (``wall_planes``), a sphere on one when its centre is within
    ``wall_reach`` of it (``spheres.wall_masks``). ``meta``: the specimen's
    name, R0, g, container, and the indices of the kept spheres in the
    configuration ('kept') and of the removed ones ('removed').

    >>> p = specimen_packing(specimen("box-3430-s1", 0.0))
    >>> len(p), len(p.meta["removed"])  # the rattlers are left out
    (3138, 292)
    """
    cfg = _check_spec(spec, "specimen_packing").config
    network, _, _, _ = mechanical_network(spec)
    kept = np.where(network)[0]
    x = cfg.positions[kept]
    walls = None
    if not cfg.periodic:
        planes = wall_planes(cfg)
        walls = spheres.Walls(planes, spheres.wall_masks(x, planes, wall_reach(spec)))
    meta = {"specimen": spec.name, "R0": cfg.R0, "g": spec.g, "container": cfg.container, "kept": kept,
            "removed": np.where(~network)[0]}
    return spheres.packing(x, spec.R, cell=[cfg.L] * 3, periodic=cfg.periodic, walls=walls, tol=spec.tol,
                           name=spec.name, meta=meta)


def boundary_spheres(packing):
    """Indices of the spheres on each wall of a packing: {('x', 'low'): array, ..., ('z', 'high'): array}.

    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> boundary_spheres(specimen_packing(Specimen(cubic, 0.0)))["x", "low"].tolist()
    [0, 1, 2, 3]
    """
    if getattr(packing, "walls", None) is None:
        raise ValueError(f"{getattr(packing, 'name', packing)!r} has no walls (a periodic packing)")
    masks = packing.walls.masks
    return {(axis, side): np.where(masks[:, k, s])[0] for k, axis in enumerate("xyz") for s, side in enumerate(("low", "high"))}
