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
