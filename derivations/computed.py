"""What computes each reproduced claim of the ledger, from the package alone (never from the paper).

``REGISTRY`` maps a claim id to a function of no arguments that returns the
computed value; ``ledger.compute(claim_id)`` calls it.
"""
from functools import lru_cache

import sympy

from . import lattice, moduli
from .symbols import K_n, K_t

REGISTRY = {}


def computes(*claim_ids):
    """Register a function as the computation of these claims (one id each, or a dict of values by id)."""

    def register(function):
        for claim_id in claim_ids:
            if claim_id in REGISTRY:
                raise ValueError(f"{claim_id!r} is computed twice")
            REGISTRY[claim_id] = (lambda f=function, c=claim_id: f(c))
        return function

    return register


# Sphere counts of the lone cells and the paper's arrays (Sections 2.1, 2.2).
_COUNTS = {
    "count-fcc-cell": ("fcc", 1), "count-bcc-cell": ("bcc", 1), "count-sc-cell": ("sc", 1),
    "count-fcc-2": ("fcc", 2), "count-fcc-3": ("fcc", 3), "count-fcc-7": ("fcc", 7),
    "count-bcc-9": ("bcc", 9), "count-bcc-18": ("bcc", 18), "count-bcc-27": ("bcc", 27),
}


@computes(*_COUNTS)
def sphere_count(claim_id):
    """Spheres in the ase-built cell or array."""
    kind, n = _COUNTS[claim_id]
    return len(lattice.array(kind, n))


@lru_cache(maxsize=None)
def _moduli(kind):
    return moduli.cubic_moduli_affine(kind)


_MODULI = {f"eq{eq}-{kind}-{C}": (kind, C) for eq, kind in ((1, "fcc"), (2, "bcc"), (3, "sc")) for C in ("C1", "C2", "C3")}


@computes(*_MODULI)
def cubic_modulus(claim_id):
    """C1, C2 or C3 of Eqs. (1)-(3) by the affine lattice sum (route a)."""
    kind, C = _MODULI[claim_id]
    return _moduli(kind)[C]


@computes("eq4-fcc-nu", "eq6-bcc-nu")
def poisson_ratio(claim_id):
    """Eqs. (4) and (6): nu = C2 / (C1 + C2) in alpha, from route (a)."""
    C = _moduli("fcc" if claim_id == "eq4-fcc-nu" else "bcc")
    return moduli.in_alpha(moduli.poisson_ratio_uniaxial(C["C1"], C["C2"]))


_FORCES = {
    "s21-fcc-F11": ("material", 0), "s21-fcc-F22": ("material", 1),
    "appA-lone-F11-norot": ("lone", 0), "appA-lone-F22-norot": ("lone", 1),
}


@computes(*_FORCES)
def fcc_face_force(claim_id):
    """F11 or F22 of the FCC cell under uniaxial compression, no rotation (route b)."""
    element, axis = _FORCES[claim_id]
    return moduli.uniaxial_compression_forces("fcc", element)[axis]


# ---------------------------------------------------------------- Section 2.1 and Appendix A: FCC with rotation
from . import cells, contacts, response  # noqa: E402
from .symbols import D, R, alpha, theta2, theta3  # noqa: E402


@computes("s21-fcc-strain", "s21-fcc-face-area")
def fcc_cell_geometry(claim_id):
    """eps11 = -delta11 / a and the face area a^2, with the cell edge a in D."""
    from .symbols import delta11

    a = lattice.lattice_constant("fcc", R).subs(R, D / 2)
    return -delta11 / a if claim_id == "s21-fcc-strain" else sympy.expand(a**2)


@computes("s21-fcc-corner-contacts")
def fcc_corner_contacts(claim_id):
    """Contacts of a corner sphere of the lone FCC cell."""
    atoms = lattice.cell("fcc")
    z = contacts.coordination(atoms, contacts.find_contacts(atoms))
    corner = [s for s, g in enumerate(lattice.grid_coordinates(atoms).tolist()) if set(g) <= {0, 2}][0]
    return int(z[corner])


@lru_cache(maxsize=None)
def _fcc(element, rotation, with_gaps=False):
    return cells.uniaxial("fcc", element, rotation, fcc_gaps() if with_gaps else ())


