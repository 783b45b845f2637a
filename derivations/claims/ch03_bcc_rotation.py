"""Chapter 3, the BCC cell with rotation (Section 2.2, Eq. 7).

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
from functools import lru_cache

import sympy

from .. import cells, response
from ..symbols import K_n, K_t, alpha
from .ch02_fcc_rotation import cell_moduli
from .registry import Claims

CLAIMS = Claims()


@lru_cache(maxsize=None)
def _bcc(rotation, axis=0):
    return cells.uniaxial("bcc", "lone", rotation, axis=axis)


@CLAIMS.computes("eq7-bcc-xi", "s22-bcc-rot-nu", "s22-eq6star")
def bcc_uniaxial(claim_id):
    """xi and nu of the lone BCC cell, rotation free against prohibited."""
    F_free, F_prohibited = response.wall_forces(_bcc("free")), response.wall_forces(_bcc("prohibited"))
    xi_bcc = response.xi(F_free[0], F_prohibited[0])
    if claim_id == "eq7-bcc-xi":
        return xi_bcc
    nu = sympy.factor(response.poisson_ratio(F_free).subs(K_t, alpha * K_n))
    return (nu, {"alpha_star": xi_bcc * alpha}) if claim_id == "s22-eq6star" else nu


@CLAIMS.computes("s22-bcc-no-tangential")
def bcc_no_tangential(claim_id):
    """No tangential relative displacement in any of the six strain modes, rotation free."""
    modes = [_bcc("free", axis) for axis in range(3)]
    modes += [cells.shear("bcc", "lone", "free", plane=p) for p in ((1, 2), (0, 2), (0, 1))]
    return all(v == sympy.zeros(3, 1) for m in modes for v in response.tangential_displacements(m))


@CLAIMS.computes("eq7-bcc-C1", "eq7-bcc-C2", "eq7-bcc-C3")
def bcc_eq7(claim_id):
    """The BCC cell's moduli with rotation free, compared with Eq. (7) at xi = 0 (read off F11)."""
    return cell_moduli("bcc", "material", "free")[claim_id[-2:]], {"xi": bcc_uniaxial("eq7-bcc-xi")}
