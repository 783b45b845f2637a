"""The LAMMPS input, its run and cache, and the pre-compressed cell's linearisation (Section 2.2)."""
import json
import math

import numpy as np
import pytest
import sympy

from derivations import cells, dem, lattice, precompression, response
from derivations.claims import ch08_dem
from derivations.symbols import K_n, K_t


# ---------------------------------------------------------------- LAMMPS input generation
def test_input_has_every_sphere_and_the_contact_law():
    atoms = lattice.cell("fcc")
    text = dem.lammps_input(atoms, "free", alpha=0.5)
    assert text.count("create_atoms 1 single") == len(atoms) == 14
    assert "pair_coeff * * hooke 1 " in text and "tangential linear_history 0.5 " in text
    assert "fix integrate all nve/sphere" in text
    assert "fix integrate all nve\n" in dem.lammps_input(atoms, "prohibited")


def test_input_diameter_carries_the_overlap():
    atoms = lattice.cell("bcc")
    text = dem.lammps_input(atoms, overlap=0.02, increment=0.001)
    assert "set type 1 diameter 2.02" in text


def test_walls_zero_only_the_wall_normal_force():
    atoms = lattice.cell("fcc")
    text = dem.lammps_input(atoms)
    masks = lattice.face_masks(atoms)
    for k, name in enumerate("xyz"):
        comps = ["NULL"] * 3
        comps[k] = "0.0"
        assert f"fix wall_{name}hi {name}hi setforce {' '.join(comps)}" in text
        ids = next(line for line in text.splitlines() if line.startswith(f"group {name}hi id")).split()[3:]
        assert sorted(int(i) - 1 for i in ids) == sorted(np.where(masks[:, k, 1])[0].tolist())


def test_the_loaded_wall_moves_along_its_axis_only():
    text = dem.lammps_input(lattice.cell("fcc"), axis=1)
    assert "velocity yhi set NULL ${load_velocity} NULL" in text
    assert "velocity yhi set NULL 0.0 NULL" in text


def test_write_input(tmp_path):
    path = dem.write_input(lattice.cell("sc"), tmp_path / "sc.in")
    assert path.read_text() == dem.lammps_input(lattice.cell("sc"))


@pytest.mark.parametrize("settings, word", [
    ({"alpha": -0.1}, "alpha"), ({"alpha": float("nan")}, "alpha"), ({"mu": 2e4}, "mu"),
    ({"K_n": 0}, "K_n"), ({"overlap": -1}, "overlap"), ({"increment": 1.0}, "increment"),
    ({"axis": 3}, "axis"), ({"damping": 1}, "unknown settings"),
])
def test_bad_settings_are_refused(settings, word):
    with pytest.raises(ValueError, match=word):
        dem.lammps_input(lattice.cell("fcc"), **settings)


def test_bad_rotation_is_refused():
    with pytest.raises(ValueError, match="rotation"):
        dem.lammps_input(lattice.cell("fcc"), "locked")


# ---------------------------------------------------------------- a tiny LAMMPS run and the cache
def test_tiny_run_reproduces_the_lone_bcc_cell():
    run = dem.run(lattice.cell("bcc"), "prohibited", alpha=0.5)
    assert run["contacts"] == 8 and run["ke"] < 1e-25
    assert abs(run["nu"] - 0.2) < 1e-4  # Eq. (6) at alpha = 1/2
    assert abs(run["nu"] - precompression.poisson_ratio("bcc", 2e-5, 0.5, "prohibited")) < 1e-6


def test_cache_holds_every_case_and_agrees_with_a_rerun():
    results = json.loads(dem.CACHE.read_text())
    assert set(results) == {dem.case_key(*case) for case in dem.CASES}
    case = ("fcc", 1, "free", 0.5, {})
    assert abs(dem.run_case(*case)["nu"] - dem.cached(*case)["nu"]) < 1e-9


def test_cache_miss_says_how_to_rebuild():
    with pytest.raises(KeyError, match="rebuild-cache"):
        dem.cached("fcc", 1, "free", 0.123)


def test_cached_lone_fcc_with_rotation_is_eq4_star_with_xi_11_15():
    for a in dem.ALPHAS:
        a_star = 11 / 15 * a
        assert abs(dem.cached("fcc", 1, "free", a)["nu"] - (1 - a_star) / (3 + a_star)) < 1e-4


