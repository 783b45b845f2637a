"""Direct (PARDISO) against multigrid (CG + pyamg) for the full stiffness tensor of periodic random packings, 10^3 to 10^5 spheres.

    .venv/bin/python benchmarks/solvers.py                         # both solvers to 29 660 spheres, multigrid to 100 000
    .venv/bin/python benchmarks/solvers.py --sizes 1000 3430 --direct-up-to 3430
    .venv/bin/python benchmarks/solvers.py --wait-idle 900 --replace

Each run is one fresh process: read and grow the packing (``packing.Specimen``
-> ``specimen_packing``), build ``PeriodicCell(solver=...)`` and
take the 6 x 6 tensor at alpha = 0.5, 0.8, 1.0, rotation free: the direct
path as ``PeriodicCell.tensors`` (the zero-energy-mode probe, one
factorisation of K(1), one Krylov space for the three alphas), the multigrid
path as ``PeriodicCell(solver="multigrid").tensor`` per alpha (aggregation at the first alpha, reused at the others,
Chebyshev V-cycle, CG to a relative residual of 1e-10 per load); and, for
issue 15, the tensor at one alpha (1.0). Reported: wall seconds of each
stage, CG iterations, the process's peak memory (ru_maxrss), the largest
difference between the two tensors where both ran, and the share of the
cores other processes used meanwhile. Timings are printed, never asserted.

Packings: ``benchmarks/.packings/periodic-<n>-s1.npz`` (gitignored, seeded,
made in a child process when missing: 138 s CPU for 10 000 spheres and 544 s
for 29 660 on this machine, 2026-12-23), the 3430 and 100 000 ones stored in
the package (``periodic-3430-s1`` and ``periodic-100000-s1``, derivations/data/specimens,
the sizes of packing_moduli.STORED; the 100 000-sphere one took 3313 s of CPU to make,
``python -m derivations.packing --rebuild --only periodic-100000-s1`` remakes it). The table goes to
``benchmarks/solvers.txt``, which is not overwritten unless ``--replace``
(else ``solvers.new.txt``), and its JSON record beside it (``solvers.json``,
``record.py``: commit, machine, versions, every figure) under the same rule.

Measured on the project's 2-core machine, 2026-12-23 and 24, others using <= 3 % of the cores in each
run (wall seconds, three alphas, rotation free). Runs 1-3 (solvers-run1.txt, solvers-run2.txt,
solvers-run3.txt) are the code before the speed-ups; runs 4-6 after them: run 4 (git d6afa0d, the k-d
tree contacts, the assembly without searchsorted, one slicing of the free blocks, aggregation reused
across alphas, CSR and batched block-Jacobi in the V-cycle; solvers-run4.txt), run 5 (git 49252db: ccd9b2e +
the V-cycle in single precision; solvers-run5.txt), run 6 (git 5a8be60, + the V-cycle's operators
without the zeros of pyamg's BSR blocks; solvers.txt, 10^4 to 10^5 spheres). The machine's speed
varies between runs (run 1 about twice as fast as runs 2 and 3, for both solvers alike); the direct
path, whose factorisation none of the changes touched, shows its state in each run:

    spheres  free dofs   direct: total (runs 1, 2 | 4, 5, 6)      multigrid: total (runs 1, 2, 3 | 4, 5, 6)   CG its
       1000      5 973     1.5,   1.9 |   1.7,   1.4,    -          1.0,  1.8,    - |  0.8,  1.1,    -      14-16
       3430     20 535     4.6,  10.0 |   7.9,   6.5,    -          4.1,  4.9,    - |  3.1,  3.1,    -      14-15
      10000     59 787    20.2,  43.5 |  28.2,  23.1,  25.6        12.2, 18.4,    - | 10.6,  8.4, 10.0      15-16
      29660    177 435   128.8, 210.3 | 147.0, 121.3, 133.5        41.0, 91.3, 79.1 | 45.6, 44.6, 28.4      15-16
     100000    598 167        not run                                -, 325.6,    - | 163.3, 155.5, 146.4    15-17

The tensors agree to 1e-13 relative in every run. Issue 14's target (29 660 spheres, three alphas,
<= 60 s) is met in every run after the speed-ups; in run 6, 28.4 s against the direct path's 133.5 s
in the same run (0.21 of its time, 0.26 of its memory: 1409 MB against 5401 MB). Scaled by the
slowest state seen (run 2's direct path, 210.3 s, against run 6's 133.5 s), 28.4 s would be 45 s.
Issue 15's 10^5-sphere target (one alpha, <= 300 s, <= 16 GB) is met in every run: in run 6, 60.6 s in
all (15.5 s assembly, 44.2 s solve, 17 CG iterations), 4.4 GB (run 2: 171.5 s, 5.4 GB). The direct
path pays its factorisation (fill 76 x at 29 660 spheres, benchmarks/packing_moduli.txt) and finds
the zero-energy modes; multigrid factorises nothing and finds none.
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
import packing_moduli as common  # noqa: E402 (the packings, child processes and load accounting of that benchmark)
import record  # noqa: E402

ROOT = HERE.parent
OUTPUT = HERE / "solvers.txt"
SIZES = (1000, 3430, 10000, 29660, 100000)
DIRECT_UP_TO = 29660
ALPHAS = (0.5, 0.8, 1.0)
ONE_ALPHA = 1.0
SOLVERS = ("direct", "multigrid")


def child(solver, n, alphas):
    """One size with one solver: the tensor at ``alphas``; prints one JSON result."""
    import numpy as np

    from derivations import packing
    from derivations.packing import read_configuration
    from derivations.packing_moduli import PeriodicCell

    clock = {}

    def timed(name, function):
        wall, cpu, machine = time.perf_counter(), time.process_time(), common.cpu_busy()
        out = function()
        clock[name] = (time.perf_counter() - wall, time.process_time() - cpu, common.others_since(machine, cpu))
        return out

    def load():
        path = common.configuration_path(n)
        spec = (packing.specimen(common.STORED[n], common.GROWTH) if path is None
                else packing.Specimen(read_configuration(path), common.GROWTH))
        return packing.specimen_packing(spec)

    atoms = timed("load", load)
    cell = timed("assembly", lambda: PeriodicCell(atoms, rotation="free", solver=solver))
    iterations = []
    if solver == "direct":
        C = timed("tensor", lambda: cell.tensors(list(alphas)))
        detail = {"krylov_dimension": cell.diagnostics[float(alphas[-1])].krylov_dimension,
                  "modes": cell.mechanisms(1.0).count}
    else:
        C = []
        for alpha in alphas:
            C.append(timed(f"alpha {alpha:g}", lambda: cell.tensor(alpha)))
            iterations.append(cell.diagnostics[float(alpha)].iterations)
        C = np.array(C)
        detail = {"iterations": iterations}
    cell.free_memory()
    common._emit({"n": n, "solver": solver, "spheres": len(cell.network.packing), "contacts": len(cell.network),
                  "free_dofs": cell.free_dofs, "alphas": list(alphas), "clock": clock, "peak_mb": common._peak_mb(),
                  "C": C.tolist(), **detail})


def run(solver, n, alphas, log):
    log(f"{solver}, {n} spheres, alphas {', '.join(map(str, alphas))} ...")
    out = common.run_child([str(Path(__file__).resolve()), "--child", solver, str(n), *map(str, alphas)], log)
    r = out["result"]
    seconds = sum(v[0] for k, v in r["clock"].items() if k != "load")
    log(f"  {seconds:.1f} s after the load, peak {out['peak_mb']:.0f} MB")
    return out


def table(results, one_alpha, lines, args, started, finished):
    """The table's text and its figures (the JSON record's)."""
    import numpy as np

    figures = {"clock": "each clock entry: [wall seconds, CPU seconds, others' share of the cores]",
               "alphas": list(ALPHAS), "one_alpha": ONE_ALPHA, "cores": os.cpu_count(), "direct_up_to": args.direct_up_to,
               "packings": args.packings, "runs": [], "sizes": [], "one_alpha_runs": [], "target": None}
    for (n, solver), run in results.items():
        figures["runs"].append({"n": n, "solver": solver, **common.run_figures(run)})

    out = [f"$ {shlex.join(['python', 'benchmarks/solvers.py', *args.argv])}",
           f"started {started:%Y-%m-%d %H:%M:%S}, finished {finished:%Y-%m-%d %H:%M:%S}; {os.cpu_count()} cores; "
           f"git {args.revision}", "", "Packings (periodic, seed 1, grown by g = 0.02):", *lines, "",
           f"Full 6x6 tensor at alpha = {', '.join(map(str, ALPHAS))}, rotation free, one fresh process per run; wall seconds",
           "spheres  free dofs | direct: assembly tensor  total  peak MB | multigrid: assembly per alpha        total "
           " peak MB  CG iterations | rel diff | others' share (direct, multigrid)",
           "-" * 160]
    for n in args.sizes:
        d, m = results.get((n, "direct")), results.get((n, "multigrid"))
        r = (m or d)["result"]
        size = {"n": n, "free_dofs": r["free_dofs"]}
        row = f"{n:7d} {r['free_dofs']:10d} |"
        if d:
            c = d["result"]["clock"]
            row += (f"         {c['assembly'][0]:7.1f} {c['tensor'][0]:7.1f} {c['assembly'][0] + c['tensor'][0]:6.1f} "
                    f"{d['peak_mb']:8.0f} |")
            size["direct"] = {"assembly_seconds": c["assembly"][0], "tensor_seconds": c["tensor"][0],
                              "total_seconds": c["assembly"][0] + c["tensor"][0], "peak_mb": d["peak_mb"]}
        else:
            row += f"         {'not run (--direct-up-to ' + str(args.direct_up_to) + ')':>38} |"
        if m:
            c = m["result"]["clock"]
            per = [c[f"alpha {a:g}"][0] for a in ALPHAS]
            row += (f"            {c['assembly'][0]:7.1f} {' '.join(f'{p:5.1f}' for p in per):17s} "
                    f"{c['assembly'][0] + sum(per):6.1f} {m['peak_mb']:8.0f}  {' '.join(map(str, m['result']['iterations'])):13s} |")
            size["multigrid"] = {"assembly_seconds": c["assembly"][0], "per_alpha_seconds": per,
                                 "total_seconds": c["assembly"][0] + sum(per), "peak_mb": m["peak_mb"],
                                 "iterations": m["result"]["iterations"]}
        if d and m:
            Cd, Cm = np.array(d["result"]["C"]), np.array(m["result"]["C"])
            diff = max(float(np.abs(Cm[a] - Cd[a]).max() / np.abs(Cd[a]).max()) for a in range(len(ALPHAS)))
            row += f"  {diff:.1e} |"
            size["relative_difference"] = diff
        else:
            row += "      --- |"
        share = lambda x: f"{x['result']['clock'].get('tensor', x['result']['clock'].get('alpha 1', (0, 0, float('nan'))))[2]:.0%}" if x else "-"
        row += f" {share(d)}, {share(m)}"
        shares = lambda x: x["result"]["clock"].get("tensor", x["result"]["clock"].get("alpha 1", (0, 0, float("nan"))))[2]
        size["others_share"] = {"direct": shares(d) if d else None, "multigrid": shares(m) if m else None}
        figures["sizes"].append(size)
        out.append(row)
    out += ["", "Columns: direct = PeriodicCell.tensors (mode probe + one factorisation of K(1) + one Krylov space for "
            "the three alphas); multigrid = PeriodicCell(solver=multigrid).tensor per alpha, the six loads at once (its seconds include the "
            "aggregation at the first alpha, its reuse at the others); peak = the child process's ru_maxrss; rel diff = max |C_multigrid - C_direct| / max "
            "|C_direct| over the three alphas; others' share = of the 2 cores, by other processes, while the tensor "
            "(direct) or the alpha = 1 solve (multigrid) was timed.", ""]
    out.append(f"One alpha ({ONE_ALPHA:g}), multigrid, rotation free (issue 15: 10^5 spheres in <= 300 s and 16 GB):")
    for n, m in sorted(one_alpha.items()):
        c = m["result"]["clock"]
        total = c["load"][0] + c["assembly"][0] + c[f"alpha {ONE_ALPHA:g}"][0]
        figures["one_alpha_runs"].append({"n": n, "total_seconds": total, **common.run_figures(m)})
        out.append(f"  {n:7d} spheres, {m['result']['free_dofs']} free dofs: load {c['load'][0]:.1f} s, assembly "
                   f"{c['assembly'][0]:.1f} s, solve {c[f'alpha {ONE_ALPHA:g}'][0]:.1f} s "
                   f"({m['result']['iterations'][0]} CG iterations); total {total:.1f} s; peak {m['peak_mb']:.0f} MB; "
                   f"others {c[f'alpha {ONE_ALPHA:g}'][2]:.0%} of the cores")
    target = results.get((common.TARGET_SPHERES, "multigrid"))
    if target:
        c = target["result"]["clock"]
        total = c["assembly"][0] + sum(c[f"alpha {a:g}"][0] for a in ALPHAS)
        verdict = "MET" if total <= common.TARGET_SECONDS else "NOT MET"
        figures["target"] = {"spheres": common.TARGET_SPHERES, "seconds_allowed": common.TARGET_SECONDS,
                             "met": total <= common.TARGET_SECONDS, "multigrid_seconds": total,
                             "load_seconds": c["load"][0]}
        out += ["", f"Issue 14's target (29 660 spheres, 3 alphas, rotation free, <= {common.TARGET_SECONDS:.0f} s), "
                f"multigrid: {verdict} ({total:.1f} s, plus {c['load'][0]:.1f} s to read and grow the packing)"]
    return "\n".join(out) + "\n", figures


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES), metavar="N",
                        help=f"sphere counts, 100 to 100000 (default: {' '.join(map(str, SIZES))})")
    parser.add_argument("--direct-up-to", type=int, default=DIRECT_UP_TO, metavar="N",
                        help=f"run the direct solver up to this many spheres (default {DIRECT_UP_TO})")
    parser.add_argument("--wait-idle", type=float, default=0.0, metavar="SECONDS",
                        help="wait, at most this long over the run, for idle cores before each measurement (default: 0)")
    parser.add_argument("--output", type=Path, default=OUTPUT, help="the table's file (default: benchmarks/solvers.txt)")
    parser.add_argument("--replace", action="store_true", help="overwrite the output file if it exists")
    parser.add_argument("--child", nargs="+", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        return args
    bad = [n for n in args.sizes if not 100 <= n <= 100000]
    if bad:
        parser.error(f"--sizes {' '.join(map(str, bad))}: each size must be a sphere count from 100 to 100000")
    common.check_run_options(parser, args)
    return args


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parse(argv)
    if args.child:
        solver, n, *alphas = args.child
        if solver not in SOLVERS:
            raise SystemExit(f"--child {solver}: allowed are {', '.join(SOLVERS)}")
        child(solver, int(n), [float(a) for a in alphas])
        return 0
    args.argv = argv
    started = record.start()
    args.revision = started.revision
    log = common.stderr_log

    budget = common.Budget(args.wait_idle)
    args.packings = []
    lines = common.ensure_packings(args.sizes, log, args.packings)
    results, one_alpha = {}, {}
    for n in args.sizes:
        for solver in SOLVERS:
            if solver == "direct" and n > args.direct_up_to:
                continue
            budget.wait(log)
            results[(n, solver)] = run(solver, n, ALPHAS, log)
        budget.wait(log)
        one_alpha[n] = run("multigrid", n, (ONE_ALPHA,), log)
    text, figures = table(results, one_alpha, lines, args, started.time, datetime.datetime.now())
    common.publish(text, args.output, args.replace, figures=figures, started=started,
                   command=common.command("solvers.py", argv))
    return 0


if __name__ == "__main__":
    sys.exit(main())
