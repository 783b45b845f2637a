"""One LAMMPS session of the packing: start it, read its state, relax it to rest, strain it as the probe does.

The making of the packing (``preparation``) and the probe (``probe``) drive
their sessions with these: ``begin`` (the spheres, the contact law, the
integration, damping and computes), ``read_state`` (forces, contacts, stress
and energy with the damping off), ``at_rest`` and ``relax`` (the package's
docstring, protocol step 5), ``impose_strain`` (step 6: ``fix deform`` with the
affine velocities) and ``same_contacts``.

>>> same_contacts({"pairs": np.array([[0, 1]])}, {"pairs": np.array([[0, 1]])})
(0, 0)
"""
import math
import os
import sys

import numpy as np

from ..runs import lammps_session
from .law import pair_coeff_line, time_step
from .settings import FROM_LAMMPS, STRAINS, sphere_mass

__all__ = ["begin", "read_state", "at_rest", "relax", "impose_strain", "same_contacts", "round_trip"]

#: The affine velocity of each strain: (velocity component, coordinate) pairs (rate eps_dot).
_AFFINE = {"iso": ((0, 0), (1, 1), (2, 2)), "xx": ((0, 0),), "yy": ((1, 1),), "zz": ((2, 2),),
           "yz": ((1, 2),), "xz": ((0, 2),), "xy": ((0, 1),)}


def begin(lmp, s, data, *, friction, restart=False):
    """Start a session: the spheres from a data file (or a restart), the contact law, integration, damping, computes.

    >>> from importlib.util import find_spec
    >>> from derivations.dem.hertz import HERTZ_DATA, hertz_settings
    >>> from derivations.dem.runs import lammps_session
    >>> def spheres():  # the committed packing's data file
    ...     lmp = lammps_session()
    ...     try:
    ...         begin(lmp, hertz_settings(), HERTZ_DATA, friction=True)
    ...         return int(lmp.get_natoms())
    ...     finally:
    ...         lmp.close()
    >>> spheres() if find_spec("lammps") else 3000
    3000
    """
    dt, k_ref, _ = time_step(s)
    if restart:
        lines = [f"read_restart {data}"]
    else:
        lines = ["units si", "atom_style sphere", "dimension 3", "boundary p p p", "atom_modify map array",
                 f"read_data {data}"]
    lines += ["pair_style granular", pair_coeff_line(s, friction=friction), "comm_modify vel yes",
              f"neighbor {0.2 * s['R0']!r} bin", "neigh_modify delay 0 every 1 check yes", f"timestep {dt!r}",
              "fix integrate all nve/sphere", "compute virial all pressure NULL virial",
              "compute local all pair/local dx dy dz fx fy fz p1 p2 p3",
              "compute ids all property/local patom1 patom2", "compute counts all contact/atom",
              "thermo_style custom step ke c_virial", "thermo 1000000000"]
    for line in lines:
        lmp.command(line)
    _damping(lmp, s, on=True)


def _damping(lmp, s, *, on, viscous=True):
    _, k_ref, _ = time_step(s)
    gamma = s["viscous"] * 2 * math.sqrt(k_ref * sphere_mass(s, s["R0"]))
    if on:
        lmp.command(f"fix cundall all damping/cundall {s['cundall']!r} {s['cundall']!r}")
        if viscous:
            lmp.command(f"fix drag all viscous {gamma!r}")
            lmp.command(f"fix spin all viscous/sphere {gamma * s['R0'] ** 2!r}")
    else:
        for name in ("cundall", "drag", "spin"):
            if lmp.has_id("fix", name):
                lmp.command(f"unfix {name}")


def _box(lmp):
    lo, hi, xy, yz, xz, *_ = lmp.extract_box()
    edges = np.array(hi) - np.array(lo)
    return {"lo": [float(v) for v in lo], "hi": [float(v) for v in hi], "tilts": [float(xy), float(xz), float(yz)],
            "volume": float(np.prod(edges))}


