"""What computes the Section 4 and 5 claims that our own random specimens test (chapter 10), from the measurement cache.

The measurements are read from ``derivations/data/cache/measurements.json``
(rebuild: ``python -m derivations.measurements --rebuild-cache``, beside the cache unless ``--replace``), never rerun
here. Each criterion takes the measurements (``rows``) it is tested on: "the
six specimens" are ``measurements.six()`` (``SIX`` at ``FIG9_GROWTH``), the
relations across specimens (Fig. 12, Eq. 20) use every box specimen measured
(``measurements.box_rows()``). The fits are ``fitting``'s, over ``FIT_ALPHAS``.
"""
import math

import numpy as np
import scipy.stats

from .. import measurements, packing
from ..fitting import CURVES, curve, discrepancy, fit_range, line_fit, prior_models_rms
from ..measurements import statistics, summary
from .registry import Claims

__all__ = ["CLAIMS", "NO_CORRELATION_P", "NU12_LIMIT", "SIZE_LIMIT", "STRONG_R2", "by_size", "cambou_cannot_match",
           "chang_not_upper_bound", "discrepancy_grows", "eq20_formula", "eq20_line", "fast_spheres_cluster",
           "fits_best", "nu1_nu2_close", "nu_significantly_positive_at_1", "omega_exceeds_10",
           "omega_uncorrelated_with_xi", "omega_xi_correlation", "prior_models_miss", "rotation_effect_grows",
           "size_deviation", "size_offset", "sizes_share_one_line", "specimen_count", "threshold_margins", "xi_beta_points",
           "xi_beta_rank_correlation", "xi_correlates_with_beta"]

CLAIMS = Claims()

# The thresholds the book chose where the paper's words have no number; ``threshold_margins`` shows by how
# much the measurements pass each, and the ledger entries state them.
#: "Roughly on top of one another": nu_1 and nu_2 of one load differ by at most this (the width of Fig. 8's markers).
NU12_LIMIT = 0.02
#: A "strong" correlation of xi with beta D^3 (Section 5): R^2 at least this (|r| >= 0.89, the usual reading of
#: "strong"; the paper's own line has R^2 = 0.905).
STRONG_R2 = 0.8
#: "No correlation": the two-sided p-value of Pearson's r exceeds this (the conventional 5 % level).
NO_CORRELATION_P = 0.05
#: "Independent of size" at the resolution of a line: the large specimens lie within this many rms residuals of
#: the small specimens' line (three standard deviations: not distinguishable from the scatter about it).
SIZE_LIMIT = 3.0


# ------------------------------------------------------------------ the specimens


def specimen_count(*, names=measurements.SIX, sizes=(3430, 29660)):
    """How many of the configurations ``names`` are boxes of one of the paper's ``sizes`` (spheres in the stored file).

    >>> specimen_count()
    6
    """
    counts = {name: packing.load_configuration(name).n for name in names}
    return sum(1 for name, n in counts.items() if packing.CONFIGURATIONS[name][1] == "box" and n in sizes)


def by_size(rows):
    """The rows grouped by specimen size, {3430: [...], 29660: [...]} (the rotation ratio grows with size).

    >>> {size: len(group) for size, group in by_size(measurements.six()).items()}
    {3430: 3, 29660: 3}
    """
    out = {}
    for r in rows:
        out.setdefault(statistics(r["name"], r["g"])["n"], []).append(r)
    return out


# ------------------------------------------------------------------ nu(alpha) and the fits (Fig. 8)


def fits_best(rows, *, equation="15"):
    """Is the curve of ``equation`` the best of Eqs. (10), (13), (15), (16) (least rms misfit, fitted xi) on every row?

    >>> fits_best(measurements.six(), equation="15"), fits_best(measurements.six(), equation="10")
    (False, True)
    """
    return bool(all(summary(r)["best"] == equation for r in rows))


def nu_significantly_positive_at_1(rows):
    """nu(alpha = 1) > 0 in every direction and its mean above the spread between directions, on every row?

    >>> nu_significantly_positive_at_1(measurements.six())
    True
    """
    return bool(all(s["nu_1_min"] > 0 and s["nu_1_mean"] > s["nu_1_spread"] for s in map(summary, rows)))


