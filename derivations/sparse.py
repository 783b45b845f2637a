"""The linear response of any set of equal spheres, solved sparse (Section 2: the DEM of the arrays in its small-strain limit).

Six dofs per sphere, (u, R theta) as in ``solve.py``; the stiffness
K = K_n A + K_t B is assembled once, vectorised, from the one contact law of
``stiffness.py``; the boundary is ``boundary.walls`` (or a periodic cell with
an imposed strain). Each alpha = K_t / K_n costs one numerical factorisation
of MKL PARDISO (SPD, upper triangle) on a sparsity pattern analysed once, or,
for a sweep, one factorisation serves every alpha (``Problem.solve_krylov``).
A cube array between walls can be solved on one octant (``octant``).

Zero-energy modes are the null space of the free-dof stiffness (for
K_n, K_t > 0, that of the compatibility matrix). They are found once per
regime (alpha > 0, alpha = 0), reported, and removed: one dof per mode
(pivoted QR of the null-space basis) is held at zero, the reduced system is
nonsingular, and the solution is projected orthogonal to the modes. A load
with a component along a mode is an error that names the mode's spheres.
"""
import glob
import math
import numbers
import os
import sys
from dataclasses import dataclass
from functools import lru_cache, wraps
from pathlib import Path

import numpy as np
import scipy
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from . import boundary as _boundary
from . import contacts as _contacts
from . import lattice, stiffness

AXES = {"x": 0, "y": 1, "z": 2, 0: 0, 1: 1, 2: 2}
#: Eigenvalues below this fraction of the largest diagonal entry are zero-energy modes.
MECHANISM_TOLERANCE = 1e-9
#: Up to this many free dofs the null space is found with a dense eigensolver.
DENSE_LIMIT = 300


def check_alpha(alpha):
    """Return alpha = K_t / K_n as a float if it is finite and >= 0, else raise ValueError."""
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not math.isfinite(alpha) or alpha < 0:
        raise ValueError(f"alpha = K_t/K_n = {alpha!r} must be a finite number with alpha >= 0")
    return float(alpha)


def check_axis(axis):
    """The strain axis as 0, 1, 2 from 0/1/2 or 'x'/'y'/'z', else ValueError."""
    if isinstance(axis, bool) or axis not in AXES:
        raise ValueError(f"strain axis = {axis!r}: allowed are 'x', 'y', 'z' (or 0, 1, 2)")
    return AXES[axis]


# ---------------------------------------------------------------- threads
@lru_cache(maxsize=1)
def _openblas_libraries():
    """numpy's and scipy's bundled OpenBLAS (ctypes handles with their set/get-threads functions)."""
    import ctypes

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
    """Run with numpy's OpenBLAS on one thread: its threads and PARDISO's OpenMP threads otherwise fight over 2 cores."""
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


# ---------------------------------------------------------------- assembly
@dataclass
class Assembly:
    """Spheres, their active contacts with weights, and K = K_n A + K_t B (6N x 6N, CSR, one pattern)."""

    atoms: object
    contacts: _contacts.Contacts
    weights: np.ndarray
    A: sp.csr_matrix
    B: sp.csr_matrix

    @property
    def n_spheres(self):
        return len(self.atoms)

    @property
    def normals(self):
        return self.contacts.normals

    def contact_dofs(self):
        """(m, 12) dof indices (u_i, R theta_i, u_j, R theta_j) of each contact."""
        k = np.arange(6)
        return np.concatenate([6 * self.contacts.i[:, None] + k, 6 * self.contacts.j[:, None] + k], axis=1)


def _check_equal_spheres(atoms, found):
    """Equal spheres, and contacts of length 2R: or, for a random specimen, of length <= 2R (1 + tol) (overlaps).

    The dofs are (u, R theta) with R the sphere radius, so the contact point
    sits R from each centre along n whatever the centre distance: the lever
    arm of LAMMPS's granular pair styles (``derivations.dem``), not d/2.
    """
    R = float(atoms.info["R"])
    radii = atoms.arrays.get("radii")
    if radii is not None and not np.allclose(radii, radii[0], rtol=1e-12, atol=0):
        raise ValueError(f"unequal radii {radii.min():g} to {radii.max():g}: the solver assumes equal spheres")
    if radii is not None and not np.isclose(radii[0], R, rtol=1e-12):
        raise ValueError(f"radii {radii[0]:g} differ from atoms.info['R'] = {R:g}: the solver assumes equal spheres")
    lengths = np.linalg.norm(found.branch, axis=1)
    if not len(lengths):
        return
    if atoms.info.get("kind") == "random":
        tol = float(atoms.info["tol"])
        if lengths.max() > 2 * R * (1 + tol) * (1 + 1e-12) or lengths.min() <= 0:
            raise ValueError(f"contact lengths {lengths.min():g} to {lengths.max():g}: a random specimen's contacts "
                             f"must have 0 < length <= 2R (1 + tol) = {2 * R * (1 + tol):g}")
    elif not np.allclose(lengths, 2 * R, rtol=1e-6, atol=0):
        raise ValueError(f"contact lengths {lengths.min():g} to {lengths.max():g} differ from 2R = {2 * R:g}: "
                         "equal spheres in contact are assumed")


