"""Benchmark of the full stiffness tensor of periodic random packings (issue 14): 29 660 spheres, 3 alphas, <= 60 s?

    .venv/bin/python benchmarks/packing_moduli.py                       # n = 1000, 3430, 10 000, 29 660 + reference
    .venv/bin/python benchmarks/packing_moduli.py --sizes 1000 3430 --skip-reference
    .venv/bin/python benchmarks/packing_moduli.py --repeat 3 --wait-idle 1200 --replace

Measured on the project's 2-core machine (AMD EPYC, AVX2), 2026-12-17, git
4bce67d, other processes using <= 1 % of the cores during every timing (the
run of benchmarks/packing_moduli.txt; wall seconds; rotation free, alpha =
0.5, 0.8, 1.0):

    spheres  kept  free dofs  assembly  probe+factor  solves  tensor  peak memory
       1000   996      5 973       0.2           0.2     1.2     1.6       295 MB
       3430  3423     20 535       0.8           1.5     3.2     5.5       724 MB
      10000  9965     59 787       2.7           9.6    13.1    25.3     2 036 MB
      29660 29573    177 435       9.1          66.6    41.5   117.2     6 419 MB

and the reference, re-measured in the same run: box-29660-s1, one uniaxial
load, 11 alphas, 33.0 s (assembly 2.7, modes 15.0, sweep 15.0), peak 2 967 MB
(the issue's 49-75 s are random_sweep.py's own record of 2026-12-13; an
earlier run of this benchmark, others using 26 % of the cores, gave 41.4 s).

THE TARGET IS NOT MET BY THE DIRECT SOLVER: 117 s for 29 660 spheres, twice the 60 s allowed
(the multigrid solver: 41.0, 91.3 and 79.1 s in three runs on 2026-12-23, benchmarks/solvers.py)
(a second quiet run: 123.2 s = 7.7 + 71.6 + 43.9; an earlier run with others
using 43 % of the cores: 169.6 s). Run-to-run spread on a quiet machine is
about 20 % (10 000 spheres: 19.7 s and 25.3 s).

Where the time goes: one factorisation of the periodic stiffness. PARDISO's
factor of K(1) at 29 660 spheres has 335 M non-zeros (76 x K's upper
triangle) and costs 2 366 GFLOP (62 s for a fresh analysis + factorisation,
about 38 GFLOP/s on the two cores); the SAME network with its 5 380
cell-crossing contacts cut has 155 M non-zeros and 464 GFLOP (12 s), and the
reference box specimen 154 M and 459 GFLOP (13 s). The wrap-around alone
makes the factorisation 5.1-5.3 x dearer at every size from 1000 to 29 660:
a periodic 3-D network has no small separator (nested dissection must cut
each periodic direction twice, so the top separators have twice a box's
area and their dense fronts cost several times more). Its flops grow as n^2
(246 -> 2 366 GFLOP for 3 x the spheres). That factorisation is the "probe"
column (the mode probe factorises K(1), finds no mode, and the factor is
kept: "factor" is 0). The Krylov solves (41.5 s) are 17 block solves of 12
columns on that 2.8 GB factor (space dimension 187 at every size) plus the
dense projections in Python on one BLAS thread (profiled at 10 000: 3.8 of
9.7 s in PARDISO, 2.9 s in krylov_sweep's own dense algebra, 1.0 s
re-stacking the basis, 0.6 s in the 18 solution_from calls). So no change to
the solves can reach 60 s while the one factorisation takes ~62 s.

Krylov against one factorisation per alpha (the same child, after the
timings): 29 660 spheres 41.5 s against 210.2 s (64.1, 73.9, 72.2 s per
alpha), largest relative difference 2.2e-15; the direct path is the faster
below about 3430 spheres (1000: 0.4 s against 1.2 s; 3430: 3.0 s against
3.2 s), where three small factorisations cost less than a 187-column space.

Memory: 6.4 GB at 29 660 (x 3.2 for x 3 spheres from 10 000): PARDISO's 2.8
GB for the factor, 1.6 GB of sparse matrices (each of the six strain
problems keeps its own copies of the free blocks A_ff, B_ff of the one
assembly), the Krylov basis with its A and B images (3 x 177 435 x 187
doubles, 0.8 GB). A child's imports alone take 122 MB.

Making the packings (CPU seconds of ``packing.generate``, seed 1, periodic):
1000 spheres 12 s, 10 000 spheres 137 s, 29 660 spheres 500 s (the scratch
file's own run; the benchmark remakes it when /work/scratch lacks it).

What is measured. Each packing is periodic, jammed by
``packing.generate(n, container="periodic", seed=1)`` and grown by the book's
protocol, ``packing.Specimen(config, 0.02)`` -> ``packing.to_atoms`` (the
mechanical network, rattlers removed) -> ``packing_moduli.as_packing``; n =
3430 is the stored ``periodic-3430-s1``. The full 6 x 6 tensor is computed at
alpha = 0.5, 0.8, 1.0, rotation free, each size in a FRESH process, so its peak
memory (the child's ru_maxrss, read by ``os.wait4``; the driver imports
neither numpy nor the package, so it adds nothing) is that size's alone. The
wall time is split into: reading and growing the packing ("load", not part of
the target), ``PeriodicCell(...)`` (rattlers pruned, contacts, assembly, six
strain loads: "assembly"), ``cell.mechanisms(1.0)`` (the zero-energy-mode
probe, whose PARDISO analysis and factorisation of K(1) is kept when no mode is
found: "probe"), ``regime(1.0).factorise(1.0)`` (a no-op then, else the
factorisation: "factor"), and ``cell.tensors([0.5, 0.8, 1.0])`` (the Krylov
sweep of the six loads from that one factorisation: "solves"); "tensor" is
the sum of the last four, what ``stiffness_tensors`` costs. In the same child,
after the timings and after the peak memory has been read, the direct path
(``cell.tensor(alpha)`` for 0.5, 0.8, 1.0 in turn: one numerical factorisation
per alpha on the kept analysis) is timed and compared with the Krylov tensors
(largest |C_krylov - C_direct| over the largest |C_direct|, over the three
alphas), and a fresh PARDISO analysis + factorisation of K(1) with the
package's settings reports the fill (non-zeros of the factor) and its flops.

The reference of the issue ("one uniaxial load of a 29 660-sphere box specimen
over 11 alphas takes 49-75 s") is re-measured in the same run:
``benchmarks/random_sweep.py --large`` in its own process.

Load: ``os.getloadavg()`` before and after each measurement, and the CPU time
that OTHER processes used during it (/proc/stat's busy time minus the child's
own), as a share of the two cores. ``--wait-idle SECONDS`` waits (at most that
long over the whole run) before each measurement for a 5 s window in which the
others use less than 10 % of the cores.

Packings: ``benchmarks/.packings/periodic-<n>-s1.npz`` (gitignored), made
(seeded, in a child process, CPU time printed) when missing, except the sizes
of ``STORED`` (3430 and 100 000 spheres), read from the package's stored
specimens (``packing.specimen(name, g)``); the 29 660 one is
read from /work/scratch/periodic-29660-s1.npz when that exists, else made too
(about 500 s CPU on this machine: 499.8 s, 2026-12-16). The table is printed
and written to ``benchmarks/packing_moduli.txt``; if that exists it is not
overwritten unless ``--replace``: the table goes to ``packing_moduli.new.txt``
beside it; the JSON record (``record.py``: commit, machine, versions, every
figure of the table) goes beside the table, same stem, under the same rule.
Timings are printed, never asserted (no timed tests).
"""
import argparse
import datetime
import json
import os
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import record  # noqa: E402 (the JSON record beside the table)

