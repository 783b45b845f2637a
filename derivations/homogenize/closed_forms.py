"""The closed forms of Eqs. (10)-(16), derived once and evaluated as numbers: what a run of ``granular-moduli`` needs.

The sympy derivation of the schemes (``averages``, ``selfconsistent``) takes
tens of seconds; a tool that reads Poisson's ratio as xi should not redo it
per run. ``homogenize.derive_closed_forms()`` runs it once and keeps, as exact
rational coefficients, the polynomials the numerical relations are made of:

- Voigt and Reuss (Eqs. 10-13): nu(alpha*) = P(alpha*) / Q(alpha*);
- self-consistent (Eqs. 14-16): the relation F(alpha*, nu) = A(nu) alpha*^2 +
  B(nu) alpha* + C(nu) = 0 with the sign of the root of the physical branch
  (through alpha* = 1 at nu = 0), and the upper end of its range, nu at
  alpha* = 0 (a root of the Hershey-Kroner cubic, kept to 17 digits).

``CLOSED_FORMS_FILE`` (``derivations/data/closed_forms.json``) holds them,
rebuilt by ``python -m derivations.homogenize --write-closed-forms``; the
tests derive them again and compare. The file holds numbers only, read with
``fractions.Fraction``: nothing in it is evaluated as an expression.

>>> round(nu_closed("sc", "voigt", 0.5), 12), round(alpha_star_closed("sc", 0.128739117), 6)
(0.111111111111, 0.5)
"""
import math
import numbers
from fractions import Fraction
from functools import lru_cache
from pathlib import Path

from .. import lattice, validate

__all__ = ["ALPHA_STAR_SEARCH", "CLOSED_FORMS_FILE", "EQUATIONS", "REBUILD", "SCHEMES", "check_scheme", "alpha_star_closed", "alpha_star_for",
           "alpha_star_of_closed", "closed_forms", "nu_closed", "nu_max_closed", "self_consistent_alpha_star"]

CLOSED_FORMS_FILE = Path(__file__).resolve().parents[1] / "data" / "closed_forms.json"
REBUILD = "python -m derivations.homogenize --write-closed-forms"
_CLOSED = ("voigt", "reuss")
#: The three homogenization hypotheses of Section 3.
SCHEMES = ("voigt", "reuss", "self-consistent")

#: Eqs. (10)-(16), by number: (packing, scheme) of ``poisson_ratio`` (Eq. 10, Voigt, is one relation for all three).
EQUATIONS = {"10": ("fcc", "voigt"), "11": ("fcc", "reuss"), "12": ("bcc", "reuss"), "13": ("sc", "reuss"),
             "14": ("fcc", "self-consistent"), "15": ("bcc", "self-consistent"), "16": ("sc", "self-consistent")}

#: The largest alpha* searched by ``alpha_star_for`` (K_t* = 10^6 K_n: far beyond any contact law).
ALPHA_STAR_SEARCH = 1e6


def check_scheme(scheme):
    """Return ``scheme`` if it is one of the three homogenization hypotheses, else raise ValueError.

    >>> check_scheme("reuss")
    'reuss'
    """
    if scheme not in SCHEMES:
        raise ValueError(f"unknown homogenization scheme {scheme!r}: allowed schemes are {', '.join(map(repr, SCHEMES))}")
    return scheme


def _fraction(text, path, where):
    if not isinstance(text, str):
        raise validate.InvalidFile(path, f"{where}: {text!r} must be a number written as text ('p/q')")
    try:
        return Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise validate.InvalidFile(path, f"{where}: {text!r} is not a rational number 'p/q': rebuild it with "
                                         f"{REBUILD}") from None


