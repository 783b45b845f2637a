"""Bad input to the formulas of Sections 1, 3 and 5 (moduli, tensors, homogenize, the numerical self-consistent
scheme, literature, fitting): each refusal names the argument and its range, and a valid edge value still passes."""
import math
from fractions import Fraction

import numpy as np
import pytest
import sympy

from derivations import fitting, homogenize, measurements, moduli, tensors
from derivations import literature as L
from derivations import selfconsistent_numeric as sn
from derivations.symbols import K_n, K_t

NAN, INF = math.nan, math.inf
half = sympy.Rational(1, 2)


# ----------------------------------------------------------------------------- tensors: the two checks


def test_check_number_passes_symbols_and_exact_numbers_unchanged():
    assert tensors.check_number(K_t, "K_t", low=0) is K_t
    assert tensors.check_number(half, "nu", high=half) is half
    assert tensors.check_number(sympy.sqrt(2), "x", low=0) == sympy.sqrt(2)


@pytest.mark.parametrize("value, match", [(NAN, "x = nan must be a finite number"), (sympy.I, "x = I must be a real"),
                                          (sympy.zoo, "x = zoo must be a real"), ("1", "x = '1' must be a real number"),
                                          (-0.5, r"x = -0.5 is out of range: .* 0 <= x")])
def test_check_number_refuses(value, match):
    with pytest.raises(ValueError, match=match):
        tensors.check_number(value, "x", low=0)


@pytest.mark.parametrize("value, match", [([[1, 2, 3]], r"M has shape \(1, 3\); it must be 2 x 2"),
                                          ([[1, NAN], [0, 1]], r"finite entries: entry \(0, 1\) is nan"),
                                          ([[1, 2], [3, 1]], "must be symmetric"), ("abc", "must be a 2 x 2 matrix")])
def test_check_matrix_refuses(value, match):
    with pytest.raises(ValueError, match=match):
        tensors.check_matrix(value, "M", shape=(2, 2), symmetric=True)


# ----------------------------------------------------------------------------- tensors


def test_to_mandel_needs_a_fourth_order_tensor_with_the_minor_symmetries():
    with pytest.raises(ValueError, match="fourth-order tensor indexed T"):
        tensors.to_mandel(5)
    with pytest.raises(ValueError, match="minor symmetries"):
        tensors.to_mandel([[[[int(i == 0 and j == 1 and k == 0 and l == 0) for l in range(3)] for k in range(3)]
                            for j in range(3)] for i in range(3)])
    assert tensors.to_mandel(tensors.symmetrized(lambda i, j, k, l: int(i == k and j == l))) == sympy.eye(6)


def test_symmetrized_needs_a_function():
    with pytest.raises(ValueError, match="must be a function of the four indices"):
        tensors.symmetrized([[1]])


