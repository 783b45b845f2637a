"""LAMMPS files of a packing: data files (``atom_style sphere`` parsed here) and text dumps read; data files written.

A reader returns a *raw record*, what the file holds before ``readers`` checks
it and makes the packing: a dict of ``positions`` (N, 3) from the box origin,
``cell``, ``pbc`` (three bools; None for a data file, which does not say),
``radii`` (N,) or None, ``radii_from``, ``numbers``, ``arrays`` (LAMMPS ids and
types) and ``origin`` (``files``, which also holds what both readers share).
"""
import math
import re

import numpy as np


from .. import validate
from .files import coordinate_precision, raw_of_atoms, read_with_ase, readable

__all__ = ["DATA_SUFFIXES", "DUMP_SUFFIXES", "MAX_ID", "check_atom_style", "lammps_data_text", "read_lammps_data",
           "read_lammps_dump"]

#: The suffixes of LAMMPS data files and of LAMMPS text dumps (``read_packing`` guesses the format from them).
DATA_SUFFIXES = (".data", ".lmp")
DUMP_SUFFIXES = (".dump", ".lammpstrj")
#: Header keywords of a LAMMPS data file that this reader uses or knows to skip.
_HEADER_WORDS = ("atoms", "bonds", "angles", "dihedrals", "impropers", "atom types", "bond types", "angle types",
                 "dihedral types", "improper types", "extra bond per atom", "extra angle per atom",
                 "extra dihedral per atom", "extra improper per atom", "extra special per atom", "ellipsoids",
                 "lines", "triangles", "bodies", "xlo xhi", "ylo yhi", "zlo zhi", "xy xz yz")
_GENERAL_BOX = ("avec", "bvec", "cvec", "abc origin")
#: The largest atom id or type read, 2^53 - 1: every whole number up to it is exact as a float (2^53 + 1 reads as 2^53).
MAX_ID = 2**53 - 1
#: ase's LAMMPS data styles (ase.io.lammpsdata), beside 'sphere' read here.
_ASE_DATA_STYLES = ("atomic", "charge", "full", "bond", "angle", "molecular")


def check_atom_style(atom_style):
    """None, or a LAMMPS atom style name (a str: its value is checked when the file is read); else ValueError.

    >>> check_atom_style("sphere")
    'sphere'
    """
    if atom_style is not None and not isinstance(atom_style, str):
        raise ValueError(f"atom_style = {atom_style!r} must be a LAMMPS atom style name such as 'sphere'")
    return atom_style


def _strip(line):
    """A line without its '#' comment and surrounding blanks."""
    return line.split("#", 1)[0].strip()


def _data_layout(path, lines):
    """A LAMMPS data file's header (atoms, box) and where its Atoms section starts, with the style of its comment."""
    header, atoms_at, in_header = {}, None, True
    for k, line in enumerate(lines[1:], start=1):  # the first line is a comment, always
        text = _strip(line)
        if not text:
            continue
        if text[0].isalpha():  # a section keyword: the header has ended
            in_header = False
            if text == "Atoms":
                atoms_at = k
                break
            continue
        if in_header:
            words = text.split()
            for keyword in _GENERAL_BOX:
                if text.endswith(keyword):
                    raise validate.InvalidFile(path, f"line {k + 1} {line.strip()!r}: a general triclinic box "
                                               "(avec, bvec, cvec) is not read; write the data file with a "
                                               "restricted triclinic or orthogonal box (xlo xhi, ..., xy xz yz)")
            for keyword in _HEADER_WORDS:
                n = len(keyword.split())
                if " ".join(words[-n:]) == keyword and len(words) > n:
                    header[keyword] = (k, words[:-n])
                    break
    if atoms_at is None:
        raise validate.InvalidFile(path, "it has no 'Atoms' section: not a LAMMPS data file, or one without atoms")
    if "atoms" not in header:
        raise validate.InvalidFile(path, "its header has no 'N atoms' line: not a LAMMPS data file")
    k, values = header["atoms"]
    try:
        natoms = int(values[0])
    except ValueError:
        natoms = None
    if natoms is None or len(values) != 1 or not natoms >= 1:
        raise validate.InvalidFile(path, f"line {k + 1} {lines[k].strip()!r}: the number of atoms must be a whole "
                                   "number >= 1")
    bounds = []
    for keyword in ("xlo xhi", "ylo yhi", "zlo zhi"):
        if keyword not in header:
            raise validate.InvalidFile(path, f"its header has no '{keyword}' line: the box bounds are needed")
        bounds.append(_numbers(path, lines, *header[keyword], count=2))
    tilt = _numbers(path, lines, *header["xy xz yz"], count=3) if "xy xz yz" in header else [0.0, 0.0, 0.0]
    (xlo, xhi), (ylo, yhi), (zlo, zhi) = bounds
    xy, xz, yz = tilt
    cell = np.array([[xhi - xlo, 0.0, 0.0], [xy, yhi - ylo, 0.0], [xz, yz, zhi - zlo]])
    comment = lines[atoms_at].split("#", 1)[1].strip() if "#" in lines[atoms_at] else ""
    return dict(natoms=natoms, cell=cell, origin=np.array([xlo, ylo, zlo]), atoms_at=atoms_at, style=comment)


