"""Eqs. (1)-(4) and (6): the cubic moduli without rotation by two independent routes."""
import pytest
import sympy

from derivations import moduli
from derivations.symbols import K_n, K_t, R, alpha, delta11

# Eqs. (1)-(3) of the paper, with the transcription slips corrected (READING-NOTES).
PAPER = {
    "fcc": {"C1": (K_n + K_t) / (sympy.sqrt(2) * R), "C2": (K_n - K_t) / (2 * sympy.sqrt(2) * R)},
    "bcc": {"C1": (K_n + 2 * K_t) / (2 * sympy.sqrt(3) * R), "C2": (K_n - K_t) / (2 * sympy.sqrt(3) * R)},
    "sc": {"C1": K_n / (2 * R), "C2": sympy.Integer(0), "C3": K_t / (4 * R)},
}
PAPER["fcc"]["C3"] = PAPER["fcc"]["C1"] / 2
PAPER["bcc"]["C3"] = (PAPER["bcc"]["C1"] + PAPER["bcc"]["C2"]) / 2


@pytest.mark.parametrize("kind", ["fcc", "bcc", "sc"])
def test_affine_route_gives_eqs_1_to_3(kind):
    C = moduli.cubic_moduli_affine(kind)
    for name, value in PAPER[kind].items():
        assert sympy.simplify(C[name] - value) == 0, (kind, name, C[name])


@pytest.mark.parametrize("kind", ["fcc", "bcc", "sc"])
def test_the_two_routes_agree(kind):
    assert moduli.cubic_moduli_from_cell(kind, element="material") == moduli.cubic_moduli_affine(kind)


def test_lone_fcc_cell_counts_face_contacts_fully():
    F11, F22, F33 = moduli.uniaxial_compression_forces("fcc", element="lone")
    assert sympy.simplify(F11 + 3 * (K_n + K_t) * delta11) == 0
    assert sympy.simplify(F22 - F33) == 0 and sympy.simplify(F22 + sympy.Rational(3, 2) * (K_n - K_t) * delta11) == 0
    F11, F22, F33 = moduli.uniaxial_compression_forces("fcc", element="material")
    assert sympy.simplify(F11 + 2 * (K_n + K_t) * delta11) == 0
    assert sympy.simplify(F22 + (K_n - K_t) * delta11) == 0


def test_poisson_ratios_eqs_4_and_6():
    fcc, bcc = moduli.cubic_moduli_affine("fcc"), moduli.cubic_moduli_affine("bcc")
    assert moduli.in_alpha(moduli.poisson_ratio_uniaxial(fcc["C1"], fcc["C2"])) == sympy.factor((1 - alpha) / (3 + alpha))
    assert moduli.in_alpha(moduli.poisson_ratio_uniaxial(bcc["C1"], bcc["C2"])) == sympy.factor((1 - alpha) / (2 + alpha))


def test_the_tangential_spring_is_in_the_contact_law():
    # With K_t = K_n the contact is isotropic and FCC's C2 vanishes; with K_t = 0 it does not.
    assert moduli.cubic_moduli_affine("fcc", K_t=K_n)["C2"] == 0
    assert moduli.cubic_moduli_affine("fcc", K_t=0)["C2"] != 0


def test_non_cubic_stiffness_is_an_error():
    C = sympy.eye(6)
    C[0, 1] = C[1, 0] = 1
    with pytest.raises(ValueError, match="not cubic"):
        moduli.cubic_constants(C)


def test_bad_strain_mode_is_an_error():
    with pytest.raises(ValueError, match="allowed are 0, 1, 2"):
        moduli.voigt_strain(6)
