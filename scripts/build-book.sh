#!/usr/bin/env bash
# Install everything, then build the book: executes the notebooks (cached in _build/.jupyter_cache)
# and writes the HTML to _build/html/index.html. Warnings, and notebook errors, fail the build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
.venv/bin/jupyter-book build . --warningiserror --keep-going "$@"
echo "The book is at $(pwd)/_build/html/index.html"
# the download menu of every page links the book's PDF (granular-rotation-book.pdf beside the HTML): build it
# when TeX is here (it reuses the notebooks executed above, about 2 minutes); without TeX, say how
if command -v xelatex >/dev/null && command -v latexmk >/dev/null; then
  bash scripts/build-pdf.sh
else
  echo "No TeX here: the download menu's PDF link is empty until bash scripts/build-pdf.sh builds it (as root it installs TeX)"
fi