def _numbers(path, lines, k, values, *, count):
    """``count`` finite numbers of header line k, or InvalidFile naming the line."""
    try:
        numbers = [float(v) for v in values]
    except ValueError:
        numbers = []
    if len(numbers) != count or not all(math.isfinite(x) for x in numbers):
        raise validate.InvalidFile(path, f"line {k + 1} {lines[k].strip()!r}: expected {count} finite numbers "
                                   "before the keyword")
    return numbers


def _read_text(path):
    try:
        return path.read_text()
    except UnicodeDecodeError:
        raise validate.InvalidFile(path, "it is not a text file (a binary file? LAMMPS data and text dumps are "
                                   "text)") from None
    except OSError as error:
        raise validate.InvalidFile(path, f"it could not be read ({error.strerror})") from None


def read_lammps_data(path, *, index=-1, atom_style=None):
    """A LAMMPS data file's raw record: atom_style sphere (``id type diameter density x y z [ix iy iz]``, which ase
    does not read) parsed here, another style by ase (no radii). ``index``: 0 or -1 (one frame); ``atom_style``: the
    style when the ``Atoms`` line has no ``# style`` comment.

    >>> import tempfile
    >>> from pathlib import Path
    >>> from derivations.spheres import packing
    >>> pair = packing([[1, 1, 1], [3, 1, 1]], 1.0, cell=[4, 2, 2], periodic=True)
    >>> path = validate.write_atomically(Path(tempfile.mkdtemp()) / "pair.data", lammps_data_text(pair))
    >>> raw = read_lammps_data(path)
    >>> raw["radii"].tolist(), raw["arrays"]["id"].tolist(), raw["pbc"]
    ([1.0, 1.0], [1, 2], None)
    """
    path = readable(path)
    check_atom_style(atom_style)
    if index not in (0, -1):
        raise validate.InvalidFile(path, f"index = {index}: a LAMMPS data file holds one frame (index 0 or -1)")
    lines = _read_text(path).split("\n")  # lines as LAMMPS reads them: a form feed or vertical tab ends none
    layout = _data_layout(path, lines)
    style = atom_style if atom_style is not None else (layout["style"].split() or [""])[0]
    style = style.lower().removesuffix("/kk")
    rows, first = _atom_rows(path, lines, layout)
    widths = {len(r) for r in rows}
    if style == "":
        if widths <= {7, 10}:
            raise validate.InvalidFile(path, "its Atoms section has no '# style' comment, and its 7 or 10 columns "
                                       "fit both atom_style sphere (id type diameter density x y z) and full: add "
                                       "'# sphere' after 'Atoms' (as LAMMPS write_data does) or pass "
                                       "atom_style='sphere'")
        style = None
    if style == "sphere":
        return _sphere_rows(path, rows, first, layout)
    if style is not None and style not in _ASE_DATA_STYLES:
        raise validate.InvalidFile(path, f"atom_style {style!r} is not read: atom_style sphere is read here, and "
                                   f"{', '.join(_ASE_DATA_STYLES)} by ase (then give radius=); write the packing "
                                   "with atom_style sphere")
    import ase.io

    atoms = read_with_ase(path, f"a LAMMPS data file (atom_style {style or 'guessed by ase'})",
                      lambda: ase.io.read(path, format="lammps-data", atom_style=style, read_image_flags=False,
                                          units="metal"))
    raw = raw_of_atoms(atoms, origin=layout["origin"], where=path)
    raw.update(cell=layout["cell"], pbc=None)  # the box has no pbc: periodic= says it
    return raw


