"""The iterative solver: conjugate gradients preconditioned by smoothed-aggregation algebraic multigrid (pyamg).

A direct factorisation's fill grows faster than the packing (a periodic
cell of 29 660 spheres: 2.4 TFLOP, 2.8 GB); multigrid's work and memory grow
with it. ``multigrid_solve`` solves the loads of problems on one assembly
(the six strains of a periodic cell, say) at one alpha, all at once:

- K is embedded on all 6N dofs with the held dofs as identity rows, so every
  sphere is one 6 x 6 block and the spheres' rigid-body motions
  (``rigid_modes``: three translations, three rotations, the rotation dofs
  as R_s theta) tell pyamg's aggregation what is cheap to move;
- ``Hierarchy`` is pyamg's smoothed-aggregation hierarchy (no smoother of
  its own) with a V-cycle on a block of vectors: Chebyshev smoothing on the
  6 x 6 block-Jacobi preconditioned operator, a dense Cholesky solve on
  the coarsest level; every operation takes all the loads in one sweep, in
  single precision (it only preconditions: CG's arithmetic is double);
  ``Multigrid`` aggregates once per regime and reuses it at every alpha;
- ``block_cg`` runs one conjugate-gradient iteration per load in lockstep
  until each load's residual is below ``tol`` of the load.

Zero-energy modes are not searched for (that needs a factorisation): a load
that excites one has no solution and CG does not converge, which is an
error that says so. Modes the loads leave alone do not change the forces.

>>> from derivations import lattice
>>> from derivations.solve import uniaxial_problem
>>> (s,) = multigrid_solve([uniaxial_problem(lattice.array("bcc", 3), rotation="prohibited")], 0.5)
>>> round(s.poisson_ratio(), 8)  # Eq. (6): (1 - alpha) / (2 + alpha)
0.2
"""
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse as sp

from ..stiffness import check_alpha
from .aggregation import smoothed_aggregation
from .mechanisms import Mechanisms
from .vcycle import PRECISION, Level

__all__ = ["SETUPS", "ConvergenceError", "IterativeSystem", "Hierarchy", "Multigrid", "block_cg", "check_tolerance", "embed",
           "multigrid_solve", "not_searched", "rigid_modes"]

MAX_COARSE = 500  # the coarsest level's largest size, solved densely (pyamg may stop above it)
SETUPS = ("spheres", "pyamg")  # Hierarchy's setups: aggregation.smoothed_aggregation, or pyamg's own


class ConvergenceError(RuntimeError):
    """Conjugate gradients did not reach the tolerance (a load excites a zero-energy mode, or too few iterations).

    >>> issubclass(ConvergenceError, RuntimeError)
    True
    """


def rigid_modes(packing):
    """The 6N x 6 rigid-body motions on the dofs (u, R_s theta) of each sphere: translations x, y, z, rotations about x, y, z.

    A rigid rotation omega moves sphere s by omega x r_s and turns it by omega,
    which is R_s omega on its rotation dofs; no contact between touching spheres
    stretches or slides.

    >>> from derivations import lattice
    >>> modes = rigid_modes(lattice.cell("sc"))
    >>> modes.shape, modes[3:6, 3].tolist()  # rotation about x: sphere 0 turns by R = 1
    ((48, 6), [1.0, 0.0, 0.0])
    """
    positions, radii = packing.positions, packing.radii
    n = len(positions)
    modes = np.zeros((n, 6, 6))
    for k in range(3):
        axis = np.zeros(3)
        axis[k] = 1.0
        modes[:, k, k] = 1.0
        modes[:, 0:3, 3 + k] = np.cross(axis, positions - positions.mean(axis=0))
        modes[:, 3 + k, 3 + k] = radii
    return modes.reshape(6 * n, 6)


