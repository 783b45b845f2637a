"""The fields of a solved packing, per sphere, as extended XYZ that OVITO and ase read (``granular-moduli --fields``).

One frame: every sphere of the file at its centre, with ``radius``, ``rattler``
(1 for a sphere removed before the solve) and, for each unit load (the six
strains xx, yy, zz, yz, xz, xy of a periodic cell; the uniaxial strains x, y,
z between walls), the non-affine displacement ``u_<load>`` (the fluctuation
about the affine field of the load: for a periodic cell the solved
fluctuation, between walls the displacement less the uniform strain of the
walls) and the rotation ``theta_<load>`` (radians per unit strain; zero when
prohibited). In OVITO: load the file, colour by ``u_xy`` magnitude, or show
``theta_xy`` as vectors.

>>> import tempfile, ase.io
>>> from pathlib import Path
>>> from derivations import lattice
>>> from derivations.packing_moduli import PeriodicCell
>>> path = write_fields(Path(tempfile.mkdtemp()) / "f.extxyz", PeriodicCell(lattice.unit_cell("bcc")), 1.0)
>>> frame = ase.io.read(path)
>>> len(frame), frame.arrays["u_xy"].shape, sorted(frame.arrays)[:3]
(2, (2, 3), ['numbers', 'positions', 'radius'])
"""
import numpy as np
from ase import Atoms

from .. import validate

__all__ = ["LOAD_NAMES", "write_fields"]

#: The loads' names in the fields: the periodic cell's six strains (Voigt order), the walls' three axes.
LOAD_NAMES = {True: ("xx", "yy", "zz", "yz", "xz", "xy"), False: ("x", "y", "z")}


def write_fields(path, problems, factor):
    """Write the per-sphere fields of ``problems`` (a ``PeriodicCell`` or ``BetweenWalls``) solved at the tangential
    factor ``factor`` to ``path`` (extended XYZ, written atomically); returns the path.

    >>> import tempfile
    >>> from pathlib import Path
    >>> from derivations import lattice
    >>> from derivations.packing_moduli import BetweenWalls
    >>> write_fields(Path(tempfile.mkdtemp()) / "f.xyz", BetweenWalls(lattice.cell("sc")), 1.0).read_text()[:1]
    '8'
    """
    import ase.io

    path = validate.file_target(path, name="the fields file")
    packing = problems.packing
    n = len(packing)
    kept = problems.pruned.kept
    atoms = Atoms("X" * n, positions=packing.positions, cell=packing.cell if np.any(packing.cell) else None,
                  pbc=packing.periodic)
    atoms.arrays["radius"] = np.array(packing.radii)
    rattler = np.ones(n, int)
    rattler[kept] = 0
    atoms.arrays["rattler"] = rattler
    sub = problems.network.packing
    for name, solution in zip(LOAD_NAMES[packing.periodic], problems.solutions(factor)):
        q = solution.q.reshape(-1, 6)
        u = q[:, :3].copy()
        if not packing.periodic:  # the affine field of the wall load: the moved wall's axis strained uniformly
            k = solution.boundary.axis
            planes = sub.walls.planes
            u[:, k] -= -(sub.positions[:, k] - planes[k, 0]) / (planes[k, 1] - planes[k, 0])
        full_u, full_theta = np.zeros((n, 3)), np.zeros((n, 3))
        full_u[kept] = u
        full_theta[kept] = q[:, 3:] / sub.radii[:, None]
        atoms.arrays[f"u_{name}"] = full_u
        atoms.arrays[f"theta_{name}"] = full_theta
    return validate.write_atomically(path, lambda out: ase.io.write(_Text(out), atoms, format="extxyz"))


class _Text:
    """A text view of a binary file object, for ase's writer."""

    def __init__(self, binary):
        self.binary = binary

    def write(self, text):
        self.binary.write(text.encode())
