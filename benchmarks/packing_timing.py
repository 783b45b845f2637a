"""CPU time of jamming n equal spheres with spheropack (derivations.packing.generate), and a power-law extrapolation.

    python benchmarks/packing_timing.py                 # n = 500, 1000, 2000, box and periodic
    python benchmarks/packing_timing.py --n 500 1000 --extrapolate 3430 29660

``--output PATH`` writes the printed lines to PATH too and their JSON record
(``record.py``: commit, machine, versions, every figure) beside it, neither over an
existing file unless ``--replace``.
"""
import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import record  # noqa: E402

from derivations import packing  # noqa: E402


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--n", type=int, nargs="+", default=[500, 1000, 2000])
    parser.add_argument("--containers", nargs="+", default=list(packing.CONTAINERS))
    parser.add_argument("--extrapolate", type=int, nargs="+", default=[3430, 29660])
    record.add_output_options(parser)
    args = parser.parse_args(argv)
    record.check_output(parser, args)
    started = record.start()
    rows, fits = [], []
    with record.tee() as printed:
        for container in args.containers:
            cpu = []
            for n in args.n:
                start = time.process_time()
                config = packing.generate(n, container=container, seed=1)
                cpu.append(time.process_time() - start)
                print(f"{container:9s} n = {n:6d}: phi = {config.packing_fraction:.4f}, {cpu[-1]:7.1f} s CPU", flush=True)
                rows.append({"container": container, "n": n, "seed": 1, "phi": config.packing_fraction,
                             "cpu_seconds": cpu[-1]})
            if len(args.n) > 1:
                p, c = np.polyfit(np.log(args.n), np.log(cpu), 1)
                extrapolated = []
                for n in args.extrapolate:
                    print(f"{container:9s} extrapolated (t ~ n^{p:.2f}): n = {n}: {math.exp(c) * n**p:.0f} s CPU")
                    extrapolated.append({"n": n, "cpu_seconds": math.exp(c) * n**p})
                fits.append({"container": container, "exponent": p, "log_coefficient": c, "extrapolated": extrapolated})
    record.finish(printed, args, figures={"rows": rows, "fits": fits}, started=started,
                  command=["python", "benchmarks/packing_timing.py", *argv])


if __name__ == "__main__":
    main()
