"""Isotropic averages of the cubic packings: Voigt, Reuss and Hershey-Kroner self-consistent (Section 3, Eqs. 9-16).

A statistically isotropic material made of randomly oriented cubic grains of
stiffness (C1, C2, C3) is given a bulk modulus kappa and a shear modulus G:

* Voigt (uniform strain): the orientation average of the stiffness;
* Reuss (uniform stress): the orientation average of the compliance;
* self-consistent (Hershey 1954, Kroner 1958): each grain is a spherical
  inclusion in the unknown isotropic material itself, and the orientation
  average of its T-matrix (C - C0) : [I + P : (C - C0)]^-1 vanishes, with P the
  polarization tensor of a sphere in C0 (``tensors.polarization_tensor``).

The grains of Section 3 are those of Eqs. (5), (7), (8): the moduli of Eqs.
(1)-(3) with K_t replaced by xi K_t, derived here by that substitution in
``moduli.cubic_moduli_affine``; then xi K_t = alpha* K_n.  Poisson's ratio is
nu = (3 kappa - 2 G)/(2 (3 kappa + G)).  The self-consistent G solves a cubic
polynomial; written in g = G/kappa it has rational coefficients in alpha*.
"""
import math
import numbers
from functools import lru_cache

import numpy as np
import sympy

from . import lattice, moduli, tensors
from .symbols import K_n, K_t, alpha_star, nu, xi

__all__ = ["SCHEMES", "FIGURE_RELATIONS", "kappa", "G", "kappa_0", "G_0", "g", "check_scheme", "check_alpha_star", "cubic_moduli_with_xi",
           "cubic_moduli_alpha_star", "effective_alpha", "voigt_moduli", "reuss_moduli", "t_matrix_average",
           "self_consistent_bulk_modulus", "self_consistent_shear_polynomial", "hershey_kroner_polynomial",
           "poisson_from_moduli", "shear_from_poisson", "bulk_modulus", "poisson_ratio_expression",
           "self_consistent_relation", "self_consistent_branches", "self_consistent_inverse",
           "self_consistent_other_branch", "self_consistent_shear_ratio_exact", "self_consistent_nu_exact",
           "self_consistent_shear_ratio", "self_consistent_nu", "self_consistent_nu_max", "self_consistent_domain",
           "self_consistent_alpha_star", "poisson_ratio", "isotropic_moduli", "closed_form_is_decreasing",
           "self_consistent_critical_points", "self_consistent_discriminant_roots", "self_consistent_is_decreasing",
           "is_decreasing"]

SCHEMES = ("voigt", "reuss", "self-consistent")
#: The relations the paper draws in Figs. 8 and 10, by equation: (packing, scheme) of ``poisson_ratio``.
FIGURE_RELATIONS = {"10": ("fcc", "voigt"), "13": ("sc", "reuss"), "15": ("bcc", "self-consistent"),
                    "16": ("sc", "self-consistent")}

#: Isotropic bulk and shear moduli of the aggregate, and of the matrix C0 of the self-consistent scheme.
kappa, G = sympy.symbols("kappa G", positive=True)
kappa_0, G_0 = sympy.symbols("kappa_0 G_0", positive=True)
#: The self-consistent shear modulus over the bulk modulus, g = G / kappa.
g = sympy.Symbol("g", real=True)


# ----------------------------------------------------------------------------- input checks


def check_scheme(scheme):
    """Return ``scheme`` if it is one of the three homogenization hypotheses, else raise ValueError.

    >>> check_scheme("reuss")
    'reuss'
    """
    if scheme not in SCHEMES:
        raise ValueError(f"unknown homogenization scheme {scheme!r}: allowed schemes are {', '.join(map(repr, SCHEMES))}")
    return scheme


def check_alpha_star(value):
    """Return alpha* = xi K_t / K_n as a float if it is a finite number >= 0, else raise ValueError.

    >>> check_alpha_star(sympy.Rational(1, 2))
    0.5
    """
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, sympy.Number)):
        raise ValueError(f"alpha* = {value!r} must be a real number with 0 <= alpha* < inf")
    value = float(value)
    if math.isnan(value) or math.isinf(value) or value < 0:
        raise ValueError(f"alpha* = {value!r} is outside the allowed range 0 <= alpha* < inf (alpha* = xi K_t/K_n)")
    return value


# ----------------------------------------------------------------------------- the grains, Eqs. (5), (7), (8)


