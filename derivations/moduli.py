"""Cubic moduli C1, C2, C3 of the three packings without rotation, Eqs. (1)-(3), by two routes.

Route (a), ``stiffness_tensor_affine``: the affine contact sum over the
infinite lattice, sigma = (1/V) sum_c f_c (x) l_c with f_c = D_c (eps l_c),
over the contacts of the periodic cubic cell (Part I, Section 2).

Route (b), ``cell_face_forces``: the elementary cell of Section 2.1 with its
spheres displaced affinely and rotation prohibited; the forces on the cell
faces are the wall reactions of the spheres on them, and sigma = F / a^2.
Contacts lying in a face count at half weight for the cell as a material
element of a larger array, and at full weight for the lone cell (Appendix A).

>>> from derivations import moduli
>>> moduli.cubic_moduli_affine("sc") == moduli.cubic_moduli_from_cell("sc")
True
"""

import sympy

from . import contacts as _contacts
from . import lattice, validate
from .tensors import check_matrix, check_number, simplified_entries
from .stiffness import contact_force
from .symbols import K_n, K_t, R, alpha, delta11
from .voigt import VOIGT, voigt_strain  # re-exported: Part I's derivations and a packing's runs share them

__all__ = ["ELEMENTS", "VOIGT", "cell_face_forces", "cubic_constants", "cubic_moduli_affine", "cubic_moduli_from_cell", "in_alpha",
           "poisson_ratio_uniaxial", "stiffness_tensor_affine", "uniaxial_compression_forces", "voigt_strain"]

#: The two readings of the elementary cell's face contacts (``contacts.face_weights``).
ELEMENTS = ("material", "lone")


def _check_contact_law(K_n, K_t, R):
    """K_n > 0, K_t >= 0 and R > 0 where they are numbers (symbols pass): the linear contact law of touching spheres."""
    check_number(K_n, "K_n", low=0, low_open=True, fix="the normal contact stiffness must be positive")
    check_number(K_t, "K_t", low=0, fix="the tangential contact stiffness must be >= 0; K_t = 0 is frictionless")
    check_number(R, "R", low=0, low_open=True, fix="the sphere radius must be positive")


def stiffness_tensor_affine(kind, *, K_n=K_n, K_t=K_t, R=R):
    """Route (a): the 6 x 6 Voigt stiffness of the infinite lattice under affine strain, no rotation.

    >>> C = stiffness_tensor_affine("sc")
    >>> C.shape, C[0, 0], C[0, 1], C[5, 5]
    ((6, 6), K_n/(2*R), 0, K_t/(4*R))
    """
    lattice.check_kind(kind)
    _check_contact_law(K_n, K_t, R)
    cell = lattice.unit_cell(kind)
    found = _contacts.find_contacts(cell)
    normals = _contacts.exact_normals(cell, found)
    volume = lattice.lattice_constant(kind, R=R) ** 3
    C = sympy.zeros(6, 6)
    for k in range(6):
        eps = voigt_strain(k)
        sigma = sympy.zeros(3, 3)
        for n in normals:
            l = 2 * R * n
            sigma += contact_force(n, eps * l, K_n, K_t) * l.T
        sigma /= volume
        for row, (a, b) in enumerate(VOIGT):
            C[row, k] = sigma[a, b]
    return simplified_entries(C)  # the cubic symmetry repeats the sums: each distinct one is simplified once


def cubic_constants(C):
    """C1 = C_1111, C2 = C_1122, C3 = C_1212 of a 6 x 6 stiffness, checked to have cubic symmetry.

    >>> cubic_constants(sympy.diag(sympy.ones(3, 3) + sympy.eye(3), 3 * sympy.eye(3)))
    {'C1': 2, 'C2': 1, 'C3': 3}
    """
    C = check_matrix(C, "C", shape=(6, 6))
    C1, C2, C3 = C[0, 0], C[0, 1], C[5, 5]
    cubic = sympy.zeros(6, 6)
    for a in range(3):
        cubic[a, a] = C1
        cubic[a + 3, a + 3] = C3
        for b in range(3):
            if a != b:
                cubic[a, b] = C2
    if sympy.simplify(C - cubic) != sympy.zeros(6, 6):
        raise ValueError(f"the stiffness is not cubic (C1, C2, C3 do not describe it):\n{C}")
    return {"C1": C1, "C2": C2, "C3": C3}


def cubic_moduli_affine(kind, *, K_n=K_n, K_t=K_t, R=R):
    """Route (a): C1, C2, C3 of the packing without rotation (Eqs. 1-3).

    >>> cubic_moduli_affine("sc")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_t/(4*R)}
    """
    return cubic_constants(stiffness_tensor_affine(kind, K_n=K_n, K_t=K_t, R=R))


