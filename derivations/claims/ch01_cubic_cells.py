"""Chapter 1, the cubic cells without rotation (Eqs. 1-4, 6; Section 2.1): sphere counts, moduli, face forces.

The functions below compute the chapter's claims; Chapter 1 shows them and the
claims are registered at the bottom (``CLAIMS``, gathered by ``derivations.claims``).
"""
from functools import lru_cache

from .. import lattice, moduli
from .registry import Claims

__all__ = ["CLAIMS", "ase_sphere_count", "lattice_stiffness", "lattice_moduli", "confined_nu", "affine_face_forces"]

CLAIMS = Claims()


def ase_sphere_count(kind, *, n=1):
    """Spheres in the ase-built n x n x n array of ``kind`` cells (n = 1: the lone cell of Fig. 1).

    >>> ase_sphere_count("fcc"), ase_sphere_count("fcc", n=2)
    (14, 63)
    """
    return len(lattice.array(kind, n))


@lru_cache(maxsize=None)
def _lattice_stiffness(kind):
    return moduli.stiffness_tensor_affine(kind)


def lattice_stiffness(kind):
    """The 6 x 6 Voigt stiffness of the infinite lattice without rotation by the affine contact sum (route a).

    >>> lattice_stiffness("sc")[:3, :3]
    Matrix([
    [K_n/(2*R),         0,         0],
    [        0, K_n/(2*R),         0],
    [        0,         0, K_n/(2*R)]])
    """
    return _lattice_stiffness(kind).copy()


@lru_cache(maxsize=None)
def _lattice_moduli(kind):
    return moduli.cubic_constants(_lattice_stiffness(kind))


def lattice_moduli(kind):
    """C1, C2, C3 of the infinite lattice without rotation (route a), Eqs. (1)-(3): ``lattice_stiffness``'s constants.

    >>> lattice_moduli("sc")
    {'C1': K_n/(2*R), 'C2': 0, 'C3': K_t/(4*R)}
    """
    return dict(_lattice_moduli(kind))


def confined_nu(kind):
    """Poisson's ratio under lateral confinement, nu = C2 / (C1 + C2) in alpha, from route (a): Eqs. (4) and (6).

    >>> confined_nu("sc")
    0
    """
    C = _lattice_moduli(kind)
    return moduli.in_alpha(moduli.poisson_ratio_uniaxial(C["C1"], C["C2"]))


def affine_face_forces(kind, *, element):
    """(F11, F22, F33) of one cell compressed by delta11, its spheres displaced affinely, no rotation (route b).

    ``element``: 'material' (face contacts at half weight) or 'lone' (every contact at full weight).

    >>> affine_face_forces("sc", element="lone")
    (-4*K_n*delta11, 0, 0)
    """
    return moduli.uniaxial_compression_forces(kind, element=element)


# The claims of Chapter 1: each id and the call that computes its value.
CLAIMS.add("count-fcc-cell", lambda: ase_sphere_count("fcc"))
CLAIMS.add("count-bcc-cell", lambda: ase_sphere_count("bcc"))
CLAIMS.add("count-sc-cell", lambda: ase_sphere_count("sc"))
CLAIMS.add("count-fcc-2", lambda: ase_sphere_count("fcc", n=2))
CLAIMS.add("count-fcc-3", lambda: ase_sphere_count("fcc", n=3))
CLAIMS.add("count-fcc-7", lambda: ase_sphere_count("fcc", n=7))
CLAIMS.add("count-bcc-9", lambda: ase_sphere_count("bcc", n=9))
CLAIMS.add("count-bcc-18", lambda: ase_sphere_count("bcc", n=18))
CLAIMS.add("count-bcc-27", lambda: ase_sphere_count("bcc", n=27))
CLAIMS.add("eq1-fcc-C1", lambda: lattice_moduli("fcc")["C1"])
CLAIMS.add("eq1-fcc-C2", lambda: lattice_moduli("fcc")["C2"])
CLAIMS.add("eq1-fcc-C3", lambda: lattice_moduli("fcc")["C3"])
CLAIMS.add("eq2-bcc-C1", lambda: lattice_moduli("bcc")["C1"])
CLAIMS.add("eq2-bcc-C2", lambda: lattice_moduli("bcc")["C2"])
CLAIMS.add("eq2-bcc-C3", lambda: lattice_moduli("bcc")["C3"])
CLAIMS.add("eq3-sc-C1", lambda: lattice_moduli("sc")["C1"])
CLAIMS.add("eq3-sc-C2", lambda: lattice_moduli("sc")["C2"])
CLAIMS.add("eq3-sc-C3", lambda: lattice_moduli("sc")["C3"])
CLAIMS.add("eq4-fcc-nu", lambda: confined_nu("fcc"))
CLAIMS.add("eq6-bcc-nu", lambda: confined_nu("bcc"))
CLAIMS.add("s21-fcc-F11", lambda: affine_face_forces("fcc", element="material")[0])
CLAIMS.add("s21-fcc-F22", lambda: affine_face_forces("fcc", element="material")[1])
CLAIMS.add("appA-lone-F11-norot", lambda: affine_face_forces("fcc", element="lone")[0])
CLAIMS.add("appA-lone-F22-norot", lambda: affine_face_forces("fcc", element="lone")[1])
