"""The elementary-cell experiments of Sections 2.1-2.3 and Appendix A, solved exactly.

Each function builds the crystal cell, its contact network (lone cell: every
contact at full weight; material element: face contacts at half weight),
the boundary, and solves; the notebooks and the ledger call these.
"""
import sympy

from . import boundary, contacts, lattice, response, solve, validate
from .symbols import R, delta11

__all__ = ["ELEMENTS", "contact_between", "cubic_moduli", "face_force_contribution", "face_forces", "shear",
           "tetrahedron", "uniaxial", "xi_per_modulus"]

ELEMENTS = ("lone", "material")


def _check_element(element):
    if element not in ELEMENTS:
        raise ValueError(f"element = {element!r}: allowed are 'lone' (every contact at full weight) and 'material'")
    return element


def uniaxial(kind, *, element="lone", rotation="free", gaps=(), axis=0):
    """The cell compressed by delta11 along ``axis`` between frictionless walls, lateral walls fixed (Section 2.1).

    >>> uniaxial("bcc", rotation="prohibited").poisson_ratio()  # Eq. (6)
    (K_n - K_t)/(2*K_n + K_t)
    """
    _check_element(element)
    axis = boundary.check_axis(axis)
    crystal = lattice.cell(kind)
    displacement = [0, 0, 0]
    displacement[axis] = -delta11
    return solve.solve_exact(contacts.network(crystal, element=element, gaps=gaps),
                             boundary.walls(crystal, displacement, rotation=rotation))


def shear(kind, *, element="lone", rotation="free", gaps=(), gamma=sympy.Symbol("gamma"), simple=False, plane=(0, 1)):
    """The cell in shear gamma = 2 eps_ab (pure) or u_a = gamma x_b (simple), boundary spheres moved affinely.

    >>> from derivations import response
    >>> response.boundary_work(shear("sc"))
    4*K_t*R**2*gamma**2
    """
    _check_element(element)
    try:
        a, b = (boundary.check_axis(k) for k in plane)
    except (TypeError, ValueError):
        raise ValueError(f"plane = {plane!r}: two different axes (a, b), e.g. (0, 1) for the x-y plane") from None
    if a == b:
        raise ValueError(f"plane = {plane!r}: a shear needs two different axes (a, b), e.g. (0, 1)")
    if not isinstance(gamma, sympy.Basic) or gamma.is_number:
        validate.real(gamma, "gamma", fix="a finite shear, or a sympy symbol")
    step = lattice.grid_step(kind, R=R)
    H = [[0] * 3 for _ in range(3)]
    if simple:
        H[a][b] = gamma * step
    else:
        H[a][b] = H[b][a] = gamma * step / 2
    crystal = lattice.cell(kind)
    return solve.solve_exact(contacts.network(crystal, element=element, gaps=gaps),
                             boundary.affine(crystal, H, rotation=rotation))


def face_forces(kind, *, element="lone", rotation="free", gaps=(), axis=0):
    """(F11, F22, F33) of the cell under uniaxial compression delta11 along ``axis`` (x by default).

    >>> face_forces("bcc")
    (-2*K_n*delta11/3, -2*K_n*delta11/3, -2*K_n*delta11/3)
    """
    return response.wall_forces(uniaxial(kind, element=element, rotation=rotation, gaps=gaps, axis=axis))


def cubic_moduli(kind, *, element="lone", rotation="free", gaps=(), axis=0):
    """C1, C2 from the walls' forces (sigma = F / a^2, eps = -delta11 / a along ``axis``) and C3 from the pure-shear energy.

    >>> cubic_moduli("sc")
    {'C1': 2*K_n/R, 'C2': 0, 'C3': K_t/R}
    """
    axis = boundary.check_axis(axis)
    a = lattice.lattice_constant(kind, R=R)
    F = face_forces(kind, element=element, rotation=rotation, gaps=gaps, axis=axis)
    F11, F22 = F[axis], F[(axis + 1) % 3]
    eps11 = -delta11 / a
    gamma = sympy.Symbol("gamma")
    W = response.boundary_work(shear(kind, element=element, rotation=rotation, gaps=gaps, gamma=gamma))
    return {
        "C1": sympy.factor(sympy.cancel(F11 / a**2 / eps11)),
        "C2": sympy.factor(sympy.cancel(F22 / a**2 / eps11)),
        "C3": sympy.factor(sympy.cancel(2 * W / (a**3 * gamma**2))),
    }


