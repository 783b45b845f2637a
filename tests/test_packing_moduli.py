"""The moduli of any packing (derivations.packing_moduli): checks that could fail, each broken once where it matters.

- periodic crystals give Part I's Eqs. (1)-(3) exactly, rotation free or prohibited;
- a bidisperse (CsCl-like) crystal gives the affine contact sum of its own geometry, written here by hand;
- a random packing's tensor is symmetric, positive semidefinite, stiffer with rotation prohibited, and
  unchanged by a rigid rotation of the whole packing (the tensor rotates with it);
- lone cells and arrays between walls reproduce the ledger's nu and xi (11/15 FCC, 4/5 BCC);
- rattlers removed change nothing; the SC supercell's checkerboard spins are found and reported;
- the command line: usage, misuse, JSON keys.
"""
import json
import math

import numpy as np
import pytest
import jsonschema
import sympy
from ase import Atoms

from derivations import arrays, contacts, lattice, moduli, packing, response, spheres, voigt
from derivations.packing_moduli import PeriodicCell, as_packing, moduli_of, stiffness_tensors, uniaxial
from derivations.packing_moduli import cli
from derivations.packing_moduli.results import SCHEMA, text_report
from derivations.packing_moduli.report import (equivalent_alpha, isotropic_projection, isotropy_distance,
                                               universal_anisotropy, xi_for_nu, xi_for_shear)
from derivations.symbols import K_n, K_t, R

ALPHAS = [0.0, 0.5, 1.0]


def part_one(kind, alpha):
    """C1, C2, C3 of Eqs. (1)-(3) at K_n = 1, K_t = alpha, R = 1 (the book's exact derivation)."""
    C = moduli.cubic_moduli_affine(kind)
    return [float(C[k].subs({K_n: 1, K_t: alpha, R: 1})) for k in ("C1", "C2", "C3")]


def cubic_form(C1, C2, C3):
    C = np.zeros((6, 6))
    C[:3, :3] = C2
    np.fill_diagonal(C[:3, :3], C1)
    C[3:, 3:] = np.eye(3) * C3
    return C


@pytest.mark.parametrize("kind", lattice.KINDS)
@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_crystals_give_part_one(kind, rotation):
    t = stiffness_tensors(lattice.unit_cell(kind), ALPHAS, rotation=rotation)
    for alpha, C in zip(ALPHAS, t.voigt):
        expected = cubic_form(*part_one(kind, alpha))
        assert np.allclose(C, expected, rtol=0, atol=1e-12 * np.abs(expected).max()), (kind, rotation, alpha)
    assert np.all(t.asymmetry < 1e-12)  # touching spheres: the raw stress is symmetric itself


@pytest.mark.parametrize("kind", lattice.KINDS)
def test_crystals_give_part_one_with_the_multigrid_solver(kind):
    supercell = lattice.unit_cell(kind).repeat(4)  # enough spheres for more than one level
    t = stiffness_tensors(supercell, ALPHAS, solver="multigrid")
    assert t.solver == "multigrid" and not t.mechanisms["alpha>0"].probed
    for alpha, C in zip(ALPHAS, t.voigt):
        expected = cubic_form(*part_one(kind, alpha))
        assert np.allclose(C, expected, rtol=0, atol=1e-9 * np.abs(expected).max()), (kind, alpha)


def test_voigt_scheme_of_a_crystal_is_eq_10_at_xi_1():
    """The isotropic projection is the Voigt average: Eq. (10) with xi = 1 for every cubic lattice."""
    for kind in lattice.KINDS:
        C = stiffness_tensors(lattice.unit_cell(kind), [0.5]).voigt[0]
        kappa, G, nu = isotropic_projection(C)
        assert xi_for_nu(nu, 0.5)["10"] == pytest.approx(1.0, abs=1e-10)


