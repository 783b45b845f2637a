"""The DEM cross-check in LAMMPS: the same spheres, contact law and walls as the linear solver (Sections 2.1-2.2).

``lammps_input`` writes a LAMMPS input for a set of equal spheres between
walls that is at rest under its pre-compression (ase Atoms with
``info["R"]``: the cells and arrays of ``derivations.lattice``): Hookean normal spring K_n and
linear tangential spring K_t with history (GRANULAR package, ``pair_style
granular`` with ``hooke`` and ``linear_history``), friction coefficient mu so
high that nothing slips.  The spheres are drawn with the diameter 2R +
delta0 at the lattice centres, so every contact starts pre-compressed to the
overlap delta0 with normal force K_n delta0 (see derivations.precompression).

Frictionless walls through the centres of the outermost spheres: a sphere on
a wall has its wall-normal velocity prescribed (zero, or the loading velocity
on the loaded wall) and its wall-normal force zeroed by ``fix setforce``, the
sum of which it records; its tangential motion and rotation stay free, so
the wall carries no tangential force.  Loading is quasi-static: the loaded
wall moves at velocity v for a displacement delta, stops, and the cell
relaxes under contact damping and a weak viscous damping until it is at
rest; the wall forces are read at rest before and after, and nu follows
from their increments (Part I Eq. 44).  The viscous drag is defined before the
setforce fixes, so the walls' normal velocities stay prescribed; at rest the
drag is zero and the recorded sums are the contact forces alone.  Rotation free: ``fix nve/sphere``;
prohibited: ``fix nve`` (the angular velocities stay zero).

The same input file runs under MPI on a cluster: ``mpirun -np N lmp -in file``.

Which sphere sets: the protocol reads the wall forces at rest before loading,
so every sphere must be in equilibrium under the pre-compression delta0 of
its contacts (the wall-normal force of a wall sphere is the wall's). A lattice
is, by symmetry. A random specimen of ``derivations.packing`` is not: its
contact normals are random and (for g > 0) its overlaps 2R - d unequal, so the
pre-compressed spheres carry net forces of order K_n delta0 and move by more
than the loading increment before any load; it is refused, with the sphere
and its net force named, as are a periodic specimen (no walls) and unequal radii.

    python -m derivations.dem --rebuild-cache     # every case of CASES into data/cache/dem.new.json (--replace: dem.json)
    python -m derivations.dem --write-input FILE  # the LAMMPS input of the lone FCC cell
"""
import argparse
import ctypes
import difflib
import json
import math
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from . import boundary, lattice, validate
from .validate import InvalidFile

__all__ = ["CACHE", "NEW_CACHE", "SETTINGS", "RESULT_FIELDS", "default_settings", "check_settings", "lammps_input",
           "write_input", "wall_forces", "contact_forces", "run", "ALPHAS", "CASES", "case_key", "run_case",
           "rebuild_cache", "read_cache", "cached", "main"]

CACHE = Path(__file__).parent / "data" / "cache" / "dem.json"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed cache.
NEW_CACHE = CACHE.with_name("dem.new.json")
REBUILD = "python -m derivations.dem --rebuild-cache"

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

#: The fields of one run's result (``run``), as the cache stores them.
RESULT_FIELDS = ("F0", "contacts", "dF", "ke", "loaded_face_contacts", "max_Fn_change_loaded_faces", "max_Ft_over_Fn",
                 "min_Fn", "nu")

#: Relative contact tolerance of a lattice's spheres (touching at 2R), as the linear solver finds them.
LATTICE_CONTACT_TOLERANCE = 1e-6


def _check_spheres(atoms):
    """The sphere set the writer accepts: equal spheres with finite centres and walls (a lattice or a box specimen)."""
    lattice.check_spheres(atoms)
    R = float(atoms.info["R"])
    radii = atoms.arrays.get("radii")
    if radii is not None:
        radii = validate.finite_array(radii, "atoms.arrays['radii']", shape=(len(atoms),))
        if not np.allclose(radii, R, rtol=1e-12, atol=0):
            raise ValueError(f"unequal radii {radii.min():g} to {radii.max():g} (info['R'] = {R:g}): the DEM input "
                             "draws every sphere with the one diameter 2R + overlap, as the linear solver assumes "
                             "equal spheres; give spheres of one radius")
    if atoms.pbc.any():
        raise ValueError(f"these spheres are periodic (pbc = {atoms.pbc.tolist()}): the DEM test loads a sphere set "
                         "between walls, and a periodic specimen has none; use a cell or array of derivations.lattice")
    masks = boundary.wall_masks(atoms)
    empty = [f"{'xyz'[k]} {side}" for k in range(3) for s, side in enumerate(("low", "high")) if not masks[:, k, s].any()]
    if empty:
        raise ValueError(f"no sphere lies on the wall {', '.join(empty)}: the DEM test needs spheres on all six walls")
    return R, masks


