"""The distributed path (derivations.solve.distributed): PETSc's CG + GAMG under ``mpirun -np 2`` against PARDISO.

Runs where ``bash scripts/install-petsc.sh`` has installed Debian's python3-petsc4py (``scripts/test.sh``
does, as root); skipped elsewhere, saying why.

- the six strain loads of a random periodic packing on 2 ranks (and on 1): the tensor equals the direct
  solver's to 1e-8 of its largest entry, rotation free and prohibited;
- the command line's ``--solver petsc --ranks 2`` gives the same JSON tensor as ``--solver direct``;
- a load that excites a zero-energy mode does not converge and says so; bad arguments are named.
"""
import json

import numpy as np
import pytest

from derivations import lattice
from derivations.packing_moduli import PeriodicCell, cli, write_packing
from derivations.solve import ConvergenceError, uniaxial_problem
from derivations.solve.distributed import petsc_available, petsc_solve
from derivations.solve.petsc_runner import owned_rows

pytestmark = pytest.mark.skipif(not petsc_available(), reason="PETSc not installed: bash scripts/install-petsc.sh")


@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_two_ranks_give_the_direct_tensor(periodic_random_cell, rotation):
    direct = PeriodicCell(periodic_random_cell, rotation=rotation)
    distributed = PeriodicCell(periodic_random_cell, rotation=rotation, solver="petsc")
    try:
        for ranks in ((1, 2) if rotation == "free" else (2,)):
            distributed.solver.ranks = ranks
            C, D = distributed.tensor(0.8), direct.tensor(0.8)
            assert np.abs(C - D).max() <= 1e-8 * np.abs(D).max(), ranks
            run = distributed.diagnostics[0.8]
            assert run.solver == "petsc" and run.ranks == ranks and 0 < run.iterations < 200
    finally:
        direct.free_memory()


def test_the_command_line_with_petsc(capsys, tmp_path):
    path = tmp_path / "bcc.xyz"
    write_packing(lattice.unit_cell("bcc").repeat(3), path, format="extxyz")
    tensors = {}
    for solver in ("direct", "petsc"):
        assert cli.main([str(path), "--alpha", "0", "--json", "--quiet", "--solver", solver]) == 0  # no xi to derive
        out = json.loads(capsys.readouterr().out)
        assert out["solver"] == solver
        tensors[solver] = np.array(out["results"][0]["stiffness_voigt"])
    assert np.abs(tensors["petsc"] - tensors["direct"]).max() <= 1e-8 * np.abs(tensors["direct"]).max()


def test_a_mode_exciting_load_and_bad_arguments():
    atoms = lattice.array("bcc", 3)
    forces = np.zeros(6 * len(atoms))
    forces[6 * 13 + 3] = 1.0  # a moment on the central sphere, whose spin is a zero-energy mode
    with pytest.raises(ConvergenceError, match="did not converge"):
        petsc_solve([uniaxial_problem(atoms, rotation="free", forces=forces)], 1.0, ranks=2, maxiter=50)
    problem = uniaxial_problem(lattice.array("bcc", 3), rotation="prohibited")
    with pytest.raises(ConvergenceError, match="after 1 iterations"):  # PETSc's own options reach PETSc
        petsc_solve([problem], 0.5, ranks=2, options=("-ksp_max_it", "1"))
    with pytest.raises(ValueError, match="ranks = 0"):
        petsc_solve([problem], 1.0, ranks=0)
    with pytest.raises(ValueError, match="ksp = 'gmres'"):
        petsc_solve([problem], 1.0, ksp="gmres")


def test_each_rank_holds_whole_spheres():
    for n, size in ((600, 2), (606, 4), (60, 7)):
        bounds = [owned_rows(n, size, r) for r in range(size)]
        assert bounds[0][0] == 0 and bounds[-1][1] == n
        assert all(a[1] == b[0] for a, b in zip(bounds, bounds[1:]))
        assert all(start % 6 == 0 for start, _ in bounds)


def test_a_failing_rank_ends_the_run_with_its_error():
    problem = uniaxial_problem(lattice.array("sc", 2))
    with pytest.raises(RuntimeError, match="rank 1 failed on purpose"):
        petsc_solve([problem], 1.0, ranks=2, options=("-derivations_fail_rank", "1"), timeout=120)


def test_a_hanging_rank_is_ended_at_the_timeout():
    import time

    problem = uniaxial_problem(lattice.array("sc", 2))
    start = time.perf_counter()
    with pytest.raises(RuntimeError, match="timeout = 8 s: every rank was ended"):
        petsc_solve([problem], 1.0, ranks=2, options=("-derivations_hang_rank", "1"), timeout=8)
    assert time.perf_counter() - start < 60
    with pytest.raises(ValueError, match="timeout = 0"):
        petsc_solve([problem], 1.0, timeout=0)


def test_petsc_reaches_the_tolerance_it_is_given():
    """A small random periodic packing (248 spheres; CG takes some 20 iterations): PETSc's tensor equals the direct
    one to 1e-9 of its largest entry, and each load's solution has the residual |b - K x|_2 <= tol |b|_2 that was asked
    for (tol 1e-10 and 1e-6), computed here from the solution on the embedded system. A tolerance loosened on its
    way to PETSc (1000 times, say) leaves the residual above tol |b|."""
    from derivations import packing
    from derivations.solve.multigrid import embed

    config = packing.generate(250, container="periodic", seed=7)
    specimen = packing.specimen_packing(packing.Specimen(config, 0.02))
    direct = PeriodicCell(specimen, rotation="free")
    distributed = PeriodicCell(specimen, rotation="free", solver="petsc", ranks=2)
    try:
        problems = direct.problems
        system = embed(problems, 0.8)
        for tol in (1e-10, 1e-6):
            solved = petsc_solve(problems, 0.8, ranks=2, tol=tol)
            for k, (s, p) in enumerate(zip(solved, problems)):
                x = np.zeros(len(system.loads))
                x[p.free] = s.q[p.free]
                b = system.loads[:, k]
                assert np.linalg.norm(b) > 0
                assert np.linalg.norm(system.K @ x - b) <= tol * np.linalg.norm(b), (tol, k)
        C, D = distributed.tensor(0.8), direct.tensor(0.8)
        assert np.abs(C - D).max() <= 1e-9 * np.abs(D).max()
    finally:
        direct.free_memory()
