"""Chapter 8, DEM with LAMMPS (Sections 2.1, 2.2, Appendix A): the DEM claims, from the LAMMPS cache and the package.

The LAMMPS runs are read from ``derivations/data/cache/dem.json`` (rebuild:
``python -m derivations.dem --rebuild-cache``), never rerun here.
"""
from functools import lru_cache

import sympy

from .. import cells, dem, response
from .registry import Claims
from ..symbols import K_n, K_t, alpha, delta11

CLAIMS = Claims()

#: |nu_DEM - nu_linear| allowed for "agrees": the DEM's preload (overlap 1e-5 D) shifts nu by about 0.75e-5.
DEM_AGREEMENT = 1e-4
#: "Significantly higher": nu with rotation exceeds nu without by more than this, for every alpha > 0.
SIGNIFICANT = 1e-3
#: No slip: the largest |F_t| / |F_n| stays below this friction coefficient (any realistic mu is larger).
SLIP_FREE_MU = 0.01
#: Diameter D = 2R of the spheres of the cache and of the pre-compression solves (R = 1).
D = 2.0


@lru_cache(maxsize=None)
def linear_nu(kind, rotation):
    """nu(alpha) of the lone cell between frictionless walls, solved exactly (derivations.cells)."""
    nu = response.poisson_ratio(response.wall_forces(cells.uniaxial(kind, "lone", rotation)))
    return sympy.factor(nu.subs(K_t, alpha * K_n))


def dem_nu(kind, n, rotation):
    """{alpha: nu} of the cached LAMMPS runs at the book's default loading."""
    return {a: dem.cached(kind, n, rotation, a)["nu"] for a in dem.ALPHAS}


def largest_deviation(kind, rotation):
    """max over alpha of |nu_DEM - nu_exact| for the lone cell."""
    exact = linear_nu(kind, rotation)
    return max(abs(nu - float(exact.subs(alpha, a))) for a, nu in dem_nu(kind, 1, rotation).items())


def rotation_raises_nu(kind):
    """nu_DEM with rotation free exceeds nu_DEM with rotation prohibited by > SIGNIFICANT at every alpha > 0."""
    free, prohibited = dem_nu(kind, 1, "free"), dem_nu(kind, 1, "prohibited")
    return all(free[a] - prohibited[a] > SIGNIFICANT for a in dem.ALPHAS if a > 0)


def largest_force_ratio(kind):
    """The largest tangential/normal contact-force ratio over the lone cell's cached runs (both rotations)."""
    return max(dem.cached(kind, 1, r, a)["max_Ft_over_Fn"] for r in ("free", "prohibited") for a in dem.ALPHAS)


@CLAIMS.computes("s21-fcc-norot-dem", "s22-bcc-norot-dem")
def dem_agrees_without_rotation(claim_id):
    """DEM with rotation prohibited reproduces Eq. (4) (FCC) or Eq. (6) (BCC) to DEM_AGREEMENT."""
    kind = "fcc" if claim_id.startswith("s21") else "bcc"
    return largest_deviation(kind, "prohibited") < DEM_AGREEMENT


@CLAIMS.computes("s21-fcc-rot-dem", "s22-bcc-rot-dem")
def dem_agrees_with_rotation(claim_id):
    """DEM with rotation free is above Eq. (4)/(6) and matches Eq. (4)* with xi = 11/15 / Eq. (6)* with xi = 0."""
    kind = "fcc" if claim_id.startswith("s21") else "bcc"
    return rotation_raises_nu(kind) and largest_deviation(kind, "free") < DEM_AGREEMENT


@CLAIMS.computes("s21-fcc-noslip", "s22-bcc-noslip")
def no_slip(claim_id):
    """|F_t| / |F_n| < SLIP_FREE_MU at every contact of every lone-cell run: no slip for any mu above that."""
    return largest_force_ratio("fcc" if claim_id.startswith("s21") else "bcc") < SLIP_FREE_MU


@CLAIMS.computes("appA-lone-dem")
def lone_fcc_face_forces(claim_id):
    """DEM face-force increments of the lone FCC cell without rotation equal the exact cell's (Appendix A's
    -3(K_n + K_t) and -(3/2)(K_n - K_t), derived in ``cells``), per unit wall displacement, K_n = 1."""
    exact = cells.face_forces("fcc", "lone", "prohibited")
    ok = True
    for a in dem.ALPHAS:
        dF = dem.cached("fcc", 1, "prohibited", a)["dF"]
        expected = [float(F.subs({K_n: 1, K_t: a, delta11: 1})) for F in exact]
        scale = max(abs(e) for e in expected)
        ok &= all(abs(f - e) < DEM_AGREEMENT * scale for f, e in zip(dF, expected))
    return bool(ok)


@CLAIMS.computes("s21-fcc-gaps-form")
def gaps_form(claim_id):
    """Whether the corner - face-centre contacts on the loaded faces lose normal force in the DEM (Section 2.1)."""
    runs = [dem.cached("fcc", 1, r, 0.5, {"overlap": 0.02, "increment": 0.009}) for r in ("free", "prohibited")]
    runs += [dem.cached("fcc", 1, r, a) for r in ("free", "prohibited") for a in dem.ALPHAS]
    return any(run["max_Fn_change_loaded_faces"] > 1e-6 for run in runs)
