"""The distributed path: the same assembled system, solved by PETSc (CG + GAMG) under MPI, for packings beyond one machine.

``petsc_solve(problems, alpha, ranks=2)`` embeds the loads as
``multigrid.embed`` does (all 6N dofs, held dofs as identity rows, the
spheres' rigid motions as the near-null space), writes the system to a
temporary folder (``petsc_run``), runs ``petsc_runner.py`` under ``mpirun -np ranks`` with
Debian's python3 and ``python3-petsc4py`` (PETSc 3.18, OpenMPI; PyPI has no
binary PETSc wheel for this Python), and returns the checked solutions. It
is optional: ``bash scripts/install-petsc.sh`` installs it (as root), the
book never needs it, ``petsc_available()`` says whether it is there.

On a cluster, for 10^6 spheres (6 x 10^6 dofs, about 2 x 10^8 non-zeros,
some 3 GB of matrix): partition the spheres, not the dofs, into compact
regions (a slab or box decomposition of the periodic cell, or METIS on the
contact graph) and number each rank's spheres contiguously. Each rank then
holds its spheres' rows of K (6 per sphere, its contacts' blocks, those that
cross into a neighbour's region included), their rows of the loads and of
the rigid motions, and its part of the multigrid levels; only the spheres
next to a region's boundary are exchanged in each product. The assembly
is per contact, so each rank assembles its own contacts from the positions of
its spheres and their neighbours; ``petsc_runner.py`` maps one folder of
files on one machine's disk and reads its rows, which is what to replace by
a per-rank assembly (or PETSc's parallel binary viewer) across nodes. Run it
with ``mpirun -np N python3 petsc_runner.py system/ solution.npz``
(``-ksp_type minres`` and the other
PETSc options pass through; ``-pc_type lu -pc_factor_mat_solver_type mumps``
for a direct MUMPS solve).

>>> from derivations import lattice
>>> from derivations.solve import periodic_problem
>>> if petsc_available():
...     (s,) = petsc_solve([periodic_problem(lattice.unit_cell("bcc"), axis="x")], 0.5, ranks=2)
...     print(round(s.poisson_ratio(), 8))  # Part I's periodic BCC: (1 - alpha) / (2 + alpha)
... else:
...     print(0.2)
0.2
"""
import os
import shutil
import signal
import subprocess
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from .multigrid import ConvergenceError, check_tolerance, embed
from .petsc_runner import SYSTEM_ARRAYS

__all__ = ["DEFAULT_TIMEOUT", "PETSC_DIR", "PETSC_PYTHON", "PetscRun", "check_converged", "petsc_available",
           "petsc_run", "petsc_solve", "run_system", "write_system"]

PETSC_PYTHON = "/usr/bin/python3"  # Debian's interpreter, for which python3-petsc4py is built
PETSC_DIR = "/usr/lib/petscdir/petsc3.18/x86_64-linux-gnu-real"
RUNNER = Path(__file__).with_name("petsc_runner.py")


def _environment():
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env.setdefault("PETSC_DIR", PETSC_DIR)
    env["OMP_NUM_THREADS"] = "1"  # one core per rank
    return env


def _mpirun():
    return shutil.which("mpirun", path="/usr/bin:" + os.environ.get("PATH", ""))


