"""The periodic DEM cross-check's protocol in LAMMPS: a small periodic random packing relaxed, then strained six ways.

``relax_periodic`` and ``strain_periodic`` run it; ``dem.periodic`` builds
its cache (``data/cache/dem_periodic.json``) and compares the measured 6 x 6
stiffness with the linear solver's (``derivations.packing_moduli.stiffness_tensors``).

Protocol (``PERIODIC_SETTINGS`` holds every number; lengths in units of the
jammed radius R0 = 1, K_n = 1, each sphere of mass 1):

1. The packing. ``packing.generate(300, container="periodic", seed=1)``
   (spheropack, Lubachevsky-Stillinger, jammed at phi = 0.639 in a cube of
   edge L = 12.527), radii grown by 1 + g with g = 0.01 about fixed centres
   (the book's radius-growth protocol, ``derivations.packing``): R = 1.01,
   so the jammed contacts overlap by 2 g R0 = 0.02 before the relaxation.
   After it: 1068 contacts, overlaps 6.9e-6 to 0.054 (mean 0.013, 0.0064 of
   a diameter), 7.17 contacts per sphere and at least 4, 2 rattlers with
   none, pressure 0.0047 K_n / R0.
2. Relaxation to rest, at fixed box. LAMMPS: ``units lj``, ``atom_style
   sphere``, ``boundary p p p``, the cube as a triclinic ``prism`` with zero
   tilts, ``pair_style granular`` with ``hooke K_n eta_n tangential
   linear_nohistory 0 0 damping velocity``: frictionless, so the relaxed
   state carries normal forces N0 = K_n delta only, which is the linear
   solver's reference state (no tangential preload; a fresh LAMMPS session
   begins its tangential springs at zero). eta_n = 2 (0.3) sqrt(K_n m / 2)
   (0.3 of critical for a two-sphere contact), ``fix viscous 0.05`` on every
   sphere (it stops the rattlers, which float), ``fix nve/sphere``, time step
   dt = T / 100 with T = 2 pi sqrt(m / K_n). At rest: in chunks of 1000 steps
   until the largest net force on a sphere (and torque / R) is at most
   F_tol = 1e-5 K_n eps D (D = 2R, eps the strain below: 1e-5 of the force
   of one spring stretched by the strain over a diameter, 2.0e-12) and the
   kinetic energy at most N F_tol^2 / K_n. Measured: 14 000 steps. The relaxed
   centres, rounded to 15 significant digits, are the packing of every later
   run and of the linear solver; the LAMMPS contacts (``compute
   property/local patom1 patom2`` on the pairs of ``pair/local``: centre
   distance d < R_i + R_j) are kept beside them.
3. The six strains, each from the relaxed state in a fresh LAMMPS session
   (the same centres, zero velocities, tangential springs from zero):
   ``pair_coeff * * hooke K_n eta_n tangential linear_history K_t 1.0 1e4
   damping velocity`` (K_t = alpha K_n, mu = 1e4 so nothing slips), ``fix
   nve/sphere`` (rotation free) or ``fix nve`` (prohibited: the angular
   velocities are never integrated). Strain eps = 1e-7 in Voigt order xx,
   yy, zz, yz, xz, xy (engineering shear), imposed by ``fix deform`` with
   ``remap v`` over 1000 steps (``x delta 0 eps L`` ...; the shears as tilts
   ``yz/xz/xy delta eps L``, so u_y = eps z, u_x = eps z, u_x = eps y): the
   box's images move at a velocity, so LAMMPS's tangential springs, which
   integrate relative velocities, load (``displace_atoms`` would not, see
   ENVIRONMENT-NOTES). Then ``unfix``, and relaxation to rest as in 2. A
   tilt is a simple shear: the symmetric strain plus a rigid spin of -eps/2.
   Rotation free, the spheres follow the spin at no cost. Prohibited, they
   would resist it, so during the loading every sphere's angular velocity
   is set to the box's spin rate (``set group all omega``) and back to zero
   after: the spheres do not turn relative to the packing, which is the
   linear solver's "prohibited" under the symmetric strain. The stress is
   sigma = -(1/V) sum_c dx_c (x) f_c over LAMMPS's contacts (``compute
   pair/local dx dy dz fx fy fz p1 p2 p3``: fx-fz is the normal force and
   p1-p3 the tangential force on the first sphere). It equals LAMMPS's
   ``compute pressure NULL virial`` (minus the stress, virial part only)
   on its six components, which is checked on every run. Rotation free it is
   symmetric to 2e-8 (LAMMPS's torque arm R - delta/2 makes each sphere's
   couple balance exactly l x f); prohibited it is not (skew part 3-4 percent
   of the increment: the spheres' couples are held by the constraint), and
   its symmetric part is kept, as the linear solver keeps it. Column J of the tensor is
   (sigma_after - sigma_before) / eps. Each run checks that no contact opened
   or closed (none did; the largest change of an overlap was 4 percent of the
   smallest overlap, 6.9e-6), that the state was at rest before and after,
   and records max |F_t| / |F_n|.
"""
import difflib
import math

