"""Chapter 13, xi against coordination: the published statements our periodic packings are compared with.

Not the paper's claims: the issue asks where our moduli against coordination meet
the jamming literature (Agnolin & Roux 2007, Makse et al. 1999 and 2004, Zaccone
& Scossa-Romano 2011), each statement in the ledger as reproduced, differs or
not comparable. Only the abstracts can be read here, so every statement is a
qualitative one; where its words carry no number, the criterion is ours and is
stated here (``threshold_margins`` shows by how much the data pass or miss it).

Everything is computed from the coordination cache (``coordination.read_cache()``,
rebuilt by ``python -m derivations.coordination --rebuild-cache``), never solved
here. A state is one seed at one radius growth; ``coordination_analysis.grid``
arranges a value of every state as a (growth, seed) array (``quantity``,
``over_seeds``: the chapter's analysis, which these claims share).

>>> CLAIMS["lit-zaccone-linear-2d"]()
True
"""
import numpy as np
import sympy

from .. import coordination, homogenize
from ..coordination_analysis import moduli_of, over_seeds, quantity
from ..symbols import alpha_star
from .registry import Claims

__all__ = ["CLAIMS", "NEAR_GROWTHS", "ZERO_CROSSING_SE", "GOOD_ESTIMATE", "zero_crossing", "affine_shear_ratio",
           "affine_ratios", "shear_fails_more_than_bulk", "affine_bulk_is_good",
           "shear_worst_without_tangential_springs", "shear_vanishes_linearly_at_2d", "threshold_margins"]

CLAIMS = Claims()

#: The near-isostatic states of the frictionless network: the three smallest positive growths.
NEAR_GROWTHS = coordination.GROWTHS[1:4]
#: "Vanishes at the isostatic point": the line's zero lies within this many standard errors of z = 2d (ours).
ZERO_CROSSING_SE = 3.0
#: A "good estimate" (Agnolin & Roux) or a "valid" affine assumption (Makse et al.) of the bulk modulus: the
#: affine kappa within 10 % of the packing's, kappa / kappa_affine >= 0.9 (ours; the abstracts give no number).
GOOD_ESTIMATE = 0.9


def _rows(rows):
    return coordination.read_cache() if rows is None else rows


def zero_crossing(key, *, rows=None, growths=NEAR_GROWTHS):
    """(slope, z0, standard error of z0) of the least-squares line key = s (z - z0) through the frictionless states.

    Every seed at each of ``growths``, alpha = 0, rotation free (at alpha = 0 rotation plays no part).

    >>> slope, z0, se = zero_crossing("G")
    >>> round(z0, 2), se < 0.05
    (6.0, True)
    """
    near = [r for r in _rows(rows) if r["g"] in growths]
    z = np.array([r["z"] for r in near])
    y = np.array([moduli_of(r, "free", 0.0)[key] for r in near])
    (s, b), cov = np.polyfit(z, y, 1, cov=True)
    gradient = np.array([b / s**2, -1 / s])  # d z0 / d(s, b) of z0 = -b / s
    return float(s), float(-b / s), float(np.sqrt(gradient @ cov @ gradient))


def affine_shear_ratio(scheme, alpha):
    """G / kappa_affine of the uniform-strain (``"voigt"``, Eq. 10) or SC uniform-stress (``"reuss"``, Eq. 13) estimate.

    Both at xi = 1, from G / kappa = 3 (1 - 2 nu) / (2 (1 + nu)); exact, at a number or a symbol alpha.

    >>> affine_shear_ratio("voigt", 1), affine_shear_ratio("voigt", sympy.Symbol("alpha"))
    (3/2, 3*(3*alpha + 2)/10)
    """
    nu = homogenize.poisson_ratio_expression("sc", scheme).subs(alpha_star, sympy.nsimplify(alpha))
    return sympy.factor(sympy.simplify(3 * (1 - 2 * nu) / (2 * (1 + nu))))


def affine_ratios(rotation, alpha, *, rows=None):
    """(kappa / kappa_affine, G / G_Voigt, G / G_Reuss-SC or None at alpha = 0) of every state, (growth, seed) arrays.

    >>> kappa, G, _ = affine_ratios("free", 1.0)
    >>> bool(np.all(G < kappa))
    True
    """
    rows = _rows(rows)
    kappa_ratio = quantity(rotation, alpha, "kappa_over_affine", rows=rows)
    G_over_affine = quantity(rotation, alpha, "G_over_kappa", rows=rows) * kappa_ratio
    reuss = G_over_affine / float(affine_shear_ratio("reuss", alpha)) if alpha > 0 else None
    return kappa_ratio, G_over_affine / float(affine_shear_ratio("voigt", alpha)), reuss