@pytest.mark.parametrize("call, match", [
    (lambda: tensors.cubic_eigenvalues(sympy.eye(5)), r"M has shape \(5, 5\)"),
    (lambda: tensors.from_cubic_eigenvalues((1, 2)), "three eigenvalues"),
    (lambda: tensors.from_cubic_eigenvalues((1, NAN, 2)), "m_a = nan"),
    (lambda: tensors.double_contraction(sympy.eye(6), sympy.eye(3)), r"B has shape \(3, 3\)"),
    (lambda: tensors.isotropic_part(sympy.eye(6) * sympy.nan), "X must have finite entries"),
    (lambda: tensors.isotropic_stiffness(NAN, 1), "kappa = nan"),
    (lambda: tensors.cubic_stiffness(1, INF, 1), "C2 = inf"),
])
def test_tensor_algebra_refuses_bad_arguments(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("powers, match", [((-1, 0, 0), "a = -1 is out of range"), ((1.5, 0, 0), "a = 1.5 must be a whole"),
                                           ((0, True, 0), "b = True must be a whole number"),
                                           ((0, 0, [2]), "c = \\[2\\] must be a whole number")])
def test_sphere_moments_take_whole_powers(powers, match):
    with pytest.raises(ValueError, match=match):
        tensors.sphere_moment(*powers)
    assert tensors.sphere_moment(0, 0, 0) == 1


def test_sphere_average_needs_a_polynomial_in_three_symbols():
    n = tensors.unit_vector_symbols()
    with pytest.raises(ValueError, match="must be a polynomial in n1, n2, n3"):
        tensors.sphere_average(1 / n[0], n)
    with pytest.raises(ValueError, match="must be three sympy Symbols"):
        tensors.sphere_average(n[0] ** 2, n[:2])


def test_polarization_needs_a_strongly_elliptic_matrix():
    with pytest.raises(ValueError, match="G0 = 0 is out of range: .* 0 < G0"):
        tensors.polarization_tensor(1, 0)
    with pytest.raises(ValueError, match=r"P needs G0 > 0 and 3 kappa0 \+ 4 G0 > 0"):
        tensors.polarization_tensor(-2, 1)
    kappa0, G0 = sympy.symbols("kappa0 G0", positive=True)
    assert tensors.polarization_tensor(-1, 1).shape == (6, 6)  # 3 kappa0 + 4 G0 = 1 > 0: strongly elliptic
    assert tensors.check_number(kappa0, "kappa0") is kappa0


# ----------------------------------------------------------------------------- moduli (Eqs. 1-4, 6)


@pytest.mark.parametrize("k", [True, 1.0, 6, -1, "1"])
def test_voigt_strain_mode_is_a_whole_number_0_to_5(k):
    with pytest.raises(ValueError, match="allowed are 0, 1, 2"):
        moduli.voigt_strain(k)


def test_voigt_strain_magnitude_is_finite():
    with pytest.raises(ValueError, match="magnitude = nan"):
        moduli.voigt_strain(0, magnitude=NAN)


@pytest.mark.parametrize("options, match", [({"K_n": -1}, "K_n = -1 is out of range: .* 0 < K_n"),
                                            ({"K_n": 0}, "K_n = 0 is out of range"),
                                            ({"K_t": -0.1}, r"K_t = -0.1 is out of range: .* 0 <= K_t"),
                                            ({"R": 0}, "R = 0 is out of range: .* 0 < R"),
                                            ({"K_t": NAN}, "K_t = nan")])
def test_the_contact_law_of_the_moduli_is_checked(options, match):
    with pytest.raises(ValueError, match=match):
        moduli.cubic_moduli_affine("sc", **options)
    with pytest.raises(ValueError, match=match):
        moduli.cubic_moduli_from_cell("sc", **options)


def test_frictionless_contacts_are_accepted():
    assert moduli.cubic_moduli_affine("sc", K_t=0)["C3"] == 0


def test_moduli_refuse_unknown_kinds_elements_and_strains():
    with pytest.raises(ValueError, match="unknown lattice kind 'hcp'"):
        moduli.stiffness_tensor_affine("hcp")
    with pytest.raises(ValueError, match="element = 'whole' is not one of 'material', 'lone'"):
        moduli.cell_face_forces("sc", moduli.voigt_strain(0), element="whole")
    with pytest.raises(ValueError, match="eps must be symmetric"):
        moduli.cell_face_forces("sc", [[0, 1, 0], [0, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match=r"C has shape \(5, 5\)"):
        moduli.cubic_constants(sympy.eye(5))


@pytest.mark.parametrize("C1, C2", [(1, 2), (1, -0.5), (-1, 0), (NAN, 0)])
def test_poisson_ratio_uniaxial_needs_a_stable_cubic_solid(C1, C2):
    with pytest.raises(ValueError, match="C1|C2"):
        moduli.poisson_ratio_uniaxial(C1, C2)


def test_poisson_ratio_uniaxial_accepts_the_mechanism_limit_and_symbols():
    assert moduli.poisson_ratio_uniaxial(1, 1) == half  # C1 = C2: BCC at xi = 0
    assert moduli.poisson_ratio_uniaxial(K_n, K_t) == K_t / (K_n + K_t)


def test_in_alpha_does_not_parse_strings():
    with pytest.raises(ValueError, match="a string is not parsed"):
        moduli.in_alpha("K_t/K_n")


# ----------------------------------------------------------------------------- homogenize (Eqs. 9-16)


@pytest.mark.parametrize("grain, match", [((1, 1, 1), "C1 - C2 = 0 must be > 0"), ((1, 0, 0), "C3 = 0 must be > 0"),
                                          ((-1, 0, 1), r"C1 \+ 2 C2 = -1 must be > 0"), ((1, 2, 1), "C1 - C2 = -1"),
                                          ((NAN, 0, 1), "C1 = nan")])
def test_reuss_and_self_consistent_need_a_positive_definite_grain(grain, match):
    with pytest.raises(ValueError, match=match):
        homogenize.check_cubic_grain(*grain)
    with pytest.raises(ValueError, match=match):
        homogenize.reuss_moduli(*grain)
    with pytest.raises(ValueError, match=match):
        homogenize.self_consistent_bulk_modulus(*grain)
    with pytest.raises(ValueError, match=match):
        homogenize.self_consistent_shear_polynomial(*grain)


def test_voigt_accepts_the_mechanism_limit_but_not_an_unstable_grain():
    assert homogenize.voigt_moduli(1, 1, 0) == (1, 0)  # C1 = C2, C3 = 0: no shear stiffness at all
    with pytest.raises(ValueError, match="C1 - C2 = -1 must be >= 0"):
        homogenize.voigt_moduli(1, 2, 1)
    c1, c2, c3 = sympy.symbols("c1 c2 c3")
    assert homogenize.voigt_moduli(c1, c2, c3)[0] == c1 / 3 + 2 * c2 / 3


def test_isotropic_moduli_checks_the_grain():
    mechanism = sympy.diag(1, 1, 1, 0, 0, 0) + sympy.diag(sympy.zeros(3, 3), sympy.zeros(3, 3))  # C2 = 0, C3 = 0
    with pytest.raises(ValueError, match="C3 = 0 must be > 0"):
        homogenize.isotropic_moduli(mechanism, "self-consistent")
    assert homogenize.isotropic_moduli(mechanism, "voigt") == (sympy.Rational(1, 3), sympy.Rational(1, 5))
    with pytest.raises(ValueError, match="C must have finite entries"):
        homogenize.isotropic_moduli(sympy.eye(6) * sympy.nan, "voigt")


@pytest.mark.parametrize("kappa, G, match", [(-1, 1, "kappa = -1 is out of range: .* 0 < kappa"),
                                             (1, -0.1, "G = -0.1 is out of range: .* 0 <= G"),
                                             (0, 0, "kappa = 0"), (1, NAN, "G = nan")])
def test_poisson_from_moduli_needs_a_stable_isotropic_solid(kappa, G, match):
    with pytest.raises(ValueError, match=match):
        homogenize.poisson_from_moduli(kappa, G)


def test_poisson_from_moduli_accepts_the_fluid_limit():
    assert homogenize.poisson_from_moduli(1, 0) == 0.5
    assert homogenize.poisson_from_moduli(1, sympy.Integer(0)) == half


@pytest.mark.parametrize("nu, match", [(0.6, r"nu = 0.6 is out of range: .* -1 < nu <= 0.5"),
                                       (-1, "nu = -1 is out of range.*pole"), (NAN, "nu = nan")])
def test_shear_from_poisson_needs_a_stable_nu(nu, match):
    with pytest.raises(ValueError, match=match):
        homogenize.shear_from_poisson(1, nu)
    assert homogenize.shear_from_poisson(1, half) == 0


@pytest.mark.parametrize("call", [lambda: homogenize.cubic_moduli_with_xi(["fcc"]),
                                  lambda: homogenize.cubic_moduli_alpha_star("hcp"),
                                  lambda: homogenize.effective_alpha("hcp"),
                                  lambda: homogenize.bulk_modulus(["sc"], "voigt"),
                                  lambda: homogenize.hershey_kroner_polynomial({"sc"}),
                                  lambda: homogenize.self_consistent_relation("hcp"),
                                  lambda: homogenize.self_consistent_inverse("hcp"),
                                  lambda: homogenize.self_consistent_nu_max("hcp"),
                                  lambda: homogenize.self_consistent_shear_ratio_exact("hcp", 1)])
def test_kinds_are_checked_before_the_caches(call):
    with pytest.raises(ValueError, match="unknown lattice kind"):
        call()


def test_schemes_are_checked():
    with pytest.raises(ValueError, match="unknown homogenization scheme 'hill'"):
        homogenize.bulk_modulus("sc", "hill")
    with pytest.raises(ValueError, match="no closed form"):
        homogenize.closed_form_is_decreasing("sc", "self-consistent")


def test_the_t_matrix_needs_a_strongly_elliptic_matrix():
    with pytest.raises(ValueError, match="G0 = 0 is out of range"):
        homogenize.t_matrix_average(3, 1, 1, kappa0=1, G0=0)
    with pytest.raises(ValueError, match="C1 = nan"):
        homogenize.t_matrix_average(NAN, 1, 1, kappa0=1, G0=1)


def test_exact_self_consistent_ratio_refuses_a_negative_alpha_star():
    with pytest.raises(ValueError, match=r"alpha\* = -1"):
        homogenize.self_consistent_shear_ratio_exact("sc", -1)
    with pytest.raises(ValueError, match=r"alpha\* = 'x'"):
        homogenize.self_consistent_shear_ratio_exact("sc", "x")


def test_the_numerical_root_refuses_an_overflowing_alpha_star_and_accepts_zero():
    with pytest.raises(ValueError, match="non-finite coefficients"):
        homogenize.self_consistent_shear_ratio("sc", 1e308)
    assert homogenize.self_consistent_nu("sc", 0) == 0.5  # alpha* = 0: the mechanism, nu = 1/2
    assert homogenize.poisson_ratio("sc", "voigt", 0) == 0.25


# ----------------------------------------------------------------------------- the numerical self-consistent scheme


@pytest.mark.parametrize("grain, match", [((-1.0, 0.0, 1.0), r"C1 \+ 2 C2 = -1 must be > 0"),
                                          ((1.0, 2.0, 1.0), "C1 - C2 = -1 must be > 0"),
                                          ((1.0, 0.0, 0.0), "C3 = 0 must be > 0"),
                                          ((1.0, 0.0, -0.5), "C3 = -0.5"), ((NAN, 0.0, 1.0), "C1 = nan")])
def test_the_iteration_refuses_a_grain_that_is_not_positive_definite(grain, match):
    with pytest.raises(ValueError, match=match):
        sn.self_consistent_iteration(*grain)


def test_the_iteration_checks_its_settings_and_raises_when_it_does_not_converge():
    with pytest.raises(ValueError, match="tol = 0 is out of range"):
        sn.self_consistent_iteration(3.0, 1.0, 2.0, tol=0)
    with pytest.raises(ValueError, match="max_iterations = 0 is out of range"):
        sn.self_consistent_iteration(3.0, 1.0, 2.0, max_iterations=0)
    with pytest.raises(ValueError, match="did not converge in max_iterations = 2 steps"):
        sn.self_consistent_iteration(3.0, 1.0, 2.0, max_iterations=2)
    kappa, G, steps = sn.self_consistent_iteration(3.0, 1.0, 2.0)
    assert math.isfinite(G) and 10 / 7 < G < 8 / 5


def test_a_nan_inside_the_iteration_is_an_error_not_a_number(monkeypatch):
    monkeypatch.setattr(sn, "_bulk_and_shear_of_mandel", lambda M: (NAN, NAN))
    with pytest.raises(ValueError, match="left the stable matrices at step 1: kappa0 = nan"):
        sn.self_consistent_iteration(3.0, 1.0, 2.0)


def test_the_quadratures_check_their_sizes():
    with pytest.raises(ValueError, match="n_angle = 0 is out of range"):
        sn.rotation_quadrature(n_angle=0)
    with pytest.raises(ValueError, match="at most MAX_POINTS"):
        sn.rotation_quadrature(n_angle=2000, n_beta=1000)
    with pytest.raises(ValueError, match="n_theta = 1.5 must be a whole number"):
        sn.sphere_quadrature(n_theta=1.5)
    with pytest.raises(ValueError, match="at most MAX_POINTS"):
        sn.sphere_quadrature(n_theta=10**4, n_phi=10**3)
    assert sn.sphere_quadrature(n_theta=1, n_phi=1)[0].shape == (1, 3)


def test_the_numerical_tensors_check_their_arrays():
    C = sn.cubic_tensor(3.0, 1.0, 2.0)
    points, weights = sn.sphere_quadrature()
    with pytest.raises(ValueError, match="C1 = nan"):
        sn.cubic_tensor(NAN, 1.0, 2.0)
    with pytest.raises(ValueError, match="G = inf"):
        sn.isotropic_tensor(1.0, INF)
    with pytest.raises(ValueError, match=r"T has shape \(3, 3\); it must end in \(3, 3, 3, 3\)"):
        sn.mandel(np.eye(3))
    with pytest.raises(ValueError, match="T must be finite"):
        sn.bulk_and_shear(C * NAN)
    with pytest.raises(ValueError, match="rotations must be orthogonal"):
        sn.rotated(C, 2 * np.eye(3)[None])
    with pytest.raises(ValueError, match="not strongly elliptic"):
        sn.polarization(sn.isotropic_tensor(1.0, -1.0), points, weights)
    with pytest.raises(ValueError, match="points must be unit vectors"):
        sn.polarization(C, 2 * points, weights)
    with pytest.raises(ValueError, match=r"weights has shape \(3,\)"):
        sn.polarization(C, points, weights[:3])


# ----------------------------------------------------------------------------- literature (Section 5)


@pytest.mark.parametrize("nu_s", [0.7, 2, 1, -1.5, NAN])
def test_hertz_mindlin_alpha_needs_a_stable_grain(nu_s):
    with pytest.raises(ValueError, match=f"nu_s = {nu_s} .*-1 <= nu_s <= 1/2.*pole at nu_s = 2"):
        L.hertz_mindlin_alpha(nu_s=nu_s)


def test_hertz_mindlin_alpha_at_the_ends_of_the_stable_range():
    assert L.hertz_mindlin_alpha(nu_s=-1) == sympy.Rational(4, 3)
    assert L.hertz_mindlin_alpha(nu_s=half) == sympy.Rational(2, 3)
    assert L.hertz_mindlin_alpha_range(-1, half) == (sympy.Rational(2, 3), sympy.Rational(4, 3))


def test_hertz_mindlin_range_refuses_bad_ends():
    with pytest.raises(ValueError, match="nu_low = 0.3 > nu_high = 0.2"):
        L.hertz_mindlin_alpha_range(0.3, 0.2)
    with pytest.raises(ValueError, match="nu_low = -1.5 is out of range"):
        L.hertz_mindlin_alpha_range(-1.5, 0)
    with pytest.raises(ValueError, match="nu_high = 0.6 is out of range"):
        L.hertz_mindlin_alpha_range(0, 0.6)
    with pytest.raises(ValueError, match="nu_low = nu_s must be a number"):
        L.hertz_mindlin_alpha_range(L.nu_s, 0)


def test_isotropic_kinematic_moduli_check_the_contact_law():
    with pytest.raises(ValueError, match="K_n = -1 is out of range"):
        L.isotropic_kinematic_moduli(K_n=-1)
    assert L.isotropic_kinematic_moduli(K_t=0)[1] == L.D**2 * L.beta * K_n / 15


def test_cambou_forces_check_stress_normal_and_mu():
    sigma = sympy.diag(1, 2, 3)
    with pytest.raises(ValueError, match="sigma must be symmetric"):
        L.cambou_force(sympy.Matrix([[0, 1, 0], [0, 0, 0], [0, 0, 0]]), [0, 0, 1])
    with pytest.raises(ValueError, match="n = \\[0, 0, 2\\] must be a unit vector"):
        L.cambou_force(sigma, [0, 0, 2])
    with pytest.raises(ValueError, match="mu = 1.5 is out of range: .* 0 <= mu <= 1"):
        L.cambou_force(sigma, [0, 0, 1], mu=1.5)
    with pytest.raises(ValueError, match="a = nan"):
        L.representation_force(sigma, [0, 0, 1], NAN, 0, 0)
    assert L.cambou_force(sigma, [0, 0, 1], mu=1).T == sympy.Matrix([[0, 0, 3]])
    assert L.cambou_force(sigma, [sympy.Rational(3, 5), sympy.Rational(4, 5), 0], mu=0).shape == (3, 1)


@pytest.mark.parametrize("call, match", [
    (lambda: L.orientation_average_of_force_moment(sympy.eye(2)), r"sigma has shape \(2, 2\)"),
    (lambda: L.cambou_normalization(mu=-0.1), "mu = -0.1 is out of range"),
    (lambda: L.cambou_complementary_energy(sympy.eye(3), mu=2), "mu = 2 is out of range"),
    (lambda: L.normal_deviatoric_fraction(mu=NAN), "mu = nan"),
    (lambda: L.contact_displacement(sympy.Matrix([1, 2, 3]), [0, 0, 1], K_t=0), "K_t = 0 is out of range: .* 0 < K_t"),
    (lambda: L.contact_displacement(sympy.Matrix([1, 2]), [0, 0, 1]), r"f has shape \(2, 1\)"),
    (lambda: L.symmetric_stress(name="1x"), "name = '1x' must be a Python identifier"),
    (lambda: L.rational_rotation(p=0.5), "p = 0.5 must be an integer or a fraction"),
])
def test_section_5_formulas_refuse_bad_arguments(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_rational_rotation_accepts_fractions():
    Q = L.rational_rotation(p=Fraction(1, 2))
    assert Q.T * Q == sympy.eye(3)


def test_fabrics_have_trace_one_and_the_static_one_is_invertible():
    with pytest.raises(ValueError, match="must have trace 1"):
        L.kinematic_stiffness_isotropic_contacts(sympy.eye(3))
    with pytest.raises(ValueError, match="positive semi-definite"):
        L.kinematic_stiffness_isotropic_contacts(sympy.diag(sympy.Rational(3, 2), -half, 0))
    with pytest.raises(ValueError, match="K = 0 is out of range"):
        L.kinematic_stiffness_isotropic_contacts(sympy.eye(3) / 3, K=0)
    assert L.kinematic_stiffness_isotropic_contacts(sympy.diag(1, 0, 0)).shape == (6, 6)  # all normals along x
    with pytest.raises(ValueError, match="positive definite .* F\\^-1"):
        L.static_compliance_isotropic_contacts(sympy.diag(1, 0, 0))


# ----------------------------------------------------------------------------- fitting (Eqs. 10-16, 19, 20)


def test_curves_check_alpha_and_xi():
    with pytest.raises(ValueError, match=r"alpha = K_t/K_n >= 0: alpha = -0.1"):
        fitting.curve("15", [-0.1], 1.0)
    with pytest.raises(ValueError, match=r"alphas must be finite: entry 0 is nan"):
        fitting.curve("15", [NAN], 1.0)
    with pytest.raises(ValueError, match="xi = nan"):
        fitting.curve("15", [1.0], NAN)
    with pytest.raises(ValueError, match="equation \\['15'\\]"):
        fitting.curve(["15"], [1.0], 1.0)
    assert fitting.curve("10", [0.0], 0.0)[0] == pytest.approx(0.25)
    assert fitting.curve("10", [1.0], 1.5)[0] < 0  # xi > 1 is allowed: alpha* = 1.5 > 1


def test_cambou_needs_alpha_above_zero():
    with pytest.raises(ValueError, match=r"alpha > 0 .*: alpha = -0.5"):
        fitting.cambou([-0.5], 0.4)
    with pytest.raises(ValueError, match=r"alpha > 0 .*0/0.*: alpha = 0.0"):
        fitting.cambou([0.0], 0.0)
    with pytest.raises(ValueError, match="mu = nan"):
        fitting.cambou([0.5], NAN)
    assert fitting.cambou([1e-9], 0.0)[0] == pytest.approx(0.25)


@pytest.mark.parametrize("alphas, nu, match", [
    ([0.5], [NAN], "nu must be finite: entry 0 is nan"),
    ([0.5, INF], [0.1, 0.1], "alphas must be finite: entry 1 is inf"),
    ([0.5, 1.0], [0.1, 0.1, 0.1], r"nu has shape \(3,\); it must be \(2,\) or \(rows, 2\)"),
    ([0.0], [0.2], "has no alpha > 0: one parameter needs at least one point"),
    ([], [], "has no alpha > 0"),
])
def test_fit_xi_refuses_bad_data(alphas, nu, match):
    with pytest.raises(ValueError, match=match):
        fitting.fit_xi("15", alphas, nu)


def test_a_fit_on_one_point_recovers_its_parameter():
    xi, rms = fitting.fit_xi("13", [0.5], fitting.curve("13", [0.5], 0.6))
    assert xi == pytest.approx(0.6, abs=1e-5) and rms < 1e-6
    with pytest.raises(ValueError, match=r"alpha > 0 .*: alpha = 0.0"):
        fitting.fit_mu([0.0, 0.5], [0.2, 0.2])


def test_fit_range_checks_rotation_and_alphas():
    row = measurements.cached("box-3430-s1", 0.02)
    with pytest.raises(ValueError, match="rotation = 'fixed' is not one of 'free', 'prohibited'"):
        fitting.fit_range(row, rotation="fixed")
    with pytest.raises(ValueError, match="none of the alphas \\[5.5\\] is among the measured"):
        fitting.fit_range(row, alphas=[5.5])
    assert fitting.fit_range(row, alphas=[1.0])[1].shape == (6, 1)


@pytest.mark.parametrize("x, y, match", [([1.0], [2.0], "at least 2 points, got 1"),
                                         ([1.0, NAN], [1.0, 2.0], "x must be finite: entry 1 is nan"),
                                         ([1.0, 2.0], [1.0, 2.0, 3.0], "one length"),
                                         ([1.0, 1.0, 1.0], [1.0, 2.0, 3.0], "x is constant .* slope is undefined"),
                                         ([1.0, 2.0, 3.0], [2.0, 2.0, 2.0], "y is constant .* 0/0")])
def test_line_fit_refuses_what_has_no_line(x, y, match):
    with pytest.raises(ValueError, match=match):
        fitting.line_fit(x, y)


def test_line_fit_on_two_points():
    assert fitting.line_fit([0.0, 1.0], [1.0, 3.0]) == fitting.Line(2.0, 1.0, 1.0)
