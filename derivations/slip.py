"""Slip: how far the linear response of a random specimen holds before a contact slips or opens (Section 4).

The paper monitored friction work in its DEM runs and found none. A linear
response cannot slip, but it can say up to which load it may be trusted: the
initial contact forces K_n (2R - d) of the grown radii (the linear law's
preload, ``laws.Linear``: the compression the radius growth put in; they enter
only this check, not the stiffness: no geometric stiffness, and the grown
state is not brought to equilibrium) plus the increments of a solution must
stay inside Coulomb's cone.
"""
import math

import numpy as np

from . import contacts, laws, validate
from .loading import uniaxial_problems

__all__ = ["FRICTION", "contact_increments", "initial_normal_forces", "slip_check", "slip_free_displacement"]

#: The friction coefficient of the slip check (stated by the book, the high end of glass beads' 0.1-0.5; the
#: paper does not give its value). The DEM check of the lone cells (claims.ch08_dem) uses the low end, 0.1.
FRICTION = 0.5


def initial_normal_forces(specimen):
    """K_n (2R - d) of every contact (K_n = 1): the compression of the grown radii, zero for a touching pair.

    The normal forces of the book's linear law at the specimen's geometry (``laws.Linear``).

    >>> from derivations.spheres import packing
    >>> pair = packing([[0, 0, 0], [2.0, 0, 0], [0, 2.02, 0]], 1.01, periodic=False)
    >>> initial_normal_forces(pair).round(12)
    array([0.02, 0.  ])
    """
    return laws.Linear(1.0).normal(contacts.network(specimen))[1]


def contact_increments(solution):
    """(d_n, |d_t|) of every contact: the compressive normal and the tangential force per unit load of a solution.

    >>> from types import SimpleNamespace
    >>> normals = np.array([[0.0, 0.0, 1.0]])  # a force on sphere i: tangential 2, normal -1 (compressive)
    >>> solution = SimpleNamespace(contact_forces=lambda: np.array([[2.0, 0.0, -1.0]]),
    ...                            problem=SimpleNamespace(assembly=SimpleNamespace(normals=normals)))
    >>> contact_increments(solution)
    (array([1.]), array([2.]))
    """
    if not (callable(getattr(solution, "contact_forces", None)) and hasattr(solution, "problem")):
        raise ValueError(f"contact_increments takes a solution of a loading problem (problem.solve(alpha)), "
                         f"not {type(solution).__name__}")
    f = solution.contact_forces()
    n = solution.problem.assembly.normals
    fn = np.einsum("mi,mi->m", f, n)
    return -fn, np.linalg.norm(f - fn[:, None] * n, axis=1)


def slip_free_displacement(dn, dt, f0, *, friction=FRICTION):
    """The largest wall displacement delta for which no contact slips or opens, and how many contacts limit it.

    With the contact's initial compression f0 and its increments per unit
    delta, d_n (compressive) and |d_t|, a contact holds while
    delta |d_t| <= friction (f0 + delta d_n) (Coulomb); so
    delta* = min friction f0 / (|d_t| - friction d_n) over the contacts with
    |d_t| > friction d_n (infinite if there are none). A contact with f0 = 0
    (touching within the contact tolerance) among those makes delta* = 0.

    >>> slip_free_displacement([1.0], [2.0], [1.0], friction=0.5)  # 2 delta <= 0.5 (1 + delta)
    (0.3333333333333333, 1)
    >>> slip_free_displacement([1.0], [2.0], [1.0], friction=0.0)
    Traceback (most recent call last):
    ...
    ValueError: friction = 0.0 is out of range: it must be a finite number with 0 < friction (a Coulomb friction coefficient, e.g. 0.5)
    """
    validate.real(friction, "friction", low=0, low_open=True, fix="a Coulomb friction coefficient, e.g. 0.5")
    dn, dt, f0 = (validate.finite_array(v, name, shape=(None,)) for v, name in ((dn, "dn"), (dt, "dt"), (f0, "f0")))
    if not (dn.shape == dt.shape == f0.shape):
        raise ValueError(f"dn, dt and f0 must have one entry per contact each; got lengths {len(dn)}, {len(dt)}, {len(f0)}")
    if not len(dn):
        raise ValueError("dn, dt and f0 are empty: there are no contacts to slip")
    for values, name, what in ((dt, "dt", "tangential increment |d_t|"), (f0, "f0", "initial compression")):
        if not values.min() >= 0:
            k = int(np.argmin(values))
            raise ValueError(f"{name}[{k}] = {float(values[k])!r}: a {what} is >= 0")
    critical = dt > friction * dn
    if not critical.any():
        return math.inf, 0
    limits = friction * f0[critical] / (dt[critical] - friction * dn[critical])
    return float(limits.min()), int(critical.sum())


def slip_check(specimen, *, rotation="free", friction=FRICTION, alpha=1.0):
    """The slip check of one specimen under the z load: the strain up to which no compressed contact slips or opens.

    Also the number of touching contacts (f0 = 0, within the contact
    tolerance) and of those that would slip or open at once; with any of
    those, ``slip_free_strain`` is 0.

    >>> from derivations.loading import specimen_of
    >>> check = slip_check(specimen_of("box-3430-s1", 0.02))
    >>> f"{check['slip_free_strain']:.2e}", check["touching"]
    ('3.23e-05', 0)
    """
    validate.real(friction, "friction", low=0, low_open=True, fix="a Coulomb friction coefficient, e.g. 0.5")
    contacts.check_packing(specimen, "slip_check takes a random specimen (loading.specimen_of)")
    f0 = initial_normal_forces(specimen)
    problem = uniaxial_problems(specimen, rotation=rotation)[2]
    try:
        dn, dt = contact_increments(problem.solve(alpha))
    finally:
        problem.free_memory()
    loaded = f0 > 0
    slips_at_once = ~loaded & (dt > friction * dn)
    delta, critical = (slip_free_displacement(dn[loaded], dt[loaded], f0[loaded], friction=friction)
                       if loaded.any() else (math.inf, 0))  # every contact touching (g = 0): none compressed
    height = 1.0 if specimen.periodic else float(np.diff(specimen.walls.planes, axis=1).ravel()[2])
    return {"strain": delta / height, "critical": critical, "loaded": int(loaded.sum()),
            "touching": int((~loaded).sum()), "touching_slip": int(slips_at_once.sum()),
            "slip_free_strain": 0.0 if slips_at_once.any() else delta / height}
