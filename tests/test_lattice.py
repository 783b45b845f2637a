"""The ase-built cells and arrays against an independent enumeration and the paper's counts."""
import numpy as np
import pytest
import sympy

from derivations import lattice
from derivations.symbols import R

# Sphere counts stated in the paper (Sections 2.1, 2.2) and of Fig. 1's lone cells.
PAPER_COUNTS = [("fcc", 1, 14), ("bcc", 1, 9), ("sc", 1, 8),
                ("fcc", 2, 63), ("fcc", 3, 172), ("fcc", 7, 1688),
                ("bcc", 9, 1729), ("bcc", 18, 12691), ("bcc", 27, 41635)]


@pytest.mark.parametrize("kind, n, count", PAPER_COUNTS)
def test_array_counts_match_the_paper_and_the_counting_formula(kind, n, count):
    assert len(lattice.array(kind, n)) == count
    assert lattice.sphere_count(kind, n) == count


@pytest.mark.parametrize("kind", lattice.KINDS)
@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_ase_construction_equals_the_integer_enumeration(kind, n):
    atoms = lattice.array(kind, n)
    ase_points = {tuple(p) for p in lattice.grid_coordinates(atoms)}
    enumerated = {tuple(p) for p in lattice.lattice_points(kind, n)}
    assert len(ase_points) == len(atoms)  # no duplicate spheres
    assert ase_points == enumerated


@pytest.mark.parametrize("kind, a_over_R", [("fcc", 2 * sympy.sqrt(2)), ("bcc", 4 / sympy.sqrt(3)), ("sc", 2)])
def test_lattice_constant_makes_nearest_neighbours_touch(kind, a_over_R):
    assert sympy.simplify(lattice.lattice_constant(kind, R=R) - a_over_R * R) == 0
    atoms = lattice.array(kind, 2, R=0.7)
    d = np.linalg.norm(atoms.positions[:, None] - atoms.positions[None], axis=2)
    assert np.isclose(d[d > 1e-12].min(), 1.4)


def test_array_spans_the_closed_cube_with_spheres_on_faces_edges_and_corners():
    atoms = lattice.array("fcc", 2, R=1.0)
    a = lattice.lattice_constant("fcc", R=1.0)
    assert np.isclose(atoms.positions.min(), 0) and np.isclose(atoms.positions.max(), 2 * a)
    corners = {tuple(p) for p in lattice.grid_coordinates(atoms) if set(p) <= {0, 4}}
    assert len(corners) == 8
    assert not atoms.periodic and (atoms.kind, atoms.R, atoms.cells) == ("fcc", 1.0, 2)
    np.testing.assert_array_equal(atoms.walls.masks, atoms.faces())  # the walls through the outermost centres


def test_exact_positions_are_exact_multiples_of_the_grid_step():
    x = lattice.exact_positions(lattice.cell("bcc"))
    assert x[-1, :] == sympy.Matrix([[4 * R / sympy.sqrt(3)] * 3])
    assert all(not e.atoms(sympy.Float) for e in x)


@pytest.mark.parametrize("kind", ["FCC", "hcp", "", None, 3])
def test_unknown_kind_is_an_error_naming_the_allowed_kinds(kind):
    with pytest.raises(ValueError, match=r"unknown lattice kind .*'fcc', 'bcc', 'sc'"):
        lattice.array(kind, 1)


@pytest.mark.parametrize("n", [0, -2, 1.5, "2", True])
def test_bad_cell_count_is_an_error_naming_the_range(n):
    with pytest.raises(ValueError, match=r"n = .* must be an integer with n >= 1"):
        lattice.array("fcc", n)


@pytest.mark.parametrize("radius", [0, -1.0, float("nan"), float("inf"), "1"])
def test_bad_radius_is_an_error_naming_the_range(radius):
    with pytest.raises(ValueError, match=r"R = .* R > 0"):
        lattice.array("sc", 1, R=radius)
