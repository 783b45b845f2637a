"""Nothing in a claims file runs (issue 26): exact values are read by exact_text's grammar, never by sympify.

Every known way out of an expression evaluator is written into a copy of the ledger as an exact claim's
stated value, and each is refused naming the claim; nothing it would have done happens. The committed
ledger's values read exactly as sympify read them before.
"""
import dataclasses
import json
import time

import pytest
import sympy

from derivations import exact_text, ledger, ledger_display, paper
from derivations.symbols import NAMESPACE, alpha, alpha_star
from derivations.validate import InvalidFile

CLAIMS = paper.claims()
TARGET = "eq1-fcc-C1"  # an exact claim; its stated line is replaced by each escape
STATED_LINE = "  stated: (K_n + K_t)/(sqrt(2)*R)\n"


def escapes(marker):
    """Texts that evaluate Python if sympify reads them; the first ones would create the file ``marker``."""
    touch = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    return [
        f"{touch} or K_n",  # the example
        f"K_n + {touch}",
        f"exec({touch!r})",
        f"eval({touch!r})",
        f"(lambda: {touch})()",
        "K_n.__class__",  # attribute access
        "K_n.__class__.__mro__[-1].__subclasses__()",
        "().__class__.__bases__[0].__subclasses__()",
        "lambda: 0",
        "lambda x: x",
        "exp(1)",  # a call of a function outside the allow-list
        "Symbol('x')",
        "sympify('K_n')",
        "open('/etc/passwd')",
        "getattr(K_n, 'func')",
        "(K_n)(2)",
        "sqrt(K_n, evaluate=False)",  # a keyword argument of the allowed function
        "[x for x in (K_n, K_t)]",  # comprehensions
        "sum(x for x in (K_n,))",
        "{K_n: 1}",
        "K_n[0]",  # a subscript
        "f'{K_n}'",  # an f-string
        "'K_n'",
        "10**10**10",  # a power that would never finish
        "2**2**2**2**2",
        "((2*K_n)**99)**99",
        "1e99**100",
        "9**(9**9)",
        "import os",  # Python statements
        "K_n; import os",
        "K_n\nimport os",
        "K_n = 1",
        "del K_n",
        "(x := K_n)",
        "K_n if K_t else 0",
        "K_n < K_t",
        "not K_n",
        "K_n // 2",
        "x",  # a name outside the package's symbols
        "pi",
        "E",
        "I",
        "oo",
        "__builtins__",
        "0x10",  # numbers in other than decimal
        "1_000",
        "1j",
        "K_n^2",  # sympify's xor-as-power
        "ＫＮ",  # fullwidth letters: not ASCII
        "-(" * 150 + "K_n" + ")" * 150,  # nesting beyond the limit
        "(" * 250 + "K_n" + ")" * 250,  # beyond Python's parser
        "-" * 300 + "K_n",
        "K_n + " * 200 + "K_n",  # longer than the limit
    ]


def committed_exact_entries():
    return [c for c in CLAIMS.values() if c.kind == "exact"]


def one_entry_ledger(text, claim_id):
    """The ledger file ``text`` cut down to the entry of ``claim_id`` and its end line (reading the whole ledger takes
    a second: once for the first escape, in the whole file, is enough to show the file's other entries change nothing)."""
    blocks = text.split("\n\n- id: ")
    (block,) = [b for b in blocks[1:] if b.startswith(claim_id + "\n")]
    return "- id: " + block.split("\n\n# end of the ledger")[0].rstrip("\n") + "\n\n" + paper.end_marker(1) + "\n"


def test_every_escape_written_into_a_claims_file_is_refused_naming_the_claim(tmp_path):
    marker = tmp_path / "ran"
    whole = paper.CLAIMS_FILE.read_text()
    assert whole.count(STATED_LINE) == 1
    one = one_entry_ledger(whole, TARGET)
    (tmp_path / "unchanged.yaml").write_text(one)
    assert list(paper.claims(tmp_path / "unchanged.yaml")) == [TARGET]  # as it stands, the cut ledger reads
    for n, escape in enumerate(escapes(marker)):
        text = whole if n == 0 else one
        copy = tmp_path / "claims.yaml"
        copy.write_text(text.replace(STATED_LINE, f"  stated: {json.dumps(escape)}\n"))
        started = time.perf_counter()
        with pytest.raises(InvalidFile, match=rf"claims\.yaml: entry \d+ \('{TARGET}'\): the exact stated value "):
            paper.claims(copy)
        assert time.perf_counter() - started < 5, f"{escape!r} took {time.perf_counter() - started:.1f} s to refuse"
        paper.claims.cache_clear()
        assert not marker.exists(), f"{escape!r} ran"


def test_every_escape_is_refused_by_a_claim_built_by_hand_by_the_ledger_and_by_the_display(tmp_path):
    marker = tmp_path / "ran"
    entry = CLAIMS[TARGET]
    for escape in escapes(marker):
        with pytest.raises(ValueError, match=rf"^{TARGET}: the exact stated value "):
            dataclasses.replace(entry, stated=escape).value
        with pytest.raises(ValueError, match=rf"^{TARGET}: computed value "):
            ledger.agrees(entry, escape)
        with pytest.raises(ValueError, match=r"^s21-eq4star: given\['alpha_star'\] = "):
            ledger.agrees(CLAIMS["s21-eq4star"], 0, {"alpha_star": escape})
        ledger_display.latex_value(f"xi = {escape}")  # a claim stated as equations in words is typeset
        assert not marker.exists(), f"{escape!r} ran"
    assert ledger_display.latex_value(f"xi = {escapes(marker)[0]}").startswith(r"\text{")  # as words


