"""A lone cell pre-compressed to an initial overlap, linearised about the pre-stressed state (Section 2.2).

Pre-compression to an initial overlap delta0 puts every sphere centre of the
cell at distance L = 2R - delta0 from its neighbours (the lattice scaled by
L / 2R) and gives every contact the normal force N0 = K_n delta0.  An
increment of the wall displacements then meets, besides the contact springs,
the geometric stiffness of that preload: the force N0 acts along a branch
that rotates, so a transverse relative displacement w of the two centres
turns it by w / L and changes the force by -(N0 / L) (I - n n^T) w
(e.g. Bathe, *Finite Element Procedures*, the truss geometric stiffness).
The frictionless walls keep their orientation, so their reactions stay
normal and add no geometric term.  The contact point sits at the middle of
the branch (lever arm L / 2 from each centre), which is the frame-indifferent
choice: a rigid rotation of two touching spheres strains no spring.
"""
import math
import numbers

import warnings

import numpy as np
import scipy.sparse
import scipy.sparse.linalg

from . import boundary, contacts, lattice, stiffness


#: Lever arm of the contact point: the middle of the branch, L/2 (frame-indifferent), or the radius R
#: (as in LAMMPS's gran/hooke/history, whose tangential velocity and torque use the radius).
LEVERS = ("midpoint", "radius")


def check_overlap(overlap, R=1.0):
    """Return the initial overlap delta0 if 0 <= delta0 < 2R (a finite number), else raise ValueError."""
    if isinstance(overlap, bool) or not isinstance(overlap, numbers.Real) or not math.isfinite(overlap) \
            or not 0 <= overlap < 2 * R:
        raise ValueError(f"initial overlap delta0 = {overlap!r} must be a finite number with 0 <= delta0 < 2R = {2 * R}")
    return float(overlap)


def check_alpha(alpha):
    """Return alpha = K_t / K_n if it is a finite number >= 0, else raise ValueError."""
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not math.isfinite(alpha) or alpha < 0:
        raise ValueError(f"alpha = K_t/K_n = {alpha!r} must be a finite number with alpha >= 0")
    return float(alpha)


def prestressed_stiffness(atoms, overlap, K_n=1.0, K_t=1.0, lever="midpoint"):
    """Tangent stiffness (6N x 6N, dofs u and R theta) of the cell with centre distances 2R - delta0 (Section 2.2).

    Returns (K, positions): the contact blocks of stiffness.contact_block with the
    lever arm L/2 instead of R, plus the geometric stiffness -(N0/L)(I - n n^T)
    on the relative translation of the centres.
    """
    R = float(atoms.info["R"])
    overlap = check_overlap(overlap, R)
    found = contacts.find_contacts(atoms)
    L = 2 * R - overlap
    n = found.normals
    N0 = K_n * overlap
    if lever not in LEVERS:
        raise ValueError(f"lever = {lever!r}: allowed are {', '.join(map(repr, LEVERS))}")
    # Delta = u_j - u_i + (r/R) n x (R theta_i + R theta_j), r the lever arm of the contact point
    lever = (L / 2) / R if lever == "midpoint" else 1.0
    B = stiffness.relative_displacement_operator(n)
    B[:, :, 3:6] *= lever
    B[:, :, 9:12] *= lever
    D = stiffness.contact_matrix(n, K_n, K_t)
    blocks = np.einsum("cki,ckl,clj->cij", B, D, B)
    T = np.eye(3) - np.einsum("ci,cj->cij", n, n)
    G = np.zeros_like(blocks)
    Bu = np.concatenate([-np.eye(3), np.zeros((3, 3)), np.eye(3), np.zeros((3, 3))], axis=1)
    G[:] = -(N0 / L) * np.einsum("ki,ckl,lj->cij", Bu, T, Bu)
    K = np.zeros((6 * len(atoms), 6 * len(atoms)))
    for c, (i, j) in enumerate(zip(found.i, found.j)):
        dofs = np.r_[6 * i:6 * i + 6, 6 * j:6 * j + 6]
        K[np.ix_(dofs, dofs)] += blocks[c] + G[c]
    positions = atoms.positions * (L / (2 * R))
    return K, positions