def discrepancy_grows(rows, *, equations=tuple(CURVES)):
    """Does (measured nu) - (xi = 1 curve) grow with alpha over the fitting alphas, for all ``equations`` and rows?

    >>> discrepancy_grows(measurements.six(), equations=["15"]), discrepancy_grows(measurements.six())
    (True, False)
    """
    return bool(all(np.all(np.diff(discrepancy(r, eq)[1]) > 0) for r in rows for eq in equations))


def rotation_effect_grows(rows):
    """Does the part of nu due to rotation, nu (rotation free) - nu (prohibited), grow with alpha on every row?

    >>> rotation_effect_grows(measurements.six())
    True
    """
    def effect(r):
        return fit_range(r, rotation="free")[1].mean(axis=0) - fit_range(r, rotation="prohibited")[1].mean(axis=0)

    return bool(all(np.all(np.diff(effect(r)) > 0) for r in rows))


def nu1_nu2_close(rows, *, limit=NU12_LIMIT):
    """Do nu_1 and nu_2 of one load differ by at most ``limit`` at every alpha on most (over half) of the rows?

    >>> nu1_nu2_close(measurements.six()), nu1_nu2_close(measurements.six(), limit=0.001)
    (True, False)
    """
    return bool(sum(summary(r)["nu12_gap"] <= limit for r in rows) > len(rows) / 2)


def chang_not_upper_bound(rows):
    """Does the measured nu exceed Chang et al.'s static result (Eq. 13 with xi = 1) at some alpha, on every row?

    >>> chang_not_upper_bound(measurements.six())
    True
    """
    return bool(all(np.any(nu.mean(axis=0) > curve("13", a, 1.0)) for a, nu in map(fit_range, rows)))


def prior_models_miss(rows):
    """Is every prior model (Walton, Chang, Cambou's best mu) farther from the data than the best fitted curve, always?

    >>> prior_models_miss(measurements.six())
    True
    """
    return bool(all(min(prior_models_rms(r).values()) > min(summary(r)[f"rms_{eq}"] for eq in CURVES) for r in rows))


def cambou_cannot_match(rows):
    """Is Eq. (19) with its best mu farther from the data than Eq. (15) with its best xi, on every row?

    >>> cambou_cannot_match(measurements.six())
    True
    """
    return bool(all(summary(r)["rms_19"] > summary(r)["rms_15"] for r in rows))


# ------------------------------------------------------------------ rotations (Fig. 9)


def omega_exceeds_10(rows):
    """Does <Omega>_max / <Omega>_avg (z load, as everywhere) exceed 10 on some row?

    >>> omega_exceeds_10(measurements.six()), omega_exceeds_10(measurements.six()[:2])
    (True, False)
    """
    return bool(any(summary(r)["omega_ratio"] > 10 for r in rows))


def omega_xi_correlation(rows, *, equation="15"):
    """(Pearson r, two-sided p) of <Omega>_max / <Omega>_avg (z load) against the fitted xi over the rows.

    >>> r, p = omega_xi_correlation(measurements.six())
    >>> round(r, 2)
    0.39
    """
    x, y = [summary(r)["omega_ratio"] for r in rows], [summary(r)[f"fit_{equation}"] for r in rows]
    if len(rows) < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        raise ValueError(f"a correlation needs at least 3 specimens with varying values ({len(rows)} given)")
    res = scipy.stats.pearsonr(x, y)
    return float(res.statistic), float(res.pvalue)


def omega_uncorrelated_with_xi(rows, *, p=NO_CORRELATION_P):
    """No significant correlation of the rotation ratio with xi (Pearson p above ``p``) within each specimen size?

    >>> omega_uncorrelated_with_xi(measurements.box_rows())
    True
    """
    return bool(all(omega_xi_correlation(group)[1] > p for group in by_size(rows).values()))


def fast_spheres_cluster(rows, *, factor=2.0):
    """Do the spheres rotating > ``factor`` x rms touch one another more often than in any seeded random relabelling?

    ``factor``: 2.0, 5.0 or 10.0 (the clusters stored by ``measurements.measure``).

    >>> fast_spheres_cluster(measurements.six())
    True
    """
    return bool(all(r["clusters"][str(float(factor))]["neighbour_fraction"]
                    > r["clusters"][str(float(factor))]["neighbour_fraction_random_max"] for r in rows))


