"""The search page's summaries with their formulas typeset, not shown as TeX source.

Sphinx's search shows each found page's text around the word searched for,
and the book's formulas are TeX there (MathJax typesets them only on their own
page). ``book/_static/search-snippets.js`` cuts the summary between formulas
and typesets them; this extension adds that script to the search page, and
MathJax to every page (Sphinx's "always" asset policy: by default a page
without equations of its own, as the search page, gets no MathJax).
"""

__all__ = ["SCRIPT", "setup"]

SCRIPT = "search-snippets.js"


def _search_page(app, pagename, templatename, context, doctree):
    if pagename == "search":
        app.add_js_file(SCRIPT, loading_method="defer")


def setup(app):
    app.set_html_assets_policy("always")
    app.connect("html-page-context", _search_page)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