ROOT = HERE.parent
CACHE = HERE / ".packings"
SCRATCH = Path("/work/scratch")
OUTPUT = HERE / "packing_moduli.txt"
#: Sizes the package stores (derivations/data/specimens): periodic-3430-s1 of packing.CONFIGURATIONS and
#: periodic-100000-s1 of packing.LARGE_CONFIGURATIONS (a literal here: the driver does not import the package).
STORED = {3430: "periodic-3430-s1", 100000: "periodic-100000-s1"}
SIZES = (1000, 3430, 10000, 29660)
ALPHAS = (0.5, 0.8, 1.0)
GROWTH = 0.02
SEED = 1
TARGET_SPHERES, TARGET_SECONDS = 29660, 60.0
MARK = "@@RESULT "
IDLE_SHARE = 0.10  # others' CPU share of the cores below which a window counts as idle


# ------------------------------------------------------------------------------------------------ children
def _emit(result):
    print(MARK + json.dumps(result), flush=True)


def _peak_mb():
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def configuration_path(n):
    """Where the periodic configuration of n spheres (seed 1) is read from, or None for a stored one."""
    if n in STORED:
        return None
    cached = CACHE / f"periodic-{n}-s{SEED}.npz"
    scratch = SCRATCH / cached.name
    if not cached.exists() and scratch.exists():
        return scratch
    return cached


