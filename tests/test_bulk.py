"""The lean path for large periodic packings (solve.bulk), its assembly, its products and the memory budget.

- ``stiffness.assemble_operator`` is ``assemble(...).stiffness(alpha)`` to round-off, with the old assembly untouched;
- ``bulk_tensor`` gives PARDISO's tensor (``PeriodicCell(solver="direct")``) on a stored random packing;
- ``kernels.SparseOperator`` gives scipy's products in both precisions;
- a solve that does not fit is refused before it starts, naming the estimate and the machine's memory.
"""
import numpy as np
import pytest
import scipy.sparse as sp

from derivations import contacts, lattice, packing, stiffness
from derivations.packing_moduli import PeriodicCell
from derivations.solve import budget, periodic_problem
from derivations.solve.bulk import bulk_tensor
from derivations.solve.dispatch import Solver
from derivations.solve.kernels import SparseOperator


@pytest.fixture(scope="module")
def specimen():
    return packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.02))


def test_assemble_operator_is_the_assembled_stiffness(specimen):
    net = contacts.network(specimen)
    asm = stiffness.assemble(net)
    for alpha in (0.0, 0.4):
        K = stiffness.assemble_operator(net, alpha)
        assert K.blocksize == (6, 6) and K.shape == asm.A.shape
        assert abs(K - asm.stiffness(alpha)).max() <= 1e-14 * abs(asm.A).max()
    single = stiffness.assemble_operator(net, 0.4, dtype=np.float32)
    assert single.dtype == np.float32 and abs(single - asm.stiffness(0.4)).max() <= 1e-6 * abs(asm.A).max()
    with pytest.raises(ValueError, match="dtype = int64"):
        stiffness.assemble_operator(net, 0.4, dtype=np.int64)
    with pytest.raises(ValueError, match="alpha"):
        stiffness.assemble_operator(net, -1.0)


@pytest.mark.parametrize("rotation, alpha", [("free", 0.6), ("prohibited", 0.3)])
def test_bulk_tensor_is_the_direct_solvers(specimen, rotation, alpha):
    cell = PeriodicCell(specimen, rotation=rotation, solver="direct")
    try:
        C = cell.tensor(alpha)
    finally:
        cell.free_memory()
    t = bulk_tensor(cell.network, alpha, rotation=rotation)
    assert np.abs(t.voigt - C).max() <= 1e-9 * np.abs(C).max()
    as_read = bulk_tensor(cell.network, alpha, rotation=rotation, reorder=False)  # the spheres in the file's order
    assert np.abs(as_read.voigt - C).max() <= 1e-9 * np.abs(C).max()
    assert t.free_dofs == cell.free_dofs and 0 < t.iterations <= 60 and t.residual <= 1e-10
    assert t.estimate.solver == "multigrid" and abs(t.asymmetry - cell.asymmetry[alpha]) <= 1e-6


def test_bulk_tensor_refuses_bad_input():
    net = contacts.network(lattice.unit_cell("sc"))
    with pytest.raises(ValueError, match="rotation = 'some'"):
        bulk_tensor(net, 0.5, rotation="some")
    with pytest.raises(ValueError, match="setup = 'amg'"):
        bulk_tensor(net, 0.5, setup="amg")
    with pytest.raises(ValueError, match="periodic"):
        bulk_tensor(contacts.network(lattice.cell("sc")), 0.5)
    with pytest.raises(ValueError, match="reorder = 'yes'"):
        bulk_tensor(net, 0.5, reorder="yes")


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_sparse_products_are_scipys(dtype):
    A = sp.random(300, 200, density=0.05, format="csr", random_state=1, dtype=dtype)
    X = np.random.default_rng(2).standard_normal((200, 6))
    op = SparseOperator(A)
    tol = 1e-5 if dtype == np.float32 else 1e-12
    assert (op @ X).dtype == dtype and np.allclose(op @ X, A @ X.astype(dtype), rtol=tol, atol=tol)
    assert np.allclose(op @ X[:, 0], A @ X[:, 0].astype(dtype), rtol=tol, atol=tol)
    with pytest.raises(ValueError, match=r"\(200,\)"):
        op @ np.ones(3)


def test_the_estimate_grows_with_the_system_and_the_refusal_names_both_numbers():
    small, large = budget.estimate(60_000, 35_000), budget.estimate(6_000_000, 3_500_000)
    assert 30 < large.bytes / small.bytes < 150 and large.seconds > small.seconds
    direct = budget.estimate(600_000, 350_000, solver="direct")
    assert direct.bytes > budget.estimate(600_000, 350_000).bytes  # the factor's fill
    with pytest.raises(ValueError, match=r"needs about 17\.2 GB .* has 8\.0 GB available \(MemAvailable"):
        budget.check_fits(large, available=8e9)
    assert budget.check_fits(small, available=8e9) is small
    with pytest.raises(ValueError, match="n_free_dofs = -1"):
        budget.estimate(-1, 10)
    with pytest.raises(ValueError, match="margin = 1.5"):
        budget.check_fits(small, margin=1.5)


def test_solver_and_bulk_refuse_before_building_when_memory_is_short(monkeypatch, specimen):
    monkeypatch.setattr(budget, "available_memory", lambda: 1e6)  # 1 MB: nothing fits
    problem = periodic_problem(lattice.unit_cell("fcc"))
    with pytest.raises(ValueError, match="direct solve of .*MemAvailable"):
        Solver([problem], kind="direct")
    assert Solver([problem], kind="direct", budget=False).estimate.solver == "direct"
    with pytest.raises(ValueError, match="multigrid solve of .*MemAvailable"):
        bulk_tensor(contacts.network(specimen), 0.5)


def test_the_lean_path_on_petsc_gives_the_same_tensor_and_its_ranks_residuals(specimen):
    from derivations.solve.distributed import petsc_available

    net = contacts.network(specimen)
    with pytest.raises(ValueError, match=r"solver = 'gamg': allowed are 'multigrid', 'petsc'"):
        bulk_tensor(net, 1.0, solver="gamg")
    if not petsc_available():
        pytest.skip("PETSc is not installed (bash scripts/install-petsc.sh)")
    ours = bulk_tensor(net, 1.0)
    theirs = bulk_tensor(net, 1.0, solver="petsc", ranks=2, log_view=True)
    assert np.abs(theirs.voigt - ours.voigt).max() <= 1e-9 * np.abs(ours.voigt).max()
    assert theirs.solver == "petsc" and len(theirs.ranks) == 2 and theirs.residual <= 1e-10
    assert theirs.ranks[0]["rows"][0] == 0 and theirs.ranks[1]["rows"][1] == 6 * net.n_spheres
    assert all(r["peak_bytes"] > 0 and 0 < r["setup"] < r["setup_and_solves"] for r in theirs.ranks)
    assert "KSPSolve" in theirs.log and "PCSetUp" in theirs.log
