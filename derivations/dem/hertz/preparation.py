"""The packing made in LAMMPS (protocol steps 1-5): placed, compressed frictionless, then frictional at the pressure.

``place_spheres`` draws the radii and places the spheres (step 1 of the protocol
in the package's docstring);
``make_packing`` runs the two sessions (the frictionless compression to the
target pressure, step 3; friction on, relaxation and Newton steps on the box,
step 4) and writes the packing's data file and the restart the probe reads.

>>> radii, centres, L = place_spheres(hertz_settings({"n": 20}))
>>> radii.shape, centres.shape, bool(radii[0] >= radii[-1])
((20,), (20, 3), True)
"""
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ... import validate
from ..runs import lammps_session
from . import session
from .law import pair_coeff_line, time_step
from .settings import hertz_settings

__all__ = ["place_spheres", "make_packing"]


def place_spheres(s):
    """(radii, centres, L): the radii (largest first) and non-overlapping random centres in the periodic cube [0, L)^3.

    Random sequential addition at solid fraction phi_start (the package's docstring, protocol step 1).

    >>> radii, centres, L = place_spheres(hertz_settings({"n": 50}))
    >>> len(radii), round(float(radii.sum() / 50 / 0.5e-3), 3), round(float(4 / 3 * np.pi * (radii**3).sum() / L**3), 6)
    (50, 1.008, 0.25)
    """
    rng = np.random.default_rng(s["seed"])
    radii = np.sort(s["R0"] * rng.uniform(s["radius_low"], s["radius_high"], s["n"]))[::-1].copy()
    L = float((4 / 3 * math.pi * (radii**3).sum() / s["phi_start"]) ** (1 / 3))
    if not 2 * radii[0] < L / 2:
        raise ValueError(f"n = {s['n']} spheres are too few for a periodic cube: its edge {L:.3g} m is not more "
                         f"than four of the largest radius {radii[0]:.3g} m")
    centres = np.zeros((s["n"], 3))
    for i, r in enumerate(radii):
        for _ in range(100000):
            x = rng.uniform(0, L, 3)
            d = centres[:i] - x
            d -= L * np.round(d / L)
            if not np.any(np.einsum("ij,ij->i", d, d) < (radii[:i] + r) ** 2):
                centres[i] = x
                break
        else:
            raise RuntimeError(f"sphere {i} found no free place at phi_start = {s['phi_start']!r}: lower it")
    return radii, centres, L


def _write_initial(path, s, radii, centres, L):
    lines = ["hertz-mindlin packing: initial random placement (derivations.dem.hertz)", "",
             f"{len(radii)} atoms", "1 atom types", f"0.0 {L!r} xlo xhi", f"0.0 {L!r} ylo yhi", f"0.0 {L!r} zlo zhi",
             "0.0 0.0 0.0 xy xz yz", "", "Atoms # sphere", ""]
    lines += [f"{i + 1} 1 {float(2 * r)!r} {s['density']!r} {float(x)!r} {float(y)!r} {float(z)!r}"
              for i, (r, (x, y, z)) in enumerate(zip(radii, centres))]
    Path(path).write_text("\n".join(lines) + "\n")


def _squeeze(lmp, s, rate, steps):
    lmp.command(f"fix squeeze all deform 1 x trate {-rate!r} y trate {-rate!r} z trate {-rate!r} remap x")
    lmp.command(f"run {steps} post no")
    lmp.command("unfix squeeze")