@lru_cache(maxsize=None)
def cubic_moduli_with_xi(kind):
    """C1, C2, C3 with rotation mechanisms: Eqs. (1)-(3) with K_t -> xi K_t (Eqs. 5, 7, 8).

    >>> cubic_moduli_with_xi("sc")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_t*xi/(4*R)}
    """
    lattice.check_kind(kind)
    return {name: sympy.simplify(C.subs(K_t, xi * K_t)) for name, C in moduli.cubic_moduli_affine(kind).items()}


@lru_cache(maxsize=None)
def cubic_moduli_alpha_star(kind):
    """C1, C2, C3 in K_n and alpha* = xi K_t/K_n: xi and K_t enter only as that product (Section 3).

    >>> cubic_moduli_alpha_star("sc")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_n*alpha_star/(4*R)}
    """
    out = {}
    for name, C in cubic_moduli_with_xi(kind).items():
        C_star = sympy.simplify(C.subs(K_t, alpha_star * K_n / xi))
        if C_star.has(xi) or C_star.has(K_t):
            raise AssertionError(f"{kind} {name} = {C} depends on xi and K_t otherwise than through xi K_t")
        out[name] = C_star
    return out


def effective_alpha(kind):
    """The ratio a such that the rotation-free moduli with K_t = a K_n equal those of Eqs. (5), (7), (8): xi K_t/K_n.

    >>> effective_alpha("sc")
    K_t*xi/K_n
    """
    a = sympy.Symbol("a", nonnegative=True)
    with_xi = cubic_moduli_with_xi(kind)
    without = {name: C.subs(K_t, a * K_n) for name, C in moduli.cubic_moduli_affine(kind).items()}
    solutions = sympy.solve([without[c] - with_xi[c] for c in with_xi], a, dict=True)
    if len(solutions) != 1:
        raise AssertionError(f"{kind}: no unique effective alpha ({solutions})")
    return sympy.simplify(solutions[0][a])


# ----------------------------------------------------------------------------- Voigt and Reuss


def voigt_moduli(C1, C2, C3):
    """(kappa, G) of the orientation average of the cubic stiffness (Voigt 1928; Part I Section 3).

    >>> voigt_moduli(3, 1, 2)  # kappa = (C1 + 2 C2)/3, G = (C1 - C2 + 3 C3)/5
    (5/3, 8/5)
    """
    a, b = tensors.isotropic_part(tensors.cubic_stiffness(C1, C2, C3))
    return sympy.simplify(a / 3), sympy.simplify(b / 2)


def reuss_moduli(C1, C2, C3):
    """(kappa, G) of the orientation average of the cubic compliance (Reuss 1929; Part I Section 3).

    >>> reuss_moduli(3, 1, 2)  # G = 5 / (4/(C1 - C2) + 3/C3)
    (5/3, 10/7)
    """
    S = tensors.cubic_stiffness(C1, C2, C3).inv()
    a, b = tensors.isotropic_part(S)
    return sympy.simplify(1 / (3 * a)), sympy.simplify(1 / (2 * b))


# ----------------------------------------------------------------------------- Hershey-Kroner self-consistency


@lru_cache(maxsize=None)
def t_matrix_average(C1, C2, C3, kappa0=kappa_0, G0=G_0):
    """Isotropic parts (t_J, t_K) of <(C - C0) : [I + P : (C - C0)]^-1> for the cubic grain in the matrix C0.

    C, C0 and P are all combinations of the orthogonal projectors J, K_a, K_b
    (checked by ``tensors.cubic_eigenvalues``), so the product and inverse act
    on their three eigenvalues one by one.

    >>> t_matrix_average(3, 1, 1, sympy.Rational(5, 3), 1)  # an isotropic grain in a matrix of its own moduli
    (0, 0)
    """
    c = tensors.cubic_eigenvalues(tensors.cubic_stiffness(C1, C2, C3))
    c0 = tensors.cubic_eigenvalues(tensors.isotropic_stiffness(kappa0, G0))
    p = tensors.cubic_eigenvalues(tensors.polarization_tensor(kappa0, G0))
    t = [sympy.factor((ci - c0i) / (1 + pi * (ci - c0i))) for ci, c0i, pi in zip(c, c0, p)]
    return tensors.isotropic_part(tensors.from_cubic_eigenvalues(t))


