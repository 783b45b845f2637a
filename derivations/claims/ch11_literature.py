"""Chapter 11, the literature and the experiments (Section 5: Hertz-Mindlin, glass beads, Walton, Chang, Cambou).

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
import sympy

from .. import homogenize, literature, tensors
from ..symbols import alpha, alpha_star, mu
from .ch05_homogenization import FIGURE_RELATIONS, nu_at_alpha_star, reuss_nu, voigt_nu
from .registry import Claims

CLAIMS = Claims()


#: The grain Poisson's ratios Section 5 assumes (inputs): quartz nu_s ~ 0.3, glass nu_s ~ 0.2.
NU_S_QUARTZ, NU_S_GLASS = sympy.Rational(3, 10), sympy.Rational(2, 10)


def paper_input(claim_id):
    """A value the paper states and then uses as an input (alpha ~ 0.9, xi = 0.55, the measured 0.15), from the ledger."""
    from .. import ledger  # (temporary: the stated inputs move out of the ledger)

    return ledger.claim(claim_id).value


@CLAIMS.computes("s5-hm-alpha")
def hertz_mindlin_alpha(claim_id):
    """K_t/K_n from the Hertz normal and Mindlin tangential stiffnesses of two equal spheres."""
    return literature.hertz_mindlin_alpha()


_HM_BOUNDS = {
    "s5-hm-alpha-min": (sympy.Integer(-1), sympy.Rational(1, 2), 0),
    "s5-hm-alpha-max-stable": (sympy.Integer(-1), sympy.Rational(1, 2), 1),
    "s5-hm-alpha-max-nonneg": (sympy.Integer(0), sympy.Rational(1, 2), 1),
}


@CLAIMS.computes(*_HM_BOUNDS)
def hertz_mindlin_bound(claim_id):
    """The smallest or largest Hertz-Mindlin alpha over the grain Poisson's ratio range."""
    low, high, which = _HM_BOUNDS[claim_id]
    return literature.hertz_mindlin_alpha_range(low, high)[which]


@CLAIMS.computes("s5-quartz-alpha", "s5-glass-alpha")
def hertz_mindlin_alpha_of(claim_id):
    """The Hertz-Mindlin alpha of quartz (nu_s = 0.3) or glass (nu_s = 0.2), as a float."""
    nu_grain = NU_S_QUARTZ if claim_id == "s5-quartz-alpha" else NU_S_GLASS
    return float(literature.hertz_mindlin_alpha().subs(literature.nu_s, nu_grain))


def figure_predictions(xi_value, alpha_value):
    """nu of Eqs. (10), (13), (15), (16) at alpha* = xi alpha, floats."""
    a = float(xi_value) * float(alpha_value)
    return [homogenize.poisson_ratio(kind, scheme, a) for kind, scheme in FIGURE_RELATIONS]


@CLAIMS.computes("s5-glass-xi1-nu", "s5-glass-xi1-nu-lo", "s5-xi055-nu-lo", "s5-xi055-nu-hi")
def glass_bead_prediction(claim_id):
    """The highest or lowest of the four predictions at the glass-bead alpha ~ 0.9, with xi = 1 or xi = 0.55."""
    xi_value = 1 if claim_id.startswith("s5-glass-xi1") else paper_input("s4-xi-spec3")
    values = figure_predictions(xi_value, paper_input("s5-glass-alpha"))
    return min(values) if claim_id.endswith("-lo") else max(values)


@CLAIMS.computes("s5-seven-times")
def seven_times(claim_id):
    """True if the measured 0.15 exceeds seven times each of the four xi = 1 predictions at alpha ~ 0.9."""
    measured = paper_input("s5-glass-exp-nu")
    return all(measured / v > 7 for v in figure_predictions(1, paper_input("s5-glass-alpha")))


def xi_through_point(kind, scheme, alpha_value, nu_value):
    """The xi that puts the relation through (alpha, nu): alpha* from the inverse, divided by alpha."""
    if scheme == "self-consistent":
        a_star = homogenize.self_consistent_alpha_star(kind, nu_value)
    else:
        roots = sympy.solve(homogenize.poisson_ratio_expression(kind, scheme) - sympy.nsimplify(nu_value), alpha_star)
        a_star = max(float(r) for r in roots if r.is_real and r >= 0)
    return a_star / float(alpha_value)


