"""The JSON record the benchmarks write beside their text output (benchmarks/record.py, issue 23).

The benchmarks are scripts, not part of the package: record.py is imported by its path.
"""
import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest

RECORD = Path(__file__).resolve().parents[1] / "benchmarks" / "record.py"


@pytest.fixture(scope="module")
def record():
    spec = importlib.util.spec_from_file_location("benchmark_record", RECORD)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


FIGURES = {"sizes": [1000, np.int64(3430)], "seconds": np.float64(1.25), "C": np.eye(2), "nan": float("nan"),
           "zero": -0.0, "met": np.bool_(True), "name": "periodic-3430-s1", "by size": {3430: (1.5, 2)}}


def test_the_record_holds_commit_machine_versions_date_command_and_figures(record, tmp_path):
    started = record.start()
    path = record.write_record(tmp_path / "bench.json", figures=FIGURES, started=started,
                               command=["python", "benchmarks/bench.py", "--sizes", "3430"])
    data = json.loads(path.read_text())
    assert {"command", "argv", "cwd", "date", "commit", "machine", "versions", "figures"} <= set(data)
    assert data["command"] == ["python", "benchmarks/bench.py", "--sizes", "3430"]
    assert set(data["commit"]) == {"sha", "short", "dirty", "changed"} and isinstance(data["commit"]["dirty"], bool)
    assert data["commit"]["sha"] is None or len(data["commit"]["sha"]) == 40
    m = data["machine"]
    assert m["cores"] >= 1 and m["memory_bytes"] > 0 and m["cpu"] and m["os"]
    assert len(m["loadavg_before"]) == 3 and len(m["loadavg_after"]) == 3
    for name in ("python", "numpy", "scipy", "pyamg", "sympy", "ase", "mkl", "pypardiso"):
        assert name in data["versions"]
    assert data["versions"]["numpy"] == np.__version__
    assert data["date"]["started"] <= data["date"]["finished"]
    f = data["figures"]
    assert f["sizes"] == [1000, 3430] and f["seconds"] == 1.25 and f["C"] == [[1.0, 0.0], [0.0, 1.0]]
    assert f["nan"] is None and f["zero"] == 0.0 and math.copysign(1, f["zero"]) == 1 and f["met"] is True
    assert f["by size"] == {"3430": [1.5, 2]} and f["name"] == "periodic-3430-s1"


def test_an_existing_record_is_not_overwritten_unless_replace(record, tmp_path):
    path = tmp_path / "bench.json"
    path.write_text("committed\n")
    with pytest.raises(FileExistsError, match="bench.json exists"):
        record.write_record(path, figures={"x": 1})
    assert path.read_text() == "committed\n"
    record.write_record(path, figures={"x": 2}, replace=True)
    assert json.loads(path.read_text())["figures"] == {"x": 2}


def test_a_table_beside_a_committed_one_goes_to_new_and_so_does_its_record(record, tmp_path):
    table = tmp_path / "bench.txt"
    assert record.publish("first\n", table, False, figures={"x": 1}, command=["b"], started=None) == table
    assert json.loads(table.with_suffix(".json").read_text())["figures"] == {"x": 1}
    target = record.publish("second\n", table, False, figures={"x": 2}, command=["b"], started=None)
    assert target == tmp_path / "bench.new.txt" and target.read_text() == "second\n"
    assert json.loads((tmp_path / "bench.new.json").read_text())["figures"] == {"x": 2}
    assert table.read_text() == "first\n" and json.loads(table.with_suffix(".json").read_text())["figures"] == {"x": 1}
    assert record.publish("third\n", table, True, figures={"x": 3}, command=["b"], started=None) == table
    assert table.read_text() == "third\n"


def test_a_figure_that_is_not_a_number_is_refused(record, tmp_path):
    with pytest.raises(TypeError, match=r"figures\['path'\]"):
        record.write_record(tmp_path / "bench.json", figures={"path": tmp_path})
    assert not (tmp_path / "bench.json").exists()
