"""Chapter 4, the SC cell in shear and its mechanisms (Section 2.3, Eq. 8, Figs. 6 and 7).

Each claim id maps to the computation of its value (``CLAIMS``); ``derivations.claims`` gathers them.
"""
from functools import lru_cache

import sympy

from .. import cells, lattice, response
from ..symbols import R
from .ch02_fcc_rotation import cell_moduli
from .registry import Claims

CLAIMS = Claims()


def _sc_index():
    return {tuple(p): s for s, p in enumerate(lattice.grid_coordinates(lattice.cell("sc")).tolist())}


def sc_gaps(case):
    """Fig. 6's single gap (front bottom pair) or Fig. 7's four gaps (every contact with normal x)."""
    index = _sc_index()
    if case == "one gap":
        return ((index[0, 0, 0], index[2, 0, 0]),)
    return tuple((index[0, y, z], index[2, y, z]) for y in (0, 2) for z in (0, 2))


@lru_cache(maxsize=None)
def _sc_shear(case):
    from ..symbols import Delta

    gaps = () if case == "all" else sc_gaps(case)
    return cells.shear("sc", "lone", "free", gaps, gamma=Delta / (2 * R), simple=True)


def _sc_top_stress(case):
    """sigma_xy = (top layer's x force) / (4R)^2, in Delta."""
    top = [s for s, p in enumerate(lattice.grid_coordinates(lattice.cell("sc")).tolist()) if p[1] == 2]
    sol = _sc_shear(case)
    return sympy.factor(sum(sol.reactions[6 * s] for s in top) / (4 * R) ** 2)


def _sc_delta_t():
    """Tangential slide of the contacts across the shear plane, and the clockwise rotation theta."""
    sol = _sc_shear("all")
    vertical = [c for c in range(len(sol.network.contacts)) if sol.network.grid()[0][c][1] != 0]
    return sol.tangential_displacement(vertical[0])[0], -sol.rotation(0)[2] / R


@CLAIMS.computes("s23-sc-strain", "s23-sc-delta-t", "s23-sc-moment", "s23-sc-stress-all", "s23-sc-stress-gap",
          "s23-sc-C3-all", "s23-sc-C3-gap", "fig7-sc-C3", "eq8-sc-C3")
def sc_shear(claim_id):
    """The SC cell's top layer moved by Delta, rotations free (Section 2.3, Figs. 6, 7)."""
    from ..symbols import Delta, delta_t

    if claim_id == "s23-sc-strain":
        sol = _sc_shear("all")
        index = _sc_index()
        return (sol.translation(index[0, 2, 0])[0] - sol.translation(index[0, 0, 0])[0]) / (2 * R)
    dt, theta_value = _sc_delta_t()
    Delta_of_dt = sympy.solve(sympy.Eq(delta_t, dt), Delta)[0]
    if claim_id == "s23-sc-delta-t":
        return dt, {"theta": theta_value}
    if claim_id == "s23-sc-moment":
        return Delta_of_dt
    if claim_id in ("s23-sc-stress-all", "s23-sc-stress-gap"):
        return sympy.factor(_sc_top_stress("all" if claim_id.endswith("all") else "one gap").subs(Delta, Delta_of_dt))
    case = {"s23-sc-C3-all": "all", "s23-sc-C3-gap": "one gap", "fig7-sc-C3": "fig7", "eq8-sc-C3": "one gap"}[claim_id]
    C3 = sympy.factor(_sc_top_stress(case) / (Delta / (2 * R)))
    if claim_id == "eq8-sc-C3":
        return C3, {"xi": response.xi(C3, cell_moduli("sc", "material", "prohibited")["C3"])}
    return C3


@CLAIMS.computes("s23-sc-C1-unchanged")
def sc_C1_unchanged(claim_id):
    """C1 along y, z unchanged by Fig. 7's gaps; along x those gaps close under compression."""
    gaps = sc_gaps("fig7")
    same = all(response.wall_forces(cells.uniaxial("sc", "material", "free", gaps, axis))[axis]
               == response.wall_forces(cells.uniaxial("sc", "material", "free", (), axis))[axis] for axis in (1, 2))
    compressed = cells.uniaxial("sc", "material", "free", (), 0)
    return same and all(compressed.translation(j)[0] - compressed.translation(i)[0] < 0 for i, j in gaps)


@CLAIMS.computes("s23-xi-range")
def xi_range(claim_id):
    """Every xi of the FCC, BCC and SC cells lies in [0, 1]."""
    values = [v for el in ("lone", "material") for v in cells.xi_per_modulus("fcc", el).values()]
    values += list(cells.xi_per_modulus("bcc", "material").values())
    C3_ref = cell_moduli("sc", "material", "prohibited")["C3"]
    values += [sympy.cancel(sc_shear(i) / C3_ref) for i in ("s23-sc-C3-all", "s23-sc-C3-gap", "fig7-sc-C3")]
    return all(0 <= v <= 1 for v in values)


@CLAIMS.computes("s3-xi0-not-isotropic")
def xi0_not_isotropic(claim_id):
    """The Fig. 7 SC cell and the lone BCC cell with rotation violate C3 = (C1 - C2) / 2."""
    sc7 = cells.cubic_moduli("sc", "material", "free", sc_gaps("fig7"), axis=1)  # C1 measured along y
    bcc = cell_moduli("bcc", "material", "free")
    return all(sympy.simplify(C["C3"] - (C["C1"] - C["C2"]) / 2) != 0 for C in (sc7, bcc))
