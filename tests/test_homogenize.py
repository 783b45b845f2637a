"""Section 3: the Voigt, Reuss and self-consistent averages of the cubic packings, Eqs. (9)-(16)."""
import math

import numpy as np
import pytest
import sympy

from derivations import homogenize as h
from derivations import selfconsistent_numeric as sn
from derivations import lattice, tensors
from derivations.symbols import K_n, K_t, R, alpha_star, nu, xi

c1, c2, c3 = sympy.symbols("c1 c2 c3", positive=True)
KINDS = ("fcc", "bcc", "sc")
ALPHAS = (0.0, 0.05, 0.3, 0.7, 1.0, 1.4, 2.5)


def numeric_moduli(kind, a):
    """C1, C2, C3 of the packing at K_n = R = 1 and alpha* = a, floats."""
    C = h.cubic_moduli_alpha_star(kind)
    return [float(C[c].subs({K_n: 1, R: 1, alpha_star: a})) for c in ("C1", "C2", "C3")]


# ----------------------------------------------------------------------------- tensors


@pytest.mark.parametrize("powers", [(2, 0, 0), (4, 0, 0), (2, 2, 0), (2, 2, 2), (0, 0, 6), (1, 1, 0), (4, 2, 0)])
def test_sphere_moments_equal_the_integral_over_the_sphere(powers):
    theta, phi = sympy.symbols("theta phi")
    n = (sympy.sin(theta) * sympy.cos(phi), sympy.sin(theta) * sympy.sin(phi), sympy.cos(theta))
    integrand = sympy.Mul(*(x**p for x, p in zip(n, powers))) * sympy.sin(theta)
    exact = sympy.integrate(integrand, (theta, 0, sympy.pi), (phi, 0, 2 * sympy.pi)) / (4 * sympy.pi)
    assert sympy.simplify(tensors.sphere_moment(*powers) - exact) == 0


def test_polarization_tensor_gives_eshelbys_sphere_tensor():
    k0, G0 = sympy.symbols("k0 G0", positive=True)
    S = tensors.polarization_tensor(k0, G0) * tensors.isotropic_stiffness(k0, G0)
    nu0 = (3 * k0 - 2 * G0) / (2 * (3 * k0 + G0))
    assert sympy.simplify(S[0, 0] - (7 - 5 * nu0) / (15 * (1 - nu0))) == 0
    assert sympy.simplify(S[0, 1] - (5 * nu0 - 1) / (15 * (1 - nu0))) == 0
    assert sympy.simplify(S[5, 5] - 2 * (4 - 5 * nu0) / (15 * (1 - nu0))) == 0  # Mandel: 2 S_1212


def test_a_non_cubic_matrix_has_no_cubic_eigenvalues():
    M = tensors.cubic_stiffness(3, 1, 1)
    M[0, 0] = 5
    with pytest.raises(ValueError, match="not a combination of the cubic projectors"):
        tensors.cubic_eigenvalues(M)


# ----------------------------------------------------------------------------- the three averages


def test_voigt_and_reuss_reduce_to_the_cubic_textbook_forms():
    k_V, G_V = h.voigt_moduli(c1, c2, c3)
    k_R, G_R = h.reuss_moduli(c1, c2, c3)
    assert sympy.simplify(k_V - (c1 + 2 * c2) / 3) == 0 and sympy.simplify(k_R - (c1 + 2 * c2) / 3) == 0
    assert sympy.simplify(G_V - (c1 - c2 + 3 * c3) / 5) == 0
    assert sympy.simplify(G_R - 5 * (c1 - c2) * c3 / (4 * c3 + 3 * (c1 - c2))) == 0


def test_self_consistent_condition_is_hersheys_cubic():
    assert h.self_consistent_bulk_modulus(c1, c2, c3) == (c1 + 2 * c2) / 3
    G = h.G_0
    hershey = 8 * G**3 + (5 * c1 + 4 * c2) * G**2 - c3 * (7 * c1 - 4 * c2) * G - c3 * (c1 - c2) * (c1 + 2 * c2)
    assert sympy.expand(h.self_consistent_shear_polynomial(c1, c2, c3) - hershey) == 0


def test_an_isotropic_grain_is_its_own_average():
    lam, G = sympy.Rational(2), sympy.Rational(3)
    for average in (h.voigt_moduli, h.reuss_moduli):
        assert average(lam + 2 * G, lam, G) == (lam + 2 * G / 3, G)
    assert h.isotropic_moduli(sympy.Matrix(6, 6, lambda i, j: _isotropic_voigt(lam, G, i, j)), "self-consistent") == \
        pytest.approx((float(lam + 2 * G / 3), float(G)), rel=1e-12)


