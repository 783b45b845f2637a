"""The pre-stress (granular-moduli --prestress): the geometric stiffness of the contact forces, checked against an
outside engine (jax-md's athermal_moduli on jammed soft spheres, stored in data/reference/jaxmd) and against a
finite difference of the forces of an independent force function with rotations; each check broken once."""
import numpy as np
import pytest

from derivations import contacts, laws, spheres, stiffness
from derivations.dem import jaxmd
from derivations.packing_moduli import moduli_of, stiffness_tensors

#: Three of the ten: dense, medium (its fixed-box C has a negative eigenvalue), near jamming (G 25x smaller with it).
CASES = ("mono_N128_a2_p1e-2", "bi_N128_a2_p1e-3", "mono_N128_a2_p1e-4")


def reference(name):
    ref = jaxmd.read_reference(name)
    return ref.packing, ref.law, {"C_voigt": ref.C_voigt, "C_voigt_no_prestress": ref.C_voigt_no_prestress,
                                  "pressure": ref.pressure, "stress": ref.stress}


def relative(C, D):
    return float(np.linalg.norm(C - D) / np.linalg.norm(D))


@pytest.mark.parametrize("name", CASES)
def test_with_the_prestress_the_tensor_is_jax_mds_athermal_moduli(name):
    packing, law, d = reference(name)
    C = stiffness_tensors(packing, [0.0], law=law, prestress=True).voigt[0]
    assert relative(C, d["C_voigt"]) < 1e-5  # measured 1e-9 to 1e-7: jax-md's CG tolerance
    without = stiffness_tensors(packing, [0.0], law=law).voigt[0]
    assert relative(without, d["C_voigt_no_prestress"]) < 1e-8  # the spring network alone (measured 1e-14)
    assert relative(without, d["C_voigt"]) > 0.05  # and the pre-stress matters here


def test_an_unstable_fixed_cell_is_a_result_not_an_error():
    packing, law, d = reference("bi_N128_a2_p1e-3")
    m = moduli_of(packing, law=law, prestress=True)
    row = m.results[0]
    assert row.stable is False and row.eigenvalues[0] < 0
    assert np.linalg.eigvalsh(d["C_voigt"]).min() < 0  # jax-md's too
    assert m.state["pressure"] == pytest.approx(float(d["pressure"]), rel=1e-9)
    np.testing.assert_allclose(m.state["stress"], -d["stress"], rtol=0, atol=1e-9 * float(d["pressure"]))


def test_a_wrong_sign_of_the_geometric_stiffness_fails_the_comparison(monkeypatch):
    packing, law, d = reference("mono_N128_a2_p1e-3")
    original = stiffness.geometric_blocks
    monkeypatch.setattr(stiffness.blocks, "geometric_blocks", lambda n, g: -original(n, g))
    # the geometric forces are read in stiffness.blocks (Assembly.contact_forces) and, through the package's name,
    # by the solve stage (the periodic strain's load, the energy): off in both
    for module in (stiffness.blocks, stiffness):
        monkeypatch.setattr(module, "geometric_forces", lambda n, w, g: np.zeros_like(w))
    C = stiffness_tensors(packing, [0.0], law=law, prestress=True).voigt[0]
    assert relative(C, d["C_voigt"]) > 1e-2


def forces_of(packing, law, q):
    """The forces and moments (on the dofs u, R theta) of an independent force function at small dofs q: the normal
    force of the law along the displaced centre line, and a linear tangential spring on the tangential displacement
    of the contact points (lever R), with no tangential force at q = 0 (a fresh contact, as LAMMPS's)."""
    net = laws.apply(law, contacts.network(packing))
    c, r = net.contacts, packing.radii
    q = q.reshape(-1, 6)
    u, rot = q[:, :3], q[:, 3:] / r[:, None]  # R theta -> theta
    F = np.zeros_like(q)
    for k in range(len(c)):
        i, j = c.i[k], c.j[k]
        d = c.branch[k] + u[j] - u[i]
        n0 = c.branch[k] / np.linalg.norm(c.branch[k])
        dist = np.linalg.norm(d)
        moved = spheres.packing([[0, 0, 0], [dist, 0, 0]], [r[i], r[j]], periodic=False, tol=0.4)
        f_n = law.normal.normal(contacts.network(moved))[1][0]  # the law's force at the new distance
        F[i, :3] -= f_n * d / dist
        F[j, :3] += f_n * d / dist
        delta = u[j] - u[i] + np.cross(n0, r[i] * rot[i] + r[j] * rot[j])
        f_t = net.k_t[k] * (delta - n0 * (delta @ n0))  # on i
        F[i, :3] += f_t
        F[j, :3] -= f_t
        F[i, 3:] += np.cross(n0, f_t)  # moment / R_i on the dof R theta_i: (R_i n x f) / R_i
        F[j, 3:] += np.cross(n0, f_t)
    return F.ravel()


def test_the_stiffness_with_prestress_is_the_finite_difference_of_the_forces():
    """Hertz-Mindlin spheres pressed together (forces, friction, rotations): K = A + B with the geometric part is
    -dF/dq of the force function above; the rotations get no geometric term."""
    rng = np.random.default_rng(1)
    a = 1.95  # a tetrahedron of spheres of radius about 1: every pair overlaps
    x = np.array([[0, 0, 0], [a, 0, 0], [a / 2, a * 3**0.5 / 2, 0], [a / 2, a * 3**0.5 / 6, a * (2 / 3) ** 0.5]])
    packing = spheres.packing(x + rng.normal(scale=0.01, size=x.shape), [1.0, 0.99, 1.02, 0.97], periodic=False)
    law = laws.hertz_mindlin(young=1.0, poisson=0.25)
    net = laws.apply(law, contacts.network(packing))
    asm = stiffness.assemble(net, prestress=True)
    K = (asm.A + asm.B).toarray()
    h, size = 1e-7, 6 * len(packing)
    K_fd = np.zeros((size, size))
    for k in range(size):
        e = np.zeros(size)
        e[k] = h
        K_fd[:, k] = -(forces_of(packing, law, e) - forces_of(packing, law, -e)) / (2 * h)
    assert len(net) == 6 and np.abs(K - K_fd).max() < 1e-6 * np.abs(K).max()
    without = (stiffness.assemble(net).A + stiffness.assemble(net).B).toarray()
    assert np.abs(without - K_fd).max() > 1e-3 * np.abs(K).max()  # the geometric part is there to find
