"""The sphere set at the top of the road: a ``Packing``, validated once, that every stage takes.

A packing is its centres, one radius per sphere, its cell and whether the
cell is periodic, its walls (for a packing between walls), the relative
contact tolerance, and where it came from. It is frozen: a stage reads it and
never writes into it. It is made by the lattice builders (``lattice.cell``,
``array``, ``unit_cell``: a ``lattice.Crystal``, a packing that also knows
its lattice), by the random specimens (``packing.specimen_packing``) and by
every file reader (``packing_moduli.read_packing``), and checked once, when it
is made: finite centres, positive radii, a non-degenerate right-handed cell,
no two centres at one point, no pair overlapping by half its radii sum,
centres inside the walls.

Two things are found once, when it is made, by the functions of ``geometry``
(re-exported here):

- its ``contacts``: the pairs with centre distance d <= (R_i + R_j)(1 + tol),
  each once, i < j (a sphere and its own periodic image once, with the image
  shift whose first nonzero component is positive), in the order of (i, j),
  by the one neighbour search ``neighbour_pairs`` (a ``reordered`` packing
  keeps its contacts in the order they had);
- its ``walls``: for a packing between walls, which spheres are on each
  (``wall_masks``: a centre within R (1 + tol) of a container's face, so the
  sphere touches or overlaps the wall).

>>> p = packing([[1, 1, 1], [3, 1, 1]], [1, 1], cell=[4, 2, 2], periodic=False)
>>> len(p), p.contacts.i.tolist(), p.contacts.branch.tolist(), p.walls.masks[:, 0].tolist()
(2, [0], [[2.0, 0.0, 0.0]], [[True, False], [False, True]])
"""
import dataclasses
import functools
import numbers
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
from .geometry import neighbour_pairs, wall_masks

__all__ = ["CONTACT_TOLERANCE", "Contacts", "Packing", "Walls", "check_tolerance", "neighbour_pairs", "packing",
           "wall_masks"]

#: The relative contact tolerance: a contact wherever d <= (R_i + R_j)(1 + tol); a sphere on a wall within R (1 + tol).
CONTACT_TOLERANCE = 1e-6


def check_tolerance(tol):
    """The relative contact tolerance as a float, 0 < tol < 0.5, else ValueError.

    >>> check_tolerance(1e-6)
    1e-06
    >>> check_tolerance(0.5)
    Traceback (most recent call last):
    ...
    ValueError: contact tolerance tol = 0.5 must satisfy 0 < tol < 0.5 (a relative tolerance on R_i + R_j, e.g. 1e-6)
    """
    if isinstance(tol, bool) or not isinstance(tol, numbers.Real) or not (0 < tol < 0.5):
        raise ValueError(f"contact tolerance tol = {tol!r} must satisfy 0 < tol < 0.5 (a relative tolerance on "
                         "R_i + R_j, e.g. 1e-6)")
    return float(tol)


@dataclass(frozen=True)
class Contacts:
    """Contacts (i, j) with the branch vector from centre i to centre j (the periodic image of j that touches i).

    >>> c = Contacts(i=np.array([0]), j=np.array([1]), branch=np.array([[0.0, 0.0, 2.0]]))
    >>> len(c), c.normals.tolist(), c.lengths.tolist()
    (1, [[0.0, 0.0, 1.0]], [2.0])
    """

    i: np.ndarray
    j: np.ndarray
    branch: np.ndarray

    def __len__(self):
        return len(self.i)

    @property
    def lengths(self):
        """Centre distances |l|, (m,)."""
        return np.linalg.norm(self.branch, axis=1)

    @property
    def normals(self):
        """Unit normals from i to j, (m, 3)."""
        return self.branch / np.linalg.norm(self.branch, axis=1, keepdims=True)

    def select(self, keep, *, index=None):
        """The contacts where ``keep`` is True, their spheres renumbered by ``index`` (old -> new) if given; a pair
        the new numbers turn round is written (j, i) with its branch reversed, so that i < j still.

        >>> c = Contacts(i=np.array([0, 1]), j=np.array([1, 2]), branch=np.eye(3)[:2])
        >>> c.select(np.array([False, True]), index=np.array([-1, 0, 1])).i.tolist()
        [0]
        >>> c.select(np.array([True, False]), index=np.array([1, 0, 2])).branch.tolist()  # sphere 1 is now 0: 0 -> 1
        [[-1.0, 0.0, 0.0]]
        """
        keep = np.asarray(keep, bool)
        i, j, branch = self.i[keep], self.j[keep], self.branch[keep]
        if index is not None:
            i, j = index[i], index[j]
            turned = i > j
            if turned.any():
                i, j = np.where(turned, j, i), np.where(turned, i, j)
                branch = np.where(turned[:, None], -branch, branch)
        return Contacts(i=i, j=j, branch=branch)


