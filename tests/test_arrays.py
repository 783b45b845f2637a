"""The sparse array solver: the exact lone cells to 1e-10, symmetry and sweep shortcuts, mechanisms, bad input, the cache."""
import numpy as np
import pytest
import sympy

from derivations import arrays, cells, contacts, lattice, response, solve, stiffness
from derivations.symbols import K_n, K_t, delta11

ALPHAS = (0.0, 0.25, 0.5, 1.0, 1.5, 2.0)


def exact_forces(kind, element, rotation, alpha):
    """The wall forces of derivations.cells (exact, sympy) at K_n = 1, K_t = alpha, delta11 = 1."""
    F = cells.face_forces(kind, element, rotation)
    return np.array([float(f.subs({K_n: 1, K_t: alpha, delta11: 1})) for f in F])


@pytest.mark.parametrize("kind, element, rotation", [
    ("fcc", "lone", "free"), ("fcc", "lone", "prohibited"), ("fcc", "material", "free"),
    ("fcc", "material", "prohibited"), ("bcc", "lone", "free"), ("bcc", "lone", "prohibited"),
])
def test_wall_forces_equal_the_exact_cells(kind, element, rotation):
    problem = solve.uniaxial_problem(lattice.cell(kind), axis="x", rotation=rotation, element=element)
    for alpha in ALPHAS:
        np.testing.assert_allclose(problem.solve(alpha).wall_forces(), exact_forces(kind, element, rotation, alpha),
                                   rtol=0, atol=1e-10)


@pytest.mark.parametrize("alpha", ALPHAS)
def test_lone_cells_nu_by_the_papers_formulas(alpha):
    fcc = solve.uniaxial_problem(lattice.cell("fcc"), axis="x", rotation="free").solve(alpha).poisson_ratio()
    assert abs(fcc - (1 - 11 * alpha / 15) / (3 + 11 * alpha / 15)) < 1e-10  # Eq. (4)*, xi = 11/15
    bcc = solve.uniaxial_problem(lattice.cell("bcc"), axis="x", rotation="free").solve(alpha).poisson_ratio()
    assert abs(bcc - 0.5) < 1e-10  # Section 2.2: nu = 1/2 for every alpha
    for kind, c in (("fcc", 3), ("bcc", 2)):  # rotation prohibited: Eqs. (4) and (6)
        nu = solve.uniaxial_problem(lattice.cell(kind), axis="x", rotation="prohibited").solve(alpha).poisson_ratio()
        assert abs(nu - (1 - alpha) / (c + alpha)) < 1e-10


def test_material_element_xi_is_four_fifths():
    for alpha in (0.5, 1.0, 2.0):
        F = solve.uniaxial_problem(lattice.cell("fcc"), axis="x", rotation="free", element="material").solve(alpha).wall_forces()
        assert abs(F[0] + 2 * (1 + 0.8 * alpha)) < 1e-10 and abs(F[1] + (1 - 0.8 * alpha)) < 1e-10


def test_rotations_and_translations_equal_the_exact_solution():
    exact = cells.uniaxial("fcc", "lone", "free")
    q_exact = np.array([float(v.subs({K_n: 1, K_t: 1, delta11: 1})) for v in exact.q])
    q = solve.uniaxial_problem(lattice.cell("fcc"), axis="x", rotation="free").solve(1.0).q
    np.testing.assert_allclose(q, q_exact, rtol=0, atol=1e-10)
    assert np.abs(q.reshape(-1, 6)[:, 3:]).max() > 0.1  # the corners do rotate: R theta = 1/(5 sqrt 2)


def test_energy_equals_boundary_work_and_contact_outputs_are_consistent():
    s = solve.uniaxial_problem(lattice.array("fcc", 2), axis="x", rotation="free").solve(0.7)
    assert abs(s.energy() - 0.5 * s.reactions @ s.q) < 1e-10
    d, n = s.relative_displacements(), s.problem.assembly.normals
    t = s.tangential_displacements()
    np.testing.assert_allclose(np.einsum("mi,mi->m", t, n), 0, atol=1e-12)
    np.testing.assert_allclose(t + n * s.normal_displacements()[:, None], d, atol=1e-12)


def test_bcc_lone_cell_mechanisms_counted_and_named():
    problem = solve.uniaxial_problem(lattice.cell("bcc"), axis="x", rotation="free")
    mech = problem.mechanisms(1.0)
    assert mech.count == 11
    assert len(mech.spins(problem.assembly.contacts)) == 8  # the corner spheres spin about their one normal
    assert problem.mechanisms(0.0).count == 0  # at alpha = 0 the rotations are dropped, the rest is rigid
    assert "11 zero-energy modes: 8 one-contact spheres" in mech.summary(problem.assembly.contacts)


def test_a_load_that_excites_a_mechanism_is_an_error_naming_it():
    atoms = lattice.cell("bcc")
    found = contacts.find_contacts(atoms)
    z = contacts.coordination(atoms, found)
    corner = int(np.where(z == 1)[0][0])
    c = int(np.where((found.i == corner) | (found.j == corner))[0][0])
    forces = np.zeros(6 * len(atoms))
    forces[6 * corner + 3:6 * corner + 6] = found.normals[c]  # a moment about the contact normal
    problem = solve.uniaxial_problem(atoms, axis="x", rotation="free", forces=forces)
    with pytest.raises(ValueError, match="excites a zero-energy mode"):
        problem.solve(1.0)
    forces[6 * corner + 3:6 * corner + 6] = 0
    forces[6 * 8 + 1] = 0.0  # no load on a mode: solves
    assert abs(solve.uniaxial_problem(atoms, axis="x", rotation="free", forces=forces).solve(1.0).poisson_ratio() - 0.5) < 1e-10


