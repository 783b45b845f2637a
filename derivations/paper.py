"""The paper's statements as the ledger records them: ``data/claims.yaml``, read and validated.

Each entry says where the paper states a number or a checkable statement,
what it states, with which tolerance, and whether the book reproduces it.
This module only reads the file: ``derivations.ledger`` compares the entries
with the package's computations, and ``derivations.claims`` (which computes
them) reads from here the few stated values the paper itself uses as inputs,
so that nothing that computes a claim depends on the ledger.

The file ends with the line ``# end of the ledger: N entries``; a file cut short (or
with entries lost or added by hand without the count) fails that check, and every
field of every entry is checked for its type on load (:class:`validate.InvalidFile`
naming the file and the entry).

Nothing in the file runs. It is read as strict YAML (:func:`read_yaml`: a key given twice,
YAML 1.1's surprises such as ``yes`` or ``014``, anchors and tags are errors naming the
line), and an exact ``stated:`` value is read by :func:`derivations.exact_text.parse`, a
grammar of numbers, the package's symbols and arithmetic, never by ``sympy.sympify`` (which
evaluates its text as Python).

>>> claim("count-bcc-cell").value
9
"""
import math
import numbers
import os
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import sympy
import yaml

from .exact_text import parse
from .validate import InvalidFile

__all__ = ["CLAIMS_FILE", "END_MARKER", "FIELDS", "OPTIONAL_FIELDS", "KINDS", "STATUSES", "CHECKED_STATUSES", "Claim", "claim", "claims",
           "end_marker", "read_yaml"]

CLAIMS_FILE = Path(__file__).with_name("data") / "claims.yaml"
#: The repository root: the notebooks of the package's own claims.yaml are named relative to it.
_REPOSITORY = Path(__file__).resolve().parents[1]
#: reproduced: the check could fail and does not; by construction: the value is compared and agrees, but the
#: check cannot fail (it counts our own inputs or compares a value with one derived from itself; the reason says
#: why); differs: the computation disagrees; not reproducible here / pending: not computed (with the reason);
#: not comparable: a published statement (chapter 13's) about a regime or a quantity our data do not cover.
STATUSES = ("reproduced", "by construction", "differs", "not reproducible here", "not comparable", "pending")
#: The statuses whose claims the package computes and the chapters check.
CHECKED_STATUSES = ("reproduced", "by construction", "differs")
KINDS = ("exact", "number", "count", "claim")
FIELDS = ("id", "where", "statement", "kind", "stated", "tolerance", "status", "reason", "notebook")
#: Optional fields, each written right after the field it typesets: the same text as MyST Markdown with its
#: mathematics in ``$...$`` (``statement: C1 = (K_n + K_t)/(sqrt(2) R)``, ``statement_tex: $C_1 = ...$``), which the
#: book shows in place of the plain text; the plain ``statement`` and ``reason`` stay what the command line prints.
OPTIONAL_FIELDS = {"statement_tex": "statement", "reason_tex": "reason"}
#: The last line of the file: ``# end of the ledger: N entries`` (N the number of entries).
END_MARKER = re.compile(r"# end of the ledger: (\d+) entries")


def end_marker(count):
    """The closing line of a ledger file of ``count`` entries.

    >>> end_marker(181)
    '# end of the ledger: 181 entries'
    """
    return f"# end of the ledger: {count} entries"


@dataclass(frozen=True)
class Claim:
    """One stated number or checkable statement of the paper (an entry of ``data/claims.yaml``).

    >>> c = claim("eq7-bcc-xi")
    >>> c.kind, c.value, c.status
    ('exact', 0, 'reproduced')
    """

    id: str
    where: str
    statement: str
    kind: str
    stated: object
    tolerance: float
    status: str
    reason: str
    notebook: str
    statement_tex: str = ""  # optional: the statement as MyST with its mathematics typeset ("" if plain text serves)
    reason_tex: str = ""     # optional: the reason, likewise

    @property
    def value(self):
        """The stated value: a sympy expression (exact, read by ``exact_text.parse``), float (number), int (count)
        or the claim itself."""
        if self.kind == "exact":
            try:
                return parse(str(self.stated))
            except ValueError as error:
                raise ValueError(f"{self.id}: the exact stated value {error}") from None
        if self.kind == "number":
            return float(self.stated)
        if self.kind == "count":
            return int(self.stated)
        return self.stated


class _Refused(yaml.YAMLError):
    """A claims file's YAML that strict reading refuses: ``line`` (1-based) and what is wrong there."""

    def __init__(self, mark, problem):
        self.line, self.problem = mark.line + 1, problem
        super().__init__(f"line {self.line}: {problem}")