def test_broken_shear_convention_fails_part_one(monkeypatch):
    """Break once: tensor shear strains (gamma/2) instead of engineering ones halve C44; the check must catch it."""
    expected = cubic_form(*part_one("fcc", 0.5))  # before the break: Part I's own derivation uses voigt_strain too
    original = voigt.voigt_strain
    monkeypatch.setattr(voigt, "voigt_strain", lambda k, **options: original(k, magnitude=0.5 if k > 2 else 1, **options))
    C = stiffness_tensors(lattice.unit_cell("fcc"), [0.5]).voigt[0]
    assert not np.allclose(C, expected, rtol=0, atol=1e-9)
    assert np.allclose(C[3:, 3:] * 2, expected[3:, 3:], rtol=0, atol=1e-12)


def cscl(*, R_large=1.0):
    """A simple cubic lattice of large spheres touching along the edges, a small one at each cube centre touching
    the eight corners: R_small = (sqrt3 - 1) R_large. Built with ase, as a user would."""
    a = 2 * R_large
    atoms = Atoms("X2", positions=[[0, 0, 0], [a / 2] * 3], cell=[a] * 3, pbc=True)
    atoms.arrays["radii"] = np.array([R_large, (math.sqrt(3) - 1) * R_large])
    return as_packing(atoms)


def affine_sum(branches, volume, alpha):
    """The affine contact sum, by hand: sigma = (1/V) sum_c sym(f_c (x) l_c), f_c = D_c E l_c, for the six unit strains."""
    C = np.zeros((6, 6))
    for J, (p, q) in enumerate(moduli.VOIGT):
        E = np.zeros((3, 3))
        E[p, q] = E[q, p] = 1.0 if p == q else 0.5
        sigma = np.zeros((3, 3))
        for l in branches:
            n = l / np.linalg.norm(l)
            d = E @ l
            f = n * (n @ d) + alpha * (d - n * (n @ d))
            sigma += np.outer(f, l)
        sigma = (sigma + sigma.T) / (2 * volume)
        C[:, J] = [sigma[i, j] for i, j in moduli.VOIGT]
    return C


