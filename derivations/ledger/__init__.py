"""The ledger of the paper's stated numbers: what is stated, where, and what reproduces it.

The claims live in ``data/claims.yaml``; ``claims.REGISTRY`` holds, for each
claim the book reproduces, the function that computes it from the package.
Notebooks call ``check(claim_id, value)`` on the value they derived; the tests
call ``verify(claim_id)``, which recomputes each claim and checks it.

    python -m derivations.ledger          # the table and a count by status
    python -m derivations.ledger --json   # every entry with its stated and computed value
    python -m derivations.ledger --csv    # the same as CSV, with the checking chapter's title

A claim marked ``by construction`` is compared like a reproduced one (it must agree), but its
check cannot fail (it counts our own inputs, or compares a value with one derived from
itself): its verdict says so and it is not counted as reproduced.

A value given as text (a computed exact value, a parameter of ``given``) is read by
``exact_text.parse``, never evaluated. The command's output into a pipe whose reader stopped
(``| head -1``) ends it quietly with exit 0; a full disk or a closed standard output is a
one-line error and exit 1.
"""
import math
import numbers
from collections import Counter
from dataclasses import asdict

import sympy

import numpy as np

from ..paper import CHECKED_STATUSES, CLAIMS_FILE, KINDS, STATUSES, Claim, claim, claims
from ..exact_text import parse
from ..ledger_display import STATUS_BADGES, Check, Checks, Unchecked, checks, claim_target, format_value, latex_value
from ..lazy import lazy_names
from ..symbols import NAMESPACE

__all__ = ["Claim", "Check", "Checks", "Unchecked", "claims", "claim", "agrees", "check", "checks", "unchecked", "compute", "verify",
           "status_counts", "ROOT", "entries_with_values", "computed_values", "json_text", "csv_table", "chapter_title",
           "format_value", "latex_value", "claim_target", "STATUS_BADGES", "main", "CLAIMS_FILE", "STATUSES", "CHECKED_STATUSES", "KINDS", "CSV_COLUMNS",
           "expected_type", "check_value_type", "check_ids", "checked_values", "value_of"]

def _check_entry(entry, what):
    if not isinstance(entry, Claim):
        raise ValueError(f"{what} takes a ledger entry (ledger.claim('count-fcc-cell')), not {type(entry).__name__}")
    return entry


def _exact(entry, value, what):
    """A value compared with an exact claim as a sympy expression: text read by ``exact_text.parse`` (never
    evaluated), a sympy expression as it is, a number (Python, numpy, Fraction) converted; anything else is refused,
    not handed to ``sympify``, which reads the text inside a tuple, a dict or a set as Python even when strict."""
    if isinstance(value, str):
        try:
            return parse(value)
        except ValueError as error:
            raise ValueError(f"{entry.id}: {what} {error}") from None
    expression = None
    if isinstance(value, sympy.Basic):
        expression = value
    elif isinstance(value, (numbers.Number, np.number)) and not isinstance(value, (bool, np.bool_)):
        expression = sympy.sympify(value, strict=True)
    if not isinstance(expression, sympy.Expr):
        raise ValueError(f"{entry.id}: {what} {value!r} ({type(value).__name__}) is not a number, a sympy expression "
                         "or a formula as text")
    return expression


def _check_given(entry, given):
    """``given`` None or a dict of symbols of the claim's stated formula, else a ValueError naming them.

    The values are returned as sympy expressions (text read by ``exact_text.parse``).
    """
    if given is None:
        return None
    if not isinstance(given, dict):
        raise ValueError(f"{entry.id}: given = {given!r} must be a dict of the stated formula's parameters, e.g. {{'xi': 0}}")
    if given and entry.kind != "exact":
        raise ValueError(f"{entry.id}: 'given' applies to exact claims only")
    symbols = sorted(str(x) for x in entry.value.free_symbols) if entry.kind == "exact" else []
    unknown = [k for k in given if str(k) not in NAMESPACE or str(k) not in symbols]
    if unknown:
        raise ValueError(f"{entry.id}: given names {unknown}, which the stated formula {entry.stated!r} does not have; "
                         f"its symbols are {symbols}")
    return {k: _exact(entry, v, f"given[{str(k)!r}] =") for k, v in given.items()}


def agrees(entry, computed, given=None):
    """Whether a computed value reproduces the stated one: exactly (sympy), or within the tolerance.

    ``given`` substitutes values for symbols of the stated expression first, for
    a claim stated as a formula with a parameter, e.g. Eq. (7) "with xi = 0".
    A number agrees within its absolute tolerance (|computed - stated| <= tolerance).

    >>> agrees(claim("s22-bcc-precomp-001"), 0.5076), agrees(claim("s22-bcc-precomp-001"), 0.51)
    (True, False)
    """
    _check_entry(entry, "agrees")
    given = _check_given(entry, given)
    stated = entry.value
    if given:
        stated = stated.subs({NAMESPACE[str(k)]: v for k, v in given.items()})
    if entry.kind == "exact":
        computed = _exact(entry, computed, "computed value")
        if computed.atoms(sympy.Float):
            return False  # an exact claim is reproduced only by an exact value
        return sympy.simplify(computed - stated) == 0
    if entry.kind == "number":
        return abs(float(computed) - stated) <= float(entry.tolerance)
    if entry.kind == "count":
        return int(computed) == computed and int(computed) == stated
    return computed == stated


