"""A periodic, polydisperse, frictional Hertz-Mindlin glass-bead packing made in LAMMPS (SI units), and its moduli.

``make_packing`` makes the packing, ``probe_moduli`` measures its elastic
moduli with LAMMPS's own strain-controlled probe, ``rebuild_hertz`` does both
and writes the cache ``data/cache/hertz_mindlin.json`` beside the packing's
LAMMPS data file ``data/cache/hertz_mindlin/packing.data``; ``read_hertz``
reads the cache back, checked. The module depends on numpy, scipy,
``derivations.validate`` and ``derivations.dem.runs.lammps_session`` only.

    python -m derivations.dem.hertz --rebuild            # into hertz_mindlin.new.json, hertz_mindlin/packing.new.data
    python -m derivations.dem.hertz --rebuild --replace  # over the committed hertz_mindlin.json, packing.data

The contact law (LAMMPS 22 Jul 2025, the ``lammps`` wheel; sources read in the
stored copy of github.com/lammps/lammps, src/GRANULAR, and doc/src/pair_granular.rst)
---------------------------------------------------------------------------------
``pair_style granular`` with, for the frictional packing and the probe,

    pair_coeff * * hertz/material E e nu tangential mindlin NULL 1.0 mu damping tsuji cutoff 2 r_max

(``hertz/material`` takes E, the damping coefficient -- the restitution
coefficient e for ``damping tsuji`` -- and nu, in that order; ``mindlin``
takes k_t or NULL, the tangential damping scale x_gamma_t and mu). For two
spheres of the same material (E, nu) with radii R_i, R_j, overlap
delta = R_i + R_j - |x_i - x_j|, R* = R_i R_j / (R_i + R_j):

* normal: F_n = (4/3) E* a delta with a = sqrt(R* delta), that is k_n = dF_n/ddelta = 2 E* a.
  gran_sub_mod_normal.cpp, ``GranSubModNormalHertzMaterial::coeffs_to_local``:
  ``k = FOURTHIRDS * mix_stiffnessE(Emod, Emod, poiss, poiss);``; the force,
  gran_sub_mod_normal_kernel.h ``gran_normal_hertz_force``: ``return k * contact_radius * delta;``,
  with the contact radius ``gran_normal_contact_radius_default``: ``return GRAN_MATH::sqrt(dR);``
  (dR = delta * Reff, granular_model.cpp ``calculate_forces``: ``dR = delta * Reff;``), and
  gran_sub_mod.cpp ``mix_stiffnessE``: ``factor1 = (1 - poiss1 * poiss1) / E1; ... return 1 / (factor1 + factor2);``,
  so E* = E / (2 (1 - nu^2)) for two identical materials.
* tangential (``mindlin`` with k_t = NULL): F_t = -k_t xi, k_t = 8 G* a, xi the
  tangential displacement accumulated from the relative tangential velocity at
  the contact (xi += v_t,rel dt, rotated into the tangent plane each step), capped at mu |F_n|.
  gran_sub_mod_tangential.cpp, ``GranSubModTangentialMindlin::coeffs_to_local``: ``if (k == -1) {``
  (NULL is read as -1, granular_model.cpp ``add_sub_model``) ``... k = 8.0 * mix_stiffnessG(Emod, Emod, poiss, poiss);``
  and ``calculate_forces``: ``k_scaled = k * gm->contact_radius;`` ... ``scale3(-k_scaled, history, fs);``;
  gran_sub_mod.cpp ``mix_stiffnessG``: ``factor1 = 2 * (2 - poiss1) * (1 + poiss1) / E1; ... return 1 / (factor1 + factor2);``,
  so 8 G* with G* = E / (4 (2 - nu)(1 + nu)) = G / (2 (2 - nu)), G = E / (2 (1 + nu)).
  The stiffness multiplies the stored displacement with the current a
  (``mindlin``, not ``mindlin_rescale``): about a state with xi = 0 the
  incremental tangential stiffness is exactly k_t = 8 G* a.
  The slip limit is ``Fscrit = gm->normal_model->get_fncrit() * mu`` with fncrit = |F_n + F_damp|.
* lever arm: the relative tangential velocity uses the radii,
  granular_model.cpp ``calculate_forces``: ``scaleadd3(radi, omegai, radj, omegaj, wr);``
  (v_t,rel = v_t - (R_i w_i + R_j w_j) x n), the torque the distance to the contact plane:
  ``dist_to_contact = radi - 0.5 * delta; scale3(dist_to_contact, torquesi);``
  (R_i - delta/2 for sphere i, R_j - delta/2 for sphere j; torque = -(R - delta/2) n x F_t).
* damping: ``damping tsuji`` (normal eta_n = alpha(e) sqrt(m* k_n'), tangential x_gamma_t = 1
  times it); it vanishes at rest, so it does not enter the static state or the moduli.

The line numbers of these statements differ between the stored versions of
the files (the kernel headers were split out of the .cpp files after the
release), so the functions and statements are quoted instead. The values
are confirmed on the installed LAMMPS by ``contact_law_check`` (two spheres:
the normal force of a known overlap and the tangential force of a known
tangential displacement), stored in the cache.

Protocol (``HERTZ_SETTINGS`` holds every number; SI units, LAMMPS ``units si``)
-------------------------------------------------------------------------------
1. Spheres. n = 3000 radii R0 U(0.8, 1.2) with R0 = 0.5 mm
   (``numpy.random.default_rng(seed)``, seed 1), density 2500 kg/m^3, placed by
   random sequential addition (largest first, no overlaps, each sphere tried at
   uniform random centres until it fits) at solid fraction phi_start = 0.25 in a
   periodic cube, a LAMMPS triclinic ``prism`` with zero tilts (so that the
   probe can tilt it).
2. Time step and damping. k_ref = 2 E* sqrt(R0/2 delta_ref), the normal
   stiffness of two spheres of radius R0 carrying force_margin = 10 times the
   mean contact force at the target pressure, <F> = 4 pi p R0^2 / (phi z) with
   phi = 0.64, z = 6 (0.082 N; k_ref = 1.2e6 N/m); dt = T / steps_per_period
   with T = 2 pi sqrt(m*/k_ref) for two of the smallest spheres (m* = m_min / 2),
   steps_per_period = 50: dt = 6.7e-8 s. Damping: the contacts' ``damping
   tsuji`` with restitution e = 0.1, a global ``fix damping/cundall`` 0.7 0.7
   (Cundall's local non-viscous damping, on forces and torques) and a weak ``fix
   viscous`` gamma = 0.005 x 2 sqrt(k_ref m0) (m0 the mass of a sphere of radius
   R0) with ``fix viscous/sphere`` gamma R0^2 on the spins, which stop rattlers.
   None of them acts at rest.
3. Frictionless compression (session 1, ``tangential linear_nohistory 0 0``:
   no tangential force). ``fix deform`` at true strain rate -fast_rate = -200/s
   on the three edges (``remap x``) to phi_fast = 0.62; then the barostat ``fix
   deform/pressure`` on x, y, z (``couple xyz``, ``normalize/pressure yes``,
   gain and ``max/rate`` barostat_rate = 5/s, ``remap x``: frictionless, so no
   tangential history is lost) at the target p = 100 kPa, run in chunks of
   relax_chunk = 2000 steps until, after at least barostat_min_steps = 50 000
   steps, the virial pressure is within barostat_tolerance = 5 % of the target
   and the largest net force is at most frictionless_tolerance = 0.3 mean
   contact forces (the frictionless packing near jamming keeps rearranging; it
   is not brought to rest: friction, switched on next, arrests it). Written
   with ``write_data`` (full precision).
4. Friction on, at fixed box (session 2, ``read_data`` of that file: every
   tangential spring starts at zero). ``tangential mindlin NULL 1.0 0.5``;
   relaxation to rest (criterion 5). Then, while the pressure is not within
   pressure_tolerance = 1 % of the target, Newton steps: an isotropic strain
   imposed as the probe imposes it (6), by the linear strain that brings
   p^(2/3), linear in the strain for Hertz contacts, to the target (the first
   slope from the mean overlap / (R_i + R_j), later ones secants; at most 1e-3),
   each followed by relaxation to rest. The result is written with
   ``write_data ... nocoeff`` to ``packing.data`` and with ``write_restart`` for
   the probe (a restart keeps the contacts' tangential history: checked by
   reading a strained state back, ``probe["round_trip"]``).
5. Rest. Checked every relax_chunk = 2000 steps with the damping fixes
   removed (``run 0``, so LAMMPS's per-sphere force and torque are the contact
   sums alone): at rest when the largest net force on a sphere and the largest
   torque / radius are at most force_tolerance = 1e-6 times the mean contact
   force, and the kinetic energy (translation and rotation) at most
   n (force_tolerance <F>)^2 / (2 k_ref). After max_relax_steps, an error.
6. The probe, each strain from the restart of step 4 in its own LAMMPS session
   (``workers`` = 2 at a time, one per core; the tangential history restored
   from the restart): the strain eps = 1e-6, + and -, imposed by ``fix deform
   ... remap v`` over load_steps = 2000 steps (``x/y/z delta 0 eps L``; the
   shears as tilts ``yz/xz/xy delta eps L``: u_y = eps z, u_x = eps z, u_x = eps y,
   engineering shear, a simple shear = symmetric shear + spin; the isotropic
   strain as ``x y z delta 0 eps L``, volumetric strain (1 + eps)^3 - 1). For
   the loading the spheres' velocities get the affine field of the strain rate
   (and their angular velocities the spin of a tilt), so they move with the box
   from the start and the tangential springs, which integrate relative
   velocities, load with them (``displace_atoms`` would not load them,
   ENVIRONMENT-NOTES); fix viscous is off while loading (it would resist the
   affine motion). After it the affine velocity and the spin are taken off
   again and the packing relaxed to rest at fixed box (5). The stress is
   LAMMPS's ``compute pressure NULL virial`` (virial only; P compression
   positive, sigma = -P tension positive; it equals -(1/V) sum_c d_c (x) f_c over
   LAMMPS's contacts, ``compute pair/local``, checked on every state).
   K = -(p+ - p-) / (eps_vol+ - eps_vol-) of the isotropic strain; the columns
   C[:, J] = (sigma+ - sigma-) / (2 eps) of the six strains (Voigt order xx, yy,
   zz, yz, xz, xy); G = C_66 (xy), and the isotropic projection of C: kappa =
   (C11 + C22 + C33 + 2 (C12 + C13 + C23)) / 9, G_iso = (C11 + C22 + C33 - (C12
   + C13 + C23) + 3 (C44 + C55 + C66)) / 15. Checked in each run: the state from
   the restart at rest, the contacts before and after (opened or closed:
   counted), max |F_t| / (mu |F_n|) over the checks of each run and the number
   of contacts at slip (|F_t| >= (1 - 1e-9) mu |F_n|).

Measured (the committed cache, ``python -m derivations.dem.hertz --rebuild``,
414 s wall clock on this 2-core machine shared with other work: placement 1 s,
frictionless compression 185 s = 22 578 steps of deform and 106 000 of the
barostat, friction on 48 s = 18 000 steps of relaxation and one Newton step
(linear strain -6.9e-6, 6000 steps), probe 179 s = 14 runs of 21-26 s, two at a
time, 4000 relaxation steps each): 3000 spheres, phi = 0.6315, 8560 contacts,
z = 5.707 (84 rattlers; 5.871 without them), p = 99 277 Pa (sigma = (-97 949,
-98 154, -101 728, 138, -1282, 1176) Pa), mean contact force 0.0875 N, mean
overlap 2.2e-7 m (2.2e-4 of R_i + R_j), largest net force 4.1e-10 N (5e-9 mean
contact forces), max |F_t| / (mu |F_n|) = 0.979 (friction arrested the barostat's
still-rearranging packing: some contacts were mobilised). K = 193.8 MPa,
G = C_66 = 188.3 MPa; C_44 = 190.6, C_55 = 193.4, C_11 = 442.8, C_22 = 441.4,
C_33 = 460.3, C_12 = 65.7, C_13 = 67.2, C_23 = 67.1 MPa; kappa = 193.8 MPa
(K - kappa = 1e-6 K: linear), G_iso = 190.8 MPa; C symmetric to 1.2e-4 of
its largest entry. Checks: no contact opened; in 7 of the 14 runs one contact
closed (a gap below eps (R_i + R_j)); in 3 runs 1-2 contacts reached slip (the
contacts near slip in the reference state); the restart's round trip kept
every tangential force to 8e-13 of the mean contact force.
"""
import argparse
import difflib
import json
import math
import os
import sys
import tempfile
import time
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import validate
from ..validate import InvalidFile
from .runs import lammps_session