def child_generate(n):
    """Jam n spheres in the periodic cube (seed 1) and save the configuration in the cache folder."""
    from derivations import packing

    cpu, wall = time.process_time(), time.perf_counter()
    config = packing.check_no_overlap(packing.generate(n, container="periodic", seed=SEED))
    path = packing.save_configuration(config, directory=CACHE)
    _emit({"n": n, "path": str(path), "phi": config.packing_fraction, "cpu": time.process_time() - cpu,
           "wall": time.perf_counter() - wall})


def child_baseline():
    """The peak memory of the child's imports alone (python, numpy, scipy, ase, the package, pypardiso)."""
    import importlib

    for module in ("pypardiso", "derivations.packing", "derivations.packing_moduli"):
        importlib.import_module(module)
    _emit({"peak_mb": _peak_mb()})


def child_size(n):
    """Time the full tensor of the periodic packing of n spheres at ALPHAS, rotation free; print one JSON result."""
    import numpy as np

    from derivations import packing
    from derivations.packing import read_configuration
    from derivations.packing_moduli import PeriodicCell

    clock = {}

    def timed(name, function):
        wall, cpu, machine = time.perf_counter(), time.process_time(), cpu_busy()
        out = function()
        clock[name] = (time.perf_counter() - wall, time.process_time() - cpu, others_since(machine, cpu))
        return out

    def load():
        path = configuration_path(n)
        spec = (packing.specimen(STORED[n], GROWTH) if path is None
                else packing.Specimen(read_configuration(path), GROWTH))
        return packing.specimen_packing(spec), spec.config.name

    (atoms, name) = timed("load", load)
    machine, cpu = cpu_busy(), time.process_time()
    cell = timed("assembly", lambda: PeriodicCell(atoms, rotation="free"))
    mech = timed("probe", lambda: cell.mechanisms(1.0))
    reg = cell.problems[0].regime(1.0)
    adopted = reg.factorised_at == 1.0
    timed("factor", lambda: reg.factorise(1.0))
    C = timed("solves", lambda: cell.tensors(list(ALPHAS)))
    others_tensor = others_since(machine, cpu)
    peak = _peak_mb()
    krylov_dimension = cell.diagnostics[float(ALPHAS[-1])].krylov_dimension
    asymmetry = max(cell.asymmetry[float(a)] for a in ALPHAS)
    direct, D = [], []
    machine, cpu = cpu_busy(), time.process_time()
    for alpha in ALPHAS:
        wall = time.perf_counter()
        D.append(cell.tensor(alpha))
        direct.append(time.perf_counter() - wall)
    others_direct = others_since(machine, cpu)
    D = np.array(D)
    difference = max(float(np.abs(C[a] - D[a]).max() / np.abs(D[a]).max()) for a in range(len(ALPHAS)))
    peak_direct = _peak_mb()
    kept = len(reg.kept)
    upper_nnz = int(reg.pattern.nnz)
    matrices = _matrices_mb(cell, reg)
    cell.free_memory()
    K = reg.pattern.copy()  # the upper triangle PARDISO factorises (explicit zeros of the shared pattern kept)
    K.data = reg.A_data + 1.0 * reg.B_data
    crossing = _crossing_pairs(cell)
    fill = {"fill": _fill(K), "open": _fill(_open_pattern(K, cell, reg, crossing)), "crossing_contacts": len(crossing)}
    result = {
        "n": n, "name": name, "spheres_config": n, "spheres_specimen": len(atoms), "spheres": len(cell.network.packing),
        "pruned": len(cell.pruned.removed), "contacts": len(cell.network), "free_dofs": cell.free_dofs,
        "kept_dofs": kept, "modes": mech.count, "probe_factor_kept": bool(adopted),
        "krylov_dimension": krylov_dimension, "clock": clock, "peak_mb": peak, "peak_direct_mb": peak_direct,
        "direct": direct, "others_direct": others_direct, "others_tensor": others_tensor, "max_relative_difference": difference, "asymmetry": asymmetry,
        "C11": [float(np.mean(np.diag(C[a])[:3])) for a in range(len(ALPHAS))],
        "C44": [float(np.mean(np.diag(C[a])[3:])) for a in range(len(ALPHAS))],
        "matrix_upper_nnz": upper_nnz, "matrices_mb": matrices, **fill,
    }
    _emit(result)


