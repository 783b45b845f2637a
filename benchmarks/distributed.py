"""The distributed path (PETSc CG + GAMG under mpirun) on 1 and 2 ranks, beside PARDISO and multigrid, on the same small specimens.

    .venv/bin/python benchmarks/distributed.py                 # periodic-3430-s1 and the 10 000-sphere packing
    .venv/bin/python benchmarks/distributed.py --sizes 3430 --replace

Each run is a fresh process that reads and grows the packing and builds
``PeriodicCell`` (not timed), then times the tensor at alpha = 1, rotation
free: ``direct`` (the mode probe and one PARDISO factorisation, two threads),
``multigrid`` (pyamg in this process, one thread for the products), ``petsc
1`` and ``petsc 2`` (``solve.distributed.petsc_solve``: the system written to
a file, ``mpirun -np N`` of Debian's python3, GAMG set up, six CG solves;
its own setup and solve seconds as PETSc measured them, and the whole call
with the file and process start). The table goes to
``benchmarks/distributed.txt``, its JSON record (``record.py``) beside it
(``--replace`` to overwrite them). Needs ``bash
scripts/install-petsc.sh``. Timings are printed, never asserted.
"""
import argparse
import datetime
import os
import shlex
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import packing_moduli as common  # noqa: E402 (the packings, child processes and load accounting)
import record  # noqa: E402

ROOT = HERE.parent
OUTPUT = HERE / "distributed.txt"
SIZES = (3430, 10000)
ALPHA = 1.0
RUNS = ("direct", "multigrid", "petsc 1", "petsc 2")


def child(what, n):
    import numpy as np

    from derivations import packing
    from derivations.packing import read_configuration
    from derivations.packing_moduli import PeriodicCell

    path = common.configuration_path(n)
    spec = (packing.specimen(common.STORED[n], common.GROWTH) if path is None
            else packing.Specimen(read_configuration(path), common.GROWTH))
    atoms = packing.specimen_packing(spec)
    solver, _, ranks = what.partition(" ")
    cell = PeriodicCell(atoms, rotation="free", solver=solver, **({"ranks": int(ranks)} if ranks else {}))
    machine, cpu = common.cpu_busy(), time.process_time()
    wall = time.perf_counter()
    C = cell.tensor(ALPHA)
    seconds = time.perf_counter() - wall
    result = {"what": what, "n": n, "free_dofs": cell.free_dofs, "seconds": seconds, "C": np.asarray(C).tolist(),
              "others": common.others_since(machine, cpu)}
    run = cell.diagnostics[ALPHA]
    if solver == "petsc":
        result.update(petsc_setup=run.seconds[0], petsc_total=run.seconds[1], iterations=run.iterations)
    elif solver == "multigrid":
        result["iterations"] = run.iterations
    cell.free_memory()
    common._emit(result)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES), metavar="N",
                        help=f"sphere counts, 100 to 29660 (default: {' '.join(map(str, SIZES))})")
    parser.add_argument("--wait-idle", type=float, default=0.0, metavar="SECONDS",
                        help="wait, at most this long over the run, for idle cores before each measurement (default: 0)")
    parser.add_argument("--output", type=Path, default=OUTPUT, help="the table's file (default: benchmarks/distributed.txt)")
    parser.add_argument("--replace", action="store_true", help="overwrite the output file if it exists")
    parser.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        child(args.child[0], int(args.child[1]))
        return 0
    bad = [n for n in args.sizes if not 100 <= n <= 29660]
    if bad:
        parser.error(f"--sizes {' '.join(map(str, bad))}: each size must be a sphere count from 100 to 29660")
    common.check_run_options(parser, args)
    from derivations.solve.distributed import petsc_available

    if not petsc_available():
        parser.error("PETSc is not installed: bash scripts/install-petsc.sh (as root)")

    import numpy as np

    log = common.stderr_log
    started = record.start()
    budget = common.Budget(args.wait_idle)
    packings = []
    lines = common.ensure_packings(args.sizes, log, packings)
    rows, runs = [], []
    for n in args.sizes:
        results = {}
        for what in RUNS:
            budget.wait(log)
            log(f"{what}, {n} spheres ...")
            run = common.run_child([str(Path(__file__).resolve()), "--child", what, str(n)], log)
            results[what] = dict(run["result"], peak_mb=run["peak_mb"])
            runs.append(common.run_figures(run))
        D = np.array(results["direct"]["C"])
        for what in RUNS:
            r = results[what]
            diff = float(np.abs(np.array(r["C"]) - D).max() / np.abs(D).max())
            runs[RUNS.index(what) - len(RUNS)]["relative_difference_to_direct"] = diff  # this size's runs: the last
            petsc = (f"PETSc setup {r['petsc_setup']:.2f} s, setup + solves {r['petsc_total']:.2f} s, "
                     if "petsc_setup" in r else "")
            its = r.get("iterations")
            iterations = "" if its is None else f"iterations {max(its) if isinstance(its, list) else its}, "
            rows.append(f"  {n:6d} spheres, {r['free_dofs']:6d} free dofs, {what:9s}: tensor {r['seconds']:6.2f} s "
                        f"({petsc}{iterations}peak {r['peak_mb']:.0f} MB of this process), rel diff to direct "
                        f"{diff:.1e}, others {r['others']:.0%} of the cores"
                        + (" (the PETSc ranks' own included)" if "petsc_setup" in r else ""))
    out = [f"$ {shlex.join(['python', 'benchmarks/distributed.py', *argv])}",
           f"started {started.time:%Y-%m-%d %H:%M:%S}, finished {datetime.datetime.now():%Y-%m-%d %H:%M:%S}; "
           f"{os.cpu_count()} cores; git {started.revision}", "", "Packings:", *lines, "",
           f"The full tensor at alpha = {ALPHA:g}, rotation free (wall seconds of cell.tensor; the PETSc ranks' memory "
           "is not in the peak):", *rows]
    text = "\n".join(out) + "\n"
    figures = {"alpha": ALPHA, "cores": os.cpu_count(), "packings": packings, "runs": runs}
    common.publish(text, args.output, args.replace, figures=figures, started=started,
                   command=common.command("distributed.py", argv))
    return 0


if __name__ == "__main__":
    sys.exit(main())