__all__ = ["HERTZ_SETTINGS", "HERTZ_CACHE", "HERTZ_DATA", "NEW_HERTZ_CACHE", "NEW_HERTZ_DATA", "HERTZ_REBUILD",
           "STRAINS", "hertz_settings", "pair_coeff_line", "place_spheres", "time_step", "make_packing",
           "probe_moduli", "contact_law_check", "isotropic_projection", "rebuild_hertz", "read_hertz", "main"]

HERTZ_CACHE = Path(__file__).parents[1] / "data" / "cache" / "hertz_mindlin.json"
HERTZ_DATA = HERTZ_CACHE.parent / "hertz_mindlin" / "packing.data"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed files.
NEW_HERTZ_CACHE = HERTZ_CACHE.with_name("hertz_mindlin.new.json")
NEW_HERTZ_DATA = HERTZ_DATA.with_name("packing.new.data")
HERTZ_REBUILD = "python -m derivations.dem.hertz --rebuild"

#: Every setting of the protocol: (default, kind, low, high, low open, what it is); see the module's docstring.
HERTZ_SETTINGS = {
    "n": (3000, "integer", 8, 20000, False, "the number of spheres"),
    "seed": (1, "integer", 0, 2**31 - 1, False, "the seed of numpy.random.default_rng for the radii and centres"),
    "R0": (0.5e-3, "real", 0, None, True, "the mean radius (m)"),
    "radius_low": (0.8, "real", 0, 1, True, "the smallest radius / R0 (radii uniform in [low, high] R0)"),
    "radius_high": (1.2, "real", 1, 2, False, "the largest radius / R0"),
    "E": (70e9, "real", 0, None, True, "Young's modulus of the spheres (Pa; glass)"),
    "nu": (0.2, "real", -1, 0.5, True, "Poisson's ratio of the spheres"),
    "mu": (0.5, "real", 0, 1e4, True, "the friction coefficient (LAMMPS allows mu <= 1e4)"),
    "density": (2500.0, "real", 0, None, True, "the spheres' density (kg/m^3)"),
    "pressure": (1e5, "real", 0, None, True, "the target pressure (Pa)"),
    "pressure_tolerance": (0.01, "real", 0, 0.5, True, "the relative pressure error accepted"),
    "phi_start": (0.25, "real", 0, 0.35, True, "the solid fraction of the random placement"),
    "phi_fast": (0.62, "real", 0.3, 0.74, False, "the solid fraction of the dynamic compression"),
    "fast_rate": (200.0, "real", 0, None, True, "the dynamic compression's true strain rate (1/s)"),
    "barostat_rate": (5.0, "real", 0, None, True, "the gain of fix deform/pressure (1/s; normalized: its largest rate)"),
    "barostat_tolerance": (0.05, "real", 0, 1, True, "the relative pressure error at which the barostat stops"),
    "max_newton": (20, "integer", 1, None, False, "the Newton steps on the box after which it is an error"),
    "steps_per_period": (50, "integer", 10, None, False, "time steps per period T = 2 pi sqrt(m*/k_ref)"),
    "force_margin": (10.0, "real", 1, None, False, "the force of k_ref, in mean contact forces"),
    "restitution": (0.1, "real", 0, 1, True, "the restitution coefficient e of damping tsuji"),
    "cundall": (0.7, "real", 0, 1, False, "the coefficients of fix damping/cundall (force and torque)"),
    "viscous": (0.005, "real", 0, None, False, "the drag of fix viscous (and R0^2 times it: viscous/sphere), in 2 sqrt(k_ref m0)"),
    "force_tolerance": (1e-6, "real", 0, 1, True, "the largest net force at rest, in mean contact forces"),
    "frictionless_tolerance": (0.3, "real", 0, 10, True, "the largest net force / mean force when the barostat stops"),
    "barostat_min_steps": (50000, "integer", 0, None, False, "the barostat's steps before it may stop"),
    "relax_chunk": (2000, "integer", 1, None, False, "the steps between two checks of rest"),
    "max_relax_steps": (600000, "integer", 0, None, False, "the relaxation steps after which not at rest is an error"),
    "strain": (1e-6, "real", 0, 1e-3, True, "the strain amplitude eps of the probe"),
    "load_steps": (2000, "integer", 1, None, False, "the steps over which fix deform applies the strain"),
    "workers": (2, "integer", 1, 64, False, "the probe runs at a time (processes, one LAMMPS session each)"),
}
#: The probe's strains: name -> (the fix deform arguments, d = eps L; the spin of a tilt: (axis, factor) or None).
STRAINS = {
    "iso": ("x delta 0 {d!r} y delta 0 {d!r} z delta 0 {d!r}", None),
    "xx": ("x delta 0 {d!r}", None), "yy": ("y delta 0 {d!r}", None), "zz": ("z delta 0 {d!r}", None),
    "yz": ("yz delta {d!r}", (0, -0.5)), "xz": ("xz delta {d!r}", (1, 0.5)), "xy": ("xy delta {d!r}", (2, -0.5)),
}
_VOIGT = ("xx", "yy", "zz", "yz", "xz", "xy")
#: LAMMPS's pressure vector order (xx, yy, zz, xy, xz, yz) as indices into the Voigt order.
_FROM_LAMMPS = (0, 1, 2, 5, 4, 3)
#: The affine velocity of each strain: (velocity component, coordinate) pairs (rate eps_dot).
_AFFINE = {"iso": ((0, 0), (1, 1), (2, 2)), "xx": ((0, 0),), "yy": ((1, 1),), "zz": ((2, 2),),
           "yz": ((1, 2),), "xz": ((0, 2),), "xy": ((0, 1),)}


