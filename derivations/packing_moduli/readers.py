"""Packing files: a user's packing read into a ``spheres.Packing``, and packings written out.

Read (``read_packing``): anything ``ase.io.read`` reads, extended XYZ above
all (radii in a per-atom array ``radii`` or ``radius``, a ``diameter`` array
halved, or ``radius=R`` for equal spheres); LAMMPS data files (.data/.lmp:
``atom_style sphere``, or another style with ``radius=``; ``periodic=`` says
whether the box is periodic) and text dumps (.dump/.lammpstrj: the radius or
diameter column), by ``lammps_files``. A box whose origin is not 0 is moved
to 0 with its spheres (``meta["origin"]`` records the shift); periodic
centres are wrapped into the box; a walled packing's walls are its box's
faces (or, without a box, the planes tangent to the outermost spheres).
Every check of the packing (``spheres.Packing``) names the file. Write
(``write_packing``): extended XYZ (``radii`` array, cell, pbc; every float to
full precision) or a LAMMPS data file in ``atom_style sphere``. ``as_packing``
turns ase Atoms with radii into a packing.

>>> import tempfile
>>> from pathlib import Path
>>> from derivations import lattice
>>> path = write_packing(lattice.unit_cell("fcc"), Path(tempfile.mkdtemp()) / "fcc.data", format="lammps-data")
>>> p = read_packing(path, periodic=True)
>>> len(p), p.periodic, p.radii.tolist(), p.meta["format"]
(4, True, [1.0, 1.0, 1.0, 1.0], 'lammps-data')
"""
import io

import numpy as np
from ase import Atoms

from .. import spheres, validate
from . import sniff
from ..spheres import CONTACT_TOLERANCE, Packing
from .files import RADIUS_ARRAYS, raw_of_atoms, read_with_ase, readable
from .lammps_files import DATA_SUFFIXES, DUMP_SUFFIXES, check_atom_style, lammps_data_text, read_lammps_data, read_lammps_dump

__all__ = ["RADIUS_ARRAYS", "WRITE_FORMATS", "as_packing", "read_packing", "write_packing"]

#: The formats ``write_packing`` writes.
WRITE_FORMATS = ("extxyz", "lammps-data")
_PERIODIC_FIX = "pass periodic=True (the box is the periodic cell; --periodic) or periodic=False (walls; --walls)"


# ----------------------------------------------------------------------------------------------------- reading

def read_packing(path, *, radius=None, format=None, index=-1, tol=CONTACT_TOLERANCE, periodic=None,
                 atom_style=None):
    """A packing file as a ``spheres.Packing``: radii per sphere, cell and periodicity from the file, checked.

    ``radius``: one radius R > 0 for every sphere, for a file without radii;
    if the file has radii too they must all equal R. ``format``: None
    guesses from the suffix (.data/.lmp LAMMPS data, .dump/.lammpstrj LAMMPS
    text dump, anything else as ase guesses); else "lammps-data",
    "lammps-dump-text" or any ``ase.io`` format name. ``index``: the frame
    of a file with several (default the last). ``tol``: the contact
    tolerance, 0 < tol < 0.5. ``periodic``: True or False says whether a
    LAMMPS data file's box is periodic (required for one; for other files
    it must agree with the file's pbc, or be None). ``atom_style``: the
    style of a LAMMPS data file whose ``Atoms`` line has no ``# style``
    comment ("sphere", or one ase reads: atomic, charge, full, ...).

    The result's ``source`` is the file; its ``arrays`` a LAMMPS file's id and
    type (the spheres ordered by id, as ase orders them); its ``meta`` the
    format, where the radii came from (``radii_from``: the column, or
    "radius=") and the box origin moved to 0 (``origin``).

    >>> import tempfile
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp()) / "pair.xyz"
    >>> _ = path.write_text('2\\nLattice="4 0 0 0 4 0 0 0 4" Properties=species:S:1:pos:R:3:radius:R:1 pbc="T T T"\\n'
    ...                     'X 1 1 1 0.5\\nX 2 1 1 0.5\\n')
    >>> p = read_packing(path)
    >>> p.radii.tolist(), p.R, p.periodic
    ([0.5, 0.5], 0.5, True)
    >>> read_packing(path, radius=0.6)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: ...pair.xyz: the file gives radii (column 'radius', 0.5 to 0.5) and radius = 0.6 ...
    """
    if radius is not None:
        radius = validate.real(radius, "radius", low=0, low_open=True, fix="a sphere radius, in the file's length unit")
    tol = validate.real(tol, "tol", low=0, high=0.5, low_open=True, high_open=True,
                        fix="the relative contact tolerance, e.g. 1e-6")
    index = validate.integer(index, "index", fix="the frame number: 0 the first, -1 the last")
    if periodic is not None and not isinstance(periodic, (bool, np.bool_)):
        raise ValueError(f"periodic = {periodic!r} must be True, False or None")
    check_atom_style(atom_style)
    path = readable(path)
    fmt = _format_of(path, format)
    with sniff.local_copy(path) as local:  # a pipe is read once, into a file
        try:
            raw = _read_raw(local, fmt, index=index, atom_style=atom_style)
        except validate.InvalidFile as error:
            if local == path or error.path != local:
                raise
            raise validate.InvalidFile(path, error.problem) from None
    return _packing(raw, radius=radius, tol=tol, periodic=periodic, where=path, meta={"format": fmt or "ase"})


