"""Benchmark of the array solver: the BCC 27^3 sweep, scaling with N, and a plain scipy spsolve side by side.

    PYTHONPATH=. python benchmarks/arrays.py            # everything (about 2 minutes on 2 cores)
    PYTHONPATH=. python benchmarks/arrays.py --quick    # skip the scaling table
    PYTHONPATH=. python benchmarks/arrays.py --quick --size 5 --output /tmp/arrays.txt   # a smoke run

Timings are printed, never asserted (no timed tests). The 27^3 target: 21 alphas
with rotation free in <= 30 s, nu equal to a direct PARDISO solve per alpha to 1e-9.
``--size N`` times the BCC N^3 array instead of 27^3; ``--output PATH`` writes the
printed text to PATH too and its JSON record (``record.py``: commit, machine,
versions, every figure) beside it, neither over an existing file unless ``--replace``.
"""
import argparse
import resource
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse.linalg as spla

sys.path.insert(0, str(Path(__file__).resolve().parent))
import record  # noqa: E402

from derivations import arrays, boundary, lattice, response, solve  # noqa: E402

ALPHAS = np.array(arrays.ALPHAS)


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def krylov_sweep(problem, alphas):
    """``problem.sweep(alphas, method="krylov")`` and the Krylov dimension of the sweep (its solutions' diagnostics)."""
    positive = [a for a in alphas if a > 0]
    try:
        solutions = dict(zip(positive, problem.solve_krylov(positive)))
        nu = np.array([response.poisson_ratio(solutions[a] if a > 0 else problem.solve(a)) for a in alphas])
    finally:
        problem.free_memory()
    return nu, solutions[positive[0]].diagnostics.krylov_dimension


def whole_array_free_dofs(atoms, rotation="free"):
    """Free dofs of the whole array between the walls (before the octant reduction)."""
    return len(boundary.walls(atoms, (-1.0, 0.0, 0.0), rotation=rotation).free)


def bcc27(check_direct=True, n=27):
    """The BCC n^3 sweep (27^3 by default); its figures."""
    t0 = time.perf_counter()
    atoms = lattice.array("bcc", n)
    problem = solve.octant_problem(atoms, axis="x", rotation="free")
    t1 = time.perf_counter()
    m_pos, m_zero = problem.mechanisms(1.0), problem.mechanisms(0.0)
    t2 = time.perf_counter()
    nu, krylov_dimension = krylov_sweep(problem, ALPHAS)
    t3 = time.perf_counter()
    total = t3 - t0
    whole = whole_array_free_dofs(atoms)
    print(f"BCC {n}^3, rotation free, 21 alphas in [0, 2]")
    print(f"  spheres {len(atoms)}, free dofs of the whole array {whole}, "
          f"of the octant solved {len(problem.free)} (spheres {problem.assembly.n_spheres})")
    print(f"  zero-energy modes (octant): alpha > 0: {m_pos.summary(problem.assembly.contacts)}")
    print(f"                              alpha = 0: {m_zero.count} translation modes; {m_zero.trivial}")
    print(f"  build + assemble + octant {t1 - t0:.2f} s, mechanisms {t2 - t1:.2f} s, sweep {t3 - t2:.2f} s "
          f"(Krylov dimension {krylov_dimension})")
    peak = peak_mb()
    print(f"  total {total:.2f} s = {total / len(ALPHAS):.2f} s per alpha; peak memory {peak:.0f} MB")
    figures = {"kind": "bcc", "n": n, "alphas": ALPHAS, "spheres": len(atoms), "free_dofs_whole_array": whole,
               "free_dofs_octant": len(problem.free), "spheres_octant": problem.assembly.n_spheres,
               "modes_alpha_positive": m_pos.count,
               "modes_alpha_positive_one_contact_spins": len(m_pos.spins(problem.assembly.contacts)),
               "modes_alpha_zero": m_zero.count, "build_seconds": t1 - t0, "mechanisms_seconds": t2 - t1,
               "sweep_seconds": t3 - t2, "krylov_dimension": krylov_dimension, "total_seconds": total,
               "seconds_per_alpha": total / len(ALPHAS), "peak_mb": peak, "nu": nu}
    if check_direct:
        t4 = time.perf_counter()
        direct = problem.sweep(ALPHAS, method="direct")
        t5 = time.perf_counter()
        print(f"  direct PARDISO, one factorisation per alpha: {t5 - t4:.2f} s ({(t5 - t4) / len(ALPHAS):.2f} s per alpha); "
              f"max |nu_krylov - nu_direct| = {np.abs(nu - direct).max():.2e}")
        figures.update(direct_seconds=t5 - t4, direct_seconds_per_alpha=(t5 - t4) / len(ALPHAS),
                       max_nu_difference_direct=np.abs(nu - direct).max())
    return figures


