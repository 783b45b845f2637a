"""How results are shown on the page: typeset equations and tables, multi-panel and interactive figures.

The chapters display what they derive through these objects, never by printing a
sympy string. Each object has two faces: a plain-text one, deterministic, that nbval
compares (``str``), and a rich one that the book renders (LaTeX for equations,
MyST Markdown for tables, HTML for figures, with a PNG for the PDF).

>>> from derivations.symbols import K_n, K_t, delta11
>>> print(eq("F_11", -3 * delta11 * (K_n + K_t)))
F_11 = -3*delta11*(K_n + K_t)
"""
import base64
import html
import io
import re
from dataclasses import dataclass

import sympy

__all__ = ["PlainText", "Text", "Code", "Equations", "Table", "Panels", "Interactive", "text", "code", "eq", "equations", "table",
           "panels", "interactive", "number", "latex", "latex_text", "plain", "table_cell", "truth"]


class PlainText:
    """Mixin: the object's ``str`` is its plain-text face in the REPL, in doctests and in nbval's comparison.

    >>> class Answer(PlainText):
    ...     def __str__(self):
    ...         return "nu = 1/4"
    >>> Answer()
    nu = 1/4
    """

    def __repr__(self):
        return str(self)

    def _repr_pretty_(self, printer, cycle):
        printer.text(str(self))


def number(x, *, decimals=6):
    """A float rounded to ``decimals`` places, with no negative zero, so plain text is the same on every run.

    >>> number(-1e-12), number(2 / 3)
    (0.0, 0.666667)
    """
    return round(float(x), decimals) + 0.0


_LATEX_TEXT_SPECIAL = {"\\": r"\textbackslash{}", "_": r"\_", "%": r"\%", "&": r"\&", "#": r"\#", "$": r"\$",
                       "{": r"\{", "}": r"\}", "^": r"\^{}", "~": r"\~{}"}


def latex_text(text):
    """Words made safe inside ``\\text{...}`` (MathJax and LaTeX alike): ``alpha_star`` -> ``alpha\\_star``.

    >>> print(latex_text("alpha_star = 50%"))
    alpha\\_star = 50\\%
    """
    return "".join(_LATEX_TEXT_SPECIAL.get(ch, ch) for ch in str(text))


def truth(value):
    """A truth value in words, as a property that holds or not reads: ``yes`` or ``no`` (never ``true``/``false``).

    >>> truth(True), truth(False)
    ('yes', 'no')
    """
    return "yes" if value else "no"


def _is_truth(value):
    import numpy

    return isinstance(value, (bool, numpy.bool_, sympy.logic.boolalg.BooleanAtom))


def latex(value, *, digits=6):
    """A value as LaTeX: sympy typeset, floats to ``digits`` significant figures, words as text, a truth value
    as the word ``yes`` or ``no``.

    >>> print(latex(sympy.Rational(11, 15)), latex(2.5e-7), latex(True), latex("a_b"))
    \\frac{11}{15} 2.5 \\times 10^{-7} \\text{yes} \\text{a\\_b}
    """
    if _is_truth(value):
        return rf"\text{{{truth(bool(value))}}}"
    if value is None:
        return r"\text{none}"
    if isinstance(value, float):
        mantissa, _, exponent = f"{value:.{digits}g}".partition("e")
        return mantissa + (rf" \times 10^{{{int(exponent)}}}" if exponent else "")
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return rf"\text{{{latex_text(value)}}}"
    try:
        expression = sympy.sympify(value)
    except (sympy.SympifyError, TypeError):
        return rf"\text{{{latex_text(value)}}}"
    if expression in (sympy.true, sympy.false):
        return rf"\text{{{truth(bool(expression))}}}"
    if isinstance(expression, sympy.Float):
        return latex(float(expression), digits=digits)
    return sympy.latex(expression)


