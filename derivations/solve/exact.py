"""The exact solver: the equilibrium of a cell of spheres in sympy Rationals, mechanisms found and reported.

The stiffness K = K_n A + K_t B comes from ``stiffness.assemble_exact``, on
the dofs (u, phi) with phi = R theta / s, where every entry is rational. The
rotations enter only through K_t, so they are condensed out with rational
arithmetic (static condensation), and only the free translations need a
solve with K_n and K_t in it.

That solve is univariate. Only displacements are prescribed (no force on a
free dof), so the condensed system K_n (A1 + alpha A2) u_T = -K_n (B1 +
alpha B2) q_P, alpha = K_t / K_n, is homogeneous of degree 1 in (K_n, K_t)
on both sides: u_T is a function of alpha alone (degree 0), and the forces
K q are K_n times such functions. The right-hand side is linear in the
prescribed values, q_P = G m with G rational and m their distinct terms
(delta11, or gamma R sqrt(2), ...; ``_split``), so the solve is of
(A1 + alpha A2) X = -(B1 + alpha B2) G over QQ[alpha], fraction-free, one
column per term; alpha = K_t / K_n and m are put back at the end
(``_Values``). Each value is ``sympy.factor`` of the same rational function
as a solve over QQ(K_n, K_t) gives, and so the same expression.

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
import math
from dataclasses import dataclass

import numpy as np
import sympy
from sympy import QQ, ZZ
from sympy.polys.fields import field
from sympy.polys.matrices import DomainMatrix

from .. import boundary as _boundary
from .. import contacts, response, stiffness
from ..symbols import K_n, K_t
from .mechanisms import Mechanisms, exact_mechanisms, exact_null_space

__all__ = ["ExactSolution", "is_zero_energy", "solve_exact"]


#: alpha = K_t / K_n: the translations are solved over QQ[alpha] (the module's docstring)
_ALPHA = sympy.Dummy("alpha")
_RING = QQ[_ALPHA]


def _sub(M, rows, cols):
    return M.extract(rows, cols) if rows and cols else DomainMatrix.zeros((len(rows), len(cols)), M.domain)


def _pencil(A, B):
    """A + alpha B over QQ[alpha], A and B over QQ."""
    entries = {}
    for M, e in ((A, 0), (B, 1)):
        for r, row in M.to_sdm().items():
            for c, v in row.items():
                entries.setdefault(r, {}).setdefault(c, {})[(e,)] = v
    return DomainMatrix({r: {c: _RING.ring.from_dict(p) for c, p in row.items()} for r, row in entries.items()},
                        A.shape, _RING)


def _integral(M):
    """M over QQ[alpha] with each row times the lcm of its denominators, over ZZ[alpha]: the same equations, whose
    elimination without fractions is faster there (over QQ itself, ``solve_den`` is fastest as it is)."""
    if M.domain == QQ:
        return M
    ring = ZZ[_ALPHA]
    rows = {}
    for r, row in M.to_sdm().items():
        scale = QQ(math.lcm(*(int(c.denominator) for v in row.values() for c in v.coeffs())))
        rows[r] = {k: ring.convert_from(v * scale, M.domain) for k, v in row.items()}
    return DomainMatrix(rows, M.shape, ring)


def _split(values):
    """(G, m): values = G m, G a rational DomainMatrix, m the distinct non-rational parts of the values' terms.

    >>> from sympy.abc import x, y
    >>> G, m = _split(sympy.Matrix([x / 2 + 3 * x * y, 0, sympy.sqrt(2) * y]))
    >>> G.to_Matrix(), m
    (Matrix([
    [1/2, 3, 0],
    [  0, 0, 0],
    [  0, 0, 1]]), [x, x*y, sqrt(2)*y])
    """
    columns, rows = {}, {}
    for r, v in enumerate(values):
        for term in sympy.Add.make_args(sympy.expand(v)):
            c, rest = term.as_coeff_Mul()
            if not c.is_Rational:  # a float coefficient stays in the term, G rational
                c, rest = sympy.Integer(1), term
            if c and rest != 0:
                k = columns.setdefault(rest, len(columns))
                row = rows.setdefault(r, {})
                row[k] = row.get(k, QQ(0)) + QQ(int(c.p), int(c.q))
    rows = {r: {k: c for k, c in row.items() if c} for r, row in rows.items()}
    rows = {r: row for r, row in rows.items() if row}
    if not columns:  # every value zero: one column of zeros
        columns = {sympy.Integer(1): 0}
    return DomainMatrix(rows, (len(values), len(columns)), QQ), list(columns)


class _Values:
    """Expressions from the solve over QQ[alpha]: K_n**power sum_k (c_k / den)(K_t / K_n) m_k, factored (each once)."""

    def __init__(self, terms, den):
        self.z = [sympy.Dummy(f"z{k}") for k in range(len(terms))]
        self.fractions, *_ = field([K_n, K_t, *self.z], QQ)
        self.back, self.den, self.memo, self.rows = dict(zip(self.z, terms)), den, {}, {}

    def factor(self, expr):
        if expr not in self.memo:
            self.memo[expr] = sympy.factor(expr)
        return self.memo[expr]

    def _homogeneous(self, p, shift, k=None):
        """K_n**(deg p + shift) p(K_t / K_n), times z_k (p in QQ[alpha])."""
        d, terms = p.degree(), {}
        for (i,), c in p.terms():
            e = [d - i + shift, i] + [0] * len(self.z)
            if k is not None:
                e[2 + k] = 1
            terms[tuple(e)] = c
        return self.fractions.ring.from_dict(terms)

    def __call__(self, row, power):
        key = (power, tuple(sorted(row.items())))  # symmetric dofs repeat rows
        if key not in self.rows:
            total = self.fractions.zero
            for k, c in row.items():
                p, q = c.cancel(self.den)
                e = power + q.degree() - p.degree()
                total += self.fractions.new(self._homogeneous(p, max(e, 0), k), self._homogeneous(q, max(-e, 0)))
            self.rows[key] = self.factor(total.as_expr().xreplace(self.back))
        return self.rows[key]


def _constrained_solve(A, N, rhs):
    """(X, den): A X / den = rhs with N^T X = 0 (the columns of N span A's null space), den a scalar of A's domain.

    One dof per null vector (the pivots of N^T's row echelon form) is held at
    zero, the rest solved without fractions (``solve_den``, a nonsingular
    system), and the result projected orthogonal to N: the unique solution
    with N^T x = 0, without the bordered system [A N; N^T 0], whose
    elimination over QQ(K_n, K_t) took minutes.
    """
    n = A.shape[0]
    pivots = set(N.transpose().to_field().rref()[1]) if N.shape[1] else set()
    keep = [r for r in range(n) if r not in pivots]
    system = _integral(_sub(A, keep, keep).hstack(_sub(rhs.convert_to(A.domain), keep, list(range(rhs.shape[1])))))
    part, den = system[:, :len(keep)].solve_den(system[:, len(keep):])
    part, den = part.convert_to(A.domain), A.domain.convert_from(den, system.domain)
    x = DomainMatrix({keep[r]: row for r, row in part.to_sdm().items()}, (n, rhs.shape[1]), A.domain)  # held dofs: 0
    if not pivots:
        return x, den
    Nf = N.to_field()
    proj = Nf * (Nf.transpose() * Nf).inv() * Nf.transpose()  # rational: the projector onto the null space
    return x - proj.convert_to(A.domain) * x, den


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
    The values are exact rational functions of K_n and K_t (a prescribed value
    given as a float stays a float coefficient in them: give Rationals or
    symbols for exact results).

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
    n_dofs = 6 * network.n_spheres
    P = sorted(boundary.prescribed)
    F = boundary.free
    T = [d for d in F if d % 6 < 3]
    Phi = [d for d in F if d % 6 >= 3]
    # prescribed values on the scaled dofs (phi = R theta / s), qP = G m: G rational, m the values' distinct terms
    qP = sympy.Matrix([sympy.sympify(boundary.prescribed[d]) / (s if d % 6 >= 3 else 1) for d in P])
    G, terms = _split(qP)

    C = stiffness.compatibility_exact(network)
    C_free = _sub(C, list(range(C.shape[0])), F)
    N = exact_null_space(C_free)  # mechanisms, in F coordinates
    K1, K2 = stiffness.assemble_exact(network)

    TP, nT, k = T + P, len(T), G.shape[1]
    # E: [u_T; q_P] = E [u_T; m]; the condensed rotations phi = -Z [u_T; m] (M Z = K2[Phi, T+P] E)
    E = {r: {r: QQ(1)} for r in range(nT)}
    E.update((nT + r, {nT + c: v for c, v in row.items()}) for r, row in G.to_sdm().items())
    E = DomainMatrix(E, (len(TP), nT + k), QQ)
    if Phi:
        M = _sub(K2, Phi, Phi)
        Z, z = _constrained_solve(M, exact_null_space(M), _sub(K2, Phi, TP) * E)
        Z = Z * (QQ(1) / z)
    else:
        Z = DomainMatrix.zeros((0, nT + k), QQ)
    # the condensed translation stiffness K* E = K_n (K1 + alpha K2_cond) E on (T | T+P), alpha = K_t / K_n
    K1_cond = _sub(K1, T, TP) * E
    K2_cond = _sub(K2, T, TP) * E - _sub(K2, T, Phi) * Z
    if T:
        positions = {d: i for i, d in enumerate(F)}
        N_T = DomainMatrix.from_Matrix(N.to_Matrix().extract([positions[d] for d in T], list(range(N.shape[1])))) \
            if N.shape[1] else DomainMatrix.zeros((nT, 0), QQ)
        if N_T.shape[1]:
            N_T = N_T.transpose().rref()[0]
            N_T = N_T.extract([r for r in range(N_T.shape[0]) if any(N_T.to_Matrix().row(r))], list(range(nT)))
            N_T = N_T.transpose()
        t, m = list(range(nT)), list(range(nT, nT + k))
        A, rhs = _pencil(_sub(K1_cond, t, t), _sub(K2_cond, t, t)), -_pencil(_sub(K1_cond, t, m), _sub(K2_cond, t, m))
        X, den = _constrained_solve(A, N_T, rhs)  # u_T = X(alpha) m / den(alpha)
    else:
        X, den = DomainMatrix.zeros((0, k), _RING), _RING.one
    rows = {T[r]: row for r, row in X.to_sdm().items()}  # every dof: q = Q(alpha) m / den
    rows.update((P[r], {c: den * v for c, v in row.items()}) for r, row in G.to_sdm().items())
    U = X.vstack(DomainMatrix.eye(k, _RING) * den)  # [u_T; m] = U m / den
    rows.update((Phi[r], row) for r, row in (-(Z.convert_to(_RING) * U)).to_sdm().items())
    Q = DomainMatrix(rows, (n_dofs, k), _RING)
    f = (_pencil(K1, K2) * Q).to_sdm()  # K q = K_n f(alpha) m / den
    values = _Values(terms, den)
    residual = [values(f[d], 1) for d in F if f.get(d)]
    if residual:
        raise RuntimeError(f"equilibrium not satisfied on the free dofs: {residual[:3]}")
    q = sympy.zeros(n_dofs, 1)
    Q = Q.to_sdm()
    for d in T + Phi:
        q[d] = values(Q.get(d, {}), 0)
    for d, v in zip(P, qP):
        q[d] = v
    reactions = {d: values(f.get(d, {}), 1) for d in P}
    # back from scaled dofs: R theta = s phi, and the generalised force on R theta is (force on phi) / s
    for d in range(n_dofs):
        if d % 6 >= 3:
            q[d] = values.factor(q[d] * s)
            if d in reactions:
                reactions[d] = values.factor(reactions[d] / s)
    mechanisms = exact_mechanisms(C_free, np.array(F, dtype=int), rotation_scale=s)
    return ExactSolution(network=network, boundary=boundary, q=q, reactions=reactions, mechanisms=mechanisms)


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