def _read_raw(path, fmt, *, index, atom_style):
    """The raw record of a file, after ``sniff`` has looked at it (text; an XYZ file's frames add up)."""
    sniff.check_text(path)
    if fmt == "lammps-data":
        return read_lammps_data(path, index=index, atom_style=atom_style)
    if fmt == "lammps-dump-text":
        return read_lammps_dump(path, index=index)
    if fmt in ("extxyz", "xyz") or (fmt is None and (path.suffix.lower() in (".xyz", ".extxyz")
                                                     or sniff.looks_like_xyz(path))):
        sniff.check_xyz(path, index=index)
    return _read_ase(path, fmt, index=index)



def _format_of(path, format):
    """The reader for a file: a given format checked, or one guessed from the suffix."""
    if format is None:
        suffix = path.suffix.lower()
        if suffix in DATA_SUFFIXES:
            return "lammps-data"
        if suffix in DUMP_SUFFIXES:
            return "lammps-dump-text"
        return None
    if format in ("lammps-data", "lammps-dump-text"):
        return format
    from ase.io.formats import ioformats  # here: loading ase.io costs a third of a second

    if not isinstance(format, str) or format not in ioformats:
        raise ValueError(f"format = {format!r} is not a format read here: 'extxyz', 'lammps-data', "
                         "'lammps-dump-text' or another ase.io format name (ase.io.formats.ioformats)")
    return format


def _read_ase(path, fmt, *, index):
    """A file read by ase.io.read, its errors turned into InvalidFile."""
    import ase.io

    what = fmt
    if fmt is None:
        from ase.io.formats import filetype

        try:
            what = f"{filetype(path)!r} (the format ase guesses)"
        except Exception:  # noqa: BLE001 - ase.io.read says it below
            what = "the format ase guesses"
    atoms = read_with_ase(path, what, lambda: ase.io.read(path, format=fmt, index=index), index=index)
    return raw_of_atoms(atoms, origin=atoms.get_celldisp().reshape(3), where=path)



# ----------------------------------------------------------------------------------------------- the packing

def _packing(raw, *, radius, tol, periodic, where, meta=None):
    """A checked ``Packing`` from what a reader found; every error names ``where`` (a file, or None)."""
    def fail(problem):
        raise (validate.InvalidFile(where, problem) if where is not None else ValueError(problem))

    positions = np.asarray(raw["positions"], float)
    n = len(positions)
    if n == 0:
        fail("it holds no spheres")
    pbc = raw["pbc"]
    if pbc is None:
        if periodic is None:
            fail(f"the file does not say whether its box is periodic: {_PERIODIC_FIX}")
        pbc = [bool(periodic)] * 3
    elif len(set(pbc)) > 1:
        fail(f"pbc = {list(pbc)}: a packing is periodic in all three directions (the cell is the periodic box) "
             "or in none (between walls); make the file's box periodic in x, y and z, or walls in all three")
    elif periodic is not None and bool(periodic) != pbc[0]:
        fail(f"periodic = {bool(periodic)}, but the file says pbc = {list(pbc)}: drop periodic= (or --periodic/"
             "--walls), or change the file's box")
    radii = raw["radii"]
    if radii is None:
        if radius is None:
            fail("it gives no sphere radii (no per-atom array 'radii', 'radius' or 'diameter'): give radius=R "
                 "(--radius R) for spheres of one radius, or add a per-atom 'radii' array")
        radii, radii_from = np.full(n, radius), "radius="
    else:
        radii, radii_from = np.asarray(radii, float), f"column {raw['radii_from']!r}"
        ok = np.isfinite(radii) & (radii > 0)
        if radii.shape == (n,) and ok.all() and radius is not None and not np.allclose(radii, radius, rtol=1e-9, atol=0.0):
            fail(f"the file gives radii ({radii_from}, {radii.min():.6g} to {radii.max():.6g}) and radius = "
                 f"{radius!r} disagrees: drop radius= (--radius) to use the file's radii")
    info = {"radii_from": radii_from, "origin": [float(x) for x in raw["origin"]],
            "coordinate_precision": float(raw.get("precision", 0.0)), **(meta or {})}
    try:
        return spheres.packing(positions, radii, cell=raw["cell"], periodic=bool(pbc[0]), tol=tol,
                               name="" if where is None else str(where), source=None if where is None else str(where),
                               arrays=raw["arrays"], meta=info)
    except ValueError as error:
        fail(str(error))


