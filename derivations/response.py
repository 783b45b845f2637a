"""The response stage: what a solution answers, for exact and sparse solutions alike.

Wall forces, Poisson's ratio, the internal parameters xi (exact) and zeta
(numerical, Eqs. (4)* and (6)*), the boundary's work, rotations. A solution
of either solver (``solve.ExactSolution``, ``solve.SparseSolution``) carries
its ``boundary``, which says where the walls are; the exact solution's
values are sympy expressions in K_n, K_t, the sparse one's floats at K_n = 1.

>>> from derivations import cells, response
>>> from derivations.symbols import K_n, K_t
>>> response.poisson_ratio(cells.uniaxial("fcc", rotation="prohibited"))
(K_n - K_t)/(3*K_n + K_t)
"""
import numpy as np

from . import validate

__all__ = ["Solution", "wall_sum", "boundary_work", "fit_zeta", "nu_eq4star", "poisson_ratio", "rotating_spheres", "tangential_displacements",
           "wall_forces", "xi", "zeta_eq4star"]

#: c of Eqs. (4)* and (6)*: nu = (1 - zeta alpha) / (c + zeta alpha).
_EQ4STAR_C = {"fcc": 3.0, "bcc": 2.0}


class Solution:
    """What both kinds of solution answer, as methods (``solve.ExactSolution``, ``solve.SparseSolution``).

    A subclass has ``boundary``, ``network``, ``q`` and ``reactions``.

    >>> from derivations import cells
    >>> cells.uniaxial("sc").poisson_ratio()
    0
    """

    def wall_forces(self):
        """(F11, F22, F33): ``response.wall_forces`` of this solution."""
        return wall_forces(self)

    def poisson_ratio(self):
        """nu under lateral confinement: ``response.poisson_ratio`` of this solution."""
        return poisson_ratio(self)


def wall_sum(values, boundary):
    """The one wall-force sum: per axis k, ``values`` (one per dof) summed over the wall spheres' dof k, times ``wall_force_scale``.

    ``values``: a dict {dof: value} (exact) or an array of 6N floats.
    ``boundary``: its ``wall_mask`` (N, 3) names the spheres on the wall of
    each axis and ``wall_force_scale`` scales to the whole wall (-4 for an octant).

    >>> from derivations import boundary, lattice
    >>> b = boundary.walls(lattice.cell("sc"), [-1, 0, 0])
    >>> wall_sum(np.ones(48), b)
    (4.0, 4.0, 4.0)
    """
    if not hasattr(boundary, "wall_mask") or boundary.wall_mask is None:
        raise ValueError(f"boundary: expected a boundary.Boundary with walls (boundary.walls, octant), got {boundary!r}"[:200])
    if isinstance(values, dict):
        import sympy

        return tuple(sympy.factor(boundary.wall_force_scale * sum((values[6 * int(s) + k] for s in np.where(boundary.wall_mask[:, k])[0]),
                                                        sympy.Integer(0)))
                     for k in range(3))
    r = validate.finite_array(values, "values")
    if r.shape != (6 * boundary.n_spheres,):
        raise ValueError(f"values has shape {r.shape}: one value per dof of the boundary's spheres, ({6 * boundary.n_spheres},)")
    r = r.reshape(-1, 6)
    return tuple(boundary.wall_force_scale * float(r[boundary.wall_mask[:, k], k].sum()) for k in range(3))


def wall_forces(solution):
    """(F11, F22, F33): the normal force the wall on each high face exerts on the spheres touching it.

    ``wall_sum`` of the solution's reactions over its boundary's walls; for a
    periodic cell, the mean stresses sigma_kk instead. Exact solutions give
    factored sympy expressions, sparse ones floats.

    >>> from derivations import cells
    >>> from derivations.symbols import K_n, K_t, delta11
    >>> wall_forces(cells.uniaxial("sc"))
    (-4*K_n*delta11, 0, 0)
    """
    _check_solution(solution)
    if solution.boundary.strain is not None:
        sigma = solution.stress()
        return tuple(float(sigma[k, k]) for k in range(3))
    return wall_sum(solution.reactions, solution.boundary)


