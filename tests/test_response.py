"""The response stage: one wall-force sum and one Poisson's ratio for both kinds of solution; xi and zeta."""
import numpy as np
import pytest
import sympy

from derivations import boundary, cells, lattice, response, solve
from derivations.symbols import K_n, K_t, delta11


def test_zeta_fit_inverts_eq4star():
    a = np.linspace(0.1, 2, 20)
    for kind in ("fcc", "bcc"):
        nu = response.nu_eq4star(a, 0.87, kind)
        assert abs(response.fit_zeta(nu, a, kind) - 0.87) < 1e-12
        np.testing.assert_allclose(response.zeta_eq4star(nu, a, kind), 0.87)

@pytest.mark.parametrize("kind", ["fcc", "bcc", "sc"])
def test_wall_forces_of_both_solutions_come_from_one_sum(kind):
    exact = cells.uniaxial(kind, rotation="free")
    sparse = solve.uniaxial_problem(lattice.cell(kind), rotation="free").solve(0.4)
    masks = lattice.face_masks(lattice.cell(kind))
    for solution in (exact, sparse):  # the sum written out: the reactions along k of the spheres on the wall x_k = a
        by_hand = [sum((solution.reactions[6 * s + k] for s in range(len(masks)) if masks[s, k, 1]), 0) for k in range(3)]
        for a, b in zip(response.wall_forces(solution), by_hand):
            assert sympy.simplify(a - b) == 0 if solution is exact else abs(a - b) < 1e-12
    at = {K_n: 1, K_t: sympy.Rational(2, 5), delta11: 1}
    np.testing.assert_allclose([float(f.subs(at)) for f in exact.wall_forces()], sparse.wall_forces(), atol=1e-12)
    nu_exact = float(response.poisson_ratio(exact).subs(at))
    assert abs(nu_exact - response.poisson_ratio(sparse)) < 1e-12


def test_wall_sum_reads_the_mask_and_the_factor():
    b = boundary.walls(lattice.cell("sc"), [-1.0, 0.0, 0.0])
    values = np.zeros(48)
    values[6 * np.where(b.wall_mask[:, 0])[0]] = 1.0  # x-reactions on the four spheres of the face x = a
    assert response.wall_sum(values, b) == (4.0, 0.0, 0.0)
    b.wall_force_scale = -4.0
    assert response.wall_sum(values, b) == (-16.0, 0.0, 0.0)


def test_poisson_ratio_of_forces_and_of_a_solution():
    assert response.poisson_ratio((-3.0, -1.0, -1.0)) == 0.25
    assert response.poisson_ratio((-1.0, -3.0, -1.0), axis=1) == 0.25
    F = cells.face_forces("fcc", element="lone", rotation="prohibited")
    assert response.poisson_ratio(F) == sympy.factor((K_n - K_t) / (3 * K_n + K_t))


def test_xi_is_refused_when_no_single_xi_describes_the_change():
    assert response.xi(3 * K_n + K_t, 3 * K_n + 2 * K_t) == sympy.Rational(1, 2)
    with pytest.raises(ValueError, match="not linear"):
        response.xi(K_n * K_t, K_n)
    with pytest.raises(ValueError, match="K_n terms differ"):
        response.xi(2 * K_n + K_t, K_n + K_t)
    with pytest.raises(ValueError, match="no K_t term"):
        response.xi(K_n, K_n)
    with pytest.raises(ValueError, match="Eqs. \\(4\\)\\* and \\(6\\)\\* are for 'fcc' and 'bcc'"):
        response.nu_eq4star(0.5, 1.0, "sc")


def test_poisson_ratio_needs_one_strain_axis():
    two_walls = solve.Problem(solve.uniaxial_problem(lattice.array("fcc", 2)).assembly,
                              boundary.walls(lattice.array("fcc", 2), [-1.0, -1.0, 0.0])).solve(0.5)
    with pytest.raises(ValueError, match="no single strain axis"):
        response.poisson_ratio(two_walls)
    assert response.poisson_ratio(two_walls, axis=0) == response.poisson_ratio(response.wall_forces(two_walls), axis=0)


def test_boundary_work_and_rotations_of_a_sparse_solution():
    s = solve.octant_problem(lattice.array("fcc", 2), rotation="free").solve(0.5)
    assert abs(response.boundary_work(s) - s.energy()) < 1e-12 * s.energy()  # the whole array's, octant x 8
    exact = cells.uniaxial("fcc", rotation="free")
    sparse = solve.uniaxial_problem(lattice.cell("fcc"), rotation="free").solve(0.5)
    assert response.rotating_spheres(sparse) == response.rotating_spheres(exact)
    assert response.tangential_displacements(sparse).shape == (len(sparse.network), 3)