import numpy as np

from .. import boundary, stiffness, validate
from ..spheres import neighbour_pairs
from ..voigt import VOIGT
from .runs import lammps_session

__all__ = ["PERIODIC_SETTINGS", "periodic_settings", "periodic_pairs", "rounded", "relax_periodic", "strain_periodic"]

#: Every setting of the protocol: (default, kind, low, high, low open, what it is); see the module's docstring.
PERIODIC_SETTINGS = {
    "n": (300, "integer", 8, 5000, False, "the number of spheres of the packing"),
    "seed": (1, "integer", 0, 2**31 - 1, False, "spheropack's seed"),
    "g": (0.01, "real", 0, 0.1, True, "the radius growth: R = R0 (1 + g)"),
    "K_n": (1.0, "real", 0, None, True, "the normal spring stiffness"),
    "mu": (1.0e4, "real", 0, 1e4, True, "the friction coefficient of the strained runs (LAMMPS allows mu <= 1e4)"),
    "strain": (1e-7, "real", 0, 1e-4, True, "the strain increment eps of each of the six strains"),
    "steps_per_period": (100, "integer", 20, None, False, "time steps per period T = 2 pi sqrt(m / K_n)"),
    "damping_ratio": (0.3, "real", 0, 1, True, "the contact damping as a fraction of critical"),
    "viscous": (0.05, "real", 0, None, False, "the drag coefficient of fix viscous"),
    "load_steps": (1000, "integer", 1, None, False, "the steps over which fix deform applies the strain"),
    "relax_chunk": (1000, "integer", 1, None, False, "the steps between two checks of rest"),
    "max_relax_steps": (200000, "integer", 0, None, False, "the relaxation steps after which not at rest is an error"),
    "force_tolerance": (1e-5, "real", 0, 1, True, "the net force at rest, as a fraction of K_n eps D"),
    "contact_tolerance": (1e-9, "real", 0, 0.1, True, "the linear solver's relative contact tolerance info['tol']"),
}
#: The strains in Voigt order: the fix deform arguments (L: the box edge) and, for a tilt, the spin it carries.
_STRAINS = (("xx", "x delta 0 {d!r}", None), ("yy", "y delta 0 {d!r}", None), ("zz", "z delta 0 {d!r}", None),
            ("yz", "yz delta {d!r}", (0, -0.5)), ("xz", "xz delta {d!r}", (1, 0.5)), ("xy", "xy delta {d!r}", (2, -0.5)))


