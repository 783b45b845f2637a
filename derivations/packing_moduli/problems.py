"""What a packing's solve starts from: its contact network under a law, without rattlers, assembled, and its loads.

``PackingProblems`` is what ``PeriodicCell`` (six strains) and ``BetweenWalls``
(three uniaxial loads) share: the packing's contact network with the law's
stiffness per contact (``laws.apply``; the book's linear law per unit K_n and
K_t by default), its rattlers removed (``contacts.without_rattlers``: a
sphere with no contact, or one contact and no wall, carries no stiffness),
the stiffness assembled (with the geometric stiffness of the contact forces
when ``prestress``), and one ``solve.Problem`` per load, solved by a
``solve.Solver``.

>>> from derivations import lattice
>>> check_alphas([0, 1]).tolist()
[0.0, 1.0]
"""
import numpy as np

from .. import contacts, laws, lattice, stiffness
from ..solve import Solver, check_solver

__all__ = ["PackingNetwork", "PackingProblems", "check_alphas", "check_geometry", "regime_name"]


def check_geometry(packing, *, periodic):
    """The packing (``contacts.check_packing``), periodic (``periodic`` True) or between walls (False).

    >>> check_geometry(lattice.cell("sc"), periodic=True)
    Traceback (most recent call last):
    ...
    ValueError: the full stiffness tensor needs a periodic packing; this one is between walls: a packing between walls gives the uniaxial ratios (packing_moduli.uniaxial)
    """
    contacts.check_packing(packing)
    if len(packing) > lattice.MAX_SPHERES:
        raise ValueError(f"{len(packing)} spheres: at most lattice.MAX_SPHERES = {lattice.MAX_SPHERES} are solved on one "
                         "machine")
    if periodic and not packing.periodic:
        raise ValueError("the full stiffness tensor needs a periodic packing; this one is between walls: a packing "
                         "between walls gives the uniaxial ratios (packing_moduli.uniaxial)")
    if not periodic and packing.periodic:
        raise ValueError("walls need a packing between walls; this one is periodic: a periodic packing gives the full "
                         "tensor (packing_moduli.stiffness_tensors)")
    return packing


def check_alphas(alphas):
    """The alphas = K_t / K_n as a float array: a non-empty sequence of 0 or ratios in ``laws.RATIO_RANGE``.

    >>> check_alphas([0, 1]).tolist()
    [0.0, 1.0]
    """
    if isinstance(alphas, (str, bytes)) or not hasattr(alphas, "__iter__"):
        raise ValueError(f"alphas = {alphas!r}: give a sequence of alpha = K_t/K_n values, e.g. [0.5]")
    out = [laws.check_ratio(stiffness.check_alpha(a)) for a in alphas]
    if not out:
        raise ValueError("alphas is empty: give at least one alpha = K_t/K_n >= 0")
    return np.array(out)


def regime_name(alpha):
    """The solver's regime of an alpha: "alpha>0" or "alpha=0" (the rotations carry no stiffness there).

    >>> regime_name(0.0)
    'alpha=0'
    """
    return "alpha>0" if alpha > 0 else "alpha=0"


class PackingNetwork:
    """A packing's contact network under a law, its rattlers removed: what every solve of a packing starts from.

    ``law``: a ``laws.ContactLaw`` or ``ContactTable`` (None: the book's linear
    law per unit K_n and K_t, solved at alpha = K_t / K_n; with a law, alpha is
    a factor on its tangential stiffness, 1 the law itself); ``prestress``:
    add the geometric stiffness of the law's contact forces. ``whole``: the
    network under the law before the rattlers go; ``network``: after.

    >>> net = PackingNetwork(lattice.cell("sc"), periodic=False, rotation="free")
    >>> len(net.whole), len(net.network), net.removed_by_law
    (12, 12, 0)
    """

    def __init__(self, packing, *, periodic, rotation, law=None, prestress=False):
        from .. import boundary

        self.packing = check_geometry(packing, periodic=periodic)
        self.rotation = boundary.check_rotation(rotation)
        self.law = laws.linear(K_n=1.0, K_t=1.0) if law is None else law
        self.prestress = bool(prestress)
        whole = self.whole = laws.apply(self.law, contacts.network(packing))
        self.removed_by_law = len(packing.contacts) - len(whole)
        if len(whole) == 0:
            raise ValueError(f"the law {self.law.name!r} gives no contact any stiffness (no overlaps?): no contact "
                             "network carries load")
        self.pruned = contacts.without_rattlers(whole)
        self.network = self.pruned.network
        if len(self.network) == 0:
            raise ValueError(f"every sphere is a rattler ({len(self.pruned.removed)} removed): no contact network "
                             "carries load")


class PackingProblems(PackingNetwork):
    """A ``PackingNetwork`` assembled, with its loads' problems and a Solver (``solver``: ``solve.SOLVERS``).

    Subclasses make ``self.problems`` in ``loads``.

    >>> from derivations.packing_moduli import BetweenWalls
    >>> walls = BetweenWalls(lattice.cell("sc"))
    >>> walls.free_dofs, walls.mechanisms(1.0).count, walls.solver.kind  # the lone SC cell has six zero-energy modes
    (24, 6, 'direct')
    >>> walls.free_memory()
    """

    def __init__(self, packing, *, periodic, rotation, solver, law=None, prestress=False, ranks=2):
        check_solver(solver)
        super().__init__(packing, periodic=periodic, rotation=rotation, law=law, prestress=prestress)
        self.assembly = stiffness.assemble(self.network, prestress=self.prestress)
        self.problems = self.loads()
        self.solver = Solver(self.problems, kind=solver, ranks=ranks)

    def loads(self):
        raise NotImplementedError

    def solutions(self, alpha):
        """The solution of every load at alpha (``solve.Solver``)."""
        return self.solver.solutions(stiffness.check_alpha(alpha))

    def mechanisms(self, alpha):
        """The zero-energy modes of alpha's regime under the first load (not searched for unless direct)."""
        return self.solver.mechanisms(alpha)

    @property
    def free_dofs(self):
        return len(self.problems[0].free)

    def free_memory(self):
        self.solver.free_memory()