@dataclass(frozen=True, eq=False)
class Walls:
    """Frictionless walls: their planes (3 axes x low, high) and the spheres on each, masks (N, 3, 2).

    >>> w = packing([[1, 1, 1], [3, 1, 1]], [1, 1], cell=[4, 2, 2], periodic=False).walls
    >>> w.planes[0].tolist(), w.on_wall().tolist()
    ([0.0, 4.0], [5, 5])
    """

    planes: np.ndarray
    masks: np.ndarray

    def on_wall(self):
        """How many walls each sphere touches, (N,).

        >>> packing([[1, 1, 1]], [1], cell=[2, 2, 2], periodic=False).walls.on_wall().tolist()
        [6]
        """
        return self.masks.sum(axis=(1, 2))


def _frozen(a, dtype=float):
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Packing:
    """A set of spheres, validated once: what every stage of the road takes (``packing`` builds one).

    ``positions`` (N, 3) and ``radii`` (N,); ``cell`` (3, 3), rows the edge
    vectors (the periodic box, or the container whose faces are the walls;
    zeros for walls tangent to the outermost spheres); ``periodic``; ``walls``
    (``Walls``, for a packing between walls; None when periodic); ``tol``;
    ``name``; ``source`` (the file read, or None); ``arrays``: per-sphere
    data a file gave (LAMMPS ``id`` and ``type``); ``meta``: what else is
    known of where it came from (read, never used to choose an algorithm).

    >>> p = packing([[0, 0, 0], [2, 0, 0]], [1.0, 1.0], cell=np.diag([8.0, 8.0, 8.0]), periodic=True)
    >>> p.n_spheres, p.R, p.volume, len(p.contacts), p.walls is None
    (2, 1.0, 512.0, 1, True)
    """

    positions: np.ndarray
    radii: np.ndarray
    cell: np.ndarray
    periodic: bool
    walls: Walls = None
    tol: float = CONTACT_TOLERANCE
    name: str = ""
    source: str = None
    arrays: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        set_ = functools.partial(object.__setattr__, self)
        set_("positions", _frozen(self.positions))
        set_("radii", _frozen(self.radii))
        set_("cell", _frozen(self.cell))
        set_("arrays", MappingProxyType({k: _frozen(v, None) for k, v in dict(self.arrays).items()}))
        set_("meta", MappingProxyType(dict(self.meta)))
        set_("tol", check_tolerance(self.tol))
        _validate(self)

    def __len__(self):
        return len(self.positions)

    @property
    def n_spheres(self):
        return len(self.positions)

    @property
    def R(self):
        """The mean radius: the length scale of the dofs (u, R theta) in reports."""
        return float(np.mean(self.radii))

    @property
    def volume(self):
        """The cell's volume (periodic), or the volume between the walls."""
        if self.periodic:
            diagonal = np.diag(self.cell)
            orthogonal = not np.count_nonzero(self.cell - np.diag(diagonal))
            return float(np.prod(diagonal)) if orthogonal else float(abs(np.linalg.det(self.cell)))
        return float(np.prod(self.walls.planes[:, 1] - self.walls.planes[:, 0]))

    def sphere_name(self, s):
        """'sphere s' with the file's id when it has one: 'sphere 3 (id 17)'.

        >>> packing([[1, 1, 1]], [1], cell=[2, 2, 2], periodic=False, arrays={"id": [17]}).sphere_name(0)
        'sphere 0 (id 17)'
        """
        ids = self.arrays.get("id")
        return f"sphere {s}" + (f" (id {int(ids[s])})" if ids is not None else "")

    @functools.cached_property
    def contacts(self):
        """The touching pairs: d <= (R_i + R_j)(1 + tol) (``neighbour_pairs``), as ``Contacts``."""
        i, j, branch = neighbour_pairs(self.positions, self.radii * (1 + self.tol), cell=self.cell, periodic=self.periodic)
        return Contacts(i=i, j=j, branch=branch)

    def to_atoms(self):
        """The packing as ase Atoms (for ase's writers and OVITO): a per-atom ``radii`` array, the cell, pbc.

        >>> a = packing([[1, 1, 1]], 0.5, cell=[2, 2, 2], periodic=True).to_atoms()
        >>> a.arrays["radii"].tolist(), a.pbc.tolist()
        ([0.5], [True, True, True])
        """
        from ase import Atoms

        atoms = Atoms("X" * len(self), positions=self.positions, cell=self.cell, pbc=self.periodic)
        atoms.arrays["radii"] = np.array(self.radii)
        for name, values in self.arrays.items():
            atoms.arrays[name] = np.array(values)
        return atoms

    def repeat(self, reps):
        """The periodic packing tiled reps = (a, b, c) times along its cell vectors (or n times each): a supercell.

        >>> p = packing([[0.5, 0.5, 0.5]], 0.5, cell=[1, 1, 1], periodic=True).repeat(2)
        >>> len(p), p.cell.diagonal().tolist(), len(p.contacts)
        (8, [2.0, 2.0, 2.0], 24)
        """
        if not self.periodic:
            raise ValueError("only a periodic packing tiles: a packing between walls has no images")
        reps = np.broadcast_to(np.asarray(reps), (3,))
        if reps.dtype.kind not in "iu" or np.any(reps < 1):
            raise ValueError(f"reps = {reps.tolist()}: whole numbers >= 1 along each cell vector")
        shifts = np.array([(a, b, c) for a in range(reps[0]) for b in range(reps[1]) for c in range(reps[2])], float)
        x = (shifts @ self.cell)[:, None, :] + self.positions[None, :, :]
        copies = len(shifts)
        return dataclasses.replace(self, positions=x.reshape(-1, 3), radii=np.tile(self.radii, copies),
                                   cell=self.cell * reps[:, None], arrays={k: np.tile(v, copies) for k, v in
                                                                           self.arrays.items()},
                                   name=f"{self.name} x {'x'.join(map(str, reps.tolist()))}".strip())

    def subset(self, keep, *, name=None):
        """The packing of the spheres ``keep`` (indices, increasing), their walls and their contacts kept.

        No new search: the contacts are this packing's among the kept spheres.

        >>> p = packing([[1, 1, 1], [3, 1, 1], [5, 1, 1]], [1, 1, 1], cell=[6, 2, 2], periodic=False)
        >>> q = p.subset([1, 2])
        >>> len(q), q.contacts.i.tolist(), q.contacts.j.tolist(), q.walls.masks[:, 0].tolist()
        (2, [0], [1], [[False, False], [False, True]])
        """
        return self._taken(np.unique(np.asarray(keep, np.int64)), name)

    def reordered(self, order, *, name=None):
        """The same packing with its spheres numbered in ``order`` (a permutation: new sphere k is old ``order[k]``).

        >>> p = packing([[1, 1, 1], [3, 1, 1], [5, 1, 1]], [1, 1, 1], cell=[6, 2, 2], periodic=False)
        >>> q = p.reordered([2, 0, 1])
        >>> q.positions[:, 0].tolist(), q.contacts.i.tolist(), q.contacts.j.tolist()
        ([5.0, 1.0, 3.0], [1, 0], [2, 2])
        """
        order = np.asarray(order)
        missing = np.setdiff1d(np.arange(len(self)), order) if order.dtype.kind in "iu" else np.arange(len(self))
        if order.shape != (len(self),) or order.dtype.kind not in "iu" or len(missing):
            raise ValueError(f"order must be a permutation of the {len(self)} spheres' indices 0..{len(self) - 1} "
                             f"(each once), got shape {order.shape}, dtype {order.dtype}"
                             + (f", without sphere {int(missing[0])}" if len(missing) else ""))
        return self._taken(order.astype(np.int64), name)

    def _taken(self, keep, name):
        """The packing of the spheres ``keep`` (distinct indices), numbered in that order, their walls and contacts."""
        index = -np.ones(len(self), np.int64)
        index[keep] = np.arange(len(keep))
        c = self.contacts
        pairs = c.select((index[c.i] >= 0) & (index[c.j] >= 0), index=index)
        walls = None if self.walls is None else Walls(self.walls.planes, self.walls.masks[keep])
        out = object.__new__(type(self))
        for f in self.__dataclass_fields__:
            object.__setattr__(out, f, getattr(self, f))
        object.__setattr__(out, "positions", _frozen(self.positions[keep]))
        object.__setattr__(out, "radii", _frozen(self.radii[keep]))
        object.__setattr__(out, "walls", walls)
        object.__setattr__(out, "arrays", MappingProxyType({k: _frozen(v[keep], None) for k, v in self.arrays.items()}))
        object.__setattr__(out, "name", self.name if name is None else name)
        out.__dict__["contacts"] = pairs  # the cached property's value: no second search
        return out


