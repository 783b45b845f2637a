"""What ``pip install .`` gives: every module the package imports is declared in pyproject.toml, and the command runs
with only the declared dependencies importable.

The slow, real check (an empty venv, ``pip install .``, the command on two packings) is
``benchmarks/clean_install.sh``; here the same is simulated in seconds: a subprocess in which importing any
top-level module that neither the standard library nor a declared dependency (or one of theirs) provides raises
ModuleNotFoundError, as it would in that venv. Optional speed-ups (pypardiso, PETSc) then take their fallbacks.
"""
import ast
import importlib.metadata as md
import json
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def _name(requirement):
    return re.split(r"[ ;<>=!~\[(]", requirement.strip(), maxsplit=1)[0].lower().replace("_", "-")


def distributions(requirements):
    """The distributions the requirements name, and recursively theirs (extras of theirs left out)."""
    out, todo = set(), [_name(r) for r in requirements]
    while todo:
        name = todo.pop()
        if name in out:
            continue
        out.add(name)
        try:
            requires = md.requires(name) or []
        except md.PackageNotFoundError:
            continue
        todo += [_name(r) for r in requires if "extra ==" not in r.replace("extra==", "extra ==")]
    return out


def provided_by(dists):
    """The top-level import names the installed distributions provide."""
    return {module for module, owners in md.packages_distributions().items()
            if any(_name(o) in dists for o in owners)}


#: Import names of declared distributions that are not installed in the test venv (PETSc comes from Debian).
NOT_INSTALLED = {"petsc4py": "petsc4py", "mpi4py": "mpi4py", "spheropack": "spheropack"}


def imported_top_level(path):
    """The top-level module names ``path`` imports, at any depth (function-level imports included)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def test_every_module_the_package_imports_is_declared():
    declared = set(PROJECT["dependencies"]) | {r for extra in PROJECT["optional-dependencies"].values() for r in extra}
    allowed = provided_by(distributions(declared)) | set(sys.stdlib_module_names) | {"derivations"}
    allowed |= {module for module, dist in NOT_INSTALLED.items() if dist in {_name(r) for r in declared}}
    missing = {}
    for path in sorted((ROOT / "derivations").rglob("*.py")):
        for name in imported_top_level(path) - allowed:
            missing.setdefault(name, []).append(str(path.relative_to(ROOT)))
    assert not missing, f"imported but not declared in pyproject.toml: {missing}"


BLOCKER = """
import importlib.abc, importlib.machinery, site, sys
ALLOWED = set({allowed!r})
SITE = tuple(site.getsitepackages())
class Blocked(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        top = name.split(".")[0]
        if top in ALLOWED or "." in name:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        where = (spec.origin or "") if spec else ""
        if spec is not None and (where.startswith(SITE) or any(p.startswith(SITE) for p in spec.submodule_search_locations or [])):
            raise ModuleNotFoundError(f"No module named {{top!r}} (not a declared dependency)", name=top)
        return None  # the standard library (built in, or outside site-packages)
sys.meta_path.insert(0, Blocked())
from derivations.packing_moduli.cli import main
sys.exit(main({argv!r}))
"""


def run_declared_only(argv):
    """The command, with only the standard library and the declared dependencies (and theirs) importable."""
    allowed = provided_by(distributions(PROJECT["dependencies"])) | {"derivations"}
    code = BLOCKER.format(allowed=sorted(allowed), argv=[str(a) for a in argv])
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=300)


@pytest.fixture(scope="module")
def hertz_file(tmp_path_factory):
    """An FCC crystal of 2^3 cells whose spheres overlap by 0.2 % of their radius: a packing a Hertz law loads."""
    from derivations import lattice
    from derivations.packing_moduli import write_packing

    crystal = lattice.unit_cell("fcc").repeat(2)
    path = tmp_path_factory.mktemp("install") / "fcc-overlap.xyz"
    text = write_packing(crystal, path, format="extxyz").read_text()
    path.write_text(text.replace(" 1.0\n", " 1.002\n"))
    return path


def test_the_command_runs_with_only_the_declared_dependencies(hertz_file, tmp_path):
    fields, report = tmp_path / "fields.extxyz", tmp_path / "out.json"
    run = run_declared_only([hertz_file, "--periodic", "--law", "hertz-mindlin", "--young", "70e9", "--poisson",
                             "0.2", "--prestress", "--rotation", "both", "--fields", fields, "--json"])
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["state"]["spheres"] == 32 and fields.is_file()
    kappa = [r["isotropic"]["kappa"] for r in out["results"]]
    assert all(np.isfinite(kappa)) and min(kappa) > 0
    report.write_text(run.stdout)


def test_the_multigrid_solver_runs_with_only_the_declared_dependencies(hertz_file):
    run = run_declared_only([hertz_file, "--periodic", "--kn", "1", "--alpha", "0.5", "--solver", "multigrid"])
    assert run.returncode == 0, run.stderr
    assert "multigrid" in run.stdout


def test_the_blocker_blocks():
    """Break once: a module no declared dependency provides (jsonschema, which the tests use) is refused."""
    code = BLOCKER.format(allowed=["derivations"], argv=["--help"])
    run = subprocess.run([sys.executable, "-c", code.replace("from derivations.packing_moduli.cli import main",
                                                             "import jsonschema")],
                         capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert run.returncode != 0 and "not a declared dependency" in run.stderr


def test_the_wheel_in_an_empty_venv_gives_a_working_command(tmp_path, hertz_file):
    """The wheel built from this tree, installed with its declared dependencies (the versions of requirements.txt as
    constraints, pip's cache or the registries) into a venv without site packages; the command run from outside the
    source tree on a 32-sphere Hertz-Mindlin packing. About 30 s: no bytecode compiled, no isolated build env."""
    import os
    import shutil

    source = tmp_path / "source"
    source.mkdir()
    shutil.copy(ROOT / "pyproject.toml", source)
    shutil.copytree(ROOT / "derivations", source / "derivations", ignore=shutil.ignore_patterns("__pycache__", "*.lock",
                                                                                                 "*.new.*", "*.tmp*"))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME")}
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "--quiet"]
    subprocess.run(pip + ["wheel", "--no-deps", "--no-build-isolation", str(source), "-w", str(tmp_path / "wheel")],
                   check=True, capture_output=True, text=True, env=env, timeout=300)
    (wheel,) = (tmp_path / "wheel").glob("derivations-*.whl")
    constraints = tmp_path / "constraints.txt"
    constraints.write_text("".join(line + "\n" for line in (ROOT / "requirements.txt").read_text().splitlines()
                                   if not line.startswith("-e ")))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, env=env, timeout=120)
    subprocess.run(pip + ["--python", str(venv / "bin" / "python"), "install", "--no-compile", "-c", str(constraints),
                          str(wheel)], check=True, capture_output=True, text=True, env=env, timeout=600)
    run = subprocess.run([str(venv / "bin" / "granular-moduli"), str(hertz_file), "--periodic", "--law",
                          "hertz-mindlin", "--young", "70e9", "--poisson", "0.2", "--json"],
                         capture_output=True, text=True, cwd=tmp_path, env=env, timeout=300)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["state"]["spheres"] == 32 and out["results"][0]["isotropic"]["kappa"] > 0
    where = subprocess.run([str(venv / "bin" / "python"), "-c", "import derivations; print(derivations.__file__)"],
                           capture_output=True, text=True, cwd=tmp_path, env=env, check=True).stdout
    assert where.startswith(str(venv)), where  # the installed copy ran, not the source tree
