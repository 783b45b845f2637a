"""The exact solver: the equilibrium of a cell of spheres in sympy Rationals, mechanisms found and reported.

The stiffness K = K_n A + K_t B comes from ``stiffness.assemble_exact``, on
the dofs (u, phi) with phi = R theta / s, where every entry is rational. The
rotations enter only through K_t, so they are condensed out with rational
arithmetic (static condensation), and only the free translations need a
solve over the field QQ(K_n, K_t).

Zero-energy modes are the null space of the compatibility matrix on the free
dofs (``mechanisms.exact_mechanisms``). Prescribed displacements never load
them, since the load on the free dofs is C_f^T D C_p q_p; the solution
returned has no component along them in the scaled coordinates, block by
block (the condensed rotations, then the translations); for a mode that mixes
translations and rotations this can differ from the sparse solver's choice
(orthogonal in (u, R theta)) by a motion along the mode, which strains no
contact and changes no force. The mechanisms are reported with it.

>>> from derivations import boundary, contacts, lattice
>>> from derivations.symbols import delta11
>>> crystal = lattice.cell("sc")
>>> sol = solve_exact(contacts.network(crystal), boundary.walls(crystal, [-delta11, 0, 0]))
>>> sol.mechanisms.count
6
"""
from dataclasses import dataclass

import numpy as np
import sympy
from sympy import QQ
from sympy.polys.matrices import DomainMatrix

from .. import boundary as _boundary
from .. import contacts, response, stiffness
from ..symbols import K_n, K_t
from .mechanisms import Mechanisms, exact_mechanisms, exact_null_space

__all__ = ["ExactSolution", "is_zero_energy", "solve_exact"]


def _sub(M, rows, cols):
    return M.extract(rows, cols) if rows and cols else DomainMatrix.zeros((len(rows), len(cols)), M.domain)


def _constrained_solve(A, N, rhs):
    """Solve A x = rhs with N^T x = 0 (the columns of N span A's null space).

    One dof per null vector (the pivots of N^T's row echelon form) is held at
    zero, the rest solved (a nonsingular system), and the result projected
    orthogonal to N: the unique solution with N^T x = 0, without the bordered
    system [A N; N^T 0], whose elimination over QQ(K_n, K_t) took minutes.
    """
    k = N.shape[1]
    if k == 0:
        return A.to_field().lu_solve(rhs.to_field())
    n, dom = A.shape[0], A.domain
    _, pivots = N.transpose().to_field().rref()
    keep = [r for r in range(n) if r not in set(pivots)]
    cols = list(range(rhs.shape[1]))
    part = _sub(A, keep, keep).to_field().lu_solve(_sub(rhs.convert_to(dom), keep, cols).to_field())
    scatter = DomainMatrix({row: {r: QQ(1)} for r, row in enumerate(keep)}, (n, len(keep)), QQ)
    x = scatter.convert_to(part.domain) * part  # the solved dofs in place, the held ones zero
    Nf = N.to_field()
    gram = (Nf.transpose() * Nf).to_field()
    proj = Nf * gram.inv() * Nf.transpose()  # rational: the projector onto the null space
    fd = x.domain.unify(proj.domain)
    x = x.convert_to(fd)
    return x - proj.convert_to(fd) * x