def _validate(p):
    """The checks a packing passes once, when it is made; a ValueError names the sphere and the fix."""
    x, r, cell = p.positions, p.radii, p.cell
    if x.ndim != 2 or x.shape[1:] != (3,):
        raise ValueError(f"positions have shape {x.shape}: one centre (x, y, z) per sphere is needed")
    n = len(x)
    if n == 0:
        raise ValueError("the packing holds no spheres: there is nothing to solve")
    if r.shape != (n,):
        raise ValueError(f"{r.size} radii for {n} spheres: one radius per sphere is needed")
    bad = np.flatnonzero(~np.isfinite(x).all(axis=1))
    if bad.size:
        raise ValueError(f"{p.sphere_name(int(bad[0]))} has a centre that is not finite: {x[bad[0]].tolist()}")
    bad = np.flatnonzero(~(np.isfinite(r) & (r > 0)))
    if bad.size:
        raise ValueError(f"{p.sphere_name(int(bad[0]))} has radius {float(r[bad[0]])!r}: radii must be finite and > 0")
    if cell.shape != (3, 3) or not np.isfinite(cell).all():
        raise ValueError(f"the cell must be 3 x 3 finite numbers (rows the edge vectors); got {cell.tolist()}")
    if not isinstance(p.periodic, (bool, np.bool_)):
        raise ValueError(f"periodic = {p.periodic!r} must be True or False")
    object.__setattr__(p, "periodic", bool(p.periodic))
    for name, a in p.arrays.items():
        if len(a) != n:
            raise ValueError(f"per-sphere array {name!r} has {len(a)} entries for {n} spheres")
    if p.periodic or np.any(cell):
        det = float(np.linalg.det(cell))
        scale = float(np.prod(np.linalg.norm(cell, axis=1)))
        what = "periodic cell" if p.periodic else "container (the cell, whose faces are the walls)"
        if not abs(det) > 1e-12 * scale:
            raise ValueError(f"the {what} is degenerate (cell {cell.tolist()}, volume {det:.6g}): give three edge "
                             "vectors that span a volume")
        if det < 0:
            raise ValueError(f"the {what} is left-handed (cell {cell.tolist()}, det {det:.6g} < 0): reverse one edge "
                             "vector or swap two, so that a . (b x c) > 0")
    if p.periodic:
        if p.walls is not None:
            raise ValueError("a periodic packing has no walls: give walls=None")
        big = int(np.argmax(r))
        # before the search, which would look through ~R^3/V images: by Minkowski's theorem a ball of volume
        # 4/3 pi R^3 > 8 V holds a lattice vector v != 0 with |v| < R, an overlap beyond half (refused below)
        if float(r[big]) > (6 * abs(det) / np.pi) ** (1 / 3):
            raise ValueError(f"{p.sphere_name(big)} has radius {float(r[big]):.6g}, too large for the periodic cell "
                             f"(volume {abs(det):.6g}): it overlaps its own periodic images by more than half its "
                             "radius; were diameters given as radii, lengths in other units, or is the cell wrong?")
    else:
        _check_walls(p)
    c = p.contacts  # the one search, which also finds the overlaps refused below
    d, reach = c.lengths, r[c.i] + r[c.j]
    close = np.flatnonzero(d < 0.5 * reach)
    if close.size:
        k = close[int(np.argmin(d[close] / reach[close]))]
        a, b = int(c.i[k]), int(c.j[k])
        ids = p.arrays.get("id")
        name = (lambda s: f"{s} (id {int(ids[s])})") if ids is not None else str
        names = f"spheres {name(a)} and {name(b)}" if a != b else f"{p.sphere_name(a)} and its own periodic image"
        if d[k] <= 1e-9 * reach[k]:
            raise ValueError(f"{names} have their centres at one point {x[a].round(9).tolist()}: a sphere given twice?")
        raise ValueError(f"{names} overlap by more than half their radii sum: centre distance {d[k]:.6g} < "
                         f"(R_i + R_j)/2 = {reach[k] / 2:.6g}; were diameters given as radii, or lengths in other units?")