def fcc_gaps():
    """Gaps between the corner spheres and the face centres of the faces normal to x (Section 2.1)."""
    atoms = lattice.cell("fcc")
    grid = lattice.grid_coordinates(atoms).tolist()
    corners = {s for s, g in enumerate(grid) if set(g) <= {0, 2}}
    face_x = {s for s, g in enumerate(grid) if g[0] in (0, 2) and g[1] == g[2] == 1}
    found = contacts.find_contacts(atoms)
    return tuple((int(i), int(j)) for i, j in zip(found.i, found.j) if {int(i), int(j)} & corners and {int(i), int(j)} & face_x)


@computes("s21-fcc-xi", "s21-fcc-xi-decimal", "appA-material-xi", "s21-fcc-gap-xi", "s21-fcc-gap-norot-xi")
def fcc_xi(claim_id):
    """xi from F11, rotation free (or prohibited, with gaps) against rotation prohibited."""
    element = "material" if claim_id == "appA-material-xi" else "lone"
    rotation = "prohibited" if claim_id == "s21-fcc-gap-norot-xi" else "free"
    with_gaps = claim_id in ("s21-fcc-gap-xi", "s21-fcc-gap-norot-xi")
    value = response.xi(response.wall_forces(_fcc(element, rotation, with_gaps))[0],
                        response.wall_forces(_fcc(element, "prohibited"))[0])
    return float(value) if claim_id == "s21-fcc-xi-decimal" else value


_FCC_FORCES = {
    "appA-lone-F11-rot": ("lone", 0), "appA-lone-F22-rot": ("lone", 1),
    "appA-material-F11-rot": ("material", 0), "appA-material-F22-rot": ("material", 1),
    "s21-fcc-rot-F11": ("material", 0), "s21-fcc-rot-F22": ("material", 1),
}


@computes(*_FCC_FORCES)
def fcc_rotation_forces(claim_id):
    """Wall forces of the FCC cell with rotation free."""
    element, axis = _FCC_FORCES[claim_id]
    return response.wall_forces(_fcc(element, "free"))[axis]


@computes("s21-fcc-rot-corner-count")
def fcc_rotating_spheres(claim_id):
    """How many spheres of the lone FCC cell rotate under uniaxial strain."""
    return len(response.rotating_spheres(_fcc("lone", "free")))


def _tetrahedron_contributions():
    sol = _fcc("lone", "free")
    T = cells.tetrahedron(sol)
    unknown = {T[4]: sympy.Matrix([0, R * theta2, R * theta3])}
    f = {}
    for a, b in [(1, 2), (1, 3), (2, 3), (2, 4), (3, 4), (1, 4)]:
        c = cells.contact_between(sol, T[a], T[b])
        f[a, b] = [cells.face_force_contribution(sol, c, k, unknown) for k in range(3)]
    M = sol.moment_on(T[4], unknown)
    balance = sympy.solve([M[1], M[2]], [theta2, theta3], dict=True)[0]
    return sol, T, f, balance


_APPENDIX_A = {
    "appA-eq-a1": ((1, 2), 0), "appA-eq-a2": ((1, 2), 1), "appA-eq-a3": ((1, 2), 2),
    "appA-eq-a5": ((2, 4), 0), "appA-eq-a6": ((2, 4), 1), "appA-eq-a7": ((2, 4), 2),
    "appA-eq-a8": ((3, 4), 0), "appA-eq-a9": ((3, 4), 1), "appA-eq-a10": ((3, 4), 2),
}


@computes(*_APPENDIX_A, "appA-eq-a4", "appA-eq-a11", "appA-eq-a12", "appA-eq-a13",
          "appA-moment-theta2", "appA-moment-theta3", "appA-dtheta1", "appA-disp",
          "appA-eq-a14", "appA-eq-a15", "appA-eq-a16")
