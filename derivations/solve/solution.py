"""What the sparse solvers return: a ``SparseSolution`` (the equilibrium, and what it answers) with its ``Diagnostics``.

Every sparse solver (direct, Krylov sweep, multigrid, PETSc) builds its
solutions through ``Problem.solution_with``, which checks the equilibrium and
records how the solution was found; nothing is written onto the problem.

>>> from derivations import lattice
>>> from derivations.solve import uniaxial_problem
>>> s = uniaxial_problem(lattice.cell("bcc"), rotation="prohibited").solve(0.5)
>>> type(s).__name__, s.diagnostics.solver, round(s.poisson_ratio(), 12)
('SparseSolution', 'direct', 0.2)
"""
from dataclasses import dataclass

import numpy as np

from .. import response, stiffness
from .mechanisms import Mechanisms

__all__ = ["Diagnostics", "SparseSolution"]


# ---------------------------------------------------------------- the problem and its solution
@dataclass(frozen=True)
class Diagnostics:
    """How a solution was found: ``solver`` ("direct", "krylov", "multigrid", "petsc"), CG ``iterations`` (iterative
    solvers), the ``krylov_dimension`` of a sweep, the largest free-dof ``residual`` against the ``allowed`` one,
    MPI ``ranks`` and ``seconds`` (PETSc: setup and total), whether zero-energy modes were ``searched``.

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> d = uniaxial_problem(lattice.cell("fcc")).solve(1.0).diagnostics
    >>> d.solver, d.searched, d.residual <= d.allowed
    ('direct', True, True)
    """

    residual: float
    allowed: float
    solver: str = "direct"
    searched: bool = True
    iterations: int = None
    krylov_dimension: int = None
    ranks: int = None
    seconds: tuple = None


@dataclass
class SparseSolution(response.Solution):
    """The equilibrium at one alpha (K = A + alpha B: K_n = 1, K_t = alpha; lengths in the imposed displacement),
    with how it was found (``diagnostics``).

    >>> from derivations import lattice
    >>> from derivations.solve import uniaxial_problem
    >>> s = uniaxial_problem(lattice.cell("fcc"), rotation="prohibited").solve(1.0)
    >>> round(s.poisson_ratio(), 12) + 0.0, round(s.energy(), 12)  # Eq. (4) at alpha = 1: nu = 0
    (0.0, 3.0)
    """

    problem: object
    alpha: float
    q: np.ndarray  # 6N: u, R theta per sphere
    reactions: np.ndarray  # 6N: the boundary's force on each prescribed dof (0 on free dofs)
    mechanisms: Mechanisms
    diagnostics: Diagnostics = None

    @property
    def boundary(self):
        return self.problem.boundary

    @property
    def network(self):
        return self.problem.assembly.network

    @property
    def rotations(self):
        """(N, 3): R theta of every sphere."""
        return self.q.reshape(-1, 6)[:, 3:]

    @property
    def translations(self):
        return self.q.reshape(-1, 6)[:, :3]

    def relative_displacements(self):
        """(m, 3) Delta of every contact: j's contact point relative to i's (plus the imposed strain, periodic)."""
        asm = self.problem.assembly
        Bop = stiffness.relative_displacement_operator(asm.normals, lever=asm.lever)
        delta = np.einsum("mij,mj->mi", Bop, self.q[asm.contact_dofs()])
        if self.problem.strain is not None:
            delta = delta + asm.contacts.branch @ self.problem.strain.T
        return delta

    def relative_translations(self):
        """(m, 3) u_j - u_i of every contact's centres (plus the imposed strain's E l, periodic)."""
        asm = self.problem.assembly
        u = self.translations
        w = u[asm.contacts.j] - u[asm.contacts.i]
        if self.problem.strain is not None:
            w = w + asm.contacts.branch @ self.problem.strain.T
        return w

    def normal_displacements(self):
        """(m,) Delta . n: positive where a contact opens (tension), Section 2.1's gaps."""
        return np.einsum("mi,mi->m", self.relative_displacements(), self.problem.assembly.normals)

    def tangential_displacements(self):
        """(m, 3) the tangential part of Delta."""
        d, n = self.relative_displacements(), self.problem.assembly.normals
        return d - n * np.einsum("mi,mi->m", d, n)[:, None]

    def contact_forces(self):
        """(m, 3) force on sphere i of each contact (positive along n when stretched): w D Delta, and the geometric
        stiffness's part when the assembly has one (``stiffness.Assembly.contact_forces``)."""
        asm = self.problem.assembly
        geometric = self.relative_translations() if asm.geometric is not None else None
        return asm.contact_forces(self.relative_displacements(), geometric, self.alpha)

    def energy(self):
        """Stored energy 1/2 sum_c f_c . Delta_c (springs, and the geometric terms on the centres' translations)."""
        asm = self.problem.assembly
        springs = asm.contact_forces(self.relative_displacements(), None, self.alpha) if asm.geometric is not None \
            else self.contact_forces()
        e = 0.5 * float(np.einsum("mi,mi->", springs, self.relative_displacements()))
        if asm.geometric is not None:
            w = self.relative_translations()
            e += 0.5 * float(np.einsum("mi,mi->", stiffness.geometric_forces(asm.normals, w, asm.geometric), w))
        return e * self.problem.boundary.copies  # an octant holds 1/8 of the array's energy

    def stress(self):
        """Periodic cell: the mean stress sum_c l_c (x) f_c / V (tension positive): with a geometric stiffness, the
        derivative of the stored energy per volume (of the elastic constants C = (1/V) d^2U/de de), not the Cauchy
        stress increment."""
        asm = self.problem.assembly
        return np.einsum("mi,mj->ij", self.contact_forces(), asm.contacts.branch) / asm.packing.volume