def uniaxial_response(kind, overlap, alpha, rotation="free", R=1.0, axis=0, lever="midpoint", n=1):
    """Wall-force increments and preload of the pre-compressed cell (or n x n x n array) under uniaxial strain.

    Returns a dict with dF (the increments of the wall forces on the three high
    faces per unit wall displacement, compressive negative), F0 (the preload
    wall forces) and the cell edge a0 = (L/2R) a of the pre-compressed cell.
    """
    alpha = check_alpha(alpha)
    if axis not in (0, 1, 2):
        raise ValueError(f"strain axis = {axis!r}: allowed are 0 (x), 1 (y), 2 (z)")
    atoms = lattice.array(kind, n, R)
    overlap = check_overlap(overlap, R)
    K, _ = prestressed_stiffness(atoms, overlap, 1.0, alpha, lever)
    displacement = [0.0, 0.0, 0.0]
    displacement[axis] = -1.0
    bc = boundary.walls(atoms, displacement, rotation)
    P = sorted(bc.prescribed)
    F = bc.free
    qP = np.array([float(bc.prescribed[d]) for d in P])
    Kff = K[np.ix_(F, F)]
    rhs = -K[np.ix_(F, P)] @ qP
    qF = _solve(Kff, rhs)
    if not np.allclose(Kff @ qF, rhs, atol=1e-10 * max(1.0, np.abs(rhs).max())):
        raise ValueError("the pre-stressed cell has no equilibrium for this load: the load drives a mechanism")
    q = np.zeros(6 * len(atoms))
    q[F], q[P] = qF, qP
    r = K @ q
    masks = lattice.face_masks(atoms)
    dF = np.array([sum(r[6 * s + k] for s in range(len(atoms)) if masks[s, k, 1]) for k in range(3)])
    # preload: every contact pushes with N0 = K_n delta0; the high wall of axis k balances sum N0 n_k over its spheres
    found = contacts.find_contacts(atoms)
    normals = found.normals
    F0 = np.zeros(3)
    for c, (i, j) in enumerate(zip(found.i, found.j)):
        for s, sign in ((i, -1.0), (j, 1.0)):  # force of the contact on s: -N0 n on i, +N0 n on j
            for k in range(3):
                if masks[s, k, 1]:
                    F0[k] -= sign * overlap * normals[c, k]  # the wall's reaction balances it
    a0 = n * lattice.lattice_constant(kind, R) * (2 * R - overlap) / (2 * R)
    return {"dF": dF, "F0": F0, "a0": a0}


#: The largest system whose zero-energy modes ``_solve`` looks for (densely) when the stiffness is singular.
MODE_SEARCH_LIMIT = 3000


def _solve(A, b):
    """Solve A x = b: sparse LU when A is regular; with zero-energy modes, the solution orthogonal to them
    if the load excites none, else a ValueError."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            x = scipy.sparse.linalg.splu(scipy.sparse.csc_matrix(A)).solve(b)
        if np.all(np.isfinite(x)) and np.allclose(A @ x, b, atol=1e-12 * max(1.0, np.abs(b).max())) \
                and np.abs(x).max() < 1e6 * max(1.0, np.abs(b).max()):
            return x
    except (RuntimeError, scipy.sparse.linalg.MatrixRankWarning, RuntimeWarning):
        pass
    # singular: zero-energy modes. The least-norm solution is the equilibrium orthogonal to them, and it
    # exists only if the load does not excite one; otherwise there is no equilibrium and that is an error.
    dense = A.toarray() if scipy.sparse.issparse(A) else np.asarray(A, float)
    if dense.shape[0] > MODE_SEARCH_LIMIT:
        raise ValueError(f"the pre-stressed stiffness ({dense.shape[0]} free dofs) is singular; the mode search is "
                         f"dense and limited to {MODE_SEARCH_LIMIT} dofs")
    values, vectors = np.linalg.eigh(0.5 * (dense + dense.T))
    modes = vectors[:, np.abs(values) < 1e-9 * max(1.0, np.abs(values).max())]
    excitation = np.abs(modes.T @ b).max() if modes.shape[1] else 0.0
    if excitation > 1e-9 * max(1.0, np.abs(b).max()):
        raise ValueError(f"the load excites a zero-energy mode of the pre-stressed system ({modes.shape[1]} modes): "
                         f"no equilibrium exists (load component {excitation:.3g} along a mode)")
    return np.linalg.lstsq(A, b, rcond=None)[0]


def tangent_eigenvalues(kind, overlap, alpha, rotation="free", R=1.0, n=1):
    """Eigenvalues of the tangent stiffness on the free dofs of the walled cell: a negative one would be a buckling mode."""
    atoms = lattice.array(kind, n, R)
    K, _ = prestressed_stiffness(atoms, check_overlap(overlap, R), 1.0, check_alpha(alpha))
    free = boundary.walls(atoms, [0, 0, 0], rotation).free
    return np.linalg.eigvalsh(K[np.ix_(free, free)])


def poisson_ratio(kind, overlap, alpha, rotation="free", R=1.0, stress="force", lever="midpoint", n=1):
    """nu = d sigma_22 / (d sigma_11 + d sigma_22) of the pre-compressed cell or array (Part I Eq. 44).

    ``stress`` = "force": increments of the wall forces (the face areas taken as
    fixed); "cauchy": increments of wall force over the current face area, so
    the lateral stress increment includes the preload acting on a face that
    shrinks with the axial strain.
    """
    if stress not in ("force", "cauchy"):
        raise ValueError(f"stress = {stress!r}: allowed are 'force' and 'cauchy'")
    out = uniaxial_response(kind, overlap, alpha, rotation, R, lever=lever, n=n)
    dF, F0, a0 = out["dF"], out["F0"], out["a0"]
    if stress == "force":
        d11, d22 = dF[0] / a0**2, dF[1] / a0**2
    else:
        # sigma_11 = F1 / a0^2 (area unchanged); sigma_22 = F2 / (a0 (a0 - d)), differentiated in the compression d at d = 0
        d11 = dF[0] / a0**2
        d22 = dF[1] / a0**2 + F0[1] / a0**3
    return d22 / (d11 + d22)
