"""Slip: the strain up to which the linear response of a random specimen holds every contact inside Coulomb's cone."""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from derivations import loading, slip


def test_slip_free_displacement_of_one_contact():
    """f0 = 1, d_n = 1, |d_t| = 2, mu_f = 0.5: 2 delta <= 0.5 (1 + delta) gives delta* = 1/3."""
    n = np.array([[0.0, 0.0, 1.0]])
    force = np.array([[2.0, 0.0, -1.0]])  # on sphere i: tangential 2, normal -1 (compressive increment 1)
    sol = SimpleNamespace(contact_forces=lambda: force, problem=SimpleNamespace(assembly=SimpleNamespace(normals=n)))
    dn, dt = slip.contact_increments(sol)
    assert dn == pytest.approx([1.0]) and dt == pytest.approx([2.0])
    delta, critical = slip.slip_free_displacement(dn, dt, [1.0], friction=0.5)
    assert delta == pytest.approx(1 / 3) and critical == 1
    delta, _ = slip.slip_free_displacement(dn, dt, [0.0], friction=0.5)
    assert delta == 0.0  # a touching contact (no initial force) slips at once
    assert slip.slip_free_displacement([1.0], [0.4], [0.0], friction=0.5) == (math.inf, 0)  # sticks at any delta


def test_a_jammed_specimen_slips_at_once_and_a_compressed_one_holds_to_a_small_strain():
    jammed = slip.slip_check(loading.specimen_of("box-3430-s1", 0.0))
    assert jammed["touching_slip"] > 0 and jammed["slip_free_strain"] == 0
    compressed = slip.slip_check(loading.specimen_of("box-3430-s1", 0.02))
    assert compressed["touching"] == 0 and 1e-6 < compressed["slip_free_strain"] < 1e-3


@pytest.mark.parametrize("friction", [0.0, -0.5, float("nan"), float("inf"), True, "0.5"])
def test_a_friction_coefficient_that_is_not_positive_and_finite_is_refused(friction):
    with pytest.raises(ValueError, match="friction = "):
        slip.slip_free_displacement([1.0], [2.0], [1.0], friction=friction)
    assert slip.slip_free_displacement([1.0], [2.0], [1.0], friction=1e-9)[1] == 1  # a tiny positive one is accepted


def test_contact_increments_of_unequal_length_or_nan_are_refused():
    with pytest.raises(ValueError, match="one entry per contact"):
        slip.slip_free_displacement([1.0, 2.0], [2.0], [1.0])
    with pytest.raises(ValueError, match="dt"):
        slip.slip_free_displacement([1.0], [float("nan")], [1.0])


# ---------------------------------------------------------------- bad input (issue 13)


@pytest.mark.parametrize("call, named", [
    (lambda: slip.slip_free_displacement([1.0], [2.0], [-1.0]), "f0\\[0\\] = -1.0"),
    (lambda: slip.slip_free_displacement([1.0], [-1.0], [1.0]), "dt\\[0\\] = -1.0"),
    (lambda: slip.slip_free_displacement([], [], []), "empty"),
    (lambda: slip.contact_increments("x"), "not str"),
    (lambda: slip.slip_check("x"), "got str"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_a_lattice_cell_is_not_a_random_specimen():
    from derivations import lattice

    with pytest.raises(ValueError, match="slip_check takes a random specimen"):
        slip.slip_check(lattice.unit_cell("fcc").cell)
    assert slip.slip_free_displacement([1.0], [0.0], [0.0]) == (math.inf, 0)  # the valid edge f0 = 0, dt = 0
