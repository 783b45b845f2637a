"""How a check of the ledger looks: the verdict that ``ledger.check`` returns, and the values typeset.

A :class:`Check` has three faces: one line of plain text (what nbval compares), MyST
Markdown for the book (a status badge, the claim id linked to its ledger entry, where the
paper states it, stated and computed typeset side by side) and HTML for Jupyter.
:class:`Checks` shows several as one table, :class:`Unchecked` the claims the book cannot check.

>>> from derivations import ledger
>>> print(ledger.check("count-fcc-cell", 14))
count-fcc-cell: stated 14, computed 14: reproduced
"""
import html
import re
from dataclasses import dataclass

import sympy

from .exact_text import parse
from .show import PlainText, latex, latex_text, plain, table_cell
from .symbols import NAMESPACE

__all__ = ["Check", "Checks", "Unchecked", "checks", "format_value", "latex_value", "latex_text", "escape_markdown",
           "claim_target", "claim_link", "badge", "STATUS_BADGES", "statement_markdown", "reason_markdown", "truth_markdown",
           "value_markdown", "stacking_table", "reasons_markdown", "STACKING_TABLE"]

# sphinx-design badge roles; "not reproducible here" is muted (grey): the theme's secondary (white on
# light orange) fails the contrast check of an accessibility audit (axe-core color-contrast, serious)
# "by construction" (a check that cannot fail) is primary (blue): distinct from reproduced (green)
STATUS_BADGES = {"reproduced": "bdg-success", "by construction": "bdg-primary", "differs": "bdg-warning",
                 "not reproducible here": "bdg-muted", "not comparable": "bdg-muted", "pending": "bdg-info"}
_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]<>$|#~])")


def format_value(value):
    """A stated or computed value as plain text (the ledger's JSON and the checks' lines): floats to 6 figures.

    >>> format_value(11 / 15), format_value(sympy.Rational(11, 15))
    ('0.733333', '11/15')
    """
    return plain(value)


def escape_markdown(text):
    """Plain text made safe inside MyST Markdown: no accidental emphasis, maths, roles or tables.

    >>> print(escape_markdown("kappa*_t = xi alpha, |x| < 1"))
    kappa\\*\\_t = xi alpha, \\|x\\| \\< 1
    """
    return _MARKDOWN_SPECIAL.sub(r"\\\1", " ".join(str(text).split()))


def _latex_statement(text):
    """A claim stated as equations in words (``xi = 1: alpha_star = alpha; xi = 0: ...``) typeset, else as text."""
    try:
        parts = []
        for part in text.split("; "):
            clauses = []
            for clause in part.split(": "):
                sides = clause.split(" = ")
                if len(sides) < 2:
                    raise ValueError(clause)
                # text of the claims file: read by exact_text.parse, never by sympify (which runs it)
                clauses.append(" = ".join(sympy.latex(parse(x, exact=False)) for x in sides))
            parts.append(r":\ ".join(clauses))
        return r";\quad ".join(parts)
    except ValueError:
        return rf"\text{{{latex_text(text)}}}"


def statement_markdown(claim):
    """A claim's statement as MyST: its typeset form (``statement_tex``) where the ledger gives one, else the text.

    >>> from derivations.paper import claim
    >>> statement_markdown(claim("eq3-sc-C1"))
    'SC without rotation: $C_1 = K_n/(2R)$'
    >>> statement_markdown(claim("count-bcc-cell"))
    'A single BCC elementary cell holds 9 spheres (8 corner spheres and 1 body-centred sphere)'
    """
    return claim.statement_tex or escape_markdown(claim.statement)


def reason_markdown(claim):
    """A claim's reason as MyST: its typeset form (``reason_tex``) where the ledger gives one, else the text.

    >>> from derivations.paper import claim
    >>> print(reason_markdown(claim("eq7-bcc-C2")))
    checked at the $\\xi$ read off $F_{11}$ ($0$), a force $C_2$ is not computed from
    """
    return claim.reason_tex or escape_markdown(claim.reason)


def truth_markdown(value):
    """Whether a statement holds, in words: a claim stated as true is shown as "holds", never as ``true``.

    >>> truth_markdown(True), truth_markdown(False)
    ('holds', 'does not hold')
    """
    return "holds" if value else "does not hold"


def _is_truth(value):
    import numpy

    return isinstance(value, (bool, numpy.bool_, sympy.logic.boolalg.BooleanAtom))


