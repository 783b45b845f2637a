"""Contact laws: what each contact of a network resists, as a normal and a tangential sub-model (LAMMPS pair granular).

A law maps a contact network to one normal stiffness k_n, one tangential
stiffness k_t and one normal force f_n (compression positive) per contact, at
the packing's geometry: the linearisation of the DEM's contact forces about
the state the file holds. As in LAMMPS's ``pair_style granular``, a law is a
normal sub-model and a tangential sub-model, each small and named:

- normal: ``Linear`` (``hooke``: k_n = K_n, f_n = K_n delta), ``Hertz``
  (``hertz/material``: k_n = 2 E* a, f_n = (4/3) E* sqrt(R*) delta^(3/2),
  a = sqrt(R* delta)), ``SoftSphere`` (jax-md's ``soft_sphere``, the jamming
  literature's U = eps/A (1 - d/sigma)^A with sigma = R_i + R_j:
  k_n = U'', f_n = -U');
- tangential: ``LinearTangential`` (``linear_history``: k_t = K_t),
  ``Mindlin`` (``mindlin`` with NULL stiffness: k_t = 8 G* a), ``Frictionless``
  (k_t = 0).

Here delta = R_i + R_j - d is the overlap, R* = R_i R_j / (R_i + R_j), and for
two materials E* = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j),
G* = 1 / ((2 - nu_i)/G_i + (2 - nu_j)/G_j) with G = E / (2 (1 + nu)) (LAMMPS's
mixing; two identical materials give E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu))).
A contact the law gives no normal stiffness (no overlap under Hertz or a soft
potential) is removed. ``ContactTable`` reads any other law from a table of
pairs with their k_n and k_t.

Units follow from the coefficients: K_n in force/length gives moduli in
force/area; E in Pa and lengths in m give Pa; eps in energy units gives
energy/length^3.

>>> from derivations import contacts, lattice
>>> net = apply(linear(K_n=2.0, K_t=1.0), contacts.network(lattice.cell("sc")))
>>> net.k_n[:1].tolist(), net.k_t[:1].tolist(), net.law
([2.0], [1.0], 'linear K_n = 2 + K_t = 1')
"""
import math
from dataclasses import dataclass

import numpy as np

from . import contacts, validate
from .coefficients import RATIO_RANGE, STIFFNESS_RANGE, check_ratio, check_scale, of_spheres, per_type

__all__ = ["RATIO_RANGE", "STIFFNESS_RANGE", "ContactLaw", "ContactTable", "Frictionless", "Hertz", "Linear",
           "LinearTangential", "Mindlin", "SoftSphere", "apply", "check_ratio", "check_scale", "hertz_mindlin", "linear",
           "soft_sphere", "tangential_ratio"]

def _pair_values(network, value, name):
    v = of_spheres(value, network.packing, name)
    return v[network.contacts.i], v[network.contacts.j]


def _effective_radius(network):
    r = network.packing.radii
    a, b = r[network.contacts.i], r[network.contacts.j]
    return a * b / (a + b)


@dataclass(frozen=True)
class Linear:
    """The linear normal spring (LAMMPS ``hooke``): k_n = K_n, and the preload f_n = K_n delta of an overlap.

    >>> Linear(2.0).name
    'linear K_n = 2'
    """

    K_n: float = 1.0
    #: A pair inside the contact tolerance with a gap (d > R_i + R_j) is a spring of this law (the book's rule).
    springs_at_gaps = True

    def __post_init__(self):
        check_scale(self.K_n, "K_n", fix="the normal contact stiffness, force/length")

    @property
    def name(self):
        return f"linear K_n = {self.K_n:g}"

    def normal(self, network):
        """(k_n, f_n) of each contact.

        >>> from derivations import contacts, lattice
        >>> Linear(2.0).normal(contacts.network(lattice.cell("sc")))[0][:2].tolist()
        [2.0, 2.0]
        """
        k = np.full(len(network), float(self.K_n))
        return k, k * np.clip(network.overlaps, 0.0, None)


