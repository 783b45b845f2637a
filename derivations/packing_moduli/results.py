"""The one result schema of ``granular-moduli``: the dataclasses the JSON, the text report and the chapters render from.

``Moduli`` holds a run: the file, the law, which tensor (springs alone, or the
elastic constants with the pre-stress), the units, the packing's state
(``state.PackingState``), the sizes solved, the solver, one ``Row`` per rotation
condition and alpha, and (``--rotation both``) ``xi_rotation``. ``as_dict()`` is
the ``--json`` output; ``SCHEMA`` (``derivations/data/granular-moduli.schema.json``)
is its JSON Schema; ``text_report`` the terminal's.

>>> sorted(SCHEMA["required"])[:3]
['file', 'law', 'periodic']
"""
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..voigt import LABELS

__all__ = ["SCHEMA", "SCHEMA_FILE", "Moduli", "Row", "text_report"]

#: The JSON Schema of ``Moduli.as_dict()`` (the ``--json`` output).
SCHEMA_FILE = Path(__file__).resolve().parents[1] / "data" / "granular-moduli.schema.json"
SCHEMA = json.loads(SCHEMA_FILE.read_text())



@dataclass
class Row:
    """One rotation condition at one alpha: the tensor (periodic) or the uniaxial ratios (walls), read in the
    paper's terms.

    >>> Row("free", 1.0, 1.0).rotation
    'free'
    """

    rotation: str
    alpha: float  # K_t / K_n of the contacts at this row (the law's ratio times the tangential factor)
    tangential_factor: float  # the factor on the law's tangential stiffness (1: the law itself)
    K_t: float = None  # the linear law's K_t
    stiffness_voigt: list = None
    eigenvalues: list = None  # of the Mandel matrix of C, lowest first: a negative one is an unstable strain
    stable: bool = None
    stress_asymmetry: float = None
    isotropic: dict = None  # kappa, G, nu
    kappa_affine: float = None
    kappa_over_kappa_affine: float = None
    anisotropy: dict = None
    uniaxial: dict = None  # walls: per axis, wall forces, lateral ratios, nu
    nu_mean: float = None
    xi_from_nu: dict = None
    xi_from_G: dict = None
    zero_energy_modes: dict = None
    solver: dict = None  # name, iterations, krylov_dimension, residual, allowed


@dataclass
class Moduli:
    """What ``granular-moduli`` found for one packing (``analysis.moduli_of``).

    >>> m = Moduli(file=None, periodic=True, law={"name": "x"}, tensor="springs", prestress=False, units={},
    ...            state={}, sizes={}, solver="direct", results=[])
    >>> sorted(m.as_dict())[:4]
    ['file', 'law', 'periodic', 'prestress']
    """

    file: str
    periodic: bool
    law: dict
    tensor: str
    prestress: bool
    units: dict
    state: dict
    sizes: dict
    solver: str
    results: list = field(default_factory=list)
    xi_rotation: list = None
    fields_file: str = None

    def as_dict(self):
        """The ``--json`` output: plain JSON types, keys with no value (None where the schema allows it) kept."""
        out = asdict(self)
        out["results"] = [{k: v for k, v in row.items() if v is not None or k in ("xi_from_nu",)}
                          for row in out["results"]]
        for key in ("xi_rotation", "fields_file"):
            if out[key] is None:
                del out[key]
        return _plain(out)


def _plain(x):
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, (np.bool_,)):
        return bool(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) + 0.0  # no -0.0: the sign of a zero is round-off, and differs between CPUs
    return x


def _fmt(x, spec=".6g"):
    """x as text with ``spec``, rounded first so that no -0 shows (a normalised zero)."""
    if x is None:
        return "None"
    return format(float(format(x, spec.replace("f", "e") if spec.endswith("f") else spec)) + 0.0, spec) \
        if not spec.endswith("f") else format(round(x, int(spec[1:-1])) + 0.0, spec)