def appendix_a(claim_id):
    """Appendix A's tetrahedron at the corner of the lone FCC cell: contributions, moment balance, totals."""
    sol, T, f, balance = _tetrahedron_contributions()
    if claim_id in _APPENDIX_A:
        pair, k = _APPENDIX_A[claim_id]
        return f[pair][k]
    if claim_id in ("appA-eq-a4", "appA-eq-a11"):
        return sympy.Matrix(f[(2, 3) if claim_id == "appA-eq-a4" else (1, 4)]).norm()
    if claim_id == "appA-disp":
        return sympy.simplify(sol.translation(T[1])[0] - sol.translation(T[2])[0])
    if claim_id == "appA-dtheta1":
        return sol.rotation(T[4])[0]
    if claim_id.startswith("appA-moment"):
        return R * balance[theta2 if claim_id.endswith("theta2") else theta3]
    solved = {k: [sympy.expand(x.subs(balance)) for x in v] for k, v in f.items()}
    if claim_id == "appA-eq-a12":
        return solved[2, 4][0]
    if claim_id == "appA-eq-a13":
        return solved[2, 4][2]
    k = {"appA-eq-a14": 0, "appA-eq-a15": 1, "appA-eq-a16": 2}[claim_id]
    other = {0: (1, 3), 1: (2, 3), 2: (2, 3)}[k]
    first = (1, 2) if k in (0, 1) else (1, 3)
    total = 2 * solved[first][k] + 2 * solved[other][k] + 4 * solved[2, 4][k] + 4 * solved[3, 4][k]
    return sympy.simplify(total - response.wall_forces(sol)[k]) == 0


@lru_cache(maxsize=None)
def _cell_moduli(kind, element, rotation):
    return cells.cubic_moduli(kind, element, rotation)


@computes("eq5-fcc-C1", "eq5-fcc-C2", "eq5-fcc-C3")
def fcc_eq5(claim_id):
    """The material element's moduli with rotation free, compared at the xi read off F11."""
    xi_material = fcc_xi("appA-material-xi")
    return _cell_moduli("fcc", "material", "free")[claim_id[-2:]], {"xi": xi_material}


@computes("s21-eq4star")
def fcc_eq4star(claim_id):
    """nu = F22 / (F11 + F22) of the lone cell with rotation, compared at alpha* = (11/15) alpha."""
    nu = response.poisson_ratio(response.wall_forces(_fcc("lone", "free"))).subs(K_t, alpha * K_n)
    return sympy.factor(nu), {"alpha_star": fcc_xi("s21-fcc-xi") * alpha}


# ---------------------------------------------------------------- Section 2.2: BCC with rotation
@lru_cache(maxsize=None)
def _bcc(rotation, axis=0):
    return cells.uniaxial("bcc", "lone", rotation, axis=axis)


@computes("eq7-bcc-xi", "s22-bcc-rot-nu", "s22-eq6star")
def bcc_uniaxial(claim_id):
    """xi and nu of the lone BCC cell, rotation free against prohibited."""
    F_free, F_prohibited = response.wall_forces(_bcc("free")), response.wall_forces(_bcc("prohibited"))
    xi_bcc = response.xi(F_free[0], F_prohibited[0])
    if claim_id == "eq7-bcc-xi":
        return xi_bcc
    nu = sympy.factor(response.poisson_ratio(F_free).subs(K_t, alpha * K_n))
    return (nu, {"alpha_star": xi_bcc * alpha}) if claim_id == "s22-eq6star" else nu


@computes("s22-bcc-no-tangential")
def bcc_no_tangential(claim_id):
    """No tangential relative displacement in any of the six strain modes, rotation free."""
    modes = [_bcc("free", axis) for axis in range(3)]
    modes += [cells.shear("bcc", "lone", "free", plane=p) for p in ((1, 2), (0, 2), (0, 1))]
    return all(v == sympy.zeros(3, 1) for m in modes for v in response.tangential_displacements(m))


@computes("eq7-bcc-C1", "eq7-bcc-C2", "eq7-bcc-C3")
def bcc_eq7(claim_id):
    """The BCC cell's moduli with rotation free, compared with Eq. (7) at xi = 0 (read off F11)."""
    return _cell_moduli("bcc", "material", "free")[claim_id[-2:]], {"xi": bcc_uniaxial("eq7-bcc-xi")}


# ---------------------------------------------------------------- Section 2.3: SC shear mechanisms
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
    from .symbols import Delta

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


