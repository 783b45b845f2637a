"""The DEM cross-check of the full stiffness tensor: the tensors measured in LAMMPS cached, against the linear solver.

The linear solver (``derivations.packing_moduli.stiffness_tensors``) gives the
6 x 6 stiffness of a periodic packing from its contact springs alone.
``dem.periodic_lammps`` measures the same tensor by quasi-static DEM in
LAMMPS (its docstring gives the protocol); this module keeps the results in
``data/cache/dem_periodic.json`` (``rebuild_periodic``, ``read_periodic``:
checked on load) and compares them with the solver (``periodic_comparison``;
``tests/test_dem_periodic.py``). It also re-exports the protocol's names.

Alphas 0.5 and 1.0, rotation free and prohibited: 4 tensors, 24 strained
runs. Rebuilding the whole cache (``python -m derivations.dem
--rebuild-periodic``) took 12 to 23 s wall clock on this 2-core machine
(12 s of CPU; 4 s of it spheropack), and gives the same file byte for byte.

The comparison and its tolerance. The linear solver is given the relaxed
packing as a ``spheres.Packing`` (``periodic_packing``,
radii R, ``tol`` = 1e-9, so its contacts d <= (R_i + R_j)(1 + tol) are
exactly LAMMPS's overlapping pairs, 1068 of them, which the cache's check on
load confirms). It leaves out three effects of the preload that LAMMPS
keeps, each of relative size about delta / D (D = R_i + R_j): the normal
force N0 turning with its contact (a stiffness N0 / d beside K_n and K_t);
the preload stress carried by the strain (the branch vectors stretched and
the volume changed: a pressure p = O(K_n delta / D^2) per unit strain,
against moduli of order K_n / D); and LAMMPS's lever arm R - delta/2 in the
torque against the radius R in the relative velocity. The tolerance is
``TOLERANCE_FACTOR`` = 3 (one per effect) times the mean delta / D over
the contacts (0.0064 here: 0.019), on every entry divided by the largest
entry of the measured tensor. Measured: 0.0118 (free, alpha 0.5), 0.0094
(free, 1.0), 0.0107 (prohibited, 0.5), 0.0082 (prohibited, 1.0), that is
1.3 to 1.8 times the mean delta / D; a linearisation of LAMMPS's own
equations that keeps the three effects (a check done once outside the
package) reproduced the four measured tensors to 1e-7 of their largest entry.

    python -m derivations.dem --rebuild-periodic            # into data/cache/dem_periodic.new.json
    python -m derivations.dem --rebuild-periodic --replace  # over data/cache/dem_periodic.json
"""
import json
import sys
import time
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import boundary, spheres, stiffness, validate
from ..validate import InvalidFile
from .periodic_lammps import (PERIODIC_SETTINGS, periodic_pairs, periodic_settings, relax_periodic, rounded,
                              strain_periodic)

__all__ = ["PERIODIC_CACHE", "NEW_PERIODIC_CACHE", "PERIODIC_REBUILD", "PERIODIC_SETTINGS", "PERIODIC_ALPHAS",
           "PERIODIC_ROTATIONS", "TOLERANCE_FACTOR", "periodic_settings", "relax_periodic", "strain_periodic",
           "rebuild_periodic", "read_periodic", "periodic_packing", "periodic_measured", "periodic_linear",
           "periodic_tolerance", "periodic_difference", "periodic_comparison"]

PERIODIC_CACHE = Path(__file__).parents[1] / "data" / "cache" / "dem_periodic.json"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed cache.
NEW_PERIODIC_CACHE = PERIODIC_CACHE.with_name("dem_periodic.new.json")
PERIODIC_REBUILD = "python -m derivations.dem --rebuild-periodic"

#: The alphas = K_t / K_n and the rotations the cache holds.
PERIODIC_ALPHAS = (0.5, 1.0)
PERIODIC_ROTATIONS = ("free", "prohibited")
#: The tolerance in units of the mean overlap / (R_i + R_j): one for each preload effect the linear solver leaves out.
TOLERANCE_FACTOR = 3.0
#: The fields of one run (``strain_periodic``'s result) and of the relaxed packing, as the cache stores them.
_RUN_FIELDS = ("voigt", "relax_steps", "max_force", "max_torque", "contacts_changed", "max_overlap_change",
               "skew", "max_ft_over_fn")
_PACKING_FIELDS = ("L", "R", "positions", "contacts", "relax_steps", "max_force", "ke", "stress")


def _run_key(rotation, alpha):
    return json.dumps({"alpha": float(alpha), "rotation": rotation}, sort_keys=True)


def _inputs(s):
    return {**s, "alphas": list(PERIODIC_ALPHAS), "rotations": list(PERIODIC_ROTATIONS)}