@dataclass(frozen=True)
class Hertz:
    """The Hertz normal contact of elastic spheres (LAMMPS ``hertz/material``): k_n = 2 E* a, f_n = (4/3) E* a delta.

    ``young`` E (Pa) and ``poisson`` nu: one each, or a dict per LAMMPS sphere type.

    >>> from derivations import contacts, lattice
    >>> round(float(Hertz(70e9, 0.2).effective_young(contacts.network(lattice.cell("sc")))[0]) / 1e9, 6)  # E/(2(1-nu^2))
    36.458333
    """

    young: object
    poisson: object

    def __post_init__(self):
        object.__setattr__(self, "young", per_type(self.young, "young", *STIFFNESS_RANGE,
                                                    "Young's modulus E of the grains (Pa), within the stiffness range"))
        object.__setattr__(self, "poisson", per_type(self.poisson, "poisson", -1, 0.5,
                                                      "the grains' Poisson's ratio, -1 < nu < 1/2"))

    @property
    def name(self):
        return f"hertz/material E = {self.young}, nu = {self.poisson}"

    def effective_young(self, network):
        """E* of each contact."""
        (Ei, Ej), (ni, nj) = _pair_values(network, self.young, "young"), _pair_values(network, self.poisson, "poisson")
        return 1 / ((1 - ni**2) / Ei + (1 - nj**2) / Ej)

    def effective_shear(self, network):
        """G* of each contact, G = E / (2 (1 + nu)) of each grain."""
        (Ei, Ej), (ni, nj) = _pair_values(network, self.young, "young"), _pair_values(network, self.poisson, "poisson")
        Gi, Gj = Ei / (2 * (1 + ni)), Ej / (2 * (1 + nj))
        return 1 / ((2 - ni) / Gi + (2 - nj) / Gj)

    def contact_radius(self, network):
        """a = sqrt(R* delta) of each contact (0 where the spheres do not overlap)."""
        return np.sqrt(_effective_radius(network) * np.clip(network.overlaps, 0.0, None))

    def normal(self, network):
        """(k_n, f_n) of each contact: zero without an overlap.

        >>> from derivations.spheres import packing
        >>> from derivations import contacts
        >>> pair = contacts.network(packing([[0, 0, 0], [1.98, 0, 0]], 1.0, periodic=False))  # delta = 0.02
        >>> k, f = Hertz(1.0, 0.0).normal(pair)  # E* = 1/2, R* = 1/2, a = 0.1
        >>> round(float(k[0]), 12), round(float(f[0]), 12)
        (0.1, 0.001333333333)
        """
        E, a = self.effective_young(network), self.contact_radius(network)
        return 2 * E * a, (4 / 3) * E * a * np.clip(network.overlaps, 0.0, None)


@dataclass(frozen=True)
class SoftSphere:
    """The soft-sphere potential U = eps/A (1 - d/sigma)^A for d < sigma = R_i + R_j (jax-md ``soft_sphere``).

    k_n = U''(d) = eps (A - 1) / sigma^2 (1 - d/sigma)^(A - 2) and f_n = -U'(d) =
    eps / sigma (1 - d/sigma)^(A - 1); A = 2 is the harmonic potential, 5/2 the Hertzian.

    >>> from derivations.spheres import packing
    >>> from derivations import contacts
    >>> pair = contacts.network(packing([[0, 0, 0], [1.9, 0, 0]], 1.0, periodic=False))
    >>> [round(float(v[0]), 12) for v in SoftSphere(1.0, 2.0).normal(pair)]  # eps / sigma^2, eps (1 - d/sigma) / sigma
    [0.25, 0.025]
    """

    epsilon: float = 1.0
    exponent: float = 2.0

    def __post_init__(self):
        check_scale(self.epsilon, "epsilon", fix="the energy scale of the soft potential")
        validate.real(self.exponent, "exponent", low=1, low_open=True, high=100,
                      fix="the soft potential's exponent A > 1 (2 harmonic, 2.5 Hertzian)")

    @property
    def name(self):
        return f"soft-sphere eps = {self.epsilon:g}, A = {self.exponent:g}"

    def normal(self, network):
        """(k_n, f_n) of each contact: zero where d >= sigma."""
        sigma = network.packing.radii[network.contacts.i] + network.packing.radii[network.contacts.j]
        gap = 1 - network.contacts.lengths / sigma
        A, eps = float(self.exponent), float(self.epsilon)
        k, f, on = np.zeros(len(gap)), np.zeros(len(gap)), gap > 0
        k[on] = eps * (A - 1) / sigma[on] ** 2 * gap[on] ** (A - 2)
        f[on] = eps / sigma[on] * gap[on] ** (A - 1)
        return k, f


