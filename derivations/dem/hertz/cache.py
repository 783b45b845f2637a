"""The cache of the Hertz-Mindlin packing and its probe: ``rebuild_hertz`` writes it, ``read_hertz`` reads it back.

``data/cache/hertz_mindlin.json`` (the settings, the LAMMPS version, the
contact-law check, the states, the protocol's log, the probe) beside the
packing's LAMMPS data file ``data/cache/hertz_mindlin/packing.data``;
``python -m derivations.dem.hertz --rebuild`` rebuilds both.

>>> read_hertz()["state"]["spheres"], HERTZ_DATA.name
(3000, 'packing.data')
"""
import json
import tempfile
import time
from functools import lru_cache
from pathlib import Path

from ... import validate
from ...validate import InvalidFile
from .law import contact_law_check
from .preparation import make_packing
from .probe import probe_moduli
from .settings import FROM_LAMMPS, VOIGT, hertz_settings

__all__ = ["HERTZ_CACHE", "HERTZ_DATA", "NEW_HERTZ_CACHE", "NEW_HERTZ_DATA", "HERTZ_REBUILD", "CACHE_KEYS",
           "rebuild_hertz", "read_hertz"]

HERTZ_CACHE = Path(__file__).parents[2] / "data" / "cache" / "hertz_mindlin.json"
HERTZ_DATA = HERTZ_CACHE.parent / "hertz_mindlin" / "packing.data"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed files.
NEW_HERTZ_CACHE = HERTZ_CACHE.with_name("hertz_mindlin.new.json")
NEW_HERTZ_DATA = HERTZ_DATA.with_name("packing.new.data")
HERTZ_REBUILD = "python -m derivations.dem.hertz --rebuild"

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
    if not all(abs(sigma[k] + P[j]) <= 1e-12 * max(map(abs, P)) for k, j in enumerate(FROM_LAMMPS)):
        return "state.sigma is not -virial_pressure_tensor (reordered to Voigt xx yy zz yz xz xy)"
    for name in ("K", "G"):
        if not (validate.is_real(probe.get(name)) and probe[name] > 0):
            return f"probe.{name} = {probe.get(name)!r} must be a finite number > 0"
    columns = probe.get("columns")
    if not isinstance(columns, dict) or not all(k in VOIGT and _numbers(v, 6) for k, v in columns.items()):
        return "probe.columns must map strains (xx yy zz yz xz xy) to 6 finite numbers each"
    if not isinstance(probe.get("checks"), dict):
        return "probe.checks must be an object"
    return None
