"""The package's public face: __all__ everywhere, no private names across modules (notebooks included),
keyword-only options, a runnable example on every public function, and the stages importing only earlier stages."""
import ast
import importlib
import inspect
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest

import derivations

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted(m.name for m in pkgutil.walk_packages(derivations.__path__, "derivations.")
                 if not m.name.endswith("__main__"))
#: Options a caller passes positionally by long habit: argv of a command line, the given values of a check.
POSITIONAL_OPTIONS = {("derivations.ledger.command", "main"), ("derivations.arrays", "main"), ("derivations.dem", "main"),
                      ("derivations.measurements", "main"), ("derivations.packing", "main"),
                      ("derivations.ledger", "check"), ("derivations.ledger", "agrees"),
                      ("derivations.ledger_display", "badge"), ("derivations.dem.runs", "cached"),
                      ("derivations.packing_moduli.cli", "main"), ("derivations.coordination", "main")}


def public_functions():
    for name in MODULES:
        module = importlib.import_module(name)
        for attr in getattr(module, "__all__", []):
            obj = getattr(module, attr)
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and obj.__module__ == name:
                yield name, attr, obj


@pytest.mark.parametrize("name", MODULES)
def test_every_module_declares_all_and_it_is_true(name):
    module = importlib.import_module(name)
    assert hasattr(module, "__all__"), f"{name} has no __all__"
    missing = [n for n in module.__all__ if not hasattr(module, n)]
    assert not missing, f"{name}.__all__ names {missing}, which it does not define"
    assert len(set(module.__all__)) == len(module.__all__), f"{name}.__all__ lists a name twice"


def test_every_public_function_has_a_runnable_example():
    bare = [f"{m}.{a}" for m, a, obj in public_functions() if ">>>" not in (inspect.getdoc(obj) or "")]
    assert not bare, f"public functions without an example: {bare}"


def test_options_are_keyword_only():
    positional = []
    for m, a, obj in public_functions():
        if not inspect.isfunction(obj) or (m, a) in POSITIONAL_OPTIONS:
            continue
        options = [p.name for p in inspect.signature(obj).parameters.values()
                   if p.default is not p.empty and p.kind == p.POSITIONAL_OR_KEYWORD]
        if options:
            positional.append(f"{m}.{a}({', '.join(options)})")
    assert not positional, f"options that can be passed by position: {positional}"


def _code_of(path):
    """The Python of a module, or of a chapter's code cells (MyST text)."""
    text = path.read_text()
    if path.suffix == ".py":
        return [text]
    cells = re.findall(r"```\{code-cell\}[^\n]*\n(?:---\n.*?\n---\n)?(?::[^\n]*\n)*(.*?)\n```", text, flags=re.S)
    return ["\n".join(line for line in cell.split("\n") if not line.startswith(("%", "!"))) for cell in cells]


def _private_uses(code, own_module=None):
    """Attribute accesses m._x where m names a derivations module (imported in this code)."""
    tree = ast.parse(code)
    modules = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("derivations") or \
                isinstance(node, ast.ImportFrom) and node.level:
            for a in node.names:
                modules[a.asname or a.name] = a.name
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("derivations"):
                    modules[(a.asname or a.name).split(".")[0]] = a.name
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in modules:
            if node.attr.startswith("_") and not node.attr.startswith("__"):
                out.append(f"{node.value.id}.{node.attr}")
    return out


