"""The packing model (derivations.spheres, derivations.geometry): validated once, frozen, one contact search, one
wall rule; each check could fail, and the search is compared with a brute-force enumeration of the images."""
import itertools
import math

import numpy as np
import pytest

from derivations import geometry, lattice, spheres

nan = math.nan


def brute_force_pairs(positions, radii, cell, periodic, tol):
    """Every (i, j, image) with d <= (R_i + R_j)(1 + tol), each contact once: an O(N^2) enumeration of images."""
    x = np.asarray(positions, float)
    out = set()
    shifts = [np.zeros(3)] if not periodic else [np.array(s) @ cell for s in itertools.product(range(-3, 4), repeat=3)]
    for i in range(len(x)):
        for j in range(i, len(x)):
            for s in shifts:
                b = x[j] + s - x[i]
                d = np.linalg.norm(b)
                if d == 0 or d > (radii[i] + radii[j]) * (1 + tol):
                    continue
                if i == j and b[np.flatnonzero(np.abs(b) > 1e-12)[0]] < 0:
                    continue  # a sphere and its own image: once
                out.add((i, j, *np.round(b, 9)))
    return out


@pytest.mark.parametrize("cell", [np.diag([9.0, 9.0, 9.0]), np.diag([3.2, 9.0, 3.0]),
                                  np.array([[4.0, 0, 0], [1.5, 3.5, 0], [0.5, -1.0, 3.8]])],
                         ids=["wide-box", "narrow-box", "tilted"])
def test_the_one_search_finds_every_image_once(cell):
    rng = np.random.default_rng(3)
    radii = rng.uniform(0.5, 0.8, 12)
    for _ in range(1000):  # random centres, seeded, until no pair overlaps by half (the packing refuses that)
        try:
            p = spheres.packing(rng.random((12, 3)) @ cell, radii, cell=cell, periodic=True, tol=0.3)
            break
        except ValueError:
            continue
    assert len(p.contacts) > 0
    got = {(int(a), int(b), *np.round(v, 9)) for a, b, v in zip(p.contacts.i, p.contacts.j, p.contacts.branch)}
    assert got == brute_force_pairs(p.positions, radii, cell, True, 0.3)
    assert len(got) == len(p.contacts)  # and nothing twice


def test_a_box_is_searched_without_images():
    x = [[0, 0, 0], [1.9, 0, 0], [3.8, 0, 0], [0, 2.1, 0]]
    i, j, branch = geometry.neighbour_pairs(x, 1.0)
    assert list(zip(i.tolist(), j.tolist())) == [(0, 1), (1, 2)] and branch.tolist() == [[1.9, 0, 0], [1.9, 0, 0]]


def test_the_wall_rule_is_relative_to_each_spheres_radius():
    """A large sphere at (1 + tol/2) R_large from its wall is on it; a small one at the same distance is not: the
    tolerance is relative to the radius (an absolute one would put both on the wall or neither)."""
    tol = 1e-3
    big, small = 10.0, 1.0
    gap = big * (1 + tol / 2)
    x = [[gap, 30, 30], [gap + 0.0, 5, 5], [50, 30, 30]]
    masks = geometry.wall_masks(x, [[0, 60], [0, 60], [0, 60]], np.array([big, small, big]) * (1 + tol))
    assert masks[0, 0, 0] and not masks[1, 0, 0]


def test_a_packing_is_frozen_and_validated_once():
    p = spheres.packing([[1, 1, 1], [3, 1, 1]], 1.0, cell=[4, 2, 2], periodic=False)
    with pytest.raises(AttributeError):
        p.tol = 0.1
    with pytest.raises(ValueError):
        p.positions[0, 0] = 5.0  # read-only
    assert p.walls.masks[:, 0].tolist() == [[True, False], [False, True]]


