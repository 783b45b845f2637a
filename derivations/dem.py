"""The DEM cross-check in LAMMPS: the same spheres, contact law and walls as the linear solver (Sections 2.1-2.2).

``lammps_input`` writes a LAMMPS input for any sphere set (ase Atoms from
``derivations.lattice`` with ``info["R"]``): Hookean normal spring K_n and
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
"""
import ctypes
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from . import boundary, lattice

__all__ = ["CACHE", "default_settings", "lammps_input", "write_input", "wall_forces", "contact_forces", "run",
           "ALPHAS", "CASES", "case_key", "run_case", "rebuild_cache", "cached"]

CACHE = Path(__file__).parent / "data" / "cache" / "dem.json"


def _check_positive(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} = {value!r} must be a finite number > 0")
    return float(value)


def default_settings(atoms):
    """The loading and damping used in the book: overlap 1e-5 D, increment 1e-7 D, K_n = 1, mass 1, dt = T/100.

    T = 2 pi sqrt(m / K_n); with dt = T/50 the rotations of the FCC 2x2x2 array (moment of inertia 2/5 m R^2)
    go numerically unstable for alpha >= 1, with T/100 they do not.

    >>> s = default_settings(lattice.cell("fcc"))  # R = 1, D = 2
    >>> s["overlap"], s["increment"], s["steps_per_period"]
    (2e-05, 2e-07, 100)
    """
    R = float(atoms.info["R"])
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
    s = default_settings(atoms)
    unknown = set(settings) - set(s)
    if unknown:
        raise ValueError(f"unknown settings {sorted(unknown)}: allowed are {sorted(s)}")
    s.update(settings)
    R = float(atoms.info["R"])
    K_n = _check_positive("K_n", s["K_n"])
    alpha = s["alpha"]
    if isinstance(alpha, bool) or not isinstance(alpha, (int, float)) or not math.isfinite(alpha) or alpha < 0:
        raise ValueError(f"alpha = K_t/K_n = {alpha!r} must be a finite number >= 0")
    mu = _check_positive("mu", s["mu"])
    if mu > 1e4:
        raise ValueError(f"friction coefficient mu = {mu!r}: LAMMPS allows mu <= 1e4")
    overlap = _check_positive("overlap", s["overlap"])
    increment = _check_positive("increment", s["increment"])
    if increment >= overlap:
        raise ValueError(f"increment = {increment!r} must be smaller than the overlap {overlap!r}, or contacts open")
    if s["axis"] not in (0, 1, 2):
        raise ValueError(f"strain axis = {s['axis']!r}: allowed are 0 (x), 1 (y), 2 (z)")
    load_steps, relax_steps = int(s["load_steps"]), int(s["relax_steps"])
    K_t = alpha * K_n
    volume = 4.0 / 3.0 * math.pi * R**3
    mass = 1.0
    T = 2 * math.pi * math.sqrt(mass / K_n)  # period of one sphere on one normal spring
    dt = T / s["steps_per_period"]
    eta_n = 2 * s["damping_ratio"] * math.sqrt(K_n * mass / 2)  # fraction of critical damping of a two-sphere contact
    velocity = increment / (load_steps * dt)
    axis = "xyz"[s["axis"]]
    masks = lattice.face_masks(atoms)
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
    """Write the LAMMPS input of ``lammps_input`` to ``path``: run it with ``mpirun -np N lmp -in path``.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = write_input(lattice.cell("fcc"), Path(folder) / "in.fcc")
    ...     path.name, path.read_text().count("create_atoms")
    ('in.fcc', 14)
    """
    text = lammps_input(atoms, rotation=rotation, **settings)
    Path(path).write_text(text)
    return Path(path)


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
    s = default_settings(atoms)
    s.update(settings)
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
    masks = lattice.face_masks(atoms)[:, axis, :]
    on_face = np.array([any(masks[i, w] and masks[j, w] for w in (0, 1)) for i, j in pairs])
    before = {tuple(sorted(p)): f for p, f in zip(pairs0.tolist(), forces0[:, 0])}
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
    """Run every case of ``CASES`` and write the results to the cache (JSON).

    Skipped as a doctest: it runs all 40 cases in LAMMPS and rewrites the cache file.

    >>> len(rebuild_cache())  # doctest: +SKIP
    40
    """
    cases = CASES
    if sys.stderr.isatty():
        from tqdm import tqdm

        cases = tqdm(cases, desc="LAMMPS runs")
    results = {case_key(*case): run_case(*case) for case in cases}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    return results


def cached(kind, n, rotation, alpha, settings=None):
    """The cached result of one run; rebuild with ``python -m derivations.dem --rebuild-cache``.

    >>> result = cached("fcc", 1, "free", 0.5)
    >>> round(result["nu"], 6), result["contacts"]
    (0.188122, 36)
    """
    key = case_key(kind, n, rotation, alpha, settings or {})
    results = json.loads(CACHE.read_text())
    if key not in results:
        raise KeyError(f"no cached DEM run for {key}: rebuild with python -m derivations.dem --rebuild-cache")
    return results[key]


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true", help=f"run every case in LAMMPS and write {CACHE}")
    parser.add_argument("--write-input", metavar="FILE", help="write the LAMMPS input of the lone FCC cell to FILE")
    args = parser.parse_args()
    if args.rebuild_cache:
        print(f"{len(rebuild_cache())} runs written to {CACHE}")
    if args.write_input:
        print(write_input(lattice.cell("fcc"), args.write_input))
