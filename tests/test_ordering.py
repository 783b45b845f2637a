"""The spheres renumbered along a space-filling curve (solve.ordering): a permutation that puts contacts close in
memory, and a network that is the same mechanics in the new numbers."""
import numpy as np
import pytest

from derivations import contacts, lattice, packing, stiffness
from derivations.solve.ordering import renumbered, spatial_order


@pytest.fixture(scope="module")
def network():
    return contacts.network(packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.02)))


def test_the_order_is_a_permutation_that_brings_contacts_together(network):
    order = spatial_order(network.packing)
    assert sorted(order.tolist()) == list(range(network.n_spheres))
    new = renumbered(network, order)
    spread = lambda net: float(np.median(np.abs(net.contacts.i - net.contacts.j)))
    # the generator's numbering is random in space; along the curve a contact's spheres are mostly near in number
    assert spread(new) < spread(network) / 5, (spread(new), spread(network))
    assert np.all(new.contacts.i <= new.contacts.j)


def test_the_renumbered_network_is_the_same_stiffness_in_the_new_numbers(network):
    order = spatial_order(network.packing)
    new = renumbered(network, order)
    dofs = (6 * order[:, None] + np.arange(6)).ravel()  # new dof d is old dof dofs[d]
    K_old = stiffness.assemble(network).stiffness(0.7).tocsr()
    K_new = stiffness.assemble(new).stiffness(0.7).tocsr()
    assert abs(K_new - K_old[dofs][:, dofs]).max() <= 1e-14 * abs(K_old).max()
    np.testing.assert_array_equal(new.packing.radii, network.packing.radii[order])
    np.testing.assert_array_equal(new.k_n, network.k_n)


def test_a_wall_packing_keeps_its_ids_and_walls_in_the_new_order_and_bad_orders_are_refused():
    from derivations.spheres import packing as make

    crystal = lattice.array("sc", 3)  # between walls
    order = spatial_order(crystal)
    assert sorted(order.tolist()) == list(range(len(crystal)))
    p = make(crystal.positions, crystal.radii, cell=crystal.cell, periodic=False, arrays={"id": 100 + np.arange(len(crystal))})
    q = p.reordered(order[::-1])
    np.testing.assert_array_equal(q.arrays["id"], 100 + order[::-1])
    np.testing.assert_array_equal(q.walls.masks, p.walls.masks[order[::-1]])
    with pytest.raises(ValueError, match="without sphere 1"):
        p.reordered([0, 0] + list(range(2, len(p))))
    net = contacts.network(crystal)
    for bad in ([0, 0] + list(range(2, len(crystal))), list(range(len(crystal) - 1)), [0.5] * len(crystal)):
        with pytest.raises(ValueError, match="permutation"):
            renumbered(net, bad)
    with pytest.raises(ValueError, match="ContactNetwork"):
        renumbered(crystal, order)