def _check_walls(p):
    """A walled packing: walls given, or made from the container (the cell's faces) or the outermost spheres."""
    x, r = p.positions, p.radii
    if p.walls is None:
        if np.any(p.cell):
            if np.count_nonzero(p.cell - np.diag(np.diag(p.cell))):
                raise ValueError(f"the walls of a packing are the faces of its container, which must be an orthogonal "
                                 f"box; got cell {p.cell.round(6).tolist()}")
            planes = np.stack([np.zeros(3), np.diag(p.cell)], axis=1)
        else:
            planes = np.stack([(x - r[:, None]).min(axis=0), (x + r[:, None]).max(axis=0)], axis=1)
        masks = wall_masks(x, planes, r * (1 + p.tol))  # the container's faces: touching within R (1 + tol)
        object.__setattr__(p, "walls", Walls(_frozen(planes), _frozen(masks, bool)))
    w = p.walls
    if not isinstance(w, Walls) or w.planes.shape != (3, 2) or w.masks.shape != (len(x), 3, 2):
        raise ValueError(f"walls: expected spheres.Walls with planes (3, 2) and masks ({len(x)}, 3, 2)")
    outside = np.flatnonzero(((x < w.planes[:, 0]) | (x > w.planes[:, 1])).any(axis=1))
    if outside.size:
        s = int(outside[0])
        raise ValueError(f"{len(outside)} sphere centres lie outside the walls, e.g. {p.sphere_name(s)} at "
                         f"{x[s].round(6).tolist()} (walls {w.planes.round(6).tolist()}): the container is smaller "
                         "than the packing (a wrong box, or lengths in other units?)")


