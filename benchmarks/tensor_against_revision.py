"""The full tensor now against an earlier revision's code, side by side (issue 23: "no slower").

    .venv/bin/python benchmarks/tensor_against_revision.py OLD_TREE [--repeat 3]

OLD_TREE is a checkout of the old revision (``git worktree add /tmp/oldtree 2c60cc1``). Each timing
is a fresh process with the tree to time first on ``sys.path``: it grows periodic-3430-s1 by
g = 0.02 and times ``stiffness_tensors(packing, [0.5, 1.0])`` (rotation free, the direct solver),
old and new alternately. Prints the seconds of each run and the largest relative difference of
the tensors. Timings are printed, never asserted.
"""
import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHILD = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
import numpy as np
from derivations import packing
from derivations.packing_moduli import stiffness_tensors
spec = packing.specimen("periodic-3430-s1", 0.02)
if hasattr(packing, "specimen_packing"):
    target = packing.specimen_packing(spec)
else:  # before issue 23: ase Atoms read into the tool's form
    from derivations.packing_moduli.readers import as_packing
    target = as_packing(packing.to_atoms(spec))
start = time.perf_counter()
t = stiffness_tensors(target, [0.5, 1.0], rotation="free")
print(json.dumps({"seconds": time.perf_counter() - start, "C": np.asarray(t.voigt).tolist()}))
"""


def run(tree):
    out = subprocess.run([sys.executable, "-c", CHILD, str(tree)], capture_output=True, text=True, check=True,
                         cwd="/")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None):
    parser = argparse.ArgumentParser(allow_abbrev=False, description=__doc__.splitlines()[0])
    parser.add_argument("old_tree", type=Path)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    if not (args.old_tree / "derivations" / "__init__.py").is_file():
        parser.error(f"{args.old_tree}: not a checkout of the project (no derivations/__init__.py)")
    times, tensors = {"old": [], "new": []}, {}
    for _ in range(args.repeat):
        for name, tree in (("old", args.old_tree), ("new", ROOT)):
            result = run(tree)
            times[name].append(result["seconds"])
            tensors[name] = result["C"]
    import numpy as np

    old, new = np.array(tensors["old"]), np.array(tensors["new"])
    for name in ("old", "new"):
        print(f"  {name}: " + ", ".join(f"{s:.2f}" for s in times[name])
              + f" s; median {statistics.median(times[name]):.2f} s")
    print(f"  max |C_new - C_old| / max |C_old| = {np.abs(new - old).max() / np.abs(old).max():.1e}")


if __name__ == "__main__":
    main()
