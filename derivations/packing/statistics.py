"""Statistics of a random packing's contact network: close pairs and overlaps, rattlers, clusters, fabric, beta D^3.

Functions of arrays (centres, contact pairs), shared by the stored
configurations (``storage``: overlaps checked on load) and the specimens.

>>> rattlers(3, [0, 1], [1, 2], z_min=2).tolist()
[True, True, True]
"""
import math
import numbers

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from .. import validate
from ..spheres import neighbour_pairs

__all__ = ["OVERLAP_TOLERANCE", "Z_MIN", "clusters", "contact_density_D3", "fabric", "fabric_anisotropy", "overlaps",
           "pairs_within", "rattlers"]

#: Relative overlap tolerance of a jammed configuration: centre distance < 2 R0 (1 - tol) is an error.
OVERLAP_TOLERANCE = 1e-6


#: Fewest contacts (sphere + wall) a sphere of the mechanical network keeps (d + 1 in 3-D).
Z_MIN = 4


def pairs_within(positions, L, periodic, cutoff):
    """Pairs (i < j) with centre distance <= cutoff and the branch vectors i -> j (minimum image if periodic):
    ``spheres.neighbour_pairs``, the one search.

    >>> cubic = 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T  # eight spheres stacked 2 x 2 x 2
    >>> i, j, branch = pairs_within(cubic, 4.0, False, 2.0 * (1 + 1e-6))
    >>> len(i), (int(i[0]), int(j[0])), branch[0].tolist()
    (12, (0, 1), [0.0, 0.0, 2.0])
    """
    positions = validate.finite_array(positions, "positions", shape=(None, 3))
    L = validate.real(L, "box edge L", low=0, low_open=True)
    if not isinstance(periodic, (bool, np.bool_)):
        raise ValueError(f"periodic = {periodic!r} must be True or False")
    cutoff = validate.real(cutoff, "cutoff", low=0, low_open=True)
    if periodic and not cutoff < L / 2:
        raise ValueError(f"cutoff = {cutoff!r} must be below half the periodic cell, L/2 = {L / 2:g}: the minimum "
                         "image would miss pairs")
    return neighbour_pairs(positions, cutoff / 2, cell=np.eye(3) * L, periodic=periodic)


def overlaps(positions, L, periodic, R, *, tol=OVERLAP_TOLERANCE):
    """Pairs whose centre distance is below 2R (1 - tol): overlaps beyond tolerance, (i, j, distance).

    >>> cubic = 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T
    >>> len(overlaps(cubic, 4.0, False, 1.0)[0]), len(overlaps(cubic, 4.0, False, 1.01)[0])
    (0, 12)
    """
    R = validate.real(R, "radius R", low=0, low_open=True)
    tol = validate.real(tol, "tol", low=0, high=0.1, low_open=True, high_open=True)
    i, j, b = pairs_within(positions, L, periodic, 2 * R * (1 - tol))
    d = np.linalg.norm(b, axis=1)
    keep = d < 2 * R * (1 - tol)
    return i[keep], j[keep], d[keep]


def rattlers(n, i, j, *, wall_contacts=None, z_min=Z_MIN):
    """Boolean mask of rattlers: spheres left with fewer than z_min contacts after repeated removal.

    A triangle 0-1-2 with a fourth sphere hanging from sphere 0: with z_min = 2 only sphere 3 rattles; with
    z_min = 3 removing it leaves the triangle short too.

    >>> rattlers(4, [0, 1, 2, 0], [1, 2, 0, 3], z_min=2).tolist()
    [False, False, False, True]
    >>> rattlers(4, [0, 1, 2, 0], [1, 2, 0, 3], z_min=3).tolist()
    [True, True, True, True]
    """
    if isinstance(z_min, bool) or not isinstance(z_min, numbers.Integral) or z_min < 1:
        raise ValueError(f"z_min = {z_min!r} must be an integer >= 1")
    n, i, j = _check_graph(n, i, j)
    if wall_contacts is None:
        walls = np.zeros(n, int)
    else:
        walls = validate.finite_array(wall_contacts, "wall_contacts", shape=(n,), fix="one count per sphere")
        if not np.all((walls >= 0) & (walls == np.round(walls))):
            raise ValueError(f"wall_contacts must be whole numbers >= 0; got {walls.tolist()[:5]}")
        walls = walls.astype(int)
    out = np.zeros(n, dtype=bool)
    while True:
        live = ~(out[i] | out[j])
        z = np.bincount(i[live], minlength=n) + np.bincount(j[live], minlength=n) + walls
        new = (z < z_min) & ~out
        if not new.any():
            return out
        out |= new


