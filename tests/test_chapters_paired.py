"""Each chapter exists twice, as MyST text and as a notebook with outputs, and the two say the same thing.

jupytext pairs them (``formats: ipynb,md:myst``); the text is what people edit and review,
the notebook is what nbval checks and the book renders. ``bash scripts/run-chapter.sh``
syncs a pair before running it.
"""
from pathlib import Path

import jupytext
import pytest
from jupytext.compare import compare_notebooks

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem)
def test_chapter_text_and_notebook_are_in_step(notebook):
    text = notebook.with_suffix(".md")
    assert text.exists(), f"{notebook.name} has no paired MyST text {text.name}: jupytext --set-formats ipynb,md:myst"
    ipynb = jupytext.read(notebook)
    assert ipynb.metadata.get("jupytext", {}).get("formats") == "ipynb,md:myst", f"{notebook.name} is not paired"
    # inputs (cell types, sources, metadata such as tags, captions and alt texts) must agree; outputs live in the .ipynb
    compare_notebooks(jupytext.read(text), ipynb, fmt="md:myst", allow_expected_differences=False)


def test_no_chapter_text_without_its_notebook():
    orphans = [p.name for p in (ROOT / "notebooks").glob("*.md") if not p.with_suffix(".ipynb").exists()]
    assert not orphans, f"MyST chapters without a notebook: {orphans}"


def test_every_exercise_has_a_title():
    """An exercise is found by its title in the page and in the PDF's appendix of solutions (issue 25)."""
    untitled = [f"{p.name}:{n}" for p in sorted((ROOT / "notebooks").glob("*.md"))
                for n, line in enumerate(p.read_text().splitlines(), start=1) if line.strip() == "```{exercise}"]
    assert not untitled, f"exercises without a title (```{{exercise}} Title): {untitled}"
