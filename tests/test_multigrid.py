"""The multigrid solver (derivations.solve.multigrid) against the direct one, and where it must refuse.

- a random periodic packing's six strain loads, rotation free and prohibited, alpha = 0 and > 0: the same
  solutions as PARDISO's (the direct solver's factorisation), to 1e-8 of the largest dof;
- arrays with zero-energy modes the load leaves alone (the SC array's checkerboard spins): the same forces;
- a load that excites a zero-energy mode: ConvergenceError, as the direct solver's ValueError;
- the rigid modes are zero-energy motions of touching spheres (each breaks if a sign or a lever arm is wrong);
- a wrong near-null space costs iterations, not correctness; bad arguments get ValueErrors.
"""
import numpy as np
import pytest
import scipy.sparse as sp

from derivations import contacts, lattice, stiffness
from derivations.packing_moduli import BetweenWalls, PeriodicCell
from derivations.solve import ConvergenceError, multigrid_solve, periodic_problem, uniaxial_problem
from derivations.solve.multigrid import Hierarchy, block_cg, rigid_modes


@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_random_periodic_packing_matches_the_direct_solver(periodic_random_cell, rotation):
    direct = PeriodicCell(periodic_random_cell, rotation=rotation)
    iterative = PeriodicCell(periodic_random_cell, rotation=rotation, solver="multigrid")
    try:
        for alpha in ((0.0, 0.7) if rotation == "free" else (0.7,)):  # alpha = 0: no rotation stiffness either way
            solved = iterative.solutions(alpha)
            for d, m in zip(direct.solutions(alpha), solved):
                assert np.abs(m.q - d.q).max() <= 1e-8 * np.abs(d.q).max()
            assert solved[0].diagnostics.solver == "multigrid" and 0 < solved[0].diagnostics.iterations <= 60
            C_direct, C_multigrid = direct.tensor(alpha), iterative.tensor(alpha)
            assert np.abs(C_multigrid - C_direct).max() <= 1e-10 * np.abs(C_direct).max()
        assert not iterative.mechanisms(1.0).probed and direct.mechanisms(1.0).probed
    finally:
        direct.free_memory()


def test_modes_the_load_leaves_alone_do_not_matter():
    atoms = lattice.array("sc", 10)  # 1331 spheres between walls, checkerboard spins
    direct, iterative = BetweenWalls(atoms), BetweenWalls(atoms, solver="multigrid")
    try:
        assert direct.mechanisms(0.5).count > 0
        assert np.abs(iterative.forces(0.5) - direct.forces(0.5)).max() <= 1e-9 * np.abs(direct.forces(0.5)).max()
    finally:
        direct.free_memory()


def test_a_load_that_excites_a_mode_is_refused():
    atoms = lattice.array("bcc", 3)
    forces = np.zeros(6 * len(atoms))
    forces[6 * 13 + 3] = 1.0  # a moment on the central sphere: its spin is a zero-energy mode
    problem = uniaxial_problem(atoms, rotation="free", forces=forces)
    with pytest.raises(ValueError, match="excites a zero-energy mode"):
        problem.solve(1.0)
    with pytest.raises(ConvergenceError, match="zero-energy mode"):
        multigrid_solve([problem], 1.0)


@pytest.mark.parametrize("kind", ["sc", "bcc", "fcc"])
def test_rigid_modes_stretch_and_slide_no_contact(kind):
    atoms = lattice.array(kind, 3)
    K = stiffness.assemble(contacts.network(atoms)).stiffness(0.8)
    modes = rigid_modes(atoms)
    assert np.abs(K @ modes).max() <= 1e-12 * abs(K).max()
    turned = modes.copy()
    turned[3::6] *= -1  # turning the spheres the wrong way round
    assert np.abs(K @ turned).max() > 0.1 * abs(K).max()


