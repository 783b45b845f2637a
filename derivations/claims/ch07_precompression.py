"""Chapter 7, the pre-compressed BCC cell (Section 2.2): nu at an initial overlap, and its limit.

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
from .. import precompression
from .registry import Claims

CLAIMS = Claims()

#: Diameter D = 2R of the spheres of the pre-compression solves (R = 1).
D = 2.0


@CLAIMS.computes("s22-bcc-precomp-001", "s22-bcc-precomp-0001")
def precompressed_bcc_nu(claim_id):
    """nu of the lone BCC cell with rotation, pre-compressed to overlap 0.01 D or 0.001 D (Section 2.2)."""
    fraction = 0.01 if claim_id.endswith("-001") else 0.001
    return float(precompression.poisson_ratio("bcc", fraction * D, 0.5, "free", R=D / 2))


OVERLAPS = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6)


@CLAIMS.computes("s22-bcc-precomp-limit")
def precompression_limit(claim_id):
    """nu - 1/2 falls with the overlap, linearly (its ratio to delta0/D settles), and is 0 at delta0 = 0."""
    excess = [precompression.poisson_ratio("bcc", f * D, 0.5, "free", R=D / 2) - 0.5 for f in OVERLAPS]
    slopes = [e / f for e, f in zip(excess, OVERLAPS)]
    exact_at_zero = abs(precompression.poisson_ratio("bcc", 0.0, 0.5, "free", R=D / 2) - 0.5) < 1e-12
    decreasing = all(a > b > 0 for a, b in zip(excess, excess[1:]))
    return bool(exact_at_zero and decreasing and abs(slopes[-1] - slopes[-2]) < 1e-3 * slopes[-1])
