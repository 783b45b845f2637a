"""Bad input to the mechanics stages is refused at the public boundary, with the bad value named (issue 13).

Each test passes one bad value and checks the message names it and what is
allowed; a valid edge value beside it is still accepted. Files and command
lines: ``test_bad_input_files.py``; formulas' domains: ``test_bad_input_formulas.py``;
the ledger: ``test_ledger.py``.
"""
import math

import numpy as np
import pytest
from ase import Atoms

from derivations import boundary, cells, contacts, lattice, loading, precompression, response, spheres, stiffness
from derivations.solve import exact, sparse
from derivations.symbols import delta11

nan, inf = math.nan, math.inf


# ---------------------------------------------------------------- lattices and sphere sets
@pytest.mark.parametrize("kind, n, R, message", [
    ("hcp", 2, 1.0, "unknown lattice kind 'hcp'"),
    ("fcc", 0, 1.0, "n = 0 must be an integer with n >= 1"),
    ("fcc", 2.5, 1.0, "n = 2.5"),
    ("fcc", True, 1.0, "n = True"),
    ("fcc", 2, nan, "R = nan must be a finite number"),
    ("fcc", 2, -1.0, "R = -1.0"),
    ("fcc", 10**6, 1.0, "more than the limit MAX_SPHERES = 1,000,000 .* the largest fcc array allowed has n = 62"),
])
def test_lattice_arguments(kind, n, R, message):
    with pytest.raises(ValueError, match=message):
        lattice.array(kind, n, R=R)


def test_the_size_limit_is_the_largest_array_that_fits():
    assert lattice.sphere_count("fcc", 62) <= lattice.MAX_SPHERES < lattice.sphere_count("fcc", 63)


def _moved(crystal, sphere, delta):
    x = np.array(crystal.positions)
    x[sphere] += delta
    return crystal.moved(x)


@pytest.mark.parametrize("make, message", [
    (lambda: spheres.packing(np.zeros((0, 3)), 1.0, periodic=False), "the packing holds no spheres"),
    (lambda: _moved(lattice.cell("sc"), 3, [nan, 0, 0]), "sphere 3 has a centre that is not finite"),
    (lambda: _moved(lattice.cell("sc"), 0, [0.5, 0, 0]), "spheres 0 and 4 overlap: centre distance 1.5 < 2R = 2"),
    (lambda: spheres.packing([[0, 0, 0], [2, 0, 0]], [1.0, -1.0], periodic=False), "sphere 1 has radius -1.0"),
    (lambda: contacts.network(Atoms("X2", positions=[[0, 0, 0], [2, 0, 0]])), "expected a spheres.Packing"),
    (lambda: contacts.network("not atoms"), "expected a spheres.Packing"),
])
def test_sphere_sets(make, message):
    with pytest.raises(ValueError, match=message):
        contacts.network(make())


def test_a_packing_with_a_bad_contact_tolerance_is_named():
    for tol in (0.0, 0.5, nan, True):
        with pytest.raises(ValueError, match=f"contact tolerance tol = {tol!r} must satisfy 0 < tol < 0.5"):
            spheres.packing([[0, 0, 0], [2, 0, 0]], 1.0, periodic=False, tol=tol)


# ---------------------------------------------------------------- the contact law
@pytest.mark.parametrize("n, K_n, K_t, message", [
    ([0.0, 0.0, 0.0], 1.0, 1.0, "a contact normal has length 0"),
    ([0.0, 0.0, 2.0], 1.0, 1.0, "length 2"),
    ([0.0, 0.0, nan], 1.0, 1.0, "the contact normal n must be finite"),
    ([0.0, 0.0, 1.0], -1.0, 1.0, "K_n = -1.0 is out of range"),
    ([0.0, 0.0, 1.0], 1.0, nan, "K_t = nan"),
])
def test_contact_law_arguments(n, K_n, K_t, message):
    with pytest.raises(ValueError, match=message):
        stiffness.contact_matrix(n, K_n, K_t)


def test_assembly_options():
    net = contacts.network(lattice.cell("sc"))
    with pytest.raises(ValueError, match="lever must be an array of numbers"):
        stiffness.assemble(net, lever="x")
    with pytest.raises(ValueError, match="lever = 0.0"):
        stiffness.assemble(net, lever=0.0)
    with pytest.raises(ValueError, match="expected a contacts.ContactNetwork"):
        stiffness.assemble(lattice.cell("sc"))
    assert stiffness.assemble(net, lever=0.5).A.shape == (48, 48)


