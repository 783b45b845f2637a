"""Chapter 7, the pre-compressed BCC cell (Section 2.2): nu at an initial overlap, and its limit.

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
Overlaps are relative, delta0 / D, with D = 2R the sphere diameter.
"""
from functools import partial

import numpy as np

from .. import precompression
from .registry import Claims

__all__ = ["CLAIMS", "D", "OVERLAPS", "OVERLAP_CLAIMS", "precompressed_bcc_nu", "excess_over_half", "tends_to_half"]

CLAIMS = Claims()

#: Diameter D = 2R of the spheres of the pre-compression solves (R = 1).
D = 2.0
#: The relative overlaps delta0 / D of the trend towards nu = 1/2.
OVERLAPS = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6)
#: {claim id: relative overlap delta0 / D}: Section 2.2's two pre-compressed DEM runs.
OVERLAP_CLAIMS = {"s22-bcc-precomp-001": 0.01, "s22-bcc-precomp-0001": 0.001}


def precompressed_bcc_nu(*, relative_overlap, alpha=0.5):
    """nu of the lone BCC cell with rotation free, pre-compressed to the overlap delta0 = relative_overlap * D.

    >>> round(precompressed_bcc_nu(relative_overlap=0.01), 6), round(precompressed_bcc_nu(relative_overlap=0.0), 12)
    (0.507614, 0.5)
    """
    return float(precompression.poisson_ratio("bcc", relative_overlap * D, alpha, rotation="free", R=D / 2))


def excess_over_half(*, relative_overlaps=OVERLAPS, alpha=0.5):
    """nu - 1/2 of the pre-compressed lone BCC cell at each relative overlap delta0 / D.

    >>> excess = excess_over_half(relative_overlaps=(1e-2, 1e-6))
    >>> round(float(excess[0]), 6), round(float(excess[1] / 1e-6), 4)
    (0.007614, 0.75)
    """
    return np.array([precompressed_bcc_nu(relative_overlap=f, alpha=alpha) - 0.5 for f in relative_overlaps])


def tends_to_half(*, relative_overlaps=OVERLAPS, alpha=0.5):
    """Whether nu - 1/2 falls with the overlap, linearly (its ratio to delta0/D settles), and is 0 at delta0 = 0.

    >>> tends_to_half(relative_overlaps=(1e-3, 1e-5, 1e-6))
    True
    """
    excess = excess_over_half(relative_overlaps=relative_overlaps, alpha=alpha)
    slopes = [e / f for e, f in zip(excess, relative_overlaps)]
    exact_at_zero = abs(precompressed_bcc_nu(relative_overlap=0.0, alpha=alpha) - 0.5) < 1e-12
    decreasing = all(a > b > 0 for a, b in zip(excess, excess[1:]))
    return bool(exact_at_zero and decreasing and abs(slopes[-1] - slopes[-2]) < 1e-3 * slopes[-1])


for _claim_id, _overlap in OVERLAP_CLAIMS.items():
    CLAIMS.add(_claim_id, partial(precompressed_bcc_nu, relative_overlap=_overlap))
del _claim_id, _overlap
CLAIMS.add("s22-bcc-precomp-limit", lambda: tends_to_half(relative_overlaps=OVERLAPS))
