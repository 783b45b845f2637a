"""Chapter 1, the cubic cells without rotation (Eqs. 1-4, 6; Section 2.1): sphere counts, moduli, face forces.

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
from functools import lru_cache

from .. import lattice, moduli
from .registry import Claims

CLAIMS = Claims()


_COUNTS = {
    "count-fcc-cell": ("fcc", 1), "count-bcc-cell": ("bcc", 1), "count-sc-cell": ("sc", 1),
    "count-fcc-2": ("fcc", 2), "count-fcc-3": ("fcc", 3), "count-fcc-7": ("fcc", 7),
    "count-bcc-9": ("bcc", 9), "count-bcc-18": ("bcc", 18), "count-bcc-27": ("bcc", 27),
}


@CLAIMS.computes(*_COUNTS)
def sphere_count(claim_id):
    """Spheres in the ase-built cell or array."""
    kind, n = _COUNTS[claim_id]
    return len(lattice.array(kind, n))


@lru_cache(maxsize=None)
def _moduli(kind):
    return moduli.cubic_moduli_affine(kind)


_MODULI = {f"eq{eq}-{kind}-{C}": (kind, C) for eq, kind in ((1, "fcc"), (2, "bcc"), (3, "sc")) for C in ("C1", "C2", "C3")}


@CLAIMS.computes(*_MODULI)
def cubic_modulus(claim_id):
    """C1, C2 or C3 of Eqs. (1)-(3) by the affine lattice sum (route a)."""
    kind, C = _MODULI[claim_id]
    return _moduli(kind)[C]


@CLAIMS.computes("eq4-fcc-nu", "eq6-bcc-nu")
def poisson_ratio(claim_id):
    """Eqs. (4) and (6): nu = C2 / (C1 + C2) in alpha, from route (a)."""
    C = _moduli("fcc" if claim_id == "eq4-fcc-nu" else "bcc")
    return moduli.in_alpha(moduli.poisson_ratio_uniaxial(C["C1"], C["C2"]))


_FORCES = {
    "s21-fcc-F11": ("material", 0), "s21-fcc-F22": ("material", 1),
    "appA-lone-F11-norot": ("lone", 0), "appA-lone-F22-norot": ("lone", 1),
}


@CLAIMS.computes(*_FORCES)
def fcc_face_force(claim_id):
    """F11 or F22 of the FCC cell under uniaxial compression, no rotation (route b)."""
    element, axis = _FORCES[claim_id]
    return moduli.uniaxial_compression_forces("fcc", element)[axis]
