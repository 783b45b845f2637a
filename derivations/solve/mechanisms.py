"""Zero-energy modes (mechanisms): the one analysis both solvers share.

A mechanism is a motion of the free dofs that strains no contact: the null
space of the free-dof stiffness (for K_n, K_t > 0, that of the
compatibility matrix). The exact solver finds it with rational arithmetic
(``exact_mechanisms``), the sparse solver numerically (``find_mechanisms``,
dense up to ``DENSE_LIMIT`` dofs, else subspace iteration on a PARDISO
factorisation); both return a ``Mechanisms``: a basis, one pivot dof per
mode that the solver holds at zero, and readable descriptions. A solver
never solves around a mode silently: a load with a component along one is
an error that names it.

>>> import numpy as np, scipy.sparse as sp
>>> K = sp.csr_matrix(np.diag([1.0, 0.0, 2.0]))  # dof 1 carries no stiffness
>>> m = find_mechanisms(K, free=np.arange(3))
>>> m.count, m.spheres(0)
(1, {0: ['translation']})
"""
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse

from .. import validate

from .pardiso import Factor, FactorisationError, one_blas_thread, upper

__all__ = ["DENSE_LIMIT", "MECHANISM_TOLERANCE", "NEGATIVE_LIMIT", "Mechanisms", "UnstableError", "exact_mechanisms", "exact_null_space",
           "find_mechanisms", "null_space"]

#: Eigenvalues below this fraction of the largest diagonal entry are zero-energy modes.
MECHANISM_TOLERANCE = 1e-9
#: Up to this many free dofs the null space is found with a dense eigensolver.
DENSE_LIMIT = 300


class UnstableError(ValueError):
    """The stiffness has negative eigenvalues beyond the few modes a pre-stress may soften: the equilibrium is unstable.

    A ValueError (the packing, not the code, is at fault), so that a caller
    scanning a range of contact laws can tell it from a numerical failure.

    >>> issubclass(UnstableError, ValueError)
    True
    """


