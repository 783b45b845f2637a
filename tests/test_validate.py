"""The boundary checks themselves: each refuses what it should, NaN included, and names the argument."""
import math

import numpy as np
import pytest

from derivations import validate


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, True, "0.3", None, 1j])
def test_real_refuses_what_is_not_a_finite_real(bad):
    with pytest.raises(ValueError, match="alpha"):
        validate.real(bad, "alpha")


@pytest.mark.parametrize("value, ok", [(0.0, False), (1e-300, True), (0.5, False), (0.4999, True)])
def test_real_open_bounds_are_strict(value, ok):
    check = lambda: validate.real(value, "x", low=0, low_open=True, high=0.5, high_open=True)  # noqa: E731
    if ok:
        assert check() == value
    else:
        with pytest.raises(ValueError, match="out of range"):
            check()


def test_integer_refuses_fractions_bools_and_out_of_range():
    assert validate.integer(np.int64(4), "n", low=1) == 4
    for bad in (2.5, True, math.nan, 0, "3"):
        with pytest.raises(ValueError, match="n = "):
            validate.integer(bad, "n", low=1)


def test_choice_and_the_fix():
    with pytest.raises(ValueError, match=r"kind = \['fcc'\] is not one of 'fcc'"):
        validate.choice(["fcc"], "kind", {"fcc": 1})
    with pytest.raises(ValueError, match=r"\(use lattice.cell\)"):
        validate.choice("x", "kind", ("fcc",), fix="use lattice.cell")


def test_finite_array_shape_and_the_bad_entry():
    with pytest.raises(ValueError, match=r"shape \(2,\); it must have shape \(any, 3\)"):
        validate.finite_array([1.0, 2.0], "q", shape=(None, 3))
    with pytest.raises(ValueError, match="entry 2 is inf"):
        validate.finite_array([0.0, 1.0, np.inf], "q")
    with pytest.raises(ValueError, match="array of numbers"):
        validate.finite_array(["a"], "q")


def test_invalid_file_is_a_value_error_naming_the_file(tmp_path):
    error = validate.InvalidFile(tmp_path / "x.npz", "truncated")
    assert isinstance(error, ValueError) and str(error).startswith(str(tmp_path / "x.npz"))


def test_a_scalar_nan_is_caught_and_numpy_scalars_print_plainly():
    with pytest.raises(ValueError, match="alpha = nan must be finite"):
        validate.finite_array(np.float64("nan"), "alpha")
    with pytest.raises(ValueError, match=r"^x = -1.0 is out of range"):
        validate.real(np.float64(-1.0), "x", low=0)


def test_a_huge_whole_number_is_out_of_range_not_fractional():
    with pytest.raises(ValueError, match="is out of range: it must be a whole number with n <= 10"):
        validate.integer(10**300, "n", high=10)


def test_file_target_refuses_devices_folders_and_missing_or_unwritable_folders(tmp_path, monkeypatch):
    assert validate.file_target(tmp_path / "out.json") == tmp_path / "out.json"  # a new file in a folder: fine
    for path, says in ((tmp_path, "is a directory"), ("/dev/null", "is not a regular file"),
                       (tmp_path / "missing" / "out.json", "does not exist")):
        with pytest.raises(ValueError, match=says):
            validate.file_target(path)
    monkeypatch.setattr(validate.os, "access", lambda path, mode: False)  # root may write anywhere: pretend not
    with pytest.raises(ValueError, match="is not writable"):
        validate.file_target(tmp_path / "out.json")


def test_write_atomically_names_the_file_when_the_disk_refuses(tmp_path, monkeypatch):
    import errno
    import os

    target = tmp_path / "out.json"
    validate.write_atomically(target, "{}")
    assert target.read_text() == "{}"

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(validate.os, "replace", full)
    with pytest.raises(OSError, match=f"cannot write {target}: No space left on device"):
        validate.write_atomically(target, "{1}")
    assert target.read_text() == "{}" and sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]  # no temp left
    monkeypatch.setattr(validate.tempfile, "mkstemp", full)
    with pytest.raises(OSError, match=f"cannot write {target}: No space left on device \\(in its folder"):
        validate.write_atomically(target, "{1}")
