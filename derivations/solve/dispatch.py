"""One interface to the three sparse solvers: a ``Solver`` solves a set of problems on one assembly at any alpha.

- "direct": PARDISO, one factorisation per alpha (problems with the same free
  dofs share it; ``Problem.adopt_regimes``), zero-energy modes found and reported;
- "multigrid": CG preconditioned by algebraic multigrid (``Multigrid``),
  aggregated once per set of free dofs and reused at every alpha; no mode search;
- "petsc": the same under MPI with PETSc's CG + GAMG (``petsc_solve``, optional);
- "auto": multigrid from ``AUTO_MULTIGRID_DOFS`` free dofs, else direct.

Every solution carries its ``Diagnostics`` (the solver, iterations, residual).
Before anything heavy is built, ``Solver`` estimates the memory and time of
its solves (``budget.estimate``, kept as ``solver.estimate``) and refuses,
naming the estimate and the machine's available memory, a solve that would
not fit (``budget.check_fits``).

>>> from derivations import lattice
>>> from derivations.solve import uniaxial_problem
>>> solver = Solver([uniaxial_problem(lattice.cell("bcc"), rotation="prohibited")], kind="auto")
>>> solver.kind, round(solver.solutions(0.5)[0].poisson_ratio(), 12)  # Eq. (6)
('direct', 0.2)
>>> solver.free_memory()
"""
from .budget import check_fits, estimate
from .choice import AUTO_MULTIGRID_DOFS, check_solver
from .distributed import petsc_solve
from .multigrid import Multigrid, not_searched

__all__ = ["Solver"]


class Solver:
    """The solutions of ``problems`` (``solve.Problem``, one assembly) at any alpha, by the solver ``kind``.

    ``kind`` "auto" is resolved when made (``kind`` then says which); ``ranks``:
    the MPI ranks of "petsc". ``free_memory()`` releases factorisations and
    multigrid hierarchies. ``budget`` (default True): refuse, before building
    anything, a solve whose estimate (``estimate``) exceeds the memory available.

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> solver = Solver([uniaxial_problem(lattice.array("sc", 2))], kind="multigrid")
    >>> solver.kind, solver.solutions(1.0)[0].diagnostics.solver, solver.mechanisms(1.0).probed
    ('multigrid', 'multigrid', False)
    """

    def __init__(self, problems, *, kind="direct", ranks=2, budget=True):
        self.problems = list(problems)
        if not self.problems:
            raise ValueError("a Solver needs at least one solve.Problem")
        check_solver(kind)
        if kind == "auto":
            kind = "multigrid" if self.free_dofs >= AUTO_MULTIGRID_DOFS else "direct"
        self.kind, self.ranks = kind, ranks
        contacts = len(self.problems[0].assembly.network)
        self.estimate = estimate(self.free_dofs, contacts, solver=kind, ranks=ranks if kind == "petsc" else 1)
        if budget:
            check_fits(self.estimate)
        self._groups = {}
        for k, problem in enumerate(self.problems):
            self._groups.setdefault(problem.free.tobytes(), []).append(k)
        self._multigrid = {}

    @property
    def free_dofs(self):
        return len(self.problems[0].free)

    def solutions(self, alpha):
        """The solution of every problem at alpha, in the problems' order."""
        if self.kind == "direct":
            return [problem.solve(alpha) for problem in self.problems]
        out = [None] * len(self.problems)
        for key, members in self._groups.items():
            group = [self.problems[k] for k in members]
            if self.kind == "multigrid":
                if key not in self._multigrid:
                    self._multigrid[key] = Multigrid(group)
                solved = self._multigrid[key].solve(alpha)
            else:
                solved = petsc_solve(group, alpha, ranks=self.ranks)
            for k, solution in zip(members, solved):
                out[k] = solution
        return out

    def mechanisms(self, alpha):
        """The zero-energy modes of alpha's regime under the first problem (``probed`` False unless direct)."""
        if self.kind != "direct":
            return not_searched(self.problems[0].free)
        return self.problems[0].mechanisms(alpha)

    def free_memory(self):
        self._multigrid.clear()
        for problem in self.problems:
            problem.free_memory()
