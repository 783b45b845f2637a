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
import argparse
import csv
import errno
import io
import json
import math
import numbers
import os
import sys
from collections import Counter
from dataclasses import asdict
from functools import lru_cache
from pathlib import Path

import sympy

import numpy as np

from .paper import CHECKED_STATUSES, CLAIMS_FILE, KINDS, STATUSES, Claim, claim, claims
from .exact_text import parse
from .ledger_display import STATUS_BADGES, Check, Checks, Unchecked, checks, claim_target, format_value, latex_value
from .symbols import NAMESPACE
from .validate import InvalidFile

__all__ = ["Claim", "Check", "Checks", "Unchecked", "claims", "claim", "agrees", "check", "checks", "unchecked", "compute", "verify",
           "status_counts", "ROOT", "entries_with_values", "computed_values", "json_text", "csv_table", "chapter_title",
           "format_value", "latex_value", "claim_target", "STATUS_BADGES", "main", "CLAIMS_FILE", "STATUSES", "CHECKED_STATUSES", "KINDS", "CSV_COLUMNS",
           "expected_type", "check_value_type"]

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
    from .claims import REGISTRY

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


def _value_of(claim_id, values):
    """The computed (value, given) of a claim: from ``values`` (see computed_values) if given, else computed now."""
    return values[claim_id] if values is not None else compute(claim_id)


def _checked_values(values, ids):
    """``values`` (None, or {id: (value, given)} as :func:`computed_values` returns) checked to cover ``ids``."""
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


def _check_ids(ids):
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
    from .claims import REGISTRY

    wanted = list(claims()) if ids is None else [claim(i).id for i in _check_ids(ids)]
    values = _checked_values(values, [i for i in wanted if i in REGISTRY])
    out = []
    for entry in (claims()[i] for i in wanted):
        row = asdict(entry)
        row["stated"] = format_value(entry.value)
        if entry.id not in REGISTRY:
            row["computed"] = None
        else:
            row["computed"] = format_value(_value_of(entry.id, values)[0])
        out.append(row)
    return out


# ---------------------------------------------------------------------------------------------
# The ledger exported whole (JSON, CSV; the book's ledger page offers both for download).

ROOT = Path(__file__).resolve().parents[1]
CSV_COLUMNS = ("id", "where", "statement", "kind", "stated", "computed", "tolerance", "status", "reason", "chapter")


def chapter_title(notebook, *, root=ROOT):
    """A chapter's title: the first ``# `` heading of its notebook (None while the notebook does not exist).

    A notebook that exists but cannot be read as one is a ``validate.InvalidFile`` naming it. Each is read once.

    >>> chapter_title("notebooks/01-cubic-cells-without-rotation.ipynb").startswith("1. ")
    True
    >>> chapter_title("notebooks/99-not-written.ipynb") is None
    True
    """
    for value, name in ((notebook, "notebook"), (root, "root")):
        if not isinstance(value, (str, os.PathLike)) or not isinstance(os.fspath(value), str) or str(value) == "":
            raise ValueError(f"{name} = {value!r} must be a path (e.g. 'notebooks/01-cubic-cells-without-rotation.ipynb')")
    return _chapter_title(Path(root) / notebook)


@lru_cache(maxsize=None)
def _chapter_title(path):
    if not path.exists():
        return None
    try:
        cells = json.loads(path.read_text())["cells"]
        markdown = ["".join(cell["source"]) for cell in cells if cell["cell_type"] == "markdown"]
    except (OSError, UnicodeDecodeError, ValueError, KeyError, TypeError) as error:
        raise InvalidFile(path, f"cannot be read as a notebook ({type(error).__name__}: {error})") from None
    for source in markdown:
        for line in source.splitlines():
            if line.startswith("# "):
                return line[2:].strip()
    return path.stem


def computed_values(*, ids=None):
    """The package's value for each claim it computes (or for those of ``ids``): {id: (value, given)}.

    Computing every claim takes about a minute: compute them once and pass the result on
    (``values=`` of :func:`entries_with_values`, :func:`csv_table`, :func:`json_text`, ...).

    >>> computed_values(ids=["count-bcc-cell", "s3-suiker-voigt"])
    {'count-bcc-cell': (9, None)}
    """
    from .claims import REGISTRY

    wanted = claims() if ids is None else [claim(i).id for i in _check_ids(ids)]
    return {i: compute(i) for i in wanted if i in REGISTRY}


def json_text(*, values=None, ids=None):
    """The ledger (or the entries of ``ids``) as JSON text, exactly what ``python -m derivations.ledger --json`` prints.

    ``values`` as for :func:`entries_with_values` (a ValueError names the claims it lacks).

    >>> from derivations.claims import REGISTRY
    >>> json.loads(json_text(values={i: (0, None) for i in REGISTRY}))[0]["id"]  # stand-in values; by default computed
    'count-fcc-cell'
    """
    return json.dumps(entries_with_values(values=values, ids=ids), indent=1) + "\n"