def _fill(K):
    """A fresh PARDISO analysis + factorisation of the upper triangle K with the package's settings: the fill."""
    import pypardiso

    solver = pypardiso.PyPardisoSolver(mtype=2)
    for i, value in ((1, 1), (2, 3), (10, 8), (11, 0), (13, 0), (18, -1), (19, -1)):
        solver.set_iparm(i, value)
    wall = time.perf_counter()
    solver.factorize(K)
    seconds = time.perf_counter() - wall
    kb = [int(solver.get_iparm(i)) for i in (15, 16, 17)]  # peak symbolic, permanent, numerical factorisation (KB)
    out = {"dofs": K.shape[0], "upper_nnz": int(K.nnz), "factor_nnz": int(solver.get_iparm(18)),
           "mflop": int(solver.get_iparm(19)), "pardiso_peak_mb": max(kb[0], kb[1] + kb[2]) / 1024,
           "seconds": seconds}
    solver.free_memory(everything=True)
    return out


def _matrices_mb(cell, reg):
    """The sparse matrices the cell holds (the assembly's, each problem's free block, the regime's kept block), MB."""
    held = {}
    for p in cell.problems:
        for M in (p.assembly.A, p.assembly.B, p.A_ff, p.B_ff):
            held[id(M)] = M
    for M in (reg.A_kept, reg.B_kept, reg.pattern):
        held[id(M)] = M
    return sum(M.data.nbytes + M.indices.nbytes + M.indptr.nbytes for M in held.values()) / 2**20


def _crossing_pairs(cell):
    """The sphere pairs (i < j) whose contact crosses the periodic cell (branch != x_j - x_i)."""
    import numpy as np

    c = cell.network.contacts
    x = cell.network.packing.positions
    crosses = ~np.all(np.isclose(x[c.j] - x[c.i], c.branch, rtol=0, atol=1e-9), axis=1)
    return {(min(a, b), max(a, b)) for a, b in zip(c.i[crosses].tolist(), c.j[crosses].tolist())}


def _open_pattern(K, cell, reg, crossing):
    """K's pattern with the couplings of the crossing contacts cut: the same network, not periodic.

    Values -1 off the diagonal and (row count + 1) on it: symmetric, strictly
    diagonally dominant, so positive definite; PARDISO's fill depends on the
    pattern alone.
    """
    import numpy as np
    import scipy.sparse as sp

    sphere = reg.free[reg.active[reg.kept]] // 6  # reg.free: the problem's free dofs (global)
    coo = K.tocoo()
    a, b = sphere[coo.row], sphere[coo.col]
    pairs = np.minimum(a, b) * (int(sphere.max()) + 1) + np.maximum(a, b)
    cut = np.isin(pairs, np.array([i * (int(sphere.max()) + 1) + j for i, j in crossing], dtype=pairs.dtype))
    keep = ~cut & (coo.row != coo.col)
    n = K.shape[0]
    off = sp.coo_matrix((-np.ones(keep.sum()), (coo.row[keep], coo.col[keep])), shape=(n, n)).tocsr()
    degree = np.asarray(abs(off + off.T).sum(axis=1)).ravel()
    M = sp.triu(off + sp.diags(degree + 1.0), format="csr")
    M.sort_indices()
    return M


def child_box_fill():
    """The fill of the reference's box specimen (box-29660-s1, z load, rotation free): its free block K(1)."""
    import numpy as np

    from derivations import loading
    from derivations.solve.pardiso import upper

    problem = loading.uniaxial_problems(loading.specimen_of("box-29660-s1", GROWTH), rotation="free")[2]
    A, B = problem.A_ff, problem.B_ff
    if not (np.array_equal(A.indptr, B.indptr) and np.array_equal(A.indices, B.indices)):
        raise RuntimeError("A and B of the box specimen do not share one pattern")
    P = A.copy()
    P.data = np.arange(1, P.nnz + 1, dtype=float)  # the shared pattern, explicit zeros kept (as the solver's Regime)
    K = upper(P)
    source = K.data.astype(np.int64) - 1
    K.data = A.data[source] + B.data[source]
    _emit(_fill(K))


# ------------------------------------------------------------------------------------------------ the driver
def cpu_busy():
    """(busy, total) CPU seconds of the whole machine since boot (/proc/stat), or None where there is no /proc."""
    try:
        fields = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    except OSError:
        return None
    hz = os.sysconf("SC_CLK_TCK")
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)
    return (sum(fields[:8]) - idle) / hz, sum(fields[:8]) / hz


