"""The stored configurations: written as compressed npz files, read back and checked, and their index specimens.json.

>>> load_configuration("box-3430-s1").n
3430
"""
import math
import zipfile
import zlib
from functools import lru_cache

import numpy as np

from .. import validate
from ..validate import InvalidFile
from .configurations import (CONFIGURATIONS, CONTAINERS, GROWTHS, INDEX_FILE, INDEX_ROW, LARGE_CONFIGURATIONS, REBUILD,
                             SPECIMEN_DIR, STATUSES, STORED_ARRAYS, WALL_TOLERANCE, Configuration, check_path,
                             check_name)
from .statistics import OVERLAP_TOLERANCE, overlaps

__all__ = ["load_configuration", "read_configuration", "read_index", "save_configuration"]


def save_configuration(config, *, directory=SPECIMEN_DIR):
    """Write a configuration as a compressed npz (positions float64, seed, n, container, L, R0, protocol).

    >>> import tempfile
    >>> from pathlib import Path
    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = save_configuration(cubic, directory=Path(folder))
    ...     path.name, load_configuration("sc-8", Path(folder)).n
    ('sc-8.npz', 8)
    """
    from importlib.metadata import version

    if not isinstance(config, Configuration):
        raise ValueError(f"save_configuration takes a packing.Configuration, not {type(config).__name__}")
    validate.finite_array(config.positions, "positions", shape=(config.n, 3))  # an array changed in place since
    directory = check_path(directory, "directory")
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{config.name}.npz"
    validate.write_atomically(path, lambda out: np.savez_compressed(
        out, spheropack_version=version("spheropack"), positions=config.positions.astype(np.float64), n=config.n, container=config.container,
        seed=config.seed, L=config.L, R0=config.R0, growth_rate=config.growth_rate, status=config.status,
        protocol=f"spheropack.pack(n, Box([1, 1, 1], periodic={config.periodic}), density='max', seed=seed, "
                 f"growth_rate={config.growth_rate}), positions scaled to R0 = 1; specimens: radii times (1 + g), "
                 "contacts at centre distance <= 2R(1 + tol) (see specimens.json)",
    ))
    return path


