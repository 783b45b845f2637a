"""bookparts: the book-level plumbing of the rendered book (HTML and PDF).

Loaded by `_config.yml` (`sphinx: local_extensions: {bookparts: book/_ext}`). It does:

* **Equations carry the paper's numbers.** A displayed equation labelled
  `$$ ... $$ (eq-5)` is numbered "5" beside the equation and "(5)" by {eq}`eq-5`;
  `eq-a5` gives "A.5" (Appendix A); a suffix `eq-5-<anything>` marks a second display
  of the same paper equation (still "5"), and the suffix `star` gives "5*"
  (`eq-4-star` -> "4*", `eq-a2-star` -> "A.2*"). Any other label is a build warning
  that names it (and the equation is shown as "(?)"). LaTeX gets `\\tag{5}`.
  Sphinx's own serial numbers are switched off (`math_numfig = False`).
* **Figures, one numbering.** A figure named `fig-paper-<N>` or `fig-paper-<N>-<suffix>` (`fig-paper-a<N>`
  for Appendix A's Fig. A<N>)
  that is the book's only redrawing of the paper's Fig. N is numbered "<N> (redrawn)":
  caption "Fig. 4 (redrawn) ...", {numref} "Fig. 4 (redrawn)". Every other figure of the
  document `notebooks/NN-...` is "NN.k", k counting that document's other figures in
  order ("6.1"), and so is a paper figure that two figures redraw (its caption says "after
  the paper's Fig. N"): no number is given twice (a build warning otherwise). In documents
  outside notebooks/ it is "k". Tables, code blocks and the other enumerated directives
  follow the "NN.k" rule too.
* **The download menu** links the book's PDF (`granular-rotation-book.pdf`, built by
  `scripts/build-pdf.sh` and copied beside the HTML); the theme's print button stays as
  "print this page". The landing page's tab title is the book's title once.
* **The ledger page** gets its filter script (`_static/ledger-filter.js`).
* **The PDF's solutions** are printed in an appendix at the end ("Solutions to the exercises"),
  not under each exercise (the HTML folds them there).
* **Exercises** (sphinx-exercise) are "Exercise NN.k", counted per chapter.
* **Provenance** under every page (footer): the git commit, the build date (UTC) and the
  command that reruns the page.
* **plotly.js offline**: the page gets `_static/plotly.min.js` (copied from the installed
  plotly package) in its head only when its body holds a `plotly-graph-div`.
* **Page hygiene**: sphinx-thebe's scripts (it is loaded by Jupyter Book although
  `launch_buttons: thebe: false`) are removed from every page; they declared THEBE_JS_URL
  twice.
* **Citations without a year** (sphinxcontrib-bibtex): the reference style
  `author_year_book` is `author_year` except that an entry without a `year` is cited by
  its `shorthand` field (biblatex's field for that), never as "n.d.".
"""
from __future__ import annotations

import dataclasses
import re
import shutil
import subprocess
from datetime import datetime, timezone
from html import escape
from pathlib import Path

from docutils import nodes
from sphinx.domains.math import MathDomain
from sphinx.util import logging
from sphinx.writers.latex import LaTeXTranslator

logger = logging.getLogger(__name__)

# ---------------------------------------------------------------------------- label rules

EQUATION_LABEL = re.compile(r"^eq-(a?)([0-9]+)(?:-([A-Za-z0-9][A-Za-z0-9-]*))?$")
PAPER_FIGURE = re.compile(r"^fig-paper-(a?)([0-9]+)(?:-[A-Za-z0-9][A-Za-z0-9-]*)?$")
CHAPTER_DOC = re.compile(r"^notebooks/([0-9]+)-")
# myst-parser labels an unstarred amsmath environment (\begin{align} ... written without $$)
# with a random uuid4, so that Sphinx numbers it; the book gives such displays no number
RANDOM_LABEL = re.compile(r"^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$")
AMSMATH_ENV = re.compile(r"\\(begin|end)\{(equation|align|alignat|gather|multline|flalign|eqnarray)\}")


