"""One run of ``granular-moduli`` on a packing: the law's network solved, read in the paper's terms, as ``Moduli``.

For each rotation condition and alpha: a periodic packing's 6 x 6 stiffness
(``PeriodicCell``), its eigen-stiffnesses, isotropic projection, anisotropy
and the xi each of Eqs. (10)-(16) needs for that nu and that G; a packing
between walls, its uniaxial ratios (``BetweenWalls``). With both rotation
conditions, ``xi_rotation``: the alpha* at which the packing with rotation
prohibited does what it does free (Section 2's xi). Always the packing's
state (``state.packing_state``).

>>> from derivations import lattice
>>> m = moduli_of(lattice.unit_cell("fcc"), alphas=[1.0])
>>> [round(v, 12) for v in m.results[0].stiffness_voigt[0][:2]], round(m.results[0].xi_from_nu["10"], 12)
([1.414213562373, 0.0], 1.0)
"""
import numpy as np

from .. import laws, validate
from ..solve import UnstableError
from . import report
from .problems import check_alphas
from .results import Moduli, Row
from .state import packing_state
from . import tensor
from .tensor import PeriodicCell
from .walls import BetweenWalls, lateral_ratios

__all__ = ["law_alphas", "moduli_of"]


def law_alphas(law, alphas):
    """(base law, tangential factors, ratio): what is solved for a law and the alphas asked for.

    The linear law is solved per its K_n with K_t = alpha K_n for each alpha
    (default: its own K_t / K_n); any other law at its own stiffness (factor
    1), or without tangential stiffness (factor 0) if frictionless; ``ratio``
    is the law's K_t / K_n (``laws.tangential_ratio`` for a per-contact law: None
    until the network is known).

    >>> base, factors, ratio = law_alphas(laws.linear(K_n=2.0, K_t=1.0), None)
    >>> base.name, factors, ratio
    ('linear K_n = 2 + K_t = 2', [0.5], 1.0)
    """
    if law is None:
        law = laws.linear()
    linear = isinstance(law, laws.ContactLaw) and isinstance(law.normal, laws.Linear)
    if linear:
        K_n = float(law.normal.K_n)
        own = getattr(law.tangential, "K_t", 0.0) / K_n
        factors = [float(a) for a in check_alphas([own] if alphas is None else alphas)]
        return laws.linear(K_n=K_n, K_t=K_n), factors, 1.0
    if alphas is not None:
        raise ValueError(f"alphas = {alphas!r}: alphas (K_t / K_n) are given for the linear law only; the law "
                         f"{law.name!r} sets each contact's own tangential stiffness")
    return law, [0.0 if law.frictionless else 1.0], None


def _modes(mech):
    if not mech.probed:
        return {"searched": False, "count": None, "rotations_only": None, "spheres_involved": None,
                "summary": mech.summary(), "trivial": None}
    count = int(mech.count)
    involved, rotations_only = set(), 0
    for m in range(count):
        parts = mech.spheres(m)
        involved.update(parts)
        rotations_only += all(kinds == ["rotation"] for kinds in parts.values())
    return {"searched": True, "count": count, "rotations_only": rotations_only, "spheres_involved": len(involved),
            "summary": mech.summary(), "trivial": mech.trivial or None}


def _solver(d):
    return {"name": d.solver, "iterations": d.iterations, "krylov_dimension": d.krylov_dimension,
            "residual": d.residual, "allowed": d.allowed}


def _xi(values):
    return {eq: (None if v is None else float(v)) for eq, v in values.items()}


