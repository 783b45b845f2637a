"""Chapter 4, the SC cell in shear and its mechanisms (Section 2.3, Eq. 8, Figs. 6 and 7).

The lone SC cell's top layer (y = 2R) is moved by Delta along x, every sphere translated with
the shear and free to rotate; contacts removed as infinitesimal gaps (``sc_gaps``) turn the
shear into a mechanism step by step. Each function is one step the chapter shows; ``CLAIMS``
(registered at the bottom) maps each claim id to the call that computes its value.
"""
from functools import lru_cache

import sympy

from .. import cells, lattice, response
from ..symbols import Delta, R, delta_t
from .ch02_fcc_rotation import cell_moduli
from .ch03_bcc_rotation import bcc_moduli
from .registry import Claims

__all__ = ["CLAIMS", "SC_CASES", "XI_CELLS", "sc_index", "sc_gaps", "sc_shear", "sc_strain", "sc_turns", "sc_slides",
           "sc_delta_t", "sc_Delta_of_delta_t", "sc_top_force", "sc_shear_stress", "sc_C3", "sc_moduli", "sc_xi",
           "sc_eq8", "sc_C1_checks", "sc_C1_unchanged", "cell_xis", "xi_range", "xi0_cells", "isotropy_defect",
           "xi0_not_isotropic"]

CLAIMS = Claims()

#: The paper's three examples, {case: label}: every contact active, Fig. 6's one gap, Fig. 7's four gaps.
SC_CASES = {"all": "all active", "one gap": "one gap", "fig7": "Fig. 7"}

#: The cells whose xi ``cell_xis`` collects (Chapters 2-4).
XI_CELLS = ("FCC, lone", "FCC, material", "BCC", "SC shear")

_AXES = "xyz"


def sc_index():
    """{grid position (x, y, z) / R: sphere index} of the SC cell's eight spheres (a cube of edge 2R).

    >>> sc_index()[2, 2, 2]
    7
    """
    return {tuple(p): s for s, p in enumerate(lattice.grid_coordinates(lattice.cell("sc")).tolist())}


def sc_gaps(case):
    """The contacts a case removes: none ("all"), Fig. 6's front bottom pair ("one gap"), every contact with normal x ("fig7").

    >>> sc_gaps("one gap")
    ((0, 4),)
    """
    index = sc_index()
    if case == "all":
        return ()
    if case == "one gap":
        return ((index[0, 0, 0], index[2, 0, 0]),)
    if case == "fig7":
        return tuple((index[0, y, z], index[2, y, z]) for y in (0, 2) for z in (0, 2))
    raise ValueError(f"case = {case!r}: allowed are {', '.join(map(repr, SC_CASES))}")


def _pairs(gaps):
    return tuple((int(i), int(j)) for i, j in gaps)


@lru_cache(maxsize=None)
def _shear(gaps):
    return cells.shear("sc", element="lone", rotation="free", gaps=gaps, gamma=Delta / (2 * R), simple=True)


def sc_shear(*, gaps=()):
    """The lone SC cell with its top layer moved by Delta along x, rotations free, these contacts removed (cached).

    >>> sc_shear(gaps=sc_gaps("fig7")).mechanisms.count
    10
    """
    return _shear(_pairs(gaps))


def sc_strain():
    """The shear strain 2 eps_xy = (top layer's x displacement - bottom's) / 2R.

    >>> sc_strain()
    Delta/(2*R)
    """
    solution, index = sc_shear(), sc_index()
    return (solution.translation(index[0, 2, 0])[0] - solution.translation(index[0, 0, 0])[0]) / (2 * R)


def sc_turns(*, gaps=()):
    """{sphere: R theta}, each sphere's clockwise rotation (theta = -theta_z) at its edge.

    >>> sc_turns()[0]
    Delta/4
    """
    solution = sc_shear(gaps=gaps)
    return {s: -solution.rotation(s)[2] for s in range(solution.network.n_spheres)}


def sc_slides(*, gaps=(), normal="y"):
    """{contact: tangential relative displacement (3-vector)} of the active contacts whose normal is along ``normal``.

    >>> [v[0] for v in sc_slides(normal="y").values()]
    [Delta/2, Delta/2, Delta/2, Delta/2]
    """
    if normal not in _AXES:
        raise ValueError(f"normal = {normal!r}: allowed are 'x', 'y', 'z'")
    solution = sc_shear(gaps=gaps)
    direction = solution.network.grid()[0]
    k = _AXES.index(normal)
    return {c: solution.tangential_displacement(c) for c in range(len(solution.network.contacts)) if direction[c][k] != 0}


