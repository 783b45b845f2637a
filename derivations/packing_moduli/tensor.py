"""The full 6 x 6 stiffness of a periodic packing: six affine strains, the fluctuations solved, the mean stress read.

The six unit strains of Voigt order xx, yy, zz, yz, xz, xy (engineering shear
strains, ``voigt.voigt_strain``) are imposed through the image
displacements of the contacts that cross the cell (``boundary.periodic``);
the fluctuations of every sphere (rotations free or prohibited; sphere 0
holds the rigid translation) solve one stiffness, factorised once per alpha
for all six loads (one factorisation for a whole sweep, ``solve.krylov_sweep``,
with the direct solver); the mean stress (the symmetric part of
(1/V) sum_c f_c (x) l_c, tension positive) of strain J is column J.

Which tensor this is. Without ``prestress``, the contact springs alone at the
file's geometry: C = (1/V) d^2 U / de de of the springs, the small-strain
limit of the DEM with the reference state's forces left out. With
``prestress``, the geometric stiffness of the law's normal forces is added
(``stiffness.geometric_blocks``), in the fluctuations and in the affine
part: C is then the second derivative of the stored energy per volume in the
linear strain, the elastic constants that jax-md's ``athermal_moduli``
returns. The slope of the Cauchy stress against the strain (what a DEM strain
probe measures) differs from it by terms of the order of the pressure. Near
jamming the geometric part does not become small against the springs': it
acts through the soft modes of the non-affine relaxation (chapter 12).

Units: those of the law's stiffness per length (the book's linear law per
unit K_n: multiply by K_n).

>>> from derivations import lattice
>>> t = stiffness_tensors(lattice.unit_cell("sc"), [0.5])
>>> (t.voigt[0] * 4).round(12).tolist()[0], round(float(t.voigt[0][3, 3] * 4), 12)  # C1 = K_n/(2R), C3 = K_t/(4R)
([2.0, 0.0, 0.0, 0.0, 0.0, 0.0], 0.5)
"""
from dataclasses import dataclass, field

import numpy as np

from .. import boundary, stiffness, voigt
from ..solve import Diagnostics, bulk_tensor, check_fits, estimate, krylov_sweep, sparse
from .problems import PackingNetwork, PackingProblems, check_alphas, regime_name

__all__ = ["BULK_FROM_SPHERES", "VOIGT_LABELS", "BulkCell", "PeriodicCell", "Tensors", "stiffness_tensors"]

#: From this many spheres a periodic multigrid run without pre-stress or fields takes the lean path (``BulkCell``):
#: K in 6 x 6 blocks, one hierarchy per alpha, a quarter of the memory of ``PeriodicCell`` (benchmarks/million.txt).
BULK_FROM_SPHERES = 20_000  # where "auto" takes multigrid anyway (solve.AUTO_MULTIGRID_DOFS free dofs)

#: The Voigt order of stresses and strains (engineering shear strains gamma = 2 eps).
VOIGT_LABELS = voigt.LABELS


@dataclass
class Tensors:
    """The 6 x 6 stiffness (Voigt) of a periodic packing at each alpha, and what was solved.

    ``voigt`` (n_alpha, 6, 6): column J is the mean stress (Voigt order) of
    the unit strain J; ``kappa_affine``: the bulk modulus of the affine
    strain of the springs, (1/9V) sum_c w k_n |l_c|^2 (Eq. 9's beta D^2 / 9
    for equal spheres, per unit K_n); ``mechanisms``: {regime:
    ``solve.Mechanisms``} of the kept network; ``asymmetry``: per alpha, the
    antisymmetric part of the raw stresses (``PeriodicCell.tensor``);
    ``diagnostics``: per alpha, the first load's ``solve.Diagnostics``.

    >>> from derivations import lattice
    >>> t = stiffness_tensors(lattice.unit_cell("bcc"), [1.0])
    >>> t.spheres, t.contacts, t.free_dofs, round(t.kappa_affine * 9 * t.volume / t.contacts, 12)  # |l|^2 = (2R)^2
    (2, 8, 9, 4.0)
    """

    alphas: np.ndarray
    voigt: np.ndarray
    rotation: str
    spheres: int
    removed: np.ndarray
    contacts: int
    free_dofs: int
    volume: float
    kappa_affine: float
    mechanisms: dict = field(default_factory=dict)
    asymmetry: np.ndarray = None
    solver: str = "direct"
    prestress: bool = False
    diagnostics: list = None


