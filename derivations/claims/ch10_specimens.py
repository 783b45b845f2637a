"""What computes the Section 4 and 5 claims that our own random specimens test (from the measurement cache).

The measurements are read from ``derivations/data/cache/measurements.json``
(rebuild: ``python -m derivations.measurements --rebuild-cache``), never rerun
here. "The six specimens" are ``measurements.SIX`` at ``FIG9_GROWTH``; the
relations across specimens (Fig. 12, Eq. 20) use every box specimen measured.
"""
from .. import measurements as M
from .. import packing
from .registry import Claims

CLAIMS = Claims()


@CLAIMS.computes("s4-specimens")
def specimen_count(claim_id):
    """Our box specimens of the paper's two sizes (three of 3430 spheres, three of 29 660), from the stored files."""
    sizes = {name: packing.load_configuration(name).n for name in M.SIX}
    return sum(1 for name, n in sizes.items() if packing.CONFIGURATIONS[name][1] == "box" and n in (3430, 29660))


_SIX_CLAIMS = {
    "s4-eq15-best": M.eq15_fits_best,
    "s4-nu-pos-alpha1": M.nu_significantly_positive_at_1,
    "s4-discrepancy-grows": M.discrepancy_grows,
    "s4-nu1-nu2": M.nu1_nu2_close,
    "s6-chang-not-upper-bound": M.chang_not_upper_bound,
    "s3-prior-models-miss": M.prior_models_miss,
    "s5-cambou-no-match": M.cambou_cannot_match,
    "s4-omega-gt10": M.omega_exceeds_10,
    "fig9-clusters": M.fast_spheres_cluster,
}


@CLAIMS.computes(*_SIX_CLAIMS)
def on_the_six(claim_id):
    """The claim tested on our six specimens."""
    return bool(_SIX_CLAIMS[claim_id](M.six()))


@CLAIMS.computes("s4-omega-no-corr")
def omega_no_correlation(claim_id):
    """No significant correlation of <Omega>_max/<Omega>_avg with xi, over every box specimen."""
    return bool(M.omega_uncorrelated_with_xi(M.box_rows()))


@CLAIMS.computes("s5-xi-beta-corr")
def xi_beta_correlation(claim_id):
    """xi (Eq. 15) against beta D^3 over every box specimen: R^2 >= STRONG_R2."""
    return bool(M.eq20_line(M.box_rows())[2] >= M.STRONG_R2)


@CLAIMS.computes("s5-size-indep")
def size_independence(claim_id):
    """The 29 660-sphere specimens lie within 3 rms residuals of the 3430-sphere specimens' xi(beta D^3) line."""
    return bool(M.size_deviation(M.box_rows()) <= 3.0)


_EQ20 = {"eq20-slope": 0, "eq20-intercept": 1, "eq20-r2": 2}


@CLAIMS.computes(*_EQ20)
def eq20_number(claim_id):
    """Slope, intercept or R^2 of the line xi(beta D^3) through every box specimen."""
    return round(M.eq20_line(M.box_rows())[_EQ20[claim_id]], 6)


@CLAIMS.computes("eq20-fit")
def eq20_formula(claim_id):
    """The fitted line written as the ledger states Eq. (20)."""
    slope, intercept, _ = M.eq20_line(M.box_rows())
    return f"xi = {slope:.3f}*beta*D**3 {'-' if intercept < 0 else '+'} {abs(intercept):.3f}"