def hertz_settings(settings=None, /):
    """The protocol's settings: the defaults of ``HERTZ_SETTINGS`` updated with ``settings`` (a dict or None), checked.

    >>> hertz_settings({"n": 200})["n"], hertz_settings()["E"]
    (200, 70000000000.0)
    >>> hertz_settings({"presure": 1e5})
    Traceback (most recent call last):
    ...
    ValueError: unknown setting 'presure' (did you mean 'pressure'?): see HERTZ_SETTINGS
    """
    if settings is None:
        settings = {}
    if not isinstance(settings, dict):
        raise ValueError(f"settings = {settings!r} must be a dict of the protocol's settings (e.g. {{'n': 200}})")
    out = {name: spec[0] for name, spec in HERTZ_SETTINGS.items()}
    for name, value in settings.items():
        if name not in HERTZ_SETTINGS:
            near = difflib.get_close_matches(str(name), list(HERTZ_SETTINGS), n=1)
            raise ValueError(f"unknown setting {name!r}" + (f" (did you mean {near[0]!r}?)" if near else "")
                             + ": see HERTZ_SETTINGS")
        out[name] = value
    for name, (_, kind, low, high, low_open, what) in HERTZ_SETTINGS.items():
        if kind == "integer":
            out[name] = validate.integer(out[name], name, low=low, high=high, fix=what)
        else:
            out[name] = validate.real(out[name], name, low=low, high=high, low_open=low_open, fix=what)
    if not out["radius_low"] < out["radius_high"]:
        raise ValueError(f"radius_low = {out['radius_low']!r} must be below radius_high = {out['radius_high']!r}")
    if not out["phi_start"] < out["phi_fast"]:
        raise ValueError(f"phi_start = {out['phi_start']!r} must be below phi_fast = {out['phi_fast']!r}")
    return out


