"""The state of the packing a file holds, as a DEM user checks it: stress, pressure, coordination, overlaps, doubt.

- the stress of the law's contact forces, sigma = (1/V) sum_c f_c (x) l_c
  (f_c the force on sphere i, l_c from i to j; tension positive), and the
  pressure p = -tr(sigma) / 3 (compression positive, LAMMPS's virial pressure);
- the contacts: within the contact tolerance, given stiffness by the law,
  without it (no overlap under an overlap law: removed), with a gap inside the
  tolerance (springs under the linear law, never under an overlap law);
- the coordination z = 2 C / N over all spheres and over the spheres left
  when the rattlers are removed;
- the overlaps delta = R_i + R_j - d: mean and largest, and relative to R*;
- the doubt band: when the file's coordinates are coarser than the contact
  tolerance (a LAMMPS dump keeps 6 digits), the pairs whose distance lies
  within the coordinates' rounding of the contact criterion, which the file
  cannot tell in or out.

>>> from derivations import lattice
>>> from derivations.packing_moduli import PeriodicCell
>>> s = packing_state(PeriodicCell(lattice.unit_cell("fcc")))
>>> s.coordination, s.pressure, s.contacts_with_gap
(12.0, 0.0, 0)
"""
from dataclasses import asdict, dataclass

import numpy as np

from .. import spheres

__all__ = ["PackingState", "doubt_band", "packing_state"]


@dataclass(frozen=True)
class PackingState:
    """The state of a packing under its law (``packing_state``); lengths as in the file, forces in the law's units.

    >>> PackingState(2, 1, 1, 0, 0, 0, 1.0, 1.0, {}, None, None, 8.0, 0.0, 0).coordination
    1.0
    """

    spheres: int
    contacts: int  # pairs within the contact tolerance
    active_contacts: int  # given stiffness by the law
    contacts_without_stiffness: int  # removed by the law
    contacts_with_gap: int  # d > R_i + R_j inside the tolerance: springs under the linear law, removed by others
    rattlers: int
    coordination: float  # 2 C / N, all spheres, the active contacts
    coordination_without_rattlers: float
    overlap: dict  # mean, max, mean_relative, max_relative (delta / R*) of the active contacts
    stress: list  # 3 x 3, tension positive; None without forces
    pressure: float  # compression positive
    volume: float
    coordinate_precision: float
    doubt_band: int  # pairs the file's precision cannot place in or out (None: precision finer than the tolerance)

    def as_dict(self):
        return asdict(self)


def doubt_band(packing, *, overlap_law):
    """(pairs, band): how many pairs lie within ``band`` (the largest change of a centre distance that the file's
    coordinate rounding allows, 2 sqrt(3) times its precision) of the contact criterion: d = (R_i + R_j)(1 + tol)
    for the linear law, d = R_i + R_j for an overlap law. (None, band) when the rounding is finer than the tolerance,
    or when every pair the tolerance counts as a contact touches exactly, d = R_i + R_j to 1e-12 (a crystal written
    with few digits: rounded coordinates would not touch exactly).

    >>> from derivations import lattice
    >>> doubt_band(lattice.cell("sc"), overlap_law=False)
    (None, 0.0)
    """
    precision = float(packing.meta.get("coordinate_precision", 0.0))
    band = 2 * 3**0.5 * precision
    if not band > packing.tol * float(packing.radii.min()):
        return None, band
    i, j, branch = spheres.neighbour_pairs(packing.positions, packing.radii * (1 + packing.tol) + band,
                                           cell=packing.cell, periodic=packing.periodic)
    reach = packing.radii[i] + packing.radii[j]
    d = np.linalg.norm(branch, axis=1)
    touching = d <= reach * (1 + packing.tol)
    if touching.any() and np.all(np.abs(d[touching] - reach[touching]) <= 1e-12 * reach[touching]):
        return None, band  # every contact touches exactly as written (a crystal): the digits hide no rounding
    threshold = reach if overlap_law else reach * (1 + packing.tol)
    return int((np.abs(d - threshold) <= band).sum()), band


def packing_state(problems):
    """The ``PackingState`` of a packing's ``PackingProblems`` (its law, its network before and after the rattlers).

    >>> from derivations import lattice
    >>> from derivations.packing_moduli import BetweenWalls
    >>> s = packing_state(BetweenWalls(lattice.cell("bcc")))
    >>> s.spheres, s.active_contacts, s.rattlers, s.overlap["max"]
    (9, 8, 0, 0.0)
    """
    packing, whole, kept = problems.packing, problems.whole, problems.network
    c = whole.contacts
    n = len(packing)
    gaps = int((packing.radii[packing.contacts.i] + packing.radii[packing.contacts.j] < packing.contacts.lengths).sum())
    delta = whole.overlaps
    r = packing.radii
    r_star = r[c.i] * r[c.j] / (r[c.i] + r[c.j])
    pos = np.clip(delta, 0.0, None)
    overlap = {"mean": float(pos.mean()) if len(pos) else 0.0, "max": float(pos.max()) if len(pos) else 0.0,
               "mean_relative": float((pos / r_star).mean()) if len(pos) else 0.0,
               "max_relative": float((pos / r_star).max()) if len(pos) else 0.0}
    stress, pressure = None, None
    if whole.f_n is not None:
        sigma = -np.einsum("m,mi,mj->ij", whole.weights * whole.f_n, c.normals, c.branch) / packing.volume
        sigma = (sigma + sigma.T) / 2
        stress, pressure = sigma.tolist(), float(-np.trace(sigma) / 3) + 0.0
    doubt, _ = doubt_band(packing, overlap_law=not getattr(problems.law.normal if hasattr(problems.law, "normal")
                                                             else problems.law, "springs_at_gaps", False))
    solved = len(kept.packing)
    return PackingState(
        spheres=n, contacts=len(packing.contacts), active_contacts=len(whole),
        contacts_without_stiffness=problems.removed_by_law, contacts_with_gap=gaps,
        rattlers=int(len(problems.pruned.removed)), coordination=2 * len(whole) / n,
        coordination_without_rattlers=2 * len(kept) / solved if solved else 0.0, overlap=overlap, stress=stress,
        pressure=pressure, volume=float(packing.volume),
        coordinate_precision=float(packing.meta.get("coordinate_precision", 0.0)), doubt_band=doubt)
