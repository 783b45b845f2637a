"""Chapter 6, the paper's arrays (Figs. 3 and 5, Sections 2.1-2.2, Appendix A): the array claims, from the cached sweeps.

The sweeps come from ``derivations.arrays`` (rebuild: ``python -m derivations.arrays --rebuild-cache``).
zeta is the least-squares fit of Eq. (4)* or (6)* over the 20 alphas in (0, 2].
"A match with the rotation-prohibited lone cell" means the fitted zeta rounds
to 1.00, the precision at which the paper quotes zeta (0.92, 0.97, 0.98): zeta >= 0.995.
"""
from functools import partial

from .. import arrays
from .registry import Claims

__all__ = ["CLAIMS", "MATCH_ZETA", "THRESHOLDS", "ZETA_CLAIMS", "array_zeta", "smallest_matching_array",
           "first_arrays_reaching", "bcc_needs_more_cells", "array_deviation", "deviation_either_side",
           "closer_at_small_alpha", "fcc_zeta_above_four_fifths"]

CLAIMS = Claims()

#: zeta rounds to 1.00 at the paper's two decimals.
MATCH_ZETA = 0.995
#: The zeta thresholds at which "BCC needs more cells than FCC" is tested.
THRESHOLDS = (0.9, 0.95, 0.97)
#: {claim id: (kind, cells per edge)}: the arrays of Figs. 3 and 5 whose zeta the paper states.
ZETA_CLAIMS = {"fig3-fcc-zeta-2": ("fcc", 2), "fig3-fcc-zeta-3": ("fcc", 3), "fig3-fcc-zeta-7": ("fcc", 7),
               "fig5-bcc-zeta-9": ("bcc", 9), "fig5-bcc-zeta-18": ("bcc", 18), "fig5-bcc-zeta-27": ("bcc", 27)}


def array_zeta(*, kind, n):
    """Fitted zeta of Eq. (4)* (FCC) or (6)* (BCC) of the n^3 array, rotation free, alpha in (0, 2], to 6 decimals.

    >>> array_zeta(kind="fcc", n=2)
    0.920973
    """
    return round(arrays.fitted_zeta(kind, n), 6)


def smallest_matching_array(*, kind):
    """The smallest cached array (cells per edge) whose fitted zeta is >= MATCH_ZETA; 0 if none of them.

    >>> smallest_matching_array(kind="fcc"), smallest_matching_array(kind="bcc")
    (8, 0)
    """
    n = arrays.smallest_array_with_zeta(kind, MATCH_ZETA)
    return 0 if n is None else n


def first_arrays_reaching(*, threshold):
    """(FCC n, BCC n): the smallest cached arrays whose fitted zeta reaches ``threshold`` (None where none does).

    >>> first_arrays_reaching(threshold=0.9)
    (2, 12)
    """
    return tuple(arrays.smallest_array_with_zeta(kind, threshold) for kind in ("fcc", "bcc"))


def bcc_needs_more_cells(*, thresholds=THRESHOLDS):
    """Whether BCC needs more cells per edge than FCC for the same zeta, at each of ``thresholds``.

    >>> bcc_needs_more_cells(thresholds=(0.9,))
    True
    """
    def cells(n):
        return float("inf") if n is None else n

    return all(cells(bcc) > cells(fcc) for fcc, bcc in (first_arrays_reaching(threshold=z) for z in thresholds))


def array_deviation(*, kind, n):
    """(alpha, nu - Eq. (4) or (6)) of the cached n^3 array with rotation free.

    >>> alphas, deviation = array_deviation(kind="bcc", n=27)
    >>> float(alphas[10]), round(float(deviation[10]), 5)
    (1.0, 0.00504)
    """
    alphas, nu = arrays.cached(kind, n, "free")
    return alphas, nu - arrays.eq_no_rotation(alphas, kind)


def deviation_either_side(*, kind, n, alpha_split=1.0):
    """(largest |nu - Eq. (4)/(6)| at alpha <= alpha_split, smallest at alpha > alpha_split) of the n^3 array.

    >>> [round(float(d), 5) for d in deviation_either_side(kind="bcc", n=27)]
    [0.00504, 0.00542]
    """
    alphas, deviation = array_deviation(kind=kind, n=n)
    deviation = abs(deviation)
    return deviation[alphas <= alpha_split].max(), deviation[alphas > alpha_split].min()


def closer_at_small_alpha(*, kind, n, alpha_split=1.0):
    """Whether the n^3 array is closer to Eq. (4)/(6) at every alpha <= alpha_split than at any alpha above it.

    >>> closer_at_small_alpha(kind="bcc", n=27)
    True
    """
    below, above = deviation_either_side(kind=kind, n=n, alpha_split=alpha_split)
    return bool(below < above)


def fcc_zeta_above_four_fifths(*, n):
    """Whether the fitted zeta of the FCC n^3 array exceeds the material element's xi = 4/5 (Appendix A).

    >>> fcc_zeta_above_four_fifths(n=1), fcc_zeta_above_four_fifths(n=2)
    (False, True)
    """
    return bool(arrays.fitted_zeta("fcc", n) > 0.8)


for _claim_id, (_kind, _n) in ZETA_CLAIMS.items():
    CLAIMS.add(_claim_id, partial(array_zeta, kind=_kind, n=_n))
del _claim_id, _kind, _n
CLAIMS.add("s21-fcc-array-min", lambda: smallest_matching_array(kind="fcc"))
CLAIMS.add("s22-bcc-array-min", lambda: smallest_matching_array(kind="bcc"))
CLAIMS.add("s22-bcc-more-cells", lambda: bcc_needs_more_cells(thresholds=THRESHOLDS))
CLAIMS.add("s22-bcc-array-27-alpha", lambda: closer_at_small_alpha(kind="bcc", n=27))
CLAIMS.add("appA-array-xi-gt", lambda: fcc_zeta_above_four_fifths(n=2))
