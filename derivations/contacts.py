"""The contacts stage: a packing's touching pairs as a contact network, with normals, face weights and contact density.

The pairs themselves come from the packing (``spheres.Packing.contacts``, the
one neighbour search: a contact wherever d <= (R_i + R_j)(1 + tol); a
crystal refuses an overlap). A ``ContactNetwork`` is what the stiffness is
assembled from: the active contacts (gaps removed), one weight each (the
material element's faces, an octant's mirror planes), and per contact what a
contact law gave it (``laws``): the normal and tangential stiffnesses k_n,
k_t and the normal force f_n. Without a law they are the book's linear law
per unit K_n and K_t (k_n = k_t = 1), and f_n is not known.
"""
from dataclasses import dataclass, replace

import numpy as np

from . import lattice, validate
from .spheres import CONTACT_TOLERANCE, Contacts, Packing

__all__ = ["CONTACT_TOLERANCE", "ContactNetwork", "Contacts", "Pruned", "beta_D3", "branch_grid", "check_packing",
           "contact_density", "coordination", "exact_normals", "face_weights", "find_contacts", "network",
           "without_rattlers"]


def check_packing(p, what="the spheres", /):
    """``p`` if it is a ``spheres.Packing``, else a ValueError that says how to make one.

    >>> check_packing(lattice.cell("sc")).name
    'lone sc cell'
    >>> check_packing([[0, 0, 0]])
    Traceback (most recent call last):
    ...
    ValueError: the spheres: expected a spheres.Packing (lattice.cell, array or unit_cell; packing.specimen_packing; packing_moduli.read_packing or as_packing), got list
    """
    if not isinstance(p, Packing):
        raise ValueError(f"{what}: expected a spheres.Packing (lattice.cell, array or unit_cell; packing.specimen_packing; "
                         f"packing_moduli.read_packing or as_packing), got {type(p).__name__}")
    return p


def find_contacts(packing):
    """All contacts of a packing, each once (``spheres.Packing.contacts``).

    >>> [len(find_contacts(lattice.cell(kind))) for kind in lattice.KINDS]
    [36, 8, 12]
    """
    return check_packing(packing).contacts


def coordination(packing, contacts):
    """Number of contacts of each sphere.

    >>> crystal = lattice.cell("bcc")
    >>> coordination(crystal, find_contacts(crystal)).tolist()  # the centre touches the 8 corners
    [1, 1, 1, 1, 8, 1, 1, 1, 1]
    """
    return np.bincount(np.concatenate([contacts.i, contacts.j]), minlength=len(packing))


def branch_grid(crystal, contacts):
    """The branch vectors of a crystal's contacts in grid steps a/2, as integers (m, 3).

    >>> branch_grid(lattice.cell("sc"), find_contacts(lattice.cell("sc")))[0].tolist()
    [0, 0, 2]
    """
    crystal = lattice.check_crystal(crystal, "the exact backend")
    grid = np.rint(contacts.branch / crystal.step).astype(int)
    if not np.allclose(contacts.branch / crystal.step, grid, atol=1e-6):
        raise ValueError("contact branch vectors are not on the lattice grid a/2")
    return grid


def exact_normals(crystal, contacts):
    """Unit normals as exact sympy column vectors, from the integer grid of the lattice.

    >>> crystal = lattice.cell("bcc")
    >>> exact_normals(crystal, find_contacts(crystal))[0].T
    Matrix([[sqrt(3)/3, sqrt(3)/3, sqrt(3)/3]])
    """
    import sympy

    out = []
    for g in branch_grid(crystal, contacts).tolist():
        v = sympy.Matrix(g)
        out.append(v / sympy.sqrt(v.dot(v)))
    return out