def shear_fails_more_than_bulk(*, rows=None):
    """Agnolin & Roux: the affine estimate "badly fails" for G, "especially in low z configurations".

    Our reading (rotation free, every alpha of the cache): G / G_Voigt lies below kappa / kappa_affine in every
    state, and the seed mean of G / G_Voigt rises with z at every alpha.

    >>> shear_fails_more_than_bulk()
    True
    """
    rows = _rows(rows)
    rising = True
    for alpha in coordination.ALPHAS:
        mean = over_seeds(affine_ratios("free", alpha, rows=rows)[1])[0]
        rising &= bool(np.all(np.diff(mean[~np.isnan(mean)]) > 0))
    return _shear_below_bulk(rows) and rising


def _shear_below_bulk(rows):
    """G / G_Voigt below kappa / kappa_affine in every rotation-free state, at every alpha (the contrast)."""
    out = True
    for alpha in coordination.ALPHAS:
        kappa_ratio, G_ratio, _ = affine_ratios("free", alpha, rows=rows)
        ok = ~np.isnan(G_ratio)
        out &= bool(np.all(G_ratio[ok] < kappa_ratio[ok]))
    return out


def _lowest_bulk_ratio(rows):
    return min(float(np.nanmin(affine_ratios("free", alpha, rows=rows)[0])) for alpha in coordination.ALPHAS if alpha > 0)


def affine_bulk_is_good(*, rows=None, limit=GOOD_ESTIMATE):
    """Agnolin & Roux ("good estimates of bulk modulus") and Makse et al. ("valid for K"): is kappa affine to 10 %?

    Rotation free, every alpha > 0 (the published packings have tangential forces), every state:
    kappa / kappa_affine >= ``limit``.

    >>> affine_bulk_is_good(), affine_bulk_is_good(limit=0.75)
    (False, True)
    """
    return _lowest_bulk_ratio(_rows(rows)) >= limit


def shear_worst_without_tangential_springs(*, rows=None):
    """Makse et al.: the affine assumption fails for the shear modulus, "particularly for packings without tangential
    forces" (and holds for K). Our reading, rotation free: G / G_Voigt is below kappa / kappa_affine in every state
    (the contrast), and at every growth the frictionless (alpha = 0) seed mean of G / G_Voigt is the lowest of all
    alphas.

    >>> shear_worst_without_tangential_springs()
    True
    """
    rows = _rows(rows)
    means = {alpha: over_seeds(affine_ratios("free", alpha, rows=rows)[1])[0] for alpha in coordination.ALPHAS}
    lowest = all(means[0.0][k] < min(means[a][k] for a in coordination.ALPHAS if a > 0)
                 for k in range(len(coordination.GROWTHS)) if not np.isnan(means[0.0][k]))
    return _shear_below_bulk(rows) and lowest


def shear_vanishes_linearly_at_2d(*, rows=None, within=ZERO_CROSSING_SE):
    """Zaccone & Scossa-Romano: with central forces, mu vanishes at the isostatic point linearly, mu ~ (z - 2d).

    Our reading: the line through G of the near-isostatic frictionless states reaches zero within ``within``
    standard errors of z = 2d = 6.

    >>> shear_vanishes_linearly_at_2d()
    True
    """
    _, z0, se = zero_crossing("G", rows=_rows(rows))
    return abs(z0 - coordination.Z_ISO["frictionless"]) <= within * se


def threshold_margins(*, rows=None):
    """(claim id, criterion, threshold, value, margin) for each claim resting on a threshold of ours; margin > 0 passes.

    >>> [(claim_id, round(margin, 2)) for claim_id, _, _, _, margin in threshold_margins()][:1]
    [('lit-ar-voigt-bulk-good', -0.11)]
    """
    rows = _rows(rows)
    lowest = _lowest_bulk_ratio(rows)
    _, z0, se = zero_crossing("G", rows=rows)
    distance = abs(z0 - coordination.Z_ISO["frictionless"]) / se
    bulk = ("lowest kappa / kappa_affine, rotation free, alpha > 0", GOOD_ESTIMATE, lowest, lowest - GOOD_ESTIMATE)
    return [("lit-ar-voigt-bulk-good", *bulk), ("lit-makse-affine-bulk", *bulk),
            ("lit-zaccone-linear-2d", "|z0 - 6| in standard errors of z0", ZERO_CROSSING_SE, distance,
             ZERO_CROSSING_SE - distance)]


CLAIMS.add("lit-ar-voigt-shear-fails", shear_fails_more_than_bulk)
CLAIMS.add("lit-ar-voigt-bulk-good", affine_bulk_is_good)
CLAIMS.add("lit-makse-affine-bulk", affine_bulk_is_good)
CLAIMS.add("lit-makse-affine-shear", shear_worst_without_tangential_springs)
CLAIMS.add("lit-zaccone-linear-2d", shear_vanishes_linearly_at_2d)
