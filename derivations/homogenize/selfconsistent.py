"""The Hershey-Kroner self-consistent scheme (Eqs. 14-16): the T-matrix average, its cubic in g = G/kappa, its branches and forward map.

>>> self_consistent_inverse("sc").subs(nu, 0)
1
"""
import math
from functools import lru_cache

import numpy as np
import sympy

from .. import lattice, tensors
from ..symbols import alpha_star, nu
from ..tensors import check_number
from .closed_forms import self_consistent_alpha_star
from .averages import (G_0, check_alpha_star, check_cubic_grain, cubic_moduli_alpha_star, g, kappa_0,
                       poisson_from_moduli, shear_from_poisson)

__all__ = ["t_matrix_average", "self_consistent_bulk_modulus", "self_consistent_shear_polynomial",
           "hershey_kroner_polynomial", "self_consistent_relation", "self_consistent_branches",
           "self_consistent_inverse", "self_consistent_other_branch", "self_consistent_shear_ratio_exact",
           "self_consistent_nu_exact", "self_consistent_shear_ratio", "self_consistent_nu",
           "self_consistent_nu_max", "self_consistent_domain", "self_consistent_alpha_star",
           "self_consistent_critical_points", "self_consistent_discriminant_roots",
           "self_consistent_is_decreasing"]

def t_matrix_average(C1, C2, C3, *, kappa0=kappa_0, G0=G_0):
    """Isotropic parts (t_J, t_K) of <(C - C0) : [I + P : (C - C0)]^-1> for the cubic grain in the matrix C0.

    C, C0 and P are all combinations of the orthogonal projectors J, K_a, K_b
    (checked by ``tensors.cubic_eigenvalues``), so the product and inverse act
    on their three eigenvalues one by one. Numbers must be finite, and the matrix
    strongly elliptic, G0 > 0 and 3 kappa0 + 4 G0 > 0 (``tensors.polarization_tensor``).

    >>> t_matrix_average(3, 1, 1, kappa0=sympy.Rational(5, 3), G0=1)  # an isotropic grain in a matrix of its own moduli
    (0, 0)
    """
    for value, name in ((C1, "C1"), (C2, "C2"), (C3, "C3"), (kappa0, "kappa0"), (G0, "G0")):
        check_number(value, name)
    return _t_isotropic(C1, C2, C3, kappa0, G0, 0), _t_isotropic(C1, C2, C3, kappa0, G0, 1)


@lru_cache(maxsize=None, typed=True)
def _polarization_eigenvalues(kappa0, G0):
    """(p_J, p_a, p_b) of the matrix's polarization tensor, derived once per matrix (about a second for the symbols)."""
    return tensors.cubic_eigenvalues(tensors.polarization_tensor(kappa0, G0))


@lru_cache(maxsize=None, typed=True)  # typed: a float grain is not the exact one (tensors.cubic_eigenvalues refuses it)
def _t_eigenvalues(C1, C2, C3, kappa0, G0):
    """(t_J, t_a, t_b): the eigenvalues of the grain's T-matrix, (c - c0)/(1 + p (c - c0)) one by one, factored."""
    p = _polarization_eigenvalues(kappa0, G0)  # first: it checks the matrix
    c = tensors.cubic_eigenvalues(tensors.cubic_stiffness(C1, C2, C3))
    c0 = tensors.cubic_eigenvalues(tensors.isotropic_stiffness(kappa0, G0))
    t = tuple(sympy.factor((ci - c0i) / (1 + pi * (ci - c0i))) for ci, c0i, pi in zip(c, c0, p))
    for value, name in zip(t, ("m_J", "m_a", "m_b")):  # as tensors.from_cubic_eigenvalues checks them
        check_number(value, name)
    return t


def _isotropic_part_of_eigenvalues(t):
    """(a, b) of ``tensors.isotropic_part(tensors.from_cubic_eigenvalues(t))`` before its simplify, with no 6 x 6 matrix.

    X = t_J J + t_a K_a + t_b K_b, with J, K_a, K_b orthogonal projectors (E::F = 0 for E != F, E::E = trace E = 1, 2, 3)
    and K = I - J = K_a + K_b, so that
        a = J::X = t_J (J::J) = t_J,   b = K::X / 5 = (t_a K_a::K_a + t_b K_b::K_b) / 5 = (2 t_a + 3 t_b) / 5.
    With exact t the 36-term contractions collect to these very expressions.

    >>> t = sympy.symbols("t_J t_a t_b")
    >>> X, J, K = tensors.from_cubic_eigenvalues(t), tensors.hydrostatic_projector(), tensors.deviatoric_projector()
    >>> _isotropic_part_of_eigenvalues(t) == (tensors.double_contraction(J, X), tensors.double_contraction(K, X) / 5)
    True
    """
    t_J, t_a, t_b = t
    return t_J, (2 * t_a + 3 * t_b) / 5


