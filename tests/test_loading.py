"""Loading a random specimen: the uniaxial-strain test along x, y and z, its solve over alpha and the lateral ratios."""

import numpy as np
import pytest

from derivations import contacts, loading, measurements, packing, stiffness


@pytest.fixture(scope="module")
def specimen():
    return loading.specimen_of("box-3430-s1", 0.02)


@pytest.fixture(scope="module")
def at_alpha_1(specimen):
    """z load at alpha = 1 on one 3430-sphere specimen, rotation free and prohibited."""
    out = {}
    for rotation in ("free", "prohibited"):
        problems = loading.uniaxial_problems(specimen, rotation=rotation)
        out[rotation] = problems[2].solve(1.0)
        problems[2].free_memory()
    return out


def test_rotation_prohibited_at_alpha_1_gives_zero_lateral_force(at_alpha_1):
    """K_t = K_n and no rotation: the displacement components decouple, nu = 0 for any network (Part I)."""
    F = at_alpha_1["prohibited"].wall_forces()
    assert abs(F[2]) > 1
    assert abs(F[0]) < 1e-9 * abs(F[2]) and abs(F[1]) < 1e-9 * abs(F[2])


def test_rotation_free_at_alpha_1_gives_positive_poisson_ratio(at_alpha_1):
    nu_1, nu_2 = loading.lateral_ratios(at_alpha_1["free"].wall_forces(), axis=2)
    assert nu_1 > 0.03 and nu_2 > 0.03


def test_random_specimen_is_in_equilibrium_and_wall_forces_balance(at_alpha_1):
    """The high z wall's force equals minus the low z wall's: the spheres are in equilibrium as a whole."""
    s = at_alpha_1["free"]
    masks = s.problem.assembly.packing.walls.masks
    r = s.reactions.reshape(-1, 6)
    high, low = r[masks[:, 2, 1], 2].sum(), r[masks[:, 2, 0], 2].sum()
    assert high == pytest.approx(-low, rel=1e-9)
    assert high == pytest.approx(s.wall_forces()[2], rel=1e-12)


def test_the_sweep_reads_each_solutions_wall_forces_from_the_response_stage(at_alpha_1):
    """One wall-force sum: ``sweep_wall_forces`` lists ``response.wall_forces`` of each solution."""
    from derivations import response

    s = at_alpha_1["free"]
    assert loading.sweep_wall_forces([[s, None]]) == [[list(response.wall_forces(s)), None]]


def test_the_lever_arm_is_the_radius_even_for_overlapping_spheres(specimen):
    """A rigid rotation of one sphere moves its contact points by R theta x n: tangential, not d/2 theta x n."""
    found = specimen.contacts
    lengths = np.linalg.norm(found.branch, axis=1)
    assert lengths.min() < 2 * specimen.R * (1 - 1e-3)  # there are overlaps
    asm = stiffness.assemble(contacts.network(specimen))
    c = int(np.argmin(lengths))
    q = np.zeros(6 * len(specimen))
    q[6 * found.i[c] + 3: 6 * found.i[c] + 6] = [0.0, 0.0, 1e-3]  # R theta_z of sphere i
    K = asm.A + asm.B
    energy = 0.5 * q @ (K @ q)
    # contacts of sphere i: each tangential spring stretched by |R theta x n|
    mine = (found.i == found.i[c]) | (found.j == found.i[c])
    n = found.normals[mine]
    expected = 0.5 * np.sum(np.linalg.norm(np.cross([0, 0, 1e-3], n), axis=1) ** 2)
    assert energy == pytest.approx(expected, rel=1e-12)


def test_a_random_specimens_contacts_are_its_pairs_within_the_tolerance(specimen):
    found = specimen.contacts
    reach = (specimen.radii[found.i] + specimen.radii[found.j]) * (1 + specimen.tol)
    assert np.all(found.lengths <= reach) and len(found) == len(packing.pairs_within(
        specimen.positions, specimen.cell[0, 0], False, 2 * specimen.R * (1 + specimen.tol))[0])


def test_lateral_ratios_pair_each_load_with_its_two_lateral_walls():
    F = np.zeros((3, 1, 3))
    for k in range(3):
        F[k, 0] = [1.0, 2.0, 3.0]
        F[k, 0, k] = 10.0
    nu = loading.lateral_poisson_ratios(F)
    assert nu[0, :, 0] == pytest.approx([2 / 12, 3 / 13])
    assert nu[1, :, 0] == pytest.approx([3 / 13, 1 / 11])
    assert nu[2, :, 0] == pytest.approx([1 / 11, 2 / 12])
    assert loading.lateral_ratios(F[2, 0], axis=2) == pytest.approx((1 / 11, 2 / 12))


def test_a_bad_rotation_condition_is_named():
    with pytest.raises(ValueError, match="rotation = 'sometimes'"):
        loading.uniaxial_problems(None, rotation="sometimes")


def test_a_jammed_frictionless_network_carries_no_stress_and_is_left_out():
    """g = 0 at alpha = 0: fewer contacts than free translations; the walls move it unstressed, so no nu(0)."""
    row = measurements.cached("box-3430-s1", 0.0)
    use = loading.stressed(row)
    assert not use[0] and use[1:].all()
    a, nu = loading.measured_ratios(row)
    assert a[0] > 0 and np.isfinite(nu).all()
    atoms = loading.specimen_of("box-3430-s1", 0.0)
    free_translations = sum(1 for d in loading.uniaxial_problems(atoms, rotation="prohibited")[0].free if d % 6 < 3)
    assert row["contacts"] < free_translations
    # compressed: every alpha carries stress
    assert loading.stressed(measurements.cached("box-3430-s1", 0.02)).all()


def test_the_ratios_at_one_alpha_are_that_column_of_the_sweep():
    row = measurements.cached("box-3430-s1", 0.02)
    a, nu = loading.measured_ratios(row)
    np.testing.assert_array_equal(loading.measured_ratios_at(row, 0.8), nu[:, list(np.round(a, 10)).index(0.8)])
