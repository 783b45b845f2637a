"""CPU time of jamming n equal spheres with spheropack (derivations.packing.generate), and a power-law extrapolation.

    python benchmarks/packing_timing.py                 # n = 500, 1000, 2000, box and periodic
    python benchmarks/packing_timing.py --n 500 1000 --extrapolate 3430 29660
"""
import argparse
import math
import time

import numpy as np

from derivations import packing


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--n", type=int, nargs="+", default=[500, 1000, 2000])
    parser.add_argument("--containers", nargs="+", default=list(packing.CONTAINERS))
    parser.add_argument("--extrapolate", type=int, nargs="+", default=[3430, 29660])
    args = parser.parse_args(argv)
    for container in args.containers:
        cpu = []
        for n in args.n:
            start = time.process_time()
            config = packing.generate(n, container=container, seed=1)
            cpu.append(time.process_time() - start)
            print(f"{container:9s} n = {n:6d}: phi = {config.packing_fraction:.4f}, {cpu[-1]:7.1f} s CPU", flush=True)
        if len(args.n) > 1:
            p, c = np.polyfit(np.log(args.n), np.log(cpu), 1)
            for n in args.extrapolate:
                print(f"{container:9s} extrapolated (t ~ n^{p:.2f}): n = {n}: {math.exp(c) * n**p:.0f} s CPU")


if __name__ == "__main__":
    main()