def periodic_settings(settings):
    """The protocol's settings: the defaults of ``PERIODIC_SETTINGS`` updated with ``settings`` (a dict or None), checked.

    >>> periodic_settings({"strain": 2e-7})["strain"]
    2e-07
    >>> periodic_settings({"strian": 2e-7})
    Traceback (most recent call last):
    ...
    ValueError: unknown setting 'strian' (did you mean 'strain'?): allowed are K_n, contact_tolerance, damping_ratio, force_tolerance, g, load_steps, max_relax_steps, mu, n, relax_chunk, seed, steps_per_period, strain, viscous
    """
    allowed = sorted(PERIODIC_SETTINGS)
    if settings is None:
        settings = {}
    if not isinstance(settings, dict):
        raise ValueError(f"settings = {settings!r} must be a dict of the protocol's settings (e.g. {{'strain': 1e-7}})")
    out = {name: spec[0] for name, spec in PERIODIC_SETTINGS.items()}
    for name, value in settings.items():
        if name not in PERIODIC_SETTINGS:
            near = difflib.get_close_matches(str(name), list(PERIODIC_SETTINGS), n=1)
            raise ValueError(f"unknown setting {name!r}" + (f" (did you mean {near[0]!r}?)" if near else "")
                             + f": allowed are {', '.join(allowed)}")
        out[name] = value
    for name, (_, kind, low, high, low_open, what) in PERIODIC_SETTINGS.items():
        if kind == "integer":
            out[name] = validate.integer(out[name], name, low=low, high=high, fix=what)
        else:
            out[name] = validate.real(out[name], name, low=low, high=high, low_open=low_open, fix=what)
    return out


def _check_packing(positions, L, R):
    """Centres (N, 3) inside the periodic cube [0, L)^3 (wrapped), L > 0, R > 0 with 4R < L."""
    L = validate.real(L, "L", low=0, low_open=True, fix="the edge of the periodic cube")
    R = validate.real(R, "R", low=0, low_open=True, fix="the sphere radius")
    if not 4 * R < L:
        raise ValueError(f"R = {R!r} is too large for the periodic cube of edge L = {L!r}: a sphere must not touch "
                         "its own image's neighbours (4R < L)")
    positions = validate.finite_array(positions, "positions", shape=(None, 3), fix="one centre (x, y, z) per sphere")
    if not 2 <= len(positions) <= PERIODIC_SETTINGS["n"][3]:
        raise ValueError(f"positions hold {len(positions)} spheres: between 2 and {PERIODIC_SETTINGS['n'][3]} "
                         "(a small packing for LAMMPS)")
    return _wrap(positions, L), L, R


def _wrap(positions, L):
    """Centres wrapped into [0, L) (np.mod can round a tiny negative coordinate up to L itself)."""
    x = np.mod(positions, L)
    return np.where(x >= L, x - L, x)


def periodic_pairs(positions, L, reach):
    """(ij, d): the pairs [i, j] (i < j, sorted) with centre distance d <= reach in the periodic cube of edge L.

    The distances by the minimum image; the same pairs for LAMMPS's contacts,
    the cache's check on load and the comparison's tolerance.

    >>> ij, d = periodic_pairs([[0.5, 1, 1], [9.5, 1, 1], [5, 5, 5]], 10.0, 2.5)
    >>> ij.tolist(), d.tolist()
    ([[0, 1]], [1.0])
    """
    positions = validate.finite_array(positions, "positions", shape=(None, 3), fix="one centre (x, y, z) per sphere")
    L = validate.real(L, "L", low=0, low_open=True, fix="the edge of the periodic cube")
    reach = validate.real(reach, "reach", low=0, fix="the largest centre distance of a pair")
    i, j, branch = neighbour_pairs(_wrap(positions, L), reach / 2, cell=np.eye(3) * L, periodic=True)  # the one search
    return np.stack([i, j], axis=1), np.linalg.norm(branch, axis=1)