@lru_cache(maxsize=None)
def self_consistent_bulk_modulus(C1, C2, C3):
    """The kappa0 that makes the hydrostatic part t_J of the averaged T-matrix vanish (Eq. 9, self-consistent).

    Skipped as a doctest (about a second of symbolic algebra in kappa_0, G_0; the example of
    ``hershey_kroner_polynomial`` runs this function). It is (C1 + 2 C2)/3, as for Voigt and Reuss:

    >>> self_consistent_bulk_modulus(3, 1, 2)  # doctest: +SKIP
    5/3
    """
    t_J, _ = t_matrix_average(C1, C2, C3)
    roots = sympy.solve(sympy.numer(sympy.together(t_J)), kappa_0)
    if len(roots) != 1:
        raise AssertionError(f"the hydrostatic self-consistency condition has roots {roots}, expected one")
    return sympy.simplify(roots[0])


@lru_cache(maxsize=None)
def self_consistent_shear_polynomial(C1, C2, C3):
    """The polynomial in G0 whose roots make the deviatoric part t_K vanish, at kappa0 = kappa (Hershey-Kroner).

    Skipped as a doctest (two seconds of symbolic algebra in kappa_0, G_0; the example of
    ``hershey_kroner_polynomial`` runs this function). An isotropic grain gives G0 = C3:

    >>> self_consistent_shear_polynomial(3, 1, 1)  # doctest: +SKIP
    G_0 - 1
    """
    _, t_K = t_matrix_average(C1, C2, C3)
    k = self_consistent_bulk_modulus(C1, C2, C3)
    numerator = sympy.numer(sympy.factor(sympy.together(t_K.subs(kappa_0, k))))
    # G0 > 0 and 4 G0 + 3 kappa > 0 cannot vanish: the condition is the remaining factor.
    never_zero = (G_0, 4 * G_0 + 3 * k)
    factors = [f for f, _ in sympy.factor_list(numerator, G_0)[1]
               if f.has(G_0) and not any(sympy.simplify(f / z).is_constant(G_0) for z in never_zero)]
    if len(factors) != 1:
        raise AssertionError(f"expected one G0-dependent factor in the self-consistency condition, got {factors}")
    return sympy.expand(factors[0])


@lru_cache(maxsize=None)
def hershey_kroner_polynomial(kind):
    """The self-consistent condition for the packing as a polynomial in g = G/kappa, rational in alpha* (Section 3).

    >>> hershey_kroner_polynomial("sc")
    Poly(16*g**3 + 30*g**2 - 63*g*alpha_star - 27*alpha_star, g, alpha_star, domain='QQ')
    """
    C = cubic_moduli_alpha_star(kind)
    k = self_consistent_bulk_modulus(C["C1"], C["C2"], C["C3"])
    H = sympy.Poly(sympy.expand(self_consistent_shear_polynomial(C["C1"], C["C2"], C["C3"]).subs(G_0, g * k)), g)
    monic = sympy.Poly(sympy.cancel(H.as_expr() / H.LC()), g, alpha_star, domain="QQ")
    return monic.clear_denoms()[1].primitive()[1]


# ----------------------------------------------------------------------------- moduli and Poisson's ratio


def poisson_from_moduli(kappa_value, G_value):
    """Poisson's ratio of an isotropic solid, nu = (3 kappa - 2 G)/(2 (3 kappa + G)).

    >>> poisson_from_moduli(1, sympy.Rational(3, 5))
    1/4
    """
    return (3 * kappa_value - 2 * G_value) / (2 * (3 * kappa_value + G_value))


def shear_from_poisson(kappa_value, nu_value):
    """The shear modulus of an isotropic solid of bulk modulus kappa and Poisson's ratio nu, 3 kappa (1 - 2 nu)/(2 (1 + nu)).

    >>> shear_from_poisson(1, sympy.Rational(1, 4))
    3/5
    """
    return 3 * kappa_value * (1 - 2 * nu_value) / (2 * (1 + nu_value))


@lru_cache(maxsize=None)
def bulk_modulus(kind, scheme="voigt"):
    """kappa of the packing under the scheme, in K_n and R, with xi kept (Eq. 9).

    >>> bulk_modulus("sc")
    K_n/(6*R)
    """
    check_scheme(scheme)
    C = cubic_moduli_with_xi(kind)
    if scheme == "voigt":
        return voigt_moduli(C["C1"], C["C2"], C["C3"])[0]
    if scheme == "reuss":
        return reuss_moduli(C["C1"], C["C2"], C["C3"])[0]
    return self_consistent_bulk_modulus(C["C1"], C["C2"], C["C3"])


