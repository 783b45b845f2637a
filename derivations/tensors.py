"""Fourth-order elastic tensors in Mandel notation, orientation averages and the polarization of a sphere.

Mandel notation (Section 3, and Part I Section 3): a symmetric strain is the
6-vector (e11, e22, e33, sqrt2 e23, sqrt2 e13, sqrt2 e12), so that a stiffness
with the minor symmetries is a 6 x 6 matrix whose product, inverse and
double contraction are the tensor ones.  Every function works exactly (sympy).

The averages over the unit sphere of products of the components of a unit
vector n use the exact moments <n1^a n2^b n3^c> = (a-1)!! (b-1)!! (c-1)!! / (a+b+c+1)!!
(zero unless a, b, c are all even), which the tests check against direct
integration over the sphere.

>>> from derivations import tensors
>>> C1, C2, C3 = sympy.symbols("C1 C2 C3")
>>> tensors.cubic_eigenvalues(tensors.cubic_stiffness(C1, C2, C3))
(C1 + 2*C2, C1 - C2, 2*C3)

Arguments are checked where they are numbers and passed through where they are
symbolic (exact work keeps its symbols): ``check_number`` and ``check_matrix``
are the two checks, used by every module of the homogenization stage.
"""
from functools import lru_cache
from itertools import product

import sympy

from . import validate

__all__ = ["MAX_DEGREE", "MANDEL_PAIRS", "check_matrix", "simplified_entries", "check_number", "cubic_eigenvalues", "cubic_normal_projector", "cubic_projectors", "cubic_shear_projector",
           "cubic_stiffness", "deviatoric_projector", "double_contraction", "from_cubic_eigenvalues",
           "hydrostatic_projector", "identity_mandel", "isotropic_part", "isotropic_stiffness", "polarization_tensor",
           "sphere_average", "sphere_moment", "symmetrized", "to_mandel", "unit_vector_symbols"]

#: Index pairs of the Mandel components, in order 11, 22, 33, 23, 13, 12.
MANDEL_PAIRS = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))


def _is_symbolic(value):
    return isinstance(value, sympy.Basic) and not value.is_number


def check_number(value, name, *, low=None, high=None, low_open=False, high_open=False, fix=None):
    """``value`` unchanged if it is symbolic or a finite real number within the bounds, else a ValueError naming it.

    A sympy expression with free symbols (exact work) passes as it is; a number
    (Python, numpy or sympy, ``sqrt(2)`` included) is checked by ``validate.real``
    and returned with its type (an exact Rational stays exact).

    >>> check_number(sympy.Rational(1, 2), "nu_s", low=-1, high=sympy.Rational(1, 2))
    1/2
    >>> check_number(sympy.Symbol("K_t"), "K_t", low=0)
    K_t
    >>> check_number(-1.0, "K_n", low=0, low_open=True)
    Traceback (most recent call last):
    ...
    ValueError: K_n = -1.0 is out of range: it must be a finite number with 0 < K_n
    """
    if _is_symbolic(value):
        return value
    if isinstance(value, sympy.Basic):
        try:
            number = float(value)
        except TypeError:  # a complex number, zoo
            raise ValueError(f"{name} = {value} must be a real number" + (f" ({fix})" if fix else "")) from None
        validate.real(number, name, low=low, high=high, low_open=low_open, high_open=high_open, fix=fix)
        return value
    validate.real(value, name, low=low, high=high, low_open=low_open, high_open=high_open, fix=fix)
    return value


