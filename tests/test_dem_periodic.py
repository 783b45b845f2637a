"""The periodic DEM cross-check (derivations.dem.periodic): LAMMPS's measured 6 x 6 tensors against the linear solver.

No LAMMPS run here: the tests read the committed cache and solve the cached relaxed packing (300 spheres, well
under a second per solve); the cache's checks on load, the bad arguments and the command line are tested too.
"""
import json

import numpy as np
import pytest

from derivations import contacts, dem
from derivations.dem import periodic
from derivations.validate import InvalidFile

CASES = [(rotation, alpha) for rotation in periodic.PERIODIC_ROTATIONS for alpha in periodic.PERIODIC_ALPHAS]


@pytest.fixture(scope="module")
def rows():
    return {(row["rotation"], row["alpha"]): row for row in periodic.periodic_comparison()}


@pytest.mark.parametrize("rotation, alpha", CASES)
def test_lammps_gives_the_linear_solvers_tensor_within_the_tolerance(rows, rotation, alpha):
    row = rows[rotation, alpha]
    assert row["solver_contacts"] == row["lammps_contacts"] == 1068
    assert row["difference"] <= row["tolerance"], row


def test_the_tolerance_is_three_mean_overlaps_and_the_difference_is_of_its_size(rows):
    data = periodic.read_periodic()
    p = data["packing"]
    x = np.array(p["positions"])
    pairs = np.array(p["contacts"])
    dx = x[pairs[:, 1]] - x[pairs[:, 0]]
    dx -= p["L"] * np.round(dx / p["L"])
    mean = np.mean(1 - np.linalg.norm(dx, axis=1) / (2 * p["R"]))
    assert periodic.periodic_tolerance() == pytest.approx(3 * mean, rel=1e-12)
    assert 0.005 < mean < 0.008  # g = 0.01: the jammed contacts overlap by up to 0.02 of a diameter 2.02
    # the neglected preload terms are really there (not a trivially met tolerance): each difference is 1-2 mean overlaps
    assert all(mean < row["difference"] < 2 * mean for row in rows.values())


def test_the_solver_sees_exactly_lammpss_contacts():
    atoms = periodic.periodic_packing()
    found = contacts.find_contacts(atoms)
    solver = sorted(map(tuple, np.sort(np.column_stack([found.i, found.j]), axis=1).tolist()))
    assert solver == sorted(map(tuple, periodic.read_periodic()["packing"]["contacts"]))


def test_the_runs_kept_their_network_and_came_to_rest():
    data = periodic.read_periodic()
    p = data["packing"]
    x, pairs = np.array(p["positions"]), np.array(p["contacts"])
    dx = x[pairs[:, 1]] - x[pairs[:, 0]]
    dx -= p["L"] * np.round(dx / p["L"])
    smallest = float((2 * p["R"] - np.linalg.norm(dx, axis=1)).min())
    s = periodic.periodic_settings({})
    at_rest = s["force_tolerance"] * s["K_n"] * s["strain"] * 2 * data["packing"]["R"]
    assert data["packing"]["max_force"] <= at_rest
    for run in data["runs"].values():
        assert run["contacts_changed"] == 0 and run["max_force"] <= at_rest
        assert run["max_overlap_change"] < 0.1 * smallest  # no contact came near opening
        assert run["max_ft_over_fn"] < 0.01  # far from slip (mu = 1e4)


@pytest.mark.parametrize("measured, solved, what", [
    (("free", 0.5), ("prohibited", 0.5), "rotation prohibited against the free measurement"),
    (("prohibited", 1.0), ("free", 1.0), "rotation free against the prohibited measurement"),
    (("free", 0.5), ("free", 1.0), "alpha doubled"),
])
def test_a_broken_physics_fails_the_comparison(measured, solved, what):
    difference = periodic.periodic_difference(periodic.periodic_measured(*measured), periodic.periodic_linear(*solved))
    assert difference > 2 * periodic.periodic_tolerance(), what


def damaged(tmp_path, change):
    data = json.loads(periodic.PERIODIC_CACHE.read_text())
    change(data)
    path = tmp_path / "dem_periodic.json"
    path.write_text(json.dumps(data))
    return path


def _move_a_sphere(data):
    data["packing"]["positions"][5][0] = (data["packing"]["positions"][5][0] + 0.5) % data["packing"]["L"]


def _run(data):
    return data["runs"][json.dumps({"alpha": 0.5, "rotation": "free"}, sort_keys=True)]


@pytest.mark.parametrize("change, named", [
    (_move_a_sphere, "contacts are not the"),
    (lambda d: d["packing"]["positions"].pop(), "positions must be 300 centres"),
    (lambda d: d["packing"]["contacts"].append([0, 0]), "contacts must be pairs"),
    (lambda d: d["packing"].update(R=-1.0), "0 < 4R < L"),
    (lambda d: d["packing"].pop("stress"), "missing ['stress']"),
    (lambda d: _run(d)["voigt"][2].__setitem__(3, "x"), "voigt must be a 6 x 6"),
    (lambda d: _run(d).update(contacts_changed=2), "contacts_changed = 2"),
    (lambda d: _run(d).update(skew=-1.0), "skew = -1.0"),
    (lambda d: d["runs"].popitem(), "runs: missing"),
    (lambda d: d["inputs"].update(strain=2.0), "strain = 2.0 is out of range"),
    (lambda d: d["inputs"].update(rotations=["spin"]), "rotations = ['spin']"),
])
def test_a_damaged_cache_is_refused_naming_the_file(tmp_path, change, named):
    path = damaged(tmp_path, change)
    with pytest.raises(InvalidFile, match="dem_periodic.json") as error:
        periodic.read_periodic(path=path)
    assert named in str(error.value)