def _check_at_rest(atoms, ij, d, R, s):
    """Refuse a sphere set whose spheres are not at rest under the pre-compression (the forces read at step 0)."""
    _, masks = _check_spheres(atoms)
    positions = atoms.positions
    normal = (positions[ij[:, 1]] - positions[ij[:, 0]]) / d[:, None] if len(ij) else np.zeros((0, 3))
    push = (s["K_n"] * (2 * R + s["overlap"] - d))[:, None] * normal  # on sphere j, away from i
    net = np.zeros((len(atoms), 3))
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


def check_settings(atoms, **settings):
    """The writer's settings for ``atoms``: the defaults updated with ``settings``, each checked against its range.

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
    R, _ = _check_spheres(atoms)
    s = default_settings(atoms)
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
    tol = float(atoms.info["tol"]) if atoms.info.get("kind") == "random" else LATTICE_CONTACT_TOLERANCE
    tree = cKDTree(atoms.positions)
    ij = tree.query_pairs(2 * R + s["overlap"], output_type="ndarray")
    d = np.linalg.norm(atoms.positions[ij[:, 1]] - atoms.positions[ij[:, 0]], axis=1) if len(ij) else np.zeros(0)
    contact = d <= 2 * R * (1 + tol)
    _check_at_rest(atoms, ij[contact], d[contact], R, s)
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


def default_settings(atoms):
    """The loading and damping used in the book: overlap 1e-5 D, increment 1e-7 D, K_n = 1, mass 1, dt = T/100.

    T = 2 pi sqrt(m / K_n); with dt = T/50 the rotations of the FCC 2x2x2 array (moment of inertia 2/5 m R^2)
    go numerically unstable for alpha >= 1, with T/100 they do not.

    >>> s = default_settings(lattice.cell("fcc"))  # R = 1, D = 2
    >>> s["overlap"], s["increment"], s["steps_per_period"]
    (2e-05, 2e-07, 100)
    """
    R = validate.real(atoms.info.get("R"), "atoms.info['R']", low=0, low_open=True,
                      fix="build the spheres with derivations.lattice or derivations.packing")
    return {
        "K_n": 1.0, "alpha": 0.5, "mu": 1.0e4, "overlap": 1e-5 * 2 * R, "increment": 1e-7 * 2 * R,
        "load_steps": 2000, "relax_steps": 6000, "steps_per_period": 100, "damping_ratio": 0.3, "viscous": 0.02, "axis": 0,
    }


def lammps_input(atoms, *, rotation="free", **settings):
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
    s = check_settings(atoms, **settings)
    R, masks = _check_spheres(atoms)
    K_n, alpha, mu, overlap, increment = s["K_n"], s["alpha"], s["mu"], s["overlap"], s["increment"]
    load_steps, relax_steps = s["load_steps"], s["relax_steps"]
    K_t = alpha * K_n
    mass = 1.0
    T = 2 * math.pi * math.sqrt(mass / K_n)  # period of one sphere on one normal spring
    dt = T / s["steps_per_period"]
    eta_n = 2 * s["damping_ratio"] * math.sqrt(K_n * mass / 2)  # fraction of critical damping of a two-sphere contact
    velocity = increment / (load_steps * dt)
    axis = "xyz"[s["axis"]]
    lo, hi = atoms.positions.min(axis=0) - 2 * R, atoms.positions.max(axis=0) + 2 * R
    lines = [
        "# uniaxial strain of a sphere set between frictionless walls (derivations.dem)",
        "units lj", "atom_style sphere", "dimension 3", "boundary f f f", "atom_modify map array",
        f"region box block {lo[0]:.12g} {hi[0]:.12g} {lo[1]:.12g} {hi[1]:.12g} {lo[2]:.12g} {hi[2]:.12g}",
        "create_box 1 box",
    ]
    lines += [f"create_atoms 1 single {x:.15g} {y:.15g} {z:.15g}" for x, y, z in atoms.positions]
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


def write_input(atoms, path, *, rotation="free", **settings):
    """Write the LAMMPS input of ``lammps_input`` to ``path`` (atomically): run it with ``mpirun -np N lmp -in path``.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = write_input(lattice.cell("fcc"), Path(folder) / "in.fcc")
    ...     path.name, path.read_text().count("create_atoms")
    ('in.fcc', 14)
    """
    text = lammps_input(atoms, rotation=rotation, **settings)
    path = Path(path)
    if not path.parent.is_dir():
        raise FileNotFoundError(f"{path}: the folder {path.parent} does not exist")
    validate.write_atomically(path, text)
    return path


def _load_lammps():
    """The ``lammps`` Python module, with the venv's MPI library loaded first (ENVIRONMENT-NOTES)."""
    libmpi = Path(sys.prefix) / "lib" / "libmpi.so.12"
    if libmpi.exists():
        ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
    import lammps

    return lammps


