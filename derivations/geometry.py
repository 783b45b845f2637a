"""The geometry under every packing: the one neighbour search and the one rule for walls.

- ``neighbour_pairs``: every pair within reach, each once (a k-d tree, scipy;
  periodic cells through the minimum image, or through their images when the
  cell is tilted or smaller than twice the reach);
- ``wall_masks``: which spheres are on which wall.

``spheres.Packing`` finds its contacts and its walls with these, once, when it is made.

>>> i, j, branch = neighbour_pairs([[0, 0, 0], [2, 0, 0], [9, 0, 0]], 1.0)
>>> i.tolist(), j.tolist(), branch.tolist()
([0], [1], [[2.0, 0.0, 0.0]])
"""
import numpy as np

from . import validate

__all__ = ["MAX_IMAGE_SHIFTS", "neighbour_pairs", "wall_masks"]


#: The most periodic images of each sphere ``neighbour_pairs`` looks through in a tilted or small cell (a reduced
#: cell in which no sphere overlaps its own image by half its radius needs far fewer: the SC unit cell 125).
MAX_IMAGE_SHIFTS = 100_000


def neighbour_pairs(positions, reach, *, cell=None, periodic=False):
    """(i, j, branch): every pair with centre distance d <= reach_i + reach_j, each once, in the order of (i, j).

    ``reach``: one number per sphere (or one for all). Not periodic: pairs
    i < j, branch x_j - x_i. Periodic (``cell``, rows the edge vectors): every
    image of j within reach of i, i <= j, branch x_j + shift - x_i; a sphere
    touches its own image once (the shift whose first nonzero component is
    positive). One k-d tree (scipy) in every case: with the minimum image for an
    orthogonal cell more than four reaches wide, else over the images needed.

    >>> i, j, b = neighbour_pairs([[0.0, 0.0, 0.0]], 1.0, cell=np.eye(3) * 2, periodic=True)  # a simple cubic cell
    >>> len(i), b.tolist()
    (3, [[0.0, 0.0, 2.0], [0.0, 2.0, 0.0], [2.0, 0.0, 0.0]])
    """
    from scipy.spatial import cKDTree

    x = np.asarray(positions, float)
    n = len(x)
    reach = np.broadcast_to(np.asarray(reach, float), (n,))
    empty = (np.zeros(0, int), np.zeros(0, int), np.zeros((0, 3)))
    if n == 0:
        return empty
    cutoff = 2 * float(reach.max())
    if not periodic:
        pairs = cKDTree(x).query_pairs(cutoff, output_type="ndarray")
        i, j = pairs[:, 0], pairs[:, 1]
        branch = x[j] - x[i]
        return _ordered(i, j, branch, reach)
    cell = np.asarray(cell, float)
    lengths = np.diag(cell)
    orthogonal = not np.count_nonzero(cell - np.diag(lengths))
    if orthogonal and cutoff < 0.5 * float(lengths.min()):
        inside = np.mod(x, lengths)
        inside[inside >= lengths] = 0.0  # np.mod can round up to the box length itself
        pairs = cKDTree(inside, boxsize=lengths).query_pairs(cutoff, output_type="ndarray")
        i, j = pairs[:, 0], pairs[:, 1]
        branch = inside[j] - inside[i]
        branch -= lengths * np.round(branch / lengths)  # the one image within reach
        return _ordered(i, j, branch, reach)
    # a tilted or small cell: the images within reach, searched in one tree
    heights = abs(np.linalg.det(cell)) / np.linalg.norm(np.cross(cell[[1, 2, 0]], cell[[2, 0, 1]]), axis=1)
    counts = np.ceil(cutoff / heights)
    shifts_needed = float(np.prod(2 * counts + 1))
    if not shifts_needed <= MAX_IMAGE_SHIFTS:  # a skewed basis of a sound lattice, or a cell far thinner than a sphere
        raise ValueError(f"the periodic cell {np.round(cell, 6).tolist()} is too thin or too skewed for spheres that "
                         f"reach {cutoff:.6g}: the search would look through {shifts_needed:.3g} images of each sphere "
                         f"(at most {MAX_IMAGE_SHIFTS}); give the cell's edges in reduced form (e.g. "
                         "ase.geometry.minkowski_reduce), or check the radii and the cell's units")
    counts = counts.astype(int)
    shifts = np.array([(a, b, c) for a in range(-counts[0], counts[0] + 1) for b in range(-counts[1], counts[1] + 1)
                       for c in range(-counts[2], counts[2] + 1)])
    images = (x[None, :, :] + (shifts @ cell)[:, None, :]).reshape(-1, 3)
    found = cKDTree(images).query_ball_point(x, cutoff, return_sorted=True)
    i = np.repeat(np.arange(n), [len(f) for f in found])
    k = np.concatenate([np.asarray(f, int) for f in found]) if len(i) else np.zeros(0, int)
    j, s = k % n, shifts[k // n]
    first = np.where(s[:, 0] != 0, s[:, 0], np.where(s[:, 1] != 0, s[:, 1], s[:, 2]))
    once = (i < j) | ((i == j) & (first > 0))
    i, j, s = i[once], j[once], s[once]
    branch = x[j] + s @ cell - x[i]
    order = np.lexsort((s[:, 2], s[:, 1], s[:, 0], j, i))
    return _ordered(i[order], j[order], branch[order], reach)


def _ordered(i, j, branch, reach):
    """The pairs within reach_i + reach_j, sorted by (i, j) (stable: images of one pair keep their order)."""
    d = np.linalg.norm(branch, axis=1)
    close = d <= reach[i] + reach[j]
    i, j, branch = i[close], j[close], branch[close]
    order = np.lexsort((j, i))
    return i[order].astype(np.int64), j[order].astype(np.int64), branch[order]


def wall_masks(positions, planes, reach):
    """(N, 3, 2): sphere s is on the low (0) or high (1) wall of axis k: its centre within ``reach`` of the plane.

    The one rule for every packing between walls; ``reach`` (one per sphere,
    or one for all) says how far from the plane a centre may lie and the
    sphere still touch the wall: R_s (1 + tol) when the planes are the
    container's faces (a DEM packing), R tol for the paper's walls through the
    outermost centres of a crystal, R (1 + tol) - R0 for a random specimen's
    walls through the centres of its jammed spheres of radius R0.

    >>> wall_masks([[1.0, 1.0, 1.0], [2.5, 1.0, 1.0]], [[0, 4], [0, 2], [0, 2]], [1.0, 1.0])[:, 0].tolist()
    [[True, False], [False, False]]
    """
    x = validate.finite_array(positions, "positions", shape=(None, 3))
    planes = validate.finite_array(planes, "wall planes", shape=(3, 2))
    if np.any(planes[:, 0] >= planes[:, 1]):
        raise ValueError(f"wall planes {planes.tolist()!r} must be 3 (low, high) pairs with low < high")
    reach = validate.finite_array(reach, "reach")
    if reach.shape not in ((), (len(x),)) or np.any(reach < 0):
        raise ValueError(f"reach = {reach.tolist()!r}: one distance >= 0, or one per sphere ({len(x)})")
    reach = np.broadcast_to(reach, (len(x),))[:, None]
    return np.stack([x - planes[:, 0] <= reach, planes[:, 1] - x <= reach], axis=2)
