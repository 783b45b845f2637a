"""The contact laws (derivations.laws): each sub-model against its formula by a route of its own (a finite
difference of the force or the energy, LAMMPS's own force on two spheres), mixing, tables, removals."""
import json

import pytest

from derivations import contacts, laws, lattice, spheres


def pair(distance, radii=(1.0, 1.0)):
    return contacts.network(spheres.packing([[0, 0, 0], [distance, 0, 0]], list(radii), periodic=False, tol=0.1))


@pytest.mark.parametrize("law", [laws.Hertz(1.0e9, 0.3), laws.SoftSphere(2.0, 2.5), laws.SoftSphere(1.0, 2.0),
                                 laws.Linear(3.0)], ids=["hertz", "hertzian-soft", "harmonic", "linear"])
def test_the_normal_stiffness_is_the_derivative_of_the_normal_force(law):
    """k_n = -d f_n / d d: the force of a slightly closer pair, by central differences."""
    d, h = 1.9, 1e-6
    k = law.normal(pair(d, (1.0, 0.95)))[0][0]
    slope = -(law.normal(pair(d + h, (1.0, 0.95)))[1][0] - law.normal(pair(d - h, (1.0, 0.95)))[1][0]) / (2 * h)
    assert k == pytest.approx(slope, rel=1e-6)


def test_the_soft_sphere_force_is_minus_the_derivative_of_its_energy():
    eps, A, sigma = 2.0, 2.5, 2.0
    U = lambda d: eps / A * (1 - d / sigma) ** A  # noqa: E731
    d, h = 1.9, 1e-7
    force = laws.SoftSphere(eps, A).normal(pair(d))[1][0]
    assert force == pytest.approx(-(U(d + h) - U(d - h)) / (2 * h), rel=1e-6)


def test_the_hertz_mindlin_law_is_lammpss_on_two_spheres():
    """LAMMPS's own normal and tangential force on two spheres (dem.hertz.contact_law_check, stored in the cache):
    radii 1.1 and 0.9 R0, overlap 1e-4 R0, E = 70 GPa, nu = 0.2; k_t xi of the stored tangential displacement."""
    from derivations.dem import hertz

    check = json.loads(hertz.HERTZ_CACHE.read_text())["contact_law"]
    s = json.loads(hertz.HERTZ_CACHE.read_text())["settings"]
    R0 = s["R0"]
    net = pair(2.0 * R0 - 1e-4 * R0, (1.1 * R0, 0.9 * R0))
    law = laws.hertz_mindlin(young=s["E"], poisson=s["nu"])
    k_n, f_n = law.normal.normal(net)
    assert f_n[0] == pytest.approx(check["normal"], rel=1e-9)
    k_t = law.tangential.tangential(net, law.normal)[0]
    xi = 1e-3 * 100 * hertz.time_step(hertz.hertz_settings(s))[0]  # the check's velocity, steps and time step
    assert k_t * xi == pytest.approx(check["tangential"], rel=1e-9)  # F_t = k_t xi, LAMMPS's own
    assert k_t / k_n[0] == pytest.approx(2 * (1 - s["nu"]) / (2 - s["nu"]), rel=1e-12)  # Section 5's alpha


def test_two_materials_mix_as_lammps_mixes_them_and_one_material_is_the_usual_effective_moduli():
    p = spheres.packing([[0, 0, 0], [1.99, 0, 0]], 1.0, periodic=False, arrays={"type": [1, 2]})
    net = contacts.network(p)
    hertz = laws.Hertz({1: 70e9, 2: 200e9}, {1: 0.2, 2: 0.3})
    E_star = 1 / ((1 - 0.2**2) / 70e9 + (1 - 0.3**2) / 200e9)
    G1, G2 = 70e9 / (2 * 1.2), 200e9 / (2 * 1.3)
    assert hertz.effective_young(net)[0] == pytest.approx(E_star, rel=1e-14)
    assert hertz.effective_shear(net)[0] == pytest.approx(1 / ((2 - 0.2) / G1 + (2 - 0.3) / G2), rel=1e-14)
    same = laws.Hertz(70e9, 0.2)
    assert same.effective_young(net)[0] == pytest.approx(70e9 / (2 * (1 - 0.04)), rel=1e-14)
    assert same.effective_shear(net)[0] == pytest.approx(G1 / (2 * (2 - 0.2)), rel=1e-14)
    with pytest.raises(ValueError, match=r"gives no value for sphere type\(s\) \[2\]"):
        laws.apply(laws.ContactLaw(laws.Hertz({1: 70e9}, 0.2), laws.Mindlin()), net)


def test_a_law_that_gives_a_contact_no_stiffness_removes_it():
    gap = pair(2.0 + 1e-3, (1.0, 1.0))  # inside the 10 % tolerance, but not overlapping
    assert len(laws.apply(laws.linear(), gap)) == 1  # the book's rule: a spring
    assert len(laws.apply(laws.hertz_mindlin(young=1.0, poisson=0.2), gap)) == 0
    assert len(laws.apply(laws.soft_sphere(), gap)) == 0


def test_a_contact_table_gives_its_pairs_their_stiffness_and_drops_the_rest():
    cell = lattice.cell("sc")
    net = contacts.network(cell)
    table = laws.ContactTable([[1, 0], [0, 2]], [2.0, 3.0], [0.5, 0.0], source="k.txt")
    got = laws.apply(table, net)
    assert len(got) == 2 and got.k_n.tolist() == [2.0, 3.0] and got.k_t.tolist() == [0.5, 0.0]
    with pytest.raises(ValueError, match="k.txt: row 0 names spheres 0 and 7, which are not in contact"):
        laws.apply(laws.ContactTable([[0, 7]], [1.0], [1.0], source="k.txt"), net)
    with pytest.raises(ValueError, match="k_n: the stiffnesses must be >= 0"):
        laws.ContactTable([[0, 1]], [-1.0], [1.0])


@pytest.mark.parametrize("make, message", [
    (lambda: laws.Hertz(-1.0, 0.2), "young = -1.0"), (lambda: laws.Hertz(1.0, 0.5), "poisson = 0.5"),
    (lambda: laws.SoftSphere(1.0, 1.0), "exponent = 1.0"), (lambda: laws.Linear(0.0), "K_n = 0.0"),
    (lambda: laws.linear(K_t=1.0, alpha=1.0), "give K_t or alpha"),
    (lambda: laws.apply("hooke", pair(2.0)), "a laws.ContactLaw"),
    (lambda: laws.apply(laws.linear(), lattice.cell("sc")), "expected a contacts.ContactNetwork"),
    (lambda: laws.ContactLaw(laws.Mindlin(), laws.Mindlin()), "a normal sub-model"),
])
def test_bad_laws_are_refused_by_name(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_the_mindlin_stiffness_needs_the_hertz_contact():
    with pytest.raises(ValueError, match="needs the Hertz normal model"):
        laws.apply(laws.ContactLaw(laws.Linear(1.0), laws.Mindlin()), pair(1.99))

