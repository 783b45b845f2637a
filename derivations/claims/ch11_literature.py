"""Chapter 11, the literature and the experiments: the claims of Section 5 (Hertz-Mindlin, glass beads, Walton,
Chang, Cambou).

The derivations are ``literature``'s and ``homogenize``'s; the functions here
evaluate them where the paper does (the glass-bead point, the four relations it
draws) and test its statements.  Values the paper states and then uses as
inputs (the glass-bead alpha ~ 0.9, the fitted xi = 0.55, the measured 0.15)
are read with :func:`stated_input`.

>>> CLAIMS["s5-hm-alpha-min"]()
2/3
"""
import sympy

from .. import homogenize, literature, paper, symbols, tensors
from .ch05_homogenization import FIGURE_RELATIONS, nu_at_alpha_star, voigt_nu
from .registry import Claims

__all__ = ["CLAIMS", "NU_S_QUARTZ", "NU_S_GLASS", "STABLE_NU_S", "NONNEGATIVE_NU_S", "stated_input",
           "hertz_mindlin_alpha_at", "figure_predictions", "prediction_range", "exceeds_every_prediction",
           "xi_through_point", "xi_fits_point", "uniform_strain_is_eq10", "chang_nu_zero",
           "eq17_is_the_equilibrium_family", "cambou_nu_at_alpha_one", "cambou_is_eq13_at_mu_one",
           "cambou_positive_at_alpha_one", "normal_deviatoric_fraction_at"]

CLAIMS = Claims()

#: The grain Poisson's ratios Section 5 assumes (inputs): quartz nu_s ~ 0.3, glass nu_s ~ 0.2.
NU_S_QUARTZ, NU_S_GLASS = sympy.Rational(3, 10), sympy.Rational(2, 10)
#: The ranges of the grain Poisson's ratio nu_s: a stable elastic solid, and the ordinary (non-negative) materials.
STABLE_NU_S = (sympy.Integer(-1), sympy.Rational(1, 2))
NONNEGATIVE_NU_S = (sympy.Integer(0), sympy.Rational(1, 2))


def stated_input(claim_id):
    """The value the paper states for a claim that the book takes as an input, not checks (``paper.claim``).

    >>> stated_input("s4-xi-spec3")
    0.55
    """
    return paper.claim(claim_id).value


def hertz_mindlin_alpha_at(*, nu_s):
    """The Hertz-Mindlin alpha = K_t/K_n of grains of Poisson's ratio nu_s, exactly.

    >>> hertz_mindlin_alpha_at(nu_s=NU_S_GLASS)
    8/9
    """
    return literature.hertz_mindlin_alpha(nu_s=nu_s)


def figure_predictions(*, xi, alpha, relations=FIGURE_RELATIONS):
    """nu of the relations (by default Eqs. 10, 13, 15, 16) at alpha* = xi alpha, floats.

    >>> [round(v, 4) for v in figure_predictions(xi=1, alpha=0.9, relations=[("fcc", "voigt"), ("sc", "reuss")])]
    [0.0204, 0.0213]
    """
    a = float(xi) * float(alpha)
    return [homogenize.poisson_ratio(kind, scheme, a) for kind, scheme in relations]


def prediction_range(*, xi, alpha, relations=FIGURE_RELATIONS):
    """(lowest, highest) of the predictions of :func:`figure_predictions`.

    >>> [round(v, 3) for v in prediction_range(xi=0.55, alpha=0.9, relations=[("fcc", "voigt"), ("sc", "reuss")])]
    [0.112, 0.145]
    """
    values = figure_predictions(xi=xi, alpha=alpha, relations=relations)
    return min(values), max(values)


def exceeds_every_prediction(*, measured, factor, alpha, xi=1, relations=FIGURE_RELATIONS):
    """True if the measured nu is more than ``factor`` times each prediction of :func:`figure_predictions` at (xi, alpha).

    >>> exceeds_every_prediction(measured=0.15, factor=7, alpha=0.9, relations=[("sc", "reuss")])
    True
    """
    return all(measured / v > factor for v in figure_predictions(xi=xi, alpha=alpha, relations=relations))


