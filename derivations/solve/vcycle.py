"""One level of the multigrid V-cycle, in single precision: its operator, the prolongation, and a Chebyshev smoother.

Each level holds its operator A, the prolongation P from the next level and
its transpose R as ``kernels.SparseOperator`` (CSR without stored zeros, on
MKL's sparse BLAS where it is there), and the inverted 6 x 6 (or b x b)
diagonal blocks of A for the block-Jacobi Chebyshev smoother. Everything
is float32: the V-cycle only preconditions CG, whose arithmetic is double,
and single precision halves the memory traffic.

>>> import scipy.sparse as sp
>>> A = sp.diags([2.0] * 12).tocsr()
>>> L = Level(A, sp.csr_matrix(np.ones((12, 1))), 6, np.random.default_rng(0))
>>> x = L.smooth(np.ones((12, 1), np.float32), None)  # on A x = 1: the residual shrinks
>>> bool(np.abs(1 - 2 * x).max() < 0.2)
True
"""
import numpy as np
import scipy.sparse as sp

from .aggregation import block_diagonal, block_diagonal_inverse, largest_eigenvalue
from .kernels import SparseOperator

__all__ = ["CHEBYSHEV_DEGREE", "CHEBYSHEV_LOWER", "PRECISION", "Level"]

CHEBYSHEV_DEGREE = 2
CHEBYSHEV_LOWER = 0.1  # the smoother damps eigenvalues of D^-1 K in [0.1, 1] x its estimated largest
PRECISION = np.float32  # the V-cycle's arithmetic (CG's is float64)


class Level:
    """A level of the V-cycle: ``A`` (n x n), ``P`` (n x coarse) in ``size`` x ``size`` diagonal blocks; ``inverses``
    and ``eigenvalue`` (the largest of D^-1 A) when the setup has them already, else computed here.

    >>> import scipy.sparse as sp
    >>> Level(sp.eye(6, format="csr"), sp.csr_matrix(np.ones((6, 1))), 6, np.random.default_rng(0)).lmax > 1
    True
    """

    def __init__(self, A, P, size, rng, *, inverses=None, eigenvalue=None):
        A = sp.csr_matrix(A)
        inverses = block_diagonal_inverse(A, size) if inverses is None else inverses
        self.Dinv = block_diagonal(inverses)
        A32 = A.astype(PRECISION)
        A32.eliminate_zeros()  # pyamg's BSR stores its blocks' zeros (a third of level 0's entries)
        self.A = SparseOperator(A32)
        P = sp.csr_matrix(P).astype(PRECISION)
        self.prolongator = P  # kept for another operator on these aggregates (``Hierarchy.with_operator``)
        self.P, self.R = SparseOperator(P), SparseOperator(P.T.tocsr())
        self.size = size
        if eigenvalue is None:
            eigenvalue = largest_eigenvalue(self.A, inverses, seed=int(rng.integers(1 << 30)))
        self.lmax = 1.1 * float(eigenvalue)

    def jacobi(self, r):
        return self.Dinv @ r

    def smooth(self, b, x):
        """CHEBYSHEV_DEGREE Chebyshev steps on D^-1 A x = D^-1 b from x (None for 0), Saad's Algorithm 12.1."""
        upper, lower = self.lmax, CHEBYSHEV_LOWER * self.lmax
        theta, delta = (upper + lower) / 2, (upper - lower) / 2
        sigma = theta / delta
        rho = 1 / sigma
        r = b.copy() if x is None else b - self.A @ x
        x = np.zeros_like(b) if x is None else x
        d = self.jacobi(r) / PRECISION(theta)
        for step in range(CHEBYSHEV_DEGREE):
            x = x + d
            if step == CHEBYSHEV_DEGREE - 1:
                break
            r = r - self.A @ d
            rho_next = 1 / (2 * sigma - rho)
            d = PRECISION(rho_next * rho) * d + PRECISION(2 * rho_next / delta) * self.jacobi(r)
            rho = rho_next
        return x