class PeriodicCell(PackingProblems):
    """A periodic packing ready to solve: rattlers pruned, assembled, six strain loads sharing one factorisation.

    ``tensor(alpha)`` is the 6 x 6 Voigt stiffness at one alpha; the analysis
    (pattern, zero-energy modes) is done once and serves every alpha. Call
    ``free_memory()`` when done (PARDISO holds the factors).

    >>> from derivations import lattice
    >>> cell = PeriodicCell(lattice.unit_cell("bcc"), rotation="free")
    >>> round(float(cell.tensor(1.0)[3, 3] * 4 / 3 ** 0.5), 12), cell.mechanisms(1.0).count  # C3 = sqrt3 K_t / (4 R)
    (1.0, 3)
    >>> cell.free_memory()
    """

    def __init__(self, packing, *, rotation="free", solver="direct", law=None, prestress=False, ranks=2):
        super().__init__(packing, periodic=True, rotation=rotation, solver=solver, law=law, prestress=prestress,
                         ranks=ranks)
        self.volume = self.network.packing.volume
        self.kappa_affine = _affine_bulk(self.network, self.volume)
        self.asymmetry = {}
        self.diagnostics = {}

    def loads(self):
        sub = self.network.packing
        problems = [sparse.Problem(self.assembly, boundary.periodic(sub, voigt.voigt_strain(J, exact=False),
                                                                    rotation=self.rotation)) for J in range(6)]
        for p in problems[1:]:
            p.adopt_regimes(problems[0])
        return problems

    def tensor(self, alpha):
        """The Voigt stiffness at alpha: column J is the mean stress of the unit strain J.

        The stress is the symmetric part of (1/V) sum_c f_c (x) l_c, the
        conjugate of the symmetric strain (so C is the Hessian of the stored
        energy, symmetric). Its antisymmetric part is recorded in
        ``asymmetry``: max |sigma - sigma^T| / max |sigma| over the six strains.
        It is the net moment the spheres carry: zero to round-off for touching
        spheres free to rotate; with overlaps the lever arms R_i + R_j exceed
        |l_c| by the overlap, and with rotation prohibited the held rotations
        carry moments (a random packing's about 1 %).
        """
        alpha = stiffness.check_alpha(alpha)
        return self._columns(self.solutions(alpha), alpha)

    def tensors(self, alphas):
        """The Voigt stiffness at each alpha: alpha = 0 directly, all alpha > 0 from one factorisation (Krylov sweep).

        With an iterative solver, one solve of the six loads per alpha.

        >>> from derivations import lattice
        >>> cell = PeriodicCell(lattice.unit_cell("fcc"))
        >>> bool(np.allclose(cell.tensors([0.5, 1.0])[0], cell.tensor(0.5), rtol=0, atol=1e-12))
        True
        >>> cell.free_memory()
        """
        alphas = check_alphas(alphas)
        out = np.zeros((len(alphas), 6, 6))
        positive = [float(a) for a in alphas if a > 0]
        solved = {}
        if len(positive) > 1 and self.solver.kind == "direct":
            sweeps = krylov_sweep(self.problems, positive)
            for m, alpha in enumerate(positive):
                solved[alpha] = self._columns([sweep[m] for sweep in sweeps], alpha)
        for a, alpha in enumerate(alphas):
            if float(alpha) not in solved:
                solved[float(alpha)] = self.tensor(alpha)
            out[a] = solved[float(alpha)]
        return out

    def _columns(self, solutions, alpha):
        C = np.zeros((6, 6))
        worst = 0.0
        for J, solution in enumerate(solutions):
            sigma = solution.stress()
            worst = max(worst, float(np.abs(sigma - sigma.T).max() / max(np.abs(sigma).max(), 1e-300)))
            sigma = (sigma + sigma.T) / 2
            C[:, J] = [sigma[p, q] for p, q in voigt.VOIGT]
        self.asymmetry[float(alpha)] = worst
        self.diagnostics[float(alpha)] = solutions[0].diagnostics
        return C


def _affine_bulk(net, volume):
    """kappa of the affine strain: (1/9V) sum_c w k_n |l_c|^2."""
    lengths2 = np.einsum("mi,mi->m", net.contacts.branch, net.contacts.branch)
    return float((net.weights * net.k_n * lengths2).sum() / (9 * volume))


class _Lean:
    """What a ``BulkCell`` says of its solver: its kind, and the memory estimate made before anything is built."""

    kind = "multigrid"

    def __init__(self, estimate):
        self.estimate = estimate


