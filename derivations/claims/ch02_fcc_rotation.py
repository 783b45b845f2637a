"""Chapter 2, the FCC cell with rotation (Section 2.1, Eq. 5, Appendix A).

The functions below compute the chapter's claims, Appendix A's steps included
(the tetrahedron's contributions by pair, the corner sphere's moment balance, the
totals); Chapter 2 shows them and the claims are registered at the bottom
(``CLAIMS``, gathered by ``derivations.claims``). ``fcc_gaps`` and ``cell_moduli``
serve Chapters 3 and 4 too.
"""
from functools import lru_cache

import sympy

from .. import cells, contacts, lattice, response
from ..symbols import D, K_n, K_t, R, alpha, delta11, theta2, theta3
from .registry import Claims

__all__ = ["CLAIMS", "fcc_strain", "fcc_face_area", "fcc_corner_partners", "fcc_corner_contacts", "fcc_gaps",
           "fcc_solution", "fcc_wall_forces", "fcc_xi", "fcc_rotating_spheres", "fcc_nu",
           "tetrahedron_spheres", "tetrahedron_displacements", "tetrahedron_contributions", "tetrahedron_contact_force",
           "corner_moments", "corner_rotation", "tetrahedron_totals", "tetrahedron_total_is_exact",
           "cell_moduli", "EQ5_READ_OFF", "eq5_modulus", "eq4star_nu"]

CLAIMS = Claims()

#: The wall forces by name, and their index in (F11, F22, F33).
_FORCES = {"F11": 0, "F22": 1, "F33": 2}
#: Appendix A's six contacts of the tetrahedron, (a, b) for the contact between spheres a and b.
_PAIRS = ((1, 2), (1, 3), (2, 3), (2, 4), (3, 4), (1, 4))
#: How many contacts of each type load each wall, Eqs. (A.14)-(A.16): {force: {pair: count}}.
_TOTALS = {"F11": {(1, 2): 2, (1, 3): 2, (2, 4): 4, (3, 4): 4},
           "F22": {(1, 2): 2, (2, 3): 2, (2, 4): 4, (3, 4): 4},
           "F33": {(1, 3): 2, (2, 3): 2, (2, 4): 4, (3, 4): 4}}


def _force_index(force):
    if force not in _FORCES:
        raise ValueError(f"force = {force!r}: allowed are 'F11', 'F22', 'F33'")
    return _FORCES[force]


# --- The cell and its walls (Section 2.1) ---------------------------------------------------------

def _fcc_edge_in_D():
    return lattice.lattice_constant("fcc", R=R).subs(R, D / 2)


def fcc_strain():
    """The strain eps11 = -delta11 / a of the FCC cell, with its edge a = sqrt(2) D (Section 2.1).

    >>> fcc_strain()
    -sqrt(2)*delta11/(2*D)
    """
    return -delta11 / _fcc_edge_in_D()


def fcc_face_area():
    """The area a^2 of a face of the FCC cell, in D (Section 2.1).

    >>> fcc_face_area()
    2*D**2
    """
    return sympy.expand(_fcc_edge_in_D() ** 2)


@lru_cache(maxsize=None)
def _lone_cell_contacts():
    crystal = lattice.cell("fcc")
    return [tuple(g) for g in crystal.grid.tolist()], contacts.find_contacts(crystal)


def _corners(grid):
    return [g for g in grid if set(g) <= {0, 2}]


def fcc_corner_partners(*, corner=(0, 0, 0)):
    """The grid points (in half cell edges) of the spheres the corner sphere at ``corner`` of the lone FCC cell touches.

    >>> fcc_corner_partners()
    ((0, 1, 1), (1, 0, 1), (1, 1, 0))
    """
    grid, found = _lone_cell_contacts()
    if tuple(corner) not in _corners(grid):
        raise ValueError(f"corner = {corner!r}: a corner of the cell in half cell edges is needed, e.g. (0, 0, 0)")
    s = grid.index(tuple(corner))
    return tuple(sorted(grid[int(j if i == s else i)] for i, j in zip(found.i, found.j) if s in (i, j)))


def fcc_corner_contacts():
    """How many spheres each corner sphere of the lone FCC cell touches (the same for all eight).

    >>> fcc_corner_contacts()
    3
    """
    grid, _ = _lone_cell_contacts()
    (count,) = {len(fcc_corner_partners(corner=c)) for c in _corners(grid)}
    return count


def fcc_gaps():
    """Gaps between the corner spheres and the face centres of the faces normal to x (Section 2.1).

    >>> len(fcc_gaps())
    8
    """
    crystal = lattice.cell("fcc")
    grid = crystal.grid.tolist()
    corners = {s for s, g in enumerate(grid) if set(g) <= {0, 2}}
    face_x = {s for s, g in enumerate(grid) if g[0] in (0, 2) and g[1] == g[2] == 1}
    found = contacts.find_contacts(crystal)
    return tuple((int(i), int(j)) for i, j in zip(found.i, found.j) if {int(i), int(j)} & corners and {int(i), int(j)} & face_x)


