"""The ledger exported whole: every entry with its stated and computed value, as JSON and as CSV.

The book's ledger page offers both for download, and ``python -m derivations.ledger --json``
and ``--csv`` print them. Every claim is read through the ledger itself
(``derivations.ledger``), so a value replaced there is the value exported.

>>> chapter_title("notebooks/02-fcc-with-rotation.ipynb").startswith("2. ")
True
"""
import csv
import io
import json
import os
from functools import lru_cache
from pathlib import Path

from .. import ledger as core
from ..ledger_display import format_value
from ..paper import STATUSES
from ..validate import InvalidFile

__all__ = ["CSV_COLUMNS", "ROOT", "chapter_title", "computed_values", "csv_table", "json_text"]


ROOT = Path(__file__).resolve().parents[2]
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
    from ..claims import REGISTRY

    wanted = core.claims() if ids is None else [core.claim(i).id for i in core.check_ids(ids)]
    return {i: core.compute(i) for i in wanted if i in REGISTRY}


def json_text(*, values=None, ids=None):
    """The ledger (or the entries of ``ids``) as JSON text, exactly what ``python -m derivations.ledger --json`` prints.

    ``values`` as for :func:`entries_with_values` (a ValueError names the claims it lacks).

    >>> from derivations.claims import REGISTRY
    >>> json.loads(json_text(values={i: (0, None) for i in REGISTRY}))[0]["id"]  # stand-in values; by default computed
    'count-fcc-cell'
    """
    return json.dumps(core.entries_with_values(values=values, ids=ids), indent=1) + "\n"


def csv_table(*, values=None, statuses=STATUSES):
    """The ledger (the claims with these statuses) as CSV text, one row a claim, columns ``CSV_COLUMNS``.

    ``stated`` and ``computed`` are plain text as in the JSON (``computed`` empty where the
    package computes nothing); ``chapter`` is the title of the chapter that checks the claim.

    >>> rows = list(csv.DictReader(io.StringIO(csv_table(statuses=("not reproducible here",)))))
    >>> rows[0]["id"], rows[0]["computed"], rows[0]["chapter"][:3]
    ('s3-suiker-voigt', '', '11.')
    """
    from ..claims import REGISTRY

    if isinstance(statuses, str) or not isinstance(statuses, (list, tuple, set, frozenset)) or \
            any(s not in STATUSES for s in statuses):
        raise ValueError(f"statuses = {statuses!r}: a sequence of {STATUSES} is needed")
    values = core.checked_values(values, [c.id for c in core.claims().values() if c.status in statuses and c.id in REGISTRY])
    out = io.StringIO()
    writer = csv.DictWriter(out, CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for entry in (c for c in core.claims().values() if c.status in statuses):
        computed = ""
        if entry.id in REGISTRY:
            computed = format_value(core.value_of(entry.id, values)[0])
        row = {field: getattr(entry, field) for field in CSV_COLUMNS if hasattr(entry, field)}
        row.update(stated=format_value(entry.value), computed=computed,
                   chapter=chapter_title(entry.notebook) or f"{Path(entry.notebook).stem} (planned)")
        writer.writerow(row)
    return out.getvalue()