def csv_table(*, values=None, statuses=STATUSES):
    """The ledger (the claims with these statuses) as CSV text, one row a claim, columns ``CSV_COLUMNS``.

    ``stated`` and ``computed`` are plain text as in the JSON (``computed`` empty where the
    package computes nothing); ``chapter`` is the title of the chapter that checks the claim.

    >>> rows = list(csv.DictReader(io.StringIO(csv_table(statuses=("not reproducible here",)))))
    >>> rows[0]["id"], rows[0]["computed"], rows[0]["chapter"][:3]
    ('s3-suiker-voigt', '', '11.')
    """
    from .claims import REGISTRY

    if isinstance(statuses, str) or not isinstance(statuses, (list, tuple, set, frozenset)) or \
            any(s not in STATUSES for s in statuses):
        raise ValueError(f"statuses = {statuses!r}: a sequence of {STATUSES} is needed")
    values = _checked_values(values, [c.id for c in claims().values() if c.status in statuses and c.id in REGISTRY])
    out = io.StringIO()
    writer = csv.DictWriter(out, CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for entry in (c for c in claims().values() if c.status in statuses):
        computed = ""
        if entry.id in REGISTRY:
            computed = format_value(_value_of(entry.id, values)[0])
        row = {field: getattr(entry, field) for field in CSV_COLUMNS if hasattr(entry, field)}
        row.update(stated=format_value(entry.value), computed=computed,
                   chapter=chapter_title(entry.notebook) or f"{Path(entry.notebook).stem} (planned)")
        writer.writerow(row)
    return out.getvalue()


def main(argv=None):
    """Print the ledger table and its status counts, or (--json) every entry with its values, or (--csv) as CSV.

    >>> try:
    ...     main(["--jso"])  # abbreviations are refused
    ... except SystemExit as stop:
    ...     stop.code
    2
    """
    if argv is not None and not (isinstance(argv, (list, tuple)) and all(isinstance(a, str) for a in argv)):
        raise ValueError(f"argv = {argv!r} must be a list of the command's arguments as text (e.g. ['--json']), "
                         "or None for the command line's own")
    parser = argparse.ArgumentParser(prog="python -m derivations.ledger", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    output = parser.add_mutually_exclusive_group()
    output.add_argument("--json", action="store_true", help="print every entry with its stated and computed value")
    output.add_argument("--csv", action="store_true",
                        help="print every entry as CSV: " + ", ".join(CSV_COLUMNS))
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # --help printed (or a usage error, on stderr): its text still has to reach stdout
        if stop.code == 0 and sys.stdout is not None and _emit("", parser.prog) != 0:
            raise SystemExit(1) from None
        raise
    try:
        claims()
    except ValueError as error:  # a corrupted claims file: say which and what, exit non-zero
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return 1
    if args.json:
        return _emit(json_text(), parser.prog)
    if args.csv:
        return _emit(csv_table(), parser.prog)
    width = max(len(i) for i in claims())
    lines = [f"{c.id:<{width}}  {c.status:<22}  {format_value(c.value)}" for c in claims().values()]
    counts = "  ".join(f"{s}: {n}" for s, n in status_counts().items())
    return _emit("\n".join(lines) + f"\n\n{counts} (total {len(claims())})\n", parser.prog)


#: What to do when the output cannot be written, by the error's errno.
_WRITE_FIXES = {errno.ENOSPC: "free some space on its disk, or write it to another: > /elsewhere/ledger.txt",
                errno.EDQUOT: "free some of the disk quota, or write it to another disk",
                errno.EBADF: "give the command an output to write to: a file (> ledger.txt) or a pipe (| less)"}


def _emit(text, prog):
    """Write the command's output and flush it: its exit code.

    0 when written, and when the reader of a pipe stopped reading (``| head -1``: not an error of the
    command, as ``granular-moduli`` treats it); 1, with one line on stderr, when it cannot be written
    (a full disk, a closed or read-only standard output, an encoding that lacks a character).
    """
    try:
        if sys.stdout is None:  # Python starts with sys.stdout None when file descriptor 1 is closed
            raise OSError(errno.EBADF, "standard output is closed")
        sys.stdout.write(text)
        sys.stdout.flush()
    except BrokenPipeError:
        _discard_stdout()
        return 0
    except (OSError, UnicodeEncodeError) as error:
        _discard_stdout()
        if isinstance(error, UnicodeEncodeError):
            reason = (f"its encoding {error.encoding} cannot write {error.object[error.start:error.end]!r} "
                      "(set PYTHONIOENCODING=utf-8)")
        else:
            reason = f"{error.strerror or error} ({_WRITE_FIXES.get(error.errno, 'write it to a file: > ledger.txt')})"
        print(f"{prog}: error: cannot write the output to standard output: {reason}", file=sys.stderr)
        return 1
    return 0


def _discard_stdout():
    """Point file descriptor 1 at /dev/null: the interpreter's last flush of stdout at exit then has nowhere to fail."""
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (AttributeError, OSError, ValueError):  # no stdout at all, or one that is not a file (a test's capture)
        pass


if __name__ == "__main__":
    sys.exit(main())