@pytest.mark.parametrize("make, message", [
    (lambda: spheres.packing([[0, 0]], 1.0, periodic=False), "one centre .x, y, z. per sphere"),
    (lambda: spheres.packing([[0, 0, 0], [1, 1, 1]], [1.0], periodic=False), "1 radii for 2 spheres"),
    (lambda: spheres.packing([[0, 0, nan]], 1.0, periodic=False), "sphere 0 has a centre that is not finite"),
    (lambda: spheres.packing([[0, 0, 0]], 0.0, periodic=False), "sphere 0 has radius 0.0"),
    (lambda: spheres.packing([[0, 0, 0]], 1.0, cell=[[1, 0, 0], [2, 0, 0], [0, 0, 1]], periodic=True), "degenerate"),
    (lambda: spheres.packing([[0, 0, 0]], 0.1, cell=[[1, 0, 0], [0, 0, 1], [0, 1, 0]], periodic=True), "left-handed"),
    (lambda: spheres.packing([[1, 1, 1], [1, 1, 1.5]], 1.0, periodic=False), "overlap by more than half"),
    (lambda: spheres.packing([[1, 1, 1], [1, 1, 1]], 1.0, periodic=False), "centres at one point"),
    (lambda: spheres.packing([[1, 1, 1], [9, 1, 1]], 1.0, cell=[4, 2, 2], periodic=False),
     "1 sphere centres lie outside the walls, e.g. sphere 1"),
    (lambda: spheres.packing([[1, 1, 1]], 1.0, cell=[2, 2, 2], periodic=False, arrays={"id": [1, 2]}),
     "per-sphere array 'id' has 2 entries for 1 spheres"),
    (lambda: spheres.packing([[1, 1, 1]], 1.0, periodic=True, cell=[4, 4, 4],
                             walls=spheres.Walls(np.zeros((3, 2)), np.zeros((1, 3, 2), bool))), "no walls"),
    (lambda: spheres.packing([[1, 1, 1]], 1.0, periodic=False, tol=0.7), "tol = 0.7 must satisfy 0 < tol < 0.5"),
])
def test_a_bad_packing_is_refused_naming_what_is_wrong(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_a_subset_keeps_its_contacts_and_walls_without_a_new_search():
    crystal = lattice.array("fcc", 2)
    keep = np.flatnonzero(crystal.grid[:, 0] <= 2)
    part = crystal.subset(keep)
    assert type(part) is lattice.Crystal and len(part) == len(keep)
    again = spheres.packing(part.positions, part.radii, periodic=False, walls=part.walls)
    np.testing.assert_array_equal(np.c_[part.contacts.i, part.contacts.j], np.c_[again.contacts.i, again.contacts.j])
    np.testing.assert_array_equal(part.walls.masks, crystal.walls.masks[keep])


def test_a_periodic_packing_tiles_into_the_same_material():
    p = lattice.unit_cell("bcc")
    big = p.repeat((2, 1, 3))
    assert len(big) == 6 * len(p) and len(big.contacts) == 6 * len(p.contacts)
    assert big.volume == pytest.approx(6 * p.volume)
    with pytest.raises(ValueError, match="only a periodic packing tiles"):
        lattice.cell("bcc").repeat(2)


def test_centres_outside_the_cell_are_wrapped_and_only_those_move():
    p = spheres.packing([[0.5, 0.5, 0.5], [4.5, 0.5, -0.5]], 0.5, cell=[4, 4, 4], periodic=True)
    assert p.positions.tolist() == [[0.5, 0.5, 0.5], [0.5, 0.5, 3.5]]


@pytest.mark.parametrize("tol", [spheres.CONTACT_TOLERANCE, 1e-3])
@pytest.mark.parametrize("R", [1000.0, 1e-3])
def test_a_containers_walls_touch_a_sphere_within_its_own_radius_times_1_plus_tol(R, tol):
    """The walls a packing makes from its container's faces: a sphere whose centre lies R (1 + tol/2) from a face
    touches it, one at R + 2 tol R does not, for a large sphere (R = 1000) and a small one (R = 1e-3) alike. An
    absolute tolerance (R + tol) gets the large sphere's first case and the small sphere's second case wrong."""
    L = 10 * R
    for d, on in ((R * (1 + tol / 2), True), (R + 2 * tol * R, False)):
        p = spheres.packing([[d, L / 2, L / 2], [L / 2, L - d, L / 2]], R, cell=[L, L, L], periodic=False, tol=tol)
        assert p.walls.planes.tolist() == [[0.0, L]] * 3
        expected = np.zeros((2, 3, 2), bool)
        expected[0, 0, 0] = expected[1, 1, 1] = on  # sphere 0 at the low x face, sphere 1 at the high y face
        np.testing.assert_array_equal(p.walls.masks, expected, err_msg=f"R = {R}, d - R = {d - R:.3g} R")
    # spheres of both sizes in one container: each is judged by its own radius
    big, small, L = 1000.0, 1e-3, 1e4
    p = spheres.packing([[big * (1 + tol / 2), L / 2, L / 2], [L / 2, small + 2 * tol * small, L / 2],
                         [L / 2, L / 2, L - small * (1 + tol / 2)]], [big, small, small], cell=[L, L, L],
                        periodic=False, tol=tol)
    assert p.walls.masks.sum(axis=(1, 2)).tolist() == [1, 0, 1] and p.walls.masks[0, 0, 0] and p.walls.masks[2, 2, 1]
