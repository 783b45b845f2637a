"""The measurement cache files: ``measurements.json`` (every specimen's wall forces, rotations and clusters) and
``rotations.npz`` (the per-sphere rotations of Fig. 9), read and checked against their schema, and written.

Every file is checked when read (``validate.InvalidFile`` names it and what
is wrong); ``cached``, ``measured``, ``six`` and ``box_rows`` read them back.
"""
import zipfile
import zlib
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import packing, validate
from ..validate import InvalidFile

__all__ = ["CACHE_FILE", "CLUSTER_FACTORS", "CLUSTER_FIELDS", "FIG9_GROWTH", "LARGE_GROWTHS", "NEW_CACHE_FILE",
           "NEW_ROTATIONS_FILE", "REBUILD", "ROTATIONS_FILE", "ROW_FIELDS", "SIX", "box_rows", "cached", "key", "measured",
           "read_cache", "six", "specimens_to_measure", "statistics", "store_rotations", "stored_rotations"]

CACHE_FILE = Path(__file__).parents[1] / "data" / "cache" / "measurements.json"
ROTATIONS_FILE = Path(__file__).parents[1] / "data" / "cache" / "rotations.npz"
#: Where the command line's rebuild writes unless told ``--replace``: beside the committed files.
NEW_CACHE_FILE = CACHE_FILE.with_name("measurements.new.json")
NEW_ROTATIONS_FILE = ROTATIONS_FILE.with_name("rotations.new.npz")
REBUILD = "python -m derivations.measurements --rebuild-cache"

#: The fields of one stored measurement (a row of the cache), in the order ``measure`` writes them.
ROW_FIELDS = ("name", "g", "spheres", "contacts", "alphas", "mechanisms_free", "forces_free", "alpha0_failure_free",
              "omega_ratio", "clusters", "seconds_free", "mechanisms_prohibited", "forces_prohibited",
              "alpha0_failure_prohibited", "seconds_prohibited")
#: The fields of each clustering of a row (``rotations.clustering``), at the factors 2, 5 and 10.
CLUSTER_FIELDS = {"count": "count", "neighbour_fraction": "fraction", "neighbour_fraction_random": "fraction",
                  "neighbour_fraction_random_max": "fraction", "largest_cluster": "count"}
CLUSTER_FACTORS = ("2.0", "5.0", "10.0")

#: The radius growths measured on the 29 660-sphere configurations (all eight on the 3430-sphere ones).
LARGE_GROWTHS = (0.005, 0.02, 0.05, 0.12)
#: The growth whose per-sphere rotations are stored for the picture of Fig. 9.
FIG9_GROWTH = 0.02
#: The configurations that stand for the paper's Specimens 1-6 (three of 3430 spheres, three of 29 660, in a box).
SIX = ("box-3430-s1", "box-3430-s2", "box-3430-s3", "box-29660-s1", "box-29660-s2", "box-29660-s3")


# ------------------------------------------------------------------ measuring



def specimens_to_measure():
    """(configuration, g) of every measured specimen: every growth of 3430 spheres, ``LARGE_GROWTHS`` of 29 660.

    >>> len(specimens_to_measure()), specimens_to_measure()[0]
    (44, ('box-3430-s1', 0.0))
    """
    out = []
    for name, (n, _, _) in packing.CONFIGURATIONS.items():
        out += [(name, g) for g in (packing.GROWTHS if n < 10000 else LARGE_GROWTHS)]
    return out


def key(name, g):
    """The cache's name of configuration ``name`` (one of ``packing.CONFIGURATIONS``) at radius growth g.

    >>> key("box-3430-s1", 0.02)
    'box-3430-s1-g0.02'
    """
    validate.choice(name, "configuration", tuple(packing.CONFIGURATIONS))
    return f"{name}-g{packing.check_growth(g):g}"


# ------------------------------------------------------------------ the cache files