def scaling():
    print("\nScaling with N (octant, Krylov sweep of 21 alphas, rotation free)")
    print(f"  {'array':>9} {'spheres':>8} {'octant dofs':>11} {'time [s]':>9}")
    rows, figures = [], []
    for kind, sizes in arrays.ARRAYS.items():
        for n in sizes:
            t0 = time.perf_counter()
            problem = solve.octant_problem(lattice.array(kind, n), axis="x", rotation="free")
            problem.sweep(ALPHAS, method="krylov")
            dt = time.perf_counter() - t0
            rows.append((lattice.sphere_count(kind, n), dt))
            figures.append({"kind": kind, "n": n, "spheres": lattice.sphere_count(kind, n),
                            "free_dofs_octant": len(problem.free), "seconds": dt})
            print(f"  {kind.upper()} {n:>3}^3 {lattice.sphere_count(kind, n):>8} {len(problem.free):>11} {dt:>9.2f}")
    big = [(N, t) for N, t in rows if N > 2000]
    slope = np.polyfit(np.log([N for N, _ in big]), np.log([t for _, t in big]), 1)[0]
    print(f"  time ~ N^{slope:.2f} over the arrays with more than 2000 spheres")
    return {"rows": figures, "exponent_over_2000_spheres": slope}


def against_spsolve(kind="bcc", n=9):
    """Our sweep against scipy.sparse.linalg.spsolve on the whole array's reduced stiffness, per alpha."""
    atoms = lattice.array(kind, n)
    t0 = time.perf_counter()
    ours = solve.octant_problem(atoms, axis="x", rotation="free").sweep(ALPHAS, method="krylov")
    t1_ours = time.perf_counter()
    whole = solve.uniaxial_problem(atoms, axis="x", rotation="free")
    whole.mechanisms(1.0), whole.mechanisms(0.0)  # the zero-energy modes, found before the clock starts
    t1 = time.perf_counter()
    plain = []
    for a in ALPHAS:
        reg = whole.regime(a)
        K = (reg.A_kept + a * reg.B_kept).tocsc()
        b = (whole.bA + a * whole.bB)[reg.active][reg.kept]
        x = spla.spsolve(K, b)
        plain.append(whole.solution_from(reg, a, x).poisson_ratio())
    t2 = time.perf_counter()
    plain = np.array(plain)
    print(f"\n{kind.upper()} {n}^3 ({len(atoms)} spheres, {len(whole.free)} free dofs): ours (octant + Krylov, PARDISO) "
          f"{t1_ours - t0:.2f} s, plain scipy spsolve per alpha on the whole array (modes already removed) {t2 - t1:.2f} s, ratio {(t2 - t1) / (t1_ours - t0):.0f}; "
          f"max |dnu| = {np.abs(ours - plain).max():.2e} (must be < 1e-9)")
    assert np.abs(ours - plain).max() < 1e-9
    return {"kind": kind, "n": n, "spheres": len(atoms), "free_dofs": len(whole.free), "ours_seconds": t1_ours - t0,
            "spsolve_seconds": t2 - t1, "ratio": (t2 - t1) / (t1_ours - t0), "max_nu_difference": np.abs(ours - plain).max()}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--quick", action="store_true", help="skip the scaling table")
    parser.add_argument("--size", type=int, default=27, metavar="N", help="the BCC N^3 array of the sweep (default 27)")
    record.add_output_options(parser)
    args = parser.parse_args(argv)
    if args.size < 1:
        parser.error(f"--size {args.size}: at least 1")
    record.check_output(parser, args)
    started = record.start()
    with record.tee() as printed:
        figures = {"bcc": bcc27(n=args.size), "against_spsolve": against_spsolve(), "scaling": None}
        if not args.quick:
            figures["scaling"] = scaling()
    record.finish(printed, args, figures=figures, started=started, command=["python", "benchmarks/arrays.py", *argv])


if __name__ == "__main__":
    main()