def rebuild_periodic(*, path=PERIODIC_CACHE):
    """Make the packing, relax it and measure every tensor in LAMMPS; write the cache (JSON, atomically).

    About 12 s of CPU (spheropack 4 s, the relaxation 1 s, 24 strained runs of about 0.25 s).
    Skipped as a doctest: it runs LAMMPS and rewrites the cache file.

    >>> len(rebuild_periodic()["runs"])  # doctest: +SKIP
    4
    """
    from .. import packing

    path = validate.file_target(path)
    s = periodic_settings({})
    start = time.perf_counter()
    config = packing.generate(s["n"], container="periodic", seed=s["seed"])
    L, R = float(config.L), float(config.R0) * (1 + s["g"])
    relaxed = relax_periodic(config.positions, L, R)
    x = relaxed["positions"]
    ij, _ = periodic_pairs(x, L, 2 * R)
    if not np.array_equal(ij, relaxed["contacts"]):
        raise RuntimeError(f"LAMMPS's {len(relaxed['contacts'])} contacts are not the {len(ij)} overlapping pairs of "
                           "the relaxed centres")
    wide, _ = periodic_pairs(x, L, 2 * R * (1 + s["contact_tolerance"]))
    if len(wide) != len(ij):
        raise RuntimeError(f"{len(wide) - len(ij)} pairs lie within the contact tolerance "
                           f"{s['contact_tolerance']!r} of touching: the linear solver would count them; choose a "
                           "smaller contact_tolerance")
    runs = {}
    for rotation in PERIODIC_ROTATIONS:
        for alpha in PERIODIC_ALPHAS:
            run = strain_periodic(x, L, R, alpha, rotation)
            run["voigt"] = [[rounded(v) for v in row] for row in run["voigt"]]
            runs[_run_key(rotation, alpha)] = run
    data = {"inputs": _inputs(s),
            "packing": {"L": L, "R": R, "positions": [[rounded(v) for v in row] for row in x],
                        "contacts": relaxed["contacts"].tolist(), "relax_steps": relaxed["relax_steps"],
                        "max_force": relaxed["max_force"], "ke": relaxed["ke"],
                        "stress": [rounded(v) for v in relaxed["stress"]]},
            "runs": runs}
    text = json.dumps(data, sort_keys=True, separators=(",", ":")) + "\n"
    validate.write_atomically(path, text)
    print(f"{len(runs)} tensors measured in {time.perf_counter() - start:.0f} s", file=sys.stderr)
    return json.loads(text)


