"""Chapter 6, the paper's arrays (Figs. 3 and 5, Sections 2.1-2.2, Appendix A): the array claims, from the cached sweeps.

The sweeps come from ``derivations.arrays`` (rebuild: ``python -m derivations.arrays --rebuild-cache``, into ``arrays.new.json`` unless ``--replace``).
zeta is the least-squares fit of Eq. (4)* or (6)* over the 20 alphas in (0, 2], linearised
(1 - c nu = zeta alpha (1 + nu)): the fit every verdict uses; ``array_zetas`` gives it beside the
least-squares fit in nu (``response.fit_zeta``'s two methods), which weighs the points differently.
"A match with the rotation-prohibited lone cell" means the fitted zeta rounds
to 1.00, the precision at which the paper quotes zeta (0.92, 0.97, 0.98): zeta >= 0.995.
"""
from functools import partial

import numpy as np

from .. import arrays, response
from .registry import Claims

__all__ = ["CLAIMS", "MATCH_ZETA", "THRESHOLDS", "ZETA_CLAIMS", "array_zeta", "array_zetas", "smallest_matching_array",
           "first_arrays_reaching", "bcc_needs_more_cells", "array_deviation", "deviation_either_side",
           "closer_at_small_alpha", "split_zetas", "matches_then_diverges", "array_matches_then_diverges",
           "fcc_zeta_above_four_fifths", "threshold_margins"]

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


def array_zetas(*, kind, n):
    """{"linearised": zeta, "nu": zeta}: both fits of Eq. (4)*/(6)* to the n^3 array (the verdicts use "linearised").

    >>> {k: round(v, 4) for k, v in array_zetas(kind="bcc", n=9).items()}
    {'linearised': 0.8835, 'nu': 0.8885}
    """
    return {method: float(arrays.fitted_zeta(kind, n, method=method)) for method in ("linearised", "nu")}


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


def split_zetas(alphas, nu, *, kind, alpha_split=1.0):
    """(zeta fitted on 0 < alpha <= alpha_split, zeta fitted on alpha > alpha_split) of a curve nu(alpha) (linearised fit).

    >>> a = np.array([0.5, 1.0, 1.5, 2.0])
    >>> [round(z, 6) for z in split_zetas(a, response.nu_eq4star(a, 1.0, "bcc"), kind="bcc")]
    [1.0, 1.0]
    """
    alphas, nu = np.asarray(alphas, float), np.asarray(nu, float)
    below, above = (alphas > 0) & (alphas <= alpha_split + 1e-12), alphas > alpha_split + 1e-12
    if not (below.any() and above.any()):
        raise ValueError(f"alpha_split = {alpha_split!r}: the curve needs alphas on both sides of it, "
                         f"got {alphas.min()} to {alphas.max()}")
    return (float(response.fit_zeta(nu[below], alphas[below], kind)),
            float(response.fit_zeta(nu[above], alphas[above], kind)))


def matches_then_diverges(alphas, nu, *, kind, alpha_split=1.0, match=MATCH_ZETA):
    """Section 2.2's 27^3 statement, tested quantitatively: the curve matches Eq. (4)/(6) at alpha <= alpha_split
    (the zeta fitted there reaches ``match``, the cut of every "zeta = 1" claim) and diverges above it (the zeta
    fitted at alpha > alpha_split is below ``match`` and below the one at small alpha).

    >>> a = np.linspace(0.1, 2.0, 20)
    >>> exact_then_off = np.where(a <= 1, response.nu_eq4star(a, 1.0, "bcc"), response.nu_eq4star(a, 0.97, "bcc"))
    >>> matches_then_diverges(a, exact_then_off, kind="bcc"), matches_then_diverges(a, response.nu_eq4star(a, 0.98, "bcc"), kind="bcc")
    (True, False)
    """
    below, above = split_zetas(alphas, nu, kind=kind, alpha_split=alpha_split)
    return bool(below >= match and above < match and above < below)


def array_matches_then_diverges(*, kind, n, alpha_split=1.0):
    """``matches_then_diverges`` of the cached n^3 array with rotation free.

    >>> array_matches_then_diverges(kind="bcc", n=27)
    False
    """
    alphas, nu = arrays.cached(kind, n, "free")
    return matches_then_diverges(alphas, nu, kind=kind, alpha_split=alpha_split)


