"""Chapter 5, isotropic homogenization: the claims of Section 3 (Eqs. 9-16) from the averages of ``homogenize``.

A *relation* is a (packing, scheme) pair, e.g. ``("sc", "reuss")`` for Eq. (13);
a function that speaks of several takes them as ``relations=`` (default: those of its claim).  The
Reuss and self-consistent equations themselves are ``homogenize``'s
(``poisson_ratio_expression``, ``self_consistent_inverse``) and are registered as they are.

>>> CLAIMS["eq13-reuss-sc"]()
-(alpha_star - 1)/(3*alpha_star + 2)
"""
import sympy

from .. import contacts, homogenize, lattice
from ..symbols import D, K_n, K_t, R, alpha, alpha_star, beta, xi
from .registry import Claims

__all__ = ["CLAIMS", "RELATIONS", "FIGURE_RELATIONS", "EQS_12_13_16", "alpha_star_of_packings", "xi_limits",
           "bulk_modulus_factor", "common_bulk_modulus", "kappa_is_free_of_xi", "xi_not_fixed_by_beta", "voigt_nu",
           "nu_at_alpha_star", "common_nu_at_alpha_star", "mechanisms_raise_nu", "nu_vanishes_at_alpha_star_one",
           "nu_positive_for_xi_below_one"]

CLAIMS = Claims()

#: The nine relations of Eqs. (10)-(16): every packing under every scheme.
RELATIONS = tuple((kind, scheme) for kind in lattice.KINDS for scheme in homogenize.SCHEMES)
#: The relations the paper draws in Figs. 8, 10 and 11: Voigt (10), Reuss SC (13), self-consistent BCC (15) and SC (16).
FIGURE_RELATIONS = tuple(homogenize.FIGURE_RELATIONS.values())
#: The relations the paper says give nu = 1/2 at xi = 0: Reuss BCC (12), Reuss SC (13), self-consistent SC (16).
EQS_12_13_16 = (("bcc", "reuss"), ("sc", "reuss"), ("sc", "self-consistent"))


def _one_value(values, what):
    """The common value of a list of exact results (ValueError if they differ)."""
    first = values[0]
    if any(sympy.simplify(v - first) != 0 for v in values[1:]):
        raise ValueError(f"{what} differ: {values}")
    return first


def alpha_star_of_packings(*, kinds=lattice.KINDS):
    """The effective alpha* of Eqs. (5), (7), (8) in alpha = K_t/K_n, common to the packings (ValueError if not).

    >>> alpha_star_of_packings(kinds=("sc",))
    alpha*xi
    """
    values = [homogenize.effective_alpha(kind).subs(K_t, alpha * K_n) for kind in kinds]
    return sympy.simplify(_one_value(values, "the effective alphas of the packings"))


def xi_limits(*, kinds=lattice.KINDS, xi_values=(1, 0)):
    """alpha* of the packings at each of the xi values, as the claim's text.

    >>> xi_limits(kinds=("sc",))
    'xi = 1: alpha_star = alpha; xi = 0: alpha_star = 0'
    """
    a = alpha_star_of_packings(kinds=kinds)
    return "; ".join(f"xi = {value}: alpha_star = {a.subs(xi, value)}" for value in xi_values)


def bulk_modulus_factor(*, kind, scheme):
    """kappa / (beta D^2 K_n) of the packing under the scheme, beta from the ase lattice and D = 2R.

    >>> bulk_modulus_factor(kind="sc", scheme="voigt")
    1/9
    """
    return sympy.simplify(homogenize.bulk_modulus(kind, scheme) / (contacts.contact_density(kind, R=R) * (2 * R) ** 2 * K_n))


def common_bulk_modulus(*, relations=RELATIONS):
    """kappa of the relations as beta D^2 K_n times their common factor, Eq. (9) (ValueError if the factors differ).

    >>> common_bulk_modulus(relations=[("sc", "voigt"), ("sc", "reuss")])
    D**2*K_n*beta/9
    """
    factor = _one_value([bulk_modulus_factor(kind=k, scheme=s) for k, s in relations], "kappa/(beta D^2 K_n)")
    return factor * beta * D**2 * K_n


def kappa_is_free_of_xi(*, relations=RELATIONS):
    """True if no bulk modulus of the relations depends on xi.

    >>> kappa_is_free_of_xi(relations=[("sc", "voigt")])
    True
    """
    return all(not homogenize.bulk_modulus(kind, scheme).has(xi) for kind, scheme in relations)


def _nu_is_free_of_beta(kind, scheme):
    """True if the relation's nu (for the self-consistent scheme: its implicit relation F(alpha*, nu)) lacks beta."""
    if scheme == "self-consistent":
        return not homogenize.self_consistent_relation(kind).as_expr().has(beta)
    return not homogenize.poisson_ratio_expression(kind, scheme).has(beta)