_REFUSED_TAG = "tag:granular-rotation-book:refused"
#: Plain scalars YAML 1.1 (PyYAML's safe_load) and YAML 1.2 read differently, or that no field of the ledger can
#: hold: each is refused with what it would have meant and how to write it.
_SURPRISES = (
    (re.compile(r"(?:yes|Yes|YES|no|No|NO|on|On|ON|off|Off|OFF)\Z"),
     "is a truth value in YAML 1.1 but text in YAML 1.2: write true or false, or quote it for the word"),
    (re.compile(r"[-+]?0[xXoObB][0-9a-fA-F_]*\Z"),
     "is a hexadecimal, octal or binary number: write it in decimal, or quote it for text"),
    (re.compile(r"[-+]?0[0-9_]+(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)?\Z"),
     "has a leading zero (YAML 1.1 reads 014 as the octal 12, YAML 1.2 as 14): write it without, or quote it for text"),
    (re.compile(r"[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?\Z"),
     "is a base-60 number in YAML 1.1 (1:30 is 90) and text in YAML 1.2: write the number in decimal, or quote it "
     "for text"),
    (re.compile(r"[-+]?\.?[0-9][0-9_.]*_[0-9_.]*(?:[eE][-+]?[0-9]+)?\Z"),
     "is a number with underscores (YAML 1.1 reads 1_000 as 1000, YAML 1.2 as text): write it without, or quote it "
     "for text"),
    (re.compile(r"(?:[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))\Z"),
     "is not a finite number: every number of the ledger must be a finite number (quote it for text)"),
)


class _StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader, made strict for the claims file (see :func:`read_yaml` for what and why)."""

    def compose_node(self, parent, index):
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent) or event.anchor is not None:
            raise _Refused(event.start_mark, "an anchor or alias (&name, *name): write each value out where it is used")
        if getattr(event, "tag", None) not in (None, "!"):
            raise _Refused(event.start_mark, f"the tag {event.tag!r}: a value of the ledger is plain YAML, untagged")
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                hash(key)
            except TypeError:  # an unhashable key: the safe loader's own error names it
                break
            if key in seen:
                raise _Refused(key_node.start_mark, f"the key {key!r} appears twice in one mapping (first on line "
                                                    f"{seen[key]}): a second one would replace the first; keep one")
            seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)

    def construct_int(self, node):
        if len(node.value.lstrip("+-")) > 100:
            raise _Refused(node.start_mark, f"{node.value[:20]!r}... is a whole number of more than 100 digits")
        return int(node.value)

    def construct_float(self, node):
        value = float(node.value)
        if not math.isfinite(value):
            raise _Refused(node.start_mark, f"{node.value!r} is beyond the floats (it reads as infinity): every number "
                                            "of the ledger must be a finite number")
        return value

    def construct_refused(self, node):
        problem = next(text for pattern, text in _SURPRISES if pattern.match(node.value))
        raise _Refused(node.start_mark, f"{node.value!r} {problem}")


# YAML 1.2's core schema, and nothing else, read from plain scalars: null, true/false, decimal ints and floats. The
# rest stays text (dates, '=', '<<'), except YAML 1.1's surprises above, which are refused.
_StrictLoader.yaml_implicit_resolvers = {}
for _tag, _pattern in (
        (_REFUSED_TAG, "|".join(f"(?:{p.pattern})" for p, _ in _SURPRISES)),
        ("tag:yaml.org,2002:null", r"(?:~|null|Null|NULL|)\Z"),
        ("tag:yaml.org,2002:bool", r"(?:true|True|TRUE|false|False|FALSE)\Z"),
        ("tag:yaml.org,2002:int", r"[-+]?(?:0|[1-9][0-9]*)\Z"),
        ("tag:yaml.org,2002:float", r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?\Z")):
    _StrictLoader.add_implicit_resolver(_tag, re.compile(_pattern), None)
_StrictLoader.add_constructor(_REFUSED_TAG, _StrictLoader.construct_refused)
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _StrictLoader.construct_int)
_StrictLoader.add_constructor("tag:yaml.org,2002:float", _StrictLoader.construct_float)


def read_yaml(text, *, path="<text>"):
    r"""The data of a claims file's YAML ``text``, read strictly: ``validate.InvalidFile`` naming ``path`` and the line.

    Strict, because a claims file is written by hand and PyYAML's ``safe_load`` reads YAML 1.1, which
    quietly turns some values into others:

    - a key given twice in one mapping (anywhere in the file) is an error: the second would silently
      replace the first;
    - only YAML 1.2's core forms are read as other than text: ``null``/``~``, ``true``/``false``, decimal
      ints (``14``, ``-3``) and floats (``0.733``, ``5.0e-05``, ``1e-3``, which YAML 1.1 leaves as text);
    - forms YAML 1.1 reads as something else than YAML 1.2, or no field of the ledger can hold, are
      refused, where they stand unquoted: ``yes``/``no``/``on``/``off`` (truth values in 1.1, words in
      1.2), a leading zero (``014``, octal 12 in 1.1), ``0x``/``0o``/``0b`` numbers, base 60 (``1:30``),
      underscores (``1_000``), ``.inf`` and ``.nan`` (every number of the ledger is finite), and a number
      too long for a float or an int (``1e999``, 101 digits). Quoted, each is text, which a field that
      needs a number refuses;
    - anchors, aliases and tags (``&a``, ``*a``, ``!!int``) are refused: every value is written where it is used;
    - other plain text stays text (a date such as 2002-12-14 is not turned into a ``datetime.date``).

    The committed ``claims.yaml`` reads the same as under ``yaml.safe_load`` (the tests check it).

    >>> read_yaml("- id: a\n  stated: 0.5\n  ok: true\n")
    [{'id': 'a', 'stated': 0.5, 'ok': True}]
    >>> read_yaml("id: a\nstated: yes\n", path="claims.yaml")
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: claims.yaml: line 2: 'yes' is a truth value in YAML 1.1 but text in YAML 1.2: write true or false, or quote it for the word
    >>> read_yaml("id: a\nid: b\n")
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: <text>: line 2: the key 'id' appears twice in one mapping (first on line 1): a second one would replace the first; keep one
    """
    if not isinstance(text, str):
        raise ValueError(f"text = {text!r} must be the file's text (a str), not {type(text).__name__}")
    if not isinstance(path, (str, os.PathLike)) or not isinstance(os.fspath(path), str):
        raise ValueError(f"path = {path!r} must be the path the text was read from (str or pathlib.Path), "
                         "for the messages")
    try:
        return yaml.load(text, Loader=_StrictLoader)
    except _Refused as error:
        raise InvalidFile(path, str(error)) from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        raise InvalidFile(path, f"{where}is not valid YAML ({' '.join(str(error).split())})") from None


def _real(value):
    """A number of the file (an int or a float, not a bool) as a float; None if it is not one.

    Text is not a number here: :func:`read_yaml` reads every decimal number as one (1e-3 included),
    so a number in quotes in the file is an error, not a number read from text.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return None
    return float(value)