@computes("s23-sc-strain", "s23-sc-delta-t", "s23-sc-moment", "s23-sc-stress-all", "s23-sc-stress-gap",
          "s23-sc-C3-all", "s23-sc-C3-gap", "fig7-sc-C3", "eq8-sc-C3")
def sc_shear(claim_id):
    """The SC cell's top layer moved by Delta, rotations free (Section 2.3, Figs. 6, 7)."""
    from .symbols import Delta, delta_t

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
        return C3, {"xi": response.xi(C3, _cell_moduli("sc", "material", "prohibited")["C3"])}
    return C3


@computes("s23-sc-C1-unchanged")
def sc_C1_unchanged(claim_id):
    """C1 along y, z unchanged by Fig. 7's gaps; along x those gaps close under compression."""
    gaps = sc_gaps("fig7")
    same = all(response.wall_forces(cells.uniaxial("sc", "material", "free", gaps, axis))[axis]
               == response.wall_forces(cells.uniaxial("sc", "material", "free", (), axis))[axis] for axis in (1, 2))
    compressed = cells.uniaxial("sc", "material", "free", (), 0)
    return same and all(compressed.translation(j)[0] - compressed.translation(i)[0] < 0 for i, j in gaps)


@computes("s23-xi-range")
def xi_range(claim_id):
    """Every xi of the FCC, BCC and SC cells lies in [0, 1]."""
    values = [v for el in ("lone", "material") for v in cells.xi_per_modulus("fcc", el).values()]
    values += list(cells.xi_per_modulus("bcc", "material").values())
    C3_ref = _cell_moduli("sc", "material", "prohibited")["C3"]
    values += [sympy.cancel(sc_shear(i) / C3_ref) for i in ("s23-sc-C3-all", "s23-sc-C3-gap", "fig7-sc-C3")]
    return all(0 <= v <= 1 for v in values)


@computes("s3-xi0-not-isotropic")
def xi0_not_isotropic(claim_id):
    """The Fig. 7 SC cell and the lone BCC cell with rotation violate C3 = (C1 - C2) / 2."""
    sc7 = cells.cubic_moduli("sc", "material", "free", sc_gaps("fig7"), axis=1)  # C1 measured along y
    bcc = _cell_moduli("bcc", "material", "free")
    return all(sympy.simplify(C["C3"] - (C["C1"] - C["C2"]) / 2) != 0 for C in (sc7, bcc))
# =============================================================================================
# Isotropic homogenization, Section 3 (issue #4): Eqs. (9)-(16) and what follows from them.
# =============================================================================================

import sympy  # noqa: E402

from . import contacts, homogenize, ledger, literature, tensors  # noqa: E402
from .symbols import D, K_n, R, alpha, alpha_star, beta, mu, xi  # noqa: E402

_PAIRS = [(kind, scheme) for kind in lattice.KINDS for scheme in homogenize.SCHEMES]


def _one_value(values, what):
    """The common value of a list of exact results (ValueError if they differ)."""
    first = values[0]
    if any(sympy.simplify(v - first) != 0 for v in values[1:]):
        raise ValueError(f"{what} differ: {values}")
    return first


@computes("s3-alpha-star")
def effective_alpha(claim_id):
    """The effective alpha of Eqs. (5), (7), (8) (the same for the three packings), in alpha = K_t/K_n."""
    values = [homogenize.effective_alpha(kind).subs(homogenize.K_t, alpha * K_n) for kind in lattice.KINDS]
    return sympy.simplify(_one_value(values, "the effective alphas of the three packings"))


@computes("s3-xi-limits")
def xi_limits(claim_id):
    """alpha* = xi alpha at xi = 1 and xi = 0, as the claim's text."""
    a = effective_alpha("s3-alpha-star")
    return f"xi = 1: alpha_star = {a.subs(xi, 1)}; xi = 0: alpha_star = {a.subs(xi, 0)}"


def kappa_over_beta_D2_Kn(kind, scheme):
    """kappa / (beta D^2 K_n) for the packing and scheme, beta from the ase lattice and D = 2R."""
    return sympy.simplify(homogenize.bulk_modulus(kind, scheme) / (contacts.contact_density(kind, R) * (2 * R) ** 2 * K_n))


