"""FCC, BCC and SC elementary cells and n x n x n arrays of equal spheres (Section 2, Fig. 1), as ``Crystal`` packings.

Built on ``ase.build.bulk(..., cubic=True)``: the cubic cell is repeated and
cut to the closed cube [0, n a]^3, so that a sphere sits on every face, edge
and corner of the array, as in the paper, whose walls pass through the
centres of the outermost spheres.  Every centre is an integer multiple of
the grid step a/2, which lets ``exact_positions`` turn ase's floats into
exact sympy coordinates. A ``Crystal`` is a ``spheres.Packing`` that also
knows its lattice (its kind, its grid, its faces): what the exact backend,
the material element's face weights and the mirror octant ask of it.

>>> from derivations import lattice
>>> [len(lattice.cell(kind)) for kind in lattice.KINDS]
[14, 9, 8]
"""
import functools
import math
import numbers
from dataclasses import dataclass

import numpy as np

from . import validate
from .spheres import CONTACT_TOLERANCE, Packing, Walls, wall_masks

__all__ = ["KINDS", "MAX_SPHERES", "Crystal", "array", "cell", "check_cells", "check_crystal", "check_kind",
           "check_radius", "exact_positions", "face_masks", "grid_coordinates", "grid_step", "lattice_constant",
           "lattice_points", "sphere_count", "spheres_per_unit_cell", "unit_cell"]

KINDS = ("fcc", "bcc", "sc")

#: The largest array built: a million spheres (6 million dofs; the sparse stiffness alone is some 10 GB,
#: its factorisation more than this 24 GB machine holds). Larger sizes are refused before any memory is asked for.
MAX_SPHERES = 1_000_000

#: Unit-cell sphere count and nearest-neighbour distance in units of a.
_SPHERES_PER_CELL = {"fcc": 4, "bcc": 2, "sc": 1}
@functools.lru_cache(maxsize=None)
def _neighbour_distance_over_a(kind):
    import sympy

    return {"fcc": sympy.sqrt(2) / 2, "bcc": sympy.sqrt(3) / 2, "sc": sympy.Integer(1)}[kind]


def check_kind(kind):
    """Return ``kind`` if it is one of the paper's three packings, else raise ValueError.

    >>> check_kind("bcc")
    'bcc'
    >>> check_kind("hcp")
    Traceback (most recent call last):
    ...
    ValueError: unknown lattice kind 'hcp': allowed kinds are 'fcc', 'bcc', 'sc'
    """
    if kind not in KINDS:
        raise ValueError(f"unknown lattice kind {kind!r}: allowed kinds are {', '.join(map(repr, KINDS))}")
    return kind


def check_radius(R):
    """Return the radius R if it is a positive finite number (or a positive sympy symbol).

    >>> from derivations.symbols import R
    >>> check_radius(1), check_radius(R)
    (1.0, R)
    >>> check_radius(-0.5)
    Traceback (most recent call last):
    ...
    ValueError: sphere radius R = -0.5 must be a finite number with R > 0
    """
    if validate.is_symbolic(R):
        if R.is_positive and (not R.is_number or R.is_finite):
            return R
        raise ValueError(f"sphere radius R = {R} must be positive (R > 0)")
    if isinstance(R, bool) or not isinstance(R, numbers.Real) or not math.isfinite(R) or R <= 0:
        raise ValueError(f"sphere radius R = {R!r} must be a finite number with R > 0")
    return float(R)


def check_cells(n):
    """Return n if it is a whole number of cells per edge, n >= 1.

    >>> check_cells(3)
    3
    >>> check_cells(0)
    Traceback (most recent call last):
    ...
    ValueError: cells per edge n = 0 must be an integer with n >= 1
    """
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise ValueError(f"cells per edge n = {n!r} must be an integer with n >= 1")
    return int(n)


def lattice_constant(kind, *, R=1.0):
    """Cubic cell edge a of touching spheres of radius R: 2 sqrt2 R (FCC), 4R/sqrt3 (BCC), 2R (SC).

    Exact for a sympy radius, a float otherwise:

    >>> from derivations.symbols import R
    >>> lattice_constant("fcc", R=R), round(lattice_constant("bcc"), 6), lattice_constant("sc", R=0.5)
    (2*sqrt(2)*R, 2.309401, 1.0)
    """
    check_kind(kind)
    R = check_radius(R)
    a = 2 * R / _neighbour_distance_over_a(kind)
    return a if validate.is_symbolic(R) else float(a)


def grid_step(kind, *, R=1.0):
    """The step a/2 of which every sphere centre of the cell or array is an integer multiple.

    >>> from derivations.symbols import R
    >>> grid_step("fcc", R=R)
    sqrt(2)*R
    """
    return lattice_constant(kind, R=R) / 2


def spheres_per_unit_cell(kind):
    """Spheres in one periodic cubic cell: 4 (FCC), 2 (BCC), 1 (SC).

    >>> [spheres_per_unit_cell(kind) for kind in KINDS]
    [4, 2, 1]
    """
    return _SPHERES_PER_CELL[check_kind(kind)]


