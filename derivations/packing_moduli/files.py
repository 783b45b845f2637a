"""The file plumbing both packing readers share: a readable path, ase's readers behind a clear error, raw records.

A *raw record* is what a file holds before ``readers`` checks it and makes the
packing: a dict of ``positions`` (N, 3) from the box origin, ``cell``, ``pbc``
(three bools; None for a LAMMPS data file, which does not say), ``radii`` (N,)
or None, ``radii_from``, ``numbers``, ``arrays`` (LAMMPS ids and types) and
``origin``.

>>> RADIUS_ARRAYS
('radii', 'radius', 'diameter')
"""
import os
from pathlib import Path

import numpy as np
from ase import Atoms

from .. import validate

__all__ = ["RADIUS_ARRAYS", "coordinate_precision", "raw_of_atoms", "read_with_ase", "readable"]

#: Per-atom arrays that give the radii, in the order looked for ("diameter" is halved).
RADIUS_ARRAYS = ("radii", "radius", "diameter")


def coordinate_precision(values):
    """How finely a file gave its coordinates: the median over them of half a unit in the last decimal that the
    shortest repr of each parsed value needs (0.5e-6 for 1.234567; about 1e-16 x |x| for full precision).

    >>> coordinate_precision([1.234567, 2.5, 10.123456])
    5e-07
    >>> coordinate_precision([0.1 + 0.2]) < 1e-16
    True
    """
    v = np.asarray(values, float).ravel()
    v = v[np.isfinite(v) & (v != 0)]
    if not v.size:
        return 0.0
    sample = v[:: max(1, v.size // 20000)]  # a sample of a large file is enough for the median
    halves = []
    for x in sample.tolist():
        mantissa, _, exponent = repr(abs(x)).partition("e")
        decimals = len(mantissa.partition(".")[2].rstrip("0")) - int(exponent or 0)
        halves.append(0.5 * 10.0 ** (-decimals))
    return float(np.median(halves))


def readable(path):
    """The path of an existing, readable regular file, else InvalidFile naming it.

    >>> readable("nowhere.xyz")
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: nowhere.xyz: no such file
    """
    if not isinstance(path, (str, os.PathLike)) or str(path) == "":
        raise ValueError(f"path = {path!r} must be a file path (str or pathlib.Path)")
    path = Path(path)
    if not path.exists():
        raise validate.InvalidFile(path, "no such file")
    if path.is_dir():
        raise validate.InvalidFile(path, "it is a folder: give the packing file inside it")
    if not os.access(path, os.R_OK):
        raise validate.InvalidFile(path, "it is not readable (check its permissions)")
    if path.is_file() and path.stat().st_size == 0:  # a pipe's size says nothing (sniff.local_copy reads it)
        raise validate.InvalidFile(path, "it is empty: a packing file holds at least one sphere")
    return path


def read_with_ase(path, what, read, *, index=-1):
    """``read()``, an ase reader of ``path``: its Atoms, any failure an InvalidFile naming the file and ``what`` it is.

    >>> import ase.io
    >>> read_with_ase("nowhere.xyz", "extended XYZ", lambda: ase.io.read("nowhere.xyz"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: nowhere.xyz: it could not be read as extended XYZ (FileNotFoundError: ...
    """
    from ase.io.formats import UnknownFileTypeError

    try:
        atoms = read()
    except UnknownFileTypeError as error:
        raise validate.InvalidFile(path, f"its format is not known from its name or contents ({error}): pass "
                                   "format= (e.g. 'extxyz', 'lammps-data', 'lammps-dump-text')") from None
    except StopIteration:
        raise validate.InvalidFile(path, f"index = {index}: it has no such frame (frames count from 0; -1 is the "
                                   "last)") from None
    except Exception as error:  # noqa: BLE001 - the boundary: any failure of the reader is a damaged file
        raise validate.InvalidFile(path, f"it could not be read as {what} ({type(error).__name__}: {error}); "
                                   "is it complete, and of that format?") from None
    if isinstance(atoms, list):
        raise validate.InvalidFile(path, "the reader gave several frames; give one frame by index=")
    if not isinstance(atoms, Atoms):
        raise validate.InvalidFile(path, f"the reader gave {type(atoms).__name__}, not atoms")
    return atoms


def raw_of_atoms(atoms, *, origin, where):
    """The raw record of ase Atoms: positions from the box ``origin``, cell, pbc, radii from ``RADIUS_ARRAYS`` (any case).

    ``where``: the file an error names (None: a ValueError).

    >>> atoms = Atoms("X2", positions=[[1, 1, 1], [2, 1, 1]])
    >>> atoms.arrays["Diameter"] = np.array([1.0, 1.2])
    >>> raw = raw_of_atoms(atoms, origin=[1, 0, 0], where=None)
    >>> raw["positions"][:, 0].tolist(), raw["radii"].tolist(), raw["radii_from"], raw["pbc"]
    ([0.0, 1.0], [0.5, 0.6], 'Diameter', [False, False, False])
    """
    def fail(problem):
        raise (validate.InvalidFile(where, problem) if where is not None else ValueError(problem))

    radii, radii_from = None, None
    by_lower = {}
    for key in atoms.arrays:  # any case: OVITO writes "Radius"
        by_lower.setdefault(key.lower(), key)
    found = [by_lower[name] for name in RADIUS_ARRAYS if name in by_lower]
    if found:
        values = {}
        for name in found:
            a = np.asarray(atoms.arrays[name])
            if a.ndim == 2 and a.shape[1] == 1:
                a = a[:, 0]
            if a.dtype.kind not in "iuf" or a.shape != (len(atoms),):
                fail(f"the per-atom array {name!r} must hold one number per sphere; it has shape {a.shape} and "
                     f"type {a.dtype}")
            values[name] = a.astype(float) / (2.0 if name.lower() == "diameter" else 1.0)
        radii_from = found[0]
        radii = values[radii_from]
        for other in found[1:]:
            if not np.allclose(values[other], radii, rtol=1e-9, atol=0.0):
                fail(f"the per-atom arrays {radii_from!r} and {other!r} give different radii: keep one of them")
    extra = {k: np.asarray(atoms.arrays[k]) for k in ("id", "type")
             if k in atoms.arrays and np.asarray(atoms.arrays[k]).dtype.kind in "iu"}  # LAMMPS ids and types
    return dict(positions=np.asarray(atoms.positions, float) - origin, precision=coordinate_precision(atoms.positions),
                cell=np.asarray(atoms.cell[:], float),
                pbc=[bool(p) for p in atoms.pbc], radii=radii, radii_from=radii_from, numbers=atoms.numbers.copy(),
                arrays=extra, origin=np.asarray(origin, float).reshape(3))