@dataclass
class ExactSolution(response.Solution):
    """The exact equilibrium: every dof (translations u, rotations R theta), reactions and mechanisms.

    >>> from derivations import cells
    >>> sol = cells.uniaxial("bcc")
    >>> sol.rotation(0).T, sol.mechanisms.count  # a corner sphere turns
    (Matrix([[0, -sqrt(3)*delta11/6, sqrt(3)*delta11/6]]), 11)
    """

    network: object
    boundary: object
    q: sympy.Matrix  # 6N: u_x, u_y, u_z, R theta_x, R theta_y, R theta_z per sphere
    reactions: dict  # prescribed dof -> force (or moment / R) the boundary exerts on that dof
    mechanisms: Mechanisms

    def translation(self, s):
        return self.q[6 * s:6 * s + 3, 0]

    def rotation(self, s):
        """R theta of sphere s."""
        return self.q[6 * s + 3:6 * s + 6, 0]

    def normal(self, c):
        """Unit normal of contact c, from its sphere i to its sphere j (exact)."""
        g, s = self.network.grid()
        return sympy.Matrix(g[c].tolist()) / s

    def relative_displacement(self, c, rotations=None):
        """Delta of contact c: displacement of j's contact point relative to i's (``stiffness.relative_displacement_operator``).

        ``rotations`` (sphere -> R theta vector) replaces the solved rotations of
        those spheres, to write a contact force with the rotations still unknown.
        """
        i, j = int(self.network.contacts.i[c]), int(self.network.contacts.j[c])
        rotations = rotations or {}
        rot = lambda s: sympy.Matrix(rotations[s]) if s in rotations else self.rotation(s)
        dofs = sympy.Matrix.vstack(self.translation(i), rot(i), self.translation(j), rot(j))
        return (stiffness.relative_displacement_operator(self.normal(c)) * dofs).applyfunc(sympy.expand)

    def tangential_displacement(self, c):
        """The tangential part of Delta of contact c."""
        n, d = self.normal(c), self.relative_displacement(c)
        return (d - n * n.dot(d)).applyfunc(sympy.simplify)

    def contact_force(self, c, rotations=None):
        """Force on sphere i of contact c (weighted): w D Delta (``stiffness.contact_force``), positive along n when stretched."""
        f = stiffness.contact_force(self.normal(c), self.relative_displacement(c, rotations), K_n, K_t)
        return (self.network.exact_weights()[c] * f).applyfunc(sympy.expand)

    def force_on(self, c, sphere, rotations=None):
        """Force of contact c on one of its two spheres."""
        i, j = int(self.network.contacts.i[c]), int(self.network.contacts.j[c])
        if sphere not in (i, j):
            raise ValueError(f"sphere {sphere} is not an end of contact {c} ({i}, {j})")
        f = self.contact_force(c, rotations)
        return f if sphere == i else -f

    def contacts_of(self, sphere):
        """Indices of the active contacts that touch a sphere."""
        return [c for c, (i, j) in enumerate(zip(self.network.contacts.i, self.network.contacts.j)) if sphere in (i, j)]

    def moment_on(self, sphere, rotations=None):
        """Moment over R on a sphere from its contact forces: sum of n_out x f (n_out toward the contact point)."""
        total = sympy.zeros(3, 1)
        for c in self.contacts_of(sphere):
            n = self.normal(c) if sphere == int(self.network.contacts.i[c]) else -self.normal(c)
            total += n.cross(self.force_on(c, sphere, rotations))
        return total.applyfunc(sympy.expand)


