"""The direct solver's factorisation of a real symmetric positive definite matrix, and the threads it runs on.

The one place that talks to ``pypardiso``: ``Factor`` analyses a sparsity
pattern once, factorises numerically on it as often as needed, and solves,
with MKL PARDISO. pypardiso is optional (``pip install pypardiso``): where it
is not installed, ``Factor`` uses scipy's SuperLU in its symmetric mode
instead (the same answers, several times slower on large packings), and
``backend()`` says which one runs. numpy's bundled OpenBLAS is held to one
thread while PARDISO's OpenMP threads run (``one_blas_thread``): on two cores
the two pools otherwise fight.

>>> import numpy as np, scipy.sparse as sp
>>> f = Factor(upper(sp.csr_matrix(np.array([[2.0, 1.0], [1.0, 2.0]]))))
>>> np.round(f.solve(np.array([[3.0], [3.0]])).ravel(), 12).tolist()
[1.0, 1.0]
>>> f.free()
"""
import ctypes
import glob
import os
import sys
from functools import lru_cache, wraps
from pathlib import Path

import numpy as np
import scipy
import scipy.sparse as sp

__all__ = ["Factor", "FactorisationError", "backend", "one_blas_thread", "upper"]


class FactorisationError(RuntimeError):
    """PARDISO could not factorise the matrix, or had to perturb a pivot (the matrix is singular).

    >>> issubclass(FactorisationError, RuntimeError)
    True
    """


@lru_cache(maxsize=1)
def _openblas_libraries():
    """numpy's and scipy's bundled OpenBLAS (ctypes handles with their set/get-threads functions)."""
    found = []
    for package in (np, scipy):
        libs = Path(package.__file__).resolve().parent.parent / f"{package.__name__}.libs"
        for path in sorted(libs.glob("libscipy_openblas*.so*")):
            lib = ctypes.CDLL(str(path))
            for suffix in ("64_", ""):
                get, put = (getattr(lib, f"scipy_openblas_{w}_num_threads{suffix}", None) for w in ("get", "set"))
                if get is not None and put is not None:
                    found.append((get, put))
                    break
    return found


def one_blas_thread(function):
    """Run ``function`` with numpy's OpenBLAS on one thread (PARDISO's OpenMP threads keep the cores).

    >>> @one_blas_thread
    ... def trace(m):
    ...     return float(np.trace(m @ m))
    >>> trace(np.eye(3))
    3.0
    """
    @wraps(function)
    def wrapper(*args, **kwargs):
        libs = _openblas_libraries()
        before = [get() for get, _ in libs]
        for _, put in libs:
            put(1)
        try:
            return function(*args, **kwargs)
        finally:
            for (_, put), n in zip(libs, before):
                put(n)

    return wrapper


@lru_cache(maxsize=1)
def backend():
    """'pardiso' (MKL PARDISO through pypardiso) or, where pypardiso is not installed, 'superlu' (scipy's SuperLU).

    >>> backend() in ("pardiso", "superlu")
    True
    """
    if os.environ.get("DERIVATIONS_DIRECT_SOLVER") == "superlu":  # to test the fallback where pypardiso is installed
        return "superlu"
    try:
        _locate_mkl()
        import pypardiso  # noqa: F401
    except (ImportError, OSError):
        return "superlu"
    return "pardiso"


@lru_cache(maxsize=1)
def _locate_mkl():
    """Locate MKL's runtime once (pypardiso otherwise searches the whole venv for each new solver)."""
    found = sorted(glob.glob(f"{sys.prefix}/lib/libmkl_rt.so*"), key=len)
    found = found or sorted(glob.glob(f"{sys.prefix}/[Ll]ib*/**/*mkl_rt*", recursive=True), key=len)
    if found and "PYPARDISO_MKL_RT" not in os.environ:
        os.environ["PYPARDISO_MKL_RT"] = found[0]


def upper(M):
    """The upper triangle of a symmetric sparse matrix, CSR with sorted indices (what PARDISO reads).

    >>> upper(sp.csr_matrix(np.ones((2, 2)))).toarray().tolist()
    [[1.0, 1.0], [0.0, 1.0]]
    """
    U = sp.triu(M, format="csr")
    U.sort_indices()
    return U