def sc_delta_t():
    """The slide delta_t of the contacts across the shear plane and the one rotation theta of every sphere: (delta_t, {"theta": ...}).

    >>> sc_delta_t()
    (Delta/2, {'theta': Delta/(4*R)})
    """
    slides = {v[0] for v in sc_slides(normal="y").values()}
    turns = set(sc_turns().values())
    if len(slides) != 1 or len(turns) != 1:
        raise ValueError(f"the SC shear is not uniform: slides {slides}, rotations {turns}")
    return slides.pop(), {"theta": turns.pop() / R}


def sc_Delta_of_delta_t():
    """Delta in terms of delta_t, from each sphere's moment balance (all contacts active): Delta = 2 delta_t.

    >>> sc_Delta_of_delta_t()
    2*delta_t
    """
    return sympy.solve(sympy.Eq(delta_t, sc_delta_t()[0]), Delta)[0]


def sc_top_force(*, gaps=()):
    """The x force the top layer's spheres carry (the sum of their x reactions).

    >>> sc_top_force()
    2*Delta*K_t
    """
    solution = sc_shear(gaps=gaps)
    top = [s for p, s in sc_index().items() if p[1] == 2]
    return sympy.factor(sum(solution.reactions[6 * s] for s in top))


def sc_shear_stress(*, gaps=(), in_delta_t=False):
    """sigma_xy = top force / (4R)^2, in Delta (or, ``in_delta_t``, in the all-active slide delta_t = Delta / 2).

    >>> sc_shear_stress(in_delta_t=True)
    K_t*delta_t/(4*R**2)
    """
    sigma = sympy.factor(sc_top_force(gaps=gaps) / (4 * R) ** 2)
    return sympy.factor(sigma.subs(Delta, sc_Delta_of_delta_t())) if in_delta_t else sigma


def sc_C3(*, gaps=()):
    """The shear modulus C3 = sigma_xy / (2 eps_xy) of the simple shear, rotations free.

    >>> sc_C3(gaps=sc_gaps("one gap"))
    K_t/(8*R)
    """
    return sympy.factor(sc_shear_stress(gaps=gaps) / (Delta / (2 * R)))


def sc_moduli(*, rotation="free", gaps=(), axis=0):
    """The SC material element's C1, C2 (compressed along ``axis``) and C3 (pure-shear energy), these contacts removed.

    >>> sc_moduli(rotation="prohibited")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_t/(4*R)}
    """
    if not gaps and axis == 0:
        return dict(cell_moduli("sc", "material", rotation))
    return cells.cubic_moduli("sc", element="material", rotation=rotation, gaps=_pairs(gaps), axis=axis)


def sc_xi(*, gaps=(), route="simple shear"):
    """xi of Eq. (8): C3 of the cell over K_t / (4R), the pure shear's with rotation prohibited.

    ``route``: "simple shear" (C3 of ``sc_C3``, the top layer's force) or "pure shear"
    (C3 of the pure-shear energy of the material element, ``sc_moduli``): two loadings.

    >>> sc_xi(gaps=sc_gaps("one gap")), sc_xi(gaps=sc_gaps("one gap"), route="pure shear")
    (1/2, 1/2)
    """
    if route == "simple shear":
        C3 = sc_C3(gaps=gaps)
    elif route == "pure shear":
        C3 = sc_moduli(rotation="free", gaps=gaps)["C3"]
    else:
        raise ValueError(f"route = {route!r}: allowed are 'simple shear' and 'pure shear'")
    return response.xi(C3, sc_moduli(rotation="prohibited")["C3"])


def sc_eq8(*, gaps):
    """C3 of the simple shear with these gaps and the xi at which it is compared with Eq. (8): (C3, {"xi": ...}).

    xi comes from the other loading, the pure-shear energy of the material element (``sc_xi(route="pure
    shear")``): read off the simple shear's own C3 it would agree by construction.

    >>> sc_eq8(gaps=sc_gaps("fig7"))
    (0, {'xi': 0})
    """
    return sc_C3(gaps=gaps), {"xi": sc_xi(gaps=gaps, route="pure shear")}


@lru_cache(maxsize=None)
def _uniaxial(gaps, axis):
    return cells.uniaxial("sc", element="material", rotation="free", gaps=gaps, axis=axis)


