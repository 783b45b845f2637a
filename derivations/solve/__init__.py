"""The solve stage: the exact solver (sympy Rationals) and the sparse solver (PARDISO), and the zero-energy-mode analysis they share.

- ``exact``: ``solve_exact(network, boundary)`` for the paper's cells, every
  result a rational function of K_n, K_t;
- ``sparse``: ``Problem(assembly, boundary)`` for arrays and random specimens,
  any alpha, one factorisation per alpha; ``uniaxial_problem``,
  ``periodic_problem`` and ``octant_problem`` build the paper's loads;
- ``krylov``: one factorisation for a whole sweep (``krylov_sweep``), shared
  by problems on one assembly (``share_regimes``);
- ``multigrid``: conjugate gradients with an algebraic multigrid
  preconditioner (pyamg) for packings a factorisation no longer serves
  (``multigrid_solve``), every load at once;
- ``distributed``: the same system solved by PETSc (CG + GAMG) under MPI
  (``petsc_solve``; optional, ``bash scripts/install-petsc.sh``);
- ``bulk``: the full tensor of a large periodic packing at one alpha, lean
  (``bulk_tensor``: K as 6 x 6 blocks, one hierarchy, six loads; 10^6 spheres);
- ``aggregation``, ``vcycle``, ``kernels``: the multigrid's setup on the
  spheres' contact graph, its levels, and the sparse products (MKL);
- ``ordering``: the spheres numbered along a space-filling curve before a
  large solve (``spatial_order``, ``renumbered``), for the products' memory reads;
- ``budget``: the memory and time of a solve estimated before it starts
  (``estimate``), and a clear refusal when it does not fit (``check_fits``);
- ``solution``: the ``SparseSolution`` every sparse solver returns, with its ``Diagnostics``;
- ``dispatch``: one ``Solver`` for the three sparse solvers (direct, multigrid, petsc), by name (``choice``);
- ``mechanisms``: the one ``Mechanisms`` class both return;
- ``pardiso``: MKL PARDISO and the BLAS threads.

Both take their stiffness from ``derivations.stiffness`` (one contact law) and
their boundary from ``derivations.boundary``; ``derivations.response`` reads
both kinds of solution.
"""
from ..lazy import lazy_names

#: Where each public name lives: the package imports a submodule only when one of its names is first used (PEP 562),
#: so that ``granular-moduli --help`` does not load every solver.
_WHERE = {"ExactSolution": "exact", "is_zero_energy": "exact", "solve_exact": "exact",
          "Mechanisms": "mechanisms", "UnstableError": "mechanisms", "find_mechanisms": "mechanisms",
          "krylov_sweep": "krylov", "share_regimes": "krylov",
          "ConvergenceError": "multigrid", "multigrid_solve": "multigrid",
          "Problem": "sparse", "octant_problem": "sparse", "periodic_problem": "sparse", "uniaxial_problem": "sparse",
          "Diagnostics": "solution", "SparseSolution": "solution",
          "BulkTensor": "bulk", "bulk_tensor": "bulk", "Estimate": "budget", "check_fits": "budget",
          "estimate": "budget", "Solver": "dispatch", "AUTO_MULTIGRID_DOFS": "choice", "SOLVERS": "choice", "check_solver": "choice"}

__all__ = sorted(_WHERE)


__getattr__, __dir__ = lazy_names(__name__, _WHERE)
