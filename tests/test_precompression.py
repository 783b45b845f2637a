"""The pre-compressed cell (Section 2.2): its geometric stiffness, the common solver, and the limit of zero overlap."""
import math

import numpy as np
import pytest
import sympy

from derivations import cells, precompression, response, stiffness
from derivations.symbols import K_n, K_t


@pytest.mark.parametrize("kind", ["fcc", "bcc"])
@pytest.mark.parametrize("rotation", ["free", "prohibited"])
def test_zero_overlap_is_the_exact_linear_cell(kind, rotation):
    exact = response.poisson_ratio(response.wall_forces(cells.uniaxial(kind, element="lone", rotation=rotation)))
    for a in (0.25, 1.0, 1.75):
        value = float(exact.subs(K_t, sympy.nsimplify(a) * K_n))
        assert abs(precompression.poisson_ratio(kind, 0.0, a, rotation=rotation) - value) < 1e-12


def test_overlap_to_zero_gives_one_half():
    assert abs(precompression.poisson_ratio("bcc", 0.0, 0.7) - 0.5) < 1e-13
    excess = [precompression.poisson_ratio("bcc", f * 2, 0.7) - 0.5 for f in (1e-3, 1e-4, 1e-5, 1e-6)]
    assert all(a > b > 0 for a, b in zip(excess, excess[1:]))
    assert abs(excess[-1] / 1e-6 - 0.75) < 1e-3


def test_section_2_2_numbers():
    assert round(precompression.poisson_ratio("bcc", 0.02, 0.5), 3) == 0.508
    assert round(precompression.poisson_ratio("bcc", 0.002, 0.5), 4) == 0.5008


def test_geometric_stiffness_is_what_moves_nu(monkeypatch):
    """Without the -(N0/L) term the pre-compressed BCC cell stays at exactly 1/2; with it, nu = 0.5076 at 0.01 D."""
    with_term = precompression.poisson_ratio("bcc", 0.02, 0.5)
    assert round(with_term, 3) == 0.508
    monkeypatch.setattr(stiffness.blocks, "geometric_blocks", lambda normals, ratio: np.zeros((len(normals), 12, 12)))
    without = precompression.poisson_ratio("bcc", 0.02, 0.5)
    assert abs(without - 0.5) < 1e-12
    # the lever arm alone (L/2 instead of R) does not move nu
    assert abs(precompression.poisson_ratio("bcc", 0.02, 0.5, lever="radius") - 0.5) < 1e-12


def test_geometric_blocks_act_on_the_relative_transverse_translation_only():
    n = np.array([[0.0, 0.0, 1.0]])
    G = stiffness.geometric_blocks(n, 0.25)[0]
    assert np.allclose(G, G.T) and np.allclose(G[3:6], 0) and np.allclose(G[:, 9:12], 0)
    shear = np.r_[1.0, 0, 0, 0, 0, 0, -1.0, 0, 0, 0, 0, 0]  # u_i = e_x, u_j = -e_x: transverse to n
    stretch = np.r_[0, 0, 1.0, 0, 0, 0, 0, 0, -1.0, 0, 0, 0]  # along n
    assert shear @ G @ shear == pytest.approx(-4 * 0.25) and stretch @ G @ stretch == 0


def test_tangent_stiffness_has_no_negative_mode():
    eig = precompression.tangent_eigenvalues("bcc", 0.02, 0.5)
    assert eig.min() > -1e-12 and (np.abs(eig) < 1e-12).sum() == 11


@pytest.mark.parametrize("overlap", [-0.1, 2.0, float("nan"), math.inf, True])
def test_bad_overlap(overlap):
    with pytest.raises(ValueError, match="overlap"):
        precompression.poisson_ratio("bcc", overlap, 0.5)


@pytest.mark.parametrize("a", [-1, float("nan")])
def test_bad_alpha(a):
    with pytest.raises(ValueError, match="alpha"):
        precompression.poisson_ratio("bcc", 0.01, a)


def test_bad_stress_lever_and_axis():
    with pytest.raises(ValueError, match="stress"):
        precompression.poisson_ratio("bcc", 0.01, 0.5, stress="pk2")
    with pytest.raises(ValueError, match="lever"):
        precompression.poisson_ratio("bcc", 0.01, 0.5, lever="contact")
    with pytest.raises(ValueError, match="axis"):
        precompression.uniaxial_response("bcc", 0.01, 0.5, axis=5)


def test_prestressed_solve_reports_an_excited_zero_energy_mode():
    """The pre-stressed cell goes through the common solver: its spins are reported, and a load on one is an error."""
    import numpy as np
    from derivations import boundary, lattice, precompression, solve

    atoms = lattice.cell("bcc")
    asm = precompression.prestressed_assembly(atoms, 0.02)
    walls = boundary.walls(atoms, [-1.0, 0.0, 0.0])
    problem = solve.Problem(asm, walls)
    mechanisms = problem.mechanisms(0.5)
    assert mechanisms.count == 11 and len(mechanisms.spins(asm.contacts)) == 8  # 8 corner spins, 3 other (as unstressed)
    corner = int(np.where(np.bincount(np.r_[asm.contacts.i, asm.contacts.j]) == 1)[0][0])
    c = int(np.where((asm.contacts.i == corner) | (asm.contacts.j == corner))[0][0])
    forces = np.zeros(6 * len(atoms))
    forces[6 * corner + 3:6 * corner + 6] = asm.normals[c]  # a moment about the contact normal: it drives the spin
    with pytest.raises(ValueError, match="excites a zero-energy mode: sphere .* spins about its contact normal"):
        solve.Problem(asm, walls, forces=forces).solve(0.5)