def plain(value, *, digits=6):
    """A value as plain text, floats to ``digits`` significant figures (stable across numpy versions).

    >>> plain(2 / 3), plain(sympy.sqrt(2) / 3), plain(14)
    ('0.666667', 'sqrt(2)/3', '14')
    """
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    if isinstance(value, sympy.Basic):
        return sympy.sstr(value)
    return str(value)


_UNESCAPED_DOLLAR = re.compile(r"(?<!\\)\$")


def table_cell(markdown):
    """MyST text made safe in a table cell: ``|`` is ``\\vert`` inside ``$...$`` maths and ``\\|`` outside.

    >>> print(table_cell(r"$|x|$ or y|z, \\$5"))
    $\\vert x\\vert $ or y\\|z, \\$5
    """
    parts = _UNESCAPED_DOLLAR.split(str(markdown))
    return "$".join(p.replace("|", r"\vert ") if k % 2 else p.replace("|", r"\|") for k, p in enumerate(parts))


def _symbol(name):
    return name if isinstance(name, sympy.Basic) else sympy.Symbol(name)


@dataclass(frozen=True, repr=False)
class Text(PlainText):
    """A sentence that reports a result, with its numbers in it: MyST in the book, the same words in plain text.

    >>> text("The corner sphere touches $3$ face centres.")
    The corner sphere touches 3 face centres.
    """

    markdown: str

    def __str__(self):
        return self.markdown.replace("$", "")

    def _repr_markdown_(self):
        return self.markdown


def text(markdown):
    """A result stated in words (MyST Markdown: ``$...$`` maths allowed), for what is no equation or table.

    >>> text("The FCC cell has $14$ spheres.")._repr_markdown_()
    'The FCC cell has $14$ spheres.'
    """
    return Text(str(markdown))


@dataclass(frozen=True, repr=False)
class Code(PlainText):
    """A listing (an input file, a command) shown as a code block in the book and the PDF, verbatim in text.

    >>> code("fix drag all viscous 0.02")
    fix drag all viscous 0.02
    """

    source: str
    language: str = "text"

    def __str__(self):
        return self.source

    def _repr_markdown_(self):
        fence = "`" * max(3, max((len(r) for r in re.findall(r"`+", self.source)), default=0) + 1)
        return f"{fence}{self.language}\n{self.source}\n{fence}"


def code(source, *, language="text"):
    """A listing shown as a code block (IPython's ``Code`` renders as maths in the PDF).

    >>> print(code("run 0", language="lammps")._repr_markdown_())
    ```lammps
    run 0
    ```
    """
    return Code(str(source), language)


@dataclass(frozen=True, repr=False)
class Equations(PlainText):
    """Named results as one typeset block (aligned at the equals signs).

    >>> from derivations.symbols import xi
    >>> equations([("xi_lone", sympy.Rational(11, 15)), ("xi_material", sympy.Rational(4, 5))])
    xi_lone = 11/15
    xi_material = 4/5
    """

    rows: tuple  # (lhs, rhs) with lhs a sympy expression or a name
    terms_per_line: int = 0  # a sum with more terms breaks onto continuation lines of this many (0: never)
    stacked: bool = False  # each name on its own line, its value centred under it (a wide matrix on a phone)

    def __str__(self):
        return "\n".join(f"{sympy.sstr(_symbol(lhs))} = {plain(rhs)}" for lhs, rhs in self.rows)

    def _rhs_lines(self, rhs):
        """The right side as LaTeX lines: one, or a long sum broken after every ``terms_per_line`` terms."""
        if not (self.terms_per_line and isinstance(rhs, sympy.Add) and len(rhs.args) > self.terms_per_line):
            return [latex(rhs)]
        terms = rhs.as_ordered_terms()
        lines = []
        for start in range(0, len(terms), self.terms_per_line):
            part = sympy.latex(sympy.Add(*terms[start:start + self.terms_per_line], evaluate=False), order="none")
            lines.append(part if not start or part.startswith("-") else "+ " + part)
        return lines

    def _repr_latex_(self):
        if self.stacked:
            lines = [rf"{sympy.latex(_symbol(lhs))} = \\ {latex(rhs)}" for lhs, rhs in self.rows]
            return "$$\\begin{gathered}" + r" \\ ".join(lines) + "\\end{gathered}$$"
        lines = []
        for lhs, rhs in self.rows:
            first, *more = self._rhs_lines(rhs)
            lines.append(rf"{sympy.latex(_symbol(lhs))} &= {first}")
            lines += [rf"&\quad {part}" for part in more]
        return "$$\\begin{aligned}" + r" \\ ".join(lines) + "\\end{aligned}$$"