# --- The exact solves: wall forces, xi, rotations ---------------------------------------------------

@lru_cache(maxsize=None)
def _solve(element, rotation, gaps):
    return cells.uniaxial("fcc", element=element, rotation=rotation, gaps=fcc_gaps() if gaps else ())


def fcc_solution(*, element, rotation, gaps=False):
    """The exact solution of the FCC cell compressed by delta11 between frictionless walls (cached).

    ``element``: 'lone' or 'material'; ``rotation``: 'free' or 'prohibited';
    ``gaps``: True to open the eight gaps of ``fcc_gaps``.

    >>> len(fcc_solution(element="lone", rotation="prohibited").network.packing)
    14
    """
    if gaps not in (True, False):
        raise ValueError(f"gaps = {gaps!r}: allowed are True (the eight gaps of fcc_gaps open) and False")
    return _solve(element, rotation, bool(gaps))


def fcc_wall_forces(*, element, rotation, gaps=False):
    """(F11, F22, F33) of the FCC cell compressed by delta11, from its exact solution.

    >>> fcc_wall_forces(element="lone", rotation="prohibited")
    (-3*delta11*(K_n + K_t), -3*delta11*(K_n - K_t)/2, -3*delta11*(K_n - K_t)/2)
    """
    return response.wall_forces(fcc_solution(element=element, rotation=rotation, gaps=gaps))


def fcc_xi(*, element, rotation="free", gaps=False, read_off="F11"):
    """xi read off one wall force: the cell with this rotation (and gaps) against rotation prohibited, no gaps.

    >>> fcc_xi(element="lone", rotation="prohibited")
    1
    """
    k = _force_index(read_off)
    return response.xi(fcc_wall_forces(element=element, rotation=rotation, gaps=gaps)[k],
                       fcc_wall_forces(element=element, rotation="prohibited")[k])


def fcc_rotating_spheres(*, element, gaps=False):
    """The spheres of the FCC cell that rotate under uniaxial strain, rotation free.

    >>> len(fcc_rotating_spheres(element="lone"))
    8
    """
    return response.rotating_spheres(fcc_solution(element=element, rotation="free", gaps=gaps))


def fcc_nu(*, element, rotation, gaps=False):
    """Poisson's ratio nu = F22 / (F11 + F22) of the FCC cell, in alpha = K_t / K_n.

    >>> fcc_nu(element="lone", rotation="prohibited")
    (1 - alpha)/(alpha + 3)
    """
    forces = fcc_wall_forces(element=element, rotation=rotation, gaps=gaps)
    return sympy.cancel(response.poisson_ratio(forces).subs(K_t, alpha * K_n))


# --- Appendix A: the tetrahedron at a corner of the lone cell ---------------------------------------

def _lone_free():
    return fcc_solution(element="lone", rotation="free")


def tetrahedron_spheres():
    """Appendix A's four spheres of the lone cell: {1: face x, 2: face y, 3: face z, 4: the corner}, sphere indices.

    >>> sorted(tetrahedron_spheres())
    [1, 2, 3, 4]
    """
    return cells.tetrahedron(_lone_free())


def _unknown_rotations():
    # Sphere 4's rotations left unknown, R dtheta2 and R dtheta3; dtheta1 = 0 by symmetry (Appendix A).
    return {tetrahedron_spheres()[4]: sympy.Matrix([0, R * theta2, R * theta3])}


def tetrahedron_displacements():
    """The tetrahedron's displacements along e1 relative to sphere 2: the paper's frame, in which 2 and 3 stay fixed.

    >>> tetrahedron_displacements()
    {1: -delta11/2, 2: 0, 3: 0, 4: -delta11/2}
    """
    sol, T = _lone_free(), tetrahedron_spheres()
    return {k: sympy.simplify(sol.translation(T[k])[0] - sol.translation(T[2])[0]) for k in T}


@lru_cache(maxsize=None)
def _contributions():
    sol, T = _lone_free(), tetrahedron_spheres()
    return {(a, b): sympy.ImmutableMatrix([cells.face_force_contribution(sol, cells.contact_between(sol, T[a], T[b]), k,
                                                                         rotations=_unknown_rotations()) for k in range(3)])
            for a, b in _PAIRS}


@lru_cache(maxsize=None)
def _moment_balance():
    M = corner_moments()
    return sympy.solve([M[1], M[2]], [theta2, theta3], dict=True)[0]


