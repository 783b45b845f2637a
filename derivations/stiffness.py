"""The stiffness stage: the one linear contact law (K_n, K_t) and the two backends that assemble it.

Every contact has a normal spring K_n and a tangential spring K_t (Section 2;
Part I Section 2). The law is written once, here, for sympy and numpy alike:
``n`` is a unit normal, a sympy Matrix (3 x 1) for the exact cells or a numpy
array (3,) or (m, 3) for arrays. Both backends assemble the stiffness
K = K_n A + K_t B = sum_c w_c B_c^T D_c B_c from ``contact_block``:

- ``assemble_exact(network)``: rational matrices (sympy ``DomainMatrix``) for
  the exact solver (``derivations.solve.solve_exact``);
- ``assemble(network)``: scipy CSR matrices for the sparse solver
  (``derivations.solve.Problem``).

The degrees of freedom of a sphere are (u, R theta), its translation and its
rotation times the radius (the paper's R delta theta, Appendix A).

>>> import sympy
>>> from derivations import stiffness
>>> from derivations.symbols import K_n, K_t
>>> stiffness.contact_matrix(sympy.Matrix([1, 0, 0]), K_n, K_t)
Matrix([
[K_n,   0,   0],
[  0, K_t,   0],
[  0,   0, K_t]])
"""
import math
import numbers
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from . import contacts, validate

__all__ = ["Assembly", "assemble", "assemble_exact", "assemble_operator", "check_alpha", "compatibility_exact", "contact_block", "contact_force",
           "contact_matrix", "cross_matrix", "geometric_blocks", "geometric_forces", "relative_displacement_operator"]


def check_alpha(alpha):
    """Return alpha = K_t / K_n as a float if it is finite and >= 0, else raise ValueError.

    >>> check_alpha(0.5)
    0.5
    """
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not math.isfinite(alpha) or alpha < 0:
        raise ValueError(f"alpha = K_t/K_n = {alpha!r} must be a finite number with alpha >= 0")
    return float(alpha)


def contact_matrix(n, K_n, K_t):
    """The 3 x 3 contact stiffness D = K_n n n^T + K_t (I - n n^T) of one contact of unit normal n.

    For numpy normals (m, 3), K_n and K_t may be one value per contact (m,).

    >>> contact_matrix([0.0, 0.0, 1.0], 2.0, 1.0).diagonal().tolist()
    [1.0, 1.0, 2.0]
    """
    if validate.is_symbolic(n):
        import sympy

        for name, K in (("K_n", K_n), ("K_t", K_t)):
            if not validate.is_symbolic(K) or K.is_number:
                validate.real(K, name, low=0, fix="contact stiffnesses are finite and >= 0")
        nn = n * n.T
        return K_n * nn + K_t * (sympy.eye(3) - nn)
    n = _unit_normals(n)
    K = []
    for name, value in (("K_n", K_n), ("K_t", K_t)):
        if np.ndim(value) == 0:
            K.append(validate.real(value, name, low=0, fix="contact stiffnesses are finite and >= 0"))
            continue
        value = validate.finite_array(value, name)
        if value.shape != n.shape[:-1] or np.any(value < 0):
            raise ValueError(f"{name}: one stiffness >= 0 per normal ({n.shape[:-1]}) is needed, got shape {value.shape}")
        K.append(value[..., None, None])
    nn = np.einsum("...i,...j->...ij", n, n)
    return K[0] * nn + K[1] * (np.eye(3) - nn)


def _unit_normals(n):
    n = validate.finite_array(n, "the contact normal n")
    if n.shape[-1:] != (3,):
        raise ValueError(f"contact normals have shape {n.shape}: each normal has 3 components")
    length = np.linalg.norm(n, axis=-1)
    if not np.all(np.abs(length - 1) <= 1e-9):
        bad = np.ravel(length)[int(np.argmax(np.ravel(np.abs(length - 1))))]
        raise ValueError(f"a contact normal has length {bad:.6g}: normals must be unit vectors (divide by the length)")
    return n


def contact_force(n, relative_displacement, K_n, K_t):
    """Force on sphere i of a contact (i, j) of normal n (i to j) from j's displacement relative to i.

    Positive along n for a stretched contact (j moved away from i), so that the
    contact's tension is f . n and the contact stress is sum f (x) l / V.

    >>> contact_force([1.0, 0.0, 0.0], [0.5, 1.0, 0.0], 2.0, 1.0).tolist()
    [1.0, 1.0, 0.0]
    """
    D = contact_matrix(n, K_n, K_t)
    if validate.is_symbolic(D):
        return D * relative_displacement
    delta = validate.finite_array(relative_displacement, "relative_displacement")
    if delta.shape != D.shape[:-1]:
        raise ValueError(f"relative_displacement has shape {delta.shape}: one 3-vector per normal, {D.shape[:-1]}")
    return np.einsum("...ij,...j->...i", D, delta)


