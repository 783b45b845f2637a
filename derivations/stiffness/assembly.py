"""The two backends that assemble K = K_n A + K_t B = sum_c w_c B_c^T D_c B_c from ``blocks.contact_block``.

- ``assemble_exact(network)``: rational matrices (sympy ``DomainMatrix``) for
  the exact solver (``derivations.solve.solve_exact``), and
  ``compatibility_exact``, its compatibility matrix;
- ``assemble(network)``: scipy CSR matrices for the sparse solver
  (``derivations.solve.Problem``), an ``Assembly``, with the geometric
  stiffness of the contact forces if asked.

The law is looked up in ``blocks`` at each call (``blocks.contact_block``,
``blocks.geometric_blocks``, ...), so that a change there reaches both backends.

>>> from derivations import contacts, lattice
>>> net = contacts.network(lattice.cell("sc"))
>>> assemble_exact(net)[0].shape, assemble(net).A.shape
((48, 48), (48, 48))
"""
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from .. import contacts, validate
from . import blocks

__all__ = ["Assembly", "assemble", "assemble_exact", "compatibility_exact"]


# ---------------------------------------------------------------- the exact backend
def _rational_entries(M):
    """The nonzero entries of a sympy matrix, rational, as {(a, b): QQ}."""
    import sympy
    from sympy import QQ

    rationals = ((key, sympy.Rational(v)) for key, v in sorted(M.todok().items()))  # row by row, as summed before
    return {key: QQ(int(v.p), int(v.q)) for key, v in rationals if v}


def _to_domain(entries, shape):
    from sympy import QQ
    from sympy.polys.matrices import DomainMatrix

    rows = {}
    for (p, q), v in entries.items():
        if v:
            rows.setdefault(p, {})[q] = v
    return DomainMatrix(rows, shape, QQ)


def _add(entries, key, value):
    entries[key] = entries[key] + value if key in entries else value


def compatibility_exact(network):
    """The rational compatibility matrix C (3m x 6N) on the scaled dofs (u, phi): Delta_c = C_c q.

    Row block c is ``relative_displacement_operator`` of contact c with the
    rotation dofs scaled by s (phi = R theta / s, ``assemble_exact``).

    >>> from derivations import contacts, lattice
    >>> compatibility_exact(contacts.network(lattice.cell("sc"))).shape
    (36, 48)
    """
    import sympy

    g, s = network.grid()
    entries, operators = {}, {}  # one operator per branch direction (a lattice has a few)
    for c, (branch, dofs) in enumerate(zip(map(tuple, g.tolist()), network.contact_dofs().tolist())):
        if branch not in operators:
            n = sympy.Matrix(branch) / s
            operators[branch] = _rational_entries(blocks.relative_displacement_operator(n, lever=s))
        for (a, b), v in operators[branch].items():
            _add(entries, (3 * c + a, dofs[b]), v)
    return _to_domain(entries, (3 * len(network), 6 * network.n_spheres))


def assemble_exact(network):
    """(A, B): K = K_n A + K_t B as rational 6N x 6N DomainMatrices on the scaled dofs (u, phi), phi = R theta / s.

    s = |g| is the branch length in grid steps a/2 (the same for every contact
    of a lattice): with the rotation dofs scaled by it every entry is rational
    (the irrational s cancels against the unit normal g / s). A fresh pair at
    each call (the blocks are computed once per branch direction).

    >>> from derivations import contacts, lattice
    >>> A, B = assemble_exact(contacts.network(lattice.cell("sc")))
    >>> A.shape, A.domain
    ((48, 48), QQ)
    """
    import sympy
    from sympy import QQ

    g, s = network.grid()
    weights = network.exact_weights()
    size = 6 * network.n_spheres
    parts, found = ({}, {}), {}  # the blocks at unit weight, one per branch direction (w B^T D B is linear in w)
    for branch, weight, dofs in zip(map(tuple, g.tolist()), weights, network.contact_dofs().tolist()):
        if branch not in found:
            n = sympy.Matrix(branch) / s
            found[branch] = [_rational_entries(blocks.contact_block(n, kn, kt, weight=1, lever=s))
                             for kn, kt in ((1, 0), (0, 1))]
        w = QQ(int(weight.p), int(weight.q))
        for entries, block in zip(parts, found[branch]):
            for (a, b), v in block.items():
                _add(entries, (dofs[a], dofs[b]), w * v)
    return tuple(_to_domain(entries, (size, size)) for entries in parts)


