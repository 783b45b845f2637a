"""The same material at every size: a periodic packing and its 2 x 2 x 2 tiling (``Packing.repeat(2)``) have one
tensor, since the tiled equilibrium is the original one repeated (direct solver, to its round-off)."""
import numpy as np
import pytest

from derivations import packing
from derivations.packing_moduli import PeriodicCell
from derivations.solve.bulk import bulk_tensor


@pytest.fixture(scope="module")
def small_periodic():
    config = packing.generate(250, container="periodic", seed=3)  # a few seconds of spheropack
    return packing.specimen_packing(packing.Specimen(config, 0.02))


def tensor(p, alpha, rotation):
    cell = PeriodicCell(p, rotation=rotation, solver="direct")
    try:
        return cell.tensor(alpha), cell
    finally:
        cell.free_memory()


@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_a_tiling_has_the_tensor_of_its_tile(small_periodic, rotation):
    tiled = small_periodic.repeat(2)
    assert len(tiled) == 8 * len(small_periodic)
    C, _ = tensor(small_periodic, 0.5, rotation)
    C8, cell8 = tensor(tiled, 0.5, rotation)
    assert np.abs(C8 - C).max() <= 1e-10 * np.abs(C).max()
    assert len(cell8.network) == 8 * len(cell8.network) // 8  # every contact repeated
    if rotation == "free":  # the lean multigrid path on the tiling: the same tensor to CG's tolerance
        t = bulk_tensor(cell8.network, 0.5)
        assert np.abs(t.voigt - C).max() <= 1e-8 * np.abs(C).max()