def _setup(lmp, positions, L, R, s, *, alpha, rotation):
    """The packing in LAMMPS: frictionless (alpha None) or with tangential springs K_t = alpha K_n."""
    K_n, mass = s["K_n"], 1.0
    eta_n = 2 * s["damping_ratio"] * math.sqrt(K_n * mass / 2)
    dt = 2 * math.pi * math.sqrt(mass / K_n) / s["steps_per_period"]
    if alpha is None:
        law = f"hooke {K_n!r} {eta_n!r} tangential linear_nohistory 0.0 0.0 damping velocity"
    else:
        law = f"hooke {K_n!r} {eta_n!r} tangential linear_history {alpha * K_n!r} 1.0 {s['mu']!r} damping velocity"
    lines = ["units lj", "atom_style sphere", "dimension 3", "boundary p p p", "atom_modify map array",
             f"region box prism 0 {L!r} 0 {L!r} 0 {L!r} 0 0 0", "create_box 1 box"]
    lines += [f"create_atoms 1 single {float(x)!r} {float(y)!r} {float(z)!r} remap yes" for x, y, z in positions]
    lines += [f"set type 1 diameter {2 * R!r}", f"set type 1 density {mass / (math.pi / 6 * (2 * R) ** 3)!r}",
              "pair_style granular", f"pair_coeff * * {law}", "comm_modify vel yes",
              f"neighbor {0.2 * R!r} bin", "neigh_modify delay 0 every 1 check yes", f"timestep {dt!r}",
              f"fix integrate all {'nve/sphere' if rotation == 'free' else 'nve'}", f"fix drag all viscous {s['viscous']!r}",
              "compute pressure all pressure NULL virial",
              "compute local all pair/local dx dy dz fx fy fz p1 p2 p3", "compute ids all property/local patom1 patom2",
              "thermo_style custom step ke c_pressure[1]", "thermo 1000000"]
    for line in lines:
        lmp.command(line)
    return dt


def _state(lmp, R):
    """The state now: centres by id, net force and torque / R maxima, kinetic energy, contacts, stress, overlaps."""
    lmp.command("run 0 post no")
    n = lmp.extract_global("nlocal")
    order = np.argsort(np.array(lmp.numpy.extract_atom("id"))[:n])
    get = {name: np.array(lmp.numpy.extract_atom(name), dtype=float)[:n][order]
           for name in ("x", "v", "omega", "f", "torque")}
    mass = np.array(lmp.numpy.extract_atom("rmass"), dtype=float)[:n][order]
    ke = 0.5 * float((mass * ((get["v"] ** 2).sum(1) + 0.4 * R**2 * (get["omega"] ** 2).sum(1))).sum())
    local = np.array(lmp.numpy.extract_compute("local", 2, 2), dtype=float, ndmin=2).reshape(-1, 9)
    ids = np.array(lmp.numpy.extract_compute("ids", 2, 2), dtype=float, ndmin=2).reshape(-1, 2).astype(int) - 1
    lo, hi, *_ = lmp.extract_box()
    volume = float(np.prod(np.array(hi) - np.array(lo)))
    dx, normal, tangential = local[:, 0:3], local[:, 3:6], local[:, 6:9]
    sigma = -np.einsum("ca,cb->ab", dx, normal + tangential) / volume
    pressure = np.array(lmp.numpy.extract_compute("pressure", 0, 1), dtype=float)[:6]
    mine = -sigma[[0, 1, 2, 0, 0, 1], [0, 1, 2, 1, 2, 2]]  # LAMMPS's order xx, yy, zz, xy, xz, yz
    if not np.abs(mine - pressure).max() <= 1e-9 * max(np.abs(pressure).max(), 1e-300):
        raise RuntimeError(f"the stress summed over LAMMPS's contacts {mine.tolist()} is not its compute pressure "
                           f"{pressure.tolist()}: the pair/local columns are not what this module assumes")
    pairs = np.sort(ids, axis=1)
    overlap = 2 * R - np.linalg.norm(dx, axis=1)
    ft_over_fn = np.linalg.norm(tangential, axis=1) / np.linalg.norm(normal, axis=1) if len(local) else np.zeros(0)
    return {"x": get["x"], "max_force": float(np.abs(get["f"]).max()), "max_torque": float(np.abs(get["torque"]).max() / R),
            "ke": ke, "pairs": pairs, "overlap": overlap, "sigma": sigma, "ft_over_fn": ft_over_fn}


def _at_rest(state, s, R, n, *, torque):
    tol = s["force_tolerance"] * s["K_n"] * s["strain"] * 2 * R
    return (state["max_force"] <= tol and (not torque or state["max_torque"] <= tol)
            and state["ke"] <= n * tol**2 / s["K_n"])