def check_matrix(value, name, *, shape, symmetric=False):
    """``value`` as a sympy Matrix of ``shape`` whose numeric entries are finite (and symmetric if asked), else ValueError.

    >>> check_matrix([[1, 2], [2, 1]], "sigma", shape=(2, 2), symmetric=True)
    Matrix([
    [1, 2],
    [2, 1]])
    >>> check_matrix([[1, 2], [3, 1]], "sigma", shape=(2, 2), symmetric=True)
    Traceback (most recent call last):
    ...
    ValueError: sigma must be symmetric: entry (0, 1) = 2 but entry (1, 0) = 3
    """
    try:
        M = sympy.Matrix(value)
    except (TypeError, ValueError, sympy.SympifyError):
        raise ValueError(f"{name} must be a {shape[0]} x {shape[1]} matrix of numbers or sympy expressions; "
                         f"got {type(value).__name__}") from None
    if M.shape != tuple(shape):
        raise ValueError(f"{name} has shape {M.shape}; it must be {shape[0]} x {shape[1]}")
    for index, entry in enumerate(M):
        if not isinstance(entry, sympy.Basic) or entry.is_number and not entry.is_finite:
            raise ValueError(f"{name} must have finite entries: entry {divmod(index, M.cols)} is {entry}")
        if entry.is_number and entry.is_real is False:
            raise ValueError(f"{name} must have real entries: entry {divmod(index, M.cols)} is {entry}")
    if symmetric:
        for i in range(M.rows):
            for j in range(i + 1, M.cols):
                if M[i, j] != M[j, i] and sympy.simplify(M[i, j] - M[j, i]) != 0:
                    raise ValueError(f"{name} must be symmetric: entry ({i}, {j}) = {M[i, j]} "
                                     f"but entry ({j}, {i}) = {M[j, i]}")
    return M


def _mandel_weight(pair):
    return sympy.Integer(1) if pair[0] == pair[1] else sympy.sqrt(2)


def to_mandel(T):
    """The 6 x 6 Mandel matrix of a fourth-order tensor T[i][j][k][l] with the minor symmetries.

    >>> to_mandel(symmetrized(lambda i, j, k, l: int(i == k and j == l))) == identity_mandel()
    True
    """
    _check_fourth_order(T)
    M = sympy.zeros(6, 6)
    for I, (i, j) in enumerate(MANDEL_PAIRS):
        for J, (k, l) in enumerate(MANDEL_PAIRS):
            M[I, J] = _mandel_weight((i, j)) * _mandel_weight((k, l)) * T[i][j][k][l]
    return M


def _check_fourth_order(T):
    """T[i][j][k][l] must exist for i, j, k, l in 0..2 and have the minor symmetries ij <-> ji, kl <-> lk."""
    try:
        entries = {(i, j, k, l): sympy.sympify(T[i][j][k][l]) for i, j, k, l in product(range(3), repeat=4)}
    except (TypeError, IndexError, KeyError, sympy.SympifyError):
        raise ValueError(f"T must be a fourth-order tensor indexed T[i][j][k][l], i, j, k, l in 0, 1, 2; "
                         f"got {type(T).__name__}") from None
    for (i, j, k, l), entry in entries.items():
        for other in ((j, i, k, l), (i, j, l, k)):
            if entry != entries[other] and sympy.simplify(entry - entries[other]) != 0:
                raise ValueError(f"T lacks the minor symmetries of a stiffness: T{(i, j, k, l)} = {entry} but "
                                 f"T{other} = {entries[other]} (symmetrize it first with symmetrized)")


def symmetrized(T):
    """T_ijkl symmetrized over i <-> j and k <-> l (a tensor given as a function of i, j, k, l).

    >>> T = symmetrized(lambda i, j, k, l: int(i == k and j == l))  # d_ik d_jl
    >>> T[0][1][0][1], T[0][1][1][0]
    (1/2, 1/2)
    """
    if not callable(T):
        raise ValueError(f"T = {T!r} must be a function of the four indices i, j, k, l")
    return [[[[sympy.Rational(1, 4) * (T(i, j, k, l) + T(j, i, k, l) + T(i, j, l, k) + T(j, i, l, k))
               for l in range(3)] for k in range(3)] for j in range(3)] for i in range(3)]