def assemble(atoms, element="lone", gaps=(), found=None, weights=None):
    """K_n A + K_t B = sum_c w_c B_c^T D_c B_c over the contacts, vectorised (Part I Section 2; Appendix A).

    ``element``: "lone" (every contact at full weight) or "material" (face
    contacts at half weight, Section 2.1); ``gaps``: sphere pairs whose contact
    is removed; ``found``: a ``contacts.Contacts`` to use instead of detecting;
    ``weights``: one weight per contact of ``found``, replacing ``element``'s.
    """
    if "R" not in atoms.info:
        raise ValueError("atoms.info has no sphere radius 'R': build the spheres with derivations.lattice")
    found = _contacts.find_contacts(atoms) if found is None else found
    if len(found) == 0:
        raise ValueError("the contact list is empty: no contact carries load, so there is nothing to solve")
    _check_equal_spheres(atoms, found)
    keep = np.ones(len(found), bool)
    if gaps:
        index = {frozenset((int(i), int(j))): c for c, (i, j) in enumerate(zip(found.i, found.j))}
        for gap in gaps:
            key = frozenset(int(s) for s in gap)
            if key not in index:
                raise ValueError(f"gap {tuple(gap)}: these spheres are not in contact")
            keep[index[key]] = False
    if weights is not None:
        w = np.asarray(weights, float)
        if w.shape != (len(found),) or np.any(w <= 0):
            raise ValueError(f"weights: one positive weight per contact is needed ({len(found)} contacts)")
    elif element == "lone" or all(atoms.pbc):
        w = np.ones(len(found))
    elif element == "material":
        w = np.array([float(x) for x in _contacts.face_weights(atoms, found, "material")])
    else:
        raise ValueError(f"element = {element!r}: allowed are 'lone' and 'material'")
    kept = _contacts.Contacts(i=found.i[keep], j=found.j[keep], branch=found.branch[keep])
    w = w[keep]
    if len(kept) == 0:
        raise ValueError("every contact was removed as a gap: the contact list is empty")
    n = kept.normals
    blocks_A = stiffness.contact_block(n, 1.0, 0.0, w)
    blocks_B = stiffness.contact_block(n, 0.0, 1.0, w)
    asm = Assembly(atoms, kept, w, None, None)
    dofs = asm.contact_dofs()
    rows = np.repeat(dofs, 12, axis=1).ravel()
    cols = np.tile(dofs, (1, 12)).ravel()
    size = 6 * len(atoms)
    # one pattern for A and B: assemble their sum's pattern, then each data array on it
    pattern = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(size, size))
    pattern.sum_duplicates()
    position = _positions(pattern, rows, cols)
    asm.A = _on_pattern(pattern, position, blocks_A.ravel())
    asm.B = _on_pattern(pattern, position, blocks_B.ravel())
    return asm


def _positions(pattern, rows, cols):
    """Index into pattern.data of each (row, col) entry (pattern sorted, duplicates summed)."""
    starts = pattern.indptr[rows]
    ends = pattern.indptr[rows + 1]
    out = np.empty(len(rows), dtype=np.int64)
    # indices are sorted within each row: a vectorised search in the flattened (row, col) keys
    keys = np.repeat(np.arange(pattern.shape[0], dtype=np.int64), np.diff(pattern.indptr)) * pattern.shape[1] + pattern.indices
    out[:] = np.searchsorted(keys, rows.astype(np.int64) * pattern.shape[1] + cols)
    assert np.all((out >= starts) & (out < ends))
    return out


def _on_pattern(pattern, position, values):
    data = np.bincount(position, weights=values, minlength=pattern.nnz)
    return sp.csr_matrix((data, pattern.indices.copy(), pattern.indptr.copy()), shape=pattern.shape)


