"""The boundary stage: which degrees of freedom are prescribed, and where the reported forces act.

Every sphere has six degrees of freedom, (u_x, u_y, u_z, R theta_x, R theta_y,
R theta_z); dof 6 s + k is component k of sphere s. A ``Boundary`` prescribes
some of them (a value each, sympy or float) and leaves the rest free; it also
records how the response is read: the spheres whose reactions make the wall
force on each high face (``wall_mask``), an imposed mean strain for a
periodic cell, and, for a mirror octant, the factors back to the whole array.

- ``walls``: frictionless rigid walls through the outer centres (Section 2.1);
- ``affine``: boundary spheres moved affinely (the shear states of Section 2.3);
- ``periodic``: a periodic cell under a mean strain (the bulk material);
- ``octant``: a cube array between walls reduced to one octant by its mirror planes;
- ``prohibit_rotations``: the paper's "rotation prohibited", for all or some spheres.

>>> from derivations import boundary, lattice
>>> b = boundary.walls(lattice.cell("sc"), [-1, 0, 0], rotation="prohibited")
>>> len(b.prescribed), len(b.free)
(48, 0)
"""
from dataclasses import dataclass, field

import numpy as np

from . import contacts as _contacts
from . import lattice, validate

__all__ = ["AXES", "Boundary", "Octant", "ROTATION_CHOICES", "affine", "check_axis", "check_rotation", "octant",
           "periodic", "prohibit_rotations", "walls"]

#: The paper's two rotation conditions (a collection of sphere indices prohibits the rotation of those only).
ROTATION_CHOICES = ("free", "prohibited")
AXES = {"x": 0, "y": 1, "z": 2, 0: 0, 1: 1, 2: 2}


def check_axis(axis):
    """The strain axis as 0, 1, 2 from 0/1/2 or 'x'/'y'/'z', else ValueError.

    >>> check_axis("y")
    1
    """
    if isinstance(axis, bool) or not isinstance(axis, (int, str, np.integer)) or axis not in AXES:
        raise ValueError(f"strain axis = {axis!r}: allowed are 'x', 'y', 'z' (or 0, 1, 2)")
    return AXES[axis]


def check_rotation(rotation):
    """Return ``rotation`` if it is 'free' or 'prohibited', else raise ValueError.

    >>> check_rotation("free")
    'free'
    """
    if not isinstance(rotation, str) or rotation not in ROTATION_CHOICES:
        raise ValueError(f"rotation = {rotation!r}: allowed are 'free' and 'prohibited'")
    return rotation


@dataclass
class Boundary:
    """Prescribed dofs (dof -> value) of ``n_spheres`` spheres, all others free, and how forces are read.

    ``wall_mask`` (N, 3): the spheres whose reactions along axis k sum to the
    force on the wall of axis k, times ``wall_force_scale`` (an octant's low
    walls carry -1/4 of the whole wall's force: -4); ``strain``: the imposed
    mean strain of a periodic cell (its stress replaces the wall forces);
    ``copies``: how many such pieces make the whole (8 for an octant), and
    ``part_of``: the indices of this piece's spheres in the whole array.

    >>> b = Boundary(2, {0: 0.0, 6: -1.0})
    >>> b.free[:3], len(b.free)
    ([1, 2, 3], 10)
    """

    n_spheres: int
    prescribed: dict = field(default_factory=dict)
    description: str = ""
    wall_mask: np.ndarray = None
    wall_force_scale: float = 1
    copies: int = 1
    strain: np.ndarray = None
    axis: int = None
    part_of: np.ndarray = None

    def __post_init__(self):
        if isinstance(self.n_spheres, bool) or not isinstance(self.n_spheres, (int, np.integer)) or self.n_spheres < 1:
            raise ValueError(f"n_spheres = {self.n_spheres!r} must be a whole number >= 1")

    @property
    def free(self):
        """The free dofs, in increasing order."""
        return [d for d in range(6 * self.n_spheres) if d not in self.prescribed]


def prohibit_rotations(boundary, rotation):
    """Prescribe zero rotation: for every sphere ("prohibited"), none ("free"), or the spheres named; returns ``boundary``.

    >>> b = prohibit_rotations(Boundary(2), [1])
    >>> sorted(b.prescribed)
    [9, 10, 11]
    """
    if not isinstance(boundary, Boundary):
        raise ValueError(f"boundary: expected a boundary.Boundary, got {type(boundary).__name__}")
    if isinstance(rotation, str):
        spheres = range(boundary.n_spheres) if check_rotation(rotation) == "prohibited" else ()
    else:
        try:
            spheres = sorted(set(validate.integer(s, "a sphere index in rotation") for s in rotation))
        except TypeError:
            raise ValueError(f"rotation = {rotation!r}: allowed are 'free', 'prohibited' or a collection of sphere indices") from None
        bad = [s for s in spheres if not 0 <= s < boundary.n_spheres]
        if bad:
            raise ValueError(f"spheres {bad} named in rotation do not exist: allowed are 0 to {boundary.n_spheres - 1}")
    for s in spheres:
        for k in range(3, 6):
            boundary.prescribed[6 * s + k] = 0
    return boundary