def others_since(machine, own_cpu):
    """The share of the cores other processes used since ``machine = cpu_busy()``, this process using ``own_cpu``
    (``time.process_time()``) then."""
    now = cpu_busy()
    if machine is None or now is None:
        return float("nan")
    return max(0.0, (now[0] - machine[0]) - (time.process_time() - own_cpu)) / max(now[1] - machine[1], 1e-9)


def others_share(seconds=5.0):
    """The share of the cores that other processes use over a short window (this driver sleeps meanwhile)."""
    a = cpu_busy()
    time.sleep(seconds)
    b = cpu_busy()
    if a is None or b is None:
        return float("nan")
    return (b[0] - a[0]) / max(b[1] - a[1], 1e-9)


class Budget:
    """The waiting allowed over the whole run (``--wait-idle``)."""

    def __init__(self, seconds):
        self.left = seconds

    def wait(self, log):
        share = others_share()
        while not share < IDLE_SHARE and self.left > 0:
            log(f"  others use {share:.0%} of the cores (load {load_text()}); waiting ({self.left:.0f} s of waiting left)")
            pause = min(30.0, self.left)
            time.sleep(pause)
            self.left -= pause + 5
            share = others_share()
        return share


def load_text():
    return "/".join(f"{x:.2f}" for x in os.getloadavg())


def run_child(argv, log):
    """Run this file (or another script) in a fresh process; its result, peak memory and the load around it."""
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    before_load, before_cpu = os.getloadavg(), cpu_busy()
    wall = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out:
        process = subprocess.Popen([sys.executable, *argv], cwd=ROOT, env=env, stdout=out, text=True)
        _, status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        text = out.read()
    wall = time.perf_counter() - wall
    after_load, after_cpu = os.getloadavg(), cpu_busy()
    if process.returncode != 0:
        sys.stderr.write(text)
        raise RuntimeError(f"{shlex.join(argv)} failed with exit status {process.returncode}")
    own = usage.ru_utime + usage.ru_stime
    others = float("nan")
    if before_cpu is not None and after_cpu is not None:
        span = max(after_cpu[1] - before_cpu[1], 1e-9)
        others = max(0.0, (after_cpu[0] - before_cpu[0]) - own) / span
    results = [json.loads(line[len(MARK):]) for line in text.splitlines() if line.startswith(MARK)]
    return {"result": results[-1] if results else None, "stdout": text, "peak_mb": usage.ru_maxrss / 1024,
            "cpu": own, "wall": wall, "load_before": before_load, "load_after": after_load, "others": others}


def ensure_packings(sizes, log, figures=None):
    """Make the missing configurations (seeded), each in a child process; the lines to report.

    ``figures``, a list, receives one dict per size: its name, where it was read, and
    for one made in this run its CPU and wall seconds and packing fraction.
    """
    lines = []
    for n in sizes:
        path = configuration_path(n)
        if path is None or path.exists():
            where = "stored in the package" if path is None else str(path.relative_to(ROOT) if path.is_relative_to(ROOT) else path)
            lines.append(f"  n = {n}: {STORED.get(n, path and path.stem)} ({where})")
            if figures is not None:
                figures.append({"n": n, "name": STORED.get(n, path and path.stem), "source": where})
            continue
        log(f"making the periodic configuration of {n} spheres (seed {SEED}) -> {path} ...")
        made = run_child([str(Path(__file__).resolve()), "--child", "generate", str(n)], log)
        r = made["result"]
        lines.append(f"  n = {n}: {path.stem} made in this run: {r['cpu']:.0f} s CPU, {r['wall']:.0f} s wall, "
                     f"phi = {r['phi']:.4f}")
        if figures is not None:
            figures.append({"n": n, "name": path.stem, "source": "made in this run", "cpu_seconds": r["cpu"],
                            "wall_seconds": r["wall"], "phi": r["phi"]})
        log(lines[-1])
    return lines


def run_figures(run):
    """A child's run (``run_child``) as figures: its result, peak memory, CPU and wall seconds, load, others' share
    (its stdout left out)."""
    return {k: v for k, v in run.items() if k != "stdout"}


def reference(log):
    """benchmarks/random_sweep.py --large in a fresh process: the issue's reference."""
    run = run_child([str(HERE / "random_sweep.py"), "--large", "--emit"], log)
    total = None
    for line in run["stdout"].splitlines():
        if line.strip().startswith("total "):
            total = float(line.split()[1])
    run["total"] = total
    run["box_fill"] = run_child([str(Path(__file__).resolve()), "--child", "box-fill"], log)["result"]
    return run


