"""A packing between frictionless walls: uniaxial strain along x, y and z, its wall forces and Poisson's ratios.

The walls are the packing's (``spheres.Packing.walls``); each load moves the
high wall of one axis inward by 1 with the other walls fixed
(``solve.uniaxial_problem``, Section 2.1); nu of each lateral wall is
F_j / (F_j + F_k) (Part I Eq. 44).

>>> from derivations import lattice
>>> [round(float(v), 12) for v in uniaxial(lattice.cell("bcc"), [1.0], rotation="prohibited").nu[:, 0]]  # Eq. (6)
[0.0, 0.0, 0.0]
"""
from dataclasses import dataclass, field

import numpy as np

from .. import response, stiffness, validate
from ..solve import sparse
from .problems import PackingProblems, check_alphas, regime_name

__all__ = ["BetweenWalls", "Uniaxial", "lateral_ratios", "uniaxial"]


@dataclass
class Uniaxial:
    """Wall forces of a packing between walls strained along x, y, z in turn (per unit K_n and wall displacement).

    ``forces`` (3 loads, n_alpha, 3): the forces on the three high walls when
    the high wall of axis k moves inward by 1; ``nu`` (3, n_alpha): Poisson's
    ratio under lateral confinement of each load, the mean of its two lateral
    walls' ratios; ``lateral`` (3, 2, n_alpha): both, nu_j = F_j / (F_j + F_k)
    for load k (Part I Eq. 44, as ``response.poisson_ratio``).

    >>> from derivations import lattice
    >>> round(float(uniaxial(lattice.cell("bcc"), [0.5], rotation="prohibited").nu[0, 0]), 12)  # Eq. (6) at zeta = 1
    0.2
    """

    alphas: np.ndarray
    forces: np.ndarray
    nu: np.ndarray
    lateral: np.ndarray
    rotation: str
    spheres: int
    removed: np.ndarray
    contacts: int
    free_dofs: int
    mechanisms: dict = field(default_factory=dict)
    solver: str = "direct"


def _lateral_nu(F, k):
    """The two lateral ratios nu_j = F_j / (F_j + F_k) of load k (Part I Eq. 44), and their mean."""
    out = []
    for j in ((k + 1) % 3, (k + 2) % 3):
        if not abs(F[k] + F[j]) > 0:
            raise ValueError(f"the axial and lateral wall forces of the load along {'xyz'[k]} sum to zero: "
                             "nu is undefined (does a sphere chain join the walls?)")
        out.append(F[j] / (F[k] + F[j]))
    return out


class BetweenWalls(PackingProblems):
    """A packing between frictionless walls ready to solve: rattlers pruned, assembled, the three uniaxial loads.

    ``forces(alpha)`` (3 loads, 3 walls): the high-wall forces when the high
    wall of axis k moves inward by 1 (per unit K_n). ``free_memory()`` when done.

    >>> from derivations import lattice
    >>> walls = BetweenWalls(lattice.cell("sc"), rotation="prohibited")
    >>> walls.forces(0.5)[0].round(12).tolist()  # the SC cell: no lateral force, nu = 0
    [-4.0, 0.0, 0.0]
    >>> walls.free_memory()
    """

    def __init__(self, packing, *, rotation="free", solver="direct", law=None, prestress=False, ranks=2):
        super().__init__(packing, periodic=False, rotation=rotation, solver=solver, law=law, prestress=prestress,
                         ranks=ranks)

    def loads(self):
        return [sparse.uniaxial_problem(self.network.packing, axis=k, rotation=self.rotation, assembly=self.assembly)
                for k in range(3)]

    def forces(self, alpha):
        alpha = stiffness.check_alpha(alpha)
        return np.array([response.wall_forces(solution) for solution in self.solutions(alpha)])


def lateral_ratios(F):
    """(3 loads, 2): the lateral ratios nu_j = F_j / (F_j + F_k) of each load k (Part I Eq. 44), from ``Walls.forces``.

    >>> lateral_ratios(np.array([[-3.0, -1.0, -1.0], [-1.0, -3.0, -1.0], [-1.0, -1.0, -3.0]]))[0].tolist()
    [0.25, 0.25]
    """
    F = validate.finite_array(F, "wall forces", shape=(3, 3), fix="(3 loads, 3 walls) from Walls.forces")
    return np.array([_lateral_nu(F[k], k) for k in range(3)])


def uniaxial(packing, alphas, *, rotation="free", solver="direct", law=None):
    """Uniaxial strain of a packing between frictionless walls along x, y and z: wall forces and nu at each alpha.

    >>> from derivations import lattice
    >>> round(float(uniaxial(lattice.cell("fcc"), [1.0]).nu[0, 0]), 12)  # zeta = 11/15: (1 - 11/15) / (3 + 11/15)
    0.071428571429
    """
    alphas = check_alphas(alphas)
    walls = BetweenWalls(packing, rotation=rotation, solver=solver, law=law)
    F = np.zeros((3, len(alphas), 3))
    try:
        for a, alpha in enumerate(alphas):
            F[:, a] = walls.forces(alpha)
        mechanisms = {regime_name(alpha): walls.mechanisms(alpha) for alpha in alphas}
    finally:
        walls.free_memory()
    lateral = np.array([lateral_ratios(F[:, a]) for a in range(len(alphas))]).transpose(1, 2, 0)
    return Uniaxial(alphas, F, lateral.mean(axis=1), lateral, walls.rotation, len(walls.network.packing),
                    walls.pruned.removed, len(walls.network), walls.free_dofs, mechanisms, walls.solver.kind)
