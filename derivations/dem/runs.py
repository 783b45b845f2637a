"""The DEM runs: LAMMPS started in-process on the input of ``dem.inputs``, the results read, and their cache.

``run`` runs one sphere set; ``CASES`` are the runs the book needs, cached in
``data/cache/dem.json`` (``rebuild_cache``, ``read_cache``: checked against
its schema on load, ``validate.InvalidFile`` naming the file), ``cached`` one result.
"""
import ctypes
import json
import math
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import boundary, lattice, validate
from ..validate import InvalidFile
from .inputs import SETTINGS, check_settings, lammps_input

__all__ = ["ALPHAS", "CACHE", "CASES", "NEW_CACHE", "REBUILD", "RESULT_FIELDS", "cached", "case_key", "contact_forces",
           "lammps_session", "read_cache", "rebuild_cache", "run", "run_case", "wall_forces"]

CACHE = Path(__file__).parents[1] / "data" / "cache" / "dem.json"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed cache.
NEW_CACHE = CACHE.with_name("dem.new.json")
REBUILD = "python -m derivations.dem --rebuild-cache"

#: The fields of one run's result (``run``), as the cache stores them.
RESULT_FIELDS = ("F0", "contacts", "dF", "ke", "loaded_face_contacts", "max_Fn_change_loaded_faces", "max_Ft_over_Fn",
                 "min_Fn", "nu")

def _load_lammps():
    """The ``lammps`` Python module, with the venv's MPI library loaded first (ENVIRONMENT-NOTES)."""
    libmpi = Path(sys.prefix) / "lib" / "libmpi.so.12"
    if libmpi.exists():
        ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
    import lammps

    return lammps


def lammps_session():
    """A new LAMMPS session (``lammps.lammps``), silent: no log file, no screen output, no citation note.

    The one place a LAMMPS object is made, for ``run`` and ``dem.periodic_lammps``:
    the venv's MPI library is loaded first (ENVIRONMENT-NOTES), then ``lammps``
    imported. Close the session with ``.close()``. Where LAMMPS is not
    installed the example only checks nothing was made:

    >>> from importlib.util import find_spec
    >>> lmp = lammps_session() if find_spec("lammps") else None
    >>> lmp is None or (lmp.extract_setting("dimension"), lmp.close()) == (3, None)
    True
    """
    return _load_lammps().lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])


def _check_session(lmp, what):
    if not (hasattr(lmp, "extract_fix") and hasattr(lmp, "command")):
        raise ValueError(f"{what} takes a LAMMPS session (lammps.lammps) holding the DEM input, "
                         f"not {type(lmp).__name__}")


def wall_forces(lmp):
    """(F11, F22, F33): the force the high walls exert on their spheres, minus the contact force they cancel.

    Skipped as a doctest (it needs a LAMMPS session): the lone FCC cell at rest under its preload.

    >>> lmp = lammps_session()  # doctest: +SKIP
    >>> lmp.commands_string(lammps_input(lattice.cell("fcc")).split("run 0")[0] + "run 0")  # doctest: +SKIP
    >>> wall_forces(lmp).round(9).tolist()  # doctest: +SKIP
    [-0.000169706, -0.000169706, -0.000169706]
    """
    _check_session(lmp, "wall_forces")
    return np.array([-lmp.extract_fix(f"wall_{name}hi", 0, 1, k) for k, name in enumerate("xyz")])


def contact_forces(lmp):
    """(pairs, forces): the spheres (i, j) of every contact (0-based) and its normal and tangential force magnitudes.

    For pair granular, compute pair/local gives the normal force only in
    (fx, fy, fz), the tangential force in p1-p3 and the branch vector in
    p10-p12 of each contact; compute property/local, on the same neighbour
    list, the two sphere ids. The normal magnitude is |f . n| (n the unit
    branch vector), the tangential |(p1, p2, p3)|.

    Skipped as a doctest (it needs a LAMMPS session): the 36 contacts of the lone FCC cell under its preload.

    >>> lmp = lammps_session()  # doctest: +SKIP
    >>> lmp.commands_string(lammps_input(lattice.cell("fcc")).split("run 0")[0] + "run 0")  # doctest: +SKIP
    >>> pairs, forces = contact_forces(lmp)  # doctest: +SKIP
    >>> len(pairs), round(float(forces[:, 0].max()), 9), round(float(forces[:, 1].max()), 9)  # doctest: +SKIP
    (36, 2e-05, 0.0)
    """
    _check_session(lmp, "contact_forces")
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


