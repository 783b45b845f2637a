"""The multigrid hierarchy of a packing's stiffness, built from the mechanics: spheres aggregated along their contacts.

``smoothed_aggregation(K, modes)`` builds the levels of a smoothed-aggregation
multigrid for K in 6 x 6 blocks (one per sphere) without pyamg's general
setup (its energy-minimising prolongation smoothing and eigenvalue
estimates took 26 s of a 10^5-sphere solve's 44 s, 2026-12-25):

- the graph of level 0 is the spheres' contact graph (the 6 x 6 block
  pattern of K: every contact is a strong connection, as pyamg's
  ``theta = 0``), and each coarse level's graph is the block pattern of its
  operator; pyamg's ``standard_aggregation`` groups each node with its
  neighbours (some 15 spheres an aggregate);
- the tentative prolongator carries the near-null space ``modes`` (the
  spheres' rigid motions, ``multigrid.rigid_modes``: three translations and
  three rotations, the rotation dofs R_s theta) on each aggregate,
  orthonormalised there (pyamg's ``fit_candidates``);
- one damped block-Jacobi step smooths it, P = (I - omega D^-1 K / lambda) T
  (omega = 4/3, lambda the largest eigenvalue of D^-1 K by a few power
  steps, D the 6 x 6 diagonal blocks), and the coarse operator is P^T K P.

It returns the operators, prolongators, the inverted diagonal blocks and the
eigenvalue estimates of each level, which the V-cycle (``vcycle.Level``)
reuses for its Chebyshev smoother.

>>> from derivations import contacts, lattice, stiffness
>>> from derivations.solve.multigrid import rigid_modes
>>> atoms = lattice.array("sc", 8)
>>> K = stiffness.assemble(contacts.network(atoms)).stiffness(1.0) + sp.eye(6 * len(atoms))
>>> levels = smoothed_aggregation(K, rigid_modes(atoms), max_coarse=600)
>>> [A.shape[0] for A in levels.operators], len(levels.prolongators)
([4374, 576], 1)
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .kernels import SparseOperator

__all__ = ["Levels", "block_diagonal", "block_diagonal_inverse", "block_graph", "largest_eigenvalue", "smoothed_aggregation"]

OMEGA = 4.0 / 3.0  # the prolongation smoother's damping, over the largest eigenvalue of D^-1 K
POWER_STEPS = 12


@dataclass
class Levels:
    """A hierarchy's levels: ``operators`` (CSR, finest first), ``prolongators`` (one fewer), and for each level
    but the coarsest its inverted diagonal blocks ``inverses`` (n / b, b, b) and ``eigenvalues`` (largest of D^-1 A).

    >>> Levels([sp.eye(6, format="csr")], [], [], []).operators[0].shape
    (6, 6)
    """

    operators: list
    prolongators: list
    inverses: list
    eigenvalues: list


def block_graph(A, block):
    """The node graph of A's block pattern (node p joins q when the b x b block (p, q) is stored), CSR of ones.

    >>> block_graph(sp.eye(12, format="csr"), 6).toarray().tolist()
    [[1.0, 0.0], [0.0, 1.0]]
    """
    if A.shape[0] % block:
        raise ValueError(f"A has {A.shape[0]} rows: not a whole number of {block} x {block} blocks")
    B = _blocks(A, block)
    n = A.shape[0] // block
    return sp.csr_matrix((np.ones(len(B.indices)), B.indices.copy(), B.indptr.copy()), shape=(n, n))


def block_diagonal_inverse(A, block):
    """(n / b, b, b): the (pseudo-)inverses of the b x b diagonal blocks of A (a block that is singular, e.g. a spin
    with no stiffness of its own, gets its pseudo-inverse).

    >>> block_diagonal_inverse(sp.diags([2.0, 4.0]).tocsr(), 2).tolist()
    [[[0.5, 0.0], [0.0, 0.25]]]
    """
    B = _blocks(A, block)
    rows = np.repeat(np.arange(A.shape[0] // block), np.diff(B.indptr))
    on_diagonal = rows == B.indices
    D = np.zeros((A.shape[0] // block, block, block))
    D[rows[on_diagonal]] = B.data[on_diagonal]
    D = (D + np.swapaxes(D, 1, 2)) / 2
    try:  # positive definite blocks, well conditioned (by their Cholesky factor's diagonal): inverted directly
        diagonal = np.diagonal(np.linalg.cholesky(D), axis1=1, axis2=2)
        plain = diagonal.min(axis=1) ** 2 > 1e-10 * diagonal.max(axis=1) ** 2
    except np.linalg.LinAlgError:
        plain = np.zeros(len(D), bool)
    out = np.empty_like(D)
    out[plain] = np.linalg.inv(D[plain])
    values, vectors = np.linalg.eigh(D[~plain])  # the rest by their eigenvalues (a third of the time for all)
    cutoff = 1e-12 * np.abs(values).max(axis=1, keepdims=True)
    inverse_values = np.where(np.abs(values) > cutoff, 1.0 / np.where(values == 0, 1.0, values), 0.0)
    out[~plain] = np.einsum("nij,nj,nkj->nik", vectors, inverse_values, vectors)
    return out


def block_diagonal(inverses):
    """The (n, b, b) blocks as one block-diagonal sparse matrix for repeated products, in single precision
    (``kernels.SparseOperator``: on every core with MKL, where numpy's batched matmul runs on one).

    >>> (block_diagonal(np.array([[[2.0]], [[4.0]]])) @ np.ones(2)).tolist()
    [2.0, 4.0]
    """
    n, b, _ = inverses.shape
    return SparseOperator(sp.bsr_matrix((inverses.astype(np.float32), np.arange(n), np.arange(n + 1)),
                                        shape=(n * b, n * b)).tocsr())


def largest_eigenvalue(A, inverses, *, seed=0):
    """An estimate of the largest eigenvalue of D^-1 A (power iteration, ``POWER_STEPS`` steps, single precision).

    >>> A = sp.diags([2.0, 4.0]).tocsr()
    >>> round(largest_eigenvalue(A, block_diagonal_inverse(A, 1)), 4)
    1.0
    """
    op = A if isinstance(A, SparseOperator) else SparseOperator(sp.csr_matrix(A).astype(np.float32))
    n, b, _ = inverses.shape
    Dinv = inverses.astype(np.float32)  # 12 products once a level: batched matmul (the V-cycle uses block_diagonal)
    x = np.random.default_rng(seed).standard_normal((op.shape[0], 1)).astype(np.float32)
    value = 0.0
    for _ in range(POWER_STEPS):
        y = np.matmul(Dinv, (op @ x).reshape(n, b, 1)).reshape(-1, 1)
        value = float(np.linalg.norm(y))
        if not value > 0:
            return 1.0
        x = y / value
    return value


def _blocks(A, block):
    """A as BSR in b x b blocks (a view when it is so already)."""
    return A if sp.issparse(A) and A.format == "bsr" and A.blocksize == (block, block) else sp.bsr_matrix(
        A, blocksize=(block, block))


def _smooth(A, T, inverses, eigenvalue):
    """P = T - (omega / lambda) D^-1 A T, all in the b x b blocks of A (BSR)."""
    AT = A @ T
    rows = np.repeat(np.arange(AT.shape[0] // A.blocksize[0]), np.diff(AT.indptr))
    data = np.matmul(inverses[rows], AT.data) * (OMEGA / eigenvalue)
    return T - sp.bsr_matrix((data, AT.indices, AT.indptr), shape=AT.shape)


def smoothed_aggregation(K, modes, *, max_coarse=500, max_levels=10, graph=None):
    """The levels (``Levels``) of smoothed aggregation for K (SPD, 6 x 6 blocks, CSR or BSR) with near-null ``modes``.

    Aggregates the block graph of each level until at most ``max_coarse``
    rows are left (or aggregation stops shrinking it, or ``max_levels``);
    ``graph``: level 0's (``block_graph(K, 6)``), when the caller has it.

    >>> A = sp.diags([2.0] * 60).tocsr() - sp.eye(60, k=6) - sp.eye(60, k=-6)
    >>> [B.shape[0] for B in smoothed_aggregation(A, np.ones((60, 1)), max_coarse=5).operators]
    [60, 4]
    """
    from pyamg.aggregation import fit_candidates, standard_aggregation

    modes = np.asarray(modes, float)
    if modes.ndim != 2 or modes.shape[0] != K.shape[0] or modes.shape[1] < 1:
        raise ValueError(f"modes has shape {modes.shape}: one column per near-null mode, ({K.shape[0]}, k) is needed")
    if not (isinstance(max_coarse, int) and max_coarse >= 1):
        raise ValueError(f"max_coarse = {max_coarse!r}: the coarsest level's size must be a whole number >= 1")
    block = 6 if K.shape[0] % 6 == 0 else 1
    A = _blocks(K, block)  # every product in b x b blocks: scipy's BSR products take half the time of CSR's
    out = Levels([sp.csr_matrix(K)], [], [], [])
    B = modes
    while A.shape[0] > max_coarse and len(out.operators) < max_levels:
        graph = block_graph(A, block) if graph is None or len(out.operators) > 1 else graph
        aggregates = standard_aggregation(graph)[0]
        if aggregates.shape[1] == 0 or aggregates.shape[1] * B.shape[1] >= A.shape[0]:
            break
        T, B = fit_candidates(sp.csr_matrix(aggregates), B)
        T = sp.bsr_matrix(T, blocksize=(block, B.shape[1]))  # (fine dofs of a node, modes) blocks
        inverses = block_diagonal_inverse(A, block)
        eigenvalue = largest_eigenvalue(out.operators[-1], inverses)
        P = _smooth(A, T, inverses, eigenvalue)
        coarse = P.T @ (A @ P)
        coarse = (coarse + coarse.T) * 0.5
        out.prolongators.append(P.tocsr())
        out.inverses.append(inverses)
        out.eigenvalues.append(eigenvalue)
        out.operators.append(coarse.tocsr())
        A, block = _blocks(coarse, B.shape[1]), B.shape[1]
    return out