# ---------------------------------------------------------------- the pre-stressed linearisation
@pytest.mark.parametrize("kind", ["fcc", "bcc"])
@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_zero_overlap_is_the_exact_linear_cell(kind, rotation):
    exact = response.poisson_ratio(response.wall_forces(cells.uniaxial(kind, "lone", rotation)))
    for a in (0.25, 1.0, 1.75):
        value = float(exact.subs(K_t, sympy.nsimplify(a) * K_n))
        assert abs(precompression.poisson_ratio(kind, 0.0, a, rotation) - value) < 1e-12


def test_overlap_to_zero_gives_one_half():
    assert abs(precompression.poisson_ratio("bcc", 0.0, 0.7) - 0.5) < 1e-13
    excess = [precompression.poisson_ratio("bcc", f * 2, 0.7) - 0.5 for f in (1e-3, 1e-4, 1e-5, 1e-6)]
    assert all(a > b > 0 for a, b in zip(excess, excess[1:]))
    assert abs(excess[-1] / 1e-6 - 0.75) < 1e-3


def test_section_2_2_numbers():
    assert round(precompression.poisson_ratio("bcc", 0.02, 0.5), 3) == 0.508
    assert round(precompression.poisson_ratio("bcc", 0.002, 0.5), 4) == 0.5008


def test_geometric_stiffness_is_what_moves_nu():
    """Without the -(N0/L) term the pre-compressed BCC cell would stay at exactly 1/2."""
    atoms = lattice.cell("bcc")
    K, _ = precompression.prestressed_stiffness(atoms, 0.02, 1.0, 0.5)
    K0, _ = precompression.prestressed_stiffness(atoms, 0.0, 1.0, 0.5)
    assert not np.allclose(K, K0)
    assert np.allclose(K, K.T)


def test_tangent_stiffness_has_no_negative_mode():
    eig = precompression.tangent_eigenvalues("bcc", 0.02, 0.5)
    assert eig.min() > -1e-12 and (np.abs(eig) < 1e-12).sum() == 11


@pytest.mark.parametrize("overlap", [-0.1, 2.0, float("nan"), math.inf, True])
def test_bad_overlap(overlap):
    with pytest.raises(ValueError, match="overlap"):
        precompression.poisson_ratio("bcc", overlap, 0.5)


@pytest.mark.parametrize("a", [-1, float("nan")])
def test_bad_alpha(a):
    with pytest.raises(ValueError, match="alpha"):
        precompression.poisson_ratio("bcc", 0.01, a)


def test_bad_stress_lever_and_axis():
    with pytest.raises(ValueError, match="stress"):
        precompression.poisson_ratio("bcc", 0.01, 0.5, stress="pk2")
    with pytest.raises(ValueError, match="lever"):
        precompression.poisson_ratio("bcc", 0.01, 0.5, lever="contact")
    with pytest.raises(ValueError, match="axis"):
        precompression.uniaxial_response("bcc", 0.01, 0.5, axis=5)


def test_dem_agreement_tolerance_is_not_trivially_met():
    """A wrong reference (rotation prohibited for the free FCC cell) must fail the DEM comparison."""
    exact_prohibited = ch08_dem.linear_nu("fcc", "prohibited")
    free = ch08_dem.dem_nu("fcc", 1, "free")
    from derivations.symbols import alpha
    worst = max(abs(nu - float(exact_prohibited.subs(alpha, a))) for a, nu in free.items())
    assert worst > 100 * ch08_dem.DEM_AGREEMENT


def test_prestressed_solve_reports_an_excited_zero_energy_mode():
    """The pre-stressed cell goes through the common solver: its spins are reported, and a load on one is an error."""
    import numpy as np
    from derivations import boundary, lattice, precompression, solve

    atoms = lattice.cell("bcc")
    asm = precompression.prestressed_assembly(atoms, 0.02)
    walls = boundary.walls(atoms, [-1.0, 0.0, 0.0])
    problem = solve.Problem(asm, walls)
    mechanisms = problem.mechanisms(0.5)
    assert mechanisms.count == 11 and len(mechanisms.spins(asm.contacts)) == 8  # 8 corner spins, 3 other (as unstressed)
    corner = int(np.where(np.bincount(np.r_[asm.contacts.i, asm.contacts.j]) == 1)[0][0])
    c = int(np.where((asm.contacts.i == corner) | (asm.contacts.j == corner))[0][0])
    forces = np.zeros(6 * len(atoms))
    forces[6 * corner + 3:6 * corner + 6] = asm.normals[c]  # a moment about the contact normal: it drives the spin
    with pytest.raises(ValueError, match="excites a zero-energy mode: sphere .* spins about its contact normal"):
        solve.Problem(asm, walls, forces=forces).solve(0.5)
