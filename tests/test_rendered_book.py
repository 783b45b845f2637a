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
CHROMIUM_FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--enable-unsafe-swiftshader", "--window-size=1400,1000"]  # software WebGL for plotly's 3-D figures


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


def open_page(browser, path):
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
    untypeset = browser.execute_script(
        "return [...document.querySelectorAll('.sd-card.ledger-claim')].filter(c =>"
        "  !c.querySelector('mjx-container') || !c.querySelector('.sd-badge')).map(c => c.id)")
    assert not untypeset, f"ledger cards without typeset values or a badge: {untypeset[:5]}"
    downloads = browser.execute_script("return [...document.querySelectorAll('a.download')].map(a => a.href)")
    assert any(d.endswith("ledger.csv") for d in downloads) and any(d.endswith("ledger.json") for d in downloads)
    open_page(browser, html / "book" / "errata.html")
    rows = browser.execute_script("return document.querySelectorAll('table tbody tr').length")
    paper_differs = [c.id for c in ledger.claims().values()
                     if c.status == "differs" and ledger_page.claim_group(c.id) != "literature"]  # the paper's own
    assert rows == len(paper_differs), f"errata page lists {rows} differing claims of the paper's {len(paper_differs)}"


def test_every_page_of_the_table_of_contents_was_built(html):
    missing = [p for p in toc_pages() if not (html / p).exists()]
    assert not missing, f"pages missing from the build: {missing}"


@pytest.mark.parametrize("page", toc_pages())
def test_page_loads_with_typeset_maths_images_and_working_links(html, browser, page):
    path = html / page
    open_page(browser, path)
    # maths: wait for MathJax, then every math element must hold rendered output and no error
    n_math = browser.execute_script("return document.querySelectorAll('.math').length")
    if n_math:
        typeset = browser.execute_async_script(
            "const done = arguments[0];"
            "if (!window.MathJax || !MathJax.startup) { done('MathJax did not load'); return; }"
            "MathJax.startup.promise.then(() => done('ok'), e => done(String(e)));")
        assert typeset == "ok", f"{page}: {typeset}"
        raw = browser.execute_script(
            "return [...document.querySelectorAll('.math')].filter(e => !e.querySelector('mjx-container')).length")
        assert raw == 0, f"{page}: {raw} of {n_math} maths elements left untypeset"
        errors = browser.execute_script("return document.querySelectorAll('mjx-merror').length")
        assert errors == 0, f"{page}: {errors} MathJax errors"
    # images: every <img> loaded
    broken = browser.execute_script(
        "return [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src)")
    assert not broken, f"{page}: images missing {broken}"
    # internal links: the target file exists, and so does the anchor
    links = browser.execute_script("return [...document.querySelectorAll('a[href]')].map(a => a.href)")
    for link in links:
        url = urlparse(link)
        if url.scheme != "file":
            continue
        target = Path(unquote(url.path))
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
# The audit runs axe-core's WCAG 2.1 A and AA rules; rules whose serious or critical findings are
# accepted, with the reason (none so far):
ACCESSIBILITY_EXCEPTIONS = {}


def wait_for_maths(browser):
    if browser.execute_script("return document.querySelectorAll('.math').length"):
        browser.execute_async_script(
            "const done = arguments[0];"
            "if (!window.MathJax || !MathJax.startup) { done(); return; }"
            "MathJax.startup.promise.then(() => done(), () => done());")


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
    """What a reader meets on a page, collected in one visit (cached): outputs, images, equations, console, audit."""
    from axe_core_python.base import AXE_SCRIPT

    cache = {}

    def visit(page):
        if page not in cache:
            browser.get_log("browser")  # drop what earlier pages logged
            open_page(browser, html / page)
            wait_for_maths(browser)
            found = browser.execute_script(FACTS_SCRIPT)
            found["console"] = [e["message"] for e in browser.get_log("browser") if e["level"] == "SEVERE"]
            if page in AUDITED:
                browser.execute_script(AXE_SCRIPT)
                found["audit"] = browser.execute_async_script(
                    "const done = arguments[arguments.length - 1];"
                    "axe.run(document, {resultTypes: ['violations'], runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']}}).then(r => done(r.violations), e => done(String(e)))")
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
        assert re.match(r"Fig\. (\d+ \(redrawn\)|\d+\.\d+)", image["caption"]), \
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
def test_pages_fit_a_phone(html, browser, page):
    browser.set_window_size(375, 800)
    try:
        open_page(browser, html / page)
        wait_for_maths(browser)
        overflow = browser.execute_script("return document.documentElement.scrollWidth - window.innerWidth")
        assert overflow <= 1, f"{page}: the page is {overflow} px wider than a 375 px phone screen"
    finally:
        browser.set_window_size(1400, 1000)


INTERACTIVE = {"notebooks/02-fcc-with-rotation.html": "slider", "notebooks/06-arrays.html": "3-D"}


@pytest.mark.parametrize("page", sorted(INTERACTIVE))
def test_interactive_figure_renders_and_responds(html, browser, page):
    from selenium.webdriver.common.action_chains import ActionChains

    open_page(browser, html / page)
    rendered = browser.execute_script(
        "return [...document.querySelectorAll('.plotly-graph-div')].map(d => !!(d._fullLayout && d.querySelector('.main-svg')))")
    assert rendered and all(rendered), f"{page}: plotly figures did not render ({rendered})"
    div = browser.find_element("css selector", ".plotly-graph-div")
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'})", div)
    if INTERACTIVE[page] == "slider":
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
    assert after != before, f"{page}: the {INTERACTIVE[page]} figure did not respond to the input"