def eq(lhs, rhs, *, stacked=False):
    """One named result, ``lhs = rhs``, typeset (``lhs`` a name such as ``"F_11"`` or a sympy expression);
    ``stacked``: the value under its name, for a matrix too wide for a phone beside it.

    >>> print(eq("xi", sympy.Rational(11, 15))._repr_latex_())
    $$\\begin{aligned}\\xi &= \\frac{11}{15}\\end{aligned}$$
    >>> print(eq("C", sympy.eye(2), stacked=True)._repr_latex_())
    $$\\begin{gathered}C = \\\\ \\left[\\begin{matrix}1 & 0\\\\0 & 1\\end{matrix}\\right]\\end{gathered}$$
    """
    return Equations(((lhs, rhs),), stacked=stacked)


def equations(rows, *, terms_per_line=0):
    """Several named results, typeset one per line: ``rows`` are (lhs, rhs) pairs or a dict. A sum longer than
    ``terms_per_line`` terms (if given) continues on further lines, so that it fits a phone's width.

    >>> equations({"C_1": 1, "C_2": sympy.Rational(1, 2)})
    C_1 = 1
    C_2 = 1/2
    >>> a, b, c, d = sympy.symbols("a b c d")
    >>> print(equations([("s", a - b + c - d)], terms_per_line=2)._repr_latex_())
    $$\\begin{aligned}s &= a - b \\\\ &\\quad + c - d\\end{aligned}$$
    """
    rows = tuple(rows.items()) if isinstance(rows, dict) else tuple(tuple(r) for r in rows)
    if not rows:
        raise ValueError("equations() needs at least one (lhs, rhs) pair")
    if not (isinstance(terms_per_line, int) and terms_per_line >= 0):
        raise ValueError(f"terms_per_line must be a whole number >= 0 (0: never break), got {terms_per_line!r}")
    return Equations(rows, terms_per_line)


@dataclass(frozen=True, repr=False)
class Table(PlainText):
    """A table whose numbers and expressions are typeset (MyST Markdown in the book, aligned text for nbval).

    >>> table([["FCC", sympy.Rational(11, 15)], ["BCC", 0]], header=["cell", "xi"])
    cell  xi
    FCC   11/15
    BCC   0
    """

    header: tuple
    rows: tuple
    digits: int = 6

    def _cell_markdown(self, value):
        if _is_truth(value):  # a property that holds or not: a word, not maths
            return truth(bool(value))
        return table_cell(value if isinstance(value, str) else f"${latex(value, digits=self.digits)}$")

    def __str__(self):
        cells = [list(self.header)] + [[plain(v, digits=self.digits) for v in row] for row in self.rows]
        widths = [max(len(r[k]) for r in cells) for k in range(len(self.header))]
        return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in cells)

    def _repr_markdown_(self):
        lines = ["| " + " | ".join(table_cell(h) for h in self.header) + " |", "|" + "---|" * len(self.header)]
        lines += ["| " + " | ".join(self._cell_markdown(v) for v in row) + " |" for row in self.rows]
        return "\n".join(lines)