@CLAIMS.computes("s5-xi-fit-glass")
def xi_fits_glass(claim_id):
    """True if each of Eqs. (10), (13), (15), (16) passes through the glass-bead point for some 0 <= xi <= 1."""
    point = (paper_input("s5-glass-alpha"), paper_input("s5-glass-exp-nu"))
    return all(0 <= xi_through_point(k, s, *point) <= 1 for k, s in FIGURE_RELATIONS)


@CLAIMS.computes("s5-walton-eq10", "s5-cambou-voigt")
def uniform_strain_is_eq10(claim_id):
    """True if the uniform-strain average over isotropic contacts equals Eq. (10) at xi = 1."""
    voigt_at_xi_1 = voigt_nu("eq10-voigt-nu").subs(alpha_star, alpha)
    return sympy.simplify(literature.isotropic_kinematic_poisson_ratio() - voigt_at_xi_1) == 0


@CLAIMS.computes("s4-chang-nu0")
def chang_nu_zero(claim_id):
    """True if both hypotheses at K_t = K_n give no lateral response for a generic fabric, and Eqs. (10), (13) vanish."""
    kinematic_nu, kinematic_C1122, static_nu = literature.chang_poisson_ratios_at_alpha_one()
    isotropic = all(nu_at_alpha_star(k, s, 1) == 0 for k, s in (("sc", "voigt"), ("sc", "reuss")))
    return kinematic_nu == 0 and kinematic_C1122 == 0 and static_nu == 0 and isotropic


@CLAIMS.computes("eq17-cambou-force")
def eq17_is_the_equilibrium_family(claim_id):
    """True if Eq. (17) is linear and isotropic and is the representation form with <f n> = sigma/3, a = mu."""
    a, b, c = literature.equilibrium_family()
    n = tensors.unit_vector_symbols()
    sigma = literature.symmetric_stress()
    same = (literature.representation_force(sigma, n, a, b, c) - literature.cambou_force(sigma, n)).expand()
    return literature.cambou_force_is_isotropic_and_linear() and same == sympy.zeros(3, 1)


@CLAIMS.computes("eq18-equilibrium")
def eq18_constant(claim_id):
    """c in beta D <f n> = c sigma for the printed Eq. (17) forces (Eq. 18 needs c = 1)."""
    return literature.cambou_normalization()


@CLAIMS.computes("eq19-cambou-nu")
def cambou_nu(claim_id):
    """Eq. (19) from the complementary energy of the Eq. (17) forces."""
    return literature.cambou_poisson_ratio()


@CLAIMS.computes("s5-cambou-mu1-eq13")
def cambou_mu_one(claim_id):
    """True if Eq. (19) at mu = 1 equals the Reuss SC Eq. (13) at xi = 1."""
    reuss_sc = reuss_nu("eq13-reuss-sc").subs(alpha_star, alpha)
    return sympy.simplify(cambou_nu("eq19-cambou-nu").subs(mu, 1) - reuss_sc) == 0


@CLAIMS.computes("s5-cambou-mu-lt1")
def cambou_positive_at_alpha_one(claim_id):
    """True if Eq. (19) at alpha = 1 is positive for every mu < 1 (its only real zero is mu = 1)."""
    at_one = sympy.factor(cambou_nu("eq19-cambou-nu").subs(alpha, 1))
    top, bottom = sympy.fraction(at_one)
    zeros_top = sympy.Poly(top, mu).real_roots()
    zeros_bottom = sympy.Poly(bottom, mu).real_roots()
    sign_below = sympy.sign(at_one.subs(mu, 0))
    return set(zeros_top) == {1} and not zeros_bottom and sign_below == 1


_DEVIATORIC = {"s5-cambou-devfrac-mu1": 1, "s5-cambou-devfrac-mu0": 0}


@CLAIMS.computes(*_DEVIATORIC)
def normal_deviatoric_fraction(claim_id):
    """The fraction of a deviatoric stress carried by the normal contact forces at mu = 1 or mu = 0."""
    return literature.normal_deviatoric_fraction().subs(mu, _DEVIATORIC[claim_id])
