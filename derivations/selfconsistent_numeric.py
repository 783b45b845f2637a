"""An independent numerical self-consistent scheme for randomly oriented cubic grains (cross-check of Section 3).

Nothing here uses the closed forms of ``homogenize`` or the projectors of
``tensors``: the grain stiffness is the full 3 x 3 x 3 x 3 array C_ijkl built
from its definition, the grain orientations are averaged by a product
quadrature over the rotation group (Euler angles), the polarization tensor of
a sphere is integrated numerically over the unit sphere from the acoustic
tensor of the current matrix, and the matrix stiffness is updated by the
fixed point C0 <- <C : A> : <A>^-1, A = [I + P(C0) : (C - C0)]^-1, until it
stops changing (Hershey 1954, Kroner 1958).  Plain numpy, floats.

Arguments are checked with ``validate``; the iteration refuses a grain that is not
positive definite and raises (never returns) when it does not converge or leaves the
stable matrices (non-finite, or kappa0, G0 not positive).
"""
import numpy as np

from . import validate

__all__ = ["MAX_POINTS", "PAIRS", "WEIGHTS", "cubic_tensor", "isotropic_tensor", "mandel", "bulk_and_shear", "rotation_quadrature",
           "rotated", "sphere_quadrature", "polarization", "self_consistent_iteration"]

DELTA = np.eye(3)
#: Index pairs of the Mandel components, in order 11, 22, 33, 23, 13, 12.
PAIRS = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))
WEIGHTS = np.array([1.0, 1.0, 1.0, np.sqrt(2), np.sqrt(2), np.sqrt(2)])
#: The largest quadrature (rotations or sphere points) built: 10^6 points, some 100 MB of float arrays.
MAX_POINTS = 10**6


def cubic_tensor(C1, C2, C3):
    """C_ijkl = C2 d_ij d_kl + C3 (d_ik d_jl + d_il d_jk) + (C1 - C2 - 2 C3) sum_m d_im d_jm d_km d_lm.

    >>> T = cubic_tensor(3, 1, 2)
    >>> T.shape, float(T[0, 0, 0, 0]), float(T[0, 0, 1, 1]), float(T[0, 1, 0, 1])
    ((3, 3, 3, 3), 3.0, 1.0, 2.0)
    """
    C1, C2, C3 = (validate.real(c, name) for c, name in ((C1, "C1"), (C2, "C2"), (C3, "C3")))
    d = DELTA
    T = C2 * np.einsum("ij,kl->ijkl", d, d) + C3 * (np.einsum("ik,jl->ijkl", d, d) + np.einsum("il,jk->ijkl", d, d))
    for m in range(3):
        T[m, m, m, m] += C1 - C2 - 2 * C3
    return T


def isotropic_tensor(kappa, G):
    """C_ijkl = (kappa - 2G/3) d_ij d_kl + G (d_ik d_jl + d_il d_jk).

    >>> [round(float(x), 6) for x in bulk_and_shear(isotropic_tensor(2.0, 1.0))]
    [2.0, 1.0]
    """
    kappa, G = validate.real(kappa, "kappa"), validate.real(G, "G")
    d = DELTA
    return (kappa - 2 * G / 3) * np.einsum("ij,kl->ijkl", d, d) + G * (
        np.einsum("ik,jl->ijkl", d, d) + np.einsum("il,jk->ijkl", d, d))


def mandel(T):
    """The 6 x 6 Mandel matrix of an array T[..., i, j, k, l] with the minor symmetries.

    >>> [round(float(x), 6) for x in mandel(cubic_tensor(3, 1, 2)).diagonal()]  # C1 three times, then 2 C3
    [3.0, 3.0, 3.0, 4.0, 4.0, 4.0]
    """
    T = validate.finite_array(T, "T")
    if T.ndim < 4 or T.shape[-4:] != (3, 3, 3, 3):
        raise ValueError(f"T has shape {T.shape}; it must end in (3, 3, 3, 3), a stack of fourth-order tensors")
    rows = [[T[..., i, j, k, l] for (k, l) in PAIRS] for (i, j) in PAIRS]
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1)) * np.outer(WEIGHTS, WEIGHTS)


def bulk_and_shear(T):
    """(kappa, G) of the isotropic part of a stiffness array: kappa = C_iijj/9, G = (C_ijij - C_iijj/3)/10.

    >>> [round(float(x), 6) for x in bulk_and_shear(cubic_tensor(3, 1, 2))]  # the Voigt average
    [1.666667, 1.6]
    """
    T = validate.finite_array(T, "T", shape=(3, 3, 3, 3))
    iijj = np.einsum("iijj->", T)
    ijij = np.einsum("ijij->", T)
    return iijj / 9, (ijij - iijj / 3) / 10


