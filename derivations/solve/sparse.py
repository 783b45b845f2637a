"""The sparse solver: the equilibrium of any set of equal spheres at any alpha, with PARDISO (the DEM's small-strain limit).

A ``Problem`` takes an assembly (``stiffness.assemble``) and a boundary
(``derivations.boundary``). Each alpha = K_t / K_n costs one numerical
factorisation of MKL PARDISO (SPD, upper triangle) on a sparsity pattern
analysed once; for a sweep, one factorisation serves every alpha
(``krylov_sweep``). Zero-energy modes are found once per regime (alpha > 0,
alpha = 0; ``mechanisms.find_mechanisms``), reported, and removed: one dof
per mode is held at zero, the reduced system is nonsingular, and the solution
is projected orthogonal to the modes. A load with a component along a mode is
an error that names the mode's spheres.

``uniaxial_problem``, ``periodic_problem`` and ``octant_problem`` build the
paper's loads from the atoms in one call.

>>> from derivations import lattice, response
>>> problem = uniaxial_problem(lattice.cell("bcc"), axis="x", rotation="prohibited")
>>> round(float(response.poisson_ratio(problem.solve(0.5))), 12)  # Eq. (6): (1 - alpha) / (2 + alpha)
0.2
"""

import numpy as np

from .. import boundary as _boundary
from .. import contacts, response, stiffness
from ..stiffness import check_alpha
from .mechanisms import UnstableError, find_mechanisms
from .krylov import krylov_sweep
from .solution import Diagnostics, SparseSolution
from .pardiso import Factor, FactorisationError, one_blas_thread, upper

__all__ = ["Problem", "Regime", "octant_problem", "periodic_problem", "uniaxial_problem"]


def _alpha_list(alphas):
    if isinstance(alphas, (str, bytes)) or not hasattr(alphas, "__iter__"):
        raise ValueError(f"alphas = {alphas!r}: give a sequence of alphas, e.g. [0.5] (solve(alpha) solves one)")
    return list(alphas)


class Regime:
    """The reduced system of one regime (alpha > 0 or alpha = 0): kept dofs, pattern, mechanisms, factor.

    At alpha = 0 the rotations carry no stiffness and are dropped; one dof per
    zero-energy mode is held at zero; the pattern is analysed once.

    >>> from derivations import lattice
    >>> problem = uniaxial_problem(lattice.cell("bcc"))
    >>> problem.regime(1.0).mechanisms.count, problem.regime(0.0).mechanisms.trivial
    (11, '27 rotation dofs carry no stiffness at alpha = 0 (set to zero)')
    """

    def __init__(self, A, B, free, rotations_dropped, *, negative=False):
        self.free = np.asarray(free)
        self.rotations_dropped = rotations_dropped
        use = np.ones(len(free), bool)
        if rotations_dropped:
            use = self.free % 6 < 3
        self.active = np.where(use)[0]  # positions in free
        A_a = A[self.active][:, self.active]
        B_a = B[self.active][:, self.active]
        probe = A_a.copy()
        if not rotations_dropped:  # A and B share one pattern: add the data, keeping its explicit zeros
            probe.data = A_a.data + B_a.data
        trivial = f"{int((~use).sum())} rotation dofs carry no stiffness at alpha = 0 (set to zero)" if rotations_dropped else ""
        probe_factor = {}
        self.mechanisms = find_mechanisms(probe, self.free[self.active], trivial=trivial, keep=probe_factor,
                                          negative=negative)
        keep = np.ones(len(self.active), bool)
        keep[self.mechanisms.pivots] = False
        self.kept = np.where(keep)[0]  # positions in active
        idx = self.active[self.kept]
        # pattern of A + B restricted to the kept dofs, upper triangle, with the index of each entry in A's data
        P = A.copy()
        P.data = np.arange(1, P.nnz + 1, dtype=float)
        Pk = upper(P[idx][:, idx])
        self.source = Pk.data.astype(np.int64) - 1
        self.pattern = Pk
        self.A_data, self.B_data = A.data[self.source], B.data[self.source]
        self.A_kept, self.B_kept = A[idx][:, idx].tocsr(), B[idx][:, idx].tocsr()
        self.factor = None
        self.factorised_at = None  # the alpha of the current numerical factorisation
        self._adopt(probe_factor, alpha=0.0 if rotations_dropped else 1.0)

    def _adopt(self, probe_factor, alpha):
        """Keep the mechanism search's factorisation of K(alpha) (no mode found, so K is positive definite) when it
        sits on this regime's pattern: it is this regime's factorisation at that alpha, and its analysis (ordering,
        symbolic factorisation) serves every later numerical factorisation."""
        if not probe_factor:
            return
        factor = probe_factor["factor"]
        M = factor.pattern
        same = (M.shape == self.pattern.shape and np.array_equal(M.indptr, self.pattern.indptr)
                and np.array_equal(M.indices, self.pattern.indices))
        if not same:
            factor.free()
            return
        self.pattern.data = M.data.copy()  # the matrix PARDISO's refinement steps see is the one factorised
        factor.pattern = self.pattern
        self.factor, self.factorised_at = factor, alpha

    def factorise(self, alpha):
        """Numerical factorisation of K_n A + K_t B (K_n = 1, K_t = alpha) on the analysed pattern."""
        if self.factor is not None and self.factorised_at == alpha:
            return  # factorised at this alpha already
        data = self.A_data + alpha * self.B_data
        self.factorised_at = alpha
        if self.pattern.shape[0] == 0:
            self.pattern.data = data
            return
        try:
            if self.factor is None:
                self.pattern.data = data
                self.factor = Factor(self.pattern, allow_perturbed=False)
            else:
                self.factor.refactor(data)
        except FactorisationError as error:
            self.factor, self.factorised_at = None, None
            raise UnstableError(f"the stiffness at alpha = {alpha:g} is not positive definite once its zero-energy modes "
                                f"(found at alpha = {'0' if self.rotations_dropped else '1'}) are held: the equilibrium is "
                                f"unstable or the modes differ at this alpha ({error})") from None

    def solve(self, b):
        return self.solve_many(b.reshape(-1, 1)).ravel()

    def solve_many(self, b):
        """Solve with the current factorisation for the columns of b."""
        if self.pattern.shape[0] == 0:
            return np.zeros_like(b)
        return self.factor.solve(b)

    def free_memory(self):
        if self.factor is not None:
            self.factor.free()
            self.factor = None
            self.factorised_at = None


