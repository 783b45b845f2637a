# Jupyter Book 1.x configuration (jupyter-book>=1.0.4,<2; 2.x needs the network to build).
title: "Particle rotation in granular elasticity: a re-derivation"
author: granular-rotation-book
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "tests/*", "benchmarks/*", "scripts/*", "README.md", "**.ipynb_checkpoints", ".pytest_cache/*", "derivations/*", "notebooks/*.md"]  # notebooks/*.md: the chapters' paired MyST text (jupytext); the book builds the .ipynb

execute:
  execute_notebooks: cache        # re-executes a notebook only when its code changed
  cache: _build/.jupyter_cache
  timeout: 1200
  allow_errors: false             # an error in a cell fails the build (with --warningiserror)
  run_in_temp: false

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist, substitution]

bibtex_bibfiles:
  - book/references.bib

sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinx_proof
    - sphinx-mathjax-offline   # MathJax 3 served from _static: the book reads offline
  local_extensions:
    bookparts: book/_ext       # the paper's equation and figure numbers, per-chapter exercises, provenance footer, plotly.js
    searchsnippets: book/_ext  # the search page's summaries with their formulas typeset
  config:
    bibtex_reference_style: author_year_book   # author_year; an entry without a year is cited by its shorthand (bookparts)
    math_numfig: false         # equations carry the paper's numbers (bookparts), not Sphinx's count
    numfig_format: {figure: "Fig. %s"}   # "Fig. 3 (redrawn)", "Fig. 6.1" (numbers by bookparts)
    html_static_path: [book/_static]
    html_css_files: [book.css]
    latex_elements:
      # the chapter titles carry their own number ("1. The cubic cells ..."): LaTeX adds none
      preamble: '\AtBeginDocument{\setcounter{secnumdepth}{-2}}'
    bibtex_default_style: plain
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
    nb_merge_streams: true
    nb_render_markdown_format: myst
    nb_mime_priority_overrides: [["html", "text/markdown", 5]]   # typeset checks (ledger.Check) render as MyST, not their Jupyter HTML

html:
  use_repository_button: false
  use_download_button: true
  home_page_in_navbar: true
  favicon: book/_static/favicon.svg

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

latex:
  latex_engine: xelatex
  use_jupyterbook_latex: false    # its class needs bbm.sty, which Debian ships only in the 1.4 GB texlive-fonts-extra
  latex_documents:
    targetname: granular-rotation-book.tex