def value_markdown(value):
    """A stated or computed value as MyST: typeset maths, or for a truth value the words of :func:`truth_markdown`.

    >>> print(value_markdown(sympy.Rational(1, 2)), value_markdown(True))
    $\\frac{1}{2}$ holds
    """
    return truth_markdown(bool(value)) if _is_truth(value) else f"${latex_value(value)}$"


def latex_value(value):
    """A stated or computed value as LaTeX; a claim stated as equations in words is typeset as equations.

    >>> latex_value(sympy.Rational(11, 15)), latex_value("xi = 1: alpha_star = alpha")
    ('\\\\frac{11}{15}', '\\\\xi = 1:\\\\ \\\\alpha^{*} = \\\\alpha')
    """
    return _latex_statement(value) if isinstance(value, str) else latex(value)


def claim_target(claim_id):
    """The MyST target of a claim's entry on the ledger page.

    >>> claim_target("s21-fcc-xi")
    'claim-s21-fcc-xi'
    """
    from .paper import claim  # paper does not import this module

    try:
        claim(claim_id)
    except KeyError as error:
        raise ValueError(str(error).strip('"')) from None
    return f"claim-{claim_id}"


def claim_link(claim_id):
    """A MyST link to a claim's entry on the ledger page, labelled by its id.

    >>> claim_link("s21-fcc-xi")
    '[s21-fcc-xi](#claim-s21-fcc-xi)'
    """
    return f"[{claim_id}](#{claim_target(claim_id)})"


def badge(status, text=None):
    """A status badge (a sphinx-design role), labelled by the status or by ``text``.

    >>> badge("differs"), badge("reproduced", "144 reproduced")
    ('{bdg-warning}`differs`', '{bdg-success}`144 reproduced`')
    """
    return f"{{{STATUS_BADGES[status]}}}`{text if text is not None else status}`"


@dataclass(frozen=True, repr=False)
class Check(PlainText):
    """The outcome of one ``check``: a claim, its stated and computed values, and the verdict.

    Its plain text (what nbval compares) is one line, ``id: stated ..., computed ...: reproduced``;
    in the book it displays as a linked claim id, where the paper states it, both values typeset
    and a status badge (``_repr_markdown_``), in Jupyter as HTML with MathJax.

    >>> from derivations.ledger import check
    >>> print(check("count-fcc-cell", 14))
    count-fcc-cell: stated 14, computed 14: reproduced
    """

    claim: object  # the ledger.Claim checked
    computed: object
    given: tuple = ()

    @classmethod
    def of(cls, claim, computed, given=None):
        """The check of ``claim`` against ``computed``, at the stated formula's parameters ``given`` (a dict)."""
        return cls(claim, computed, tuple(given.items()) if given else ())

    @property
    def status(self):
        return self.claim.status

    def line(self):
        """The comparison without the verdict: ``id: stated ..., computed ...``."""
        c = self.claim
        condition = " with " + ", ".join(f"{k} = {format_value(sympy.sympify(v))}" for k, v in self.given) \
            if self.given else ""
        return f"{c.id}: stated {format_value(c.value)}{condition}, computed {format_value(self.computed)}"

    def __str__(self):
        verdict = "reproduced" if self.status == "reproduced" else f"{self.status} ({self.claim.reason})"
        return f"{self.line()}: {verdict}"

    def latex_cells(self):
        """(stated, computed) as MyST strings: inline maths, or for a statement that holds or not, words."""
        stated = value_markdown(self.claim.value)
        if self.given:
            stated += " with " + ", ".join(
                f"${sympy.latex(NAMESPACE.get(str(k), sympy.Symbol(str(k))))} = {latex_value(sympy.sympify(v))}$"
                for k, v in self.given)
        return stated, value_markdown(self.computed)

    def badge(self):
        return badge(self.status)

    def link(self):
        return claim_link(self.claim.id)

    def _repr_markdown_(self):
        stated, computed = self.latex_cells()
        text = (f"{self.badge()} **{self.link()}** ({escape_markdown(self.claim.where)})\n"
                f": stated {stated}, computed {computed}")
        if self.status != "reproduced":
            text += f"\n\n  *Why:* {reason_markdown(self.claim)}"
        return text

    def _repr_html_(self):
        stated, computed = self.latex_cells()
        to_html = lambda s: re.sub(r"\$(.+?)\$", r"\\(\1\\)", html.escape(s, quote=False))
        reason = f"<br><em>Why:</em> {html.escape(self.claim.reason)}" if self.status != "reproduced" else ""
        return (f'<div class="claim-check"><strong>{self.status}</strong> <code>{self.claim.id}</code> '
                f"({html.escape(self.claim.where)}): stated {to_html(stated)}, computed {to_html(computed)}"
                f"{reason}</div>")


