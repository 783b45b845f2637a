"""packing_moduli.sniff: what a packing file is before a reader trusts it (issue 26).

Each refusal is paired with the edge that is accepted, so that each test could fail: a gzip file refused and
the same text uncompressed read; a count one too large refused and the exact count read; a row one column short
refused and the declared columns read. Through ``read_packing`` the refusals name the file the user gave, and a
count of 10^10 is refused before any reader allocates it.
"""
import bz2
import gzip
import lzma
import os
import threading
import time
import zipfile

import pytest

from derivations import lattice
from derivations.packing_moduli import read_packing, sniff, write_packing
from derivations.validate import InvalidFile

FRAME = ("2\nProperties=species:S:1:pos:R:3:radius:R:1\n"
         "X 0 0 0 1\nX 2 0 0 1\n")


def written(tmp_path, data, name="p.xyz"):
    path = tmp_path / name
    (path.write_bytes if isinstance(data, bytes) else path.write_text)(data)
    return path


@pytest.mark.parametrize("pack, says", [(gzip.compress, "gzip"), (bz2.compress, "bzip2"), (lzma.compress, "xz")])
def test_compressed_files_are_refused_and_named(tmp_path, pack, says):
    path = written(tmp_path, pack(FRAME.encode()))
    with pytest.raises(InvalidFile, match=f"p.xyz: it is {says}-compressed"):
        sniff.check_text(path)
    sniff.check_text(written(tmp_path, FRAME, "plain.xyz"))  # the same text uncompressed passes


def test_zip_archives_and_zstd_are_refused(tmp_path):
    archive = tmp_path / "p.zip"
    with zipfile.ZipFile(archive, "w") as out:
        out.writestr("p.xyz", FRAME)
    with pytest.raises(InvalidFile, match="zip archive"):
        sniff.check_text(archive)
    with pytest.raises(InvalidFile, match="zstd"):
        sniff.check_text(written(tmp_path, b"\x28\xb5\x2f\xfd" + b"\x00" * 8))


@pytest.mark.parametrize("data, says", [(b"\xef\xbb\xbf" + FRAME.encode(), "byte-order mark"),
                                        (FRAME.encode("utf-16"), "UTF-16"),
                                        (FRAME.encode()[:20] + b"\x00" + FRAME.encode()[20:], "zero byte at byte 20"),
                                        (FRAME.encode().replace(b"X 2", b"\xe9 2"), "not UTF-8 text \\(byte 54 is 0xe9\\)")])
def test_text_that_is_not_plain_utf8_is_refused_at_its_byte(tmp_path, data, says):
    with pytest.raises(InvalidFile, match=says):
        sniff.check_text(written(tmp_path, data))


def test_utf8_text_and_a_character_cut_at_the_sample_end_pass(tmp_path, monkeypatch):
    sniff.check_text(written(tmp_path, FRAME.replace("Properties", "Å Properties")))  # non-ASCII UTF-8 is text
    monkeypatch.setattr(sniff, "_HEAD", len(FRAME.encode()) + 1)  # the sample ends inside the two bytes of "é"
    sniff.check_text(written(tmp_path, FRAME + "é"))


def test_looks_like_xyz_is_a_count_on_the_first_line(tmp_path):
    assert sniff.looks_like_xyz(written(tmp_path, FRAME))
    assert not sniff.looks_like_xyz(written(tmp_path, "LAMMPS data file\n\n2 atoms\n"))


