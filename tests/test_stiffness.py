"""The stiffness stage: one contact law, and the two backends (exact rational, sparse CSR) that assemble it."""
import numpy as np
import pytest
import sympy

from derivations import cells, contacts, lattice, response, solve, spheres, stiffness
from derivations.symbols import K_n, K_t, delta11


def test_one_contact_law_feeds_both_backends(monkeypatch):
    """Change the law in its one place (K_t doubled): the exact cell and the sparse array both change, and agree."""
    def nu_exact():
        return response.poisson_ratio(cells.uniaxial("fcc", rotation="free"))

    def nu_sparse(alpha):
        return response.poisson_ratio(solve.uniaxial_problem(lattice.array("fcc", 2), rotation="free").solve(alpha))

    exact_before, sparse_before = nu_exact(), nu_sparse(0.5)
    law = stiffness.contact_matrix
    monkeypatch.setattr(stiffness.blocks, "contact_matrix", lambda n, kn, kt: law(n, kn, 2 * kt))
    exact_after, sparse_after = nu_exact(), nu_sparse(0.5)
    assert sympy.simplify(exact_after - exact_before) != 0
    assert abs(sparse_after - sparse_before) > 1e-3
    # the doubled law is the old law at twice K_t, in both backends
    assert sympy.simplify(exact_after - exact_before.subs(K_t, 2 * K_t)) == 0
    monkeypatch.setattr(stiffness.blocks, "contact_matrix", law)
    assert abs(sparse_after - nu_sparse(1.0)) < 1e-12


@pytest.mark.parametrize("kind", ["fcc", "bcc", "sc"])
@pytest.mark.parametrize("element", ["lone", "material"])
def test_exact_and_sparse_assemblies_are_the_same_matrices(kind, element):
    """The exact backend's rational A, B (rotation dofs scaled by s) are the sparse backend's, scaled back."""
    net = contacts.network(lattice.cell(kind), element=element)
    A_exact, B_exact = (np.array(M.to_Matrix(), dtype=float) for M in stiffness.assemble_exact(net))
    _, s = net.grid()
    scale = np.tile([1.0, 1.0, 1.0, float(s), float(s), float(s)], net.n_spheres)  # R theta = s phi
    asm = stiffness.assemble(net)
    for exact, sparse in ((A_exact, asm.A), (B_exact, asm.B)):
        np.testing.assert_allclose(exact / np.outer(scale, scale), sparse.toarray(), rtol=0, atol=1e-14)


def test_rigid_motions_strain_no_contact():
    """A rigid translation and a rigid rotation of two touching spheres leave Delta = 0 (the law is objective)."""
    rng = np.random.default_rng(1)
    n = rng.standard_normal(3)
    n /= np.linalg.norm(n)
    B = stiffness.relative_displacement_operator(n)
    omega, u = rng.standard_normal(3), rng.standard_normal(3)
    R = 1.0
    x_i, x_j = np.zeros(3), 2 * R * n
    translation = np.r_[u, 0, 0, 0, u, 0, 0, 0]
    rotation = np.r_[np.cross(omega, x_i), R * omega, np.cross(omega, x_j), R * omega]
    assert np.allclose(B @ translation, 0)
    assert np.allclose(B @ rotation, 0, atol=1e-14)
    # rolling without slip (equal and opposite spins about an axis normal to n) strains nothing;
    # equal spins (the two spheres turning like locked gears) slide the contact points
    t = np.cross(n, rng.standard_normal(3))
    assert np.linalg.norm(B @ np.r_[0, 0, 0, R * t, 0, 0, 0, -R * t]) == pytest.approx(0.0, abs=1e-14)
    assert np.linalg.norm(B @ np.r_[0, 0, 0, R * t, 0, 0, 0, R * t]) > 1e-3


def test_contact_block_has_the_rank_of_its_springs():
    n = np.array([1.0, 2.0, 2.0]) / 3
    normal = stiffness.contact_block(n, 1.0, 0.0)
    tangential = stiffness.contact_block(n, 0.0, 1.0)
    assert np.linalg.matrix_rank(normal, tol=1e-10) == 1
    assert np.linalg.matrix_rank(tangential, tol=1e-10) == 2
    assert np.linalg.eigvalsh(normal + 0.3 * tangential).min() > -1e-12


def test_exact_and_numeric_laws_agree():
    exact = stiffness.contact_block(sympy.Matrix([1, 1, 0]) / sympy.sqrt(2), 2, sympy.Rational(1, 3))
    n = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    np.testing.assert_allclose(stiffness.contact_block(n, 2.0, 1 / 3), np.array(exact, dtype=float), atol=1e-14)
    f = stiffness.contact_force(sympy.Matrix([1, 0, 0]), sympy.Matrix([-delta11, 0, 0]), K_n, K_t)
    assert f == sympy.Matrix([-K_n * delta11, 0, 0])


