"""The entry points of Section 3 by scheme: bulk modulus (Eq. 9), Poisson's ratio (Eqs. 10-16), the closed forms.

``homogenize`` re-exports every name here (``homogenize.poisson_ratio``, ...).

>>> round(poisson_ratio("sc", "voigt", 0.5), 6)
0.111111
"""
from functools import lru_cache

import sympy

from .. import lattice, moduli
from ..symbols import alpha_star
from .averages import (G_0, check_alpha_star, check_cubic_grain, check_scheme, cubic_moduli_alpha_star,
                       cubic_moduli_with_xi, poisson_from_moduli, reuss_moduli, voigt_moduli)
from .selfconsistent import (self_consistent_branches, self_consistent_bulk_modulus, self_consistent_inverse,
                             self_consistent_is_decreasing, self_consistent_nu, self_consistent_nu_max,
                             self_consistent_relation, self_consistent_shear_polynomial)

__all__ = ["FIGURE_RELATIONS", "bulk_modulus", "poisson_ratio_expression", "poisson_ratio", "isotropic_moduli",
           "closed_form_is_decreasing", "is_decreasing", "derive_closed_forms", "write_closed_forms", "main"]

#: The relations the paper draws in Figs. 8 and 10, by equation: (packing, scheme) of ``poisson_ratio``.
FIGURE_RELATIONS = {"10": ("fcc", "voigt"), "13": ("sc", "reuss"), "15": ("bcc", "self-consistent"),
                    "16": ("sc", "self-consistent")}


def bulk_modulus(kind, scheme):
    """kappa of the packing under the scheme, in K_n and R, with xi kept (Eq. 9).

    >>> bulk_modulus("sc", "voigt")
    K_n/(6*R)
    """
    return _bulk_modulus(lattice.check_kind(kind), check_scheme(scheme))


@lru_cache(maxsize=None)
def _bulk_modulus(kind, scheme):
    C = cubic_moduli_with_xi(kind)
    if scheme == "voigt":
        return voigt_moduli(C["C1"], C["C2"], C["C3"])[0]
    if scheme == "reuss":
        return reuss_moduli(C["C1"], C["C2"], C["C3"])[0]
    return self_consistent_bulk_modulus(C["C1"], C["C2"], C["C3"])


def poisson_ratio_expression(kind, scheme):
    """nu(alpha*) in closed form: Voigt (Eq. 10) or Reuss (Eqs. 11-13); the self-consistent map is implicit.

    >>> poisson_ratio_expression("sc", "voigt")
    -(alpha_star - 1)/(alpha_star + 4)
    """
    check_scheme(scheme)
    lattice.check_kind(kind)
    return _poisson_ratio_expression(kind, scheme)


@lru_cache(maxsize=None)
def _poisson_ratio_expression(kind, scheme):
    if scheme == "self-consistent":
        raise ValueError("the self-consistent nu(alpha*) solves a cubic and has no concise closed form: "
                         "use self_consistent_inverse(kind) (alpha* as a function of nu, Eqs. 14-16) "
                         "or self_consistent_nu(kind, alpha_star)")
    C = cubic_moduli_alpha_star(kind)
    average = voigt_moduli if scheme == "voigt" else reuss_moduli
    k, G_value = average(C["C1"], C["C2"], C["C3"])
    return sympy.factor(sympy.simplify(poisson_from_moduli(k, G_value)))


def poisson_ratio(kind, scheme, alpha_star_value):
    """nu of the packing under the scheme at alpha* = xi K_t/K_n >= 0 (Eqs. 10-16), as a float.

    >>> round(poisson_ratio("sc", "voigt", 0.5), 6), round(poisson_ratio("sc", "self-consistent", 0.5), 6)
    (0.111111, 0.128739)
    """
    from .closed_forms import nu_closed

    lattice.check_kind(kind)
    check_scheme(scheme)
    a = check_alpha_star(alpha_star_value)
    if scheme == "self-consistent":
        return self_consistent_nu(kind, a)
    return float(nu_closed(kind, scheme, a))  # the derivation's closed form, stored (closed_forms)


def isotropic_moduli(C, scheme):
    """(kappa, G) of a 6 x 6 Voigt-notation cubic stiffness under the scheme (ValueError if C is not cubic).

    >>> C = sympy.diag(2, 2, 2, 1, 1, 1) + sympy.diag(sympy.ones(3, 3), sympy.zeros(3, 3))  # C1 = 3, C2 = C3 = 1
    >>> isotropic_moduli(C, "voigt")
    (5/3, 1)
    """
    check_scheme(scheme)
    constants = moduli.cubic_constants(C)
    C1, C2, C3 = constants["C1"], constants["C2"], constants["C3"]
    check_cubic_grain(C1, C2, C3, definite=scheme != "voigt")
    if scheme == "voigt":
        return voigt_moduli(C1, C2, C3)
    if scheme == "reuss":
        return reuss_moduli(C1, C2, C3)
    if any(sympy.sympify(c).free_symbols for c in (C1, C2, C3)):
        raise ValueError("the self-consistent shear modulus of a symbolic stiffness is a root of a cubic: "
                         "give numbers, or use hershey_kroner_polynomial(kind)")
    C1, C2, C3 = (sympy.nsimplify(c, rational=True) for c in (C1, C2, C3))
    k = self_consistent_bulk_modulus(C1, C2, C3)
    H = sympy.Poly(self_consistent_shear_polynomial(C1, C2, C3), G_0)
    positive = [r for r in H.nroots(n=30) if r.is_real and r > 0]
    if len(positive) != 1:  # Hershey's cubic has exactly one positive root for a positive-definite grain
        raise ValueError(f"the self-consistent shear polynomial {H.as_expr()} of C1 = {C1}, C2 = {C2}, C3 = {C3} "
                         f"has {len(positive)} positive roots, not one")
    return k, positive[0]


