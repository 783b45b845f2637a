"""The one linear contact law and its blocks: D = K_n nn + K_t (I - nn), Delta = u_j - u_i + n x (R theta_i + R theta_j).

Written once for sympy and numpy alike (``n`` a sympy Matrix 3 x 1, or a
numpy array (3,) or (m, 3)): the contact matrix, the force of a contact, the
relative-displacement operator B with rotations, the 12 x 12 contact block
w B^T D B that both backends assemble, and the geometric stiffness of
normal forces (``geometric_blocks``, ``geometric_forces``).

>>> contact_matrix([1.0, 0.0, 0.0], 2.0, 1.0).diagonal().tolist()
[2.0, 1.0, 1.0]
"""
import math
import numbers

import numpy as np

from .. import validate

__all__ = ["check_alpha", "contact_block", "contact_force", "contact_matrix", "cross_matrix", "geometric_blocks",
           "geometric_forces", "relative_displacement_operator"]


def check_alpha(alpha):
    """Return alpha = K_t / K_n as a float if it is finite and >= 0, else raise ValueError.

    >>> check_alpha(0.5)
    0.5
    """
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not math.isfinite(alpha) or alpha < 0:
        raise ValueError(f"alpha = K_t/K_n = {alpha!r} must be a finite number with alpha >= 0")
    return float(alpha)


def contact_matrix(n, K_n, K_t):
    """The 3 x 3 contact stiffness D = K_n n n^T + K_t (I - n n^T) of one contact of unit normal n.

    For numpy normals (m, 3), K_n and K_t may be one value per contact (m,).

    >>> contact_matrix([0.0, 0.0, 1.0], 2.0, 1.0).diagonal().tolist()
    [1.0, 1.0, 2.0]
    """
    if validate.is_symbolic(n):
        import sympy

        for name, K in (("K_n", K_n), ("K_t", K_t)):
            if not validate.is_symbolic(K) or K.is_number:
                validate.real(K, name, low=0, fix="contact stiffnesses are finite and >= 0")
        nn = n * n.T
        return K_n * nn + K_t * (sympy.eye(3) - nn)
    n = _unit_normals(n)
    K = []
    for name, value in (("K_n", K_n), ("K_t", K_t)):
        if np.ndim(value) == 0:
            K.append(validate.real(value, name, low=0, fix="contact stiffnesses are finite and >= 0"))
            continue
        value = validate.finite_array(value, name)
        if value.shape != n.shape[:-1] or np.any(value < 0):
            raise ValueError(f"{name}: one stiffness >= 0 per normal ({n.shape[:-1]}) is needed, got shape {value.shape}")
        K.append(value[..., None, None])
    nn = np.einsum("...i,...j->...ij", n, n)
    return K[0] * nn + K[1] * (np.eye(3) - nn)


def _unit_normals(n):
    n = validate.finite_array(n, "the contact normal n")
    if n.shape[-1:] != (3,):
        raise ValueError(f"contact normals have shape {n.shape}: each normal has 3 components")
    length = np.linalg.norm(n, axis=-1)
    if not np.all(np.abs(length - 1) <= 1e-9):
        bad = np.ravel(length)[int(np.argmax(np.ravel(np.abs(length - 1))))]
        raise ValueError(f"a contact normal has length {bad:.6g}: normals must be unit vectors (divide by the length)")
    return n


def contact_force(n, relative_displacement, K_n, K_t):
    """Force on sphere i of a contact (i, j) of normal n (i to j) from j's displacement relative to i.

    Positive along n for a stretched contact (j moved away from i), so that the
    contact's tension is f . n and the contact stress is sum f (x) l / V.
    For numpy normals (m, 3) the displacements are one 3-vector per normal
    (m, 3), or several, (m, k, 3) (k loads at once: the forces are (m, k, 3)).

    >>> contact_force([1.0, 0.0, 0.0], [0.5, 1.0, 0.0], 2.0, 1.0).tolist()
    [1.0, 1.0, 0.0]
    >>> contact_force([[1.0, 0.0, 0.0]], [[[0.5, 1.0, 0.0], [1.0, 0.0, 0.0]]], 2.0, 1.0).tolist()
    [[[1.0, 1.0, 0.0], [2.0, 0.0, 0.0]]]
    """
    D = contact_matrix(n, K_n, K_t)
    if validate.is_symbolic(D):
        return D * relative_displacement
    delta = validate.finite_array(relative_displacement, "relative_displacement")
    if delta.shape == D.shape[:-1]:
        return np.einsum("...ij,...j->...i", D, delta)
    if D.ndim == 3 and delta.ndim == 3 and delta.shape[0] == D.shape[0] and delta.shape[2] == 3:
        return np.einsum("mij,mkj->mki", D, delta)
    raise ValueError(f"relative_displacement has shape {delta.shape}: one 3-vector per normal, {D.shape[:-1]}, "
                     f"or k of them, ({D.shape[0] if D.ndim == 3 else 1}, k, 3)")