def test_prohibiting_the_corner_rotations_of_the_lone_fcc_cell_removes_the_effect():
    atoms = lattice.cell("fcc")
    corners = [s for s, g in enumerate(lattice.grid_coordinates(atoms).tolist()) if set(g) <= {0, 2}]
    nu = solve.uniaxial_problem(atoms, axis="x", rotation=corners).solve(1.0).poisson_ratio()
    assert abs(nu - 0.0) < 1e-10  # Eq. (4) at alpha = 1


@pytest.mark.parametrize("kind, n", [("fcc", 3), ("bcc", 3)])
def test_rotation_starts_at_the_edges_and_corners(kind, n):
    """Only corner and edge spheres feel a moment under the affine strain; prohibit theirs alone and zeta = 1."""
    atoms = lattice.array(kind, n)
    M, planes = arrays.affine_moments(atoms), arrays.boundary_planes(atoms)
    driven = np.where(M > 1e-12)[0]
    assert set(planes[driven]) == {2, 3} and np.all(M[planes <= 1] < 1e-12)
    for alpha in (0.5, 1.5):
        nu = solve.uniaxial_problem(atoms, axis="x", rotation=driven).solve(alpha).poisson_ratio()
        assert abs(response.zeta_eq4star(nu, alpha, kind) - 1) < 1e-10
        nu_free = solve.uniaxial_problem(atoms, axis="x", rotation="free").solve(alpha).poisson_ratio()
        assert response.zeta_eq4star(nu_free, alpha, kind) < 0.99


@pytest.mark.parametrize("kind, n", [("fcc", 1), ("fcc", 2), ("fcc", 3), ("bcc", 1), ("bcc", 2), ("bcc", 3)])
def test_octant_equals_the_whole_array(kind, n):
    atoms = lattice.array(kind, n)
    for rotation in ("free", "prohibited"):
        whole, part = solve.uniaxial_problem(atoms, axis="x", rotation=rotation), solve.octant_problem(atoms, axis="x", rotation=rotation)
        for alpha in (0.0, 0.4, 1.3):
            a, b = whole.solve(alpha), part.solve(alpha)
            np.testing.assert_allclose(b.wall_forces(), a.wall_forces(), rtol=0, atol=1e-9)
            assert abs(a.energy() - b.energy()) < 1e-9


def test_krylov_sweep_equals_direct_sweep():
    problem = solve.octant_problem(lattice.array("bcc", 5), axis="x", rotation="free")
    alphas = np.linspace(0, 2, 21)
    np.testing.assert_allclose(problem.sweep(alphas, "krylov"), problem.sweep(alphas, "direct"), rtol=0, atol=1e-10)


def test_strain_axis_does_not_matter_for_a_cube():
    atoms = lattice.array("fcc", 2)
    nus = [solve.uniaxial_problem(atoms, axis=axis, rotation="free").solve(0.8).poisson_ratio() for axis in ("x", "y", "z")]
    np.testing.assert_allclose(nus, nus[0], atol=1e-10)


@pytest.mark.parametrize("kind, c", [("fcc", 3), ("bcc", 2)])
def test_periodic_bulk_has_no_rotation_effect(kind, c):
    problem = solve.periodic_problem(lattice.unit_cell(kind), axis="x", rotation="free")
    for alpha in (0.3, 1.0, 1.7):
        s = problem.solve(alpha)
        assert abs(s.poisson_ratio() - (1 - alpha) / (c + alpha)) < 1e-10
        assert np.abs(s.rotations).max() < 1e-10


def test_bad_input_is_a_clear_error():
    atoms = lattice.cell("fcc")
    empty = contacts.Contacts(i=np.zeros(0, int), j=np.zeros(0, int), branch=np.zeros((0, 3)))
    with pytest.raises(ValueError, match="contact list is empty"):
        stiffness.assemble(contacts.network(atoms, found=empty))
    unequal = atoms.copy()
    unequal.info.update(atoms.info)
    unequal.set_array("radii", np.r_[np.ones(len(atoms) - 1), 1.1])
    with pytest.raises(ValueError, match="unequal radii"):
        stiffness.assemble(contacts.network(unequal))
    for axis in ("w", 3, -1, True):
        with pytest.raises(ValueError, match="strain axis"):
            solve.uniaxial_problem(atoms, axis=axis)
    problem = solve.uniaxial_problem(atoms)
    for alpha in (-0.1, float("nan"), float("inf"), "1"):
        with pytest.raises(ValueError, match="alpha"):
            problem.solve(alpha)
    with pytest.raises(ValueError, match="method"):
        problem.sweep([1.0], "lu")
    with pytest.raises(ValueError, match="periodic"):
        solve.periodic_problem(atoms)


def test_cache_holds_the_recomputed_sweep():
    alphas, nu = arrays.cached("fcc", 2, "free")
    np.testing.assert_allclose(nu, arrays.sweep("fcc", 2, "free", tuple(alphas)), rtol=0, atol=1e-10)
    with pytest.raises(KeyError, match="rebuild-cache"):
        arrays.cached("fcc", 11, "free")


def test_zeta_fit_inverts_eq4star():
    a = np.linspace(0.1, 2, 20)
    for kind in ("fcc", "bcc"):
        nu = response.nu_eq4star(a, 0.87, kind)
        assert abs(response.fit_zeta(nu, a, kind) - 0.87) < 1e-12
        np.testing.assert_allclose(response.zeta_eq4star(nu, a, kind), 0.87)
