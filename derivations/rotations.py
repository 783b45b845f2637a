"""Particle rotations of a random specimen: magnitudes, the ratio max / rms and clusters (Section 4, Fig. 9).

The paper's <Omega>_max / <Omega>_avg is the largest over the particles of
the rms-in-time angular speed, over its rms across particles. A quasi-static
linear response has no time: at a constant loading rate each particle's
angular speed is its rotation over the loading time, so the ratio becomes
max_i |R theta_i| / rms_i |R theta_i|.
"""
import math

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from . import validate

__all__ = ["MAX_SHUFFLES", "clustering", "max_over_rms", "rotation_magnitudes"]

#: The most random relabellings ``clustering`` draws: each costs a pass over the contacts (about 0.1 ms per
#: thousand); 10**5 of a 30 000-sphere specimen already take minutes, and the mean is converged long before.
MAX_SHUFFLES = 10**5


def rotation_magnitudes(solution):
    """|R theta| of every sphere (the quasi-static counterpart of the paper's angular speed Omega).

    >>> from types import SimpleNamespace
    >>> rotation_magnitudes(SimpleNamespace(rotations=np.array([[3.0, 4.0, 0.0], [0.0, 0.0, 0.0]])))
    array([5., 0.])
    """
    if not hasattr(solution, "rotations"):
        raise ValueError(f"rotation_magnitudes takes a solution with per-sphere rotations (solve(...).rotations), "
                         f"not {type(solution).__name__}")
    return np.linalg.norm(validate.finite_array(solution.rotations, "solution.rotations", shape=(None, 3)), axis=1)


def max_over_rms(values):
    """<Omega>_max / <Omega>_avg of Section 4: the largest value over the root-mean-square over all particles.

    >>> round(max_over_rms([1.0, 1.0, 1.0, 3.0]), 12)  # 3 / sqrt(3)
    1.732050807569
    """
    values = _magnitudes(values, "values")
    rms = math.sqrt(float(np.mean(values**2)))
    if rms == 0:
        raise ValueError("every rotation is zero: the ratio max / rms is undefined (is rotation prohibited?)")
    return float(values.max() / rms)


def _magnitudes(values, name):
    """A non-empty 1-D array of finite values >= 0 (one per sphere), else a ValueError naming it."""
    values = validate.finite_array(values, name, shape=(None,), fix="one |R theta| per sphere")
    if not len(values):
        raise ValueError(f"{name} is empty: give one |R theta| per sphere")
    if not values.min() >= 0:
        raise ValueError(f"{name}: sphere {int(np.argmin(values))} has {float(values.min())!r}; magnitudes are >= 0")
    return values


def clustering(magnitudes, i, j, *, factor=2.0, shuffles=200, seed=0):
    """Do the spheres rotating more than ``factor`` x rms touch each other more often than chance?

    ``i``, ``j``: the two spheres of each contact. Returns the number of such
    spheres, the fraction of them with a contact to another one, the same
    fraction averaged over ``shuffles`` random relabellings (seeded), its
    largest value over them, and the size of the largest contact-connected
    cluster of such spheres.

    >>> i, j = np.arange(19), np.arange(1, 20)  # a chain 0-1-...-19 whose spheres 5 and 6 rotate fast
    >>> m = np.ones(20)
    >>> m[[5, 6]] = 10.0
    >>> c = clustering(m, i, j)
    >>> c["count"], c["neighbour_fraction"], c["largest_cluster"]
    (2, 1.0, 2)
    """
    m = _magnitudes(magnitudes, "magnitudes")
    i = validate.finite_array(i, "i", shape=(None,)).astype(int)
    j = validate.finite_array(j, "j", shape=(len(i),), fix="one second sphere per contact").astype(int)
    if len(i) and not (i.min() >= 0 and j.min() >= 0 and max(i.max(), j.max()) < len(m)):
        raise ValueError(f"contacts name spheres {min(i.min(), j.min())} to {max(i.max(), j.max())}: "
                         f"they must be 0 to {len(m) - 1}, one per magnitude")
    factor = validate.real(factor, "factor", low=0, low_open=True)
    shuffles = validate.integer(shuffles, "shuffles", low=1, high=MAX_SHUFFLES,
                                fix="each shuffle is a pass over the contacts; the book uses 200")
    seed = validate.integer(seed, "seed", low=0, fix="the seed of numpy's default_rng, a whole number >= 0")
    if not len(i):
        raise ValueError("there are no contacts (i and j are empty): the fraction of fast spheres touching each "
                         "other is undefined")
    rms = math.sqrt(float(np.mean(m**2)))
    if rms == 0:
        raise ValueError("every rotation is zero: the spheres rotating more than factor x rms are undefined "
                         "(as for max_over_rms; is rotation prohibited?)")
    fast = m > factor * rms

    def neighbour_fraction(mask):
        touching = np.zeros(len(mask), bool)
        both = mask[i] & mask[j]
        touching[i[both]] = touching[j[both]] = True
        return float(touching[mask].mean()) if mask.any() else 0.0

    rng = np.random.default_rng(seed)
    shuffled = [neighbour_fraction(rng.permutation(fast)) for _ in range(shuffles)]
    keep = fast[i] & fast[j]
    graph = sp.coo_matrix((np.ones(int(keep.sum())), (i[keep], j[keep])), shape=(len(m), len(m)))
    _, labels = connected_components(graph, directed=False)
    largest = int(np.bincount(labels[fast]).max()) if fast.any() else 0
    return {"count": int(fast.sum()), "neighbour_fraction": neighbour_fraction(fast),
            "neighbour_fraction_random": float(np.mean(shuffled)),
            "neighbour_fraction_random_max": float(max(shuffled)),
            "largest_cluster": largest}