def paper_equation_number(label: str) -> str | None:
    """The paper's number of an equation label: eq-5 -> "5", eq-a3 -> "A.3", eq-4-star -> "4*"."""
    match = EQUATION_LABEL.match(label)
    if not match:
        return None
    appendix, number, suffix = match.groups()
    text = f"A.{int(number)}" if appendix else str(int(number))
    return text + "*" if suffix and suffix.split("-")[0] == "star" else text


def paper_figure_number(name: str) -> str | None:
    """fig-paper-3, fig-paper-3-left -> "3 (redrawn)"; fig-paper-a1 -> "A1 (redrawn)" (Appendix A); other names -> None."""
    match = PAPER_FIGURE.match(name)
    return f"{'A' if match.group(1) else ''}{int(match.group(2))} (redrawn)" if match else None


def chapter_number(docname: str) -> str | None:
    """notebooks/06-arrays -> "6"; documents outside notebooks/ -> None."""
    match = CHAPTER_DOC.match(docname)
    return str(int(match.group(1))) if match else None


# ---------------------------------------------------------------------------- equations

class PaperMathDomain(MathDomain):
    """The math domain, numbering labelled equations by the paper's numbers."""

    def note_equation(self, docname, labelid, location=None):
        if labelid in self.equations:
            other = self.equations[labelid][0]
            logger.warning("duplicate label of equation %s, other instance in %s "
                           "(a second display of a paper equation takes a suffix: %s-<where>)",
                           labelid, other, labelid, location=location)
        number = paper_equation_number(labelid)
        if number is None and RANDOM_LABEL.match(labelid):
            # an amsmath environment: no automatic number (a \\tag{..} inside it still shows)
            self.equations[labelid] = (docname, None)
            return
        if number is None:
            logger.warning("equation label %r does not follow the book's rule: eq-<N> (paper Eq. N), "
                           "eq-a<N> (Eq. A.N), eq-<N>-<suffix> (a second display; -star gives N*)",
                           labelid, location=location, type="bookparts", subtype="equation")
            number = "?"
        self.equations[labelid] = (docname, number)

    def get_equation_number_for(self, labelid):
        entry = self.equations.get(labelid)
        return entry[1] if entry else None


def configure(app, config):
    # with math_numfig Sphinx would take its own counted numbers from toc_fignumbers
    config.math_numfig = False


def latex_visit_math_block(self, node):
    """LaTeX: a labelled display carries the paper's number by \\tag, after \\begin{equation}."""
    number = node.get("number")
    if node.get("label") and number and not node.get("nowrap"):
        from sphinx.util.math import wrap_displaymath

        label = f"equation:{node['docname']}:{node['label']}"
        text = wrap_displaymath(node.astext(), label, self.config.math_number_all)
        tag = r"\tag{%s}" % number
        for begin in (r"\begin{equation}", r"\begin{align}"):
            if text.startswith(begin):
                text = begin + tag + text[len(begin):]
                break
        self.body.append(text)
        raise nodes.SkipNode
    if node.get("nowrap") and RANDOM_LABEL.match(node.get("label") or ""):
        # an amsmath environment: starred, so that LaTeX adds no number of its own either
        self.body.append(AMSMATH_ENV.sub(r"\\\1{\2*}", node.astext()))
        raise nodes.SkipNode
    LaTeXTranslator.visit_math_block(self, node)


def latex_depart_math_block(self, node):
    pass


# ---------------------------------------------------------------------------- figures, exercises

def redrawn_more_than_once(toc_fignumbers):
    """The paper's figure numbers that more than one figure of the book redraws (``fig-paper-<N>...`` names)."""
    seen = {}
    for by_type in toc_fignumbers.values():
        for node_id in by_type.get("figure", {}):
            number = paper_figure_number(node_id)
            if number:
                seen[number] = seen.get(number, 0) + 1
    return {number for number, count in seen.items() if count > 1}


