"""The same material at every size (issue 24, item 5): the moduli of periodic packings of 10^3 to 8 x 10^5 spheres
against the scatter from one seed to another.

    .venv/bin/python benchmarks/size_scatter.py --output benchmarks/size_scatter.txt
    .venv/bin/python benchmarks/size_scatter.py --seeds 1000=1-3 --output /tmp/s.txt    # a quick look

Each packing is jammed by the project's generator (``packing.generate(n,
container="periodic", seed=s)``: 1000 spheres take some 12 s, 10 000 some
130 s; kept in ``benchmarks/.packings``, gitignored) or read from the package
(3430 and 100 000 spheres, seed 1), grown by g = 0.02 as the book's specimens,
its rattlers removed, and its full 6 x 6 tensor solved at alpha = 1, rotation
free (``solve.bulk.bulk_tensor``); kappa, G and nu are its isotropic projection
(``packing_moduli.report.isotropic_projection``). The 8 x 10^5 packing of
``million.py`` is the 2 x 2 x 2 tiling of the 10^5 one: its tensor is the tile's
by construction (tests/test_tiling.py), so it is no independent sample and
is not repeated here.

For each size: the mean and the sample standard deviation over its seeds;
each size's mean is then compared with the largest size's value: relative,
in standard errors of the smaller size's mean (is there a size effect?) and
in its seed-to-seed deviations (is the larger packing one more sample of the
same material?). Timings are not the point here and are not printed.
"""
import argparse
import shlex
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import packing_moduli as common  # noqa: E402 (the stored packings, the growth, the cache folder)
import record  # noqa: E402

DEFAULT_SEEDS = {1000: range(1, 9), 3430: [1], 10000: range(1, 5), 100000: [1]}
ALPHA = 1.0


def seeds_option(text):
    """``n=a-b`` or ``n=a,b,c``: the seeds of size n."""
    try:
        n, spec = text.split("=")
        n = int(n)
        seeds = (list(range(int(spec.split("-")[0]), int(spec.split("-")[1]) + 1)) if "-" in spec
                 else [int(s) for s in spec.split(",")])
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected SIZE=FIRST-LAST or SIZE=S1,S2,... (e.g. 1000=1-8)")
    if n < 2 or not seeds or min(seeds) < 1 or (n in common.STORED and seeds != [1]):
        raise argparse.ArgumentTypeError(f"{text!r}: a size >= 2 and seeds >= 1 (the stored sizes have seed 1 only)")
    return n, seeds


def packing_of(n, seed, log):
    """The grown periodic packing of n spheres, seed ``seed`` (made and cached when missing)."""
    from derivations import packing
    from derivations.packing import read_configuration

    if n in common.STORED:
        return packing.specimen_packing(packing.specimen(common.STORED[n], common.GROWTH))
    path = common.CACHE / f"periodic-{n}-s{seed}.npz"
    if not path.exists():
        log(f"jamming {n} spheres, seed {seed} -> {path} ...")
        config = packing.check_no_overlap(packing.generate(n, container="periodic", seed=seed))
        saved = packing.save_configuration(config, directory=common.CACHE)
        if Path(saved) != path:
            raise RuntimeError(f"the configuration was saved as {saved}, not {path}")
    return packing.specimen_packing(packing.Specimen(read_configuration(path), common.GROWTH))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], allow_abbrev=False)
    parser.add_argument("--seeds", type=seeds_option, nargs="+", metavar="SIZE=SEEDS",
                        help="the sizes and their seeds (default: 1000=1-8 3430=1 10000=1-4 100000=1)")
    record.add_output_options(parser)
    args = parser.parse_args(argv)
    record.check_output(parser, args)
    seeds = dict(args.seeds) if args.seeds else {n: list(s) for n, s in DEFAULT_SEEDS.items()}
    started = record.start()
    from derivations import contacts
    from derivations.packing_moduli.report import isotropic_projection
    from derivations.solve.bulk import bulk_tensor

    rows, figures = [], {"alpha": ALPHA, "growth": common.GROWTH, "samples": []}
    with record.tee() as printed:
        print(f"$ {shlex.join(common.command('size_scatter.py', argv))}")
        print(f"Periodic packings grown by g = {common.GROWTH}, rattlers out; full tensor at alpha = {ALPHA:g}, "
              "rotation free; isotropic projection\n")
        print(f"{'spheres':>8} {'seed':>4} {'contacts':>8} {'z':>6} | {'kappa':>8} {'G':>8} {'nu':>7}")
        for n in sorted(seeds):
            for seed in seeds[n]:
                net = contacts.network(packing_of(n, seed, common.stderr_log))
                t = bulk_tensor(net, ALPHA)
                kappa, G, nu = isotropic_projection(t.voigt)
                z = 2 * len(net) / net.n_spheres
                rows.append((n, seed, kappa, G, nu))
                figures["samples"].append({"n": n, "spheres": net.n_spheres, "seed": seed, "contacts": len(net),
                                           "z": z, "kappa": kappa, "G": G, "nu": nu})
                print(f"{n:>8} {seed:>4} {len(net):>8} {z:6.3f} | {kappa:8.5f} {G:8.5f} {nu:7.4f}", flush=True)
        print("\nPer size: mean +- sample standard deviation over the seeds (in units of K_n/R_0)")
        largest = max(seeds)
        ref = {q: np.mean([r[2 + k] for r in rows if r[0] == largest]) for k, q in enumerate(("kappa", "G", "nu"))}
        figures["sizes"] = []
        for n in sorted(seeds):
            values = np.array([r[2:] for r in rows if r[0] == n])
            mean = values.mean(axis=0)
            sd = values.std(axis=0, ddof=1) if len(values) > 1 else np.full(3, np.nan)
            entry = {"n": n, "seeds": len(values), "mean": dict(zip(("kappa", "G", "nu"), mean)),
                     "sd": dict(zip(("kappa", "G", "nu"), sd))}
            text = "  ".join(f"{q} {m:.5f} +- {s:.5f}" if np.isfinite(s) else f"{q} {m:.5f} (one seed)"
                             for q, m, s in zip(("kappa", "G", "nu"), mean, sd))
            if n != largest and len(values) > 1:
                standard_errors = {q: (ref[q] - m) / (s / np.sqrt(len(values)))
                                   for q, m, s in zip(("kappa", "G", "nu"), mean, sd)}
                deviations = {q: (ref[q] - m) / s for q, m, s in zip(("kappa", "G", "nu"), mean, sd)}
                entry["largest_minus_mean_in_standard_errors"] = standard_errors
                entry["largest_minus_mean_in_seed_deviations"] = deviations
                entry["largest_minus_mean_relative"] = {q: (ref[q] - m) / m for q, m in zip(("kappa", "G", "nu"), mean)}
                text += f"\n{'':>9}{largest} minus this mean: " + ", ".join(
                    f"{q} {(ref[q] - m) / m:+.2%} = {standard_errors[q]:+.1f} standard errors of the mean = "
                    f"{deviations[q]:+.1f} seed-to-seed deviations" for q, m in zip(("kappa", "G", "nu"), mean))
            figures["sizes"].append(entry)
            print(f"{n:>8} ({len(values)} seed{'s' if len(values) > 1 else ''}): {text}")
    record.finish(printed, args, figures=figures, command=common.command("size_scatter.py", argv), started=started)
    return 0


if __name__ == "__main__":
    sys.exit(main())