def packing(positions, radii, *, cell=None, periodic, walls=None, tol=CONTACT_TOLERANCE, name="", source=None,
            arrays=None, meta=None):
    """A checked ``Packing`` from centres and radii (periodic centres are wrapped into the cell).

    ``radii``: one per sphere, or one number for all; ``cell``: 3 edge
    vectors (rows), or 3 lengths of an orthogonal box; ``periodic``: the cell
    is the periodic box (True) or the container whose faces are the walls
    (False; no cell: walls tangent to the outermost spheres); ``walls``: a
    ``Walls`` to use instead.

    >>> p = packing([[0.5, 0.5, 0.5]], 0.5, cell=[1, 1, 1], periodic=True)
    >>> len(p.contacts), p.contacts.lengths.tolist()  # the sphere touches its six images, three pairs of them
    (3, [1.0, 1.0, 1.0])
    """
    x = np.array(positions, float)
    if x.ndim != 2 or x.shape[1:] != (3,):
        raise ValueError(f"positions have shape {x.shape}: one centre (x, y, z) per sphere is needed")
    r = np.array(radii, float)
    if r.ndim == 0:
        r = np.full(len(x), float(r))
    c = np.zeros((3, 3)) if cell is None else np.array(cell, float)
    if c.shape == (3,):
        c = np.diag(c)
    if periodic is True and c.shape == (3, 3) and np.isfinite(c).all() and np.isfinite(x).all() and len(x):
        try:
            s = np.linalg.solve(c.T, x.T).T
        except np.linalg.LinAlgError:
            s = None  # degenerate: refused by the checks
        if s is not None:  # only the centres outside the cell move (by cell vectors); the others keep every bit
            outside = np.flatnonzero(((s < 0) | (s >= 1)).any(axis=1))
            if outside.size:
                x[outside] -= np.floor(s[outside]) @ c
    return Packing(x, r, c, periodic, walls=walls, tol=tol, name=name, source=source, arrays=arrays or {},
                   meta=meta or {})