def renumber(app, env):
    """Rewrite the numbers Sphinx's toctree collector gave (it runs at the default priority).

    One numbering for the whole book: a figure that redraws one of the paper's, and is the only one to redraw
    it, keeps the paper's number ("Fig. 9 (redrawn)"); a paper figure redrawn twice (Fig. 8: its theory curves
    in Chapter 5, its data in Chapter 10) would carry one number twice, so each is numbered as the book's own
    figures are ("Fig. 5.2"), and its caption says "after the paper's Fig. 8". Every number is then unique: a
    number given twice is a build warning.
    """
    shared = redrawn_more_than_once(env.toc_fignumbers)
    given = {}
    for docname in sorted(env.toc_fignumbers):
        by_type = env.toc_fignumbers[docname]
        chapter = chapter_number(docname)
        for figtype, numbers in by_type.items():
            if figtype == "displaymath":
                continue
            count = 0
            ordered = sorted(numbers.items(), key=lambda item: [x for x in item[1] if isinstance(x, int)])
            for node_id, _old in ordered:
                paper = paper_figure_number(node_id) if figtype == "figure" else None
                if paper and paper not in shared:
                    numbers[node_id] = (paper,)
                else:
                    count += 1
                    numbers[node_id] = (chapter, count) if chapter else (count,)
                if chapter and figtype == "figure":
                    text = ".".join(map(str, numbers[node_id]))
                    if text in given:
                        logger.warning("figure number %s given twice: %s and %s#%s", text, given[text], docname, node_id,
                                       type="bookparts", subtype="figure")
                    given[text] = f"{docname}#{node_id}"
    return []


def latex_visit_figure(self, node):
    """LaTeX: set \\thefigure inside the float, so that caption and \\ref show the HTML number."""
    LaTeXTranslator.visit_figure(self, node)
    docname = self.curfilestack[-1] if self.curfilestack else None
    ids = node.get("ids") or [None]
    number = self.builder.env.toc_fignumbers.get(docname, {}).get("figure", {}).get(ids[0])
    if number:
        self.body.append(r"\renewcommand{\thefigure}{%s}" % ".".join(map(str, number)) + "\n")


def latex_depart_figure(self, node):
    LaTeXTranslator.depart_figure(self, node)


# ---------------------------------------------------------------------------- the PDF's solutions

SOLUTIONS_TITLE = "Solutions to the exercises"


def solutions_to_appendix(app, doctree, docname):
    """LaTeX: every exercise's solution moves to an appendix at the end of the book, in the chapters' order.

    The HTML folds each solution under its exercise; printed, a solution right under its exercise gives it
    away. The LaTeX builder resolves the whole book as one document tree (``docname`` its root), so the
    solutions are collected from it once and appended, each keeping its title ("Solution to Exercise 2.1").
    """
    if app.builder.name != "latex" or docname != app.config.root_doc:
        return
    try:
        from sphinx_exercise.nodes import solution_node
    except ImportError:
        return
    solutions = list(doctree.findall(solution_node))
    if not solutions:
        return
    section = nodes.section(ids=["solutions-to-the-exercises"], names=[SOLUTIONS_TITLE.lower()])
    section += nodes.title("", SOLUTIONS_TITLE)
    section += nodes.paragraph("", "The solution of every exercise of the book, in the order of the chapters. "
                                   "(In the HTML book each one is folded under its exercise.)")
    for solution in solutions:
        solution.parent.remove(solution)
        section += solution
    doctree += nodes.raw("", "\\appendix\n", format="latex")
    doctree += section


# ---------------------------------------------------------------------------- provenance

def read_provenance(app):
    root = Path(app.srcdir)
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                                text=True, check=True, timeout=20).stdout.strip() or "unknown"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, check=True, timeout=20).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit, dirty = "unknown", ""
    app.bookparts_provenance = {
        "commit": commit,
        "dirty": bool(dirty) and commit != "unknown",
        "date": datetime.now(timezone.utc).date().isoformat(),
    }


def rerun_command(app, pagename):
    if pagename in app.env.all_docs:
        source = Path(app.env.doc2path(pagename)).relative_to(Path(app.srcdir)).as_posix()
        if source.startswith("notebooks/") and source.endswith(".ipynb"):
            return f"bash scripts/run-chapter.sh {source}"
    return "bash scripts/build-book.sh"