def _relax(lmp, s, R, n, *, torque, what):
    """Run in chunks until at rest; the steps it took (an error after max_relax_steps)."""
    steps = 0
    state = _state(lmp, R)
    while not _at_rest(state, s, R, n, torque=torque):
        if steps >= s["max_relax_steps"]:
            raise RuntimeError(f"{what}: not at rest after {steps} steps (largest net force {state['max_force']:.3g}, "
                               f"torque / R {state['max_torque']:.3g}, kinetic energy {state['ke']:.3g}; at rest: force "
                               f"<= {s['force_tolerance'] * s['K_n'] * s['strain'] * 2 * R:.3g}): raise max_relax_steps "
                               "or the damping")
        lmp.command(f"run {s['relax_chunk']} post no")
        steps += s["relax_chunk"]
        state = _state(lmp, R)
    return steps, state


def _check_at_rest(positions, L, R, s, ij, d):
    """Refuse, before any run, centres whose overlaps' normal forces K_n (2R - d) do not balance on every sphere."""
    normal = positions[ij[:, 1]] - positions[ij[:, 0]]
    normal -= L * np.round(normal / L)
    push = (s["K_n"] * (2 * R - d) / d)[:, None] * normal  # on sphere j, away from i
    net = np.zeros_like(positions)
    np.add.at(net, ij[:, 1], push)
    np.add.at(net, ij[:, 0], -push)
    tol = s["force_tolerance"] * s["K_n"] * s["strain"] * 2 * R
    worst = int(np.argmax(np.abs(net).max(axis=1)))
    if not np.abs(net).max() <= tol:
        raise ValueError(f"the packing is not at rest under its overlaps: sphere {worst} carries a net force "
                         f"{np.abs(net[worst]).max():.3g} > {tol:.3g} (at rest: force_tolerance K_n strain D); "
                         "relax it first (relax_periodic)")


def rounded(x):
    """``x`` as a float of 15 significant digits: the relaxed centres and the cache's numbers.

    >>> rounded(1 / 3)
    0.333333333333333
    """
    return float(f"{float(x):.15g}")


def relax_periodic(positions, L, R, *, settings=None):
    """Relax a grown periodic packing to rest in LAMMPS, frictionless, at fixed box (protocol step 2).

    Returns the relaxed centres (by sphere, wrapped into [0, L), rounded to 15
    significant digits), the steps, the largest net force, the kinetic energy,
    LAMMPS's contacts (i < j, 0-based) and the stress (Voigt, tension positive).
    Skipped as a doctest (it runs LAMMPS, about a second for 300 spheres):

    >>> from derivations import packing
    >>> config = packing.generate(300, container="periodic", seed=1)  # doctest: +SKIP
    >>> relaxed = relax_periodic(config.positions, config.L, 1.01)  # doctest: +SKIP
    >>> relaxed["relax_steps"], len(relaxed["contacts"])  # doctest: +SKIP
    (8000, 1068)
    """
    s = periodic_settings(settings)
    positions, L, R = _check_packing(positions, L, R)
    lmp = lammps_session()
    try:
        _setup(lmp, positions, L, R, s, alpha=None, rotation="free")
        steps, state = _relax(lmp, s, R, len(positions), torque=True, what="the relaxation of the grown packing")
    finally:
        lmp.close()
    x = _wrap([[rounded(v) for v in row] for row in _wrap(state["x"], L)], L)
    sigma = state["sigma"]
    return {"positions": x, "relax_steps": steps, "max_force": state["max_force"], "ke": state["ke"],
            "contacts": state["pairs"][np.lexsort((state["pairs"][:, 1], state["pairs"][:, 0]))],
            "stress": [float(sigma[p, q]) for p, q in VOIGT]}