def tetrahedron_contributions(*, balanced=False):
    """{(a, b): the column ((f_ab)_11, (f_ab)_22, (f_ab)_33)}, each contact's share of the wall forces, (A.1)-(A.13).

    Sphere 4's rotations R dtheta2, R dtheta3 stay unknown, Eqs. (A.1)-(A.11), or, with
    ``balanced``, take the values of its moment balance, Eqs. (A.12)-(A.13).

    >>> tetrahedron_contributions()[2, 3].T
    Matrix([[0, 0, 0]])
    """
    f = _contributions()
    if not balanced:
        return dict(f)
    balance = _moment_balance()
    return {pair: v.applyfunc(lambda x: sympy.expand(x.subs(balance))) for pair, v in f.items()}


def tetrahedron_contact_force(a, b):
    """The force of the contact between tetrahedron spheres a and b, sphere 4's rotations unknown.

    >>> tetrahedron_contact_force(2, 3).T
    Matrix([[0, 0, 0]])
    """
    sol, T = _lone_free(), tetrahedron_spheres()
    return sol.contact_force(cells.contact_between(sol, T[a], T[b]), _unknown_rotations())


def corner_moments(*, balanced=False):
    """The moment (over R) of sphere 4's contact forces, in its unknown rotations or, ``balanced``, at their balance.

    >>> corner_moments(balanced=True).T
    Matrix([[0, 0, 0]])
    """
    M = _lone_free().moment_on(tetrahedron_spheres()[4], _unknown_rotations())
    return M.applyfunc(lambda x: sympy.simplify(x.subs(_moment_balance()))) if balanced else M


def corner_rotation(*, by="moment balance"):
    """Sphere 4's (R dtheta1, R dtheta2, R dtheta3) by its 'moment balance' (dtheta1 = 0) or the 'exact solve'.

    >>> corner_rotation(by="moment balance")
    (0, -sqrt(2)*delta11/10, sqrt(2)*delta11/10)
    """
    if by == "moment balance":
        balance = _moment_balance()
        return (sympy.Integer(0), R * balance[theta2], R * balance[theta3])
    if by == "exact solve":
        return tuple(_lone_free().rotation(tetrahedron_spheres()[4]))
    raise ValueError(f"by = {by!r}: allowed are 'moment balance' (Appendix A) and 'exact solve' (the whole cell)")


def tetrahedron_totals():
    """(F11, F22, F33) summed from the balanced contributions, Eqs. (A.14)-(A.16).

    >>> sympy.factor(tetrahedron_totals()[0])
    -delta11*(15*K_n + 11*K_t)/5
    """
    f = tetrahedron_contributions(balanced=True)
    return tuple(sum((count * f[pair][k] for pair, count in _TOTALS[force].items()), sympy.Integer(0))
                 for force, k in _FORCES.items())


def tetrahedron_total_is_exact(*, force):
    """Whether Eq. (A.14), (A.15) or (A.16)'s sum equals that wall force of the whole cell's exact solve.

    >>> tetrahedron_total_is_exact(force="F11")
    True
    """
    k = _force_index(force)
    return sympy.simplify(tetrahedron_totals()[k] - fcc_wall_forces(element="lone", rotation="free")[k]) == 0


# --- Eq. (5) and Eq. (4)* ---------------------------------------------------------------------------

@lru_cache(maxsize=None)
def cell_moduli(kind, element, rotation):
    """The cell experiments' C1, C2, C3 (``cells.cubic_moduli``), cached.

    >>> cell_moduli("sc", "lone", "prohibited")
    {'C1': 2*K_n/R, 'C2': 0, 'C3': K_t/R}
    """
    return cells.cubic_moduli(kind, element=element, rotation=rotation)


#: The wall force each modulus of Eq. (5) reads its xi off: never the one it is computed from (C1 = F11 / ...,
#: C2 = F22 / ...), so that the check could fail: C1 at the xi of F22, C2 and C3 (a shear) at the xi of F11.
EQ5_READ_OFF = {"C1": "F22", "C2": "F11", "C3": "F11"}


def eq5_modulus(*, modulus, read_off=None):
    """(C, {"xi": xi}): the material element's C1, C2 or C3, rotation free, and the xi Eq. (5) is compared at.

    xi is read off the wall force ``read_off`` (default ``EQ5_READ_OFF[modulus]``, a force the
    modulus is not computed from: C1 read at its own F11's xi would agree by construction).

    >>> eq5_modulus(modulus="C1")
    (sqrt(2)*(5*K_n + 4*K_t)/(10*R), {'xi': 4/5})
    """
    if modulus not in ("C1", "C2", "C3"):
        raise ValueError(f"modulus = {modulus!r}: allowed are 'C1', 'C2', 'C3'")
    read_off = EQ5_READ_OFF[modulus] if read_off is None else read_off
    return cell_moduli("fcc", "material", "free")[modulus], {"xi": fcc_xi(element="material", read_off=read_off)}


