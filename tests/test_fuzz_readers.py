"""Fuzzing the packing readers (``packing_moduli.read_packing``; issue 26): damaged files are refused, never trusted.

Valid files of the kinds a user brings are written first: extended XYZ and LAMMPS data files (``atom_style
sphere``) by ``write_packing`` (a bidisperse periodic crystal, eight spheres in a box with walls), and LAMMPS text
dumps as LAMMPS writes them (a radius column, ids out of order, periodic; a diameter column, walls, two frames).
hypothesis then damages each with one to four random edits: a line deleted, duplicated or two swapped, a count
changed (one more, one fewer, zero, negative, 10^10, 2^63), a token replaced by garbage, NaN, inf, a huge, tiny or
malformed number, the file truncated, bytes inserted, a byte flipped. For every damaged file ``read_packing``

- returns within the deadline (a hang is ended by an alarm and fails the test, also when ase's reader swallows it);
- raises nothing but ``validate.InvalidFile`` naming the file, or a ValueError whose message names it;
- or returns a ``spheres.Packing`` that describes a packing: finite centres (inside the walls, or wrapped into a
  periodic cell of positive volume), one positive finite radius per centre, and as many spheres as the file's own
  count says (the XYZ count line, the data file's ``N atoms``, the dump's ``NUMBER OF ATOMS``) and as it has atom
  lines (none dropped).

``derandomize=True`` makes the examples the same on every run; they are few (the module runs in some 10 s). The
last tests keep what a longer, random run of the fuzzer found (18 000 examples; each failed before its fix): a
sphere larger than its periodic cell and a too skewed cell, which hung the neighbour search; atom ids beyond 2^53
wrapped or rounded into other ids; a dump frame that ase reads but the reader did not check (a hang), or with more
atom lines than its count (spheres dropped); a data file's lines split where LAMMPS does not split them.
"""
import math
import re
import signal
import tempfile
from datetime import timedelta
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from derivations import spheres, validate
from derivations.packing_moduli import read_packing, write_packing
from test_packing_readers import dump_frame  # the valid dump the reader's own tests use