def table(rows, *, header, digits=6):
    """A typeset table: strings as text (MyST allowed, e.g. ``$\\xi$``), numbers and sympy as maths.

    >>> print(table([["FCC", 2 / 3]], header=["cell", r"$\\nu$"])._repr_markdown_())
    | cell | $\\nu$ |
    |---|---|
    | FCC | $0.666667$ |
    """
    header, rows = tuple(str(h) for h in header), tuple(tuple(r) for r in rows)
    if any(len(r) != len(header) for r in rows):
        raise ValueError(f"every row needs {len(header)} cells (the header's), got {sorted({len(r) for r in rows})}")
    return Table(header, rows, digits)


def _png(figure, dpi=110):
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
    return buffer.getvalue()


@dataclass(frozen=True, repr=False)
class Panels(PlainText):
    """Panels of one figure that sit side by side on a wide screen and stack on a phone.

    The book shows HTML (one image per panel, each with its own alt text, in a wrapping
    row); the PDF gets one PNG with the panels side by side.

    >>> Panels((b"", b""), ("left panel", "right panel"))
    <figure of 2 panels>
    """

    pngs: tuple
    alts: tuple

    def __str__(self):
        return f"<figure of {len(self.pngs)} panels>"

    def _repr_html_(self):
        images = "".join(
            f'<img class="panel" src="data:image/png;base64,{base64.b64encode(p).decode()}" alt="{html.escape(a)}">'
            for p, a in zip(self.pngs, self.alts))
        return f'<div class="panels">{images}</div>'

    def _repr_png_(self):
        from PIL import Image

        images = [Image.open(io.BytesIO(p)).convert("RGB") for p in self.pngs]
        height = max(i.height for i in images)
        row = Image.new("RGB", (sum(i.width for i in images), height), "white")
        x = 0
        for image in images:
            row.paste(image, (x, (height - image.height) // 2))
            x += image.width
        buffer = io.BytesIO()
        row.save(buffer, format="png")
        return buffer.getvalue()


def panels(figures, *, alt):
    """A multi-panel figure from one matplotlib figure per panel, each with its alt text.

    The figures are closed (so the notebook does not also show them one by one).

    >>> import matplotlib.pyplot as plt
    >>> panels([plt.figure(figsize=(1, 1)), plt.figure(figsize=(1, 1))], alt=["an empty panel", "another"])
    <figure of 2 panels>
    """
    import matplotlib.pyplot as plt

    figures, alt = tuple(figures), tuple(alt)
    if len(figures) != len(alt) or not figures:
        raise ValueError(f"panels() needs one alt text per figure: {len(figures)} figures, {len(alt)} alt texts")
    pngs = tuple(_png(f) for f in figures)
    for f in figures:
        plt.close(f)
    return Panels(pngs, alt)


@dataclass(frozen=True, repr=False)
class Interactive(PlainText):
    """A plotly figure that the reader can play with in the page, with a static matplotlib figure for the PDF.

    The HTML carries no copy of plotly.js: the book's Sphinx extension loads one copy
    from ``_static`` on the pages that need it, so the page works offline.

    >>> Interactive("<div></div>", b"", "fig-nu")
    <interactive figure fig-nu>
    """

    html: str
    png: bytes
    name: str

    def __str__(self):
        return f"<interactive figure {self.name}>"

    def _repr_html_(self):
        return self.html

    def _repr_png_(self):
        return self.png


def interactive(figure, *, static, name):
    """Wrap a plotly ``figure`` (shown in the HTML book) and a matplotlib ``static`` one (shown in the PDF).

    ``name`` becomes the figure's HTML id (stable, so the stored output is the same on every run).

    >>> import matplotlib.pyplot as plt, plotly.graph_objects as go
    >>> figure = interactive(go.Figure(), static=plt.figure(figsize=(1, 1)), name="fig-empty")
    >>> figure, 'id="fig-empty"' in figure._repr_html_()
    (<interactive figure fig-empty>, True)
    """
    import matplotlib.pyplot as plt

    markup = figure.to_html(full_html=False, include_plotlyjs=False, div_id=name,
                            config={"responsive": True, "displaylogo": False})
    png = _png(static)
    plt.close(static)
    return Interactive(markup, png, name)