SOURCES = sorted((ROOT / "derivations").rglob("*.py")) + sorted((ROOT / "notebooks").glob("*.md")) \
    + sorted((ROOT / "tests").glob("*.py")) + sorted((ROOT / "book").glob("*.md"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_private_name_of_another_module_is_used(path):
    found = [use for code in _code_of(path) for use in _private_uses(code)]
    assert not found, f"{path.relative_to(ROOT)} uses private names of derivations modules: {found}"


def test_the_claims_never_load_the_ledger():
    code = "import sys, derivations.claims; print('derivations.ledger' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


#: The stages in the order of the data flow; a stage module may import only modules of earlier stages.
STAGES = ["geometry", "spheres", "lattice", "contacts", "laws", "stiffness", "boundary", "solve", "response"]
#: What sits on top of the stages: the experiments, the claims, the ledger and the tools.
LATER = {"cells", "arrays", "claims", "ledger", "measurements", "homogenize", "precompression", "packing",
         "packing_moduli", "coordination", "coordination_analysis", "loading", "slip", "dem", "rotations", "fitting",
         "show"}


def imported_modules(tree):
    """The package's modules a module's code imports, at the top or inside a function: the first name after the
    relative dots (``from .x import y`` gives x, ``from . import x, y`` gives x and y)."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level:
            if node.module:
                names.add(node.module.split(".")[0])
            else:
                names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("derivations."):
            names.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            names |= {a.name.split(".")[1] for a in node.names if a.name.startswith("derivations.")}
    return names


def stage_violations(stage, files):
    """(file, later stages it imports) for a stage's files, function-level imports included."""
    later = set(STAGES[STAGES.index(stage) + 1:]) | LATER
    out = []
    for file in files:
        bad = (imported_modules(ast.parse(file.read_text())) & later) - {stage}
        if stage == "solve":
            bad -= {"response"}  # a sweep reads nu(alpha) through the response stage's one wall-force sum
        if bad:
            out.append((file, sorted(bad)))
    return out


@pytest.mark.parametrize("stage", STAGES)
def test_a_stage_imports_only_earlier_stages(stage):
    path = ROOT / "derivations" / (stage if (ROOT / "derivations" / stage).is_dir() else f"{stage}.py")
    files = sorted(path.rglob("*.py")) if path.is_dir() else [path]
    bad = stage_violations(stage, files)
    assert not bad, f"stage {stage} imports later stages: " + "; ".join(f"{f.relative_to(ROOT)} {b}" for f, b in bad)


def test_an_upward_import_inside_a_function_is_caught(tmp_path):
    """Break it once: a stage that imports a later stage inside a function must fail the check above."""
    source = (ROOT / "derivations" / "contacts.py").read_text()
    injected = tmp_path / "contacts.py"
    injected.write_text(source + "\n\ndef _sneaky():\n    from .solve import Problem\n    return Problem\n")
    assert stage_violations("contacts", [injected]) == [(injected, ["solve"])]
    assert stage_violations("contacts", [ROOT / "derivations" / "contacts.py"]) == []


def module_graph():
    """{module: modules of the package it imports, at the top or inside a function}, relative imports resolved to
    submodules."""
    names = set(MODULES) | {"derivations"}
    graph = {}
    for name in MODULES:
        module = importlib.import_module(name)
        path = Path(module.__file__)
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        edges = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                    target = f"{base}.{node.module}" if node.module else base
                else:
                    target = node.module or ""
                if not target.startswith("derivations"):
                    continue
                for a in node.names:
                    sub = f"{target}.{a.name}"
                    edges.add(sub if sub in names else target)
            elif isinstance(node, ast.Import):
                edges |= {a.name for a in node.names if a.name.startswith("derivations")}
        graph[name] = {e for e in edges if e in names and e != name}
    return graph


def test_no_import_circle():
    """No module imports (at its top or inside a function) a module that imports it back, through any chain."""
    graph = module_graph()
    circles = []
    for start in graph:
        stack, seen = [(start, [start])], set()
        while stack:
            node, path = stack.pop()
            for nxt in graph.get(node, ()):
                if nxt == start and not (start.startswith(nxt + ".") or nxt.startswith(start + ".")):
                    circles.append(" -> ".join(path + [nxt]))
                elif nxt not in seen:
                    seen.add(nxt)
                    stack.append((nxt, path + [nxt]))
    assert not circles, f"import circles: {sorted(set(circles))[:5]}"