SETTINGS = settings(max_examples=300, deadline=timedelta(seconds=10), derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
HANG_SECONDS = 30  # an example still reading after this long is a hang


def _valid_files():
    """{name: (bytes, periodic= for read_packing)}: one valid file of each kind, each read once as it is."""
    small = math.sqrt(3) - 1  # a CsCl-like crystal: R = 1 on a simple cubic lattice, R = sqrt3 - 1 at the centre
    cscl = spheres.packing([[0, 0, 0], [1, 1, 1]], [1.0, small], cell=[2.0, 2.0, 2.0], periodic=True)
    box = spheres.packing(1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T, 1.0, cell=[4.0, 4.0, 4.0], periodic=False)
    files = {"run.dump": (dump_frame(0, "pp pp pp", "radius", (0.5, 0.4, 0.6)).encode(), None),
             "walls.lammpstrj": ((dump_frame(0, "ff ff ff", "diameter", (0.5, 0.4, 0.6))
                                  + dump_frame(100, "ff ff ff", "diameter", (0.5, 0.45, 0.55))).encode(), None)}
    with tempfile.TemporaryDirectory(prefix="fuzz-valid-") as folder:
        for name, packing in (("cscl", cscl), ("box", box)):
            for fmt, suffix in (("extxyz", ".xyz"), ("lammps-data", ".data")):
                path = write_packing(packing, Path(folder) / f"{name}{suffix}", format=fmt)
                files[path.name] = (path.read_bytes(), packing.periodic if fmt == "lammps-data" else None)
        for name, (data, periodic) in files.items():  # each reads as it is: the damage is what the fuzzer adds
            (Path(folder) / name).write_bytes(data)
            read_packing(Path(folder) / name, periodic=periodic)
    return files


VALID = _valid_files()

GARBAGE = [b"nan", b"NaN", b"-nan", b"inf", b"-inf", b"Infinity", b"1e308", b"-1e308", b"1e309", b"1e-320", b"5e-324",
           b"0", b"-0", b"-0.0", b"-1", b"1e-300", b"10000000000", b"99999999999999999999999", b"2.5.1", b"1e", b"0x10",
           b"1_000", b"+-1", b"abc", b"", b"T", b"F", b"\"", b"=", b":", b"#", b"atoms", b"Atoms", b"ITEM:",
           b"\xc3\xa9", b"\xff\xfe", b"\x00", b"\t", b"\r", "\u0663".encode()]
COUNTS = [0, 1, 2, 3, 5, -1, 10**10, 2**63]

where = st.integers(0, 10**6)  # a line, token or byte, taken modulo their number
tokens = st.one_of(st.sampled_from(GARBAGE), st.floats().map(lambda x: repr(x).encode()),
                   st.integers(-10**20, 10**20).map(lambda n: str(n).encode()))
counts = st.one_of(st.tuples(st.just("value"), st.sampled_from(COUNTS)),
                   st.tuples(st.just("delta"), st.sampled_from([-1, 1])))
edits = st.one_of(
    st.tuples(st.just("delete"), where),
    st.tuples(st.just("duplicate"), where),
    st.tuples(st.just("swap"), where, where),
    st.tuples(st.just("count"), where, counts),
    st.tuples(st.just("token"), where, where, tokens),
    st.tuples(st.just("truncate"), st.floats(0.0, 1.0)),
    st.tuples(st.just("insert"), where, st.binary(min_size=1, max_size=8)),
    st.tuples(st.just("flip"), where, st.integers(1, 255)),
)


def damage(data, edit):
    """The bytes of a file after one edit (positions taken modulo the file's lines or bytes)."""
    kind, *args = edit
    lines = data.split(b"\n")
    if kind == "delete":
        del lines[args[0] % len(lines)]
    elif kind == "duplicate":
        k = args[0] % len(lines)
        lines.insert(k, lines[k])
    elif kind == "swap":
        a, b = args[0] % len(lines), args[1] % len(lines)
        lines[a], lines[b] = lines[b], lines[a]
    elif kind == "count":  # a line that starts with a whole number: that number changed (a delta, or a value)
        counted = [k for k, line in enumerate(lines) if re.match(rb"\s*\d+(\s|$)", line)]
        if counted:
            k = counted[args[0] % len(counted)]
            how, value = args[1]
            new = int(lines[k].split()[0]) + value if how == "delta" else value
            lines[k] = re.sub(rb"\d+", str(new).encode(), lines[k], count=1)
    elif kind == "token":
        k = args[0] % len(lines)
        tokens = lines[k].split()
        if tokens:
            tokens[args[1] % len(tokens)] = args[2]
            lines[k] = b" ".join(tokens)
    elif kind == "truncate":
        return data[: int(args[0] * len(data))]
    elif kind == "insert":
        at = args[0] % (len(data) + 1)
        return data[:at] + args[1] + data[at:]
    elif kind == "flip" and data:
        data = bytearray(data)
        data[args[0] % len(data)] ^= args[1]
        return bytes(data)
    return b"\n".join(lines)


class Hang(Exception):
    """A reader still working after HANG_SECONDS."""


def _alarm(signum, frame):
    raise Hang(f"read_packing still reading after {HANG_SECONDS} s")


def read_within(path, periodic):
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, HANG_SECONDS)
    try:
        return read_packing(path, periodic=periodic)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _int(text):
    try:
        return int(text)
    except ValueError:
        return None


