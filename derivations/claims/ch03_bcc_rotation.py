"""Chapter 3, the BCC cell with rotation (Section 2.2, Eq. 7): wall forces, nu = 1/2, no tangential slide, xi = 0.

Each function is one step the chapter shows; ``CLAIMS`` (registered at the bottom) maps each
claim id to the call that computes its value; ``derivations.claims`` gathers them.
"""
from functools import lru_cache

import sympy

from .. import cells, response
from ..symbols import K_n, K_t, alpha
from .ch02_fcc_rotation import cell_moduli
from .registry import Claims

__all__ = ["CLAIMS", "STRAIN_MODES", "bcc_uniaxial", "bcc_wall_forces", "bcc_xi", "bcc_nu", "bcc_eq6star",
           "bcc_tangential_by_mode", "bcc_no_tangential", "bcc_moduli", "EQ7_READ_OFF", "bcc_eq7"]

CLAIMS = Claims()

#: The six strain modes of Section 2.2: three normal strains between frictionless walls (eps11 along x, ...)
#: and three shears with the corner spheres moved affinely (gamma23 in the y-z plane, ...).
STRAIN_MODES = ("eps11", "eps22", "eps33", "gamma23", "gamma13", "gamma12")

_ROTATIONS = ("free", "prohibited")
_MODULI = ("C1", "C2", "C3")


def _check_rotation(rotation):
    if rotation not in _ROTATIONS:
        raise ValueError(f"rotation = {rotation!r}: allowed are 'free' and 'prohibited'")
    return rotation


@lru_cache(maxsize=None)
def _uniaxial(rotation, axis):
    return cells.uniaxial("bcc", element="lone", rotation=rotation, axis=axis)


@lru_cache(maxsize=None)
def _shear(plane):
    return cells.shear("bcc", element="lone", rotation="free", plane=plane)


def bcc_uniaxial(*, rotation="free", axis=0):
    """The lone BCC cell compressed by delta11 along ``axis`` between frictionless walls (exact solution, cached).

    >>> bcc_uniaxial(rotation="free").mechanisms.count
    11
    """
    return _uniaxial(_check_rotation(rotation), axis)


def bcc_wall_forces(*, rotation="free"):
    """(F11, F22, F33) of the lone BCC cell compressed along x, rotation free or prohibited.

    >>> bcc_wall_forces(rotation="free")
    (-2*K_n*delta11/3, -2*K_n*delta11/3, -2*K_n*delta11/3)
    """
    return response.wall_forces(bcc_uniaxial(rotation=rotation))


_FORCES = {"F11": 0, "F22": 1, "F33": 2}


def bcc_xi(*, read_off="F11"):
    """xi of the lone BCC cell, read off one wall force with rotation free against rotation prohibited (Eq. 7: xi = 0).

    >>> bcc_xi(), bcc_xi(read_off="F22")
    (0, 0)
    """
    if read_off not in _FORCES:
        raise ValueError(f"read_off = {read_off!r}: allowed are 'F11', 'F22', 'F33'")
    k = _FORCES[read_off]
    return response.xi(bcc_wall_forces(rotation="free")[k], bcc_wall_forces(rotation="prohibited")[k])


def bcc_nu(*, rotation="free"):
    """Poisson's ratio nu = F22 / (F11 + F22) of the lone BCC cell, in alpha = K_t / K_n.

    >>> bcc_nu(rotation="free")
    1/2
    >>> bcc_nu(rotation="prohibited")
    -(alpha - 1)/(alpha + 2)
    """
    return sympy.factor(response.poisson_ratio(bcc_wall_forces(rotation=rotation)).subs(K_t, alpha * K_n))


def bcc_eq6star():
    """nu with rotation free and the alpha* = xi alpha at which it is compared with Eq. (6)*: (nu, {"alpha_star": ...}).

    >>> bcc_eq6star()
    (1/2, {'alpha_star': 0})
    """
    return bcc_nu(rotation="free"), {"alpha_star": bcc_xi() * alpha}


def _mode_solution(mode):
    if mode.startswith("eps"):
        return bcc_uniaxial(rotation="free", axis=int(mode[-1]) - 1)
    return _shear(tuple(int(k) - 1 for k in mode[-2:]))


def bcc_tangential_by_mode():
    """{strain mode: (contacts, whether every tangential relative displacement is zero)}, rotation free (Section 2.2).

    >>> bcc_tangential_by_mode()["gamma12"]
    (8, True)
    """
    out = {}
    for mode in STRAIN_MODES:
        slides = response.tangential_displacements(_mode_solution(mode))
        out[mode] = (len(slides), all(v == sympy.zeros(3, 1) for v in slides))
    return out


def bcc_no_tangential():
    """Whether no contact of the lone BCC cell slides tangentially in any of the six strain modes, rotation free.

    >>> bcc_no_tangential()
    True
    """
    return all(vanishes for _, vanishes in bcc_tangential_by_mode().values())


def bcc_moduli(*, rotation="free"):
    """The BCC cell's C1, C2, C3 (lone cell = material element: no contact lies in a face).

    >>> bcc_moduli(rotation="free")["C3"]
    sqrt(3)*K_n/(6*R)
    """
    return dict(cell_moduli("bcc", "material", _check_rotation(rotation)))


#: The wall force each modulus of Eq. (7) reads its xi off: never the one it is computed from, so that the
#: check could fail (C1 at the xi of F22, C2 and C3 at the xi of F11).
EQ7_READ_OFF = {"C1": "F22", "C2": "F11", "C3": "F11"}


def bcc_eq7(*, modulus, read_off=None):
    """One modulus of the BCC cell with rotation free and the xi at which it is compared with Eq. (7): (C, {"xi": ...}).

    xi is read off ``read_off`` (default ``EQ7_READ_OFF[modulus]``, a force the modulus is not computed from).

    >>> bcc_eq7(modulus="C1")
    (sqrt(3)*K_n/(6*R), {'xi': 0})
    """
    if modulus not in _MODULI:
        raise ValueError(f"modulus = {modulus!r}: allowed are 'C1', 'C2', 'C3'")
    read_off = EQ7_READ_OFF[modulus] if read_off is None else read_off
    return bcc_moduli(rotation="free")[modulus], {"xi": bcc_xi(read_off=read_off)}


CLAIMS.add("eq7-bcc-xi", bcc_xi)
CLAIMS.add("s22-bcc-rot-nu", lambda: bcc_nu(rotation="free"))
CLAIMS.add("s22-eq6star", bcc_eq6star)
CLAIMS.add("s22-bcc-no-tangential", bcc_no_tangential)
CLAIMS.add("eq7-bcc-C1", lambda: bcc_eq7(modulus="C1"))
CLAIMS.add("eq7-bcc-C2", lambda: bcc_eq7(modulus="C2"))
CLAIMS.add("eq7-bcc-C3", lambda: bcc_eq7(modulus="C3"))
