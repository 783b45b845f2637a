"""Contacts: coordination, contact density beta, face weights, overlap detection."""
import numpy as np
import pytest
import sympy

from derivations import contacts, lattice, spheres


@pytest.mark.parametrize("kind, z", [("fcc", 12), ("bcc", 8), ("sc", 6)])
def test_bulk_coordination(kind, z):
    periodic = lattice.unit_cell(kind)
    found = contacts.find_contacts(periodic)
    assert set(contacts.coordination(periodic, found)) == {z}
    # and the interior spheres of a large array have the same coordination
    atoms = lattice.array(kind, 4)
    grid = lattice.grid_coordinates(atoms)
    interior = np.all((grid > 0) & (grid < grid.max()), axis=1)
    assert set(contacts.coordination(atoms, contacts.find_contacts(atoms))[interior]) == {z}


@pytest.mark.parametrize("kind, beta_D3", [("fcc", 6 * sympy.sqrt(2)), ("bcc", 3 * sympy.sqrt(3)), ("sc", 3)])
def test_contact_density(kind, beta_D3):
    # beta = z N / (2 V): half the coordination times the number density
    assert contacts.beta_D3(kind) == beta_D3


@pytest.mark.parametrize("kind, count", [("fcc", 36), ("bcc", 8), ("sc", 12)])
def test_lone_cell_contacts_are_unit_length_pairs_listed_once(kind, count):
    atoms = lattice.cell(kind, R=2.5)
    found = contacts.find_contacts(atoms)
    assert len(found) == count
    assert np.allclose(np.linalg.norm(found.branch, axis=1), 5.0)
    assert len({frozenset(p) for p in zip(found.i, found.j)}) == count
    for n_exact, n in zip(contacts.exact_normals(atoms, found), found.normals):
        assert sympy.simplify(n_exact.norm() - 1) == 0
        assert np.allclose(np.array(n_exact, dtype=float).ravel(), n)


def test_face_weights_halve_face_contacts_and_quarter_edge_contacts():
    fcc = lattice.cell("fcc")
    w = contacts.face_weights(fcc, contacts.find_contacts(fcc))
    assert sorted(set(w)) == [sympy.Rational(1, 2), 1] and w.count(sympy.Rational(1, 2)) == 24
    sc = lattice.cell("sc")
    assert set(contacts.face_weights(sc, contacts.find_contacts(sc))) == {sympy.Rational(1, 4)}
    bcc = lattice.cell("bcc")
    assert set(contacts.face_weights(bcc, contacts.find_contacts(bcc))) == {1}
    assert set(contacts.face_weights(fcc, contacts.find_contacts(fcc), element="lone")) == {1}
    with pytest.raises(ValueError, match="element = 'half'"):
        contacts.face_weights(fcc, contacts.find_contacts(fcc), element="half")


def test_overlap_is_an_error_naming_the_spheres():
    crystal = lattice.array("sc", 2)
    x = np.array(crystal.positions)
    x[1] += [0.0, 0.0, -0.01]
    with pytest.raises(ValueError, match=r"spheres \d+ and \d+ overlap"):
        crystal.moved(x)


def test_gap_beyond_tolerance_is_not_a_contact():
    p = lattice.cell("sc")
    x = np.array(p.positions)
    top = x[:, 2] == x[:, 2].max()
    x[top, 2] += 1e-3  # lift the top face
    lifted = spheres.packing(x, p.radii, periodic=False)
    assert len(contacts.find_contacts(lifted)) == 8


def _ase_pairs(p):
    """Every ordered pair and image vector within reach, by ase's neighbour list: an independent search."""
    from ase import Atoms
    from ase.neighborlist import neighbor_list

    atoms = Atoms("X" * len(p), positions=p.positions, cell=p.cell, pbc=p.periodic)
    i, j, _, D = neighbor_list("ijdD", atoms, p.radii * (1 + p.tol))
    return {(int(a), int(b), *np.round(v, 9)) for a, b, v in zip(i, j, D)}


@pytest.mark.parametrize("name", ["periodic-3430-s1", "box-3430-s1"])
def test_packing_contacts_are_those_of_ase_neighbour_list(name):
    """The one search (a k-d tree, minimum image) finds ase's pairs and vectors, each pair once."""
    from derivations import packing

    p = packing.specimen_packing(packing.specimen(name, 0.02))
    found = contacts.find_contacts(p)
    expected = _ase_pairs(p)
    got = {(int(a), int(b), *np.round(v, 9)) for a, b, v in zip(found.i, found.j, found.branch)}
    assert len(found) == len(expected) // 2 and got <= expected


@pytest.mark.parametrize("kind", lattice.KINDS)
def test_a_small_or_tilted_periodic_cell_still_finds_every_image(kind):
    """A cell narrower than twice the reach, or tilted, goes through the images: ase's pairs, each once."""
    cubic = lattice.unit_cell(kind)
    primitive = spheres.packing(cubic.positions[:1], cubic.radii[:1], periodic=True,
                                cell=__import__("ase.build", fromlist=["bulk"]).bulk("X", kind, a=lattice.lattice_constant(kind)).cell[:])
    for p in (cubic, primitive):
        found = contacts.find_contacts(p)
        expected = _ase_pairs(p)
        got = {(int(a), int(b), *np.round(v, 9)) for a, b, v in zip(found.i, found.j, found.branch)}
        assert len(found) == len(expected) // 2 and got <= expected
        assert set(contacts.coordination(p, found)) == {{"fcc": 12, "bcc": 8, "sc": 6}[kind]}


def test_the_search_keeps_the_minimum_image():
    """Two spheres touching across the periodic boundary: one contact, its branch across the boundary."""
    p = spheres.packing([[0.5, 5.0, 5.0], [9.5, 5.0, 5.0]], 0.5, cell=[10.0, 10.0, 10.0], periodic=True)
    assert len(p.contacts) == 1 and p.contacts.branch.tolist() == [[-1.0, 0.0, 0.0]]