def face_weights(crystal, contacts, *, element="material"):
    """Weight of each contact: 1 for the lone cell; for a material element, 1/2 per boundary plane it lies in.

    Section 2.1: "since the material cube is measured only to the centers of
    the outer spheres, the normal and tangential stiffnesses of the contacts on
    the faces contribute half of their full values"; a contact along an edge
    (two boundary planes) is shared by four cells and weighs 1/4.

    >>> import sympy
    >>> fcc, sc = lattice.cell("fcc"), lattice.cell("sc")
    >>> w = face_weights(fcc, find_contacts(fcc))
    >>> sorted(set(w)), w.count(sympy.Rational(1, 2)), set(face_weights(sc, find_contacts(sc)))
    ([1/2, 1], 24, {1/4})
    """
    import sympy

    if element not in ("material", "lone"):
        raise ValueError(f"element = {element!r}: allowed are 'material' (face contacts at half weight) and 'lone'")
    if element == "lone" or crystal.periodic:
        return [sympy.Integer(1)] * len(contacts)
    masks = lattice.check_crystal(crystal, "a material element (face contacts at half weight)").faces()
    shared = (masks[contacts.i] & masks[contacts.j]).any(axis=2).sum(axis=1)
    return [sympy.Rational(1, 2**int(k)) for k in shared]


def contact_density(kind, *, R=None):
    """Contacts per unit volume beta of the infinite lattice: contacts of the periodic cell over a^3.

    >>> contact_density("fcc"), contact_density("sc", R=1)
    (3*sqrt(2)/(4*R**3), 0.375000000000000)
    """
    import sympy

    from .symbols import R as R_symbol

    R = R_symbol if R is None else R
    count = len(find_contacts(lattice.unit_cell(kind)))
    return sympy.Integer(count) / lattice.lattice_constant(kind, R=R) ** 3


def beta_D3(kind):
    """The dimensionless contact density beta D^3 of the infinite lattice (D = 2R), exact.

    >>> [beta_D3(kind) for kind in lattice.KINDS]
    [6*sqrt(2), 3*sqrt(3), 3]
    """
    import sympy

    from .symbols import R

    return sympy.simplify(contact_density(kind, R=R) * (2 * R) ** 3)