def _moduli(s):
    """E* and G* of two spheres of the settings' material (LAMMPS's mixing, see the module's docstring)."""
    E, nu = s["E"], s["nu"]
    return E / (2 * (1 - nu**2)), E / (4 * (2 - nu) * (1 + nu))


def pair_coeff_line(s, *, friction):
    """The ``pair_coeff`` command of the frictional packing, or (``friction=False``) of the frictionless compression.

    The frictionless law has no tangential force (``linear_nohistory`` with mu = 0).

    >>> print(pair_coeff_line(hertz_settings(), friction=True))
    pair_coeff * * hertz/material 70000000000.0 0.1 0.2 tangential mindlin NULL 1.0 0.5 damping tsuji cutoff 0.0012
    >>> print(pair_coeff_line(hertz_settings(), friction=False))
    pair_coeff * * hertz/material 70000000000.0 0.1 0.2 tangential linear_nohistory 0.0 0.0 damping tsuji cutoff 0.0012
    """
    cutoff = 2 * s["radius_high"] * s["R0"]
    if friction:
        law = f"{s['restitution']!r} {s['nu']!r} tangential mindlin NULL 1.0 {s['mu']!r} damping tsuji"
    else:
        law = f"{s['restitution']!r} {s['nu']!r} tangential linear_nohistory 0.0 0.0 damping tsuji"
    return f"pair_coeff * * hertz/material {s['E']!r} {law} cutoff {cutoff!r}"


def _mass(s, radius):
    return s["density"] * 4 / 3 * math.pi * radius**3


def time_step(s):
    """(dt, k_ref, <F>): the time step, the reference normal stiffness and the estimated mean contact force.

    See the module's docstring, step 2.

    >>> dt, k_ref, force = time_step(hertz_settings())
    >>> f"{dt:.3g} s, {k_ref:.3g} N/m, {force:.3g} N"
    '6.7e-08 s, 1.18e+06 N/m, 0.0818 N'
    """
    E_star, _ = _moduli(s)
    R0, R_star = s["R0"], s["R0"] / 2
    force = 4 * math.pi * s["pressure"] * R0**2 / (0.64 * 6)
    delta = (3 * s["force_margin"] * force / (4 * E_star * math.sqrt(R_star))) ** (2 / 3)
    k_ref = 2 * E_star * math.sqrt(R_star * delta)
    m_star = _mass(s, s["radius_low"] * R0) / 2
    return 2 * math.pi * math.sqrt(m_star / k_ref) / s["steps_per_period"], k_ref, force


def place_spheres(s):
    """(radii, centres, L): the radii (largest first) and non-overlapping random centres in the periodic cube [0, L)^3.

    Random sequential addition at solid fraction phi_start (module docstring, step 1).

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


def _begin(lmp, s, data, *, friction, restart=False):
    """Start a session: the spheres from a data file (or a restart), the contact law, integration, damping, computes."""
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
    gamma = s["viscous"] * 2 * math.sqrt(k_ref * _mass(s, s["R0"]))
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


def _state(lmp, s):
    """The state now (the damping fixes taken off for ``run 0``, then put back): forces, contacts, stress, energy."""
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
    sigma = -virial[list(_FROM_LAMMPS)]  # Voigt order, tension positive
    summed = -np.einsum("ca,cb->ab", dx, normal + tangential) / box["volume"]
    summed = np.array([summed[a, b] for a, b in ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))])
    stress_check = float(np.abs(summed - sigma).max() / max(np.abs(sigma).max(), 1e-300))
    return {"x": get["x"], "v": get["v"], "f": get["f"], "radius": radius, "mass": mass, "max_force": float(np.abs(get["f"]).max()),
            "max_torque": float((np.linalg.norm(get["torque"], axis=1) / radius).max()),
            "max_net_force": float(np.linalg.norm(get["f"], axis=1).max()), "ke": ke,
            "pairs": ids, "overlap": radius[ids[:, 0]] + radius[ids[:, 1]] - distance, "fn": fn, "ft": ft,
            "mean_force": mean_force, "contact_atom_sum": float(counts.sum()), "box": box,
            "sigma": sigma, "pressure": float(virial[:3].mean()), "virial": virial, "stress_check": stress_check}


def _at_rest(state, s, tolerance=None):
    _, k_ref, _ = time_step(s)
    tol = (s["force_tolerance"] if tolerance is None else tolerance) * state["mean_force"]
    return (state["mean_force"] > 0 and state["max_net_force"] <= tol and state["max_torque"] <= tol
            and state["ke"] <= len(state["x"]) * tol**2 / (2 * k_ref))


def _relax(lmp, s, what, *, watch=None, tolerance=None):
    """Run in chunks until at rest (force_tolerance, or ``tolerance``); (steps, state). ``watch(state)`` sees every check."""
    steps = 0
    state = _state(lmp, s)
    if watch:
        watch(state)
    while not _at_rest(state, s, tolerance):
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
        state = _state(lmp, s)
        if watch:
            watch(state)
    return steps, state


def _progress(total, desc):
    """A tqdm bar on a terminal, else a stand-in that does nothing."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, desc=desc, leave=False)

    class Quiet:
        def update(self, n=1):
            pass

        def set_postfix_str(self, text):
            pass

        def close(self):
            pass

    return Quiet()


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
        state = _state(lmp, s)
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