def fcc_zeta_above_four_fifths(*, n):
    """Whether the fitted zeta of the FCC n^3 array exceeds the material element's xi = 4/5 (Appendix A).

    >>> fcc_zeta_above_four_fifths(n=1), fcc_zeta_above_four_fifths(n=2)
    (False, True)
    """
    return bool(arrays.fitted_zeta("fcc", n) > 0.8)


def threshold_margins():
    """[(claim id, criterion, threshold, measured, margin)] of the array claims resting on the cut MATCH_ZETA or THRESHOLDS.

    The margin is how far the measurement is on the passing side (negative: it fails the cut).

    >>> [(r[0], r[2], round(r[3], 4)) for r in threshold_margins() if r[0] == "fig3-fcc-zeta-7"]
    [('fig3-fcc-zeta-7', 0.995, 0.9946)]
    """
    rows = []
    for claim_id, (kind, n) in (("fig3-fcc-zeta-7", ("fcc", 7)), ("fig5-bcc-zeta-27", ("bcc", 27))):
        zeta = float(arrays.fitted_zeta(kind, n))
        rows.append((claim_id, f"$\\zeta$ of the {kind.upper()} ${n}^3$ array (linearised fit) $\\ge$", MATCH_ZETA, zeta,
                     zeta - MATCH_ZETA))
    for claim_id, kind in (("s21-fcc-array-min", "fcc"), ("s22-bcc-array-min", "bcc")):
        n = smallest_matching_array(kind=kind) or max(arrays.ARRAYS[kind])
        which = "first" if smallest_matching_array(kind=kind) else "largest cached (none reaches the cut)"
        zeta = float(arrays.fitted_zeta(kind, n))
        rows.append((claim_id, f"$\\zeta$ of the {which} {kind.upper()} array, ${n}^3$, $\\ge$", MATCH_ZETA, zeta,
                     zeta - MATCH_ZETA))
    alphas, nu = arrays.cached("bcc", 27, "free")
    below, above = split_zetas(alphas, nu, kind="bcc")
    rows.append(("s22-bcc-array-27-alpha", "$\\zeta$ of BCC $27^3$ fitted on $0 < \\alpha \\le 1$, $\\ge$", MATCH_ZETA, below,
                 below - MATCH_ZETA))
    rows.append(("s22-bcc-array-27-alpha", "$\\zeta$ of BCC $27^3$ fitted on $1 < \\alpha \\le 2$, $<$", MATCH_ZETA, above,
                 MATCH_ZETA - above))
    for z in THRESHOLDS:
        fcc, bcc = first_arrays_reaching(threshold=z)
        rows.append(("s22-bcc-more-cells", f"cells per edge to reach $\\zeta \\ge {z}$: BCC {bcc} minus FCC {fcc}, $>$", 0,
                     (bcc or float("inf")) - fcc, (bcc or float("inf")) - fcc))
    zeta2 = float(arrays.fitted_zeta("fcc", 2))
    rows.append(("appA-array-xi-gt", "$\\zeta$ of the FCC $2^3$ array, $>$ (the paper's $4/5$)", 0.8, zeta2, zeta2 - 0.8))
    return rows


for _claim_id, (_kind, _n) in ZETA_CLAIMS.items():
    CLAIMS.add(_claim_id, partial(array_zeta, kind=_kind, n=_n))
del _claim_id, _kind, _n
CLAIMS.add("s21-fcc-array-min", lambda: smallest_matching_array(kind="fcc"))
CLAIMS.add("s22-bcc-array-min", lambda: smallest_matching_array(kind="bcc"))
CLAIMS.add("s22-bcc-more-cells", lambda: bcc_needs_more_cells(thresholds=THRESHOLDS))
CLAIMS.add("s22-bcc-array-27-alpha", lambda: array_matches_then_diverges(kind="bcc", n=27))
CLAIMS.add("appA-array-xi-gt", lambda: fcc_zeta_above_four_fifths(n=2))
