"""Exact values written as text (the ledger's ``stated:``), read without running anything.

``sympy.sympify`` evaluates its text as Python: a claims file whose ``stated:`` is
``__import__('os').remove(...)`` would run it. :func:`parse` reads a formula with its own
small grammar instead: Python's ``ast`` parses the text (``mode="eval"``, nothing is
compiled or run) and the tree is walked node by node, each allowed node built into the sympy
expression here, every other one refused with a ``ValueError`` naming it. Allowed are

- numbers written in decimal: ``2``, ``11``, ``0.164``, ``5e-05`` (no ``0x``, ``1_000``, ``1j``);
  in an exact value a decimal is the exact fraction it writes (``0.5`` is 1/2);
- the package's symbols, :data:`derivations.symbols.NAMESPACE` (``K_n``, ``alpha``, ``xi``, ...),
  with their assumptions;
- ``+ - * / **``, unary ``-`` and ``+``, parentheses;
- the functions of :data:`FUNCTIONS` (only ``sqrt``, the one the ledger uses), called with one argument.

Everything else is refused: other names (``__import__``, ``exp``, ``pi``, ``x``), attribute
access, subscripts, calls of anything else, keyword arguments, lambdas, comprehensions, text
in quotes, f-strings, comparisons, any character outside the formula's alphabet (``;``, ``=``,
``:``, ``[``, quotes, newlines). The size is bounded so that no text can make the parse hang:
at most :data:`MAX_LENGTH` characters, :data:`MAX_DEPTH` levels of nesting, exponents that are
numbers of size at most :data:`MAX_POWER`, and powers of powers whose exponents multiply to no
more than it (``10**10**10`` and ``((2*K_n)**99)**99`` are refused, not computed), numbers in the
result of at most :data:`MAX_DIGITS` digits.

>>> parse("(K_n + K_t)/(sqrt(2)*R)")
sqrt(2)*(K_n + K_t)/(2*R)
>>> parse("K_n.__class__")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
ValueError: 'K_n.__class__' uses attribute access (.__class__), which a formula may not: it is written with numbers \
in decimal, the symbols K_n, K_t, R, D, alpha, ..., the operators + - * / ** and parentheses, and sqrt(...)
"""
import ast
import fractions
import re

import sympy

from .symbols import NAMESPACE

__all__ = ["ALLOWED", "FUNCTIONS", "MAX_DEPTH", "MAX_DIGITS", "MAX_LENGTH", "MAX_POWER", "parse"]

#: The functions a formula may call, each with one argument.
FUNCTIONS = {"sqrt": sympy.sqrt}
#: The longest text read (the ledger's longest stated value has about 150 characters).
MAX_LENGTH = 1000
#: The deepest nesting of operations and parentheses.
MAX_DEPTH = 100
#: The largest exponent, and the largest product of the exponents of a power of a power.
MAX_POWER = 100
#: The most digits of a number in the result (``str`` of a longer int is refused by Python itself).
MAX_DIGITS = 1000
#: What a formula is written with, in words (every refusal quotes it).
ALLOWED = ("numbers in decimal, the symbols " + ", ".join(NAMESPACE)
           + ", the operators + - * / ** and parentheses, and " + ", ".join(f"{f}(...)" for f in FUNCTIONS))

_DIGITS_LIMIT = 10 ** MAX_DIGITS
_CHARACTERS = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_ +-*/().")
_DECIMAL = re.compile(r"(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]{1,2})?")
_OPERATORS = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b, ast.Mult: lambda a, b: a * b,
              ast.Div: lambda a, b: a / b}
_SYMBOL = {ast.FloorDiv: "//", ast.Mod: "%", ast.MatMult: "@", ast.BitXor: "^", ast.BitOr: "|", ast.BitAnd: "&",
           ast.LShift: "<<", ast.RShift: ">>"}
#: The constructs a formula may not use, in words, for the refusal.
_REFUSED = {ast.Attribute: "attribute access", ast.Subscript: "a subscript ([...])", ast.Lambda: "a lambda",
            ast.ListComp: "a comprehension", ast.SetComp: "a comprehension", ast.DictComp: "a comprehension",
            ast.GeneratorExp: "a comprehension", ast.JoinedStr: "an f-string", ast.Compare: "a comparison",
            ast.BoolOp: "and/or", ast.IfExp: "if/else", ast.Tuple: "a tuple", ast.List: "a list",
            ast.Dict: "a dict", ast.Set: "a set", ast.Starred: "a starred argument", ast.NamedExpr: "an assignment",
            ast.Await: "await", ast.Yield: "yield", ast.YieldFrom: "yield"}


def _shown(text):
    """The text as a message quotes it: its repr, long ones cut."""
    return repr(text) if len(text) <= 120 else repr(text[:100]) + f"... ({len(text)} characters)"


