"""The ledger's array claims (Figs. 3 and 5, Sections 2.1-2.2, Appendix A), computed from the cached sweeps.

The sweeps come from ``derivations.arrays`` (rebuild: ``python -m derivations.arrays --rebuild-cache``).
zeta is the least-squares fit of Eq. (4)* or (6)* over the 20 alphas in (0, 2].
"A match with the rotation-prohibited lone cell" means the fitted zeta rounds
to 1.00, the precision at which the paper quotes zeta (0.92, 0.97, 0.98): zeta >= 0.995.
"""
from .. import arrays
from .registry import Claims

CLAIMS = Claims()

#: zeta rounds to 1.00 at the paper's two decimals.
MATCH_ZETA = 0.995

_ZETA = {"fig3-fcc-zeta-2": ("fcc", 2), "fig3-fcc-zeta-3": ("fcc", 3), "fig3-fcc-zeta-7": ("fcc", 7),
         "fig5-bcc-zeta-9": ("bcc", 9), "fig5-bcc-zeta-18": ("bcc", 18), "fig5-bcc-zeta-27": ("bcc", 27)}


@CLAIMS.computes(*_ZETA)
def array_zeta(claim_id):
    """Fitted zeta of Eq. (4)* (FCC) or (6)* (BCC), rotation free, alpha in (0, 2]."""
    kind, n = _ZETA[claim_id]
    return round(arrays.fitted_zeta(kind, n), 6)


def smallest_matching_array(kind):
    """The smallest array (cells per edge) whose fitted zeta is >= MATCH_ZETA, or None within the cached sizes."""
    return arrays.smallest_array_with_zeta(kind, MATCH_ZETA)


@CLAIMS.computes("s21-fcc-array-min", "s22-bcc-array-min")
def array_min(claim_id):
    """The smallest FCC / BCC array whose zeta rounds to 1.00 (0 if none of the cached sizes does)."""
    n = smallest_matching_array("fcc" if claim_id == "s21-fcc-array-min" else "bcc")
    return 0 if n is None else n


@CLAIMS.computes("s22-bcc-more-cells")
def bcc_needs_more_cells(claim_id):
    """BCC needs more cells per edge than FCC for the same zeta (each threshold 0.9, 0.95, 0.97)."""
    def first(kind, z):
        n = arrays.smallest_array_with_zeta(kind, z)
        return float("inf") if n is None else n

    return all(first("bcc", z) > first("fcc", z) for z in (0.9, 0.95, 0.97))


def bcc27_deviation():
    """(alpha, nu - Eq. (6)) of the 27^3 BCC array with rotation free."""
    alphas, nu = arrays.cached("bcc", 27, "free")
    return alphas, nu - arrays.eq_no_rotation(alphas, "bcc")


@CLAIMS.computes("s22-bcc-array-27-alpha")
def bcc27_match_by_alpha(claim_id):
    """The deviation from Eq. (6) grows with alpha: smaller at every alpha <= 1 than at any alpha > 1."""
    alphas, dev = bcc27_deviation()
    dev = abs(dev)
    return bool(dev[alphas <= 1].max() < dev[alphas > 1].min())


@CLAIMS.computes("appA-array-xi-gt")
def fcc2_xi_above_four_fifths(claim_id):
    """The 2x2x2 FCC array's zeta exceeds the material element's 4/5."""
    return bool(arrays.fitted_zeta("fcc", 2) > 0.8)