class Hierarchy:
    """A smoothed-aggregation multigrid V-cycle for a symmetric positive definite K in 6 x 6 blocks.

    ``Hierarchy(K, modes)`` aggregates (``modes``: the near-null space, e.g.
    ``rigid_modes``): ``setup`` "spheres" (default) along the block graph of K,
    the spheres' contacts (``aggregation.smoothed_aggregation``; ``graph``: that
    graph when the caller has it), "pyamg" with pyamg's smoothed aggregation
    (energy-minimising prolongation smoothing, slower to set up); calling it on an (n, k) block of residuals
    applies one V-cycle to each column (a symmetric preconditioner for CG).
    ``with_operator(K2)`` keeps the aggregates and prolongators for another K
    on the same dofs (another alpha: the spheres' rigid motions, which the
    aggregation follows, do not change), forming only the coarse operators.

    >>> import numpy as np, scipy.sparse as sp
    >>> from derivations import contacts, lattice, stiffness
    >>> atoms = lattice.array("sc", 8)
    >>> asm = stiffness.assemble(contacts.network(atoms))
    >>> M = Hierarchy(asm.stiffness(1.0) + sp.eye(6 * len(atoms)), rigid_modes(atoms), max_coarse=600)  # an SPD K
    >>> M.sizes[0], len(M.sizes) > 1, M(np.ones((6 * len(atoms), 2))).shape
    (4374, True, (4374, 2))
    >>> M.with_operator(asm.stiffness(0.5) + sp.eye(6 * len(atoms))).sizes == M.sizes
    True
    """

    def __init__(self, K, modes, *, max_coarse=MAX_COARSE, seed=0, setup="spheres", graph=None):
        if setup not in SETUPS:
            raise ValueError(f"setup = {setup!r}: allowed are " + ", ".join(map(repr, SETUPS)))
        self.block = modes.shape[1]  # coarse dofs come in blocks of one per mode
        self.seed, self.setup = seed, setup
        if setup == "spheres":
            levels = smoothed_aggregation(K, modes, max_coarse=max_coarse, graph=graph)
            self._build(levels.operators, levels.prolongators, levels.inverses, levels.eigenvalues)
        else:
            import pyamg

            amg = pyamg.smoothed_aggregation_solver(
                sp.bsr_matrix(K, blocksize=(6, 6)), B=modes, symmetry="hermitian",
                strength=("symmetric", {"theta": 0.0}), smooth=("energy", {"krylov": "cg", "maxiter": 2}),
                max_coarse=max_coarse, presmoother=None, postsmoother=None, keep=False)
            self._build([level.A for level in amg.levels], [level.P for level in amg.levels[:-1]])
        nnz = [level.A.nnz for level in self.levels] + [int(np.count_nonzero(self._coarse_matrix))]
        self.operator_complexity = float(sum(nnz) / nnz[0])
        del self._coarse_matrix

    def _build(self, operators, prolongators, inverses=None, eigenvalues=None):
        rng = np.random.default_rng(self.seed)
        inverses = inverses or [None] * len(prolongators)
        eigenvalues = eigenvalues or [None] * len(prolongators)
        self.levels = [Level(A, P, 6 if k == 0 else self.block, rng, inverses=D, eigenvalue=e)
                       for k, (A, P, D, e) in enumerate(zip(operators, prolongators, inverses, eigenvalues))]
        coarse = self._coarse_matrix = sp.csr_matrix(operators[-1]).toarray()
        try:
            self.coarse = scipy.linalg.cho_factor(coarse)
        except np.linalg.LinAlgError:  # zero-energy modes the loads leave alone: a pseudo-inverse serves CG
            values, vectors = np.linalg.eigh(coarse)
            keep = values > 1e-12 * max(values[-1], 1e-300)
            self.coarse = vectors[:, keep] / values[keep] @ vectors[:, keep].T
        self.sizes = [A.shape[0] for A in operators]

    def with_operator(self, K):
        """A hierarchy with these aggregates and prolongators P for K (same dofs): coarse operators P^T A P."""
        K = sp.csr_matrix(K)
        if K.shape[0] != self.sizes[0]:
            raise ValueError(f"K has {K.shape[0]} dofs; this hierarchy's finest level has {self.sizes[0]}")
        operators = [K]
        for level in self.levels:
            P = level.prolongator.astype(np.float64)  # the V-cycle's own (single-precision) P: a Galerkin pair
            operators.append((P.T @ operators[-1] @ P).tocsr())
        out = object.__new__(Hierarchy)
        out.block, out.seed, out.setup, out.operator_complexity = self.block, self.seed, self.setup, \
            self.operator_complexity
        out._build(operators, [level.prolongator for level in self.levels])
        del out._coarse_matrix
        return out

    def __call__(self, b, level=0):
        if level == 0:
            return self._cycle(np.asarray(b, PRECISION), 0).astype(np.float64)
        return self._cycle(b, level)

    def _cycle(self, b, level):
        if level == len(self.levels):
            if isinstance(self.coarse, tuple):
                return scipy.linalg.cho_solve(self.coarse, b, check_finite=False).astype(PRECISION)
            return (self.coarse @ b).astype(PRECISION)
        L = self.levels[level]
        x = L.smooth(b, None)
        x = x + L.P @ self._cycle(L.R @ (b - L.A @ x), level + 1)
        return L.smooth(b, x)