def test_a_cache_that_is_not_json_or_missing_is_refused(tmp_path):
    path = tmp_path / "dem_periodic.json"
    path.write_text("{not json")
    with pytest.raises(InvalidFile, match="dem_periodic.json: it is not valid JSON"):
        periodic.read_periodic(path=path)
    with pytest.raises(FileNotFoundError, match="--rebuild-periodic"):
        periodic.read_periodic(path=tmp_path / "none.json")


def test_a_cache_of_other_inputs_is_refused_by_the_lookups(tmp_path):
    path = damaged(tmp_path, lambda d: d["inputs"].update(strain=2e-7))
    assert len(periodic.read_periodic(path=path)["runs"]) == 4  # a valid file...
    with pytest.raises(InvalidFile, match="built with other inputs"):  # ...of another protocol
        periodic.periodic_measured("free", 0.5, path=path)


@pytest.mark.parametrize("call, named", [
    (lambda: periodic.periodic_measured("spin", 0.5), "rotation = 'spin'"),
    (lambda: periodic.periodic_measured("free", -1), "alpha = K_t/K_n = -1"),
    (lambda: periodic.periodic_measured("free", 0.75), "alpha = 0.75 is not measured: the cache holds alpha = 0.5, 1.0"),
    (lambda: periodic.periodic_settings({"strian": 1e-7}), "did you mean 'strain'"),
    (lambda: periodic.periodic_settings({"strain": 0}), "strain = 0 is out of range"),
    (lambda: periodic.periodic_settings([1e-7]), "must be a dict"),
    (lambda: periodic.periodic_difference(np.eye(3), np.eye(3)), "measured"),
    (lambda: periodic.periodic_difference(np.zeros((6, 6)), np.eye(6)), "all zero"),
    (lambda: periodic.relax_periodic(np.zeros((4, 2)), 10.0, 1.0), "positions"),
    (lambda: periodic.relax_periodic(np.zeros((4, 3)), 10.0, 3.0), "R = 3.0 is too large"),
    (lambda: periodic.relax_periodic(np.zeros((4, 3)), -10.0, 1.0), "L = -10.0"),
    (lambda: periodic.strain_periodic([[0, 0, 0], [5, 5, 5]], 10.0, 1.0, 0.5, "free"), "no two of the 2 spheres overlap"),
    (lambda: periodic.strain_periodic([[1, 1, 1], [2.9999, 1, 1]], 10.0, 1.0, 0.5, "free", settings={"strain": 1e-4}),
     "strain = 0.0001 is not small against the smallest overlap 0.0001"),
    (lambda: periodic.strain_periodic([[1, 1, 1], [2.99, 1, 1]], 10.0, 1.0, 0.5, "free"),
     "not at rest under its overlaps: sphere 0 carries a net force 0.01"),
    (lambda: periodic.strain_periodic([[1, 1, 1], [2.99, 1, 1]], 10.0, 1.0, 0.5, "sideways"), "rotation = 'sideways'"),
])
def test_bad_arguments_are_refused_by_name_before_any_run(call, named):
    with pytest.raises(ValueError) as error:
        call()
    assert named in str(error.value)


def test_valid_edge_settings_are_accepted():
    s = periodic.periodic_settings({"strain": 1e-4, "relax_chunk": 1, "max_relax_steps": 0, "n": 8})
    assert (s["strain"], s["relax_chunk"], s["max_relax_steps"], s["n"]) == (1e-4, 1, 0, 8)


@pytest.mark.parametrize("argv, target", [(["--rebuild-periodic"], periodic.NEW_PERIODIC_CACHE),
                                          (["--rebuild-periodic", "--replace"], periodic.PERIODIC_CACHE)])
def test_the_command_rebuilds_beside_the_committed_cache_unless_told_to_replace(monkeypatch, capsys, argv, target):
    written = []
    monkeypatch.setattr(dem, "rebuild_periodic", lambda *, path: written.append(path) or {"runs": {1: 0, 2: 0}})
    monkeypatch.setattr(dem, "rebuild_cache", lambda **kw: pytest.fail("the lattice cache must not be rebuilt"))
    assert dem.main(argv) == 0
    assert written == [target]
    out = capsys.readouterr().out
    assert f"2 tensors written to {target}" in out and (("--replace" in out) == (target == periodic.NEW_PERIODIC_CACHE))


@pytest.mark.parametrize("argv, message", [(["--replace"], "--replace needs --rebuild-cache or --rebuild-periodic"),
                                           (["--rebuild-periodc"], "unrecognized arguments: --rebuild-periodc"),
                                           (["--rebuild-per"], "unrecognized arguments: --rebuild-per")])
def test_the_command_refuses_misuse_with_status_2(monkeypatch, capsys, argv, message):
    monkeypatch.setattr(dem, "rebuild_periodic", lambda **kw: pytest.fail("nothing may run"))
    with pytest.raises(SystemExit) as exit:
        dem.main(argv)
    assert exit.value.code == 2 and message in capsys.readouterr().err


def test_the_command_with_nothing_to_do_names_the_new_option(capsys):
    assert dem.main([]) == 2
    assert "--rebuild-periodic" in capsys.readouterr().err
