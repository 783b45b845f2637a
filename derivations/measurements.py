"""Section 4 redone on our own random specimens: nu(alpha) with rotation free and prohibited, rotations, slip.

Each specimen (``packing``: a configuration at a radius growth g, rattlers
removed) is loaded in uniaxial strain three times, along x, y and z: the high
wall of that axis moves inward by 1 (a box; the other five walls stay fixed)
or the mean strain of that axis is -1 (periodic). This is Part I's Eq. (44)
test: nu = d sigma_lateral / (d sigma_lateral + d sigma_axial), one value for
each of the two lateral directions (the paper's nu_1 and nu_2), so six values
per alpha. The walls are the cube's faces, of equal area, so forces stand for
stresses.

The response is the linear, quasi-static one of the sparse solver (``solve.Problem``) (the DEM in its
small-strain limit): every contact of the specimen is a pair of springs K_n,
K_t = alpha K_n, its normal along the centre line and the contact point R
from each centre (LAMMPS's lever arm, also for overlapping spheres); the
initial contact forces K_n (2R - d) of the grown radii enter only the slip
check, not the stiffness (no geometric stiffness; the grown state is not
brought to equilibrium).

    python -m derivations.measurements --rebuild-cache      # every stored specimen (about an hour)
    python -m derivations.measurements --rebuild-cache --only box-3430-s1
"""
import argparse
import json
import math
import os
import sys
import time
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import numpy as np
import scipy.optimize
import scipy.sparse as sp
import scipy.stats
import sympy
from scipy.sparse.csgraph import connected_components

from . import arrays, boundary, homogenize, literature, packing, solve, stiffness
from . import contacts as _contacts
from .symbols import alpha as alpha_symbol
from .symbols import mu as mu_symbol

CACHE_FILE = Path(__file__).with_name("data") / "cache" / "measurements.json"
ROTATIONS_FILE = Path(__file__).with_name("data") / "cache" / "rotations.npz"

#: The alphas = K_t / K_n of every sweep: 0 to 2 in steps of 0.1 (as the arrays of Section 2).
ALPHAS = arrays.ALPHAS
#: The alphas the internal parameter xi (and Cambou's mu) is fitted over: 0 < alpha <= 1.
FIT_ALPHAS = tuple(a for a in ALPHAS if 0 < a <= 1.0)
#: The friction coefficient of the slip check (stated by the book; the paper does not give its value).
FRICTION = 0.5
#: The radius growths measured on the 29 660-sphere configurations (all eight on the 3430-sphere ones).
LARGE_GROWTHS = (0.005, 0.02, 0.05, 0.12)
#: The four curves of Fig. 8: equation -> (packing, homogenization scheme) of ``homogenize.poisson_ratio``.
CURVES = {"10": ("fcc", "voigt"), "13": ("sc", "reuss"), "15": ("bcc", "self-consistent"), "16": ("sc", "self-consistent")}
#: The growth whose per-sphere rotations are stored for the picture of Fig. 9.
FIG9_GROWTH = 0.02
#: The configurations that stand for the paper's Specimens 1-6 (three of 3430 spheres, three of 29 660, in a box).
SIX = ("box-3430-s1", "box-3430-s2", "box-3430-s3", "box-29660-s1", "box-29660-s2", "box-29660-s3")


# ------------------------------------------------------------------ the loads


def specimen_atoms(name, g):
    """The mechanical network of configuration ``name`` at radius growth g (``packing.to_atoms``)."""
    return packing.to_atoms(packing.specimen(name, g))


def uniaxial_problems(atoms, rotation="free"):
    """Uniaxial strain along x, y and z of one specimen: three ``solve.Problem`` sharing one factorisation."""
    boundary.check_rotation(rotation)
    found = packing.atoms_contacts(atoms)
    asm = stiffness.assemble(_contacts.network(atoms, found=found))
    if atoms.pbc.all():
        problems = [solve.periodic_problem(atoms, axis=k, rotation=rotation, assembly=asm) for k in range(3)]
    else:
        problems = [solve.uniaxial_problem(atoms, axis=k, rotation=rotation, assembly=asm) for k in range(3)]
    return solve.share_regimes(problems)


