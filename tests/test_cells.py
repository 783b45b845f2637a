"""The exact cell mechanics: rotation terms, walls, mechanisms, gaps; checked against an independent numpy solve."""
import numpy as np
import pytest
import sympy

from derivations import boundary, cells, contacts, lattice, response, solve, stiffness
from derivations.claims.ch02_fcc_rotation import fcc_gaps
from derivations.symbols import K_n, K_t, R, delta11


def numeric_F11(kind, element, rotation, gaps=(), Kn=1.0, Kt=1.0, d=1e-3):
    """F11 / (-delta11) by a dense numpy least-squares solve on unscaled dofs (u, R theta)."""
    atoms = lattice.cell(kind)
    found = contacts.find_contacts(atoms)
    w = np.array(contacts.face_weights(atoms, found, element=element), float)
    removed = {frozenset(g) for g in gaps}
    N = len(atoms)
    K = np.zeros((6 * N, 6 * N))
    for c in range(len(found)):
        if frozenset((int(found.i[c]), int(found.j[c]))) in removed:
            continue
        idx = np.r_[6 * found.i[c]:6 * found.i[c] + 6, 6 * found.j[c]:6 * found.j[c] + 6]
        K[np.ix_(idx, idx)] += stiffness.contact_block(found.normals[c], Kn, Kt, weight=w[c])
    b = boundary.walls(atoms, (-d, 0, 0), rotation=rotation)
    P = sorted(b.prescribed)
    q = np.zeros(6 * N)
    q[P] = [float(b.prescribed[p]) for p in P]
    free = b.free
    q[free] = np.linalg.lstsq(K[np.ix_(free, free)], -K[np.ix_(free, P)] @ q[P], rcond=None)[0]
    f = K @ q
    masks = lattice.face_masks(atoms)
    return sum(f[6 * s] for s in range(N) if masks[s, 0, 1]) / (-d)


@pytest.mark.parametrize("kind, element, rotation, gaps", [
    ("fcc", "lone", "free", False), ("fcc", "material", "free", False), ("fcc", "lone", "prohibited", False),
    ("fcc", "lone", "free", True), ("fcc", "material", "free", True), ("bcc", "lone", "free", False),
    ("bcc", "lone", "prohibited", False), ("sc", "lone", "free", False),
])
def test_exact_solve_equals_an_independent_numeric_solve(kind, element, rotation, gaps):
    gap_pairs = fcc_gaps() if gaps else ()
    F11 = response.wall_forces(cells.uniaxial(kind, element=element, rotation=rotation, gaps=gap_pairs))[0]
    exact = float((F11 / -delta11).subs({K_n: 1, K_t: 0.7}))
    assert np.isclose(numeric_F11(kind, element, rotation, gap_pairs, Kt=0.7), exact, rtol=1e-10)


def test_rotation_terms_matter_in_the_fcc_cell():
    # xi = 11/15 with rotation, 1 without: dropping the rotation terms would give 1 in both
    free = response.wall_forces(cells.uniaxial("fcc", element="lone", rotation="free"))[0]
    prohibited = response.wall_forces(cells.uniaxial("fcc", element="lone", rotation="prohibited"))[0]
    assert response.xi(free, prohibited) == sympy.Rational(11, 15)
    assert response.xi(prohibited, prohibited) == 1


def test_bcc_mechanisms_are_counted_and_unloaded():
    sol = cells.uniaxial("bcc", element="lone", rotation="free")
    assert sol.mechanisms.count == 11
    assert all(solve.is_zero_energy(sol.network, mode) for mode in (sol.mechanisms.mode(k) for k in range(sol.mechanisms.count)))
    assert response.poisson_ratio(response.wall_forces(sol)) == sympy.Rational(1, 2)
    assert cells.uniaxial("bcc", element="lone", rotation="prohibited").mechanisms.count == 0


def test_sc_shear_loses_half_its_stiffness_with_one_gap():
    from derivations.claims.ch04_sc_shear import sc_C3, sc_gaps

    assert sympy.simplify(sc_C3(gaps=sc_gaps("one gap")) / sc_C3()) == sympy.Rational(1, 2)
    assert sc_C3(gaps=sc_gaps("fig7")) == 0


def test_removing_a_missing_contact_is_an_error():
    with pytest.raises(ValueError, match=r"gap \(0, 13\): spheres .* are not in contact"):
        contacts.network(lattice.cell("fcc"), element="lone", gaps=[(0, 13)])


def test_empty_network_and_bad_options_are_errors():
    atoms = lattice.cell("sc")
    all_pairs = [(int(i), int(j)) for i, j in zip(*[contacts.find_contacts(atoms).i, contacts.find_contacts(atoms).j])]
    with pytest.raises(ValueError, match="empty"):
        contacts.network(atoms, element="lone", gaps=all_pairs)
    with pytest.raises(ValueError, match="rotation = 'sometimes'"):
        boundary.walls(atoms, (-delta11, 0, 0), rotation="sometimes")
    with pytest.raises(ValueError, match=r"spheres \[99\]"):
        boundary.walls(atoms, (-delta11, 0, 0), rotation=[99])
    with pytest.raises(ValueError, match="element = 'big'"):
        cells.uniaxial("fcc", element="big")
    with pytest.raises(ValueError, match="strain axis = 3"):
        cells.uniaxial("fcc", element="lone", axis=3)