@lru_cache(maxsize=None)
def poisson_ratio_expression(kind, scheme):
    """nu(alpha*) in closed form: Voigt (Eq. 10) or Reuss (Eqs. 11-13); the self-consistent map is implicit.

    >>> poisson_ratio_expression("sc", "voigt")
    -(alpha_star - 1)/(alpha_star + 4)
    """
    check_scheme(scheme)
    lattice.check_kind(kind)
    if scheme == "self-consistent":
        raise ValueError("the self-consistent nu(alpha*) solves a cubic and has no concise closed form: "
                         "use self_consistent_inverse(kind) (alpha* as a function of nu, Eqs. 14-16) "
                         "or self_consistent_nu(kind, alpha_star)")
    C = cubic_moduli_alpha_star(kind)
    average = voigt_moduli if scheme == "voigt" else reuss_moduli
    k, G_value = average(C["C1"], C["C2"], C["C3"])
    return sympy.factor(sympy.simplify(poisson_from_moduli(k, G_value)))


@lru_cache(maxsize=None)
def self_consistent_relation(kind):
    """F(alpha*, nu) = 0: the Hershey-Kroner polynomial with g = G/kappa written through nu (Eqs. 14-16).

    >>> self_consistent_relation("sc")
    Poly((4*nu**3 + 5*nu**2 - 2*nu - 3)*alpha_star - 4*nu**3 + 16*nu**2 - 13*nu + 3, alpha_star, domain='ZZ[nu]')
    """
    g_of_nu = shear_from_poisson(1, nu)
    F = sympy.numer(sympy.together(hershey_kroner_polynomial(kind).as_expr().subs(g, g_of_nu)))
    return sympy.Poly(sympy.expand(F), alpha_star).primitive()[1]


def _square_free_sqrt(q):
    """sqrt(q) of a polynomial in nu with the square part of its rational content taken out."""
    content, primitive = sympy.Poly(q, nu).primitive()
    return sympy.sqrt(content) * sympy.sqrt(primitive.as_expr())


def self_consistent_branches(kind):
    """The roots alpha*(nu) of F(alpha*, nu) = 0: one for SC (F linear), the two signs of the root for FCC, BCC.

    >>> self_consistent_branches("sc")
    [(nu - 3)*(2*nu - 1)**2/((nu + 1)**2*(4*nu - 3))]
    """
    F = self_consistent_relation(kind)
    if F.degree() == 1:
        c1, c0 = F.all_coeffs()
        return [sympy.factor(-c0 / c1)]
    if F.degree() != 2:
        raise AssertionError(f"{kind}: the self-consistent relation has degree {F.degree()} in alpha*")
    A, B, C = (sympy.expand(c) for c in F.all_coeffs())
    root = _square_free_sqrt(sympy.expand(B**2 - 4 * A * C))
    return [(-B - root) / (2 * A), (-B + root) / (2 * A)]


def _is_physical(branch):
    return sympy.simplify(branch.subs(nu, 0) - 1) == 0


@lru_cache(maxsize=None)
def self_consistent_inverse(kind):
    """alpha*(nu) of the self-consistent scheme (Eqs. 14-16): the branch through alpha* = 1 at nu = 0.

    >>> self_consistent_inverse("sc")
    (nu - 3)*(2*nu - 1)**2/((nu + 1)**2*(4*nu - 3))
    >>> self_consistent_inverse("sc").subs(nu, 0)
    1
    """
    physical = [b for b in self_consistent_branches(kind) if _is_physical(b)]
    if len(physical) != 1:
        raise AssertionError(f"{kind}: {len(physical)} branches pass through the isotropic grain (alpha* = 1, nu = 0)")
    return physical[0]


def self_consistent_other_branch(kind):
    """The root of F(alpha*, nu) = 0 that is not the physical one (None for SC, whose F is linear in alpha*).

    >>> self_consistent_other_branch("sc") is None
    True
    """
    others = [b for b in self_consistent_branches(kind) if not _is_physical(b)]
    return others[0] if others else None


# ----------------------------------------------------------------------------- the self-consistent forward map


def self_consistent_shear_ratio_exact(kind, alpha_star_value):
    """g = G/kappa for a rational alpha*: the largest real root of the Hershey-Kroner polynomial (exact).

    >>> self_consistent_shear_ratio_exact("sc", 1)  # alpha* = 1: an isotropic grain, nu = 0
    3/2
    """
    value = sympy.nsimplify(alpha_star_value, rational=True)
    check_alpha_star(value)
    H = sympy.Poly(hershey_kroner_polynomial(kind).as_expr().subs(alpha_star, value), g)
    return max(H.real_roots())