@computes("eq9-kappa")
def bulk_modulus_eq9(claim_id):
    """kappa of every scheme and packing as beta D^2 K_n times the (common) computed factor."""
    factor = _one_value([kappa_over_beta_D2_Kn(kind, scheme) for kind, scheme in _PAIRS], "kappa/(beta D^2 K_n)")
    return factor * beta * D**2 * K_n


@computes("s3-kappa-indep-xi")
def kappa_independent_of_xi(claim_id):
    """True if no bulk modulus depends on xi (and K_n enters unchanged)."""
    return all(not homogenize.bulk_modulus(kind, scheme).has(xi) for kind, scheme in _PAIRS)


@computes("s3-xi-not-beta-only")
def xi_not_fixed_by_beta(claim_id):
    """True if kappa (which fixes beta) is free of xi while nu depends on xi, not on beta, for every scheme."""
    nu_free_of_beta = all(not homogenize.poisson_ratio_expression(k, s).has(beta)
                          for k, s in _PAIRS if s != "self-consistent")
    nu_free_of_beta &= all(not homogenize.self_consistent_relation(k).as_expr().has(beta) for k in lattice.KINDS)
    return kappa_independent_of_xi("s3-kappa-indep-xi") and nu_free_of_beta


@computes("eq10-voigt-nu")
def voigt_nu(claim_id):
    """The Voigt nu(alpha*), the same for FCC, BCC and SC."""
    return _one_value([homogenize.poisson_ratio_expression(k, "voigt") for k in lattice.KINDS], "the Voigt nu")


_REUSS = {"eq11-reuss-fcc": "fcc", "eq12-reuss-bcc": "bcc", "eq13-reuss-sc": "sc"}


@computes(*_REUSS)
def reuss_nu(claim_id):
    """The Reuss nu(alpha*) of the packing."""
    return homogenize.poisson_ratio_expression(_REUSS[claim_id], "reuss")


_SELF_CONSISTENT = {"eq14-sc-fcc": "fcc", "eq15-sc-bcc": "bcc", "eq16-sc-sc": "sc"}


@computes(*_SELF_CONSISTENT)
def self_consistent_inverse(claim_id):
    """The physical branch alpha*(nu) of the self-consistent condition of the packing."""
    return homogenize.self_consistent_inverse(_SELF_CONSISTENT[claim_id])


def nu_at_alpha_star(kind, scheme, value):
    """nu at a rational alpha*, exactly (closed forms, or the largest root of the Hershey-Kroner cubic)."""
    if scheme == "self-consistent":
        return homogenize.self_consistent_nu_exact(kind, value)
    return sympy.simplify(homogenize.poisson_ratio_expression(kind, scheme).subs(alpha_star, value))


@computes("s3-xi0-nu-half")
def nu_at_xi_zero(claim_id):
    """nu of Eqs. (12), (13), (16) at alpha* = 0 (their common value)."""
    values = [nu_at_alpha_star(k, s, 0) for k, s in (("bcc", "reuss"), ("sc", "reuss"), ("sc", "self-consistent"))]
    return _one_value(values, "nu at alpha* = 0 of Eqs. (12), (13), (16)")


@computes("s3-xi-lt1-raises-nu")
def mechanisms_raise_nu(claim_id):
    """True if every one of Eqs. (10)-(16) strictly decreases in alpha*, so alpha* = xi alpha < alpha raises nu."""
    return all(homogenize.is_decreasing(kind, scheme) for kind, scheme in _PAIRS)


@computes("s4-xi1-nu0-alpha1")
def nu_zero_at_alpha_one(claim_id):
    """True if all nine relations give nu = 0 exactly at alpha* = 1."""
    return all(nu_at_alpha_star(kind, scheme, 1) == 0 for kind, scheme in _PAIRS)


#: The relations the paper draws in Figs. 8 and 10: Voigt (10), Reuss SC (13), self-consistent BCC (15) and SC (16).
FIGURE_RELATIONS = (("fcc", "voigt"), ("sc", "reuss"), ("bcc", "self-consistent"), ("sc", "self-consistent"))


