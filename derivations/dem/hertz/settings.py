"""The protocol's settings, ``HERTZ_SETTINGS`` checked by ``hertz_settings``; the probe's strains; the stress orders.

Every number of the protocol (the package's docstring, ``derivations.dem.hertz``)
is a setting here, with its range; the other modules take the checked dict.

>>> s = hertz_settings({"n": 200})
>>> s["n"], s["pressure"], list(STRAINS)
(200, 100000.0, ['iso', 'xx', 'yy', 'zz', 'yz', 'xz', 'xy'])
"""
import difflib
import math

from ... import validate
from ...voigt import LABELS

__all__ = ["HERTZ_SETTINGS", "STRAINS", "VOIGT", "FROM_LAMMPS", "hertz_settings", "sphere_mass"]

#: Every setting of the protocol: (default, kind, low, high, low open, what it is); see the package's docstring.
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
#: The Voigt order of the stress and strain components (engineering shear).
VOIGT = LABELS
#: LAMMPS's pressure vector order (xx, yy, zz, xy, xz, yz) as indices into the Voigt order.
FROM_LAMMPS = (0, 1, 2, 5, 4, 3)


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


def sphere_mass(s, radius):
    """The mass (kg) of a sphere of ``radius`` (m) at the settings' density.

    >>> round(sphere_mass(hertz_settings(), 0.5e-3) * 1e6, 4)  # mg
    1.309
    """
    return s["density"] * 4 / 3 * math.pi * radius**3