def poisson_ratio(forces, *, axis=None):
    """nu = d sigma_lateral / (d sigma_lateral + d sigma_axial) under lateral confinement (Part I Eq. 44).

    ``forces``: a solution (its wall forces and strain axis are used) or the
    three wall forces (F11, F22, F33), with ``axis`` the strain axis (0 if not given).

    >>> poisson_ratio((-3.0, -1.0, -1.0))
    0.25
    """
    if hasattr(forces, "boundary"):
        if axis is None and forces.boundary.axis is None:
            raise ValueError(f"the boundary ({forces.boundary.description}) has no single strain axis: "
                             "Poisson's ratio under lateral confinement needs one moved wall (give axis=)")
        axis = forces.boundary.axis if axis is None else axis
        forces = wall_forces(forces)
    axis = 0 if axis is None else _check_axis(axis)
    if isinstance(forces, (str, bytes)) or not hasattr(forces, "__len__") or len(forces) != 3:
        raise ValueError(f"forces = {forces!r}: give a solution or the three wall forces (F11, F22, F33)")
    symbolic = any(validate.is_symbolic(f) and not f.is_number for f in forces)
    if not symbolic:
        forces = [validate.real(f, f"F{k + 1}{k + 1}") for k, f in enumerate(forces)]
    axial, lateral = forces[axis], forces[(axis + 1) % 3]
    if symbolic:
        import sympy

        if sympy.simplify(axial + lateral) == 0:
            raise ValueError(f"the axial and lateral wall forces {axial} and {lateral} sum to zero: nu is undefined")
        return sympy.factor(sympy.cancel(lateral / (axial + lateral)))
    if not abs(axial + lateral) > 0:
        raise ValueError(f"the axial and lateral wall forces ({axial!r}, {lateral!r}) sum to zero: nu = lateral / "
                         "(axial + lateral) is undefined (did the load move a wall? is the strain axis right?)")
    return lateral / (axial + lateral)


def _check_solution(solution):
    if not isinstance(solution, Solution):
        raise ValueError(f"expected a solution (solve.solve_exact, Problem.solve), got {type(solution).__name__}")


def _check_axis(axis):
    if isinstance(axis, bool) or not isinstance(axis, (int, np.integer)) or not 0 <= axis <= 2:
        raise ValueError(f"axis = {axis!r}: the strain axis is 0, 1 or 2")
    return int(axis)


def xi(with_rotation, reference):
    """The internal parameter of Section 2: X(K_n, xi K_t) of the reference equals X with rotation, so xi = ratio of K_t terms.

    Both expressions must be linear in K_n and K_t with the same K_n term;
    otherwise no single xi describes the change, and a ValueError says so.

    >>> from derivations.symbols import K_n, K_t
    >>> xi(3 * K_n + 2 * K_t, 3 * K_n + 3 * K_t)
    2/3
    """
    import sympy

    from .symbols import K_n, K_t

    a, b = sympy.expand(with_rotation), sympy.expand(reference)
    for expr in (a, b):
        if sympy.expand(expr - K_n * expr.coeff(K_n) - K_t * expr.coeff(K_t)) != 0:
            raise ValueError(f"{expr} is not linear in K_n and K_t: no single xi describes it")
    if sympy.simplify(a.coeff(K_n) - b.coeff(K_n)) != 0:
        raise ValueError(f"the K_n terms differ ({a.coeff(K_n)} vs {b.coeff(K_n)}): the change is not K_t -> xi K_t")
    if b.coeff(K_t) == 0:
        raise ValueError(f"the reference {reference} has no K_t term: xi is undefined")
    return sympy.nsimplify(sympy.simplify(a.coeff(K_t) / b.coeff(K_t)))


def _c(kind):
    if kind not in _EQ4STAR_C:
        raise ValueError(f"kind = {kind!r}: Eqs. (4)* and (6)* are for 'fcc' and 'bcc'")
    return _EQ4STAR_C[kind]


def nu_eq4star(alpha, zeta, kind):
    """Eqs. (4)* and (6)*: nu = (1 - zeta alpha) / (3 + zeta alpha) FCC, (1 - zeta alpha) / (2 + zeta alpha) BCC.

    >>> float(nu_eq4star(0.5, 1.0, "bcc"))
    0.2
    """
    c = _c(kind)
    zeta = validate.real(zeta, "zeta", low=0)
    alpha = validate.finite_array(alpha, "alpha")
    if not np.all(alpha >= 0):
        raise ValueError(f"alpha = {float(alpha.min())!r}: alpha = K_t/K_n must be >= 0")
    a = zeta * alpha
    return (1 - a) / (c + a)


def zeta_eq4star(nu, alpha, kind):
    """Pointwise zeta from Eqs. (4)* / (6)*: the zeta at which ``nu_eq4star`` gives nu at this alpha.

    >>> float(zeta_eq4star(0.2, 0.5, "bcc"))
    1.0
    """
    c = _c(kind)
    nu, alpha = validate.finite_array(nu, "nu"), validate.finite_array(alpha, "alpha")
    if not np.all(alpha > 0):
        raise ValueError(f"alpha = {float(alpha.min())!r}: zeta = (1 - c nu) / (alpha (1 + nu)) needs alpha > 0")
    if not np.all(nu > -1):
        raise ValueError(f"nu = {float(nu.min())!r}: zeta needs nu > -1")
    return (1 - c * nu) / (alpha * (1 + nu))