def text_report(m):
    """The results as text for a terminal (what the command prints without ``--json``).

    >>> from derivations import lattice
    >>> from derivations.packing_moduli import moduli_of
    >>> print(text_report(moduli_of(lattice.unit_cell("sc"), alphas=[0.5])).splitlines()[0])
    packing: sc unit cell (periodic)
    """
    s, st, law = m.sizes, m.state, m.law
    lines = [f"packing: {m.file} ({'periodic' if m.periodic else 'between walls'})",
             f"  contact law: {law['name']}; {m.tensor}",
             f"  units: {m.units['stiffness']} for the contact stiffness, {m.units['length']} for lengths, "
             f"{m.units['stress']} for stresses and moduli",
             f"  state: {st['spheres']} spheres, {st['contacts']} contacts within the tolerance, {st['active_contacts']} "
             f"with stiffness ({st['contacts_without_stiffness']} without: no overlap), {st['contacts_with_gap']} with a "
             f"gap; z = {st['coordination']:.4f}, {st['coordination_without_rattlers']:.4f} without the "
             f"{st['rattlers']} rattlers",
             f"  overlaps: mean {st['overlap']['mean']:.4g}, max {st['overlap']['max']:.4g} "
             f"(delta / R*: mean {st['overlap']['mean_relative']:.3g}, max {st['overlap']['max_relative']:.3g})"]
    if st["pressure"] is not None:
        sigma = np.array(st["stress"])
        lines.append(f"  pressure of the contact forces p = {_fmt(st['pressure'])} (compression positive); stress "
                     f"(tension positive) diagonal {_fmt(sigma[0, 0])} {_fmt(sigma[1, 1])} {_fmt(sigma[2, 2])}, "
                     f"off-diagonal {_fmt(sigma[1, 2])} {_fmt(sigma[0, 2])} {_fmt(sigma[0, 1])}")
    if st["doubt_band"] is not None:
        lines.append(f"  warning: the file's coordinates are rounded to about {st['coordinate_precision']:.2g}, coarser "
                     f"than the contact tolerance; {st['doubt_band']} pairs lie within that rounding of the contact "
                     "criterion and may be counted wrongly (write the packing at full precision: LAMMPS write_data, "
                     "or dump_modify format float %.17g)")
    lines.append(f"  solved: {s['spheres_solved']} spheres, {s['contacts']} contacts, {s['free_dofs']} free degrees "
                 f"of freedom, {m.solver} solver")
    for row in m.results:
        lines.append("")
        head = f"rotation {row.rotation}, alpha = K_t/K_n = {row.alpha:.6g}"
        lines.append(head + (f" (K_t = {row.K_t:.6g})" if row.K_t is not None else ""))
        if m.periodic:
            lines.append("  stiffness (Voigt " + " ".join(LABELS) + ", engineering shear strains):")
            C = np.array(row.stiffness_voigt)
            C[np.abs(C) < 1e-12 * max(np.abs(C).max(), 1e-300)] = 0.0  # round-off shown as 0
            for r in C + 0.0:
                lines.append("    " + " ".join(f"{v:11.4e}" for v in r))
            iso = row.isotropic
            lines.append(f"  isotropic projection: kappa = {_fmt(iso['kappa'])}, G = {_fmt(iso['G'])}, nu = {_fmt(iso['nu'], '.6f')}")
            lines.append(f"  kappa / kappa_affine (Eq. 9) = {_fmt(row.kappa_over_kappa_affine, '.6f')}")
            an = row.anisotropy
            lines.append(f"  anisotropy: A^U = {_fmt(an['universal_index'])}, |C - C_iso| / |C| = "
                         f"{an['distance_from_isotropic']:.4g}")
            ev = row.eigenvalues
            lines.append(f"  eigen-stiffnesses (Mandel) from {ev[0]:.4g} to {ev[-1]:.4g}"
                         + ("" if row.stable else ": NEGATIVE, the packing in its fixed cell is unstable to that strain"))
        else:
            for axis, u in row.uniaxial.items():
                a, b = (round(v, 6) + 0.0 for v in u["nu_lateral"])
                lines.append(f"  uniaxial strain along {axis}: nu = {round(u['nu'], 6) + 0.0:.6f} (lateral {a:.6f}, {b:.6f})")
        for key, what in (("xi_from_nu", "xi giving this nu"), ("xi_from_G", "xi giving this G / kappa_affine")):
            values = getattr(row, key)
            if values is not None:
                lines.append(f"  {what}: " + ", ".join(f"Eq. {eq} {_fmt(v)}" for eq, v in values.items()))
        lines.append(f"  zero-energy modes: {row.zero_energy_modes['summary']}")
        if row.solver.get("iterations") is not None:
            lines.append(f"  {row.solver['name']}: {row.solver['iterations']} iterations")
    for entry in m.xi_rotation or []:
        lines.append(f"xi_rotation at alpha = {entry['alpha']:g}: from nu {_fmt(entry['from_nu'])}"
                     + (f", from G {_fmt(entry['from_G'])}" if "from_G" in entry else "")
                     + (f" (rotation prohibited, the packing is unstable below alpha* = {entry['unstable_below']:g}: "
                        "searched above)" if "unstable_below" in entry else ""))
    if m.fields_file:
        lines.append(f"fields written to {m.fields_file}")
    return "\n".join(lines)
