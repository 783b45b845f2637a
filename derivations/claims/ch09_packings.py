"""What computes the Section 4 claims that our stored random packings check (chapter 9): their sizes.

The measurements on them come in chapter 10 (``ch10_specimens``). Also here:
the contact density that the paper's Eq. (20) implies for a given xi, which
both chapters read backwards.
"""
from .. import packing
from .registry import Claims

__all__ = ["CLAIMS", "eq20_beta_D3", "stored_sphere_count"]

CLAIMS = Claims()


def stored_sphere_count(*, size):
    """The sphere count shared by every stored configuration of nominal ``size`` (loaded from its file).

    >>> stored_sphere_count(size=3430)
    3430
    """
    counts = {packing.load_configuration(name).n for name, (n, _, _) in packing.CONFIGURATIONS.items() if n == size}
    if len(counts) != 1:
        raise ValueError(f"stored configurations of nominal size {size} have counts {sorted(counts)}")
    return counts.pop()


def eq20_beta_D3(xi, *, slope, intercept):
    """The beta D^3 at which the line xi = slope beta D^3 + intercept (Eq. 20) gives ``xi``.

    >>> round(eq20_beta_D3(0.55, slope=0.164, intercept=-0.143), 3)
    4.226
    """
    return (xi - intercept) / slope


CLAIMS.add("s4-spheres-small", lambda: stored_sphere_count(size=3430))
CLAIMS.add("s4-spheres-large", lambda: stored_sphere_count(size=29660))
