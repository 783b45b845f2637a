"""Solve an exported system with PETSc under MPI: ``mpirun -np N python3 petsc_runner.py system/ solution.npz``.

A standalone script (numpy, scipy and petsc4py only; it imports nothing of
the package, so Debian's python3 with ``python3-petsc4py`` runs it, see
``derivations.solve.distributed``). The folder ``system/`` holds one ``.npy``
file per array (``SYSTEM_ARRAYS``): the CSR matrix (``data``, ``indices``,
``indptr``, ``shape``), the loads (n x k), the near-null space (n x m, the
spheres' rigid motions), ``tol``, ``maxiter`` and ``ksp`` ("cg" or "minres").
Each rank maps the files (``mmap_mode="r"``) and reads only its own rows, so
the ranks share one copy of the system in the page cache instead of holding
one each. Each rank assembles its own contiguous block of
whole spheres (rows in multiples of 6), the near-null space tells PETSc's
smoothed-aggregation multigrid (GAMG) what is cheap to move, and each load is
solved to a relative residual of ``tol``. Each rank r writes
``solution.npz.rank<r>.npz``: its rows [start, stop) of ``X`` (n x k),
``iterations`` and ``reasons`` (PETSc's converged reasons, > 0 converged) per
load, ``residuals`` (|b - A x| / |b| per load), ``seconds`` (setup, setup +
solves), ``ranks`` and ``peak_bytes`` (the
rank's peak resident memory, with the pages of the system it mapped).

A rank that fails (an exception, a file it cannot read, PETSc's own error)
writes its traceback to stderr and exits at once, without MPI_Finalize,
which makes mpirun end every other rank (none waits for it in a
collective) and exit non-zero; ``petsc_solve`` also ends a run that
outlives its ``timeout``; ``-derivations_fail_rank r`` makes rank r fail on
purpose (for the tests), ``-derivations_hang_rank r`` makes it hang.
"""
import os
import resource
import sys
import time

import numpy as np

__all__ = ["SYSTEM_ARRAYS", "owned_rows", "read_system"]

SYSTEM_ARRAYS = ("data", "indices", "indptr", "shape", "loads", "modes", "tol", "maxiter", "ksp")