def identity_mandel():
    """The symmetric fourth-order identity I = (d_ik d_jl + d_il d_jk)/2: the 6 x 6 unit matrix.

    >>> identity_mandel().shape, identity_mandel().trace()
    ((6, 6), 6)
    """
    return sympy.eye(6)


def hydrostatic_projector():
    """J = (1/3) d_ij d_kl, the projector on hydrostatic strains.

    >>> J = hydrostatic_projector()
    >>> J * J == J, J.trace()
    (True, 1)
    """
    J = sympy.zeros(6, 6)
    J[:3, :3] = sympy.ones(3, 3) / 3
    return J


def deviatoric_projector():
    """K = I - J, the projector on deviatoric strains (trace 5).

    >>> K = deviatoric_projector()
    >>> K * K == K, K.trace(), K * hydrostatic_projector() == sympy.zeros(6, 6)
    (True, 5, True)
    """
    return identity_mandel() - hydrostatic_projector()


def cubic_normal_projector():
    """K_a: deviatoric strains along the cube axes (diag(1, -1, 0) and the like), trace 2.

    >>> K_a = cubic_normal_projector()
    >>> K_a * K_a == K_a, K_a.trace(), K_a[0, :3]
    (True, 2, Matrix([[2/3, -1/3, -1/3]]))
    """
    E = sympy.zeros(6, 6)
    E[:3, :3] = sympy.eye(3) - sympy.ones(3, 3) / 3
    return E


def cubic_shear_projector():
    """K_b: shears of the cube axes (e23, e13, e12), trace 3; K_a + K_b = K.

    >>> K_b = cubic_shear_projector()
    >>> K_b.trace(), cubic_normal_projector() + K_b == deviatoric_projector()
    (3, True)
    """
    E = sympy.zeros(6, 6)
    E[3:, 3:] = sympy.eye(3)
    return E


#: The three orthogonal projectors on which every cubic (and isotropic) stiffness is diagonal.
def cubic_projectors():
    """(J, K_a, K_b): orthogonal idempotents summing to I, the eigenprojectors of a cubic stiffness.

    >>> J, K_a, K_b = cubic_projectors()
    >>> (J.trace(), K_a.trace(), K_b.trace()), J + K_a + K_b == identity_mandel()
    ((1, 2, 3), True)
    """
    return hydrostatic_projector(), cubic_normal_projector(), cubic_shear_projector()


def cubic_eigenvalues(M):
    """(m_J, m_a, m_b) with M = m_J J + m_a K_a + m_b K_b, checked exactly (ValueError if M is not of that form).

    >>> kappa, G = sympy.symbols("kappa G", positive=True)
    >>> cubic_eigenvalues(isotropic_stiffness(kappa, G))
    (3*kappa, 2*G, 2*G)
    """
    M = check_matrix(M, "M", shape=(6, 6))
    projectors = cubic_projectors()
    values = tuple(sympy.simplify(double_contraction(E, M) / E.trace()) for E in projectors)
    rebuilt = sum((v * E for v, E in zip(values, projectors)), sympy.zeros(6, 6))
    if simplified_entries(M - rebuilt) != sympy.zeros(6, 6):
        raise ValueError(f"the matrix is not a combination of the cubic projectors J, K_a, K_b:\n{M}")
    return values


def from_cubic_eigenvalues(values):
    """m_J J + m_a K_a + m_b K_b from the three eigenvalues.

    >>> from_cubic_eigenvalues((3, 2, 2)) == isotropic_stiffness(1, 1)
    True
    """
    try:
        values = tuple(values)
    except TypeError:
        raise ValueError(f"values = {values!r} must be the three eigenvalues (m_J, m_a, m_b)") from None
    if len(values) != 3:
        raise ValueError(f"values = {values!r} must be the three eigenvalues (m_J, m_a, m_b); got {len(values)}")
    values = [check_number(v, name) for v, name in zip(values, ("m_J", "m_a", "m_b"))]
    return sum((v * E for v, E in zip(values, cubic_projectors())), sympy.zeros(6, 6))