def read_configuration(path, *, name=None):
    """A configuration read from its npz file and checked against the schema of ``save_configuration``.

    Checked on load: the file is a readable npz archive with every array of
    ``STORED_ARRAYS``; n, seed whole numbers, the container known, L, R0 and
    the growth rate finite and positive; positions finite, of shape (n, 3),
    inside the container; for a configuration of ``CONFIGURATIONS`` or
    ``LARGE_CONFIGURATIONS`` the count, container and seed registered there;
    and no two spheres overlapping beyond ``OVERLAP_TOLERANCE`` (a cKDTree
    search: about 25 ms for 29 660 spheres, 0.3 s for 100 000).
    A file that fails raises ``validate.InvalidFile`` naming it and what is
    wrong; a missing one FileNotFoundError. ``name``: the configuration's
    name (default: the file's stem).

    >>> import tempfile
    >>> from pathlib import Path
    >>> cubic = Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    >>> folder = Path(tempfile.mkdtemp())
    >>> read_configuration(save_configuration(cubic, directory=folder)).n
    8
    >>> (folder / "empty.npz").write_bytes(b"")
    0
    >>> read_configuration(folder / "empty.npz")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: .../empty.npz: it is empty (0 bytes), not a stored configuration: ...
    """
    path = check_path(path, "path")
    if name is not None:
        check_name(name)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such configuration file")
    name = path.stem if name is None else name
    if path.stat().st_size == 0:
        raise InvalidFile(path, f"it is empty (0 bytes), not a stored configuration: regenerate it with {REBUILD}")
    with open(path, "rb") as head:
        magic = head.read(6)
    if not (magic.startswith(b"PK\x03\x04") or magic == b"\x93NUMPY"):  # an npz is a zip file; a lone array, .npy
        raise InvalidFile(path, f"it is not an npz archive (a zip file): regenerate it with {REBUILD}")
    try:
        archive = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as error:
        raise InvalidFile(path, f"it is not an npz archive numpy can read ({error}): regenerate it with {REBUILD}") \
            from None
    if not isinstance(archive, np.lib.npyio.NpzFile):
        raise InvalidFile(path, "it holds a single array, not the npz archive of a configuration "
                                f"(arrays {', '.join(STORED_ARRAYS)})")
    with archive as f:
        missing = [k for k in STORED_ARRAYS if k not in f.files]
        if missing:
            raise InvalidFile(path, f"it has no array {missing[0]!r} (a configuration holds {', '.join(STORED_ARRAYS)}; "
                                    f"this file holds {', '.join(f.files) or 'nothing'})")
        data = {}
        for k in STORED_ARRAYS:
            try:
                data[k] = f[k]
            except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error) as error:
                raise InvalidFile(path, f"it is truncated or corrupt: its array {k!r} cannot be read ({error})") \
                    from None
    n = _stored_scalar(path, data, "n", "int", low=1)
    container = _stored_scalar(path, data, "container", "str")
    if container not in CONTAINERS:
        raise InvalidFile(path, f"container = {container!r} is not one of {', '.join(map(repr, CONTAINERS))}")
    seed = _stored_scalar(path, data, "seed", "int")
    L = _stored_scalar(path, data, "L", "real", low=0)
    R0 = _stored_scalar(path, data, "R0", "real", low=0)
    growth_rate = _stored_scalar(path, data, "growth_rate", "real", low=0)
    status = _stored_scalar(path, data, "status", "str")
    if status != "" and status not in STATUSES:
        raise InvalidFile(path, f"status = {status!r} is not one of spheropack's statuses {', '.join(map(repr, STATUSES))} "
                                "(nor '', a configuration built by hand): "
                                f"regenerate it with {REBUILD}")
    positions = data["positions"]
    if positions.dtype.kind not in "fiu" or positions.shape != (n, 3):
        raise InvalidFile(path, f"positions has shape {positions.shape} and dtype {positions.dtype}; "
                                f"it must be a float array of shape (n, 3) = ({n}, 3)")
    positions = positions.astype(float)
    bad = np.argwhere(~np.isfinite(positions))
    if bad.size:
        s = int(bad[0][0])
        raise InvalidFile(path, f"sphere {s} has a centre that is not finite: {positions[s].tolist()}")
    registry, which = ((CONFIGURATIONS, "the index has") if name in CONFIGURATIONS else
                       (LARGE_CONFIGURATIONS, "LARGE_CONFIGURATIONS has"))
    if name in registry and (n, container, seed) != registry[name]:
        raise InvalidFile(path, f"it holds {n} spheres ({container}, seed {seed}); {which} {name} = "
                                f"{registry[name][0]} spheres ({registry[name][1]}, seed "
                                f"{registry[name][2]}): regenerate it with {REBUILD} --only {name}")
    if container == "box":
        low, high = R0 * (1 - WALL_TOLERANCE), L - R0 * (1 - WALL_TOLERANCE)
        where = "within R0 (1 - tol) of the container walls at 0 and L"
    else:
        low, high = 0.0, L
        where = "outside the periodic cell [0, L]"
    outside = np.argwhere(~((positions >= low) & (positions <= high)))
    if outside.size:
        s, k = (int(x) for x in outside[0])
        raise InvalidFile(path, f"sphere {s} has its centre {'xyz'[k]} = {positions[s, k]:.12g} {where} "
                                f"(L = {L:.12g}, R0 = {R0:g}): {len(np.unique(outside[:, 0]))} spheres are")
    config = Configuration(name, n, container, seed, L, positions, R0, growth_rate, status)
    i, j, d = overlaps(positions, L, container == "periodic", R0)
    if len(d):
        k = int(np.argmin(d))
        raise InvalidFile(path, f"spheres {int(i[k])} and {int(j[k])} overlap by {2 * R0 - d[k]:.6g} "
                                f"(centre distance {d[k]:.12g} < 2 R0 = {2 * R0:g}; the tolerance is "
                                f"{OVERLAP_TOLERANCE:g} of 2 R0 = {2 * R0 * OVERLAP_TOLERANCE:.3g}); {len(d)} pairs "
                                f"overlap beyond it: regenerate it with {REBUILD}")
    return config


def _stored_scalar(path, data, key, kind, *, low=None):
    """A 0-d array of the npz as an int, str or finite float (> low), else InvalidFile naming it."""
    a = data[key]
    ok = a.shape == () and {"int": a.dtype.kind in "iu", "str": a.dtype.kind == "U", "real": a.dtype.kind in "fiu"}[kind]
    if ok and kind != "str":
        value = a.item()
        ok = math.isfinite(value) and (low is None or (value >= low if kind == "int" else value > low))
    if not ok:
        want = {"int": "a whole number", "str": "a string", "real": "a finite number"}[kind]
        bound = "" if low is None else (f" >= {low}" if kind == "int" else f" > {low}")
        raise InvalidFile(path, f"{key} = {a!r} must be {want}{bound} (one value)")
    return {"int": int, "str": str, "real": float}[kind](a.item())


