"""Bad input files, command lines and DEM settings: each is refused with a message that names it (issue 13).

Stored specimens (npz and specimens.json), the caches (measurements.json, rotations.npz, arrays.json, dem.json),
the command lines of packing, measurements, arrays and dem (no rebuild is ever run: the rebuild functions are
monkeypatched), and the settings of the DEM writer. Every test of a refusal also checks an edge value that is
accepted, so it could fail.
"""
import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from derivations import arrays, dem, lattice, measurements, packing, rotations, spheres
from derivations.validate import InvalidFile

DATA = Path(packing.__file__).resolve().parents[1] / "data"


def digest_of_data():
    return {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(DATA.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def committed_data():
    return digest_of_data()


@pytest.fixture(autouse=True)
def data_untouched(committed_data):
    """No test of this module writes, adds or changes a file under derivations/data/."""
    yield
    assert digest_of_data() == committed_data, "a test wrote under derivations/data/"


# ------------------------------------------------------------------ stored specimens (npz)


def stack_arrays(**changes):
    """The arrays of a valid stored configuration: 8 unit spheres stacked 2 x 2 x 2 in a box of edge 4."""
    arrays_ = {"positions": 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T, "n": 8, "container": "box", "seed": 0,
               "L": 4.0, "R0": 1.0, "growth_rate": 0.02, "status": "jammed"}
    arrays_.update(changes)
    return {k: v for k, v in arrays_.items() if v is not None}


def written(folder, name="sc-8", **changes):
    path = folder / f"{name}.npz"
    np.savez_compressed(path, **stack_arrays(**changes))
    return path


def test_a_valid_stored_configuration_loads(tmp_path):
    config = packing.read_configuration(written(tmp_path))
    assert config.n == 8 and config.name == "sc-8"
    touching = stack_arrays()["positions"].copy()
    touching[1, 2] -= 2 * 0.5e-6  # closer by half the tolerance: still accepted
    assert packing.read_configuration(written(tmp_path, positions=touching)).n == 8


def test_a_missing_configuration_file_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="nothing.npz"):
        packing.read_configuration(tmp_path / "nothing.npz")


@pytest.mark.parametrize("content, problem", [
    (b"", "it is empty"),
    (b"positions: 1 2 3\n", "not an npz archive"),
])
def test_an_empty_or_foreign_file_is_named(tmp_path, content, problem):
    path = tmp_path / "box-3430-s1.npz"
    path.write_bytes(content)
    with pytest.raises(InvalidFile, match=problem) as error:
        packing.load_configuration("box-3430-s1", tmp_path)
    assert error.value.path == path and str(path) in str(error.value)


def test_a_truncated_archive_is_named(tmp_path):
    whole = (packing.SPECIMEN_DIR / "box-3430-s1.npz").read_bytes()
    path = tmp_path / "box-3430-s1.npz"
    path.write_bytes(whole[: len(whole) // 2])
    with pytest.raises(InvalidFile, match="box-3430-s1.npz: it is (not an npz archive|truncated)"):
        packing.load_configuration("box-3430-s1", tmp_path)


def test_a_single_array_is_not_a_configuration(tmp_path):
    path = tmp_path / "single.npz"
    with open(path, "wb") as out:
        np.save(out, np.zeros((8, 3)))
    with pytest.raises(InvalidFile, match="single array"):
        packing.read_configuration(path)


@pytest.mark.parametrize("changes, problem", [
    ({"positions": None}, "it has no array 'positions'"),
    ({"R0": None}, "it has no array 'R0'"),
    ({"positions": np.zeros((7, 3)) + 1}, r"positions has shape \(7, 3\).*\(8, 3\)"),
    ({"positions": np.ones((8, 2))}, r"positions has shape \(8, 2\)"),
    ({"n": 0}, "n = .* must be a whole number >= 1"),
    ({"n": 8.0}, "n = .* must be a whole number"),
    ({"L": float("inf")}, "L = .* must be a finite number > 0"),
    ({"R0": float("nan")}, "R0 = .* must be a finite number > 0"),
    ({"R0": -1.0}, "R0 = .* must be a finite number > 0"),
    ({"container": "sphere"}, "container = 'sphere' is not one of"),
])
def test_a_configuration_missing_or_bad_arrays_is_named(tmp_path, changes, problem):
    path = written(tmp_path, **changes)
    with pytest.raises(InvalidFile, match=problem) as error:
        packing.read_configuration(path)
    assert str(path) in str(error.value)


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_non_finite_positions_are_named_with_their_sphere(tmp_path, bad):
    positions = stack_arrays()["positions"].copy()
    positions[5, 1] = bad
    with pytest.raises(InvalidFile, match="sphere 5 has a centre that is not finite"):
        packing.read_configuration(written(tmp_path, positions=positions))


def test_a_sphere_through_the_box_wall_is_named(tmp_path):
    positions = stack_arrays()["positions"].copy()
    positions[3, 0] = 0.5
    with pytest.raises(InvalidFile, match="sphere 3 has its centre x = 0.5"):
        packing.read_configuration(written(tmp_path, positions=positions))


def test_overlapping_spheres_are_named_with_the_pair_and_by_how_much(tmp_path):
    positions = stack_arrays()["positions"].copy()
    positions[1, 2] -= 0.01  # spheres 0 and 1 (along z) now overlap by 0.01
    with pytest.raises(InvalidFile, match=r"spheres 0 and 1 overlap by 0.01 \(centre distance 1.99 < 2 R0"):
        packing.read_configuration(written(tmp_path, positions=positions))


def test_an_overlap_in_a_stored_specimen_is_caught_on_load(tmp_path):
    """The check runs on load, not only on a rebuild: a stored specimen with two spheres pushed together."""
    with np.load(packing.SPECIMEN_DIR / "box-3430-s1.npz") as f:
        stored = dict(f)
    p = stored["positions"]
    i, j, _ = packing.pairs_within(p, float(stored["L"]), False, 2.0 * (1 + 1e-6))
    a, b = int(i[0]), int(j[0])
    p[b] = p[a] + (p[b] - p[a]) * 0.999  # 0.1 % closer
    np.savez_compressed(tmp_path / "box-3430-s1.npz", **stored)
    with pytest.raises(InvalidFile, match=f"spheres {a} and {b} overlap by 0.002"):
        packing.load_configuration("box-3430-s1", tmp_path)


def test_a_count_other_than_the_index_is_named(tmp_path):
    with np.load(packing.SPECIMEN_DIR / "box-3430-s1.npz") as f:
        stored = dict(f)
    stored["positions"], stored["n"] = stored["positions"][:-1], np.int64(3429)
    np.savez_compressed(tmp_path / "box-3430-s1.npz", **stored)
    with pytest.raises(InvalidFile, match="it holds 3429 spheres .*the index has box-3430-s1 = 3430 spheres"):
        packing.load_configuration("box-3430-s1", tmp_path)


def test_saving_a_configuration_is_atomic(tmp_path, monkeypatch):
    config = packing.read_configuration(written(tmp_path))
    before = (tmp_path / "sc-8.npz").read_bytes()

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez_compressed", broken)
    with pytest.raises(OSError, match="disk full"):
        packing.save_configuration(config, directory=tmp_path)
    assert (tmp_path / "sc-8.npz").read_bytes() == before and sorted(p.name for p in tmp_path.iterdir()) == ["sc-8.npz"]


# ------------------------------------------------------------------ the index specimens.json


@pytest.fixture
def index_copy(tmp_path):
    return json.loads(packing.INDEX_FILE.read_text()), tmp_path / "specimens.json"


def test_the_committed_index_is_accepted():
    assert len(packing.stored_specimens()) == 56


@pytest.mark.parametrize("change, problem", [
    (lambda d: d.pop("growths"), "keys growths, protocol, specimens"),
    (lambda d: d["specimens"].pop(), "it lists 55 specimens; the index has 56 .* missing box-29660-s3-g0.12"),
    (lambda d: d["specimens"][3].pop("beta_D3"), r"row 3 \('box-3430-s1-g0.02'\) must have the fields .*beta_D3"),
    (lambda d: d["specimens"][3].update(beta_D3=float("nan")), "row 3 .*beta_D3 = nan must be a finite number"),
    (lambda d: d["specimens"][0].update(n=3431), "row 0 .*n = 3431, box, seed 1, but box-3430-s1 has 3430 spheres"),
    (lambda d: d["specimens"][0].update(rattlers=2.5), "rattlers = 2.5 must be a whole number"),
    (lambda d: d["specimens"][1].update(name="box-3430-s1-g0"), "name 'box-3430-s1-g0' must be box-3430-s1-g0.005"),
    (lambda d: d.update(growths=[0.0]), "growths = .* the package's are"),
])
def test_a_bad_index_is_named(index_copy, change, problem):
    data, path = index_copy
    change(data)
    path.write_text(json.dumps(data))
    with pytest.raises(InvalidFile, match=problem) as error:
        packing.stored_specimens(index_file=path)
    assert str(path) in str(error.value)


def test_a_truncated_index_is_named(index_copy):
    _, path = index_copy
    text = packing.INDEX_FILE.read_text()
    path.write_text(text[: len(text) // 3])
    with pytest.raises(InvalidFile, match="specimens.json: it is not valid JSON"):
        packing.stored_specimens(index_file=path)
    with pytest.raises(FileNotFoundError, match="no-index.json"):
        packing.stored_specimens(index_file=path.with_name("no-index.json"))


# ------------------------------------------------------------------ measurements.json and rotations.npz


@pytest.fixture(scope="module")
def one_row():
    return json.loads(json.dumps(measurements.cached("box-3430-s1", 0.02)))


def cache_with(path, row, **top):
    data = {"alphas": list(row["alphas"]), "specimens": {f"{row['name']}-g{row['g']:g}": row}}
    data.update(top)
    path.write_text(json.dumps(data))
    return path


def test_a_valid_measurement_cache_is_accepted(tmp_path, one_row):
    path = cache_with(tmp_path / "m.json", one_row)
    assert measurements.cached("box-3430-s1", 0.02, path=path)["spheres"] == 3403
    assert len(measurements.read_cache()["specimens"]) == 44


def test_a_missing_or_broken_measurement_cache_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="none.json is missing: run python -m derivations.measurements"):
        measurements.read_cache(path=tmp_path / "none.json")
    (tmp_path / "m.json").write_text('{"alphas": [0.0, 0.1], "specimens": {')
    with pytest.raises(InvalidFile, match="m.json: it is not valid JSON"):
        measurements.read_cache(path=tmp_path / "m.json")
    (tmp_path / "m.json").write_text('{"alphas": [0.0], "rows": {}}')
    with pytest.raises(InvalidFile, match="keys alphas, specimens; it has \\['alphas', 'rows'\\]"):
        measurements.read_cache(path=tmp_path / "m.json")


def corrupt(row, field, value):
    row = json.loads(json.dumps(row))
    if callable(value):
        value(row)
    else:
        row[field] = value
    return row


@pytest.mark.parametrize("field, value, problem", [
    ("spheres", -1, "spheres = -1 must be a whole number"),
    ("g", 0.3, "g = 0.3 is not one of the growths"),
    ("name", "box-1-s9", "name = 'box-1-s9' is not a stored configuration"),
    ("omega_ratio", [1.5, 2.0], "omega_ratio = .* must be 3 finite ratios"),
    ("forces_free", lambda r: r["forces_free"][1].pop(), "forces_free must hold 3 loads x 21 alphas"),
    ("forces_free", lambda r: r["forces_free"][2][7].__setitem__(0, float("nan")),
     r"forces_free, load 2, alpha = 0.7: \[nan, .* must be 3 finite wall forces"),
    ("forces_prohibited", lambda r: r["forces_prohibited"][0].__setitem__(0, None),
     "forces_prohibited, load 0, alpha = 0.0: None must be 3 finite"),
    ("clusters", lambda r: r["clusters"]["2.0"].update(neighbour_fraction=1.5),
     r"clusters\['2.0'\]\['neighbour_fraction'\] = 1.5 must be a fraction in \[0, 1\]"),
    ("seconds_free", lambda r: r.pop("seconds_free"), r"it must have the fields .*missing \['seconds_free'\]"),
])
def test_a_bad_measurement_row_is_named(tmp_path, one_row, field, value, problem):
    path = cache_with(tmp_path / "m.json", corrupt(one_row, field, value))
    with pytest.raises(InvalidFile, match=f"m.json: specimen '[^']+': {problem}"):
        measurements.read_cache(path=path)


def test_a_row_under_another_key_is_named(tmp_path, one_row):
    path = tmp_path / "m.json"
    path.write_text(json.dumps({"alphas": one_row["alphas"], "specimens": {"box-3430-s1-g0.05": one_row}}))
    with pytest.raises(InvalidFile, match="stored under 'box-3430-s1-g0.05', but its name and g give"):
        measurements.read_cache(path=path)


def test_a_rebuild_into_a_broken_cache_is_refused_before_measuring(tmp_path, monkeypatch):
    monkeypatch.setattr(measurements, "measure", lambda *a, **k: pytest.fail("measured"))
    (tmp_path / "m.json").write_text("[]")
    with pytest.raises(InvalidFile, match="m.json: it must be a JSON object, not list"):
        measurements.rebuild_cache(path=tmp_path / "m.json", rotations_path=tmp_path / "r.npz")


def test_bad_rotation_files_are_named(tmp_path, one_row):
    path = tmp_path / "rotations.npz"
    path.write_bytes(b"not a zip")
    with pytest.raises(InvalidFile, match="rotations.npz: it is not a readable npz archive"):
        measurements.stored_rotations("box-3430-s1", 0.02, path=path)
    np.savez_compressed(path, **{"box-3430-s1-g0.02": np.array([1.0, np.nan], np.float32)})
    with pytest.raises(InvalidFile, match="box-3430-s1-g0.02: sphere 1 has .*nan"):
        measurements.stored_rotations("box-3430-s1", 0.02, path=path)
    with pytest.raises(InvalidFile, match="sphere 1 has"):  # nothing is added to a broken file
        measurements.store_rotations("box-3430-s1", 0.02, [1.0, 2.0], path=path)
    path.unlink()
    with pytest.raises(ValueError, match="hold 2 values; the specimen has 3403 spheres in measurements.json"):
        measurements.store_rotations("box-3430-s1", 0.02, [1.0, 2.0], path=path)  # the committed cache: 3403
    measurements.store_rotations("box-3430-s1", 0.02, [1.0, 2.0], path=path, spheres=2)  # as the rebuild stores
    with pytest.raises(InvalidFile, match="has 2 rotations, but measurements.json measured 3403 spheres"):
        measurements.stored_rotations("box-3430-s1", 0.02, path=path)
    cache_with(tmp_path / "measurements.json", {**one_row, "spheres": 2})  # the cache beside it is the reference
    assert measurements.stored_rotations("box-3430-s1", 0.02, path=path).tolist() == [1.0, 2.0]
    with pytest.raises(ValueError, match="one finite"):
        measurements.store_rotations("box-3430-s1", 0.02, [1.0, -2.0], path=path)


# ------------------------------------------------------------------ arrays.json and dem.json


@pytest.fixture(scope="module")
def arrays_data():
    return json.loads(arrays.CACHE_FILE.read_text())


def first_sweep(data):
    return next(iter(data["sweeps"].values()))


@pytest.mark.parametrize("change, problem", [
    (lambda d: d.update(version=2), "version = 2, this package reads version 1"),
    (lambda d: d.pop("command"), "keys command, sweeps, version"),
    (lambda d: first_sweep(d)["nu"].pop(), "it has 20 nu for 21 alphas"),
    (lambda d: first_sweep(d)["nu"].__setitem__(4, float("inf")), "nu at alpha = 0.4 is inf"),
    (lambda d: first_sweep(d).update(n=2), "stored under the key of other inputs"),
    (lambda d: first_sweep(d).update(kind="hcp"), "kind = 'hcp' is not a lattice"),
])
def test_a_bad_arrays_cache_is_named(tmp_path, arrays_data, change, problem):
    data = json.loads(json.dumps(arrays_data))
    change(data)
    path = tmp_path / "arrays.json"
    path.write_text(json.dumps(data))
    with pytest.raises(InvalidFile, match=problem) as error:
        arrays.cached("fcc", 1, "free", path=path)
    assert str(path) in str(error.value)


def test_the_arrays_cache_accepts_a_copy_and_refuses_bad_json(tmp_path, arrays_data):
    path = tmp_path / "arrays.json"
    path.write_text(json.dumps(arrays_data))
    assert len(arrays.cached("fcc", 1, "free", path=path)[1]) == 21
    path.write_text(arrays.CACHE_FILE.read_text()[:-200])
    with pytest.raises(InvalidFile, match="arrays.json: it is not valid JSON"):
        arrays.read_cache(path=path)


@pytest.mark.parametrize("change, problem", [
    (lambda d: d[next(iter(d))].update(nu=float("nan")), "nu = nan must be a finite number"),
    (lambda d: d[next(iter(d))].pop("ke"), r"missing fields \['ke'\]"),
    (lambda d: d[next(iter(d))]["dF"].pop(), "dF = .* must be 3 finite wall forces"),
    (lambda d: d.update({'{"kind": "fcc", "n": 1, "alpha": 0.5, "rotation": "free"}': d[next(iter(d))]}),
     "not in the canonical form"),
    (lambda d: d.update({'{"alpha": 0.5, "damping": 1, "kind": "fcc", "n": 1, "rotation": "free"}': d[next(iter(d))]}),
     r"unknown settings \['damping'\]"),
])
def test_a_bad_dem_cache_is_named(tmp_path, change, problem):
    data = json.loads(dem.CACHE.read_text())
    change(data)
    path = tmp_path / "dem.json"
    path.write_text(json.dumps(data))
    with pytest.raises(InvalidFile, match=problem) as error:
        dem.cached("fcc", 1, "free", 0.5, path=path)
    assert str(path) in str(error.value)


def test_a_dem_cache_copy_is_accepted(tmp_path):
    path = tmp_path / "dem.json"
    shutil.copy(dem.CACHE, path)
    assert dem.cached("fcc", 1, "free", 0.5, path=path) == dem.cached("fcc", 1, "free", 0.5)
    dem.cached("fcc", 1, "free", 0.5, path=path)["nu"] = 0.0  # a caller's change does not reach the next reader
    assert dem.cached("fcc", 1, "free", 0.5, path=path)["nu"] != 0.0


# ------------------------------------------------------------------ command lines


def exit_status(main, argv):
    with pytest.raises(SystemExit) as stop:
        main(argv)
    return stop.value.code


@pytest.mark.parametrize("main, argv, message", [
    (measurements.main, ["--rebuild"], "unrecognized arguments: --rebuild"),
    (measurements.main, ["--only", "box-3430-s1"], "--only NAME needs --rebuild-cache"),
    (measurements.main, ["--resume"], "--resume needs --rebuild-cache"),
    (measurements.main, ["--replace"], "--replace needs --rebuild-cache"),
    (measurements.main, ["--rebuild-cache", "--only"], "expected at least one argument"),
    (packing.main, ["--stat"], "unrecognized arguments: --stat"),
    (packing.main, ["--reb"], "unrecognized arguments: --reb"),
    (packing.main, ["--only", "box-3430-s1"], "--only NAME needs --rebuild"),
    (packing.main, ["--replace"], "--replace needs --rebuild or --statistics"),
    (packing.main, ["--rebuild", "--statistics"], "not both"),
    (packing.main, ["--rebuild", "--only", "box-1-s9"], r"unknown configurations \['box-1-s9'\]"),
    (arrays.main, ["--rebuild"], "unrecognized arguments: --rebuild"),
    (arrays.main, ["--replace"], "--replace needs --rebuild-cache"),
    (dem.main, ["--rebuild"], "unrecognized arguments: --rebuild"),
    (dem.main, ["--replace"], "--replace needs --rebuild-cache"),
    (dem.main, ["--write-input", "/nonexistent-folder/in.fcc"], "folder '/nonexistent-folder' does not exist"),
])
def test_command_line_misuse_exits_2_with_a_message(monkeypatch, capsys, main, argv, message):
    for module in (measurements, packing, arrays, dem):
        monkeypatch.setattr(module, "rebuild_cache" if hasattr(module, "rebuild_cache") else "rebuild",
                            lambda **k: pytest.fail("a rebuild started"))
    monkeypatch.setattr(packing, "write_index", lambda **k: pytest.fail("the index was rewritten"))
    assert exit_status(main, argv) == 2
    assert __import__("re").search(message, capsys.readouterr().err)


@pytest.mark.parametrize("main", [measurements.main, packing.main, arrays.main, dem.main])
def test_a_command_line_with_nothing_to_do_prints_its_usage_and_fails(capsys, main):
    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: python -m derivations.") and "nothing to do" in err


def test_python_m_exits_2_when_given_nothing_to_do():
    for module in ("derivations.packing", "derivations.dem"):
        run = subprocess.run([sys.executable, "-m", module], capture_output=True, text=True,
                             cwd=Path(__file__).resolve().parents[1])
        assert run.returncode == 2 and "usage:" in run.stderr, module


def test_the_measurement_rebuild_writes_beside_the_committed_cache_unless_replace(monkeypatch, capsys):
    calls = []

    def fake(**kwargs):
        calls.append(kwargs)
        return {"alphas": [], "specimens": {}}

    monkeypatch.setattr(measurements, "rebuild_cache", fake)
    assert measurements.main(["--rebuild-cache", "--only", "box-3430-s1", "--resume"]) == 0
    assert calls[-1]["path"] == measurements.NEW_CACHE_FILE and calls[-1]["path"].name == "measurements.new.json"
    assert calls[-1]["rotations_path"].name == "rotations.new.npz"
    assert calls[-1]["only"] == ["box-3430-s1"] and calls[-1]["resume"] is True
    assert "measurements.new.json" in capsys.readouterr().out
    assert measurements.main(["--rebuild-cache", "--replace"]) == 0
    assert calls[-1]["path"] == measurements.CACHE_FILE and calls[-1]["rotations_path"] == measurements.ROTATIONS_FILE


def test_packing_statistics_never_rewrites_the_committed_index_unasked(tmp_path, monkeypatch, capsys):
    written_to = []

    def fake(*, index_file, directory=packing.SPECIMEN_DIR):
        written_to.append(index_file)
        shutil.copy(packing.INDEX_FILE, tmp_path / "specimens.new.json")

    monkeypatch.setattr(packing, "write_index", fake)
    monkeypatch.setattr(packing, "NEW_INDEX_FILE", tmp_path / "specimens.new.json")
    assert packing.main(["--statistics"]) == 0
    assert written_to == [tmp_path / "specimens.new.json"]
    assert "identical to the committed" in capsys.readouterr().out
    assert packing.main(["--statistics", "--replace"]) == 0 and written_to[-1] == packing.INDEX_FILE


def test_packing_rebuild_writes_into_a_new_folder_unless_replace(tmp_path, monkeypatch, capsys):
    calls = []

    def fake(*, names, directory):
        calls.append((names, directory))
        for name in names:
            shutil.copy(packing.SPECIMEN_DIR / f"{name}.npz", directory / f"{name}.npz")

    monkeypatch.setattr(packing, "rebuild", fake)
    monkeypatch.setattr(packing, "NEW_DIR", tmp_path)
    assert packing.main(["--rebuild", "--only", "box-3430-s1"]) == 0
    assert calls == [(["box-3430-s1"], tmp_path)]
    out = capsys.readouterr().out
    assert "box-3430-s1.npz, identical to the committed" in out and "the index was not written" in out
    monkeypatch.setattr(packing, "rebuild", lambda *, names, directory: calls.append((names, directory)))
    packing.main(["--rebuild", "--replace", "--only", "box-3430-s2"])
    assert calls[-1] == (["box-3430-s2"], packing.SPECIMEN_DIR)


def test_the_arrays_and_dem_rebuilds_write_beside_the_committed_cache(tmp_path, monkeypatch, capsys):
    paths = []

    def fake_arrays(*, path):
        paths.append(path)
        shutil.copy(arrays.CACHE_FILE, path)

    monkeypatch.setattr(arrays, "rebuild_cache", fake_arrays)
    monkeypatch.setattr(arrays, "NEW_CACHE_FILE", tmp_path / "arrays.new.json")
    assert arrays.main(["--rebuild-cache"]) == 0 and paths == [tmp_path / "arrays.new.json"]
    assert "identical to the committed arrays.json" in capsys.readouterr().out
    monkeypatch.setattr(dem, "rebuild_cache", lambda *, path: paths.append(path) or {})
    assert dem.main(["--rebuild-cache"]) == 0 and paths[-1] == dem.NEW_CACHE and paths[-1].name == "dem.new.json"
    assert dem.main(["--rebuild-cache", "--replace"]) == 0 and paths[-1] == dem.CACHE
    assert dem.main(["--write-input", str(tmp_path / "in.fcc")]) == 0
    assert (tmp_path / "in.fcc").read_text() == dem.lammps_input(lattice.cell("fcc"))


def test_an_unknown_configuration_is_refused_before_a_rebuild():
    with pytest.raises(ValueError, match=r"unknown configurations \['box-1-s9'\]"):
        packing.rebuild(names=["box-1-s9"])


# ------------------------------------------------------------------ the DEM writer's settings


@pytest.mark.parametrize("settings, message", [
    ({"damping_ratio": 0}, "damping_ratio = 0 is out of range"),
    ({"damping_ratio": -0.3}, "damping_ratio = -0.3 is out of range"),
    ({"damping_ratio": 1.5}, "damping_ratio = 1.5 is out of range"),
    ({"damping_ratio": float("nan")}, "damping_ratio = nan must be a finite number"),
    ({"viscous": -0.02}, "viscous = -0.02 is out of range"),
    ({"load_steps": -2000}, "load_steps = -2000 is out of range"),
    ({"load_steps": 0}, "load_steps = 0 is out of range"),
    ({"load_steps": 2.5}, "load_steps = 2.5 must be a whole number"),
    ({"load_steps": True}, "load_steps = True must be a whole number"),
    ({"relax_steps": -1}, "relax_steps = -1 is out of range"),
    ({"relax_steps": 10.5}, "relax_steps = 10.5 must be a whole number"),
    ({"steps_per_period": 0}, "steps_per_period = 0 is out of range"),
    ({"steps_per_period": float("inf")}, "steps_per_period = inf must be a whole number"),
    ({"K_n": -1.0}, "K_n = -1.0 is out of range"),
    ({"K_n": float("inf")}, "K_n = inf must be a finite number"),
    ({"alpha": -0.5}, "alpha = -0.5 is out of range"),
    ({"mu": 0}, "mu = 0 is out of range"),
    ({"mu": float("nan")}, "mu = nan must be a finite number"),
    ({"overlap": 0}, "overlap = 0 is out of range"),
    ({"overlap": float("inf")}, "overlap = inf must be a finite number"),
    ({"increment": -1e-7}, "increment = -1e-07 is out of range"),
    ({"increment": 2e-5}, "increment = 2e-05 must be smaller than the overlap"),
    ({"axis": 1.5}, "axis = 1.5 must be a whole number"),
    ({"axis": True}, "axis = True must be a whole number"),
    ({"axis": -1}, "axis = -1 is out of range"),
    ({"K_n": "1"}, "K_n = '1' must be a real number, not str"),
    ({"dampng_ratio": 0.3}, "unknown setting 'dampng_ratio' \\(did you mean 'damping_ratio'\\?\\)"),
    ({"steps": 10}, "unknown setting 'steps'"),
    ({"load_steps": 2**1023, "steps_per_period": 1}, "the loading velocity .* is out of range"),
])
def test_a_bad_dem_setting_is_refused_and_named(settings, message):
    with pytest.raises(ValueError, match=message):
        dem.lammps_input(lattice.cell("fcc"), **settings)


def test_the_dem_settings_edge_values_are_accepted():
    text = dem.lammps_input(lattice.cell("fcc"), alpha=0, mu=1e4, damping_ratio=1, viscous=0, relax_steps=0,
                            load_steps=2000.0, steps_per_period=1, axis=2)
    assert "run 2000\n" in text and "run 0\n" in text and "fix drag all viscous 0\n" in text
    assert dem.check_settings(lattice.cell("fcc"), increment=1.9999e-5)["increment"] == 1.9999e-5


def test_a_dem_run_with_a_bad_setting_stops_before_lammps_starts(monkeypatch):
    monkeypatch.setattr(dem.runs, "_load_lammps", lambda: pytest.fail("LAMMPS started"))
    with pytest.raises(ValueError, match="relax_steps = -6000"):
        dem.run(lattice.cell("fcc"), relax_steps=-6000)


def test_an_overlap_that_touches_second_neighbours_is_refused():
    """The BCC cell's second neighbours are 4R/sqrt3 - 2R = 0.309 R apart: an overlap above that adds contacts."""
    with pytest.raises(ValueError, match=r"overlap = 0.35 brings 12 pairs into contact .* choose overlap < 0.309"):
        dem.lammps_input(lattice.cell("bcc"), overlap=0.35, increment=0.001)
    assert "diameter 2.3\n" in dem.lammps_input(lattice.cell("bcc"), overlap=0.3, increment=0.001)


def test_unequal_radii_are_refused():
    crystal = lattice.cell("fcc")
    as_file = spheres.packing(crystal.positions, 1.0, cell=crystal.cell, periodic=False, walls=crystal.walls)
    assert dem.lammps_input(as_file) == dem.lammps_input(crystal)  # equal radii = R: the same input
    radii = np.ones(len(crystal))
    radii[3] = 1.2
    with pytest.raises(ValueError, match="unequal radii 1 to 1.2"):
        dem.lammps_input(spheres.packing(crystal.positions, radii, cell=crystal.cell, periodic=False))


def test_spheres_that_are_not_at_rest_are_refused_with_the_reason():
    """A random specimen's pre-compressed contacts do not balance; a periodic one has no walls; a stack at rest passes."""
    box = packing.specimen_packing(packing.specimen("box-3430-s1", 0.02))
    with pytest.raises(ValueError, match="not at rest: sphere [0-9]+ carries a net contact force .*random specimen"):
        dem.lammps_input(box)
    periodic = packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.0))
    with pytest.raises(ValueError, match="periodic: .* a periodic specimen has none"):
        dem.lammps_input(periodic)
    stack = packing.Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    atoms = packing.specimen_packing(packing.Specimen(stack, 0.0))  # a 'random' set in equilibrium: accepted
    assert dem.lammps_input(atoms).count("create_atoms") == 8


def test_bad_sphere_sets_are_refused():
    with pytest.raises(ValueError, match="the DEM input: expected a spheres.Packing"):
        dem.lammps_input(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="this packing is periodic"):
        dem.lammps_input(lattice.unit_cell("fcc"))


def test_write_input_is_atomic_and_names_a_missing_folder(tmp_path):
    path = dem.write_input(lattice.cell("sc"), tmp_path / "sc.in")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sc.in"]
    with pytest.raises(ValueError, match="damping_ratio"):
        dem.write_input(lattice.cell("fcc"), path, damping_ratio=-1)
    assert path.read_text() == dem.lammps_input(lattice.cell("sc"))  # the refused write left the file alone
    with pytest.raises(ValueError, match="no-folder' does not exist"):
        dem.write_input(lattice.cell("sc"), tmp_path / "no-folder" / "sc.in")


# ------------------------------------------------------------------ rotations


@pytest.mark.parametrize("values, message", [
    ([], "values is empty"), ([1.0, np.nan], "values must be finite: entry 1 is nan"),
    ([1.0, -2.0], "sphere 1 has -2.0"), ([[1.0, 2.0]], "values has shape"),
])
def test_bad_rotation_magnitudes_are_refused(values, message):
    with pytest.raises(ValueError, match=message):
        rotations.max_over_rms(values)


def test_bad_clustering_arguments_are_refused():
    m, i, j = np.ones(4), np.array([0, 1]), np.array([1, 2])
    assert rotations.clustering(m, i, j, shuffles=1)["count"] == 0
    with pytest.raises(ValueError, match="contacts name spheres 0 to 7"):
        rotations.clustering(m, i, np.array([1, 7]))
    with pytest.raises(ValueError, match="factor = 0 is out of range"):
        rotations.clustering(m, i, j, factor=0)
    with pytest.raises(ValueError, match="shuffles = 0 is out of range"):
        rotations.clustering(m, i, j, shuffles=0)
