"""The DEM input: the LAMMPS (GRANULAR) input of a sphere set at rest between walls, its settings checked.

``check_settings`` gives every setting its documented range (``SETTINGS``);
``lammps_input`` and ``write_input`` write the input (see ``derivations.dem``
for the protocol and which sphere sets it takes).
"""
import difflib
import math

import numpy as np


from .. import boundary, contacts, lattice, validate
from ..spheres import neighbour_pairs


__all__ = ["SETTINGS", "check_settings", "default_settings", "lammps_input", "write_input"]

#: Every setting of the writer and its allowed range: (kind, low, high, low open, high open, what it is).
SETTINGS = {
    "K_n": ("real", 0, None, True, False, "the normal spring stiffness"),
    "alpha": ("real", 0, None, False, False, "K_t / K_n"),
    "mu": ("real", 0, 1e4, True, False, "the friction coefficient (LAMMPS allows mu <= 1e4)"),
    "overlap": ("real", 0, None, True, False, "the pre-compression overlap delta0 of every contact"),
    "increment": ("real", 0, None, True, False, "the displacement of the loaded wall"),
    "load_steps": ("integer", 1, None, False, False, "the steps over which the wall moves"),
    "relax_steps": ("integer", 0, None, False, False, "the steps of relaxation after it stops"),
    "steps_per_period": ("integer", 1, None, False, False, "time steps per period T = 2 pi sqrt(m / K_n)"),
    "damping_ratio": ("real", 0, 1, True, False, "the contact damping as a fraction of critical"),
    "viscous": ("real", 0, None, False, False, "the viscous drag coefficient of fix viscous"),
    "axis": ("integer", 0, 2, False, False, "the strain axis, 0 (x), 1 (y) or 2 (z)"),
}

def _check_spheres(packing):
    """The sphere set the writer accepts: equal spheres with walls (a crystal or a box specimen): (R, wall masks)."""
    contacts.check_packing(packing, "the DEM input")
    R = float(packing.radii[0])
    if not np.allclose(packing.radii, R, rtol=1e-12, atol=0):
        raise ValueError(f"unequal radii {packing.radii.min():g} to {packing.radii.max():g}: the DEM input draws every "
                         "sphere with the one diameter 2R + overlap, as the linear solver assumes equal spheres; give "
                         "spheres of one radius")
    if packing.periodic:
        raise ValueError("this packing is periodic: the DEM test loads a sphere set between walls, and a periodic "
                         "specimen has none; use a cell or array of derivations.lattice")
    return R, packing.walls.masks


def _check_at_rest(packing, ij, d, R, s):
    """Refuse a sphere set whose spheres are not at rest under the pre-compression (the forces read at step 0)."""
    _, masks = _check_spheres(packing)
    positions = packing.positions
    normal = (positions[ij[:, 1]] - positions[ij[:, 0]]) / d[:, None] if len(ij) else np.zeros((0, 3))
    push = (s["K_n"] * (2 * R + s["overlap"] - d))[:, None] * normal  # on sphere j, away from i
    net = np.zeros((len(packing), 3))
    np.add.at(net, ij[:, 1], push)
    np.add.at(net, ij[:, 0], -push)
    for k in range(3):
        net[masks[:, k, :].any(axis=1), k] = 0.0  # the wall carries the wall-normal force of its spheres
    size = np.linalg.norm(net, axis=1)
    scale = s["K_n"] * s["overlap"]
    worst = int(np.argmax(size))
    if not size[worst] <= 1e-6 * scale:
        raise ValueError(f"the pre-compressed spheres are not at rest: sphere {worst} carries a net contact force "
                         f"{size[worst]:.3g} (K_n overlap = {scale:.3g}), and {int((size > 1e-6 * scale).sum())} spheres "
                         "do; the DEM test reads the wall forces at rest before loading, so it takes sphere sets in "
                         "equilibrium under an equal pre-compression of every contact, such as the cells and arrays "
                         "of derivations.lattice (a random specimen's contacts do not balance)")


