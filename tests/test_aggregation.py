"""The multigrid setup built from the mechanics (solve.aggregation): its inverted diagonal blocks and its levels.

- ``block_diagonal_inverse`` inverts well-conditioned blocks and gives the pseudo-inverse of singular and of
  nearly singular ones (a spin with no stiffness of its own), however the blocks are mixed;
- each coarse operator of ``smoothed_aggregation`` (formed in 6 x 6 blocks) is P^T A P of its level's
  prolongator, as scipy forms it entry by entry, and symmetric.
"""
import numpy as np
import pytest
import scipy.sparse as sp

from derivations import contacts, packing, stiffness
from derivations.solve.aggregation import block_diagonal_inverse, smoothed_aggregation
from derivations.solve.multigrid import rigid_modes


def spd(rng, scale=1.0):
    X = rng.standard_normal((6, 6))
    return scale * (X @ X.T + np.eye(6))


@pytest.mark.parametrize("order", ["regular first", "singular first", "all regular", "nearly singular among regular"])
def test_block_inverses_and_pseudo_inverses(order):
    rng = np.random.default_rng(3)
    regular = [spd(rng), spd(rng, 1e6)]
    nearly = np.diag([4.0, 1e-14, 1, 1, 1, 1])  # positive definite: its Cholesky factor exists, its inverse is huge
    singular = [np.diag([2.0, 0, 0, 1, 1, 1]), nearly]
    blocks = {"regular first": regular + singular, "singular first": singular + regular, "all regular": regular,
              "nearly singular among regular": [regular[0], nearly, regular[1]]}[order]
    inverses = block_diagonal_inverse(sp.block_diag(blocks).tocsr(), 6)
    for D, inverse in zip(blocks, inverses):
        assert np.allclose(inverse, np.linalg.pinv(D, rcond=1e-12, hermitian=True), rtol=1e-9, atol=1e-12 / np.abs(D).max())


def test_coarse_operators_are_the_galerkin_products_of_their_prolongators():
    p = packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.02))
    net = contacts.network(p)
    K = stiffness.assemble_operator(net, 0.7) + sp.eye(6 * net.n_spheres, format="bsr")  # SPD: no translation held
    levels = smoothed_aggregation(K, rigid_modes(p), max_coarse=300)
    assert len(levels.operators) >= 3
    for k, P in enumerate(levels.prolongators):
        A, coarse = sp.csr_matrix(levels.operators[k]), sp.csr_matrix(levels.operators[k + 1])
        galerkin = (sp.csr_matrix(P).T @ A @ sp.csr_matrix(P)).tocsr()
        assert abs(coarse - galerkin).max() <= 1e-12 * abs(galerkin).max()
        assert abs(coarse - coarse.T).max() <= 1e-12 * abs(coarse).max()