def cross_matrix(n):
    """The matrix [n]x with [n]x v = n x v.

    >>> cross_matrix([0.0, 0.0, 1.0]) @ [1.0, 0.0, 0.0]
    array([0., 1., 0.])
    """
    if validate.is_symbolic(n):
        import sympy

        return sympy.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    n = validate.finite_array(n, "n")
    if n.shape[-1:] != (3,):
        raise ValueError(f"n has shape {n.shape}: a vector (or vectors) of 3 components")
    out = np.zeros(n.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -n[..., 2], n[..., 1]
    out[..., 1, 0], out[..., 1, 2] = n[..., 2], -n[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -n[..., 1], n[..., 0]
    return out


def relative_displacement_operator(n, *, lever=1):
    """The 3 x 12 matrix B of a contact (i, j): Delta = u_j - u_i + lever n x (R theta_i + R theta_j).

    Delta is the displacement of j's contact point relative to i's, on the
    dofs (u_i, R theta_i, u_j, R theta_j). ``lever`` is the distance of the
    contact point from each centre in units of R: 1 for touching spheres
    (and LAMMPS's lever arm for overlapping ones), L/2R for the midpoint of
    a shortened branch (``derivations.precompression``), or a scale of the
    rotation dofs (the exact backend's phi = R theta / s).

    >>> relative_displacement_operator([1.0, 0.0, 0.0]).shape
    (3, 12)
    """
    if validate.is_symbolic(n):
        import sympy

        I, X = sympy.eye(3), lever * cross_matrix(n)
        return sympy.Matrix.hstack(-I, X, I, X)
    n = _unit_normals(n)
    lever = validate.finite_array(lever, "lever")
    if not np.all(lever > 0):
        raise ValueError(f"lever = {float(np.min(lever))!r}: the contact point's distance from the centres (in R) must be > 0")
    I = np.broadcast_to(np.eye(3), n.shape[:-1] + (3, 3))
    X = lever[..., None, None] * cross_matrix(n)
    return np.concatenate([-I, X, I, X], axis=-1)


def contact_block(n, K_n, K_t, *, weight=1, lever=1):
    """The 12 x 12 stiffness w B^T D B of one contact, on the dofs (u_i, R theta_i, u_j, R theta_j).

    >>> import numpy as np
    >>> K = contact_block([1.0, 0.0, 0.0], 1.0, 0.5)
    >>> bool(np.allclose(K, K.T)), bool(np.all(np.linalg.eigvalsh(K) > -1e-12))
    (True, True)
    """
    B = relative_displacement_operator(n, lever=lever)
    D = contact_matrix(n, K_n, K_t)
    if validate.is_symbolic(B):
        return weight * B.T * D * B
    weight = validate.finite_array(weight, "weight")
    if not np.all(weight > 0):
        raise ValueError(f"weight = {float(np.min(weight))!r}: a contact's weight must be > 0")
    return weight[..., None, None] * np.einsum("...ki,...kl,...lj->...ij", B, D, B)


# ---------------------------------------------------------------- the exact backend
def _to_domain(entries, shape):
    import sympy
    from sympy import QQ
    from sympy.polys.matrices import DomainMatrix

    rows = {}
    for (p, q), v in entries.items():
        if v != 0:
            v = sympy.Rational(v)
            rows.setdefault(p, {})[q] = QQ(int(v.p), int(v.q))
    return DomainMatrix(rows, shape, QQ)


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
    entries = {}
    for c, dofs in enumerate(network.contact_dofs().tolist()):
        B = relative_displacement_operator(sympy.Matrix(g[c].tolist()) / s, lever=s)
        for a in range(3):
            for b, q in enumerate(dofs):
                if B[a, b] != 0:
                    entries[(3 * c + a, q)] = entries.get((3 * c + a, q), 0) + B[a, b]
    return _to_domain(entries, (3 * len(network), 6 * network.n_spheres))


def assemble_exact(network):
    """(A, B): K = K_n A + K_t B as rational 6N x 6N DomainMatrices on the scaled dofs (u, phi), phi = R theta / s.

    s = |g| is the branch length in grid steps a/2 (the same for every contact
    of a lattice): with the rotation dofs scaled by it every entry is rational
    (the irrational s cancels against the unit normal g / s).

    >>> from derivations import contacts, lattice
    >>> A, B = assemble_exact(contacts.network(lattice.cell("sc")))
    >>> A.shape, A.domain
    ((48, 48), QQ)
    """
    import sympy

    g, s = network.grid()
    weights = network.exact_weights()
    size = 6 * network.n_spheres
    parts = ({}, {})
    for c, dofs in enumerate(network.contact_dofs().tolist()):
        n = sympy.Matrix(g[c].tolist()) / s
        for entries, (kn, kt) in zip(parts, ((1, 0), (0, 1))):
            block = contact_block(n, kn, kt, weight=weights[c], lever=s)
            for a, p in enumerate(dofs):
                for b, q in enumerate(dofs):
                    if block[a, b] != 0:
                        entries[(p, q)] = entries.get((p, q), 0) + block[a, b]
    return tuple(_to_domain(entries, (size, size)) for entries in parts)


# ---------------------------------------------------------------- the sparse backend
def geometric_blocks(normals, force_over_length):
    """The geometric stiffness of normal forces N along branches of length L: -(N/L)(I - n n^T) on the relative translation.

    One 12 x 12 block per contact on (u_i, R theta_i, u_j, R theta_j): a
    compressive force N (positive) along a branch that turns by w_perp / L
    under a transverse relative translation w changes by -(N / L)(I - n n^T) w
    (the truss geometric stiffness, e.g. Bathe, *Finite Element Procedures*),
    which is the second-order term of U(|l + w|) for a central potential with
    U'(L) = -N. The rotations do not enter: the normal force acts through the
    centres, and the branch turns with the centres only.

    >>> float(geometric_blocks(np.array([[1.0, 0.0, 0.0]]), 0.5)[0, 1, 1])  # u_iy against u_iy
    -0.5
    """
    n = _unit_normals(validate.finite_array(normals, "normals", shape=(None, 3)))
    g = validate.finite_array(force_over_length, "force_over_length")
    T = np.eye(3) - np.einsum("ci,cj->cij", n, n)
    Bu = np.concatenate([-np.eye(3), np.zeros((3, 3)), np.eye(3), np.zeros((3, 3))], axis=1)
    return -np.asarray(g, float)[..., None, None] * np.einsum("ki,ckl,lj->cij", Bu, T, Bu)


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
        K.data = self.A.data + check_alpha(alpha) * self.B.data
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
        f = contact_force(net.normals, delta, net.weights * net.k_n, check_alpha(alpha) * net.weights * net.k_t)
        if self.geometric is not None and translation is not None:
            f = f + geometric_forces(net.normals, translation, self.geometric)
        return f


def geometric_forces(normals, translation, force_over_length):
    """(m, 3) the geometric part of each contact's force on sphere i: -(N/L)(I - n n^T) w (``geometric_blocks``).

    >>> geometric_forces(np.array([[1.0, 0.0, 0.0]]), np.array([[1.0, 2.0, 0.0]]), np.array([0.5])) + 0.0  # no -0.0
    array([[ 0., -1.,  0.]])
    """
    n = _unit_normals(normals)
    w = validate.finite_array(translation, "translation")
    g = validate.finite_array(force_over_length, "force_over_length")
    return -g[:, None] * (w - n * np.einsum("mi,mi->m", w, n)[:, None])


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
    blocks_A = contact_block(n, 1.0, 0.0, weight=network.weights, lever=lever)
    blocks_B = contact_block(n, 0.0, 1.0, weight=network.weights, lever=lever)
    if not np.all(network.k_n == 1):
        blocks_A = blocks_A * network.k_n[:, None, None]
    if not np.all(network.k_t == 1):
        blocks_B = blocks_B * network.k_t[:, None, None]
    if geometric is not None:
        blocks_A = blocks_A + geometric_blocks(n, geometric)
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

    def on_pattern(blocks):
        data = np.bincount(position, weights=blocks.ravel(), minlength=len(unique))  # sums in the contacts' order
        return sp.csr_matrix((data, indices.copy(), indptr.copy()), shape=(size, size))

    return Assembly(network, on_pattern(blocks_A), on_pattern(blocks_B), lever, geometric)


#: Contacts per chunk of ``assemble_operator`` (bounds its temporaries: some 30 MB of 6 x 6 blocks per chunk).
CHUNK_CONTACTS = 1 << 16


def _pair_blocks(n, lever, kn, kt):
    """(K_ii, K_ij, K_jj), each (m, 6, 6): the contact block w B^T D B split on the dofs of i and j (kn, kt carry w)."""
    nn = np.einsum("mi,mj->mij", n, n)
    D = kn[:, None, None] * nn + kt[:, None, None] * (np.eye(3) - nn)
    X = lever[:, None, None] * cross_matrix(n)
    DX = D @ X
    XDX = np.swapaxes(X, 1, 2) @ DX
    XD = np.swapaxes(DX, 1, 2)
    m = len(n)
    ii, ij, jj = (np.empty((m, 6, 6)) for _ in range(3))
    ii[:, :3, :3], ii[:, :3, 3:], ii[:, 3:, :3], ii[:, 3:, 3:] = D, -DX, -XD, XDX  # B_i = (-I, X)
    ij[:, :3, :3], ij[:, :3, 3:], ij[:, 3:, :3], ij[:, 3:, 3:] = -D, -DX, XD, XDX  # B_i^T D B_j, B_j = (I, X)
    jj[:, :3, :3], jj[:, :3, 3:], jj[:, 3:, :3], jj[:, 3:, 3:] = D, DX, XD, XDX
    return ii, ij, jj


def assemble_operator(network, alpha, *, lever=1.0, dtype=np.float64):
    """K = A + alpha B of a network's springs as one BSR matrix of 6 x 6 blocks (one per sphere pair), in chunks.

    The same stiffness as ``assemble(network).stiffness(alpha)`` (to round-off:
    the sums run in another order), for packings whose two 12 x 12-block
    CSR matrices A and B do not fit: the blocks of K alone (N + 2m of them,
    36 numbers each, ``dtype`` float64 or float32), built ``CHUNK_CONTACTS``
    contacts at a time, with one index per block instead of one per entry.
    No geometric stiffness (``assemble(prestress=...)``). ``lever``: as in
    ``assemble``.

    >>> from derivations import contacts, lattice
    >>> net = contacts.network(lattice.array("fcc", 2))
    >>> K = assemble_operator(net, 0.5)
    >>> K.blocksize, bool(abs(K - assemble(net).stiffness(0.5)).max() < 1e-14)
    ((6, 6), True)
    """
    if not isinstance(network, contacts.ContactNetwork):
        raise ValueError(f"expected a contacts.ContactNetwork (from contacts.network(packing)), got {type(network).__name__}")
    alpha = check_alpha(alpha)
    dtype = np.dtype(dtype)
    if dtype not in (np.float64, np.float32):
        raise ValueError(f"dtype = {dtype}: allowed are float64 and float32")
    n, m, N = network.normals, len(network), network.n_spheres
    try:
        lever = np.broadcast_to(validate.finite_array(lever, "lever"), (m,))
    except ValueError as error:
        if "lever" in str(error):
            raise
        raise ValueError(f"lever has shape {np.shape(lever)}: give one number or one per contact ({m})") from None
    if not np.all(lever > 0):
        raise ValueError(f"lever = {float(lever.min())!r}: the contact point's distance from the centres (in R) must be > 0")
    i, j = network.contacts.i.astype(np.int64), network.contacts.j.astype(np.int64)
    # the blocks: N diagonal ones, then (i, j) and (j, i) of each contact; sorted by (row, column) once
    keys = np.concatenate([np.arange(N, dtype=np.int64) * (N + 1), np.stack([i * N + j, j * N + i], axis=1).ravel()])
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    new = np.r_[True, sorted_keys[1:] != sorted_keys[:-1]]
    position = np.empty(len(keys), dtype=np.int64)
    position[order] = np.cumsum(new) - 1
    unique = sorted_keys[new]
    del keys, order, sorted_keys
    indptr = np.r_[0, np.cumsum(np.bincount(unique // N, minlength=N))].astype(np.int64)
    indices = (unique % N).astype(np.int32)
    duplicates = len(unique) < len(position)  # two contacts of one pair (through two images), or a sphere and its image
    data = np.zeros((len(unique), 6, 6), dtype)
    diagonal = np.zeros((N, 36))
    kn_all = network.weights * network.k_n
    kt_all = alpha * network.weights * network.k_t
    for start in range(0, m, CHUNK_CONTACTS):
        c = slice(start, min(start + CHUNK_CONTACTS, m))
        ii, ij, jj = _pair_blocks(n[c], lever[c], kn_all[c], kt_all[c])
        for s, block in ((i[c], ii), (j[c], jj)):
            for e in range(36):
                diagonal[:, e] += np.bincount(s, weights=block.reshape(-1, 36)[:, e], minlength=N)
        off = position[N + 2 * start:N + 2 * c.stop].reshape(-1, 2)
        if duplicates:
            np.add.at(data, off[:, 0], ij.astype(dtype))
            np.add.at(data, off[:, 1], np.swapaxes(ij, 1, 2).astype(dtype))
        else:
            data[off[:, 0]] = ij
            data[off[:, 1]] = np.swapaxes(ij, 1, 2)
    if duplicates:
        np.add.at(data, position[:N], diagonal.reshape(N, 6, 6).astype(dtype))
    else:
        data[position[:N]] = diagonal.reshape(N, 6, 6)
    return sp.bsr_matrix((data, indices, indptr), shape=(6 * N, 6 * N))