def _compress(lmp, s, log):
    """Protocol step 3 in a session holding the frictionless spheres: compress to about the target pressure.

    The log gets the steps of the dynamic compression and of the barostat.
    """
    dt, _, _ = time_step(s)
    target = s["pressure"]
    fast = math.ceil(math.log(s["phi_fast"] / s["phi_start"]) / 3 / (s["fast_rate"] * dt))
    _squeeze(lmp, s, s["fast_rate"], fast)
    log["compression_steps"] = fast
    gain = s["barostat_rate"]
    lmp.command(f"fix barostat all deform/pressure 1 x pressure {target!r} {gain!r} y pressure {target!r} {gain!r} "
                f"z pressure {target!r} {gain!r} couple xyz normalize/pressure yes max/rate {gain!r} remap x")
    steps, history = 0, []
    while True:
        lmp.command(f"run {s['relax_chunk']} post no")
        steps += s["relax_chunk"]
        state = session.read_state(lmp, s)
        history.append([steps, state["pressure"], state["max_net_force"] / max(state["mean_force"], 1e-300)])
        if os.environ.get("HERTZ_DEBUG"):
            print(f"  barostat: {steps} steps, pressure {state['pressure']:.6g}, force {history[-1][2]:.3g}, "
                  f"{len(state['fn'])} contacts, ke {state['ke']:.3g}", file=sys.stderr)
        if (steps >= s["barostat_min_steps"] and abs(state["pressure"] / target - 1) <= s["barostat_tolerance"]
                and history[-1][2] <= s["frictionless_tolerance"]):
            break
        if steps >= s["max_relax_steps"]:
            raise RuntimeError(f"the barostat did not bring the frictionless packing to {target!r} Pa at rest within "
                               f"{steps} steps (pressure {state['pressure']:.4g} Pa, largest net force / mean contact "
                               f"force {history[-1][2]:.3g}): raise max_relax_steps or frictionless_tolerance")
    lmp.command("unfix barostat")
    log["barostat_steps"] = steps
    log["barostat_history"] = history
    return state


def _adjust(lmp, s, state, log):
    """Protocol step 4's Newton steps: isotropic strains of the frictional packing until at the target pressure."""
    target = s["pressure"]
    newton = [{"strain": 0.0, "pressure": state["pressure"]}]
    strain = 0.0  # linear, expansion positive
    while not abs(state["pressure"] / target - 1) <= s["pressure_tolerance"]:
        if len(newton) > s["max_newton"]:
            raise RuntimeError(f"the pressure {state['pressure']:.4g} Pa is not within {s['pressure_tolerance']!r} "
                               f"of {target!r} Pa after {s['max_newton']} Newton steps: raise max_newton")
        p = state["pressure"]
        slope = None  # d(p^(2/3)) / d(strain) < 0: p^(2/3) is linear in the strain for Hertz contacts
        if len(newton) >= 2:
            a, b = newton[-2], newton[-1]
            slope = (b["pressure"] ** (2 / 3) - a["pressure"] ** (2 / 3)) / (b["strain"] - a["strain"])
        if slope is None or not slope < 0:
            reach = float(np.mean(state["overlap"] / state["radius"][state["pairs"]].sum(1)))
            slope = -p ** (2 / 3) / reach
        step = float(np.clip((target ** (2 / 3) - p ** (2 / 3)) / slope, -1e-3, 1e-3))
        session.impose_strain(lmp, s, "iso", step, state)
        strain = (1 + strain) * (1 + step) - 1
        steps, state = session.relax(lmp, s, f"the frictional packing after Newton step {len(newton)}")
        newton.append({"strain": strain, "pressure": state["pressure"], "relax_steps": steps})
        if os.environ.get("HERTZ_DEBUG"):
            print(f"  Newton step {len(newton) - 1}: strain {strain:.6g}, pressure {state['pressure']:.6g}",
                  file=sys.stderr)
    log["newton"] = newton
    return state