def run(packing, *, rotation="free", **settings):
    """Run the uniaxial-strain test in LAMMPS; return wall forces before/after, nu, the largest |F_t|/|F_n| and KE.

    Skipped as a doctest (it runs LAMMPS, about half a second); ``cached`` reads the stored result:

    >>> round(run(lattice.cell("fcc"), alpha=0.5)["nu"], 6)  # doctest: +SKIP
    0.188122
    """
    text = lammps_input(packing, rotation=rotation, **settings)
    s = check_settings(packing, **settings)
    lmp = lammps_session()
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
    masks = packing.walls.masks[:, axis, :]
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
    validate.choice(kind, "kind", lattice.KINDS)
    n = validate.integer(n, "n", low=1)
    validate.choice(rotation, "rotation", boundary.ROTATION_CHOICES)
    alpha = validate.real(alpha, "alpha", low=0)  # a float: alpha = 0 and 0.0 are one run
    if not isinstance(settings, dict):
        raise ValueError(f"settings = {settings!r} must be a dict of DEM settings (e.g. {{}} or {{'overlap': 0.02}})")
    for name, value in settings.items():
        if name not in SETTINGS:
            raise ValueError(f"unknown setting {name!r}: allowed are {', '.join(sorted(SETTINGS))}")
        validate.real(value, name)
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
    path = validate.file_target(path)
    cases = CASES
    if sys.stderr.isatty():
        from tqdm import tqdm

        cases = tqdm(cases, desc="LAMMPS runs")
    results = {case_key(*case): run_case(*case) for case in cases}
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
    results = validate.read_json(path, fix=f"an object of runs keyed by case_key: rebuild it with {REBUILD}")
    for name, result in results.items():
        problem = _case_problem(name) or _result_problem(result) or _nu_problem(name, result)
        if problem:
            raise InvalidFile(path, f"run {name}: {problem}")
    return results




def _case_problem(name):
    """What is wrong with a cache key, or None."""
    try:
        case = json.loads(name)
    except ValueError:
        return "its key is not the JSON of a case (case_key)"
    if not isinstance(case, dict) or not {"kind", "n", "rotation", "alpha"} <= set(case):
        return "its key must name kind, n, rotation and alpha"
    settings = {k: v for k, v in case.items() if k not in ("kind", "n", "rotation", "alpha")}
    if case["kind"] not in lattice.KINDS or not (validate.is_count(case["n"]) and case["n"] >= 1) \
            or case["rotation"] not in boundary.ROTATION_CHOICES or not validate.is_real(case["alpha"], low=0):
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
        if not (isinstance(result[field], list) and len(result[field]) == 3 and all(map(validate.is_real, result[field]))):
            return f"{field} = {result[field]!r} must be 3 finite wall forces"
    for field in ("nu", "min_Fn"):
        if not validate.is_real(result[field]):
            return f"{field} = {result[field]!r} must be a finite number"
    for field in ("ke", "max_Ft_over_Fn", "max_Fn_change_loaded_faces"):
        if not validate.is_real(result[field], low=0):
            return f"{field} = {result[field]!r} must be a finite number >= 0"
    for field in ("contacts", "loaded_face_contacts"):
        if not validate.is_count(result[field]):
            return f"{field} = {result[field]!r} must be a whole number >= 0"
    return None


def _nu_problem(name, result):
    """Whether nu is the ratio of the wall-force increments dF (lateral / (axial + lateral)), or what is wrong."""
    axis = json.loads(name).get("axis", 0)
    dF = result["dF"]
    lateral = (axis + 1) % 3
    total = dF[axis] + dF[lateral]
    expected = dF[lateral] / total if total != 0 else math.nan
    if not abs(result["nu"] - expected) <= 1e-9 * max(1.0, abs(expected)):
        return f"nu = {result['nu']!r} is not dF[lateral] / (dF[axial] + dF[lateral]) = {expected!r} of its dF"
    return None


def cached(kind, n, rotation, alpha, settings=None, *, path=CACHE):
    """The cached result of one run; rebuild with ``python -m derivations.dem --rebuild-cache``.

    >>> result = cached("fcc", 1, "free", 0.5)
    >>> round(result["nu"], 6), result["contacts"]
    (0.188122, 36)
    """
    key = case_key(kind, n, rotation, alpha, {} if settings is None else settings)
    results = read_cache(path=path)
    if key not in results:
        raise KeyError(f"no cached DEM run for {key}: rebuild with {REBUILD}")
    return results[key]