# ---------------------------------------------------------------- the sparse backend
@dataclass
class Assembly:
    """A network and its stiffness K = A + alpha B (6N x 6N, CSR, one sparsity pattern for both) (``assemble``).

    A = sum_c w_c k_n,c B_c^T n n^T B_c (+ the geometric stiffness of the
    contact forces, ``geometric``), B = sum_c w_c k_t,c B_c^T (I - n n^T) B_c:
    per unit K_n and K_t for the book's linear law, so that alpha = K_t / K_n;
    for a per-contact law (``laws``) alpha is a factor on the law's tangential
    stiffness (1: the law itself).

    >>> from derivations import contacts, lattice
    >>> asm = assemble(contacts.network(lattice.cell("sc")))
    >>> asm.n_spheres, asm.stiffness(0.5).shape, asm.geometric is None
    (8, (48, 48), True)
    """

    network: object
    A: sp.csr_matrix
    B: sp.csr_matrix
    lever: object = 1.0  # the contact point's distance from each centre, in R (``relative_displacement_operator``)
    geometric: np.ndarray = None  # (m,) w N / L of each contact's geometric stiffness in A, or None
    _restricted: dict = field(default_factory=dict, repr=False, compare=False)  # free dofs -> (A_ff, B_ff)

    @property
    def packing(self):
        return self.network.packing

    @property
    def contacts(self):
        return self.network.contacts

    @property
    def weights(self):
        return self.network.weights

    @property
    def normals(self):
        return self.network.normals

    @property
    def n_spheres(self):
        return self.network.n_spheres

    def contact_dofs(self):
        """(m, 12) dof indices of each contact (``contacts.ContactNetwork.contact_dofs``)."""
        return self.network.contact_dofs()

    def restricted(self, free):
        """(A, B) on the dofs ``free`` alone (CSR, rows and columns), computed once per set of dofs and shared.

        >>> from derivations import contacts, lattice
        >>> asm = assemble(contacts.network(lattice.cell("sc")))
        >>> A_ff, B_ff = asm.restricted(np.arange(3, 48))
        >>> A_ff.shape, asm.restricted(np.arange(3, 48))[0] is A_ff
        ((45, 45), True)
        """
        free = np.asarray(free, dtype=np.int64)
        key = free.tobytes()
        if key not in self._restricted:
            self._restricted[key] = tuple(M[free][:, free].tocsr() for M in (self.A, self.B))
        return self._restricted[key]

    def stiffness(self, alpha):
        """K = A + alpha B (CSR, on A's pattern)."""
        K = self.A.copy()
        K.data = self.A.data + blocks.check_alpha(alpha) * self.B.data
        return K

    def contact_forces(self, delta, translation, alpha):
        """(m, 3) force on sphere i of each contact: the law's springs (``contact_force``) on the relative
        displacements ``delta`` of the contact points at alpha, plus the geometric part on ``translation``, the
        relative displacements of the centres (``geometric_forces``; not used without it).

        >>> from derivations import contacts, lattice
        >>> asm = assemble(contacts.network(lattice.cell("sc")))
        >>> asm.contact_forces(np.tile([0.0, 0.0, 1.0], (12, 1)), None, 0.5)[0].tolist()  # contact 0 along z
        [0.0, 0.0, 1.0]
        """
        net = self.network
        kt = blocks.check_alpha(alpha) * net.weights * net.k_t
        f = blocks.contact_force(net.normals, delta, net.weights * net.k_n, kt)
        if self.geometric is not None and translation is not None:
            f = f + blocks.geometric_forces(net.normals, translation, self.geometric)
        return f