def test_assembly_options_are_checked():
    net = contacts.network(lattice.cell("sc"))
    with pytest.raises(ValueError, match="geometric"):
        stiffness.assemble(net, geometric=np.zeros(3))
    with pytest.raises(ValueError, match="prestress=True needs the contact forces a law gives"):
        stiffness.assemble(net, prestress=True)
    asm = stiffness.assemble(net)
    np.testing.assert_allclose(asm.stiffness(0.25).toarray(), (asm.A + 0.25 * asm.B).toarray())
    with pytest.raises(ValueError, match="alpha = K_t/K_n = -1"):
        asm.stiffness(-1)
    with pytest.raises(ValueError, match="the exact backend needs one of the paper's crystals"):
        cell = lattice.unit_cell("fcc")
        contacts.network(spheres.packing(cell.positions, cell.radii, cell=cell.cell, periodic=True)).grid()


def _unequal_cluster(gap):
    """A sphere of radius 3 at the origin and four of radius 1 around it at centre distance 4 + gap (touching for
    gap = 0, overlapping by -gap for gap < 0), along tetrahedral directions: spheres of unequal radii, between walls."""
    from derivations import spheres

    directions = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) / np.sqrt(3)
    x = np.vstack([np.zeros(3), (4 + gap) * directions]) + 10.0
    return spheres.packing(x, [3.0, 1.0, 1.0, 1.0, 1.0], periodic=False)


def _rigid_rotation(packing, omega):
    """The dofs (u, R theta) of a rigid rotation omega about the origin: u_s = omega x x_s, R_s theta_s = R_s omega."""
    q = np.zeros((len(packing), 6))
    q[:, :3] = np.cross(omega, packing.positions)
    q[:, 3:] = packing.radii[:, None] * omega
    return q.ravel()


def test_a_rigid_rotation_of_unequal_spheres_stretches_and_slides_no_contact():
    """Radii 1 and 3: a rigid rotation (u_s = w x x_s, every sphere spinning with w) moves no contact point relative to
    its partner, touching (lever 1) or overlapping (lever |l| / (R_i + R_j), the contact point where the two lever arms
    meet): zero Delta, zero contact force, K q = 0 in every backend (numpy, sparse CSR, 6 x 6 BSR, sympy). And the
    j side's lever arm is lever R_j: spinning j alone by theta moves its contact point by lever R_j n x theta (a j
    side forced to lever 1, the contact point at R_j from j whatever the overlap, breaks every overlapping case)."""
    import sympy

    from derivations import contacts, stiffness

    omega = np.array([0.3, -0.7, 0.45])
    for gap in (0.0, -0.4):
        packing = _unequal_cluster(gap)
        net = contacts.network(packing)
        assert len(net) == 4
        assert sorted(set(packing.radii[net.contacts.i]) | set(packing.radii[net.contacts.j])) == [1.0, 3.0]
        reach = packing.radii[net.contacts.i] + packing.radii[net.contacts.j]
        lever = net.contacts.lengths / reach  # 1 touching, 0.9 overlapping
        np.testing.assert_allclose(lever, 1.0 + gap / 4, rtol=1e-14)
        q = _rigid_rotation(packing, omega)
        B = stiffness.relative_displacement_operator(net.normals, lever=lever)  # (m, 3, 12)
        delta = np.einsum("mab,mb->ma", B, q[net.contact_dofs()])
        assert np.abs(delta).max() <= 1e-13 * np.abs(q).max()
        f = stiffness.contact_force(net.normals, delta, 1.0, 0.8)
        assert np.abs(f).max() <= 1e-13 * np.abs(q).max()
        asm = stiffness.assemble(net, lever=lever)
        K = asm.stiffness(0.8)
        assert np.abs(K @ q).max() <= 1e-13 * abs(K).max() * np.abs(q).max()
        K6 = stiffness.assemble_operator(net, 0.8, lever=lever)
        assert np.abs(K6 @ q).max() <= 1e-13 * abs(K6).max() * np.abs(q).max()
        # the j side alone: sphere j spinning by theta moves its contact point, at lever R_j (-n) from its centre, by
        # theta x (-lever R_j n) = lever R_j n x theta; on the dofs R_j theta that is lever n x (R_j theta)
        theta = np.array([0.2, 0.5, -0.1])
        for c in range(len(net)):
            R_j = packing.radii[net.contacts.j[c]]
            spin_j = np.r_[np.zeros(9), R_j * theta]
            expected = np.cross(theta, -lever[c] * R_j * net.normals[c])
            np.testing.assert_allclose(B[c] @ spin_j, expected, rtol=0, atol=1e-14)
            assert np.linalg.norm(expected) > 0.1 * np.linalg.norm(theta)
    # the exact backend: radii 1 and 3 overlapping by 2/5 along n = (3/5, 4/5, 0), lever 9/10, Delta = 0 exactly
    n = sympy.Matrix([sympy.Rational(3, 5), sympy.Rational(4, 5), 0])
    R_i, R_j, lever = 1, 3, sympy.Rational(9, 10)
    x_i, x_j = sympy.zeros(3, 1), lever * (R_i + R_j) * n
    w = sympy.Matrix([sympy.Rational(1, 3), -2, sympy.Rational(5, 7)])
    q = sympy.Matrix.vstack(w.cross(x_i), R_i * w, w.cross(x_j), R_j * w)
    B = stiffness.relative_displacement_operator(n, lever=lever)
    assert sympy.simplify(B * q) == sympy.zeros(3, 1)
    assert sympy.simplify(B[:, 9:] * (R_j * w) - lever * R_j * n.cross(w)) == sympy.zeros(3, 1)
