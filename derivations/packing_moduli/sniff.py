"""What a packing file is before any reader touches it: text or not, and (extended XYZ) whether its frames add up.

A reader that trusts a file's own counts can be made to work for hours (a
count line of 10^10 above four atom lines) or fail deep inside with another
program's message. ``check_text`` reads the start of the file and refuses,
naming the file, what is not a text packing: compressed files (gzip, bzip2,
xz, zip, zstd), binary data, a UTF-8 byte-order mark. ``check_xyz`` walks the
count lines of an (extended) XYZ file against the lines it has, and the rows of
the frame to be read against the columns its ``Properties`` declare, before
ase reads it. ``local_copy`` gives a reader a regular file for a pipe
(``/dev/stdin``), whose size says nothing of its contents.

>>> import tempfile
>>> from pathlib import Path
>>> path = Path(tempfile.mkdtemp()) / "bad.xyz"
>>> _ = path.write_text('10000000000\\nProperties=species:S:1:pos:R:3\\nX 0 0 0\\n')
>>> check_xyz(path, index=-1)  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
derivations.validate.InvalidFile: ...bad.xyz: line 1 says 10000000000 atoms, but the file has 1 line after the frame's comment line: the count is wrong or the file is truncated
"""
import contextlib
import os
import shutil
import stat
import tempfile
from pathlib import Path

from .. import validate

__all__ = ["COMPRESSED", "MAX_PIPE_BYTES", "check_text", "check_xyz", "local_copy", "looks_like_xyz"]

#: The magic numbers of compressed files a user may give by mistake, and what to do.
COMPRESSED = {b"\x1f\x8b": "gzip-compressed: decompress it first (gunzip)",
              b"BZh": "bzip2-compressed: decompress it first (bunzip2)",
              b"\xfd7zXZ\x00": "xz-compressed: decompress it first (unxz)",
              b"PK\x03\x04": "a zip archive: extract the packing file from it first",
              b"\x28\xb5\x2f\xfd": "zstd-compressed: decompress it first (unzstd)"}
#: The most a pipe may hold (bytes): a packing of 10^7 spheres in extended XYZ is about 1 GB.
MAX_PIPE_BYTES = 4 << 30
_HEAD = 1 << 20  # the bytes checked for text


def check_text(path):
    """Refuse (``InvalidFile``) a file that is compressed, binary or starts with a byte-order mark.

    >>> import tempfile, gzip
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp()) / "p.data"
    >>> _ = path.write_bytes(gzip.compress(b"4 atoms"))
    >>> check_text(path)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: ...p.data: it is gzip-compressed: decompress it first (gunzip)
    """
    with open(path, "rb") as handle:
        head = handle.read(_HEAD)
    for magic, what in COMPRESSED.items():
        if head.startswith(magic):
            raise validate.InvalidFile(path, f"it is {what}")
    if head.startswith(b"\xef\xbb\xbf"):
        raise validate.InvalidFile(path, "it starts with a UTF-8 byte-order mark (as some Windows editors write): "
                                         "save it as plain UTF-8 without one")
    if head.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise validate.InvalidFile(path, "it is UTF-16 text: save it as plain UTF-8 (or ASCII)")
    zero = head.find(bytes(1))
    if zero >= 0:
        raise validate.InvalidFile(path, f"it is not a text file (a zero byte at byte {zero}): a packing file is text")
    try:
        head.decode("utf-8")
    except UnicodeDecodeError as error:
        if error.start < len(head) - 4:  # not just a character cut at the end of the sample
            raise validate.InvalidFile(path, f"it is not UTF-8 text (byte {error.start} is 0x{head[error.start]:02x}): "
                                             "a packing file is text") from None


def looks_like_xyz(path):
    """Whether the file starts as XYZ does: a line with one whole number (the count).

    >>> import tempfile
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp()) / "p"
    >>> _ = path.write_text("2\\ncomment\\n")
    >>> looks_like_xyz(path)
    True
    """
    with open(path, "rb") as handle:
        first = handle.readline(200).strip()
    return first.lstrip(b"+-").isdigit()


def _columns(comment):
    """The number of columns an extended XYZ comment line's Properties declare (4 without Properties), or None."""
    text = comment.decode("utf-8", "replace")
    for part in text.split():
        if part.startswith("Properties="):
            fields = part[len("Properties="):].strip("\"'").split(":")
            if len(fields) % 3:
                return None
            try:
                return sum(int(fields[k + 2]) for k in range(0, len(fields), 3))
            except ValueError:
                return None
    return 4