def _measured_spheres(path, name_g):
    """The sphere count (or None) the measurement cache beside ``path`` (or the committed one) records for ``name_g``,
    and that cache's path."""
    cache = Path(path).with_name(Path(path).name.replace("rotations", "measurements").replace(".npz", ".json"))
    if cache == Path(path) or not cache.exists():
        cache = CACHE_FILE
    if not cache.exists():
        return None, cache
    rows = (_cache(CACHE_FILE) if cache == CACHE_FILE else _read_cache(cache))["specimens"]
    return (rows[name_g]["spheres"] if name_g in rows else None), cache


def store_rotations(name, g, magnitudes, *, path=ROTATIONS_FILE, spheres=None):
    """Add one specimen's |R theta| (z load, alpha = 1, rotation free; float32) to the npz of Fig. 9.

    The file is checked before it is added to and written atomically.

    One value per sphere: ``spheres`` if given (the rebuild passes the count
    it measured), else the count the measurement cache records for the
    specimen (the one beside ``path``, or the committed one).

    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "rotations.npz"
    >>> store_rotations("box-3430-s1", 0.02, np.full(3403, 2.5), path=path)
    >>> stored_rotations("box-3430-s1", 0.02, path=path)[:2]
    array([2.5, 2.5])
    """
    name_g = key(name, g)
    path = Path(path)
    magnitudes = np.asarray(magnitudes, np.float32)
    if magnitudes.ndim != 1 or not (np.all(np.isfinite(magnitudes)) and np.all(magnitudes >= 0)):
        raise ValueError(f"the rotations of {name_g} must be one finite |R theta| >= 0 per sphere")
    stored = _read_rotations(path) if path.exists() else {}
    if spheres is None:
        want, cache = _measured_spheres(path, name_g)
    else:
        want, cache = validate.integer(spheres, "spheres", low=1), "the measurement"
    if want is not None and len(magnitudes) != want:
        raise ValueError(f"the rotations of {name_g} hold {len(magnitudes)} values; the specimen has {want} spheres "
                         f"in {Path(cache).name} (one |R theta| per sphere)")
    stored[key(name, g)] = magnitudes

    validate.write_atomically(path, lambda out: np.savez_compressed(out, **stored))


def stored_rotations(name, g, *, path=ROTATIONS_FILE):
    """The stored |R theta| of a specimen's spheres (z load, alpha = 1, rotation free), in ``packing.specimen_packing`` order.

    The file is checked on load: an npz archive of 1-D arrays of finite
    values >= 0 named by ``key``; where the measurement cache written with
    it (measurements.json beside rotations.npz, measurements.new.json beside
    rotations.new.npz; else the committed one) holds the specimen, one value
    per sphere of it.

    >>> stored_rotations("box-3430-s1", 0.02).shape
    (3403,)
    """
    name_g = key(name, g)
    stored = _read_rotations(path)
    if name_g not in stored:
        raise KeyError(f"no stored rotations for {key(name, g)!r} in {Path(path).name}: stored are {sorted(stored)}")
    values = stored[name_g].astype(float)
    want, cache = _measured_spheres(path, name_g)
    if want is not None and want != len(values):
        raise InvalidFile(path, f"{name_g} has {len(values)} rotations, but {cache.name} measured {want} "
                                f"spheres: rebuild both with {REBUILD}")
    return values


