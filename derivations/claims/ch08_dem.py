"""Chapter 8, DEM with LAMMPS (Sections 2.1, 2.2, Appendix A): the DEM claims, from the LAMMPS cache and the package.

The LAMMPS runs are read from ``derivations/data/cache/dem.json`` (rebuild:
``python -m derivations.dem --rebuild-cache``, into ``dem.new.json`` unless ``--replace``), never rerun here.
"""
from functools import lru_cache

import sympy

from .. import cells, dem, response
from .registry import Claims
from ..symbols import K_n, K_t, alpha, delta11

__all__ = ["CLAIMS", "DEM_AGREEMENT", "SIGNIFICANT", "SLIP_FREE_MU", "LARGE_INCREMENT", "linear_nu", "dem_nu",
           "largest_deviation", "rotation_raises_nu", "largest_force_ratio", "agrees_without_rotation",
           "agrees_with_rotation", "slip_free", "exact_face_forces", "face_forces_agree", "gaps_form", "threshold_margins"]

CLAIMS = Claims()

#: |nu_DEM - nu_linear| allowed for "agrees": the DEM's preload (overlap 1e-5 D) shifts nu by about 0.75e-5.
DEM_AGREEMENT = 1e-4
#: "Significantly higher": nu with rotation exceeds nu without by more than this, for every alpha > 0.
SIGNIFICANT = 1e-3
#: No slip: the largest |F_t| / |F_n| stays below this friction coefficient, the low end of the friction
#: coefficients of glass beads (about 0.1 to 0.5; the paper does not give its own). The runs themselves use
#: mu = 1e4, the largest LAMMPS accepts, so that they cannot slip: the check reads the force ratio instead.
SLIP_FREE_MU = 0.1
#: Settings of the gap runs: the lone FCC cell pre-compressed to 0.01 D and loaded by 0.0045 D (D = 2R = 2).
LARGE_INCREMENT = {"overlap": 0.02, "increment": 0.009}


@lru_cache(maxsize=None)
def linear_nu(*, kind, rotation):
    """nu(alpha) of the lone cell between frictionless walls, solved exactly (derivations.cells).

    >>> linear_nu(kind="bcc", rotation="free")
    1/2
    """
    nu = response.poisson_ratio(response.wall_forces(cells.uniaxial(kind, element="lone", rotation=rotation)))
    return sympy.factor(nu.subs(K_t, alpha * K_n))


def dem_nu(*, kind, n, rotation):
    """{alpha: nu} of the cached LAMMPS runs at the book's default loading.

    >>> round(dem_nu(kind="bcc", n=1, rotation="free")[0.5], 4)
    0.5
    """
    return {a: dem.cached(kind, n, rotation, a)["nu"] for a in dem.ALPHAS}


def largest_deviation(*, kind, rotation):
    """max over alpha of |nu_DEM - nu_exact| for the lone cell.

    >>> largest_deviation(kind="bcc", rotation="free") < 1e-4
    True
    """
    exact = linear_nu(kind=kind, rotation=rotation)
    return max(abs(nu - float(exact.subs(alpha, a))) for a, nu in dem_nu(kind=kind, n=1, rotation=rotation).items())


def rotation_raises_nu(*, kind):
    """Whether nu_DEM with rotation free exceeds nu_DEM with rotation prohibited by > SIGNIFICANT at every alpha > 0.

    >>> rotation_raises_nu(kind="bcc")
    True
    """
    free, prohibited = dem_nu(kind=kind, n=1, rotation="free"), dem_nu(kind=kind, n=1, rotation="prohibited")
    return all(free[a] - prohibited[a] > SIGNIFICANT for a in dem.ALPHAS if a > 0)


def largest_force_ratio(*, kind):
    """The largest tangential/normal contact-force ratio over the lone cell's cached runs (both rotations).

    >>> round(largest_force_ratio(kind="fcc"), 4)
    0.007
    """
    return max(dem.cached(kind, 1, r, a)["max_Ft_over_Fn"] for r in ("free", "prohibited") for a in dem.ALPHAS)


def agrees_without_rotation(*, kind):
    """Whether DEM with rotation prohibited reproduces Eq. (4) (FCC) or Eq. (6) (BCC) to DEM_AGREEMENT.

    >>> agrees_without_rotation(kind="bcc")
    True
    """
    return largest_deviation(kind=kind, rotation="prohibited") < DEM_AGREEMENT


def agrees_with_rotation(*, kind):
    """Whether DEM with rotation free is above Eq. (4)/(6) and matches Eq. (4)* with xi = 11/15 / Eq. (6)* with xi = 0.

    >>> agrees_with_rotation(kind="bcc")
    True
    """
    return rotation_raises_nu(kind=kind) and largest_deviation(kind=kind, rotation="free") < DEM_AGREEMENT