def read_periodic(*, path=PERIODIC_CACHE):
    """The cache of the periodic DEM cross-check, checked against its schema on load (a fresh copy).

    Checked: JSON with ``inputs`` (the settings of ``PERIODIC_SETTINGS``, the
    alphas and rotations), ``packing`` (edge L, radius R, n centres inside
    the cube, LAMMPS's contacts, which must be exactly the overlapping pairs
    of those centres with no other pair within the contact tolerance, the
    relaxation's steps, force and energy, the stress) and one run per rotation
    and alpha (a finite 6 x 6 tensor, six relaxation counts, no contact
    changed, finite diagnostics >= 0). A file that fails raises
    ``validate.InvalidFile`` naming it.

    >>> data = read_periodic()
    >>> len(data["packing"]["positions"]), len(data["packing"]["contacts"]), len(data["runs"])
    (300, 1068, 4)
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run {PERIODIC_REBUILD}")
    stat = path.stat()
    return json.loads(json.dumps(_read(str(path), stat.st_mtime_ns, stat.st_size)))


@lru_cache(maxsize=4)
def _read(path, mtime_ns, size):
    data = validate.read_json(path, keys=("inputs", "packing", "runs"), fix=f"rebuild it with {PERIODIC_REBUILD}")
    problem = _inputs_problem(data["inputs"])
    if problem is None:
        problem = _packing_problem(data["packing"], data["inputs"])
    if problem is None:
        problem = _runs_problem(data["runs"], data["inputs"])
    if problem is not None:
        raise InvalidFile(path, f"{problem}: rebuild it with {PERIODIC_REBUILD}")
    return data


def _inputs_problem(inputs):
    expected = set(PERIODIC_SETTINGS) | {"alphas", "rotations"}
    if not isinstance(inputs, dict) or set(inputs) != expected:
        have = set(inputs) if isinstance(inputs, dict) else set()
        return f"inputs: missing {sorted(expected - have)}, unknown {sorted(have - expected)}"
    try:
        periodic_settings({k: v for k, v in inputs.items() if k in PERIODIC_SETTINGS})
    except ValueError as error:
        return f"inputs: {error}"
    if not (isinstance(inputs["alphas"], list) and inputs["alphas"] and all(validate.is_real(a, low=0) for a in inputs["alphas"])):
        return f"inputs: alphas = {inputs['alphas']!r} must be a list of finite alphas >= 0"
    if not (isinstance(inputs["rotations"], list) and inputs["rotations"]
            and all(r in boundary.ROTATION_CHOICES for r in inputs["rotations"])):
        return f"inputs: rotations = {inputs['rotations']!r} must be a list of 'free' and 'prohibited'"
    return None


def _packing_problem(p, inputs):
    if not isinstance(p, dict) or set(p) != set(_PACKING_FIELDS):
        have = set(p) if isinstance(p, dict) else set()
        return f"packing: missing {sorted(set(_PACKING_FIELDS) - have)}, unknown {sorted(have - set(_PACKING_FIELDS))}"
    if not (validate.is_real(p["L"]) and validate.is_real(p["R"]) and 0 < 4 * p["R"] < p["L"]):
        return f"packing: L = {p['L']!r} and R = {p['R']!r} must be finite with 0 < 4R < L"
    x, L, R, n = p["positions"], p["L"], p["R"], inputs["n"]
    if not (isinstance(x, list) and len(x) == n and all(isinstance(row, list) and len(row) == 3
                                                         and all(validate.is_real(v) and 0 <= v < L for v in row) for row in x)):
        return f"packing: positions must be {n} centres of 3 finite coordinates in [0, L = {L!r})"
    c = p["contacts"]
    if not (isinstance(c, list) and all(isinstance(pair, list) and len(pair) == 2 and all(map(validate.is_count, pair))
                                        and pair[0] < pair[1] < n for pair in c)):
        return f"packing: contacts must be pairs [i, j] of sphere indices with 0 <= i < j < {n}"
    x = np.array(x, float)
    ij, _ = periodic_pairs(x, L, 2 * R)
    if not np.array_equal(ij, np.array(c, int).reshape(-1, 2)):
        return (f"packing: its {len(c)} contacts are not the {len(ij)} overlapping pairs (centre distance < 2R) of its "
                "positions")
    wide, _ = periodic_pairs(x, L, 2 * R * (1 + inputs["contact_tolerance"]))
    if len(wide) != len(ij):
        return (f"packing: {len(wide) - len(ij)} pairs that do not overlap lie within the contact tolerance "
                f"{inputs['contact_tolerance']!r}: the linear solver would count them as contacts")
    for field in ("relax_steps",):
        if not validate.is_count(p[field]):
            return f"packing: {field} = {p[field]!r} must be a whole number >= 0"
    for field in ("max_force", "ke"):
        if not validate.is_real(p[field], low=0):
            return f"packing: {field} = {p[field]!r} must be a finite number >= 0"
    if not (isinstance(p["stress"], list) and len(p["stress"]) == 6 and all(map(validate.is_real, p["stress"]))):
        return f"packing: stress = {p['stress']!r} must be 6 finite Voigt components"
    return None


def _runs_problem(runs, inputs):
    expected = {_run_key(r, a) for r in inputs["rotations"] for a in inputs["alphas"]}
    if not isinstance(runs, dict) or set(runs) != expected:
        have = set(runs) if isinstance(runs, dict) else set()
        return f"runs: missing {sorted(expected - have)}, unknown {sorted(have - expected)}"
    for key, run in runs.items():
        if not isinstance(run, dict) or set(run) != set(_RUN_FIELDS):
            have = set(run) if isinstance(run, dict) else set()
            return f"run {key}: missing fields {sorted(set(_RUN_FIELDS) - have)}, unknown {sorted(have - set(_RUN_FIELDS))}"
        C = run["voigt"]
        if not (isinstance(C, list) and len(C) == 6 and all(isinstance(row, list) and len(row) == 6
                                                            and all(map(validate.is_real, row)) for row in C)):
            return f"run {key}: voigt must be a 6 x 6 table of finite numbers"
        if not (isinstance(run["relax_steps"], list) and len(run["relax_steps"]) == 6
                and all(map(validate.is_count, run["relax_steps"]))):
            return f"run {key}: relax_steps = {run['relax_steps']!r} must be 6 whole numbers >= 0"
        if run["contacts_changed"] != 0 or not validate.is_count(run["contacts_changed"]):
            return f"run {key}: contacts_changed = {run['contacts_changed']!r}: the comparison needs 0"
        for field in ("max_force", "max_torque", "max_overlap_change", "skew", "max_ft_over_fn"):
            if not validate.is_real(run[field], low=0):
                return f"run {key}: {field} = {run[field]!r} must be a finite number >= 0"
    return None


def _checked(rotation, alpha, path):
    boundary.check_rotation(rotation)
    alpha = stiffness.check_alpha(alpha)
    data = read_periodic(path=path)
    if data["inputs"] != _inputs(periodic_settings({})):
        raise InvalidFile(path, "it was built with other inputs than this module's PERIODIC_SETTINGS, "
                          f"PERIODIC_ALPHAS and PERIODIC_ROTATIONS: rebuild it with {PERIODIC_REBUILD}")
    if _run_key(rotation, alpha) not in data["runs"]:
        raise ValueError(f"alpha = {alpha!r} is not measured: the cache holds alpha = "
                         f"{', '.join(map(repr, data['inputs']['alphas']))}")
    return data, alpha


def periodic_packing(*, path=PERIODIC_CACHE):
    """The relaxed packing of the cache as a ``spheres.Packing`` for the linear solver.

    Radii R each, the contact tolerance of the cache (its contacts are exactly
    LAMMPS's), the periodic cube as the cell.

    >>> p = periodic_packing()
    >>> len(p), p.R, p.periodic
    (300, 1.01, True)
    """
    data = read_periodic(path=path)
    p = data["packing"]
    return spheres.packing(p["positions"], float(p["R"]), cell=[p["L"]] * 3, periodic=True,
                           tol=float(data["inputs"]["contact_tolerance"]), name="the periodic DEM packing",
                           source=str(path))


def periodic_measured(rotation, alpha, *, path=PERIODIC_CACHE):
    """The 6 x 6 stiffness measured in LAMMPS (Voigt xx, yy, zz, yz, xz, xy; force / area), from the cache.

    >>> C = periodic_measured("free", 0.5)
    >>> C.shape, round(float(C[0, 0]), 4), round(float(C[3, 3]), 4)
    ((6, 6), 0.5008, 0.2013)
    """
    data, alpha = _checked(rotation, alpha, path)
    return np.array(data["runs"][_run_key(rotation, alpha)]["voigt"], float)


def periodic_linear(rotation, alpha, *, path=PERIODIC_CACHE):
    """The linear solver's 6 x 6 stiffness of the cached relaxed packing (force / area: per unit K_n times K_n).

    >>> C = periodic_linear("free", 0.5)
    >>> round(float(C[0, 0]), 4), round(float(C[3, 3]), 4)
    (0.5037, 0.2055)
    """
    from ..packing_moduli import stiffness_tensors

    data, alpha = _checked(rotation, alpha, path)
    return stiffness_tensors(periodic_packing(path=path), [alpha], rotation=rotation).voigt[0] * data["inputs"]["K_n"]


def periodic_tolerance(*, path=PERIODIC_CACHE):
    """The comparison's tolerance: ``TOLERANCE_FACTOR`` times the mean overlap / (R_i + R_j) of the contacts.

    >>> round(periodic_tolerance(), 4)
    0.0193
    """
    data = read_periodic(path=path)
    p = data["packing"]
    _, d = periodic_pairs(np.array(p["positions"], float), p["L"], 2 * p["R"])
    return TOLERANCE_FACTOR * float(np.mean((2 * p["R"] - d) / (2 * p["R"])))


def periodic_difference(measured, linear):
    """The largest difference of two 6 x 6 tensors, divided by the largest entry of the first (the measured).

    >>> periodic_difference(np.eye(6), 1.01 * np.eye(6))
    0.01
    """
    measured = validate.finite_array(measured, "measured", shape=(6, 6), fix="a 6 x 6 Voigt stiffness")
    linear = validate.finite_array(linear, "linear", shape=(6, 6), fix="a 6 x 6 Voigt stiffness")
    scale = float(np.abs(measured).max())
    if not scale > 0:
        raise ValueError("measured is all zero: there is no scale to compare against")
    return round(float(np.abs(measured - linear).max()) / scale, 15)


def periodic_comparison(*, path=PERIODIC_CACHE):
    """For each cached rotation and alpha: the relative difference, the tolerance, and the contacts of both sides.

    >>> rows = periodic_comparison()
    >>> [(r["rotation"], r["alpha"], r["difference"] <= r["tolerance"]) for r in rows]
    [('free', 0.5, True), ('free', 1.0, True), ('prohibited', 0.5, True), ('prohibited', 1.0, True)]
    """
    from ..packing_moduli import stiffness_tensors

    data = read_periodic(path=path)
    tolerance = periodic_tolerance(path=path)
    atoms = periodic_packing(path=path)
    rows = []
    for rotation in data["inputs"]["rotations"]:
        for alpha in data["inputs"]["alphas"]:
            measured = periodic_measured(rotation, alpha, path=path)
            solved = stiffness_tensors(atoms, [alpha], rotation=rotation)
            rows.append({"rotation": rotation, "alpha": alpha, "tolerance": tolerance,
                         "difference": periodic_difference(measured, solved.voigt[0] * data["inputs"]["K_n"]),
                         "lammps_contacts": len(data["packing"]["contacts"]), "solver_contacts": solved.contacts,
                         "solver_spheres": solved.spheres})
    return rows
