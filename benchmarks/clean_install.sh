#!/usr/bin/env bash
# The real check behind tests/test_install.py: `pip install .` into an empty venv (no --system-site-packages),
# then the command on the 4-sphere FCC cell and on LAMMPS's 3000-sphere Hertz-Mindlin packing (shipped in the
# package), with the versions pinned in requirements.txt as constraints. Writes benchmarks/clean_install.txt.
# Takes 2-3 minutes with pip's cache warm (most of it unpacking scipy, sympy and matplotlib).
set -euo pipefail
cd "$(dirname "$0")/.."
python=${PYTHON:-$(command -v python3.11 || command -v python3)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -v '^-e ' requirements.txt > "$work/constraints.txt"
start=$(date +%s.%N)
"$python" -m venv "$work/venv"
"$work/venv/bin/python" -m pip install --quiet --disable-pip-version-check -c "$work/constraints.txt" . 2>&1 \
  | grep -v "is ignored: it is neither a file nor a directory" || true
installed=$(date +%s.%N)
cd "$work"  # not the source tree: the installed package, its data files included
"$work/venv/bin/python" - <<'PY' > fcc.xyz
from derivations import lattice
from derivations.packing_moduli import write_packing
import sys, tempfile, pathlib
path = write_packing(lattice.unit_cell("fcc"), pathlib.Path(tempfile.mkdtemp()) / "fcc.xyz", format="extxyz")
sys.stdout.write(path.read_text())
PY
data=$("$work/venv/bin/python" -c "from derivations.dem import hertz; print(hertz.HERTZ_DATA)")
t0=$(date +%s.%N)
"$work/venv/bin/granular-moduli" fcc.xyz --kn 1 --alpha 0.5 --quiet > fcc.txt
t1=$(date +%s.%N)
"$work/venv/bin/granular-moduli" "$data" --periodic --law hertz-mindlin --young 70e9 --poisson 0.2 --prestress \
  --fields hertz.extxyz --quiet > hertz.txt
t2=$(date +%s.%N)
cd - > /dev/null
{
  echo "# benchmarks/clean_install.sh, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "venv + pip install .: $(printf '%.0f' "$(echo "$installed - $start" | bc)") s"
  echo "installed: $("$work/venv/bin/python" -m pip list --format=freeze --disable-pip-version-check | tr '\n' ' ')"
  echo "granular-moduli fcc.xyz (4 spheres, first run, .pyc written): $(printf '%.2f' "$(echo "$t1 - $t0" | bc)") s"
  echo "granular-moduli hertz_mindlin/packing.data --law hertz-mindlin --prestress --fields (3000 spheres): $(printf '%.1f' "$(echo "$t2 - $t1" | bc)") s"
  grep -E "isotropic projection|state:" "$work/fcc.txt" "$work/hertz.txt" | sed "s|$work/||"
  echo "fields file: $(wc -l < "$work/hertz.extxyz") lines"
} | tee benchmarks/clean_install.txt
