"""The ledger of the paper's stated numbers: what is stated, where, and what reproduces it.

The claims live in ``data/claims.yaml``; ``claims.REGISTRY`` holds, for each
claim the book reproduces, the function that computes it from the package.
Notebooks call ``check(claim_id, value)`` on the value they derived; the tests
call ``verify(claim_id)``, which recomputes each claim and checks it.

    python -m derivations.ledger          # the table and a count by status
    python -m derivations.ledger --json   # every entry with its stated and computed value
    python -m derivations.ledger --csv    # the same as CSV, with the checking chapter's title
"""
import argparse
import csv
import io
import json
import sys
from collections import Counter
from dataclasses import asdict
from functools import lru_cache
from pathlib import Path

import sympy

from .paper import CLAIMS_FILE, KINDS, STATUSES, Claim, claim, claims
from .ledger_display import STATUS_BADGES, Check, Checks, Unchecked, checks, claim_target, format_value, latex_value
from .symbols import NAMESPACE

__all__ = ["Claim", "Check", "Checks", "Unchecked", "claims", "claim", "agrees", "check", "checks", "unchecked", "compute", "verify",
           "status_counts", "ROOT", "entries_with_values", "computed_values", "json_text", "csv_table", "chapter_title",
           "format_value", "latex_value", "claim_target", "STATUS_BADGES", "main", "CLAIMS_FILE", "STATUSES", "KINDS", "CSV_COLUMNS"]

def agrees(entry, computed, given=None):
    """Whether a computed value reproduces the stated one: exactly (sympy), or within the tolerance.

    ``given`` substitutes values for symbols of the stated expression first, for
    a claim stated as a formula with a parameter, e.g. Eq. (7) "with xi = 0".
    A number agrees within its absolute tolerance (|computed - stated| <= tolerance).

    >>> agrees(claim("s22-bcc-precomp-001"), 0.5076), agrees(claim("s22-bcc-precomp-001"), 0.51)
    (True, False)
    """
    stated = entry.value
    if given:
        if entry.kind != "exact":
            raise ValueError(f"{entry.id}: 'given' applies to exact claims only")
        stated = stated.subs({NAMESPACE[str(k)]: v for k, v in given.items()})
    if entry.kind == "exact":
        computed = sympy.sympify(computed)
        if computed.atoms(sympy.Float):
            return False  # an exact claim is reproduced only by an exact value
        return sympy.simplify(computed - stated) == 0
    if entry.kind == "number":
        return abs(float(computed) - stated) <= float(entry.tolerance)
    if entry.kind == "count":
        return int(computed) == computed and int(computed) == stated
    return computed == stated


def check(claim_id, computed, given=None):
    """Assert that ``computed`` reproduces (or, for a claim marked differs, does not reproduce) the stated value.

    ``given``: values of the stated formula's parameters, e.g. {"xi": 0}.
    Returns a :class:`Check`: its ``str`` is the line nbval compares, its display the typeset verdict.

    >>> check("count-bcc-cell", 9).status
    'reproduced'
    """
    entry = claim(claim_id)
    if entry.status not in ("reproduced", "differs"):
        raise AssertionError(f"{claim_id} is marked {entry.status!r} in the ledger: mark it reproduced or differs first")
    ok = agrees(entry, computed, given)
    result = Check.of(entry, computed, given)
    line = result.line()
    if entry.status == "reproduced":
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
    checkable = [c.id for c in entries if c.status in ("reproduced", "differs")]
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


def status_counts():
    """How many claims have each status.

    >>> sum(status_counts().values()) == len(claims())
    True
    """
    counts = Counter(c.status for c in claims().values())
    return {s: counts.get(s, 0) for s in STATUSES}


def entries_with_values(*, values=None):
    """Every entry as a dict with its stated value and, where the package computes it, the computed one.

    ``values``: what :func:`computed_values` returned, to reuse computations already made
    (every claim the package computes must be in it); by default each is computed here.

    >>> rows = entries_with_values(values={i: (0, None) for i in claims()} | {"count-bcc-cell": (9, None)})
    >>> rows[1]["id"], rows[1]["computed"]
    ('count-bcc-cell', '9')
    """
    from .claims import REGISTRY

    out = []
    for entry in claims().values():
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


@lru_cache(maxsize=None)
def chapter_title(notebook, *, root=ROOT):
    """A chapter's title: the first ``# `` heading of its notebook (None while the notebook does not exist).

    >>> chapter_title("notebooks/01-cubic-cells-without-rotation.ipynb").startswith("1. ")
    True
    >>> chapter_title("notebooks/99-not-written.ipynb") is None
    True
    """
    path = Path(root) / notebook
    if not path.exists():
        return None
    for cell in json.loads(path.read_text())["cells"]:
        if cell["cell_type"] == "markdown":
            for line in "".join(cell["source"]).splitlines():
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

    wanted = claims() if ids is None else [claim(i).id for i in ids]
    return {i: compute(i) for i in wanted if i in REGISTRY}


def json_text(*, values=None):
    """The ledger as JSON text, exactly what ``python -m derivations.ledger --json`` prints.

    >>> from derivations.claims import REGISTRY
    >>> json.loads(json_text(values={i: (0, None) for i in REGISTRY}))[0]["id"]  # stand-in values; by default computed
    'count-fcc-cell'
    """
    return json.dumps(entries_with_values(values=values), indent=1) + "\n"


def csv_table(*, values=None, statuses=STATUSES):
    """The ledger (the claims with these statuses) as CSV text, one row a claim, columns ``CSV_COLUMNS``.

    ``stated`` and ``computed`` are plain text as in the JSON (``computed`` empty where the
    package computes nothing); ``chapter`` is the title of the chapter that checks the claim.

    >>> rows = list(csv.DictReader(io.StringIO(csv_table(statuses=("not reproducible here",)))))
    >>> rows[0]["id"], rows[0]["computed"], rows[0]["chapter"][:3]
    ('s3-suiker-voigt', '', '11.')
    """
    from .claims import REGISTRY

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
    parser = argparse.ArgumentParser(prog="python -m derivations.ledger", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    output = parser.add_mutually_exclusive_group()
    output.add_argument("--json", action="store_true", help="print every entry with its stated and computed value")
    output.add_argument("--csv", action="store_true",
                        help="print every entry as CSV: " + ", ".join(CSV_COLUMNS))
    args = parser.parse_args(argv)
    if args.json:
        sys.stdout.write(json_text())
        return 0
    if args.csv:
        sys.stdout.write(csv_table())
        return 0
    width = max(len(i) for i in claims())
    for c in claims().values():
        print(f"{c.id:<{width}}  {c.status:<22}  {format_value(c.value)}")
    print()
    print("  ".join(f"{s}: {n}" for s, n in status_counts().items()), f"(total {len(claims())})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