class _Builder:
    """Walks the tree of one formula, building its sympy expression; refuses what the grammar does not allow."""

    def __init__(self, text, exact):
        self.text, self.exact = text, exact

    def refuse(self, problem):
        raise ValueError(f"{_shown(self.text)} {problem}, which a formula may not: it is written with {ALLOWED}")

    def build(self, node, depth=0):
        """(expression, growth): growth bounds how far powers of powers multiply their exponents."""
        if depth > MAX_DEPTH:
            raise ValueError(f"{_shown(self.text)} is nested more than {MAX_DEPTH} levels deep: write it more simply")
        if isinstance(node, ast.Constant):
            return self.number(node), 1
        if isinstance(node, ast.Name):
            if node.id in NAMESPACE:
                return NAMESPACE[node.id], 1
            if node.id in FUNCTIONS:
                self.refuse(f"names the function {node.id} without calling it")
            self.refuse(f"uses the name {node.id!r}, not one of the package's symbols")
        if isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, (ast.USub, ast.UAdd)):
                self.refuse(f"uses the operator {type(node.op).__name__}")
            value, growth = self.build(node.operand, depth + 1)
            return (-value if isinstance(node.op, ast.USub) else value), growth
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            return self.power(node, depth)
        if isinstance(node, ast.BinOp):
            # a + b - c * d ...: the left spine of + - * / is walked in a loop, so a long sum is not a deep one
            chain = []
            while isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
                chain.append(node)
                node = node.left
            if not chain:
                self.refuse(f"uses the operator {type(node.op).__name__} ({_SYMBOL.get(type(node.op), '?')})")
            value, growth = self.build(node, depth + 1)
            for link in reversed(chain):
                right, more = self.build(link.right, depth + 1)
                value, growth = _OPERATORS[type(link.op)](value, right), max(growth, more)
            return value, growth
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        what = _REFUSED.get(type(node), type(node).__name__)
        if isinstance(node, ast.Attribute):
            what += f" (.{node.attr})"
        self.refuse(f"uses {what}")

    def number(self, node):
        literal = ast.get_source_segment(self.text, node) or ""
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)) or not _DECIMAL.fullmatch(literal):
            kind = "text in quotes" if isinstance(node.value, str) else f"the literal {literal or node.value!r}"
            self.refuse(f"uses {kind} (a number is written in decimal: 2, 0.164, 5e-05)")
        if isinstance(node.value, int):
            return sympy.Integer(int(literal))
        return sympy.Rational(fractions.Fraction(literal)) if self.exact else sympy.Float(literal)

    def power(self, node, depth):
        base, growth = self.build(node.left, depth + 1)
        exponent, _ = self.build(node.right, depth + 1)
        if not (exponent.is_number and exponent.is_real):
            self.refuse(f"raises to the power {exponent}, not a real number")
        size = abs(exponent)
        if size > MAX_POWER:
            problem = f"raises to the power {str(exponent)[:30]}{'...' if len(str(exponent)) > 30 else ''}"
        elif growth * size > MAX_POWER:
            problem = f"raises a power to the power {exponent}: their exponents multiply to {growth * size}"
        else:
            return base ** exponent, max(1, growth * size)
        raise ValueError(f"{_shown(self.text)} {problem}: an exponent may be at most {MAX_POWER} in size, and so may "
                         "the product of the exponents of a power of a power")

    def call(self, node, depth):
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name not in FUNCTIONS:
            shown = name or ast.get_source_segment(self.text, node.func) or "?"
            self.refuse(f"calls {shown}(...), not one of the functions {', '.join(FUNCTIONS)}")
        if node.keywords or len(node.args) != 1 or isinstance(node.args[0], ast.Starred):
            self.refuse(f"calls {name} with other than one plain argument")
        value, growth = self.build(node.args[0], depth + 1)
        return FUNCTIONS[name](value), growth


def parse(text, *, exact=True):
    """The sympy expression a formula writes, read by the grammar of this module (nothing in it runs).

    ``exact``: decimals as the exact fractions they write (``0.5`` is 1/2, as ``sympify(...,
    rational=True)`` reads them); ``exact=False`` reads them as sympy Floats (a statement's
    fitted coefficients). The symbols are the package's own, with their assumptions. Anything
    outside the grammar is a ``ValueError`` naming it and saying what a formula is written with.

    >>> parse("(1 - alpha_star)/(3 + alpha_star)")
    (1 - alpha_star)/(alpha_star + 3)
    >>> parse("0.164*beta*D**3 - 0.143"), parse("0.164*beta*D**3 - 0.143", exact=False)
    (41*D**3*beta/250 - 143/1000, 0.164*D**3*beta - 0.143)
    >>> parse("__import__('os').getcwd()")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: "__import__('os').getcwd()" uses the character "'" (at 11), which a formula may not: it is written with ...
    >>> parse("10**10**10")
    Traceback (most recent call last):
    ...
    ValueError: '10**10**10' raises to the power 10000000000: an exponent may be at most 100 in size, and so may the \
product of the exponents of a power of a power
    """
    if not isinstance(text, str):
        raise ValueError(f"text = {text!r} must be a formula written as text (a str such as "
                         f"'(K_n + K_t)/(sqrt(2)*R)'), not {type(text).__name__}")
    source = text.strip()
    builder = _Builder(source, exact)
    if not source:
        raise ValueError(f"{_shown(text)} is empty: write the value, e.g. '0' or '11/15'")
    if len(source) > MAX_LENGTH:
        raise ValueError(f"{_shown(source)} is longer than {MAX_LENGTH} characters: write it more simply")
    for at, character in enumerate(source):
        if character not in _CHARACTERS:
            builder.refuse(f"uses the character {character!r} (at {at})")
    try:
        tree = ast.parse(source, mode="eval")
    except SyntaxError as error:
        raise ValueError(f"{_shown(source)} does not parse as a formula ({error.msg}, at {error.offset}): "
                         f"it is written with {ALLOWED}") from None
    except (RecursionError, MemoryError):
        raise ValueError(f"{_shown(source)} is nested too deeply to parse: write it more simply") from None
    value = builder.build(tree.body)[0]
    if any(abs(n.p) >= _DIGITS_LIMIT or n.q >= _DIGITS_LIMIT for n in value.atoms(sympy.Rational)) or \
            any(abs(x) >= _DIGITS_LIMIT for x in value.atoms(sympy.Float)):
        raise ValueError(f"{_shown(source)} makes a number of more than {MAX_DIGITS} digits: write it more simply")
    return value