def _strain(lmp, s, name, eps, state):
    """Impose strain ``name`` of amplitude eps on the packing in ``state`` (at rest) as the probe does (step 6)."""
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
        _strain(lmp, s, "iso", step, state)
        strain = (1 + strain) * (1 + step) - 1
        steps, state = _relax(lmp, s, f"the frictional packing after Newton step {len(newton)}")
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
        _begin(lmp, s, initial, friction=False)
        start = time.perf_counter()
        frictionless = _compress(lmp, s, log)
        lmp.command(f"write_data {frictionless_file} nocoeff")
        timings["frictionless_compression"] = time.perf_counter() - start
    finally:
        lmp.close()
    lmp = lammps_session()
    try:
        start = time.perf_counter()
        _begin(lmp, s, frictionless_file, friction=True)
        steps, state = _relax(lmp, s, "the frictional packing at fixed box")
        log["friction_relax_steps"] = steps
        log["friction_relax_pressure"] = state["pressure"]
        state = _adjust(lmp, s, state, log)
        lmp.command(f"write_data {data} nocoeff")
        lmp.command(f"write_restart {restart}")
        timings["friction_relaxation"] = time.perf_counter() - start
    finally:
        lmp.close()
    start = time.perf_counter()
    check = _restart_check(restart, s, state)
    timings["restart_check"] = time.perf_counter() - start
    for path in (initial, frictionless_file):
        path.unlink(missing_ok=True)
    return {"settings": s, "lammps_version": version, "state": _summary(state, s),
            "frictionless": _summary(frictionless, s), "log": log, "timings": timings, "restart_check": check,
            "pair_coeff": {"frictionless": pair_coeff_line(s, friction=False),
                           "frictional": pair_coeff_line(s, friction=True)},
            "data": str(data), "restart": str(restart)}


def _same_contacts(a, b):
    """(opened, closed): the contacts of state a missing in b, and those of b new against a."""
    old = set(map(tuple, a["pairs"].tolist()))
    new = set(map(tuple, b["pairs"].tolist()))
    return len(old - new), len(new - old)


def _restart_check(restart, s, state):
    """Read the restart back in a new session: the same contacts and forces, the tangential ones too?"""
    lmp = lammps_session()
    try:
        _begin(lmp, s, restart, friction=True, restart=True)
        again = _state(lmp, s)
    finally:
        lmp.close()
    opened, closed = _same_contacts(state, again)
    scale = state["mean_force"]
    out = {"contacts_lost": opened, "contacts_new": closed, "max_position_change": float(np.abs(again["x"] - state["x"]).max())}
    if not (opened or closed):
        a = dict(zip(map(tuple, state["pairs"].tolist()), zip(state["fn"], state["ft"])))
        b = dict(zip(map(tuple, again["pairs"].tolist()), zip(again["fn"], again["ft"])))
        out["max_fn_change_over_mean_force"] = float(max(abs(a[p][0] - b[p][0]) for p in a) / scale)
        out["max_ft_change_over_mean_force"] = float(max(abs(a[p][1] - b[p][1]) for p in a) / scale)
        out["max_ft_over_mean_force"] = float(max(v[1] for v in a.values()) / scale)
    return out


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


def _probe_run(task):
    """One strain of the probe (protocol step 6) from the restart; the stress before and after, and the checks."""
    restart, s, name, sign, round_trip = task
    start = time.perf_counter()
    eps = sign * s["strain"]
    lmp = lammps_session()
    try:
        _begin(lmp, s, restart, friction=True, restart=True)
        before = _state(lmp, s)
        old = set(map(tuple, before["pairs"].tolist()))
        checks = {"max_ft_over_mu_fn": 0.0, "slipping": 0, "opened": 0, "closed": 0}

        def watch(state):
            ratio = state["ft"] / (s["mu"] * state["fn"])
            new = set(map(tuple, state["pairs"].tolist()))
            checks["max_ft_over_mu_fn"] = max(checks["max_ft_over_mu_fn"], float(ratio.max()))
            checks["slipping"] = max(checks["slipping"], int((ratio >= 1 - 1e-9).sum()))
            checks["opened"] = max(checks["opened"], len(old - new))
            checks["closed"] = max(checks["closed"], len(new - old))

        watch(before)
        at_rest_before = _at_rest(before, s)
        _strain(lmp, s, name, eps, before)
        steps, after = _relax(lmp, s, f"the probe's strain {name} {'+' if sign > 0 else '-'}{s['strain']!r}",
                              watch=watch)
        trip = None
        if round_trip:
            folder = Path(tempfile.mkdtemp(prefix="hertz-trip-"))
            lmp.command(f"write_restart {folder / 'strained.restart'}")
    finally:
        lmp.close()
    if round_trip:
        trip = _round_trip(folder / "strained.restart", s, after)
        (folder / "strained.restart").unlink(missing_ok=True)
        folder.rmdir()
    opened, closed = _same_contacts(before, after)
    return {"strain": name, "sign": sign, "eps": eps, "sigma_before": before["sigma"].tolist(),
            "sigma_after": after["sigma"].tolist(), "pressure_before": before["pressure"],
            "pressure_after": after["pressure"], "volume_before": before["box"]["volume"],
            "volume_after": after["box"]["volume"], "box_after": after["box"], "relax_steps": steps,
            "at_rest_before": bool(at_rest_before), "contacts_before": int(len(before["fn"])),
            "contacts_after": int(len(after["fn"])), "opened": opened, "closed": closed,
            "max_opened_or_closed_during": max(checks["opened"], checks["closed"]),
            "max_ft_over_mu_fn": checks["max_ft_over_mu_fn"], "slipping": checks["slipping"],
            "max_ft_over_mu_fn_after": float((after["ft"] / (s["mu"] * after["fn"])).max()),
            "max_net_force_after": after["max_net_force"], "mean_contact_force_after": after["mean_force"],
            "stress_from_contacts_relative_difference": max(before["stress_check"], after["stress_check"]),
            "round_trip": trip, "seconds": time.perf_counter() - start}