def counts_in(data, name):
    """(declared, present): the spheres the damaged file's count says the frame read holds, and the atom lines it has
    (None where that cannot be told; an XYZ file's frames are walked by their counts, so the two agree there)."""
    lines = data.decode("utf-8", "replace").replace("\r\n", "\n").replace("\r", "\n").split("\n")
    if name.endswith(".xyz"):
        while lines and not lines[-1].strip():
            lines.pop()
        at, last = 0, None
        while at < len(lines) and _int(lines[at].strip()) is not None and _int(lines[at].strip()) >= 1:
            last = _int(lines[at].strip())
            at += last + 2
        return last, None
    if name.endswith(".data"):
        declared, present, section = None, None, False
        for line in lines[1:]:
            text = line.split("#", 1)[0].strip()
            if text and text[0].isalpha():
                if section:
                    break
                section = text == "Atoms"
                present = 0 if section else present
            elif section and text:
                present += 1
            elif not section and len(text.split()) == 2 and text.split()[1] == "atoms" and present is None:
                declared = _int(text.split()[0])
        return declared, present
    starts = [k for k, line in enumerate(lines) if "ITEM: TIMESTEP" in line]
    frame = lines[starts[-1]:] if starts else []
    counts = [_int(frame[k + 1].split()[0]) if k + 1 < len(frame) and frame[k + 1].split() else None
              for k, line in enumerate(frame) if "ITEM: NUMBER OF ATOMS" in line]
    atoms = [k for k, line in enumerate(frame) if "ITEM: ATOMS" in line]
    present = sum(1 for line in frame[atoms[0] + 1:] if line.strip()) if atoms else None
    return (counts[-1] if counts else None), present


def check_read(name, data, tmp_root):
    """Read the damaged file: a clear refusal naming it, or a packing that is one."""
    periodic = VALID[name][1]
    path = Path(tempfile.mkdtemp(dir=tmp_root)) / name
    path.write_bytes(data)
    try:
        p = read_within(path, periodic)
    except validate.InvalidFile as error:
        assert error.path in (path, Path(str(path))) and str(path) in str(error), error
        assert "still reading after" not in str(error), error  # a hang inside ase, ended by the alarm
        return "refused"
    except ValueError as error:
        assert str(path) in str(error) or path.name in str(error), f"a ValueError not naming the file: {error}"
        return "refused"
    n = len(p)
    assert isinstance(p, spheres.Packing) and n >= 1
    assert p.positions.shape == (n, 3) and np.isfinite(p.positions).all()
    assert p.radii.shape == (n,) and np.isfinite(p.radii).all() and (p.radii > 0).all()
    assert np.isfinite(p.cell).all()
    if p.periodic:
        assert np.linalg.det(p.cell) > 0
        fractional = np.linalg.solve(p.cell.T, p.positions.T).T
        assert np.all((fractional >= -1e-9) & (fractional <= 1 + 1e-9))
    else:
        planes = p.walls.planes
        assert np.isfinite(planes).all() and np.all(planes[:, 0] < planes[:, 1])
        assert np.all((p.positions >= planes[:, 0]) & (p.positions <= planes[:, 1]))
        assert p.walls.masks.shape == (n, 3, 2)
    declared, present = counts_in(data, name)
    assert declared in (None, n), f"the file says {declared} spheres, the packing read has {n}"
    assert present in (None, n), f"the file has {present} atom lines, the packing read has {n} spheres"
    return "read"


