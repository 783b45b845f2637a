"""Section 4 on our random specimens: the uniaxial-strain test, the fits, rotations, slip, and the cache."""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from derivations import contacts, ledger, measurements as M, packing, stiffness


@pytest.fixture(scope="module")
def specimen():
    return M.specimen_atoms("box-3430-s1", 0.02)


@pytest.fixture(scope="module")
def at_alpha_1(specimen):
    """z load at alpha = 1 on one 3430-sphere specimen, rotation free and prohibited."""
    out = {}
    for rotation in ("free", "prohibited"):
        problems = M.uniaxial_problems(specimen, rotation)
        out[rotation] = problems[2].solve(1.0)
        problems[2].free_memory()
    return out


def test_rotation_prohibited_at_alpha_1_gives_zero_lateral_force(at_alpha_1):
    """K_t = K_n and no rotation: the displacement components decouple, nu = 0 for any network (Part I)."""
    F = at_alpha_1["prohibited"].wall_forces()
    assert abs(F[2]) > 1
    assert abs(F[0]) < 1e-9 * abs(F[2]) and abs(F[1]) < 1e-9 * abs(F[2])


def test_rotation_free_at_alpha_1_gives_positive_poisson_ratio(at_alpha_1):
    F = at_alpha_1["free"].wall_forces()
    assert F[0] / (F[0] + F[2]) > 0.03 and F[1] / (F[1] + F[2]) > 0.03


def test_random_specimen_is_in_equilibrium_and_wall_forces_balance(at_alpha_1):
    """The high z wall's force equals minus the low z wall's: the spheres are in equilibrium as a whole."""
    s = at_alpha_1["free"]
    masks = packing.atoms_wall_masks(s.problem.assembly.atoms)
    r = s.reactions.reshape(-1, 6)
    high, low = r[masks[:, 2, 1], 2].sum(), r[masks[:, 2, 0], 2].sum()
    assert high == pytest.approx(-low, rel=1e-9)
    assert high == pytest.approx(s.wall_forces()[2], rel=1e-12)


def test_the_lever_arm_is_the_radius_even_for_overlapping_spheres(specimen):
    """A rigid rotation of one sphere moves its contact points by R theta x n: tangential, not d/2 theta x n."""
    found = packing.atoms_contacts(specimen)
    lengths = np.linalg.norm(found.branch, axis=1)
    assert lengths.min() < 2 * specimen.info["R"] * (1 - 1e-3)  # there are overlaps
    asm = stiffness.assemble(contacts.network(specimen, found=found))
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


def test_a_random_specimen_with_a_contact_longer_than_allowed_is_refused(specimen):
    found = packing.atoms_contacts(specimen)
    stretched = packing.Contacts(i=found.i, j=found.j, branch=found.branch * 1.01)
    with pytest.raises(ValueError, match="random specimen's contacts"):
        stiffness.assemble(contacts.network(specimen, found=stretched))


def test_lateral_ratios_pair_each_load_with_its_two_lateral_walls():
    F = np.zeros((3, 1, 3))
    for k in range(3):
        F[k, 0] = [1.0, 2.0, 3.0]
        F[k, 0, k] = 10.0
    nu = M.lateral_poisson_ratios(F)
    assert nu[0, :, 0] == pytest.approx([2 / 12, 3 / 13])
    assert nu[1, :, 0] == pytest.approx([3 / 13, 1 / 11])
    assert nu[2, :, 0] == pytest.approx([1 / 11, 2 / 12])


@pytest.mark.parametrize("equation", list(M.CURVES))
def test_fit_recovers_the_xi_of_a_curve(equation):
    a = np.array(M.FIT_ALPHAS)
    nu = np.tile(M.curve(equation, a, 0.63), (6, 1))
    xi, rms = M.fit_xi(equation, a, nu)
    assert xi == pytest.approx(0.63, abs=1e-5) and rms < 1e-6


def test_fit_recovers_cambous_mu():
    a = np.array(M.FIT_ALPHAS)
    mu, rms = M.fit_mu(a, M.cambou(a, 0.4)[None, :])
    assert mu == pytest.approx(0.4, abs=1e-5) and rms < 1e-6


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match="equation '12'"):
        M.curve("12", [1.0], 0.5)
    with pytest.raises(ValueError, match="xi = -0.1"):
        M.curve("15", [1.0], -0.1)
    with pytest.raises(ValueError, match="mu = 1.5"):
        M.cambou([1.0], 1.5)
    with pytest.raises(ValueError, match="rotation = 'sometimes'"):
        M.uniaxial_problems(None, rotation="sometimes")
    with pytest.raises(ValueError, match="every rotation is zero"):
        M.max_over_rms(np.zeros(4))
    with pytest.raises(KeyError, match="box-3430-s1-g0.3"):
        M.cached("box-3430-s1", 0.3)


