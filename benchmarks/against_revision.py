"""The array solver now against the code of an earlier revision, side by side in one run (issue 12: "no slower").

    python benchmarks/against_revision.py                 # against 46fd076, the code before the restructuring
    python benchmarks/against_revision.py --old REV --repeat 5

The old revision is checked out into a temporary git worktree; each timing runs
in a fresh Python process (so neither version's imports or caches help the
other), old and new alternately, ``--repeat`` times. Each process builds the
BCC 27^3 array, reduces it to the octant and sweeps the 21 alphas in [0, 2]
with rotation free (the Krylov sweep), and the FCC 8^3 array the same way;
the script prints the wall time of each and the largest |nu_new - nu_old|.
Timings are printed, never asserted. ``--output PATH`` writes the printed lines to
PATH too and their JSON record (``record.py``: commit, machine, versions, every
figure) beside it, neither over an existing file unless ``--replace``.
"""
import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import record  # noqa: E402

#: Run in a child process with the tree to time first on sys.path; prints one JSON line.
CHILD = r"""
import json, sys, time
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in (getattr(f, "__module__", "") or "")
                    and "editable" not in type(f).__module__]
sys.path.insert(0, sys.argv[1])
from derivations import arrays, lattice
from derivations import solve
if hasattr(solve, "octant_problem"):
    octant = lambda atoms: solve.octant_problem(atoms, axis="x", rotation="free")
else:  # the code before the restructuring
    from derivations import sparse
    octant = lambda atoms: sparse.octant(atoms, "x", "free")
import derivations
assert derivations.__file__.startswith(sys.argv[1]), derivations.__file__
out = {}
for kind, n in (("bcc", 27), ("fcc", 8)):
    t0 = time.perf_counter()
    nu = octant(lattice.array(kind, n)).sweep(arrays.ALPHAS, method="krylov")
    out[f"{kind}{n}"] = {"seconds": time.perf_counter() - t0, "nu": [float(x) for x in nu]}
print(json.dumps(out))
"""


def run(tree):
    result = subprocess.run([sys.executable, "-c", CHILD, str(tree)], capture_output=True, text=True)
    if result.returncode:
        raise SystemExit(f"the timing run in {tree} failed:\n{result.stderr}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def report(args, times, runs):
    """Print the comparison of ``times`` (label -> one dict per run) and the last ``runs``; its figures."""
    old_commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", args.old], capture_output=True, text=True)
    figures = {"old": args.old, "old_commit": old_commit.stdout.strip() or None, "repeat": args.repeat, "alphas": 21,
               "cases": []}
    print(f"octant + Krylov sweep of 21 alphas, rotation free; {args.repeat} runs each, alternating; "
          f"old = {args.old}, new = the working tree")
    for case in ("bcc27", "fcc8"):
        old = [r[case]["seconds"] for r in times["old"]]
        new = [r[case]["seconds"] for r in times["new"]]
        diff = max(abs(a - b) for a, b in zip(runs["old"][case]["nu"], runs["new"][case]["nu"]))
        print(f"  {case}: old median {statistics.median(old):.2f} s (min {min(old):.2f}), "
              f"new median {statistics.median(new):.2f} s (min {min(new):.2f}); max |nu_new - nu_old| = {diff:.1e}")
        figures["cases"].append({"case": case, "old_seconds": old, "new_seconds": new,
                                 "old_median_seconds": statistics.median(old), "old_min_seconds": min(old),
                                 "new_median_seconds": statistics.median(new), "new_min_seconds": min(new),
                                 "max_nu_difference": diff})
    return figures


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--old", default="46fd076", help="the git revision to compare with (default: 46fd076)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each version, alternating (default: 3)")
    record.add_output_options(parser)
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error(f"--repeat {args.repeat}: at least 1")
    record.check_output(parser, args)
    started = record.start()
    with tempfile.TemporaryDirectory() as folder:
        old_tree = Path(folder) / "old"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(old_tree), args.old],
                       check=True, capture_output=True)
        try:
            times = {"old": [], "new": []}
            runs = {}
            for _ in range(args.repeat):
                for label, tree in (("old", old_tree), ("new", ROOT)):
                    runs[label] = run(tree)
                    times[label].append(runs[label])
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(old_tree)], check=True)
    with record.tee() as printed:
        figures = report(args, times, runs)
    record.finish(printed, args, figures=figures, started=started,
                  command=["python", "benchmarks/against_revision.py", *argv])


if __name__ == "__main__":
    main()