def _round_trip(restart, s, state):
    """Whether a restart keeps the tangential history: the contact forces of ``state`` read back from ``restart``."""
    lmp = lammps_session()
    try:
        _begin(lmp, s, restart, friction=True, restart=True)
        again = _state(lmp, s)
    finally:
        lmp.close()
    opened, closed = _same_contacts(state, again)
    out = {"contacts_lost": opened, "contacts_new": closed,
           "max_position_change": float(np.abs(again["x"] - state["x"]).max()),
           "max_ft_over_mean_force": float(state["ft"].max() / state["mean_force"])}
    if not (opened or closed):
        a = dict(zip(map(tuple, state["pairs"].tolist()), zip(state["fn"], state["ft"])))
        b = dict(zip(map(tuple, again["pairs"].tolist()), zip(again["fn"], again["ft"])))
        out["max_fn_change_over_mean_force"] = float(max(abs(a[p][0] - b[p][0]) for p in a) / state["mean_force"])
        out["max_ft_change_over_mean_force"] = float(max(abs(a[p][1] - b[p][1]) for p in a) / state["mean_force"])
    return out


def isotropic_projection(C):
    """(kappa, G): the bulk and shear moduli of the isotropic projection of a 6 x 6 Voigt stiffness (engineering shear).

    kappa = (C11 + C22 + C33 + 2 (C12 + C13 + C23)) / 9, G = (C11 + C22 + C33 - (C12 + C13 + C23) + 3 (C44 + C55 + C66)) / 15.

    >>> lam, G = 2.0, 1.0
    >>> C = np.zeros((6, 6)); C[:3, :3] = lam; C[range(3), range(3)] += 2 * G; C[range(3, 6), range(3, 6)] = G
    >>> isotropic_projection(C)
    (2.6666666666666665, 1.0)
    """
    C = validate.finite_array(C, "C", shape=(6, 6), fix="a 6 x 6 Voigt stiffness")
    diagonal = C[0, 0] + C[1, 1] + C[2, 2]
    off = (C[0, 1] + C[0, 2] + C[1, 2] + C[1, 0] + C[2, 0] + C[2, 1]) / 2
    shear = C[3, 3] + C[4, 4] + C[5, 5]
    return float((diagonal + 2 * off) / 9), float((diagonal - off + 3 * shear) / 15)


def probe_moduli(restart, settings=None, /, *, strains=tuple(STRAINS)):
    """The moduli of the packing in ``restart`` (``make_packing``'s), by LAMMPS's strain-controlled probe (step 6).

    ``strains``: which of ``STRAINS`` to run, each + and -. Returns K (from
    ``iso``), G (from ``xy``), each measured column of C (Voigt, Pa), the
    isotropic projection when all six columns are there, every run's record
    and the checks (contacts opened or closed, slip). Runs ``workers`` at a
    time in their own processes. Skipped as a doctest (about 1 s a run for 150
    spheres, a minute for 3000):

    >>> packing = make_packing({"n": 150})  # doctest: +SKIP
    >>> probe = probe_moduli(packing["restart"], {"n": 150}, strains=("iso", "xy"))  # doctest: +SKIP
    >>> probe["K"] > 0 and probe["G"] > 0  # doctest: +SKIP
    True
    """
    s = hertz_settings(settings)
    unknown = [name for name in strains if name not in STRAINS]
    if unknown or not strains:
        raise ValueError(f"strains = {strains!r}: each must be one of {', '.join(STRAINS)}")
    restart = Path(restart)
    if not restart.is_file():
        raise FileNotFoundError(f"{restart} is missing: make it with make_packing")
    tasks = [(str(restart), s, name, sign, k == 0) for k, (name, sign) in
             enumerate((name, sign) for name in strains for sign in (1, -1))]
    bar = _progress(len(tasks), "probe")
    runs = []
    start = time.perf_counter()
    if s["workers"] == 1:
        for task in tasks:
            runs.append(_probe_run(task))
            bar.update()
    else:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=min(s["workers"], len(tasks)),
                                 mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(_probe_run, task) for task in tasks]
            for future in as_completed(futures):
                bar.update()
            runs = [future.result() for future in futures]
    bar.close()
    by = {(run["strain"], run["sign"]): run for run in runs}
    out = {"strain": s["strain"], "runs": runs, "seconds": time.perf_counter() - start, "columns": {}}
    for name in strains:
        plus, minus = by[name, 1], by[name, -1]
        if name == "iso":
            ev_plus = plus["volume_after"] / plus["volume_before"] - 1
            ev_minus = minus["volume_after"] / minus["volume_before"] - 1
            out["K"] = -(plus["pressure_after"] - minus["pressure_after"]) / (ev_plus - ev_minus)
            out["iso_volumetric_strains"] = [ev_plus, ev_minus]
            out["iso_stress_change"] = ((np.array(plus["sigma_after"]) - np.array(minus["sigma_after"]))
                                        / (ev_plus - ev_minus)).tolist()
        else:
            out["columns"][name] = ((np.array(plus["sigma_after"]) - np.array(minus["sigma_after"]))
                                    / (plus["eps"] - minus["eps"])).tolist()
    if "xy" in out["columns"]:
        out["G"] = out["columns"]["xy"][5]
    if all(name in out["columns"] for name in _VOIGT):
        C = np.column_stack([out["columns"][name] for name in _VOIGT])
        out["C"] = C.tolist()
        out["kappa_iso"], out["G_iso"] = isotropic_projection(C)
        out["asymmetry"] = float(np.abs(C - C.T).max() / np.abs(C).max())
    out["checks"] = {
        "opened": sum(run["opened"] for run in runs), "closed": sum(run["closed"] for run in runs),
        "max_opened_or_closed_during": max(run["max_opened_or_closed_during"] for run in runs),
        "max_ft_over_mu_fn": max(run["max_ft_over_mu_fn"] for run in runs),
        "slipping": max(run["slipping"] for run in runs),
        "all_at_rest_before": all(run["at_rest_before"] for run in runs),
        "stress_from_contacts_relative_difference": max(run["stress_from_contacts_relative_difference"] for run in runs),
    }
    out["round_trip"] = next(run["round_trip"] for run in runs if run["round_trip"] is not None)
    return out