def read_state(lmp, s):
    """The state now (the damping fixes taken off for ``run 0``, then put back): forces, contacts, stress, energy.

    >>> from importlib.util import find_spec
    >>> from derivations.dem.hertz import HERTZ_DATA, hertz_settings
    >>> from derivations.dem.runs import lammps_session
    >>> def pressure():  # the committed packing, at 99.3 kPa
    ...     s, lmp = hertz_settings(), lammps_session()
    ...     try:
    ...         begin(lmp, s, HERTZ_DATA, friction=True)
    ...         return read_state(lmp, s)["pressure"]
    ...     finally:
    ...         lmp.close()
    >>> find_spec("lammps") is None or abs(pressure() / 1e5 - 1) < 0.01
    True
    """
    viscous, damped = lmp.has_id("fix", "drag"), lmp.has_id("fix", "cundall")
    _damping(lmp, s, on=False)
    lmp.command("run 0 post no")
    n = lmp.extract_global("nlocal")
    order = np.argsort(np.array(lmp.numpy.extract_atom("id"))[:n])
    get = {name: np.array(lmp.numpy.extract_atom(name), dtype=float)[:n][order]
           for name in ("x", "v", "omega", "f", "torque")}
    radius = np.array(lmp.numpy.extract_atom("radius"), dtype=float)[:n][order]
    mass = np.array(lmp.numpy.extract_atom("rmass"), dtype=float)[:n][order]
    counts = np.array(lmp.numpy.extract_compute("counts", 1, 1), dtype=float)[:n][order]
    local = np.array(lmp.numpy.extract_compute("local", 2, 2), dtype=float, ndmin=2).reshape(-1, 9)
    ids = np.array(lmp.numpy.extract_compute("ids", 2, 2), dtype=float, ndmin=2).reshape(-1, 2).astype(int) - 1
    virial = np.array(lmp.numpy.extract_compute("virial", 0, 1), dtype=float)[:6]
    if damped:
        _damping(lmp, s, on=True, viscous=viscous)
    dx, normal, tangential = local[:, 0:3], local[:, 3:6], local[:, 6:9]
    distance = np.linalg.norm(dx, axis=1)
    ids = np.sort(ids, axis=1)
    touching = distance < radius[ids[:, 0]] + radius[ids[:, 1]]  # LAMMPS's touch test (rsq < radsum^2)
    dx, normal, tangential, ids, distance = dx[touching], normal[touching], tangential[touching], ids[touching], distance[touching]
    fn, ft = np.linalg.norm(normal, axis=1), np.linalg.norm(tangential, axis=1)
    mean_force = float(np.linalg.norm(normal + tangential, axis=1).mean()) if len(fn) else 0.0
    box = _box(lmp)
    ke = 0.5 * float((mass * (get["v"] ** 2).sum(1)).sum() + (0.4 * mass * radius**2 * (get["omega"] ** 2).sum(1)).sum())
    sigma = -virial[list(FROM_LAMMPS)]  # Voigt order, tension positive
    summed = -np.einsum("ca,cb->ab", dx, normal + tangential) / box["volume"]
    summed = np.array([summed[a, b] for a, b in ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))])
    stress_check = float(np.abs(summed - sigma).max() / max(np.abs(sigma).max(), 1e-300))
    return {"x": get["x"], "v": get["v"], "f": get["f"], "radius": radius, "mass": mass, "max_force": float(np.abs(get["f"]).max()),
            "max_torque": float((np.linalg.norm(get["torque"], axis=1) / radius).max()),
            "max_net_force": float(np.linalg.norm(get["f"], axis=1).max()), "ke": ke,
            "pairs": ids, "overlap": radius[ids[:, 0]] + radius[ids[:, 1]] - distance, "fn": fn, "ft": ft,
            "mean_force": mean_force, "contact_atom_sum": float(counts.sum()), "box": box,
            "sigma": sigma, "pressure": float(virial[:3].mean()), "virial": virial, "stress_check": stress_check}


def at_rest(state, s, *, tolerance=None):
    """Whether ``state`` is at rest (protocol step 5 of the package's docstring).

    At rest: the largest net force and torque / radius at most force_tolerance
    (or ``tolerance``) times the mean contact force, and the kinetic energy at
    most n (that force)^2 / (2 k_ref).

    >>> from derivations.dem.hertz import hertz_settings
    >>> state = {"x": np.zeros((2, 3)), "mean_force": 0.1, "max_net_force": 1e-8, "max_torque": 0.0, "ke": 0.0}
    >>> at_rest(state, hertz_settings()), at_rest({**state, "max_net_force": 1e-6}, hertz_settings())
    (True, False)
    """
    _, k_ref, _ = time_step(s)
    tol = (s["force_tolerance"] if tolerance is None else tolerance) * state["mean_force"]
    return (state["mean_force"] > 0 and state["max_net_force"] <= tol and state["max_torque"] <= tol
            and state["ke"] <= len(state["x"]) * tol**2 / (2 * k_ref))


def relax(lmp, s, what, *, watch=None, tolerance=None):
    """Run in chunks until at rest (force_tolerance, or ``tolerance``); (steps, state). ``watch(state)`` sees every check.

    Skipped as a doctest (thousands of steps):

    >>> steps, state = relax(lmp, s, "the packing")  # doctest: +SKIP
    """
    steps = 0
    state = read_state(lmp, s)
    if watch:
        watch(state)
    while not at_rest(state, s, tolerance=tolerance):
        if os.environ.get("HERTZ_DEBUG"):
            worst = int(np.argmax(np.linalg.norm(state["f"], axis=1)))
            print(f"  {what}: {steps} steps, p {state['pressure']:.6g}, force {state['max_net_force'] / state['mean_force']:.3g}"
                  f" (sphere {worst}, {int((state['pairs'] == worst).sum())} contacts, |v| {np.linalg.norm(state['v'][worst]):.3g})"
                  f", torque {state['max_torque'] / state['mean_force']:.3g}, ke {state['ke']:.3g}", file=sys.stderr)
        if steps >= s["max_relax_steps"]:
            raise RuntimeError(f"{what}: not at rest after {steps} steps (largest net force "
                               f"{state['max_net_force']:.3g} N, torque / R {state['max_torque']:.3g} N, kinetic "
                               f"energy {state['ke']:.3g} J, mean contact force {state['mean_force']:.3g} N): raise "
                               "max_relax_steps or force_tolerance")
        lmp.command(f"run {s['relax_chunk']} post no")
        steps += s["relax_chunk"]
        state = read_state(lmp, s)
        if watch:
            watch(state)
    return steps, state


