"""Random packings (Section 4): generation, protocol, rattlers, overlaps, walls, fabric, stored specimens."""
import math
import tempfile
from pathlib import Path

import numpy as np
import pytest

from derivations import boundary, packing, spheres


def constructed(positions, L, container="box", name="constructed"):
    """A hand-made configuration of unit spheres."""
    positions = np.asarray(positions, dtype=float)
    return packing.Configuration(name, len(positions), container, 0, float(L), positions)


# ------------------------------------------------------------------ generation


def test_generate_counts_and_scaling():
    c = packing.generate(40, container="periodic", seed=3)
    assert c.n == 40 and c.positions.shape == (40, 3)
    assert np.all((c.positions >= 0) & (c.positions < c.L))
    assert 0.55 < c.packing_fraction < 0.66
    packing.check_no_overlap(c)


def test_same_seed_same_specimen_other_seed_other():
    a, b = packing.generate(40, container="box", seed=7), packing.generate(40, container="box", seed=7)
    np.testing.assert_array_equal(a.positions, b.positions)
    assert a.L == b.L
    c = packing.generate(40, container="box", seed=8)
    assert not np.allclose(a.positions, c.positions)


@pytest.mark.parametrize("n", [0, -3, 2.5, True])
def test_bad_count(n):
    with pytest.raises(ValueError, match="sphere count"):
        packing.generate(n, container="box", seed=1)


def test_unknown_container():
    with pytest.raises(ValueError, match="unknown container 'sphere'"):
        packing.generate(10, container="sphere", seed=1)


@pytest.mark.parametrize("g", [-0.01, 0.5, float("nan"), "0.1"])
def test_bad_growth(g):
    with pytest.raises(ValueError, match="radius growth"):
        packing.check_growth(g)


def test_bad_tolerance_and_stored_name():
    with pytest.raises(ValueError, match="tol"):
        packing.check_tolerance(0)
    with pytest.raises(ValueError, match="no stored configuration 'nothing'"):
        packing.load_configuration("nothing")


# ------------------------------------------------------------------ overlaps, contacts, rattlers


def test_overlap_beyond_tolerance_detected():
    close = constructed([[5, 5, 5], [6.9, 5, 5]], 20)
    i, j, d = packing.overlaps(close.positions, close.L, False, 1.0)
    assert (i.tolist(), j.tolist()) == ([0], [1]) and d[0] == pytest.approx(1.9)
    with pytest.raises(ValueError, match="overlaps beyond tolerance"):
        packing.check_no_overlap(close)
    touching = constructed([[5, 5, 5], [5 + 2 * (1 - 1e-8), 5, 5]], 20)
    assert packing.check_no_overlap(touching) is touching


def test_growth_makes_contacts_of_near_neighbours():
    c = constructed([[5, 5, 5], [7.1, 5, 5]], 20)  # gap 0.1 = 2 R0 g at g = 0.05
    assert len(packing.specimen_contacts(packing.Specimen(c, 0.0))) == 0
    assert len(packing.specimen_contacts(packing.Specimen(c, 0.049))) == 0
    assert len(packing.specimen_contacts(packing.Specimen(c, 0.051))) == 1


def test_periodic_contact_across_the_boundary():
    c = constructed([[0.5, 3, 3], [8.5, 3, 3]], 10, "periodic")
    k = packing.specimen_contacts(packing.Specimen(c, 0.0))
    assert len(k) == 1
    np.testing.assert_allclose(k.branch[0], [-2, 0, 0])
    box = constructed([[0.5, 3, 3], [8.5, 3, 3]], 10, "box")
    assert len(packing.specimen_contacts(packing.Specimen(box, 0.0))) == 0


def test_rattlers_are_removed_repeatedly():
    # K5 on spheres 0-4 (4 contacts each); 5 touches 0, 1, 6; 6 touches 5, 2, 3, 4.
    pairs = [(a, b) for a in range(5) for b in range(a + 1, 5)] + [(0, 5), (1, 5), (5, 6), (2, 6), (3, 6), (4, 6)]
    i, j = np.array(pairs).T
    r = packing.rattlers(7, i, j)
    assert r.tolist() == [False] * 5 + [True, True]  # 6 has 4 contacts but loses 5
    # a wall contact counts: give 5 and 6 one wall contact each and neither is a rattler
    assert not packing.rattlers(7, i, j, wall_contacts=[0, 0, 0, 0, 0, 1, 1]).any()
    assert packing.rattlers(7, i, j, z_min=2).sum() == 0
    with pytest.raises(ValueError, match="z_min"):
        packing.rattlers(7, i, j, z_min=0)


