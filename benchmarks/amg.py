"""AMG side by side on one system (issue 24): our setup, pyamg as before, pyamg's defaults, PETSc's GAMG and hypre.

    .venv/bin/python benchmarks/amg.py                   # 27 440 spheres (periodic-3430-s1 tiled 2 x 2 x 2)
    .venv/bin/python benchmarks/amg.py --size 100000 --replace

One system: the six strain loads of the periodic packing at alpha = 1,
rotation free, embedded on all 6N dofs (``multigrid.embed``: the held dofs as
identity rows, the spheres' rigid motions as the near-null space), solved
to a relative residual of 1e-10 per load by

- ``spheres``: ``Hierarchy(setup="spheres")`` (the spheres aggregated along
  their contacts, one Jacobi-smoothed prolongation, MKL products) + block CG;
- ``pyamg-energy``: ``Hierarchy(setup="pyamg")`` (pyamg's smoothed aggregation
  with the rigid modes and energy-minimising smoothing: the path before issue 24);
- ``pyamg-defaults``: ``pyamg.smoothed_aggregation_solver(K)`` with every
  option at its default (no near-null space given: pyamg's constant vector)
  as CG's preconditioner (``aspreconditioner``, double precision);
- ``petsc-gamg 1``, ``petsc-gamg 2``: PETSc's CG + GAMG with the rigid modes
  (``petsc_solve``, 1 and 2 MPI ranks);
- ``petsc-hypre 1``: PETSc's CG + hypre's BoomerAMG (``-pc_type hypre``), scalar.

Written: ``benchmarks/amg.txt`` and its JSON record ``amg.json`` (``record.py``: commit, machine,
versions, every figure; ``--replace`` to overwrite them). Timings are printed, never asserted.
"""
import argparse
import datetime
import os
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import million  # noqa: E402 (the packings)
import packing_moduli as common  # noqa: E402
import record  # noqa: E402

OUTPUT = HERE / "amg.txt"
METHODS = ("spheres", "pyamg-energy", "pyamg-defaults", "petsc-gamg 1", "petsc-gamg 2", "petsc-hypre 1")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--size", type=int, default=27440, choices=sorted(set(million.SIZES)))
    parser.add_argument("--methods", nargs="+", default=list(METHODS), choices=METHODS)
    parser.add_argument("--output", type=Path, default=OUTPUT)
    parser.add_argument("--replace", action="store_true")
    args = parser.parse_args(argv)

    import numpy as np

    from derivations.packing_moduli import PeriodicCell
    from derivations.solve import multigrid as mg
    from derivations.solve.distributed import petsc_solve
    from derivations.solve.kernels import SparseOperator

    started = record.start()
    cell = PeriodicCell(million.load(args.size), rotation="free", solver="direct", budget=False) \
        if "budget" in PeriodicCell.__init__.__code__.co_varnames else None
    if cell is None:
        from derivations import contacts, laws, stiffness

        cell = PeriodicCell.__new__(PeriodicCell)  # not solved: only its problems are used
        p = million.load(args.size)
        net = contacts.without_rattlers(laws.apply(laws.linear(K_n=1.0, K_t=1.0), contacts.network(p))).network
        cell.network, cell.rotation, cell.assembly = net, "free", stiffness.assemble(net)
        problems = cell.loads()
    else:
        problems = cell.problems
    system = mg.embed(problems, 1.0)
    K, loads = system.K, system.loads
    rows, figures = [], []
    for method in args.methods:
        load_before = os.getloadavg()[0]
        wall = time.perf_counter()
        if method in ("spheres", "pyamg-energy"):
            M = mg.Hierarchy(K, system.modes, setup="spheres" if method == "spheres" else "pyamg")
            setup = time.perf_counter() - wall
            X, its = mg.block_cg(SparseOperator(K), loads, M, tol=1e-10, maxiter=1000)
            detail = f"levels {M.sizes}, operator complexity {M.operator_complexity:.2f}"
            numbers = {"levels": list(M.sizes), "operator_complexity": M.operator_complexity}
        elif method == "pyamg-defaults":
            import pyamg

            amg = pyamg.smoothed_aggregation_solver(K)
            setup = time.perf_counter() - wall
            P = amg.aspreconditioner()
            try:
                X, its = mg.block_cg(K, loads, lambda R: np.column_stack([P @ R[:, k] for k in range(R.shape[1])]),
                                     tol=1e-10, maxiter=1000)
            except mg.ConvergenceError as error:
                X, its = None, f"not converged ({error})"[:80]
            detail = f"levels {[lvl.A.shape[0] for lvl in amg.levels]}, operator complexity {amg.operator_complexity():.2f}"
            numbers = {"levels": [lvl.A.shape[0] for lvl in amg.levels], "operator_complexity": amg.operator_complexity()}
        else:
            kind, ranks = method.split(" ")
            options = ("-pc_type", "hypre", "-pc_hypre_type", "boomeramg") if kind == "petsc-hypre" else ()
            try:
                solutions = petsc_solve(problems, 1.0, ranks=int(ranks), options=options, maxiter=1000)
                d = solutions[0].diagnostics
                setup, its = d.seconds[0], d.iterations
                detail = f"PETSc's own seconds: setup {d.seconds[0]:.1f}, setup + solves {d.seconds[1]:.1f}"
                numbers = {"petsc_setup_seconds": d.seconds[0], "petsc_total_seconds": d.seconds[1]}
                X = np.zeros_like(loads)
                X[problems[0].free] = np.column_stack([s.q[problems[0].free] for s in solutions])
            except RuntimeError as error:
                setup, its, X, detail = float("nan"), "failed", None, str(error)[-200:]
                numbers = {"error": detail}
        seconds = time.perf_counter() - wall
        residual = float("nan") if X is None else float(
            (np.linalg.norm(loads - K @ X, axis=0) / np.maximum(np.linalg.norm(loads, axis=0), 1e-300)).max())
        load_after = os.getloadavg()[0]
        rows.append(f"  {method:15s} setup {setup:7.1f} s  total {seconds:7.1f} s  iterations {str(its):>5s}  "
                    f"residual {residual:.1e}  load {load_before:.1f}/{load_after:.1f}  ({detail})")
        converged = not isinstance(its, str)
        figures.append({"method": method, "setup_seconds": setup, "total_seconds": seconds,
                        "iterations": its if converged else None, "note": None if converged else its,
                        "residual": residual, "load_before": load_before, "load_after": load_after, **numbers})
        common.stderr_log(rows[-1])
    out = [f"$ python benchmarks/amg.py {' '.join(argv)}",
           f"started {started.time:%Y-%m-%d %H:%M:%S}, finished {datetime.datetime.now():%Y-%m-%d %H:%M:%S}; "
           f"git {started.revision}; {os.cpu_count()} cores", "",
           f"{args.size} spheres, {len(problems[0].free)} free dofs, six strain loads at alpha = 1, rotation free; "
           "wall seconds in one process (PETSc: the whole call, with the file and mpirun); load averages (1 min) "
           "before/after", *rows]
    figures = {"spheres": args.size, "free_dofs": len(problems[0].free), "loads": 6, "alpha": 1.0, "rotation": "free",
               "tolerance": 1e-10, "cores": os.cpu_count(), "methods": figures}
    common.publish("\n".join(out) + "\n", args.output, args.replace, figures=figures, started=started,
                   command=common.command("amg.py", argv))
    return 0


if __name__ == "__main__":
    sys.exit(main())
