"""Chapter 5, isotropic homogenization (Section 3, Eqs. 9-16).

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
import sympy

from .. import contacts, homogenize, lattice
from ..symbols import D, K_n, R, alpha, alpha_star, beta, xi
from .registry import Claims

CLAIMS = Claims()


_PAIRS = [(kind, scheme) for kind in lattice.KINDS for scheme in homogenize.SCHEMES]


def _one_value(values, what):
    """The common value of a list of exact results (ValueError if they differ)."""
    first = values[0]
    if any(sympy.simplify(v - first) != 0 for v in values[1:]):
        raise ValueError(f"{what} differ: {values}")
    return first


@CLAIMS.computes("s3-alpha-star")
def effective_alpha(claim_id):
    """The effective alpha of Eqs. (5), (7), (8) (the same for the three packings), in alpha = K_t/K_n."""
    values = [homogenize.effective_alpha(kind).subs(homogenize.K_t, alpha * K_n) for kind in lattice.KINDS]
    return sympy.simplify(_one_value(values, "the effective alphas of the three packings"))


@CLAIMS.computes("s3-xi-limits")
def xi_limits(claim_id):
    """alpha* = xi alpha at xi = 1 and xi = 0, as the claim's text."""
    a = effective_alpha("s3-alpha-star")
    return f"xi = 1: alpha_star = {a.subs(xi, 1)}; xi = 0: alpha_star = {a.subs(xi, 0)}"


def kappa_over_beta_D2_Kn(kind, scheme):
    """kappa / (beta D^2 K_n) for the packing and scheme, beta from the ase lattice and D = 2R."""
    return sympy.simplify(homogenize.bulk_modulus(kind, scheme) / (contacts.contact_density(kind, R) * (2 * R) ** 2 * K_n))


@CLAIMS.computes("eq9-kappa")
def bulk_modulus_eq9(claim_id):
    """kappa of every scheme and packing as beta D^2 K_n times the (common) computed factor."""
    factor = _one_value([kappa_over_beta_D2_Kn(kind, scheme) for kind, scheme in _PAIRS], "kappa/(beta D^2 K_n)")
    return factor * beta * D**2 * K_n


@CLAIMS.computes("s3-kappa-indep-xi")
def kappa_independent_of_xi(claim_id):
    """True if no bulk modulus depends on xi (and K_n enters unchanged)."""
    return all(not homogenize.bulk_modulus(kind, scheme).has(xi) for kind, scheme in _PAIRS)


@CLAIMS.computes("s3-xi-not-beta-only")
def xi_not_fixed_by_beta(claim_id):
    """True if kappa (which fixes beta) is free of xi while nu depends on xi, not on beta, for every scheme."""
    nu_free_of_beta = all(not homogenize.poisson_ratio_expression(k, s).has(beta)
                          for k, s in _PAIRS if s != "self-consistent")
    nu_free_of_beta &= all(not homogenize.self_consistent_relation(k).as_expr().has(beta) for k in lattice.KINDS)
    return kappa_independent_of_xi("s3-kappa-indep-xi") and nu_free_of_beta


@CLAIMS.computes("eq10-voigt-nu")
def voigt_nu(claim_id):
    """The Voigt nu(alpha*), the same for FCC, BCC and SC."""
    return _one_value([homogenize.poisson_ratio_expression(k, "voigt") for k in lattice.KINDS], "the Voigt nu")


_REUSS = {"eq11-reuss-fcc": "fcc", "eq12-reuss-bcc": "bcc", "eq13-reuss-sc": "sc"}


@CLAIMS.computes(*_REUSS)
def reuss_nu(claim_id):
    """The Reuss nu(alpha*) of the packing."""
    return homogenize.poisson_ratio_expression(_REUSS[claim_id], "reuss")


_SELF_CONSISTENT = {"eq14-sc-fcc": "fcc", "eq15-sc-bcc": "bcc", "eq16-sc-sc": "sc"}


@CLAIMS.computes(*_SELF_CONSISTENT)
def self_consistent_inverse(claim_id):
    """The physical branch alpha*(nu) of the self-consistent condition of the packing."""
    return homogenize.self_consistent_inverse(_SELF_CONSISTENT[claim_id])


def nu_at_alpha_star(kind, scheme, value):
    """nu at a rational alpha*, exactly (closed forms, or the largest root of the Hershey-Kroner cubic)."""
    if scheme == "self-consistent":
        return homogenize.self_consistent_nu_exact(kind, value)
    return sympy.simplify(homogenize.poisson_ratio_expression(kind, scheme).subs(alpha_star, value))


@CLAIMS.computes("s3-xi0-nu-half")
def nu_at_xi_zero(claim_id):
    """nu of Eqs. (12), (13), (16) at alpha* = 0 (their common value)."""
    values = [nu_at_alpha_star(k, s, 0) for k, s in (("bcc", "reuss"), ("sc", "reuss"), ("sc", "self-consistent"))]
    return _one_value(values, "nu at alpha* = 0 of Eqs. (12), (13), (16)")


@CLAIMS.computes("s3-xi-lt1-raises-nu")
def mechanisms_raise_nu(claim_id):
    """True if every one of Eqs. (10)-(16) strictly decreases in alpha*, so alpha* = xi alpha < alpha raises nu."""
    return all(homogenize.is_decreasing(kind, scheme) for kind, scheme in _PAIRS)


@CLAIMS.computes("s4-xi1-nu0-alpha1")
def nu_zero_at_alpha_one(claim_id):
    """True if all nine relations give nu = 0 exactly at alpha* = 1."""
    return all(nu_at_alpha_star(kind, scheme, 1) == 0 for kind, scheme in _PAIRS)


#: The relations the paper draws in Figs. 8 and 10: Voigt (10), Reuss SC (13), self-consistent BCC (15) and SC (16).
FIGURE_RELATIONS = (("fcc", "voigt"), ("sc", "reuss"), ("bcc", "self-consistent"), ("sc", "self-consistent"))


@CLAIMS.computes("s4-xi-lt1-nu-pos")
def nu_positive_at_alpha_one(claim_id):
    """True if Eqs. (10), (13), (15), (16) decrease in alpha* and vanish at alpha* = 1, so nu > 0 for xi < 1."""
    return all(homogenize.is_decreasing(k, s) and nu_at_alpha_star(k, s, 1) == 0 for k, s in FIGURE_RELATIONS)
