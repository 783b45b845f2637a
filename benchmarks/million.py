"""Cost growth to a million spheres (issue 24): the full 6x6 tensor at one alpha, direct and multigrid side by side.

    .venv/bin/python benchmarks/million.py                                   # 10^3 ... 8 x 10^5 spheres
    .venv/bin/python benchmarks/million.py --sizes 1000 3430 --direct-up-to 3430 --replace

Each (size, solver) is one fresh process (peak memory = its ru_maxrss, read by
``os.wait4``): read the periodic packing (grown by g = 0.02, rattlers out),
then

- ``direct``: ``PeriodicCell(solver="direct").tensor(1.0)`` (PARDISO, the mode
  probe, one factorisation; refused by ``solve.budget`` where it cannot fit);
- ``multigrid``: ``solve.bulk.bulk_tensor(network, 1.0)`` (K assembled as 6 x 6
  blocks, the hierarchy aggregated on the spheres' contacts, block CG of the
  six strains on MKL products);
- ``multigrid-old``: ``PeriodicCell(solver="multigrid").tensor(1.0)`` (the
  path before this issue: A and B, six Problems, pyamg's setup), at 10^5;
- ``petsc-2`` and ``petsc-2-plain``: ``bulk_tensor(network, 1.0, solver="petsc")``,
  the same K and loads solved by PETSc's CG and GAMG on 2 MPI ranks (smoothed
  aggregation, PETSc's default, and plain aggregation), at 10^5; the plain one
  at 8 x 10^5 too (the smoothed one's levels would not fit: ``solve.budget``).

Packings: 1000 and 10 000 spheres are made by spheropack (seed 1,
``benchmarks/.packings``, gitignored), 3430 and 100 000 are stored in the
package, and 27 440 and 800 000 are the 2 x 2 x 2 tilings
(``spheres.Packing.repeat(2)``) of those two: tiling 10^5 costs 1 s and no file,
against some 3313 s x 10 (n log n) of jamming for a fresh 10^6.

Written: ``benchmarks/million.txt`` (the table, the fitted exponents), the JSON
record beside it (``million.json``, ``record.py``: commit, machine, load averages,
versions, every figure) and the log-log figure ``million.png``; an existing table or
record is not overwritten unless ``--replace`` (the three go to ``million.new.*``).
Timings are printed, never asserted.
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
import packing_moduli as common  # noqa: E402 (packings, child processes, load accounting)
import record  # noqa: E402

ROOT = HERE.parent
OUTPUT = HERE / "million.txt"
SIZES = (1000, 3430, 10000, 27440, 100000, 800000)
TILED = {27440: 3430, 800000: 100000}
DIRECT_UP_TO = 10000
ALPHA = 1.0
RUNS = ("direct", "multigrid")
PETSC_RANKS = 2
# PETSc's CG + GAMG on the lean path's K (bulk_tensor(solver="petsc")): its default smoothed aggregation, and plain
# aggregation (-pc_gamg_agg_nsmooths 0), whose levels take half the memory (what lets 8 x 10^5 spheres fit here)
PETSC_RUNS = {"petsc-2": (), "petsc-2-plain": ("-pc_gamg_agg_nsmooths", "0")}


def load(n):
    """The periodic packing of n spheres (a stored or made one, or the 2 x 2 x 2 tiling of one), grown by g."""
    from derivations import packing
    from derivations.packing import read_configuration

    base = TILED.get(n, n)
    path = common.configuration_path(base)
    spec = (packing.specimen(common.STORED[base], common.GROWTH) if path is None
            else packing.Specimen(read_configuration(path), common.GROWTH))
    p = packing.specimen_packing(spec)
    return p.repeat(2) if n in TILED else p


def moduli(C):
    """Isotropic projection of a Voigt stiffness: kappa, G, nu (``packing_moduli.report.isotropic_projection``)."""
    from derivations.packing_moduli.report import isotropic_projection

    return dict(zip(("kappa", "G", "nu"), isotropic_projection(C)))


def child(what, n):
    import numpy as np

    from derivations import contacts, laws

    clock, marks = {}, [time.perf_counter()]

    def lap(name):
        now = time.perf_counter()
        clock[name] = now - marks[0]
        marks[0] = now

    loadavg = [os.getloadavg()]
    p = load(n)
    lap("load")
    result = {"what": what, "n": n, "spheres_read": len(p)}
    if what == "multigrid" or what in PETSC_RUNS:
        from derivations.solve.bulk import bulk_tensor

        net = contacts.without_rattlers(laws.apply(laws.linear(K_n=1.0, K_t=1.0), contacts.network(p))).network
        lap("network")
        if what == "multigrid":
            t = bulk_tensor(net, ALPHA)
        else:
            t = bulk_tensor(net, ALPHA, solver="petsc", ranks=PETSC_RANKS, log_view=True,
                            petsc_options=PETSC_RUNS[what])
            result.update(ranks=t.ranks, log_events=log_events(t.log), petsc_options=list(PETSC_RUNS[what]))
        clock.update(t.seconds)
        result.update(C=t.voigt.tolist(), iterations=t.iterations, residual=t.residual, free_dofs=t.free_dofs,
                      contacts=t.contacts, spheres=t.spheres, levels=t.levels, estimate_bytes=t.estimate.bytes,
                      estimate_seconds=t.estimate.seconds)
    else:
        from derivations.packing_moduli import PeriodicCell
        from derivations.solve import budget

        cell = None
        try:
            cell = PeriodicCell(p, rotation="free", solver="multigrid" if what == "multigrid-old" else "direct")
            lap("network and assembly")
            C = cell.tensor(ALPHA)
            lap("solve")
            d = cell.diagnostics[ALPHA]
            result.update(C=np.asarray(C).tolist(), iterations=d.iterations, residual=d.residual,
                          free_dofs=cell.free_dofs, contacts=len(cell.network), spheres=len(cell.network.packing),
                          estimate_bytes=cell.solver.estimate.bytes, estimate_seconds=cell.solver.estimate.seconds)
        except ValueError as error:
            if "MemAvailable" not in str(error):
                raise
            result.update(refused=str(error), available=budget.available_memory())
        finally:
            if cell is not None:
                cell.free_memory()
    loadavg.append(os.getloadavg())
    result.update(clock=clock, total=sum(v for k, v in clock.items() if k != "load"), loadavg=loadavg)
    if "C" in result:
        result["moduli"] = moduli(result["C"])
    common._emit(result)


LOGGED = ("PCSetUp", "KSPSolve", "PCApply", "MatMult", "VecScatterEnd", "MatPtAPNumeric", "MatPtAPSymbolic")


def log_events(text):
    """From PETSc's -log_view: per event of ``LOGGED`` its count, max time over the ranks, max/min ratio and % of
    the total; and the run's time (max over the ranks), MPI messages and their bytes (the log's total over all
    ranks) and reductions (per rank)."""
    import re

    out = {}
    for line in text.splitlines():
        m = re.match(r"^(\S+)\s+(\d+) +([\d.]+) (\d\.\d+e[+-]\d+) +([\d.]+) .* (\d+) +\d+ +\d+ +\d+ +\d+ +\d+ +\d+ +"
                     r"\d+ +\d+ +\d+ +\d+$", line)
        if m and m.group(1) in LOGGED and m.group(1) not in out:
            out[m.group(1)] = {"count": int(m.group(2)), "seconds": float(m.group(4)), "ratio": float(m.group(5)),
                               "percent_of_total": int(m.group(6))}
        for key, name in (("Time (sec):", "total_seconds"), ("MPI Msg Count:", "messages"),
                          ("MPI Msg Len (bytes):", "message_bytes"), ("MPI Reductions:", "reductions")):
            if line.startswith(key) and name not in out:
                values = line[len(key):].split()
                out[name] = float(values[-1] if name in ("messages", "message_bytes") else values[0])
    return out


def fit(xs, ys):
    import numpy as np

    if len(xs) < 2:
        return float("nan")
    return float(np.polyfit(np.log(xs), np.log(ys), 1)[0])


def figure(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for what, marker in (("direct", "s"), ("multigrid", "o"), ("multigrid-old", "^")):
        got = [r for r in rows if r["what"] == what and "C" in r]
        if not got:
            continue
        x = [r["free_dofs"] for r in got]
        a.loglog(x, [r["total"] for r in got], marker=marker, label=what)
        b.loglog(x, [r["peak_mb"] / 1024 for r in got], marker=marker, label=what)
    for ax, label in ((a, "wall seconds (tensor at one alpha, after the load)"), (b, "peak memory, GB")):
        ax.set_xlabel("free dofs")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    a.axhline(600, color="grey", ls=":")
    b.axhline(16, color="grey", ls=":")
    fig.suptitle("Full 6x6 tensor of periodic random packings, rotation free, alpha = 1 (2 cores)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES), metavar="N")
    parser.add_argument("--direct-up-to", type=int, default=DIRECT_UP_TO, metavar="N")
    parser.add_argument("--old-at", type=int, nargs="*", default=[100000], metavar="N",
                        help="sizes at which the old multigrid path (PeriodicCell) runs too (default 100000)")
    parser.add_argument("--try-direct-at", type=int, nargs="*", default=[100000], metavar="N",
                        help="sizes past --direct-up-to at which the direct solver is tried (the budget refuses it)")
    parser.add_argument("--petsc-at", type=int, nargs="*", default=[100000], metavar="N",
                        help="sizes at which PETSc's GAMG (2 ranks) solves the same K, smoothed and plain (default 100000)")
    parser.add_argument("--petsc-plain-at", type=int, nargs="*", default=[800000], metavar="N",
                        help="sizes at which only PETSc's plain aggregation runs (default 800000: the smoothed one does "
                             "not fit)")
    parser.add_argument("--output", type=Path, default=OUTPUT)
    parser.add_argument("--replace", action="store_true")
    parser.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        child(args.child[0], int(args.child[1]))
        return 0
    import numpy as np

    log = common.stderr_log
    started = record.start()
    packings = []
    lines = common.ensure_packings(sorted({TILED.get(n, n) for n in args.sizes}), log, packings)
    rows = []
    for n in args.sizes:
        runs = ["multigrid"]
        if n <= args.direct_up_to or n in args.try_direct_at:
            runs.insert(0, "direct")
        if n in args.old_at:
            runs.append("multigrid-old")
        if n in args.petsc_at:
            runs += list(PETSC_RUNS)
        elif n in args.petsc_plain_at:
            runs.append("petsc-2-plain")
        for what in runs:
            log(f"{what}, {n} spheres (load {common.load_text()}) ...")
            run = common.run_child([str(Path(__file__).resolve()), "--child", what, str(n)], log)
            r = dict(run["result"], peak_mb=run["peak_mb"], others=run["others"], wall=run["wall"], cpu=run["cpu"])
            rows.append(r)
            log(f"  {r.get('total', 0):.1f} s, peak {r['peak_mb']:.0f} MB" + (" (refused)" if "refused" in r else ""))
    finished = datetime.datetime.now()
    info = record.machine()
    ref = {r["n"]: r for r in rows if r["what"] == "direct" and "C" in r}
    ours = {r["n"]: r for r in rows if r["what"] == "multigrid" and "C" in r}
    out = [f"$ {shlex.join(['python', 'benchmarks/million.py', *argv])}",
           f"started {started.time:%Y-%m-%d %H:%M:%S}, finished {finished:%Y-%m-%d %H:%M:%S}; git {started.revision}; "
           f"{info['cores']} cores ({info['cpu']}), {info['memory_bytes'] / 2**30:.1f} GiB", "", "Packings:", *lines,
           "  n = 27440 and 800000: the 2 x 2 x 2 tilings of the 3430 and 100 000 ones (Packing.repeat(2))", "",
           f"Full 6x6 tensor at alpha = {ALPHA:g}, rotation free, one fresh process per run; wall seconds after the load;"
           " load averages (1 min) before and after each run",
           " spheres  free dofs  contacts | solver        load  assembly  setup  solve  total | peak MB  estimate MB"
           " | CG its | kappa     G         nu      | rel diff to direct | CPU s (child) | load avg",
           "-" * 170]
    for r in rows:
        la = "/".join(f"{x[0]:.1f}" for x in r["loadavg"])
        if "refused" in r:
            out.append(f" {r['n']:7d}  {'':>9}  {'':>8} | {r['what']:12s}  refused by solve.budget: {r['refused'][:150]}"
                       f"... | {la}")
            continue
        c = r["clock"]
        assembly = c.get("assembly", c.get("network and assembly", 0)) + c.get("network", 0)
        setup = c.get("setup", float("nan"))
        solve = c.get("solve", 0) + c.get("stress", 0)
        r.update(assembly_seconds=assembly, setup_seconds=setup, solve_seconds=solve, relative_difference_to_direct=None)
        diff = "---"
        against = ("direct", ref) if r["n"] in ref and r["what"] != "direct" else \
            ("multigrid", ours) if r["n"] in ours and r["what"] not in ("direct", "multigrid") else None
        if against:  # the direct solve where there is one, else ours
            D = np.array(against[1][r["n"]]["C"])
            r[f"relative_difference_to_{against[0]}"] = float(np.abs(np.array(r["C"]) - D).max() / np.abs(D).max())
            diff = f"{r[f'relative_difference_to_{against[0]}']:.1e}" + (" (to mg)" if against[0] == "multigrid" else "")
        m = r["moduli"]
        out.append(f" {r['n']:7d} {r['free_dofs']:10d} {r['contacts']:9d} | {r['what']:12s} {c['load']:5.1f} "
                   f"{assembly:8.1f} {setup:6.1f} {solve:6.1f} {r['total']:6.1f} | {r['peak_mb']:7.0f} "
                   f"{r['estimate_bytes'] / 2**20:11.0f} | {str(r['iterations']):6s} | {m['kappa']:.5f}  {m['G']:.5f}  "
                   f"{m['nu']:.4f} | {diff:>18} | {r['cpu']:13.1f} | {la}")
    exponents = {}
    for what in ("direct", "multigrid"):
        got = [r for r in rows if r["what"] == what and "C" in r]
        exponents[what] = {"seconds": fit([r["free_dofs"] for r in got], [r["total"] for r in got]),
                           "peak": fit([r["free_dofs"] for r in got], [r["peak_mb"] for r in got]),
                           "sizes": [r["n"] for r in got]}
        big = [r for r in got if r["n"] >= 10000]
        exponents[what]["seconds from 10^4"] = fit([r["free_dofs"] for r in big], [r["total"] for r in big])
    out += ["", "Fitted exponents (log time and log peak memory against log free dofs, least squares):"]
    for what, e in exponents.items():
        out.append(f"  {what:10s}: time ~ dofs^{e['seconds']:.2f} (from 10^4 spheres: ^{e['seconds from 10^4']:.2f}), "
                   f"peak memory ~ dofs^{e['peak']:.2f}, over {e['sizes']}")
    petsc = [r for r in rows if r["what"] in PETSC_RUNS and "ranks" in r]
    if petsc:
        out += ["", f"PETSc (CG + GAMG, {PETSC_RANKS} ranks under mpirun, one core each; the same K and loads, "
                "written once and mapped by the ranks): per rank its setup and setup + solves (wall s) and peak memory "
                "(the table's peak MB is the driving process's); from -log_view the largest time over the ranks of "
                "each stage and its share of the run, the max/min ratio over the ranks, and the messages"]
        for r in petsc:
            e = r["log_events"]
            ranks = "; ".join(f"rank {k}: rows {q['rows'][0]}-{q['rows'][1]}, setup {q['setup']:.1f} s, setup + "
                              f"solves {q['setup_and_solves']:.1f} s, peak {q['peak_bytes'] / 2**20:.0f} MB"
                              for k, q in enumerate(r["ranks"]))
            stages = ", ".join(f"{name} {e[name]['seconds']:.1f} s ({e[name]['percent_of_total']} %, ratio "
                               f"{e[name]['ratio']:.1f})" for name in LOGGED if name in e)
            out += [f"  {r['n']} spheres, {r['what']} (options: {' '.join(r['petsc_options']) or 'none'}): {ranks}",
                    f"    {stages}; {e.get('messages', 0):.0f} MPI messages and {e.get('message_bytes', 0) / 2**20:.0f} MB "
                    f"between the ranks in all, {e.get('reductions', 0):.0f} reductions per rank"]
    text = "\n".join(out) + "\n"
    figures = {"alpha": ALPHA, "packings": packings, "tiled": TILED, "rows": rows, "exponents": exponents}
    target = common.publish(text, args.output, args.replace, figures=figures, started=started,
                            command=common.command("million.py", argv))
    figure(rows, target.with_suffix(".png"))
    log(f"written {target.with_suffix('.png').name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
