"""Fitting the measured nu(alpha) of a random specimen: xi of Eqs. (10), (13), (15), (16), Cambou's mu (Eq. 19), lines.

The internal parameter enters the four curves of Part II as alpha* = xi alpha
(``homogenize.poisson_ratio``); it is fitted by least squares to the mean of
a measurement's six lateral ratios (``loading.measured_ratios``) over
``FIT_ALPHAS``, 0 < alpha <= 1 (at alpha = 0 every curve is independent of
xi; a fitted xi is only defined together with the range it was fitted over).
"""
import math
from collections import namedtuple
from functools import lru_cache

import numpy as np
import scipy.optimize
import scipy.stats
import sympy

from . import homogenize, literature, validate
from .loading import ALPHAS, measured_ratios
from .symbols import alpha as alpha_symbol
from .symbols import mu as mu_symbol

__all__ = ["CURVES", "FIT_ALPHAS", "ROTATIONS", "Line", "cambou", "curve", "discrepancy", "fit_mu", "fit_range", "fit_xi", "fits",
           "line_fit", "prior_models_rms"]

#: The alphas the internal parameter xi (and Cambou's mu) is fitted over: 0 < alpha <= 1.
FIT_ALPHAS = tuple(a for a in ALPHAS if 0 < a <= 1.0)
#: The four curves of Fig. 8: equation -> (packing, homogenization scheme) of ``homogenize.poisson_ratio``.
CURVES = homogenize.FIGURE_RELATIONS
#: The two measurements of a specimen: spheres free to rotate, or their rotations prohibited.
ROTATIONS = ("free", "prohibited")

#: A least-squares line y = slope x + intercept and its coefficient of determination.
Line = namedtuple("Line", ["slope", "intercept", "r2"])
Line.__doc__ = """A least-squares line y = slope x + intercept and its coefficient of determination r2 (``line_fit``).

>>> Line(2.0, 1.0, 1.0).slope
2.0
"""


def curve(equation, alphas, xi):
    """nu of Eq. (10), (13), (15) or (16) at each alpha with internal parameter xi (alpha* = xi alpha).

    >>> curve("10", [0.0, 0.5, 1.0], 1.0).round(4) + 0.0  # Voigt FCC: nu = (1 - alpha*) / (4 + alpha*); + 0.0: no -0
    array([0.25  , 0.1111, 0.    ])
    """
    _check_equation(equation)
    xi = validate.real(xi, "xi", low=0, fix="alpha* = xi alpha must be >= 0; xi has no upper bound here (the fits "
                                              "search 0 <= xi <= 2; with rotation prohibited they find xi > 1)")
    alphas = _check_alphas(alphas, positive=False)
    kind, scheme = CURVES[equation]
    return np.array([homogenize.poisson_ratio(kind, scheme, xi * float(a)) for a in alphas])


def _check_equation(equation):
    try:
        known = equation in CURVES
    except TypeError:  # unhashable
        known = False
    if not known:
        raise ValueError(f"equation {equation!r}: allowed are {', '.join(map(repr, CURVES))} (Eqs. 10, 13, 15, 16)")
    return equation


def _check_alphas(alphas, *, positive):
    a = validate.finite_array(alphas, "alphas")
    if a.ndim != 1:
        raise ValueError(f"alphas has shape {a.shape}; it must be a sequence of numbers (one dimension)")
    bad = a[~(a > 0)] if positive else a[~(a >= 0)]
    if bad.size:
        rule = ("alpha > 0 (Eq. 19 is a static localization whose complementary energy divides by K_t; at alpha = 0, "
                "mu = 0 it is 0/0)") if positive else "alpha = K_t/K_n >= 0"
        raise ValueError(f"alphas must satisfy {rule}: alpha = {float(bad[0])!r} does not")
    return a


def _check_data(alphas, nu, *, positive):
    """alphas (n,) and nu (n,) or (rows, n), finite, with at least one alpha > 0 to fit the one parameter."""
    a = _check_alphas(alphas, positive=positive)
    if not np.any(a > 0):
        raise ValueError(f"alphas = {a.tolist()} has no alpha > 0: one parameter needs at least one point, and at "
                         "alpha = 0 every curve is independent of it")
    values = validate.finite_array(nu, "nu")
    if not (values.ndim in (1, 2) and values.shape[-1] == len(a) and values.size):
        raise ValueError(f"nu has shape {values.shape}; it must be ({len(a)},) or (rows, {len(a)}): one value, or one "
                         f"row of values, per alpha of alphas (len {len(a)})")
    return a, values


