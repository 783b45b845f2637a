"""The built book in a real browser (headless Chromium): pages load, maths is typeset, images load, links resolve.

The book is built from the notebooks' stored outputs (nbval checks elsewhere in
this suite that they are what the code gives) into a temporary folder, then
every page of the table of contents is opened in Debian's Chromium through
selenium. scripts/test.sh installs chromium and chromium-driver.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest
import yaml

from derivations import ledger_page, ledger_values
from derivations.claims import REGISTRY

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM, DRIVER = shutil.which("chromium"), shutil.which("chromedriver")
pytestmark = pytest.mark.skipif(
    not (CHROMIUM and DRIVER), reason="Debian's chromium and chromium-driver are not installed (scripts/test.sh installs them)"
)
WIDE = (1400, 1000)  # the window's size (a wide screen); ``narrow`` makes it a phone's
CHROMIUM_FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--enable-unsafe-swiftshader", f"--window-size={WIDE[0]},{WIDE[1]}"]  # software WebGL for plotly's 3-D figures


BOOK_PDF = "granular-rotation-book.pdf"


def toc_pages():
    """The HTML page of every file in _toc.yml, root first."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]] + [c["file"] for part in toc["parts"] for c in part["chapters"]]
    return [f + ".html" for f in files]


@pytest.fixture(scope="module")
def html(tmp_path_factory, computed_once):
    """Build the book without executing the chapter notebooks (their stored outputs are rendered).

    The ledger and errata pages are executed: they render the ledger file, with
    the values this session computed for the ledger tests (``ledger_page.page_values``).
    """
    tmp = tmp_path_factory.mktemp("book")
    values = tmp / "ledger-values.json"
    values.write_text(ledger_values.dump_values({i: computed_once(i) for i in REGISTRY}))
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    config["execute"]["execute_notebooks"] = "force"
    config["execute"]["exclude_patterns"] = ["notebooks/*"]
    config["execute"].pop("cache", None)
    # Jupyter Book resolves local extensions relative to the config file, which is written into _build/
    config["sphinx"]["local_extensions"] = {k: str(ROOT / v) for k, v in config["sphinx"]["local_extensions"].items()}
    (ROOT / "_build").mkdir(exist_ok=True)
    config_file = ROOT / "_build" / "_config_rendered_test.yml"  # beside the sources, so relative paths hold
    config_file.write_text(yaml.safe_dump(config))
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    subprocess.run([str(jupyter_book), "build", str(ROOT), "--config", str(config_file), "--path-output", str(tmp),
                    "--warningiserror", "--keep-going", "--quiet"], check=True, capture_output=True, text=True,
                   env={**os.environ, ledger_page.VALUES_ENV: str(values)})
    return tmp / "_build" / "html"


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    from selenium import webdriver

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in CHROMIUM_FLAGS + [f"--user-data-dir={tmp_path_factory.mktemp('chromium')}"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(options=options, service=webdriver.ChromeService(executable_path=DRIVER))
    driver.set_page_load_timeout(60)
    driver.set_script_timeout(60)
    yield driver
    driver.quit()


def widen(browser):
    """Make the window 1400 px wide again after ``narrow``, on a blank page (the narrowed page is not laid out anew)."""
    if browser.get_window_size()["width"] != WIDE[0]:
        browser.get("about:blank")
        browser.set_window_size(*WIDE)


def open_page(browser, path):
    """Open a built page in the 1400 px window."""
    widen(browser)
    browser.get(path.as_uri())
    assert browser.title and "not found" not in browser.title.lower(), f"{path.name}: page did not load"


def test_ledger_and_errata_pages_render_the_ledger(html, browser):
    from derivations import ledger, ledger_page

    open_page(browser, html / "book" / "ledger.html")
    wait_for_maths(browser)
    cards = browser.execute_script("return document.querySelectorAll('.sd-card.ledger-claim[id^=\"claim-\"]').length")
    assert cards == len(ledger.claims()), f"ledger page shows {cards} claims of {len(ledger.claims())}"
    # grouped by the paper's sections: a section a group, listed in the contents sidebar, each claim in its group
    for group in ledger_page.claim_groups():
        found = browser.execute_script(
            "const t = document.getElementById(arguments[0]); if (!t) return null;"
            "const s = t.closest('section');"
            "return {n: s.querySelectorAll('.sd-card.ledger-claim[id^=\"claim-\"]').length,"
            "        title: s.querySelector('h2').innerText}", group.target)
        assert found and found["n"] == len(group.ids), f"ledger group {group.key}: {found} for {len(group.ids)} claims"
    sidebar = browser.execute_script(
        "return [...document.querySelectorAll('#pst-page-toc-nav li.toc-h2 > a')].map(a => a.textContent.trim())")
    assert [g.title for g in ledger_page.claim_groups()] == sidebar, f"the contents sidebar lists {sidebar}"
    # stated and computed typeset side by side, a status badge on every card, downloads offered
    # (a statement that holds or not shows its values as words, "holds", never as true/false)
    untypeset = browser.execute_script(
        "return [...document.querySelectorAll('.sd-card.ledger-claim')].filter(c =>"
        "  !(c.querySelector('mjx-container') || /Stated\\s+(holds|does not hold)/.test(c.innerText))"
        "  || !c.querySelector('.sd-badge')).map(c => c.id)")
    assert not untypeset, f"ledger cards without typeset values or a badge: {untypeset[:5]}"
    downloads = browser.execute_script("return [...document.querySelectorAll('a.download')].map(a => a.href)")
    assert any(d.endswith("ledger.csv") for d in downloads) and any(d.endswith("ledger.json") for d in downloads)
    open_page(browser, html / "book" / "errata.html")
    rows = browser.execute_script("return document.querySelectorAll('table tbody tr').length")
    paper_differs = [c.id for c in ledger.claims().values()
                     if c.status == "differs" and ledger_page.claim_group(c.id) not in ledger_page.BEYOND_THE_PAPER]
    assert rows == len(paper_differs), f"errata page lists {rows} differing claims of the paper's {len(paper_differs)}"


def test_every_page_of_the_table_of_contents_was_built(html):
    missing = [p for p in toc_pages() if not (html / p).exists()]
    assert not missing, f"pages missing from the build: {missing}"


@pytest.mark.parametrize("page", toc_pages())
def test_page_loads_with_typeset_maths_images_and_working_links(facts, page):
    found = facts(page)["load"]
    # maths: MathJax done, every math element holding rendered output and no error
    if found["maths"]:
        assert found["typeset"] == "ok", f"{page}: {found['typeset']}"
        assert found["untypeset"] == 0, f"{page}: {found['untypeset']} of {found['maths']} maths elements left untypeset"
        assert found["errors"] == 0, f"{page}: {found['errors']} MathJax errors"
    # images: every <img> loaded
    assert not found["broken"], f"{page}: images missing {found['broken']}"
    # internal links: the target file exists, and so does the anchor
    for link in found["links"]:
        url = urlparse(link)
        if url.scheme != "file":
            continue
        target = Path(unquote(url.path))
        if target.name == BOOK_PDF and not (ROOT / "_build" / "latex" / BOOK_PDF).exists():
            continue  # the download menu's PDF: there once scripts/build-pdf.sh has built it (test_download_menu_...)
        assert target.exists(), f"{page}: broken link to {target}"
        if url.fragment and target.suffix == ".html":
            text = target.read_text(errors="replace")
            assert f'id="{url.fragment}"' in text, f"{page}: link to missing anchor {target.name}#{url.fragment}"


# ---------------------------------------------------------------------------------------------
# The book read as a book: what a reader sees on each chapter page (issue: typeset evidence,
# hidden plumbing, one numbering, captioned figures, interactive figures, accessibility).
# Each page is opened once; one script collects what the checks below look at (`facts`).

def chapter_pages():
    return [p for p in toc_pages() if p.startswith("notebooks/")]


AUDITED = chapter_pages() + ["book/ledger.html"]
# axe's colour-contrast rule takes some 10 s of a page's 13 s audit (2026-12-25); the colours are the theme's and
# book.css's, one for every page, so it runs on the pages that hold every kind of coloured element the book has
# (code, check tables and their badges, ledger cards, the filter, figures' captions) and the other rules run on all
CONTRAST_AUDITED = ["notebooks/02-fcc-with-rotation.html", "notebooks/12-your-packings-moduli.html", "book/ledger.html"]
# The audit runs axe-core's WCAG 2.1 A and AA rules; rules whose serious or critical findings are
# accepted, with the reason (none so far):
ACCESSIBILITY_EXCEPTIONS = {}


def wait_for_maths(browser):
    """Wait until MathJax has typeset the page: "ok", what went wrong, or None on a page without maths."""
    if browser.execute_script("return document.querySelectorAll('.math').length"):
        return browser.execute_async_script(
            "const done = arguments[0];"
            "if (!window.MathJax || !MathJax.startup) { done('MathJax did not load'); return; }"
            "MathJax.startup.promise.then(() => done('ok'), e => done(String(e)));")
    return None


LOAD_SCRIPT = """
return {title: document.title, maths: document.querySelectorAll('.math').length,
        untypeset: [...document.querySelectorAll('.math')].filter(e => !e.querySelector('mjx-container')).length,
        errors: document.querySelectorAll('mjx-merror').length,
        broken: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src),
        links: [...document.querySelectorAll('a[href]')].map(a => a.href),
        downloads: [...document.querySelectorAll('.dropdown-download-buttons a, .dropdown-menu a')].map(a => a.href)};
"""


FACTS_SCRIPT = """
const article = document.querySelector('article');
const strip = (root, selectors) => { const c = root.cloneNode(true);
  c.querySelectorAll(selectors).forEach(e => e.remove()); return c; };
return {
  outputs: [...document.querySelectorAll('.cell_output')].map(o => {
    const c = strip(o, 'mjx-container, script, style, .math, .plotly-graph-div');
    // a differing claim's reason is the ledger's own prose, quoted as written (not a result)
    c.querySelectorAll('li, p').forEach(e => { if (/^(Why:|\\S+ differs:)/.test(e.textContent.trim())) e.remove(); });
    return c.textContent; }),
  text: document.body.innerText,
  images: [...document.querySelectorAll('article img')].map(i => {
    const f = i.closest('figure'); const cap = f ? f.querySelector('figcaption') : null;
    return {src: i.getAttribute('src').slice(0, 60), alt: i.getAttribute('alt') || '',
            caption: cap ? cap.innerText.trim() : '', scale: i.clientWidth / i.naturalWidth}; }),
  doubles: [...document.querySelectorAll('div.math')].filter(d =>
    d.querySelectorAll('span.eqno').length + d.querySelectorAll('mjx-labels').length > 1).map(d => d.innerText.slice(0, 60)),
  tagged: document.querySelectorAll('div.math mjx-labels').length,
  eqnos: [...document.querySelectorAll('span.eqno')].map(e => e.innerText.trim()),
  eqrefs: [...document.querySelectorAll('a.reference.internal')].map(a => a.innerText.trim()).filter(t => /^\\(\\w+(\\.\\d+)?\\*?\\)$/.test(t)),
  badges: [...document.querySelectorAll('.cell_output .sd-badge')].map(b => b.innerText),
  ledger_links: [...document.querySelectorAll('.cell_output a.reference')].map(a => a.getAttribute('href'))
    .filter(h => h.includes('ledger.html#claim-')).length,
  // headings and exercise titles name an equation without linking it (a link there shows its raw label
  // in the contents sidebar); the prose under them links it
  prose: article ? strip(article, 'a, pre, code, .math, mjx-container, .cell_output, .cell_input, script, ' +
                         'h1, h2, h3, h4, .admonition-title').textContent : '',
};
"""


@pytest.fixture(scope="module")
def facts(html, browser):
    """What a reader meets on a page at 1400 px, collected in one visit (cached): maths, images and links, outputs,
    equations, visible code, truth values, the download menu, the console, the audit (one visit, not one a test:
    a chapter's MathJax takes seconds)."""
    from axe_core_python.base import AXE_SCRIPT

    cache = {}

    def visit(page):
        if page not in cache:
            browser.get_log("browser")  # drop what earlier pages logged
            open_page(browser, html / page)
            typeset = wait_for_maths(browser)
            found = browser.execute_script(FACTS_SCRIPT)
            found["load"] = {**browser.execute_script(LOAD_SCRIPT), "typeset": typeset}
            found["visible_code"] = browser.execute_script(VISIBLE_CODE_SCRIPT)
            found["truth"] = browser.execute_script(TRUTH_SCRIPT)
            found["wide"] = browser.execute_script(PHONE_SCRIPT)
            found["console"] = [e["message"] for e in browser.get_log("browser") if e["level"] == "SEVERE"]
            if page in AUDITED:
                browser.execute_script(AXE_SCRIPT)
                found["audit"] = browser.execute_async_script(
                    "const done = arguments[arguments.length - 1];"
                    "axe.run(document, {resultTypes: ['violations'], rules: {'color-contrast': {enabled: arguments[0]}},"
                    " runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']}})"
                    ".then(r => done(r.violations), e => done(String(e)))", page in CONTRAST_AUDITED)
            found["phone"] = narrow(browser)  # last: the window stays narrow until the next page (open_page)
            cache[page] = found
        return cache[page]
    return visit


@pytest.mark.parametrize("page", toc_pages())
def test_page_logs_no_console_error(facts, page):
    errors = facts(page)["console"]
    assert not errors, f"{page}: console errors {errors}"


# A displayed result must be typeset, never a Python expression: these appear only in printed sympy strings.
RAW_PYTHON = re.compile(r"\*\*|sqrt\(|K_[nt]\*|\*K_[nt]|delta11|alpha_star|Rational\(")


@pytest.mark.parametrize("page", chapter_pages())
def test_displayed_results_are_typeset_not_python(facts, page):
    raw = [t.strip()[:120] for t in facts(page)["outputs"] if RAW_PYTHON.search(t)]
    assert not raw, f"{page}: {len(raw)} outputs show raw Python, e.g. {raw[:3]}"


@pytest.mark.parametrize("page", chapter_pages())
def test_no_nbval_marker_is_visible(facts, page):
    assert "NBVAL" not in facts(page)["text"], f"{page} shows an NBVAL marker"


@pytest.mark.parametrize("page", chapter_pages())
def test_every_image_is_a_captioned_figure_with_a_description(facts, page):
    images = facts(page)["images"]
    assert images, f"{page} has no figure"
    for image in images:
        assert image["caption"], f"{page}: image {image['src']} is not in a captioned figure"
        assert re.match(r"Fig\. (A?\d+ \(redrawn\)|\d+\.\d+)", image["caption"]), \
            f"{page}: caption without the book's figure number: {image['caption'][:80]!r}"
        alt = image["alt"]
        assert len(alt) >= 25 and not re.search(r"\.(png|svg|jpe?g)$", alt) and "/" not in alt[:40], \
            f"{page}: image {image['src']} has no descriptive alt text ({alt!r})"
        # at 1400 px a figure is not shrunk until its ticks are unreadable (matplotlib's text is drawn at 10-12 pt)
        assert image["scale"] >= 0.55, f"{page}: {image['caption'][:40]!r} is shown at {image['scale']:.0%} of its size"


@pytest.mark.parametrize("page", toc_pages())
def test_no_equation_carries_two_numbers(facts, page):
    found = facts(page)
    assert not found["doubles"], f"{page}: equations with two numbers: {found['doubles']}"
    assert found["tagged"] == 0, f"{page}: {found['tagged']} equations numbered by a \\tag instead of the paper's label"


def test_equation_numbers_are_the_papers(facts):
    numbers = facts("notebooks/01-cubic-cells-without-rotation.html")["eqnos"]
    assert numbers[:5] == ["(1)", "(2)", "(3)", "(4)", "(6)"], numbers
    assert facts("notebooks/02-fcc-with-rotation.html")["eqnos"].count("(A.14)") == 1
    refs = facts("notebooks/05-isotropic-homogenization.html")["eqrefs"]
    assert "(9)" in refs and "(15)" in refs, f"chapter 5 does not link Eqs. (9), (15): {sorted(set(refs))}"


def displayed_equation_numbers(html):
    """The paper's equation numbers that the book displays somewhere (the numbers beside labelled equations)."""
    numbers = set()
    for page in toc_pages():
        numbers |= set(re.findall(r'<span class="eqno">\((\w+(?:\.\d+)?)\)', (html / page).read_text()))
    return numbers


@pytest.mark.parametrize("page", chapter_pages())
def test_every_cited_equation_that_the_book_displays_is_linked(html, facts, page):
    displayed = displayed_equation_numbers(html)
    prose = facts(page)["prose"]
    unlinked = sorted({n for n in re.findall(r"Eq\. \((\d+)\)(?!\*)", prose) if n in displayed}, key=int)
    assert not unlinked, f"{page}: 'Eq. (n)' without a link to the displayed equation, n = {unlinked}"


def test_typeset_checks_show_a_badge_and_link_to_the_ledger(facts):
    found = facts("notebooks/02-fcc-with-rotation.html")
    badges = found["badges"]
    assert badges.count("reproduced") >= 30 and "differs" in badges, badges[:5]
    assert found["ledger_links"] >= len(badges), f"{len(badges)} badges but {found['ledger_links']} ledger links"


@pytest.mark.parametrize("page", AUDITED)
def test_page_passes_an_accessibility_audit(facts, page):
    results = facts(page)["audit"]
    assert isinstance(results, list), f"{page}: axe-core failed: {results}"
    bad = [f"{v['id']} ({v['impact']}, {len(v['nodes'])} nodes): {v['help']}; e.g. {v['nodes'][0]['html'][:100]}"
           for v in results if v["impact"] in ("serious", "critical") and v["id"] not in ACCESSIBILITY_EXCEPTIONS]
    assert not bad, f"{page}: accessibility violations:\n" + "\n".join(bad)


@pytest.mark.parametrize("page", chapter_pages())
def test_pages_fit_a_phone(phone, page):
    overflow = phone[page]["overflow_375"]
    assert overflow <= 1, f"{page}: the page is {overflow} px wider than a 375 px phone screen"


# (page, kind, the figure's selector): chapter 2's slider of xi and its turnable Fig. A1, chapter 6's 3-D rotations
INTERACTIVE = [("notebooks/02-fcc-with-rotation.html", "slider", "#plotly-fig2-xi"),
               ("notebooks/02-fcc-with-rotation.html", "3-D", "#plotly-fig-a1"),
               ("notebooks/06-arrays.html", "3-D", ".plotly-graph-div")]


@pytest.mark.parametrize("page, kind, selector", INTERACTIVE)
def test_interactive_figure_renders_and_responds(html, browser, page, kind, selector):
    from selenium.webdriver.common.action_chains import ActionChains

    open_page(browser, html / page)
    rendered = browser.execute_script(
        "return [...document.querySelectorAll('.plotly-graph-div')].map(d => !!(d._fullLayout && d.querySelector('.main-svg')))")
    assert rendered and all(rendered), f"{page}: plotly figures did not render ({rendered})"
    div = browser.find_element("css selector", selector)
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'})", div)
    if kind == "slider":
        before = browser.execute_script("return JSON.stringify(arguments[0].data.map(t => t.y))", div)
        rail = div.find_element("css selector", ".slider-rail-rect")
        ActionChains(browser).move_to_element_with_offset(rail, -rail.size["width"] // 2 + 3, 0).click().perform()
        after = browser.execute_script("return JSON.stringify(arguments[0].data.map(t => t.y))", div)
    else:
        before = browser.execute_script("return JSON.stringify(arguments[0]._fullLayout.scene.camera.eye)", div)
        assert browser.execute_script("return !!arguments[0].querySelector('canvas')", div), \
            f"{page}: the 3-D figure drew no WebGL canvas"
        ActionChains(browser).move_to_element(div).click_and_hold().move_by_offset(120, 40).release().perform()
        after = browser.execute_script("return JSON.stringify(arguments[0]._fullLayout.scene.camera.eye)", div)
    assert after != before, f"{page}: the {kind} figure {selector} did not respond to the input"



# ---------------------------------------------------------------------------------------------
# The book as teaching material (issue 25): only teaching code on the page, no truth values shown as
# true/false, one figure numbering, a phone layout (check tables stack, equations fit), the PDF in the
# download menu, a ledger a reader can filter.

TEACHING_PAGES = chapter_pages()  # every chapter, 1-13

VISIBLE_CODE_SCRIPT = """
return [...document.querySelectorAll('.cell')].filter(c => !c.classList.contains('tag_hide-input'))
  .map(c => c.querySelector(':scope > .cell_input')).filter(i => i && !i.closest('details')).map(i => i.innerText);
"""


@pytest.mark.parametrize("page", TEACHING_PAGES)
def test_only_teaching_code_is_visible(facts, page):
    visible = facts(page)["visible_code"]
    formatting = [t[:80] for t in visible if re.search(r"\bshow\.|display\(|Markdown\(|f\"[^\"]*\$", t)]
    checking = [t[:80] for t in visible if re.search(r"^\s*assert\b|ledger\.check|np\.testing", t, flags=re.M)]
    assert not formatting, f"{page}: visible cells that format results: {formatting[:3]}"
    assert not checking, f"{page}: visible cells that check: {checking[:3]}"


TRUTH_SCRIPT = """
const words = /^(true|false)$/i;
const cells = [...document.querySelectorAll('article td, article dd, .ledger-claim p')].filter(e =>
  words.test(e.innerText.trim()) || /(stated|computed)\\s*:?\\s*(true|false)\\b/i.test(e.innerText));
const maths = [...document.querySelectorAll('article mjx-container mjx-assistive-mml')].filter(m =>
  /\\b(true|false)\\b/.test(m.textContent));
return cells.length + maths.length;
"""


@pytest.mark.parametrize("page", TEACHING_PAGES + ["book/ledger.html", "book/errata.html"])
def test_no_value_is_shown_as_true_or_false(facts, page):
    shown = facts(page)["truth"]
    assert shown == 0, f"{page}: {shown} values shown as true/false (a property holds or does not: say so)"


def test_figure_numbers_are_unique_in_the_book_and_every_reference_resolves(html):
    numbers, references = [], []
    for page in chapter_pages():
        text = (html / page).read_text()
        numbers += re.findall(r'<span class="caption-number">Fig\. ([^<]+?)\s*</span>', text)
        references += re.findall(r'<span class="std std-numref">Fig\. ([^<]+?)</span>', text)
    repeated = sorted({n for n in numbers if numbers.count(n) > 1})
    assert not repeated, f"figure numbers given twice: {repeated}"
    assert "A1 (redrawn)" in numbers and "4 (redrawn)" in numbers, numbers
    assert not any(n.startswith("8 (redrawn)") for n in numbers), "the paper's Fig. 8 is redrawn twice: no 'Fig. 8 (redrawn)'"
    unresolved = sorted(set(references) - set(numbers))
    assert not unresolved, f"references to figure numbers no caption carries: {unresolved}"


@pytest.mark.parametrize("page", ["book/intro.html", "notebooks/02-fcc-with-rotation.html", "book/ledger.html"])
def test_download_menu_links_the_books_pdf(html, facts, page):
    links = facts(page)["load"]["downloads"]
    pdf = [link for link in links if link.endswith("/" + BOOK_PDF)]
    assert pdf, f"{page}: the download menu does not link the book's PDF ({links})"
    target = Path(unquote(urlparse(pdf[0]).path))
    assert target.parent == html, f"{page}: the PDF link points to {target}, not beside the HTML"
    if (ROOT / "_build" / "latex" / BOOK_PDF).exists():
        assert target.exists() and target.read_bytes()[:5] == b"%PDF-", f"{page}: {target} is not the built PDF"


def test_the_landing_page_title_is_not_doubled(facts):
    title = facts("book/intro.html")["load"]["title"]
    assert title.count("Particle rotation in granular elasticity") == 1, title


PHONE = 400
PHONE_SCRIPT = """
const vw = document.documentElement.clientWidth;
const tables = [...document.querySelectorAll('article table')].filter(t => t.querySelector('.sd-badge'));
const lost = tables.filter(t => [...t.querySelectorAll('tbody tr')].some(tr => [...tr.children].some(c => {
  const r = c.getBoundingClientRect(); return r.width < 4 || r.right > vw + 1 || r.left < -1; })));
const unstacked = tables.filter(t => !t.closest('.stacking-table'));
const displays = [...document.querySelectorAll('article mjx-container[display="true"]')];
const scrolls = displays.filter(m => m.scrollWidth > m.clientWidth + 2)
  .map(m => (m.querySelector('mjx-assistive-mml') || m).textContent.slice(0, 40));
const clipped = displays.filter(m => m.scrollHeight > m.clientHeight + 2).length;
const covered = [...document.querySelectorAll('article div.math')].filter(d => {
  const n = d.querySelector(':scope > .eqno'), m = d.querySelector('mjx-math');
  if (!n || !m) return false; const a = n.getBoundingClientRect(), b = m.getBoundingClientRect();
  return a.left < b.right - 2 && a.right > b.left + 2 && a.top < b.bottom - 2 && a.bottom > b.top + 2; }).length;
return {tables: tables.length, lost: lost.length, unstacked: unstacked.length, scrolls: scrolls, clipped: clipped,
        covered: covered, overflow: document.documentElement.scrollWidth - window.innerWidth};
"""


def narrow(browser):
    """The open page laid out again in a 400 px phone viewport (``PHONE_SCRIPT``), and whether it fits 375 px. The
    page is not reloaded: its CSS (media queries) lays it out anew, and MathJax's output does not depend on the width.
    The window stays 375 px wide: ``widen`` (``open_page``) makes it wide before the next page opens."""
    settle = "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done()));"
    browser.set_window_size(PHONE, 900)
    browser.execute_async_script(settle)
    found = browser.execute_script(PHONE_SCRIPT)
    browser.set_window_size(375, 900)  # the narrowest common phone: the page, laid out again, still fits
    browser.execute_async_script(settle)
    found["overflow_375"] = browser.execute_script("return document.documentElement.scrollWidth - window.innerWidth")
    return found


@pytest.fixture(scope="module")
def phone(facts):
    """What each teaching page looks like in a 400 px phone viewport, and whether it fits 375 px (``narrow``, on the
    visit that ``facts`` makes)."""
    return {page: facts(page)["phone"] for page in TEACHING_PAGES + ["book/ledger.html", "book/errata.html"]}


@pytest.mark.parametrize("page", TEACHING_PAGES + ["book/errata.html"])
def test_check_tables_stack_on_a_phone_and_lose_no_column(phone, page):
    found = phone[page]
    assert found["unstacked"] == 0, f"{page}: {found['unstacked']} check tables that do not stack at {PHONE} px"
    assert found["lost"] == 0, f"{page}: {found['lost']} of {found['tables']} check tables lose a cell off a {PHONE} px screen"
    assert found["overflow"] <= 1, f"{page}: the page is {found['overflow']} px wider than a {PHONE} px screen"


def test_equations_fit_a_phone_but_a_handful(phone):
    scrolling = {p: f["scrolls"] for p, f in phone.items() if f["scrolls"]}
    total = sum(len(s) for s in scrolling.values())
    # the wide matrices (chapter 1's contact matrix and FCC stiffness, chapter 11's) and the self-consistent
    # formulas of Eqs. (14), (15) as the ledger states them cannot break: they scroll inside themselves
    # (chapter 12's two 6 x 6 tensors of a random packing stand under their names, and fit)
    assert total <= 8, f"{total} displayed equations scroll at {PHONE} px: {scrolling}"
    covered = {p: f["covered"] for p, f in phone.items() if f["covered"]}
    assert not covered, f"equation numbers covering their equation at {PHONE} px: {covered}"
    clipped = {p: f["clipped"] for p, f in phone.items() if f["clipped"]}
    assert not clipped, f"equations clipped at {PHONE} px: {clipped}"


@pytest.mark.parametrize("page", TEACHING_PAGES)
def test_no_equation_is_clipped_or_scrolls_on_a_wide_screen(facts, page):
    found = facts(page)["wide"]
    assert not found["scrolls"] and not found["clipped"], \
        f"{page}: at 1400 px {len(found['scrolls'])} equations scroll ({found['scrolls'][:3]}), {found['clipped']} clipped"


def test_ledger_filter_narrows_the_claims_by_status_section_and_text(html, browser):
    from derivations import ledger

    open_page(browser, html / "book" / "ledger.html")
    total = len(ledger.claims())
    shown = lambda: browser.execute_script(
        "return [...document.querySelectorAll('.sd-card.ledger-claim')].filter(c => c.offsetParent !== null).length")
    assert shown() == total
    browser.execute_script("const s = document.getElementById('ledger-filter-status'); s.value = 'differs';"
                           "s.dispatchEvent(new Event('change'))")
    differs = sum(1 for c in ledger.claims().values() if c.status == "differs")
    assert shown() == differs, f"status 'differs' shows {shown()} cards, the ledger has {differs}"
    text = browser.find_element("id", "ledger-filter-text")
    text.send_keys("gap")
    narrowed = browser.execute_script(
        "return [...document.querySelectorAll('.sd-card.ledger-claim')].filter(c => c.offsetParent !== null)"
        ".map(c => c.id)")
    assert narrowed and len(narrowed) < differs and "claim-s21-fcc-gap-xi" in narrowed, narrowed
    browser.find_element("id", "ledger-filter-reset").click()
    from derivations import ledger_page
    appendix = next(g for g in ledger_page.claim_groups() if g.key == "appendix-a")
    browser.execute_script("const s = document.getElementById('ledger-filter-section');"
                           "s.value = [...s.options].find(o => o.textContent === arguments[0]).value;"
                           "s.dispatchEvent(new Event('change'))", appendix.title)
    assert shown() == len(appendix.ids)
    count = browser.find_element("id", "ledger-filter-count").text
    assert f"{len(appendix.ids)} of {total}" in count, count


RAW_TEX = re.compile(r"\\[A-Za-z]{2,}|\\[()\[\]]|\$|\^\{|_\{")


@pytest.fixture(scope="module")
def served(html):
    """The built book over HTTP on localhost (the search page fetches the pages it quotes: file:// cannot)."""
    import functools
    import http.server
    import threading

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(html)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@pytest.mark.parametrize("query", ["coordination", "tangential stiffness"])
def test_search_summaries_show_typeset_mathematics_not_tex(served, browser, query):
    widen(browser)
    browser.get(f"{served}/search.html?q={query.replace(' ', '+')}")
    found = browser.execute_async_script(
        "const done = arguments[0], t0 = Date.now();"
        "(function poll() {"
        "  const items = [...document.querySelectorAll('#search-results li')];"
        "  const summaries = items.map(li => li.querySelector('p.context')).filter(Boolean);"
        "  const busy = !document.querySelector('#search-results h2') || summaries.length < items.length"
        "    || summaries.some(p => p.querySelector('.math:not(:has(mjx-container))'));"
        "  if (busy && Date.now() - t0 < 30000) { setTimeout(poll, 200); return; }"
        "  done({items: items.length, texts: summaries.map(p => p.innerText),"
        "        typeset: summaries.filter(p => p.querySelector('mjx-container')).length});"
        "})();")
    assert found["items"] >= 5 and len(found["texts"]) == found["items"], found
    raw = [t for t in found["texts"] if RAW_TEX.search(t)]
    assert not raw, f"{len(raw)} of {found['items']} search summaries for {query!r} show TeX: {raw[:2]}"
    assert found["typeset"] >= 3, f"only {found['typeset']} summaries for {query!r} hold a typeset formula"
