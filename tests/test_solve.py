"""The solve stage: the exact and the sparse solver agree, share one zero-energy-mode analysis, and refuse a load on a mode."""
import numpy as np
import pytest
import scipy.sparse as sp

from derivations import boundary, cells, contacts, lattice, solve, spheres, stiffness
from derivations.solve import mechanisms, pardiso
from derivations.symbols import K_n, K_t, delta11

ALPHAS = (0.0, 0.25, 0.5, 1.0, 1.5, 2.0)


def exact_forces(kind, element, rotation, alphas):
    """The wall forces of derivations.cells (exact, sympy: solved once) at K_n = 1, K_t = alpha, delta11 = 1, per alpha."""
    F = cells.face_forces(kind, element=element, rotation=rotation)
    return {alpha: np.array([float(f.subs({K_n: 1, K_t: alpha, delta11: 1})) for f in F]) for alpha in alphas}


@pytest.mark.parametrize("kind, element, rotation", [
    ("fcc", "lone", "free"), ("fcc", "lone", "prohibited"), ("fcc", "material", "free"),
    ("fcc", "material", "prohibited"), ("bcc", "lone", "free"), ("bcc", "lone", "prohibited"),
])
def test_wall_forces_equal_the_exact_cells(kind, element, rotation):
    problem = solve.uniaxial_problem(lattice.cell(kind), axis="x", rotation=rotation, element=element)
    exact = exact_forces(kind, element, rotation, ALPHAS)
    for alpha in ALPHAS:
        np.testing.assert_allclose(problem.solve(alpha).wall_forces(), exact[alpha], rtol=0, atol=1e-10)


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
    exact = cells.uniaxial("fcc", element="lone", rotation="free")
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
    forces[:] = 0
    centre = int(np.argmax(np.bincount(np.r_[found.i, found.j])))
    forces[6 * centre + 1] = 1e-3  # a force on the centre sphere: the modes are rotations only, so it solves
    loaded = solve.uniaxial_problem(atoms, axis="x", rotation="free", forces=forces).solve(1.0)
    assert abs(loaded.translations[centre, 1]) > 1e-6
    forces[:] = 0
    assert abs(solve.uniaxial_problem(atoms, axis="x", rotation="free", forces=forces).solve(1.0).poisson_ratio() - 0.5) < 1e-10


def test_krylov_sweep_equals_direct_sweep():
    problem = solve.octant_problem(lattice.array("bcc", 5), axis="x", rotation="free")
    alphas = np.linspace(0, 2, 21)
    np.testing.assert_allclose(problem.sweep(alphas, method="krylov"), problem.sweep(alphas, method="direct"), rtol=0, atol=1e-10)


@pytest.mark.parametrize("kind, c", [("fcc", 3), ("bcc", 2)])
def test_periodic_bulk_has_no_rotation_effect(kind, c):
    problem = solve.periodic_problem(lattice.unit_cell(kind), axis="x", rotation="free")
    for alpha in (0.3, 1.0, 1.7):
        s = problem.solve(alpha)
        assert abs(s.poisson_ratio() - (1 - alpha) / (c + alpha)) < 1e-10
        assert np.abs(s.rotations).max() < 1e-10


def test_bad_input_is_a_clear_error():
    atoms = lattice.cell("fcc")
    apart = spheres.packing([[1, 1, 1], [5, 1, 1]], 1.0, periodic=False)
    with pytest.raises(ValueError, match="contact list is empty"):
        stiffness.assemble(contacts.network(apart))
    with pytest.raises(ValueError, match="a crystal's spheres are equal"):
        lattice.Crystal(atoms.positions, np.r_[np.ones(len(atoms) - 1), 1.1], atoms.cell, False, kind="fcc", cells=1,
                        walls=spheres.Walls(atoms.walls.planes, atoms.walls.masks))
    for axis in ("w", 3, -1, True):
        with pytest.raises(ValueError, match="strain axis"):
            solve.uniaxial_problem(atoms, axis=axis)
    problem = solve.uniaxial_problem(atoms)
    for alpha in (-0.1, float("nan"), float("inf"), "1"):
        with pytest.raises(ValueError, match="alpha"):
            problem.solve(alpha)
    with pytest.raises(ValueError, match="method"):
        problem.sweep([1.0], method="lu")
    with pytest.raises(ValueError, match="periodic"):
        solve.periodic_problem(atoms)

@pytest.mark.parametrize("kind, spins", [("bcc", 8), ("sc", 0), ("fcc", 0)])
def test_both_solvers_find_the_same_mechanisms(kind, spins):
    """One analysis, two arithmetics: the rational null space and the numerical one have the same dimension."""
    exact = cells.uniaxial(kind, rotation="free").mechanisms
    problem = solve.uniaxial_problem(lattice.cell(kind), rotation="free")
    numeric = problem.mechanisms(1.0)
    assert isinstance(exact, solve.Mechanisms) and isinstance(numeric, solve.Mechanisms)
    assert exact.count == numeric.count
    assert len(numeric.spins(problem.assembly.contacts)) == len(exact.spins(problem.assembly.contacts)) == spins
    for k in range(exact.count):  # every exact mode is a zero-energy motion
        assert solve.is_zero_energy(contacts.network(lattice.cell(kind)), exact.mode(k))


