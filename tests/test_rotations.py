"""Particle rotations: |R theta|, the ratio max / rms of Section 4 and the clusters of fast spheres (Fig. 9)."""
import math

import numpy as np
import pytest

from derivations import rotations


def test_max_over_rms():
    assert rotations.max_over_rms([1.0, 1.0, 1.0, 3.0]) == pytest.approx(3 / math.sqrt(3))


def test_max_over_rms_of_no_rotation_is_refused():
    with pytest.raises(ValueError, match="every rotation is zero"):
        rotations.max_over_rms(np.zeros(4))


def test_clustering_sees_touching_fast_spheres():
    # a chain 0-1-2-...-19; spheres 5 and 6 (neighbours) rotate fast
    i, j = np.arange(19), np.arange(1, 20)
    m = np.ones(20)
    m[[5, 6]] = 10.0
    c = rotations.clustering(m, i, j, factor=2.0)
    assert c["count"] == 2 and c["neighbour_fraction"] == 1.0 and c["largest_cluster"] == 2
    assert c["neighbour_fraction_random"] < 0.5


def test_clustering_of_apart_fast_spheres_finds_no_cluster():
    i, j = np.arange(19), np.arange(1, 20)
    m = np.ones(20)
    m[[3, 12]] = 10.0
    c = rotations.clustering(m, i, j)
    assert c["count"] == 2 and c["neighbour_fraction"] == 0.0 and c["largest_cluster"] == 1


# ---------------------------------------------------------------- bad input (issue 13)

CHAIN_I, CHAIN_J = np.arange(19), np.arange(1, 20)


@pytest.mark.parametrize("call, named", [
    (lambda: rotations.rotation_magnitudes("x"), "not str"),
    (lambda: rotations.clustering(np.ones(20), CHAIN_I, CHAIN_J, seed="a"), "seed = 'a'"),
    (lambda: rotations.clustering(np.ones(20), CHAIN_I, CHAIN_J, seed=-1), "seed = -1"),
    (lambda: rotations.clustering(np.ones(20), CHAIN_I, CHAIN_J, shuffles=10**9), "shuffles = 1000000000"),
    (lambda: rotations.clustering(np.ones(20), [], []), "no contacts"),
    (lambda: rotations.clustering(np.zeros(20), CHAIN_I, CHAIN_J), "every rotation is zero"),
    (lambda: rotations.max_over_rms(np.zeros(20)), "every rotation is zero"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_the_largest_shuffle_count_is_accepted():
    c = rotations.clustering(np.ones(3), [0, 1], [1, 2], shuffles=rotations.MAX_SHUFFLES, seed=0)
    assert c["count"] == 0
