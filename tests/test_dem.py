"""The LAMMPS input, its run and cache (the pre-compressed cell's linearisation is tests/test_precompression.py)."""
import json
import tempfile
from pathlib import Path

import numpy as np
import pytest

from derivations import dem, lattice, precompression, spheres
from derivations.claims import ch08_dem


# ---------------------------------------------------------------- LAMMPS input generation
def test_input_has_every_sphere_and_the_contact_law():
    atoms = lattice.cell("fcc")
    text = dem.lammps_input(atoms, rotation="free", alpha=0.5)
    assert text.count("create_atoms 1 single") == len(atoms) == 14
    assert "pair_coeff * * hooke 1 " in text and "tangential linear_history 0.5 " in text
    assert "fix integrate all nve/sphere" in text
    assert "fix integrate all nve\n" in dem.lammps_input(atoms, rotation="prohibited")


def test_input_diameter_carries_the_overlap():
    atoms = lattice.cell("bcc")
    text = dem.lammps_input(atoms, overlap=0.02, increment=0.001)
    assert "set type 1 diameter 2.02" in text


def test_walls_zero_only_the_wall_normal_force():
    atoms = lattice.cell("fcc")
    text = dem.lammps_input(atoms)
    masks = lattice.face_masks(atoms)
    for k, name in enumerate("xyz"):
        comps = ["NULL"] * 3
        comps[k] = "0.0"
        assert f"fix wall_{name}hi {name}hi setforce {' '.join(comps)}" in text
        ids = next(line for line in text.splitlines() if line.startswith(f"group {name}hi id")).split()[3:]
        assert sorted(int(i) - 1 for i in ids) == sorted(np.where(masks[:, k, 1])[0].tolist())


def test_the_loaded_wall_moves_along_its_axis_only():
    text = dem.lammps_input(lattice.cell("fcc"), axis=1)
    assert "velocity yhi set NULL ${load_velocity} NULL" in text
    assert "velocity yhi set NULL 0.0 NULL" in text


def test_write_input(tmp_path):
    path = dem.write_input(lattice.cell("sc"), tmp_path / "sc.in")
    assert path.read_text() == dem.lammps_input(lattice.cell("sc"))


@pytest.mark.parametrize("settings, word", [
    ({"alpha": -0.1}, "alpha"), ({"alpha": float("nan")}, "alpha"), ({"mu": 2e4}, "mu"),
    ({"K_n": 0}, "K_n"), ({"overlap": -1}, "overlap"), ({"increment": 1.0}, "increment"),
    ({"axis": 3}, "axis"), ({"damping": 1}, "unknown setting .damping."),
])
def test_bad_settings_are_refused(settings, word):
    with pytest.raises(ValueError, match=word):
        dem.lammps_input(lattice.cell("fcc"), **settings)


def test_bad_rotation_is_refused():
    with pytest.raises(ValueError, match="rotation"):
        dem.lammps_input(lattice.cell("fcc"), rotation="locked")


# ---------------------------------------------------------------- a tiny LAMMPS run and the cache
def test_tiny_run_reproduces_the_lone_bcc_cell():
    run = dem.run(lattice.cell("bcc"), rotation="prohibited", alpha=0.5)
    assert run["contacts"] == 8 and run["ke"] < 1e-25
    assert abs(run["nu"] - 0.2) < 1e-4  # Eq. (6) at alpha = 1/2
    assert abs(run["nu"] - precompression.poisson_ratio("bcc", 2e-5, 0.5, rotation="prohibited")) < 1e-6


def test_cache_holds_every_case_and_agrees_with_a_rerun():
    results = json.loads(dem.CACHE.read_text())
    assert set(results) == {dem.case_key(*case) for case in dem.CASES}
    case = ("fcc", 1, "free", 0.5, {})
    assert abs(dem.run_case(*case)["nu"] - dem.cached(*case)["nu"]) < 1e-9


def test_cache_miss_says_how_to_rebuild():
    with pytest.raises(KeyError, match="rebuild-cache"):
        dem.cached("fcc", 1, "free", 0.123)


def test_cached_lone_fcc_with_rotation_is_eq4_star_with_xi_11_15():
    for a in dem.ALPHAS:
        a_star = 11 / 15 * a
        assert abs(dem.cached("fcc", 1, "free", a)["nu"] - (1 - a_star) / (3 + a_star)) < 1e-4


# ---------------------------------------------------------------- the pre-stressed linearisation


def test_dem_agreement_tolerance_is_not_trivially_met():
    """A wrong reference (rotation prohibited for the free FCC cell) must fail the DEM comparison."""
    exact_prohibited = ch08_dem.linear_nu(kind="fcc", rotation="prohibited")
    free = ch08_dem.dem_nu(kind="fcc", n=1, rotation="free")
    from derivations.symbols import alpha
    worst = max(abs(nu - float(exact_prohibited.subs(alpha, a))) for a, nu in free.items())
    assert worst > 100 * ch08_dem.DEM_AGREEMENT




# ---------------------------------------------------------------- bad input (issue 13)

#: A folder that does not exist (in a fresh temporary folder: no other run can have created it).
MISSING = Path(tempfile.mkdtemp()) / "missing"


@pytest.mark.parametrize("call, named", [
    (lambda: dem.lammps_input(spheres.packing([[1, 1, 1]], 1.0, periodic=False)), "1 spheres have no contacts"),
    (lambda: dem.write_input(lattice.cell("fcc"), "/tmp"), "path = '/tmp' is a directory"),
    (lambda: dem.write_input(lattice.cell("fcc"), None), "path = None"),
    (lambda: dem.write_input(lattice.cell("fcc"), ""), "path = ''"),
    (lambda: dem.default_settings("x"), "got str"),
    (lambda: dem.wall_forces("x"), "LAMMPS session.*not str"),
    (lambda: dem.contact_forces(None), "LAMMPS session.*not NoneType"),
    (lambda: dem.case_key("fcc", 1, "free", float("nan"), {}), "alpha = nan"),
    (lambda: dem.case_key("fcc", 1, "free", 0.25, None), "settings = None"),
    (lambda: dem.cached("fcc", 1, "free", 0.25, settings="x"), "settings = 'x'"),
    (lambda: dem.cached("fcc", 1, "free", 0.25, settings={"zz": 1}), "unknown setting 'zz'"),
    (lambda: dem.cached("fcc", 1, "free", float("nan")), "alpha = nan"),
    (lambda: dem.cached("hcp", 1, "free", 0.5), "kind = 'hcp'"),
    (lambda: dem.rebuild_cache(path=MISSING / "d.json"), "missing' does not exist"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


@pytest.mark.parametrize("target, named", [("/tmp", "is a directory"), ("", "--write-input = ''")])
def test_the_command_refuses_a_directory_or_an_empty_name(target, named, capsys):
    with pytest.raises(SystemExit) as stop:
        dem.main(["--write-input", target])
    assert stop.value.code == 2 and named in capsys.readouterr().err


def test_a_cached_nu_must_follow_from_its_wall_forces(tmp_path):
    results = json.loads(dem.CACHE.read_text())
    key = dem.case_key("fcc", 1, "free", 0.5, {})
    results[key]["nu"] += 0.01
    path = tmp_path / "dem.json"
    path.write_text(json.dumps(results))
    with pytest.raises(ValueError, match="nu = .* is not dF"):
        dem.read_cache(path=path)
    assert dem.cached("fcc", 1, "free", 0, {}) is not None  # an int alpha = 0 finds the stored 0.0 run