def _summary(state, s):
    """The state's numbers for the cache: contacts, coordination, solid fraction, stress, forces."""
    n = len(state["x"])
    counts = np.bincount(state["pairs"].ravel(), minlength=n)
    volume = state["box"]["volume"]
    fn, ft = state["fn"], state["ft"]
    return {
        "spheres": n, "contacts": int(len(fn)), "contact_atom_sum": int(round(state["contact_atom_sum"])),
        "z": float(2 * len(fn) / n), "rattlers": int((counts == 0).sum()),
        "z_without_rattlers": float(2 * len(fn) / max(int((counts > 0).sum()), 1)),
        "contacts_per_sphere": np.bincount(counts).tolist(),
        "phi": float((4 / 3 * math.pi * state["radius"] ** 3).sum() / volume),
        "box": state["box"], "L": float(volume ** (1 / 3)),
        "pressure": state["pressure"],
        "virial_pressure_tensor": [float(v) for v in state["virial"]],
        "sigma": [float(v) for v in state["sigma"]],
        "stress_from_contacts_relative_difference": state["stress_check"],
        "mean_normal_force": float(fn.mean()), "max_normal_force": float(fn.max()), "min_normal_force": float(fn.min()),
        "mean_overlap": float(state["overlap"].mean()), "min_overlap": float(state["overlap"].min()),
        "max_overlap": float(state["overlap"].max()),
        "mean_relative_overlap": float(np.mean(state["overlap"] / state["radius"][state["pairs"]].sum(1))),
        "max_ft_over_mu_fn": float((ft / (s["mu"] * fn)).max()),
        "max_net_force": state["max_net_force"], "max_torque_over_radius": state["max_torque"], "ke": state["ke"],
        "mean_contact_force": state["mean_force"],
    }


def make_packing(settings=None, /, *, data=None, restart=None):
    """Make the packing (protocol steps 1-5): compress frictionless, switch friction on, relax; write it.

    ``data``: where ``write_data`` writes the final state (default: a
    temporary folder's ``packing.data``); ``restart``: where ``write_restart``
    writes it for ``probe_moduli`` (default beside ``data``, ``packing.restart``).
    Returns a dict: the summary of the final state (``state``), of the
    frictionless state before friction (``frictionless``), the protocol's step
    counts (``log``), wall-clock seconds (``timings``), the LAMMPS version,
    the pair_coeff lines and the two file paths. Skipped as a doctest (about
    five minutes for 3000 spheres; ``tests/test_dem_hertz.py`` runs 150):

    >>> packing = make_packing({"n": 150})  # doctest: +SKIP
    >>> packing["state"]["spheres"], round(packing["state"]["pressure"] / 1e5, 1)  # doctest: +SKIP
    (150, 1.0)
    """
    s = hertz_settings(settings)
    timings = {}
    start = time.perf_counter()
    radii, centres, L = place_spheres(s)
    timings["place"] = time.perf_counter() - start
    folder = Path(tempfile.mkdtemp(prefix="hertz-"))
    data = Path(data) if data is not None else folder / "packing.data"
    restart = Path(restart) if restart is not None else data.with_suffix(".restart")
    validate.file_target(data, name="data")
    validate.file_target(restart, name="restart")
    initial, frictionless_file = folder / "initial.data", folder / "frictionless.data"
    _write_initial(initial, s, radii, centres, L)
    log = {}
    lmp = lammps_session()
    try:
        version = int(lmp.version())
        session.begin(lmp, s, initial, friction=False)
        start = time.perf_counter()
        frictionless = _compress(lmp, s, log)
        lmp.command(f"write_data {frictionless_file} nocoeff")
        timings["frictionless_compression"] = time.perf_counter() - start
    finally:
        lmp.close()
    lmp = lammps_session()
    try:
        start = time.perf_counter()
        session.begin(lmp, s, frictionless_file, friction=True)
        steps, state = session.relax(lmp, s, "the frictional packing at fixed box")
        log["friction_relax_steps"] = steps
        log["friction_relax_pressure"] = state["pressure"]
        state = _adjust(lmp, s, state, log)
        lmp.command(f"write_data {data} nocoeff")
        lmp.command(f"write_restart {restart}")
        timings["friction_relaxation"] = time.perf_counter() - start
    finally:
        lmp.close()
    start = time.perf_counter()
    check = session.round_trip(restart, s, state)
    timings["restart_check"] = time.perf_counter() - start
    for path in (initial, frictionless_file):
        path.unlink(missing_ok=True)
    return {"settings": s, "lammps_version": version, "state": _summary(state, s),
            "frictionless": _summary(frictionless, s), "log": log, "timings": timings, "restart_check": check,
            "pair_coeff": {"frictionless": pair_coeff_line(s, friction=False),
                           "frictional": pair_coeff_line(s, friction=True)},
            "data": str(data), "restart": str(restart)}