def occupancy(run):
    """The load around one measurement, and a warning when others shared the cores (while the tensor was timed)."""
    b, a = run["load_before"], run["load_after"]
    r = run["result"] or {}
    share = r.get("others_tensor", run["others"])
    busy = "" if share < IDLE_SHARE else "  BUSY: others used the cores"
    during = f"others {share:.0%} during the tensor, {run['others']:.0%} over the process" if "others_tensor" in r else \
        f"others {run['others']:.0%}"
    return f"load {b[0]:.2f}->{a[0]:.2f}, {during}{busy}"


def fill_text(f):
    return (f"{f['dofs']} dofs, K upper nnz {f['upper_nnz']}, factor nnz {f['factor_nnz']} "
            f"({f['factor_nnz'] / f['upper_nnz']:.0f} x), {f['mflop'] / 1e3:.0f} GFLOP, PARDISO peak "
            f"{f['pardiso_peak_mb']:.0f} MB, analysis + factorisation {f['seconds']:.1f} s")


def fmt(x, digits=1):
    return f"{x:.{digits}f}"


def table(runs, reference_runs, packing_lines, baseline, args, started, finished):
    """The table's text and its figures (the JSON record's)."""
    figures = {"clock": "each clock entry: [wall seconds, CPU seconds, others' share of the cores]",
               "alphas": list(ALPHAS), "growth": GROWTH, "cores": os.cpu_count(), "packings": args.packings,
               "baseline_peak_mb": baseline, "runs": [], "medians": [], "reference": [], "target": None}
    out = []
    out.append(f"$ {shlex.join(['python', 'benchmarks/packing_moduli.py', *args.argv])}")
    out.append(f"started {started:%Y-%m-%d %H:%M:%S}, finished {finished:%Y-%m-%d %H:%M:%S}; {os.cpu_count()} cores; "
               f"git {args.revision}")
    out.append("")
    out.append("Packings (periodic, seed 1, grown by g = 0.02: packing.Specimen -> to_atoms -> as_packing):")
    out.extend(packing_lines)
    out.append(f"Peak memory of a child's imports alone: {baseline:.0f} MB")
    out.append("")
    out.append(f"Full 6x6 tensor at alpha = {', '.join(map(str, ALPHAS))}, rotation free, one fresh process per run; "
               "wall seconds")
    head = (f"{'spheres':>7} {'network':>7} {'kept':>6} {'contacts':>8} {'free dofs':>9} {'modes':>5} | {'load':>5} {'assembly':>8} "
            f"{'probe':>6} {'factor':>6} {'solves':>6} {'tensor':>6} {'cpu/wall':>8} | {'peak MB':>7} | "
            f"{'Krylov':>6} {'3x direct':>9} {'rel diff':>8} | load before->after, others' share of the cores")
    out.append(head)
    out.append("-" * len(head))
    by_size = {}
    for run in runs:
        r = run["result"]
        c = r["clock"]
        tensor = sum(c[k][0] for k in ("assembly", "probe", "factor", "solves"))
        cpu = sum(c[k][1] for k in ("assembly", "probe", "factor", "solves"))
        by_size.setdefault(r["n"], []).append((tensor, run, r))
        figures["runs"].append({**run_figures(run), "tensor_seconds": tensor, "tensor_cpu_seconds": cpu,
                                "cpu_per_wall": cpu / tensor, "direct_seconds": sum(r["direct"]),
                                "periodic_over_open_flops": r["fill"]["mflop"] / r["open"]["mflop"]})
        out.append(f"{r['n']:>7} {r['spheres_specimen']:>7} {r['spheres']:>6} {r['contacts']:>8} {r['free_dofs']:>9} {r['modes']:>5} | "
                   f"{fmt(c['load'][0]):>5} {fmt(c['assembly'][0]):>8} {fmt(c['probe'][0]):>6} "
                   f"{fmt(c['factor'][0]):>6} {fmt(c['solves'][0]):>6} {fmt(tensor):>6} {cpu / tensor:>8.2f} | "
                   f"{run['peak_mb']:>7.0f} | {fmt(c['solves'][0]):>6} {fmt(sum(r['direct'])):>9} "
                   f"{r['max_relative_difference']:>8.1e} | {occupancy(run)}")
    if args.repeat > 1:
        out.append("median over the repeats (tensor = assembly + probe + factor + solves; peak: the largest):")
        for n, rows in by_size.items():
            figures["medians"].append({"n": n, "tensor_median_seconds": statistics.median(t for t, _, _ in rows),
                                       "tensor_min_seconds": min(t for t, _, _ in rows),
                                       "peak_max_mb": max(run["peak_mb"] for _, run, _ in rows)})
            out.append(f"  {n:>7} spheres: tensor {statistics.median(t for t, _, _ in rows):.1f} s "
                       f"(min {min(t for t, _, _ in rows):.1f}), peak {max(run['peak_mb'] for _, run, _ in rows):.0f} MB")
    out.append("")
    out.append("Columns: spheres = the configuration; network = the specimen's mechanical network (to_atoms: "
               "rattlers, spheres with fewer than 4 contacts, removed); kept = the spheres of the tensor (after "
               "PeriodicCell's own rattler pruning); free dofs = 6 per kept sphere less sphere 0's translation; "
               "modes = zero-energy modes found at alpha > 0; tensor = assembly + probe + factor + solves "
               "(= stiffness_tensors); cpu/wall of those; peak = the child's ru_maxrss; Krylov = cell.tensors(alphas), "
               "3x direct = cell.tensor(alpha) for each alpha (one numerical factorisation each, analysis kept); "
               "rel diff = max |C_krylov - C_direct| / max |C_direct| over the three alphas; load: the 1-minute load average "
               "before and after the child; others: the share of the 2 cores used by other processes (/proc/stat "
               "less the child's own CPU time) while the tensor was timed and over the whole child.")
    out.append("")
    out.append("Per size: the direct path's seconds per alpha, the factor's fill (a fresh PARDISO analysis + "
               "factorisation of K(1), METIS), the tensor's diagonal (per unit K_n)")
    for n, rows in by_size.items():
        _, run, r = rows[-1]
        f, o = r["fill"], r["open"]
        out.append(f"  {n:>7}: direct {', '.join(fmt(t) for t in r['direct'])} s (others {r['others_direct']:.0%} of the "
                   f"cores meanwhile); Krylov dimension {r['krylov_dimension']}; "
                   f"probe's factorisation kept: {r['probe_factor_kept']}; peak after the direct path "
                   f"{r['peak_direct_mb']:.0f} MB; sparse matrices held {r['matrices_mb']:.0f} MB")
        out.append(f"           fill: {fill_text(f)}")
        out.append(f"           the same network with its {r['crossing_contacts']} cell-crossing contacts cut (not "
                   f"periodic): {fill_text(o)}; periodic / open flops {f['mflop'] / o['mflop']:.1f}")
        out.append(f"           C11 {', '.join(fmt(x, 4) for x in r['C11'])}, C44 {', '.join(fmt(x, 4) for x in r['C44'])} "
                   f"(mean of the three, per unit K_n); stress asymmetry {r['asymmetry']:.1e}")
    out.append("")
    if reference_runs:
        out.append("Reference (issue 14: one uniaxial load of box-29660-s1, 11 alphas, rotation free): "
                   "benchmarks/random_sweep.py --large, fresh process")
        for run in reference_runs:
            figures["reference"].append(run_figures(run))
            for line in run["stdout"].splitlines():
                if not line.startswith(MARK):
                    out.append(f"  | {line}")
            out.append(f"  total {run['total']} s, child peak {run['peak_mb']:.0f} MB, {occupancy(run)}")
            out.append(f"  its fill (a fresh process: the z load's free block K(1)): {fill_text(run['box_fill'])}")
    else:
        out.append("Reference skipped (--skip-reference).")
    out.append("")
    if TARGET_SPHERES in by_size:
        best = min(t for t, _, _ in by_size[TARGET_SPHERES])
        verdict = "MET" if best <= TARGET_SECONDS else "NOT MET"
        figures["target"] = {"spheres": TARGET_SPHERES, "seconds_allowed": TARGET_SECONDS, "met": best <= TARGET_SECONDS,
                             "tensor_seconds": best, "load_seconds": by_size[TARGET_SPHERES][0][2]["clock"]["load"][0]}
        out.append(f"Target (29 660 spheres, 3 alphas, rotation free, <= {TARGET_SECONDS:.0f} s): {verdict} "
                   f"(tensor {best:.1f} s, plus {by_size[TARGET_SPHERES][0][2]['clock']['load'][0]:.1f} s to read and "
                   "grow the packing)")
    return "\n".join(out) + "\n", figures


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--sizes", type=int, nargs="+", default=list(SIZES), metavar="N",
                        help=f"sphere counts of the periodic packings, 100 to 29660 (default: {' '.join(map(str, SIZES))})")
    parser.add_argument("--repeat", type=int, default=1, help="fresh-process runs of each size (default: 1)")
    parser.add_argument("--skip-reference", action="store_true",
                        help="do not re-measure the issue's reference (random_sweep.py --large)")
    parser.add_argument("--wait-idle", type=float, default=0.0, metavar="SECONDS",
                        help="wait, at most this long over the run, for idle cores before each measurement (default: 0)")
    parser.add_argument("--output", type=Path, default=OUTPUT, help=f"the table's file (default: {OUTPUT.relative_to(ROOT)})")
    parser.add_argument("--replace", action="store_true", help="overwrite the output file if it exists")
    parser.add_argument("--child", nargs="+", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        return args
    bad = [n for n in args.sizes if not 100 <= n <= TARGET_SPHERES]
    if bad:
        parser.error(f"--sizes {' '.join(map(str, bad))}: each size must be a sphere count from 100 to {TARGET_SPHERES}")
    if not args.repeat >= 1:
        parser.error(f"--repeat {args.repeat}: give at least 1 run per size")
    check_run_options(parser, args)
    return args


def command(script, argv):
    """The command line a table's first line shows and its record keeps."""
    return ["python", f"benchmarks/{script}", *argv]


def publish(text, output, replace, *, figures, command, started):
    """Print the table, write it to ``output`` (beside it, as .new, unless ``replace``) and its JSON record beside it."""
    print(text, end="")
    target = record.publish(text, output, replace, figures=figures, command=command, started=started, log=stderr_log)
    shown = target.relative_to(ROOT) if target.is_relative_to(ROOT) else target
    stderr_log(f"written to {shown} and {shown.with_suffix('.json')}")
    return target


def stderr_log(text):
    print(text, file=sys.stderr, flush=True)


def check_run_options(parser, args):
    """The checks every benchmark here makes of --sizes (no repeats), --wait-idle and --output (parser.error)."""
    if len(set(args.sizes)) != len(args.sizes):
        parser.error(f"--sizes {' '.join(map(str, args.sizes))}: a size is given twice")
    if not args.wait_idle >= 0:
        parser.error(f"--wait-idle {args.wait_idle}: give the seconds of waiting allowed, >= 0")
    if not args.output.parent.is_dir():
        parser.error(f"--output {args.output}: the folder {args.output.parent} does not exist")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parse(argv)
    if args.child:
        what, *rest = args.child
        {"size": lambda: child_size(int(rest[0])), "generate": lambda: child_generate(int(rest[0])),
         "baseline": child_baseline, "box-fill": child_box_fill}[what]()
        return 0
    args.argv = argv
    started = record.start()
    args.revision = started.revision
    log = stderr_log

    budget = Budget(args.wait_idle)
    args.packings = []
    packing_lines = ensure_packings(args.sizes, log, args.packings)
    baseline = run_child([str(Path(__file__).resolve()), "--child", "baseline"], log)["peak_mb"]
    runs, reference_runs = [], []
    for k in range(args.repeat):
        for n in args.sizes:
            budget.wait(log)
            log(f"run {k + 1}/{args.repeat}: n = {n} (load {load_text()}) ...")
            run = run_child([str(Path(__file__).resolve()), "--child", "size", str(n)], log)
            runs.append(run)
            c = run["result"]["clock"]
            log(f"  tensor {sum(c[x][0] for x in ('assembly', 'probe', 'factor', 'solves')):.1f} s, "
                f"peak {run['peak_mb']:.0f} MB; {occupancy(run)}")
        if not args.skip_reference:
            budget.wait(log)
            log(f"run {k + 1}/{args.repeat}: reference, random_sweep.py --large (load {load_text()}) ...")
            reference_runs.append(reference(log))
            log(f"  total {reference_runs[-1]['total']} s; {occupancy(reference_runs[-1])}")
    text, figures = table(runs, reference_runs, packing_lines, baseline, args, started.time, datetime.datetime.now())
    print(text)
    target = record.publish(text, args.output, args.replace, figures=figures, started=started, log=log,
                            command=command("packing_moduli.py", argv))
    log(f"written: {target} and {target.with_suffix('.json')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
