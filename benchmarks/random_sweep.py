"""Benchmark of a random specimen's alpha sweep (issue 6): 29 660 spheres, 11 alphas, rotation free, in <= 60 s?

    PYTHONPATH=. python benchmarks/random_sweep.py            # 3430 and 29 660 spheres, one axis and three
    PYTHONPATH=. python benchmarks/random_sweep.py --large    # only the 29 660-sphere specimen
    PYTHONPATH=. python benchmarks/random_sweep.py --small --output /tmp/random_sweep.txt   # only 3430, one axis

Timings are printed, never asserted (no timed tests). Each step is timed
separately: the specimen (rattlers removed) and its contacts, the assembly
and boundary, the zero-energy-mode search (whose PARDISO analysis the sweep
reuses), and the Krylov sweep over alpha = 0.2, 0.4, ..., 2.0 plus the
separate alpha = 0 solve. The sweep is checked against one direct PARDISO
solve at alpha = 1.

Measured on the project's 2-core machine (2026-12-13), box-29660-s1 at g = 0.02,
172 387 free dofs: 49 s for the 11-alpha sweep of one load (modes 24 s, sweep 20 s,
assembly 5 s; one factorisation of K(alpha) costs about 17 s, so the mechanism search's
factorisation of K(1) is reused by the sweep), 79 s for the three loads together;
3430 spheres: 2.6 s, so the time grows about 19-fold for 8.7 times the spheres.

``--output PATH`` writes the printed lines to PATH too and their JSON record
(``record.py``: commit, machine, versions, every figure) beside it, neither over an
existing file unless ``--replace``; ``--emit`` (for ``packing_moduli.py``, which
runs ``--large`` as its reference) prints the figures as one last ``@@RESULT``
JSON line.
"""
import argparse
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import record  # noqa: E402

from derivations import contacts as contact_network, loading  # noqa: E402

MARK = "@@RESULT "  # packing_moduli.MARK: its child results

ALPHAS = [round(0.2 * k, 10) for k in range(11)]


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def run(name, g=0.02, axes=1):
    t0 = time.perf_counter()
    atoms = loading.specimen_of(name, g)
    contacts = contact_network.network(atoms)
    t1 = time.perf_counter()
    problems = loading.uniaxial_problems(atoms, rotation="free")
    problems = problems[2:] if axes == 1 else problems  # the z load alone, or x, y and z together
    t2 = time.perf_counter()
    mech = problems[0].mechanisms(1.0)
    t3 = time.perf_counter()
    solutions, failed = loading.solve_all(problems, alphas=ALPHAS)
    t4 = time.perf_counter()
    nu = [s.poisson_ratio() for s in solutions[-1] if s is not None]
    krylov_dimension = solutions[0][-1].diagnostics.krylov_dimension
    direct = problems[-1].solve(1.0).poisson_ratio()
    problems[-1].free_memory()
    total = t4 - t0
    print(f"{name} at g = {g}: {len(atoms)} spheres, {len(contacts)} contacts, {len(problems[0].free)} free dofs, "
          f"{len(problems)} load(s), 11 alphas in [0, 2], rotation free")
    print(f"  specimen + contacts {t1 - t0:.1f} s, assembly + boundary {t2 - t1:.1f} s, "
          f"zero-energy modes {t3 - t2:.1f} s ({mech.count} found), sweep {t4 - t3:.1f} s "
          f"(Krylov dimension {krylov_dimension}){'; ' + failed if failed else ''}")
    peak = peak_mb()
    print(f"  total {total:.1f} s; peak memory {peak:.0f} MB; nu(alpha = 1) = {nu[5]:.6f}, "
          f"a direct solve gives {direct:.6f} (difference {abs(nu[5] - direct):.1e})")
    return {"name": name, "g": g, "spheres": len(atoms), "contacts": len(contacts), "free_dofs": len(problems[0].free),
            "loads": len(problems), "alphas": ALPHAS, "specimen_seconds": t1 - t0, "assembly_seconds": t2 - t1,
            "modes_seconds": t3 - t2, "modes": mech.count, "sweep_seconds": t4 - t3,
            "krylov_dimension": krylov_dimension, "failed": failed or None, "total_seconds": total,
            "peak_mb": peak, "nu": nu, "nu_direct_alpha_1": direct, "difference_alpha_1": abs(nu[5] - direct)}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    only = parser.add_mutually_exclusive_group()
    only.add_argument("--large", action="store_true", help="only the 29 660-sphere specimen, one axis")
    only.add_argument("--small", action="store_true", help="only the 3430-sphere specimen, one axis")
    parser.add_argument("--emit", action="store_true", help=argparse.SUPPRESS)
    record.add_output_options(parser)
    args = parser.parse_args(argv)
    record.check_output(parser, args)
    started = record.start()
    figures = {"runs": [], "scaling": None}
    with record.tee() as printed:
        if args.large or args.small:
            figures["runs"].append(run("box-29660-s1" if args.large else "box-3430-s1"))
        else:
            small = run("box-3430-s1")
            large = run("box-29660-s1")
            figures["runs"] += [small, large]
            figures["scaling"] = {"time_ratio": large["total_seconds"] / small["total_seconds"],
                                  "sphere_ratio": len(loading.specimen_of('box-29660-s1', 0.02))
                                  / len(loading.specimen_of('box-3430-s1', 0.02))}
            print(f"scaling: {figures['scaling']['time_ratio']:.1f} x the time for "
                  f"{figures['scaling']['sphere_ratio']:.1f} x the spheres")
            figures["runs"].append(run("box-3430-s1", axes=3))
            figures["runs"].append(run("box-29660-s1", axes=3))
    record.finish(printed, args, figures=figures, started=started, command=["python", "benchmarks/random_sweep.py", *argv])
    if args.emit:
        print(MARK + json.dumps(record.plain(figures)), flush=True)


if __name__ == "__main__":
    np.set_printoptions(precision=4)
    main()
