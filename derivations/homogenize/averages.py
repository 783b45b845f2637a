"""The grains of Section 3 (Eqs. 5, 7, 8 with xi) and the Voigt and Reuss averages; the isotropic moduli' algebra.

>>> voigt_moduli(3, 1, 2)
(5/3, 8/5)
"""
import math
import numbers
from functools import lru_cache

import sympy

from .. import lattice, moduli, tensors
from ..symbols import K_n, K_t, alpha_star, xi
from ..tensors import check_number
from .closed_forms import SCHEMES, check_scheme  # re-exported: the numerical path needs them without sympy

__all__ = ["SCHEMES", "kappa", "G", "kappa_0", "G_0", "g", "check_scheme", "check_alpha_star", "check_cubic_grain",
           "cubic_moduli_with_xi", "cubic_moduli_alpha_star", "effective_alpha", "voigt_moduli",
           "reuss_moduli", "poisson_from_moduli", "shear_from_poisson"]


#: Isotropic bulk and shear moduli of the aggregate, and of the matrix C0 of the self-consistent scheme.
kappa, G = sympy.symbols("kappa G", positive=True)


kappa_0, G_0 = sympy.symbols("kappa_0 G_0", positive=True)


#: The self-consistent shear modulus over the bulk modulus, g = G / kappa.
g = sympy.Symbol("g", real=True)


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


def check_cubic_grain(C1, C2, C3, *, definite=True):
    """(C1, C2, C3) unchanged if the cubic grain they describe is stable, else a ValueError saying which eigenvalue fails.

    The eigenvalues of a cubic stiffness are C1 + 2 C2 (bulk), C1 - C2 and 2 C3 (the two
    shears). ``definite``: all three > 0, as the Reuss compliance and the self-consistent
    scheme need; otherwise the shears may vanish (the mechanism limit xi = 0 of Eqs. 7, 8),
    as the Voigt average allows. Only numbers are checked (each must be finite);
    a symbolic grain passes.

    >>> check_cubic_grain(3, 1, 2)
    (3, 1, 2)
    >>> check_cubic_grain(1, 1, 1)
    Traceback (most recent call last):
    ...
    ValueError: the cubic grain C1 = 1, C2 = 1, C3 = 1 is not stable: its eigenvalue C1 - C2 = 0 must be > 0 (the Reuss and self-consistent averages need a positive-definite grain stiffness; the mechanism limit C1 = C2 or C3 = 0 is a limit of the closed forms in alpha*, e.g. poisson_ratio(kind, scheme, 0))
    """
    values = [check_number(c, name) for c, name in ((C1, "C1"), (C2, "C2"), (C3, "C3"))]
    if any(isinstance(c, sympy.Basic) and not c.is_number for c in values):
        return C1, C2, C3
    C1f, C2f, C3f = (float(c) for c in values)
    eigen = (("C1 + 2 C2", C1f + 2 * C2f, True), ("C1 - C2", C1f - C2f, definite), ("C3", C3f, definite))
    for name, value, strict in eigen:
        if not (value > 0 if strict else value >= 0):
            why = ("the Reuss and self-consistent averages need a positive-definite grain stiffness; the mechanism "
                   "limit C1 = C2 or C3 = 0 is a limit of the closed forms in alpha*, e.g. poisson_ratio(kind, scheme, 0)"
                   if definite else "a stable grain has a positive bulk eigenvalue and non-negative shear eigenvalues")
            raise ValueError(f"the cubic grain C1 = {C1}, C2 = {C2}, C3 = {C3} is not stable: its eigenvalue "
                             f"{name} = {value:g} must be {'>' if strict else '>='} 0 ({why})")
    return C1, C2, C3


def cubic_moduli_with_xi(kind):
    """C1, C2, C3 with rotation mechanisms: Eqs. (1)-(3) with K_t -> xi K_t (Eqs. 5, 7, 8).

    >>> cubic_moduli_with_xi("sc")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_t*xi/(4*R)}
    """
    return _cubic_moduli_with_xi(lattice.check_kind(kind))


@lru_cache(maxsize=None)
def _cubic_moduli_with_xi(kind):
    return {name: sympy.simplify(C.subs(K_t, xi * K_t)) for name, C in _cubic_moduli_affine(kind).items()}


@lru_cache(maxsize=None)
def _cubic_moduli_affine(kind):
    """``moduli.cubic_moduli_affine(kind)``, derived once per packing; read here, never handed out."""
    return moduli.cubic_moduli_affine(kind)


def cubic_moduli_alpha_star(kind):
    """C1, C2, C3 in K_n and alpha* = xi K_t/K_n: xi and K_t enter only as that product (Section 3).

    >>> cubic_moduli_alpha_star("sc")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_n*alpha_star/(4*R)}
    """
    return _cubic_moduli_alpha_star(lattice.check_kind(kind))


