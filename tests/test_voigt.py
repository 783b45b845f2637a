"""Voigt notation (derivations.voigt): one order and one strain per mode for the exact and the numerical paths."""
import math

import numpy as np
import pytest
import sympy

from derivations import moduli, voigt


@pytest.mark.parametrize("k", range(6))
def test_exact_and_float_strains_are_the_same_tensor(k):
    exact = voigt.voigt_strain(k)
    numeric = voigt.voigt_strain(k, exact=False)
    assert isinstance(exact, sympy.MatrixBase) and numeric.dtype == float
    assert np.array_equal(np.array(exact, float), numeric)
    assert np.array_equal(numeric, numeric.T)


@pytest.mark.parametrize("k", range(6))
def test_engineering_shear_doubles_into_the_work(k):
    """sigma : eps for sigma the Voigt unit stress of mode k is the magnitude: gamma, not gamma / 2, for shears."""
    eps = voigt.voigt_strain(k, magnitude=3.0, exact=False)
    p, q = voigt.VOIGT[k]
    sigma = np.zeros((3, 3))
    sigma[p, q] = sigma[q, p] = 1.0
    assert float(np.sum(sigma * eps)) == pytest.approx(3.0, abs=0)


def test_moduli_reexports_the_same_objects():
    assert moduli.voigt_strain is voigt.voigt_strain and moduli.VOIGT is voigt.VOIGT


def test_symbolic_magnitude_stays_exact():
    g = sympy.Symbol("gamma")
    assert voigt.voigt_strain(4, magnitude=g)[0, 2] == g / 2


@pytest.mark.parametrize("k", [-1, 6, 1.0, True, "3"])
def test_mode_must_be_0_to_5(k):
    with pytest.raises(ValueError, match="allowed are 0, 1, 2"):
        voigt.voigt_strain(k, exact=False)


@pytest.mark.parametrize("exact", [True, False])
def test_magnitude_must_be_finite(exact):
    with pytest.raises(ValueError, match="magnitude"):
        voigt.voigt_strain(0, magnitude=math.nan, exact=exact)


def test_float_path_does_not_load_sympy():
    import subprocess
    import sys

    code = ("import sys; from derivations import voigt; voigt.voigt_strain(3, exact=False); "
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