def xi_not_fixed_by_beta(*, relations=RELATIONS):
    """True if kappa (which fixes beta) is free of xi while nu is free of beta, for every relation.

    >>> xi_not_fixed_by_beta(relations=[("sc", "voigt")])
    True
    """
    return kappa_is_free_of_xi(relations=relations) and all(_nu_is_free_of_beta(k, s) for k, s in relations)


def voigt_nu(*, kinds=lattice.KINDS):
    """The Voigt nu(alpha*), Eq. (10), common to the packings (ValueError if not).

    >>> voigt_nu(kinds=("sc",))
    -(alpha_star - 1)/(alpha_star + 4)
    """
    return _one_value([homogenize.poisson_ratio_expression(k, "voigt") for k in kinds], "the Voigt nu")


def nu_at_alpha_star(*, kind, scheme, value):
    """nu of the relation at a rational alpha*, exactly (closed forms, or the largest root of the Hershey-Kroner cubic).

    >>> nu_at_alpha_star(kind="sc", scheme="reuss", value=0)
    1/2
    """
    if scheme == "self-consistent":
        return homogenize.self_consistent_nu_exact(kind, value)
    return sympy.simplify(homogenize.poisson_ratio_expression(kind, scheme).subs(alpha_star, value))


def common_nu_at_alpha_star(*, value, relations):
    """The common nu of the relations at alpha* = value (ValueError if they differ).

    >>> common_nu_at_alpha_star(value=1, relations=[("sc", "voigt"), ("sc", "reuss")])
    0
    """
    values = [nu_at_alpha_star(kind=k, scheme=s, value=value) for k, s in relations]
    return _one_value(values, f"nu at alpha* = {value} of {list(relations)}")


def mechanisms_raise_nu(*, relations=RELATIONS):
    """True if every relation strictly decreases in alpha*, so alpha* = xi alpha < alpha raises nu.

    >>> mechanisms_raise_nu(relations=[("sc", "voigt"), ("sc", "reuss")])
    True
    """
    return all(homogenize.is_decreasing(kind, scheme) for kind, scheme in relations)


def nu_vanishes_at_alpha_star_one(*, relations=RELATIONS):
    """True if every relation gives nu = 0 exactly at alpha* = 1.

    >>> nu_vanishes_at_alpha_star_one(relations=[("sc", "voigt"), ("sc", "reuss")])
    True
    """
    return all(nu_at_alpha_star(kind=kind, scheme=scheme, value=1) == 0 for kind, scheme in relations)


def nu_positive_for_xi_below_one(*, relations=FIGURE_RELATIONS):
    """True if every relation decreases in alpha* and vanishes at alpha* = 1, so nu > 0 at alpha = 1 for xi < 1.

    >>> nu_positive_for_xi_below_one(relations=[("sc", "reuss")])
    True
    """
    return mechanisms_raise_nu(relations=relations) and nu_vanishes_at_alpha_star_one(relations=relations)


CLAIMS.add("s3-alpha-star", lambda: alpha_star_of_packings())
CLAIMS.add("s3-xi-limits", lambda: xi_limits())
CLAIMS.add("eq9-kappa", lambda: common_bulk_modulus())
CLAIMS.add("s3-kappa-indep-xi", lambda: kappa_is_free_of_xi())
CLAIMS.add("s3-xi-not-beta-only", lambda: xi_not_fixed_by_beta())
CLAIMS.add("eq10-voigt-nu", lambda: voigt_nu())
CLAIMS.add("eq11-reuss-fcc", lambda: homogenize.poisson_ratio_expression("fcc", "reuss"))
CLAIMS.add("eq12-reuss-bcc", lambda: homogenize.poisson_ratio_expression("bcc", "reuss"))
CLAIMS.add("eq13-reuss-sc", lambda: homogenize.poisson_ratio_expression("sc", "reuss"))
CLAIMS.add("eq14-sc-fcc", lambda: homogenize.self_consistent_inverse("fcc"))
CLAIMS.add("eq15-sc-bcc", lambda: homogenize.self_consistent_inverse("bcc"))
CLAIMS.add("eq16-sc-sc", lambda: homogenize.self_consistent_inverse("sc"))
CLAIMS.add("s3-xi0-nu-half", lambda: common_nu_at_alpha_star(value=0, relations=EQS_12_13_16))
CLAIMS.add("s3-xi-lt1-raises-nu", lambda: mechanisms_raise_nu())
CLAIMS.add("s4-xi1-nu0-alpha1", lambda: nu_vanishes_at_alpha_star_one())
CLAIMS.add("s4-xi-lt1-nu-pos", lambda: nu_positive_for_xi_below_one())