class Problem:
    """A network's sparse stiffness under a boundary: ``solve(alpha)`` for any alpha = K_t / K_n, K_n = 1.

    ``assembly``: a ``stiffness.Assembly``; ``boundary``: a ``boundary.Boundary``
    (walls, periodic strain or octant), which also says how its forces are
    read; ``forces``: external forces on the dofs (6N), e.g. a preload.
    Solutions are ``SparseSolution``; read them with ``derivations.response``.

    >>> from derivations import boundary, contacts, lattice, stiffness
    >>> atoms = lattice.cell("fcc")
    >>> problem = Problem(stiffness.assemble(contacts.network(atoms)), boundary.walls(atoms, [-1.0, 0.0, 0.0]))
    >>> [round(float(nu), 6) for nu in problem.sweep([0.0, 0.5, 1.0])]  # Eq. (4)*, zeta = 11/15
    [0.333333, 0.188119, 0.071429]
    """

    def __init__(self, assembly, boundary, *, forces=None):
        if not isinstance(assembly, stiffness.Assembly):
            raise ValueError(f"assembly: expected a stiffness.Assembly (stiffness.assemble(network)), got {type(assembly).__name__}")
        if not isinstance(boundary, _boundary.Boundary):
            raise ValueError(f"boundary: expected a boundary.Boundary (boundary.walls, periodic, ...), got {type(boundary).__name__}")
        if boundary.n_spheres != assembly.n_spheres:
            raise ValueError(f"boundary is for {boundary.n_spheres} spheres, the assembly has {assembly.n_spheres}")
        self.assembly = assembly
        self.boundary = boundary
        self.strain = boundary.strain
        prescribed = boundary.prescribed
        size = 6 * assembly.n_spheres
        self.prescribed_dofs = np.array(sorted(prescribed), dtype=np.int64)
        if len(self.prescribed_dofs) and not (self.prescribed_dofs[0] >= 0 and self.prescribed_dofs[-1] < size):
            raise ValueError(f"the boundary prescribes dofs {self.prescribed_dofs[0]} to {self.prescribed_dofs[-1]}; "
                             f"the assembly has dofs 0 to {size - 1}")
        try:
            self.q_prescribed = np.array([float(prescribed[d]) for d in self.prescribed_dofs])
        except TypeError:
            raise ValueError("the sparse solver needs numbers for the prescribed displacements, not symbols "
                             "(solve symbolic boundaries with solve.solve_exact)") from None
        if not np.all(np.isfinite(self.q_prescribed)):
            d = int(self.prescribed_dofs[np.argmax(~np.isfinite(self.q_prescribed))])
            raise ValueError(f"the boundary prescribes {prescribed[d]!r} on dof {d} (sphere {d // 6}): "
                             "prescribed displacements must be finite")
        is_free = np.ones(size, bool)
        is_free[self.prescribed_dofs] = False
        self.free = np.where(is_free)[0]
        A, B = assembly.A, assembly.B
        self.A_ff, self.B_ff = assembly.restricted(self.free)  # shared by the problems with these free dofs
        # loads on the free dofs, linear in (K_n, K_t): b = bA + alpha bB
        qp = np.zeros(size)
        qp[self.prescribed_dofs] = self.q_prescribed
        self.bA, self.bB = -(A @ qp)[self.free], -(B @ qp)[self.free]
        self.strain_loads = None  # (sA, sB) on every dof: the imposed mean strain's loads, computed once
        if self.strain is not None:
            sA, sB = self.strain_loads = self._strain_loads(self.strain)
            self.bA, self.bB = self.bA + sA[self.free], self.bB + sB[self.free]
        self.forces = np.zeros(size) if forces is None else np.asarray(forces, float)
        if self.forces.shape != (size,):
            raise ValueError(f"forces have shape {self.forces.shape}: one value per dof, ({size},)")
        if not np.all(np.isfinite(self.forces)):
            d = int(np.argmax(~np.isfinite(self.forces)))
            raise ValueError(f"forces[{d}] (sphere {d // 6}) = {float(self.forces[d])!r}: external forces must be finite")
        self._regimes = {}

    def _strain_loads(self, strain):
        """-sum_c B_c^T f_c(E l_c): the load of an imposed mean strain E on the fluctuations (periodic cell), per part
        of K = A + alpha B (the geometric stiffness, if any, acts in A on the centres' translations)."""
        asm = self.assembly
        n = asm.normals
        El = asm.contacts.branch @ np.asarray(strain, float).T
        Bop = stiffness.relative_displacement_operator(n, lever=asm.lever)
        net = asm.network
        zero = np.zeros(len(n))
        out = []
        for part, (kn, kt) in enumerate(((net.weights * net.k_n, zero), (zero, net.weights * net.k_t))):
            g = -np.einsum("mki,mk->mi", Bop, stiffness.contact_force(n, El, kn, kt))
            if part == 0 and asm.geometric is not None:  # -Bu^T f_g, Bu = (-I, 0, I, 0) on (u_i, R theta_i, u_j, ...)
                fg = stiffness.geometric_forces(n, El, asm.geometric)
                g[:, :3] += fg
                g[:, 6:9] -= fg
            out.append(np.bincount(asm.contact_dofs().ravel(), weights=g.ravel(), minlength=6 * asm.n_spheres))
        return out

    def regime(self, alpha):
        key = "alpha>0" if alpha > 0 else "alpha=0"
        if key not in self._regimes:
            self._regimes[key] = Regime(self.A_ff, self.B_ff, self.free, rotations_dropped=(alpha == 0),
                                        negative=self.assembly.geometric is not None)
        return self._regimes[key]

    def mechanisms(self, alpha=1.0):
        """The zero-energy modes for this alpha's regime (alpha > 0 or alpha = 0)."""
        return self.regime(check_alpha(alpha)).mechanisms

    @one_blas_thread
    def solve(self, alpha):
        """The equilibrium at alpha = K_t / K_n (K_n = 1)."""
        alpha = check_alpha(alpha)
        reg = self.regime(alpha)
        dropped = np.setdiff1d(np.arange(len(self.free)), reg.active)
        if len(dropped) and np.any(self.forces[self.free[dropped]]):
            raise ValueError("at alpha = 0 the rotations carry no stiffness, so a moment on a sphere (forces on a "
                             "rotation dof) has no equilibrium")
        b = (self.bA + alpha * self.bB + self.forces[self.free])[reg.active]
        mech = reg.mechanisms
        strict = self.strict_modes(mech)
        if strict.count:
            self.check_excitation(strict, b)
        reg.factorise(alpha)
        return self.solution_from(reg, alpha, reg.solve(b[reg.kept]), solver="direct")

    def solution_from(self, reg, alpha, x_kept, **diagnostics):
        """The whole dof vector from the kept dofs' solution: projected off the modes, checked, with reactions and
        ``diagnostics`` (``Diagnostics``'s fields but the residual)."""
        mech = reg.mechanisms
        x_active = np.zeros(len(reg.active))
        x_active[reg.kept] = x_kept
        exact = self.strict_modes(mech)
        if exact.count:
            x_active -= exact.basis @ (exact.basis.T @ x_active)
        x_free = np.zeros(len(self.free))
        x_free[reg.active] = x_active
        supports = np.setdiff1d(mech.pivots, exact.pivots)  # the pre-stress's held modes: their pivots are supports
        checked = np.delete(reg.active, supports) if len(supports) else reg.active
        return self.solution_with(alpha, x_free, mech, checked=checked, **diagnostics)

    def solution_with(self, alpha, x_free, mechanisms, *, checked=None, allowed=None, **diagnostics):
        """The solution whose free dofs are x_free: its equilibrium checked on the free dofs (``checked``: positions
        in ``free``, all by default) to ``allowed`` (default 1e-8 of the largest force), with the reactions and its
        ``Diagnostics`` (``diagnostics``: the solver and what it reports)."""
        q = np.zeros(6 * self.assembly.n_spheres)
        q[self.prescribed_dofs] = self.q_prescribed
        q[self.free] = x_free
        K_q = self.assembly.A @ q + alpha * (self.assembly.B @ q)
        if self.strain is not None:
            sA, sB = self.strain_loads
            K_q -= sA + alpha * sB
        residual = (K_q - self.forces)[self.free if checked is None else self.free[checked]]
        if allowed is None:
            allowed = 1e-8 * max(1.0, np.abs(K_q).max())
        worst = float(np.abs(residual).max()) if residual.size else 0.0
        if not worst <= allowed:  # NaN fails too
            raise RuntimeError(f"equilibrium not reached on the free dofs at alpha = {alpha:g}: residual {worst:.3g} "
                               f"(allowed {allowed:.3g})")
        reactions = np.zeros_like(q)
        reactions[self.prescribed_dofs] = K_q[self.prescribed_dofs] - self.forces[self.prescribed_dofs]
        info = Diagnostics(residual=worst, allowed=float(allowed), searched=mechanisms.probed, **diagnostics)
        return SparseSolution(self, alpha, q, reactions, mechanisms, info)

    def sweep(self, alphas, *, method="direct"):
        """nu(alpha) for each alpha: "direct" (one factorisation per alpha) or "krylov" (one factorisation in all)."""
        alphas = [check_alpha(a) for a in _alpha_list(alphas)]
        if not alphas:
            raise ValueError("alphas is empty: give at least one alpha = K_t/K_n >= 0")
        if method not in ("direct", "krylov"):
            raise ValueError(f"method = {method!r}: allowed are 'direct' and 'krylov'")
        try:
            if method == "direct":
                return np.array([response.poisson_ratio(self.solve(a)) for a in alphas])
            positive = [a for a in alphas if a > 0]
            solutions = dict(zip(positive, self.solve_krylov(positive))) if positive else {}
            return np.array([response.poisson_ratio(solutions[a] if a > 0 else self.solve(a)) for a in alphas])
        finally:
            self.free_memory()

    def solve_krylov(self, alphas, *, tol=1e-13, max_dim=1000):
        """Solutions at many alpha > 0 from one factorisation of K(alpha_0) (``krylov_sweep`` of this problem alone)."""
        return krylov_sweep([self], alphas, tol=tol, max_dim=max_dim)[0]

    def adopt_regimes(self, other):
        """Share ``other``'s regimes (mechanisms, factorisations): same assembly and free dofs, loads may differ."""
        if self.assembly is not other.assembly or not np.array_equal(self.free, other.free):
            raise ValueError("only problems on one assembly with the same free dofs can share a factorisation")
        if self._regimes is not other._regimes:
            self.free_memory()  # its own factorisations, if any, are replaced
            self._regimes = other._regimes
        self.A_ff, self.B_ff = other.A_ff, other.B_ff  # the same free blocks: one copy in memory, not one per load

    @property
    def prestressed(self):
        """True when the assembly has a geometric stiffness (a pre-stressed packing).

        The geometric stiffness turns some of the springs' zero-energy modes (a
        sphere held by two contacts turning about the axis through them, a
        sphere rolling on its neighbours) into modes of slightly negative or
        positive stiffness that the load's geometric part pushes: their
        response would be unbounded, or a buckling. The solver then holds one
        dof of each such mode fixed (its pivot: a support on one dof of the
        mode, whose reaction the load's push on the mode is) and neither
        projects the solution off the modes nor refuses a load along one; the
        modes are reported (``Mechanisms.negative``). The exact zero-energy
        modes (``Mechanisms.exact``: a spin, which the pre-stress does not
        touch) keep the strict check, with or without a geometric stiffness."""
        return self.assembly.geometric is not None

    def strict_modes(self, mech):
        """The modes a load must not excite: every mode, or for a pre-stressed assembly the exact ones
        (``Mechanisms.exact``; ``prestressed`` says why)."""
        return mech.exact() if self.prestressed else mech

    def check_excitation(self, mech, b):
        """ValueError naming the mode if the load b (on the active free dofs) has a component along a mechanism."""
        if not np.all(np.isfinite(b)):
            raise ValueError("the load on the free dofs is not finite")
        excitation = mech.basis.T @ b
        if not np.all(np.abs(excitation) <= 1e-9 * max(1.0, np.abs(b).max())):
            # the mode named is the one the load does most work on, among the local modes (each 1 on its own pivot,
            # 0 on the others'): a column of one basis is never described with another basis's column
            work = mech.local.T @ b
            m = int(np.argmax(np.abs(work)))
            raise ValueError(f"the load excites a zero-energy mode: {mech.describe(m, contacts=self.assembly.contacts)}")

    def free_memory(self):
        """Release PARDISO's factorisations (a new factorisation per alpha otherwise piles up)."""
        for reg in self._regimes.values():
            reg.free_memory()