def solve_exact(network, boundary):
    """Solve K q = f for the free dofs, with the prescribed ones given and no force on the free ones.

    ``network``: ``contacts.network`` of one of the paper's lattices;
    ``boundary``: walls or an affine boundary (``derivations.boundary``).
    The values are exact rational functions of K_n and K_t.

    >>> from derivations import boundary, contacts, lattice
    >>> from derivations.symbols import delta11
    >>> crystal = lattice.cell("bcc")
    >>> sol = solve_exact(contacts.network(crystal), boundary.walls(crystal, [-delta11, 0, 0], rotation="prohibited"))
    >>> sol.wall_forces()[0]
    -2*delta11*(K_n + 2*K_t)/3
    """
    if not isinstance(network, contacts.ContactNetwork):
        raise ValueError(f"network: expected a contacts.ContactNetwork (contacts.network(packing)), got {type(network).__name__}")
    if not isinstance(boundary, _boundary.Boundary):
        raise ValueError(f"boundary: expected a boundary.Boundary (boundary.walls, affine), got {type(boundary).__name__}")
    if boundary.n_spheres != network.n_spheres:
        raise ValueError(f"boundary is for {boundary.n_spheres} spheres, the network has {network.n_spheres}")
    if boundary.strain is not None:
        raise ValueError("the exact solver takes walls or affine boundaries; a periodic strain needs the sparse solver")
    for k, name in enumerate("xyz"):
        if not any(6 * sphere + k in boundary.prescribed for sphere in range(network.n_spheres)):
            raise ValueError(f"the boundary ({boundary.description}) holds no sphere along {name}, so the whole set is "
                             f"free to translate along {name}: add a wall normal to {name} (boundary.walls), or solve "
                             "with the sparse solver (solve.Problem), which removes such modes")
    _, s = network.grid()
    P = sorted(boundary.prescribed)
    F = boundary.free
    T = [d for d in F if d % 6 < 3]
    Phi = [d for d in F if d % 6 >= 3]
    # prescribed values on the scaled dofs (phi = R theta / s)
    qP = sympy.Matrix([sympy.sympify(boundary.prescribed[d]) / (s if d % 6 >= 3 else 1) for d in P])

    C = stiffness.compatibility_exact(network)
    C_free = _sub(C, list(range(C.shape[0])), F)
    N = exact_null_space(C_free)  # mechanisms, in F coordinates
    K1, K2 = stiffness.assemble_exact(network)

    TP = T + P
    if Phi:
        M = _sub(K2, Phi, Phi)
        Y = _constrained_solve(M, exact_null_space(M), _sub(K2, Phi, TP))  # phi = -Y [u_T; q_P]
    else:
        Y = DomainMatrix.zeros((0, len(TP)), QQ)
    # condensed translation stiffness K* on (T | T+P), linear in K_n, K_t
    K2_cond = _sub(K2, T, TP) - (_sub(K2, T, Phi) * Y if Phi else DomainMatrix.zeros((len(T), len(TP)), QQ))
    Kstar = K1.extract(T, TP).to_Matrix() * K_n + K2_cond.to_Matrix() * K_t if T else sympy.zeros(0, len(TP))
    if T:
        positions = {d: k for k, d in enumerate(F)}
        N_T = DomainMatrix.from_Matrix(N.to_Matrix().extract([positions[d] for d in T], list(range(N.shape[1])))) \
            if N.shape[1] else DomainMatrix.zeros((len(T), 0), QQ)
        if N_T.shape[1]:
            N_T = N_T.transpose().rref()[0]
            N_T = N_T.extract([r for r in range(N_T.shape[0]) if any(N_T.to_Matrix().row(r))], list(range(len(T))))
            N_T = N_T.transpose()
        A = DomainMatrix.from_Matrix(Kstar[:, :len(T)])
        rhs = DomainMatrix.from_Matrix((-Kstar[:, len(T):] * qP).applyfunc(sympy.expand))
        dom = A.domain.unify(rhs.domain)
        uT = _constrained_solve(A.convert_to(dom), N_T, rhs.convert_to(dom)).to_Matrix()
    else:
        uT = sympy.zeros(0, 1)
    phi = -(Y.to_Matrix() * sympy.Matrix.vstack(uT, qP)) if Phi else sympy.zeros(0, 1)

    q = sympy.zeros(6 * network.n_spheres, 1)
    for d, v in zip(T, uT):
        q[d] = sympy.factor(v)
    for d, v in zip(Phi, phi):
        q[d] = sympy.factor(v)
    for d, v in zip(P, qP):
        q[d] = v
    K = K1.to_Matrix() * K_n + K2.to_Matrix() * K_t
    f = (K * q).applyfunc(sympy.factor)
    residual = [f[d] for d in F if f[d] != 0]
    if residual:
        raise RuntimeError(f"equilibrium not satisfied on the free dofs: {residual[:3]}")
    # back from scaled dofs: R theta = s phi, and the generalised force on R theta is (force on phi) / s
    for d in range(3, 6 * network.n_spheres, 6):
        for k in range(3):
            q[d + k] = sympy.factor(q[d + k] * s)
            f[d + k] = sympy.factor(f[d + k] / s)
    mechanisms = exact_mechanisms(C_free, np.array(F, dtype=int), rotation_scale=s)
    return ExactSolution(network=network, boundary=boundary, q=q, reactions={d: f[d] for d in P}, mechanisms=mechanisms)


def is_zero_energy(network, motion):
    """Whether a motion (dof -> value, rotations as R theta) strains no contact: C q = 0.

    >>> from derivations import contacts, lattice
    >>> net = contacts.network(lattice.cell("sc"))
    >>> is_zero_energy(net, {0: 1, 6: 1, 12: 1, 18: 1, 24: 1, 30: 1, 36: 1, 42: 1})  # a rigid translation
    True
    """
    _, s = network.grid()
    q = [sympy.Integer(0)] * (6 * network.n_spheres)
    bad = [d for d in motion if isinstance(d, bool) or not isinstance(d, (int, np.integer)) or not 0 <= d < len(q)]
    if bad:
        raise ValueError(f"motion names dofs {bad[:5]}: the network's dofs are 0 to {len(q) - 1} (6 per sphere)")
    for dof, value in motion.items():
        value = sympy.sympify(value)
        if value.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo):
            raise ValueError(f"motion[{dof}] = {value}: the motion's values must be finite")
        q[dof] = value / (s if dof % 6 >= 3 else 1)
    C = stiffness.compatibility_exact(network).to_Matrix()
    return all(sympy.simplify(x) == 0 for x in C * sympy.Matrix(q))