@lru_cache(maxsize=1)
def _cambou():
    return sympy.lambdify((alpha_symbol, mu_symbol), literature.cambou_poisson_ratio(), "numpy")


def cambou(alphas, mu):
    """nu of Cambou et al.'s static localization, Eq. (19), at each alpha (0 <= mu <= 1).

    >>> cambou([1.0], 0.0)  # mu = 0: nu = 1/4 at every alpha
    array([0.25])
    """
    mu = validate.real(mu, "mu", low=0, high=1, fix="Cambou's mu lies in 0 <= mu <= 1")
    alphas = _check_alphas(alphas, positive=True)
    return np.asarray(_cambou()(alphas, mu), float)


def _fit(model, a, nu, bounds):
    target = nu.reshape(-1, len(a)).mean(axis=0)

    def rms(p):
        return math.sqrt(float(np.mean((model(a, p) - target) ** 2)))

    best = scipy.optimize.minimize_scalar(rms, bounds=bounds, method="bounded", options={"xatol": 1e-7})
    residual = rms(best.x)
    if not (best.success and math.isfinite(float(best.x)) and math.isfinite(residual)):
        raise ValueError(f"the least-squares fit failed: parameter {best.x}, rms residual {residual} ({best.message})")
    return float(best.x), residual


def fit_xi(equation, alphas, nu):
    """(xi, rms residual): least squares of the curve to the mean of the measured ratios (rows of nu), 0 <= xi <= 2.

    >>> a = np.array(FIT_ALPHAS)
    >>> xi, rms = fit_xi("13", a, curve("13", a, 0.6))
    >>> round(xi, 5), rms < 1e-6
    (0.6, True)

    alphas: finite, >= 0, at least one > 0; nu: finite, of shape (len(alphas),) or (rows, len(alphas)).
    """
    _check_equation(equation)
    a, values = _check_data(alphas, nu, positive=False)
    return _fit(lambda a, x: curve(equation, a, x), a, values, (0.0, 2.0))


def fit_mu(alphas, nu):
    """(mu, rms residual): least squares of Eq. (19) to the mean of the measured ratios, 0 <= mu <= 1.

    >>> a = np.array(FIT_ALPHAS)
    >>> mu, rms = fit_mu(a, cambou(a, 0.4))
    >>> round(mu, 5), rms < 1e-6
    (0.4, True)

    alphas: finite and > 0 (Eq. 19); nu: finite, of shape (len(alphas),) or (rows, len(alphas)).
    """
    a, values = _check_data(alphas, nu, positive=True)
    return _fit(cambou, a, values, (0.0, 1.0))


def fit_range(row, *, rotation="free", alphas=FIT_ALPHAS):
    """The measured (alphas, nu (6, n)) of a measurement restricted to the fitting alphas.

    >>> from derivations import measurements
    >>> a, nu = fit_range(measurements.cached("box-3430-s1", 0.02))
    >>> float(a.min()), float(a.max()), nu.shape
    (0.1, 1.0, (6, 10))
    """
    validate.choice(rotation, "rotation", ROTATIONS)
    wanted = _check_alphas(alphas, positive=False)
    a, nu = measured_ratios(row, rotation=rotation)
    use = np.isin(np.round(a, 10), np.round(wanted, 10))
    if not np.any(use):
        raise ValueError(f"none of the alphas {wanted.tolist()} is among the measured (stressed) alphas of "
                         f"{row.get('name', 'the measurement') if isinstance(row, dict) else 'the measurement'}: "
                         f"{np.round(a, 10).tolist()}")
    return a[use], nu[:, use]


