#!/usr/bin/env bash
# Build a PDF of the book for handing out: _build/latex/granular-rotation-book.pdf, copied into _build/html/
# where every page's download menu links it.
# Needs Debian's TeX (about 600 MB; installed here when run as root): texlive-latex-extra,
# texlive-xetex, texlive-fonts-recommended, latexmk, fonts-freefont-otf, tex-gyre.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
if ! command -v xelatex >/dev/null || ! command -v latexmk >/dev/null; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "scripts/build-pdf.sh: needs xelatex and latexmk; as root it installs them with apt-get" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq texlive-latex-extra texlive-xetex \
    texlive-fonts-recommended latexmk fonts-freefont-otf tex-gyre >/dev/null
fi
rm -rf _build/latex
.venv/bin/jupyter-book build . --builder pdflatex --keep-going
# beside the HTML book, where every page's download menu links it (the next HTML build copies it too)
if [ -d _build/html ]; then
  cp _build/latex/granular-rotation-book.pdf _build/html/
fi
echo "The PDF is at $(pwd)/_build/latex/granular-rotation-book.pdf (its figures static, the solutions in an appendix)"