def test_clusters_found_largest_first():
    i, j = np.array([[0, 1], [1, 2], [3, 4]]).T
    labels, sizes = packing.clusters(6, i, j, np.array([True] * 5 + [False]))
    assert sizes.tolist() == [3, 2] and labels.tolist() == [0, 0, 0, 1, 1, -1]


# ------------------------------------------------------------------ walls, fabric, beta


def test_wall_masks_from_planes():
    pos = [[1.0, 5, 5], [9.0, 5, 5], [5, 1.05, 9.0], [5, 5, 5]]
    m = spheres.wall_masks(pos, [[1, 9]] * 3, 0.1)
    assert m[0, 0, 0] and m[1, 0, 1] and m[2, 1, 0] and m[2, 2, 1]
    assert not m[3].any() and m.sum() == 4
    with pytest.raises(ValueError, match="wall planes"):
        spheres.wall_masks(pos, [[9, 1]] * 3, 0.1)


def test_wall_reach_follows_the_growth():
    c = constructed([[1.02, 5, 5], [5, 5, 5]], 10)
    assert not packing.specimen_wall_masks(packing.Specimen(c, 0.0))[0].any()
    assert packing.specimen_wall_masks(packing.Specimen(c, 0.03))[0, 0, 0]


def test_fabric_isotropic_and_uniaxial():
    axes = np.vstack([np.eye(3), -np.eye(3)])
    assert packing.fabric_anisotropy(axes)[0] == pytest.approx(0, abs=1e-15)
    aniso, scatter = packing.fabric_anisotropy(np.tile([1.0, 0, 0], (6, 1)))
    assert aniso == pytest.approx(math.sqrt(6) / 3) and scatter == pytest.approx(math.sqrt(2 / 18))
    rng = np.random.default_rng(0)
    n = rng.normal(size=(20000, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    a, s = packing.fabric_anisotropy(n)
    assert 0.3 * s < a < 2.5 * s  # random isotropic normals scatter as sqrt(2 / (3 N_c))


def test_beta_D3_of_a_periodic_simple_cubic_array():
    g = np.arange(4) * 2.0
    pos = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T
    stats = packing.characterise(packing.Specimen(constructed(pos, 8.0, "periodic"), 0.0))
    assert stats["rattlers"] == 0 and stats["clusters"] == 1 and stats["z_network"] == 6
    assert stats["beta_D3"] == pytest.approx(3.0)  # SC: 3 contacts per (2R)^3
    assert stats["fabric_anisotropy"] == pytest.approx(0, abs=1e-12)


# ------------------------------------------------------------------ what the solver gets


def test_the_packing_and_walls_of_a_random_specimen():
    spec = packing.specimen("box-3430-s1", 0.03)
    p = packing.specimen_packing(spec)
    assert p.R == pytest.approx(1.03) and p.meta["g"] == 0.03 and p.meta["specimen"] == spec.name
    assert len(p.meta["kept"]) + len(p.meta["removed"]) == 3430 and len(p) == len(p.meta["kept"])
    sides = packing.boundary_spheres(p)
    assert len(sides) == 6 and all(len(v) > 50 for v in sides.values())
    b = boundary.walls(p, (-0.01, 0, 0))
    masks = p.walls.masks
    np.testing.assert_array_equal(masks, packing.specimen_wall_masks(spec)[p.meta["kept"]])
    assert len(b.prescribed) == int(masks.any(axis=2).sum())
    for s in sides[("x", "high")]:
        assert b.prescribed[6 * s] == -0.01
    for s in sides[("y", "low")]:
        assert b.prescribed[6 * s + 1] == 0
    assert len(p.contacts) == spec_network_contacts(spec)


def spec_network_contacts(spec):
    return packing.characterise(spec)["network_contacts"]


def test_periodic_atoms_have_no_walls():
    atoms = packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.0))
    assert atoms.periodic and atoms.walls is None
    with pytest.raises(ValueError, match="periodic"):
        boundary.walls(atoms, (0, 0, 0))


# ------------------------------------------------------------------ the stored specimens


def test_stored_configurations_load_and_do_not_overlap():
    for name, (n, container, seed) in packing.CONFIGURATIONS.items():
        c = packing.load_configuration(name)
        assert (c.n, c.container, c.seed) == (n, container, seed) and c.positions.shape == (n, 3)
        packing.check_no_overlap(c)
        assert (packing.SPECIMEN_DIR / f"{name}.npz").stat().st_size < 1_000_000