def _run(command, timeout):
    """Run mpirun in a session of its own; past ``timeout`` seconds end the whole group (mpirun and every rank)."""
    process = subprocess.Popen(command, env=_environment(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               start_new_session=True)
    try:
        out, err = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(process.pid, sig)
            except ProcessLookupError:
                break
            try:
                process.communicate(timeout=5)
                break
            except subprocess.TimeoutExpired:
                continue
        raise RuntimeError(f"PETSc's run did not finish in timeout = {timeout:g} s: every rank was ended "
                           "(a rank that hangs, or a larger timeout is needed)") from None
    return subprocess.CompletedProcess(command, process.returncode, out, err)


@lru_cache(maxsize=1)
def petsc_available():
    """Whether Debian's python3 imports petsc4py and OpenMPI's mpirun is there (``bash scripts/install-petsc.sh``).

    >>> petsc_available() in (True, False)
    True
    """
    if not (Path(PETSC_PYTHON).exists() and _mpirun()):
        return False
    probe = subprocess.run([PETSC_PYTHON, "-c", "import petsc4py, scipy"], env=_environment(), capture_output=True)
    return probe.returncode == 0


DEFAULT_TIMEOUT = 3600.0  # seconds a PETSc run may take before it is ended (``petsc_solve(timeout=...)``)


def _check_solve(tol, maxiter, ksp):
    check_tolerance(tol, maxiter)
    if ksp not in ("cg", "minres"):
        raise ValueError(f"ksp = {ksp!r}: allowed are 'cg' and 'minres'")


def _check_run(ranks, timeout):
    if isinstance(ranks, bool) or not isinstance(ranks, int) or not 1 <= ranks <= 1024:
        raise ValueError(f"ranks = {ranks!r}: the number of MPI ranks must be a whole number from 1 to 1024")
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not timeout > 0:
        raise ValueError(f"timeout = {timeout!r}: the seconds a run may take must be a number > 0")
    if not petsc_available():
        raise RuntimeError("PETSc is not installed: run `bash scripts/install-petsc.sh` (as root; Debian's "
                           "python3-petsc4py and OpenMPI)")


@dataclass
class PetscRun:
    """What a run of PETSc gave (``petsc_run``): the solutions ``X`` (n x k), per load the ``iterations`` and PETSc's
    converged ``reasons`` (> 0 converged), per rank its ``rows`` and ``seconds`` (setup, setup + solves), the
    ``log`` PETSc wrote with ``-log_view`` ("" without), per rank its ``peak_bytes``, and per load its ``residuals``
    |b - K x| / |b|.

    >>> PetscRun(np.zeros((6, 1)), [0], [1], [(0, 6)], [(0.1, 0.2)]).ranks
    1
    """

    X: np.ndarray
    iterations: list
    reasons: list
    rows: list
    seconds: list
    log: str = ""
    peak_bytes: list = None  # per rank, its peak resident memory
    residuals: list = None  # per load, |b - K x| / |b| in double

    @property
    def ranks(self):
        return len(self.rows)


def write_system(folder, K, loads, modes, *, tol=1e-10, maxiter=500, ksp="cg"):
    """Write the system K X = loads (near-null space ``modes``) into ``folder`` as ``petsc_runner.py`` reads it.

    K: CSR, symmetric positive definite, whole spheres (6 rows each); loads
    (n x k) and modes (n x m). One ``.npy`` per array (``SYSTEM_ARRAYS``):
    the caller may free its own K once this returns (the ranks read the files).

    >>> import tempfile, scipy.sparse as sp
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     write_system(folder, sp.eye(6, format="csr"), np.ones((6, 1)), np.ones((6, 1)))
    ...     sorted(p.stem for p in Path(folder).glob("*.npy")) == sorted(SYSTEM_ARRAYS)
    True
    """
    _check_solve(tol, maxiter, ksp)
    if K.shape[0] % 6 or K.shape[0] != K.shape[1] or np.shape(loads)[0] != K.shape[0] or np.shape(modes)[0] != K.shape[0]:
        raise ValueError(f"K is {K.shape}, loads {np.shape(loads)}, modes {np.shape(modes)}: a square K of whole "
                         "spheres (6 rows each) and loads and modes with its rows are needed")
    arrays = {"data": K.data, "indices": K.indices.astype(np.int32), "indptr": K.indptr.astype(np.int64),
              "shape": np.array(K.shape), "loads": np.asarray(loads, float), "modes": np.asarray(modes, float),
              "tol": np.array(tol), "maxiter": np.array(maxiter), "ksp": np.array(ksp)}
    for name in SYSTEM_ARRAYS:
        np.save(Path(folder) / f"{name}.npy", arrays[name])


def run_system(folder, *, ranks=2, options=(), timeout=DEFAULT_TIMEOUT, log_view=False):
    """Solve the system ``write_system`` wrote into ``folder`` on ``ranks`` MPI ranks: a ``PetscRun``.

    ``log_view``: PETSc's performance summary (``-log_view``) in its ``log``.
    RuntimeError as ``petsc_solve``; the loads' convergence is the caller's to
    check (``check_converged``).

    >>> import tempfile, scipy.sparse as sp
    >>> if petsc_available():
    ...     with tempfile.TemporaryDirectory() as folder:
    ...         write_system(folder, sp.eye(12, format="csr") * 2.0, np.ones((12, 1)), np.ones((12, 1)))
    ...         run = run_system(folder, ranks=2)
    ...     print(run.ranks, np.allclose(run.X, 0.5), max(run.residuals) < 1e-10)
    ... else:
    ...     print(2, True, True)
    2 True True
    """
    _check_run(ranks, timeout)
    folder = Path(folder)
    target, log = folder / "solution.npz", folder / "log_view.txt"
    command = [_mpirun(), "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), PETSC_PYTHON, str(RUNNER),
               str(folder), str(target), *options, *(["-log_view", f":{log}"] if log_view else [])]
    run = _run(command, timeout)
    if run.returncode != 0:
        raise RuntimeError(f"PETSc's run failed (exit status {run.returncode}): {run.stderr.strip()[-2000:]}")
    parts = [np.load(f"{target}.rank{r}.npz") for r in range(ranks)]
    n, k = int(parts[-1]["stop"]), parts[0]["X"].shape[1]
    X = np.zeros((n, k))
    for part in parts:
        X[int(part["start"]):int(part["stop"])] = part["X"]
    return PetscRun(X, [int(i) for i in parts[0]["iterations"]], [int(r) for r in parts[0]["reasons"]],
                    [(int(p["start"]), int(p["stop"])) for p in parts],
                    [tuple(float(t) for t in p["seconds"]) for p in parts],
                    log.read_text() if log_view and log.exists() else "", [int(p["peak_bytes"]) for p in parts],
                    [float(r) for r in parts[0]["residuals"]])


def petsc_run(K, loads, modes, *, ranks=2, tol=1e-10, maxiter=500, ksp="cg", options=(), timeout=DEFAULT_TIMEOUT,
              log_view=False):
    """Solve K X = loads by PETSc (``ksp`` "cg" or "minres", GAMG with the near-null space ``modes``) on ``ranks``
    ranks: ``write_system`` into a temporary folder, then ``run_system``; a ``PetscRun``.

    >>> import scipy.sparse as sp
    >>> if petsc_available():
    ...     run = petsc_run(sp.eye(12, format="csr") * 2.0, np.ones((12, 1)), np.ones((12, 1)), ranks=2)
    ...     print(run.ranks, np.allclose(run.X, 0.5))
    ... else:
    ...     print(2, True)
    2 True
    """
    _check_solve(tol, maxiter, ksp)
    _check_run(ranks, timeout)
    with tempfile.TemporaryDirectory(prefix="petsc-") as folder:
        write_system(folder, K, loads, modes, tol=tol, maxiter=maxiter, ksp=ksp)
        return run_system(folder, ranks=ranks, options=options, timeout=timeout, log_view=log_view)


def check_converged(run, *, ksp="cg"):
    """ConvergenceError naming the first load of a ``PetscRun`` that PETSc did not converge on.

    >>> check_converged(PetscRun(np.zeros((6, 1)), [3], [2], [(0, 6)], [(0.1, 0.2)]))
    """
    if min(run.reasons) <= 0:
        k = int(np.argmin(run.reasons))
        raise ConvergenceError(f"PETSc's {ksp} did not converge on load {k} (reason {run.reasons[k]}, after "
                               f"{run.iterations[k]} iterations): a load may excite a zero-energy mode; the direct "
                               "solver finds and names the modes")


def petsc_solve(problems, alpha, *, ranks=2, tol=1e-10, maxiter=500, ksp="cg", options=(), timeout=DEFAULT_TIMEOUT):
    """The solutions of problems on one assembly at alpha, by PETSc (``ksp`` "cg" or "minres", GAMG) on ``ranks`` MPI ranks.

    Returns one ``SparseSolution`` per problem (modes not searched for), whose
    ``diagnostics`` hold the ranks, the most iterations of any load and the
    seconds (setup, total). RuntimeError if PETSc is not
    installed (``bash scripts/install-petsc.sh``) or the run fails (a
    failing rank ends the whole run, with its traceback in the error) or
    outlives ``timeout`` seconds (every rank is then ended);
    ``ConvergenceError`` if a load did not converge.

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> try:
    ...     (s,) = petsc_solve([uniaxial_problem(lattice.array("bcc", 3), rotation="prohibited")], 0.5)
    ...     nu = round(s.poisson_ratio(), 8)
    ... except RuntimeError as error:  # not installed
    ...     nu = 0.2 if "not installed" in str(error) else error
    >>> nu  # Eq. (6): (1 - alpha) / (2 + alpha)
    0.2
    """
    _check_solve(tol, maxiter, ksp)
    _check_run(ranks, timeout)
    system = embed(problems, alpha)
    run = petsc_run(system.K, system.loads, system.modes, ranks=ranks, tol=tol, maxiter=maxiter, ksp=ksp,
                    options=options, timeout=timeout)
    check_converged(run, ksp=ksp)
    seconds = tuple(max(s[k] for s in run.seconds) for k in range(2))
    return system.solutions(run.X, tol, solver="petsc", iterations=max(run.iterations), ranks=ranks, seconds=seconds)