def test_max_over_rms():
    assert M.max_over_rms([1.0, 1.0, 1.0, 3.0]) == pytest.approx(3 / math.sqrt(3))


def test_clustering_sees_touching_fast_spheres():
    # a chain 0-1-2-...-19; spheres 5 and 6 (neighbours) rotate fast
    i, j = np.arange(19), np.arange(1, 20)
    m = np.ones(20)
    m[[5, 6]] = 10.0
    c = M.clustering(m, i, j, factor=2.0)
    assert c["count"] == 2 and c["neighbour_fraction"] == 1.0 and c["largest_cluster"] == 2
    assert c["neighbour_fraction_random"] < 0.5


def test_slip_free_displacement_of_one_contact():
    """f0 = 1, d_n = 1, |d_t| = 2, mu_f = 0.5: 2 delta <= 0.5 (1 + delta) gives delta* = 1/3."""
    n = np.array([[0.0, 0.0, 1.0]])
    force = np.array([[2.0, 0.0, -1.0]])  # on sphere i: tangential 2, normal -1 (compressive increment 1)
    sol = SimpleNamespace(contact_forces=lambda: force, problem=SimpleNamespace(assembly=SimpleNamespace(normals=n)))
    dn, dt = M.contact_increments(sol)
    assert dn == pytest.approx([1.0]) and dt == pytest.approx([2.0])
    delta, critical = M.slip_free_displacement(dn, dt, [1.0], friction=0.5)
    assert delta == pytest.approx(1 / 3) and critical == 1
    delta, _ = M.slip_free_displacement(dn, dt, [0.0], friction=0.5)
    assert delta == 0.0  # a touching contact (no initial force) slips at once
    assert M.slip_free_displacement([1.0], [0.4], [0.0], friction=0.5) == (math.inf, 0)  # sticks at any delta


def test_the_cache_holds_every_specimen_and_the_six():
    names = {M.key(r["name"], r["g"]) for r in M.measured()}
    assert names == {M.key(n, g) for n, g in M.specimens_to_measure()}
    assert [r["name"] for r in M.six()] == list(M.SIX)


def test_the_cached_sweep_matches_a_fresh_solve(specimen):
    """Two alphas of the stored sweep of one specimen, recomputed (direct PARDISO, not Krylov)."""
    row = M.cached("box-3430-s1", 0.02)
    problems = M.uniaxial_problems(specimen, "free")
    for alpha in (0.3, 1.7):
        fresh = problems[0].solve(alpha).wall_forces()
        stored = row["forces_free"][0][row["alphas"].index(alpha)]
        np.testing.assert_allclose(fresh, stored, rtol=1e-8)
    problems[0].free_memory()


def test_the_cached_specimens_show_the_rotation_effect():
    """Every specimen: the fitted xi with rotation free below that with rotation prohibited (near 1)."""
    for row in M.measured():
        free, prohibited = M.fits(row, "free")["15"][0], M.fits(row, "prohibited")["15"][0]
        assert free < prohibited - 0.05, row["name"]
        assert 0.85 < prohibited < 1.3, (row["name"], row["g"], prohibited)


@pytest.mark.parametrize("claim_id", [c for c, e in ledger.claims().items()
                                      if e.notebook.endswith("10-section4-random-specimens.ipynb")
                                      and e.status in ("reproduced", "differs")])
def test_section4_claims_recompute(claim_id):
    ledger.verify(claim_id)


def test_a_jammed_frictionless_network_carries_no_stress_and_is_left_out():
    """g = 0 at alpha = 0: fewer contacts than free translations; the walls move it unstressed, so no nu(0)."""
    row = M.cached("box-3430-s1", 0.0)
    use = M.stressed(row)
    assert not use[0] and use[1:].all()
    a, nu = M.poisson_ratios(row)
    assert a[0] > 0 and np.isfinite(nu).all()
    atoms = M.specimen_atoms("box-3430-s1", 0.0)
    free_translations = sum(1 for d in M.uniaxial_problems(atoms, "prohibited")[0].free if d % 6 < 3)
    assert row["contacts"] < free_translations
    # compressed: every alpha carries stress
    assert M.stressed(M.cached("box-3430-s1", 0.02)).all()


def test_correlation_of_constant_values_is_refused():
    row = M.cached("box-3430-s1", 0.02)
    with pytest.raises(ValueError, match="at least 3 specimens"):
        M.omega_xi_correlation([row, row, row])


def test_unknown_configuration_is_named(tmp_path):
    with pytest.raises(ValueError, match="unknown configurations \\['box-1-s9'\\]"):
        M.rebuild_cache(only=["box-1-s9"], path=tmp_path / "m.json")
