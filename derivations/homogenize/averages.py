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

__all__ = ["SCHEMES", "kappa", "G", "kappa_0", "G_0", "g", "check_scheme", "check_alpha_star",
           "cubic_moduli_with_xi", "cubic_moduli_alpha_star", "effective_alpha", "voigt_moduli",
           "reuss_moduli", "poisson_from_moduli", "shear_from_poisson"]

SCHEMES = ("voigt", "reuss", "self-consistent")

#: Isotropic bulk and shear moduli of the aggregate, and of the matrix C0 of the self-consistent scheme.
kappa, G = sympy.symbols("kappa G", positive=True)


kappa_0, G_0 = sympy.symbols("kappa_0 G_0", positive=True)


#: The self-consistent shear modulus over the bulk modulus, g = G / kappa.
g = sympy.Symbol("g", real=True)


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