def test_sparse_solution_is_orthogonal_to_the_modes():
    problem = solve.uniaxial_problem(lattice.cell("bcc"), rotation="free")
    sol = problem.solve(0.7)
    basis = sol.mechanisms.basis
    x = sol.q[problem.free]
    assert basis.shape[1] == 11 and np.abs(basis.T @ x).max() < 1e-12


def test_exact_solver_refuses_a_periodic_strain_and_a_mismatched_boundary():
    atoms = lattice.unit_cell("fcc")
    net = contacts.network(atoms)
    with pytest.raises(ValueError, match="periodic strain needs the sparse solver"):
        solve.solve_exact(net, boundary.periodic(atoms, np.diag([-1.0, 0, 0])))
    with pytest.raises(ValueError, match="boundary is for 14 spheres, the network has 4"):
        solve.solve_exact(net, boundary.walls(lattice.cell("fcc"), [-delta11, 0, 0]))
    with pytest.raises(ValueError, match="boundary is for 14 spheres, the assembly has 4"):
        solve.Problem(stiffness.assemble(net), boundary.walls(lattice.cell("fcc"), [-1.0, 0, 0]))


def test_null_space_search_on_a_large_system_uses_pardiso():
    """Above the dense limit the modes come from subspace iteration on PARDISO: a chain with two free ends."""
    n = mechanisms.DENSE_LIMIT + 50
    main = np.full(n, 2.0)
    main[[0, -1]] = 1.0
    K = sp.diags([main, -np.ones(n - 1), -np.ones(n - 1)], [0, 1, -1], format="csr")  # a free chain: one mode
    basis = mechanisms.null_space(K)
    assert basis.shape == (n, 1) and np.allclose(np.abs(basis[:, 0]), 1 / np.sqrt(n))
    keep = {}
    assert mechanisms.null_space(K + sp.identity(n, format="csr"), keep=keep).shape == (n, 0)
    assert isinstance(keep["factor"], pardiso.Factor)
    keep["factor"].free()


def test_a_stiffness_that_is_not_positive_semidefinite_is_an_error():
    with pytest.raises(ValueError, match="negative eigenvalue"):
        mechanisms.null_space(sp.csr_matrix(np.diag([1.0, -0.5])))


def test_factor_refuses_a_singular_matrix_when_asked():
    with pytest.raises(pardiso.FactorisationError):
        pardiso.Factor(pardiso.upper(sp.csr_matrix(np.array([[1.0, 1.0], [1.0, 1.0]]))), allow_perturbed=False)


def test_a_zero_matrix_is_all_mechanisms_and_a_moment_at_alpha_zero_is_refused():
    assert mechanisms.null_space(sp.csr_matrix((3, 3))).shape == (3, 3)
    atoms = lattice.cell("fcc")
    forces = np.zeros(6 * len(atoms))
    forces[3] = 1.0
    with pytest.raises(ValueError, match="at alpha = 0 the rotations carry no stiffness"):
        solve.uniaxial_problem(atoms, forces=forces).solve(0.0)


def test_the_energy_of_a_prestressed_assembly_is_the_boundarys_work():
    """Clapeyron: the stored energy, springs and geometric terms, is half the work of the walls' reactions."""
    from derivations import precompression

    atoms = lattice.cell("bcc")
    s = solve.Problem(precompression.prestressed_assembly(atoms, 0.02), boundary.walls(atoms, [-1.0, 0, 0])).solve(0.5)
    work = 0.5 * float(s.q @ s.reactions)
    springs = 0.5 * float(np.einsum("mi,mi->", s.problem.assembly.contact_forces(s.relative_displacements(), None, 0.5),
                                    s.relative_displacements()))
    assert s.energy() == pytest.approx(work, rel=1e-12) and abs(s.energy() - springs) > 1e-3 * abs(springs)


def test_many_negative_modes_that_do_not_separate_are_an_instability():
    """A pre-stress softens a few hinges (held); hundreds of negative modes spread down to -1.5e-4 of the diagonal are
    a packing that buckles: UnstableError (a ValueError), not a numerical failure."""
    n = 2000  # above DENSE_LIMIT: the subspace iteration
    d = np.ones(n)
    d[:300] = np.linspace(-1.5e-4, 1e-5, 300)
    with pytest.raises(mechanisms.UnstableError, match="modes of negative or near-zero stiffness, down to -0.000148"):
        mechanisms.null_space(sp.diags(d).tocsr(), negative=True)
    d = np.ones(n)
    d[:5] = [-1e-7, -5e-8, 0.0, 0.0, 0.0]  # a few hinges of a pre-stressed packing: found, all five
    basis = mechanisms.null_space(sp.diags(d).tocsr(), negative=True)
    assert basis.shape == (n, 5) and np.allclose(np.abs(basis[5:]), 0, atol=1e-9)
    with pytest.raises(mechanisms.UnstableError):  # without negative=True even those are refused
        mechanisms.null_space(sp.diags(d).tocsr())