@pytest.mark.filterwarnings("ignore:Having less target vectors")
def test_a_poor_near_null_space_costs_iterations_not_the_answer(periodic_random_cell):
    problem = periodic_problem(periodic_random_cell, axis="x")
    size = 6 * problem.assembly.n_spheres
    free = np.zeros(size, bool)
    free[problem.free] = True
    K = (sp.diags(free * 1.0) @ problem.assembly.stiffness(1.0) @ sp.diags(free * 1.0) + sp.diags(~free * 1.0)).tocsr()
    b = np.zeros((size, 1))
    b[problem.free, 0] = problem.bA + problem.bB
    answers = []
    for modes in (rigid_modes(problem.assembly.packing) * free[:, None], np.kron(np.ones((size // 6, 1)), np.eye(6))[:, :3]):
        X, iterations = block_cg(K, b, Hierarchy(K, modes), tol=1e-10, maxiter=400)
        answers.append((X, iterations))
    (good, n_good), (poor, n_poor) = answers
    assert n_good < n_poor
    assert np.abs(good - poor).max() <= 1e-7 * np.abs(good).max()


def test_block_cg_solves_each_column_and_says_when_it_cannot():
    rng = np.random.default_rng(3)
    Q = rng.standard_normal((30, 30))
    K = Q @ Q.T + 30 * np.eye(30)
    B = rng.standard_normal((30, 4))
    X, _ = block_cg(K, B, lambda r: r, tol=1e-12)
    assert np.allclose(K @ X, B, atol=1e-9)
    with pytest.raises(ConvergenceError, match="after 2 iterations"):
        block_cg(K, B, lambda r: r, tol=1e-12, maxiter=2)


def test_bad_arguments_are_named():
    problem = uniaxial_problem(lattice.cell("fcc"))
    with pytest.raises(ValueError, match="tol = 0"):
        multigrid_solve([problem], 1.0, tol=0)
    with pytest.raises(ValueError, match="maxiter = 0"):
        multigrid_solve([problem], 1.0, maxiter=0)
    with pytest.raises(ValueError, match="alpha"):
        multigrid_solve([problem], -1.0)
    with pytest.raises(ValueError, match="one assembly"):
        multigrid_solve([problem, uniaxial_problem(lattice.cell("fcc"))], 1.0)
    with pytest.raises(ValueError, match="solver = 'amg'"):
        PeriodicCell(lattice.unit_cell("fcc"), solver="amg")


def test_aggregation_reused_across_alphas_gives_the_fresh_solutions(periodic_random_cell):
    """Multigrid aggregates at its first alpha and reuses the prolongators: the same q, at most two more iterations."""
    from derivations.solve.multigrid import Multigrid

    cell = PeriodicCell(periodic_random_cell, rotation="free", solver="direct")
    problems = cell.problems[:2]
    reused = Multigrid(problems)
    try:
        for alpha in (1.0, 0.3, 2.0):
            again = reused.solve(alpha)
            fresh = multigrid_solve(problems, alpha)
            assert again[0].diagnostics.iterations <= fresh[0].diagnostics.iterations + 2
            direct = [p.solve(alpha) for p in problems]
            for a, d in zip(again, direct):
                assert np.abs(a.q - d.q).max() <= 1e-8 * np.abs(d.q).max()
            for a, f in zip(again, fresh):
                assert np.abs(a.q - f.q).max() <= 1e-8 * np.abs(f.q).max()
    finally:
        cell.free_memory()


def test_with_operator_refuses_another_size():
    atoms = lattice.array("sc", 4)
    asm = stiffness.assemble(contacts.network(atoms))
    M = Hierarchy(asm.stiffness(1.0) + sp.eye(6 * len(atoms)), rigid_modes(atoms), max_coarse=100)
    with pytest.raises(ValueError, match="dofs"):
        M.with_operator(sp.eye(12))


@pytest.mark.parametrize("alpha, rotation", [(0.5, "prohibited"), (0.0, "free"), (0.8, "free")])
def test_the_embedded_system_holds_its_held_dofs_by_identity_rows(alpha, rotation):
    """embed: the held dofs (the walls' prescribed translations, the rotations held when prohibited or at alpha = 0)
    are identity rows and columns of K with zero loads, so K is SPD on all 6N dofs and its solution is the direct
    solver's, dof for dof; without those rows K is singular (Cholesky fails, the dense solve is no solution)."""
    from derivations.solve.multigrid import embed

    atoms = lattice.array("fcc", 2)  # no zero-energy mode between walls, rotation free or prohibited
    problem = uniaxial_problem(atoms, rotation=rotation)
    e = embed([problem], alpha)
    size = 6 * len(atoms)
    solved = np.zeros(size, bool)
    solved[problem.free] = True
    if alpha == 0:
        solved[np.arange(size) % 6 >= 3] = False
    held = np.flatnonzero(~solved)
    assert held.size > 0 and solved.any()
    K = e.K.toarray()
    np.testing.assert_array_equal(K[held][:, held], np.eye(held.size))
    np.testing.assert_array_equal(K[held][:, solved], 0.0)
    assert np.all(e.loads[held] == 0.0)
    np.linalg.cholesky(K)  # positive definite on every dof
    x = np.linalg.solve(K, e.loads[:, 0])
    direct = problem.solve(alpha).q
    assert np.abs(x[problem.free] - direct[problem.free]).max() <= 1e-10 * np.abs(direct).max()
    assert np.abs(x[held]).max() == 0.0
    (s,) = multigrid_solve([problem], alpha)
    assert np.abs(s.q - direct).max() <= 1e-8 * np.abs(direct).max()


def test_rigid_modes_of_unequal_spheres_are_null_vectors_of_the_stiffness():
    """The near-null space given to the aggregation (and to PETSc's GAMG): for spheres of unequal radii (1 and 3
    touching; a CsCl-like block of R = 1 and sqrt3 - 1) the six rigid motions, a rotation turning sphere s by
    R_s omega on its dofs (u, R_s theta), stretch and slide no contact: K @ mode = 0 to round-off of |K|. Modes
    that turn every sphere by omega (the radii ignored) strain every contact of a sphere with R != 1."""
    from derivations import spheres

    directions = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) / np.sqrt(3)
    cluster = spheres.packing(np.vstack([np.zeros(3), 4 * directions]) + 5.0, [3.0, 1.0, 1.0, 1.0, 1.0],
                              periodic=False)
    large = 2.0 * np.indices((3, 3, 3)).reshape(3, -1).T
    small = 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, -1).T
    cscl = spheres.packing(np.vstack([large, small]) + 1.0, np.r_[np.ones(27), np.full(8, np.sqrt(3) - 1)],
                           periodic=False)
    for p, contacts_expected in ((cluster, 4), (cscl, 54 + 64)):
        net = contacts.network(p)
        assert len(net) == contacts_expected
        K = stiffness.assemble(net).stiffness(0.8)
        modes = rigid_modes(p)
        np.testing.assert_array_equal(modes.reshape(len(p), 6, 6)[:, 3:, 3:], p.radii[:, None, None] * np.eye(3))
        assert np.abs(K @ modes).max() <= 1e-12 * abs(K).max()
        assert np.linalg.matrix_rank(modes) == 6
        unscaled = modes.reshape(len(p), 6, 6).copy()
        unscaled[:, 3:, 3:] = np.eye(3)  # every sphere turned by omega, whatever its radius
        assert np.abs(K @ unscaled.reshape(-1, 6)).max() > 0.01 * abs(K).max()