def provenance_html(app, pagename):
    info = app.bookparts_provenance
    commit = f"<code>{escape(info['commit'])}</code>"
    if info["dirty"]:
        commit += " (with uncommitted changes)"
    return (f'<p class="provenance">Built from commit {commit} on {info["date"]} (UTC). '
            f'To rerun this page: <code>{escape(rerun_command(app, pagename))}</code></p>')


# ---------------------------------------------------------------------------- page context

PLOTLY_JS = "plotly.min.js"


#: The book as one PDF (scripts/build-pdf.sh builds it into _build/latex/ and copies it beside the HTML).
PDF_NAME = "granular-rotation-book.pdf"
LEDGER_FILTER_JS = "ledger-filter.js"


def pdf_source(app):
    """Where scripts/build-pdf.sh leaves the book's PDF (None if it has not been built)."""
    path = Path(app.srcdir) / "_build" / "latex" / PDF_NAME
    return path if path.is_file() else None


def download_menu(app, pagename, templatename, context, doctree):
    """The download menu's ".pdf": the whole book's PDF (the theme's entry only opened the browser's print dialog,
    which stays, as "print"). Runs after sphinx-book-theme has built its header buttons (priority 501)."""
    for group in context.get("header_buttons", []):
        if group.get("label") != "download-buttons":
            continue
        buttons = [b for b in group["buttons"] if b.get("label") != "download-pdf-button"]
        buttons.append({"type": "link", "url": context["pathto"](PDF_NAME, 1), "text": ".pdf (the book)",
                        "tooltip": "Download the whole book as a PDF", "icon": "fas fa-file-pdf",
                        "label": "download-book-pdf-button"})
        buttons.append({"type": "javascript", "javascript": "window.print()", "text": "print this page",
                        "tooltip": "Print this page", "icon": "fas fa-print", "label": "download-pdf-button"})
        group["buttons"] = buttons


def page_context(app, pagename, templatename, context, doctree):
    # the landing page's title is the book's own: its tab reads "Introduction - <the book>", not the title twice
    # (the theme's template appends " - <the book>" to every page's title)
    if context.get("title") and context.get("docstitle") and \
            re.sub(r"<[^>]+>", "", context["title"]).strip() == context["docstitle"].strip():
        context["title"] = "Introduction"
    # the ledger page's filter (status, section, text): a small script of the book's own, offline
    if pagename == "book/ledger":
        app.add_js_file(LEDGER_FILTER_JS, priority=600)
    # provenance: the theme's footer shows theme_extra_footer
    context["theme_extra_footer"] = provenance_html(app, pagename)
    # the theme's colour mode (an html_context variable): left empty, pydata-sphinx-theme logs
    # "Got invalid theme mode" as a console error on a first visit
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    # sphinx-thebe's scripts: thebe is off (launch_buttons: thebe: false); they are dead weight
    scripts = context.get("script_files")
    if scripts is not None:
        def is_thebe(js):
            filename = str(js)
            body = getattr(js, "attributes", {}).get("body", "")
            return "sphinx-thebe" in filename or "THEBE_JS_URL" in body or "thebe@" in filename
        scripts[:] = [js for js in scripts if not is_thebe(js)]  # in place: it is the builder's list
    # plotly.js in the head of the pages that hold a plotly figure, before the figures' scripts
    if "plotly-graph-div" in context.get("body", ""):
        app.add_js_file(PLOTLY_JS, priority=100)


def copy_pdf(app, exception):
    """Put the book's PDF beside the HTML, where the download menu links it, when scripts/build-pdf.sh has built it."""
    if exception or app.builder.format != "html":
        return
    source = pdf_source(app)
    if source is None:
        logger.info("bookparts: no %s yet (bash scripts/build-pdf.sh builds it); the download menu links it", PDF_NAME)
        return
    target = Path(app.outdir) / PDF_NAME
    if not target.exists() or target.stat().st_mtime < source.stat().st_mtime:
        shutil.copyfile(source, target)