def expected_type(entry):
    """What a computed value of this claim must be, in words (the error of :func:`check_value_type` quotes it).

    >>> expected_type(claim("appA-eq-a14")), expected_type(claim("count-bcc-cell"))
    ('a bool (True or False)', 'a whole number (int)')
    """
    _check_entry(entry, "expected_type")
    if entry.kind == "exact":
        return "an exact value (a sympy expression or a finite number; a float never agrees)"
    if entry.kind == "number":
        return "a finite real number (int, float or a sympy number)"
    if entry.kind == "count":
        return "a whole number (int)"
    if isinstance(entry.stated, bool):
        return "a bool (True or False)"
    return "text (str)"


def _is_bool(value):
    return isinstance(value, (bool, np.bool_))


def _is_finite_sympy(value):
    return not value.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo)


def check_value_type(entry, computed):
    """Refuse a computed value of the wrong type for the claim's kind: a ValueError naming the claim and the type.

    1 or 1.0 for a claim whose value is True, a bool for a number or a count, a float for a count,
    text for anything but a text claim, NaN or infinity anywhere: each is refused, never compared.

    >>> check_value_type(claim("count-bcc-cell"), 9)
    >>> check_value_type(claim("appA-eq-a14"), 1)
    Traceback (most recent call last):
    ...
    ValueError: appA-eq-a14: computed value 1 (int) is not a bool (True or False), as a claim stated as True needs
    """
    _check_entry(entry, "check_value_type")
    ok = True
    if entry.kind == "claim":
        ok = _is_bool(computed) if isinstance(entry.stated, bool) else isinstance(computed, str)
    elif _is_bool(computed) or isinstance(computed, str):
        ok = False
    elif entry.kind == "count":
        ok = isinstance(computed, (int, np.integer, sympy.Integer))
    elif entry.kind == "number":
        if isinstance(computed, sympy.Basic):
            ok = computed.is_number and _is_finite_sympy(computed) and computed.is_real is not False
        else:
            ok = isinstance(computed, (numbers.Real, np.floating, np.integer)) and math.isfinite(float(computed))
    else:  # exact: a float is compared (and never agrees: an exact claim is reproduced by an exact value only)
        if isinstance(computed, sympy.Basic):
            ok = _is_finite_sympy(computed)
        else:
            ok = isinstance(computed, (numbers.Real, np.floating, np.integer)) and math.isfinite(float(computed))
    if not ok:
        stated = f"stated as {entry.stated!r}" if entry.kind == "claim" else f"of kind {entry.kind!r}"
        raise ValueError(f"{entry.id}: computed value {computed!r} ({type(computed).__name__}) is not "
                         f"{expected_type(entry)}, as a claim {stated} needs")


def check(claim_id, computed, given=None):
    """Assert that ``computed`` reproduces (or, for a claim marked differs, does not reproduce) the stated value.

    ``given``: values of the stated formula's parameters, e.g. {"xi": 0}.
    A value of the wrong type for the claim's kind (see :func:`check_value_type`) is a ValueError.
    A claim marked ``by construction`` must agree too; its verdict says it cannot fail.
    Returns a :class:`Check`: its ``str`` is the line nbval compares, its display the typeset verdict.

    >>> check("count-bcc-cell", 9).status
    'reproduced'
    >>> check("count-bcc-cell", True)
    Traceback (most recent call last):
    ...
    ValueError: count-bcc-cell: computed value True (bool) is not a whole number (int), as a claim of kind 'count' needs
    """
    entry = claim(claim_id)
    if entry.status not in CHECKED_STATUSES:
        raise AssertionError(f"{claim_id} is marked {entry.status!r} in the ledger: mark it reproduced, by construction "
                             "or differs first")
    check_value_type(entry, computed)
    given = _check_given(entry, given)
    ok = agrees(entry, computed, given)
    result = Check.of(entry, computed, given)
    line = result.line()
    if entry.status in ("reproduced", "by construction"):
        assert ok, f"{line}: does NOT reproduce (tolerance {entry.tolerance})"
    else:
        assert not ok, f"{line}: the ledger says differs, but it now reproduces"
    return result


def unchecked(*claim_ids):
    """Show claims the book cannot check, with the ledger's reason (a table on the page, a line each in text).

    >>> print(unchecked("s3-suiker-voigt"))  # doctest: +ELLIPSIS
    s3-suiker-voigt: stated ...: not reproducible here (...)
    """
    entries = tuple(claim(i) for i in claim_ids)
    checkable = [c.id for c in entries if c.status in CHECKED_STATUSES]
    if not entries or checkable:
        raise ValueError(f"unchecked() shows claims the book cannot check; {checkable or 'none'} given are "
                         "checked: show them with check(claim_id, value)")
    return Unchecked(entries)