@lru_cache(maxsize=None, typed=True)
def _t_isotropic(C1, C2, C3, kappa0, G0, part):
    """Part 0 (t_J) or 1 (t_K) of ``t_matrix_average``, simplified as ``tensors.isotropic_part`` simplifies it."""
    return sympy.simplify(_isotropic_part_of_eigenvalues(_t_eigenvalues(C1, C2, C3, kappa0, G0))[part])


def self_consistent_bulk_modulus(C1, C2, C3):
    """The kappa0 that makes the hydrostatic part t_J of the averaged T-matrix vanish (Eq. 9, self-consistent).

    Skipped as a doctest (about a second of symbolic algebra in kappa_0, G_0; the example of
    ``hershey_kroner_polynomial`` runs this function). It is (C1 + 2 C2)/3, as for Voigt and Reuss:

    >>> self_consistent_bulk_modulus(3, 1, 2)  # doctest: +SKIP
    5/3

    A numeric grain must be positive definite (``check_cubic_grain``):

    >>> self_consistent_bulk_modulus(-1, 0, 1)
    Traceback (most recent call last):
    ...
    ValueError: the cubic grain C1 = -1, C2 = 0, C3 = 1 is not stable: its eigenvalue C1 + 2 C2 = -1 must be > 0 (the Reuss and self-consistent averages need a positive-definite grain stiffness; the mechanism limit C1 = C2 or C3 = 0 is a limit of the closed forms in alpha*, e.g. poisson_ratio(kind, scheme, 0))
    """
    return _self_consistent_bulk_modulus(*check_cubic_grain(C1, C2, C3))


@lru_cache(maxsize=None)
def _self_consistent_bulk_modulus(C1, C2, C3):
    t_J = _t_isotropic(C1, C2, C3, kappa_0, G_0, 0)  # t_K is not needed (check_cubic_grain checked the numbers)
    roots = sympy.solve(sympy.numer(sympy.together(t_J)), kappa_0)
    if len(roots) != 1:
        raise AssertionError(f"the hydrostatic self-consistency condition has roots {roots}, expected one")
    return sympy.simplify(roots[0])


def self_consistent_shear_polynomial(C1, C2, C3):
    """The polynomial in G0 whose roots make the deviatoric part t_K vanish, at kappa0 = kappa (Hershey-Kroner).

    Skipped as a doctest (two seconds of symbolic algebra in kappa_0, G_0; the example of
    ``hershey_kroner_polynomial`` runs this function). An isotropic grain gives G0 = C3:

    >>> self_consistent_shear_polynomial(3, 1, 1)  # doctest: +SKIP
    G_0 - 1

    A numeric grain must be positive definite (``check_cubic_grain``): at C3 = 0 or C1 = C2
    the factor G0 that is divided out below is the root, and the polynomial would miss it.

    >>> self_consistent_shear_polynomial(1, 0, 0)
    Traceback (most recent call last):
    ...
    ValueError: the cubic grain C1 = 1, C2 = 0, C3 = 0 is not stable: its eigenvalue C3 = 0 must be > 0 (the Reuss and self-consistent averages need a positive-definite grain stiffness; the mechanism limit C1 = C2 or C3 = 0 is a limit of the closed forms in alpha*, e.g. poisson_ratio(kind, scheme, 0))
    """
    return _self_consistent_shear_polynomial(*check_cubic_grain(C1, C2, C3))


@lru_cache(maxsize=None)
def _self_consistent_shear_polynomial(C1, C2, C3):
    # factor(together(.)) below is a canonical form of the rational function, so t_K need not be simplified first
    t_K = _isotropic_part_of_eigenvalues(_t_eigenvalues(C1, C2, C3, kappa_0, G_0))[1]
    k = self_consistent_bulk_modulus(C1, C2, C3)
    numerator = sympy.numer(sympy.factor(sympy.together(t_K.subs(kappa_0, k))))
    # G0 > 0 and 4 G0 + 3 kappa > 0 cannot vanish: the condition is the remaining factor. A polynomial f is a
    # constant multiple of z exactly when f/z in lowest terms (cancel) is free of G0.
    never_zero = (G_0, 4 * G_0 + 3 * k)
    factors = [f for f, _ in sympy.factor_list(numerator, G_0)[1]
               if f.has(G_0) and all(sympy.cancel(f / z).has(G_0) for z in never_zero)]
    if len(factors) != 1:
        raise AssertionError(f"expected one G0-dependent factor in the self-consistency condition, got {factors}")
    return sympy.expand(factors[0])


def hershey_kroner_polynomial(kind):
    """The self-consistent condition for the packing as a polynomial in g = G/kappa, rational in alpha* (Section 3).

    >>> hershey_kroner_polynomial("sc")
    Poly(16*g**3 + 30*g**2 - 63*g*alpha_star - 27*alpha_star, g, alpha_star, domain='QQ')
    """
    return _hershey_kroner_polynomial(lattice.check_kind(kind))