def _values(values, name, shape, fix):
    """Wall displacements or a gradient: numbers (finite) or sympy expressions, of the given shape."""
    try:
        a = np.array(values, dtype=object)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != shape:
        raise ValueError(f"{name} = {values!r}: {fix}")
    for index, v in np.ndenumerate(a):
        if validate.is_symbolic(v) and not v.is_number:
            continue
        validate.real(v, f"{name}[{', '.join(map(str, index))}]", fix="numbers must be finite; symbols are allowed")
    return a.tolist()


def walls(packing, displacement, *, rotation="free"):
    """Frictionless rigid walls (Section 2.1: through the centres of the outermost spheres of a crystal).

    The wall on the low face of axis k is fixed; the wall on the high face moves
    by ``displacement[k]`` along axis k. A sphere on a wall (the packing's
    ``walls.masks``) has its normal translation prescribed; its tangential
    translations and its rotations are free, so the walls carry no tangential
    force. The strain axis is the one whose wall moves.

    >>> from derivations import lattice
    >>> b = walls(lattice.cell("fcc"), [-1, 0, 0])
    >>> b.axis, int(b.wall_mask[:, 0].sum())
    (0, 5)
    """
    _contacts.check_packing(packing)
    if packing.periodic:
        raise ValueError("walls need a packing between walls, but this packing is periodic: load a periodic cell with "
                         "boundary.periodic(packing, strain) instead")
    displacement = _values(displacement, "displacement", (3,), "give one wall displacement per axis (3 values)")
    masks = packing.walls.masks
    empty = [f"{'xyz'[k]} {('low', 'high')[s]}" for k in range(3) for s in range(2) if not masks[:, k, s].any()]
    if empty:
        raise ValueError(f"no sphere touches the {', '.join(empty)} wall (walls {packing.walls.planes.round(6).tolist()}): "
                         "the spheres must reach every wall")
    moved = [k for k in range(3) if displacement[k] != 0]
    b = Boundary(len(packing), description=f"frictionless walls, high faces moved by {tuple(displacement)}",
                 wall_mask=masks[:, :, 1], axis=moved[0] if len(moved) == 1 else None)
    on = {}
    for k in range(3):
        on.update(dict.fromkeys((6 * np.flatnonzero(masks[:, k, 0]) + k).tolist(), 0))
        on.update(dict.fromkeys((6 * np.flatnonzero(masks[:, k, 1]) + k).tolist(), displacement[k]))  # high wins
    b.prescribed.update((d, on[d]) for d in sorted(on))  # in the order of the dofs
    return prohibit_rotations(b, rotation)


def affine(crystal, gradient, *, rotation="free"):
    """Boundary spheres of a crystal translated affinely, u = H g (g: centre in grid steps a/2); interior spheres free.

    ``gradient`` H is the displacement per grid step (3 x 3), i.e. the strain
    times a/2. Used for the shear states of Section 2.3, which frictionless
    walls cannot impose.

    >>> from derivations import lattice
    >>> b = affine(lattice.cell("sc"), [[0, 1, 0], [0, 0, 0], [0, 0, 0]])
    >>> b.prescribed[6 * 2]  # sphere 2 sits at grid (0, 2, 0): u_x = 2
    2
    """
    crystal = lattice.check_crystal(crystal, "an affine boundary (the boundary spheres of a cell or array)")
    if crystal.periodic:
        raise ValueError("an affine boundary moves the boundary spheres of a cell or array, but this crystal is "
                         "periodic: use boundary.periodic(packing, strain)")
    H = np.asarray(_values(gradient, "gradient", (3, 3), "a 3 x 3 displacement gradient is needed"), dtype=object)
    grid = crystal.grid
    faces = crystal.faces()
    on_boundary = faces.any(axis=(1, 2))
    b = Boundary(len(crystal), description="affine translation of the boundary spheres", wall_mask=faces[:, :, 1])
    for s in np.where(on_boundary)[0]:
        u = H.dot(grid[s])
        for k in range(3):
            b.prescribed[6 * s + k] = u[k]
    return prohibit_rotations(b, rotation)