def block_cg(K, B, M, *, tol=1e-10, maxiter=500):
    """Preconditioned conjugate gradients for each column of B, in lockstep: X with |B - K X| <= tol |B| per column.

    Returns (X, iterations). ``ConvergenceError`` if a column has not
    converged after ``maxiter`` iterations (or breaks down).

    >>> import numpy as np
    >>> K = np.array([[4.0, 1.0], [1.0, 3.0]])
    >>> X, iterations = block_cg(K, np.eye(2), lambda r: r)
    >>> bool(np.allclose(K @ X, np.eye(2))), iterations
    (True, 2)
    """
    B = np.asarray(B, float).reshape(len(B), -1)
    norms = np.linalg.norm(B, axis=0)
    norms[norms == 0] = 1.0
    X = np.zeros_like(B)
    R = B.copy()
    residual = np.linalg.norm(R, axis=0) / norms
    if np.all(residual <= tol):
        return X, 0
    Z = M(R)
    P = Z.copy()
    rz = np.einsum("ij,ij->j", R, Z)
    for iteration in range(1, maxiter + 1):
        Q = K @ P
        pq = np.einsum("ij,ij->j", P, Q)
        active = residual > tol
        step = np.where(active & (pq > 0), rz / np.where(pq > 0, pq, 1.0), 0.0)
        if np.any(active & ~(pq > 0)):
            break
        X += P * step
        R -= Q * step
        residual = np.sqrt(np.einsum("ij,ij->j", R, R)) / norms  # np.linalg.norm(R, axis=0), a quarter of the time
        if np.all(residual <= tol):
            return X, iteration
        Z = M(R)
        rz_next = np.einsum("ij,ij->j", R, Z)
        P = Z + P * np.where(rz != 0, rz_next / np.where(rz != 0, rz, 1.0), 0.0)
        rz = rz_next
    raise ConvergenceError(
        f"conjugate gradients stopped after {iteration} iterations with relative residual {float(residual.max()):.3g} "
        f"(tolerance {tol:g}): a load may excite a zero-energy mode; the direct solver finds and names the modes")


def not_searched(free):
    """The ``Mechanisms`` of a solve that did not search for zero-energy modes (``probed`` False), on the dofs ``free``.

    >>> not_searched(np.arange(6)).summary()[:34]
    'zero-energy modes not searched for'
    """
    free = np.asarray(free)
    empty = np.zeros((len(free), 0))
    return Mechanisms(empty, empty, np.zeros(0, np.int64), free, probed=False)


@dataclass
class IterativeSystem:
    """The loads of problems on one assembly at one alpha, as one system on all 6N dofs (``embed``).

    ``K`` (CSR, SPD where the packing has no zero-energy mode) has the held
    dofs as identity rows, ``loads`` (6N x loads) are zero there, ``modes``
    are the spheres' rigid motions on the solved dofs, ``negligible`` the
    norm below which a load is round-off. ``solutions(X, tol)`` turns the
    solved X back into one checked ``SparseSolution`` per problem.

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> e = embed([uniaxial_problem(lattice.cell("bcc"), rotation="prohibited")], 0.5)
    >>> (s,) = e.solutions(np.linalg.lstsq(e.K.toarray(), e.loads, rcond=None)[0], 1e-10)
    >>> round(s.poisson_ratio(), 8)  # Eq. (6)
    0.2
    """

    problems: list
    alpha: float
    K: sp.csr_matrix
    loads: np.ndarray
    modes: np.ndarray
    negligible: float

    def solutions(self, X, tol, **diagnostics):
        """One checked solution per problem from the solved X (6N x loads), with the solver's ``diagnostics``."""
        free = self.problems[0].free
        checked = np.where(free % 6 < 3)[0] if self.alpha == 0 else None  # held rotations: translations checked
        out = []
        for k, p in enumerate(self.problems):
            allowed = max(10 * tol * float(np.linalg.norm(self.loads[:, k])), 10 * self.negligible)
            out.append(p.solution_with(self.alpha, X[free, k], not_searched(free), checked=checked, allowed=allowed,
                                       **diagnostics))
        return out