def compute(claim_id):
    """The value the package computes for a claim, and the parameters it is compared at: (value, given or None).

    >>> compute("count-fcc-2")
    (63, None)
    """
    from ..claims import REGISTRY

    claim(claim_id)
    if claim_id not in REGISTRY:
        raise KeyError(f"nothing in derivations.claims computes {claim_id!r}")
    result = REGISTRY[claim_id]()
    return result if isinstance(result, tuple) else (result, None)


def verify(claim_id):
    """Recompute a claim with the package and check it (the tests' route; notebooks call check on the same functions).

    >>> verify("eq7-bcc-xi").status
    'reproduced'
    """
    value, given = compute(claim_id)
    return check(claim_id, value, given)


def value_of(claim_id, values):
    """The computed (value, given) of a claim: from ``values`` (see computed_values) if given, else computed now.

    >>> value_of("count-fcc-cell", {"count-fcc-cell": (14, None)})
    (14, None)
    """
    return values[claim_id] if values is not None else compute(claim_id)


def checked_values(values, ids):
    """``values`` (None, or {id: (value, given)} as :func:`computed_values` returns) checked to cover ``ids``.

    >>> checked_values({"count-fcc-cell": (14, None)}, ["count-fcc-cell"])
    {'count-fcc-cell': (14, None)}
    """
    if values is None:
        return None
    if not isinstance(values, dict):
        raise ValueError(f"values must be a dict {{claim id: (value, given)}} as computed_values() returns, "
                         f"got {type(values).__name__}")
    unknown = sorted(set(values) - set(claims()))
    if unknown:
        raise ValueError(f"values has entries for claims the ledger does not have: {unknown[:5]}")
    missing = [i for i in ids if i not in values]
    if missing:
        raise ValueError(f"values lacks {len(missing)} of the claims asked for, e.g. {missing[:3]}: pass "
                         "computed_values() (every claim) or computed_values(ids=...) for the same ids, or values=None "
                         "to compute them here")
    bad = [i for i in ids if not (isinstance(values[i], tuple) and len(values[i]) == 2)]
    if bad:
        raise ValueError(f"values[{bad[0]!r}] = {values[bad[0]]!r} must be a pair (value, given), as compute() returns")
    return values


def status_counts():
    """How many claims have each status.

    >>> sum(status_counts().values()) == len(claims())
    True
    """
    counts = Counter(c.status for c in claims().values())
    return {s: counts.get(s, 0) for s in STATUSES}


def check_ids(ids):
    """``ids`` as a list of claim ids (a single string is refused: it is not a list of ids).

    >>> check_ids(("count-fcc-cell",))
    ['count-fcc-cell']
    """
    if isinstance(ids, str) or not hasattr(ids, "__iter__"):
        raise ValueError(f"ids = {ids!r} must be a list of claim ids (e.g. ['count-fcc-cell']), not a single string")
    return list(ids)


def entries_with_values(*, values=None, ids=None):
    """Every entry (or those of ``ids``) as a dict with its stated value and, where the package computes it, the computed one.

    ``values``: what :func:`computed_values` returned, to reuse computations already made
    (it must hold every claim asked for that the package computes, else a ValueError says which
    are missing); by default each is computed here.

    >>> rows = entries_with_values(values={i: (0, None) for i in claims()} | {"count-bcc-cell": (9, None)})
    >>> rows[1]["id"], rows[1]["computed"]
    ('count-bcc-cell', '9')
    >>> entries_with_values(ids=["count-bcc-cell"], values={"count-bcc-cell": (9, None)})[0]["computed"]
    '9'
    """
    from ..claims import REGISTRY

    wanted = list(claims()) if ids is None else [claim(i).id for i in check_ids(ids)]
    values = checked_values(values, [i for i in wanted if i in REGISTRY])
    out = []
    for entry in (claims()[i] for i in wanted):
        row = asdict(entry)
        row["stated"] = format_value(entry.value)
        if entry.id not in REGISTRY:
            row["computed"] = None
        else:
            row["computed"] = format_value(value_of(entry.id, values)[0])
        out.append(row)
    return out


#: Where the names of the ledger's exports and command live: loaded when one is first used (PEP 562), so that
#: checking a claim in a chapter loads neither (``export``: the ledger whole as JSON and CSV; ``command``: the
#: command line ``python -m derivations.ledger``).
_WHERE = {"ROOT": "export", "CSV_COLUMNS": "export", "chapter_title": "export", "computed_values": "export",
          "json_text": "export", "csv_table": "export", "main": "command"}


__getattr__, __dir__ = lazy_names(__name__, _WHERE)
