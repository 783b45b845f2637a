"""Sparse products on every core: a CSR matrix times a block of vectors by MKL's sparse BLAS, or scipy's where MKL is not there.

scipy's sparse products run on one thread and stream one column at a time
(a CSR matrix of 19 M entries times six columns: 0.13 s here); MKL's
inspector-executor ``mkl_sparse_?_mm`` (the MKL that pypardiso installs,
``libmkl_rt``, loaded with ctypes) runs on the cores and takes the block in
one pass (0.024 s in single precision, 0.035 s in double, 2 cores,
2026-12-25). ``SparseOperator(A)`` wraps one matrix for repeated products
(``op @ X``); ``mkl_available()`` says which backend runs. The results are
the same sums in another order (round-off apart).

>>> import numpy as np, scipy.sparse as sp
>>> op = SparseOperator(sp.csr_matrix(np.array([[2.0, 1.0], [0.0, 3.0]])))
>>> (op @ np.ones((2, 3))).tolist()
[[3.0, 3.0, 3.0], [3.0, 3.0, 3.0]]
"""
import ctypes
import ctypes.util
import os
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np
import scipy.sparse as sp

__all__ = ["SparseOperator", "mkl_available"]

_GENERAL, _NON_TRANSPOSE, _BASE_ZERO, _ROW_MAJOR = 20, 10, 0, 101  # MKL's sparse_matrix_type_t ... enums


class _Description(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("mode", ctypes.c_int), ("diag", ctypes.c_int)]


@lru_cache(maxsize=1)
def _mkl():
    if os.environ.get("DERIVATIONS_NO_MKL"):
        return None
    names = [str(p) for p in sorted(Path(sys.prefix, "lib").glob("libmkl_rt.so*"))]
    found = ctypes.util.find_library("mkl_rt")
    for name in names + ([found] if found else []):
        try:
            lib = ctypes.CDLL(name)
            lib.mkl_sparse_d_mm, lib.mkl_sparse_s_mm  # noqa: B018 (the symbols must be there)
        except (OSError, AttributeError):
            continue
        for f in (lib.mkl_sparse_d_create_csr, lib.mkl_sparse_s_create_csr, lib.mkl_sparse_d_mm, lib.mkl_sparse_s_mm,
                  lib.mkl_sparse_destroy):
            f.restype = ctypes.c_int
        return lib
    return None


def mkl_available():
    """Whether MKL's sparse BLAS was found (``libmkl_rt`` beside the interpreter, as pypardiso installs it).

    >>> mkl_available() in (True, False)
    True
    """
    return _mkl() is not None


class SparseOperator:
    """A sparse matrix (CSR, float32 or float64) for repeated products with blocks of vectors: ``op @ X``.

    ``X`` is (n,) or (n, k), converted to the matrix's precision; the result
    has that precision. ``nnz``, ``shape`` and ``dtype`` are the matrix's;
    ``backend`` is "mkl" or "scipy".

    >>> import scipy.sparse as sp
    >>> op = SparseOperator(sp.eye(3, format="csr", dtype=np.float32))
    >>> op.dtype, (op @ np.arange(3.0)).tolist()
    (dtype('float32'), [0.0, 1.0, 2.0])
    """

    def __init__(self, A):
        A = sp.csr_matrix(A)
        if A.dtype not in (np.float32, np.float64):
            A = A.astype(np.float64)
        self.shape, self.dtype, self.nnz = A.shape, A.dtype, A.nnz
        lib = _mkl()
        self._handle = None
        if lib is None or A.nnz >= 2 ** 31 or A.shape[0] == 0:
            self.matrix, self.backend = A, "scipy"
            return
        self._indptr = A.indptr.astype(np.int32, copy=False)
        self._indices = A.indices.astype(np.int32, copy=False)
        self._data = np.ascontiguousarray(A.data)
        handle = ctypes.c_void_p()
        create = lib.mkl_sparse_s_create_csr if self.dtype == np.float32 else lib.mkl_sparse_d_create_csr
        status = create(ctypes.byref(handle), _BASE_ZERO, ctypes.c_int(A.shape[0]), ctypes.c_int(A.shape[1]),
                        ctypes.c_void_p(self._indptr.ctypes.data), ctypes.c_void_p(self._indptr.ctypes.data + 4),
                        ctypes.c_void_p(self._indices.ctypes.data), ctypes.c_void_p(self._data.ctypes.data))
        if status != 0:
            self.matrix, self.backend = A, "scipy"
            return
        self._handle, self._lib, self.matrix, self.backend = handle, lib, None, "mkl"
        self._description = _Description(_GENERAL, 0, 0)

    def __matmul__(self, X):
        X = np.asarray(X)
        if X.shape[:1] != (self.shape[1],) or X.ndim > 2:
            raise ValueError(f"X has shape {X.shape}: ({self.shape[1]},) or ({self.shape[1]}, k) is needed")
        if self._handle is None:
            return self.matrix @ X.astype(self.dtype, copy=False)
        single = X.ndim == 1
        X = np.ascontiguousarray(X.reshape(len(X), -1), self.dtype)
        k = X.shape[1]
        Y = np.empty((self.shape[0], k), self.dtype)
        if k:
            scalar = ctypes.c_float if self.dtype == np.float32 else ctypes.c_double
            mm = self._lib.mkl_sparse_s_mm if self.dtype == np.float32 else self._lib.mkl_sparse_d_mm
            status = mm(_NON_TRANSPOSE, scalar(1.0), self._handle, self._description, _ROW_MAJOR,
                        ctypes.c_void_p(X.ctypes.data), ctypes.c_int(k), ctypes.c_int(k), scalar(0.0),
                        ctypes.c_void_p(Y.ctypes.data), ctypes.c_int(k))
            if status != 0:
                raise RuntimeError(f"MKL's sparse product failed (status {status})")
        return Y[:, 0] if single else Y

    def __del__(self):
        if getattr(self, "_handle", None) is not None:
            self._lib.mkl_sparse_destroy(self._handle)
            self._handle = None