@pytest.fixture(scope="module")
def tmp_root(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


@pytest.mark.parametrize("name", sorted(VALID))
@SETTINGS
@given(damages=st.lists(edits, min_size=1, max_size=4))
def test_a_damaged_packing_file_is_refused_naming_it_or_read_as_a_packing(tmp_root, name, damages):
    data = VALID[name][0]
    for edit in damages:
        data = damage(data, edit)
    check_read(name, data, tmp_root)


@pytest.mark.parametrize("name", sorted(VALID))
def test_the_undamaged_files_read_and_simple_damage_is_refused(tmp_root, name):
    """The fuzzer's baseline: each valid file reads as a packing, and damage everyone would refuse is refused."""
    data = VALID[name][0]
    assert check_read(name, data, tmp_root) == "read"
    if name.endswith((".dump", ".lammpstrj")):  # every frame's count
        counted = data.replace(b"NUMBER OF ATOMS\n3\n", b"NUMBER OF ATOMS\n10000000000\n")
    else:  # the first line that starts with a number: the XYZ count line, the data file's 'N atoms'
        counted = damage(data, ("count", 0, ("value", 10**10)))
    assert counted != data and check_read(name, counted, tmp_root) == "refused"
    for edit in (("insert", 0, b"\x00"), ("flip", 0, 0x80), ("truncate", 0.3)):
        assert check_read(name, damage(data, edit), tmp_root) == "refused", edit


# ----------------------------------------------------------------------------------------- what the fuzzer found

def _refusal(tmp_root, name, text, periodic=None):
    path = Path(tempfile.mkdtemp(dir=tmp_root)) / name
    path.write_text(text)
    with pytest.raises(validate.InvalidFile) as caught:
        read_within(path, periodic)
    assert caught.value.path == path
    return caught.value.problem


def test_a_sphere_larger_than_its_periodic_cell_is_refused_before_the_search(tmp_root):
    """A radius of 7619285 in a cell of side 2 (one damaged token): the image search would look through ~10^20 images
    (it hung); the sphere overlaps its own images by far more than half, which Minkowski's theorem says at once."""
    xyz = ('2\nLattice="2.0 0.0 0.0 0.0 2.0 0.0 0.0 0.0 2.0" Properties=species:S:1:pos:R:3:radii:R:1 pbc="T T T"\n'
           "X 1.0 1.0 1.0 7619285\nX 0.0 0.0 0.0 1.0\n")
    problem = _refusal(tmp_root, "big.xyz", xyz)
    assert "sphere 0 has radius 7.61928e+06, too large for the periodic cell (volume 8)" in problem
    dump = dump_frame(0, "pp pp pp", "radius", (52139, 0.4, 0.6))
    assert "id 1) has radius 52139, too large for the periodic cell (volume 16)" in _refusal(tmp_root, "big.dump", dump)
    # the early bound is Minkowski's (a ball of volume above 8 V holds a lattice vector shorter than R: R > 2.48 in the
    # SC cell of side 2); below it the search's own rule still refuses R > 2 (the image at 2 closer than R), and
    # R = 1.99 is a packing, touching its images across the faces, edges and corners (each image pair once)
    minkowski = (3 * 8 * 2.0**3 / (4 * math.pi)) ** (1 / 3)
    assert len(spheres.packing([[0, 0, 0]], 1.99, cell=[2.0] * 3, periodic=True).contacts) == 3 + 6 + 4
    with pytest.raises(ValueError, match="its own periodic image overlap by more than half"):
        spheres.packing([[0, 0, 0]], 0.999 * minkowski, cell=[2.0] * 3, periodic=True)
    with pytest.raises(ValueError, match="too large for the periodic cell"):
        spheres.packing([[0, 0, 0]], 1.001 * minkowski, cell=[2.0] * 3, periodic=True)


def test_a_cell_too_skewed_for_the_image_search_is_refused_saying_so(tmp_root):
    """The unit cube lattice given by the edges (2, 0, 0), (10^9, 2, 0), (0, 0, 2): a sound lattice, but the search
    through its images would need some 10^9 of them; refused with the fix (reduce the cell). Reduced, it reads."""
    from ase.geometry import minkowski_reduce

    skewed = np.array([[2.0, 0, 0], [1e9, 2.0, 0], [0, 0, 2.0]])
    xyz = (f'2\nLattice="{" ".join(repr(float(v)) for v in skewed.ravel())}" Properties=species:S:1:pos:R:3:radii:R:1 '
           'pbc="T T T"\nX 0.0 0.0 0.0 1.0\nX 1.0 1.0 1.0 0.7320508075688772\n')
    problem = _refusal(tmp_root, "skewed.xyz", xyz)
    assert "too thin or too skewed" in problem and "ase.geometry.minkowski_reduce" in problem
    reduced, _ = minkowski_reduce(skewed)
    p = spheres.packing([[0, 0, 0], [1, 1, 1]], [1.0, math.sqrt(3) - 1], cell=reduced, periodic=True)
    assert len(p.contacts) == 11  # the CsCl crystal: 3 large-large edges and 8 large-small half-diagonals


@pytest.mark.parametrize("id_text", ["1e20", "9007199254740993", "inf"])
def test_an_atom_id_beyond_2_to_the_53_is_refused_not_wrapped(tmp_root, id_text):
    """An id of 1e20 was cast to int64 as -9223372036854775808 and returned as the sphere's id; 2^53 + 1 parses as
    2^53 (another id). Data files and dumps refuse ids (and a data file's types) that are not exact whole numbers."""
    data, _ = VALID["cscl.data"]
    lines = data.decode().split("\n")
    k = next(k for k, line in enumerate(lines) if line.startswith("2 1 "))
    lines[k] = id_text + lines[k][1:]
    if id_text != "inf":  # a data file's non-finite field is refused by its own rule
        assert "a whole number from 1 to 2^53" in _refusal(tmp_root, "id.data", "\n".join(lines), periodic=True)
    lines[k] = "2 " + id_text + lines[k][len(id_text) + 2:]  # as the type
    assert "type must be" in _refusal(tmp_root, "type.data", "\n".join(lines), periodic=True) or id_text == "inf"
    dump = dump_frame(0, "pp pp pp", "radius", (0.5, 0.4, 0.6)).replace("\n2 2 0.0", f"\n{id_text} 2 0.0")
    problem = _refusal(tmp_root, "id.dump", dump)  # ase refuses an id that is not an int64 itself
    if id_text == "9007199254740993":  # an int64 to ase, 2^53 as a float
        assert "the atom ids must be whole numbers of at most 2^53 - 1" in problem
    else:
        assert "could not convert" in problem


def test_a_dump_frame_is_the_frame_ase_reads_and_holds_just_its_atoms(tmp_root):
    """ase finds a dump's frames by 'ITEM: TIMESTEP' anywhere in a line, the reader here did by its start: a damaged
    second frame (' ITEM: TIMESTEP', a count of 10^10) was not checked, and ase then read 10^10 lines (it hung).
    And a frame with more atom lines than its count lost the extra spheres without a word (ase reads the first n)."""
    good = dump_frame(0, "pp pp pp", "radius", (0.5, 0.4, 0.6))
    hidden = good + " " + dump_frame(5, "pp pp pp", "radius", (0.5, 0.4, 0.6)).replace("ATOMS\n3\n", "ATOMS\n10000000000\n")
    assert "'ITEM: ATOMS' needs 10000000000 lines" in _refusal(tmp_root, "hidden.dump", hidden)
    fewer = good.replace("ATOMS\n3\n", "ATOMS\n2\n")
    problem = _refusal(tmp_root, "n.dump", fewer)
    assert "line 12 '2 2 0.0 0.0 0.0 0.4': more lines in frame -1 than its 2 atoms" in problem
    two = good.replace("ATOMS\n3\n", "ATOMS\n2\n") + dump_frame(100, "pp pp pp", "radius", (0.5, 0.45, 0.55))
    path = Path(tempfile.mkdtemp(dir=tmp_root)) / "two.dump"
    path.write_text(two)
    assert read_within(path, None).radii.tolist() == [0.5, 0.45, 0.55]  # the last frame is whole: read
    with pytest.raises(validate.InvalidFile, match="more lines in frame 0 than its 2 atoms"):
        read_packing(path, index=0)


@pytest.mark.parametrize("separator", ["\v", "\f", "\x1c", "\u2028"])
def test_a_data_file_s_lines_end_at_newlines_only(tmp_root, separator):
    """LAMMPS reads a data file line by line at newlines: two atom lines joined by a vertical tab (a newline with
    one bit flipped) or a form feed are one line, so the section is an atom short: refused, not read as two atoms
    (str.splitlines took them so)."""
    data, _ = VALID["box.data"]
    joined = data.decode().replace("1.0 3.0\n7 1", f"1.0 3.0{separator}7 1")
    assert joined != data.decode()
    assert "its Atoms section has 7 lines, but the header says 8 atoms" in _refusal(tmp_root, "joined.data", joined,
                                                                                  periodic=False)