def unit_cell(kind, *, R=1.0):
    """The periodic cubic cell of the infinite lattice (a periodic ``Crystal``), built by ase.build.bulk.

    >>> crystal = unit_cell("fcc")
    >>> len(crystal), crystal.periodic, crystal.cells
    (4, True, None)
    """
    from ase.build import bulk

    R = _number_radius(R)
    a = lattice_constant(kind, R=R)
    atoms = bulk("X", kind, a=a, cubic=True)
    return Crystal(atoms.positions, np.full(len(atoms), R), atoms.cell[:], True, kind=kind, name=f"{kind} unit cell")


def array(kind, n, *, R=1.0):
    """An n x n x n array of elementary cells with spheres on every face, edge and corner (Section 2), walls through
    the outermost centres.

    >>> crystal = array("fcc", 2)
    >>> len(crystal), crystal.cells, crystal.periodic
    (63, 2, False)
    """
    from ase.build import bulk

    n = _check_size(kind, n)
    R = _number_radius(R)
    a = lattice_constant(kind, R=R)
    big = bulk("X", kind, a=a, cubic=True).repeat((n + 1, n + 1, n + 1))
    tol = 1e-9 * a
    x = big.positions[np.all(big.positions <= n * a + tol, axis=1)]
    x = x[np.lexsort(np.round(x / (a / 2)).astype(int).T[::-1])]
    planes = np.stack([x.min(axis=0), x.max(axis=0)], axis=1)  # through the outermost centres
    walls = Walls(planes, wall_masks(x, planes, R * CONTACT_TOLERANCE))  # the paper's walls, through the outermost centres
    name = f"lone {kind} cell" if n == 1 else f"{kind} {n}x{n}x{n} array"
    return Crystal(x, np.full(len(x), R), np.diag([n * a] * 3), False, walls=walls, kind=kind, cells=n, name=name)


def _number_radius(R):
    """The radius of spheres built as ase Atoms: a float (a sympy number converts; a symbol is for the exact formulas)."""
    R = check_radius(R)
    if validate.is_symbolic(R):
        if not R.is_number:
            raise ValueError(f"R = {R}: spheres built as ase Atoms need a number for the radius (a symbol serves the "
                             "exact formulas: lattice_constant, grid_step, exact_positions)")
        return float(R)
    return R


def _check_size(kind, n):
    """n if the n x n x n array of this kind has at most MAX_SPHERES spheres, else a ValueError naming the largest n."""
    n = check_cells(n)
    count = sphere_count(kind, n)
    if not count <= MAX_SPHERES:
        largest = 1
        while sphere_count(kind, largest + 1) <= MAX_SPHERES:
            largest += 1
        raise ValueError(f"a {kind} array of n = {n} cells per edge has {count:,} spheres, more than the limit "
                         f"MAX_SPHERES = {MAX_SPHERES:,} (its stiffness would not fit in memory): the largest {kind} "
                         f"array allowed has n = {largest}")
    return n


def cell(kind, *, R=1.0):
    """The lone elementary cell of Fig. 1: 14 (FCC), 9 (BCC) or 8 (SC) spheres.

    >>> len(cell("bcc"))
    9
    """
    return array(kind, 1, R=R)


def sphere_count(kind, n):
    """Spheres in the n x n x n array by counting: corners of the cubic grid plus face or body centres.

    FCC: (n+1)^3 grid points and, for each of the 3 face orientations, n^2 face
    centres on each of n+1 planes; BCC: (n+1)^3 plus n^3 body centres; SC: (n+1)^3.

    >>> [sphere_count(kind, 2) for kind in KINDS]
    [63, 35, 27]
    """
    check_kind(kind)
    n = check_cells(n)
    extra = {"fcc": 3 * n**2 * (n + 1), "bcc": n**3, "sc": 0}[kind]
    return (n + 1) ** 3 + extra


def lattice_points(kind, n):
    """Integer grid coordinates (in steps of a/2) of the array, enumerated without ase.

    A second, independent construction: FCC points have an even coordinate sum,
    BCC points have all-even or all-odd coordinates, SC points all-even ones.

    >>> points = lattice_points("bcc", 1)
    >>> points.shape, points[-1].tolist()
    ((9, 3), [2, 2, 2])
    """
    check_kind(kind)
    n = _check_size(kind, n)
    g = np.arange(2 * n + 1)
    pts = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T
    if kind == "fcc":
        keep = pts.sum(axis=1) % 2 == 0
    elif kind == "bcc":
        parity = pts % 2
        keep = np.all(parity == parity[:, :1], axis=1)
    else:
        keep = np.all(pts % 2 == 0, axis=1)
    return pts[keep]


def grid_coordinates(crystal):
    """Sphere centres of a crystal as integers in grid steps a/2 (``Crystal.grid``).

    >>> grid_coordinates(cell("sc"))[:3].tolist()
    [[0, 0, 0], [0, 0, 2], [0, 2, 0]]
    """
    return check_crystal(crystal, "grid_coordinates").grid