@lru_cache(maxsize=4)
def closed_forms(path=CLOSED_FORMS_FILE):
    """The closed forms read from ``path`` and checked (every coefficient a rational number, every form present).

    >>> sorted(closed_forms()["self_consistent"])
    ['bcc', 'fcc', 'sc']
    """
    data = validate.read_json(path, keys=("derived_by", "poisson_ratio", "self_consistent"), fix=f"rebuild it with {REBUILD}")
    out = {"poisson_ratio": {}, "self_consistent": {}}
    for kind in lattice.KINDS:
        for scheme in _CLOSED:
            key = f"{kind} {scheme}"
            entry = data["poisson_ratio"].get(key) if isinstance(data["poisson_ratio"], dict) else None
            if not isinstance(entry, dict) or not {"numerator", "denominator"} <= set(entry):
                raise validate.InvalidFile(path, f"poisson_ratio has no {key!r} numerator and denominator: "
                                                 f"rebuild it with {REBUILD}")
            out["poisson_ratio"][key] = tuple([_fraction(c, path, key) for c in entry[part]]
                                              for part in ("numerator", "denominator"))
        entry = data["self_consistent"].get(kind) if isinstance(data["self_consistent"], dict) else None
        if not isinstance(entry, dict) or not {"relation", "sign", "nu_max"} <= set(entry) or entry["sign"] not in (-1, 0, 1):
            raise validate.InvalidFile(path, f"self_consistent has no complete {kind!r} entry (relation, sign -1, 0 or "
                                             f"1, nu_max): rebuild it with {REBUILD}")
        relation = [[_fraction(c, path, kind) for c in part] for part in entry["relation"]]
        if len(relation) != (2 if entry["sign"] == 0 else 3):
            raise validate.InvalidFile(path, f"self_consistent {kind!r}: a relation of degree {len(relation) - 1} "
                                             f"with sign {entry['sign']}")
        nu_max = float(_fraction(entry["nu_max"], path, kind))
        out["self_consistent"][kind] = (relation, entry["sign"], nu_max)
    return out


def _horner(coefficients, x):
    """The polynomial at x, exactly (rational coefficients, x a float read as the rational it is)."""
    x, value = Fraction(x), Fraction(0)
    for c in coefficients:
        value = value * x + c
    return value


def nu_closed(kind, scheme, alpha_star_value):
    """nu(alpha*) of Eq. (10) (Voigt) or Eqs. (11)-(13) (Reuss) from the stored closed form.

    >>> round(nu_closed("fcc", "reuss", 1.0), 12)  # alpha* = 1: an isotropic grain, nu = 0
    0.0
    """
    P, Q = closed_forms()["poisson_ratio"][f"{kind} {scheme}"]
    return float(_horner(P, alpha_star_value) / _horner(Q, alpha_star_value))  # exact, then rounded once


def _root_in(coefficients, low, high):
    """The real root in [low, high] of a polynomial of degree 1 or 2 with exact coefficients (highest first)."""
    if len(coefficients) == 2:
        roots = [float(-coefficients[1] / coefficients[0])]
    else:
        A, B, C = coefficients
        root = math.sqrt(max(float(B * B - 4 * A * C), 0.0))
        minus_B = -float(B)
        q = minus_B + (root if minus_B >= 0 else -root)  # no cancellation
        roots = [q / (2 * float(A)), 2 * float(C) / q] if q else [0.0]
    inside = [r for r in roots if low - 1e-12 * max(1.0, abs(low)) <= r <= high * (1 + 1e-12)]
    if not inside:
        raise ValueError(f"no root in [{low}, {high}] of the polynomial {coefficients}")
    return min(max(inside[0], low), high)


def alpha_star_of_closed(kind, scheme, nu_value, *, high):
    """alpha* in [0, high] at which Eq. (10) (Voigt) or Eqs. (11)-(13) (Reuss) give nu: the root of P - nu Q.

    >>> round(alpha_star_of_closed("sc", "reuss", 0.1, high=1e6), 12)  # (1 - a) / (2 + 3a) = 0.1
    0.615384615385
    """
    P, Q = closed_forms()["poisson_ratio"][f"{kind} {scheme}"]
    v = Fraction(nu_value)
    size = max(len(P), len(Q))
    P, Q = [Fraction(0)] * (size - len(P)) + list(P), [Fraction(0)] * (size - len(Q)) + list(Q)
    coefficients = [p - v * q for p, q in zip(P, Q)]
    while len(coefficients) > 2 and coefficients[0] == 0:
        coefficients = coefficients[1:]
    return _root_in(coefficients, 0.0, high)


