"""The ledger's computed values written as JSON text and read back, without running anything.

The test command computes every claim once and hands the values to the book
build, which shows them on the ledger page. They travel as JSON, never as a
pickle (unpickling runs whatever the file says): each value is tagged with its
kind, and an exact one is written as its expression tree (``sympy.srepr``:
``Mul(Integer(-1), Symbol('alpha', nonnegative=True))``), read back by a
grammar of its own on Python's ``ast`` that knows six constructors (``Add``,
``Mul``, ``Pow``, ``Integer``, ``Rational``, and ``Symbol`` for the
package's own symbols), so that the page typesets the very expression the
claim computed; nothing in the text is run, and a tree that does not print
back as the text it came from is refused. A file that is not exactly this is
refused, naming the file and the entry.

>>> import sympy
>>> from derivations.symbols import K_n, R
>>> values = {"eq-x": (sympy.sqrt(2) * K_n / R, {"xi": sympy.Rational(4, 5)}), "count": (14, None)}
>>> load_values(dump_values(values), where="values.json") == values
True
"""
import ast
import json
import math

import sympy

from . import validate
from .symbols import NAMESPACE

__all__ = ["KINDS", "MAX_DEPTH", "MAX_TREE", "dump_values", "load_values", "read_tree"]

#: How each kind of value is written: {"bool": true}, {"int": 14}, {"float": 0.73}, {"text": "..."},
#: {"exact": "Mul(Integer(14), Symbol('K_n', positive=True))"} (an expression tree, ``sympy.srepr``).
KINDS = ("bool", "int", "float", "text", "exact")
#: The longest expression tree read, and its deepest nesting.
MAX_TREE, MAX_DEPTH = 20_000, 60
_OPERATIONS = {"Add": sympy.Add, "Mul": sympy.Mul, "Pow": sympy.Pow}
_SYMBOL_CLASSES = {type(s).__name__ for s in NAMESPACE.values()}  # Symbol, and symbols.py's starred symbol class


def read_tree(text):
    """The sympy expression whose ``sympy.srepr`` is ``text``, built node by node (nothing in the text runs).

    >>> read_tree("Pow(Integer(2), Rational(1, 2))")
    sqrt(2)
    >>> read_tree("Symbol('x')")
    Traceback (most recent call last):
    ...
    ValueError: Symbol('x') is not one of the package's symbols (derivations.symbols)
    """
    if not isinstance(text, str) or len(text) > MAX_TREE:
        raise ValueError(f"an expression tree is a text of at most {MAX_TREE} characters")
    try:
        tree = ast.parse(text, mode="eval").body
    except (SyntaxError, RecursionError, MemoryError):
        raise ValueError(f"{text[:60]!r} is not an expression tree (sympy.srepr)") from None
    value = _build(tree, text, 0)
    if sympy.srepr(value) != text:
        raise ValueError(f"{text[:60]!r} does not print back as itself: not a tree sympy.srepr wrote")
    return value


def _literal(node):
    """The value of a literal argument (a number, -number or a string), else None."""
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and isinstance(node.operand, ast.Constant) \
            and type(node.operand.value) is int:
        return -node.operand.value
    return node.value if isinstance(node, ast.Constant) else None


def _build(node, text, depth):
    def refuse():
        raise ValueError(f"{ast.get_source_segment(text, node) or text[:60]!r} is not allowed in an expression tree: "
                         "only Add, Mul, Pow, Integer, Rational and the package's Symbols, with literal arguments")

    if depth > MAX_DEPTH or not isinstance(node, ast.Call) or not isinstance(node.func, ast.Name):
        refuse()
    name, args = node.func.id, node.args
    literal = [_literal(a) for a in args]
    if name in _OPERATIONS and not node.keywords and len(args) >= 2:
        return _OPERATIONS[name](*(_build(a, text, depth + 1) for a in args))
    if name == "Integer" and len(args) == 1 and not node.keywords and type(literal[0]) is int \
            and abs(literal[0]) < 10 ** 100:
        return sympy.Integer(literal[0])
    if name == "Rational" and len(args) == 2 and not node.keywords and all(type(v) is int and abs(v) < 10 ** 100
                                                                          for v in literal):
        return sympy.Rational(*literal)
    if name in _SYMBOL_CLASSES and len(args) == 1 and isinstance(literal[0], str):
        symbol = NAMESPACE.get(literal[0])
        if symbol is None or type(symbol).__name__ != name:
            raise ValueError(f"{name}({literal[0]!r}) is not one of the package's symbols (derivations.symbols)")
        return symbol  # its assumptions are checked by the print-back of read_tree
    refuse()