#: The class of a table that stacks its cells at phone width (book/_static/book.css): each row becomes a block,
#: each cell a line labelled by its column.
STACKING_TABLE = "stacking-table"


def stacking_table(markdown_table, *, kind="checks"):
    """A MyST table wrapped so that at phone width each row stacks, its cells one under the other (book.css).

    >>> print(stacking_table("| a |\\n|---|\\n| 1 |"))
    :::{container} stacking-table stacking-checks
    | a |
    |---|
    | 1 |
    :::
    """
    return f":::{{container}} {STACKING_TABLE} stacking-{kind}\n{markdown_table}\n:::"


def reasons_markdown(entries):
    """The reasons of the claims not reproduced among ``entries``, as a MyST list: a reason shared by several
    claims is given once, with all their ids ("" if every claim is reproduced).

    >>> from derivations.paper import claim
    >>> print(reasons_markdown([claim("eq20-slope"), claim("eq20-intercept"), claim("count-fcc-cell")]))  # doctest: +ELLIPSIS
    <BLANKLINE>
    <BLANKLINE>
    - **eq20-slope**, **eq20-intercept** differ: the line through ...
    """
    groups = {}
    for c in entries:
        if c.status != "reproduced":
            groups.setdefault((c.status, reason_markdown(c)), []).append(c.id)
    if not groups:
        return ""
    lines = []
    for (status, reason), ids in groups.items():
        verb = status if len(ids) == 1 else {"differs": "differ"}.get(status, status)
        lines.append(f"- {', '.join(f'**{i}**' for i in ids)} {verb}: {reason}")
    return "\n\n" + "\n".join(lines)


@dataclass(frozen=True, repr=False)
class Checks(PlainText):
    """Several checks shown together: one line each as plain text, one table in the book.

    >>> from derivations.ledger import check
    >>> print(checks([check("count-fcc-cell", 14), check("count-bcc-cell", 9)]))
    count-fcc-cell: stated 14, computed 14: reproduced
    count-bcc-cell: stated 9, computed 9: reproduced
    """

    items: tuple

    def __str__(self):
        return "\n".join(str(c) for c in self.items)

    def _repr_markdown_(self):
        rows = ["| status | claim | where | stated | computed |", "|---|---|---|---|---|"]
        for c in self.items:
            stated, computed = c.latex_cells()
            cells = [c.badge(), c.link(), escape_markdown(c.claim.where), table_cell(stated), table_cell(computed)]
            rows.append("| " + " | ".join(cells) + " |")
        return stacking_table("\n".join(rows)) + reasons_markdown([c.claim for c in self.items])

    def _repr_html_(self):
        return "".join(c._repr_html_() for c in self.items)


def checks(items):
    """Gather checks (``check(...)`` results) into one block: a table on the page, one line each in text.

    >>> from derivations import ledger
    >>> print(checks([ledger.check("count-bcc-cell", 9), ledger.check("count-sc-cell", 8)]))  # doctest: +ELLIPSIS
    count-bcc-cell: stated 9, computed 9: reproduced...
    count-sc-cell: stated 8, computed 8: reproduced...
    """
    items = tuple(items)
    if not items or not all(isinstance(c, Check) for c in items):
        raise TypeError("checks() takes a non-empty sequence of ledger.check(...) results")
    return Checks(items)


@dataclass(frozen=True, repr=False)
class Unchecked(PlainText):
    """Claims the book cannot check (``not reproducible here``), shown with the ledger's reason.

    Plain text: one line a claim, ``id: stated ...: not reproducible here (reason)``; on the
    page a table like that of :class:`Checks`, each claim linked to its ledger entry.

    >>> from derivations.ledger import unchecked
    >>> unchecked("s4-jenkins-70")._repr_markdown_().splitlines()[3].startswith("| {bdg-muted}")
    True
    """

    claims: tuple  # ledger.Claim entries

    def __str__(self):
        return "\n".join(f"{c.id}: stated {format_value(c.value)}: {c.status} ({c.reason})" for c in self.claims)

    def _repr_markdown_(self):
        rows = ["| status | claim | where | stated | why not checked |", "|---|---|---|---|---|"]
        rows += [f"| {badge(c.status)} | {claim_link(c.id)} | {escape_markdown(c.where)} "
                 f"| {table_cell(value_markdown(c.value))} | {table_cell(reason_markdown(c))} |" for c in self.claims]
        return stacking_table("\n".join(rows), kind="unchecked")