@dataclass(frozen=True, eq=False)
class ContactNetwork:
    """The active contacts of a packing, one weight each, and what a contact law gave each: what K is assembled from.

    ``weights``: 1, or 1/2^m on a material element's faces and an octant's
    mirror planes (exact in binary: ``exact_weights`` recovers the Rationals);
    ``k_n``, ``k_t``: the contact stiffnesses (the book's linear law per unit
    K_n and K_t, ones, until a law sets them, ``laws``); ``f_n``: the normal
    force of each contact (compression positive) at the packing's geometry,
    None until a law gives it; ``law``: the law's name.

    >>> net = network(lattice.cell("sc"))
    >>> len(net), net.n_spheres, net.normals.shape, net.k_n[:2].tolist(), net.law
    (12, 8, (12, 3), [1.0, 1.0], 'linear per unit K_n, K_t')
    """

    packing: Packing
    contacts: Contacts
    weights: np.ndarray
    k_n: np.ndarray = None
    k_t: np.ndarray = None
    f_n: np.ndarray = None
    law: str = "linear per unit K_n, K_t"

    def __post_init__(self):
        m = len(self.contacts)
        for name in ("k_n", "k_t"):
            if getattr(self, name) is None:
                object.__setattr__(self, name, np.ones(m))
        for name in ("weights", "k_n", "k_t", "f_n"):
            value = getattr(self, name)
            if value is None:
                continue
            value = validate.finite_array(value, name)
            if value.shape != (m,) or (name != "f_n" and np.any(value < 0)) or (name == "weights" and np.any(value <= 0)):
                raise ValueError(f"{name}: one finite value per contact ({m}), >= 0 (weights > 0), is needed")
            object.__setattr__(self, name, value)

    @property
    def n_spheres(self):
        return len(self.packing)

    @property
    def normals(self):
        """Unit normals from i to j, (m, 3)."""
        return self.contacts.normals

    @property
    def overlaps(self):
        """delta = R_i + R_j - d of each contact (negative for a gap inside the tolerance), (m,)."""
        r = self.packing.radii
        return r[self.contacts.i] + r[self.contacts.j] - self.contacts.lengths

    def __len__(self):
        return len(self.contacts)

    def contact_dofs(self):
        """(m, 12) dof indices (u_i, R theta_i, u_j, R theta_j) of each contact: dof 6 s + k is component k of sphere s.

        >>> dofs = network(lattice.cell("sc")).contact_dofs()
        >>> dofs.shape, dofs[0].tolist()  # contact 0 joins spheres 0 and 1
        ((12, 12), [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11])
        """
        k = np.arange(6)
        return np.concatenate([6 * self.contacts.i[:, None] + k, 6 * self.contacts.j[:, None] + k], axis=1)

    def exact_weights(self):
        """The weights times the law's stiffness factors, as sympy Rationals (exact: they are dyadic).

        >>> sorted(set(network(lattice.cell("sc"), element="material").exact_weights()))
        [1/4]
        """
        import sympy

        if not (np.all(self.k_n == 1) and np.all(self.k_t == 1)):
            raise ValueError(f"the exact backend solves the linear law per unit K_n, K_t; this network carries the "
                             f"law {self.law!r}")
        return [sympy.Rational(float(w)) for w in self.weights]

    def grid(self):
        """(g, s): the branch vectors in grid steps a/2 (integer, (m, 3)) and their common length s = |g| (sympy).

        Only for the paper's crystals: the exact backend works on these integers.

        >>> g, s = network(lattice.cell("fcc")).grid()
        >>> g.shape, g[0].tolist(), s
        ((36, 3), [0, 1, 1], sqrt(2))
        """
        import sympy

        g = branch_grid(self.packing, self.contacts)
        lengths2 = set((g**2).sum(axis=1).tolist())
        if len(lengths2) > 1:
            raise ValueError(f"unequal contact lengths {sorted(lengths2)} (in grid steps): equal spheres are assumed")
        s = sympy.sqrt(lengths2.pop()) if len(g) else sympy.Integer(1)
        return g, s

    def index(self, a, b):
        """Index of the active contact between spheres a and b (ValueError if they do not touch).

        >>> net = network(lattice.cell("sc"))
        >>> net.index(0, 1), net.index(4, 0)
        (0, 2)
        """
        hit = np.where(((self.contacts.i == a) & (self.contacts.j == b)) | ((self.contacts.i == b) & (self.contacts.j == a)))[0]
        if not len(hit):
            raise ValueError(f"spheres {a} and {b} are not in contact")
        return int(hit[0])

    def with_law(self, *, k_n, k_t, f_n, law, keep=None):
        """This network with the stiffnesses and forces a law gave (``keep``: the contacts the law keeps).

        >>> net = network(lattice.cell("sc")).with_law(k_n=np.full(12, 2.0), k_t=np.ones(12), f_n=np.zeros(12), law="x")
        >>> net.k_n[:2].tolist(), net.law
        ([2.0, 2.0], 'x')
        """
        if keep is None:
            return replace(self, k_n=k_n, k_t=k_t, f_n=f_n, law=law)
        keep = np.asarray(keep, bool)
        return ContactNetwork(self.packing, self.contacts.select(keep), self.weights[keep], np.asarray(k_n)[keep],
                              np.asarray(k_t)[keep], None if f_n is None else np.asarray(f_n)[keep], law)