def fit_zeta(nu, alpha, kind, *, method="linearised"):
    """Least-squares zeta of Eq. (4)*/(6)* over the given points, by one of two fits.

    ``method="linearised"`` (the one the book's verdicts use): least squares of
    the linear form 1 - c nu = zeta alpha (1 + nu), in closed form.
    ``method="nu"``: least squares of nu itself, min over zeta of
    sum (nu - nu_eq4star(alpha, zeta))^2 (a bounded scalar minimisation).
    They weigh the points differently and so differ when the curve does not fit
    exactly. At least one point with alpha > 0 is needed; all values finite.

    >>> round(fit_zeta([0.2, 0.0], [0.5, 1.0], "bcc"), 12)
    1.0
    >>> round(fit_zeta([0.2, 0.0], [0.5, 1.0], "bcc", method="nu"), 6)
    1.0
    """
    c = _c(kind)
    nu, alpha = np.asarray(nu, float), np.asarray(alpha, float)
    if nu.shape != alpha.shape or nu.ndim != 1 or nu.size == 0:
        raise ValueError(f"nu and alpha must be 1-D arrays of the same, non-zero length; got shapes {nu.shape} and {alpha.shape}")
    if not (np.all(np.isfinite(nu)) and np.all(np.isfinite(alpha))):
        raise ValueError("nu and alpha must be finite; got NaN or infinity in "
                         + ("nu" if not np.all(np.isfinite(nu)) else "alpha"))
    if not np.any(alpha > 0) or np.any(alpha < 0):
        raise ValueError(f"alpha must be >= 0 with at least one alpha > 0 (zeta is the slope in alpha); got {alpha.tolist()}")
    if method == "linearised":
        x, y = alpha * (1 + nu), 1 - c * nu
        return float(x @ y / (x @ x))
    if method == "nu":
        from scipy.optimize import minimize_scalar

        def misfit(z):
            a = z * alpha
            return float(np.sum((nu - (1 - a) / (c + a)) ** 2))

        found = minimize_scalar(misfit, bounds=(0.0, 10.0), method="bounded", options={"xatol": 1e-12})
        if not found.success:
            raise ValueError(f"the least-squares fit in nu did not converge: {found.message}")
        return float(found.x)
    raise ValueError(f"method = {method!r}: one of 'linearised', 'nu'")


def boundary_work(solution):
    """Work of the boundary, 1/2 sum_p q_p r_p (equals the stored energy at equilibrium), of either kind of solution.

    A sparse solution's is that of the whole (an octant's times its ``copies``).

    >>> from derivations import cells
    >>> boundary_work(cells.uniaxial("sc"))  # 1/2 (4 K_n delta11) delta11
    2*K_n*delta11**2
    """
    _check_solution(solution)
    if isinstance(solution.reactions, dict):
        import sympy

        return sympy.factor(sympy.Rational(1, 2) * sum(solution.q[d] * r for d, r in solution.reactions.items()))
    if solution.boundary.strain is not None:
        raise ValueError("a periodic cell's boundary does no work on its fluctuations: use the solution's energy()")
    return 0.5 * float(np.dot(solution.q, solution.reactions)) * solution.boundary.copies


def rotating_spheres(solution, *, tol=1e-10):
    """Indices of the spheres whose rotation is not zero (sparse: |R theta| above ``tol`` times the largest |q|).

    >>> from derivations import cells
    >>> rotating_spheres(cells.uniaxial("sc"))
    []
    """
    _check_solution(solution)
    tol = validate.real(tol, "tol", low=0, low_open=True, high=1, high_open=True)
    if not isinstance(solution.reactions, dict):
        size = np.linalg.norm(solution.rotations, axis=1)
        return [int(s) for s in np.where(size > tol * max(np.abs(solution.q).max(), 1e-300))[0]]
    import sympy

    return [s for s in range(solution.network.n_spheres) if any(sympy.simplify(x) != 0 for x in solution.rotation(s))]


def tangential_displacements(solution):
    """The tangential relative displacement of every active contact (exact: a list of 3-vectors; sparse: (m, 3)).

    >>> from derivations import cells
    >>> import sympy
    >>> all(v == sympy.zeros(3, 1) for v in tangential_displacements(cells.uniaxial("sc")))
    True
    """
    _check_solution(solution)
    if not isinstance(solution.reactions, dict):
        return solution.tangential_displacements()
    return [solution.tangential_displacement(c) for c in range(len(solution.network.contacts))]
