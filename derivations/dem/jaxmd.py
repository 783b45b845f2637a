"""The stored jax-md reference: jammed soft-sphere packings and jax-md's own elastic constants of them.

``derivations/data/reference/jaxmd`` holds ten jammed frictionless packings of
harmonic (and one Hertzian, alpha = 2.5) soft spheres, U = eps/alpha (1 -
r/sigma_ij)^alpha, made and measured by ``benchmarks/jaxmd_reference.py`` in a
venv of its own with jax-md (its README says how, on which machine, in how
long). Each packing's file has the sphere centres and radii, the periodic cube
L, the law's eps and alpha, and jax-md's ``elasticity.athermal_moduli``, C =
(1/V0) d^2U/de de with the box relaxed (``C_voigt``), beside the spring network
without the pre-stress (``C_voigt_no_prestress``), the stress (compression
positive) and the pressure. The package never imports jax: this module reads
the files, checks them, and hands back the packing and the law of our own
model, ready for ``packing_moduli.moduli_of``.

>>> names()[:2]
('mono_N128_a2_p1e-2', 'mono_N128_a2_p1e-3')
>>> ref = read_reference("mono_N128_a2_p1e-2")
>>> len(ref.packing.radii), ref.law.normal.name, ref.C_voigt.shape
(128, 'soft-sphere eps = 1, A = 2', (6, 6))
"""
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import validate

__all__ = ["REFERENCE", "REFERENCE_REBUILD", "Reference", "names", "read_index", "read_reference"]

#: The folder of the stored reference (shipped with the package).
REFERENCE = Path(__file__).resolve().parents[1] / "data" / "reference" / "jaxmd"
#: How the files were made (in a venv with jax-md; see the folder's README.md).
REFERENCE_REBUILD = "benchmarks/jaxmd_reference.py --out derivations/data/reference/jaxmd --replace"
_ARRAYS = {"positions": (None, 3), "radii": (None,), "L": (), "eps": (), "alpha": (), "C_voigt": (6, 6),
           "C_voigt_no_prestress": (6, 6), "stress": (3, 3), "pressure": ()}


@dataclass(frozen=True)
class Reference:
    """One stored packing: our ``packing`` and ``law`` of it, and what jax-md computed (``C_voigt`` with the
    pre-stress, ``C_voigt_no_prestress`` without, ``stress`` compression positive, ``pressure``), and its ``row`` of
    the index (N, z, timings, ...).

    >>> read_reference("bi_N128_a2_p1e-3").row["z"] > 6
    True
    """
    name: str
    packing: object
    law: object
    C_voigt: np.ndarray
    C_voigt_no_prestress: np.ndarray
    stress: np.ndarray
    pressure: float
    row: dict


@lru_cache(maxsize=2)
def read_index(path=REFERENCE / "index.json"):
    """The index of the stored packings, checked: a list ``packings`` of rows with a ``name`` each, and ``meta``.

    >>> read_index()["meta"]["versions"]["jax-md"]
    '0.2.29'
    """
    index = validate.read_json(path, keys=("packings", "meta", "finite_strain_check"),
                               fix=f"rebuild it with {REFERENCE_REBUILD}")
    rows = index["packings"]
    if not isinstance(rows, list) or not rows or not all(isinstance(r, dict) and isinstance(r.get("name"), str)
                                                         for r in rows):
        raise validate.InvalidFile(path, "'packings' must be a non-empty list of rows with a 'name' each")
    return index


def names():
    """The stored packings' names, in the index's order.

    >>> len(names())
    10
    """
    return tuple(r["name"] for r in read_index()["packings"])


def read_reference(name, *, folder=REFERENCE):
    """The stored packing ``name`` (one of ``names()``) as our packing and law, and jax-md's results.

    Every array is checked for its shape and finite values, the file named in
    the error (``validate.InvalidFile``); a name not in the index is a ValueError.

    >>> ref = read_reference("mono_N128_a2_p1e-4")
    >>> round(ref.pressure, 6), ref.law.normal.exponent
    (0.0001, 2.0)
    """
    from .. import laws, spheres

    validate.choice(name, "name", names(), fix="a packing of derivations/data/reference/jaxmd/index.json")
    path = Path(folder) / f"{name}.npz"
    try:
        archive = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as error:
        raise validate.InvalidFile(path, f"not a readable numpy archive ({error})") from None
    with archive:
        data = {}
        for key, shape in _ARRAYS.items():
            if key not in archive.files:
                raise validate.InvalidFile(path, f"has no array {key!r} (rebuild it with {REFERENCE_REBUILD})")
            try:
                value = np.asarray(archive[key])
            except ValueError as error:  # an object array: np.load would have to unpickle it, and data never runs
                raise validate.InvalidFile(path, f"{key!r} is not a plain numeric array ({error})") from None
            if value.dtype.kind not in "fi" or len(value.shape) != len(shape) or \
                    any(s is not None and s != v for s, v in zip(shape, value.shape)) or not np.isfinite(value).all():
                raise validate.InvalidFile(path, f"{key!r} must be finite numbers of shape {shape}, got "
                                                 f"{value.dtype} {value.shape}")
            data[key] = value.astype(float)
    if len(data["radii"]) != len(data["positions"]):
        raise validate.InvalidFile(path, f"{len(data['radii'])} radii for {len(data['positions'])} positions")
    packing = spheres.packing(data["positions"], data["radii"], cell=np.eye(3) * float(data["L"]), periodic=True,
                              tol=1e-9)
    law = laws.soft_sphere(epsilon=float(data["eps"]), exponent=float(data["alpha"]))
    row = next(r for r in read_index()["packings"] if r["name"] == name)
    return Reference(name, packing, law, data["C_voigt"], data["C_voigt_no_prestress"], data["stress"],
                     float(data["pressure"]), dict(row))