def _quoted(value):
    """A hint for a number written in quotes."""
    return " (text: write the number without quotes)" if isinstance(value, str) else ""


def _entry_problem(entry, position, seen):
    """What is wrong with one entry of the file (None if nothing)."""
    if not isinstance(entry, dict):
        return f"entry {position} is a {type(entry).__name__}, not a mapping with the keys {FIELDS}"
    name = f"entry {position} ({entry.get('id')!r})"
    keys = tuple(entry)
    expected = tuple(k for field in FIELDS
                     for k in (field, *(o for o, after in OPTIONAL_FIELDS.items() if after == field and o in entry)))
    if keys != expected:
        return (f"{name} has keys {keys}; expected {FIELDS}, in that order (optionally "
                + ", ".join(f"{o} right after {after}" for o, after in OPTIONAL_FIELDS.items()) + ")")
    if not (isinstance(entry["id"], str) and re.fullmatch(r"[A-Za-z0-9-]+", entry["id"])):
        return f"{name}: id must be text of letters, digits and hyphens"
    if entry["id"] in seen:
        return f"{name}: the id {entry['id']!r} appears twice (also entry {seen[entry['id']]})"
    for field in ("where", "statement", "notebook"):
        if not (isinstance(entry[field], str) and entry[field].strip()):
            return f"{name}: {field} must be non-empty text, got {entry[field]!r}"
    for field in OPTIONAL_FIELDS:
        if field in entry:
            text = entry[field]
            if not (isinstance(text, str) and text.strip()):
                return f"{name}: {field} must be non-empty text (MyST with $...$ maths), got {text!r}"
            if len(re.findall(r"(?<!\\)\$", text)) % 2:
                return f"{name}: {field} has an unmatched $ (maths opens and closes with $): {text!r}"
            if field == "reason_tex" and not entry["reason"].strip():
                return f"{name}: reason_tex typesets the reason, which is empty"
    if not isinstance(entry["reason"], str):
        return f"{name}: reason must be text ('' for none), got {entry['reason']!r}"
    if not re.fullmatch(r"notebooks/\d\d-[A-Za-z0-9-]+\.ipynb", entry["notebook"]):
        return f"{name}: notebook must be a path notebooks/NN-name.ipynb, got {entry['notebook']!r}"
    kind, stated, status = entry["kind"], entry["stated"], entry["status"]
    if kind not in KINDS:
        return f"{name}: kind {kind!r} is not one of {KINDS}"
    if status not in STATUSES:
        return f"{name}: status {status!r} is not one of {STATUSES}"
    tolerance = _real(entry["tolerance"])
    if tolerance is None or not (math.isfinite(tolerance) and tolerance >= 0):
        written = entry["tolerance"]
        return f"{name}: tolerance must be a finite number >= 0, got {written!r}{_quoted(written)}"
    if kind == "number":
        x = _real(stated)
        if x is None or not math.isfinite(x):
            return f"{name}: a number's stated value must be a finite number, got {stated!r}{_quoted(stated)}"
        if not tolerance > 0:
            return f"{name}: a number needs a positive tolerance, got {entry['tolerance']!r}"
    elif kind == "count":
        if isinstance(stated, bool) or not isinstance(stated, int):
            return f"{name}: a count's stated value must be a whole number, got {stated!r}{_quoted(stated)}"
    elif kind == "exact":
        if isinstance(stated, bool) or not isinstance(stated, (str, int, float)):
            return f"{name}: an exact stated value must be a sympy expression as text, got {stated!r}"
        try:
            value = parse(str(stated))
        except ValueError as error:
            return f"{name}: the exact stated value {error}"
        if value.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo):
            return f"{name}: the exact stated value {stated!r} is not finite"
    elif not (stated is True or stated is False or (isinstance(stated, str) and stated.strip())):
        return f"{name}: a claim's stated value must be true, false or non-empty text, got {stated!r}"
    if status != "reproduced" and not entry["reason"].strip():
        return f"{name} is {status!r} and needs a reason"
    return None