def _atom_rows(path, lines, layout):
    """The natoms lines of the Atoms section, split (comments removed), with the index of the first."""
    n, k = layout["natoms"], layout["atoms_at"] + 1
    while k < len(lines) and not _strip(lines[k]):
        k += 1
    first = k
    rows = []
    while len(rows) < n:
        text = _strip(lines[k]) if k < len(lines) else ""
        if not text or text[0].isalpha():
            raise validate.InvalidFile(path, f"its Atoms section has {len(rows)} lines, but the header says {n} "
                                       "atoms: the file is truncated, or the 'N atoms' line is wrong")
        rows.append(text.split())
        k += 1
    while k < len(lines) and not _strip(lines[k]):
        k += 1
    if k < len(lines) and not _strip(lines[k])[0].isalpha():
        raise validate.InvalidFile(path, f"line {k + 1} {lines[k].strip()!r}: more atom lines than the header's "
                                   f"{n} atoms")
    return rows, first


def _sphere_rows(path, rows, first, layout):
    """Atoms lines of atom_style sphere: id type diameter density x y z [ix iy iz] (image flags ignored)."""
    for k, row in enumerate(rows):
        if len(row) not in (7, 10):
            raise validate.InvalidFile(path, f"line {first + k + 1} {' '.join(row)!r}: atom_style sphere lines are "
                                       f"'id type diameter density x y z [ix iy iz]' (7 or 10 numbers), not {len(row)}")
    try:
        table = np.array([row[:7] for row in rows], dtype=float)
    except ValueError:
        table = None
    if table is None or not np.all(np.isfinite(table)):
        for k, row in enumerate(rows):
            try:
                ok = all(math.isfinite(float(v)) for v in row[:7])
            except ValueError:
                ok = False
            if not ok:
                raise validate.InvalidFile(path, f"line {first + k + 1} {' '.join(row)!r}: the fields must be finite "
                                           "numbers (id type diameter density x y z)")
    ids, types = table[:, 0], table[:, 1]
    for name, column in (("id", ids), ("type", types)):
        bad = np.flatnonzero(~((column == np.round(column)) & (column >= 1) & (column <= MAX_ID)))
        if bad.size:
            k = int(bad[0])
            raise validate.InvalidFile(path, f"line {first + k + 1} {' '.join(rows[k])!r}: the atom {name} must be "
                                       "a whole number from 1 to 2^53 - 1")
    order = _id_order(path, ids.astype(np.int64))
    table = table[order]
    return dict(positions=table[:, 4:7] - layout["origin"], precision=coordinate_precision(table[:, 4:7]),
                cell=layout["cell"], pbc=None,
                radii=table[:, 2] / 2.0, radii_from="diameter", numbers=np.zeros(len(table), int),
                arrays={"id": table[:, 0].astype(np.int64), "type": table[:, 1].astype(np.int64)},
                origin=layout["origin"])


def _id_order(path, ids):
    """The order of the atoms by id (as ase orders them), refusing an id given twice."""
    order = np.argsort(ids, kind="stable")
    twice = np.flatnonzero(np.diff(ids[order]) == 0)
    if twice.size:
        raise validate.InvalidFile(path, f"atom id {int(ids[order][twice[0]])} is given twice: ids must be unique")
    return order