def check_settings(packing, **settings):
    """The writer's settings for ``packing``: the defaults updated with ``settings``, each checked against its range.

    Each of ``SETTINGS`` is checked against its range (an unknown name is
    refused, with the nearest known one); the increment must be smaller than
    the smallest pre-compression of a contact, and the overlap must close
    every contact of the sphere set without bringing any other pair into
    contact, so the DEM network is the linear solver's; the pre-compressed
    spheres must be at rest (see the module's note on sphere sets). Derived
    quantities (time step, loading velocity) must be finite and positive.

    >>> check_settings(lattice.cell("fcc"), alpha=0.25)["alpha"]
    0.25
    >>> check_settings(lattice.cell("fcc"), dampng_ratio=0.1)
    Traceback (most recent call last):
    ...
    ValueError: unknown setting 'dampng_ratio' (did you mean 'damping_ratio'?): allowed are K_n, alpha, axis, damping_ratio, increment, load_steps, mu, overlap, relax_steps, steps_per_period, viscous
    """
    R, _ = _check_spheres(packing)
    s = default_settings(packing)
    for name in settings:
        if name not in s:
            near = difflib.get_close_matches(name, list(s), n=1)
            raise ValueError(f"unknown setting {name!r}" + (f" (did you mean {near[0]!r}?)" if near else "")
                             + f": allowed are {', '.join(sorted(s))}")
    s.update(settings)
    for name, (kind, low, high, low_open, high_open, what) in SETTINGS.items():
        if kind == "integer":
            s[name] = validate.integer(s[name], name, low=low, high=high, fix=what)
        else:
            s[name] = validate.real(s[name], name, low=low, high=high, low_open=low_open, high_open=high_open, fix=what)
    i, j, branch = neighbour_pairs(packing.positions, R + s["overlap"] / 2)  # the pairs the overlap could close
    ij, d = np.stack([i, j], axis=1), np.linalg.norm(branch, axis=1)
    contact = d <= 2 * R * (1 + packing.tol)
    if not contact.any():
        raise ValueError(f"the {len(packing)} spheres have no contacts: the DEM test loads a connected sphere set "
                         "(e.g. lattice.cell('fcc'), not a single sphere)")
    _check_at_rest(packing, ij[contact], d[contact], R, s)
    if (~contact).any():
        k = int(np.argmin(np.where(contact, np.inf, d)))
        raise ValueError(f"overlap = {s['overlap']!r} brings {int((~contact).sum())} pairs into contact that are not "
                         f"contacts of the sphere set (the nearest, spheres {int(ij[k, 0])} and {int(ij[k, 1])}, at a gap "
                         f"of {d[k] - 2 * R:.6g}): choose overlap < {d[k] - 2 * R:.6g}")
    widest = float(d[contact].max()) if contact.any() else 2 * R
    smallest = min(s["overlap"], 2 * R + s["overlap"] - widest)  # the smallest pre-compression of a contact
    if not smallest > 0:
        raise ValueError(f"overlap = {s['overlap']!r} leaves contacts of the sphere set open (the widest at centre "
                         f"distance {widest:.9g} > 2R + overlap): choose overlap > {widest - 2 * R:.6g}")
    if not s["increment"] < smallest:
        raise ValueError(f"increment = {s['increment']!r} must be smaller than the overlap {s['overlap']!r}"
                         + (f" less the widest contact gap, {smallest:.6g}" if smallest < s["overlap"] * (1 - 1e-9) else "")
                         + ", or contacts open")
    dt = 2 * math.pi / math.sqrt(s["K_n"]) / s["steps_per_period"]  # T / steps with the mass 1
    validate.real(s["increment"] / (s["load_steps"] * dt), "the loading velocity increment / (load_steps dt)",
                  low=0, low_open=True, fix="choose fewer load_steps or a larger increment")
    return s


def default_settings(packing):
    """The loading and damping used in the book: overlap 1e-5 D, increment 1e-7 D, K_n = 1, mass 1, dt = T/100.

    T = 2 pi sqrt(m / K_n); with dt = T/50 the rotations of the FCC 2x2x2 array (moment of inertia 2/5 m R^2)
    go numerically unstable for alpha >= 1, with T/100 they do not.

    >>> s = default_settings(lattice.cell("fcc"))  # R = 1, D = 2
    >>> s["overlap"], s["increment"], s["steps_per_period"]
    (2e-05, 2e-07, 100)
    """
    R = float(contacts.check_packing(packing, "default_settings (a sphere set, e.g. lattice.cell('fcc'))").radii[0])
    return {
        "K_n": 1.0, "alpha": 0.5, "mu": 1.0e4, "overlap": 1e-5 * 2 * R, "increment": 1e-7 * 2 * R,
        "load_steps": 2000, "relax_steps": 6000, "steps_per_period": 100, "damping_ratio": 0.3, "viscous": 0.02, "axis": 0,
    }


