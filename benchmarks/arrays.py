"""Benchmark of the array solver: the BCC 27^3 sweep, scaling with N, and a plain scipy spsolve side by side.

    PYTHONPATH=. python benchmarks/arrays.py            # everything (about 2 minutes on 2 cores)
    PYTHONPATH=. python benchmarks/arrays.py --quick    # skip the scaling table

Timings are printed, never asserted (no timed tests). The 27^3 target: 21 alphas
with rotation free in <= 30 s, nu equal to a direct PARDISO solve per alpha to 1e-9.
"""
import argparse
import resource
import time

import numpy as np
import scipy.sparse.linalg as spla

from derivations import arrays, boundary, lattice, solve

ALPHAS = np.array(arrays.ALPHAS)


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def whole_array_free_dofs(atoms, rotation="free"):
    """Free dofs of the whole array between the walls (before the octant reduction)."""
    return len(boundary.walls(atoms, (-1.0, 0.0, 0.0), rotation=rotation).free)


def bcc27(check_direct=True):
    t0 = time.perf_counter()
    atoms = lattice.array("bcc", 27)
    problem = solve.octant_problem(atoms, axis="x", rotation="free")
    t1 = time.perf_counter()
    m_pos, m_zero = problem.mechanisms(1.0), problem.mechanisms(0.0)
    t2 = time.perf_counter()
    nu = problem.sweep(ALPHAS, method="krylov")
    t3 = time.perf_counter()
    total = t3 - t0
    print("BCC 27^3, rotation free, 21 alphas in [0, 2]")
    print(f"  spheres {len(atoms)}, free dofs of the whole array {whole_array_free_dofs(atoms)}, "
          f"of the octant solved {len(problem.free)} (spheres {problem.assembly.n_spheres})")
    print(f"  zero-energy modes (octant): alpha > 0: {m_pos.summary(problem.assembly.contacts)}")
    print(f"                              alpha = 0: {m_zero.count} translation modes; {m_zero.trivial}")
    print(f"  build + assemble + octant {t1 - t0:.2f} s, mechanisms {t2 - t1:.2f} s, sweep {t3 - t2:.2f} s "
          f"(Krylov dimension {problem.krylov_dimension})")
    print(f"  total {total:.2f} s = {total / len(ALPHAS):.2f} s per alpha; peak memory {peak_mb():.0f} MB")
    if check_direct:
        t4 = time.perf_counter()
        direct = problem.sweep(ALPHAS, method="direct")
        t5 = time.perf_counter()
        print(f"  direct PARDISO, one factorisation per alpha: {t5 - t4:.2f} s ({(t5 - t4) / len(ALPHAS):.2f} s per alpha); "
              f"max |nu_krylov - nu_direct| = {np.abs(nu - direct).max():.2e}")
    return nu


def scaling():
    print("\nScaling with N (octant, Krylov sweep of 21 alphas, rotation free)")
    print(f"  {'array':>9} {'spheres':>8} {'octant dofs':>11} {'time [s]':>9}")
    rows = []
    for kind, sizes in arrays.ARRAYS.items():
        for n in sizes:
            t0 = time.perf_counter()
            problem = solve.octant_problem(lattice.array(kind, n), axis="x", rotation="free")
            problem.sweep(ALPHAS, method="krylov")
            dt = time.perf_counter() - t0
            rows.append((lattice.sphere_count(kind, n), dt))
            print(f"  {kind.upper()} {n:>3}^3 {lattice.sphere_count(kind, n):>8} {len(problem.free):>11} {dt:>9.2f}")
    big = [(N, t) for N, t in rows if N > 2000]
    slope = np.polyfit(np.log([N for N, _ in big]), np.log([t for _, t in big]), 1)[0]
    print(f"  time ~ N^{slope:.2f} over the arrays with more than 2000 spheres")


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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--quick", action="store_true", help="skip the scaling table")
    args = parser.parse_args()
    bcc27()
    against_spsolve()
    if not args.quick:
        scaling()


if __name__ == "__main__":
    main()
