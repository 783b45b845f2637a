"""Chapter 13's analysis (derivations.coordination_analysis) on data whose answers are known by construction.

The master-curve test: curves that are one curve collapse, curves shifted by alpha do not, by exactly the
shift over the seeds' standard deviation (ddof 1); the cache plumbing hands the test the arrays it would
be given directly. Section 2's xi_rotation recovers the alpha* of a linear curve exactly and of a monotone
curve to the interpolation's error, and is None out of range. The size check's standard errors are those
of the formulas, on sizes made up to give round numbers. The chapter's R^2 (fitting.line_fit) is 1 on a
line and near 0 on noise. Bad arguments are refused with their name and what is allowed.
"""
import math

import numpy as np
import pytest

from derivations import coordination, coordination_analysis as analysis, fitting

GROWTHS, SEEDS = coordination.GROWTHS, coordination.SEEDS
NOISE = np.array([0.004, -0.003, 0.001, -0.004, 0.002])  # one value per seed; sd (ddof 1) below
NOISE_SD = float(np.std(NOISE, ddof=1))


Z_GROWTH = np.linspace(5.9, 9.0, len(GROWTHS))[:, None]  # one coordination a growth


def z_grid():
    """A (growth, seed) array of coordinations: rising with the growth, a little scatter over the seeds."""
    return Z_GROWTH + 0.01 * np.array([0.0, 1.0, -1.0, 0.5, -0.5])


def curve(a=0.0):
    """xi of every state: one smooth function of the growth's z, shifted by a, plus the seeds' NOISE (whose
    sd over the seeds is then exactly NOISE_SD at every growth)."""
    return 0.4 + 0.05 * Z_GROWTH - 0.002 * Z_GROWTH**2 + a + NOISE


def synthetic_rows(xi, z, *, nu=None):
    """Cache rows (every growth and seed) whose free xi of Eq. (15) read off nu at alpha is xi[alpha]; z is z."""
    rows = []
    for i, g in enumerate(GROWTHS):
        for j, seed in enumerate(SEEDS):
            moduli = [{"alpha": a, "xi_from_nu": {"15": float(values[i, j])}} for a, values in xi.items()]
            rows.append({"seed": seed, "g": g, "n": coordination.SIZE, "z": float(z[i, j]),
                         "free": {"moduli": moduli}, "prohibited": {"moduli": moduli}})
    return rows


# ---------------------------------------------------------------------------------------------
# the master-curve test

def test_one_curve_for_every_alpha_collapses():
    z = z_grid()
    one = {a: curve() for a in (0.5, 1.0, 2.0)}
    t = analysis.collapse_test(one, z)
    assert t["alphas"] == [0.5, 1.0, 2.0]
    assert np.all(t["ratios"] == 0) and len(t["ratios"]) == len(GROWTHS)
    assert t["own"] <= t["within"] and t["joint"] == pytest.approx(t["own"], rel=1e-6)
    assert t["within"] == pytest.approx(NOISE_SD, rel=1e-12)


def test_curves_shifted_by_alpha_spread_by_the_shift_over_the_seed_sd():
    z = z_grid()
    shift = {0.5: 0.0, 1.0: 0.01, 2.0: 0.03}
    apart = {a: curve(c) for a, c in shift.items()}
    t = analysis.collapse_test(apart, z)
    # at every growth the seed means differ by the shifts exactly, and each alpha's seeds scatter as NOISE
    assert t["ratios"] == pytest.approx(np.full(len(GROWTHS), 0.03 / NOISE_SD), rel=1e-9)
    assert t["ratios"].min() > analysis.COLLAPSE
    assert t["own"] <= t["within"] < t["joint"]  # one cubic per alpha fits; one cubic for all does not


def test_an_exact_cubic_in_z_leaves_no_residual():
    z = z_grid()
    cubic = {1.0: 1 + 0.1 * z - 0.01 * z**3, 2.0: 2 + 0.1 * z - 0.01 * z**3}
    t = analysis.collapse_test(cubic, z)
    assert t["own"] < 1e-10 and t["joint"] == pytest.approx(0.5, rel=1e-6)  # the joint cubic runs between the two
    # the seeds scatter only through their z: the spread of 1 over that scatter (ddof 1) at each growth
    assert t["ratios"] == pytest.approx(1 / np.std(cubic[1.0], axis=1, ddof=1), rel=1e-9)


def test_a_spread_against_seeds_that_do_not_scatter_is_infinite():
    z = np.repeat(Z_GROWTH, len(SEEDS), axis=1)
    steps = np.repeat(0.125 * np.arange(len(GROWTHS))[:, None], len(SEEDS), axis=1)  # exact in binary: sd 0 exactly
    t = analysis.collapse_test({1.0: steps, 2.0: steps + 0.25}, z)
    assert t["within"] == 0 and np.all(np.isinf(t["ratios"]))