def _isotropic_voigt(lam, G, i, j):
    if i < 3 and j < 3:
        return lam + 2 * G if i == j else lam
    return G if i == j else 0


@pytest.mark.parametrize("kind", KINDS)
def test_reuss_below_self_consistent_below_voigt(kind):
    for a in ALPHAS[1:]:
        C = numeric_moduli(kind, a)
        G_V = float(h.voigt_moduli(*C)[1])
        G_R = float(h.reuss_moduli(*C)[1])
        G_SC = h.self_consistent_shear_ratio(kind, a) * (C[0] + 2 * C[1]) / 3
        slack = 1e-12 * G_V  # the three coincide at alpha* = 1 up to round-off
        assert G_R <= G_SC + slack and G_SC <= G_V + slack, (kind, a, G_R, G_SC, G_V)
        if a != 1.0:
            assert G_R < G_V


@pytest.mark.parametrize("kind", KINDS)
def test_bulk_modulus_is_the_same_for_the_three_schemes_and_free_of_xi(kind):
    values = [h.bulk_modulus(kind, s) for s in h.SCHEMES]
    assert all(sympy.simplify(v - values[0]) == 0 for v in values)
    assert not values[0].has(xi)


@pytest.mark.parametrize("kind", KINDS)
def test_alpha_star_enters_as_xi_alpha(kind):
    assert h.effective_alpha(kind) == xi * K_t / K_n


def test_reuss_sc_and_voigt_closed_forms():
    assert sympy.simplify(h.poisson_ratio_expression("sc", "reuss") - (1 - alpha_star) / (2 + 3 * alpha_star)) == 0
    for kind in KINDS:
        assert sympy.simplify(h.poisson_ratio_expression(kind, "voigt") - (1 - alpha_star) / (4 + alpha_star)) == 0


# ----------------------------------------------------------------------------- the self-consistent inverses


@pytest.mark.parametrize("kind", KINDS)
def test_inverse_and_forward_map_are_inverse_to_each_other(kind):
    for a in ALPHAS:
        nu_value = h.self_consistent_nu(kind, a)
        assert h.self_consistent_alpha_star(kind, nu_value) == pytest.approx(a, abs=1e-9)


@pytest.mark.parametrize("kind", ["fcc", "bcc"])
def test_the_other_branch_is_negative_on_the_physical_range(kind):
    other = sympy.lambdify(nu, h.self_consistent_other_branch(kind))
    top = float(h.self_consistent_nu_max(kind))
    for value in np.linspace(-0.99, top - 1e-9, 40):
        assert other(value) < 0


@pytest.mark.parametrize("kind", KINDS)
def test_self_consistent_relations_pass_through_the_isotropic_point_and_decrease(kind):
    assert sympy.simplify(h.self_consistent_inverse(kind).subs(nu, 0)) == 1
    assert h.self_consistent_nu_exact(kind, 1) == 0
    assert h.is_decreasing(kind, "self-consistent")


def test_xi_zero_limits():
    assert h.poisson_ratio_expression("fcc", "voigt").subs(alpha_star, 0) == sympy.Rational(1, 4)
    assert h.poisson_ratio_expression("fcc", "reuss").subs(alpha_star, 0) == sympy.Rational(3, 11)
    assert h.poisson_ratio_expression("bcc", "reuss").subs(alpha_star, 0) == sympy.Rational(1, 2)
    assert h.poisson_ratio_expression("sc", "reuss").subs(alpha_star, 0) == sympy.Rational(1, 2)
    assert h.self_consistent_nu_exact("sc", 0) == sympy.Rational(1, 2)
    assert sympy.simplify(h.self_consistent_nu_exact("bcc", 0) - (61 - 3 * sympy.sqrt(177)) / 56) == 0
    assert 0.26 < float(h.self_consistent_nu_exact("fcc", 0)) < 0.261


@pytest.mark.parametrize("kind", KINDS)
def test_the_fixed_point_iteration_agrees_with_the_cubic(kind):
    for a in (0.1, 0.6, 1.8):
        kappa, G, _ = sn.self_consistent_iteration(*numeric_moduli(kind, a))
        assert G / kappa == pytest.approx(h.self_consistent_shear_ratio(kind, a), abs=1e-10)