def _encode(value, claim_id):
    if isinstance(value, bool):
        return {"bool": value}
    if isinstance(value, int):
        return {"int": value}
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"{claim_id}: the value {value!r} is not finite: JSON cannot hold it")
        return {"float": value}
    if isinstance(value, str):
        return {"text": value}
    if isinstance(value, sympy.Basic):
        text = sympy.srepr(value)
        try:
            read_tree(text)
        except ValueError as error:
            raise ValueError(f"{claim_id}: the exact value {value} cannot be written: {error}") from None
        return {"exact": text}
    raise ValueError(f"{claim_id}: a value of type {type(value).__name__} ({value!r:.60}) is not one the ledger "
                     f"writes (allowed: {', '.join(KINDS)})")


def dump_values(values):
    """``values`` ({claim id: (value, given)}, as ``ledger.computed_values`` returns) as JSON text.

    >>> dump_values({"count-fcc-cell": (14, None)})
    '{"count-fcc-cell": {"value": {"int": 14}, "given": null}}'
    """
    if not isinstance(values, dict):
        raise ValueError(f"values: expected {{claim id: (value, given)}}, got {type(values).__name__}")
    out = {}
    for claim_id, pair in values.items():
        if not (isinstance(claim_id, str) and isinstance(pair, tuple) and len(pair) == 2):
            raise ValueError(f"values[{claim_id!r}]: expected a claim id with a (value, given) pair")
        value, given = pair
        if given is not None and not (isinstance(given, dict) and all(isinstance(k, str) for k in given)):
            raise ValueError(f"{claim_id}: given must be None or {{parameter name: value}}, got {given!r:.60}")
        out[claim_id] = {"value": _encode(value, claim_id),
                         "given": None if given is None else {k: _encode(v, claim_id) for k, v in given.items()}}
    return json.dumps(out)


def _decode(entry, where, claim_id):
    problem = f"{claim_id}: expected one of {{{', '.join(f'{k!r}: ...' for k in KINDS)}}}, got {entry!r:.80}"
    if not (isinstance(entry, dict) and len(entry) == 1):
        raise validate.InvalidFile(where, problem)
    (kind, raw), = entry.items()
    types = {"bool": (bool,), "int": (int,), "float": (float, int), "text": (str,), "exact": (str,)}
    if kind not in types or not isinstance(raw, types[kind]) or (kind in ("int", "float") and isinstance(raw, bool)):
        raise validate.InvalidFile(where, problem)
    if kind == "float":
        if not math.isfinite(raw):
            raise validate.InvalidFile(where, f"{claim_id}: the float {raw!r} is not finite")
        return float(raw)
    if kind == "exact":
        try:
            return read_tree(raw)
        except ValueError as error:
            raise validate.InvalidFile(where, f"{claim_id}: {error}") from None
    return raw


def load_values(text, *, where):
    """The {claim id: (value, given)} that ``dump_values`` wrote, checked entry by entry (``where``: the file's name).

    >>> load_values('{"x": {"value": {"exact": "Rational(11, 15)"}, "given": null}}', where="v.json")
    {'x': (11/15, None)}
    >>> load_values('{"x": {"value": {"exact": "__import__(1)"}, "given": null}}', where="v.json")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: v.json: x: '__import__(1)' is not allowed in an expression tree: ...
    """
    def strict(pairs):
        keys = [k for k, _ in pairs]
        if len(set(keys)) != len(keys):
            raise validate.InvalidFile(where, f"the key {next(k for k in keys if keys.count(k) > 1)!r} appears twice")
        return dict(pairs)

    try:
        raw = json.loads(text, object_pairs_hook=strict, parse_constant=lambda c: float(c))
    except json.JSONDecodeError as error:
        raise validate.InvalidFile(where, f"not JSON ({error.msg}, line {error.lineno})") from None
    if not isinstance(raw, dict):
        raise validate.InvalidFile(where, "expected {claim id: {\"value\": ..., \"given\": ...}}")
    out = {}
    for claim_id, entry in raw.items():
        if not (isinstance(entry, dict) and set(entry) == {"value", "given"}):
            raise validate.InvalidFile(where, f"{claim_id}: expected {{\"value\": ..., \"given\": ...}}")
        given = entry["given"]
        if given is not None and not isinstance(given, dict):
            raise validate.InvalidFile(where, f"{claim_id}: given must be null or {{parameter: value}}")
        out[claim_id] = (_decode(entry["value"], where, claim_id),
                         None if given is None else {k: _decode(v, where, claim_id) for k, v in given.items()})
    return out