def claims(path=CLAIMS_FILE, /):
    """All claims by id, in the order of the file, each entry validated (``validate.InvalidFile`` naming the file).

    ``path``: a claims file (str or ``pathlib.Path``), by default the package's own; given by position
    only (``claims(path)``), as the file a call reads rather than an option of it. Each file is read once.

    >>> len(claims()) == int(END_MARKER.fullmatch(CLAIMS_FILE.read_text().rstrip().splitlines()[-1]).group(1))
    True
    >>> claims(123)
    Traceback (most recent call last):
    ...
    ValueError: path = 123 must be the path of a claims file (str or pathlib.Path), e.g. paper.CLAIMS_FILE
    """
    if not isinstance(path, (str, os.PathLike)) or not isinstance(os.fspath(path), str) or not os.fspath(path):
        raise ValueError(f"path = {path!r} must be the path of a claims file (str or pathlib.Path), "
                         "e.g. paper.CLAIMS_FILE")
    return _claims(Path(path))


@lru_cache(maxsize=None)
def _claims(path):
    """The claims of the file at ``path`` (a Path), read once."""
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise InvalidFile(path, f"cannot be read as text ({error})") from None
    lines = text.rstrip().splitlines()
    marker = END_MARKER.fullmatch(lines[-1].strip()) if lines else None
    if marker is None:
        raise InvalidFile(path, f"the last line is not '{end_marker('N')}': the file is truncated or was "
                                "cut short (restore it from git)")
    entries = read_yaml(text, path=path)
    if not isinstance(entries, list):
        raise InvalidFile(path, f"must hold a list of entries, got {type(entries).__name__}")
    if len(entries) != int(marker.group(1)):
        raise InvalidFile(path, f"holds {len(entries)} entries but its last line declares {marker.group(1)}: "
                                "entries were lost or added without updating the count")
    own = path.resolve() == CLAIMS_FILE.resolve()  # the package's own ledger: its notebooks are in the repository
    out, seen = {}, {}
    for position, entry in enumerate(entries):
        problem = _entry_problem(entry, position, seen)
        if problem is None and own and not (_REPOSITORY / entry["notebook"]).is_file():
            problem = f"entry {position} ({entry['id']!r}): notebook {entry['notebook']!r} does not exist in {_REPOSITORY}"
        if problem:
            raise InvalidFile(path, problem)
        seen[entry["id"]] = position
        out[entry["id"]] = Claim(**entry)
    return out


claims.cache_clear = _claims.cache_clear  # forget the files read (a test that edits one)


def claim(claim_id):
    """The claim with this id (KeyError naming it if the ledger has none; ValueError if it is not text).

    >>> claim("count-fcc-2").value
    63
    >>> claim(63)
    Traceback (most recent call last):
    ...
    ValueError: claim_id = 63 must be a claim id: text such as 'count-fcc-cell', not int
    """
    if not isinstance(claim_id, str):
        raise ValueError(f"claim_id = {claim_id!r} must be a claim id: text such as 'count-fcc-cell', "
                         f"not {type(claim_id).__name__}")
    try:
        return claims()[claim_id]
    except KeyError:
        raise KeyError(f"no claim {claim_id!r} in the ledger {CLAIMS_FILE.name}") from None