# ---------------------------------------------------------------- mechanisms
@dataclass
class Mechanisms:
    """Zero-energy modes of the free dofs: an orthonormal basis (columns, on the free dofs) and readable modes."""

    basis: np.ndarray  # (n_free, k), orthonormal
    local: np.ndarray  # (n_free, k), the same space with one pivot dof per mode (localised)
    pivots: np.ndarray  # (k,) positions in the free dofs held at zero
    free: np.ndarray  # the free dofs (global indices)
    trivial: str = ""  # modes removed before the search (e.g. every rotation at alpha = 0)

    @property
    def count(self):
        return self.basis.shape[1]

    def spheres(self, mode, tol=1e-8):
        """Spheres that move in a mode: {sphere: ['rotation'] / ['translation'] / both}."""
        v = self.local[:, mode]
        big = np.abs(v) > tol * np.abs(v).max()
        out = {}
        for dof in self.free[big]:
            out.setdefault(int(dof // 6), set()).add("rotation" if dof % 6 >= 3 else "translation")
        return {s: sorted(k) for s, k in sorted(out.items())}

    def describe(self, mode, atoms=None, contacts=None):
        """A short sentence for one mode: which spheres, how (a lone spin about a contact normal is named)."""
        spheres = self.spheres(mode)
        kinds = sorted({k for v in spheres.values() for k in v})
        if len(spheres) == 1 and kinds == ["rotation"] and contacts is not None:
            (s,) = spheres
            if s in self.spins(contacts):
                return f"sphere {s} (one contact) spins about its contact normal"
        return f"{len(spheres)} spheres ({' and '.join(kinds)}): {sorted(spheres)[:8]}{' ...' if len(spheres) > 8 else ''}"

    def spins(self, contacts):
        """Spheres with one contact whose free spin about that contact's normal is one of the modes."""
        coordination = np.bincount(np.concatenate([contacts.i, contacts.j]), minlength=int(self.free.max()) // 6 + 1)
        position = {int(d): k for k, d in enumerate(self.free)}
        out = []
        for s in np.where(coordination == 1)[0]:
            dofs = [6 * int(s) + 3 + a for a in range(3)]
            if not all(d in position for d in dofs):
                continue
            c = int(np.where((contacts.i == s) | (contacts.j == s))[0][0])
            v = np.zeros(len(self.free))
            v[[position[d] for d in dofs]] = contacts.normals[c]
            if np.linalg.norm(v - self.basis @ (self.basis.T @ v)) < 1e-8:
                out.append(int(s))
        return out

    def summary(self, contacts):
        """Count and nature of the modes: spins of one-contact spheres about their normal, and the others."""
        spins = len(self.spins(contacts))
        text = f"{self.count} zero-energy modes: {spins} one-contact spheres spinning about their contact normal"
        text += f", {self.count - spins} other"
        return text + (f"; besides, {self.trivial}" if self.trivial else "")


def _subspace_modes(K, shift, tol, scale):
    """Zero modes of K by subspace iteration with a PARDISO factorisation of K + shift I.

    Returns (basis of the modes, solver, factorised matrix); the solver is
    freed and None when the factorisation fails or perturbs a pivot (K
    singular, shift = 0), which the caller answers with a shift.
    """
    n = K.shape[0]
    solver = _spd_solver()
    M = K.copy()
    if shift:
        M.setdiag(M.diagonal() + shift)  # on the stored pattern (its diagonal is there): K's own structure
    M = _upper(M)
    try:
        solver.set_phase(12)
        solver._call_pardiso(M, np.zeros((n, 1)))
    except Exception:  # noqa: BLE001 (pypardiso raises its own error type for a zero pivot)
        solver.free_memory(everything=True)
        return None, None, None
    if not shift and solver.get_iparm(14) > 0:  # perturbed pivots: K is singular
        solver.free_memory(everything=True)
        return None, None, None
    rng = np.random.default_rng(0)
    k = 16
    try:
        while True:
            k = min(k, n)
            X = rng.standard_normal((n, k))
            for _ in range(5):  # subspace iteration: zero modes grow by 1/s per step, the others by < 1/lambda_1
                solver.set_phase(33)
                X = solver._call_pardiso(M, np.asfortranarray(X))
                X /= np.linalg.norm(X, axis=0)
            g, W = np.linalg.eigh(X.T @ X)  # orthonormalise once: X W / sqrt(g), dropping collapsed columns
            rank = g > 1e-12 * g.max()
            X = X @ (W[:, rank] / np.sqrt(g[rank]))
            lam, V = np.linalg.eigh(X.T @ (K @ X))  # Rayleigh-Ritz: upper bounds of the smallest eigenvalues
            zero = lam < tol * scale
            if rank.sum() < k or not zero.all() or k >= n:  # fewer modes than columns: all found
                break
            k *= 2
    except BaseException:
        solver.free_memory(everything=True)
        raise
    return (X @ V)[:, zero], solver, M


@one_blas_thread
def _null_space(K, tol=MECHANISM_TOLERANCE, keep=None):
    """Orthonormal basis of the null space of a symmetric positive semidefinite sparse K.

    Subspace iteration on a PARDISO factorisation. With ``keep`` (a dict),
    K itself is factorised first: when it is positive definite (no pivot
    perturbed, no mode found) that factorisation is handed over in ``keep``
    (solver and matrix; the caller owns and frees it) and serves the solves
    that follow. Otherwise, and always without ``keep``, the modes are found
    by shift-invert on K + s I, s = 1e-7 of the largest diagonal entry.
    """
    n = K.shape[0]
    scale = float(np.abs(K.diagonal()).max()) if n else 1.0
    if n == 0:
        return np.zeros((0, 0))
    if n <= DENSE_LIMIT:
        values, vectors = np.linalg.eigh(K.toarray())
        return vectors[:, values < tol * scale]
    if keep is not None:
        basis, solver, M = _subspace_modes(K, 0.0, tol, scale)
        if solver is not None and basis.shape[1] == 0:
            keep.update(solver=solver, matrix=M)
            return basis
        if solver is not None:
            solver.free_memory(everything=True)
    basis, solver, _ = _subspace_modes(K, 1e-7 * scale, tol, scale)
    if solver is None:
        raise RuntimeError("PARDISO could not factorise the shifted stiffness K + s I")
    solver.free_memory(everything=True)
    # polish: orthonormal, and check K v = 0
    basis = scipy.linalg.qr(basis, mode="economic")[0] if basis.shape[1] else basis
    if basis.shape[1]:
        residual = np.abs(K @ basis).max()
        if residual > 1e-6 * scale:
            raise RuntimeError(f"zero-energy modes not resolved: |K v| = {residual:.3g}")
    return basis


def find_mechanisms(K, free, trivial="", keep=None):
    """The zero-energy modes of K (on the free dofs), with one pivot dof per mode to hold at zero."""
    N = _null_space(K, keep=keep)
    if N.shape[1] == 0:
        return Mechanisms(N, N, np.zeros(0, int), np.asarray(free), trivial)
    _, _, piv = scipy.linalg.qr(N.T, mode="economic", pivoting=True)
    pivots = np.sort(piv[: N.shape[1]])
    local = N @ np.linalg.inv(N[pivots, :])
    local[np.abs(local) < 1e-12] = 0.0
    return Mechanisms(N, local, pivots, np.asarray(free), trivial)


# ---------------------------------------------------------------- PARDISO
@lru_cache(maxsize=1)
def _mkl_rt():
    """Locate MKL's runtime once (pypardiso otherwise searches the whole venv for each new solver)."""
    found = sorted(glob.glob(f"{sys.prefix}/lib/libmkl_rt.so*"), key=len)
    found = found or sorted(glob.glob(f"{sys.prefix}/[Ll]ib*/**/*mkl_rt*", recursive=True), key=len)
    if found and "PYPARDISO_MKL_RT" not in os.environ:
        os.environ["PYPARDISO_MKL_RT"] = found[0]


def _spd_solver():
    """One MKL PARDISO solver for a real symmetric positive definite matrix (upper triangle, CSR)."""
    _mkl_rt()
    import pypardiso

    solver = pypardiso.PyPardisoSolver(mtype=2)  # real symmetric positive definite
    solver.set_iparm(1, 1)  # use the iparm values below rather than the defaults
    solver.set_iparm(2, 3)  # parallel nested dissection ordering (METIS)
    solver.set_iparm(10, 8)  # pivot perturbation 1e-8 (SPD: none expected)
    solver.set_iparm(11, 0)
    solver.set_iparm(13, 0)
    return solver


def _upper(M):
    U = sp.triu(M, format="csr")
    U.sort_indices()
    return U


class _Regime:
    """The reduced system of one regime (alpha > 0 or alpha = 0): kept dofs, pattern, mechanisms, factor."""

    def __init__(self, A, B, free, rotations_dropped):
        self.free = np.asarray(free)
        use = np.ones(len(free), bool)
        if rotations_dropped:
            use = self.free % 6 < 3
        self.active = np.where(use)[0]  # positions in free
        A_a = A[self.active][:, self.active]
        B_a = B[self.active][:, self.active]
        probe = A_a.copy()
        if not rotations_dropped:  # A and B share one pattern: add the data, keeping its explicit zeros
            probe.data = A_a.data + B_a.data
        trivial = f"{int((~use).sum())} rotation dofs carry no stiffness at alpha = 0 (set to zero)" if rotations_dropped else ""
        probe_factor = {}
        self.mechanisms = find_mechanisms(probe, self.free[self.active], trivial, keep=probe_factor)
        keep = np.ones(len(self.active), bool)
        keep[self.mechanisms.pivots] = False
        self.kept = np.where(keep)[0]  # positions in active
        idx = self.active[self.kept]
        # pattern of A + B restricted to the kept dofs, upper triangle, with the index of each entry in A's data
        P = A.copy()
        P.data = np.arange(1, P.nnz + 1, dtype=float)
        Pk = _upper(P[idx][:, idx])
        self.source = Pk.data.astype(np.int64) - 1
        self.pattern = Pk
        self.A_data, self.B_data = A.data[self.source], B.data[self.source]
        self.A_kept, self.B_kept = A[idx][:, idx].tocsr(), B[idx][:, idx].tocsr()
        self.solver = None
        self.factorised_at = None  # the alpha of the current numerical factorisation
        self._adopt(probe_factor, alpha=0.0 if rotations_dropped else 1.0)

    def _adopt(self, probe_factor, alpha):
        """Keep the mechanism search's factorisation of K(alpha) (no mode found, so K is positive definite) when it
        sits on this regime's pattern: it is this regime's factorisation at that alpha, and its analysis (ordering,
        symbolic factorisation) serves every later numerical factorisation."""
        if not probe_factor:
            return
        M = probe_factor["matrix"]
        same = (M.shape == self.pattern.shape and np.array_equal(M.indptr, self.pattern.indptr)
                and np.array_equal(M.indices, self.pattern.indices))
        if not same:
            probe_factor["solver"].free_memory(everything=True)
            return
        self.pattern.data = M.data.copy()  # the matrix PARDISO's refinement steps see is the one factorised
        self.solver, self.factorised_at = probe_factor["solver"], alpha

    def factorise(self, alpha):
        """Numerical factorisation of K_n A + K_t B (K_n = 1, K_t = alpha) on the analysed pattern."""
        if self.solver is not None and self.factorised_at == alpha:
            return  # factorised at this alpha already
        self.pattern.data = self.A_data + alpha * self.B_data
        self.factorised_at = alpha
        if self.pattern.shape[0] == 0:
            return
        if self.solver is None:
            self.solver = _spd_solver()
            self.solver.set_phase(11)
            self.solver._call_pardiso(self.pattern, np.zeros((self.pattern.shape[0], 1)))
        self.solver.set_phase(22)
        self.solver._call_pardiso(self.pattern, np.zeros((self.pattern.shape[0], 1)))

    def solve(self, b):
        return self.solve_many(b.reshape(-1, 1)).ravel()

    def solve_many(self, b):
        """Solve with the current factorisation for the columns of b."""
        if self.pattern.shape[0] == 0:
            return np.zeros_like(b)
        self.solver.set_phase(33)
        return self.solver._call_pardiso(self.pattern, np.asfortranarray(b))

    def free_memory(self):
        if self.solver is not None:
            self.solver.free_memory(everything=True)
            self.solver = None
            self.factorised_at = None


# ---------------------------------------------------------------- the problem and its solution
@dataclass
class ArraySolution:
    """The equilibrium at one alpha (K_n = 1, K_t = alpha; lengths in the imposed displacement)."""

    problem: object
    alpha: float
    q: np.ndarray  # 6N: u, R theta per sphere
    reactions: np.ndarray  # 6N: the boundary's force on each prescribed dof (0 on free dofs)
    mechanisms: Mechanisms

    @property
    def rotations(self):
        """(N, 3): R theta of every sphere."""
        return self.q.reshape(-1, 6)[:, 3:]

    @property
    def translations(self):
        return self.q.reshape(-1, 6)[:, :3]

    def relative_displacements(self):
        """(m, 3) Delta of every contact: j's contact point relative to i's (plus the imposed strain, periodic)."""
        asm = self.problem.assembly
        Bop = stiffness.relative_displacement_operator(asm.normals)
        delta = np.einsum("mij,mj->mi", Bop, self.q[asm.contact_dofs()])
        if self.problem.strain is not None:
            delta = delta + asm.contacts.branch @ self.problem.strain.T
        return delta

    def normal_displacements(self):
        """(m,) Delta . n: positive where a contact opens (tension), Section 2.1's gaps."""
        return np.einsum("mi,mi->m", self.relative_displacements(), self.problem.assembly.normals)

    def tangential_displacements(self):
        """(m, 3) the tangential part of Delta."""
        d, n = self.relative_displacements(), self.problem.assembly.normals
        return d - n * np.einsum("mi,mi->m", d, n)[:, None]

    def contact_forces(self):
        """(m, 3) force w D Delta on sphere i of each contact (positive along n when stretched)."""
        asm = self.problem.assembly
        f = stiffness.contact_force(asm.normals, self.relative_displacements(), 1.0, self.alpha)
        return asm.weights[:, None] * f

    def energy(self):
        """Stored energy 1/2 sum_c w Delta^T D Delta."""
        e = 0.5 * float(np.einsum("mi,mi->", self.contact_forces(), self.relative_displacements()))
        return e * self.problem.copies  # an octant holds 1/8 of the array's energy

    def wall_forces(self):
        """(F11, F22, F33): the force the wall on each high face exerts on the spheres touching it."""
        if self.problem.strain is not None:
            return tuple(self.stress()[k, k] for k in range(3))
        masks, r = self.problem.wall_mask, self.reactions.reshape(-1, 6)
        return tuple(self.problem.factor * float(r[masks[:, k], k].sum()) for k in range(3))

    def stress(self):
        """Periodic cell: the mean stress sum_c l_c (x) f_c / V (tension positive)."""
        asm = self.problem.assembly
        return np.einsum("mi,mj->ij", self.contact_forces(), asm.contacts.branch) / asm.atoms.get_volume()

    def poisson_ratio(self):
        """nu = F_lateral / (F_axial + F_lateral) under lateral confinement (Part I Eq. 44; response.poisson_ratio)."""
        F = self.wall_forces()
        axial, lateral = F[self.problem.axis], F[(self.problem.axis + 1) % 3]
        return lateral / (axial + lateral)


class Problem:
    """A set of spheres between frictionless walls (or periodic), loaded in uniaxial strain; solve(alpha) for any alpha."""

    def __init__(self, assembly, prescribed, axis, strain=None, forces=None, walls=None, factor=1.0, copies=1):
        self.assembly = assembly
        self.axis = axis
        self.strain = strain
        # spheres on the wall whose force is reported, per axis (N, 3), and the factor to the whole array
        self.wall_mask = _boundary.wall_masks(assembly.atoms)[:, :, 1] if walls is None and strain is None else walls
        self.factor, self.copies = factor, copies
        size = 6 * assembly.n_spheres
        self.prescribed_dofs = np.array(sorted(prescribed), dtype=np.int64)
        self.q_prescribed = np.array([float(prescribed[d]) for d in self.prescribed_dofs])
        is_free = np.ones(size, bool)
        is_free[self.prescribed_dofs] = False
        self.free = np.where(is_free)[0]
        A, B = assembly.A, assembly.B
        self.A_ff, self.B_ff = A[self.free][:, self.free].tocsr(), B[self.free][:, self.free].tocsr()
        # loads on the free dofs, linear in (K_n, K_t): b = bA + alpha bB
        qp = np.zeros(size)
        qp[self.prescribed_dofs] = self.q_prescribed
        self.bA, self.bB = -(A @ qp)[self.free], -(B @ qp)[self.free]
        if strain is not None:
            sA, sB = self._strain_loads(strain)
            self.bA, self.bB = self.bA + sA[self.free], self.bB + sB[self.free]
        self.forces = np.zeros(size) if forces is None else np.asarray(forces, float)
        self._regimes = {}

    def _strain_loads(self, strain):
        """-sum_c w B_c^T D_c (E l_c): the load of an imposed mean strain E on the fluctuations (periodic cell)."""
        asm = self.assembly
        n = asm.normals
        El = asm.contacts.branch @ np.asarray(strain, float).T
        Bop = stiffness.relative_displacement_operator(n)
        out = []
        for Kn, Kt in ((1.0, 0.0), (0.0, 1.0)):
            f = asm.weights[:, None] * stiffness.contact_force(n, El, Kn, Kt)
            g = -np.einsum("mki,mk->mi", Bop, f)
            out.append(np.bincount(asm.contact_dofs().ravel(), weights=g.ravel(), minlength=6 * asm.n_spheres))
        return out

    def regime(self, alpha):
        key = "alpha>0" if alpha > 0 else "alpha=0"
        if key not in self._regimes:
            self._regimes[key] = _Regime(self.A_ff, self.B_ff, self.free, rotations_dropped=(alpha == 0))
        return self._regimes[key]

    def mechanisms(self, alpha=1.0):
        """The zero-energy modes for this alpha's regime (alpha > 0 or alpha = 0)."""
        return self.regime(check_alpha(alpha)).mechanisms

    @one_blas_thread
    def solve(self, alpha):
        """The equilibrium at alpha = K_t / K_n (K_n = 1)."""
        alpha = check_alpha(alpha)
        reg = self.regime(alpha)
        b = (self.bA + alpha * self.bB + self.forces[self.free])[reg.active]
        mech = reg.mechanisms
        if mech.count:
            self._check_excitation(mech, b)
        reg.factorise(alpha)
        return self._assemble_solution(reg, alpha, reg.solve(b[reg.kept]))

    def _assemble_solution(self, reg, alpha, x_kept):
        """The whole dof vector from the kept dofs' solution: projected off the modes, checked, with reactions."""
        mech = reg.mechanisms
        x_active = np.zeros(len(reg.active))
        x_active[reg.kept] = x_kept
        if mech.count:
            x_active -= mech.basis @ (mech.basis.T @ x_active)
        q = np.zeros(6 * self.assembly.n_spheres)
        q[self.prescribed_dofs] = self.q_prescribed
        q[self.free[reg.active]] = x_active
        K_q = self.assembly.A @ q + alpha * (self.assembly.B @ q)
        if self.strain is not None:
            sA, sB = self._strain_loads(self.strain)
            K_q -= sA + alpha * sB
        residual = (K_q - self.forces)[self.free[reg.active]]
        scale = max(1.0, np.abs(K_q).max())
        if residual.size and np.abs(residual).max() > 1e-8 * scale:
            raise RuntimeError(f"equilibrium not reached on the free dofs: residual {np.abs(residual).max():.3g}")
        reactions = np.zeros_like(q)
        reactions[self.prescribed_dofs] = K_q[self.prescribed_dofs] - self.forces[self.prescribed_dofs]
        return ArraySolution(self, alpha, q, reactions, mech)

    def sweep(self, alphas, method="direct"):
        """nu(alpha) for each alpha: "direct" (one factorisation per alpha) or "krylov" (one factorisation in all)."""
        alphas = [check_alpha(a) for a in alphas]
        if method not in ("direct", "krylov"):
            raise ValueError(f"method = {method!r}: allowed are 'direct' and 'krylov'")
        try:
            if method == "direct":
                return np.array([self.solve(a).poisson_ratio() for a in alphas])
            positive = [a for a in alphas if a > 0]
            solutions = dict(zip(positive, self.solve_krylov(positive))) if positive else {}
            return np.array([(solutions[a] if a > 0 else self.solve(a)).poisson_ratio() for a in alphas])
        finally:
            self.free_memory()

    def solve_krylov(self, alphas, tol=1e-13, max_dim=1000):
        """Solutions at many alpha > 0 from one factorisation of K(alpha_0) (``krylov_sweep`` of this problem alone)."""
        return krylov_sweep([self], alphas, tol, max_dim)[0]

    def _check_excitation(self, mech, b):
        excitation = mech.basis.T @ b
        if np.any(np.abs(excitation) > 1e-9 * max(1.0, np.abs(b).max())):
            m = int(np.argmax(np.abs(excitation)))
            raise ValueError(f"the load excites a zero-energy mode: {mech.describe(m, contacts=self.assembly.contacts)}")

    def free_memory(self):
        """Release PARDISO's factorisations (a new factorisation per alpha otherwise piles up)."""
        for reg in self._regimes.values():
            reg.free_memory()


def share_regimes(problems):
    """Let problems with the same spheres, contacts and free dofs (loads differ) share mechanisms and factorisations."""
    first = problems[0]
    for p in problems[1:]:
        if p.assembly is not first.assembly or not np.array_equal(p.free, first.free):
            raise ValueError("only problems on one assembly with the same free dofs can share a factorisation")
        if p._regimes is not first._regimes:
            p.free_memory()  # its own factorisations, if any, are replaced
            p._regimes = first._regimes
    return problems


@one_blas_thread
def krylov_sweep(problems, alphas, tol=1e-13, max_dim=1000):
    """Solutions of each problem at many alpha > 0 from one factorisation of K(alpha_0): a Galerkin projection.

    K(alpha) = A + alpha B and b(alpha) = bA + alpha bB on the kept dofs, one
    pair (bA, bB) per problem (they share their regimes, ``share_regimes``);
    the space is spanned by (M^-1 B)^j M^-1 [bA, bB, ...], M = K(alpha_0), with
    alpha_0 the alpha of the regime's factorisation when it lies among the
    alphas (the mechanism search's K(1)), else the geometric mean of the
    extreme alphas; it grows until every
    load's residual |b - K x| is below tol |b| at every alpha.
    Returns one list of solutions (one per alpha) per problem.
    """
    alphas = [check_alpha(a) for a in alphas]
    if not alphas or min(alphas) <= 0:
        raise ValueError("krylov_sweep needs alphas > 0 (alpha = 0 is its own regime: use Problem.solve)")
    if len(problems) > 1:
        share_regimes(problems)
    reg = problems[0].regime(alphas[0])
    mech = reg.mechanisms
    b0 = np.concatenate([np.stack([p.bA + p.forces[p.free], p.bB], axis=1)[reg.active] for p in problems], axis=1)
    if mech.count:
        for k, p in enumerate(problems):
            for a in alphas:
                p._check_excitation(mech, b0[:, 2 * k] + a * b0[:, 2 * k + 1])
    bk = b0[reg.kept]
    if len(bk) == 0 or not np.any(bk):  # nothing to solve for
        for p in problems:
            p.krylov_dimension = 0
        return [[p._assemble_solution(reg, a, np.zeros(len(bk))) for a in alphas] for p in problems]
    # M = K(alpha_0): the mechanism search's factorisation when it lies in the range, else the geometric mean
    at = reg.factorised_at
    reg.factorise(at if at is not None and min(alphas) <= at <= max(alphas) else math.sqrt(min(alphas) * max(alphas)))
    A, B = reg.A_kept, reg.B_kept
    cases = [(k, a) for k in range(len(problems)) for a in alphas]
    scale = np.array([a for _, a in cases])
    rhs = np.stack([bk[:, 2 * k] + a * bk[:, 2 * k + 1] for k, a in cases], axis=1)  # one column per case
    norms = np.maximum(np.linalg.norm(rhs, axis=0), 1e-300)
    V = np.zeros((len(bk), 0))
    AV, BV = V.copy(), V.copy()
    block = reg.solve_many(bk)
    while True:
        for _ in range(2):  # block Gram-Schmidt, twice
            block -= V @ (V.T @ block)
        u, sv, _ = np.linalg.svd(block, full_matrices=False)  # orthonormal, dropping dependent directions
        q = u[:, sv > 1e-12 * max(sv.max(initial=0.0), 1e-300)] if sv.size and sv.max() > 0 else u[:, :0]
        V, AV, BV = np.hstack([V, q]), np.hstack([AV, A @ q]), np.hstack([BV, B @ q])
        VA, VB, Vb = V.T @ AV, V.T @ BV, V.T @ rhs
        Y = np.stack([np.linalg.solve(VA + a * VB, Vb[:, c]) for c, a in enumerate(scale)], axis=1)
        residual = rhs - AV @ Y - (BV @ Y) * scale
        worst = float(np.max(np.linalg.norm(residual, axis=0) / norms))
        if worst < tol or q.shape[1] == 0 or V.shape[1] >= max_dim:
            break
        block = reg.solve_many(B @ q)
    if worst >= tol:
        raise RuntimeError(f"the Krylov sweep stalled at a residual {worst:.3g} (dimension {V.shape[1]})")
    for p in problems:
        p.krylov_dimension = V.shape[1]
    X = V @ Y
    return [[p._assemble_solution(reg, a, X[:, k * len(alphas) + m]) for m, a in enumerate(alphas)]
            for k, p in enumerate(problems)]


def uniaxial(atoms, axis="x", rotation="free", element="lone", gaps=(), forces=None, assembly=None, found=None):
    """Uniaxial strain between frictionless walls through the outer centres, lateral walls fixed (Section 2.1).

    The high wall of ``axis`` moves by -1 (a compression delta11 = 1); forces
    come out in units of K_n delta11. ``rotation``: "free", "prohibited" or
    the indices of the spheres whose rotation is prohibited; ``found``: the
    contacts (``packing.atoms_contacts`` for a random specimen).
    """
    axis = check_axis(axis)
    asm = assemble(atoms, element, gaps, found=found) if assembly is None else assembly
    displacement = [0.0, 0.0, 0.0]
    displacement[axis] = -1.0
    b = _boundary.walls(atoms, displacement, rotation)
    return Problem(asm, b.prescribed, axis, forces=forces)


def periodic_uniaxial(atoms, axis="x", rotation="free", found=None, assembly=None):
    """A periodic cell (bulk material) under the mean uniaxial strain eps_axis = -1, others zero."""
    axis = check_axis(axis)
    if not all(atoms.pbc):
        raise ValueError("periodic_uniaxial needs a periodic cell (atoms.pbc all True), e.g. lattice.unit_cell")
    asm = assemble(atoms, found=found) if assembly is None else assembly
    b = _boundary._rotations(_boundary.Boundary(len(atoms)), rotation)
    prescribed = dict(b.prescribed)
    for k in range(3):
        prescribed[k] = 0.0  # sphere 0 holds the rigid translation
    E = np.zeros((3, 3))
    E[axis, axis] = -1.0
    return Problem(asm, prescribed, axis, strain=E)


def octant(atoms, axis="x", rotation="free"):
    """Uniaxial strain of a cube array between walls, solved on one octant: the mid-planes are mirror planes.

    The cube and its load are symmetric under the three reflections through
    the mid-planes once both walls of ``axis`` move inward by 1/2 (the rigid
    translation that turns this into the paper's fixed-low-wall load carries no
    energy). On a mid-plane normal to k a symmetric field has u_k = 0 and
    R theta_j = 0 for j != k (rotation is an axial vector); a contact lying in
    m mid-planes is shared by 2^m octants and weighs 1/2^m. The octant's low
    walls carry a quarter of each wall's force: F = -4 (octant's low-wall force).
    ``rotation``: "free", "prohibited", or indices of the whole array's spheres.
    """
    axis = check_axis(axis)
    grid = lattice.grid_coordinates(atoms)
    mid = grid.max(axis=0)
    if np.any(mid % 2) or np.any(grid.min(axis=0) != 0) or len(set(mid.tolist())) != 1:
        raise ValueError("octant needs a cube array from derivations.lattice.array (mid-planes on the grid)")
    mid = mid // 2
    keep = np.where(np.all(grid <= mid, axis=1))[0]
    sub = atoms[keep]
    sub.info.update(atoms.info)
    g = grid[keep]
    found = _contacts.find_contacts(sub)
    on_mid = (g[found.i] == mid) & (g[found.j] == mid)
    asm = assemble(sub, found=found, weights=0.5 ** on_mid.sum(axis=1))
    prescribed = {}
    for k in range(3):
        for s in np.where(g[:, k] == 0)[0]:
            prescribed[6 * int(s) + k] = 0.5 if k == axis else 0.0
        for s in np.where(g[:, k] == mid[0])[0]:
            prescribed[6 * int(s) + k] = 0.0
            for j in range(3):
                if j != k:
                    prescribed[6 * int(s) + 3 + j] = 0.0
    if isinstance(rotation, str):
        b = _boundary._rotations(_boundary.Boundary(len(sub)), rotation)
    else:
        position = {int(s): t for t, s in enumerate(keep)}
        b = _boundary._rotations(_boundary.Boundary(len(sub)), [position[int(s)] for s in rotation if int(s) in position])
    prescribed.update(b.prescribed)
    problem = Problem(asm, prescribed, axis, walls=g == 0, factor=-4.0, copies=8)
    problem.octant_of = keep
    return problem


def nu_sweep(kind, n, alphas, rotation="free", element="lone"):
    """nu(alpha) of the n x n x n array between walls, strain along x (on one octant when element is 'lone')."""
    if element == "lone":
        return octant(lattice.array(kind, n), "x", rotation).sweep(alphas)
    return uniaxial(lattice.array(kind, n), "x", rotation, element).sweep(alphas)


def zeta_eq4star(nu, alpha, kind):
    """Pointwise zeta from Eqs. (4)* / (6)*: nu = (1 - zeta a) / (c + zeta a), c = 3 (FCC) or 2 (BCC)."""
    c = {"fcc": 3.0, "bcc": 2.0}[kind]
    nu, alpha = np.asarray(nu, float), np.asarray(alpha, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return (1 - c * nu) / (alpha * (1 + nu))


def nu_eq4star(alpha, zeta, kind):
    """Eqs. (4)* and (6)*: nu = (1 - zeta alpha) / (3 + zeta alpha) FCC, (1 - zeta alpha) / (2 + zeta alpha) BCC."""
    c = {"fcc": 3.0, "bcc": 2.0}[kind]
    a = zeta * np.asarray(alpha, float)
    return (1 - a) / (c + a)


def fit_zeta(nu, alpha, kind):
    """Least-squares zeta of Eq. (4)*/(6)* over the given points (exact: 1 - c nu = zeta alpha (1 + nu))."""
    c = {"fcc": 3.0, "bcc": 2.0}[kind]
    nu, alpha = np.asarray(nu, float), np.asarray(alpha, float)
    x, y = alpha * (1 + nu), 1 - c * nu
    return float(x @ y / (x @ x))