def _periodic_rows(cell, factors, ratio, K_n, note):
    tensors = cell.tensors(factors)
    rows = []
    for factor, C in zip(factors, tensors):
        alpha = ratio * factor
        eigen = np.linalg.eigvalsh(report.to_mandel((C + C.T) / 2)).tolist()
        kappa, G, nu = report.isotropic_projection(C)
        row = Row(cell.rotation, alpha, factor, K_t=None if K_n is None else alpha * K_n,
                  stiffness_voigt=C.tolist(), eigenvalues=eigen, stable=bool(eigen[0] > 0),
                  stress_asymmetry=cell.asymmetry[float(factor)], isotropic={"kappa": kappa, "G": G, "nu": nu},
                  kappa_affine=cell.kappa_affine, kappa_over_kappa_affine=kappa / cell.kappa_affine)
        try:
            row.anisotropy = {"universal_index": report.universal_anisotropy(C),
                              "distance_from_isotropic": report.isotropy_distance(C)}
        except ValueError as error:
            row.anisotropy = {"universal_index": None, "distance_from_isotropic": report.isotropy_distance(C),
                              "why_no_index": str(error)}
        if alpha > 0:
            row.xi_from_nu = _xi(report.xi_for_nu(nu, alpha))
            row.xi_from_G = _xi(report.xi_for_shear(max(G, 0.0), cell.kappa_affine, alpha))
        row.zero_energy_modes = _modes(cell.mechanisms(factor))
        row.solver = _solver(cell.diagnostics[float(factor)])
        rows.append(row)
    return rows


def _walls_rows(walls, factors, ratio, K_n, note):
    rows = []
    for factor in factors:
        alpha = ratio * factor
        solutions = walls.solutions(factor)
        F = np.array([s.wall_forces() for s in solutions])
        ratios = lateral_ratios(F)
        nu = float(ratios.mean())
        row = Row(walls.rotation, alpha, factor, K_t=None if K_n is None else alpha * K_n,
                  uniaxial={axis: {"wall_forces": F[k].tolist(), "nu_lateral": ratios[k].tolist(),
                                   "nu": float(ratios[k].mean())} for k, axis in enumerate("xyz")}, nu_mean=nu)
        if alpha > 0:
            row.xi_from_nu = _xi(report.xi_for_nu(nu, alpha))
        row.zero_energy_modes = _modes(walls.mechanisms(factor))
        row.solver = _solver(solutions[0].diagnostics)
        rows.append(row)
        note(f"rotation {walls.rotation}, alpha = {alpha:g}: solved")
    return rows


def moduli_of(packing, *, law=None, alphas=None, rotation="free", prestress=False, solver="auto", ranks=2,
              note=None, fields=None, units=None):
    """The command's results (``results.Moduli``) for a packing (``spheres.Packing``, e.g. from ``read_packing``).

    ``law``: a ``laws`` law (None: the book's linear law, K_n = 1);
    ``alphas``: K_t / K_n values for the linear law; ``rotation``: "free",
    "prohibited" or "both" (then also ``xi_rotation``); ``prestress``: the
    elastic constants with the geometric stiffness of the law's forces;
    ``fields``: a path to write the per-sphere fields to (``fields.write_fields``);
    ``units``: the units' names (default: generic).

    >>> from derivations import laws, lattice
    >>> m = moduli_of(lattice.unit_cell("bcc"), law=laws.linear(K_n=2.0), alphas=[0.5])
    >>> m.results[0].K_t, round(m.results[0].isotropic["kappa"], 12), m.state["coordination"]
    (1.0, 0.57735026919, 8.0)
    """
    from .fields import write_fields

    note = note or (lambda message: None)
    validate.choice(rotation, "rotation", ("free", "prohibited", "both"))
    base, factors, ratio = law_alphas(law, alphas)
    K_n = float(base.normal.K_n) if ratio is not None else None
    rotations = ("free", "prohibited") if rotation == "both" else (rotation,)
    lean = (packing.periodic and not prestress and fields is None and solver in ("auto", "multigrid")
            and len(packing) >= tensor.BULK_FROM_SPHERES)
    rows, solvers = [], {}
    try:
        for rot in rotations:
            if lean:
                problems = tensor.BulkCell(packing, rotation=rot, law=base)
            else:
                problems = (PeriodicCell if packing.periodic else BetweenWalls)(
                    packing, rotation=rot, solver=solver, law=base, prestress=prestress, ranks=ranks)
            solvers[rot] = problems
            if ratio is None:
                ratio = laws.tangential_ratio(problems.network) if factors[0] else 0.0
            guess = problems.solver.estimate
            note(f"rotation {rot}: {len(problems.network.packing)} spheres, {len(problems.network)} contacts, "
                 f"{problems.free_dofs} free dofs ({problems.solver.kind} solver{', lean' if lean else ''}; "
                 f"estimated {guess.bytes / 1e9:.2g} GB, {guess.seconds:.2g} s per alpha)")
            rows += (_periodic_rows if packing.periodic else _walls_rows)(problems, factors, ratio, K_n, note)
        first = solvers[rotations[0]]
        state = packing_state(first)
        sizes = {"spheres": len(packing), "rattlers_removed": int(len(first.pruned.removed)),
                 "spheres_solved": len(first.network.packing), "contacts": len(first.network),
                 "free_dofs": first.free_dofs}
        if packing.periodic:
            sizes["held"] = "the three rigid translations of the cell (sphere 0's translation)"
        else:
            masks = first.network.packing.walls.masks
            sizes["wall_spheres"] = {f"{axis} {side}": int(masks[:, k, s].sum())
                                     for k, axis in enumerate("xyz") for s, side in enumerate(("low", "high"))}
        name = f"linear K_n = {K_n:g}, K_t = alpha K_n" if K_n is not None else base.name
        out = Moduli(file=packing.source or packing.name or None, periodic=packing.periodic,
                     law={"name": name, "tangential_over_normal": ratio},
                     tensor=("elastic constants (1/V) d2U/de2 with the pre-stress of the contact forces" if prestress
                             else "the contact springs at the file's geometry, without the pre-stress"),
                     prestress=bool(prestress), units=units or {"stiffness": "force/length", "length": "length",
                                                                "stress": "force/area"},
                     state=state.as_dict(), sizes=sizes, solver=first.solver.kind, results=rows)
        if rotation == "both" and factors[0] > 0:
            out.xi_rotation = _xi_rotation(rows, solvers, packing.periodic, note)
        if fields is not None:
            out.fields_file = str(write_fields(fields, first, factors[0]))
        return out
    finally:
        for s in solvers.values():
            s.free_memory()