def read_lammps_dump(path, *, index=-1):
    """Frame ``index`` of a LAMMPS text dump as a raw record: box, pbc and positions by ase, the radius column here.

    >>> import tempfile
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp()) / "one.dump"
    >>> _ = path.write_text("ITEM: TIMESTEP\\n0\\nITEM: NUMBER OF ATOMS\\n1\\nITEM: BOX BOUNDS pp pp pp\\n0 2\\n0 2\\n"
    ...                     "0 2\\nITEM: ATOMS id type x y z radius\\n1 1 1.0 1.0 1.0 0.5\\n")
    >>> raw = read_lammps_dump(path)
    >>> raw["radii"].tolist(), raw["radii_from"], raw["pbc"]
    ([0.5], 'radius', [True, True, True])
    """
    path = readable(path)
    index = validate.integer(index, "index", fix="the frame number: 0 the first, -1 the last")
    # the frames and their items found as ase finds them (lines split at newlines only; an item anywhere in its
    # line; the three box lines skipped), so that the frame checked here is the frame ase reads, count and all
    lines = _read_text(path).split("\n")
    starts = [k for k, line in enumerate(lines) if "ITEM: TIMESTEP" in line]
    if not starts:
        raise validate.InvalidFile(path, "it has no 'ITEM: TIMESTEP' line: not a LAMMPS text dump")
    if not -len(starts) <= index < len(starts):
        raise validate.InvalidFile(path, f"index = {index}: the dump has {len(starts)} frame(s), 0 to "
                                   f"{len(starts) - 1} (or -1 the last)")
    frame_at = index % len(starts)
    start = starts[frame_at]
    end = starts[frame_at + 1] if frame_at + 1 < len(starts) else len(lines)
    frame = lines[start:end]
    n, flags, columns, rows = None, None, None, None
    k = 2  # after the 'ITEM: TIMESTEP' line and the timestep
    while k < len(frame):
        line = frame[k]
        k += 1
        if "ITEM: NUMBER OF ATOMS" in line:
            line = frame[k] if k < len(frame) else ""
            k += 1
            try:
                n = int(line.split()[0])
            except (ValueError, IndexError):
                raise validate.InvalidFile(path, f"line {start + k}: the number of atoms must be a whole "
                                           "number") from None
        if "ITEM: BOX BOUNDS" in line:
            flags = line.split()[3:]
            k += 3
        if "ITEM: ATOMS" in line:
            columns = line.split()[2:]
            rows = [r.split() for r in frame[k:k + (n or 0)]]
            body = start + k
            break
    if n is None or flags is None or columns is None:
        raise validate.InvalidFile(path, f"frame {index} lacks one of 'ITEM: NUMBER OF ATOMS', 'ITEM: BOX BOUNDS', "
                                   "'ITEM: ATOMS': the file is truncated or not a LAMMPS text dump")
    if len(rows) != n or any(len(r) != len(columns) for r in rows):
        raise validate.InvalidFile(path, f"frame {index}: 'ITEM: ATOMS' needs {n} lines of {len(columns)} fields "
                                   f"({' '.join(columns)}); the file is truncated or damaged near line {body + 1}")
    extra = next((k for k in range(body + n, start + len(frame)) if lines[k].strip()), None)
    if extra is not None:  # ase would read the first n and drop the rest
        raise validate.InvalidFile(path, f"line {extra + 1} {lines[extra].strip()[:60]!r}: more lines in frame {index} "
                                   f"than its {n} atoms ('ITEM: NUMBER OF ATOMS'): the count is wrong or the file "
                                   "is damaged")
    pbc = _dump_pbc(path, flags)
    import ase.io

    atoms = read_with_ase(path, "a LAMMPS text dump", lambda: ase.io.read(path, format="lammps-dump-text", index=index))
    if len(atoms) != n:
        raise validate.InvalidFile(path, f"frame {index}: ase read {len(atoms)} atoms, the frame says {n}")
    scaled = not any(c in columns for c in ("x", "xu"))  # ase puts scaled positions in the cell from 0
    raw = raw_of_atoms(atoms, origin=np.zeros(3) if scaled else atoms.get_celldisp().reshape(3), where=path)
    raw["origin"] = atoms.get_celldisp().reshape(3)
    raw["pbc"] = pbc
    found = [c for c in columns if c.lower() in ("radius", "diameter")]  # any case, radius first
    found.sort(key=lambda c: c.lower() != "radius")
    if found:
        name = found[0]
        values = _dump_column(path, rows, columns, name, body)
        if "id" in columns:
            ids = _dump_column(path, rows, columns, "id", body)
            if not np.all((ids == np.round(ids)) & (np.abs(ids) <= MAX_ID)):
                raise validate.InvalidFile(path, f"frame {index}: the atom ids must be whole numbers of at most "
                                           "2^53 - 1")
            ids = ids.astype(np.int64)
            order = _id_order(path, ids)
            values, ids = values[order], ids[order]
            raw["arrays"]["id"] = ids
        raw["radii"] = values / (2.0 if name.lower() == "diameter" else 1.0)
        raw["radii_from"] = name
    return raw