def contact_law_check(settings=None, /):
    """The installed LAMMPS's Hertz-Mindlin law on two spheres against the formulas of the module's docstring.

    Spheres of radii 1.1 R0 and 0.9 R0 with overlap 1e-4 R0 (along x):
    LAMMPS's normal force against (4/3) E* sqrt(R* delta) delta; then sphere
    2 given a velocity along y for 100 steps with no time integration (the
    centres stay, the tangential displacement grows by v dt each step), its
    velocity set back to zero and the tangential force read in ``run 0``
    (no damping, no history update) against k_t xi = 8 G* a xi, and the
    torques against (R - delta/2) |F_t|. Returns the relative errors and the
    values.

    >>> from importlib.util import find_spec
    >>> check = contact_law_check() if find_spec("lammps") else None
    >>> check is None or max(check["normal_error"], check["tangential_error"], check["torque_error"]) < 1e-9
    True
    """
    s = hertz_settings(settings)
    R0 = s["R0"]
    R1, R2, delta = 1.1 * R0, 0.9 * R0, 1e-4 * R0
    R_star = R1 * R2 / (R1 + R2)
    E_star, G_star = _moduli(s)
    a = math.sqrt(R_star * delta)
    dt, _, _ = time_step(s)
    velocity, steps = 1e-3, 100
    xi = velocity * steps * dt
    lmp = lammps_session()
    try:
        side = 10 * R0
        for line in ["units si", "atom_style sphere", "dimension 3", "boundary f f f", "atom_modify map array",
                     f"region box block {-side!r} {side!r} {-side!r} {side!r} {-side!r} {side!r}", "create_box 1 box",
                     "create_atoms 1 single 0.0 0.0 0.0", f"create_atoms 1 single {R1 + R2 - delta!r} 0.0 0.0",
                     f"set atom 1 diameter {2 * R1!r}", f"set atom 2 diameter {2 * R2!r}",
                     f"set type 1 density {s['density']!r}", "pair_style granular",
                     pair_coeff_line(s, friction=True), "comm_modify vel yes", f"neighbor {0.2 * R0!r} bin",
                     f"timestep {dt!r}", "compute local all pair/local fx fy fz p1 p2 p3", "run 0"]:
            lmp.command(line)
        normal = float(np.linalg.norm(lmp.numpy.extract_compute("local", 2, 2)[0][:3]))
        lmp.command("velocity all set 0.0 0.0 0.0")
        lmp.command(f"set atom 2 vx 0.0 vy {velocity!r} vz 0.0")
        lmp.command(f"run {steps}")
        lmp.command("velocity all set 0.0 0.0 0.0")
        lmp.command("run 0")
        tangential = float(np.linalg.norm(lmp.numpy.extract_compute("local", 2, 2)[0][3:6]))
        torque = np.linalg.norm(np.array(lmp.numpy.extract_atom("torque")[:2], dtype=float), axis=1)
        order = np.argsort(np.array(lmp.numpy.extract_atom("id"))[:2])
        torque = torque[order]
    finally:
        lmp.close()
    expected_normal = 4 / 3 * E_star * a * delta
    expected_tangential = 8 * G_star * a * xi
    arms = np.array([R1 - delta / 2, R2 - delta / 2])
    return {"normal": normal, "normal_expected": expected_normal,
            "normal_error": abs(normal / expected_normal - 1),
            "tangential": tangential, "tangential_expected": expected_tangential,
            "tangential_error": abs(tangential / expected_tangential - 1),
            "torque": torque.tolist(), "torque_expected": (arms * tangential).tolist(),
            "torque_error": float(np.abs(torque / (arms * tangential) - 1).max()),
            "torque_error_with_radius": float(np.abs(torque / (np.array([R1, R2]) * tangential) - 1).max()),
            "tangential_over_mu_normal": tangential / (s["mu"] * normal)}


#: The cache's top-level keys.
CACHE_KEYS = ("settings", "lammps_version", "pair_coeff", "units", "sign_convention", "contact_law", "state",
              "frictionless", "log", "restart_check", "probe", "timings", "data_file", "data_sha256")
_UNITS = "SI: m, kg, s, N, Pa"
_SIGNS = ("sigma: the stress, tension positive, Voigt order xx yy zz yz xz xy; virial_pressure_tensor and pressure: "
          "LAMMPS's compute pressure NULL virial, compression positive, LAMMPS's order xx yy zz xy xz yz "
          "(sigma = -P); columns: d sigma / d strain, engineering shear; K = -dp/d eps_vol")


def _sha256(path):
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def rebuild_hertz(*, path=HERTZ_CACHE, data=HERTZ_DATA, settings=None):
    """Make the packing, probe it and write the cache (JSON) and the packing's data file, each atomically.

    About 15 minutes on this 2-core machine for the default 3000 spheres.
    Skipped as a doctest: it runs LAMMPS and rewrites the files.

    >>> rebuild_hertz()["state"]["spheres"]  # doctest: +SKIP
    3000
    """
    path, data = Path(path), Path(data)
    if data.parent == HERTZ_DATA.parent:
        data.parent.mkdir(exist_ok=True)  # the package's own cache folder
    validate.file_target(path)
    validate.file_target(data, name="data")
    start = time.perf_counter()
    contact_law = contact_law_check(settings)
    contact_seconds = time.perf_counter() - start
    folder = Path(tempfile.mkdtemp(prefix="hertz-rebuild-"))
    try:
        packing = make_packing(settings, data=folder / "packing.data", restart=folder / "packing.restart")
        probe = probe_moduli(folder / "packing.restart", settings)
        validate.write_atomically(data, (folder / "packing.data").read_bytes())
    finally:
        for item in folder.iterdir():
            item.unlink()
        folder.rmdir()
    timings = {**packing["timings"], "contact_law_check": contact_seconds, "probe": probe["seconds"],
               "total": time.perf_counter() - start}
    try:
        name = str(data.relative_to(path.parent))
    except ValueError:
        name = str(data)
    cache = {"settings": packing["settings"], "lammps_version": packing["lammps_version"],
             "pair_coeff": packing["pair_coeff"], "units": _UNITS, "sign_convention": _SIGNS,
             "contact_law": contact_law, "state": packing["state"], "frictionless": packing["frictionless"],
             "log": packing["log"], "restart_check": packing["restart_check"], "probe": probe, "timings": timings,
             "data_file": name, "data_sha256": _sha256(data)}
    validate.write_atomically(path, json.dumps(cache, indent=1, sort_keys=True) + "\n")
    return cache