def _read_rotations(path):
    """Every array of the rotations npz, checked (InvalidFile naming the file)."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run {REBUILD}")
    try:
        archive = np.load(path, allow_pickle=False)
        if not isinstance(archive, np.lib.npyio.NpzFile):
            raise InvalidFile(path, "it holds a single array, not an npz archive of rotations")
        with archive as f:
            stored = {k: f[k] for k in f.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error) as error:
        if isinstance(error, InvalidFile):
            raise
        raise InvalidFile(path, f"it is not a readable npz archive ({error}): rebuild it with {REBUILD}") from None
    for k, values in stored.items():
        if not values.ndim == 1 or values.dtype.kind != "f":
            raise InvalidFile(path, f"{k} has shape {values.shape} and dtype {values.dtype}: one float per sphere")
        bad = np.flatnonzero(~(np.isfinite(values) & (values >= 0)))
        if bad.size:
            raise InvalidFile(path, f"{k}: sphere {int(bad[0])} has |R theta| = {values[bad[0]]}, not a finite "
                                    "value >= 0")
    return stored


def read_cache(*, path=CACHE_FILE):
    """A measurement cache file, read and checked against its schema (a fresh dict; ``cached`` keeps one).

    Checked: valid JSON, an object {"alphas": [...], "specimens": {key: row}},
    every row with the fields of ``ROW_FIELDS`` under its own ``key``, a
    stored configuration and growth, whole counts, forces of shape
    (3 loads, alphas, 3) and finite (null only at alpha = 0 where the row
    records why alpha = 0 failed), finite rotation ratios and clusters.
    A file that fails raises ``validate.InvalidFile`` naming it and the entry.

    >>> sorted(read_cache())
    ['alphas', 'specimens']
    """
    return _read_cache(path)


def _read_cache(path):
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run {REBUILD}")
    data = validate.read_json(path, keys=("alphas", "specimens"), fix=f"rebuild it with {REBUILD}")
    alphas = data["alphas"]
    if not (isinstance(alphas, list) and alphas and all(validate.is_real(a) and a >= 0 for a in alphas)):
        raise InvalidFile(path, f"alphas = {alphas!r} must be a non-empty list of finite numbers >= 0")
    if not isinstance(data["specimens"], dict):
        raise InvalidFile(path, f"specimens must be an object of rows, not {type(data['specimens']).__name__}")
    for name, row in data["specimens"].items():
        problem = _row_problem(name, row, alphas)
        if problem:
            raise InvalidFile(path, f"specimen {name!r}: {problem}")
    return data




def _row_problem(name, row, alphas):
    """What is wrong with one row of the cache, or None."""
    if not isinstance(row, dict) or set(row) != set(ROW_FIELDS):
        have = set(row) if isinstance(row, dict) else set()
        return f"it must have the fields of ROW_FIELDS; missing {sorted(set(ROW_FIELDS) - have)}, " \
               f"unknown {sorted(have - set(ROW_FIELDS))}"
    if row["name"] not in packing.CONFIGURATIONS:
        return f"name = {row['name']!r} is not a stored configuration ({', '.join(packing.CONFIGURATIONS)})"
    if not (validate.is_real(row["g"]) and row["g"] in packing.GROWTHS):
        return f"g = {row['g']!r} is not one of the growths {list(packing.GROWTHS)}"
    if name != key(row["name"], row["g"]):
        return f"it is stored under {name!r}, but its name and g give {key(row['name'], row['g'])!r}"
    if row["alphas"] != alphas:
        return "its alphas differ from the file's"
    for field in ("spheres", "contacts", "mechanisms_free", "mechanisms_prohibited"):
        if not validate.is_count(row[field]):
            return f"{field} = {row[field]!r} must be a whole number >= 0"
    if not row["spheres"] >= 1:
        return "spheres = 0: a measured specimen has spheres"
    for field in ("seconds_free", "seconds_prohibited"):
        if not (validate.is_real(row[field]) and row[field] >= 0):
            return f"{field} = {row[field]!r} must be a finite number >= 0"
    for rotation in ("free", "prohibited"):
        failed, forces = row[f"alpha0_failure_{rotation}"], row[f"forces_{rotation}"]
        if failed is not None and not isinstance(failed, str):
            return f"alpha0_failure_{rotation} = {failed!r} must be null or the reason alpha = 0 failed"
        if not (isinstance(forces, list) and len(forces) == 3
                and all(isinstance(load, list) and len(load) == len(alphas) for load in forces)):
            return f"forces_{rotation} must hold 3 loads x {len(alphas)} alphas"
        for k, load in enumerate(forces):
            for a, F in zip(alphas, load):
                if F is None and failed is not None and a == 0:
                    continue
                if not (isinstance(F, list) and len(F) == 3 and all(validate.is_real(x) for x in F)):
                    return f"forces_{rotation}, load {k}, alpha = {a}: {F!r} must be 3 finite wall forces"
    ratios = row["omega_ratio"]
    if not (isinstance(ratios, list) and len(ratios) == 3 and all(validate.is_real(x) and x >= 1 - 1e-9 for x in ratios)):
        return f"omega_ratio = {ratios!r} must be 3 finite ratios max / rms >= 1"
    clusters = row["clusters"]
    if not (isinstance(clusters, dict) and set(clusters) == set(CLUSTER_FACTORS)):
        return f"clusters must be an object with the factors {', '.join(CLUSTER_FACTORS)}"
    for factor, c in clusters.items():
        if not (isinstance(c, dict) and set(c) == set(CLUSTER_FIELDS)):
            return f"clusters[{factor!r}] must have the fields {', '.join(CLUSTER_FIELDS)}"
        for field, kind in CLUSTER_FIELDS.items():
            ok = validate.is_count(c[field]) if kind == "count" else validate.is_real(c[field]) and 0 <= c[field] <= 1
            if not ok:
                return f"clusters[{factor!r}][{field!r}] = {c[field]!r} must be a " + \
                    ("whole number >= 0" if kind == "count" else "fraction in [0, 1]")
    return None


@lru_cache(maxsize=None)
def _cache(path):
    """The parsed and checked cache file, read once per path (every caller passes the path: one entry per file)."""
    return _read_cache(path)


def cached(name, g, *, path=CACHE_FILE):
    """The stored measurement of one specimen (KeyError naming it if it was never measured).

    >>> row = cached("box-3430-s1", 0.02)
    >>> row["spheres"], row["contacts"], len(row["alphas"])
    (3403, 10875, 21)
    """
    name_g = key(name, g)
    rows = _cache(path)["specimens"]
    if name_g not in rows:
        raise KeyError(f"specimen {name_g!r} is not in {Path(path).name}: measured are {sorted(rows)}")
    return rows[key(name, g)]


def measured(*, path=CACHE_FILE):
    """Every stored measurement, in the order of ``specimens_to_measure`` (those present).

    >>> len(measured())
    44
    """
    rows = _cache(path)["specimens"]
    return [rows[key(n, g)] for n, g in specimens_to_measure() if key(n, g) in rows]


def statistics(name, g):
    """The stored statistics of the specimen (beta D^3, coordination, ...) from ``packing``'s index.

    >>> round(statistics("box-3430-s1", 0.02)["beta_D3"], 3)
    4.884
    """
    key(name, g)
    for row in packing.stored_specimens():
        if row["configuration"] == name and row["g"] == g:
            return row
    raise ValueError(f"no statistics for {name} at g = {g!r}: the index holds the growths {list(packing.GROWTHS)}")


def six(*, g=FIG9_GROWTH):
    """The stored measurements of our six specimens (``SIX``) at radius growth g: the paper's Specimens 1-6 stand-ins.

    >>> [row["spheres"] for row in six()]
    [3403, 3401, 3393, 29482, 29463, 29487]
    """
    if not (validate.is_real(g) and g in LARGE_GROWTHS):
        raise ValueError(f"g = {g!r}: the six specimens were measured at the growths {list(LARGE_GROWTHS)}")
    return [cached(name, g) for name in SIX]


def box_rows():
    """The measurements of every box specimen (both sizes, every growth measured).

    >>> len(box_rows())
    36
    """
    return [row for row in measured() if statistics(row["name"], row["g"])["container"] == "box"]


# ------------------------------------------------------------------ one specimen in numbers