def test_the_stored_large_configuration_loads_and_does_not_overlap():
    """periodic-100000-s1 (LARGE_CONFIGURATIONS): loaded, checked (about 1 s), and in no table, index or cache."""
    assert packing.LARGE_CONFIGURATIONS == {"periodic-100000-s1": (100000, "periodic", 1)}
    assert not set(packing.LARGE_CONFIGURATIONS) & set(packing.CONFIGURATIONS)
    assert not any(row["configuration"] in packing.LARGE_CONFIGURATIONS for row in packing.stored_specimens())
    c = packing.read_configuration(packing.SPECIMEN_DIR / "periodic-100000-s1.npz")
    assert (c.name, c.n, c.seed, c.container, c.status) == ("periodic-100000-s1", 100000, 1, "periodic", "jammed")
    assert c.positions.shape == (100000, 3) and np.all((c.positions >= 0) & (c.positions <= c.L))
    assert 0.63 < c.packing_fraction < 0.65
    packing.check_no_overlap(c)
    assert packing.load_configuration("periodic-100000-s1").n == 100000


def test_the_large_configuration_rebuilds_only_when_named(tmp_path, monkeypatch, capsys):
    """--rebuild --only periodic-100000-s1 regenerates it from its seed into the new folder, no index;
    generate is replaced by the stored file (the real one takes about an hour)."""
    made = []

    def stored(n, *, container, seed, name):
        made.append((n, container, seed, name))
        return packing.load_configuration(name)

    monkeypatch.setattr(packing, "generate", stored)
    monkeypatch.setattr(packing, "NEW_DIR", tmp_path)
    assert packing.main(["--rebuild", "--only", "periodic-100000-s1"]) == 0
    assert made == [(100000, "periodic", 1, "periodic-100000-s1")]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["periodic-100000-s1.npz"]
    out = capsys.readouterr().out
    assert "periodic-100000-s1.npz, identical to the committed" in out and "is not in it" in out
    with pytest.raises(SystemExit):
        packing.main(["--rebuild", "--only", "periodic-100000-s2"])
    assert "stored are box-3430-s1" in capsys.readouterr().err


def test_stored_specimens_match_their_recorded_statistics():
    rows = packing.stored_specimens()
    assert len(rows) == len(packing.CONFIGURATIONS) * len(packing.GROWTHS)
    for row in rows:
        now = packing.characterise(packing.specimen(row["configuration"], row["g"], tol=row["tol"]))
        for key, value in row.items():
            if isinstance(value, float):
                assert now[key] == pytest.approx(value, rel=1e-9), (row["name"], key)
            else:
                assert now[key] == value, (row["name"], key)


# ------------------------------------------------------------------ bad input (issue 13)

#: A folder that does not exist (in a fresh temporary folder: no other run can have created it).
MISSING = Path(tempfile.mkdtemp()) / "missing"

STACK = 1.0 + 2.0 * np.indices((2, 2, 2)).reshape(3, 8).T


def stack(**changes):
    fields = dict(name="c", n=8, container="box", seed=0, L=4.0, positions=STACK.copy())
    fields.update(changes)
    return packing.Configuration(**fields)


@pytest.mark.parametrize("changes, named", [
    (dict(L=-4.0), "box edge L = -4.0"), (dict(container="x"), "container 'x'"), (dict(n=9), r"shape \(9, 3\)"),
    (dict(positions=np.full((8, 3), np.nan)), "positions must be finite"), (dict(name="../x"), "'../x'"),
    (dict(seed=-1), "seed = -1"), (dict(status="???"), "status = '\\?\\?\\?'"),
])
def test_a_configuration_checks_its_fields(changes, named):
    with pytest.raises(ValueError, match=named):
        stack(**changes)


def test_a_specimen_checks_its_configuration_and_growth():
    assert packing.Specimen(stack(), 0.0).R == 1.0  # the valid edge g = 0
    with pytest.raises(ValueError, match="config = 'x'"):
        packing.Specimen("x", 0.02)
    with pytest.raises(ValueError, match="g = 0.9"):
        packing.Specimen(stack(), 0.9)