def rotation_quadrature(*, n_angle=8, n_beta=6):
    """Rotation matrices and weights (sum 1) of a Euler-angle product rule, exact for tensors up to order 2 n_beta - 1.

    >>> rotations, weights = rotation_quadrature()
    >>> rotations.shape, round(float(weights.sum()), 12)
    ((384, 3, 3), 1.0)
    """
    n_angle = validate.integer(n_angle, "n_angle", low=1)
    n_beta = validate.integer(n_beta, "n_beta", low=1)
    if not n_angle**2 * n_beta <= MAX_POINTS:
        raise ValueError(f"n_angle = {n_angle}, n_beta = {n_beta} make n_angle^2 n_beta = {n_angle**2 * n_beta} rotations; "
                         f"at most MAX_POINTS = {MAX_POINTS} are built (the default 8, 6 is exact to order 11)")
    angles = 2 * np.pi * np.arange(n_angle) / n_angle
    x, w = np.polynomial.legendre.leggauss(n_beta)
    rotations, weights = [], []
    for a in angles:
        for cb, wb in zip(x, w):
            b = np.arccos(cb)
            for c in angles:
                rotations.append(_rz(a) @ _ry(b) @ _rz(c))
                weights.append(wb / 2 / n_angle**2)
    return np.array(rotations), np.array(weights)


def _rz(t):
    return np.array([[np.cos(t), -np.sin(t), 0.0], [np.sin(t), np.cos(t), 0.0], [0.0, 0.0, 1.0]])


def _ry(t):
    return np.array([[np.cos(t), 0.0, np.sin(t)], [0.0, 1.0, 0.0], [-np.sin(t), 0.0, np.cos(t)]])


def rotated(T, rotations):
    """The tensors Q_ai Q_bj Q_ck Q_dl T_ijkl for a stack of rotations Q.

    >>> rotated(cubic_tensor(3, 1, 2), rotation_quadrature(n_angle=2, n_beta=1)[0]).shape
    (4, 3, 3, 3, 3)
    """
    T = validate.finite_array(T, "T", shape=(3, 3, 3, 3))
    rotations = validate.finite_array(rotations, "rotations", shape=(None, 3, 3))
    defect = np.abs(np.einsum("rki,rkj->rij", rotations, rotations) - np.eye(3)).max(initial=0.0)
    if not defect <= 1e-9:
        raise ValueError(f"rotations must be orthogonal matrices: max |Q^T Q - I| = {defect:.3g} "
                         "(use rotation_quadrature())")
    return np.einsum("rai,rbj,rck,rdl,ijkl->rabcd", rotations, rotations, rotations, rotations, T, optimize=True)


def sphere_quadrature(*, n_theta=8, n_phi=16):
    """Unit vectors and weights (sum 1) of a Gauss-Legendre x trapezoid rule on the unit sphere.

    >>> points, weights = sphere_quadrature()
    >>> points.shape, round(float(weights.sum()), 12)
    ((128, 3), 1.0)
    """
    n_theta = validate.integer(n_theta, "n_theta", low=1)
    n_phi = validate.integer(n_phi, "n_phi", low=1)
    if not n_theta * n_phi <= MAX_POINTS:
        raise ValueError(f"n_theta = {n_theta}, n_phi = {n_phi} make {n_theta * n_phi} points; at most "
                         f"MAX_POINTS = {MAX_POINTS} are built (the default 8, 16 is plenty for the polarization)")
    x, w = np.polynomial.legendre.leggauss(n_theta)
    phi = 2 * np.pi * np.arange(n_phi) / n_phi
    s = np.sqrt(1 - x**2)
    points = np.array([[si * np.cos(p), si * np.sin(p), xi] for xi, si in zip(x, s) for p in phi])
    weights = np.array([wi / 2 / n_phi for wi in w for _ in phi])
    return points, weights


def polarization(C0, points, weights):
    """P_ijkl = <sym(xi_j xi_l N_ik)>, N the inverse of the acoustic tensor xi_j C0_ijkl xi_l, by quadrature.

    >>> P = mandel(polarization(isotropic_tensor(1.0, 1.0), *sphere_quadrature()))
    >>> round(float(P[3, 3]), 6)  # 3 (kappa + 2G) / (5 G (3 kappa + 4G)) = 9/35
    0.257143

    The acoustic tensor must be positive definite at every point (C0 strongly elliptic):

    >>> polarization(isotropic_tensor(1.0, -1.0), *sphere_quadrature())  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: C0 is not strongly elliptic: its acoustic tensor at the direction [...] has the eigenvalue -1 <= 0, so the polarization of a sphere in it does not exist (a stable matrix has G0 > 0 and kappa0 + 4 G0/3 > 0)
    """
    C0 = validate.finite_array(C0, "C0", shape=(3, 3, 3, 3))
    points = validate.finite_array(points, "points", shape=(None, 3))
    weights = validate.finite_array(weights, "weights", shape=(len(points),))
    if not len(points):
        raise ValueError("points is empty: give a quadrature of the unit sphere (sphere_quadrature())")
    length = np.abs(np.linalg.norm(points, axis=1) - 1).max()
    if not length <= 1e-9:
        raise ValueError(f"points must be unit vectors: max ||n| - 1| = {length:.3g} (use sphere_quadrature())")
    return _polarization(C0, points, weights)