def test_text_inside_a_list_a_tuple_a_dict_a_set_or_an_array_is_not_read(tmp_path):
    import numpy as np

    marker = tmp_path / "ran"
    touch = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    for value in ([touch], (touch,), np.array([touch]), np.array(touch), {touch: 1}, {touch}, (1, (touch,))):
        with pytest.raises(ValueError, match=r"(?s)^eq3-sc-C2: computed value .* is not a number, a sympy expression"):
            ledger.agrees(CLAIMS["eq3-sc-C2"], value)
    assert not marker.exists()


def test_every_committed_exact_value_reads_as_sympify_read_it():
    entries = committed_exact_entries()
    assert len(entries) > 80
    for entry in entries:  # sympify only on the committed file's own text, which the repository vouches for
        before = sympy.sympify(str(entry.stated), locals=NAMESPACE, rational=True)
        assert sympy.srepr(exact_text.parse(str(entry.stated))) == sympy.srepr(before), entry.id
        assert entry.value == before, entry.id


def test_every_committed_statement_in_equations_typesets_as_before():
    statements = [c.stated for c in CLAIMS.values() if c.kind == "claim" and isinstance(c.stated, str)
                  and " = " in c.stated]
    assert statements  # 'xi = 1: alpha_star = alpha; ...' and Eq. (20)'s fit
    for statement in statements:
        for side in (s for part in statement.split("; ") for clause in part.split(": ") for s in clause.split(" = ")):
            before = sympy.sympify(side, locals=NAMESPACE)
            assert sympy.srepr(exact_text.parse(side, exact=False)) == sympy.srepr(before), side
    assert ledger_display.latex_value("xi = 0.164*beta*D**3 - 0.143") == r"\xi = 0.164 D^{3} \beta - 0.143"


@pytest.mark.parametrize("text, value", [
    ("11/15", sympy.Rational(11, 15)),
    ("(1/2)*K_t/(4*R)", NAMESPACE["K_t"] / (8 * NAMESPACE["R"])),
    ("-2**2", -4),
    ("0.5", sympy.Rational(1, 2)),
    ("5.0e-05", sympy.Rational(1, 20000)),
    (".5 + 1.", sympy.Rational(3, 2)),
    ("  +alpha  ", alpha),
    ("alpha_star**(1/2)", sympy.sqrt(alpha_star)),
    ("sqrt(sqrt(16))", 2),
    ("2**-100", sympy.Rational(1, 2**100)),
    ("2**100", 2**100),
    ("(K_n**10)**10", NAMESPACE["K_n"] ** 100),
    ("+".join(["K_n"] * 240), 240 * NAMESPACE["K_n"]),  # a long sum is not a deep one
])
def test_the_grammar_reads_numbers_symbols_arithmetic_and_sqrt(text, value):
    assert exact_text.parse(text) == value


def test_a_parsed_symbol_is_the_packages_own_with_its_assumptions():
    assert exact_text.parse("alpha") is alpha and exact_text.parse("alpha").is_nonnegative
    assert exact_text.parse("alpha_star") is alpha_star


@pytest.mark.parametrize("text, message", [
    ("K_n.__class__", r"uses attribute access \(\.__class__\)"),
    ("exp(1)", r"calls exp\(\.\.\.\), not one of the functions sqrt"),
    ("sqrt()", "calls sqrt with other than one plain argument"),
    ("sqrt", "names the function sqrt without calling it"),
    ("x", "uses the name 'x', not one of the package's symbols"),
    ("K_n[0]", r"uses the character '\['"),
    ("K_n // 2", r"uses the operator FloorDiv \(//\)"),
    ("K_n**K_t", "raises to the power K_t, not a real number"),
    ("10**10**10", "raises to the power 10000000000: an exponent may be at most 100 in size"),
    ("(2**10)**11", "raises a power to the power 11: their exponents multiply to 110"),
    ("0x10", r"uses the literal '0x10' \(a number is written in decimal"),
    ("1e100", r"uses the literal '1e100'"),  # an exponent of at most two digits
    ("(K_n", "does not parse as a formula"),
    ("", "is empty"),
    ("-" * 200 + "1", "is nested more than 100 levels deep"),
    ("1" * 1001, "is longer than 1000 characters"),
    ("9" * 20 + "**60", "makes a number of more than 1000 digits"),
    ("0.5e99**20", "makes a number of more than 1000 digits"),
])
def test_a_refusal_names_what_the_formula_may_not_use(text, message):
    with pytest.raises(ValueError, match=message):
        exact_text.parse(text)


def test_the_edges_of_the_limits_are_accepted():
    assert exact_text.parse("2**100") == 2**100 and exact_text.parse("(2**10)**10") == 2**100
    assert exact_text.parse("-" * 99 + "1") == -1
    assert exact_text.parse("9" * 1000) == int("9" * 1000)
    assert exact_text.parse("1e99") == 10**99


def test_text_of_the_wrong_type_is_refused_by_name():
    for bad in (None, 1, b"K_n", ["K_n"]):
        with pytest.raises(ValueError, match=r"^text = .* must be a formula written as text"):
            exact_text.parse(bad)
