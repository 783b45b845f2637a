"""The Hertz-Mindlin packing made in LAMMPS and its moduli (derivations.dem.hertz).

A tiny packing (120 spheres) goes through the whole protocol (skipped where ``lammps`` is not installed); the committed
cache of the 3000-sphere packing is checked for internal consistency; the cache's reader refuses malformed files.
"""
import hashlib
import json
import math
from importlib.util import find_spec

import numpy as np
import pytest

from derivations.dem import hertz
from derivations.validate import InvalidFile

needs_lammps = pytest.mark.skipif(find_spec("lammps") is None, reason="LAMMPS (the lammps wheel) is not installed")
TINY = {"n": 120, "workers": 1}


@pytest.fixture(scope="module")
def tiny():
    packing = hertz.make_packing(TINY)
    probe = hertz.probe_moduli(packing["restart"], TINY, strains=("iso", "xy"))
    return packing, probe


@needs_lammps
def test_the_tiny_packing_is_at_the_target_pressure_and_at_rest(tiny):
    packing, _ = tiny
    s, state = hertz.hertz_settings(TINY), packing["state"]
    assert state["spheres"] == 120 and state["contacts"] > 120 * 2
    assert abs(state["pressure"] / s["pressure"] - 1) <= s["pressure_tolerance"]
    assert state["max_net_force"] <= s["force_tolerance"] * state["mean_contact_force"]
    assert 0.6 < state["phi"] < 0.7 and state["contact_atom_sum"] == 2 * state["contacts"]
    assert state["stress_from_contacts_relative_difference"] < 1e-12
    assert packing["restart_check"]["contacts_lost"] == packing["restart_check"]["contacts_new"] == 0


@needs_lammps
def test_the_probe_gives_positive_moduli_without_slip_or_contact_changes(tiny):
    _, probe = tiny
    assert probe["K"] > 0 and probe["G"] > 0 and math.isfinite(probe["K"]) and math.isfinite(probe["G"])
    assert 0.2 < probe["G"] / probe["K"] < 5
    checks = probe["checks"]
    assert checks["opened"] == checks["closed"] == checks["slipping"] == 0 and checks["max_ft_over_mu_fn"] < 1
    assert checks["all_at_rest_before"]
    # the strained state read back from a restart has the same tangential forces: the restart keeps the history
    trip = probe["round_trip"]
    assert trip["max_ft_over_mean_force"] > 1e-4 and trip["max_ft_change_over_mean_force"] < 1e-12


@needs_lammps
def test_lammps_uses_the_documented_hertz_mindlin_law():
    check = hertz.contact_law_check()
    assert check["normal_error"] < 1e-9 and check["tangential_error"] < 1e-9 and check["torque_error"] < 1e-9
    assert check["torque_error_with_radius"] > 1e-6  # the lever arm is R - delta/2, not R


def test_the_committed_cache_is_consistent():
    cache = hertz.read_hertz()
    s, state, probe = cache["settings"], cache["state"], cache["probe"]
    assert s == hertz.hertz_settings()
    assert abs(state["pressure"] / s["pressure"] - 1) <= s["pressure_tolerance"]
    assert state["pressure"] == pytest.approx(-np.mean(state["sigma"][:3]), rel=1e-12)
    assert state["max_net_force"] <= s["force_tolerance"] * state["mean_contact_force"]
    for name in ("K", "G", "kappa_iso", "G_iso"):
        assert math.isfinite(probe[name]) and probe[name] > 0, name
    # linear response: the isotropic strain's K is the sum of the axial columns' (1e-6 apart as measured), C symmetric
    assert probe["K"] == pytest.approx(probe["kappa_iso"], rel=1e-4) and probe["asymmetry"] < 1e-3
    checks = probe["checks"]
    assert checks["all_at_rest_before"]
    # the reference state has contacts near slip (max |F_t| / mu |F_n| = 0.98, built while friction arrested the
    # barostat's flowing packing): a few of its 8560 contacts slip or close in the probe, counted; none opens
    assert checks["opened"] == 0 and checks["slipping"] <= 5 and checks["max_opened_or_closed_during"] <= 2
    assert checks["closed"] <= len(probe["runs"])
    assert len(probe["runs"]) == 2 * len(hertz.STRAINS)
    data = hertz.HERTZ_CACHE.parent / cache["data_file"]
    assert data == hertz.HERTZ_DATA and hashlib.sha256(data.read_bytes()).hexdigest() == cache["data_sha256"]
    assert f"{state['spheres']} atoms" in data.read_text().splitlines()[2]


def damaged(tmp_path, change):
    data = json.loads(hertz.HERTZ_CACHE.read_text())
    change(data)
    path = tmp_path / "hertz_mindlin.json"
    path.write_text(json.dumps(data))
    return path


@pytest.mark.parametrize("change, message", [
    (lambda d: d["probe"].update(K=-1.0), "probe.K = -1.0 must be a finite number > 0"),
    (lambda d: d["probe"].update(G=None), "probe.G = None must be"),
    (lambda d: d["state"].update(pressure=2e5), "is not within 0.01 of the target"),
    (lambda d: d["state"]["sigma"].__setitem__(3, 1.0), "state.sigma is not -virial_pressure_tensor"),
    (lambda d: d["settings"].update(presure=1), "did you mean 'pressure'"),
    (lambda d: d.pop("probe"), "it must be an object with the keys"),
    (lambda d: d["probe"]["columns"].update(xy=[1.0, 2.0]), "probe.columns must map strains"),
])
def test_the_reader_refuses_a_malformed_cache_and_names_it(tmp_path, change, message):
    path = damaged(tmp_path, change)
    with pytest.raises(InvalidFile, match=message) as error:
        hertz.read_hertz(path=path)
    assert str(path) in str(error.value)


def test_the_reader_refuses_a_file_that_is_not_json(tmp_path):
    path = tmp_path / "hertz_mindlin.json"
    path.write_text("{not json")
    with pytest.raises(InvalidFile, match="not valid JSON"):
        hertz.read_hertz(path=path)
    with pytest.raises(FileNotFoundError, match="--rebuild"):
        hertz.read_hertz(path=tmp_path / "missing.json")


def test_the_command_line_needs_an_action_and_replace_needs_rebuild(capsys):
    assert hertz.main([]) == 2
    with pytest.raises(SystemExit):
        hertz.main(["--replace"])
    with pytest.raises(SystemExit):
        hertz.main(["--rebuil"])  # allow_abbrev=False
    assert "--replace needs --rebuild" in capsys.readouterr().err


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="radius_low = 1.0 must be below"):
        hertz.hertz_settings({"radius_low": 1.0, "radius_high": 1.0})
    with pytest.raises(ValueError, match="strain = 0.1 is out of range"):
        hertz.hertz_settings({"strain": 0.1})
    with pytest.raises(ValueError, match="each must be one of"):
        hertz.probe_moduli(hertz.HERTZ_DATA, strains=("shear",))