def _polarization(C0, points, weights):
    acoustic = np.einsum("pj,ijkl,pl->pik", points, C0, points)
    lowest = np.linalg.eigvalsh((acoustic + acoustic.transpose(0, 2, 1)) / 2)[:, 0]
    worst = int(np.argmin(lowest))
    if not lowest[worst] > 0:
        direction = ", ".join(f"{x:.3g}" for x in points[worst] + 0.0)
        raise ValueError(f"C0 is not strongly elliptic: its acoustic tensor at the direction [{direction}] has the "
                         f"eigenvalue {lowest[worst]:.3g} <= 0, so the polarization of a sphere in it does not exist "
                         "(a stable matrix has G0 > 0 and kappa0 + 4 G0/3 > 0)")
    N = np.linalg.inv(acoustic)
    P = np.einsum("p,pj,pl,pik->ijkl", weights, points, points, N)
    return (P + P.transpose(1, 0, 2, 3) + P.transpose(0, 1, 3, 2) + P.transpose(1, 0, 3, 2)) / 4


def self_consistent_iteration(C1, C2, C3, *, tol=1e-14, max_iterations=2000):
    """(kappa, G, iterations) of the self-consistent isotropic matrix, by the fixed point on C0.

    >>> kappa, G, _ = self_consistent_iteration(3.0, 1.0, 2.0)
    >>> round(float(kappa), 6), round(float(G), 6)  # between Reuss 10/7 and Voigt 8/5
    (1.666667, 1.516049)

    The grain must be positive definite (eigenvalues C1 + 2 C2, C1 - C2, 2 C3 all > 0): at
    a zero shear eigenvalue G tends to 0 too slowly for a fixed point, and a negative one
    describes no stable crystal.

    >>> self_consistent_iteration(-1.0, 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: the cubic grain C1 = -1.0, C2 = 0.0, C3 = 1.0 is not positive definite: C1 + 2 C2 = -1 must be > 0 (the self-consistent scheme needs a stable grain; at alpha* = 0 use homogenize.self_consistent_nu, the root of Hershey's cubic)
    """
    C1, C2, C3 = (validate.real(c, name) for c, name in ((C1, "C1"), (C2, "C2"), (C3, "C3")))
    for name, value in (("C1 + 2 C2", C1 + 2 * C2), ("C1 - C2", C1 - C2), ("C3", C3)):
        if not value > 0:
            raise ValueError(f"the cubic grain C1 = {C1!r}, C2 = {C2!r}, C3 = {C3!r} is not positive definite: "
                             f"{name} = {value:g} must be > 0 (the self-consistent scheme needs a stable grain; at "
                             "alpha* = 0 use homogenize.self_consistent_nu, the root of Hershey's cubic)")
    tol = validate.real(tol, "tol", low=0, high=1, low_open=True, high_open=True, fix="a relative tolerance, e.g. 1e-14")
    max_iterations = validate.integer(max_iterations, "max_iterations", low=1, high=10**6)
    rotations, w = rotation_quadrature()
    points, pw = sphere_quadrature()
    grains = rotated(cubic_tensor(C1, C2, C3), rotations)
    grains_m = mandel(grains)
    kappa, G = bulk_and_shear(np.einsum("r,rijkl->ijkl", w, grains))  # start from the Voigt average
    for iteration in range(1, max_iterations + 1):
        C0 = isotropic_tensor(kappa, G)
        P = mandel(_polarization(C0, points, pw))
        A = np.linalg.inv(np.eye(6) + P @ (grains_m - mandel(C0)))
        CA = np.einsum("r,rij->ij", w, grains_m @ A)
        new = CA @ np.linalg.inv(np.einsum("r,rij->ij", w, A))
        kappa_new, G_new = _bulk_and_shear_of_mandel(new)
        if not (kappa_new > 0 and G_new > 0 and np.isfinite(kappa_new) and np.isfinite(G_new)):
            raise ValueError(f"the self-consistent iteration left the stable matrices at step {iteration}: "
                             f"kappa0 = {kappa_new}, G0 = {G_new}")
        if abs(G_new - G) <= tol * abs(G_new) and abs(kappa_new - kappa) <= tol * abs(kappa_new):
            return kappa_new, G_new, iteration
        kappa, G = kappa_new, G_new
    raise ValueError(f"the self-consistent iteration did not converge in max_iterations = {max_iterations} steps to the "
                     f"relative tolerance tol = {tol:g} (G0 = {G}): raise max_iterations or tol")


def _bulk_and_shear_of_mandel(M):
    """(kappa, G) of the isotropic part of a 6 x 6 Mandel stiffness, from its normal block and shear diagonal."""
    normal, shear = M[:3, :3], np.diag(M)[3:]
    iijj = normal.sum()
    ijij = np.trace(normal) + shear.sum()
    return iijj / 9, (ijij - iijj / 3) / 10
