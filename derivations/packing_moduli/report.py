"""What a packing's stiffness means in the paper's terms: isotropic projection, anisotropy, the xi of Eqs. (10)-(16).

- ``isotropic_projection``: the isotropic tensor nearest to C (the orientation
  average, ``tensors.isotropic_part``): kappa, G and nu = (3 kappa - 2 G) / (2 (3 kappa + G));
- ``universal_anisotropy``: Ranganathan and Ostoja-Starzewski's index
  A^U = 5 G_V / G_R + kappa_V / kappa_R - 6 (zero exactly when C is isotropic),
  and ``isotropy_distance``, |C - C_iso| / |C| in the tensor norm;
- ``xi_for_nu``: for each of Eqs. (10)-(16), the xi = alpha* / alpha at which
  that scheme gives the packing's nu (``homogenize.alpha_star_for``);
  ``xi_for_shear``: the same read off G / kappa_affine instead (the scheme's
  kappa is Eq. 9's, the affine one, which rotations leave alone);
- ``equivalent_alpha``: the alpha at which the packing with rotation
  prohibited gives what it gives with rotation free: Section 2's own
  definition of xi, K_t -> xi K_t (the cells' 11/15, 4/5, 0 of the ledger).

>>> import numpy as np
>>> C = np.diag([3.0, 3.0, 3.0, 1.0, 1.0, 1.0])  # C11 = 3, C44 = 1
>>> C[:3, :3] += np.ones((3, 3)) - np.eye(3)  # C12 = 1: isotropic, since C44 = (C11 - C12) / 2
>>> [round(v, 12) for v in isotropic_projection(C)], round(universal_anisotropy(C), 12)
([1.666666666667, 1.0, 0.25], 0.0)
"""
import math
from functools import lru_cache

import numpy as np

from .. import validate
from ..homogenize.closed_forms import EQUATIONS, alpha_star_for

__all__ = ["check_voigt", "equivalent_alpha", "isotropic_projection", "isotropy_distance", "reuss_projection",
           "to_mandel", "universal_anisotropy", "xi_for_nu", "xi_for_shear"]

_W = np.array([1.0, 1.0, 1.0, math.sqrt(2), math.sqrt(2), math.sqrt(2)])


def check_voigt(C, *, name="C"):
    """C as a finite 6 x 6 float array (a stiffness in Voigt notation), else ValueError.

    >>> check_voigt(np.eye(6)).shape
    (6, 6)
    """
    return validate.finite_array(C, name, shape=(6, 6), fix="a 6 x 6 stiffness in Voigt notation is needed")


def to_mandel(C):
    """The Mandel matrix W C W, W = diag(1, 1, 1, sqrt 2, sqrt 2, sqrt 2), of a Voigt stiffness (engineering shear).

    >>> round(float(to_mandel(np.eye(6))[3, 3]), 12)
    2.0
    """
    C = check_voigt(C)
    return _W[:, None] * C * _W[None, :]


@lru_cache(maxsize=None)
def _projectors():
    """J and K = I - J, the hydrostatic and deviatoric projectors in Mandel form (``tensors.hydrostatic_projector``
    and ``tensors.deviatoric_projector`` in floats, without sympy; the tests compare them)."""
    m = np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])
    J = np.outer(m, m) / 3
    return J, np.eye(6) - J


def _isotropic_part(M):
    """(a, b) of the orientation average a J + b K of the Mandel matrix M (``tensors.isotropic_part``, in floats)."""
    J, K = _projectors()
    return float((J * M).sum()), float((K * M).sum()) / 5


def isotropic_projection(C):
    """(kappa, G, nu) of the isotropic tensor nearest to the Voigt stiffness C (its orientation average).

    >>> [round(v, 12) for v in isotropic_projection(np.diag([1.0, 1, 1, 0.25, 0.25, 0.25]))]  # C11 = 1, C44 = 1/4
    [0.333333333333, 0.35, 0.111111111111]
    """
    a, b = _isotropic_part(to_mandel(C))
    kappa, G = a / 3, b / 2
    if not kappa > 0:
        raise ValueError(f"the isotropic part of C has bulk modulus {kappa:.3g}: C is not a stable stiffness (kappa > 0)")
    return kappa, G, (3 * kappa - 2 * G) / (2 * (3 * kappa + G)) + 0.0  # + 0.0: no -0.0


def reuss_projection(C):
    """(kappa_R, G_R): the moduli of the orientation average of the compliance C^-1 (ValueError if C is singular).

    >>> [round(v, 12) for v in reuss_projection(np.diag([1.0, 1, 1, 0.5, 0.5, 0.5]))]
    [0.333333333333, 0.5]
    """
    M = to_mandel(C)
    w = np.linalg.eigvalsh((M + M.T) / 2)
    if not w[0] > 1e-12 * max(abs(w[-1]), 1e-300):
        raise ValueError(f"the stiffness has an eigenvalue {w[0]:.3g} (largest {w[-1]:.3g}): it is singular or not "
                         "positive definite, so its compliance and Reuss moduli do not exist")
    a, b = _isotropic_part(np.linalg.inv(M))
    return 1 / (3 * a), 1 / (2 * b)


