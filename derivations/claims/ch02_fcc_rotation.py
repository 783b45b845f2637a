"""Chapter 2, the FCC cell with rotation (Section 2.1, Eq. 5, Appendix A).

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
from functools import lru_cache

import sympy

from .. import cells, contacts, lattice, response
from ..symbols import D, K_n, K_t, R, alpha, theta2, theta3
from .registry import Claims

CLAIMS = Claims()


@CLAIMS.computes("s21-fcc-strain", "s21-fcc-face-area")
def fcc_cell_geometry(claim_id):
    """eps11 = -delta11 / a and the face area a^2, with the cell edge a in D."""
    from ..symbols import delta11

    a = lattice.lattice_constant("fcc", R).subs(R, D / 2)
    return -delta11 / a if claim_id == "s21-fcc-strain" else sympy.expand(a**2)


@CLAIMS.computes("s21-fcc-corner-contacts")
def fcc_corner_contacts(claim_id):
    """Contacts of a corner sphere of the lone FCC cell."""
    atoms = lattice.cell("fcc")
    z = contacts.coordination(atoms, contacts.find_contacts(atoms))
    corner = [s for s, g in enumerate(lattice.grid_coordinates(atoms).tolist()) if set(g) <= {0, 2}][0]
    return int(z[corner])


@lru_cache(maxsize=None)
def _fcc(element, rotation, with_gaps=False):
    return cells.uniaxial("fcc", element, rotation, fcc_gaps() if with_gaps else ())


def fcc_gaps():
    """Gaps between the corner spheres and the face centres of the faces normal to x (Section 2.1)."""
    atoms = lattice.cell("fcc")
    grid = lattice.grid_coordinates(atoms).tolist()
    corners = {s for s, g in enumerate(grid) if set(g) <= {0, 2}}
    face_x = {s for s, g in enumerate(grid) if g[0] in (0, 2) and g[1] == g[2] == 1}
    found = contacts.find_contacts(atoms)
    return tuple((int(i), int(j)) for i, j in zip(found.i, found.j) if {int(i), int(j)} & corners and {int(i), int(j)} & face_x)


@CLAIMS.computes("s21-fcc-xi", "s21-fcc-xi-decimal", "appA-material-xi", "s21-fcc-gap-xi", "s21-fcc-gap-norot-xi")
def fcc_xi(claim_id):
    """xi from F11, rotation free (or prohibited, with gaps) against rotation prohibited."""
    element = "material" if claim_id == "appA-material-xi" else "lone"
    rotation = "prohibited" if claim_id == "s21-fcc-gap-norot-xi" else "free"
    with_gaps = claim_id in ("s21-fcc-gap-xi", "s21-fcc-gap-norot-xi")
    value = response.xi(response.wall_forces(_fcc(element, rotation, with_gaps))[0],
                        response.wall_forces(_fcc(element, "prohibited"))[0])
    return float(value) if claim_id == "s21-fcc-xi-decimal" else value


_FCC_FORCES = {
    "appA-lone-F11-rot": ("lone", 0), "appA-lone-F22-rot": ("lone", 1),
    "appA-material-F11-rot": ("material", 0), "appA-material-F22-rot": ("material", 1),
    "s21-fcc-rot-F11": ("material", 0), "s21-fcc-rot-F22": ("material", 1),
}


@CLAIMS.computes(*_FCC_FORCES)
def fcc_rotation_forces(claim_id):
    """Wall forces of the FCC cell with rotation free."""
    element, axis = _FCC_FORCES[claim_id]
    return response.wall_forces(_fcc(element, "free"))[axis]


@CLAIMS.computes("s21-fcc-rot-corner-count")
def fcc_rotating_spheres(claim_id):
    """How many spheres of the lone FCC cell rotate under uniaxial strain."""
    return len(response.rotating_spheres(_fcc("lone", "free")))


def _tetrahedron_contributions():
    sol = _fcc("lone", "free")
    T = cells.tetrahedron(sol)
    unknown = {T[4]: sympy.Matrix([0, R * theta2, R * theta3])}
    f = {}
    for a, b in [(1, 2), (1, 3), (2, 3), (2, 4), (3, 4), (1, 4)]:
        c = cells.contact_between(sol, T[a], T[b])
        f[a, b] = [cells.face_force_contribution(sol, c, k, unknown) for k in range(3)]
    M = sol.moment_on(T[4], unknown)
    balance = sympy.solve([M[1], M[2]], [theta2, theta3], dict=True)[0]
    return sol, T, f, balance


_APPENDIX_A = {
    "appA-eq-a1": ((1, 2), 0), "appA-eq-a2": ((1, 2), 1), "appA-eq-a3": ((1, 2), 2),
    "appA-eq-a5": ((2, 4), 0), "appA-eq-a6": ((2, 4), 1), "appA-eq-a7": ((2, 4), 2),
    "appA-eq-a8": ((3, 4), 0), "appA-eq-a9": ((3, 4), 1), "appA-eq-a10": ((3, 4), 2),
}


@CLAIMS.computes(*_APPENDIX_A, "appA-eq-a4", "appA-eq-a11", "appA-eq-a12", "appA-eq-a13",
          "appA-moment-theta2", "appA-moment-theta3", "appA-dtheta1", "appA-disp",
          "appA-eq-a14", "appA-eq-a15", "appA-eq-a16")
def appendix_a(claim_id):
    """Appendix A's tetrahedron at the corner of the lone FCC cell: contributions, moment balance, totals."""
    sol, T, f, balance = _tetrahedron_contributions()
    if claim_id in _APPENDIX_A:
        pair, k = _APPENDIX_A[claim_id]
        return f[pair][k]
    if claim_id in ("appA-eq-a4", "appA-eq-a11"):
        return sympy.Matrix(f[(2, 3) if claim_id == "appA-eq-a4" else (1, 4)]).norm()
    if claim_id == "appA-disp":
        return sympy.simplify(sol.translation(T[1])[0] - sol.translation(T[2])[0])
    if claim_id == "appA-dtheta1":
        return sol.rotation(T[4])[0]
    if claim_id.startswith("appA-moment"):
        return R * balance[theta2 if claim_id.endswith("theta2") else theta3]
    solved = {k: [sympy.expand(x.subs(balance)) for x in v] for k, v in f.items()}
    if claim_id == "appA-eq-a12":
        return solved[2, 4][0]
    if claim_id == "appA-eq-a13":
        return solved[2, 4][2]
    k = {"appA-eq-a14": 0, "appA-eq-a15": 1, "appA-eq-a16": 2}[claim_id]
    other = {0: (1, 3), 1: (2, 3), 2: (2, 3)}[k]
    first = (1, 2) if k in (0, 1) else (1, 3)
    total = 2 * solved[first][k] + 2 * solved[other][k] + 4 * solved[2, 4][k] + 4 * solved[3, 4][k]
    return sympy.simplify(total - response.wall_forces(sol)[k]) == 0


@lru_cache(maxsize=None)
def cell_moduli(kind, element, rotation):
    """The cell experiments' C1, C2, C3 (``cells.cubic_moduli``), cached."""
    return cells.cubic_moduli(kind, element, rotation)


@CLAIMS.computes("eq5-fcc-C1", "eq5-fcc-C2", "eq5-fcc-C3")
def fcc_eq5(claim_id):
    """The material element's moduli with rotation free, compared at the xi read off F11."""
    xi_material = fcc_xi("appA-material-xi")
    return cell_moduli("fcc", "material", "free")[claim_id[-2:]], {"xi": xi_material}


@CLAIMS.computes("s21-eq4star")
def fcc_eq4star(claim_id):
    """nu = F22 / (F11 + F22) of the lone cell with rotation, compared at alpha* = (11/15) alpha."""
    nu = response.poisson_ratio(response.wall_forces(_fcc("lone", "free"))).subs(K_t, alpha * K_n)
    return sympy.factor(nu), {"alpha_star": fcc_xi("s21-fcc-xi") * alpha}