def _xi_rotation(rows, solvers, periodic, note):
    """Per alpha > 0: alpha* / alpha with the prohibited packing's nu (and G, periodic) at alpha* = the free one's."""
    prohibited = solvers["prohibited"]
    memo = {}  # one solve of the prohibited packing per factor, shared by the nu and G searches and by every alpha

    def solved(a):
        if a not in memo:
            if periodic:
                memo[a] = report.isotropic_projection(prohibited.tensor(a))
            else:
                F = np.array([s.wall_forces() for s in prohibited.solutions(a)])
                memo[a] = (None, None, float(lateral_ratios(F).mean()))
        return memo[a]

    def stable_from(factor):
        """The smallest factor of 0, factor / 1000, / 100, / 10 and factor at which the prohibited packing is stable
        (with the pre-stress, a hypostatic packing is unstable at small K_t); None if none is."""
        for a in (0.0, factor / 1000, factor / 100, factor / 10, factor):
            try:
                solved(a)
                return a
            except UnstableError:
                pass
        return None

    out = []
    for row in rows:
        if row.rotation != "free" or row.tangential_factor <= 0:
            continue
        factor = row.tangential_factor
        high = max(4.0, 4 * max(r.tangential_factor for r in rows))
        low = stable_from(factor)
        entry = {"alpha": row.alpha}
        if low is None or low > 0:
            entry["unstable_below"] = (factor if low is None else low) * row.alpha / factor
        if low is None:
            entry.update(from_nu=None, **({"from_G": None} if periodic else {}))
            out.append(entry)
            note(f"xi_rotation at alpha = {row.alpha:g}: the rotation-prohibited packing is unstable up to alpha")
            continue

        def search(curve, target):  # freeing the rotations softens: alpha* is usually below alpha, so look there first
            star = report.equivalent_alpha(curve, target, low=low, high=factor, tol=1e-10) if low < factor else None
            return star if star is not None else report.equivalent_alpha(curve, target, low=low, high=high, tol=1e-10)
        nu = row.isotropic["nu"] if periodic else row.nu_mean
        star = search(lambda a: solved(a)[2], nu)
        entry["from_nu"] = None if star is None else star / factor
        if periodic:
            star_G = search(lambda a: solved(a)[1], row.isotropic["G"])
            entry["from_G"] = None if star_G is None else star_G / factor
        out.append(entry)
        note(f"xi_rotation at alpha = {row.alpha:g} found")
    return out