def strain_periodic(positions, L, R, alpha, rotation, *, settings=None):
    """The 6 x 6 stiffness (Voigt, force / area) measured in LAMMPS from a packing at rest (protocol step 3).

    Six fresh sessions from ``positions`` (at rest under their overlaps:
    ``relax_periodic``'s), each strained by eps and relaxed; column J is the
    symmetric stress increment of strain J over eps. Refused before any run: a
    strain not small against the smallest overlap (eps D > smallest / 10),
    and centres whose normal forces K_n (2R - d) do not balance on every
    sphere. Raises if a contact opens or closes, or a state is not at rest.
    Skipped as a doctest (six LAMMPS runs, about 1 s); the cached result:

    >>> from derivations.dem.periodic import read_periodic
    >>> relaxed = read_periodic()["packing"]
    >>> run = strain_periodic(relaxed["positions"], relaxed["L"], relaxed["R"], 0.5, "free")  # doctest: +SKIP
    >>> round(float(run["voigt"][3][3]), 4)  # doctest: +SKIP
    0.2013
    """
    alpha = stiffness.check_alpha(alpha)
    boundary.check_rotation(rotation)
    s = periodic_settings(settings)
    positions, L, R = _check_packing(positions, L, R)
    ij, d = periodic_pairs(positions, L, 2 * R)
    if not len(ij):
        raise ValueError(f"no two of the {len(positions)} spheres overlap (R = {R!r}): the packing carries no load; "
                         "grow the radii (g) or give a jammed packing")
    smallest = float((2 * R - d).min())
    if not s["strain"] * 2 * R <= smallest / 10:
        raise ValueError(f"strain = {s['strain']!r} is not small against the smallest overlap {smallest:.3g}: the "
                         f"strain over a diameter must be at most a tenth of it, strain <= {smallest / 20 / R:.3g}, "
                         "or contacts may open")
    _check_at_rest(positions, L, R, s, ij, d)
    eps, n = s["strain"], len(positions)
    C = np.zeros((6, 6))
    out = {"relax_steps": [], "max_force": 0.0, "max_torque": 0.0, "contacts_changed": 0, "max_overlap_change": 0.0,
           "skew": 0.0, "max_ft_over_fn": 0.0}
    for J, (label, deform, spin) in enumerate(_STRAINS):
        lmp = lammps_session()
        try:
            dt = _setup(lmp, positions, L, R, s, alpha=alpha, rotation=rotation)
            before = _state(lmp, R)
            if not _at_rest(before, s, R, n, torque=rotation == "free"):
                raise RuntimeError(f"LAMMPS finds the packing not at rest (largest net force "
                                   f"{before['max_force']:.3g}), though its overlaps balance")
            lmp.command(f"fix strain all deform 1 {deform.format(d=eps * L)} remap v")
            if rotation == "prohibited" and spin is not None:
                omega = [0.0, 0.0, 0.0]
                omega[spin[0]] = spin[1] * eps / (s["load_steps"] * dt)
                lmp.command(f"set group all omega {omega[0]!r} {omega[1]!r} {omega[2]!r}")
            lmp.command(f"run {s['load_steps']} post no")
            lmp.command("unfix strain")
            if rotation == "prohibited":
                lmp.command("set group all omega 0.0 0.0 0.0")
            steps, after = _relax(lmp, s, R, n, torque=rotation == "free",
                                  what=f"strain {label} (rotation {rotation}, alpha {alpha!r})")
        finally:
            lmp.close()
        old = {tuple(p): o for p, o in zip(before["pairs"].tolist(), before["overlap"])}
        new = {tuple(p): o for p, o in zip(after["pairs"].tolist(), after["overlap"])}
        changed = sorted(set(old) ^ set(new))
        if changed:
            raise RuntimeError(f"strain {label}: {len(changed)} contacts opened or closed (spheres {changed[0]} "
                               "first): the comparison needs a fixed network; choose a smaller strain")
        change = (after["sigma"] - before["sigma"]) / eps
        symmetric = (change + change.T) / 2
        C[:, J] = [symmetric[p, q] for p, q in VOIGT]
        out["relax_steps"].append(steps)
        out["max_force"] = max(out["max_force"], after["max_force"])
        out["max_torque"] = max(out["max_torque"], after["max_torque"])
        out["max_overlap_change"] = max(out["max_overlap_change"], max(abs(new[p] - old[p]) for p in old))
        out["skew"] = max(out["skew"], float(np.abs(change - change.T).max() / np.abs(change).max()))
        out["max_ft_over_fn"] = max(out["max_ft_over_fn"], float(after["ft_over_fn"].max()))
    out["voigt"] = C
    return out