def read_hertz(*, path=HERTZ_CACHE):
    """The cache of the Hertz-Mindlin packing and its probe, checked (kept while the file is unchanged; a fresh copy).

    Checked: valid JSON with exactly ``CACHE_KEYS``; the settings those of
    ``hertz_settings``; the state's pressure, solid fraction, coordination and
    stress finite (sigma = -P on every component) and the pressure within the
    pressure tolerance of the target; the probe's K and G finite and positive,
    its columns six finite numbers each. A file that fails raises
    ``validate.InvalidFile`` naming it.

    >>> cache = read_hertz()
    >>> cache["state"]["spheres"], cache["probe"]["K"] > 0, cache["probe"]["G"] > 0
    (3000, True, True)
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run {HERTZ_REBUILD}")
    stat = path.stat()
    return json.loads(json.dumps(_read_hertz(str(path), stat.st_mtime_ns, stat.st_size)))


@lru_cache(maxsize=4)
def _read_hertz(path, mtime_ns, size):
    cache = validate.read_json(path, keys=CACHE_KEYS)
    problem = _cache_problem(cache)
    if problem:
        raise InvalidFile(path, f"{problem} (rebuild it with {HERTZ_REBUILD})")
    return cache


def _numbers(values, count):
    return isinstance(values, list) and len(values) == count and all(validate.is_real(v) for v in values)


def _cache_problem(cache):
    """What is wrong with the cache's content, or None."""
    try:
        s = hertz_settings(cache["settings"])
    except ValueError as error:
        return f"its settings are not the protocol's: {error}"
    if s != cache["settings"]:
        return "its settings are incomplete: it must hold every setting of HERTZ_SETTINGS"
    state, probe = cache["state"], cache["probe"]
    if not isinstance(state, dict) or not isinstance(probe, dict):
        return "state and probe must be objects"
    for name, low in (("pressure", 0), ("phi", 0), ("z", 0), ("mean_normal_force", 0), ("max_ft_over_mu_fn", 0)):
        if not validate.is_real(state.get(name), low=low):
            return f"state.{name} = {state.get(name)!r} must be a finite number >= {low}"
    if not (validate.is_count(state.get("spheres")) and validate.is_count(state.get("contacts"))):
        return "state.spheres and state.contacts must be whole numbers"
    if not state["phi"] < 1:
        return f"state.phi = {state['phi']!r} must be below 1"
    if not abs(state["pressure"] / s["pressure"] - 1) <= s["pressure_tolerance"]:
        return (f"state.pressure = {state['pressure']!r} Pa is not within {s['pressure_tolerance']!r} of the target "
                f"{s['pressure']!r} Pa")
    if not (_numbers(state.get("sigma"), 6) and _numbers(state.get("virial_pressure_tensor"), 6)):
        return "state.sigma and state.virial_pressure_tensor must be 6 finite numbers each"
    P, sigma = state["virial_pressure_tensor"], state["sigma"]
    if not all(abs(sigma[k] + P[j]) <= 1e-12 * max(map(abs, P)) for k, j in enumerate(_FROM_LAMMPS)):
        return "state.sigma is not -virial_pressure_tensor (reordered to Voigt xx yy zz yz xz xy)"
    for name in ("K", "G"):
        if not (validate.is_real(probe.get(name)) and probe[name] > 0):
            return f"probe.{name} = {probe.get(name)!r} must be a finite number > 0"
    columns = probe.get("columns")
    if not isinstance(columns, dict) or not all(k in _VOIGT and _numbers(v, 6) for k, v in columns.items()):
        return "probe.columns must map strains (xx yy zz yz xz xy) to 6 finite numbers each"
    if not isinstance(probe.get("checks"), dict):
        return "probe.checks must be an object"
    return None


def main(argv=None, /):
    """``python -m derivations.dem.hertz``: with no option it prints its usage and exits with status 2.

    ``--rebuild`` makes the packing and probes it, writing ``NEW_HERTZ_CACHE`` and
    ``NEW_HERTZ_DATA`` beside the committed files unless given ``--replace``.

    >>> main([])  # the usage goes to stderr
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.dem.hertz", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild", action="store_true",
                        help=f"make the packing and probe it in LAMMPS; write {NEW_HERTZ_CACHE.name} and "
                             f"{HERTZ_DATA.parent.name}/{NEW_HERTZ_DATA.name}")
    parser.add_argument("--replace", action="store_true",
                        help=f"with --rebuild: write over the committed {HERTZ_CACHE.name} and "
                             f"{HERTZ_DATA.parent.name}/{HERTZ_DATA.name}")
    args = parser.parse_args(argv)
    if args.replace and not args.rebuild:
        parser.error("--replace needs --rebuild (it says where the rebuild writes)")
    if not args.rebuild:
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --rebuild (see --help)", file=sys.stderr)
        return 2
    path, data = (HERTZ_CACHE, HERTZ_DATA) if args.replace else (NEW_HERTZ_CACHE, NEW_HERTZ_DATA)
    cache = rebuild_hertz(path=path, data=data)
    state, probe = cache["state"], cache["probe"]
    print(f"{state['spheres']} spheres, phi {state['phi']:.4f}, z {state['z']:.3f}, pressure {state['pressure']:.6g} Pa; "
          f"K {probe['K']:.6g} Pa, G {probe['G']:.6g} Pa")
    print(f"written: {path}\nwritten: {data}" + ("" if args.replace else (
        f"\nbeside the committed {HERTZ_CACHE.name} and {HERTZ_DATA.name} (unchanged): rerun with --replace to "
        "write over them")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