def exact_positions(crystal, *, R=None):
    """Sphere centres as an exact sympy Matrix (N x 3), in the radius R (a sympy symbol by default).

    >>> exact_positions(cell("fcc"))[1, :]
    Matrix([[0, 0, 2*sqrt(2)*R]])
    """
    import sympy

    from .symbols import R as R_symbol

    R = R_symbol if R is None else sympy.sympify(R)
    crystal = check_crystal(crystal, "exact_positions")
    return sympy.Matrix(crystal.grid.tolist()) * grid_step(crystal.kind, R=R)


def face_masks(crystal):
    """Boolean (N, 3, 2) array: sphere s lies on the low (0) or high (1) boundary plane of axis k (``Crystal.faces``).

    >>> masks = face_masks(cell("bcc"))
    >>> masks.shape, int(masks[:, 0, 1].sum())  # four corners on the face x = a
    ((9, 3, 2), 4)
    """
    return check_crystal(crystal, "face_masks").faces()


def check_crystal(crystal, what):
    """``crystal`` if it is a ``Crystal`` (the paper's lattices), else a ValueError saying what ``what`` needs.

    >>> check_crystal(cell("sc"), "the exact solver").kind
    'sc'
    """
    if not isinstance(crystal, Crystal):
        kind = type(crystal).__name__
        raise ValueError(f"{what} needs one of the paper's crystals (lattice.cell, array or unit_cell), whose centres "
                         f"sit on the lattice grid; got a {kind}" + (f" {crystal.name!r}" if getattr(crystal, "name", "") else ""))
    return crystal


@dataclass(frozen=True, eq=False)
class Crystal(Packing):
    """A ``spheres.Packing`` of equal touching spheres on the paper's lattice: it also knows its lattice.

    ``kind`` ("fcc", "bcc", "sc"), ``cells`` (n of the n x n x n array; None
    for the periodic unit cell). Its centres sit on the grid a/2 (``grid``),
    its contacts are of length 2R (an overlap is refused), and its faces are
    the planes through the outermost centres (``faces``), which its walls are.

    >>> crystal = cell("bcc")
    >>> crystal.kind, crystal.grid[4].tolist(), int(crystal.faces()[:, 0, 0].sum())
    ('bcc', [1, 1, 1], 4)
    """

    kind: str = "sc"
    cells: int = None

    def __post_init__(self):
        check_kind(self.kind)
        super().__post_init__()
        R = self.radii[0]
        if not np.all(self.radii == R):
            raise ValueError(f"a crystal's spheres are equal: radii {self.radii.min():g} to {self.radii.max():g}")
        d = self.contacts.lengths
        if len(d) and d.min() < 2 * R * (1 - self.tol):
            k = int(np.argmin(d))
            raise ValueError(f"spheres {self.contacts.i[k]} and {self.contacts.j[k]} overlap: centre distance "
                             f"{d[k]:.6g} < 2R = {2 * R:.6g} (allowed: within a relative {self.tol:g} of 2R)")
        self.grid  # noqa: B018 - the centres are checked to lie on the grid

    @property
    def step(self):
        """The grid step a/2."""
        return grid_step(self.kind, R=float(self.radii[0]))

    @functools.cached_property
    def grid(self):
        """The centres as integers in grid steps a/2, (N, 3) (checked to be exact)."""
        scaled = self.positions / self.step
        grid = np.rint(scaled).astype(int)
        if not np.allclose(scaled, grid, atol=1e-6):
            raise ValueError("sphere centres are not on the lattice grid a/2: the spheres were moved or are not a lattice")
        grid.setflags(write=False)
        return grid

    def moved(self, positions):
        """The crystal with its spheres at ``positions`` (a mirror image, swapped axes, a displaced sphere): checked
        again, its walls through the new outermost centres.

        >>> c = cell("sc")
        >>> mirrored = c.moved(c.positions * [-1, 1, 1] + [2, 0, 0])
        >>> mirrored.grid[1].tolist(), bool((mirrored.walls.masks == mirrored.faces()).all())
        ([2, 0, 2], True)
        """
        x = np.array(positions, float)
        walls = self.walls
        if not self.periodic and np.isfinite(x).all():
            planes = np.stack([x.min(axis=0), x.max(axis=0)], axis=1)
            walls = Walls(planes, wall_masks(x, planes, float(self.radii[0]) * CONTACT_TOLERANCE))
        return Crystal(x, self.radii, self.cell, self.periodic, walls=walls, tol=self.tol, name=self.name,
                       kind=self.kind, cells=self.cells)

    def faces(self):
        """(N, 3, 2): the spheres on the low (0) and high (1) plane through the outermost centres of each axis."""
        g = self.grid
        low, high = g.min(axis=0), g.max(axis=0)
        return np.stack([g == low, g == high], axis=2)