def cell_face_forces(kind, eps, *, element="material", K_n=K_n, K_t=K_t, R=R):
    """Route (b): F[k, m], the m-component of the wall force on the high face normal to axis k.

    Every sphere of the elementary cell is displaced affinely, u = eps x, with
    no rotation; the wall reaction of a boundary sphere is minus the sum of
    its (weighted) contact forces, and F sums it over the spheres of the face.

    >>> cell_face_forces("sc", voigt_strain(0))
    Matrix([
    [2*K_n*R, 0, 0],
    [      0, 0, 0],
    [      0, 0, 0]])
    """
    lattice.check_kind(kind)
    eps = check_matrix(eps, "eps", shape=(3, 3), symmetric=True)
    validate.choice(element, "element", ELEMENTS, fix="'material': face contacts at half weight; 'lone': the lone cell")
    _check_contact_law(K_n, K_t, R)
    crystal = lattice.cell(kind)
    found = _contacts.find_contacts(crystal)
    normals = _contacts.exact_normals(crystal, found)
    weights = _contacts.face_weights(crystal, found, element=element)
    x = lattice.exact_positions(crystal, R=R)
    on_sphere = [sympy.zeros(3, 1) for _ in range(len(crystal))]
    for i, j, n, w in zip(found.i, found.j, normals, weights):
        relative = eps * (x[j, :] - x[i, :]).T
        f_on_i = w * contact_force(n, relative, K_n, K_t)
        on_sphere[i] += f_on_i
        on_sphere[j] -= f_on_i
    masks = lattice.face_masks(crystal)
    F = sympy.zeros(3, 3)
    for k in range(3):
        for s in range(len(crystal)):
            if masks[s, k, 1]:
                F[k, :] += -on_sphere[s].T
    return F.applyfunc(sympy.simplify)


def cubic_moduli_from_cell(kind, *, element="material", K_n=K_n, K_t=K_t, R=R):
    """Route (b): C1 and C2 from a uniaxial strain eps11, C3 from a pure shear eps12, sigma = F / a^2.

    >>> cubic_moduli_from_cell("sc")  # the same as route (a)
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_t/(4*R)}
    """
    lattice.check_kind(kind)
    _check_contact_law(K_n, K_t, R)
    a = lattice.lattice_constant(kind, R=R)
    area = a**2
    uniaxial = cell_face_forces(kind, voigt_strain(0), element=element, K_n=K_n, K_t=K_t, R=R) / area
    shear = cell_face_forces(kind, voigt_strain(5), element=element, K_n=K_n, K_t=K_t, R=R) / area
    return {
        "C1": sympy.simplify(uniaxial[0, 0]),
        "C2": sympy.simplify(uniaxial[1, 1]),
        "C3": sympy.simplify(shear[0, 1]),
    }


def uniaxial_compression_forces(kind, *, element="material", K_n=K_n, K_t=K_t, R=R):
    """F11, F22, F33 of the cell compressed by delta11 along axis 1: eps11 = -delta11 / a (Section 2.1).

    The SC material element: four edge contacts along x, each at weight 1/4:

    >>> uniaxial_compression_forces("sc")
    (-K_n*delta11, 0, 0)
    """
    lattice.check_kind(kind)
    _check_contact_law(K_n, K_t, R)
    eps = voigt_strain(0, magnitude=-delta11 / lattice.lattice_constant(kind, R=R))
    F = cell_face_forces(kind, eps, element=element, K_n=K_n, K_t=K_t, R=R)
    return F[0, 0], F[1, 1], F[2, 2]


def poisson_ratio_uniaxial(C1, C2):
    """Poisson's ratio under lateral confinement, nu = C2 / (C1 + C2) (Part I Eq. 44; Eqs. 4 and 6).

    With the FCC moduli of Eq. (1), C1 = 2 C2 (K_n + K_t) / (K_n - K_t), this is Eq. (4):

    >>> poisson_ratio_uniaxial(2 * (K_n + K_t), K_n - K_t)
    (K_n - K_t)/(3*K_n + K_t)

    Numbers must describe a stable cubic solid or its mechanism limit: C1 + 2 C2 > 0 (a
    positive bulk modulus) and C1 >= C2 (C1 = C2 is the BCC mechanism of Eq. 7 at xi = 0,
    nu = 1/2); together they give C1 + C2 > 0.

    >>> poisson_ratio_uniaxial(1, 1)
    1/2
    """
    check_number(C1, "C1")
    check_number(C2, "C2")
    numeric = not any(isinstance(c, sympy.Basic) and not c.is_number for c in (C1, C2))
    if numeric and not (float(C1 + 2 * C2) > 0 and float(C1 - C2) >= 0):
        raise ValueError(f"C1 = {C1}, C2 = {C2} is not a stable cubic solid: nu = C2/(C1 + C2) needs "
                         "C1 + 2 C2 > 0 and C1 >= C2 (C1 = C2 is the mechanism limit, nu = 1/2)")
    return sympy.simplify(sympy.sympify(C2) / (C1 + C2))


def in_alpha(expr):
    """An expression in K_n and K_t rewritten in alpha = K_t / K_n.

    >>> in_alpha((K_n - K_t) / (3 * K_n + K_t))
    -(alpha - 1)/(alpha + 3)
    """
    try:
        expr = sympy.sympify(expr, strict=True)
    except sympy.SympifyError:
        raise ValueError(f"expr = {expr!r} must be a sympy expression in K_n and K_t (a string is not parsed)") from None
    if not isinstance(expr, sympy.Basic) or expr.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo):
        raise ValueError(f"expr = {expr!r} must be a finite sympy expression in K_n and K_t")
    return sympy.factor(sympy.simplify(expr.subs(K_t, alpha * K_n)))