def solve_all(problems, alphas=ALPHAS):
    """The solutions of each problem at each alpha, [problem][alpha], and the reason alpha = 0 failed (or None).

    alpha > 0 in one Krylov sweep. At alpha = 0 (frictionless) a jammed
    specimen's network is hypostatic (fewer contacts than free translations):
    the walls move it without stressing it, and the solver either returns wall
    forces at round-off level (``poisson_ratios`` leaves those out) or its
    zero-energy-mode check trips on that round-off; then the error is returned
    as the reason and the alpha = 0 solutions are None, never a NaN.
    """
    alphas = [stiffness.check_alpha(a) for a in alphas]
    positive = [a for a in alphas if a > 0]
    failed = None
    try:
        swept = solve.krylov_sweep(problems, positive) if positive else [[] for _ in problems]
        out = []
        for p, solutions in zip(problems, swept):
            by_alpha = dict(zip(positive, solutions))
            row = []
            for a in alphas:
                if a > 0:
                    row.append(by_alpha[a])
                    continue
                try:
                    row.append(p.solve(a))
                except ValueError as error:
                    if "zero-energy mode" not in str(error):
                        raise
                    failed = f"alpha = 0: {error}"
                    row.append(None)
            out.append(row)
        return out, failed
    finally:
        for p in problems:
            p.free_memory()


def wall_forces(solutions):
    """(3 loads, n_alpha, 3) nested list of the wall forces (or periodic stresses); None where no solution exists."""
    return [[None if s is None else list(s.wall_forces()) for s in row] for row in solutions]


def lateral_poisson_ratios(forces):
    """(3 loads, 2 lateral, n_alpha) nu = F_lat / (F_lat + F_axial) (Part I Eq. 44) from ``wall_forces``."""
    F = np.asarray(forces, float)
    out = np.empty((3, 2, F.shape[1]))
    for k in range(3):
        for m, lat in enumerate(((k + 1) % 3, (k + 2) % 3)):
            out[k, m] = F[k, :, lat] / (F[k, :, lat] + F[k, :, k])
    return out


# ------------------------------------------------------------------ rotations (Fig. 9)


def rotation_magnitudes(solution):
    """|R theta| of every sphere (the quasi-static counterpart of the paper's angular speed Omega)."""
    return np.linalg.norm(solution.rotations, axis=1)


def max_over_rms(values):
    """<Omega>_max / <Omega>_avg of Section 4: the largest value over the root-mean-square over all particles."""
    values = np.asarray(values, float)
    rms = math.sqrt(float(np.mean(values**2)))
    if rms == 0:
        raise ValueError("every rotation is zero: the ratio max / rms is undefined (is rotation prohibited?)")
    return float(values.max() / rms)


def clustering(magnitudes, i, j, factor=2.0, shuffles=200, seed=0):
    """Do the spheres rotating more than ``factor`` x rms touch each other more often than chance?

    Returns the number of such spheres, the fraction of them with a contact
    to another one, the same fraction averaged over ``shuffles`` random
    relabellings (seeded), its largest value over them, and the size of the
    largest contact-connected cluster of such spheres.
    """
    m = np.asarray(magnitudes, float)
    rms = math.sqrt(float(np.mean(m**2)))
    fast = m > factor * rms

    def neighbour_fraction(mask):
        touching = np.zeros(len(mask), bool)
        both = mask[i] & mask[j]
        touching[i[both]] = touching[j[both]] = True
        return float(touching[mask].mean()) if mask.any() else 0.0

    rng = np.random.default_rng(seed)
    shuffled = [neighbour_fraction(rng.permutation(fast)) for _ in range(shuffles)]
    keep = fast[i] & fast[j]
    graph = sp.coo_matrix((np.ones(int(keep.sum())), (i[keep], j[keep])), shape=(len(m), len(m)))
    _, labels = connected_components(graph, directed=False)
    largest = int(np.bincount(labels[fast]).max()) if fast.any() else 0
    return {"count": int(fast.sum()), "neighbour_fraction": neighbour_fraction(fast),
            "neighbour_fraction_random": float(np.mean(shuffled)), "neighbour_fraction_random_max": float(max(shuffled)),
            "largest_cluster": largest}


