"""The boundary stage: frictionless walls, affine boundaries, the periodic cell, the mirror octant, prohibited rotations."""
import numpy as np
import pytest

from derivations import boundary, cells, lattice, response, solve


def test_walls_prescribe_only_the_normal_translation_of_wall_spheres():
    atoms = lattice.cell("fcc")
    b = boundary.walls(atoms, [-1.0, 0.0, 0.0])
    masks = lattice.face_masks(atoms)
    for s in range(len(atoms)):
        for k in range(3):
            on_wall = masks[s, k].any()
            assert (6 * s + k in b.prescribed) == on_wall
            if on_wall:
                assert b.prescribed[6 * s + k] == (-1.0 if (k == 0 and masks[s, 0, 1]) else 0)
        assert not any(6 * s + r in b.prescribed for r in range(3, 6))  # rotations free
    assert b.axis == 0 and b.wall_mask.shape == (14, 3) and b.wall_mask[:, 0].sum() == 5


def test_frictionless_walls_carry_no_tangential_force():
    """With every tangential translation on the walls free, the reactions are normal: the walls' tangential load is zero."""
    sol = cells.uniaxial("fcc", rotation="free")
    masks = lattice.face_masks(sol.network.packing)
    for s in range(sol.network.n_spheres):
        for k in range(3):
            if not masks[s, k].any():
                assert 6 * s + k not in sol.reactions


def test_a_changed_wall_condition_changes_the_answer():
    """Break the wall condition: the loaded wall holding its spheres tangentially (a 2 x 2 x 2 FCC array) moves nu."""
    atoms = lattice.array("fcc", 2)
    problem = solve.uniaxial_problem(atoms, rotation="free")
    sticky = boundary.walls(atoms, [-1.0, 0.0, 0.0])
    for s in np.where(lattice.face_masks(atoms)[:, 0, 1])[0]:
        sticky.prescribed[6 * s + 1] = sticky.prescribed[6 * s + 2] = 0.0
    nu_walls = response.poisson_ratio(problem.solve(0.5))
    nu_sticky = response.poisson_ratio(solve.Problem(problem.assembly, sticky).solve(0.5))
    assert abs(nu_sticky - nu_walls) > 1e-4
    lone = solve.uniaxial_problem(lattice.cell("fcc"), rotation="free")
    assert abs(response.poisson_ratio(lone.solve(0.5)) - 19 / 101) < 1e-12  # Eq. (4)*: zeta = 11/15, alpha = 1/2


def test_octant_keeps_an_eighth_and_halves_mirror_contacts():
    atoms = lattice.array("bcc", 2)
    part = boundary.octant(atoms, axis="x")
    g = lattice.grid_coordinates(atoms)[part.spheres]
    assert g.max() == 2 and len(part.spheres) == 9  # the BCC cell of side 2 grid steps
    on_mid = (g[part.network.contacts.i] == 2) & (g[part.network.contacts.j] == 2)
    np.testing.assert_array_equal(part.network.weights, 0.5 ** on_mid.sum(axis=1))
    b = part.boundary
    assert (b.wall_force_scale, b.copies, b.axis) == (-4.0, 8, 0)
    np.testing.assert_array_equal(b.part_of, part.spheres)
    mid = np.where(g[:, 1] == 2)[0][0]
    assert b.prescribed[6 * mid + 1] == 0.0 and b.prescribed[6 * mid + 3] == 0.0 and b.prescribed[6 * mid + 5] == 0.0
    assert 6 * mid + 4 not in b.prescribed  # the spin about the mirror normal stays free
    slab = atoms.subset(np.flatnonzero(lattice.grid_coordinates(atoms)[:, 0] <= 2))  # 1 x 2 x 2 cells: not a cube
    with pytest.raises(ValueError, match="octant needs a cube array"):
        boundary.octant(slab)


def test_periodic_cell_holds_one_sphere_and_carries_the_strain():
    atoms = lattice.unit_cell("bcc")
    E = np.diag([-1.0, 0.0, 0.0])
    b = boundary.periodic(atoms, E, rotation="prohibited")
    assert sorted(d for d in b.prescribed if d % 6 < 3) == [0, 1, 2]
    assert sum(1 for d in b.prescribed if d % 6 >= 3) == 3 * len(atoms)
    np.testing.assert_array_equal(b.strain, E)
    with pytest.raises(ValueError, match="periodic cell"):
        boundary.periodic(lattice.cell("bcc"), E)
    with pytest.raises(ValueError, match="3 x 3"):
        boundary.periodic(atoms, np.eye(2))


def test_rotation_and_axis_choices():
    b = boundary.prohibit_rotations(boundary.Boundary(3), [0, 2])
    assert sorted(b.prescribed) == [3, 4, 5, 15, 16, 17]
    assert boundary.check_axis("z") == 2 and boundary.check_axis(1) == 1
    for bad in ("w", 3, True, 1.0):
        with pytest.raises(ValueError, match="strain axis"):
            boundary.check_axis(bad)
    with pytest.raises(ValueError, match="rotation = 'sometimes'"):
        boundary.check_rotation("sometimes")
    with pytest.raises(ValueError, match=r"spheres \[7\]"):
        boundary.prohibit_rotations(boundary.Boundary(3), [7])
    with pytest.raises(ValueError, match="one wall displacement per axis"):
        boundary.walls(lattice.cell("sc"), [1.0, 0.0])
    with pytest.raises(ValueError, match="3 x 3 displacement gradient"):
        boundary.affine(lattice.cell("sc"), np.zeros(3))


@pytest.mark.parametrize("kind, n", [("fcc", 1), ("fcc", 2), ("fcc", 3), ("bcc", 1), ("bcc", 2), ("bcc", 3)])
def test_octant_equals_the_whole_array(kind, n):
    atoms = lattice.array(kind, n)
    for rotation in ("free", "prohibited"):
        whole, part = solve.uniaxial_problem(atoms, axis="x", rotation=rotation), solve.octant_problem(atoms, axis="x", rotation=rotation)
        for alpha in (0.0, 0.4, 1.3):
            a, b = whole.solve(alpha), part.solve(alpha)
            np.testing.assert_allclose(b.wall_forces(), a.wall_forces(), rtol=0, atol=1e-9)
            assert abs(a.energy() - b.energy()) < 1e-9


def test_strain_axis_does_not_matter_for_a_cube():
    atoms = lattice.array("fcc", 2)
    nus = [solve.uniaxial_problem(atoms, axis=axis, rotation="free").solve(0.8).poisson_ratio() for axis in ("x", "y", "z")]
    np.testing.assert_allclose(nus, nus[0], atol=1e-10)


def test_octant_refuses_a_set_of_spheres_that_is_not_mirror_symmetric():
    atoms = lattice.array("bcc", 2)
    with pytest.raises(ValueError, match="not symmetric about the mid-plane"):
        boundary.octant(atoms, rotation=[0])  # one corner only
    corners = [s for s, g in enumerate(lattice.grid_coordinates(atoms).tolist()) if set(g) <= {0, 4}]
    assert len(boundary.octant(atoms, rotation=corners).boundary.prescribed) > 0