def cross_matrix(n):
    """The matrix [n]x with [n]x v = n x v.

    >>> cross_matrix([0.0, 0.0, 1.0]) @ [1.0, 0.0, 0.0]
    array([0., 1., 0.])
    """
    if validate.is_symbolic(n):
        import sympy

        return sympy.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    n = validate.finite_array(n, "n")
    if n.shape[-1:] != (3,):
        raise ValueError(f"n has shape {n.shape}: a vector (or vectors) of 3 components")
    out = np.zeros(n.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -n[..., 2], n[..., 1]
    out[..., 1, 0], out[..., 1, 2] = n[..., 2], -n[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -n[..., 1], n[..., 0]
    return out


def relative_displacement_operator(n, *, lever=1):
    """The 3 x 12 matrix B of a contact (i, j): Delta = u_j - u_i + lever n x (R theta_i + R theta_j).

    Delta is the displacement of j's contact point relative to i's, on the
    dofs (u_i, R theta_i, u_j, R theta_j). ``lever`` is the distance of the
    contact point from each centre in units of R: 1 for touching spheres
    (and LAMMPS's lever arm for overlapping ones), L/2R for the midpoint of
    a shortened branch (``derivations.precompression``), or a scale of the
    rotation dofs (the exact backend's phi = R theta / s).

    >>> relative_displacement_operator([1.0, 0.0, 0.0]).shape
    (3, 12)
    """
    if validate.is_symbolic(n):
        import sympy

        I, X = sympy.eye(3), lever * cross_matrix(n)
        return sympy.Matrix.hstack(-I, X, I, X)
    n = _unit_normals(n)
    lever = validate.finite_array(lever, "lever")
    if not np.all(lever > 0):
        raise ValueError(f"lever = {float(np.min(lever))!r}: the contact point's distance from the centres (in R) must be > 0")
    I = np.broadcast_to(np.eye(3), n.shape[:-1] + (3, 3))
    X = lever[..., None, None] * cross_matrix(n)
    return np.concatenate([-I, X, I, X], axis=-1)


def contact_block(n, K_n, K_t, *, weight=1, lever=1):
    """The 12 x 12 stiffness w B^T D B of one contact, on the dofs (u_i, R theta_i, u_j, R theta_j).

    >>> import numpy as np
    >>> K = contact_block([1.0, 0.0, 0.0], 1.0, 0.5)
    >>> bool(np.allclose(K, K.T)), bool(np.all(np.linalg.eigvalsh(K) > -1e-12))
    (True, True)
    """
    B = relative_displacement_operator(n, lever=lever)
    D = contact_matrix(n, K_n, K_t)
    if validate.is_symbolic(B):
        return weight * B.T * D * B
    weight = validate.finite_array(weight, "weight")
    if not np.all(weight > 0):
        raise ValueError(f"weight = {float(np.min(weight))!r}: a contact's weight must be > 0")
    return weight[..., None, None] * np.einsum("...ki,...kl,...lj->...ij", B, D, B)


def geometric_blocks(normals, force_over_length):
    """The geometric stiffness of normal forces N along branches of length L: -(N/L)(I - n n^T) on the relative translation.

    One 12 x 12 block per contact on (u_i, R theta_i, u_j, R theta_j): a
    compressive force N (positive) along a branch that turns by w_perp / L
    under a transverse relative translation w changes by -(N / L)(I - n n^T) w
    (the truss geometric stiffness, e.g. Bathe, *Finite Element Procedures*),
    which is the second-order term of U(|l + w|) for a central potential with
    U'(L) = -N. The rotations do not enter: the normal force acts through the
    centres, and the branch turns with the centres only.

    >>> float(geometric_blocks(np.array([[1.0, 0.0, 0.0]]), 0.5)[0, 1, 1])  # u_iy against u_iy
    -0.5
    """
    n = _unit_normals(validate.finite_array(normals, "normals", shape=(None, 3)))
    g = validate.finite_array(force_over_length, "force_over_length")
    T = np.eye(3) - np.einsum("ci,cj->cij", n, n)
    Bu = np.concatenate([-np.eye(3), np.zeros((3, 3)), np.eye(3), np.zeros((3, 3))], axis=1)
    return -np.asarray(g, float)[..., None, None] * np.einsum("ki,ckl,lj->cij", Bu, T, Bu)


def geometric_forces(normals, translation, force_over_length):
    """(m, 3) the geometric part of each contact's force on sphere i: -(N/L)(I - n n^T) w (``geometric_blocks``).

    >>> geometric_forces(np.array([[1.0, 0.0, 0.0]]), np.array([[1.0, 2.0, 0.0]]), np.array([0.5])) + 0.0  # no -0.0
    array([[ 0., -1.,  0.]])
    """
    n = _unit_normals(normals)
    w = validate.finite_array(translation, "translation")
    g = validate.finite_array(force_over_length, "force_over_length")
    return -g[:, None] * (w - n * np.einsum("mi,mi->m", w, n)[:, None])
