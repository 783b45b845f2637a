"""Time a LAMMPS run of the uniaxial test against the linear solve of the same specimen, and compare their nu.

    PYTHONPATH=. python benchmarks/dem_vs_linear.py
    PYTHONPATH=. python benchmarks/dem_vs_linear.py --specimens fcc:1 --output /tmp/dem_vs_linear.txt

``--specimens KIND:N ...`` picks the arrays (default: fcc:1 bcc:1 fcc:2 bcc:3
fcc:3); ``--output PATH`` writes the printed table to PATH too and its JSON record
(``record.py``: commit, machine, versions, every figure) beside it, neither over an
existing file unless ``--replace``.
"""
import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import record  # noqa: E402

from derivations import dem, lattice, precompression  # noqa: E402

SPECIMENS = (("fcc", 1), ("bcc", 1), ("fcc", 2), ("bcc", 3), ("fcc", 3))


def specimen(text):
    kind, _, n = text.partition(":")
    if kind not in ("fcc", "bcc") or not n.isdigit() or int(n) < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: give KIND:N, KIND fcc or bcc and N >= 1 (fcc:2)")
    return kind, int(n)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--specimens", type=specimen, nargs="+", default=list(SPECIMENS), metavar="KIND:N",
                        help="the arrays to run (default: fcc:1 bcc:1 fcc:2 bcc:3 fcc:3)")
    record.add_output_options(parser)
    args = parser.parse_args(argv)
    record.check_output(parser, args)
    started = record.start()
    rows = []
    with record.tee() as printed:
        print("specimen      spheres  rotation    LAMMPS [s]  linear [s]  nu_LAMMPS   nu_linear   difference")
        for kind, n in args.specimens:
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
                rows.append({"kind": kind, "n": n, "spheres": len(atoms), "rotation": rotation, "lammps_seconds": t_dem,
                             "linear_seconds": t_lin, "nu_lammps": run["nu"], "nu_linear": nu,
                             "difference": run["nu"] - nu})
    record.finish(printed, args, figures={"alpha": 0.5, "rows": rows}, started=started,
                  command=["python", "benchmarks/dem_vs_linear.py", *argv])


if __name__ == "__main__":
    main()