def xi_per_modulus(kind, *, element="lone", gaps=()):
    """xi read off each of C1, C2, C3 separately: rotation free (with gaps) against rotation prohibited (no gaps).

    A modulus without a K_t term gives the reason xi is undefined instead of a value:

    >>> xi = xi_per_modulus("sc")
    >>> xi["C3"], xi["C1"]
    (1, 'the reference 2*K_n/R has no K_t term: xi is undefined')
    """
    free = cubic_moduli(kind, element=element, rotation="free", gaps=gaps)
    prohibited = cubic_moduli(kind, element=element, rotation="prohibited")
    out = {}
    for name in ("C1", "C2", "C3"):
        try:
            out[name] = response.xi(free[name], prohibited[name])
        except ValueError as error:
            out[name] = str(error)
    return out


def face_force_contribution(solution, c, axis, *, rotations=None):
    """Contribution of contact c to the wall force on the high face of ``axis`` (Appendix A's (f_ab)_ii).

    Minus the axis-component of the contact's force on each of its ends that
    touches that wall: a contact between two spheres on the same wall
    contributes nothing (equal and opposite forces), as (A.6), (A.10), (A.11) say.

    In the SC cell, sphere 4 is on the wall x = a; sphere 5 too, sphere 0 is not:

    >>> solution = uniaxial("sc")
    >>> [face_force_contribution(solution, contact_between(solution, 0, 4), 0),
    ...  face_force_contribution(solution, contact_between(solution, 4, 5), 0)]
    [-K_n*delta11, 0]
    """
    axis = boundary.check_axis(axis)
    m = len(solution.network)
    c = validate.integer(c, "contact c", low=0, high=m - 1, fix=f"the network has {m} contacts; contact_between(solution, a, b) finds one")
    masks = lattice.face_masks(solution.network.packing)
    ends = (int(solution.network.contacts.i[c]), int(solution.network.contacts.j[c]))
    total = sum((-solution.force_on(c, s, rotations)[axis] for s in ends if masks[s, axis, 1]), sympy.Integer(0))
    return sympy.expand(total)


def tetrahedron(solution, *, corner=(2, 2, 2)):
    """Appendix A's four spheres at a corner of the lone FCC cell, loaded along e1: {1: face x, 2: face y, 3: face z, 4: corner}.

    >>> tetrahedron(uniaxial("fcc", rotation="prohibited"))
    {1: 11, 2: 8, 3: 7, 4: 13}
    """
    crystal = solution.network.packing
    if not isinstance(crystal, lattice.Crystal) or crystal.kind != "fcc" or len(crystal) != 14:
        raise ValueError("tetrahedron: Appendix A's tetrahedron is of the lone FCC cell (cells.uniaxial('fcc'))")
    grid = {tuple(g): s for s, g in enumerate(crystal.grid.tolist())}
    if not (isinstance(corner, tuple) and len(corner) == 3):
        raise ValueError(f"corner = {corner!r}: a corner of the loaded face x = a, in grid steps, e.g. (2, 2, 2)")
    x, y, z = corner
    if corner not in grid or x != 2:
        raise ValueError(f"corner {corner}: a corner of the loaded face x = a, in grid steps, is needed, e.g. (2, 2, 2)")
    return {1: grid[(2, 1, 1)], 2: grid[(1, y, 1)], 3: grid[(1, 1, z)], 4: grid[corner]}


def contact_between(solution, a, b):
    """Index of the active contact between spheres a and b.

    >>> contact_between(uniaxial("sc"), 4, 0)
    2
    """
    return solution.network.index(a, b)