class Factor:
    """A factorisation of a symmetric positive definite matrix given by its upper triangle ``pattern``.

    ``Factor(U)`` analyses and factorises U; ``refactor(data)`` factorises new
    values on the same pattern (the analysis is kept); ``solve(b)`` solves for
    the columns of b; ``free()`` releases the solver's memory. With
    ``allow_perturbed=False`` a perturbed or non-positive pivot (a singular or
    indefinite matrix) raises ``FactorisationError``, at the first
    factorisation or a later one. MKL PARDISO, or SuperLU (``backend``).

    >>> f = Factor(upper(sp.csr_matrix(np.diag([2.0, 4.0]))))
    >>> f.refactor([1.0, 1.0])
    >>> f.solve(np.array([[3.0], [5.0]])).ravel().tolist()
    [3.0, 5.0]
    >>> f.free()
    """

    def __init__(self, pattern, *, allow_perturbed=True):
        self.pattern = pattern
        self.allow_perturbed = allow_perturbed
        self.backend = backend()
        self._solver = None
        if self.backend == "superlu":
            self._superlu()
            return
        import pypardiso

        self._solver = pypardiso.PyPardisoSolver(mtype=2)  # real symmetric positive definite
        self._solver.set_iparm(1, 1)  # use the iparm values below rather than the defaults
        self._solver.set_iparm(2, 3)  # parallel nested dissection ordering (METIS)
        self._solver.set_iparm(10, 8)  # pivot perturbation 1e-8 (SPD: none expected)
        self._solver.set_iparm(11, 0)
        self._solver.set_iparm(13, 0)
        try:
            self._phase(12)
        except Exception as error:  # noqa: BLE001 (pypardiso raises its own error type for a zero pivot)
            self.free()
            raise FactorisationError(f"PARDISO could not factorise the matrix: {error}") from error
        self._check_pivots()

    def _superlu(self):
        """SuperLU of the whole symmetric matrix, symmetric mode (diagonal pivots, a symmetric ordering): its U's
        diagonal is the D of K = L D L^T, so a pivot <= 0 means K is not positive definite."""
        import scipy.sparse.linalg as spla

        U = self.pattern
        K = (U + U.T - sp.diags(U.diagonal())).tocsc()
        try:
            self._solver = spla.splu(K, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                                     options={"SymmetricMode": True})
        except RuntimeError as error:  # "Factor is exactly singular"
            self._solver = None
            raise FactorisationError(f"SuperLU could not factorise the matrix: {error}") from error
        pivots = self._solver.U.diagonal()
        if not self.allow_perturbed and not np.all(pivots > 1e-14 * max(float(np.abs(pivots).max()), 1e-300)):
            self._solver = None
            raise FactorisationError("SuperLU found a pivot <= 0: the matrix is singular or not positive definite")

    def _check_pivots(self):
        if not self.allow_perturbed and self._solver.get_iparm(14) > 0:
            self.free()
            raise FactorisationError("PARDISO perturbed a pivot: the matrix is singular or not positive definite")

    def _phase(self, phase, b=None):
        self._solver.set_phase(phase)
        n = self.pattern.shape[0]
        return self._solver._call_pardiso(self.pattern, np.zeros((n, 1)) if b is None else np.asfortranarray(b))

    def refactor(self, data):
        """Factorise new values (same pattern) numerically, reusing the analysis."""
        self.pattern.data = np.asarray(data, float)
        if self.backend == "superlu":
            return self._superlu()
        try:
            self._phase(22)
        except Exception as error:  # noqa: BLE001 (pypardiso's own error type)
            self.free()
            raise FactorisationError(f"PARDISO could not factorise the matrix: {error}") from error
        self._check_pivots()

    def solve(self, b):
        """Solve for the columns of b (n x k)."""
        if self.backend == "superlu":
            return self._solver.solve(np.asarray(b, float))
        return self._phase(33, b)

    def free(self):
        """Release the factorisation's memory (PARDISO's otherwise piles up)."""
        if self._solver is not None and self.backend == "pardiso":
            self._solver.free_memory(everything=True)
        self._solver = None