def wall_forces(lmp):
    """(F11, F22, F33): the force the high walls exert on their spheres, minus the contact force they cancel.

    Skipped as a doctest (it needs a LAMMPS session): the lone FCC cell at rest under its preload.

    >>> lmp = _load_lammps().lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])  # doctest: +SKIP
    >>> lmp.commands_string(lammps_input(lattice.cell("fcc")).split("run 0")[0] + "run 0")  # doctest: +SKIP
    >>> wall_forces(lmp).round(9).tolist()  # doctest: +SKIP
    [-0.000169706, -0.000169706, -0.000169706]
    """
    return np.array([-lmp.extract_fix(f"wall_{name}hi", 0, 1, k) for k, name in enumerate("xyz")])


def contact_forces(lmp):
    """(pairs, forces): the spheres (i, j) of every contact (0-based) and its normal and tangential force magnitudes.

    compute pair/local gives the total force (fx, fy, fz), the tangential force
    (p1-p3) and the branch vector (p10-p12) of each contact of pair granular;
    compute property/local, on the same neighbour list, the two sphere ids.

    Skipped as a doctest (it needs a LAMMPS session): the 36 contacts of the lone FCC cell under its preload.

    >>> lmp = _load_lammps().lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])  # doctest: +SKIP
    >>> lmp.commands_string(lammps_input(lattice.cell("fcc")).split("run 0")[0] + "run 0")  # doctest: +SKIP
    >>> pairs, forces = contact_forces(lmp)  # doctest: +SKIP
    >>> len(pairs), round(float(forces[:, 0].max()), 9), round(float(forces[:, 1].max()), 9)  # doctest: +SKIP
    (36, 2e-05, 0.0)
    """
    lmp.command("compute contact_forces all pair/local fx fy fz p1 p2 p3 p10 p11 p12")
    lmp.command("compute contact_pairs all property/local patom1 patom2")
    lmp.command("run 0")
    data = np.array(lmp.numpy.extract_compute("contact_forces", 2, 2), dtype=float, ndmin=2)
    pairs = np.array(lmp.numpy.extract_compute("contact_pairs", 2, 2), dtype=float, ndmin=2).astype(int) - 1
    lmp.command("uncompute contact_forces")
    lmp.command("uncompute contact_pairs")
    f, ft, branch = data[:, 0:3], data[:, 3:6], data[:, 6:9]
    n = branch / np.linalg.norm(branch, axis=1, keepdims=True)
    return pairs, np.column_stack([np.abs(np.einsum("ci,ci->c", f, n)), np.linalg.norm(ft, axis=1)])


def run(atoms, *, rotation="free", **settings):
    """Run the uniaxial-strain test in LAMMPS; return wall forces before/after, nu, the largest |F_t|/|F_n| and KE.

    Skipped as a doctest (it runs LAMMPS, about half a second); ``cached`` reads the stored result:

    >>> round(run(lattice.cell("fcc"), alpha=0.5)["nu"], 6)  # doctest: +SKIP
    0.188122
    """
    text = lammps_input(atoms, rotation=rotation, **settings)
    s = check_settings(atoms, **settings)
    lammps = _load_lammps()
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        lines = text.splitlines()
        split = lines.index("run 0")
        for line in lines[: split + 1]:
            lmp.command(line)
        F0 = wall_forces(lmp)
        pairs0, forces0 = contact_forces(lmp)
        for line in lines[split + 1:]:
            lmp.command(line)
        F1 = wall_forces(lmp)
        ke = float(lmp.get_thermo("ke"))
        pairs, forces = contact_forces(lmp)
    finally:
        lmp.close()
    dF = (F1 - F0) / s["increment"]
    axis = s["axis"]
    lateral = (axis + 1) % 3
    nu = dF[lateral] / (dF[axis] + dF[lateral])
    ratio = float(np.max(forces[:, 1] / forces[:, 0]))
    # contacts between two spheres on the same wall normal to the loading axis (e.g. corner - face centre)
    masks = boundary.wall_masks(atoms)[:, axis, :]
    on_face = np.array([any(masks[i, w] and masks[j, w] for w in (0, 1)) for i, j in pairs])
    before = {tuple(sorted(p)): f for p, f in zip(pairs0.tolist(), forces0[:, 0])}
    formed = [tuple(sorted(p)) for p in pairs.tolist() if tuple(sorted(p)) not in before]
    if formed:
        raise RuntimeError(f"{len(formed)} contacts formed during loading (spheres {formed[0]} first): the comparison "
                           "with the linear solver assumes a fixed network; choose a smaller increment")
    change = [abs(f - before[tuple(sorted(p))]) / before[tuple(sorted(p))]
              for p, f, face in zip(pairs.tolist(), forces[:, 0], on_face) if face]
    return {"F0": F0.tolist(), "dF": dF.tolist(), "nu": float(nu), "max_Ft_over_Fn": ratio,
            "min_Fn": float(forces[:, 0].min()), "contacts": int(len(forces)), "ke": ke,
            "loaded_face_contacts": len(change), "max_Fn_change_loaded_faces": float(max(change, default=0.0))}