def xi_through_point(*, kind, scheme, alpha, nu):
    """The xi that puts the relation through (alpha, nu): alpha* from its inverse, divided by alpha.

    >>> round(xi_through_point(kind="sc", scheme="reuss", alpha=0.9, nu=0.15), 4)
    0.5364
    """
    if scheme == "self-consistent":
        a_star = homogenize.self_consistent_alpha_star(kind, nu)
    else:
        roots = sympy.solve(homogenize.poisson_ratio_expression(kind, scheme) - sympy.nsimplify(nu), symbols.alpha_star)
        a_star = max(float(r) for r in roots if r.is_real and r >= 0)
    return a_star / float(alpha)


def xi_fits_point(*, alpha, nu, relations=FIGURE_RELATIONS):
    """True if each relation passes through the point (alpha, nu) for some 0 <= xi <= 1.

    >>> xi_fits_point(alpha=0.9, nu=0.15, relations=[("sc", "reuss")])
    True
    """
    return all(0 <= xi_through_point(kind=k, scheme=s, alpha=alpha, nu=nu) <= 1 for k, s in relations)


def uniform_strain_is_eq10():
    """True if the uniform-strain average over isotropic contacts equals the Voigt Eq. (10) at xi = 1.

    >>> uniform_strain_is_eq10()
    True
    """
    voigt_at_xi_1 = voigt_nu().subs(symbols.alpha_star, symbols.alpha)
    return sympy.simplify(literature.isotropic_kinematic_poisson_ratio() - voigt_at_xi_1) == 0


def chang_nu_zero():
    """True if both hypotheses at K_t = K_n give no lateral response for a generic fabric, and Eqs. (10), (13) vanish.

    >>> chang_nu_zero()
    True
    """
    kinematic_nu, kinematic_C1122, static_nu = literature.chang_poisson_ratios_at_alpha_one()
    isotropic = all(nu_at_alpha_star(kind=k, scheme=s, value=1) == 0 for k, s in (("sc", "voigt"), ("sc", "reuss")))
    return kinematic_nu == 0 and kinematic_C1122 == 0 and static_nu == 0 and isotropic


def eq17_is_the_equilibrium_family():
    """True if Eq. (17) is linear and isotropic and is the representation form with <f n> = sigma/3, a = mu.

    >>> eq17_is_the_equilibrium_family()
    True
    """
    a, b, c = literature.equilibrium_family()
    n = tensors.unit_vector_symbols()
    sigma = literature.symmetric_stress()
    same = (literature.representation_force(sigma, n, a, b, c) - literature.cambou_force(sigma, n)).expand()
    return literature.cambou_force_is_isotropic_and_linear() and same == sympy.zeros(3, 1)


def cambou_nu_at_alpha_one(eq19):
    """Eq. (19) (``literature.cambou_poisson_ratio()``, given) at alpha = 1, factored.

    >>> cambou_nu_at_alpha_one((2 * symbols.mu**2 + symbols.alpha) / (4 * symbols.mu**2))
    (2*mu**2 + 1)/(4*mu**2)
    """
    return sympy.factor(eq19.subs(symbols.alpha, 1))


def cambou_is_eq13_at_mu_one(eq19):
    """True if Eq. (19) (given) at mu = 1 equals the Reuss SC Eq. (13) at xi = 1.

    >>> cambou_is_eq13_at_mu_one((1 - symbols.alpha) / (2 + 3 * symbols.alpha * symbols.mu))
    True
    """
    reuss_sc = homogenize.poisson_ratio_expression("sc", "reuss").subs(symbols.alpha_star, symbols.alpha)
    return sympy.simplify(eq19.subs(symbols.mu, 1) - reuss_sc) == 0


