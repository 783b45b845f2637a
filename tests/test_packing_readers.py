"""The packing files: round trips through extended XYZ and LAMMPS data, files of ase and of LAMMPS, every refusal."""
import math

import ase.io
import numpy as np
import pytest
from ase import Atoms

from derivations import contacts, lattice, packing, spheres, validate
from derivations.packing_moduli import readers


def cscl_crystal(repeat=2):
    """Bidisperse periodic crystal: large spheres (R = 1) on a simple cubic lattice (a = 2, touching along the edges)
    and a small sphere (R = sqrt3 - 1) at each cube centre, touching its 8 corners."""
    small = math.sqrt(3) - 1
    cell = Atoms("X2", positions=[[0, 0, 0], [1, 1, 1]], cell=[2.0] * 3, pbc=True).repeat(repeat)
    return spheres.packing(cell.positions, np.tile([1.0, small], repeat**3), cell=cell.cell[:], periodic=True)


@pytest.fixture(scope="module")
def random_periodic():
    return packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.02))


def small_box_specimen():
    """Eight spheres in a box of side 4 (a cube of a random specimen's kind, with walls)."""
    cubic = packing.Configuration("sc-8", 8, "box", 0, 4.0, 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T)
    return packing.specimen_packing(packing.Specimen(cubic, 0.0))


def read_back(p, tmp_path, fmt):
    path = readers.write_packing(p, tmp_path / ("p.xyz" if fmt == "extxyz" else "p.data"), format=fmt)
    return readers.read_packing(path, periodic=p.periodic if fmt == "lammps-data" else None, tol=p.tol)