#: The runs the book and the tests need: (kind, n, rotation, alpha, settings overrides).
ALPHAS = (0.0, 0.25, 0.5, 1.0, 1.5, 2.0)
CASES = [(kind, n, rotation, alpha, {}) for kind, n in (("fcc", 1), ("bcc", 1), ("fcc", 2))
         for rotation in ("free", "prohibited") for alpha in ALPHAS]
#: Section 2.2's pre-compressed BCC cell, in DEM: overlap 0.01 D and 0.001 D (D = 2R = 2), increment 1e-2 of it.
CASES += [("bcc", 1, "free", 0.5, {"overlap": ov, "increment": ov / 100}) for ov in (0.02, 0.002)]
#: Section 2.1's gaps: the lone FCC cell loaded by 0.45 of its pre-compression overlap 0.01 D.
CASES += [("fcc", 1, rotation, 0.5, {"overlap": 0.02, "increment": 0.009}) for rotation in ("free", "prohibited")]


def case_key(kind, n, rotation, alpha, settings):
    """The cache key of a run: its inputs, as a canonical JSON string.

    >>> case_key("fcc", 1, "free", 0.5, {})
    '{"alpha": 0.5, "kind": "fcc", "n": 1, "rotation": "free"}'
    """
    return json.dumps({"kind": kind, "n": n, "rotation": rotation, "alpha": alpha, **settings}, sort_keys=True)


def run_case(kind, n, rotation, alpha, settings):
    """Run one case of ``CASES`` in LAMMPS (radius R = 1).

    Skipped as a doctest (it runs LAMMPS); the result is the cached one:

    >>> round(run_case("fcc", 1, "free", 0.5, {})["nu"], 6)  # doctest: +SKIP
    0.188122
    """
    return run(lattice.array(kind, n), rotation=rotation, alpha=alpha, **settings)


def rebuild_cache(*, path=CACHE):
    """Run every case of ``CASES`` and write the results to the cache (JSON, atomically).

    Skipped as a doctest: it runs all 40 cases in LAMMPS and rewrites the cache file.

    >>> len(rebuild_cache())  # doctest: +SKIP
    40
    """
    cases = CASES
    if sys.stderr.isatty():
        from tqdm import tqdm

        cases = tqdm(cases, desc="LAMMPS runs")
    results = {case_key(*case): run_case(*case) for case in cases}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    validate.write_atomically(path, json.dumps(results, indent=1, sort_keys=True) + "\n")
    return results


