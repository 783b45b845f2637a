"""Isotropic averages of the cubic packings: Voigt, Reuss and Hershey-Kroner self-consistent (Section 3, Eqs. 9-16).

A statistically isotropic material made of randomly oriented cubic grains of
stiffness (C1, C2, C3) is given a bulk modulus kappa and a shear modulus G:

* Voigt (uniform strain): the orientation average of the stiffness;
* Reuss (uniform stress): the orientation average of the compliance;
* self-consistent (Hershey 1954, Kroner 1958): each grain is a spherical
  inclusion in the unknown isotropic material itself, and the orientation
  average of its T-matrix (C - C0) : [I + P : (C - C0)]^-1 vanishes, with P the
  polarization tensor of a sphere in C0 (``tensors.polarization_tensor``).

The grains of Section 3 are those of Eqs. (5), (7), (8): the moduli of Eqs.
(1)-(3) with K_t replaced by xi K_t, derived here by that substitution in
``moduli.cubic_moduli_affine``; then xi K_t = alpha* K_n.  Poisson's ratio is
nu = (3 kappa - 2 G)/(2 (3 kappa + G)).  The self-consistent G solves a cubic
polynomial; written in g = G/kappa it has rational coefficients in alpha*.

The grains and the Voigt and Reuss averages are in ``homogenize.averages``, the self-consistent
scheme in ``homogenize.selfconsistent``, the entry points that take a scheme in
``homogenize.schemes``, and the closed forms a numerical run evaluates, without
sympy, in ``homogenize.closed_forms``; this package re-exports them all
(``homogenize.voigt_moduli``, ``homogenize.self_consistent_inverse``, ...),
each submodule imported when one of its names is first used.
"""
from ..lazy import lazy_names

#: Where each name lives (PEP 562: a submodule is imported when one of its names is first used, so that a numerical
#: run, ``granular-moduli``, reads the closed forms of ``closed_forms`` without loading sympy).
_WHERE = {"SCHEMES": "averages",
          "kappa": "averages",
          "G": "averages",
          "kappa_0": "averages",
          "G_0": "averages",
          "g": "averages",
          "check_scheme": "averages",
          "check_alpha_star": "averages",
          "check_cubic_grain": "averages",
          "cubic_moduli_with_xi": "averages",
          "cubic_moduli_alpha_star": "averages",
          "effective_alpha": "averages",
          "voigt_moduli": "averages",
          "reuss_moduli": "averages",
          "poisson_from_moduli": "averages",
          "shear_from_poisson": "averages",
          "t_matrix_average": "selfconsistent",
          "self_consistent_bulk_modulus": "selfconsistent",
          "self_consistent_shear_polynomial": "selfconsistent",
          "hershey_kroner_polynomial": "selfconsistent",
          "self_consistent_relation": "selfconsistent",
          "self_consistent_branches": "selfconsistent",
          "self_consistent_inverse": "selfconsistent",
          "self_consistent_other_branch": "selfconsistent",
          "self_consistent_shear_ratio_exact": "selfconsistent",
          "self_consistent_nu_exact": "selfconsistent",
          "self_consistent_shear_ratio": "selfconsistent",
          "self_consistent_nu": "selfconsistent",
          "self_consistent_nu_max": "selfconsistent",
          "self_consistent_domain": "selfconsistent",
          "self_consistent_alpha_star": "selfconsistent",
          "self_consistent_critical_points": "selfconsistent",
          "self_consistent_discriminant_roots": "selfconsistent",
          "self_consistent_is_decreasing": "selfconsistent",
          "FIGURE_RELATIONS": "schemes",
          "bulk_modulus": "schemes",
          "poisson_ratio_expression": "schemes",
          "poisson_ratio": "schemes",
          "isotropic_moduli": "schemes",
          "closed_form_is_decreasing": "schemes",
          "is_decreasing": "schemes",
          "EQUATIONS": "closed_forms",
          "alpha_star_for": "closed_forms",
          "derive_closed_forms": "schemes",
          "write_closed_forms": "schemes",
          "main": "schemes"}

__all__ = list(_WHERE)


__getattr__, __dir__ = lazy_names(__name__, _WHERE)