# ------------------------------------------------------------------ xi against beta D^3 (Fig. 12, Eq. 20)


def xi_beta_points(rows, *, equation="15"):
    """(beta D^3, xi) of every row: the points of Fig. 12.

    >>> x, y = xi_beta_points(measurements.six()[:1])
    >>> round(float(x[0]), 3), round(float(y[0]), 3)
    (4.884, 0.781)
    """
    s = [summary(r) for r in rows]
    return np.array([x["beta_D3"] for x in s]), np.array([x[f"fit_{equation}"] for x in s])


def eq20_line(rows, *, equation="15", decimals=None):
    """``fitting.Line(slope, intercept, r2)`` of xi against beta D^3 over the rows (Eq. 20), rounded if ``decimals``.

    >>> eq20_line(measurements.box_rows(), decimals=3)
    Line(slope=0.073, intercept=0.397, r2=0.818)
    """
    line = line_fit(*xi_beta_points(rows, equation=equation))
    return line if decimals is None else type(line)(*(round(v, decimals) for v in line))


def eq20_formula(rows, *, equation="15"):
    """The line of ``eq20_line`` written as the ledger states Eq. (20).

    >>> eq20_formula(measurements.box_rows())
    'xi = 0.073*beta*D**3 + 0.397'
    """
    slope, intercept, _ = eq20_line(rows, equation=equation)
    return f"xi = {slope:.3f}*beta*D**3 {'-' if intercept < 0 else '+'} {abs(intercept):.3f}"


def xi_correlates_with_beta(rows, *, min_r2=STRONG_R2):
    """Is the correlation of xi (Eq. 15) with beta D^3 strong: R^2 of the Eq. (20) line at least ``min_r2``?

    >>> xi_correlates_with_beta(measurements.box_rows()), xi_correlates_with_beta(measurements.box_rows(), min_r2=0.9)
    (True, False)
    """
    return bool(eq20_line(rows).r2 >= min_r2)


def xi_beta_rank_correlation(rows, *, equation="15"):
    """Spearman's rank correlation of xi with beta D^3 over the rows (a monotonic relation, straight or not).

    >>> round(xi_beta_rank_correlation(measurements.box_rows()), 3)
    0.973
    """
    return float(scipy.stats.spearmanr(*xi_beta_points(rows, equation=equation)).statistic)


def size_deviation(rows, *, equation="15"):
    """How far the large specimens' xi lie from the line fitted to the small ones: largest |deviation| / rms residual.

    >>> round(size_deviation(measurements.box_rows()), 2)
    1.44
    """
    groups = by_size(rows)
    small, large = groups[min(groups)], groups[max(groups)] if len(groups) > 1 else []
    if len(small) < 3 or not large:
        raise ValueError(f"need at least 3 small and 1 large specimen ({len(small)} and {len(large)} given)")
    x, y = xi_beta_points(small, equation=equation)
    slope, intercept, _ = line_fit(x, y)
    rms = math.sqrt(float(np.mean((y - slope * x - intercept) ** 2)))
    if rms == 0:
        raise ValueError("the small specimens lie exactly on a line: the deviation in rms residuals is undefined")
    X, Y = xi_beta_points(large, equation=equation)
    return float(np.max(np.abs(Y - slope * X - intercept)) / rms)


def sizes_share_one_line(rows, *, within=SIZE_LIMIT):
    """Do the large specimens lie within ``within`` rms residuals of the small specimens' xi(beta D^3) line?

    >>> sizes_share_one_line(measurements.box_rows()), sizes_share_one_line(measurements.box_rows(), within=1.0)
    (True, False)
    """
    return bool(size_deviation(rows) <= within)


def size_offset(rows, *, equation="15"):
    """Per radius growth measured at both sizes: (g, mean xi of the large minus of the small rows, std of the small xi).

    The standard deviation is over the small specimens' seeds (NaN with only one).

    >>> g, offset, scatter = size_offset(measurements.six())[0]
    >>> g, round(offset, 3)
    (0.02, 0.023)
    """
    groups = by_size(rows)
    small, large = groups[min(groups)], groups[max(groups)] if len(groups) > 1 else []
    out = []
    for g in sorted({r["g"] for r in small} & {r["g"] for r in large}):
        xs = [summary(r)[f"fit_{equation}"] for r in small if r["g"] == g]
        xl = [summary(r)[f"fit_{equation}"] for r in large if r["g"] == g]
        out.append((g, float(np.mean(xl) - np.mean(xs)), float(np.std(xs, ddof=1)) if len(xs) > 1 else math.nan))
    return out


