"""Loading a random specimen: Part I's Eq. (44) test along x, y and z, solved at every alpha (Section 4).

Each specimen (``packing``: a configuration at a radius growth g, rattlers
removed) is loaded in uniaxial strain three times, along x, y and z: the high
wall of that axis moves inward by 1 (a box; the other five walls stay fixed)
or the mean strain of that axis is -1 (periodic). This is Part I's Eq. (44)
test: nu = d sigma_lateral / (d sigma_lateral + d sigma_axial), one value for
each of the two lateral directions (the paper's nu_1 and nu_2), so six values
per alpha. The walls are the cube's faces, of equal area, so forces stand for
stresses.

The response is the linear, quasi-static one of the sparse solver
(``solve.Problem``; the DEM in its small-strain limit): every contact of the
specimen is a pair of springs K_n, K_t = alpha K_n, its normal along the
centre line and the contact point R from each centre (LAMMPS's lever arm, also
for overlapping spheres). The wall forces are ``response.wall_forces`` of each
solution (``Solution.wall_forces``).

A *measurement* (``row``) is what ``measurements.measure`` stores of a
specimen: its ``alphas`` and, per rotation condition, the wall forces of the
three loads at each alpha (``forces_free``, ``forces_prohibited``).
"""
import numpy as np

from . import arrays, boundary, packing, solve, stiffness, validate
from . import contacts as _contacts

__all__ = ["ALPHAS", "NO_STRESS", "lateral_poisson_ratios", "lateral_ratios", "measured_ratios", "measured_ratios_at",
           "solve_all", "specimen_of", "stressed", "sweep_wall_forces", "uniaxial_problems"]

#: The alphas = K_t / K_n of every sweep: 0 to 2 in steps of 0.1 (as the arrays of Section 2).
ALPHAS = arrays.ALPHAS
#: Wall forces below this fraction of the sweep's largest are round-off: the network carries no stress there.
NO_STRESS = 1e-8


def specimen_of(name, g):
    """The mechanical network of configuration ``name`` at radius growth g, a packing (``packing.specimen_packing``).

    >>> len(specimen_of("box-3430-s1", 0.02))  # 3430 spheres less 27 rattlers
    3403
    """
    return packing.specimen_packing(packing.specimen(name, g))


def uniaxial_problems(specimen, *, rotation="free"):
    """Uniaxial strain along x, y and z of one specimen (a packing): three ``solve.Problem`` sharing one factorisation.

    >>> problems = uniaxial_problems(specimen_of("box-3430-s1", 0.02))
    >>> len(problems), problems[2].assembly is problems[0].assembly
    (3, True)
    """
    boundary.check_rotation(rotation)
    asm = stiffness.assemble(_contacts.network(specimen))
    if specimen.periodic:
        problems = [solve.periodic_problem(specimen, axis=k, rotation=rotation, assembly=asm) for k in range(3)]
    else:
        problems = [solve.uniaxial_problem(specimen, axis=k, rotation=rotation, assembly=asm) for k in range(3)]
    return solve.share_regimes(problems)


def solve_all(problems, *, alphas=ALPHAS):
    """The solutions of each problem at each alpha, [problem][alpha], and the reason alpha = 0 failed (or None).

    alpha > 0 in one Krylov sweep. At alpha = 0 (frictionless) a jammed
    specimen's network is hypostatic (fewer contacts than free translations):
    the walls move it without stressing it, and the solver either returns wall
    forces at round-off level (``stressed`` marks those) or its
    zero-energy-mode check trips on that round-off; then the error is returned
    as the reason and the alpha = 0 solutions are None, never a NaN.

    >>> z_load = uniaxial_problems(specimen_of("box-3430-s1", 0.02))[2:]
    >>> solutions, failed = solve_all(z_load, alphas=[1.0])
    >>> [round(f, 3) for f in solutions[0][0].wall_forces()], failed
    ([-1.159, -1.145, -16.277], None)
    """
    problems = solve.share_regimes(problems)
    if not problems:
        raise ValueError("solve_all needs at least one problem (loading.uniaxial_problems)")
    if isinstance(alphas, (str, bytes)) or not hasattr(alphas, "__iter__"):
        raise ValueError(f"alphas = {alphas!r}: give a sequence of alphas, e.g. [0.5, 1.0]")
    alphas = [stiffness.check_alpha(a) for a in alphas]
    if not alphas:
        raise ValueError("alphas is empty: give at least one alpha = K_t/K_n >= 0")
    positive = [a for a in alphas if a > 0]
    failed = None
    try:
        swept = solve.krylov_sweep(problems, positive) if positive else [[] for _ in problems]
        out = []
        for p, solutions in zip(problems, swept):
            by_alpha = dict(zip(positive, solutions))
            row = []
            for a in alphas:
                if a > 0:
                    row.append(by_alpha[a])
                    continue
                try:
                    row.append(p.solve(a))
                except ValueError as error:
                    if "zero-energy mode" not in str(error):
                        raise
                    failed = f"alpha = 0: {error}"
                    row.append(None)
            out.append(row)
        return out, failed
    finally:
        for p in problems:
            p.free_memory()


