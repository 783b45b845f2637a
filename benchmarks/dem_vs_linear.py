"""Time a LAMMPS run of the uniaxial test against the linear solve of the same specimen, and compare their nu.

    PYTHONPATH=. python benchmarks/dem_vs_linear.py
"""
import time

from derivations import dem, lattice, precompression


def main():
    print("specimen      spheres  rotation    LAMMPS [s]  linear [s]  nu_LAMMPS   nu_linear   difference")
    for kind, n in (("fcc", 1), ("bcc", 1), ("fcc", 2), ("bcc", 3), ("fcc", 3)):
        atoms = lattice.array(kind, n)
        for rotation in ("free", "prohibited"):
            t = time.perf_counter()
            run = dem.run(atoms, rotation=rotation, alpha=0.5)
            t_dem = time.perf_counter() - t
            t = time.perf_counter()
            nu = precompression.poisson_ratio(kind, 0.0, 0.5, rotation=rotation, n=n)
            t_lin = time.perf_counter() - t
            print(f"{kind} {n}x{n}x{n}  {len(atoms):7d}  {rotation:10s}  {t_dem:10.2f}  {t_lin:10.3f}"
                  f"  {run['nu']:.7f}  {nu:.7f}  {run['nu'] - nu:+.1e}")


if __name__ == "__main__":
    main()