@pytest.mark.parametrize("call, named", [
    (lambda: packing.contact_density_D3(-1, 10, 1), "n_contacts = -1"),
    (lambda: packing.contact_density_D3(10, 10, -1), "radius R = -1"),
    (lambda: packing.contact_density_D3(10, float("nan"), 1), "volume = nan"),
    (lambda: packing.contact_density_D3(10, 0, 1), "volume = 0"),
    (lambda: packing.fabric([[2.0, 0, 0]]), "length 2"),
    (lambda: packing.fabric([[np.nan, 0, 0]]), "normals must be finite"),
    (lambda: packing.fabric(np.ones((3, 2))), r"shape \(3, 2\)"),
    (lambda: packing.overlaps(STACK, 4.0, False, 0), "radius R = 0"),
    (lambda: packing.overlaps(STACK, -1, False, 1.0), "box edge L = -1"),
    (lambda: packing.overlaps(STACK, 4.0, "yes", 1.0), "periodic = 'yes'"),
    (lambda: packing.overlaps(np.full((8, 3), np.nan), 4.0, False, 1.0), "positions must be finite"),
    (lambda: packing.pairs_within(STACK, 4, False, -1), "cutoff = -1"),
    (lambda: packing.pairs_within(STACK, 4, False, float("nan")), "cutoff = nan"),
    (lambda: packing.pairs_within(STACK, 4, True, 3.0), "cutoff = 3.0 must be below half"),
    (lambda: packing.pairs_within(STACK[:, :2], 4, False, 2.0), r"shape \(8, 2\)"),
    (lambda: spheres.wall_masks(STACK, [[1, 3]] * 3, -1), "reach = -1"),
    (lambda: spheres.wall_masks(STACK, [[1, 3]] * 3, float("nan")), "reach = nan must be finite"),
    (lambda: packing.rattlers(3, [0], [1], wall_contacts=[1]), r"wall_contacts has shape \(1,\)"),
    (lambda: packing.rattlers(3, [0], [5]), "j\\[0\\] = 5"),
    (lambda: packing.rattlers(3, [0, 1], [1]), "one length"),
    (lambda: packing.rattlers(-1, [0], [1]), "n = -1"),
    (lambda: packing.clusters(3, [0], [1], [True]), r"shape \(n,\) = \(3,\)"),
    (lambda: packing.clusters(3, [0], [9], np.ones(3, bool)), "j\\[0\\] = 9"),
    (lambda: packing.check_no_overlap(stack(), tol=-1), "tol = -1"),
    (lambda: packing.check_no_overlap("x"), "not str"),
    (lambda: packing.characterise("x"), "not str"), (lambda: packing.specimen_packing("x"), "not str"),
    (lambda: packing.wall_reach("x"), "not str"),
    (lambda: packing.save_configuration("x"), "not str"),
    (lambda: packing.generate(10, seed=1.5), "seed = 1.5"), (lambda: packing.generate(10, seed=-1), "seed = -1"),
    (lambda: packing.generate(10**9), "n = 1000000000"),
    (lambda: packing.load_configuration("../specimens/box-3430-s1"), "'../specimens/box-3430-s1'"),
    (lambda: packing.read_configuration(None), "path = None"), (lambda: packing.read_configuration(123), "path = 123"),
    (lambda: packing.stored_specimens(index_file=None), "index_file = None"),
    (lambda: packing.write_index(index_file=MISSING / "i.json"), "missing' does not exist"),
    (lambda: packing.rebuild(names="box-3430-s1"), "names = 'box-3430-s1'"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_a_periodic_packing_has_no_boundary_spheres():
    from derivations import lattice

    with pytest.raises(ValueError, match="has no walls"):
        packing.boundary_spheres(lattice.unit_cell("fcc"))


def test_valid_edges_still_pass():
    assert packing.contact_density_D3(0, 8.0, 1.0) == 0.0
    assert len(packing.pairs_within(STACK, 4.0, True, 1.99)[0]) == 0
    assert packing.rattlers(0, [], []).shape == (0,)
    assert packing.generate(8, seed=0).n == 8


@pytest.mark.parametrize("R0", [1000.0, 1e-3])
def test_a_specimens_wall_reach_is_relative_to_the_radius(R0):
    """A box specimen of jammed radius R0 grown by g: a sphere whose centre lies R0 g + R tol/2 beyond its wall plane
    (the plane through the jammed outer centres, R0 from the face) touches the wall, one at R0 g + 2 R tol does not,
    for R0 = 1000 and R0 = 1e-3 alike (an absolute tolerance, R + tol, gets one of them wrong at each size)."""
    g, tol = 0.01, 1e-6
    L = 10 * R0
    R = R0 * (1 + g)
    for offset, on in ((R0 * g + R * tol / 2, True), (R0 * g + 2 * R * tol, False)):
        x = np.array([[R0 + offset, L / 2, L / 2], [L / 2, L / 2, L - R0 - offset]])
        config = packing.Configuration("two", 2, "box", 0, L, x, R0=R0)
        spec = packing.Specimen(config, g, tol)
        assert packing.wall_reach(spec) == pytest.approx(R0 * g + R * tol, rel=1e-9)
        masks = packing.specimen_wall_masks(spec)
        assert masks.sum() == 2 * on and masks[0, 0, 0] == on and masks[1, 2, 1] == on, (R0, offset)