def nu_max_closed(kind):
    """The upper end of the self-consistent range, nu at alpha* = 0 (Eqs. 14-16).

    >>> nu_max_closed("sc")
    0.5
    """
    return closed_forms()["self_consistent"][kind][2]


def alpha_star_closed(kind, nu_value):
    """alpha* of the physical branch of the self-consistent relation F(alpha*, nu) = 0 (Eqs. 14-16) at nu.

    >>> round(alpha_star_closed("fcc", 0.0), 12)  # nu = 0: the isotropic grain, alpha* = 1
    1.0
    """
    relation, sign, _ = closed_forms()["self_consistent"][kind]
    values = [_horner(c, nu_value) for c in relation]  # exact
    if sign == 0:
        B, C = values
        return float(-C / B)
    A, B, C = values
    root = sign * math.sqrt(max(float(B * B - 4 * A * C), 0.0))
    minus_B = -float(B)
    if (minus_B >= 0) == (root >= 0):  # no cancellation in -B + root
        return (minus_B + root) / (2 * float(A))
    return 2 * float(C) / (minus_B - root)  # the same root through the product of the roots, C / A


def self_consistent_alpha_star(kind, nu_value):
    """alpha* for a Poisson's ratio in the physical range -1 < nu <= nu(alpha* = 0) (Eqs. 14-16, numerically).

    >>> round(self_consistent_alpha_star("fcc", 0.0), 12)  # nu = 0: the isotropic grain
    1.0
    """
    lattice.check_kind(kind)
    low, high = -1.0, nu_max_closed(kind)  # the derivation's, stored (closed_forms): no sympy per call
    if isinstance(nu_value, bool) or not (isinstance(nu_value, numbers.Real) or validate.is_symbolic(nu_value)) \
            or math.isnan(float(nu_value)):
        raise ValueError(f"nu = {nu_value!r} must be a real number with {float(low)} < nu <= {float(high):.6f}")
    value = float(nu_value)
    if not float(low) < value <= float(high) + 1e-15:
        raise ValueError(f"nu = {value!r} is outside the domain of the self-consistent {kind.upper()} inverse: "
                         f"{float(low)} < nu <= {float(high):.6f} (nu at alpha* = 0) gives alpha* >= 0")
    result = float(alpha_star_closed(kind, min(value, float(high))))
    if not math.isfinite(result):
        raise ValueError(f"the self-consistent {kind.upper()} inverse at nu = {value!r} came out as {result}")
    return max(result, 0.0)


def alpha_star_for(kind, scheme, nu_value):
    """The alpha* >= 0 at which the scheme gives Poisson's ratio nu: Eqs. (10)-(13) inverted, or Eqs. (14)-(16).

    Each relation decreases in alpha* (``is_decreasing``), so alpha* is unique
    where it exists: for nu between the scheme's value far out (alpha* =
    ``ALPHA_STAR_SEARCH``) and its value at alpha* = 0; outside, a ValueError
    gives the range.

    >>> round(alpha_star_for("fcc", "voigt", 0.25), 12), round(alpha_star_for("sc", "reuss", 0.1), 12)  # (1 - a)/(2 + 3a) = 0.1
    (0.0, 0.615384615385)
    """
    lattice.check_kind(kind)
    check_scheme(scheme)
    value = validate.real(nu_value, "nu", low=-1, high=0.5, fix="a stable isotropic solid has -1 < nu <= 1/2")
    if scheme == "self-consistent":
        return self_consistent_alpha_star(kind, value)
    top = nu_closed(kind, scheme, 0.0)
    bottom = nu_closed(kind, scheme, ALPHA_STAR_SEARCH)
    if not bottom <= value <= top + 1e-15:
        raise ValueError(f"nu = {value!r} is outside the {scheme} {kind.upper()} relation's range: {bottom:.6f} < nu <= "
                         f"{top:.6f} (alpha* from {ALPHA_STAR_SEARCH:g} down to 0)")
    if value >= top:
        return 0.0
    return alpha_star_of_closed(kind, scheme, value, high=ALPHA_STAR_SEARCH)