def cambou_positive_at_alpha_one(eq19):
    """True if Eq. (19) (given) at alpha = 1 is positive for every mu < 1: its only real zero is mu = 1, it has no pole.

    >>> cambou_positive_at_alpha_one((1 - symbols.mu)**2 / (1 + symbols.alpha))
    True
    """
    at_one = cambou_nu_at_alpha_one(eq19)
    top, bottom = sympy.fraction(at_one)
    zeros_top = sympy.Poly(top, symbols.mu).real_roots()
    zeros_bottom = sympy.Poly(bottom, symbols.mu).real_roots()
    sign_below = sympy.sign(at_one.subs(symbols.mu, 0))
    return set(zeros_top) == {1} and not zeros_bottom and sign_below == 1


def normal_deviatoric_fraction_at(*, mu):
    """The fraction of a deviatoric stress the normal contact forces of Eq. (17) carry, at this mu.

    >>> normal_deviatoric_fraction_at(mu=1)
    2/5
    """
    return literature.normal_deviatoric_fraction().subs(symbols.mu, mu)


CLAIMS.add("s5-hm-alpha", lambda: literature.hertz_mindlin_alpha())
CLAIMS.add("s5-hm-alpha-min", lambda: literature.hertz_mindlin_alpha_range(*STABLE_NU_S)[0])
CLAIMS.add("s5-hm-alpha-max-stable", lambda: literature.hertz_mindlin_alpha_range(*STABLE_NU_S)[1])
CLAIMS.add("s5-hm-alpha-max-nonneg", lambda: literature.hertz_mindlin_alpha_range(*NONNEGATIVE_NU_S)[1])
CLAIMS.add("s5-quartz-alpha", lambda: float(hertz_mindlin_alpha_at(nu_s=NU_S_QUARTZ)))
CLAIMS.add("s5-glass-alpha", lambda: float(hertz_mindlin_alpha_at(nu_s=NU_S_GLASS)))
CLAIMS.add("s5-glass-xi1-nu-lo", lambda: prediction_range(xi=1, alpha=stated_input("s5-glass-alpha"))[0])
CLAIMS.add("s5-glass-xi1-nu", lambda: prediction_range(xi=1, alpha=stated_input("s5-glass-alpha"))[1])
CLAIMS.add("s5-xi055-nu-lo", lambda: prediction_range(xi=stated_input("s4-xi-spec3"),
                                                      alpha=stated_input("s5-glass-alpha"))[0])
CLAIMS.add("s5-xi055-nu-hi", lambda: prediction_range(xi=stated_input("s4-xi-spec3"),
                                                      alpha=stated_input("s5-glass-alpha"))[1])
CLAIMS.add("s5-seven-times", lambda: exceeds_every_prediction(measured=stated_input("s5-glass-exp-nu"), factor=7,
                                                              alpha=stated_input("s5-glass-alpha")))
CLAIMS.add("s5-xi-fit-glass", lambda: xi_fits_point(alpha=stated_input("s5-glass-alpha"),
                                                    nu=stated_input("s5-glass-exp-nu")))
CLAIMS.add("s5-walton-eq10", lambda: uniform_strain_is_eq10())
CLAIMS.add("s5-cambou-voigt", lambda: uniform_strain_is_eq10())
CLAIMS.add("s4-chang-nu0", lambda: chang_nu_zero())
CLAIMS.add("eq17-cambou-force", lambda: eq17_is_the_equilibrium_family())
CLAIMS.add("eq18-equilibrium", lambda: literature.cambou_normalization())
CLAIMS.add("eq19-cambou-nu", lambda: literature.cambou_poisson_ratio())
CLAIMS.add("s5-cambou-mu1-eq13", lambda: cambou_is_eq13_at_mu_one(literature.cambou_poisson_ratio()))
CLAIMS.add("s5-cambou-mu-lt1", lambda: cambou_positive_at_alpha_one(literature.cambou_poisson_ratio()))
CLAIMS.add("s5-cambou-devfrac-mu1", lambda: normal_deviatoric_fraction_at(mu=1))
CLAIMS.add("s5-cambou-devfrac-mu0", lambda: normal_deviatoric_fraction_at(mu=0))