def embed(problems, alpha):
    """The problems' loads at alpha as one ``IterativeSystem`` system, each sphere one 6 x 6 block (held dofs: identity rows).

    ``problems`` are ``solve.Problem`` objects with the same assembly and free
    dofs; at alpha = 0 the rotations carry no stiffness and are held at zero.

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> e = embed([uniaxial_problem(lattice.cell("fcc"))], 1.0)
    >>> e.K.shape, e.loads.shape, e.modes.shape
    ((84, 84), (84, 1), (84, 6))
    """
    if isinstance(problems, (str, bytes)) or not hasattr(problems, "__iter__"):
        raise ValueError(f"problems = {problems!r}: give a list of solve.Problem")
    problems = list(problems)
    if not problems or not all(hasattr(p, "solution_with") for p in problems):
        raise ValueError("problems: give a non-empty list of solve.Problem objects")
    first = problems[0]
    for p in problems[1:]:
        if p.assembly is not first.assembly or not np.array_equal(p.free, first.free):
            raise ValueError("the iterative solvers take problems on one assembly with the same free dofs "
                             "(their loads differ)")
    alpha = check_alpha(alpha)
    asm = first.assembly
    size = 6 * asm.n_spheres
    solved = np.zeros(size, bool)
    solved[first.free] = True
    if alpha == 0:
        solved[np.arange(size) % 6 >= 3] = False  # no rotational stiffness: the rotations are held
    loads = np.zeros((size, len(problems)))
    for k, p in enumerate(problems):
        b = np.zeros(size)
        b[p.free] = p.bA + alpha * p.bB + p.forces[p.free]
        if alpha == 0 and np.any(p.forces[p.free][p.free % 6 >= 3]):
            raise ValueError("at alpha = 0 the rotations carry no stiffness, so a moment on a sphere (forces on a "
                             "rotation dof) has no equilibrium")
        loads[:, k] = np.where(solved, b, 0.0)
    held = sp.diags((~solved).astype(float))
    keep = sp.diags(solved.astype(float))
    K = (keep @ asm.stiffness(alpha) @ keep + held).tocsr()
    # a load at round-off level (a crystal's strain loads cancel exactly) is no load: CG would chase the round-off
    negligible = 1e-14 * np.sqrt(size) * float(np.abs(K.diagonal()).max())
    loads[:, np.linalg.norm(loads, axis=0) <= negligible] = 0.0
    return IterativeSystem(problems, alpha, K, loads, rigid_modes(asm.packing) * solved[:, None], negligible)


def check_tolerance(tol, maxiter):
    """ValueError unless 0 < tol < 1 and maxiter is a whole number >= 1.

    >>> check_tolerance(1e-10, 500)
    >>> check_tolerance(0, 500)
    Traceback (most recent call last):
    ...
    ValueError: tol = 0: the relative residual allowed must be a number with 0 < tol < 1
    """
    if not (isinstance(tol, float) and 0 < tol < 1):
        raise ValueError(f"tol = {tol!r}: the relative residual allowed must be a number with 0 < tol < 1")
    if isinstance(maxiter, bool) or not isinstance(maxiter, int) or maxiter < 1:
        raise ValueError(f"maxiter = {maxiter!r}: the most CG iterations must be a whole number >= 1")


class Multigrid:
    """Multigrid-preconditioned CG for problems on one assembly (their loads differ), at any number of alphas.

    The first solve of each regime (alpha > 0, alpha = 0: the rotations held)
    aggregates (``Hierarchy``); later alphas of that regime reuse its
    aggregates and prolongators (``Hierarchy.with_operator``), which costs
    CG at most an iteration or two and saves most of the setup. ``solve(alpha)``
    returns one ``SparseSolution`` per problem, as ``multigrid_solve`` does.

    >>> from derivations import lattice
    >>> from derivations.solve import periodic_problem
    >>> solver = Multigrid([periodic_problem(lattice.unit_cell("bcc"), axis="x", rotation="free")])
    >>> [round(solver.solve(a)[0].poisson_ratio(), 8) for a in (0.5, 0.25)]  # (1 - alpha) / (2 + alpha)
    [0.2, 0.33333333]
    """

    def __init__(self, problems, *, tol=1e-10, maxiter=500):
        check_tolerance(tol, maxiter)
        self.problems, self.tol, self.maxiter = list(problems), tol, maxiter
        self._hierarchies = {}  # regime -> the Hierarchy aggregated at its first alpha

    def solve(self, alpha):
        system = embed(self.problems, alpha)
        regime = "alpha=0" if system.alpha == 0 else "alpha>0"
        first = self._hierarchies.get(regime)
        if first is None:
            M = self._hierarchies[regime] = Hierarchy(system.K, system.modes)
        else:
            M = first.with_operator(system.K)
        X, iterations = block_cg(system.K, system.loads, M, tol=self.tol, maxiter=self.maxiter)
        return system.solutions(X, self.tol, solver="multigrid", iterations=iterations)


def multigrid_solve(problems, alpha, *, tol=1e-10, maxiter=500):
    """The solutions of problems on one assembly (their loads differ) at alpha, by multigrid-preconditioned CG.

    ``problems`` are ``solve.Problem`` objects with the same assembly and free
    dofs (``embed``). Returns one ``SparseSolution`` per problem (its
    ``mechanisms`` not probed, ``Mechanisms.probed`` False); the relative
    residual of each load is below ``tol``; each problem's ``iterations`` says how many CG took.
    For several alphas, ``Multigrid(problems).solve(alpha)`` aggregates once.

    >>> from derivations import lattice
    >>> from derivations.solve import periodic_problem
    >>> (s,) = multigrid_solve([periodic_problem(lattice.unit_cell("bcc"), axis="x", rotation="free")], 0.5)
    >>> round(s.poisson_ratio(), 8), s.mechanisms.probed  # Part I's periodic BCC: (1 - alpha) / (2 + alpha)
    (0.2, False)
    """
    return Multigrid(problems, tol=tol, maxiter=maxiter).solve(alpha)
