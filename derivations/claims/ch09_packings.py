"""Registry of the Section 4 claims that our own random specimens check (sizes only; the measurements come later)."""
from .. import packing
from .registry import Claims

CLAIMS = Claims()


def _stored_size(size):
    """The sphere count shared by every stored configuration of the given nominal size (loaded from its file)."""
    counts = {packing.load_configuration(name).n for name, (n, _, _) in packing.CONFIGURATIONS.items() if n == size}
    if len(counts) != 1:
        raise ValueError(f"stored configurations of nominal size {size} have counts {sorted(counts)}")
    return counts.pop()


@CLAIMS.computes("s4-spheres-small")
def spheres_small(claim_id):
    """Spheres in our stored small specimens (Section 4: Specimens 1-3 have 3430)."""
    return _stored_size(3430)


@CLAIMS.computes("s4-spheres-large")
def spheres_large(claim_id):
    """Spheres in our stored large specimen (Section 4: Specimens 4-6 have 29 660)."""
    return _stored_size(29660)