@computes("s4-xi-lt1-nu-pos")
def nu_positive_at_alpha_one(claim_id):
    """True if Eqs. (10), (13), (15), (16) decrease in alpha* and vanish at alpha* = 1, so nu > 0 for xi < 1."""
    return all(homogenize.is_decreasing(k, s) and nu_at_alpha_star(k, s, 1) == 0 for k, s in FIGURE_RELATIONS)


# =============================================================================================
# Section 5 (issue #4): Hertz-Mindlin, glass beads and quartz, Walton, Chang, Cambou.
# =============================================================================================

#: The grain Poisson's ratios Section 5 assumes (inputs): quartz nu_s ~ 0.3, glass nu_s ~ 0.2.
NU_S_QUARTZ, NU_S_GLASS = sympy.Rational(3, 10), sympy.Rational(2, 10)


def paper_input(claim_id):
    """A value the paper states and then uses as an input (alpha ~ 0.9, xi = 0.55, the measured 0.15), from the ledger."""
    return ledger.claim(claim_id).value


@computes("s5-hm-alpha")
def hertz_mindlin_alpha(claim_id):
    """K_t/K_n from the Hertz normal and Mindlin tangential stiffnesses of two equal spheres."""
    return literature.hertz_mindlin_alpha()


_HM_BOUNDS = {
    "s5-hm-alpha-min": (sympy.Integer(-1), sympy.Rational(1, 2), 0),
    "s5-hm-alpha-max-stable": (sympy.Integer(-1), sympy.Rational(1, 2), 1),
    "s5-hm-alpha-max-nonneg": (sympy.Integer(0), sympy.Rational(1, 2), 1),
}


@computes(*_HM_BOUNDS)
def hertz_mindlin_bound(claim_id):
    """The smallest or largest Hertz-Mindlin alpha over the grain Poisson's ratio range."""
    low, high, which = _HM_BOUNDS[claim_id]
    return literature.hertz_mindlin_alpha_range(low, high)[which]


@computes("s5-quartz-alpha", "s5-glass-alpha")
def hertz_mindlin_alpha_of(claim_id):
    """The Hertz-Mindlin alpha of quartz (nu_s = 0.3) or glass (nu_s = 0.2), as a float."""
    nu_grain = NU_S_QUARTZ if claim_id == "s5-quartz-alpha" else NU_S_GLASS
    return float(literature.hertz_mindlin_alpha().subs(literature.nu_s, nu_grain))


def figure_predictions(xi_value, alpha_value):
    """nu of Eqs. (10), (13), (15), (16) at alpha* = xi alpha, floats."""
    a = float(xi_value) * float(alpha_value)
    return [homogenize.poisson_ratio(kind, scheme, a) for kind, scheme in FIGURE_RELATIONS]


@computes("s5-glass-xi1-nu", "s5-glass-xi1-nu-lo", "s5-xi055-nu-lo", "s5-xi055-nu-hi")
def glass_bead_prediction(claim_id):
    """The highest or lowest of the four predictions at the glass-bead alpha ~ 0.9, with xi = 1 or xi = 0.55."""
    xi_value = 1 if claim_id.startswith("s5-glass-xi1") else paper_input("s4-xi-spec3")
    values = figure_predictions(xi_value, paper_input("s5-glass-alpha"))
    return min(values) if claim_id.endswith("-lo") else max(values)


@computes("s5-seven-times")
def seven_times(claim_id):
    """True if the measured 0.15 exceeds seven times each of the four xi = 1 predictions at alpha ~ 0.9."""
    measured = paper_input("s5-glass-exp-nu")
    return all(measured / v > 7 for v in figure_predictions(1, paper_input("s5-glass-alpha")))


def xi_through_point(kind, scheme, alpha_value, nu_value):
    """The xi that puts the relation through (alpha, nu): alpha* from the inverse, divided by alpha."""
    if scheme == "self-consistent":
        a_star = homogenize.self_consistent_alpha_star(kind, nu_value)
    else:
        roots = sympy.solve(homogenize.poisson_ratio_expression(kind, scheme) - sympy.nsimplify(nu_value), alpha_star)
        a_star = max(float(r) for r in roots if r.is_real and r >= 0)
    return a_star / float(alpha_value)