def assemble(network, *, lever=1.0, prestress=False, geometric=None):
    """The sparse stiffness over the contacts, vectorised (Part I Section 2; Appendix A): an ``Assembly``.

    A = sum_c w_c k_n,c B_c^T n n^T B_c and B = sum_c w_c k_t,c B_c^T (I - nn^T) B_c
    from ``contact_block`` (k_n = k_t = 1 for the book's linear law per unit
    K_n, K_t). ``lever``: the contact point's distance from each centre in
    units of R (``relative_displacement_operator``), a number or one per
    contact. ``prestress``: add to A the geometric stiffness of the contact
    forces the law gave (``network.f_n``, ``geometric_blocks`` with N / L =
    w f_n / |l|); ``geometric``: give that coefficient N / L per contact
    instead (e.g. the preload of ``derivations.precompression``).

    >>> from derivations import contacts, lattice
    >>> asm = assemble(contacts.network(lattice.cell("bcc")))
    >>> asm.A.shape, bool(abs(asm.A - asm.A.T).max() < 1e-15)
    ((54, 54), True)
    """
    if not isinstance(network, contacts.ContactNetwork):
        raise ValueError(f"expected a contacts.ContactNetwork (from contacts.network(packing)), got {type(network).__name__}")
    n = network.normals
    try:
        lever = np.broadcast_to(validate.finite_array(lever, "lever"), (len(n),))
    except ValueError as error:
        if "lever" in str(error):
            raise
        raise ValueError(f"lever has shape {np.shape(lever)}: give one number or one per contact ({len(n)})") from None
    if not np.all(lever > 0):
        raise ValueError(f"lever = {float(lever.min())!r}: the contact point's distance from the centres (in R) must be > 0")
    if prestress and geometric is not None:
        raise ValueError("give prestress=True (the law's forces) or geometric= (a coefficient per contact), not both")
    if prestress:
        if network.f_n is None:
            raise ValueError("prestress=True needs the contact forces a law gives (laws.apply(law, network)): this "
                             f"network carries the {network.law!r}, with no forces")
        geometric = network.weights * network.f_n / network.contacts.lengths
    elif geometric is not None:
        geometric = validate.finite_array(geometric, "geometric")
        if geometric.shape not in ((), (len(n),)):
            raise ValueError(f"geometric has shape {geometric.shape}: give one N / L or one per contact ({len(n)})")
        geometric = np.broadcast_to(geometric, (len(n),)).astype(float)
    blocks_A = blocks.contact_block(n, 1.0, 0.0, weight=network.weights, lever=lever)
    blocks_B = blocks.contact_block(n, 0.0, 1.0, weight=network.weights, lever=lever)
    if not np.all(network.k_n == 1):
        blocks_A = blocks_A * network.k_n[:, None, None]
    if not np.all(network.k_t == 1):
        blocks_B = blocks_B * network.k_t[:, None, None]
    if geometric is not None:
        blocks_A = blocks_A + blocks.geometric_blocks(n, geometric)
    dofs = network.contact_dofs()
    rows = np.repeat(dofs, 12, axis=1).ravel()
    cols = np.tile(dofs, (1, 12)).ravel()
    size = 6 * network.n_spheres
    # one pattern for A and B (explicit zeros kept): the entries sorted by (row, column) once, and each position
    # summed in the contacts' order by bincount (bit for bit as before: what cancels exactly, a spin's stiffness,
    # stays exactly zero, and the zero-energy modes found do not change)
    keys = rows.astype(np.int64) * size + cols
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    new = np.r_[True, sorted_keys[1:] != sorted_keys[:-1]]
    unique = sorted_keys[new]
    position = np.empty(len(keys), dtype=np.int64)
    position[order] = np.cumsum(new) - 1  # each entry's place in the pattern
    indptr = np.r_[0, np.cumsum(np.bincount(unique // size, minlength=size))]
    indices = (unique % size).astype(np.int32)

    def on_pattern(parts):
        data = np.bincount(position, weights=parts.ravel(), minlength=len(unique))  # sums in the contacts' order
        return sp.csr_matrix((data, indices.copy(), indptr.copy()), shape=(size, size))

    return Assembly(network, on_pattern(blocks_A), on_pattern(blocks_B), lever, geometric)
