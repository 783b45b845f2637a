"""The display objects of the book: typeset faces for the page, deterministic plain text for nbval."""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest
import sympy

from derivations import ledger, ledger_display, show
from derivations.symbols import K_n, K_t, delta11, xi


def test_a_check_reads_as_the_line_nbval_compares_and_typesets_in_the_book():
    check = ledger.check("s21-fcc-xi", sympy.Rational(11, 15))
    assert str(check) == repr(check) == "s21-fcc-xi: stated 11/15, computed 11/15: reproduced"
    markdown = check._repr_markdown_()
    assert "{bdg-success}`reproduced`" in markdown
    assert "[s21-fcc-xi](#claim-s21-fcc-xi)" in markdown
    assert markdown.count(r"$\frac{11}{15}$") == 2  # stated and computed, typeset
    assert "11/15" not in markdown


def test_a_differing_check_gives_its_reason_as_prose():
    entry = next(c for c in ledger.claims().values() if c.status == "differs" and c.kind == "exact")
    value, given = ledger.compute(entry.id)
    check = ledger.check(entry.id, value, given)
    assert str(check).endswith(f": differs ({entry.reason})")
    assert "{bdg-warning}`differs`" in check._repr_markdown_() and "*Why:*" in check._repr_markdown_()


def test_markdown_special_characters_in_the_ledger_prose_are_escaped():
    assert ledger_display.escape_markdown("K_t* and $x$ | [a]") == r"K\_t\* and \$x\$ \| \[a\]"


def test_a_block_of_checks_is_one_table_and_one_line_each():
    block = ledger.checks([ledger.check("count-fcc-cell", 14), ledger.check("count-bcc-cell", 9)])
    assert str(block).splitlines() == ["count-fcc-cell: stated 14, computed 14: reproduced",
                                       "count-bcc-cell: stated 9, computed 9: reproduced"]
    rows = [r for r in block._repr_markdown_().splitlines() if r.startswith("|")]
    assert len(rows) == 2 + 2 and all(r.count("|") - r.count("\\|") == 6 for r in rows)
    with pytest.raises(TypeError):
        ledger.checks(["count-fcc-cell: stated 14"])


def test_equations_typeset_and_read_back():
    block = show.equations([("F_11", -3 * delta11 * (K_n + K_t)), ("xi", sympy.Rational(11, 15))])
    assert str(block) == "F_11 = -3*delta11*(K_n + K_t)\nxi = 11/15"
    latex = block._repr_latex_()
    assert latex.startswith("$$\\begin{aligned}") and r"F_{11} &= - 3 \delta_{11}" in latex and r"\frac{11}{15}" in latex
    assert "**" not in latex and "sqrt(" not in latex


def test_a_table_typesets_numbers_and_keeps_words():
    t = show.table([["FCC", sympy.sqrt(2) / 3, 0.123456789], ["BCC", xi, 2.5e-7]], header=["cell", "a", "b"])
    assert "$\\frac{\\sqrt{2}}{3}$" in t._repr_markdown_() and "$2.5 \\times 10^{-7}$" in t._repr_markdown_()
    assert str(t).splitlines()[1].split() == ["FCC", "sqrt(2)/3", "0.123457"]
    with pytest.raises(ValueError, match="every row needs 3 cells"):
        show.table([["FCC", 1]], header=["cell", "a", "b"])


def test_panels_carry_one_alt_text_each_and_stack_in_a_wrapping_row():
    figures = [plt.subplots(figsize=(2, 2))[0] for _ in range(3)]
    p = show.panels(figures, alt=["first panel", "second panel", "third panel"])
    markup = p._repr_html_()
    assert markup.startswith('<div class="panels">') and markup.count("<img class=\"panel\"") == 3
    assert re.findall(r'alt="([^"]*)"', markup) == ["first panel", "second panel", "third panel"]
    assert p._repr_png_().startswith(b"\x89PNG")
    with pytest.raises(ValueError, match="one alt text per figure"):
        show.panels(figures[:2], alt=["only one"])


def test_an_interactive_figure_has_a_stable_id_and_no_copy_of_plotly():
    go = pytest.importorskip("plotly.graph_objects")
    make = lambda: show.interactive(go.Figure(go.Scatter(x=[0, 1], y=[1, 0])), static=plt.subplots()[0],
                                    name="plotly-test")
    first, second = make(), make()
    assert first.html == second.html and 'id="plotly-test"' in first.html
    assert len(first.html) < 20_000, "plotly.js must not be embedded in each figure"


def test_words_and_symbols_are_typeset_wherever_they_appear():
    assert show.eq("note", "a_b 50%")._repr_latex_() == r"$$\begin{aligned}note &= \text{a\_b 50\%}\end{aligned}$$"
    t = show.table([[1, 2]], header=[xi, "b"])  # a header may be a symbol
    assert str(t).splitlines()[0].split() == ["xi", "b"]
    assert show.table_cell(r"costs \$5 | $|x|$") == r"costs \$5 \| $\vert x\vert $"


def test_a_claim_stated_as_equations_in_words_is_typeset():
    assert ledger_display.latex_value("xi = 1: alpha_star = alpha; xi = 0: alpha_star = 0") == \
        r"\xi = 1:\ \alpha^{*} = \alpha;\quad \xi = 0:\ \alpha^{*} = 0"
    assert ledger_display.latex_value("not an equation") == r"\text{not an equation}"


def test_claims_the_book_cannot_check_are_shown_as_such_and_only_those():
    block = ledger.unchecked("s3-suiker-voigt")
    assert str(block).startswith("s3-suiker-voigt: stated True: not reproducible here (")
    assert "{bdg-muted}`not reproducible here`" in block._repr_markdown_()
    with pytest.raises(ValueError, match="are checked"):
        ledger.unchecked("count-fcc-cell")