def copy_plotly(app, exception):
    if exception or app.builder.format != "html":
        return
    try:
        import plotly
    except ImportError:
        logger.warning("plotly is not installed: pages with plotly figures will not draw them",
                       type="bookparts", subtype="plotly")
        return
    source = Path(plotly.__file__).parent / "package_data" / PLOTLY_JS
    target = Path(app.outdir) / "_static" / PLOTLY_JS
    target.parent.mkdir(parents=True, exist_ok=True)
    if not target.exists() or target.stat().st_size != source.stat().st_size:
        shutil.copyfile(source, target)


# ---------------------------------------------------------------------------- citations

def register_citation_style():
    """`author_year_book`: author_year, citing an entry without a year by its shorthand field."""
    from pybtex.style.template import field, first_of, optional
    from sphinxcontrib.bibtex.plugin import register_plugin
    from sphinxcontrib.bibtex.style.referencing import author_year, basic_author_year, extra_year
    from sphinxcontrib.bibtex.style.template import join, join2, node, post_text, pre_text, reference

    @node
    def year_or_shorthand(children, data):
        assert not children
        return first_of[optional[field("year")], optional[field("shorthand")]].format_data(data)

    class Parenthetical(basic_author_year.BasicAuthorYearParentheticalReferenceStyle):
        def inner(self, role_name):
            return join2(sep1=self.pre_text_sep, sep2=self.post_text_sep)[
                pre_text,
                reference[join(sep=self.author_year_sep)[
                    self.person.author_or_editor_or_title(full="s" in role_name), year_or_shorthand]],
                post_text,
            ]

    class Textual(basic_author_year.BasicAuthorYearTextualReferenceStyle):
        def inner(self, role_name):
            return join(sep=self.text_reference_sep)[
                self.person.author_or_editor_or_title(full="s" in role_name),
                join[self.bracket.left,
                     join2(sep1=self.pre_text_sep, sep2=self.post_text_sep)[
                         pre_text, reference[year_or_shorthand], post_text],
                     self.bracket.right],
            ]

    class YearOnly(extra_year.ExtraYearReferenceStyle):
        def inner(self, role_name):
            return reference[year_or_shorthand]

    replacements = {basic_author_year.BasicAuthorYearParentheticalReferenceStyle: Parenthetical,
                    basic_author_year.BasicAuthorYearTextualReferenceStyle: Textual,
                    extra_year.ExtraYearReferenceStyle: YearOnly}

    @dataclasses.dataclass
    class BookAuthorYear(author_year.AuthorYearReferenceStyle):
        def __post_init__(self):
            super().__post_init__()
            styles = []
            for style in self.styles:
                cls = replacements.get(type(style))
                if cls:
                    style = cls(**{f.name: getattr(style, f.name) for f in dataclasses.fields(style)})
                styles.append(style)
            self.styles[:] = styles
            self.role_style.update({name: style for style in styles for name in style.role_names()})

    register_plugin("sphinxcontrib.bibtex.style.referencing", "author_year_book", BookAuthorYear, force=True)


# ---------------------------------------------------------------------------- setup

def setup(app):
    app.add_domain(PaperMathDomain, override=True)
    app.connect("config-inited", configure)
    app.add_node(nodes.math_block, override=True, latex=(latex_visit_math_block, latex_depart_math_block))
    app.add_node(nodes.figure, override=True, latex=(latex_visit_figure, latex_depart_figure))
    app.connect("env-get-updated", renumber, priority=900)
    app.connect("builder-inited", read_provenance)
    app.connect("html-page-context", page_context)
    app.connect("html-page-context", download_menu, priority=600)
    app.connect("build-finished", copy_plotly)
    app.connect("build-finished", copy_pdf)
    app.connect("doctree-resolved", solutions_to_appendix, priority=900)
    register_citation_style()
    # env_version: a change of the numbering rules here re-reads every document
    return {"version": "3", "env_version": 3, "parallel_read_safe": True, "parallel_write_safe": True}