def double_contraction(A, B):
    """A_ijkl B_ijkl of two tensors given by their Mandel matrices.

    >>> I, J, K = identity_mandel(), hydrostatic_projector(), deviatoric_projector()
    >>> double_contraction(I, I), double_contraction(J, K)
    (6, 0)
    """
    A, B = check_matrix(A, "A", shape=(6, 6)), check_matrix(B, "B", shape=(6, 6))
    return sum((A[I, J] * B[I, J] for I in range(6) for J in range(6)), sympy.Integer(0))


def isotropic_part(X):
    """Coefficients (a, b) of the orientation average <X> = a J + b K: a = J::X, b = K::X / 5 (Part I Section 3).

    >>> C1, C2, C3 = sympy.symbols("C1 C2 C3")
    >>> isotropic_part(cubic_stiffness(C1, C2, C3))
    (C1 + 2*C2, 2*C1/5 - 2*C2/5 + 6*C3/5)
    """
    X = check_matrix(X, "X", shape=(6, 6))
    a = double_contraction(hydrostatic_projector(), X)
    b = double_contraction(deviatoric_projector(), X) / 5
    return sympy.simplify(a), sympy.simplify(b)


def isotropic_stiffness(kappa, G):
    """The isotropic stiffness 3 kappa J + 2 G K of bulk modulus kappa and shear modulus G.

    >>> kappa, G = sympy.symbols("kappa G", positive=True)
    >>> M = isotropic_stiffness(kappa, G)
    >>> M[0, 0], M[0, 1], M[5, 5]  # C_1111 = kappa + 4G/3, C_1122 = kappa - 2G/3, Mandel shear 2G
    (4*G/3 + kappa, -2*G/3 + kappa, 2*G)
    """
    check_number(kappa, "kappa")
    check_number(G, "G")
    return 3 * kappa * hydrostatic_projector() + 2 * G * deviatoric_projector()


def cubic_stiffness(C1, C2, C3):
    """The cubic stiffness of C1 = C_1111, C2 = C_1122, C3 = C_1212 in its crystal axes (Eqs. 1-3, 5, 7, 8).

    Mandel shear entries are 2 C3 (the Voigt ones are C3):

    >>> C1, C2, C3 = sympy.symbols("C1 C2 C3")
    >>> M = cubic_stiffness(C1, C2, C3)
    >>> M[0, 0], M[0, 1], M[5, 5]
    (C1, C2, 2*C3)
    """
    for value, name in ((C1, "C1"), (C2, "C2"), (C3, "C3")):
        check_number(value, name)
    M = sympy.zeros(6, 6)
    for a in range(3):
        for b in range(3):
            M[a, b] = C1 if a == b else C2
        M[a + 3, a + 3] = 2 * C3
    return M


def _double_factorial(m):
    return sympy.factorial2(m) if m > 0 else sympy.Integer(1)


#: The largest power of one component in ``sphere_moment`` (the book's averages need 8 at most).
MAX_DEGREE = 200


def sphere_moment(a, b, c):
    """<n1^a n2^b n3^c> over the unit sphere (uniform measure, total 1), exactly.

    >>> sphere_moment(2, 0, 0), sphere_moment(2, 2, 0), sphere_moment(4, 0, 0), sphere_moment(1, 1, 0)
    (1/3, 1/15, 1/5, 0)
    """
    a, b, c = (validate.integer(p, name, low=0, high=MAX_DEGREE,
                                fix="the moments of a contact law are of low degree; a larger one costs huge integers")
               for p, name in ((a, "a"), (b, "b"), (c, "c")))
    return _sphere_moment(a, b, c)


@lru_cache(maxsize=None)
def _sphere_moment(a, b, c):
    if a % 2 or b % 2 or c % 2:
        return sympy.Integer(0)
    return _double_factorial(a - 1) * _double_factorial(b - 1) * _double_factorial(c - 1) / _double_factorial(a + b + c + 1)