def periodic(packing, strain, *, rotation="free"):
    """A periodic cell (the bulk material) under the mean strain ``strain``: sphere 0 holds the rigid translation.

    >>> from derivations import lattice
    >>> b = periodic(lattice.unit_cell("fcc"), -np.eye(3)[[0]].T @ np.eye(3)[[0]])
    >>> sorted(b.prescribed), b.axis
    ([0, 1, 2], 0)
    """
    _contacts.check_packing(packing)
    if not packing.periodic:
        raise ValueError("a periodic boundary needs a periodic cell (a periodic packing), e.g. lattice.unit_cell")
    E = validate.finite_array(strain, "strain", shape=(3, 3), fix="a finite 3 x 3 mean strain is needed")
    diagonal = [k for k in range(3) if E[k, k] != 0]
    b = prohibit_rotations(Boundary(len(packing), description="periodic cell under a mean strain", strain=E,
                                    axis=diagonal[0] if len(diagonal) == 1 else None), rotation)
    for k in range(3):
        b.prescribed[k] = 0.0
    return b


@dataclass
class Octant:
    """One octant of a cube array: its spheres (indices in the whole array), network and boundary (``octant``).

    >>> from derivations import lattice
    >>> octant(lattice.array("fcc", 2)).network.n_spheres
    14
    """

    spheres: np.ndarray
    network: object
    boundary: Boundary


def octant(crystal, *, axis="x", rotation="free"):
    """Uniaxial strain of a cube array between walls, reduced to one octant: the mid-planes are mirror planes.

    The cube and its load are symmetric under the three reflections through
    the mid-planes once both walls of ``axis`` move inward by 1/2 (the rigid
    translation that turns this into the paper's fixed-low-wall load carries no
    energy). On a mid-plane normal to k a symmetric field has u_k = 0 and
    R theta_j = 0 for j != k (rotation is an axial vector); a contact lying in
    m mid-planes is shared by 2^m octants and weighs 1/2^m. The octant's low
    walls carry a quarter of each wall's force: F = -4 (octant's low-wall force).
    ``rotation``: "free", "prohibited", or indices of the whole array's spheres.

    >>> from derivations import lattice
    >>> part = octant(lattice.array("bcc", 2))
    >>> len(part.spheres), part.boundary.copies
    (9, 8)
    """
    axis = check_axis(axis)
    crystal = lattice.check_crystal(crystal, "the mirror octant")
    grid = crystal.grid
    mid = grid.max(axis=0)
    if crystal.periodic or np.any(mid % 2) or np.any(grid.min(axis=0) != 0) or len(set(mid.tolist())) != 1:
        raise ValueError("octant needs a cube array from derivations.lattice.array (mid-planes on the grid)")
    mid = mid // 2
    for k in range(3):
        if not np.any(grid[:, k] == mid[k]):
            raise ValueError(f"no sphere lies on the mid-plane normal to {'xyz'[k]}, so contacts cross it and the mirror "
                             f"octant does not hold (an SC array needs an even n): solve the whole array "
                             "(solve.uniaxial_problem)")
    keep = np.where(np.all(grid <= mid, axis=1))[0]
    sub = crystal.subset(keep, name=f"an octant of the {crystal.name}")
    g = grid[keep]
    found = sub.contacts
    on_mid = (g[found.i] == mid) & (g[found.j] == mid)
    net = _contacts.network(sub, weights=0.5 ** on_mid.sum(axis=1))
    b = Boundary(len(sub), description="one octant of a cube array between frictionless walls",
                 wall_mask=g == 0, wall_force_scale=-4.0, copies=8, axis=axis, part_of=keep)
    for k in range(3):
        for s in np.where(g[:, k] == 0)[0]:
            b.prescribed[6 * int(s) + k] = 0.5 if k == axis else 0.0
        for s in np.where(g[:, k] == mid[0])[0]:
            b.prescribed[6 * int(s) + k] = 0.0
            for j in range(3):
                if j != k:
                    b.prescribed[6 * int(s) + 3 + j] = 0.0
    if isinstance(rotation, str):
        prohibit_rotations(b, rotation)
    else:
        chosen = {tuple(p) for p in grid[sorted(set(int(s) for s in rotation))].tolist()}
        for k in range(3):
            mirrored = {tuple(2 * mid[k] - x if a == k else x for a, x in enumerate(p)) for p in chosen}
            if mirrored != chosen:
                raise ValueError(f"rotation: the spheres named are not symmetric about the mid-plane normal to axis {k}; "
                                 "the octant holds only for a mirror-symmetric set (solve the whole array instead)")
        position = {int(s): t for t, s in enumerate(keep)}
        prohibit_rotations(b, [position[int(s)] for s in rotation if int(s) in position])
    return Octant(keep, net, b)