def uniaxial_problem(packing, *, axis="x", rotation="free", element="lone", gaps=(), forces=None, assembly=None):
    """Uniaxial strain between frictionless walls (through the outer centres of a crystal), lateral walls fixed
    (Section 2.1).

    The high wall of ``axis`` moves by -1 (a compression delta11 = 1); forces
    come out in units of K_n delta11. ``rotation``: "free", "prohibited" or
    the indices of the spheres whose rotation is prohibited; ``assembly``:
    a ready ``stiffness.Assembly`` of this packing (``element`` and ``gaps``
    are then not used).

    >>> from derivations import lattice
    >>> round(uniaxial_problem(lattice.cell("bcc"), axis="y").solve(0.3).poisson_ratio(), 12)  # xi = 0: nu = 1/2
    0.5
    """
    axis = _boundary.check_axis(axis)
    if assembly is None:
        assembly = stiffness.assemble(contacts.network(packing, element=element, gaps=gaps))
    displacement = [0.0, 0.0, 0.0]
    displacement[axis] = -1.0
    return Problem(assembly, _boundary.walls(packing, displacement, rotation=rotation), forces=forces)


def periodic_problem(packing, *, axis="x", rotation="free", assembly=None):
    """A periodic cell (bulk material) under the mean uniaxial strain eps_axis = -1, others zero.

    >>> from derivations import lattice
    >>> round(periodic_problem(lattice.unit_cell("bcc")).solve(0.5).poisson_ratio(), 12)  # no rotation effect
    0.2
    """
    axis = _boundary.check_axis(axis)
    contacts.check_packing(packing)
    if not packing.periodic:
        raise ValueError("periodic_problem needs a periodic cell (a periodic packing), e.g. lattice.unit_cell")
    if assembly is None:
        assembly = stiffness.assemble(contacts.network(packing))
    E = np.zeros((3, 3))
    E[axis, axis] = -1.0
    return Problem(assembly, _boundary.periodic(packing, E, rotation=rotation))


def octant_problem(crystal, *, axis="x", rotation="free"):
    """Uniaxial strain of a cube array between walls, solved on one octant (``boundary.octant``).

    The boundary's ``part_of`` holds the octant's spheres as indices of the whole array.

    >>> from derivations import lattice
    >>> crystal = lattice.array("fcc", 2)
    >>> whole, part = uniaxial_problem(crystal).solve(0.5), octant_problem(crystal).solve(0.5)
    >>> abs(whole.poisson_ratio() - part.poisson_ratio()) < 1e-12, len(part.boundary.part_of)
    (True, 14)
    """
    part = _boundary.octant(crystal, axis=axis, rotation=rotation)
    return Problem(stiffness.assemble(part.network), part.boundary)