class BulkCell(PackingNetwork):
    """A large periodic packing solved lean: ``solve.bulk_tensor`` per alpha, no stiffness matrices kept.

    What ``PeriodicCell(solver="multigrid")`` gives (``tensor``, ``tensors``,
    ``asymmetry``, ``kappa_affine``, ``diagnostics``), in a fraction of its
    memory: K is assembled as 6 x 6 blocks once per alpha and dropped after,
    the loads and stresses are sums over the contacts. No pre-stress and no
    zero-energy-mode search; the memory is estimated before each solve and a
    solve that does not fit is refused (``solve.check_fits``).

    >>> from derivations import lattice
    >>> cell = BulkCell(lattice.unit_cell("sc"))
    >>> round(float(cell.tensor(0.5)[3, 3] * 4), 10), cell.mechanisms(0.5).probed  # C3 = K_t / (4R)
    (0.5, False)
    """

    def __init__(self, packing, *, rotation="free", law=None, budget=True):
        super().__init__(packing, periodic=True, rotation=rotation, law=law)
        self.kappa_affine = _affine_bulk(self.network, self.network.packing.volume)
        self.asymmetry, self.diagnostics, self.runs = {}, {}, {}
        n = len(self.network.packing)
        self.free_dofs = 6 * n - 3 - (3 * n if self.rotation == "prohibited" else 0)  # sphere 0's translation held
        self.budget = bool(budget)
        self.solver = _Lean(estimate(self.free_dofs, len(self.network), solver="multigrid"))
        if self.budget:
            check_fits(self.solver.estimate)  # refused before anything is assembled

    def tensor(self, alpha):
        """The Voigt stiffness at alpha (``solve.bulk_tensor``)."""
        alpha = float(stiffness.check_alpha(alpha))
        if alpha not in self.runs:
            run = bulk_tensor(self.network, alpha, rotation=self.rotation, budget=self.budget)
            self.runs[alpha] = run
            self.asymmetry[alpha] = run.asymmetry
            self.diagnostics[alpha] = Diagnostics(residual=run.residual, allowed=1e-10, solver="multigrid",
                                                  searched=False, iterations=run.iterations)
        return self.runs[alpha].voigt

    def tensors(self, alphas):
        """The Voigt stiffness at each alpha, one lean solve each."""
        return np.array([self.tensor(a) for a in check_alphas(alphas)])

    def mechanisms(self, alpha):
        """Not searched for (``probed`` False): a lean solve keeps no factorisation."""
        from ..solve.multigrid import not_searched

        return not_searched(np.arange(self.free_dofs))

    def free_memory(self):
        """Nothing is held between solves."""


def stiffness_tensors(packing, alphas, *, rotation="free", solver="direct", law=None, prestress=False):
    """The full stiffness tensor (Voigt, 6 x 6) of a periodic packing at each alpha (``PeriodicCell``).

    ``law`` None: the book's linear law per unit K_n, alpha = K_t / K_n; a
    ``laws`` law: its stiffness, alpha a factor on its tangential part.
    ``rotation``: "free" or "prohibited"; ``solver``: "direct", "multigrid",
    "petsc" or "auto"; ``prestress``: with the geometric stiffness of the
    law's contact forces (the elastic constants, ``tensor``'s docstring).

    >>> from derivations import lattice
    >>> C = stiffness_tensors(lattice.unit_cell("fcc"), [0.0]).voigt[0] * 2 ** 0.5  # Part I Eq. (1), R = 1
    >>> [round(float(C[0, 0]), 12), round(float(C[0, 1]), 12), round(float(C[3, 3]), 12)]  # C1 = 1, C2 = C3 = 1/2
    [1.0, 0.5, 0.5]
    """
    alphas = check_alphas(alphas)
    cell = PeriodicCell(packing, rotation=rotation, solver=solver, law=law, prestress=prestress)
    try:
        C = cell.tensors(alphas)
        mechanisms = {regime_name(alpha): cell.mechanisms(alpha) for alpha in alphas}
    finally:
        cell.free_memory()
    return Tensors(alphas, C, cell.rotation, len(cell.network.packing), cell.pruned.removed, len(cell.network),
                   cell.free_dofs, cell.volume, cell.kappa_affine, mechanisms,
                   np.array([cell.asymmetry[float(a)] for a in alphas]), cell.solver.kind, cell.prestress,
                   [cell.diagnostics[float(a)] for a in alphas])