def fits(row, *, rotation="free", alphas=FIT_ALPHAS):
    """{equation: (xi, rms residual)} for Eqs. (10), (13), (15), (16), and Cambou's (mu, rms) under "19".

    >>> from derivations import measurements
    >>> {eq: round(xi, 3) for eq, (xi, rms) in fits(measurements.cached("box-3430-s1", 0.02)).items()}
    {'10': 0.692, '13': 0.96, '15': 0.781, '16': 0.862, '19': 0.546}
    """
    a, nu = fit_range(row, rotation=rotation, alphas=alphas)
    out = {eq: fit_xi(eq, a, nu) for eq in CURVES}
    out["19"] = fit_mu(a, nu)
    return out


def line_fit(x, y):
    """``Line(slope, intercept, r2)`` of the least-squares line y = slope x + intercept (Eq. 20).

    >>> line_fit([0.0, 1.0, 2.0], [1.0, 3.0, 5.0])
    Line(slope=2.0, intercept=1.0, r2=1.0)

    x and y: finite, one-dimensional, of one length >= 2 (two parameters; with two points r2 = 1
    trivially), neither constant (a constant x has no slope, a constant y no r2: 0/0).
    """
    x = validate.finite_array(x, "x")
    y = validate.finite_array(y, "y")
    if x.ndim != 1 or y.ndim != 1 or len(x) != len(y):
        raise ValueError(f"x and y must be one-dimensional and of one length; their shapes are {x.shape} and {y.shape}")
    if len(x) < 2:
        raise ValueError(f"a line has two parameters: it needs at least 2 points, got {len(x)}")
    for values, name, why in ((x, "x", "the slope is undefined"), (y, "y", "r2 = 1 - SS_res/SS_tot is 0/0")):
        if np.ptp(values) == 0:
            raise ValueError(f"{name} is constant ({name} = {float(values[0])!r} at every point): {why}")
    # fitted on x / 2^ex and y / 2^ey (exact scalings by powers of two: the same bits for ordinary data), so that
    # the sums of squares neither overflow nor underflow for data of any magnitude
    ex, ey = int(np.frexp(np.abs(x).max())[1]), int(np.frexp(np.abs(y).max())[1])
    with np.errstate(all="ignore"):
        res = scipy.stats.linregress(np.ldexp(x, -ex), np.ldexp(y, -ey))
        line = Line(float(np.ldexp(res.slope, ey - ex)), float(np.ldexp(res.intercept, ey)), float(res.rvalue**2))
    if not all(np.isfinite(line)):  # the sums of squares overflowed (or underflowed to 0/0)
        raise ValueError(f"the least-squares line of these data is not finite ({line}): |x| up to "
                         f"{float(np.abs(x).max()):.3g}, |y| up to {float(np.abs(y).max()):.3g}; rescale them")
    return line


def discrepancy(row, equation, *, alphas=FIT_ALPHAS):
    """(alphas, nu measured (mean of six) minus the curve with xi = 1) at each fitting alpha (rotation free).

    >>> from derivations import measurements
    >>> a, gap = discrepancy(measurements.cached("box-3430-s1", 0.02), "13")
    >>> round(float(gap[-1]), 4)  # at alpha = 1 the xi = 1 curve is 0: the gap is the measured nu(1)
    0.0662
    """
    _check_equation(equation)
    a, nu = fit_range(row, rotation="free", alphas=alphas)
    return a, nu.mean(axis=0) - curve(equation, a, 1.0)


def prior_models_rms(row, *, alphas=FIT_ALPHAS):
    """rms misfit of the prior models with rotation.

    Walton / Chang kinematic (Eq. 10, xi = 1), Chang static (Eq. 13, xi = 1),
    and Cambou with its best mu (Eq. 19).

    >>> from derivations import measurements
    >>> {name: round(rms, 3) for name, rms in prior_models_rms(measurements.cached("box-3430-s1", 0.02)).items()}
    {'walton / chang kinematic': 0.047, 'chang static': 0.06, 'cambou (best mu)': 0.02}
    """
    a, nu = fit_range(row, rotation="free", alphas=alphas)
    target = nu.mean(axis=0)
    out = {name: math.sqrt(float(np.mean((curve(eq, a, 1.0) - target) ** 2)))
           for name, eq in (("walton / chang kinematic", "10"), ("chang static", "13"))}
    out["cambou (best mu)"] = fit_mu(a, nu)[1]
    return out