def slip_free(*, kind):
    """Whether |F_t| / |F_n| < SLIP_FREE_MU at every contact of every lone-cell run: no slip for a realistic mu.

    >>> slip_free(kind="fcc")
    True
    """
    return largest_force_ratio(kind=kind) < SLIP_FREE_MU


@lru_cache(maxsize=None)
def _face_forces(kind, rotation):
    return cells.face_forces(kind, element="lone", rotation=rotation)


def exact_face_forces(*, kind, rotation, alpha):
    """(F11, F22, F33) of the exact lone cell per unit wall displacement, K_n = 1, K_t = alpha (derived in ``cells``).

    >>> exact_face_forces(kind="fcc", rotation="prohibited", alpha=0.5)  # -3(K_n + K_t), -(3/2)(K_n - K_t)
    (-4.5, -0.75, -0.75)
    """
    return tuple(float(F.subs({K_n: 1, K_t: alpha, delta11: 1})) for F in _face_forces(kind, rotation))


def face_forces_agree(*, kind, rotation):
    """Whether the lone cell's DEM face-force increments equal the exact cell's to DEM_AGREEMENT of the largest.

    >>> face_forces_agree(kind="bcc", rotation="prohibited")
    True
    """
    ok = True
    for a in dem.ALPHAS:
        dF = dem.cached(kind, 1, rotation, a)["dF"]
        expected = exact_face_forces(kind=kind, rotation=rotation, alpha=a)
        scale = max(abs(e) for e in expected)
        ok &= all(abs(f - e) < DEM_AGREEMENT * scale for f, e in zip(dF, expected))
    return bool(ok)


def gaps_form():
    """Whether the corner - face-centre contacts on the loaded faces of the lone FCC cell lose normal force in the DEM.

    >>> gaps_form()
    False
    """
    runs = [dem.cached("fcc", 1, r, 0.5, settings=LARGE_INCREMENT) for r in ("free", "prohibited")]
    runs += [dem.cached("fcc", 1, r, a) for r in ("free", "prohibited") for a in dem.ALPHAS]
    return any(run["max_Fn_change_loaded_faces"] > 1e-6 for run in runs)


def threshold_margins():
    """[(claim id, criterion, threshold, measured, margin)] of the DEM claims resting on a threshold we chose.

    >>> [(r[0], r[2], round(r[3], 4)) for r in threshold_margins() if r[0] == "s21-fcc-noslip"]
    [('s21-fcc-noslip', 0.1, 0.007)]
    """
    rows = []
    for kind, norot, rot, noslip in (("fcc", "s21-fcc-norot-dem", "s21-fcc-rot-dem", "s21-fcc-noslip"),
                                     ("bcc", "s22-bcc-norot-dem", "s22-bcc-rot-dem", "s22-bcc-noslip")):
        for claim_id, rotation in ((norot, "prohibited"), (rot, "free")):
            d = largest_deviation(kind=kind, rotation=rotation)
            rows.append((claim_id, f"largest $\\lvert\\nu_{{\\rm DEM}} - \\nu_{{\\rm exact}}\\rvert$, lone {kind.upper()}, rotation {rotation}, $<$",
                         DEM_AGREEMENT, d, DEM_AGREEMENT - d))
        free, prohibited = dem_nu(kind=kind, n=1, rotation="free"), dem_nu(kind=kind, n=1, rotation="prohibited")
        rise = min(free[a] - prohibited[a] for a in dem.ALPHAS if a > 0)
        rows.append((rot, f"smallest rise of $\\nu$ by rotation over $\\alpha > 0$, lone {kind.upper()}, $>$", SIGNIFICANT,
                     rise, rise - SIGNIFICANT))
        ratio = largest_force_ratio(kind=kind)
        rows.append((noslip, f"largest $\\lvert F_t\\rvert/\\lvert F_n\\rvert$, lone {kind.upper()} runs, $< \\mu$", SLIP_FREE_MU, ratio,
                     SLIP_FREE_MU - ratio))
    return rows


CLAIMS.add("s21-fcc-norot-dem", lambda: agrees_without_rotation(kind="fcc"))
CLAIMS.add("s22-bcc-norot-dem", lambda: agrees_without_rotation(kind="bcc"))
CLAIMS.add("s21-fcc-rot-dem", lambda: agrees_with_rotation(kind="fcc"))
CLAIMS.add("s22-bcc-rot-dem", lambda: agrees_with_rotation(kind="bcc"))
CLAIMS.add("s21-fcc-noslip", lambda: slip_free(kind="fcc"))
CLAIMS.add("s22-bcc-noslip", lambda: slip_free(kind="bcc"))
# Appendix A's -3(K_n + K_t) and -(3/2)(K_n - K_t) of the lone FCC cell without rotation.
CLAIMS.add("appA-lone-dem", lambda: face_forces_agree(kind="fcc", rotation="prohibited"))
CLAIMS.add("s21-fcc-gaps-form", gaps_form)
