"""The stored jax-md reference (derivations.dem.jaxmd): every file read and checked, a bad file named."""
import shutil

import numpy as np
import pytest

from derivations.dem import jaxmd
from derivations.validate import InvalidFile


@pytest.mark.parametrize("name", jaxmd.names())
def test_every_stored_packing_reads_as_its_index_says(name):
    ref = jaxmd.read_reference(name)
    assert len(ref.packing.radii) == ref.row["N"]
    assert ref.pressure == pytest.approx(ref.row["pressure"], rel=1e-12)
    assert np.allclose(ref.C_voigt, ref.C_voigt.T, atol=1e-12 * np.abs(ref.C_voigt).max())
    # the stress is compression positive: its trace is three times the pressure
    assert np.trace(ref.stress) / 3 == pytest.approx(ref.pressure, rel=1e-9)


def test_an_unknown_name_lists_the_stored_ones():
    with pytest.raises(ValueError, match="name = 'mono_N999' is not one of 'mono_N128_a2_p1e-2'"):
        jaxmd.read_reference("mono_N999")


def copy_with(tmp_path, name, **changes):
    data = dict(np.load(jaxmd.REFERENCE / f"{name}.npz"))
    data.update(changes)
    for key in [k for k, v in changes.items() if v is None]:
        del data[key]
    np.savez(tmp_path / f"{name}.npz", **data)
    return tmp_path


@pytest.mark.parametrize("changes, message", [
    ({"C_voigt": np.full((6, 6), np.nan)}, "'C_voigt' must be finite numbers of shape \\(6, 6\\)"),
    ({"radii": None}, "has no array 'radii'"),
    ({"radii": np.ones(3)}, "3 radii for 128 positions"),
    ({"positions": np.ones((128, 2))}, "'positions' must be finite numbers of shape \\(None, 3\\)"),
])
def test_a_bad_file_is_named(tmp_path, changes, message):
    name = "mono_N128_a2_p1e-2"
    folder = copy_with(tmp_path, name, **changes)
    with pytest.raises(InvalidFile, match=message) as error:
        jaxmd.read_reference(name, folder=folder)
    assert str(folder / f"{name}.npz") in str(error.value)


def test_a_file_that_is_not_an_archive_is_named(tmp_path):
    name = "mono_N128_a2_p1e-2"
    (tmp_path / f"{name}.npz").write_text("not numpy")
    with pytest.raises(InvalidFile, match="not a readable numpy archive"):
        jaxmd.read_reference(name, folder=tmp_path)


def test_a_pickled_array_is_refused(tmp_path):
    """Data never runs: an object array (which np.load would unpickle) is not read."""
    name = "mono_N128_a2_p1e-2"
    data = dict(np.load(jaxmd.REFERENCE / f"{name}.npz"))
    data["L"] = np.array([object()], dtype=object)
    np.savez(tmp_path / f"{name}.npz", **data)
    with pytest.raises(InvalidFile):
        jaxmd.read_reference(name, folder=tmp_path)


def test_the_index_is_checked(tmp_path):
    shutil.copy(jaxmd.REFERENCE / "index.json", tmp_path / "index.json")
    (tmp_path / "index.json").write_text('{"packings": [], "meta": {}, "finite_strain_check": {}}')
    jaxmd.read_index.cache_clear()
    with pytest.raises(InvalidFile, match="non-empty list"):
        jaxmd.read_index(tmp_path / "index.json")