def check_xyz(path, *, index):
    """Check an (extended) XYZ file's frames before ase reads it (``InvalidFile`` naming the line), in one pass.

    Every frame is a count line N >= 1, a comment line and N atom lines; the
    frame ``index`` must exist and each of its atom lines must have the
    columns its ``Properties`` declare. Blank lines may end the file.

    >>> import tempfile
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp()) / "short.xyz"
    >>> _ = path.write_text('2\\nProperties=species:S:1:pos:R:3:radius:R:1\\nX 0 0 0 1\\nX 2 0 0\\n')
    >>> check_xyz(path, index=0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: ...short.xyz: line 4 has 4 columns, but the comment line's Properties declare 5 (species:S:1:pos:R:3:radius:R:1)
    """
    data = Path(path).read_bytes()
    lines = data.split(b"\n")
    while lines and not lines[-1].strip():
        lines.pop()
    frames, at = [], 0
    while at < len(lines):
        count = lines[at].strip()
        if not count.lstrip(b"+").isdigit():
            shown = count[:40].decode("utf-8", "replace")
            if not frames:
                raise validate.InvalidFile(path, f"line 1 should be the count line (the number of atoms), but it is "
                                                 f"{shown!r}: is it an (extended) XYZ file?")
            raise validate.InvalidFile(path, f"line {frames[-1] + 1} says {int(lines[frames[-1]])} atoms, but line "
                                             f"{at + 1}, where the next frame would start, is {shown!r}: the count is "
                                             "smaller than the frame's atom lines")
        n = int(count)
        if n < 1:
            raise validate.InvalidFile(path, f"line {at + 1} says {n} atoms: a frame holds at least one sphere")
        after = len(lines) - at - 2
        if n > after:
            raise validate.InvalidFile(path, f"line {at + 1} says {n} atoms, but the file has {max(after, 0)} line"
                                             f"{'' if after == 1 else 's'} after the frame's comment line: the count "
                                             "is wrong or the file is truncated")
        frames.append(at)
        at += n + 2
    if not frames:
        raise validate.InvalidFile(path, "it holds no frame")
    if not -len(frames) <= index < len(frames):
        raise validate.InvalidFile(path, f"index = {index}: it has {len(frames)} frame{'s' if len(frames) > 1 else ''} "
                                         "(frames count from 0; -1 is the last)")
    start = frames[index]
    n = int(lines[start].strip())
    columns = _columns(lines[start + 1])
    if columns is None:
        raise validate.InvalidFile(path, f"line {start + 2}: its Properties= is not name:type:count triples")
    declared = next((p for p in lines[start + 1].decode("utf-8", "replace").split() if p.startswith("Properties=")),
                    "Properties=species:S:1:pos:R:3 (the default)")
    for k in range(start + 2, start + 2 + n):
        found = len(lines[k].split())
        if found != columns and not (columns == 4 and found > 4):  # plain XYZ rows may carry extra columns
            raise validate.InvalidFile(path, f"line {k + 1} has {found} columns, but the comment line's Properties "
                                             f"declare {columns} ({declared.partition('=')[2].strip(chr(34))})")


@contextlib.contextmanager
def local_copy(path):
    """The path itself for a regular file; for a pipe or device (``/dev/stdin``), a temporary copy of what it holds.

    >>> with local_copy(__file__) as p:
    ...     p == Path(__file__)
    True
    """
    path = Path(path)
    if stat.S_ISREG(os.stat(path).st_mode):
        yield path
        return
    folder = tempfile.mkdtemp(prefix="granular-moduli-")
    try:
        copy = Path(folder) / (path.name or "stdin")
        with open(path, "rb") as source, open(copy, "wb") as target:
            shutil.copyfileobj(_Limited(source, MAX_PIPE_BYTES, path), target)
        if copy.stat().st_size == 0:
            raise validate.InvalidFile(path, "it is empty: nothing came through it (a packing file holds at least "
                                             "one sphere)")
        yield copy
    finally:
        shutil.rmtree(folder, ignore_errors=True)


class _Limited:
    """A binary stream that refuses to give more than ``limit`` bytes."""

    def __init__(self, stream, limit, path):
        self.stream, self.left, self.path = stream, limit, path

    def read(self, size=-1):
        chunk = self.stream.read(1 << 20 if size is None or size < 0 else size)
        self.left -= len(chunk)
        if self.left < 0:
            raise validate.InvalidFile(self.path, f"it holds more than {MAX_PIPE_BYTES >> 30} GB: write the packing to a "
                                                  "file and give its path")
        return chunk