def _dump_column(path, rows, columns, name, body):
    c = columns.index(name)
    try:
        return np.array([float(r[c]) for r in rows])
    except ValueError:
        k = next(k for k, r in enumerate(rows) if not _is_number(r[c]))
        raise validate.InvalidFile(path, f"line {body + k + 1}: column {name!r} = {rows[k][c]!r} is not a number") from None


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def _dump_pbc(path, flags):
    """pbc from the flags of 'ITEM: BOX BOUNDS' (the last three: pp periodic, ff/fs/fm/... walls); None if absent."""
    flags = [f for f in flags if f not in ("xy", "xz", "yz", "abc", "origin")]
    if not flags:
        return None
    if len(flags) != 3 or any(not re.fullmatch(r"[pfsm]{2}", f) or (("p" in f) and f != "pp") for f in flags):
        raise validate.InvalidFile(path, f"'ITEM: BOX BOUNDS {' '.join(flags)}': expected three boundary flags "
                                   "such as 'pp pp pp' or 'ff ff ff'")
    return [f == "pp" for f in flags]


def lammps_data_text(packing, *, density=1.0):
    """A packing as a LAMMPS data file: ``Atoms # sphere``, ids 1..N in order, the box from the cell from 0 (a packing
    between walls without a cell: the box between its walls).

    >>> from derivations.spheres import packing
    >>> lammps_data_text(packing([[1, 1, 1]], 0.5, cell=[2, 2, 2], periodic=True)).splitlines()[-1]
    '1 1 1.0 1.0 1.0 1.0 1.0'
    """
    from ..spheres import Packing

    if not isinstance(packing, Packing):
        raise ValueError(f"packing: expected a spheres.Packing (readers.as_packing), got {type(packing).__name__}")
    density = validate.real(density, "density", low=0, low_open=True, fix="the spheres' mass density")
    cell = np.asarray(packing.cell, float)
    low = np.zeros(3)
    if not np.any(cell):  # walls tangent to the outermost spheres: the box between them
        low, high = packing.walls.planes[:, 0], packing.walls.planes[:, 1]
        cell = np.diag(high - low)
    scale = float(np.abs(cell).max())
    upper = (cell[0, 1], cell[0, 2], cell[1, 2])
    if not (max(abs(u) for u in upper) <= 1e-12 * scale and np.all(np.diag(cell) > 0)):
        raise ValueError(f"cell {cell.tolist()} is not in LAMMPS's form (a along x, b in the xy plane, positive "
                         "diagonal): rotate the packing so that its first edge is along x and its second in the xy "
                         "plane")
    name = " ".join(str(packing.name or packing.source or "").split())
    lines = [f"LAMMPS data file (atom_style sphere) of {len(packing)} spheres{f' ({name})' if name else ''}, written by "
             f"derivations.packing_moduli.readers; {'periodic box' if packing.periodic else 'walls: the box faces'}",
             "", f"{len(packing)} atoms", "1 atom types", ""]
    lines += [f"{float(low[k])!r} {float(low[k] + cell[k, k])!r} {a}lo {a}hi" for k, a in enumerate("xyz")]
    tilt = (cell[1, 0], cell[2, 0], cell[2, 1])
    if any(tilt):
        lines.append(" ".join(repr(float(t)) for t in tilt) + " xy xz yz")
    lines += ["", "Atoms # sphere", ""]
    lines += [f"{s + 1} 1 {2 * float(r)!r} {density!r} {float(x)!r} {float(y)!r} {float(z)!r}"
              for s, ((x, y, z), r) in enumerate(zip(packing.positions, packing.radii))]
    return "\n".join(lines) + "\n"