@dataclass
class Mechanisms:
    """Zero-energy modes of the free dofs: a basis (columns on the free dofs) and readable modes.

    ``basis`` (n_free x k) is orthonormal (sparse solver) or sympy's null-space
    basis with the rotations as R theta (exact solver); ``local`` spans the same
    space (sparse: 1 on its mode's pivot dof, 0 on the other modes' pivots;
    exact: the basis itself); ``pivots`` are one dof per mode (positions in
    ``free``), which the sparse solver holds at zero; ``free`` are the free dofs' global indices;
    ``trivial`` names modes removed before the search (every rotation at alpha = 0).

    >>> from derivations import cells
    >>> cells.uniaxial("bcc").mechanisms.summary()
    '11 zero-energy modes (11 of them rotations only)'
    """

    basis: object
    local: object
    pivots: np.ndarray
    free: np.ndarray
    trivial: str = ""
    probed: bool = True  # False: not searched for (the multigrid solver needs no factorisation and finds none)
    stiffness: np.ndarray = None  # v^T K v / max K_ii of each basis mode (sparse solver); < 0: negative stiffness

    def exact(self):
        """The modes that are zero-energy modes to round-off (|v^T K v| <= 1e-12 of the largest diagonal stiffness),
        as ``Mechanisms``: all of them unless a pre-stress has given some a small stiffness of either sign.

        >>> import numpy as np, scipy.sparse as sp
        >>> find_mechanisms(sp.csr_matrix(np.diag([1.0, 0.0, 1e-11])), free=np.arange(3), negative=True).exact().count
        1
        """
        if self.stiffness is None:
            return self
        keep = np.abs(self.stiffness) <= 1e-12
        return Mechanisms(self.basis[:, keep], self.local[:, keep], self.pivots[keep], self.free, self.trivial,
                          self.probed, self.stiffness[keep])

    @property
    def negative(self):
        """How many modes have negative stiffness (a pre-stressed packing's unstable modes, ``find_mechanisms``)."""
        if self.stiffness is None:
            return 0
        return int(np.sum(self.stiffness < -MECHANISM_TOLERANCE))

    @property
    def count(self):
        return int(self.basis.shape[1])

    def mode(self, k):
        """Mode k as {dof: value} (rotations as R theta), nonzero entries only."""
        column = self.local[:, k]
        values = list(column) if validate.is_symbolic(column) else column.tolist()
        scale = max((abs(float(v)) for v in values), default=1.0)
        return {int(d): v for d, v in zip(self.free, values) if abs(float(v)) > 1e-8 * scale}

    def spheres(self, mode):
        """Spheres that move in a mode: {sphere: ['rotation'] / ['translation'] / both}."""
        out = {}
        for dof in self.mode(mode):
            out.setdefault(dof // 6, set()).add("rotation" if dof % 6 >= 3 else "translation")
        return {s: sorted(k) for s, k in sorted(out.items())}

    def spins(self, contacts):
        """Spheres with one contact whose free spin about that contact's normal is one of the modes."""
        basis = np.array(self.basis.tolist(), dtype=float) if validate.is_symbolic(self.basis) else self.basis
        if basis.shape[1] == 0:
            return []
        Q = scipy.linalg.orth(basis)
        coordination = np.bincount(np.concatenate([contacts.i, contacts.j]), minlength=int(self.free.max()) // 6 + 1)
        position = {int(d): k for k, d in enumerate(self.free)}
        out = []
        for s in np.where(coordination == 1)[0]:
            dofs = [6 * int(s) + 3 + a for a in range(3)]
            if not all(d in position for d in dofs):
                continue
            c = int(np.where((contacts.i == s) | (contacts.j == s))[0][0])
            v = np.zeros(len(self.free))
            v[[position[d] for d in dofs]] = contacts.normals[c]
            if np.linalg.norm(v - Q @ (Q.T @ v)) < 1e-8:
                out.append(int(s))
        return out

    def describe(self, mode, contacts=None):
        """A short sentence for one mode: which spheres, how (a lone spin about a contact normal is named)."""
        spheres = self.spheres(mode)
        kinds = sorted({k for v in spheres.values() for k in v})
        if len(spheres) == 1 and kinds == ["rotation"] and contacts is not None:
            (s,) = spheres
            if s in self.spins(contacts):
                return f"sphere {s} (one contact) spins about its contact normal"
        if len(spheres) == 1:
            return f"sphere {next(iter(spheres))} ({' and '.join(kinds)}) moves freely"
        return f"{len(spheres)} spheres ({' and '.join(kinds)}): {sorted(spheres)[:8]}{' ...' if len(spheres) > 8 else ''}"

    def summary(self, contacts=None):
        """The count and nature of the modes; with ``contacts``, how many are spins of one-contact spheres."""
        if not self.probed:
            return ("zero-energy modes not searched for (the multigrid solver factorises nothing); "
                    "its solves converged, so no load excites one")
        pure = sum(all(d % 6 >= 3 for d in self.mode(k)) for k in range(self.count))
        text = f"{self.count} zero-energy modes ({pure} of them rotations only)"
        if contacts is not None:
            spins = len(self.spins(contacts))
            text = (f"{self.count} zero-energy modes: {spins} one-contact spheres spinning about their contact normal"
                    f", {self.count - spins} other")
        if self.negative:
            text += (f"; {self.negative} of them of negative stiffness (the pre-stress; the lowest "
                     f"{float(self.stiffness.min()):.3g} of the largest diagonal stiffness), held as the others: one dof "
                     "of each fixed")
        return text + (f"; besides, {self.trivial}" if self.trivial else "")


# ---------------------------------------------------------------- exact
def exact_null_space(M):
    """A basis of the null space of a rational DomainMatrix, as the columns of a DomainMatrix.

    >>> from sympy import QQ
    >>> from sympy.polys.matrices import DomainMatrix
    >>> M = DomainMatrix([[QQ(1), QQ(1)]], (1, 2), QQ)
    >>> exact_null_space(M).to_Matrix().T
    Matrix([[-1, 1]])
    """
    from sympy import QQ
    from sympy.polys.matrices import DomainMatrix

    if M.shape[1] == 0:
        return DomainMatrix.zeros((0, 0), QQ)
    if M.shape[0] == 0:
        return DomainMatrix.eye(M.shape[1], QQ)
    N = M.to_field().nullspace()  # rows are basis vectors
    return N.transpose() if N.shape[0] else DomainMatrix.zeros((M.shape[1], 0), QQ)


def exact_mechanisms(C_free, free, *, rotation_scale=1):
    """The modes of a rational compatibility matrix on the free dofs, exact (rotations scaled back by ``rotation_scale``).

    The basis is sympy's null-space basis with the rotation rows multiplied by
    ``rotation_scale`` (back to R theta); ``local`` = ``basis``; ``pivots`` are
    the pivot columns of its row echelon form (one dof per mode).

    >>> from sympy import QQ
    >>> from sympy.polys.matrices import DomainMatrix
    >>> C = DomainMatrix([[QQ(1), QQ(-1), QQ(0)]], (1, 3), QQ)  # one contact, three dofs of sphere 0
    >>> exact_mechanisms(C, np.arange(3)).count
    2
    """
    import sympy

    free = np.asarray(free)
    N = exact_null_space(C_free)
    if N.shape[1] == 0:
        empty = sympy.zeros(len(free), 0)
        return Mechanisms(empty, empty, np.zeros(0, int), free)
    _, pivots = N.transpose().rref()  # one pivot dof per mode
    basis = N.to_Matrix()
    for k, d in enumerate(free):
        if d % 6 >= 3:
            basis[k, :] = basis[k, :] * rotation_scale
    return Mechanisms(basis, basis, np.array(pivots, int), free)


# ---------------------------------------------------------------- numerical
def _subspace_modes(K, shift, tol, scale, negative=False):
    """Zero modes of K by subspace iteration with a PARDISO factorisation of K + shift I.

    Returns (basis of the modes, factor); the factor is None when the
    factorisation fails or perturbs a pivot (K singular, shift = 0), which the
    caller answers with a shift.
    """
    n = K.shape[0]
    M = K.copy()
    if shift:
        M.setdiag(M.diagonal() + shift)  # on the stored pattern (its diagonal is there): K's own structure
    try:
        factor = Factor(upper(M), allow_perturbed=bool(shift))
    except FactorisationError:
        return None, None
    rng = np.random.default_rng(0)
    k = 16
    try:
        while True:
            k = min(k, n)
            X = rng.standard_normal((n, k))
            for _ in range(5):  # subspace iteration: zero modes grow by 1/s per step, the others by < 1/lambda_1
                X = factor.solve(X)
                X /= np.linalg.norm(X, axis=0)
            g, W = np.linalg.eigh(X.T @ X)  # orthonormalise once: X W / sqrt(g), dropping collapsed columns
            rank = g > 1e-12 * g.max()
            X = X @ (W[:, rank] / np.sqrt(g[rank]))
            lam, V = np.linalg.eigh(X.T @ (K @ X))  # Rayleigh-Ritz: upper bounds of the smallest eigenvalues
            if not (negative or lam[0] >= -tol * scale):  # an upper bound below zero: K has a negative eigenvalue (NaN fails too)
                raise UnstableError(f"the stiffness probed for mechanisms has an eigenvalue at most {lam[0]:.3g} (largest "
                                 f"diagonal {scale:.3g}): it is not positive semidefinite, so the equilibrium is "
                                 "unstable (a buckling mode)")
            zero = lam < tol * scale
            if rank.sum() < k or not zero.all() or k >= n:  # fewer modes than columns: all found
                break
            k *= 2
    except BaseException:
        factor.free()
        raise
    return (X @ V)[:, zero], factor


#: The largest shift, as a fraction of the largest diagonal entry, with which negative modes are looked for.
NEGATIVE_LIMIT = 1e-3


@one_blas_thread
def null_space(K, *, tol=MECHANISM_TOLERANCE, keep=None, negative=False):
    """Orthonormal basis of the null space of a symmetric positive semidefinite sparse K.

    Dense eigenvalues up to ``DENSE_LIMIT`` dofs; beyond, subspace iteration
    on a PARDISO factorisation. With ``keep`` (a dict), K itself is factorised
    first: when it is positive definite (no pivot perturbed, no mode found)
    that ``Factor`` is handed over as ``keep['factor']`` (the caller owns and
    frees it) and serves the solves that follow. Otherwise the modes are found
    by shift-invert on K + s I, s = 1e-7 of the largest diagonal entry.
    ``negative``: K may have eigenvalues below zero (a pre-stressed packing):
    their modes are returned with the zero ones, the shift raised (by tens, up
    to ``NEGATIVE_LIMIT``) until K + s I is positive definite; beyond that the
    equilibrium is unstable and a ValueError says so.

    >>> import scipy.sparse as sp
    >>> null_space(sp.csr_matrix(np.array([[1.0, -1.0], [-1.0, 1.0]]))).shape
    (2, 1)
    """
    n = K.shape[0]
    if n == 0:
        return np.zeros((0, 0))
    scale = float(np.abs(K.diagonal()).max())
    if scale == 0:  # no stiffness at all: every dof is a zero-energy mode
        return np.eye(n)
    if n <= DENSE_LIMIT:
        values, vectors = np.linalg.eigh(K.toarray())
        if values[0] < -NEGATIVE_LIMIT * scale or (not negative and values[0] < -tol * scale):
            raise UnstableError(f"the stiffness probed for mechanisms has a negative eigenvalue {values[0]:.3g} (largest "
                             f"diagonal {scale:.3g}): it is not positive semidefinite, so the equilibrium is unstable "
                             "(a buckling mode)")
        return vectors[:, values < tol * scale]
    if keep is not None:
        basis, factor = _subspace_modes(K, 0.0, tol, scale)
        if factor is not None and basis.shape[1] == 0:
            keep["factor"] = factor
            return basis
        if factor is not None:
            factor.free()
    shift = 1e-7 * scale
    basis, factor = _subspace_modes(K, shift, tol, scale, negative)
    while factor is None and negative and shift < NEGATIVE_LIMIT * scale:
        shift *= 10
        basis, factor = _subspace_modes(K, shift, tol, scale, negative)
    if factor is None:
        raise UnstableError(f"the stiffness probed for mechanisms, shifted by s = {shift:.3g}, is not positive "
                         "definite (PARDISO's Cholesky factorisation fails): the stiffness has a negative eigenvalue, "
                         "so the equilibrium is unstable (a buckling mode)")
    factor.free()
    basis = scipy.linalg.qr(basis, mode="economic")[0] if basis.shape[1] else basis
    if basis.shape[1]:
        KB = K @ basis
        # an invariant subspace: K B = B (B^T K B); |K v| alone would be |lambda| for a negative mode, not zero
        residual = np.abs(KB - basis @ (basis.T @ KB)).max()
        if not residual <= 1e-6 * scale:  # NaN fails too
            if negative and shift > 1e-7 * scale:  # K + s I needed s > 0: modes down to -s that do not separate
                lowest = float(np.linalg.eigvalsh(basis.T @ KB)[0])
                raise UnstableError(f"the stiffness has {basis.shape[1]} or more modes of negative or near-zero "
                                    f"stiffness, down to {lowest:.3g} (largest diagonal {scale:.3g}), that do "
                                    f"not separate from the rest (|K v - v (v^T K v)| = {residual:.3g}): more than "
                                    "a pre-stress softens; the equilibrium is unstable (a buckling mode)")
            raise RuntimeError(f"zero-energy modes not resolved: |K v - v (v^T K v)| = {residual:.3g} (largest "
                               f"diagonal {scale:.3g})")
    return basis


def find_mechanisms(K, free, *, trivial="", keep=None, negative=False):
    """The zero-energy modes of K (on the free dofs ``free``), with one pivot dof per mode to hold at zero.

    ``negative``: K may be indefinite (a pre-stressed packing, ``null_space``):
    its modes of negative stiffness are found with the zero ones, and each
    mode's stiffness v^T K v is recorded (``Mechanisms.stiffness``).

    >>> import scipy.sparse as sp
    >>> m = find_mechanisms(sp.csr_matrix(np.array([[1.0, -1.0], [-1.0, 1.0]])), free=np.array([3, 4]))
    >>> m.count, m.spheres(0)
    (1, {0: ['rotation']})
    """
    if not scipy.sparse.issparse(K) or K.ndim != 2 or K.shape[0] != K.shape[1]:
        raise ValueError(f"K must be a square scipy.sparse matrix (e.g. scipy.sparse.csr_matrix(K)); got "
                         f"{type(K).__name__} of shape {getattr(K, 'shape', None)}")
    free = np.asarray(free)
    if free.shape != (K.shape[0],):
        raise ValueError(f"free has shape {free.shape}: one global dof index per row of K, ({K.shape[0]},)")
    N = null_space(K, keep=keep, negative=negative)
    if N.shape[1] == 0:
        return Mechanisms(N, N, np.zeros(0, int), free, trivial, stiffness=np.zeros(0))
    _, _, piv = scipy.linalg.qr(N.T, mode="economic", pivoting=True)
    pivots = np.sort(piv[: N.shape[1]])
    local = N @ np.linalg.inv(N[pivots, :])
    local[np.abs(local) < 1e-12] = 0.0
    stiffness = np.einsum("ik,ik->k", N, K @ N) / float(np.abs(K.diagonal()).max())
    return Mechanisms(N, local, pivots, free, trivial, stiffness=stiffness)