def self_consistent_nu_exact(kind, alpha_star_value):
    """nu for a rational alpha*, exactly: nu = (3 - 2 g)/(2 (3 + g)) at the largest real root g.

    >>> self_consistent_nu_exact("sc", 1)
    0
    """
    return sympy.simplify(poisson_from_moduli(1, self_consistent_shear_ratio_exact(kind, alpha_star_value)))


@lru_cache(maxsize=None)
def _hershey_kroner_coefficients(kind):
    H = sympy.Poly(hershey_kroner_polynomial(kind).as_expr(), g)
    return sympy.lambdify(alpha_star, H.all_coeffs(), "math")


def self_consistent_shear_ratio(kind, alpha_star_value):
    """g = G/kappa for alpha* >= 0: the largest real root of the cubic, its unique positive root when alpha* > 0.

    >>> round(self_consistent_shear_ratio("sc", 1), 6)
    1.5
    """
    a = check_alpha_star(alpha_star_value)
    coefficients = np.array(_hershey_kroner_coefficients(lattice.check_kind(kind))(a), dtype=float)
    roots = np.roots(coefficients)
    real = roots[np.abs(roots.imag) <= 1e-9 * max(1.0, np.abs(roots).max())].real
    root = float(real.max())
    slope_coefficients = np.polyder(coefficients)
    for _ in range(3):  # polish the root by Newton steps on the same polynomial
        slope = np.polyval(slope_coefficients, root)
        if slope == 0:
            break
        root -= np.polyval(coefficients, root) / slope
    return max(float(root), 0.0)


def self_consistent_nu(kind, alpha_star_value):
    """Self-consistent nu(alpha*) (the forward map of Eqs. 14-16), from the largest real root g = G/kappa.

    >>> round(self_consistent_nu("sc", 0.5), 6)
    0.128739
    """
    return float(poisson_from_moduli(1.0, self_consistent_shear_ratio(kind, alpha_star_value)))


@lru_cache(maxsize=None)
def self_consistent_nu_max(kind):
    """The upper end of the physical nu range of the self-consistent scheme: nu at alpha* = 0 (exact).

    >>> self_consistent_nu_max("sc")
    1/2
    """
    return self_consistent_nu_exact(kind, 0)


def self_consistent_domain(kind):
    """(nu_min, nu_max): the inverse Eqs. (14)-(16) gives the physical alpha* >= 0 for nu_min < nu <= nu_max.

    >>> self_consistent_domain("sc")
    (-1, 1/2)
    """
    return sympy.Integer(-1), self_consistent_nu_max(kind)


@lru_cache(maxsize=None)
def _inverse_function(kind):
    return sympy.lambdify(nu, self_consistent_inverse(kind), "math")


def self_consistent_alpha_star(kind, nu_value):
    """alpha* for a Poisson's ratio in the physical range -1 < nu <= nu(alpha* = 0) (Eqs. 14-16, numerically).

    >>> round(self_consistent_alpha_star("sc", self_consistent_nu("sc", 0.5)), 6)
    0.5
    """
    lattice.check_kind(kind)
    low, high = self_consistent_domain(kind)
    if isinstance(nu_value, bool) or not isinstance(nu_value, (numbers.Real, sympy.Number)) or math.isnan(float(nu_value)):
        raise ValueError(f"nu = {nu_value!r} must be a real number with {float(low)} < nu <= {float(high):.6f}")
    value = float(nu_value)
    if not float(low) < value <= float(high) + 1e-15:
        raise ValueError(f"nu = {value!r} is outside the domain of the self-consistent {kind.upper()} inverse: "
                         f"{float(low)} < nu <= {float(high):.6f} (nu at alpha* = 0) gives alpha* >= 0")
    return max(float(_inverse_function(kind)(min(value, float(high)))), 0.0)


# ----------------------------------------------------------------------------- one numeric entry point


@lru_cache(maxsize=None)
def _closed_form_function(kind, scheme):
    return sympy.lambdify(alpha_star, poisson_ratio_expression(kind, scheme), "math")