@lru_cache(maxsize=None)
def _hershey_kroner_polynomial(kind):
    C = cubic_moduli_alpha_star(kind)
    k = self_consistent_bulk_modulus(C["C1"], C["C2"], C["C3"])
    H = sympy.Poly(sympy.expand(self_consistent_shear_polynomial(C["C1"], C["C2"], C["C3"]).subs(G_0, g * k)), g)
    monic = sympy.Poly(sympy.cancel(H.as_expr() / H.LC()), g, alpha_star, domain="QQ")
    return monic.clear_denoms()[1].primitive()[1]


def self_consistent_relation(kind):
    """F(alpha*, nu) = 0: the Hershey-Kroner polynomial with g = G/kappa written through nu (Eqs. 14-16).

    >>> self_consistent_relation("sc")
    Poly((4*nu**3 + 5*nu**2 - 2*nu - 3)*alpha_star - 4*nu**3 + 16*nu**2 - 13*nu + 3, alpha_star, domain='ZZ[nu]')
    """
    return _self_consistent_relation(lattice.check_kind(kind))


@lru_cache(maxsize=None)
def _self_consistent_relation(kind):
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


def self_consistent_inverse(kind):
    """alpha*(nu) of the self-consistent scheme (Eqs. 14-16): the branch through alpha* = 1 at nu = 0.

    >>> self_consistent_inverse("sc")
    (nu - 3)*(2*nu - 1)**2/((nu + 1)**2*(4*nu - 3))
    >>> self_consistent_inverse("sc").subs(nu, 0)
    1
    """
    return _self_consistent_inverse(lattice.check_kind(kind))


@lru_cache(maxsize=None)
def _self_consistent_inverse(kind):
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


def self_consistent_shear_ratio_exact(kind, alpha_star_value):
    """g = G/kappa for a rational alpha*: the largest real root of the Hershey-Kroner polynomial (exact).

    >>> self_consistent_shear_ratio_exact("sc", 1)  # alpha* = 1: an isotropic grain, nu = 0
    3/2
    """
    lattice.check_kind(kind)
    check_alpha_star(alpha_star_value)
    value = sympy.nsimplify(alpha_star_value, rational=True)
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
    if not np.all(np.isfinite(coefficients)):
        raise ValueError(f"the Hershey-Kroner cubic of {kind.upper()} at alpha* = {a!r} has non-finite coefficients "
                         f"{coefficients}: alpha* is too large for floating point")
    roots = np.roots(coefficients)
    real = roots[np.abs(roots.imag) <= 1e-9 * max(1.0, np.abs(roots).max())].real
    if not real.size:
        raise ValueError(f"the Hershey-Kroner cubic of {kind.upper()} at alpha* = {a!r} has no real root "
                         f"(roots {roots}): a cubic always has one, so the coefficients are not trustworthy")
    root = float(real.max())
    slope_coefficients = np.polyder(coefficients)
    for _ in range(3):  # polish the root by Newton steps on the same polynomial
        slope = np.polyval(slope_coefficients, root)
        if slope == 0:
            break
        root -= np.polyval(coefficients, root) / slope
    # For alpha* >= 0 the largest root is >= 0 (0 at alpha* = 0, the mechanism); only round-off may push it below.
    if not (math.isfinite(root) and root >= -1e-9 * max(1.0, abs(float(real.max())))):
        raise ValueError(f"the self-consistent G/kappa of {kind.upper()} at alpha* = {a!r} came out as {root}: "
                         "not a finite non-negative root")
    return max(float(root), 0.0)


def self_consistent_nu(kind, alpha_star_value):
    """Self-consistent nu(alpha*) (the forward map of Eqs. 14-16), from the largest real root g = G/kappa.

    >>> round(self_consistent_nu("sc", 0.5), 6)
    0.128739
    """
    value = float(poisson_from_moduli(1.0, self_consistent_shear_ratio(kind, alpha_star_value)))
    if not -1 < value <= 0.5:
        raise ValueError(f"the self-consistent nu of {kind.upper()} at alpha* = {alpha_star_value!r} came out as "
                         f"{value}, outside -1 < nu <= 1/2")
    return value


def self_consistent_nu_max(kind):
    """The upper end of the physical nu range of the self-consistent scheme: nu at alpha* = 0 (exact).

    >>> self_consistent_nu_max("sc")
    1/2
    """
    return _self_consistent_nu_max(lattice.check_kind(kind))


@lru_cache(maxsize=None)
def _self_consistent_nu_max(kind):
    return self_consistent_nu_exact(kind, 0)


def self_consistent_domain(kind):
    """(nu_min, nu_max): the inverse Eqs. (14)-(16) gives the physical alpha* >= 0 for nu_min < nu <= nu_max.

    >>> self_consistent_domain("sc")
    (-1, 1/2)
    """
    return sympy.Integer(-1), self_consistent_nu_max(kind)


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