def test_an_alpha_with_too_few_complete_growths_is_not_fitted_but_still_compared():
    z = z_grid()
    full = curve()
    sparse = curve(0.02)
    sparse[:6, 0] = np.nan  # a seed without xi at the six smallest growths: three complete growths remain
    t = analysis.collapse_test({1.0: full, 2.0: sparse}, z, min_growths=5)
    assert t["alphas"] == [1.0]
    assert len(t["ratios"]) == 3 and t["ratios"] == pytest.approx(np.full(3, 0.02 / NOISE_SD), rel=1e-9)


def test_master_test_reads_the_cache_rows_into_the_arrays_collapse_test_takes():
    z = z_grid()
    xi = {a: curve(0.01 * a) for a in (0.5, 1.0)}
    rows = synthetic_rows(xi, z)
    by_rows = analysis.master_test("free", "15", "nu", alphas=(0.5, 1.0), rows=rows)
    direct = analysis.collapse_test(xi, z)
    assert by_rows["alphas"] == direct["alphas"]
    np.testing.assert_allclose(by_rows["ratios"], direct["ratios"], rtol=1e-12)
    assert by_rows["own"] == pytest.approx(direct["own"], rel=1e-12)


def test_the_committed_cache_has_one_curve_per_alpha_and_no_master_curve():
    t = analysis.master_test("free", "15", "nu")
    assert t["own"] <= t["within"] and t["ratios"].min() > 10 * analysis.COLLAPSE


# ---------------------------------------------------------------------------------------------
# Section 2's xi by interpolation

def row_with(prohibited, free_value, *, key="nu", alpha=1.0):
    return {"prohibited": {"moduli": [{"alpha": a, key: prohibited(a)} for a in analysis.POSITIVE]},
            "free": {"moduli": [{"alpha": alpha, key: free_value}]}}


@pytest.mark.parametrize("kind", ["pchip", "akima"])
def test_xi_rotation_of_a_linear_curve_is_exact(kind):
    line = lambda a: 0.5 - 0.1 * a  # noqa: E731
    row = row_with(line, line(0.6), alpha=1.5)
    assert analysis.xi_rotation(row, 1.5, "nu", kind=kind) == pytest.approx(0.6 / 1.5, abs=1e-11)


def test_xi_rotation_of_a_monotone_curve_is_within_the_interpolation_error():
    bcc = lambda a: (1 - a) / (2 + a)  # noqa: E731  the lone BCC cell, Eq. (6): nu = 1/4 at alpha = 2/5
    row = row_with(bcc, 0.25)
    pchip, akima = (analysis.xi_rotation(row, 1.0, "nu", kind=k) for k in ("pchip", "akima"))
    assert abs(pchip - 0.4) < 1e-3 and abs(akima - 0.4) < 1e-3
    assert pchip != akima  # two interpolants of a curve, not of a line: they differ


def test_xi_rotation_is_none_outside_the_prohibited_range():
    rising = lambda a: 1.0 + a  # noqa: E731  G / kappa-like, rising with alpha
    assert analysis.xi_rotation(row_with(rising, 0.5, key="G_over_kappa"), 1.0, "G_over_kappa") is None
    assert analysis.xi_rotation(row_with(rising, 5.0, key="G_over_kappa"), 1.0, "G_over_kappa") is None


def test_the_power_law_exponent_of_an_exact_power_law():
    z = np.array([6.05, 6.2, 6.5, 7.1])
    assert analysis.power_law(z, 0.3 * (z - 6) ** 0.7, z0=6) == pytest.approx(0.7, abs=1e-12)


def test_the_chapters_r_squared_is_one_on_a_line_and_near_zero_on_noise():
    x = np.linspace(0, 1, 200)
    assert fitting.line_fit(x, 3 * x - 1).r2 == pytest.approx(1.0, abs=1e-12)
    noise = np.random.default_rng(13).normal(size=200)
    assert fitting.line_fit(x, noise).r2 < 0.05


# ---------------------------------------------------------------------------------------------
# the size check, on made-up sizes

def size_rows(g=0.02):
    """2000 spheres: x = 1..5 over the seeds (mean 3, variance 5/2); 10 000: x = 4, 5, 6 (mean 5, variance 1);
    29 660: x = 7; each at growth g. The value of interest is row["x"]."""
    rows = [{"n": coordination.SIZE, "seed": s, "g": g, "x": float(s)} for s in SEEDS]
    sizes = [{"n": 10000, "seed": s, "g": g, "x": 3.0 + s} for s in (1, 2, 3)]
    sizes.append({"n": 29660, "seed": 1, "g": g, "x": 7.0})
    return rows, sizes


def test_size_errors_are_welchs_standard_errors():
    rows, sizes = size_rows()
    several, single = analysis.size_errors(0.02, lambda r: r["x"], rows=rows, sizes=sizes)
    assert several == pytest.approx(2 / math.sqrt(5 / 2 / 5 + 1 / 3), rel=1e-12)
    assert single == pytest.approx(4 / math.sqrt(5 / 2 / 5 + 1), rel=1e-12)


