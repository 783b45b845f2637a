"""The measurement cache of Section 4 (measure, store, read back, summarise), its command line, chapter 10's claims."""
import hashlib
import json
import tempfile
from pathlib import Path

import numpy as np
import pytest

from derivations import ledger, loading, paper, measurements as M
from derivations.claims import ch10_specimens as ch10


def digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def committed():
    """The committed cache files' digests, taken before the tests of this module and compared after each."""
    return {path: digest(path) for path in (M.CACHE_FILE, M.ROTATIONS_FILE)}


@pytest.fixture(autouse=True)
def committed_files_untouched(committed):
    yield
    assert {path: digest(path) for path in committed} == committed, "a test wrote to the committed cache"


def test_the_cache_holds_every_specimen_and_the_six():
    names = {M.key(r["name"], r["g"]) for r in M.measured()}
    assert names == {M.key(n, g) for n, g in M.specimens_to_measure()}
    assert [r["name"] for r in M.six()] == list(M.SIX)


def test_a_specimen_never_measured_is_named():
    with pytest.raises(KeyError, match="box-3430-s1-g0.3"):
        M.cached("box-3430-s1", 0.3)


def test_the_cached_sweep_matches_a_fresh_solve():
    """Two alphas of the stored sweep of one specimen, recomputed (direct PARDISO, not Krylov)."""
    row = M.cached("box-3430-s1", 0.02)
    problems = loading.uniaxial_problems(loading.specimen_of("box-3430-s1", 0.02), rotation="free")
    for alpha in (0.3, 1.7):
        fresh = problems[0].solve(alpha).wall_forces()
        stored = row["forces_free"][0][row["alphas"].index(alpha)]
        np.testing.assert_allclose(fresh, stored, rtol=1e-8)
    problems[0].free_memory()


def test_a_stored_measurement_is_summarised_once():
    row = M.cached("box-3430-s1", 0.02)
    first = M.summary(row)
    assert M.summary(row) == first and M.summary(row) is not first  # a copy of the one fitted summary
    assert M.summary(dict(row)) == first  # an equal measurement not from the cache is fitted afresh, alike


def test_the_rebuild_writes_the_committed_format_to_the_path_it_is_given(tmp_path, monkeypatch):
    """One specimen rebuilt into temporary files: the row of the committed cache, key by key; its rotations too."""
    monkeypatch.setattr(M, "specimens_to_measure", lambda: [("box-3430-s1", M.FIG9_GROWTH)])
    cache, rotations = tmp_path / "measurements.json", tmp_path / "rotations.npz"
    M.rebuild_cache(path=cache, rotations_path=rotations)
    text = cache.read_text()
    data = json.loads(text)
    assert text == json.dumps(data, indent=0) + "\n"
    stored = json.loads(M.CACHE_FILE.read_text())
    assert M.CACHE_FILE.read_text() == json.dumps(stored, indent=0) + "\n"  # the committed file is in that format
    assert list(data) == list(stored) == ["alphas", "specimens"] and data["alphas"] == stored["alphas"]
    name = M.key("box-3430-s1", M.FIG9_GROWTH)
    new, old = data["specimens"][name], stored["specimens"][name]
    assert list(new) == list(old)
    for field in old:
        if field.startswith("forces_"):
            for load_new, load_old in zip(new[field], old[field]):  # within 1e-12 of the largest force
                scale = np.nanmax(np.abs(np.array(load_old, dtype=float)))
                np.testing.assert_allclose(load_new, load_old, rtol=0, atol=1e-12 * scale)
        elif field == "omega_ratio":
            np.testing.assert_allclose(new[field], old[field], rtol=1e-6)
        elif field == "clusters":
            assert {f: c["count"] for f, c in new[field].items()} == {f: c["count"] for f, c in old[field].items()}
        elif not field.startswith("seconds_"):
            assert new[field] == old[field], field
    np.testing.assert_allclose(M.stored_rotations("box-3430-s1", M.FIG9_GROWTH, path=rotations),
                               M.stored_rotations("box-3430-s1", M.FIG9_GROWTH), rtol=1e-5)