@dataclass(frozen=True)
class LinearTangential:
    """The linear tangential spring (LAMMPS ``linear_history``, no slip): k_t = K_t.

    >>> LinearTangential(0.5).name
    'K_t = 0.5'
    """

    K_t: float = 1.0

    def __post_init__(self):
        if self.K_t != 0:
            check_scale(self.K_t, "K_t", fix="the tangential contact stiffness, force/length (0: frictionless)")

    @property
    def name(self):
        return f"K_t = {self.K_t:g}"

    def tangential(self, network, normal):
        return np.full(len(network), float(self.K_t))


@dataclass(frozen=True)
class Mindlin:
    """Mindlin's tangential stiffness of a Hertz contact, no slip (LAMMPS ``tangential mindlin NULL``): k_t = 8 G* a.

    >>> Mindlin().name
    'mindlin'
    """

    @property
    def name(self):
        return "mindlin"

    def tangential(self, network, normal):
        if not isinstance(normal, Hertz):
            raise ValueError("the Mindlin tangential stiffness needs the Hertz normal model (its E, nu and contact radius)")
        return 8 * normal.effective_shear(network) * normal.contact_radius(network)


@dataclass(frozen=True)
class Frictionless:
    """No tangential stiffness (k_t = 0): frictionless contacts; the rotations then carry no stiffness.

    >>> Frictionless().name
    'frictionless'
    """

    @property
    def name(self):
        return "frictionless"

    def tangential(self, network, normal):
        return np.zeros(len(network))


@dataclass(frozen=True)
class ContactLaw:
    """A normal and a tangential sub-model (``apply`` gives a network their stiffnesses).

    >>> hertz_mindlin(young=70e9, poisson=0.2).name
    'hertz/material E = 70000000000.0, nu = 0.2 + mindlin'
    """

    normal: object
    tangential: object

    def __post_init__(self):
        if not hasattr(self.normal, "normal"):
            raise ValueError(f"normal = {self.normal!r}: a normal sub-model (laws.Linear, Hertz, SoftSphere)")
        if not hasattr(self.tangential, "tangential"):
            raise ValueError(f"tangential = {self.tangential!r}: a tangential sub-model (laws.LinearTangential, Mindlin, "
                             "Frictionless)")

    @property
    def name(self):
        return f"{self.normal.name} + {self.tangential.name}"

    @property
    def frictionless(self):
        return isinstance(self.tangential, Frictionless)


@dataclass(frozen=True)
class ContactTable:
    """Any other law: a table of pairs (sphere indices i, j, from 0) with their k_n and k_t (and f_n, or zeros).

    Contacts of the network the table does not name are removed; a pair the
    table names that is not a contact is an error.

    >>> from derivations import contacts, lattice
    >>> table = ContactTable([[0, 1]], [2.0], [1.0])
    >>> len(apply(table, contacts.network(lattice.cell("sc"))))
    1
    """

    pairs: object
    k_n: object
    k_t: object
    f_n: object = None
    source: str = "a contact table"

    def __post_init__(self):
        pairs = np.asarray(self.pairs)
        if pairs.ndim != 2 or pairs.shape[1] != 2 or (pairs.size and pairs.dtype.kind not in "iu"):
            raise ValueError(f"pairs: one (i, j) pair of sphere indices per row is needed, got shape {pairs.shape}")
        m = len(pairs)
        for name in ("k_n", "k_t", "f_n"):
            value = getattr(self, name)
            if value is None:
                continue
            value = validate.finite_array(value, name, shape=(m,), fix=f"one {name} per pair of the table")
            if name != "f_n" and np.any(value < 0):
                raise ValueError(f"{name}: the stiffnesses must be >= 0; pair {int(np.argmax(value < 0))} has {value.min()}")
            object.__setattr__(self, name, value)
        object.__setattr__(self, "pairs", pairs.astype(np.int64))

    @property
    def name(self):
        return f"per-contact table ({self.source})"

    @property
    def frictionless(self):
        return not np.any(self.k_t)