@pytest.mark.parametrize("text, says", [
    (FRAME.replace("2\n", "3\n", 1), "line 1 says 3 atoms, but the file has 2 lines after"),
    (FRAME.replace("2\n", "10000000000\n", 1), "line 1 says 10000000000 atoms"),
    (FRAME.replace("2\n", "1\n", 1), "line 1 says 1 atoms, but line 4, where the next frame would start"),
    (FRAME.replace("2\n", "0\n", 1), "line 1 says 0 atoms: a frame holds at least one sphere"),
    (FRAME.replace("2\n", "two\n", 1), "line 1 should be the count line"),
    (FRAME.replace("X 2 0 0 1", "X 2 0 0"), "line 4 has 4 columns, but the comment line's Properties declare 5"),
    (FRAME.replace("radius:R:1", "radius:R"), "line 2: its Properties= is not name:type:count triples"),
    ("\n\n", "it holds no frame"),
])
def test_frames_that_do_not_add_up_are_refused_at_their_line(tmp_path, text, says):
    with pytest.raises(InvalidFile, match=says):
        sniff.check_xyz(written(tmp_path, text), index=-1)


def test_exact_frames_pass_and_the_index_must_exist(tmp_path):
    two = written(tmp_path, FRAME + FRAME.replace("radius:R:1", "radius:R:1:id:I:1").replace(" 1\n", " 1 7\n") + "\n\n")
    for index in (0, 1, -1, -2):
        sniff.check_xyz(two, index=index)
    for index in (2, -3):
        with pytest.raises(InvalidFile, match=f"index = {index}: it has 2 frames"):
            sniff.check_xyz(two, index=index)
    sniff.check_xyz(written(tmp_path, "1\nplain\nX 0 0 0 extra\n"), index=0)  # plain XYZ rows may have more columns


def test_read_packing_refuses_a_huge_count_at_once_and_names_the_file(tmp_path):
    path = tmp_path / "fcc.xyz"
    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")
    text = path.read_text()
    assert len(read_packing(path)) == 4  # the exact count reads
    bad = written(tmp_path, text.replace("4\n", "10000000000\n", 1), "huge.xyz")
    start = time.perf_counter()
    with pytest.raises(InvalidFile, match="huge.xyz: line 1 says 10000000000 atoms"):
        read_packing(bad)
    assert time.perf_counter() - start < 5
    with pytest.raises(InvalidFile, match="packed.xyz: it is gzip-compressed"):
        read_packing(written(tmp_path, gzip.compress(text.encode()), "packed.xyz"))


def test_local_copy_is_the_file_itself_or_a_copy_of_a_pipe(tmp_path):
    path = written(tmp_path, FRAME)
    with sniff.local_copy(path) as local:
        assert local == path
    read, write = os.pipe()
    writer = threading.Thread(target=lambda: (os.write(write, FRAME.encode()), os.close(write)))
    writer.start()
    with sniff.local_copy(f"/dev/fd/{read}") as local:
        assert local != path and local.read_text() == FRAME
        folder = local.parent
    writer.join()
    os.close(read)
    assert not folder.exists()  # the copy is removed


def test_an_empty_or_endless_pipe_is_refused(monkeypatch):
    read, write = os.pipe()
    os.close(write)
    with pytest.raises(InvalidFile, match="it is empty: nothing came through it"):
        with sniff.local_copy(f"/dev/fd/{read}"):
            pass
    os.close(read)
    monkeypatch.setattr(sniff, "MAX_PIPE_BYTES", 10)
    read, write = os.pipe()
    os.write(write, b"x" * 11)
    os.close(write)
    with pytest.raises(InvalidFile, match="it holds more than"):
        with sniff.local_copy(f"/dev/fd/{read}"):
            pass
    os.close(read)


def test_read_packing_reads_a_pipe_and_names_it_in_errors(tmp_path):
    path = tmp_path / "fcc.xyz"
    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")
    for text, ok in ((path.read_text(), True), (path.read_text().replace("4\n", "5\n", 1), False)):
        read, write = os.pipe()
        writer = threading.Thread(target=lambda: (os.write(write, text.encode()), os.close(write)))
        writer.start()
        name = f"/dev/fd/{read}"
        if ok:
            assert len(read_packing(name, format="extxyz")) == 4
        else:
            with pytest.raises(InvalidFile, match=f"^{name}: line 1 says 5 atoms"):
                read_packing(name, format="extxyz")
        writer.join()
        os.close(read)