def closed_form_is_decreasing(kind, scheme):
    """True if d nu/d alpha* < 0 for every alpha* >= 0 (Eqs. 10-13): no positive coefficient in its numerator.

    >>> closed_form_is_decreasing("sc", "voigt")
    True
    """
    if check_scheme(scheme) == "self-consistent":
        raise ValueError("scheme = 'self-consistent' has no closed form nu(alpha*): use is_decreasing(kind, scheme) "
                         "or self_consistent_is_decreasing(kind)")
    numerator, denominator = sympy.fraction(sympy.factor(sympy.diff(poisson_ratio_expression(kind, scheme), alpha_star)))
    top = sympy.Poly(sympy.expand(numerator), alpha_star).all_coeffs()
    bottom = sympy.Poly(sympy.expand(denominator), alpha_star).all_coeffs()
    return all(c <= 0 for c in top) and any(c < 0 for c in top) and all(c >= 0 for c in bottom) and bottom[-1] > 0


def is_decreasing(kind, scheme):
    """True if the scheme's nu strictly decreases as alpha* grows (so xi < 1 raises nu, Section 3).

    >>> is_decreasing("sc", "reuss")
    True
    """
    if check_scheme(scheme) == "self-consistent":
        return self_consistent_is_decreasing(kind)
    return closed_form_is_decreasing(kind, scheme)


def _coefficients(poly):
    """Exact coefficients, highest power first, as 'p/q' strings."""
    return [str(c) for c in poly.all_coeffs()]


def derive_closed_forms():
    """The closed forms from the sympy derivation, as the dict the file holds (tens of seconds).

    >>> sorted(derive_closed_forms()["poisson_ratio"])[:2]  # doctest: +SKIP
    ['bcc reuss', 'bcc voigt']
    """
    import sympy

    from ..symbols import alpha_star, nu

    from .closed_forms import REBUILD

    out = {"derived_by": REBUILD, "poisson_ratio": {}, "self_consistent": {}}
    for kind in lattice.KINDS:
        for scheme in ("voigt", "reuss"):
            P, Q = sympy.fraction(sympy.cancel(poisson_ratio_expression(kind, scheme)))
            out["poisson_ratio"][f"{kind} {scheme}"] = {"numerator": _coefficients(sympy.Poly(P, alpha_star)),
                                                        "denominator": _coefficients(sympy.Poly(Q, alpha_star))}
        F = self_consistent_relation(kind)
        relation = [_coefficients(sympy.Poly(c, nu)) for c in F.all_coeffs()]
        branches = self_consistent_branches(kind)
        sign = 0 if len(branches) == 1 else (-1 if branches[0] == self_consistent_inverse(kind) else 1)
        out["self_consistent"][kind] = {"relation": relation, "sign": sign,
                                        "nu_max": repr(float(sympy.N(self_consistent_nu_max(kind), 30)))}
    return out


def write_closed_forms(*, path=None):
    """Derive the closed forms and write them to ``path`` (atomically); returns the path.

    >>> import tempfile, pathlib  # doctest: +SKIP
    >>> write_closed_forms(path=pathlib.Path(tempfile.mkdtemp()) / "c.json").name  # doctest: +SKIP
    'c.json'
    """
    import json

    from .. import validate
    from .closed_forms import CLOSED_FORMS_FILE

    return validate.write_atomically(path or CLOSED_FORMS_FILE, json.dumps(derive_closed_forms(), indent=1,
                                                                         sort_keys=True) + "\n")


def main(argv=None, /):
    """``python -m derivations.homogenize --write-closed-forms``: derive Eqs. (10)-(16)'s closed forms into
    ``closed_forms.CLOSED_FORMS_FILE`` (beside it as ``closed_forms.new.json`` unless ``--replace``).

    >>> main([])  # the usage goes to stderr
    2
    """
    import argparse
    import sys

    from .closed_forms import CLOSED_FORMS_FILE

    parser = argparse.ArgumentParser(prog="python -m derivations.homogenize", allow_abbrev=False,
                                     description="derive the closed forms of Eqs. (10)-(16) that granular-moduli uses")
    parser.add_argument("--write-closed-forms", action="store_true", help="derive them (about a minute) and write them")
    parser.add_argument("--replace", action="store_true", help=f"write over the committed {CLOSED_FORMS_FILE.name}")
    args = parser.parse_args(argv)
    if not args.write_closed_forms:
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --write-closed-forms", file=sys.stderr)
        return 2
    path = CLOSED_FORMS_FILE if args.replace else CLOSED_FORMS_FILE.with_name("closed_forms.new.json")
    write_closed_forms(path=path)
    same = path == CLOSED_FORMS_FILE or (CLOSED_FORMS_FILE.exists() and path.read_bytes() == CLOSED_FORMS_FILE.read_bytes())
    print(f"wrote {path}" + ("" if args.replace else f", {'identical to' if same else 'differs from'} the committed "
                                                     f"{CLOSED_FORMS_FILE.name}: rerun with --replace to write over it"))
    return 0
