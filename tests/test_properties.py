"""Property-based tests (hypothesis) of the public functions on random valid and invalid inputs (issue 13).

- finite in, finite out or a clear ValueError (never a NaN, never another exception);
- the assembled stiffness is symmetric and positive semidefinite, whatever contacts are removed;
- nu does not depend on how the lateral axes are named: swapping y and z swaps the two lateral ratios;
- a specimen and its mirror image give the same wall forces.

The networks are lattice arrays with a random set of contacts removed, so
they have no symmetry of their own for the properties to lean on.
Examples are few and small (the whole module runs in seconds); the seed is fixed.
"""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from derivations import boundary, contacts, lattice, response, stiffness, validate
from derivations.solve import sparse

SETTINGS = settings(max_examples=15, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

floats = st.floats(allow_nan=True, allow_infinity=True, width=64)
kinds = st.sampled_from(lattice.KINDS)
alphas = st.floats(min_value=0.0, max_value=2.0)


@st.composite
def networks(draw, *, n_max=2):
    """(atoms, gaps): a lattice array (n <= n_max) and a random tenth or less of its contacts removed."""
    kind = draw(kinds)
    n = draw(st.integers(1, n_max))
    atoms = lattice.array(kind, n)
    found = contacts.find_contacts(atoms)
    chosen = draw(st.sets(st.integers(0, len(found) - 1), max_size=max(1, len(found) // 10)))
    gaps = sorted((int(found.i[c]), int(found.j[c])) for c in chosen)
    return atoms, gaps


def _forces(atoms, gaps, alpha, *, axis=0):
    """Wall forces of uniaxial strain along ``axis``, or the ValueError's text (a mode excited, a mechanism)."""
    try:
        problem = sparse.uniaxial_problem(atoms, axis=axis, gaps=gaps)
        return np.array(problem.solve(alpha).wall_forces())
    except ValueError as error:
        return str(error).split(":")[0]


@SETTINGS
@given(n=st.lists(floats, min_size=3, max_size=3), K_n=floats, K_t=floats)
def test_contact_law_is_finite_and_symmetric_or_refused(n, K_n, K_t):
    try:
        D = stiffness.contact_matrix(n, K_n, K_t)
    except ValueError as error:
        assert any(word in str(error) for word in ("K_n", "K_t", "normal")), error
        return
    assert np.all(np.isfinite(D)) and np.allclose(D, D.T)
    assert np.linalg.eigvalsh(D).min() >= -1e-12 * max(1.0, abs(K_n), abs(K_t))


@SETTINGS
@given(value=st.one_of(floats, st.integers(-10, 10), st.booleans(), st.none(), st.text(max_size=3)),
       low=st.one_of(st.none(), st.floats(-5, 5)), high=st.one_of(st.none(), st.floats(-5, 5)))
def test_validate_real_accepts_exactly_the_finite_numbers_in_range(value, low, high):
    inside = (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
              and (low is None or value >= low) and (high is None or value <= high))
    try:
        out = validate.real(value, "x", low=low, high=high)
    except ValueError as error:
        assert not inside and str(error).startswith("x = ")
        return
    assert inside and out == value


@SETTINGS
@given(forces=st.lists(floats, min_size=3, max_size=3), axis=st.integers(0, 2))
def test_poisson_ratio_of_forces_is_finite_or_refused(forces, axis):
    try:
        nu = response.poisson_ratio(tuple(forces), axis=axis)
    except ValueError:
        return
    assert math.isfinite(nu)


@SETTINGS
@given(spheres=networks(), lever=st.floats(0.5, 1.5))
def test_stiffness_is_symmetric_and_positive_semidefinite(spheres, lever):
    atoms, gaps = spheres
    asm = stiffness.assemble(contacts.network(atoms, gaps=gaps), lever=lever)
    for M in (asm.A, asm.B):
        assert abs(M - M.T).max() <= 1e-14 * abs(M).max()
    K = asm.stiffness(0.7).toarray()
    assert np.linalg.eigvalsh(K).min() >= -1e-10 * np.abs(K).max()


@SETTINGS
@given(spheres=networks(), alpha=alphas)
def test_wall_forces_are_finite_or_the_error_is_clear(spheres, alpha):
    atoms, gaps = spheres
    F = _forces(atoms, gaps, alpha)
    if isinstance(F, str):
        assert F in ("the load excites a zero-energy mode", "the contact list is empty"), F
    else:
        assert np.all(np.isfinite(F))


def _swap_yz(crystal):
    return crystal.moved(crystal.positions[:, [0, 2, 1]])


def _mirror_x(crystal):
    x = np.array(crystal.positions)
    x[:, 0] = x[:, 0].max() - x[:, 0]
    return crystal.moved(x)


@SETTINGS
@given(spheres=networks(), alpha=alphas)
def test_swapping_the_lateral_axes_swaps_the_lateral_ratios(spheres, alpha):
    atoms, gaps = spheres
    F, G = _forces(atoms, gaps, alpha), _forces(_swap_yz(atoms), gaps, alpha)
    if isinstance(F, str) or isinstance(G, str):
        assert isinstance(F, str) and F == G  # the same refusal for both
        return
    np.testing.assert_allclose(G, F[[0, 2, 1]], rtol=1e-9, atol=1e-12 * np.abs(F).max())
    total = F[0] + F[1]
    if abs(total) > 1e-9 * np.abs(F).max():
        nu_y = response.poisson_ratio(tuple(F), axis=0)  # F22 / (F11 + F22)
        nu_z_swapped = G[2] / (G[0] + G[2])
        assert nu_z_swapped == pytest.approx(nu_y, rel=1e-9, abs=1e-12)


@SETTINGS
@given(spheres=networks(), alpha=alphas)
def test_a_specimen_and_its_mirror_image_give_the_same_forces(spheres, alpha):
    atoms, gaps = spheres
    F, G = _forces(atoms, gaps, alpha), _forces(_mirror_x(atoms), gaps, alpha)
    if isinstance(F, str) or isinstance(G, str):
        assert isinstance(F, str) and F == G
        return
    np.testing.assert_allclose(G, F, rtol=1e-9, atol=1e-12 * np.abs(F).max())


@SETTINGS
@given(displacement=st.lists(floats, min_size=3, max_size=3))
def test_walls_take_finite_displacements_only(displacement):
    atoms = lattice.cell("sc")
    if all(math.isfinite(d) for d in displacement):
        assert boundary.walls(atoms, displacement).n_spheres == 8
    else:
        with pytest.raises(ValueError, match="must be a finite number"):
            boundary.walls(atoms, displacement)


def _asymmetric_network():
    """An FCC 2^3 array with a fixed tenth of its contacts removed, none of them a mechanism's: no symmetry left."""
    atoms = lattice.array("fcc", 2)
    found = contacts.find_contacts(atoms)
    gaps = [(int(found.i[c]), int(found.j[c])) for c in range(0, len(found), 10)]
    return atoms, gaps


def test_the_lateral_axes_property_can_fail(monkeypatch):
    """Break the physics once: a contact law stiffer along the global y axis (not frame-indifferent) must make
    the swapped specimen's forces differ, so the property above would catch it."""
    atoms, gaps = _asymmetric_network()
    F, G = _forces(atoms, gaps, 0.5), _forces(_swap_yz(atoms), gaps, 0.5)
    np.testing.assert_allclose(G, F[[0, 2, 1]], rtol=1e-9)
    original = stiffness.contact_matrix
    monkeypatch.setattr(stiffness.blocks, "contact_matrix",
                        lambda n, K_n, K_t: original(n, K_n, K_t) + 0.5 * np.asarray(K_n) * np.diag([0.0, 1.0, 0.0]))
    F, G = _forces(atoms, gaps, 0.5), _forces(_swap_yz(atoms), gaps, 0.5)
    assert not np.allclose(G, F[[0, 2, 1]], rtol=1e-6)


def test_the_mirror_property_can_fail():
    """Break a wall condition once: the moving wall holds its spheres tangentially (a rough wall), the fixed one
    does not; the mirror image then differs, so the mirror property above would catch an asymmetric boundary."""
    atoms, gaps = _asymmetric_network()

    def rough_high_wall(spheres):
        asm = stiffness.assemble(contacts.network(spheres, gaps=gaps))
        walls = boundary.walls(spheres, [-1.0, 0.0, 0.0])
        for s in np.where(spheres.walls.masks[:, 0, 1])[0]:
            walls.prescribed.update({6 * int(s) + 1: 0.0, 6 * int(s) + 2: 0.0})
        return np.array(sparse.Problem(asm, walls).solve(0.5).wall_forces())

    np.testing.assert_allclose(_forces(_mirror_x(atoms), gaps, 0.5), _forces(atoms, gaps, 0.5), rtol=1e-9)
    assert not np.allclose(rough_high_wall(_mirror_x(atoms)), rough_high_wall(atoms), rtol=1e-6)


# ---------------------------------------------------------------- formulas and files
@SETTINGS
@given(kind=kinds, scheme=st.sampled_from(["voigt", "reuss", "self-consistent"]),
       alpha_star=st.one_of(floats, st.floats(0.0, 50.0)))
def test_homogenized_nu_is_a_poisson_ratio_or_refused(kind, scheme, alpha_star):
    from derivations import homogenize

    try:
        nu = homogenize.poisson_ratio(kind, scheme, alpha_star)
    except ValueError as error:
        assert not (math.isfinite(alpha_star) and alpha_star >= 0) or "alpha" in str(error), error
        return
    assert math.isfinite(alpha_star) and alpha_star >= 0
    assert -1 < nu <= 0.5


@SETTINGS
@given(nu_s=floats)
def test_hertz_mindlin_alpha_is_in_its_range_or_refused(nu_s):
    from derivations import literature

    if -1 <= nu_s <= 0.5:
        alpha = float(literature.hertz_mindlin_alpha(nu_s=nu_s))
        assert 2 / 3 - 1e-12 <= alpha <= 4 / 3 + 1e-12  # 2(1 - nu)/(2 - nu) falls from 4/3 (nu = -1) to 2/3 (nu = 1/2)
    else:
        with pytest.raises(ValueError, match="nu_s"):
            literature.hertz_mindlin_alpha(nu_s=nu_s)


@SETTINGS
@given(points=st.lists(st.tuples(floats, floats), max_size=6))
def test_a_line_fit_is_finite_or_refused(points):
    from derivations import fitting

    x, y = [p[0] for p in points], [p[1] for p in points]
    try:
        line = fitting.line_fit(x, y)
    except ValueError:
        return
    assert all(math.isfinite(v) for v in line) and line.r2 <= 1 + 1e-12


@SETTINGS
@given(cut=st.floats(0.0, 0.999), flip=st.integers(0, 10**6))
def test_a_damaged_specimen_file_is_refused_naming_the_file(tmp_path_factory, cut, flip):
    """A stored specimen truncated anywhere, or with one byte changed, reads back as it was or is refused naming it."""
    from derivations import packing

    source = packing.configurations.SPECIMEN_DIR / "box-3430-s1.npz"
    data = bytearray(source.read_bytes())
    damaged = tmp_path_factory.mktemp("damaged") / "box-3430-s1.npz"
    if flip % 2:
        data[flip % len(data)] ^= 0xFF
    else:
        data = data[: int(cut * len(data))]
    damaged.write_bytes(bytes(data))
    try:
        config = packing.storage.read_configuration(damaged)
    except validate.InvalidFile as error:
        assert error.path == damaged
        return
    original = packing.storage.read_configuration(source)
    assert config.n == original.n and np.array_equal(config.positions, original.positions)