def test_unknown_configuration_is_named(tmp_path):
    with pytest.raises(ValueError, match="unknown configurations \\['box-1-s9'\\]"):
        M.rebuild_cache(only=["box-1-s9"], path=tmp_path / "m.json")
    assert not (tmp_path / "m.json").exists()


def test_the_command_line_without_rebuild_prints_its_usage_and_fails(capsys):
    assert M.main([]) == 2
    err = capsys.readouterr().err
    assert "usage: python -m derivations.measurements" in err and "nothing to do" in err
    assert all(flag in err for flag in ("--rebuild-cache", "--only", "--resume", "--replace"))


def test_the_command_line_refuses_an_unknown_configuration_before_measuring(capsys):
    with pytest.raises(SystemExit) as stop:
        M.main(["--rebuild-cache", "--only", "box-1-s9"])
    assert stop.value.code == 2 and "unknown configurations ['box-1-s9']" in capsys.readouterr().err


def test_correlation_of_constant_values_is_refused():
    row = M.cached("box-3430-s1", 0.02)
    with pytest.raises(ValueError, match="at least 3 specimens"):
        ch10.omega_xi_correlation([row, row, row])


@pytest.mark.parametrize("claim_id", [c for c, e in ledger.claims().items()
                                      if e.notebook.endswith("10-section4-random-specimens.ipynb")
                                      and e.status in paper.CHECKED_STATUSES])
def test_section4_claims_recompute(claim_id):
    ledger.verify(claim_id)


# ------------------------------------------------------------------ bad input (issue 13)

#: A folder that does not exist (in a fresh temporary folder: no other run can have created it).
MISSING = Path(tempfile.mkdtemp()) / "missing"


@pytest.mark.parametrize("call, named", [
    (lambda: M.key("box-3430-s1", -1), "g = -1"), (lambda: M.key(None, 0.02), "configuration = None"),
    (lambda: M.cached("box-3430-s1", "0.02"), "g = '0.02'"), (lambda: M.cached("box-3430-s1", float("nan")), "g = nan"),
    (lambda: M.six(g=float("nan")), "g = nan"), (lambda: M.six(g=0.03), "g = 0.03"),
    (lambda: M.statistics("nope", 0.02), "configuration = 'nope'"),
    (lambda: M.summary({}), "lacks the fields"), (lambda: M.summary("x"), "not str"),
    (lambda: M.store_rotations("nope", 0.02, [1.0], path=MISSING / "r.npz"), "configuration = 'nope'"),
    (lambda: M.store_rotations("box-3430-s1", 0.02, [1.0, 2.0], path=MISSING / "r.npz"), "hold 2 values.*3403"),
    (lambda: M.measure("box-3430-s1", 0.02, alphas=[]), "must include alpha = 1"),
    (lambda: M.measure("box-3430-s1", 0.02, alphas=[0.5]), "must include alpha = 1"),
    (lambda: M.measure("box-3430-s1", 0.02, alphas=[-1, 1]), "alpha = -1"),
    (lambda: M.measure("box-3430-s1", 0.02, alphas=[float("nan"), 1]), "alpha = nan"),
    (lambda: M.rebuild_cache(only="box-3430-s1"), "only = 'box-3430-s1'"),
    (lambda: M.rebuild_cache(path=MISSING / "m.json"), "missing' does not exist"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_stored_rotations_of_the_wrong_length_are_refused(tmp_path):
    path = tmp_path / "rot.npz"
    np.savez_compressed(path, **{"box-3430-s1-g0.02": np.ones(10, np.float32)})
    with pytest.raises(ValueError, match="10 rotations.*3403"):
        M.stored_rotations("box-3430-s1", 0.02, path=path)
    M.store_rotations("box-3430-s1", 0.02, np.ones(3403), path=path)  # the valid count is accepted
    assert M.stored_rotations("box-3430-s1", 0.02, path=path).shape == (3403,)
