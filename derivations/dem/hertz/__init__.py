"""A periodic, polydisperse, frictional Hertz-Mindlin glass-bead packing made in LAMMPS (SI units), and its moduli.

``make_packing`` makes the packing, ``probe_moduli`` measures its elastic
moduli with LAMMPS's own strain-controlled probe, ``rebuild_hertz`` does both
and writes the cache ``data/cache/hertz_mindlin.json`` beside the packing's
LAMMPS data file ``data/cache/hertz_mindlin/packing.data``; ``read_hertz``
reads the cache back, checked. The package depends on numpy, scipy,
``derivations.validate`` and ``derivations.dem.runs.lammps_session`` only.

    python -m derivations.dem.hertz --rebuild            # into hertz_mindlin.new.json, hertz_mindlin/packing.new.data
    python -m derivations.dem.hertz --rebuild --replace  # over the committed hertz_mindlin.json, packing.data

Its modules (the package re-exports their public names, and holds the command line, ``main``):

- ``settings``: ``HERTZ_SETTINGS`` (every number of the protocol below) and
  ``hertz_settings``, the probe's ``STRAINS``;
- ``law``: LAMMPS's Hertz-Mindlin contact law (its source quoted), the
  ``pair_coeff`` line, the time step, ``contact_law_check``;
- ``session``: one LAMMPS session of the packing (start it, read its state,
  relax it to rest, strain it);
- ``preparation``: ``place_spheres`` and ``make_packing`` (steps 1-5);
- ``probe``: ``probe_moduli`` (step 6) and ``isotropic_projection``;
- ``cache``: ``rebuild_hertz``, ``read_hertz`` and the cache's paths.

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

>>> from derivations.dem import hertz
>>> hertz.read_hertz()["probe"]["G"] > 0
True
"""
import argparse
import sys

from .cache import (CACHE_KEYS, HERTZ_CACHE, HERTZ_DATA, HERTZ_REBUILD, NEW_HERTZ_CACHE, NEW_HERTZ_DATA, read_hertz,
                    rebuild_hertz)
from .law import contact_law_check, pair_coeff_line, time_step
from .preparation import make_packing, place_spheres
from .probe import isotropic_projection, probe_moduli
from .settings import HERTZ_SETTINGS, STRAINS, hertz_settings

__all__ = ["HERTZ_SETTINGS", "HERTZ_CACHE", "HERTZ_DATA", "NEW_HERTZ_CACHE", "NEW_HERTZ_DATA", "HERTZ_REBUILD",
           "STRAINS", "hertz_settings", "pair_coeff_line", "place_spheres", "time_step", "make_packing",
           "probe_moduli", "contact_law_check", "isotropic_projection", "rebuild_hertz", "read_hertz", "main",
           "CACHE_KEYS"]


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