def network(packing, *, element="lone", gaps=(), weights=None):
    """The contact network of a packing, with the contacts of ``gaps`` removed.

    ``element``: "lone" (every contact at full weight) or "material" (a
    crystal's face contacts at half weight, Section 2.1); ``gaps``: sphere
    pairs (i, j) whose contact is removed; ``weights``: one positive weight
    per contact of the packing, replacing ``element``'s.

    >>> net = network(lattice.cell("fcc"), element="material")
    >>> len(net), sorted(set(net.weights.tolist()))
    (36, [0.5, 1.0])
    """
    found = find_contacts(packing)
    if len(found) == 0:
        raise ValueError("the contact list is empty: no contact carries load, so there is nothing to solve")
    if weights is not None:
        w = np.asarray(weights, float)
        if w.shape != (len(found),) or np.any(~np.isfinite(w)) or np.any(w <= 0):
            raise ValueError(f"weights: one positive finite weight per contact is needed ({len(found)} contacts)")
    elif element not in ("material", "lone"):
        raise ValueError(f"element = {element!r}: allowed are 'material' (face contacts at half weight) and 'lone'")
    elif element == "lone" or packing.periodic:
        w = np.ones(len(found))
    else:
        w = np.array([float(x) for x in face_weights(packing, found, element=element)])
    keep = np.ones(len(found), bool)
    if gaps:
        index = {frozenset((int(i), int(j))): c for c, (i, j) in enumerate(zip(found.i, found.j))}
        for gap in gaps:
            try:
                key = frozenset(validate.integer(s, "a sphere of a gap") for s in gap)
            except TypeError:
                key = None
            if key is None or len(tuple(gap)) != 2:
                raise ValueError(f"gaps = {gaps!r}: give pairs of sphere indices (i, j), e.g. [(0, 4)]")
            if key not in index:
                raise ValueError(f"gap {tuple(gap)}: spheres {tuple(gap)} are not in contact, so no contact can be removed")
            keep[index[key]] = False
    if not keep.any():
        raise ValueError("every contact was removed as a gap: the contact list is empty")
    return ContactNetwork(packing, found.select(keep), w[keep])


@dataclass(frozen=True)
class Pruned:
    """A network without its rattlers (``without_rattlers``): the kept network, and the spheres kept and removed
    (indices in the packing it came from).

    >>> p = without_rattlers(network(lattice.unit_cell("fcc")))
    >>> len(p.network), p.kept.tolist(), p.removed.tolist()
    (24, [0, 1, 2, 3], [])
    """

    network: ContactNetwork
    kept: np.ndarray
    removed: np.ndarray


def without_rattlers(net):
    """The network without its rattlers, removed repeatedly: spheres with no contact, or one contact and no wall.

    Such a sphere carries no stiffness (it follows its one neighbour, or
    floats), so removing it changes no modulus; removing it can leave a
    neighbour in the same state, hence the repetition. The kept spheres are a
    ``Packing.subset`` (their walls and contacts kept); every contact of the
    network between kept spheres stays, with what its law gave it.

    >>> from derivations.spheres import packing
    >>> p = packing([[0, 0, 0], [2, 0, 0], [9, 9, 9]], 1.0, cell=[12, 12, 12], periodic=True)
    >>> without_rattlers(network(p)).removed.tolist()  # sphere 2 floats, and spheres 0 and 1 have one contact each
    [0, 1, 2]
    """
    if not isinstance(net, ContactNetwork):
        raise ValueError(f"expected a contacts.ContactNetwork (contacts.network(packing)), got {type(net).__name__}")
    pk = net.packing
    c, n = net.contacts, len(pk)
    walls = np.zeros(n, int) if pk.walls is None else pk.walls.on_wall()
    out = np.zeros(n, bool)
    while True:
        live = ~(out[c.i] | out[c.j])
        z = np.bincount(c.i[live], minlength=n) + np.bincount(c.j[live], minlength=n)
        new = ~out & ((z == 0) | ((z == 1) & (walls == 0)))
        if not new.any():
            break
        out |= new
    kept, removed = np.flatnonzero(~out), np.flatnonzero(out)
    if not len(kept):
        return Pruned(ContactNetwork(pk.subset(kept), c.select(np.zeros(len(c), bool)), np.zeros(0), law=net.law),
                      kept, removed)
    if not len(removed):
        return Pruned(net, kept, removed)
    index = -np.ones(n, np.int64)
    index[kept] = np.arange(len(kept))
    live = ~(out[c.i] | out[c.j])
    sub = ContactNetwork(pk.subset(kept), c.select(live, index=index), net.weights[live], net.k_n[live], net.k_t[live],
                         None if net.f_n is None else net.f_n[live], net.law)
    return Pruned(sub, kept, removed)
