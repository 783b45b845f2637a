"""The sparse solvers by name, and the size from which "auto" takes the iterative one (no solver imported here).

>>> SOLVERS, check_solver("multigrid")
(('direct', 'multigrid', 'petsc', 'auto'), 'multigrid')
"""
__all__ = ["AUTO_MULTIGRID_DOFS", "SOLVERS", "check_solver"]

SOLVERS = ("direct", "multigrid", "petsc", "auto")
AUTO_MULTIGRID_DOFS = 100_000  # "auto" takes multigrid from this many free dofs (benchmarks/packing_moduli.txt)


def check_solver(solver):
    """ "direct" (PARDISO, zero-energy modes found), "multigrid" (CG + algebraic multigrid), "petsc" or "auto".

    >>> check_solver("amg")
    Traceback (most recent call last):
    ...
    ValueError: solver = 'amg': allowed are 'direct', 'multigrid', 'petsc', 'auto'
    """
    if solver not in SOLVERS:
        raise ValueError(f"solver = {solver!r}: allowed are " + ", ".join(repr(s) for s in SOLVERS))
    return solver