# ---------------------------------------------------------------- boundaries
def test_walls_refuse_non_finite_displacements_and_periodic_cells():
    atoms = lattice.cell("sc")
    with pytest.raises(ValueError, match=r"displacement\[0\] = nan must be a finite number"):
        boundary.walls(atoms, [nan, 0, 0])
    with pytest.raises(ValueError, match="give one wall displacement per axis"):
        boundary.walls(atoms, [1.0, 0.0])
    with pytest.raises(ValueError, match="walls need a packing between walls, but this packing is periodic"):
        boundary.walls(lattice.unit_cell("fcc"), [-1.0, 0, 0])
    assert boundary.walls(atoms, [-delta11, 0, 0]).prescribed[6 * 4] == -delta11  # symbols stay allowed


def test_affine_and_periodic_boundaries():
    with pytest.raises(ValueError, match=r"gradient\[1, 1\] = inf"):
        boundary.affine(lattice.cell("sc"), [[0, 1, 0], [0, inf, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match="strain must be finite: entry \\(0, 0\\) is nan"):
        boundary.periodic(lattice.unit_cell("fcc"), np.full((3, 3), nan))
    with pytest.raises(ValueError, match="an affine boundary moves the boundary spheres of a cell"):
        boundary.affine(lattice.unit_cell("fcc"), np.zeros((3, 3)))


def test_shear_plane_and_gamma():
    with pytest.raises(ValueError, match="a shear needs two different axes"):
        cells.shear("sc", plane=(0, 0))
    with pytest.raises(ValueError, match="gamma = nan"):
        cells.shear("sc", gamma=nan)


# ---------------------------------------------------------------- solvers
def test_problem_refuses_non_finite_loads_and_prescriptions():
    atoms = lattice.array("fcc", 2)
    asm = stiffness.assemble(contacts.network(atoms))
    walls = boundary.walls(atoms, [-1.0, 0, 0])
    with pytest.raises(ValueError, match=r"forces\[7\] \(sphere 1\) = nan"):
        sparse.Problem(asm, walls, forces=np.where(np.arange(6 * len(atoms)) == 7, nan, 0.0))
    walls.prescribed[6 * 30] = nan  # a Boundary edited by hand
    with pytest.raises(ValueError, match=r"prescribes nan on dof 180 \(sphere 30\)"):
        sparse.Problem(asm, walls)
    with pytest.raises(ValueError, match="expected a stiffness.Assembly"):
        sparse.Problem(contacts.network(atoms), walls)
    with pytest.raises(ValueError, match="alphas is empty"):
        sparse.uniaxial_problem(atoms).sweep([])


def test_a_load_on_a_floating_sphere_names_that_sphere():
    """Three spheres float; a moment on each is refused naming it (not another mode of the same space)."""
    atoms = lattice.array("fcc", 2)
    net = contacts.network(atoms)
    floating = (21, 31, 41)
    gaps = [(int(i), int(j)) for i, j in zip(net.contacts.i, net.contacts.j) if i in floating or j in floating]
    asm = stiffness.assemble(contacts.network(atoms, gaps=gaps))
    walls = boundary.walls(atoms, [-1.0, 0, 0])
    assert sparse.Problem(asm, walls).regime(0.5).mechanisms.count == 18
    for s in floating:
        f = np.zeros(6 * len(atoms))
        f[6 * s + 4] = 1.0
        with pytest.raises(ValueError, match=rf"excites a zero-energy mode: sphere {s} \(rotation\) moves freely"):
            sparse.Problem(asm, walls, forces=f).solve(0.5)


def test_the_exact_solver_refuses_a_free_rigid_translation_at_once():
    crystal = lattice.cell("fcc")
    b = boundary.walls(crystal, [-delta11, 0, 0])
    for d in [d for d in b.prescribed if d % 6 in (1, 2)]:  # no walls normal to y and z
        del b.prescribed[d]
    b.wall_mask[:, 1:] = False
    with pytest.raises(ValueError, match="holds no sphere along y, so the whole set is free to translate along y"):
        exact.solve_exact(contacts.network(crystal), b)


def test_an_unstable_prestressed_array_is_an_error_not_a_number():
    """Overlap 1.0 (half a diameter): the tangent stiffness has a negative eigenvalue on the free dofs."""
    assert precompression.tangent_eigenvalues("bcc", 1.0, 1.0).min() < -0.1
    with pytest.raises(ValueError, match="not positive semidefinite, so the equilibrium is unstable"):
        precompression.poisson_ratio("bcc", 1.0, 1.0)
    with pytest.raises(ValueError, match="unstable"):
        precompression.poisson_ratio("bcc", 0.5, 1.0, n=3)  # beyond the dense probe: PARDISO's Cholesky fails


# ---------------------------------------------------------------- responses
@pytest.mark.parametrize("forces, axis, message", [
    ((0.0, 0.0, 0.0), 0, "sum to zero: nu = lateral / \\(axial \\+ lateral\\) is undefined"),
    ((nan, -1.0, -1.0), 0, "F11 = nan must be a finite number"),
    ((-1.0, -1.0, -1.0), 5, "axis = 5: the strain axis is 0, 1 or 2"),
    ((-1.0, -1.0), 0, "give a solution or the three wall forces"),
])
def test_poisson_ratio_of_forces(forces, axis, message):
    with pytest.raises(ValueError, match=message):
        response.poisson_ratio(forces, axis=axis)


def test_eq4star_domains():
    with pytest.raises(ValueError, match="alpha = nan must be finite"):
        response.nu_eq4star(nan, 1.0, "fcc")
    with pytest.raises(ValueError, match="alpha = -1.0: alpha = K_t/K_n must be >= 0"):
        response.nu_eq4star(-1.0, 1.0, "fcc")
    with pytest.raises(ValueError, match="needs alpha > 0"):
        response.zeta_eq4star(0.2, 0.0, "fcc")
    assert float(response.nu_eq4star(0.0, 1.0, "fcc")) == pytest.approx(1 / 3)


@pytest.mark.parametrize("nu, alpha, message", [
    ([0.1], [0.0], "at least one alpha > 0"),
    ([], [], "non-zero length"),
    ([0.1, nan], [0.5, 1.0], "NaN or infinity in nu"),
    ([0.1, 0.2], [0.5], "the same, non-zero length"),
])
def test_fit_zeta_data(nu, alpha, message):
    with pytest.raises(ValueError, match=message):
        response.fit_zeta(nu, alpha, "bcc")


def test_lateral_ratios_axis_and_zero_forces():
    with pytest.raises(ValueError, match="strain axis = 4"):
        loading.lateral_ratios((-1.0, -1.0, -1.0), axis=4)
    with pytest.raises(ValueError, match="sum to zero"):
        loading.lateral_ratios((0.0, 0.0, 0.0), axis=0)


def test_sweeps_and_indices():
    from derivations.solve import krylov

    problem = sparse.uniaxial_problem(lattice.array("fcc", 2))
    with pytest.raises(ValueError, match="needs at least one problem"):
        krylov.krylov_sweep([], [0.5])
    with pytest.raises(ValueError, match="tol = nan"):
        krylov.krylov_sweep([problem], [0.5], tol=nan)
    with pytest.raises(ValueError, match="needs at least one problem"):
        loading.solve_all([], alphas=[1.0])
    solution = cells.uniaxial("sc")
    with pytest.raises(ValueError, match="contact c = 999 is out of range"):
        cells.face_force_contribution(solution, 999, 0)
    with pytest.raises(ValueError, match="motion names dofs \\[999\\]"):
        exact.is_zero_energy(solution.network, {999: 1})
    with pytest.raises(ValueError, match="tol = -1"):
        response.rotating_spheres(solution, tol=-1)


@pytest.mark.parametrize("sphere, dof", [(9, 0), (9, 3), (0, 3), (4, 3)])
def test_the_mode_named_is_one_the_load_works_on(sphere, dof):
    """Many modes (the BCC 2^3 array's): the mode named moves the loaded sphere, the one the load does work on."""
    atoms = lattice.array("bcc", 2)
    f = np.zeros(6 * len(atoms))
    f[6 * sphere + dof] = 1.0
    problem = sparse.uniaxial_problem(atoms, forces=f)
    with pytest.raises(ValueError, match="excites a zero-energy mode") as refused:
        problem.solve(1.0)
    mech = problem.regime(1.0).mechanisms
    named = [k for k in range(mech.count) if mech.describe(k, contacts=problem.assembly.contacts) in str(refused.value)]
    assert named and all(sphere in mech.spheres(k) for k in named), str(refused.value)


# ---------------------------------------------------------------- found by the adversarial review
def test_review_findings_in_the_stages_are_refused_with_their_names():
    import sympy

    from derivations import fitting, moduli, solve, tensors, validate

    problem = sparse.uniaxial_problem(lattice.cell("sc"))
    cases = [
        (lambda: lattice.face_masks(spheres.packing([[1, 1, 1]], 1.0, periodic=False)), "one of the paper's crystals"),
        (lambda: lattice.lattice_points("bcc", 10**5), "more than the limit MAX_SPHERES"),
        (lambda: lattice.cell("sc", R=sympy.Symbol("R", positive=True)), "need a number for the radius"),
        (lambda: sparse.octant_problem(lattice.cell("sc")), "no sphere lies on the mid-plane normal to x"),
        (lambda: boundary.walls(lattice.cell("sc"), [-1, 0, 0], rotation=[0.5]), "must be a whole number"),
        (lambda: stiffness.cross_matrix([1.0, 2.0]), "a vector \\(or vectors\\) of 3 components"),
        (lambda: stiffness.contact_block([1.0, 0, 0], 1, 1, weight=nan), "weight = nan must be finite"),
        (lambda: stiffness.relative_displacement_operator([1.0, 0, 0], lever=nan), "lever = nan must be finite"),
        (lambda: contacts.network(lattice.cell("sc"), gaps="ab"), "a sphere of a gap = 'a'"),
        (lambda: cells.tetrahedron(cells.uniaxial("bcc")), "the lone FCC cell"),
        (lambda: problem.sweep(0.5), "alphas = 0.5: give a sequence of alphas"),
        (lambda: solve.krylov_sweep(["x"], [0.5]), "expected solve.Problem objects"),
        (lambda: solve.find_mechanisms(np.eye(2), free=np.arange(2)), "a square scipy.sparse matrix"),
        (lambda: response.wall_sum([1.0, 2.0], problem.boundary), "one value per dof"),
        (lambda: response.wall_forces("x"), "expected a solution"),
        (lambda: exact.is_zero_energy(cells.uniaxial("sc").network, {0: nan}), "must be finite"),
        (lambda: stiffness.geometric_blocks(np.array([[2.0, 0, 0]]), 0.5), "length 2"),
        (lambda: precompression.prestressed_stiffness(lattice.cell("bcc"), 0.01, K_n=-1), "K_n = -1"),
        (lambda: precompression.check_overlap(0.1, R=-1), "sphere radius R = -1"),
        (lambda: tensors.sphere_moment(10**6, 0, 0), "a = 1000000 is out of range"),
        (lambda: moduli.in_alpha(nan), "must be a finite sympy expression"),
        (lambda: validate.real(10**400, "x"), "401 digits\\) is too large"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError, match=message):
            call()
    assert cells.cubic_moduli("sc", axis="y")["C1"] == cells.cubic_moduli("sc")["C1"]  # 'x'/'y'/'z' accepted again
    assert len(lattice.cell("fcc", R=sympy.Rational(1, 2))) == 14  # a sympy number radius builds spheres
    line = fitting.line_fit([1e200, 2e200], [1.0, 3.0])  # data of any magnitude: the same line, rescaled
    assert line.slope == pytest.approx(2e-200) and line.r2 == pytest.approx(1.0)


def test_rows_and_sweeps_of_the_wrong_shape_are_named():
    from derivations import validate

    for call, message in [(lambda: loading.sweep_wall_forces("x"), "expected solve_all's rows"),
                          (lambda: loading.measured_ratios({}), "expected a stored measurement"),
                          (lambda: loading.stressed({}), "expected a stored measurement"),
                          (lambda: loading.lateral_poisson_ratios([[None]]), "forces has shape \\(1, 1\\)"),
                          (lambda: validate.write_atomically("unused", 123), "data: str, bytes or a function"),
                          (lambda: validate.finite_array(["1"], "q"), "q must be an array of numbers; got text")]:
        with pytest.raises(ValueError, match=message):
            call()