def clusters(n, i, j, members):
    """Connected-cluster label of each sphere in ``members`` (others -1), and the cluster sizes, largest first.

    >>> labels, sizes = clusters(5, np.array([0, 1, 3]), np.array([1, 2, 4]), np.ones(5, bool))
    >>> labels.tolist(), sizes.tolist()
    ([0, 0, 0, 1, 1], [3, 2])
    """
    n, i, j = _check_graph(n, i, j)
    members = np.asarray(members)
    if members.dtype != bool or members.shape != (n,):
        raise ValueError(f"members must be a boolean mask of shape (n,) = ({n},); got {members.dtype} {members.shape}")
    keep = members[i] & members[j]
    graph = coo_matrix((np.ones(keep.sum()), (i[keep], j[keep])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    labels = np.where(members, labels, -1)
    ids, sizes = np.unique(labels[members], return_counts=True)
    order = np.argsort(-sizes, kind="stable")
    relabel = {old: new for new, old in enumerate(ids[order])}
    return np.array([relabel.get(x, -1) for x in labels]), sizes[order]


def _check_graph(n, i, j):
    """n >= 0 and the contact pairs i, j as int arrays of one length with entries in [0, n)."""
    n = validate.integer(n, "sphere count n", low=0)
    pairs = []
    for name, v in (("i", i), ("j", j)):
        a = np.asarray(v)
        if a.ndim != 1 or (a.size and a.dtype.kind not in "iu"):
            raise ValueError(f"contact indices {name} must be a 1-D array of integers; got {a.dtype} {a.shape}")
        a = a.astype(int)
        bad = np.flatnonzero((a < 0) | (a >= n))
        if bad.size:
            raise ValueError(f"contact index {name}[{bad[0]}] = {a[bad[0]]} is out of range: 0 <= {name} < n = {n}")
        pairs.append(a)
    if len(pairs[0]) != len(pairs[1]):
        raise ValueError(f"contact indices i and j must have one length; got {len(pairs[0])} and {len(pairs[1])}")
    return n, pairs[0], pairs[1]


def fabric(normals):
    """The fabric tensor <n n> of the contact normals (3 x 3); I/3 for an isotropic fabric.

    >>> fabric(np.eye(3)).round(6).tolist()
    [[0.333333, 0.0, 0.0], [0.0, 0.333333, 0.0], [0.0, 0.0, 0.333333]]
    """
    n = validate.finite_array(normals, "contact normals", shape=(None, 3))
    if len(n) == 0:
        raise ValueError("the fabric of no contacts is undefined")
    length = np.linalg.norm(n, axis=1)
    bad = np.flatnonzero(~(np.abs(length - 1) <= 1e-9))
    if bad.size:
        raise ValueError(f"contact normal {bad[0]} = {n[bad[0]].tolist()} has length {length[bad[0]]:.12g}: "
                         "normals must be unit vectors")
    return n.T @ n / len(n)


def fabric_anisotropy(normals):
    """Deviatoric norm |<n n> - I/3| and its expected value sqrt(2 / (3 N_c)) for N_c independent isotropic normals.

    >>> [round(x, 6) for x in fabric_anisotropy(np.eye(3))]  # isotropic, and sqrt(2/9)
    [0.0, 0.471405]
    """
    F = fabric(normals)
    return float(np.linalg.norm(F - np.eye(3) / 3)), math.sqrt(2 / (3 * len(normals)))


def contact_density_D3(n_contacts, volume, R):
    """beta D^3: contacts per unit volume times D^3, D = 2R (Eq. 20).

    >>> contact_density_D3(12, 8.0, 1.0)  # 12 contacts in a volume of 8 with D = 2
    12.0
    """
    n_contacts = validate.real(n_contacts, "n_contacts", low=0)
    volume = validate.real(volume, "volume", low=0, low_open=True)
    R = validate.real(R, "radius R", low=0, low_open=True)
    return n_contacts / volume * (2 * R) ** 3