# ------------------------------------------------------------------ the thresholds and their margins


def threshold_margins(*, six=None, box=None):
    """[(claim id, criterion, threshold, measured, margin)] of the chapter's claims that rest on a threshold we chose.

    ``six``/``box``: the rows of the six specimens and of every box specimen (default: the cache's).
    The margin is how far the measurement is on the passing side of the threshold (negative: it fails).

    >>> rows = threshold_margins()
    >>> [(r[0], r[2], round(r[3], 3), round(r[4], 3)) for r in rows if r[0] == "s5-xi-beta-corr"]
    [('s5-xi-beta-corr', 0.8, 0.818, 0.018)]
    """
    six = measurements.six() if six is None else six
    box = measurements.box_rows() if box is None else box
    r2 = eq20_line(box).r2
    deviation = size_deviation(box)
    p = min(omega_xi_correlation(group)[1] for group in by_size(box).values())
    gaps = sorted(summary(r)["nu12_gap"] for r in six)
    deciding_gap = gaps[len(gaps) // 2]  # the row that decides "most": over half of the rows within the limit
    return [
        ("s5-xi-beta-corr", "$R^2$ of the Eq. (20) line over every box specimen, $\\ge$", STRONG_R2, r2, r2 - STRONG_R2),
        ("s5-size-indep", "large specimens' largest $\\lvert$deviation$\\rvert$ from the small ones' line, in rms residuals, $\\le$",
         SIZE_LIMIT, deviation, SIZE_LIMIT - deviation),
        ("s4-omega-no-corr", "smallest $p$-value of Pearson's $r$ (rotation ratio against $\\xi$) within a size, $>$",
         NO_CORRELATION_P, p, p - NO_CORRELATION_P),
        ("s4-nu1-nu2", "largest $\\lvert\\nu_1 - \\nu_2\\rvert$ of the specimen that decides 'most' (over half), $\\le$", NU12_LIMIT,
         deciding_gap, NU12_LIMIT - deciding_gap),
    ]


# ------------------------------------------------------------------ the claims


CLAIMS.add("s4-specimens", lambda: specimen_count())
CLAIMS.add("s4-eq15-best", lambda: fits_best(measurements.six(), equation="15"))
CLAIMS.add("s4-nu-pos-alpha1", lambda: nu_significantly_positive_at_1(measurements.six()))
CLAIMS.add("s4-discrepancy-grows", lambda: discrepancy_grows(measurements.six()))
CLAIMS.add("s4-nu1-nu2", lambda: nu1_nu2_close(measurements.six()))
CLAIMS.add("s6-chang-not-upper-bound", lambda: chang_not_upper_bound(measurements.six()))
CLAIMS.add("s3-prior-models-miss", lambda: prior_models_miss(measurements.six()))
CLAIMS.add("s5-cambou-no-match", lambda: cambou_cannot_match(measurements.six()))
CLAIMS.add("s4-omega-gt10", lambda: omega_exceeds_10(measurements.six()))
CLAIMS.add("fig9-clusters", lambda: fast_spheres_cluster(measurements.six()))
CLAIMS.add("s4-omega-no-corr", lambda: omega_uncorrelated_with_xi(measurements.box_rows()))
CLAIMS.add("s5-xi-beta-corr", lambda: xi_correlates_with_beta(measurements.box_rows()))
CLAIMS.add("s5-size-indep", lambda: sizes_share_one_line(measurements.box_rows()))
CLAIMS.add("eq20-slope", lambda: eq20_line(measurements.box_rows(), decimals=6).slope)
CLAIMS.add("eq20-intercept", lambda: eq20_line(measurements.box_rows(), decimals=6).intercept)
CLAIMS.add("eq20-r2", lambda: eq20_line(measurements.box_rows(), decimals=6).r2)
CLAIMS.add("eq20-fit", lambda: eq20_formula(measurements.box_rows()))