def assert_same_packing(a, b):
    scale = float(np.abs(a.cell).max()) or 1.0
    np.testing.assert_allclose(b.positions, a.positions, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(b.radii, a.radii, rtol=1e-12, atol=0)
    np.testing.assert_allclose(b.cell, a.cell, rtol=0, atol=1e-12 * scale)
    assert b.periodic == a.periodic and math.isclose(b.R, a.R, rel_tol=1e-12)
    if not a.periodic:
        np.testing.assert_array_equal(b.walls.masks, a.walls.masks)
    np.testing.assert_array_equal(np.c_[b.contacts.i, b.contacts.j], np.c_[a.contacts.i, a.contacts.j])


# ----------------------------------------------------------------------------------------------- round trips

@pytest.mark.parametrize("fmt", readers.WRITE_FORMATS)
@pytest.mark.parametrize("make", [lambda: lattice.cell("fcc"), lambda: lattice.unit_cell("bcc"), cscl_crystal],
                         ids=["fcc-cell", "bcc-unit-cell", "cscl-crystal"])
def test_a_packing_written_reads_back_the_same(make, fmt, tmp_path):
    original = make()
    back = read_back(original, tmp_path, fmt)
    assert_same_packing(original, back)
    assert back.source == str(tmp_path / ("p.xyz" if fmt == "extxyz" else "p.data"))


@pytest.mark.parametrize("fmt", readers.WRITE_FORMATS)
def test_the_stored_periodic_random_specimen_reads_back_the_same(random_periodic, fmt, tmp_path):
    back = read_back(random_periodic, tmp_path, fmt)
    assert_same_packing(random_periodic, back)
    assert back.tol == random_periodic.tol


def test_a_box_specimen_written_reads_back_with_the_same_walls(tmp_path):
    """The specimen's walls (through the jammed centres, a sphere on one within R (1 + tol) - R0) are the file's
    container faces (a sphere on one within R (1 + tol)): the same spheres."""
    box = packing.specimen_packing(packing.specimen("box-3430-s1", 0.02))
    for fmt in readers.WRITE_FORMATS:
        assert_same_packing(box, read_back(box, tmp_path, fmt))


def test_a_triclinic_periodic_cell_reads_back_with_its_tilts(tmp_path):
    tilted = spheres.packing([[0, 0, 0], [1.5, 1.0, 1.0]], [0.6, 0.8], cell=[[3, 0, 0], [0.5, 3, 0], [0.25, -0.5, 3]],
                             periodic=True)
    for fmt in readers.WRITE_FORMATS:
        back = read_back(tilted, tmp_path, fmt)
        assert_same_packing(tilted, back)
    assert "0.5 0.25 -0.5 xy xz yz" in (tmp_path / "p.data").read_text()


def test_contacts_of_a_bidisperse_crystal_read_back_are_at_the_sum_of_the_radii(tmp_path):
    back = read_back(cscl_crystal(), tmp_path, "lammps-data")
    found = contacts.find_contacts(back)
    radii = back.radii
    lengths = np.linalg.norm(found.branch, axis=1)
    np.testing.assert_allclose(lengths, radii[found.i] + radii[found.j], rtol=1e-12)
    large = radii > 0.9
    # per cube: 3 large-large edges and 8 large-small half-diagonals; 8 cubes
    assert len(found) == 8 * 11
    assert int((large[found.i] & large[found.j]).sum()) == 8 * 3
    assert int((large[found.i] != large[found.j]).sum()) == 8 * 8


# -------------------------------------------------------------------------------------------- the book's packings

def test_a_box_specimens_walls_are_its_container_and_its_tolerance_kept():
    specimen = small_box_specimen()
    assert not specimen.periodic and specimen.cell.tolist() == (np.eye(3) * 4.0).tolist()
    assert specimen.walls.planes.tolist() == [[1.0, 3.0]] * 3  # through the jammed centres
    assert specimen.walls.on_wall().tolist() == [3] * 8 and specimen.tol == 1e-6


def test_a_lattices_walls_pass_through_its_outer_centres():
    p = lattice.cell("sc")
    np.testing.assert_array_equal(p.walls.masks, lattice.face_masks(p))
    assert p.walls.planes.tolist() == [[0.0, 2.0]] * 3 and len(contacts.find_contacts(p)) == 12


def test_as_packing_takes_plain_atoms_with_radii_or_a_radius_and_refuses_them_without():
    plain = Atoms("Cu2", positions=[[0, 0, 0], [2, 0, 0]])
    assert readers.as_packing(plain, radius=1.0).radii.tolist() == [1.0, 1.0]
    with pytest.raises(ValueError, match=r"no sphere radii .* give radius=R \(--radius R\)"):
        readers.as_packing(plain)
    with pytest.raises(ValueError, match=r"atoms: expected a spheres.Packing or ase Atoms with radii, got list"):
        readers.as_packing([1, 2])
    with pytest.raises(ValueError, match=r"radius = 2.0, but the packing's radii run from 1 to 1"):
        readers.as_packing(lattice.cell("fcc"), radius=2.0)


# ----------------------------------------------------------------------------------------- files of other tools

def test_an_extended_xyz_written_by_ase_with_a_radius_array_is_read(tmp_path):
    atoms = lattice.unit_cell("fcc", R=0.5).to_atoms()
    del atoms.arrays["radii"]
    atoms.arrays["radius"] = np.full(4, 0.5)
    ase.io.write(tmp_path / "fcc.xyz", atoms)
    p = readers.read_packing(tmp_path / "fcc.xyz")
    assert p.radii.tolist() == [0.5] * 4 and p.meta["radii_from"] == "column 'radius'"
    np.testing.assert_allclose(p.positions, atoms.positions, atol=1e-8)  # ase writes 8 decimals
    assert p.periodic and len(contacts.find_contacts(p)) == 24


def test_a_diameter_array_is_halved_and_a_plain_xyz_needs_a_radius(tmp_path):
    atoms = Atoms("X2", positions=[[0, 0, 0], [2, 0, 0]])
    atoms.arrays["diameter"] = np.array([2.0, 2.0])
    ase.io.write(tmp_path / "d.xyz", atoms)
    assert readers.read_packing(tmp_path / "d.xyz").radii.tolist() == [1.0, 1.0]
    ase.io.write(tmp_path / "plain.xyz", Atoms("Ar2", positions=[[0, 0, 0], [2, 0, 0]]), format="xyz")
    with pytest.raises(validate.InvalidFile, match=r"plain.xyz: it gives no sphere radii .*\(--radius R\)"):
        readers.read_packing(tmp_path / "plain.xyz")
    p = readers.read_packing(tmp_path / "plain.xyz", radius=1.0)
    assert not p.periodic and p.walls.planes.tolist() == [[-1.0, 3.0], [-1.0, 1.0], [-1.0, 1.0]]  # tangent walls


DUMP = """ITEM: TIMESTEP
{step}
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS {flags}
-2.0 2.0
-1.0 1.0
-1.0 1.0
ITEM: ATOMS id type x y z {column}
3 1 1.0 0.0 0.0 {c3}
1 1 -0.9 0.0 0.0 {c1}
2 2 0.0 0.0 0.0 {c2}
"""


def dump_frame(step=0, flags="pp pp pp", column="radius", radii=(0.5, 0.4, 0.6)):
    scale = 2.0 if column == "diameter" else 1.0
    return DUMP.format(step=step, flags=flags, column=column, c1=radii[0] * scale, c2=radii[1] * scale,
                       c3=radii[2] * scale)


def test_a_lammps_dump_gives_its_radius_column_in_ases_order_by_id(tmp_path):
    path = tmp_path / "run.dump"
    path.write_text(dump_frame(step=0, flags="ff ff ff") + dump_frame(step=100, radii=(0.5, 0.45, 0.55)))
    last = readers.read_packing(path)
    assert last.periodic and last.arrays["id"].tolist() == [1, 2, 3]
    assert last.radii.tolist() == [0.5, 0.45, 0.55]
    np.testing.assert_allclose(last.cell, np.diag([4.0, 2.0, 2.0]))
    np.testing.assert_allclose(last.positions[:, 0], [1.1, 2.0, 3.0])  # from the box origin -2, wrapped
    assert last.meta["origin"] == [-2.0, -1.0, -1.0]
    first = readers.read_packing(path, index=0)
    assert not first.periodic and first.radii.tolist() == [0.5, 0.4, 0.6]
    np.testing.assert_allclose(first.positions[:, 0], [1.1, 2.0, 3.0])
    assert len(contacts.find_contacts(first)) == 2  # 1-2 at 0.9 (radii 0.5 + 0.4), 2-3 at 1.0 (0.4 + 0.6)


def test_a_dump_diameter_column_is_halved(tmp_path):
    path = tmp_path / "d.lammpstrj"
    path.write_text(dump_frame(column="diameter"))
    assert readers.read_packing(path).radii.tolist() == [0.5, 0.4, 0.6]


def test_a_lammps_data_file_of_another_atom_style_needs_a_radius(tmp_path):
    ase.io.write(tmp_path / "sc.data", lattice.unit_cell("sc").to_atoms().repeat(2), format="lammps-data",
                 atom_style="atomic")
    with pytest.raises(validate.InvalidFile, match=r"sc.data: it gives no sphere radii"):
        readers.read_packing(tmp_path / "sc.data", periodic=True)
    p = readers.read_packing(tmp_path / "sc.data", periodic=True, radius=1.0)
    assert len(p) == 8 and len(contacts.find_contacts(p)) == 24


SPHERE_DATA = """LAMMPS data file by hand

2 atoms
1 atom types

-1.0 3.0 xlo xhi
-1.0 1.0 ylo yhi
-1.0 1.0 zlo zhi

Atoms{comment}

{rows}
"""


def sphere_data(tmp_path, rows=("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 2.0 1.0 2.0 0.0 0.0"), comment=" # sphere",
                name="by-hand.data"):
    path = tmp_path / name
    path.write_text(SPHERE_DATA.format(comment=comment, rows="\n".join(rows)))
    return path


def test_a_sphere_style_data_file_by_hand_is_read_from_its_box_origin(tmp_path):
    p = readers.read_packing(sphere_data(tmp_path), periodic=False)
    np.testing.assert_allclose(p.positions, [[1.0, 1.0, 1.0], [3.0, 1.0, 1.0]])
    assert p.radii.tolist() == [1.0, 1.0] and p.meta["origin"] == [-1.0, -1.0, -1.0]
    assert len(contacts.find_contacts(p)) == 1
    # without the '# sphere' comment, atom_style= says it; image flags are ignored
    path = sphere_data(tmp_path, rows=("2 1 2.0 1.0 2.0 0.0 0.0 0 0 0", "1 1 2.0 1.0 0.0 0.0 0.0 1 0 0"), comment="")
    p = readers.read_packing(path, periodic=False, atom_style="sphere")
    assert p.arrays["id"].tolist() == [1, 2] and p.positions[0].tolist() == [1.0, 1.0, 1.0]


# ------------------------------------------------------------------------------------------------- refusals

@pytest.mark.parametrize("make, match", [
    (lambda d: d / "nowhere.xyz", r"nowhere.xyz: no such file"),
    (lambda d: d, r"it is a folder"),
])
def test_a_missing_file_or_a_folder_is_refused_naming_it(tmp_path, make, match):
    with pytest.raises(validate.InvalidFile, match=match):
        readers.read_packing(make(tmp_path))


@pytest.mark.parametrize("text, match", [
    ("", r"empty.xyz: it is empty"),
    ("3\n\nX 0 0 0\nX 1 1\n", r"empty.xyz: line 1 says 3 atoms, but the file has 2 lines after the frame's comment"),
    ("2\n\nX 0 0 zero\nX 1 1 1\n", r"empty.xyz: it could not be read as"),
])
def test_a_damaged_extended_xyz_is_refused_naming_the_file(tmp_path, text, match):
    (tmp_path / "empty.xyz").write_text(text)
    with pytest.raises(validate.InvalidFile, match=match):
        readers.read_packing(tmp_path / "empty.xyz", radius=1.0)


@pytest.mark.parametrize("rows, comment, match", [
    (("1 1 2.0 1.0 0.0 0.0 0.0",), " # sphere", r"Atoms section has 1 lines, but the header says 2 atoms"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 2.0 1.0 two 0.0 0.0"), " # sphere", r"line 13 '2 1 2.0 1.0 two 0.0 0.0'"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 2.0 1.0 2.0 0.0"), " # sphere", r"\(7 or 10 numbers\), not 6"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "1 1 2.0 1.0 2.0 0.0 0.0"), " # sphere", r"atom id 1 is given twice"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 0.0 1.0 2.0 0.0 0.0"), " # sphere", r"sphere 1 \(id 2\) has radius 0.0"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 2.0 1.0 0.0 0.0 0.0"), " # sphere", r"have their centres at one point"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 2.0 1.0 2.0 0.0 0.0", "3 1 2.0 1.0 4.0 0.0 0.0"), " # sphere",
     r"more atom lines than the header's 2 atoms"),
    (("1 1 2.0 1.0 0.0 0.0 0.0", "2 1 2.0 1.0 2.0 0.0 0.0"), "", r"add '# sphere' after 'Atoms'"),
    (("1 1 0.0 0.0 0.0", "2 1 2.0 0.0 0.0"), " # ellipsoid", r"atom_style 'ellipsoid' is not read"),
])
def test_a_bad_lammps_data_file_is_refused_naming_the_line(tmp_path, rows, comment, match):
    with pytest.raises(validate.InvalidFile, match=r"by-hand.data: .*" + match):
        readers.read_packing(sphere_data(tmp_path, rows=rows, comment=comment), periodic=False)


def test_a_data_file_without_periodic_is_refused_asking_for_it(tmp_path):
    with pytest.raises(validate.InvalidFile, match=r"does not say whether its box is periodic: pass periodic=True"):
        readers.read_packing(sphere_data(tmp_path))


def test_a_data_file_with_a_general_triclinic_box_or_no_box_is_refused(tmp_path):
    path = sphere_data(tmp_path)
    path.write_text(path.read_text().replace("-1.0 3.0 xlo xhi", "4.0 0.0 0.0 avec"))
    with pytest.raises(validate.InvalidFile, match=r"general triclinic box"):
        readers.read_packing(path, periodic=True)
    path.write_text(sphere_data(tmp_path).read_text().replace("-1.0 3.0 xlo xhi\n", ""))
    with pytest.raises(validate.InvalidFile, match=r"no 'xlo xhi' line"):
        readers.read_packing(path, periodic=True)


def test_a_truncated_or_mislabelled_dump_is_refused(tmp_path):
    path = tmp_path / "bad.dump"
    path.write_text(dump_frame()[:-20])
    with pytest.raises(validate.InvalidFile, match=r"bad.dump: frame -1: 'ITEM: ATOMS' needs 3 lines of 6 fields"):
        readers.read_packing(path)
    path.write_text(dump_frame(flags="pp ff pp"))
    with pytest.raises(validate.InvalidFile, match=r"pbc = \[True, False, True\]: a packing is periodic in all three"):
        readers.read_packing(path)
    path.write_text(dump_frame())
    with pytest.raises(validate.InvalidFile, match=r"index = 1: the dump has 1 frame\(s\)"):
        readers.read_packing(path, index=1)
    with pytest.raises(validate.InvalidFile, match=r"periodic = False, but the file says pbc = \[True, True, True\]"):
        readers.read_packing(path, periodic=False)
    path.write_text(dump_frame().replace("\n2 2 0.0 0.0 0.0", "\n3 2 0.0 0.0 0.0"))
    with pytest.raises(validate.InvalidFile, match=r"atom id 3 is given twice"):
        readers.read_packing(path)
    path.write_text("not a dump\n")
    with pytest.raises(validate.InvalidFile, match=r"no 'ITEM: TIMESTEP' line"):
        readers.read_packing(path)


def test_mixed_pbc_and_a_degenerate_periodic_cell_are_refused(tmp_path):
    atoms = Atoms("X2", positions=[[0, 0, 0], [2, 0, 0]], cell=[4, 4, 4], pbc=[True, True, False])
    atoms.arrays["radii"] = np.ones(2)
    ase.io.write(tmp_path / "mixed.xyz", atoms)
    with pytest.raises(validate.InvalidFile, match=r"mixed.xyz: pbc = \[True, True, False\]: a packing is periodic"):
        readers.read_packing(tmp_path / "mixed.xyz")
    atoms.set_pbc(True)
    atoms.set_cell([[4, 0, 0], [4, 0, 0], [0, 0, 4]])
    ase.io.write(tmp_path / "flat.xyz", atoms)
    with pytest.raises(validate.InvalidFile, match=r"flat.xyz: the periodic cell is degenerate"):
        readers.read_packing(tmp_path / "flat.xyz")


def test_a_radius_disagreeing_with_the_files_radii_is_refused_and_an_agreeing_one_accepted(tmp_path):
    path = sphere_data(tmp_path)
    with pytest.raises(validate.InvalidFile, match=r"by-hand.data: the file gives radii \(column 'diameter', 1 to 1\) "
                                                   r"and radius = 0.5 disagrees"):
        readers.read_packing(path, periodic=False, radius=0.5)
    assert readers.read_packing(path, periodic=False, radius=1.0).radii.tolist() == [1.0, 1.0]


def test_radii_given_as_diameters_are_refused_as_an_overlap(tmp_path):
    with pytest.raises(validate.InvalidFile, match=r"overlap by more than half their radii sum.*diameters given as radii"):
        readers.read_packing(sphere_data(tmp_path, rows=("1 1 4.0 1.0 0.0 0.0 0.0", "2 1 4.0 1.0 1.0 0.0 0.0")),
                             periodic=False)


@pytest.mark.parametrize("options, match", [
    (dict(radius=-1.0), r"radius = -1.0 is out of range"),
    (dict(radius="1"), r"radius = '1' must be a real number"),
    (dict(tol=0.5), r"tol = 0.5 is out of range"),
    (dict(index=0.5), r"index = 0.5 must be a whole number"),
    (dict(periodic="yes"), r"periodic = 'yes' must be True, False or None"),
    (dict(format="lammps"), r"format = 'lammps' is not a format read here"),
    (dict(atom_style=3), r"atom_style = 3 must be a LAMMPS atom style"),
])
def test_bad_options_are_refused_by_name(tmp_path, options, match):
    with pytest.raises(ValueError, match=match):
        readers.read_packing(sphere_data(tmp_path), **options)


def test_an_unknown_suffix_is_refused_asking_for_the_format(tmp_path):
    (tmp_path / "packing.unknown").write_text("1 2 3\n")
    with pytest.raises(validate.InvalidFile, match=r"packing.unknown: its format is not known .* pass format="):
        readers.read_packing(tmp_path / "packing.unknown")


def test_the_writer_refuses_what_a_file_cannot_hold(tmp_path):
    with pytest.raises(ValueError, match=r"format = 'pdb' is not one of 'extxyz', 'lammps-data'"):
        readers.write_packing(lattice.cell("sc"), tmp_path / "x.pdb", format="pdb")
    with pytest.raises(ValueError, match=r"its folder .* does not exist"):
        readers.write_packing(lattice.cell("sc"), tmp_path / "no" / "x.data", format="lammps-data")
    with pytest.raises(ValueError, match=r"density = 2.0 is written only to a LAMMPS data file"):
        readers.write_packing(lattice.cell("sc"), tmp_path / "x.xyz", format="extxyz", density=2.0)
    with pytest.raises(ValueError, match=r"density = 0.0 is out of range"):
        readers.write_packing(lattice.cell("sc"), tmp_path / "x.data", format="lammps-data", density=0.0)
    loose = readers.as_packing(Atoms("X2", positions=[[0, 0, 0], [2, 0, 0]]), radius=1.0)  # walls tangent to the spheres
    box = readers.write_packing(loose, tmp_path / "loose.data", format="lammps-data").read_text()
    assert "-1.0 3.0 xlo xhi" in box and "-1.0 1.0 zlo zhi" in box  # the box between the walls
    with pytest.raises(ValueError, match=r"1 sphere centres lie outside the walls, e.g. sphere 1 at \[2.0, 0.0, 0.0\]"):
        spheres.packing(loose.positions, loose.radii, cell=[1.5, 3.0, 3.0], periodic=False)
    turned = spheres.packing([[0, 0, 0]], 1.0, cell=[[0, 2, 0], [-2, 0, 0], [0, 0, 2]], periodic=True)
    with pytest.raises(ValueError, match=r"is not in LAMMPS's form"):
        readers.write_packing(turned, tmp_path / "x.data", format="lammps-data")
    assert not (tmp_path / "x.data").exists()
    written = readers.write_packing(lattice.cell("sc"), tmp_path / "x.data", format="lammps-data", density=2.5)
    assert written.read_text().splitlines()[-1] == "8 1 2.0 2.5 2.0 2.0 2.0"


def test_a_triclinic_dump_gives_the_cell_from_its_bounding_box(tmp_path):
    path = tmp_path / "tilted.dump"
    path.write_text("ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
                    "-1.0 3.5 0.5\n0.0 3.0 0.0\n0.0 3.0 0.0\nITEM: ATOMS id type xs ys zs radius\n"
                    "2 1 0.5 0.5 0.5 0.5\n1 1 0.1 0.1 0.1 0.5\n")
    p = readers.read_packing(path)
    np.testing.assert_allclose(p.cell[:], [[4.0, 0, 0], [0.5, 3.0, 0], [0, 0, 3.0]])
    np.testing.assert_allclose(p.positions, [[0.45, 0.3, 0.3], [2.25, 1.5, 1.5]])


def test_a_frame_beyond_an_extended_xyz_is_refused_by_number(tmp_path):
    atoms = Atoms("X", positions=[[0, 0, 0]], cell=[2, 2, 2], pbc=True)
    atoms.arrays["radii"] = np.ones(1)
    ase.io.write(tmp_path / "two.xyz", [atoms, atoms])
    assert len(readers.read_packing(tmp_path / "two.xyz", index=0)) == 1
    with pytest.raises(validate.InvalidFile, match=r"two.xyz: index = 2: it has 2 frames \(frames count from 0"):
        readers.read_packing(tmp_path / "two.xyz", index=2)


def test_as_packing_of_a_packing_is_a_checked_copy():
    crystal = cscl_crystal()
    again = readers.as_packing(crystal, tol=1e-4)
    assert again is not crystal and again.tol == 1e-4 and crystal.tol == 1e-6
    np.testing.assert_array_equal(again.radii, crystal.radii)
    assert readers.as_packing(crystal) is crystal  # frozen: nothing to copy


@pytest.mark.parametrize("cell", [[4.0, 4.0, 4.0], [[4.0, 0, 0], [1.0, 4.0, 0], [0, 0, 4.0]]], ids=["box", "tilted"])
def test_centres_at_one_point_across_the_periodic_boundary_are_refused(tmp_path, cell):
    atoms = Atoms("X3", positions=[[0.0, 1.0, 1.0], [2.0, 1.0, 1.0], [0.0, 1.0, 1.0]], cell=cell, pbc=True)
    atoms.positions[2] += atoms.cell[0]  # the image of sphere 0 one cell along a
    atoms.arrays["radii"] = np.ones(3)
    ase.io.write(tmp_path / "twice.xyz", atoms)
    with pytest.raises(validate.InvalidFile, match=r"twice.xyz: spheres 0 and 2 have their centres at one point"):
        readers.read_packing(tmp_path / "twice.xyz")
    tiny = Atoms("X", positions=[[0, 0, 0]], cell=[0.5, 3, 3], pbc=True)
    tiny.arrays["radii"] = np.ones(1)
    ase.io.write(tmp_path / "tiny.xyz", tiny)
    with pytest.raises(validate.InvalidFile, match=r"tiny.xyz: sphere 0 .*its own periodic image"):
        readers.read_packing(tmp_path / "tiny.xyz")


# ---------------------------------------------------------------------------- lammps_files on its own (public)

def test_the_lammps_readers_take_a_path_of_their_own_and_refuse_bad_arguments(tmp_path):
    from derivations.packing_moduli import lammps_files

    data = sphere_data(tmp_path)
    raw = lammps_files.read_lammps_data(str(data))  # a str path; the box's pbc is left to read_packing
    assert raw["pbc"] is None and raw["radii"].tolist() == [1.0, 1.0] and raw["origin"].tolist() == [-1.0] * 3
    (tmp_path / "run.dump").write_text(dump_frame())
    assert lammps_files.read_lammps_dump(str(tmp_path / "run.dump"), index=0)["radii"].tolist() == [0.5, 0.4, 0.6]
    with pytest.raises(validate.InvalidFile, match=r"nowhere.data: no such file"):
        lammps_files.read_lammps_data(tmp_path / "nowhere.data")
    with pytest.raises(ValueError, match=r"index = 'last'"):
        lammps_files.read_lammps_dump(tmp_path / "run.dump", index="last")
    with pytest.raises(ValueError, match=r"atom_style = 3 must be a LAMMPS atom style name"):
        lammps_files.read_lammps_data(data, atom_style=3)
    plain = Atoms("X", positions=[[1, 1, 1]], cell=[2, 2, 2], pbc=True)
    with pytest.raises(ValueError, match=r"packing: expected a spheres.Packing"):
        lammps_files.lammps_data_text(plain)
    plain = spheres.packing([[1, 1, 1]], 0.5, cell=[2, 2, 2], periodic=True)
    with pytest.raises(ValueError, match=r"density = 0"):
        lammps_files.lammps_data_text(plain, density=0)
    assert lammps_files.lammps_data_text(plain, density=2).splitlines()[-1] == "1 1 1.0 2.0 1.0 1.0 1.0"