def linear(*, K_n=1.0, K_t=None, alpha=None):
    """The book's linear law: a normal spring K_n and a tangential spring K_t = alpha K_n (default alpha = 1).

    >>> linear(K_n=2.0, alpha=0.5).name
    'linear K_n = 2 + K_t = 1'
    """
    if K_t is not None and alpha is not None:
        raise ValueError("give K_t or alpha = K_t / K_n, not both")
    K_n = check_scale(K_n, "K_n", fix="the normal contact stiffness, force/length")
    if K_t is None:
        K_t = K_n * (1.0 if alpha is None else check_ratio(alpha))
    else:
        K_t = validate.real(K_t, "K_t", low=0, fix="the tangential contact stiffness, force/length (0: frictionless)")
        check_ratio(K_t / K_n, "K_t / K_n")
    return ContactLaw(Linear(K_n), LinearTangential(K_t) if K_t > 0 else Frictionless())


def hertz_mindlin(*, young, poisson):
    """Hertz-Mindlin without slip (LAMMPS ``hertz/material E 0 nu tangential mindlin NULL``): E and nu of the grains.

    >>> law = hertz_mindlin(young=1.0, poisson=0.0)
    >>> law.normal.young, law.tangential.name
    (1.0, 'mindlin')
    """
    return ContactLaw(Hertz(young, poisson), Mindlin())


def soft_sphere(*, epsilon=1.0, exponent=2.0):
    """Frictionless soft spheres, U = eps/A (1 - d/sigma)^A (jax-md ``soft_sphere``; A = 2 harmonic).

    >>> soft_sphere().name
    'soft-sphere eps = 1, A = 2 + frictionless'
    """
    return ContactLaw(SoftSphere(epsilon, exponent), Frictionless())


def apply(law, network):
    """The network with the law's k_n, k_t and f_n per contact; a contact the law gives no normal stiffness removed.

    >>> from derivations import contacts
    >>> from derivations.spheres import packing
    >>> touching = contacts.network(packing([[0, 0, 0], [2, 0, 0]], 1.0, periodic=False))  # d = R_i + R_j: delta = 0
    >>> len(apply(linear(), touching)), len(apply(hertz_mindlin(young=1.0, poisson=0.0), touching))
    (1, 0)
    """
    if not isinstance(network, contacts.ContactNetwork):
        raise ValueError(f"network: expected a contacts.ContactNetwork (contacts.network(packing)), got "
                         f"{type(network).__name__}")
    if isinstance(law, ContactTable):
        return _from_table(law, network)
    if not isinstance(law, ContactLaw):
        raise ValueError(f"law = {law!r}: a laws.ContactLaw (laws.linear, hertz_mindlin, soft_sphere) or laws.ContactTable")
    k_n, f_n = law.normal.normal(network)
    k_t = law.tangential.tangential(network, law.normal)
    keep = k_n > 0
    return network.with_law(k_n=k_n, k_t=k_t, f_n=f_n, law=law.name, keep=None if keep.all() else keep)


def _from_table(table, network):
    c = network.contacts
    index = {(int(i), int(j)): k for k, (i, j) in enumerate(zip(c.i, c.j))}
    m = len(network)
    k_n, k_t, f_n = np.zeros(m), np.zeros(m), np.zeros(m)
    for row, (i, j) in enumerate(table.pairs.tolist()):
        k = index.get((i, j), index.get((j, i)))
        if k is None:
            raise ValueError(f"{table.source}: row {row} names spheres {i} and {j}, which are not in contact "
                             f"(d > (R_i + R_j)(1 + tol)): every pair of the table must be a contact of the packing")
        k_n[k], k_t[k] = table.k_n[row], table.k_t[row]
        f_n[k] = 0.0 if table.f_n is None else table.f_n[row]
    keep = k_n > 0
    return network.with_law(k_n=k_n, k_t=k_t, f_n=f_n, law=table.name, keep=None if keep.all() else keep)


def tangential_ratio(network):
    """alpha of a network: sum k_t / sum k_n (the law's K_t / K_n when it is uniform; 2(1 - nu)/(2 - nu) for
    Hertz-Mindlin of one material).

    >>> from derivations import contacts, lattice
    >>> tangential_ratio(apply(linear(alpha=0.5), contacts.network(lattice.cell("sc"))))
    0.5
    """
    total = float(np.sum(network.weights * network.k_n))
    return float(np.sum(network.weights * network.k_t)) / total if total > 0 else math.nan