def sweep_wall_forces(solutions):
    """The wall forces (or periodic stresses) of ``solve_all``'s solutions as nested lists, None where none exists.

    >>> from types import SimpleNamespace
    >>> solution = SimpleNamespace(wall_forces=lambda: (-1.0, -1.0, -9.0))
    >>> sweep_wall_forces([[None, solution]])
    [[None, [-1.0, -1.0, -9.0]]]
    """
    rows = [row for row in solutions] if not isinstance(solutions, (str, bytes)) else None
    if rows is None or not all(isinstance(row, (list, tuple)) and all(s is None or hasattr(s, "wall_forces") for s in row)
                               for row in rows):
        raise ValueError("solutions: expected solve_all's rows of solutions (or None), one row per load")
    return [[None if s is None else list(s.wall_forces()) for s in row] for row in rows]


def lateral_ratios(forces, *, axis):
    """(nu_1, nu_2) of one load along ``axis``: F_lat / (F_lat + F_axial) for the next two axes (Part I Eq. 44).

    ``forces``: (F11, F22, F33), floats or arrays over alpha.

    >>> lateral_ratios((-1.0, -3.0, -9.0), axis=2)
    (0.1, 0.25)
    """
    axis = boundary.check_axis(axis)
    if isinstance(forces, (str, bytes)) or not hasattr(forces, "__len__") or len(forces) != 3:
        raise ValueError(f"forces = {forces!r}: give the three wall forces (F11, F22, F33)")
    F = [validate.finite_array(f, f"F{k + 1}{k + 1}") for k, f in enumerate(forces)]
    F = [f.item() if f.ndim == 0 else f for f in F]
    out = []
    for lat in ((axis + 1) % 3, (axis + 2) % 3):
        total = np.asarray(F[lat] + F[axis])
        if not np.all(np.abs(total) > 0):
            raise ValueError(f"the lateral and axial wall forces F{lat + 1}{lat + 1} and F{axis + 1}{axis + 1} sum to zero: "
                             "their ratio is undefined (does the load stress the specimen?)")
        out.append(F[lat] / (F[lat] + F[axis]))
    return tuple(out)


def lateral_poisson_ratios(forces):
    """(3 loads, 2 lateral, n_alpha) ``lateral_ratios`` of each load, from ``sweep_wall_forces`` (no None).

    >>> F = [[[-9.0, -1.0, -3.0]], [[-3.0, -9.0, -1.0]], [[-1.0, -3.0, -9.0]]]
    >>> lateral_poisson_ratios(F)[:, :, 0]
    array([[0.1 , 0.25],
           [0.1 , 0.25],
           [0.1 , 0.25]])
    """
    try:
        F = np.asarray(forces, float)
    except (TypeError, ValueError):
        raise ValueError("forces: expected sweep_wall_forces' (3 loads, alphas, 3) wall forces, with no None") from None
    if F.ndim != 3 or F.shape[0] != 3 or F.shape[2] != 3:
        raise ValueError(f"forces has shape {F.shape}: (3 loads, alphas, 3 wall forces) is needed")
    out = np.empty((3, 2, F.shape[1]))
    for k in range(3):
        out[k] = lateral_ratios([F[k, :, m] for m in range(3)], axis=k)
    return out


def _row_forces(row, rotation):
    """A measurement row's wall forces and alphas, or a ValueError saying the row is not one."""
    key = f"forces_{boundary.check_rotation(rotation)}"
    if not isinstance(row, dict) or key not in row or "alphas" not in row:
        raise ValueError(f"row: expected a stored measurement (measurements.cached) with 'alphas' and {key!r}")
    return row[key]


def stressed(row, *, rotation="free"):
    """Per alpha: did every load find an equilibrium that stresses the specimen?

    False at alpha = 0 of a hypostatic frictionless network: no solution, or
    wall forces below ``NO_STRESS`` of the largest of the sweep.

    >>> loads = [[[1e-12, 0.0, 0.0], [-1.0, -1.0, -9.0]]] * 3
    >>> stressed({"alphas": [0.0, 1.0], "forces_free": loads})
    array([False,  True])
    """
    forces = _row_forces(row, rotation)
    scale = max(abs(f) for load in forces for at in load if at is not None for f in at)
    return np.array([all(forces[k][m] is not None and max(abs(f) for f in forces[k][m]) > NO_STRESS * scale
                         for k in range(3)) for m in range(len(row["alphas"]))])


def measured_ratios(row, *, rotation="free"):
    """(alphas, nu) with nu of shape (6, n_alpha): the six lateral ratios of a measurement, nu_1 and nu_2 of each load.

    The alphas at which the specimen carries no stress (``stressed``) are left out.

    >>> from derivations import measurements
    >>> alphas, nu = measured_ratios(measurements.cached("box-3430-s1", 0.0))
    >>> float(alphas[0]), nu.shape  # alpha = 0 left out: the jammed network carries no stress there
    (0.1, (6, 20))
    """
    _row_forces(row, rotation)
    a = np.array(row["alphas"])
    use = stressed(row, rotation=rotation)
    forces = row[f"forces_{rotation}"]
    F = np.array([[forces[k][m] for m in np.where(use)[0]] for k in range(3)], float)
    return a[use], lateral_poisson_ratios(F).reshape(6, -1)


def measured_ratios_at(row, alpha, *, rotation="free"):
    """The six lateral ratios of a measurement at one of its alphas (``measured_ratios``).

    >>> from derivations import measurements
    >>> measured_ratios_at(measurements.cached("box-3430-s1", 0.02), 1.0).round(2)
    array([0.07, 0.07, 0.07, 0.07, 0.07, 0.07])
    """
    a, nu = measured_ratios(row, rotation=rotation)
    return nu[:, list(np.round(a, 10)).index(alpha)]