@lru_cache(maxsize=None)
def _cubic_moduli_alpha_star(kind):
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
    lattice.check_kind(kind)
    a = sympy.Symbol("a", nonnegative=True)
    with_xi = cubic_moduli_with_xi(kind)
    without = {name: C.subs(K_t, a * K_n) for name, C in _cubic_moduli_affine(kind).items()}
    solutions = sympy.solve([without[c] - with_xi[c] for c in with_xi], a, dict=True)
    if len(solutions) != 1:
        raise AssertionError(f"{kind}: no unique effective alpha ({solutions})")
    return sympy.simplify(solutions[0][a])


def voigt_moduli(C1, C2, C3):
    """(kappa, G) of the orientation average of the cubic stiffness (Voigt 1928; Part I Section 3).

    >>> voigt_moduli(3, 1, 2)  # kappa = (C1 + 2 C2)/3, G = (C1 - C2 + 3 C3)/5
    (5/3, 8/5)

    A numeric grain must be stable, its shears possibly zero (``check_cubic_grain(..., definite=False)``).
    """
    check_cubic_grain(C1, C2, C3, definite=False)
    a, b = tensors.isotropic_part(tensors.cubic_stiffness(C1, C2, C3))
    return sympy.simplify(a / 3), sympy.simplify(b / 2)


def reuss_moduli(C1, C2, C3):
    """(kappa, G) of the orientation average of the cubic compliance (Reuss 1929; Part I Section 3).

    >>> reuss_moduli(3, 1, 2)  # G = 5 / (4/(C1 - C2) + 3/C3)
    (5/3, 10/7)

    The compliance exists for a positive-definite grain only (``check_cubic_grain``).
    """
    check_cubic_grain(C1, C2, C3)
    a, b = tensors.isotropic_part(_cubic_compliance(C1, C2, C3))
    return sympy.simplify(1 / (3 * a)), sympy.simplify(1 / (2 * b))


def _cubic_compliance(C1, C2, C3):
    """``tensors.cubic_stiffness(C1, C2, C3).inv()``, entry for entry, eliminating two 3 x 3 blocks where sympy is slow.

    sympy inverts over a polynomial domain when it finds one (fast), else (the sqrt(2), sqrt(3) of BCC and FCC) by
    Gauss-Jordan elimination of [C | I] with simplification. The stiffness is block diagonal, diag(A, 2 C3 I3): the
    elimination never combines a row of one block with a row of the other (their entries in each other's columns are
    0, and a 0 is skipped), so it yields diag(A^-1, (2 C3 I3)^-1) with each block eliminated as in the whole.

    >>> C = (2 * sympy.sqrt(2), sympy.sqrt(2), 1)  # no polynomial domain: the elimination
    >>> _cubic_compliance(*C) == tensors.cubic_stiffness(*C).inv()
    True
    """
    C = tensors.cubic_stiffness(C1, C2, C3)
    if not C.to_DM().domain.is_EXRAW:
        return C.inv()
    return sympy.diag(C[:3, :3].inv(method="GE"), C[3:, 3:].inv(method="GE"))


def poisson_from_moduli(kappa_value, G_value):
    """Poisson's ratio of an isotropic solid, nu = (3 kappa - 2 G)/(2 (3 kappa + G)).

    >>> poisson_from_moduli(1, sympy.Rational(3, 5))
    1/4

    Numbers: kappa > 0 and G >= 0 (G = 0 is the fluid limit, nu = 1/2).
    """
    check_number(kappa_value, "kappa", low=0, low_open=True, fix="a stable isotropic solid has kappa > 0")
    check_number(G_value, "G", low=0, fix="a stable isotropic solid has G >= 0 (G = 0: a fluid, nu = 1/2)")
    return (3 * kappa_value - 2 * G_value) / (2 * (3 * kappa_value + G_value))


def shear_from_poisson(kappa_value, nu_value):
    """The shear modulus of an isotropic solid of bulk modulus kappa and Poisson's ratio nu, 3 kappa (1 - 2 nu)/(2 (1 + nu)).

    >>> shear_from_poisson(1, sympy.Rational(1, 4))
    3/5

    Numbers: kappa > 0 and -1 < nu <= 1/2 (nu = -1 is the pole of the formula; nu = 1/2 gives G = 0).
    """
    check_number(kappa_value, "kappa", low=0, low_open=True, fix="a stable isotropic solid has kappa > 0")
    check_number(nu_value, "nu", low=-1, high=0.5, low_open=True,
                 fix="a stable isotropic solid has -1 < nu <= 1/2; nu = -1 is the pole of 1/(1 + nu)")
    return 3 * kappa_value * (1 - 2 * nu_value) / (2 * (1 + nu_value))
