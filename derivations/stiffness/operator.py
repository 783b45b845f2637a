"""K = A + alpha B as one BSR matrix of 6 x 6 blocks, for packings whose two CSR matrices A and B do not fit.

>>> from derivations import contacts, lattice
>>> assemble_operator(contacts.network(lattice.cell("sc")), 0.5).shape
(48, 48)
"""
import numpy as np
import scipy.sparse as sp

from .. import contacts, validate
from . import blocks

__all__ = ["CHUNK_CONTACTS", "assemble_operator"]


#: Contacts per chunk of ``assemble_operator`` (bounds its temporaries: some 30 MB of 6 x 6 blocks per chunk).
CHUNK_CONTACTS = 1 << 16


def _pair_blocks(n, lever, kn, kt):
    """(K_ii, K_ij, K_jj), each (m, 6, 6): the contact block w B^T D B split on the dofs of i and j (kn, kt carry w)."""
    nn = np.einsum("mi,mj->mij", n, n)
    D = kn[:, None, None] * nn + kt[:, None, None] * (np.eye(3) - nn)
    X = lever[:, None, None] * blocks.cross_matrix(n)
    DX = D @ X
    XDX = np.swapaxes(X, 1, 2) @ DX
    XD = np.swapaxes(DX, 1, 2)
    m = len(n)
    ii, ij, jj = (np.empty((m, 6, 6)) for _ in range(3))
    ii[:, :3, :3], ii[:, :3, 3:], ii[:, 3:, :3], ii[:, 3:, 3:] = D, -DX, -XD, XDX  # B_i = (-I, X)
    ij[:, :3, :3], ij[:, :3, 3:], ij[:, 3:, :3], ij[:, 3:, 3:] = -D, -DX, XD, XDX  # B_i^T D B_j, B_j = (I, X)
    jj[:, :3, :3], jj[:, :3, 3:], jj[:, 3:, :3], jj[:, 3:, 3:] = D, DX, XD, XDX
    return ii, ij, jj


def assemble_operator(network, alpha, *, lever=1.0, dtype=np.float64):
    """K = A + alpha B of a network's springs as one BSR matrix of 6 x 6 blocks (one per sphere pair), in chunks.

    The same stiffness as ``assemble(network).stiffness(alpha)`` (to round-off:
    the sums run in another order), for packings whose two 12 x 12-block
    CSR matrices A and B do not fit: the blocks of K alone (N + 2m of them,
    36 numbers each, ``dtype`` float64 or float32), built ``CHUNK_CONTACTS``
    contacts at a time, with one index per block instead of one per entry.
    No geometric stiffness (``assemble(prestress=...)``). ``lever``: as in
    ``assemble``.

    >>> from derivations import contacts, lattice, stiffness
    >>> net = contacts.network(lattice.array("fcc", 2))
    >>> K = assemble_operator(net, 0.5)
    >>> K.blocksize, bool(abs(K - stiffness.assemble(net).stiffness(0.5)).max() < 1e-14)
    ((6, 6), True)
    """
    if not isinstance(network, contacts.ContactNetwork):
        raise ValueError(f"expected a contacts.ContactNetwork (from contacts.network(packing)), got {type(network).__name__}")
    alpha = blocks.check_alpha(alpha)
    dtype = np.dtype(dtype)
    if dtype not in (np.float64, np.float32):
        raise ValueError(f"dtype = {dtype}: allowed are float64 and float32")
    n, m, N = network.normals, len(network), network.n_spheres
    try:
        lever = np.broadcast_to(validate.finite_array(lever, "lever"), (m,))
    except ValueError as error:
        if "lever" in str(error):
            raise
        raise ValueError(f"lever has shape {np.shape(lever)}: give one number or one per contact ({m})") from None
    if not np.all(lever > 0):
        raise ValueError(f"lever = {float(lever.min())!r}: the contact point's distance from the centres (in R) must be > 0")
    i, j = network.contacts.i.astype(np.int64), network.contacts.j.astype(np.int64)
    # the blocks: N diagonal ones, then (i, j) and (j, i) of each contact; sorted by (row, column) once
    keys = np.concatenate([np.arange(N, dtype=np.int64) * (N + 1), np.stack([i * N + j, j * N + i], axis=1).ravel()])
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    new = np.r_[True, sorted_keys[1:] != sorted_keys[:-1]]
    position = np.empty(len(keys), dtype=np.int64)
    position[order] = np.cumsum(new) - 1
    unique = sorted_keys[new]
    del keys, order, sorted_keys
    indptr = np.r_[0, np.cumsum(np.bincount(unique // N, minlength=N))].astype(np.int64)
    indices = (unique % N).astype(np.int32)
    duplicates = len(unique) < len(position)  # two contacts of one pair (through two images), or a sphere and its image
    data = np.zeros((len(unique), 6, 6), dtype)
    diagonal = np.zeros((N, 36))
    kn_all = network.weights * network.k_n
    kt_all = alpha * network.weights * network.k_t
    for start in range(0, m, CHUNK_CONTACTS):
        c = slice(start, min(start + CHUNK_CONTACTS, m))
        ii, ij, jj = _pair_blocks(n[c], lever[c], kn_all[c], kt_all[c])
        for s, block in ((i[c], ii), (j[c], jj)):
            for e in range(36):
                diagonal[:, e] += np.bincount(s, weights=block.reshape(-1, 36)[:, e], minlength=N)
        off = position[N + 2 * start:N + 2 * c.stop].reshape(-1, 2)
        if duplicates:
            np.add.at(data, off[:, 0], ij.astype(dtype))
            np.add.at(data, off[:, 1], np.swapaxes(ij, 1, 2).astype(dtype))
        else:
            data[off[:, 0]] = ij
            data[off[:, 1]] = np.swapaxes(ij, 1, 2)
    if duplicates:
        np.add.at(data, position[:N], diagonal.reshape(N, 6, 6).astype(dtype))
    else:
        data[position[:N]] = diagonal.reshape(N, 6, 6)
    return sp.bsr_matrix((data, indices, indptr), shape=(6 * N, 6 * N))
