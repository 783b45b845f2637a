"""One factorisation for a whole sweep over alpha: the Krylov (Galerkin) sweep of problems that share their regimes.

K(alpha) = K_n A + K_t B is affine in alpha = K_t / K_n, so the solutions at
many alphas lie close to a small space built from one factorisation of
K(alpha_0): ``krylov_sweep`` builds it and projects; ``share_regimes`` lets
the three loads of one specimen (or any problems on one assembly) share the
mechanism analysis and the factorisation.
"""
import math

import numpy as np

from ..stiffness import check_alpha
from .pardiso import one_blas_thread

__all__ = ["krylov_sweep", "share_regimes"]


def share_regimes(problems):
    """Let problems with the same spheres, contacts and free dofs (loads differ) share mechanisms and factorisations.

    >>> from derivations import lattice, stiffness, contacts
    >>> from derivations.solve import periodic_problem
    >>> atoms = lattice.unit_cell("fcc")
    >>> asm = stiffness.assemble(contacts.network(atoms))
    >>> x, y = share_regimes([periodic_problem(atoms, axis=k, assembly=asm) for k in ("x", "y")])
    >>> x.regime(1.0) is y.regime(1.0)
    True
    """
    if isinstance(problems, (str, bytes)) or not hasattr(problems, "__iter__"):
        raise ValueError(f"problems = {problems!r}: give a list of solve.Problem")
    problems = list(problems)
    bad = [type(p).__name__ for p in problems if not hasattr(p, "adopt_regimes")]
    if bad:
        raise ValueError(f"problems: expected solve.Problem objects, got {bad[:3]}")
    for p in problems[1:]:
        p.adopt_regimes(problems[0])
    return problems


@one_blas_thread
def krylov_sweep(problems, alphas, *, tol=1e-13, max_dim=1000):
    """Solutions of each problem at many alpha > 0 from one factorisation of K(alpha_0): a Galerkin projection.

    K(alpha) = A + alpha B and b(alpha) = bA + alpha bB on the kept dofs, one
    pair (bA, bB) per problem (they share their regimes, ``share_regimes``);
    the space is spanned by (M^-1 B)^j M^-1 [bA, bB, ...], M = K(alpha_0), with
    alpha_0 the alpha of the regime's factorisation when it lies among the
    alphas (the mechanism search's K(1)), else the geometric mean of the
    extreme alphas; it grows until every
    load's residual |b - K x| is below tol |b| at every alpha.
    Returns one list of solutions (one per alpha) per problem.

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> (s,), = krylov_sweep([uniaxial_problem(lattice.cell("bcc"), rotation="prohibited")], [0.5])
    >>> round(s.poisson_ratio(), 12)  # Eq. (6): (1 - alpha) / (2 + alpha)
    0.2
    """
    problems = share_regimes(problems)
    if not problems:
        raise ValueError("krylov_sweep needs at least one problem (solve.Problem)")
    if isinstance(alphas, (str, bytes)) or not hasattr(alphas, "__iter__"):
        raise ValueError(f"alphas = {alphas!r}: give a sequence of alphas > 0, e.g. [0.5, 1.0]")
    if not (isinstance(tol, float) and 0 < tol < 1):
        raise ValueError(f"tol = {tol!r}: the relative residual allowed must be a number with 0 < tol < 1")
    if isinstance(max_dim, bool) or not isinstance(max_dim, int) or max_dim < 1:
        raise ValueError(f"max_dim = {max_dim!r}: the largest Krylov space must be a whole number >= 1")
    alphas = [check_alpha(a) for a in alphas]
    if not alphas or min(alphas) <= 0:
        raise ValueError("krylov_sweep needs alphas > 0 (alpha = 0 is its own regime: use Problem.solve)")
    reg = problems[0].regime(alphas[0])
    mech = reg.mechanisms
    b0 = np.concatenate([np.stack([p.bA + p.forces[p.free], p.bB], axis=1)[reg.active] for p in problems], axis=1)
    strict = problems[0].strict_modes(mech)  # a pre-stressed packing's other modes are held (Problem.prestressed)
    if strict.count:
        for k, p in enumerate(problems):
            for a in alphas:
                p.check_excitation(strict, b0[:, 2 * k] + a * b0[:, 2 * k + 1])
    bk = b0[reg.kept]
    if len(bk) == 0 or not np.any(bk):  # nothing to solve for
        return [[p.solution_from(reg, a, np.zeros(len(bk)), solver="krylov", krylov_dimension=0) for a in alphas]
                for p in problems]
    # M = K(alpha_0): the mechanism search's factorisation when it lies in the range, else the geometric mean
    at = reg.factorised_at
    reg.factorise(at if at is not None and min(alphas) <= at <= max(alphas) else math.sqrt(min(alphas) * max(alphas)))
    A, B = reg.A_kept, reg.B_kept
    cases = [(k, a) for k in range(len(problems)) for a in alphas]
    scale = np.array([a for _, a in cases])
    rhs = np.stack([bk[:, 2 * k] + a * bk[:, 2 * k + 1] for k, a in cases], axis=1)  # one column per case
    norms = np.maximum(np.linalg.norm(rhs, axis=0), 1e-300)
    V = np.zeros((len(bk), 0))
    AV, BV = V.copy(), V.copy()
    block = reg.solve_many(bk)
    while True:
        for _ in range(2):  # block Gram-Schmidt, twice
            block -= V @ (V.T @ block)
        u, sv, _ = np.linalg.svd(block, full_matrices=False)  # orthonormal, dropping dependent directions
        q = u[:, sv > 1e-12 * max(sv.max(initial=0.0), 1e-300)] if sv.size and sv.max() > 0 else u[:, :0]
        V, AV, BV = np.hstack([V, q]), np.hstack([AV, A @ q]), np.hstack([BV, B @ q])
        VA, VB, Vb = V.T @ AV, V.T @ BV, V.T @ rhs
        Y = np.stack([np.linalg.solve(VA + a * VB, Vb[:, c]) for c, a in enumerate(scale)], axis=1)
        residual = rhs - AV @ Y - (BV @ Y) * scale
        worst = float(np.max(np.linalg.norm(residual, axis=0) / norms))
        if worst < tol or q.shape[1] == 0 or V.shape[1] >= max_dim:
            break
        block = reg.solve_many(B @ q)
    if not worst < tol:  # NaN fails too
        raise RuntimeError(f"the Krylov sweep stalled at a residual {worst:.3g} (dimension {V.shape[1]})")
    X = V @ Y
    return [[p.solution_from(reg, a, X[:, k * len(alphas) + m], solver="krylov", krylov_dimension=V.shape[1])
             for m, a in enumerate(alphas)]
            for k, p in enumerate(problems)]