def universal_anisotropy(C):
    """A^U = 5 G_V / G_R + kappa_V / kappa_R - 6 >= 0, zero only for an isotropic C (ValueError if C is singular).

    >>> round(universal_anisotropy(np.diag([1.0, 1, 1, 1, 1, 1])), 6)  # C11 = C44 = 1, C12 = 0: cubic, not isotropic
    0.6
    """
    kappa_V, G_V, _ = isotropic_projection(C)
    kappa_R, G_R = reuss_projection(C)
    return 5 * G_V / G_R + kappa_V / kappa_R - 6


def isotropy_distance(C):
    """|C - C_iso| / |C| in the tensor (Mandel Frobenius) norm: 0 for an isotropic C.

    >>> round(isotropy_distance(np.diag([1.0, 1, 1, 0.5, 0.5, 0.5])), 12)
    0.0
    """
    M = to_mandel(C)
    a, b = _isotropic_part(M)
    J, K = _projectors()
    norm = float(np.linalg.norm(M))
    if not norm > 0:
        raise ValueError("C is zero: no distance from isotropy is defined")
    return float(np.linalg.norm(M - a * J - b * K)) / norm


def _alpha(alpha):
    return validate.real(alpha, "alpha", low=0, low_open=True, fix="xi = alpha* / alpha needs alpha = K_t/K_n > 0")


def xi_for_nu(nu, alpha):
    """{equation: xi or None}: the xi at which each of Eqs. (10)-(16) gives Poisson's ratio nu at this alpha.

    None where nu lies outside the scheme's range (then no xi >= 0 does it); a
    nu that is not a finite number is a ValueError, not None.

    >>> xi = xi_for_nu(0.0, 1.0)  # nu = 0 at alpha = 1: every scheme's xi = 1 (Part I: nu = 0 at K_t = K_n)
    >>> sorted({round(v, 9) for v in xi.values()})
    [1.0]
    """
    alpha = _alpha(alpha)
    nu = validate.real(nu, "nu", fix="the packing's Poisson's ratio")
    out = {}
    for equation, (kind, scheme) in EQUATIONS.items():
        try:
            out[equation] = alpha_star_for(kind, scheme, nu) / alpha
        except ValueError:
            out[equation] = None
    return out


def xi_for_shear(G, kappa_affine, alpha):
    """{equation: xi or None}: xi read off G / kappa with the scheme's kappa = the affine one (Eq. 9).

    The schemes share Eq. (9)'s kappa, unaffected by xi; so G / kappa_affine
    is the scheme's G / kappa, whose nu is (3 - 2 g) / (2 (3 + g)), g = G / kappa.

    >>> sorted({round(v, 9) for v in xi_for_shear(1.5, 1.0, 1.0).values()})  # G = 3 kappa / 2: nu = 0, so xi = 1
    [1.0]
    """
    G = validate.real(G, "G", low=0, fix="a stable solid has G >= 0")
    kappa_affine = validate.real(kappa_affine, "kappa_affine", low=0, low_open=True)
    g = G / kappa_affine
    return xi_for_nu((3 - 2 * g) / (2 * (3 + g)), alpha)


def equivalent_alpha(curve, target, *, low=0.0, high=10.0, tol=1e-12):
    """The alpha* in [low, high] with curve(alpha*) = target, for a monotone curve (brentq, to ``tol``), or None if out of range.

    With ``curve`` the rotation-prohibited packing's nu (or G) as a function
    of alpha and ``target`` the rotation-free value at alpha, xi = alpha* / alpha
    (Section 2: K_t -> xi K_t). ``low`` > 0 where the curve is not defined
    below it (a pre-stressed packing that is unstable at small alpha).

    >>> round(equivalent_alpha(lambda a: (1 - a) / (2 + a), 0.25), 12)  # BCC Eq. (6): nu = 1/4 at alpha* = 2/5
    0.4
    """
    low = validate.real(low, "low", low=0)
    high = validate.real(high, "high", low=low, low_open=True, fix=f"the search needs low = {low!r} < high")
    target = validate.real(target, "target")
    low_value, high_value = float(curve(low)), float(curve(high))
    if not (math.isfinite(low_value) and math.isfinite(high_value)):
        raise ValueError(f"the curve is not finite at the ends of the search: {low_value!r} at {low!r}, "
                         f"{high_value!r} at {high!r}")
    if not (min(low_value, high_value) - tol <= target <= max(low_value, high_value) + tol):
        return None
    if abs(low_value - target) <= tol:
        return low
    if abs(high_value - target) <= tol:
        return high
    import scipy.optimize  # here: loading it costs half a second, and only --rotation both needs it

    return float(scipy.optimize.brentq(lambda a: float(curve(a)) - target, low, high, xtol=tol, rtol=max(tol, 4e-16)))