# ------------------------------------------------------------------ slip


def initial_normal_forces(atoms, contacts):
    """K_n (2R - d) of every contact (K_n = 1): the compression of the grown radii, zero for a touching pair."""
    d = np.linalg.norm(contacts.branch, axis=1)
    return np.clip(2 * float(atoms.info["R"]) - d, 0.0, None)


def contact_increments(solution):
    """(d_n, |d_t|) of every contact: the compressive normal and the tangential force per unit load of a solution."""
    f = solution.contact_forces()
    n = solution.problem.assembly.normals
    fn = np.einsum("mi,mi->m", f, n)
    return -fn, np.linalg.norm(f - fn[:, None] * n, axis=1)


def slip_free_displacement(dn, dt, f0, friction=FRICTION):
    """The largest wall displacement delta for which no contact slips or opens (Coulomb, coefficient ``friction``),
    and how many contacts limit it.

    With the contact's initial compression f0 and its increments per unit
    delta, d_n (compressive) and |d_t|, a contact holds while
    delta |d_t| <= friction (f0 + delta d_n); so delta* = min friction f0 / (|d_t| - friction d_n)
    over the contacts with |d_t| > friction d_n (infinite if there are none).
    A contact with f0 = 0 (touching within the contact tolerance) among those makes delta* = 0.
    """
    dn, dt, f0 = (np.asarray(v, float) for v in (dn, dt, f0))
    critical = dt > friction * dn
    if not critical.any():
        return math.inf, 0
    limits = friction * f0[critical] / (dt[critical] - friction * dn[critical])
    return float(limits.min()), int(critical.sum())


def slip_check(atoms, rotation="free", friction=FRICTION, alpha=1.0):
    """The slip check of one specimen under the z load: the strain up to which no *compressed* contact slips or
    opens, and the number of touching contacts (f0 = 0, within the contact tolerance) that would at once."""
    f0 = initial_normal_forces(atoms, packing.atoms_contacts(atoms))
    problem = uniaxial_problems(atoms, rotation)[2]
    try:
        dn, dt = contact_increments(problem.solve(alpha))
    finally:
        problem.free_memory()
    loaded = f0 > 0
    slips_at_once = ~loaded & (dt > friction * dn)
    delta, critical = slip_free_displacement(dn[loaded], dt[loaded], f0[loaded], friction)
    height = 1.0 if atoms.pbc.all() else float(np.diff(atoms.info["wall_planes"], axis=1).ravel()[2])
    return {"strain": delta / height, "critical": critical, "loaded": int(loaded.sum()),
            "touching": int((~loaded).sum()), "touching_slip": int(slips_at_once.sum()),
            "slip_free_strain": 0.0 if slips_at_once.any() else delta / height}


def measure(name, g, alphas=ALPHAS):
    """Everything Section 4 measures on one specimen, as a JSON-ready dict (wall forces, rotations, clusters)."""
    atoms = specimen_atoms(name, g)
    contacts = packing.atoms_contacts(atoms)
    row = {"name": name, "g": g, "spheres": len(atoms), "contacts": len(contacts), "alphas": list(alphas)}
    unit = list(alphas).index(1.0)
    for rotation in ("free", "prohibited"):
        start = time.perf_counter()
        problems = uniaxial_problems(atoms, rotation)
        row[f"mechanisms_{rotation}"] = int(problems[0].mechanisms(1.0).count)
        solutions, failed = solve_all(problems, alphas)
        row[f"forces_{rotation}"] = wall_forces(solutions)
        row[f"alpha0_failure_{rotation}"] = failed
        if rotation == "free":  # rotations at alpha = 1: per load, and per sphere under the z load
            magnitudes = [rotation_magnitudes(solutions[k][unit]) for k in range(3)]
            row["_magnitudes"] = magnitudes[2]
            row["omega_ratio"] = [max_over_rms(m) for m in magnitudes]
            row["clusters"] = {str(f): clustering(magnitudes[2], contacts.i, contacts.j, f) for f in (2.0, 5.0, 10.0)}
        row[f"seconds_{rotation}"] = round(time.perf_counter() - start, 1)
    return row


