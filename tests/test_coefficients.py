"""coefficients: the ranges a law's stiffnesses and ratios must lie in, through the laws that check them (issue 26).

Each refusal has its accepted edge beside it, so the test could fail either way.
"""
import numpy as np
import pytest

from derivations import coefficients, lattice, laws, spheres



@pytest.mark.parametrize("make, message", [
    (lambda: laws.Linear(1.01e100), "K_n = 1.01e\\+100 is out of range"),
    (lambda: laws.Linear(0.99e-100), "K_n = 9.9e-101 is out of range"),
    (lambda: laws.LinearTangential(1e300), "K_t = 1e\\+300 is out of range"),
    (lambda: laws.Hertz(1e308, 0.2), "young = 1e\\+308"),
    (lambda: laws.SoftSphere(1e-300), "epsilon = 1e-300 is out of range"),
    (lambda: laws.linear(alpha=1e-300), "alpha = 1e-300 is out of range: K_t / K_n must be 0"),
    (lambda: laws.linear(alpha=2e6), "alpha = 2000000.0 is out of range"),
    (lambda: laws.linear(K_n=1.0, K_t=1e-10), "K_t / K_n = 1e-10 is out of range"),
])
def test_stiffnesses_outside_two_hundred_decades_and_ratios_outside_the_round_off_are_refused(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_the_edges_of_the_ranges_are_accepted():
    low, high = coefficients.STIFFNESS_RANGE
    assert laws.Linear(low).K_n == low and laws.Linear(high).K_n == high
    assert laws.LinearTangential(0.0).K_t == 0.0  # frictionless
    for alpha in (0.0, *coefficients.RATIO_RANGE):
        assert coefficients.check_ratio(alpha) == alpha
    assert laws.linear(K_n=1.0, K_t=coefficients.RATIO_RANGE[0]).tangential.K_t == coefficients.RATIO_RANGE[0]
    assert laws.linear(K_n=2.0, K_t=0.0).tangential.name == laws.Frictionless().name
    for bad in (float("nan"), float("inf"), -1.0):
        with pytest.raises(ValueError, match="alpha"):
            coefficients.check_ratio(bad)


def test_per_type_coefficients_reach_each_sphere_and_every_type_needs_one():
    fcc = lattice.unit_cell("fcc")
    packing = spheres.packing(fcc.positions, fcc.radii, cell=fcc.cell, periodic=True, arrays={"type": [1, 2, 2, 1]})
    assert coefficients.of_spheres({1: 1.0, 2: 3.0}, packing, "young").tolist() == [1.0, 3.0, 3.0, 1.0]
    with pytest.raises(ValueError, match="gives no value for sphere type\\(s\\) \\[2\\]"):
        coefficients.of_spheres({1: 1.0}, packing, "young")
    with pytest.raises(ValueError, match="young\\[2\\] = -1.0"):
        coefficients.per_type({1: 1.0, 2: -1.0}, "young", 0, None, "Young's modulus")
    with pytest.raises(ValueError, match="give one value, or one per sphere type"):
        coefficients.per_type({}, "young", 0, None, "Young's modulus")