def test_rotation_quadrature_averages_a_cubic_tensor_to_its_voigt_moduli():
    rotations, weights = sn.rotation_quadrature()
    assert weights.sum() == pytest.approx(1, abs=1e-14)
    averaged = np.einsum("r,rijkl->ijkl", weights, sn.rotated(sn.cubic_tensor(3.0, 1.0, 0.4), rotations))
    kappa, G = h.voigt_moduli(sympy.Integer(3), sympy.Integer(1), sympy.Rational(2, 5))
    np.testing.assert_allclose(averaged, sn.isotropic_tensor(float(kappa), float(G)), atol=1e-13)


# ----------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("scheme", ["hill", "Voigt", "", None])
def test_unknown_scheme_is_an_error(scheme):
    with pytest.raises(ValueError, match="unknown homogenization scheme"):
        h.poisson_ratio("fcc", scheme, 0.5)


def test_unknown_packing_is_an_error():
    with pytest.raises(ValueError, match="unknown lattice kind 'hcp'"):
        h.poisson_ratio("hcp", "voigt", 0.5)
    with pytest.raises(ValueError, match="unknown lattice kind"):
        h.self_consistent_alpha_star("diamond", 0.1)


@pytest.mark.parametrize("value", [-0.1, -1e-12, math.nan, math.inf, True, "0.5", None, sympy.Symbol("a")])
def test_bad_alpha_star_is_an_error(value):
    with pytest.raises(ValueError, match="alpha\\*"):
        h.poisson_ratio("sc", "self-consistent", value)
    with pytest.raises(ValueError, match="alpha\\*"):
        h.poisson_ratio("bcc", "reuss", value)


@pytest.mark.parametrize("kind, value", [("sc", 0.51), ("sc", 0.7), ("fcc", 0.3), ("bcc", 0.4), ("fcc", -1.0),
                                         ("bcc", -1.5), ("sc", math.nan), ("fcc", "0.1")])
def test_nu_outside_the_inverse_domain_is_an_error(kind, value):
    with pytest.raises(ValueError, match="nu = "):
        h.self_consistent_alpha_star(kind, value)


def test_the_error_names_the_domain():
    with pytest.raises(ValueError, match=r"-1.0 < nu <= 0.376564"):
        h.self_consistent_alpha_star("bcc", 0.45)


def test_non_cubic_stiffness_is_an_error():
    C = sympy.eye(6)
    C[0, 1] = C[1, 0] = 1
    with pytest.raises(ValueError, match="not cubic"):
        h.isotropic_moduli(C, "voigt")


def test_self_consistent_has_no_closed_form_nu():
    with pytest.raises(ValueError, match="self_consistent_inverse"):
        h.poisson_ratio_expression("fcc", "self-consistent")


def test_the_stored_closed_forms_are_the_derivations():
    """granular-moduli evaluates Eqs. (10)-(16) from stored coefficients: they are what the sympy derivation gives
    now (a change of the derivation without a rebuild fails here), and they evaluate to the symbolic forms."""
    import json

    from derivations.homogenize import closed_forms, derive_closed_forms, poisson_ratio_expression
    from derivations.homogenize.selfconsistent import self_consistent_inverse
    from derivations.symbols import alpha_star, nu

    assert derive_closed_forms() == json.loads(closed_forms.CLOSED_FORMS_FILE.read_text())
    for kind in lattice.KINDS:
        for scheme in ("voigt", "reuss"):
            expression = poisson_ratio_expression(kind, scheme)
            for a in (0, sympy.Rational(1, 3), 2):
                assert closed_forms.nu_closed(kind, scheme, float(a)) == pytest.approx(float(expression.subs(alpha_star, a)),
                                                                                       rel=1e-15, abs=1e-16)
        inverse = self_consistent_inverse(kind)
        for v in (sympy.Rational(-9, 10), 0, sympy.Rational(1, 5)):
            assert closed_forms.alpha_star_closed(kind, float(v)) == pytest.approx(float(sympy.N(inverse.subs(nu, v), 30)),
                                                                                   rel=1e-14)


def test_a_damaged_closed_forms_file_is_refused_naming_it(tmp_path):
    import json

    from derivations.homogenize import closed_forms
    from derivations.validate import InvalidFile

    data = json.loads(closed_forms.CLOSED_FORMS_FILE.read_text())
    data["poisson_ratio"]["sc voigt"]["numerator"][0] = "__import__('os')"
    path = tmp_path / "closed_forms.json"
    path.write_text(json.dumps(data))
    with pytest.raises(InvalidFile, match=r"closed_forms.json: sc voigt: \"__import__\('os'\)\" is not a rational"):
        closed_forms.closed_forms(path)