def test_xi_refuses_a_change_that_is_not_K_t_to_xi_K_t():
    with pytest.raises(ValueError, match="K_n terms differ"):
        response.xi(2 * K_n + K_t, K_n + K_t)
    with pytest.raises(ValueError, match="not linear"):
        response.xi(K_n * K_t, K_n + K_t)


def test_numpy_and_sympy_contact_blocks_agree():
    n = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    exact = stiffness.contact_block(sympy.Matrix([1, 1, 0]) / sympy.sqrt(2), 2, sympy.Rational(1, 3))
    assert np.allclose(stiffness.contact_block(n, 2.0, 1 / 3), np.array(exact, dtype=float))


@pytest.mark.parametrize("kind", ["fcc", "bcc", "sc"])
def test_rigid_body_motions_strain_no_contact(kind):
    """A rigid rotation (u = w x x, R theta = R w) and a rigid translation cost no energy; a lone spin does."""
    atoms = lattice.cell(kind, R=1.0)
    net = contacts.network(atoms)
    x = lattice.exact_positions(atoms, R=1)
    for w in (sympy.Matrix([1, 0, 0]), sympy.Matrix([0, 2, -1])):
        motion = {}
        for s in range(len(atoms)):
            u = w.cross(x[s, :].T)
            for k in range(3):
                motion[6 * s + k] = u[k]
                motion[6 * s + 3 + k] = w[k]  # R theta with R = 1
        assert solve.is_zero_energy(net, motion)
    assert solve.is_zero_energy(net, {6 * s: 1 for s in range(len(atoms))})
    assert not solve.is_zero_energy(net, {3: 1, 4: 1})  # sphere 0 turning alone about a non-normal axis
    # and the numpy contact law gives the same: zero energy for a rigid rotation of a touching pair
    n = np.array([1.0, 0.0, 0.0])
    w = np.array([0.3, -0.2, 0.5])
    xi_, xj = np.zeros(3), 2 * n
    q = np.concatenate([np.cross(w, xi_), w, np.cross(w, xj), w])
    assert np.isclose(q @ stiffness.contact_block(n, 1.0, 0.5) @ q, 0)


def test_sc_shear_rotations_and_force_in_absolute_terms():
    from derivations.claims.ch04_sc_shear import sc_shear
    from derivations.symbols import Delta

    sol = sc_shear()
    assert {sol.rotation(s)[2] for s in range(8)} == {-Delta / 4}
    top = [s for s, p in enumerate(lattice.grid_coordinates(sol.network.packing).tolist()) if p[1] == 2]
    assert sympy.factor(sum(sol.reactions[6 * s] for s in top)) == 2 * Delta * K_t


@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_the_solve_in_alpha_is_the_uncondensed_rational_solve(rotation):
    """solve_exact condenses the rotations, solves over QQ[alpha] (alpha = K_t / K_n) one column per term of the
    prescribed values, and puts K_n, K_t and the terms back: at rational K_n, K_t and values its q and reactions are
    the exact solution of the whole free system K_ff q_f = -K_fP q_P (two walls moved, a product term d2 R)."""
    from sympy.polys.matrices import DomainMatrix

    d2 = sympy.Symbol("d2")
    crystal = lattice.cell("fcc")
    net = contacts.network(crystal, element="material")
    walls = boundary.walls(crystal, [-delta11, d2 * R / 3, 0], rotation=rotation)
    sol = solve.solve_exact(net, walls)
    A, B = (M.to_Matrix() for M in stiffness.assemble_exact(net))
    _, s = net.grid()
    P, F = sorted(walls.prescribed), walls.free
    scale = [s if d % 6 >= 3 else 1 for d in range(6 * net.n_spheres)]  # R theta = s phi; force on R theta = on phi / s
    for point in ({K_n: 3, K_t: 2, delta11: 1, d2: 5, R: 7},
                  {K_n: sympy.Rational(1, 2), K_t: sympy.Rational(1, 9), delta11: sympy.Rational(2, 3), d2: -1, R: 2}):
        K = A * point[K_n] + B * point[K_t]
        q = sympy.zeros(6 * net.n_spheres, 1)
        for d in P:
            q[d] = sympy.sympify(walls.prescribed[d]).subs(point) / scale[d]
        K_FF, load = (DomainMatrix.from_Matrix(M) for M in (K.extract(F, F), -K.extract(F, P) * q.extract(P, [0])))
        for d, v in zip(F, K_FF.lu_solve(load).to_Matrix()):
            q[d] = v
        f = K * q
        assert all(sympy.expand(sol.q[d].subs(point) - q[d] * scale[d]) == 0 for d in F)
        assert all(sympy.expand(sol.reactions[d].subs(point) - f[d] / scale[d]) == 0 for d in P)