@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_bidisperse_crystal_gives_its_affine_sum(rotation):
    atoms = cscl()
    a = 2.0
    large = [a * e for e in np.eye(3)]  # one A-A contact per axis per cell
    small = [np.array(s) * a / 2 for s in np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).T.reshape(-1, 3)]
    t = stiffness_tensors(atoms, [0.3, 1.0], rotation=rotation)
    assert t.contacts == 3 + 8 and t.spheres == 2
    for alpha, C in zip(t.alphas, t.voigt):
        expected = affine_sum(large + small, a**3, alpha)
        assert np.allclose(C, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    # the two families' lengths differ: 2 R_large and sqrt3 R_large
    assert sorted({round(float(np.linalg.norm(v)), 9) for v in large + small}) == [1.732050808, 2.0]


@pytest.fixture(scope="module")
def random_packing():
    """A small periodic random packing grown by 2 %: seeded, a few seconds to jam."""
    config = packing.generate(250, container="periodic", seed=7)
    return packing.specimen_packing(packing.Specimen(config, 0.02))


@pytest.fixture(scope="module")
def random_tensors(random_packing):
    return {rot: stiffness_tensors(random_packing, [0.5, 1.0], rotation=rot) for rot in ("free", "prohibited")}


def test_random_tensor_symmetric_definite_and_rotation_relaxes(random_tensors):
    for rot, t in random_tensors.items():
        for C in t.voigt:
            assert np.allclose(C, C.T, rtol=0, atol=1e-14 * np.abs(C).max())
            assert np.linalg.eigvalsh(C).min() > 0
        assert 0 < t.asymmetry.max() < 0.05  # overlaps leave an antisymmetric stress of relative size ~ overlap
    for free, prohibited in zip(random_tensors["free"].voigt, random_tensors["prohibited"].voigt):
        # freeing the rotations relaxes the network: C_prohibited - C_free is positive semidefinite, and not zero
        w = np.linalg.eigvalsh(prohibited - free)
        assert w.min() > -1e-12 * np.abs(prohibited).max() and w.max() > 1e-3 * np.abs(prohibited).max()


def rotate_voigt(C, Q):
    """C_ijkl -> Q_ia Q_jb Q_kc Q_ld C_abcd, through the full fourth-order tensor (engineering shear undone)."""
    T = np.zeros((3, 3, 3, 3))  # with engineering shear strains, C_ijkl = C_IJ for every index order
    for I, (i, j) in enumerate(moduli.VOIGT):
        for J, (k, l) in enumerate(moduli.VOIGT):
            for a, b in {(i, j), (j, i)}:
                for c, d in {(k, l), (l, k)}:
                    T[a, b, c, d] = C[I, J]
    T = np.einsum("ia,jb,kc,ld,abcd->ijkl", Q, Q, Q, Q, T)
    return np.array([[T[i, j, k, l] for k, l in moduli.VOIGT] for i, j in moduli.VOIGT])


def test_rigid_rotation_of_the_packing_rotates_the_tensor(random_packing, random_tensors):
    Q = np.array(sympy.rot_axis3(0.4) @ sympy.rot_axis1(-0.9), dtype=float)
    p = random_packing
    turned = spheres.packing(p.positions @ Q.T, p.radii, cell=p.cell @ Q.T, periodic=True, tol=p.tol)
    np.testing.assert_allclose(turned.contacts.branch, p.contacts.branch @ Q.T, rtol=0, atol=1e-12)  # the same contacts, turned
    C = stiffness_tensors(turned, [1.0]).voigt[0]
    expected = rotate_voigt(random_tensors["free"].voigt[1], Q)
    assert np.allclose(C, expected, rtol=0, atol=1e-10 * np.abs(expected).max())
    # and it is not a trivial identity: the packing is not isotropic enough for the unrotated tensor to pass
    assert not np.allclose(C, random_tensors["free"].voigt[1], rtol=0, atol=1e-6 * np.abs(expected).max())


def test_rattlers_change_nothing_and_are_reported(random_packing, random_tensors):
    extra = random_packing
    L = extra.cell[0, 0]
    # a small sphere floating in a gap
    free_spot = None
    for trial in np.random.default_rng(0).random((4000, 3)) * L:
        delta = extra.positions - trial
        delta -= L * np.round(delta / L)
        if np.min(np.linalg.norm(delta, axis=1) - extra.radii) > 0.3:
            free_spot = trial
            break
    assert free_spot is not None
    atoms = spheres.packing(np.vstack([extra.positions, free_spot]), np.r_[extra.radii, 0.1], cell=extra.cell,
                            periodic=True, tol=extra.tol)
    base = stiffness_tensors(random_packing, [1.0])
    t = stiffness_tensors(atoms, [1.0])
    assert len(t.removed) == len(base.removed) + 1
    assert np.allclose(t.voigt, base.voigt, rtol=0, atol=1e-12 * np.abs(base.voigt).max())


def test_prune_repeats_the_rule():
    chain = spheres.packing([[0, 0, 0], [2, 0, 0], [4, 0, 0], [20, 20, 20]], 1.0, cell=[30] * 3, periodic=True)
    p = contacts.without_rattlers(contacts.network(chain))
    assert p.removed.tolist() == [0, 1, 2, 3] and len(p.network.packing) == 0
    with pytest.raises(ValueError, match="every sphere is a rattler"):
        stiffness_tensors(chain, [1.0])


def test_sc_supercell_checkerboard_spins_are_found_and_harmless():
    cell = PeriodicCell(lattice.unit_cell("sc").repeat(2), rotation="free")
    try:
        modes = cell.mechanisms(1.0)
        assert modes.count > 0
        assert all(set(kinds) == {"rotation"} for m in range(modes.count) for kinds in
                   [sum(modes.spheres(m).values(), [])])
        C = cell.tensor(1.0)
    finally:
        cell.free_memory()
    assert np.allclose(C, cubic_form(*part_one("sc", 1.0)), rtol=0, atol=1e-12)


@pytest.mark.parametrize("kind, zeta", [("fcc", sympy.Rational(11, 15)), ("bcc", sympy.Integer(0))])
def test_lone_cells_reproduce_the_ledgers_xi(kind, zeta):
    """The paper's lone-cell xi (11/15 FCC, Section 2.1 and Appendix A; 0 BCC, Section 2.2): the CLI's xi_rotation,
    the alpha* at which the cell with rotation prohibited gives the free cell's nu."""
    out = moduli_of(lattice.cell(kind), alphas=[0.5, 1.0], rotation="both")
    for entry in out.xi_rotation:
        assert entry["from_nu"] == pytest.approx(float(zeta), abs=1e-10)
    c = {"fcc": 3, "bcc": 2}[kind]
    for row in out.results:
        if row.rotation == "free":
            a = row.alpha
            assert row.nu_mean == pytest.approx(float((1 - zeta * a) / (c + zeta * a)), abs=1e-12)


def test_arrays_between_walls_reproduce_the_cached_sweeps():
    """The whole FCC 2^3 array between walls (the tool) against the cached octant sweep; the ledger's zeta from it."""
    alphas, nu = arrays.cached("fcc", 2, "free")
    u = uniaxial(lattice.array("fcc", 2), [float(a) for a in alphas])
    assert np.allclose(u.nu, np.array(nu)[None, :], rtol=0, atol=1e-10)  # x, y and z alike: a cube
    positive = np.array(alphas) > 0
    zeta = response.fit_zeta(u.nu[0][positive], np.array(alphas)[positive], "fcc")
    assert zeta == pytest.approx(arrays.fitted_zeta("fcc", 2), abs=1e-9)
    assert round(zeta, 2) == 0.92  # Fig. 3's zeta of the 2 x 2 x 2 array (ledger fig3-fcc-zeta-2)


def test_walls_are_the_cells_faces_or_the_outer_spheres():
    box = spheres.packing([[1, 1, 1], [3, 1, 1], [5, 1, 1]], 1.0, cell=[6, 2, 2], periodic=False)
    masks = box.walls.masks
    assert masks[:, 0, 0].tolist() == [True, False, False] and masks[:, 0, 1].tolist() == [False, False, True]
    tangent = spheres.packing(box.positions, box.radii, periodic=False)  # no cell: the planes tangent to the spheres
    np.testing.assert_array_equal(tangent.walls.masks, masks)
    wide = spheres.packing(box.positions, box.radii, cell=[8, 2, 2], periodic=False)
    with pytest.raises(ValueError, match="no sphere touches the x high wall"):
        uniaxial(wide, [1.0])


def test_periodic_and_walls_refuse_each_other():
    with pytest.raises(ValueError, match="needs a periodic packing"):
        stiffness_tensors(lattice.cell("fcc"), [1.0])
    with pytest.raises(ValueError, match="walls need a packing between walls; this one is periodic"):
        uniaxial(lattice.unit_cell("fcc"), [1.0])
    with pytest.raises(ValueError, match="alpha"):
        stiffness_tensors(lattice.unit_cell("fcc"), [-1.0])


def test_report_measures():
    iso = cubic_form(3.0, 1.0, 1.0)  # C44 = (C11 - C12) / 2: isotropic
    assert universal_anisotropy(iso) == pytest.approx(0, abs=1e-12)
    assert isotropy_distance(iso) == pytest.approx(0, abs=1e-12)
    assert universal_anisotropy(cubic_form(3.0, 1.0, 2.0)) > 0.1
    kappa, G, nu = isotropic_projection(iso)
    assert (kappa, G, nu) == pytest.approx((5 / 3, 1.0, 0.25))
    with pytest.raises(ValueError, match="singular"):
        universal_anisotropy(cubic_form(1.0, 1.0, 1.0))  # C11 = C12: no shear stiffness along (1, -1, 0)
    assert xi_for_nu(0.6, 1.0)["10"] is None  # above every scheme's alpha* = 0 value
    with pytest.raises(ValueError, match="nu = nan"):
        xi_for_nu(float("nan"), 1.0)  # not None: a NaN is not a Poisson's ratio outside the range
    assert xi_for_shear(1.5, 1.0, 1.0)["16"] == pytest.approx(1.0, abs=1e-9)
    assert equivalent_alpha(lambda a: 1 / (1 + a), 2.0) is None


def test_cli_usage_and_misuse(capsys, tmp_path):
    assert cli.main(["--help"]) == 0
    assert "granular-moduli" in capsys.readouterr().out
    path = tmp_path / "fcc.xyz"
    from derivations.packing_moduli import write_packing

    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")
    for argv, says in ([[str(path), "--kt", "1", "--alpha", "1"], "not allowed with"],
                       [[str(path), "--kn", "0"], "--kn"], [[str(path), "--contact-tolerance", "1"], "--contact-tolerance"],
                       [[str(path), "--tol", "1e-6"], "unrecognized"], [[str(path), "--young", "1"], "not a coefficient"],
                       [[str(path), "--law", "hertz-mindlin", "--young", "1"], "needs --young E and --poisson"],
                       [[str(path), "--alph", "1"], "unrecognized"], [[str(path), "--alpha", "nan"], "--alpha"],
                       [[str(path), "--rotation", "both", "--radius", "-1"], "--radius"], [[], "required"]):
        assert cli.main(argv) == 2, argv
        assert says in capsys.readouterr().err, argv
    assert cli.main([str(tmp_path / "missing.xyz"), "--quiet"]) == 2
    assert "missing.xyz" in capsys.readouterr().err


def test_cli_json(capsys, tmp_path):
    from derivations.packing_moduli import write_packing

    path = tmp_path / "bcc.xyz"
    write_packing(lattice.unit_cell("bcc"), path, format="extxyz")
    assert cli.main([str(path), "--kn", "2", "--kt", "1", "--json", "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    jsonschema.validate(out, SCHEMA)
    row = out["results"][0]
    C = np.array(row["stiffness_voigt"])
    assert C.shape == (6, 6) and row["alpha"] == 0.5 and row["K_t"] == 1.0 and out["law"]["name"].startswith("linear K_n = 2")
    assert np.allclose(C, 2 * cubic_form(*part_one("bcc", 0.5)), rtol=0, atol=1e-12)
    assert set(row) >= {"isotropic", "anisotropy", "xi_from_nu", "xi_from_G", "zero_energy_modes", "kappa_affine"}
    assert row["zero_energy_modes"]["count"] == 3  # the BCC cell's counter-rotations of corner and centre
    path = tmp_path / "cell.xyz"
    write_packing(lattice.cell("sc"), path, format="extxyz")
    assert cli.main([str(path), "--alpha", "0.5", "--json", "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    jsonschema.validate(out, SCHEMA)
    assert set(out["results"][0]["uniaxial"]) == {"x", "y", "z"} and out["periodic"] is False
    assert out["solver"] == "direct"  # auto: a small packing
    assert cli.main([str(path), "--alpha", "0.5", "--json", "--quiet", "--solver", "multigrid"]) == 0
    out = json.loads(capsys.readouterr().out)
    modes = out["results"][0]["zero_energy_modes"]
    assert out["solver"] == "multigrid" and modes["searched"] is False and modes["count"] is None
    assert cli.main([str(path), "--solver", "amg"]) == 2 and "invalid choice" in capsys.readouterr().err


def test_cli_says_when_multigrid_does_not_converge(capsys, tmp_path, monkeypatch):
    from derivations.packing_moduli import write_packing
    from derivations.solve import ConvergenceError

    path = tmp_path / "fcc.xyz"
    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")

    def stuck(*args, **kwargs):
        raise ConvergenceError("conjugate gradients stopped after 500 iterations")

    from derivations.packing_moduli import analysis

    monkeypatch.setattr(analysis, "moduli_of", stuck)
    assert cli.main([str(path), "--solver", "multigrid", "--quiet"]) == 1
    assert "--solver direct" in capsys.readouterr().err


def test_hertz_mindlin_on_lammpss_own_packing_gives_lammpss_probe():
    """The 3000-sphere Hertz-Mindlin glass packing made in LAMMPS (dem.hertz): with each contact's own stiffness the
    command's kappa and G lie within 1.5 % of LAMMPS's strain probe, its pressure within 2 % of LAMMPS's virial;
    with one mean K_n for every contact (the old command) kappa does not."""
    from derivations import laws
    from derivations.dem import hertz
    from derivations.packing_moduli import read_packing

    cache = hertz.read_hertz()
    s, probe = cache["settings"], cache["probe"]
    p = read_packing(hertz.HERTZ_DATA, periodic=True)
    m = moduli_of(p, law=laws.hertz_mindlin(young=s["E"], poisson=s["nu"]))
    iso = m.results[0].isotropic
    assert iso["kappa"] == pytest.approx(probe["K"], rel=0.015) and iso["G"] == pytest.approx(probe["G_iso"], rel=0.015)
    assert m.state["pressure"] == pytest.approx(cache["state"]["pressure"], rel=0.02)
    assert m.state["active_contacts"] == cache["state"]["contacts"]
    # with the pre-stress: the same to O(p / kappa), and the two-contact spheres' hinge modes reported and held
    pre = moduli_of(p, law=laws.hertz_mindlin(young=s["E"], poisson=s["nu"]), prestress=True).results[0]
    assert pre.isotropic["kappa"] == pytest.approx(probe["K"], rel=0.015)
    assert pre.isotropic["G"] == pytest.approx(probe["G_iso"], rel=0.015)
    assert "of negative stiffness" in pre.zero_energy_modes["summary"]
    # the uniform law: the mean Hertz-Mindlin stiffness of these contacts for every contact
    net = laws.apply(laws.hertz_mindlin(young=s["E"], poisson=s["nu"]), contacts.network(p))
    k_n, k_t = float(net.k_n.mean()), float(net.k_t.mean())
    uniform = moduli_of(p, law=laws.linear(K_n=k_n, K_t=k_t)).results[0].isotropic
    assert abs(uniform["kappa"] / probe["K"] - 1) > 0.03


@pytest.mark.parametrize("unstable_up_to, expected_below", [(0.01, 0.05), (0.5, 0.5)])
def test_xi_rotation_searches_only_where_the_prohibited_packing_is_stable(monkeypatch, unstable_up_to, expected_below):
    """A pre-stressed hypostatic packing with rotation prohibited buckles at small K_t (LAMMPS's Hertz-Mindlin packing
    at K_t = 0): the search for alpha* starts at the first of 0, alpha/1000, /100, /10, alpha that is stable, and says
    so. The FCC crystal's xi is 1 (rotations do not change it)."""
    from derivations.packing_moduli import tensor
    from derivations.solve import UnstableError

    original = tensor.PeriodicCell.tensor

    def tensor_or_buckle(self, alpha):
        if self.rotation == "prohibited" and alpha < unstable_up_to:
            raise UnstableError(f"buckles at alpha = {alpha}")
        return original(self, alpha)
    monkeypatch.setattr(tensor.PeriodicCell, "tensor", tensor_or_buckle)
    out = moduli_of(lattice.unit_cell("fcc"), alphas=[0.5], rotation="both")
    (entry,) = out.xi_rotation
    assert entry["unstable_below"] == pytest.approx(expected_below, rel=1e-12)
    assert entry["from_nu"] == pytest.approx(1.0, abs=1e-8) and entry["from_G"] == pytest.approx(1.0, abs=1e-8)
    assert "unstable below alpha* =" in text_report(out)
    jsonschema.validate(out.as_dict(), SCHEMA)


def test_cli_names_coefficients_out_of_range(capsys, tmp_path):
    from derivations.packing_moduli import write_packing

    path = tmp_path / "fcc.xyz"
    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")
    for argv, says in ((["--kn", "1e308"], "--kn 1e+308: it must be a finite number with 1e-100 <= --kn <= 1e+100"),
                       (["--alpha", "1e-300"], "--alpha 1e-300: K_t / K_n must be 0 (frictionless) or between"),
                       (["--kt", "1e300"], "--kt 1e+300: K_t / K_n must be 0"),
                       (["--kt", "-1"], "--kt -1.0: must be a finite number >= 0"),
                       (["--law", "hertz-mindlin", "--young", "1e308", "--poisson", "0.2"], "--young 1e+308"),
                       (["--law", "soft-sphere", "--epsilon", "1e-200"], "--epsilon 1e-200"),
                       (["--kn", "1", "--young", "1"], "(its coefficients are --kn, --kt, --alpha)")):
        assert cli.main([str(path), "--quiet", *argv]) == 2, argv
        err = capsys.readouterr().err
        assert says in err and "Traceback" not in err, argv
    assert cli.main([str(path), "--quiet", "--json", "--kn", "1e100", "--alpha", "1e-9"]) == 0  # the edges run
    assert json.loads(capsys.readouterr().out)["results"][0]["alpha"] == 1e-9


def test_cli_reports_a_failed_solve_without_a_traceback(capsys, tmp_path, monkeypatch):
    from derivations.packing_moduli import analysis, write_packing

    path = tmp_path / "fcc.xyz"
    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")

    def out_of_memory(*args, **kwargs):
        raise MemoryError("Unable to allocate 80.0 GiB")

    monkeypatch.setattr(analysis, "moduli_of", out_of_memory)
    assert cli.main([str(path), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "error: the solve failed: MemoryError: Unable to allocate 80.0 GiB" in err and "Traceback" not in err


def test_cli_warns_when_the_files_rounding_hides_contacts(capsys, tmp_path):
    from derivations.packing_moduli import write_packing

    exact, coarse = tmp_path / "exact.xyz", tmp_path / "coarse.xyz"
    write_packing(lattice.unit_cell("fcc"), exact, format="extxyz")
    lines = exact.read_text().splitlines()
    rows = [" ".join([row.split()[0], *(f"{float(v):.2f}" for v in row.split()[1:])]) for row in lines[2:]]
    coarse.write_text("\n".join(lines[:2] + rows) + "\n")  # the centres to 0.01, the radii exact (1.00)
    assert cli.main([str(exact), "--quiet"]) == 0
    assert "warning" not in capsys.readouterr().err
    assert cli.main([str(exact), "--quiet", "--json"]) == 0
    kappa = json.loads(capsys.readouterr().out)["results"][0]["isotropic"]["kappa"]
    assert cli.main([str(coarse), "--quiet"]) == 2  # contacts lost to the rounding: C is not stable
    err = capsys.readouterr().err
    assert "warning: the file's coordinates are rounded to about 0.005" in err and "Traceback" not in err
    assert "(note: the file's coordinates are rounded" in err.splitlines()[-1]  # the error says why, too
    advised = err.split("give --contact-tolerance ")[1].split()[0]
    assert cli.main([str(coarse), "--quiet", "--json", "--contact-tolerance", advised]) == 0  # the advice works
    assert json.loads(capsys.readouterr().out)["results"][0]["isotropic"]["kappa"] == pytest.approx(kappa, rel=1e-9)


def test_the_command_reads_a_packing_from_standard_input(tmp_path):
    import subprocess
    import sys

    from derivations.packing_moduli import write_packing

    path = tmp_path / "fcc.xyz"
    write_packing(lattice.unit_cell("fcc"), path, format="extxyz")
    run = subprocess.run([sys.executable, "-m", "derivations.packing_moduli", "/dev/stdin", "--format", "extxyz",
                          "--json", "--quiet"], input=path.read_text(), capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["state"]["spheres"] == 4



def test_a_large_periodic_packing_takes_the_lean_path_and_gets_the_same_moduli(random_packing, random_tensors,
                                                                                   monkeypatch):
    from derivations.packing_moduli import analysis, tensor

    monkeypatch.setattr(tensor, "BULK_FROM_SPHERES", 100)  # the 250-sphere packing counts as large
    said = []
    out = analysis.moduli_of(random_packing, alphas=[0.5, 1.0], rotation="both", solver="auto", note=said.append)
    assert out.solver == "multigrid" and any("lean" in s and "estimated" in s for s in said)
    for rot in ("free", "prohibited"):
        direct = random_tensors[rot].voigt
        lean = np.array([r.stiffness_voigt for r in out.results if r.rotation == rot])
        assert np.abs(lean - direct).max() <= 1e-8 * np.abs(direct).max(), rot
        assert [r.kappa_affine for r in out.results if r.rotation == rot] == [random_tensors[rot].kappa_affine] * 2
    assert all(r.zero_energy_modes["searched"] is False for r in out.results)
    assert out.xi_rotation[0]["from_G"] is not None  # the prohibited lean cell serves the xi search too
    full = PeriodicCell(random_packing, rotation="prohibited", solver="multigrid")
    assert tensor.BulkCell(random_packing, rotation="prohibited").free_dofs == full.free_dofs
    full.free_memory()
    said.clear()
    analysis.moduli_of(random_packing, alphas=[1.0], solver="multigrid", prestress=True, note=said.append)
    assert not any("lean" in s for s in said)  # the pre-stress needs the full path


def test_the_lean_path_is_refused_before_anything_is_built_when_memory_is_short(random_packing, monkeypatch):
    from derivations.packing_moduli import tensor
    from derivations.solve import budget, bulk

    def no_assembly(*args, **kwargs):
        raise AssertionError("assembled before the budget was checked")

    monkeypatch.setattr(budget, "available_memory", lambda: 1e6)
    monkeypatch.setattr(bulk.stiffness, "assemble_operator", no_assembly)
    with pytest.raises(ValueError, match="needs about .* GB \\(estimated before building anything\\)"):
        tensor.BulkCell(random_packing)


def test_xi_from_G_reads_G_against_the_affine_bulk_modulus(random_packing):
    """xi_from_G: the xi at which each of Eqs. (10)-(16) gives the packing's G / kappa_affine (the scheme's kappa is
    Eq. 9's affine one). A random packing relaxes non-affinely, so its measured kappa is well below kappa_affine and
    reading G against it gives another nu and another xi. Expected values computed here: Eq. (10) inverted by hand
    (nu = (1 - a) / (4 + a), a = (1 - 4 nu) / (1 + nu)), the others by the scheme's nu at xi alpha."""
    from derivations.homogenize.closed_forms import EQUATIONS
    from derivations.homogenize.schemes import poisson_ratio

    out = moduli_of(random_packing, alphas=[0.4, 1.0], rotation="free")
    for row in out.results:
        alpha, G, kappa = row.alpha, row.isotropic["G"], row.isotropic["kappa"]
        assert kappa < 0.95 * row.kappa_affine  # the two bulk moduli differ here
        g = G / row.kappa_affine
        nu = (3 - 2 * g) / (2 * (3 + g))
        assert row.xi_from_G["10"] == pytest.approx((1 - 4 * nu) / (1 + nu) / alpha, rel=1e-9)
        found = 0
        for equation, (kind, scheme) in EQUATIONS.items():
            xi = row.xi_from_G[equation]
            if xi is not None:
                assert poisson_ratio(kind, scheme, xi * alpha) == pytest.approx(nu, abs=1e-9), (equation, alpha)
                found += 1
        assert found >= 4
        g_measured = G / kappa  # what the measured kappa would give: a clearly different nu
        assert abs((3 - 2 * g_measured) / (2 * (3 + g_measured)) - nu) > 0.01


def test_a_crystal_written_with_few_digits_raises_no_rounding_warning(capsys, tmp_path):
    from derivations.packing_moduli import write_packing

    path = tmp_path / "sc.xyz"
    write_packing(lattice.array("sc", 3), path, format="extxyz")  # centres 1, 3, 5: one digit each, exact
    assert cli.main([str(path), "--quiet"]) == 0
    assert "warning" not in capsys.readouterr().err