@lru_cache(maxsize=None)
def load_configuration(name, directory=SPECIMEN_DIR):
    """A stored configuration by name (e.g. 'box-3430-s1'), checked on load (``read_configuration``).

    Any configuration stored in ``directory``: those of ``CONFIGURATIONS`` and of ``LARGE_CONFIGURATIONS``.

    >>> config = load_configuration("box-3430-s1")
    >>> config.n, config.container, round(config.L, 6)
    (3430, 'box', 28.639082)
    """
    check_name(name)
    path = check_path(directory, "directory") / f"{name}.npz"
    if not path.exists():
        raise ValueError(f"no stored configuration {name!r} in {directory}: known are "
                         f"{sorted(CONFIGURATIONS) + sorted(LARGE_CONFIGURATIONS)}")
    return read_configuration(path, name=name)


def read_index(*, index_file=INDEX_FILE):
    """The index specimens.json as a dict (protocol, growths, specimens), checked against its schema.

    Checked: valid JSON; the keys protocol, growths, specimens; the growths
    are ``GROWTHS``; one row per configuration of ``CONFIGURATIONS`` and
    growth, each with the fields of ``INDEX_ROW`` (finite numbers, whole
    counts), its name, count, container and seed those of its configuration.
    A file that fails raises ``validate.InvalidFile`` naming it and what is
    wrong. The parsed file is kept while the file is unchanged; each call
    returns fresh rows.

    >>> index = read_index()
    >>> len(index["specimens"]), index["growths"][-1]
    (56, 0.12)
    """
    path = check_path(index_file, "index_file")
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such index file (recompute it with python -m derivations.packing --statistics)")
    stat = path.stat()
    index = _read_index(str(path), stat.st_mtime_ns, stat.st_size)
    return {**index, "growths": list(index["growths"]), "specimens": [dict(row) for row in index["specimens"]]}


@lru_cache(maxsize=8)
def _read_index(path, mtime_ns, size):
    index = validate.read_json(path, keys=("protocol", "growths", "specimens"))
    if index["growths"] != list(GROWTHS):
        raise InvalidFile(path, f"growths = {index['growths']!r}, the package's are {list(GROWTHS)}: recompute it "
                                "with python -m derivations.packing --statistics")
    rows = index["specimens"]
    if not isinstance(rows, list):
        raise InvalidFile(path, f"specimens must be a list of rows, not {type(rows).__name__}")
    seen = set()
    for k, row in enumerate(rows):
        where = f"row {k}" + (f" ({row.get('name')!r})" if isinstance(row, dict) and "name" in row else "")
        if not isinstance(row, dict) or set(row) != set(INDEX_ROW):
            have = set(row) if isinstance(row, dict) else set()
            raise InvalidFile(path, f"{where} must have the fields of INDEX_ROW; missing "
                                    f"{sorted(set(INDEX_ROW) - have)}, unknown {sorted(have - set(INDEX_ROW))}")
        for field, kind in INDEX_ROW.items():
            value = row[field]
            ok = {"str": isinstance(value, str),
                  "int": isinstance(value, int) and not isinstance(value, bool) and value >= 0,
                  "real": isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)}[kind]
            if not ok:
                want = {"str": "a string", "int": "a whole number >= 0", "real": "a finite number"}[kind]
                raise InvalidFile(path, f"{where}: {field} = {value!r} must be {want}")
        name = row["configuration"]
        if name not in CONFIGURATIONS or row["g"] not in GROWTHS:
            raise InvalidFile(path, f"{where}: configuration {name!r} at g = {row['g']!r} is not one of the stored "
                                    f"configurations ({', '.join(CONFIGURATIONS)}) at a growth of {list(GROWTHS)}")
        for field in ("phi_jammed", "phi_grown"):
            if not 0 < row[field] < 1:
                raise InvalidFile(path, f"{where}: {field} = {row[field]!r} must be a packing fraction, 0 < {field} < 1")
        if (row["n"], row["container"], row["seed"]) != CONFIGURATIONS[name]:
            raise InvalidFile(path, f"{where}: n = {row['n']}, {row['container']}, seed {row['seed']}, but {name} has "
                                    f"{CONFIGURATIONS[name][0]} spheres ({CONFIGURATIONS[name][1]}, seed "
                                    f"{CONFIGURATIONS[name][2]})")
        if row["name"] != f"{name}-g{row['g']:g}" or row["name"] in seen:
            raise InvalidFile(path, f"{where}: name {row['name']!r} must be {name}-g{row['g']:g}, once")
        seen.add(row["name"])
    expected = [f"{name}-g{g:g}" for name in CONFIGURATIONS for g in GROWTHS]
    if len(rows) != len(expected):
        missing = [x for x in expected if x not in seen]
        raise InvalidFile(path, f"it lists {len(rows)} specimens; the index has {len(expected)} "
                                f"({len(CONFIGURATIONS)} configurations x {len(GROWTHS)} growths); missing "
                                f"{', '.join(missing[:3])}{' ...' if len(missing) > 3 else ''}")
    return index