def lammps_input(packing, *, rotation="free", **settings):
    """The LAMMPS input (a string) of the uniaxial-strain test of a sphere set between frictionless walls.

    >>> lines = lammps_input(lattice.cell("fcc"), alpha=0.25).splitlines()
    >>> sum(line.startswith("create_atoms") for line in lines), lines[lines.index("run 0") - 4]
    (14, 'group zhi id 2 5 8 11 14')
    >>> next(line for line in lines if line.startswith("pair_coeff"))
    'pair_coeff * * hooke 1 0.424264068711929 tangential linear_history 0.25 1.0 10000 damping velocity'
    >>> next(line for line in lammps_input(lattice.cell("fcc"), rotation="prohibited").splitlines() if "integrate" in line)
    'fix integrate all nve'
    """
    boundary.check_rotation(rotation)
    s = check_settings(packing, **settings)
    R, masks = _check_spheres(packing)
    K_n, alpha, mu, overlap, increment = s["K_n"], s["alpha"], s["mu"], s["overlap"], s["increment"]
    load_steps, relax_steps = s["load_steps"], s["relax_steps"]
    K_t = alpha * K_n
    mass = 1.0
    T = 2 * math.pi * math.sqrt(mass / K_n)  # period of one sphere on one normal spring
    dt = T / s["steps_per_period"]
    eta_n = 2 * s["damping_ratio"] * math.sqrt(K_n * mass / 2)  # fraction of critical damping of a two-sphere contact
    velocity = increment / (load_steps * dt)
    axis = "xyz"[s["axis"]]
    lo, hi = packing.positions.min(axis=0) - 2 * R, packing.positions.max(axis=0) + 2 * R
    lines = [
        "# uniaxial strain of a sphere set between frictionless walls (derivations.dem)",
        "units lj", "atom_style sphere", "dimension 3", "boundary f f f", "atom_modify map array",
        f"region box block {lo[0]:.12g} {hi[0]:.12g} {lo[1]:.12g} {hi[1]:.12g} {lo[2]:.12g} {hi[2]:.12g}",
        "create_box 1 box",
    ]
    lines += [f"create_atoms 1 single {x:.15g} {y:.15g} {z:.15g}" for x, y, z in packing.positions]
    lines += [
        f"set type 1 diameter {2 * R + overlap:.15g}",
        f"set type 1 density {mass / (math.pi / 6 * (2 * R + overlap) ** 3):.15g}",
        "pair_style granular",
        f"pair_coeff * * hooke {K_n:.15g} {eta_n:.15g} tangential linear_history {K_t:.15g} 1.0 {mu:.15g} damping velocity",
        "comm_modify vel yes",
        f"neighbor {0.2 * R:.12g} bin", "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt:.15g}",
        f"fix integrate all {'nve/sphere' if rotation == 'free' else 'nve'}",
        f"fix drag all viscous {s['viscous']:.15g}",
    ]
    for k, name in enumerate("xyz"):
        for side, label in ((0, "lo"), (1, "hi")):
            ids = [str(i + 1) for i in np.where(masks[:, k, side])[0]]
            group = f"{name}{label}"
            lines.append(f"group {group} id {' '.join(ids)}")
            comps = ["NULL"] * 3
            comps[k] = "0.0"
            lines.append(f"fix wall_{group} {group} setforce {' '.join(comps)}")
    lines += [
        "thermo_style custom step ke", "thermo 1000",
        "run 0",
        f"variable load_velocity equal {-velocity:.15g}",
        f"variable increment equal {increment:.15g}",
    ]
    load = ["NULL"] * 3
    load[s["axis"]] = "${load_velocity}"
    stop = ["NULL"] * 3
    stop[s["axis"]] = "0.0"
    lines += [
        "# the preloaded state is at rest: read the wall forces here (step 0), then load and relax",
        f"velocity {axis}hi set {' '.join(load)}",
        f"run {load_steps}",
        f"velocity {axis}hi set {' '.join(stop)}",
        f"run {relax_steps}",
    ]
    return "\n".join(lines) + "\n"


def write_input(packing, path, *, rotation="free", **settings):
    """Write the LAMMPS input of ``lammps_input`` to ``path`` (atomically): run it with ``mpirun -np N lmp -in path``.

    >>> import tempfile
    >>> from pathlib import Path
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = write_input(lattice.cell("fcc"), Path(folder) / "in.fcc")
    ...     path.name, path.read_text().count("create_atoms")
    ('in.fcc', 14)
    """
    path = validate.file_target(path)
    text = lammps_input(packing, rotation=rotation, **settings)
    validate.write_atomically(path, text)
    return path