def impose_strain(lmp, s, name, eps, state):
    """Impose strain ``name`` of amplitude eps on the packing in ``state`` (at rest) as the probe does (step 6).

    Skipped as a doctest (``load_steps`` steps):

    >>> impose_strain(lmp, s, "xy", 1e-6, read_state(lmp, s))  # doctest: +SKIP
    """
    dt, _, _ = time_step(s)
    rate = eps / (s["load_steps"] * dt)
    box = state["box"]
    _damping(lmp, s, on=False)
    lmp.command(f"fix cundall all damping/cundall {s['cundall']!r} {s['cundall']!r}")
    _shift(lmp, name, rate, box, +1)
    lmp.command(f"fix load all deform 1 {_deform(name, eps, box)} remap v")
    lmp.command(f"run {s['load_steps']} post no")
    lmp.command("unfix load")
    _shift(lmp, name, rate, box, -1)
    _damping(lmp, s, on=False)
    _damping(lmp, s, on=True)


def _deform(name, eps, box):
    """The fix deform arguments of strain ``name`` of amplitude eps on this box (see STRAINS)."""
    edges = np.array(box["hi"]) - np.array(box["lo"])
    if name == "iso":
        return " ".join(f"{a} delta 0.0 {float(eps * edges[k])!r}" for k, a in enumerate("xyz"))
    if name in ("xx", "yy", "zz"):
        k = "xyz".index(name[0])
        return f"{name[0]} delta 0.0 {float(eps * edges[k])!r}"
    across = {"yz": 2, "xz": 2, "xy": 1}[name]  # the tilt is the displacement of the face normal to this axis
    return f"{name} delta {float(eps * edges[across])!r}"


def _shift(lmp, name, rate, box, sign):
    """Add (sign +1) or take off (-1) the affine velocity field of the strain rate, and the spin of a tilt."""
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n]
    v = lmp.numpy.extract_atom("v")[:n]
    for component, coordinate in _AFFINE[name]:
        v[:, component] += sign * rate * (x[:, coordinate] - box["lo"][coordinate])
    spin = STRAINS[name][1]
    if spin is not None:
        omega = lmp.numpy.extract_atom("omega")[:n]
        omega[:, spin[0]] += sign * spin[1] * rate


def same_contacts(a, b):
    """(opened, closed): the contacts of state a missing in b, and those of b new against a.

    >>> same_contacts({"pairs": np.array([[0, 1], [1, 2]])}, {"pairs": np.array([[1, 2], [2, 3]])})
    (1, 1)
    """
    old = set(map(tuple, a["pairs"].tolist()))
    new = set(map(tuple, b["pairs"].tolist()))
    return len(old - new), len(new - old)


def round_trip(restart, s, state):
    """Whether a restart keeps the state and the tangential history: the contacts and forces of ``state`` (a
    ``read_state``) read back from ``restart`` in a new session, relative to the mean contact force.

    Needs LAMMPS; the packing's and the probe's checks call it (see ``dem.hertz``'s cache, "restart_check"
    and "round_trip").

    >>> round_trip.__module__
    'derivations.dem.hertz.session'
    """
    lmp = lammps_session()
    try:
        begin(lmp, s, restart, friction=True, restart=True)
        again = read_state(lmp, s)
    finally:
        lmp.close()
    opened, closed = same_contacts(state, again)
    scale = state["mean_force"]
    out = {"contacts_lost": opened, "contacts_new": closed,
           "max_position_change": float(np.abs(again["x"] - state["x"]).max()),
           "max_ft_over_mean_force": float(state["ft"].max() / scale)}
    if not (opened or closed):
        a = dict(zip(map(tuple, state["pairs"].tolist()), zip(state["fn"], state["ft"])))
        b = dict(zip(map(tuple, again["pairs"].tolist()), zip(again["fn"], again["ft"])))
        out["max_fn_change_over_mean_force"] = float(max(abs(a[p][0] - b[p][0]) for p in a) / scale)
        out["max_ft_change_over_mean_force"] = float(max(abs(a[p][1] - b[p][1]) for p in a) / scale)
    return out
