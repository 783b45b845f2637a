"""The spheres numbered along a space-filling curve before a large solve: neighbours in space, neighbours in memory.

A packing's spheres come in the order a generator or a DEM code left them,
often random in space (the stored 10^5-sphere packing: median |i - j| of a
contact about N / 3). A sparse product with K then reads the rows of the
vectors it multiplies in random order, and every read misses the cache.
Numbered along a Z-order (Morton) curve of the sphere centres, the spheres of
one contact are mostly close in memory too, and the same products take about
half the time (K of the 10^5-sphere packing times six vectors: 78 ms instead
of 175, 2026-12-25; its whole tensor in ``benchmarks/million.txt``: 11.3 s
instead of 16.0 s). The numbering changes
nothing else: the stiffness, loads and tensor are the same sums in another
order (round-off apart).

- ``spatial_order(packing)``: the permutation, by the centres' cell (periodic,
  in fractional coordinates) or bounding-box (walls) coordinates;
- ``renumbered(network, order)``: the same contact network, its spheres in that order.

>>> from derivations import contacts, lattice
>>> net = contacts.network(lattice.array("sc", 4))
>>> order = spatial_order(net.packing)
>>> new = renumbered(net, order)
>>> len(new) == len(net), bool((new.packing.positions == net.packing.positions[order]).all())
(True, True)
"""
import dataclasses

import numpy as np

from ..contacts import ContactNetwork, check_packing

__all__ = ["renumbered", "spatial_order"]


def _spread(v, bits):
    """The bits of v (unsigned, < 2^bits) spread out to every third place (bit b to bit 3 b)."""
    out = np.zeros_like(v)
    for b in range(bits):
        out |= ((v >> np.uint64(b)) & np.uint64(1)) << np.uint64(3 * b)
    return out


def spatial_order(packing):
    """The spheres' indices sorted along a Z-order (Morton) curve through their centres (a permutation).

    The cell (periodic: the fractional coordinates of the centres, wrapped into
    [0, 1); between walls: the bounding box of the centres) is cut into 2^b
    boxes a side, with 2^(3b) about the number of spheres, and the boxes are
    visited in Morton order; spheres in one box keep their order.

    >>> from derivations.spheres import packing
    >>> p = packing([[3, 3, 3], [1, 1, 1], [3, 1, 1], [1, 3, 3]], 1.0, cell=[4, 4, 4], periodic=True)
    >>> spatial_order(p).tolist()  # corner (0, 0, 0) first, then along x, and the far corners last
    [1, 2, 3, 0]
    """
    check_packing(packing)
    x = np.asarray(packing.positions, float)
    n = len(x)
    if packing.periodic:
        frac = np.linalg.solve(np.asarray(packing.cell, float).T, x.T).T % 1.0
    else:
        low, high = x.min(axis=0), x.max(axis=0)
        frac = (x - low) / np.where(high > low, high - low, 1.0)
    bits = int(min(21, max(1, np.ceil(np.log2(max(n, 2)) / 3))))  # 2^(3 bits) >= n boxes, 63 bits at most
    boxes = np.minimum((frac * (1 << bits)).astype(np.uint64), np.uint64((1 << bits) - 1))
    code = _spread(boxes[:, 0], bits) | (_spread(boxes[:, 1], bits) << np.uint64(1)) | \
        (_spread(boxes[:, 2], bits) << np.uint64(2))
    return np.argsort(code, kind="stable")


def renumbered(network, order):
    """The contact network with its spheres numbered in ``order`` (new sphere k is old ``order[k]``): the same
    contacts, laws and weights, in the same order (a pair the new numbers turn round is written the other way,
    ``spheres.Contacts.select``).

    >>> from derivations import contacts, lattice
    >>> net = contacts.network(lattice.unit_cell("bcc"))  # two spheres, eight contacts between them
    >>> new = renumbered(net, [1, 0])
    >>> new.contacts.i.tolist() == net.contacts.i.tolist(), bool((new.normals == -net.normals).all())
    (True, True)
    """
    if not isinstance(network, ContactNetwork):
        raise ValueError(f"expected a contacts.ContactNetwork (contacts.network(packing)), got {type(network).__name__}")
    packing = network.packing.reordered(order)
    order = np.asarray(order, np.int64)
    index = np.empty(len(order), np.int64)
    index[order] = np.arange(len(order))
    pairs = network.contacts.select(np.ones(len(network), bool), index=index)
    return dataclasses.replace(network, packing=packing, contacts=pairs)
