"""Printed floats compare the same on any CPU: a negative zero reads as zero, in doctests and in notebooks (issue 26).

The root ``conftest.py`` makes every doctest's comparison ignore the sign of a printed zero; the notebooks' sanitizer
(``tests/nbval-sanitize.cfg``) applies the same pattern. Nothing else may change: -0.05, -10.0 and an exponent stay.
"""
import configparser
import doctest
import re
import types
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: the root conftest.py as pytest loaded it: the module of the doctest checker it installed
conftest = types.SimpleNamespace(**doctest.OutputChecker.check_output.__globals__)


@pytest.mark.parametrize("text, normal", [
    ("-0.0", "0.0"), ("[-0.0, 1.0]", "[0.0, 1.0]"), ("(-0, -0.000)", "(0, 0.000)"), ("nu = -0.0\n", "nu = 0.0\n"),
    ("-0.05", "-0.05"), ("-10.0", "-10.0"), ("-0.0e-3", "-0.0e-3"), ("x-0.0", "x-0.0"), ("1.-0.0", "1.-0.0"),
])
def test_only_negative_zeros_lose_their_sign(text, normal):
    assert conftest.normalise_zeros(text) == normal


def test_a_doctest_printing_minus_zero_passes_and_a_wrong_number_still_fails():
    assert conftest.__file__ == str(ROOT / "conftest.py")  # the checker in use is the root conftest's
    checker = doctest.OutputChecker()
    assert checker.check_output("[0.0, 1.0]\n", "[-0.0, 1.0]\n", 0)
    assert not checker.check_output("[0.0, 1.0]\n", "[-0.01, 1.0]\n", 0)
    assert not checker.check_output("0.0\n", "-1.0\n", 0)


def test_the_notebooks_sanitizer_is_the_same_pattern():
    config = configparser.ConfigParser(interpolation=None)
    config.read(ROOT / "tests" / "nbval-sanitize.cfg")
    section = config["negative zero"]
    assert section["regex"] == conftest.NEGATIVE_ZERO.pattern
    assert re.sub(section["regex"], section["replace"], "[-0.0, -0.5, -0]") == "[0.0, -0.5, 0]"