def read_cache(*, path=CACHE):
    """The cache of the LAMMPS runs, checked against its schema (kept while the file is unchanged; a fresh copy).

    Checked: valid JSON, an object of runs; each key the canonical
    ``case_key`` of a lattice kind, n >= 1, a rotation, alpha >= 0 and known
    settings; each result with exactly ``RESULT_FIELDS``, three finite wall
    forces F0 and dF, finite nu, whole contact counts, finite ratios and
    energies >= 0. A file that fails raises ``validate.InvalidFile`` naming
    it and the run.

    >>> len(read_cache())
    40
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run {REBUILD}")
    stat = path.stat()
    return json.loads(json.dumps(_read_cache(str(path), stat.st_mtime_ns, stat.st_size)))


@lru_cache(maxsize=4)
def _read_cache(path, mtime_ns, size):
    try:
        results = json.loads(Path(path).read_text())
    except (UnicodeDecodeError, ValueError) as error:
        raise InvalidFile(path, f"it is not valid JSON ({error}): rebuild it with {REBUILD}") from None
    if not isinstance(results, dict):
        raise InvalidFile(path, f"it must be an object of runs keyed by case_key, not {type(results).__name__}")
    for name, result in results.items():
        problem = _case_problem(name) or _result_problem(result)
        if problem:
            raise InvalidFile(path, f"run {name}: {problem}")
    return results


def _real(x, *, low=None):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and (low is None or x >= low)


def _count(x):
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


def _case_problem(name):
    """What is wrong with a cache key, or None."""
    try:
        case = json.loads(name)
    except ValueError:
        return "its key is not the JSON of a case (case_key)"
    if not isinstance(case, dict) or not {"kind", "n", "rotation", "alpha"} <= set(case):
        return "its key must name kind, n, rotation and alpha"
    settings = {k: v for k, v in case.items() if k not in ("kind", "n", "rotation", "alpha")}
    if case["kind"] not in lattice.KINDS or not (_count(case["n"]) and case["n"] >= 1) \
            or case["rotation"] not in boundary.ROTATION_CHOICES or not _real(case["alpha"], low=0):
        return "its key needs a lattice kind, n >= 1, a rotation (free, prohibited) and a finite alpha >= 0"
    unknown = sorted(set(settings) - set(SETTINGS))
    if unknown:
        return f"its key names unknown settings {unknown}"
    if name != case_key(case["kind"], case["n"], case["rotation"], case["alpha"], settings):
        return "its key is not in the canonical form of case_key"
    return None


def _result_problem(result):
    """What is wrong with a run's result, or None."""
    if not isinstance(result, dict) or set(result) != set(RESULT_FIELDS):
        have = set(result) if isinstance(result, dict) else set()
        return f"missing fields {sorted(set(RESULT_FIELDS) - have)}, unknown {sorted(have - set(RESULT_FIELDS))}"
    for field in ("F0", "dF"):
        if not (isinstance(result[field], list) and len(result[field]) == 3 and all(map(_real, result[field]))):
            return f"{field} = {result[field]!r} must be 3 finite wall forces"
    for field in ("nu", "min_Fn"):
        if not _real(result[field]):
            return f"{field} = {result[field]!r} must be a finite number"
    for field in ("ke", "max_Ft_over_Fn", "max_Fn_change_loaded_faces"):
        if not _real(result[field], low=0):
            return f"{field} = {result[field]!r} must be a finite number >= 0"
    for field in ("contacts", "loaded_face_contacts"):
        if not _count(result[field]):
            return f"{field} = {result[field]!r} must be a whole number >= 0"
    return None


def cached(kind, n, rotation, alpha, settings=None, *, path=CACHE):
    """The cached result of one run; rebuild with ``python -m derivations.dem --rebuild-cache``.

    >>> result = cached("fcc", 1, "free", 0.5)
    >>> round(result["nu"], 6), result["contacts"]
    (0.188122, 36)
    """
    key = case_key(kind, n, rotation, alpha, settings or {})
    results = read_cache(path=path)
    if key not in results:
        raise KeyError(f"no cached DEM run for {key}: rebuild with {REBUILD}")
    return results[key]


def main(argv=None):
    """``python -m derivations.dem``: with no option it prints its usage and exits with status 2.

    ``--rebuild-cache`` runs every case into ``NEW_CACHE``, beside the committed
    cache, unless given ``--replace``; ``--write-input FILE`` writes the input
    of the lone FCC cell.

    >>> main([])  # the usage goes to stderr
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.dem", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true",
                        help=f"run every case in LAMMPS and write {NEW_CACHE.name}")
    parser.add_argument("--replace", action="store_true",
                        help=f"with --rebuild-cache: write over the committed {CACHE.name}")
    parser.add_argument("--write-input", metavar="FILE", help="write the LAMMPS input of the lone FCC cell to FILE")
    args = parser.parse_args(argv)
    if args.replace and not args.rebuild_cache:
        parser.error("--replace needs --rebuild-cache (it says where the rebuild writes)")
    if not (args.rebuild_cache or args.write_input):
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --rebuild-cache or --write-input FILE (see --help)", file=sys.stderr)
        return 2
    if args.write_input is not None and not Path(args.write_input).parent.is_dir():
        parser.error(f"--write-input {args.write_input}: the folder {Path(args.write_input).parent} does not exist")
    if args.rebuild_cache:
        path = CACHE if args.replace else NEW_CACHE
        results = rebuild_cache(path=path)
        print(f"{len(results)} runs written to {path}" + ("" if args.replace else (
            f", beside the committed {CACHE.name} (unchanged): rerun with --replace to write over it")))
    if args.write_input:
        print(write_input(lattice.cell("fcc"), args.write_input))
    return 0


if __name__ == "__main__":
    sys.exit(main())