def poisson_ratio(kind, scheme, alpha_star_value):
    """nu of the packing under the scheme at alpha* = xi K_t/K_n >= 0 (Eqs. 10-16), as a float.

    >>> round(poisson_ratio("sc", "voigt", 0.5), 6), round(poisson_ratio("sc", "self-consistent", 0.5), 6)
    (0.111111, 0.128739)
    """
    lattice.check_kind(kind)
    check_scheme(scheme)
    a = check_alpha_star(alpha_star_value)
    if scheme == "self-consistent":
        return self_consistent_nu(kind, a)
    return float(_closed_form_function(kind, scheme)(a))


def isotropic_moduli(C, scheme):
    """(kappa, G) of a 6 x 6 Voigt-notation cubic stiffness under the scheme (ValueError if C is not cubic).

    >>> C = sympy.diag(2, 2, 2, 1, 1, 1) + sympy.diag(sympy.ones(3, 3), sympy.zeros(3, 3))  # C1 = 3, C2 = C3 = 1
    >>> isotropic_moduli(C, "voigt")
    (5/3, 1)
    """
    check_scheme(scheme)
    constants = moduli.cubic_constants(C)
    C1, C2, C3 = constants["C1"], constants["C2"], constants["C3"]
    if scheme == "voigt":
        return voigt_moduli(C1, C2, C3)
    if scheme == "reuss":
        return reuss_moduli(C1, C2, C3)
    if any(sympy.sympify(c).free_symbols for c in (C1, C2, C3)):
        raise ValueError("the self-consistent shear modulus of a symbolic stiffness is a root of a cubic: "
                         "give numbers, or use hershey_kroner_polynomial(kind)")
    C1, C2, C3 = (sympy.nsimplify(c, rational=True) for c in (C1, C2, C3))
    k = self_consistent_bulk_modulus(C1, C2, C3)
    H = sympy.Poly(self_consistent_shear_polynomial(C1, C2, C3), G_0)
    return k, max(r for r in H.nroots(n=30) if r.is_real)


# ----------------------------------------------------------------------------- monotonicity in alpha*


def closed_form_is_decreasing(kind, scheme):
    """True if d nu/d alpha* < 0 for every alpha* >= 0 (Eqs. 10-13): no positive coefficient in its numerator.

    >>> closed_form_is_decreasing("sc", "voigt")
    True
    """
    numerator, denominator = sympy.fraction(sympy.factor(sympy.diff(poisson_ratio_expression(kind, scheme), alpha_star)))
    top = sympy.Poly(sympy.expand(numerator), alpha_star).all_coeffs()
    bottom = sympy.Poly(sympy.expand(denominator), alpha_star).all_coeffs()
    return all(c <= 0 for c in top) and any(c < 0 for c in top) and all(c >= 0 for c in bottom) and bottom[-1] > 0


def self_consistent_critical_points(kind):
    """Real nu in -1 < nu < nu(alpha* = 0) where d alpha*/d nu could vanish: roots of Res_alpha*(F, dF/dnu).

    >>> self_consistent_critical_points("sc")
    []
    """
    F = self_consistent_relation(kind).as_expr()
    resultant = sympy.Poly(sympy.resultant(F, sympy.diff(F, nu), alpha_star), nu)
    low, high = self_consistent_domain(kind)
    return [r for r in resultant.real_roots() if low < r < high]


def self_consistent_discriminant_roots(kind):
    """Real nu in the open physical range where the two branches of Eqs. (14)-(15) meet (none for SC).

    >>> self_consistent_discriminant_roots("sc")
    []
    """
    F = self_consistent_relation(kind)
    if F.degree() == 1:
        return []
    A, B, C = F.all_coeffs()
    low, high = self_consistent_domain(kind)
    return [r for r in sympy.Poly(sympy.expand(B**2 - 4 * A * C), nu).real_roots() if low < r < high]


def self_consistent_is_decreasing(kind):
    """True if alpha*(nu), hence nu(alpha*), strictly decreases over the physical range of Eqs. (14)-(16).

    >>> self_consistent_is_decreasing("sc")
    True
    """
    if self_consistent_critical_points(kind) or self_consistent_discriminant_roots(kind):
        return False
    slope_at_zero = sympy.diff(self_consistent_inverse(kind), nu).subs(nu, 0)
    return bool(sympy.simplify(slope_at_zero) < 0)


def is_decreasing(kind, scheme):
    """True if the scheme's nu strictly decreases as alpha* grows (so xi < 1 raises nu, Section 3).

    >>> is_decreasing("sc", "reuss")
    True
    """
    if check_scheme(scheme) == "self-consistent":
        return self_consistent_is_decreasing(kind)
    return closed_form_is_decreasing(kind, scheme)