@computes("s5-xi-fit-glass")
def xi_fits_glass(claim_id):
    """True if each of Eqs. (10), (13), (15), (16) passes through the glass-bead point for some 0 <= xi <= 1."""
    point = (paper_input("s5-glass-alpha"), paper_input("s5-glass-exp-nu"))
    return all(0 <= xi_through_point(k, s, *point) <= 1 for k, s in FIGURE_RELATIONS)


@computes("s5-walton-eq10", "s5-cambou-voigt")
def uniform_strain_is_eq10(claim_id):
    """True if the uniform-strain average over isotropic contacts equals Eq. (10) at xi = 1."""
    voigt_at_xi_1 = voigt_nu("eq10-voigt-nu").subs(alpha_star, alpha)
    return sympy.simplify(literature.isotropic_kinematic_poisson_ratio() - voigt_at_xi_1) == 0


@computes("s4-chang-nu0")
def chang_nu_zero(claim_id):
    """True if both hypotheses at K_t = K_n give no lateral response for a generic fabric, and Eqs. (10), (13) vanish."""
    kinematic_nu, kinematic_C1122, static_nu = literature.chang_poisson_ratios_at_alpha_one()
    isotropic = all(nu_at_alpha_star(k, s, 1) == 0 for k, s in (("sc", "voigt"), ("sc", "reuss")))
    return kinematic_nu == 0 and kinematic_C1122 == 0 and static_nu == 0 and isotropic


@computes("eq17-cambou-force")
def eq17_is_the_equilibrium_family(claim_id):
    """True if Eq. (17) is linear and isotropic and is the representation form with <f n> = sigma/3, a = mu."""
    a, b, c = literature.equilibrium_family()
    n = tensors.unit_vector_symbols()
    sigma = literature.symmetric_stress()
    same = (literature.representation_force(sigma, n, a, b, c) - literature.cambou_force(sigma, n)).expand()
    return literature.cambou_force_is_isotropic_and_linear() and same == sympy.zeros(3, 1)


@computes("eq18-equilibrium")
def eq18_constant(claim_id):
    """c in beta D <f n> = c sigma for the printed Eq. (17) forces (Eq. 18 needs c = 1)."""
    return literature.cambou_normalization()


@computes("eq19-cambou-nu")
def cambou_nu(claim_id):
    """Eq. (19) from the complementary energy of the Eq. (17) forces."""
    return literature.cambou_poisson_ratio()


@computes("s5-cambou-mu1-eq13")
def cambou_mu_one(claim_id):
    """True if Eq. (19) at mu = 1 equals the Reuss SC Eq. (13) at xi = 1."""
    reuss_sc = reuss_nu("eq13-reuss-sc").subs(alpha_star, alpha)
    return sympy.simplify(cambou_nu("eq19-cambou-nu").subs(mu, 1) - reuss_sc) == 0


@computes("s5-cambou-mu-lt1")
def cambou_positive_at_alpha_one(claim_id):
    """True if Eq. (19) at alpha = 1 is positive for every mu < 1 (its only real zero is mu = 1)."""
    at_one = sympy.factor(cambou_nu("eq19-cambou-nu").subs(alpha, 1))
    top, bottom = sympy.fraction(at_one)
    zeros_top = sympy.Poly(top, mu).real_roots()
    zeros_bottom = sympy.Poly(bottom, mu).real_roots()
    sign_below = sympy.sign(at_one.subs(mu, 0))
    return set(zeros_top) == {1} and not zeros_bottom and sign_below == 1


_DEVIATORIC = {"s5-cambou-devfrac-mu1": 1, "s5-cambou-devfrac-mu0": 0}


@computes(*_DEVIATORIC)
def normal_deviatoric_fraction(claim_id):
    """The fraction of a deviatoric stress carried by the normal contact forces at mu = 1 or mu = 0."""
    return literature.normal_deviatoric_fraction().subs(mu, _DEVIATORIC[claim_id])


from . import computed_dem  # noqa: E402,F401  (registers its claims)
from . import computed_arrays  # noqa: E402,F401  (registers its claims)
from . import computed_packings  # noqa: E402,F401  (registers its claims)
from . import computed_measurements  # noqa: E402,F401  (registers its claims)