def test_a_larger_packing_at_the_2000_sphere_mean_has_no_size_error():
    rows, sizes = size_rows()
    for r in sizes:
        r["x"] = 3.0 + (r["seed"] - 2.0) * (r["n"] == 10000)  # 2, 3, 4 around the mean 3, and the single one at 3
    assert analysis.size_errors(0.02, lambda r: r["x"], rows=rows, sizes=sizes) == pytest.approx((0.0, 0.0), abs=1e-12)


def test_the_deviation_is_in_standard_errors_of_the_mean_and_of_one_specimen():
    rows, sizes = size_rows()
    # sd of the 2000 seeds sqrt(5/2); sqrt(1/5 + 2000/10000) = sqrt(2/5): one standard error is exactly 1
    d = analysis.deviation(10000, 0.02, lambda r: r["x"], rows=rows, sizes=sizes)
    np.testing.assert_allclose(d, [1.0, 2.0, 3.0], rtol=1e-12)


def test_one_seed_has_the_2000_sphere_scatter_scaled_to_its_size():
    rows = [{"n": coordination.SIZE, "seed": s, "g": 0.1,
             "free": {"moduli": [{"alpha": a, "xi_from_nu": {"15": 0.5 + 0.01 * s + a}} for a in (0.5, 1.0)]}}
            for s in SEEDS]
    sizes = [{"n": 8000, "seed": 1, "g": 0.1, "free": {"moduli": [{"alpha": a, "xi_from_nu": {"15": 0.6 + a}}
                                                                   for a in (0.5, 1.0)]}}]
    measured, how = analysis.seed_sd(coordination.SIZE, 0.1, alphas=(0.5, 1.0), rows=rows, sizes=sizes)
    assert how == "measured" and measured == pytest.approx(0.01 * np.std(SEEDS, ddof=1), rel=1e-12)
    scaled, how = analysis.seed_sd(8000, 0.1, alphas=(0.5, 1.0), rows=rows, sizes=sizes)
    assert how == "scaled from 2000" and scaled == pytest.approx(measured / 2, rel=1e-12)  # sqrt(2000/8000)


def test_mean_sd_has_no_sd_for_one_seed():
    assert analysis.mean_sd(np.array([1.0, 2.0, 6.0])) == (3.0, pytest.approx(math.sqrt(7)))
    mean, sd = analysis.mean_sd(np.array([4.0]))
    assert mean == 4.0 and math.isnan(sd)


# ---------------------------------------------------------------------------------------------
# bad input, named

@pytest.mark.parametrize("call, words", [
    (lambda: analysis.shear_over_bulk("locked", 1.0), ["rotation = 'locked'", "'free', 'prohibited'"]),
    (lambda: analysis.quantity("free", 0.3, "nu"), ["alpha = 0.3", "0.25"]),
    (lambda: analysis.quantity("free", 1.0, "xi_from_nu", equation="17"), ["equation = '17'", "'10'"]),
    (lambda: analysis.xi_curves("free", "15", "E"), ["source = 'E'", "'nu', 'G'"]),
    (lambda: analysis.at_growth(0.3), ["g = 0.3", "0.002"]),
    (lambda: analysis.specimens(5000, 0.02), ["n = 5000", "2000, 10000, 29660"]),
    (lambda: analysis.specimens(10000, 0.05), ["g = 0.05", "0.005, 0.02, 0.1"]),
    (lambda: analysis.of_size(10000, 0.02, "z"), ["value = 'z'", "function"]),
    (lambda: analysis.xi_rotation(coordination.read_cache()[0], 1.0, "nu", kind="linear"),
     ["kind = 'linear'", "'pchip'"]),
    (lambda: analysis.xi_rotation(coordination.read_cache()[0], 0.0, "nu"), ["alpha = 0.0", "0 < alpha"]),
    (lambda: analysis.xi_rotation(coordination.read_cache()[0], 1.0, "phi"), ["key = 'phi'", "'nu'"]),
    (lambda: analysis.collapse_test({1.0: np.zeros((9, 5))}, np.zeros((9, 5)), min_growths=3),
     ["min_growths = 3", "4 <= min_growths <= 9"]),
    (lambda: analysis.collapse_test({1.0: np.zeros((8, 5))}, np.zeros((9, 5))), ["alpha = 1.0", "(8, 5)", "(9, 5)"]),
    (lambda: analysis.collapse_test({1.0: np.full((9, 5), np.nan)}, np.zeros((9, 5))), ["min_growths = 5"]),
    (lambda: analysis.power_law([6.0, 6.5], [0.1, 0.2], z0=6), ["z0 = 6", "z > z0"]),
    (lambda: analysis.mean_sd(np.array([])), ["values is empty"]),
    (lambda: analysis.rms([1.0, np.nan]), ["x must be finite", "nan"]),
])
def test_bad_arguments_are_refused_with_their_name_and_the_allowed_values(call, words):
    with pytest.raises(ValueError) as error:
        call()
    for word in words:
        assert word in str(error.value), (word, str(error.value))