def sphere_average(expr, n):
    """The average over the unit sphere of a polynomial expr in the components n = (n1, n2, n3).

    >>> n1, n2, n3 = n = unit_vector_symbols()
    >>> sphere_average(n1**2, n), sphere_average(n1**2 * n2**2 + n3**4, n)
    (1/3, 4/15)
    """
    n = tuple(n) if isinstance(n, (tuple, list, sympy.Matrix)) else n
    if not (isinstance(n, tuple) and len(n) == 3 and all(isinstance(x, sympy.Symbol) for x in n)):
        raise ValueError(f"n = {n!r} must be three sympy Symbols, the components of the unit normal "
                         "(unit_vector_symbols())")
    try:
        poly = sympy.Poly(sympy.expand(sympy.sympify(expr)), *n)
    except (sympy.PolynomialError, sympy.SympifyError, TypeError):
        raise ValueError(f"expr = {expr!r} must be a polynomial in {', '.join(map(str, n))}: the exact "
                         "moments average only products of their powers") from None
    return sympy.expand(sum((coeff * sphere_moment(*powers) for powers, coeff in poly.terms()), sympy.Integer(0)))


def unit_vector_symbols():
    """Three real symbols n1, n2, n3 for the components of a unit normal.

    >>> unit_vector_symbols()
    (n1, n2, n3)
    """
    return sympy.symbols("n1 n2 n3", real=True)


def polarization_tensor(kappa0, G0):
    """Hill's polarization tensor P of a sphere in an isotropic matrix: P_ijkl = <sym(xi_j xi_l N_ik(xi))> (Mandel).

    N(xi) is the inverse of the acoustic tensor xi . C0 . xi of the matrix (it exists for every
    xi when the matrix is strongly elliptic, G0 > 0 and 3 kappa0 + 4 G0 > 0, which is checked for numbers),
    N = (I - xi xi)/G0 + xi xi/(kappa0 + 4 G0/3), averaged over the unit sphere
    of directions xi (the Eshelby solution for a spherical inclusion).

    P = J / (3 kappa0 + 4 G0) + 3 (kappa0 + 2 G0) / (5 G0 (3 kappa0 + 4 G0)) K; for kappa0 = G0 = 1:

    >>> isotropic_part(polarization_tensor(1, 1))
    (1/7, 9/35)
    """
    check_number(G0, "G0", low=0, low_open=True, fix="the matrix of an Eshelby sphere must be strongly elliptic")
    check_number(kappa0, "kappa0")
    if not (_is_symbolic(kappa0) or _is_symbolic(G0)) and not float(3 * kappa0 + 4 * G0) > 0:
        raise ValueError(f"kappa0 = {kappa0}, G0 = {G0}: the acoustic tensor of the matrix is singular or indefinite; "
                         "P needs G0 > 0 and 3 kappa0 + 4 G0 > 0 (a strongly elliptic matrix)")
    n = unit_vector_symbols()
    M = kappa0 + sympy.Rational(4, 3) * G0
    delta = sympy.eye(3)

    def N(i, k):
        return (delta[i, k] - n[i] * n[k]) / G0 + n[i] * n[k] / M

    averaged = {}
    for i, j, k, l in product(range(3), repeat=4):
        averaged[i, j, k, l] = sphere_average(n[j] * n[l] * N(i, k), n)
    P = symmetrized(lambda i, j, k, l: averaged[i, j, k, l])
    return simplified_entries(to_mandel(P))


def simplified_entries(M):
    """M.applyfunc(sympy.simplify), simplifying each distinct entry once (an isotropic or cubic M repeats a few).

    >>> simplified_entries(sympy.Matrix([[sympy.sin(1)**2 + sympy.cos(1)**2, 0, sympy.sin(1)**2 + sympy.cos(1)**2]]))
    Matrix([[1, 0, 1]])
    """
    done = {}
    return M.applyfunc(lambda entry: done[entry] if entry in done else done.setdefault(entry, sympy.simplify(entry)))