def sc_C1_checks(*, gaps):
    """Why the gaps leave C1 alone: {"unchanged along y and z": ..., "gaps close along x": ...} (compression).

    Along y and z the wall force is the same with and without the gaps; along x each removed
    pair's normal relative displacement is negative (the infinitesimal gap closes).

    >>> sc_C1_checks(gaps=sc_gaps("fig7"))
    {'unchanged along y and z': True, 'gaps close along x': True}
    """
    gaps = _pairs(gaps)
    same = all(response.wall_forces(_uniaxial(gaps, axis))[axis] == response.wall_forces(_uniaxial((), axis))[axis]
               for axis in (1, 2))
    compressed = _uniaxial((), 0)
    closing = all(compressed.translation(j)[0] - compressed.translation(i)[0] < 0 for i, j in gaps)
    return {"unchanged along y and z": same, "gaps close along x": closing}


def sc_C1_unchanged(*, gaps):
    """Whether these gaps leave C1 unchanged under compression (both of ``sc_C1_checks``).

    >>> sc_C1_unchanged(gaps=sc_gaps("one gap"))
    True
    """
    return all(sc_C1_checks(gaps=gaps).values())


@lru_cache(maxsize=None)
def _cell_xis(which):
    out = {}
    for group in which:
        if group == "SC shear":
            out.update({(f"SC shear, {label}", "C3"): sc_xi(gaps=sc_gaps(case)) for case, label in SC_CASES.items()})
        else:
            kind, _, element = group.partition(", ")
            out.update({(group, name): value
                        for name, value in cells.xi_per_modulus(kind.lower(), element=element or "material").items()})
    return out


def cell_xis(*, which=XI_CELLS):
    """{(cell, modulus): xi} of the cells of Chapters 2-4: the FCC and BCC cells' C1, C2, C3 and the SC shear's C3.

    >>> cell_xis(which=["SC shear"])
    {('SC shear, all active', 'C3'): 1, ('SC shear, one gap', 'C3'): 1/2, ('SC shear, Fig. 7', 'C3'): 0}
    """
    unknown = [group for group in which if group not in XI_CELLS]
    if unknown:
        raise ValueError(f"which = {unknown!r}: allowed are {', '.join(map(repr, XI_CELLS))}")
    return dict(_cell_xis(tuple(which)))


def xi_range(*, which=XI_CELLS):
    """Whether every xi of these cells lies in [0, 1].

    >>> xi_range(which=["SC shear"])
    True
    """
    return all(0 <= value <= 1 for value in cell_xis(which=which).values())


def xi0_cells():
    """{cell: C1, C2, C3} of the two xi = 0 cells: the Fig. 7 SC cell (C1 measured along y) and the lone BCC cell, rotation free.

    >>> xi0_cells()["SC, Fig. 7"]["C3"]
    0
    """
    return {"SC, Fig. 7": sc_moduli(gaps=sc_gaps("fig7"), axis=1), "BCC, rotation free": bcc_moduli(rotation="free")}


def isotropy_defect(moduli):
    """C3 - (C1 - C2) / 2 of cubic moduli: zero for an isotropic material.

    >>> isotropy_defect(sc_moduli(rotation="prohibited"))  # isotropic only if K_t = K_n
    (-K_n + K_t)/(4*R)
    """
    return sympy.simplify(moduli["C3"] - (moduli["C1"] - moduli["C2"]) / 2)


def xi0_not_isotropic():
    """Whether both xi = 0 cells violate C3 = (C1 - C2) / 2.

    >>> xi0_not_isotropic()
    True
    """
    return all(isotropy_defect(moduli) != 0 for moduli in xi0_cells().values())


CLAIMS.add("s23-sc-strain", sc_strain)
CLAIMS.add("s23-sc-delta-t", sc_delta_t)
CLAIMS.add("s23-sc-moment", sc_Delta_of_delta_t)
CLAIMS.add("s23-sc-stress-all", lambda: sc_shear_stress(in_delta_t=True))
CLAIMS.add("s23-sc-stress-gap", lambda: sc_shear_stress(gaps=sc_gaps("one gap"), in_delta_t=True))
CLAIMS.add("s23-sc-C3-all", lambda: sc_C3())
CLAIMS.add("s23-sc-C3-gap", lambda: sc_C3(gaps=sc_gaps("one gap")))
CLAIMS.add("fig7-sc-C3", lambda: sc_C3(gaps=sc_gaps("fig7")))
CLAIMS.add("eq8-sc-C3", lambda: sc_eq8(gaps=sc_gaps("one gap")))
CLAIMS.add("s23-sc-C1-unchanged", lambda: sc_C1_unchanged(gaps=sc_gaps("fig7")))
CLAIMS.add("s23-xi-range", xi_range)
CLAIMS.add("s3-xi0-not-isotropic", xi0_not_isotropic)