def eq4star_nu():
    """(nu, {"alpha_star": xi alpha}): the lone cell's nu, rotation free, and the alpha* Eq. (4)* is compared at.

    >>> eq4star_nu()
    (-(11*alpha - 15)/(11*alpha + 45), {'alpha_star': 11*alpha/15})
    """
    return sympy.factor(fcc_nu(element="lone", rotation="free")), {"alpha_star": fcc_xi(element="lone") * alpha}


# --- The claims of Chapter 2: each id and the call that computes its value ---------------------------

CLAIMS.add("s21-fcc-strain", fcc_strain)
CLAIMS.add("s21-fcc-face-area", fcc_face_area)
CLAIMS.add("s21-fcc-corner-contacts", fcc_corner_contacts)
CLAIMS.add("s21-fcc-xi", lambda: fcc_xi(element="lone"))
CLAIMS.add("s21-fcc-xi-decimal", lambda: float(fcc_xi(element="lone")))
CLAIMS.add("appA-material-xi", lambda: fcc_xi(element="material"))
CLAIMS.add("s21-fcc-gap-xi", lambda: fcc_xi(element="lone", gaps=True))
CLAIMS.add("s21-fcc-gap-norot-xi", lambda: fcc_xi(element="lone", rotation="prohibited", gaps=True))
CLAIMS.add("appA-lone-F11-rot", lambda: fcc_wall_forces(element="lone", rotation="free")[0])
CLAIMS.add("appA-lone-F22-rot", lambda: fcc_wall_forces(element="lone", rotation="free")[1])
CLAIMS.add("appA-material-F11-rot", lambda: fcc_wall_forces(element="material", rotation="free")[0])
CLAIMS.add("appA-material-F22-rot", lambda: fcc_wall_forces(element="material", rotation="free")[1])
CLAIMS.add("s21-fcc-rot-F11", lambda: fcc_wall_forces(element="material", rotation="free")[0])
CLAIMS.add("s21-fcc-rot-F22", lambda: fcc_wall_forces(element="material", rotation="free")[1])
CLAIMS.add("s21-fcc-rot-corner-count", lambda: len(fcc_rotating_spheres(element="lone")))
CLAIMS.add("appA-disp", lambda: tetrahedron_displacements()[1])
CLAIMS.add("appA-eq-a1", lambda: tetrahedron_contributions()[1, 2][0])
CLAIMS.add("appA-eq-a2", lambda: tetrahedron_contributions()[1, 2][1])
CLAIMS.add("appA-eq-a3", lambda: tetrahedron_contributions()[1, 2][2])
CLAIMS.add("appA-eq-a4", lambda: tetrahedron_contributions()[2, 3].norm())
CLAIMS.add("appA-eq-a5", lambda: tetrahedron_contributions()[2, 4][0])
CLAIMS.add("appA-eq-a6", lambda: tetrahedron_contributions()[2, 4][1])
CLAIMS.add("appA-eq-a7", lambda: tetrahedron_contributions()[2, 4][2])
CLAIMS.add("appA-eq-a8", lambda: tetrahedron_contributions()[3, 4][0])
CLAIMS.add("appA-eq-a9", lambda: tetrahedron_contributions()[3, 4][1])
CLAIMS.add("appA-eq-a10", lambda: tetrahedron_contributions()[3, 4][2])
CLAIMS.add("appA-eq-a11", lambda: tetrahedron_contributions()[1, 4].norm())
CLAIMS.add("appA-moment-theta2", lambda: corner_rotation(by="moment balance")[1])
CLAIMS.add("appA-moment-theta3", lambda: corner_rotation(by="moment balance")[2])
CLAIMS.add("appA-dtheta1", lambda: corner_rotation(by="exact solve")[0])
CLAIMS.add("appA-eq-a12", lambda: tetrahedron_contributions(balanced=True)[2, 4][0])
CLAIMS.add("appA-eq-a13", lambda: tetrahedron_contributions(balanced=True)[2, 4][2])
CLAIMS.add("appA-eq-a14", lambda: tetrahedron_total_is_exact(force="F11"))
CLAIMS.add("appA-eq-a15", lambda: tetrahedron_total_is_exact(force="F22"))
CLAIMS.add("appA-eq-a16", lambda: tetrahedron_total_is_exact(force="F33"))
CLAIMS.add("eq5-fcc-C1", lambda: eq5_modulus(modulus="C1"))
CLAIMS.add("eq5-fcc-C2", lambda: eq5_modulus(modulus="C2"))
CLAIMS.add("eq5-fcc-C3", lambda: eq5_modulus(modulus="C3"))
CLAIMS.add("s21-eq4star", eq4star_nu)