def specimens_to_measure():
    """(configuration, g) of every measured specimen: all growths of the 3430-sphere ones, ``LARGE_GROWTHS`` of the others."""
    out = []
    for name, (n, _, _) in packing.CONFIGURATIONS.items():
        out += [(name, g) for g in (packing.GROWTHS if n < 10000 else LARGE_GROWTHS)]
    return out


def key(name, g):
    return f"{name}-g{g:g}"


@contextmanager
def _locked(path):
    """An exclusive lock on ``path``.lock: runs of the cache rebuild in parallel do not lose each other's updates."""
    import fcntl

    with open(f"{path}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def _replace(path, write):
    """Write through a temporary file and rename it over ``path`` (atomic: a reader never sees half a file)."""
    tmp = Path(f"{path}.tmp{os.getpid()}")
    write(tmp)
    os.replace(tmp, path)


def rebuild_cache(only=None, path=CACHE_FILE, progress=None, resume=False):
    """Measure every specimen (or the named configurations') and write the cache (merging with what is there).

    ``resume``: skip the specimens the cache already holds.
    """
    path = Path(path)
    data = json.loads(path.read_text()) if path.exists() else {"alphas": list(ALPHAS), "specimens": {}}
    unknown = sorted(set(only or ()) - set(packing.CONFIGURATIONS))
    if unknown:
        raise ValueError(f"unknown configurations {unknown}: stored are {', '.join(packing.CONFIGURATIONS)}")
    todo = [(n, g) for n, g in specimens_to_measure() if not only or n in only]
    if resume:
        todo = [(n, g) for n, g in todo if key(n, g) not in data["specimens"]]
    for name, g in (progress or (lambda x: x))(todo):
        if resume and path.exists() and key(name, g) in json.loads(path.read_text())["specimens"]:
            continue  # another run measured it meanwhile
        row = measure(name, g)
        magnitudes = row.pop("_magnitudes")
        with _locked(path):
            if g == FIG9_GROWTH:
                store_rotations(key(name, g), magnitudes)
            data = json.loads(path.read_text()) if path.exists() else data  # merge with what another run wrote
            data["specimens"][key(name, g)] = row
            _replace(path, lambda tmp: tmp.write_text(json.dumps(data, indent=0) + "\n"))
        print(f"{key(name, g)}: {data['specimens'][key(name, g)]['seconds_free']} s free", file=sys.stderr)
    return data


def store_rotations(name, magnitudes, path=ROTATIONS_FILE):
    """Add one specimen's |R theta| (z load, alpha = 1, rotation free; float32) to the npz of Fig. 9."""
    path = Path(path)
    stored = dict(np.load(path)) if path.exists() else {}
    stored[name] = np.asarray(magnitudes, np.float32)
    _replace(path, lambda tmp: np.savez_compressed(open(tmp, "wb"), **stored))


def stored_rotations(name, g, path=ROTATIONS_FILE):
    """The stored |R theta| of a specimen's spheres (z load, alpha = 1, rotation free), in ``to_atoms`` order."""
    with np.load(path) as stored:
        if key(name, g) not in stored:
            raise KeyError(f"no stored rotations for {key(name, g)!r}: stored are {sorted(stored)}")
        return stored[key(name, g)].astype(float)


@lru_cache(maxsize=None)
def _cache(path=CACHE_FILE):
    if not Path(path).exists():
        raise FileNotFoundError(f"{path} is missing: run python -m derivations.measurements --rebuild-cache")
    return json.loads(Path(path).read_text())


def cached(name, g, path=CACHE_FILE):
    """The stored measurement of one specimen (KeyError naming it if it was never measured)."""
    rows = _cache(path)["specimens"]
    if key(name, g) not in rows:
        raise KeyError(f"specimen {key(name, g)!r} is not in {Path(path).name}: measured are {sorted(rows)}")
    return rows[key(name, g)]


def measured(path=CACHE_FILE):
    """Every stored measurement, in the order of ``specimens_to_measure`` (those present)."""
    rows = _cache(path)["specimens"]
    return [rows[key(n, g)] for n, g in specimens_to_measure() if key(n, g) in rows]


def statistics(name, g):
    """The stored statistics of the specimen (beta D^3, coordination, ...) from ``packing``'s index."""
    for row in packing.stored_specimens():
        if row["configuration"] == name and row["g"] == g:
            return row
    raise KeyError(f"no statistics for {name} at g = {g}")


# ------------------------------------------------------------------ Poisson's ratio and the fits


def poisson_ratios(row, rotation="free"):
    """(alphas, nu) with nu of shape (6, n_alpha): the six lateral ratios of the stored measurement.

    The alphas at which the specimen carries no stress (``stressed``: alpha = 0
    of a hypostatic frictionless network) are left out.
    """
    a = np.array(row["alphas"])
    use = stressed(row, rotation)
    forces = row[f"forces_{rotation}"]
    F = np.array([[forces[k][m] for m in np.where(use)[0]] for k in range(3)], float)
    return a[use], lateral_poisson_ratios(F).reshape(6, -1)


#: Wall forces below this fraction of the sweep's largest are round-off: the network carries no stress there.
NO_STRESS = 1e-8


def stressed(row, rotation="free"):
    """Per alpha: did every load find an equilibrium that stresses the specimen? (False at alpha = 0 of a hypostatic
    frictionless network: no solution, or wall forces below ``NO_STRESS`` of the largest.)"""
    forces = row[f"forces_{boundary.check_rotation(rotation)}"]
    scale = max(abs(f) for load in forces for at in load if at is not None for f in at)
    return np.array([all(forces[k][m] is not None and max(abs(f) for f in forces[k][m]) > NO_STRESS * scale
                         for k in range(3)) for m in range(len(row["alphas"]))])


def curve(equation, alphas, xi):
    """nu of Eq. (10), (13), (15) or (16) at each alpha with internal parameter xi (alpha* = xi alpha)."""
    if equation not in CURVES:
        raise ValueError(f"equation {equation!r}: allowed are {', '.join(CURVES)} (Eqs. 10, 13, 15, 16)")
    if not xi >= 0:
        raise ValueError(f"xi = {xi!r} must be >= 0")
    kind, scheme = CURVES[equation]
    return np.array([homogenize.poisson_ratio(kind, scheme, xi * float(a)) for a in alphas])


@lru_cache(maxsize=1)
def _cambou():
    return sympy.lambdify((alpha_symbol, mu_symbol), literature.cambou_poisson_ratio(), "numpy")


def cambou(alphas, mu):
    """nu of Cambou et al.'s static localization, Eq. (19), at each alpha (0 <= mu <= 1)."""
    if not 0 <= mu <= 1:
        raise ValueError(f"mu = {mu!r}: Cambou's mu lies in 0 <= mu <= 1")
    return np.asarray(_cambou()(np.asarray(alphas, float), float(mu)), float)


def _fit(model, alphas, nu, bounds):
    a = np.asarray(alphas, float)
    target = np.asarray(nu, float).reshape(-1, len(a)).mean(axis=0)

    def rms(p):
        return math.sqrt(float(np.mean((model(a, p) - target) ** 2)))

    best = scipy.optimize.minimize_scalar(rms, bounds=bounds, method="bounded", options={"xatol": 1e-7})
    return float(best.x), rms(best.x)


def fit_xi(equation, alphas, nu):
    """(xi, rms residual): least squares of the curve to the mean of the measured ratios, 0 <= xi <= 2."""
    return _fit(lambda a, x: curve(equation, a, x), alphas, nu, (0.0, 2.0))


def fit_mu(alphas, nu):
    """(mu, rms residual): least squares of Eq. (19) to the mean of the measured ratios, 0 <= mu <= 1."""
    return _fit(cambou, alphas, nu, (0.0, 1.0))


def fit_range(row, rotation="free", alphas=FIT_ALPHAS):
    """The measured (alphas, nu (6, n)) restricted to the fitting alphas."""
    a, nu = poisson_ratios(row, rotation)
    use = np.isin(np.round(a, 10), np.round(alphas, 10))
    return a[use], nu[:, use]


def fits(row, rotation="free"):
    """xi and rms residual for each of Eqs. (10), (13), (15), (16), and Cambou's mu (Eq. 19), over ``FIT_ALPHAS``."""
    a, nu = fit_range(row, rotation)
    out = {eq: fit_xi(eq, a, nu) for eq in CURVES}
    out["19"] = fit_mu(a, nu)
    return out


def line_fit(x, y):
    """(slope, intercept, R^2) of the least-squares line y = slope x + intercept (Eq. 20)."""
    res = scipy.stats.linregress(np.asarray(x, float), np.asarray(y, float))
    return float(res.slope), float(res.intercept), float(res.rvalue**2)


# ------------------------------------------------------------------ across the specimens


def six(g=FIG9_GROWTH):
    """The stored measurements of our six specimens (``SIX``) at radius growth g: the paper's Specimens 1-6 stand-ins."""
    return [cached(name, g) for name in SIX]


def summary(row):
    """One specimen in numbers: beta D^3, the fits of Eqs. (10), (13), (15), (16), (19), nu at alpha = 1, rotations."""
    if row is _cache()["specimens"].get(key(row["name"], row["g"])):
        return dict(_stored_summary(row["name"], row["g"]))  # a stored measurement: fitted once
    return _summary(row)


@lru_cache(maxsize=None)
def _stored_summary(name, g):
    return _summary(cached(name, g))


def _summary(row):
    stats = statistics(row["name"], row["g"])
    out = {"name": row["name"], "g": row["g"], "spheres": row["spheres"], "size": stats["n"],
           "beta_D3": stats["beta_D3"], "beta_D3_core": stats["beta_D3_core"], "z": stats["z_network"]}
    for eq, (value, rms) in fits(row).items():
        out[f"fit_{eq}"], out[f"rms_{eq}"] = value, rms
    out["best"] = min(CURVES, key=lambda eq: out[f"rms_{eq}"])
    a, nu = poisson_ratios(row)
    at_1 = nu[:, list(np.round(a, 10)).index(1.0)]
    out["nu_1_mean"], out["nu_1_min"] = float(at_1.mean()), float(at_1.min())
    out["nu_1_spread"] = float(at_1.max() - at_1.min())
    out["nu_spread"] = float(np.max(nu.max(axis=0) - nu.min(axis=0)))
    out["nu12_gap"] = float(np.max(np.abs(nu[0::2] - nu[1::2])))
    out["omega_ratio"] = float(row["omega_ratio"][2])
    return out


def discrepancy(row, equation, alphas=FIT_ALPHAS):
    """nu measured (mean of six) minus the curve with xi = 1, at each fitting alpha (rotation free)."""
    a, nu = fit_range(row, "free", alphas)
    return a, nu.mean(axis=0) - curve(equation, a, 1.0)


def prior_models_rms(row, alphas=FIT_ALPHAS):
    """rms misfit of the prior models with rotation: Walton / Chang kinematic (Eq. 10, xi = 1), Chang static (Eq. 13,
    xi = 1), and Cambou with its best mu (Eq. 19)."""
    a, nu = fit_range(row, "free", alphas)
    target = nu.mean(axis=0)
    out = {name: math.sqrt(float(np.mean((curve(eq, a, 1.0) - target) ** 2)))
           for name, eq in (("walton / chang kinematic", "10"), ("chang static", "13"))}
    out["cambou (best mu)"] = fit_mu(a, nu)[1]
    return out


# ------------------------------------------------------------------ the claims of Section 4, on our specimens
#: "Roughly on top of one another": nu_1 and nu_2 of one load differ by at most this (the width of Fig. 8's markers).
NU12_LIMIT = 0.02
#: A "strong" correlation of xi with beta D^3 (Section 5): R^2 at least this.
STRONG_R2 = 0.8
#: "No correlation": the two-sided p-value of Pearson's r exceeds this.
NO_CORRELATION_P = 0.05


def box_rows():
    """The measurements of every box specimen (both sizes, every growth measured)."""
    return [row for row in measured() if statistics(row["name"], row["g"])["container"] == "box"]


def eq15_fits_best(rows):
    """Is Eq. (15) the best of Eqs. (10), (13), (15), (16) (least rms misfit, fitted xi) on every specimen?"""
    return all(summary(r)["best"] == "15" for r in rows)


def nu_significantly_positive_at_1(rows):
    """nu(alpha = 1) > 0 in every direction and its mean above the spread between directions, for every specimen."""
    return all(s["nu_1_min"] > 0 and s["nu_1_mean"] > s["nu_1_spread"] for s in map(summary, rows))


def discrepancy_grows(rows):
    """Does (measured nu) - (xi = 1 curve) grow with alpha over the fitting alphas, for all four curves and specimens?"""
    return all(np.all(np.diff(discrepancy(r, eq)[1]) > 0) for r in rows for eq in CURVES)


def rotation_effect_grows(rows):
    """Does the part of nu due to rotation, nu (rotation free) - nu (prohibited), grow with alpha on every specimen?"""
    return all(np.all(np.diff(fit_range(r, "free")[1].mean(axis=0) - fit_range(r, "prohibited")[1].mean(axis=0)) > 0)
               for r in rows)


def nu1_nu2_close(rows, limit=NU12_LIMIT):
    """Do nu_1 and nu_2 of one load differ by at most ``limit`` at every alpha on most (over half) of the specimens?"""
    return sum(summary(r)["nu12_gap"] <= limit for r in rows) > len(rows) / 2


def chang_not_upper_bound(rows):
    """Does the measured nu exceed Chang et al.'s static result (Eq. 13 with xi = 1) at some alpha, on every specimen?"""
    return all(np.any(nu.mean(axis=0) > curve("13", a, 1.0)) for a, nu in map(fit_range, rows))


def prior_models_miss(rows):
    """Is every prior model (Walton, Chang kinematic and static, Cambou's best mu) farther from the data than the
    best of the present curves with fitted xi, on every specimen?"""
    return all(min(prior_models_rms(r).values()) > min(summary(r)[f"rms_{eq}"] for eq in CURVES) for r in rows)


def cambou_cannot_match(rows):
    """Is Eq. (19) with its best mu farther from the data than Eq. (15) with its best xi, on every specimen?"""
    return all(summary(r)["rms_19"] > summary(r)["rms_15"] for r in rows)


def omega_exceeds_10(rows):
    """Does <Omega>_max / <Omega>_avg (z load, as everywhere) exceed 10 on some specimen?"""
    return any(summary(r)["omega_ratio"] > 10 for r in rows)


def omega_xi_correlation(rows):
    """(Pearson r, two-sided p) of <Omega>_max / <Omega>_avg (z load) against the Eq. (15) xi over the specimens."""
    x, y = [summary(r)["omega_ratio"] for r in rows], [summary(r)["fit_15"] for r in rows]
    if len(rows) < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        raise ValueError(f"a correlation needs at least 3 specimens with varying values ({len(rows)} given)")
    res = scipy.stats.pearsonr(x, y)
    return float(res.statistic), float(res.pvalue)


def by_size(rows):
    """The rows grouped by specimen size, {3430: [...], 29660: [...]} (the rotation ratio grows with size)."""
    out = {}
    for r in rows:
        out.setdefault(statistics(r["name"], r["g"])["n"], []).append(r)
    return out


def omega_uncorrelated_with_xi(rows, p=NO_CORRELATION_P):
    """No significant correlation of the rotation ratio with xi (Pearson p above ``p``) within each specimen size?"""
    return all(omega_xi_correlation(group)[1] > p for group in by_size(rows).values())


def fast_spheres_cluster(rows):
    """On every specimen, do the spheres rotating > 2 x rms touch one another more often than in any of the seeded
    random relabellings?"""
    return all(r["clusters"]["2.0"]["neighbour_fraction"] > r["clusters"]["2.0"]["neighbour_fraction_random_max"]
               for r in rows)


def xi_beta_points(rows, equation="15"):
    """(beta D^3, xi) of every specimen: the points of Fig. 12."""
    s = [summary(r) for r in rows]
    return np.array([x["beta_D3"] for x in s]), np.array([x[f"fit_{equation}"] for x in s])


def eq20_line(rows, equation="15"):
    """(slope, intercept, R^2) of xi against beta D^3 over the specimens (Eq. 20)."""
    return line_fit(*xi_beta_points(rows, equation))


def size_deviation(rows, equation="15"):
    """How far the 29 660-sphere specimens' xi lie from the line fitted to the 3430-sphere ones, in units of that
    line's rms residual: (largest |deviation| / rms residual)."""
    groups = by_size(rows)
    small, large = groups[min(groups)], groups[max(groups)] if len(groups) > 1 else []
    if len(small) < 3 or not large:
        raise ValueError(f"need at least 3 small and 1 large specimen ({len(small)} and {len(large)} given)")
    x, y = xi_beta_points(small, equation)
    slope, intercept, _ = line_fit(x, y)
    rms = math.sqrt(float(np.mean((y - slope * x - intercept) ** 2)))
    if rms == 0:
        raise ValueError("the small specimens lie exactly on a line: the deviation in rms residuals is undefined")
    X, Y = xi_beta_points(large, equation)
    return float(np.max(np.abs(Y - slope * X - intercept)) / rms)


def size_offset(rows, equation="15"):
    """At each radius growth measured at both sizes: (g, mean xi of the large minus of the small specimens, the
    standard deviation of xi over the small specimens' seeds)."""
    groups = by_size(rows)
    small, large = groups[min(groups)], groups[max(groups)] if len(groups) > 1 else []
    out = []
    for g in sorted({r["g"] for r in small} & {r["g"] for r in large}):
        xs = [summary(r)[f"fit_{equation}"] for r in small if r["g"] == g]
        xl = [summary(r)[f"fit_{equation}"] for r in large if r["g"] == g]
        out.append((g, float(np.mean(xl) - np.mean(xs)), float(np.std(xs, ddof=1)) if len(xs) > 1 else math.nan))
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m derivations.measurements", description=__doc__.splitlines()[0])
    parser.add_argument("--rebuild-cache", action="store_true", help="measure the stored specimens into the cache")
    parser.add_argument("--only", nargs="*", help="with --rebuild-cache: only these configurations")
    parser.add_argument("--resume", action="store_true", help="with --rebuild-cache: skip specimens already cached")
    args = parser.parse_args(argv)
    if not args.rebuild_cache:
        parser.print_help()
        return 0
    progress = None
    if sys.stderr.isatty():
        from tqdm import tqdm

        progress = tqdm
    rebuild_cache(args.only, progress=progress, resume=args.resume)
    return 0


if __name__ == "__main__":
    sys.exit(main())