def as_packing(atoms, *, tol=None, radius=None):
    """Any packing as a ``spheres.Packing``: a Packing (returned as is, or with another ``tol``), or ase Atoms with
    a per-atom 'radii', 'radius' or 'diameter' array (or ``radius=`` for equal spheres).

    >>> from ase import Atoms
    >>> atoms = Atoms("X2", positions=[[1, 1, 1], [3, 1, 1]], cell=[4, 2, 2], pbc=True)
    >>> p = as_packing(atoms, radius=1.0)
    >>> p.periodic, len(p.contacts), p.meta["radii_from"]  # x: the pair, twice; y, z: each sphere and its image
    (True, 6, 'radius=')
    """
    if tol is not None:
        tol = validate.real(tol, "tol", low=0, high=0.5, low_open=True, high_open=True,
                            fix="the relative contact tolerance, e.g. 1e-6")
    if radius is not None:
        radius = validate.real(radius, "radius", low=0, low_open=True, fix="a sphere radius")
    if isinstance(atoms, Packing):
        if radius is not None and not np.allclose(atoms.radii, radius, rtol=1e-9, atol=0.0):
            raise ValueError(f"radius = {radius!r}, but the packing's radii run from {atoms.radii.min():.6g} to "
                             f"{atoms.radii.max():.6g}: drop radius=")
        if tol is None or tol == atoms.tol:
            return atoms
        return spheres.packing(atoms.positions, atoms.radii, cell=atoms.cell, periodic=atoms.periodic,
                               walls=None if atoms.periodic else atoms.walls, tol=tol, name=atoms.name,
                               source=atoms.source, arrays=dict(atoms.arrays), meta=dict(atoms.meta))
    if not isinstance(atoms, Atoms):
        raise ValueError(f"atoms: expected a spheres.Packing or ase Atoms with radii, got {type(atoms).__name__}")
    raw = raw_of_atoms(atoms, origin=atoms.get_celldisp().reshape(3), where=None)
    return _packing(raw, radius=radius, tol=CONTACT_TOLERANCE if tol is None else tol, periodic=None, where=None,
                    meta={"format": "ase Atoms"})


# ----------------------------------------------------------------------------------------------------- writing

def write_packing(packing, path, *, format, density=None):
    """Write a packing (``spheres.Packing``, e.g. a crystal or a random specimen) to ``path``; returns the path.

    ``format="extxyz"``: extended XYZ with the per-atom ``radii``, the cell
    (``Lattice``, left out for walls without a cell) and ``pbc``, every
    number to full precision (``ase.io.write`` keeps 8 decimals).
    ``format="lammps-data"``: a LAMMPS data file, ``Atoms # sphere`` lines
    ``id 1 diameter density x y z`` with ids 1..N in order, the box from the
    cell (orthogonal, or LAMMPS's restricted triclinic with ``xy xz yz``) from
    the origin; ``density`` (default 1.0, only for this format). The file's
    box says nothing of periodicity: read it back with ``periodic=`` (in
    LAMMPS, ``boundary p p p`` or ``f f f``). Written atomically.

    >>> import tempfile
    >>> from pathlib import Path
    >>> from derivations import lattice
    >>> path = write_packing(lattice.unit_cell("sc"), Path(tempfile.mkdtemp()) / "sc.xyz", format="extxyz")
    >>> print(path.read_text())
    1
    Lattice="2.0 0.0 0.0 0.0 2.0 0.0 0.0 0.0 2.0" Properties=species:S:1:pos:R:3:radii:R:1 pbc="T T T"
    X 0.0 0.0 0.0 1.0
    <BLANKLINE>
    """
    validate.choice(format, "format", WRITE_FORMATS)
    if density is not None:
        if format != "lammps-data":
            raise ValueError(f"density = {density!r} is written only to a LAMMPS data file (format='lammps-data')")
        density = validate.real(density, "density", low=0, low_open=True, fix="the spheres' mass density")
    packing = as_packing(packing)
    path = validate.file_target(path, name="path")
    text = _extxyz(packing) if format == "extxyz" else lammps_data_text(packing, density=1.0 if density is None else density)
    return validate.write_atomically(path, text)


def _extxyz(p):
    out = io.StringIO()
    cell = p.cell
    lattice_text = f'Lattice="{" ".join(repr(float(x)) for x in cell.reshape(9))}" ' if np.any(cell) else ""
    pbc = " ".join("T" if p.periodic else "F" for _ in range(3))
    out.write(f"{len(p)}\n{lattice_text}Properties=species:S:1:pos:R:3:radii:R:1 pbc=\"{pbc}\"\n")
    for (x, y, z), r in zip(p.positions, p.radii):
        out.write(f"X {float(x)!r} {float(y)!r} {float(z)!r} {float(r)!r}\n")
    return out.getvalue()
