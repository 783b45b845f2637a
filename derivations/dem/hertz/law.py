"""LAMMPS's Hertz-Mindlin contact law: the ``pair_coeff`` line, the time step it sets, its check on two spheres.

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

>>> print(pair_coeff_line(hertz_settings(), friction=True).split(" tangential")[0])
pair_coeff * * hertz/material 70000000000.0 0.1 0.2
"""
import math

import numpy as np

from ..runs import lammps_session
from .settings import hertz_settings, sphere_mass

__all__ = ["pair_coeff_line", "time_step", "contact_law_check"]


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


def time_step(s):
    """(dt, k_ref, <F>): the time step, the reference normal stiffness and the estimated mean contact force.

    See the package's docstring (``derivations.dem.hertz``), protocol step 2.

    >>> dt, k_ref, force = time_step(hertz_settings())
    >>> f"{dt:.3g} s, {k_ref:.3g} N/m, {force:.3g} N"
    '6.7e-08 s, 1.18e+06 N/m, 0.0818 N'
    """
    E_star, _ = _moduli(s)
    R0, R_star = s["R0"], s["R0"] / 2
    force = 4 * math.pi * s["pressure"] * R0**2 / (0.64 * 6)
    delta = (3 * s["force_margin"] * force / (4 * E_star * math.sqrt(R_star))) ** (2 / 3)
    k_ref = 2 * E_star * math.sqrt(R_star * delta)
    m_star = sphere_mass(s, s["radius_low"] * R0) / 2
    return 2 * math.pi * math.sqrt(m_star / k_ref) / s["steps_per_period"], k_ref, force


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
