"""Fitting nu(alpha): xi of Eqs. (10), (13), (15), (16) and Cambou's mu, over 0 < alpha <= 1 only; lines."""

import numpy as np
import pytest

from derivations import fitting, loading, measurements

#: The fitting range the book's fitted xi are defined over, written out (not read from ``fitting``): 0 < alpha <= 1.
ZERO_TO_ONE = tuple(round(0.1 * k, 10) for k in range(1, 11))


def synthetic_row(nu_of_alpha, rotation="free"):
    """A measurement whose six lateral ratios are nu_of_alpha(alpha) at every alpha of ``loading.ALPHAS``.

    Per load k: axial wall force -1, lateral -nu / (1 - nu), so F_lat / (F_lat + F_axial) = nu.
    """
    alphas = list(loading.ALPHAS)
    forces = []
    for k in range(3):
        load = []
        for a in alphas:
            nu = float(nu_of_alpha(a))
            F = [-nu / (1 - nu)] * 3
            F[k] = -1.0
            load.append(F)
        forces.append(load)
    return {"name": "synthetic", "g": 0.0, "alphas": alphas, f"forces_{rotation}": forces}


def kinked(xi=0.7, equation="15"):
    """Eq. (15) with this xi for 0 < alpha <= 1; off it at alpha = 0; rising away above alpha = 1 (a kink)."""
    def nu(a):
        if a == 0:
            return 0.45
        on_curve = float(fitting.curve(equation, [a], xi)[0])
        return on_curve if a <= 1 + 1e-9 else on_curve + 0.3 * (a - 1)

    return nu


def test_the_synthetic_measurement_has_the_ratios_it_was_made_with():
    row = synthetic_row(kinked())
    a, nu = loading.measured_ratios(row)
    np.testing.assert_allclose(nu, np.tile([kinked()(x) for x in a], (6, 1)), rtol=1e-13)


def test_the_fitted_points_are_exactly_those_with_0_lt_alpha_le_1():
    assert fitting.FIT_ALPHAS == ZERO_TO_ONE
    row = synthetic_row(kinked())
    a, nu = fitting.fit_range(row)
    assert tuple(np.round(a, 10)) == ZERO_TO_ONE and nu.shape == (6, len(ZERO_TO_ONE))
    assert tuple(np.round(fitting.discrepancy(row, "15")[0], 10)) == ZERO_TO_ONE


def test_xi_of_a_sweep_with_a_kink_above_alpha_1_is_the_xi_below_it():
    """nu on Eq. (15) with xi = 0.7 for 0 < alpha <= 1 and off it elsewhere: the fit sees only 0 < alpha <= 1."""
    fitted = fitting.fits(synthetic_row(kinked(xi=0.7)))
    xi, rms = fitted["15"]
    assert xi == pytest.approx(0.7, abs=1e-5) and rms < 1e-6
    assert all(fitted[eq][1] > 1e-3 for eq in ("10", "13", "16", "19"))  # the other curves do not pass through it


@pytest.mark.parametrize("equation", list(fitting.CURVES))
def test_fit_recovers_the_xi_of_a_curve(equation):
    a = np.array(fitting.FIT_ALPHAS)
    nu = np.tile(fitting.curve(equation, a, 0.63), (6, 1))
    xi, rms = fitting.fit_xi(equation, a, nu)
    assert xi == pytest.approx(0.63, abs=1e-5) and rms < 1e-6


def test_fit_recovers_cambous_mu():
    a = np.array(fitting.FIT_ALPHAS)
    mu, rms = fitting.fit_mu(a, fitting.cambou(a, 0.4)[None, :])
    assert mu == pytest.approx(0.4, abs=1e-5) and rms < 1e-6


def test_line_fit_of_points_on_a_line():
    line = fitting.line_fit([1.0, 2.0, 4.0], [0.5, 0.7, 1.1])
    assert line.slope == pytest.approx(0.2) and line.intercept == pytest.approx(0.3) and line.r2 == pytest.approx(1.0)


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match="equation '12'"):
        fitting.curve("12", [1.0], 0.5)
    with pytest.raises(ValueError, match="xi = -0.1"):
        fitting.curve("15", [1.0], -0.1)
    with pytest.raises(ValueError, match="mu = 1.5"):
        fitting.cambou([1.0], 1.5)


def test_the_cached_specimens_show_the_rotation_effect():
    """Every specimen: the fitted xi with rotation free below that with rotation prohibited (near 1)."""
    for row in measurements.measured():
        free = fitting.fits(row, rotation="free")["15"][0]
        prohibited = fitting.fits(row, rotation="prohibited")["15"][0]
        assert free < prohibited - 0.05, row["name"]
        assert 0.85 < prohibited < 1.3, (row["name"], row["g"], prohibited)