def owned_rows(n, size, rank, *, block=6):
    """The contiguous rows [start, stop) of one rank: whole blocks (spheres), as even as they come.

    >>> [owned_rows(30, 2, r) for r in (0, 1)]
    [(0, 12), (12, 30)]
    """
    blocks = n // block
    start = (blocks * rank // size) * block
    stop = (blocks * (rank + 1) // size) * block
    return start, stop


def read_system(folder):
    """The system's arrays in ``folder`` (one ``NAME.npy`` each), memory-mapped: a rank reads only what it slices.

    >>> import tempfile
    >>> from pathlib import Path
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     np.save(Path(folder) / "loads.npy", np.eye(2))
    ...     float(read_system(folder)["loads"][1, 1])
    1.0
    """
    from pathlib import Path

    return {p.stem: np.load(p, mmap_mode="r") for p in sorted(Path(folder).glob("*.npy")) if p.stem in SYSTEM_ARRAYS}


def _main(argv):
    """Read the system, solve it on this rank's rows, write them (argv: script, system/, solution.npz, PETSc options)."""
    import petsc4py

    petsc4py.init([argv[0], *argv[3:]])  # the PETSc options after the two files
    from petsc4py import PETSc

    comm = PETSc.COMM_WORLD
    rank, size = comm.getRank(), comm.getSize()
    system, out = argv[1], argv[2]
    data = read_system(system)
    n = int(data["shape"][0])
    indptr, indices, values = data["indptr"], data["indices"], data["data"]
    start, stop = owned_rows(n, size, rank)
    wall = time.perf_counter()
    local_indptr = indptr[start:stop + 1] - indptr[start]
    local = slice(indptr[start], indptr[stop])
    A = PETSc.Mat().createAIJ(size=((stop - start, n), (stop - start, n)), bsize=6, comm=comm,
                              csr=(local_indptr.astype(PETSc.IntType), indices[local].astype(PETSc.IntType),
                                   np.array(values[local])))
    A.assemble()
    A.setOption(PETSc.Mat.Option.SPD, True)
    modes = data["modes"]
    vectors = []
    for k in range(modes.shape[1]):
        v = A.createVecRight()
        v.setArray(np.array(modes[start:stop, k]))
        vectors.append(v)
    nullspace = PETSc.NullSpace().create(vectors=_orthonormal(vectors), comm=comm)
    A.setNearNullSpace(nullspace)
    ksp = PETSc.KSP().create(comm=comm)
    ksp.setOperators(A)
    ksp.setType(str(data["ksp"]))
    if str(data["ksp"]) == "cg":
        ksp.setNormType(PETSc.KSP.NormType.UNPRECONDITIONED)  # the tolerance on |b - K x| itself, as the book's CG
    ksp.getPC().setType("gamg")
    ksp.setTolerances(rtol=float(data["tol"]), atol=0.0, max_it=int(data["maxiter"]))
    ksp.setFromOptions()
    ksp.setUp()
    setup = time.perf_counter() - wall
    loads = data["loads"]
    X = np.zeros((stop - start, loads.shape[1]))
    iterations, reasons = [], []
    b, x = A.createVecs()
    r = b.duplicate()
    residuals = []
    for k in range(loads.shape[1]):
        b.setArray(np.array(loads[start:stop, k]))
        x.set(0.0)
        norm = b.norm()
        if norm > 0:  # a load on no rank's rows (a crystal's strain): nothing to solve
            ksp.solve(b, x)
            iterations.append(ksp.getIterationNumber())
            reasons.append(int(ksp.getConvergedReason()))
            A.mult(x, r)
            r.aypx(-1.0, b)  # b - A x, in double, whatever norm the KSP watched
            residuals.append(r.norm() / norm)
        else:
            iterations.append(0)
            reasons.append(1)
            residuals.append(0.0)
        X[:, k] = x.getArray()
    seconds = time.perf_counter() - wall
    np.savez(f"{out}.rank{rank}.npz", X=X, start=np.array(start), stop=np.array(stop), iterations=np.array(iterations),
             reasons=np.array(reasons), residuals=np.array(residuals), seconds=np.array([setup, seconds]),
             ranks=np.array(size), peak_bytes=np.array(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024))
    return 0


def _orthonormal(vectors):
    """Modified Gram-Schmidt over the distributed vectors (GAMG wants an orthonormal near-null space)."""
    out = []
    for v in vectors:
        w = v.copy()
        for u in out:
            w.axpy(-w.dot(u), u)
        norm = w.norm()
        if norm > 1e-12:
            w.scale(1.0 / norm)
            out.append(w)
    return out


def _guarded(argv):
    """``_main``, with any rank's failure aborting every rank (its traceback on stderr first)."""
    try:
        options = argv[3:]
        for flag, action in (("-derivations_fail_rank", "fail"), ("-derivations_hang_rank", "hang")):
            if flag in options:
                import petsc4py

                petsc4py.init([argv[0], *[o for o in options if not o.startswith("-derivations_")]])
                from petsc4py import PETSc

                target = int(options[options.index(flag) + 1])
                if PETSc.COMM_WORLD.getRank() == target:
                    if action == "fail":
                        raise RuntimeError(f"rank {target} failed on purpose ({flag})")
                    time.sleep(10 ** 6)
        return _main([a for k, a in enumerate(argv) if not (a.startswith("-derivations_") or
                                                            (k and argv[k - 1].startswith("-derivations_")))])
    except BaseException:  # noqa: BLE001 (any failure of one rank must end them all)
        import traceback

        traceback.print_exc()
        sys.stderr.flush()
        os._exit(1)  # no MPI_Finalize: mpirun ends every other rank of the job and exits non-zero


if __name__ == "__main__":
    sys.exit(_guarded(sys.argv))
