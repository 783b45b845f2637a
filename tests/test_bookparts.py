"""The book's Sphinx extension: the paper's equation and figure numbers from the labels the chapters use."""
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "book" / "_ext"))
import bookparts  # noqa: E402


@pytest.mark.parametrize("label, number", [
    ("eq-5", "5"), ("eq-05", "5"), ("eq-a14", "A.14"), ("eq-5-bcc", "5"), ("eq-4-star", "4*"),
    ("eq-4-star-ch08", "4*"), ("eq-a2-star", "A.2*"), ("eq-starred", None), ("eq:5", None), ("fig-paper-3", None)])
def test_an_equation_label_gives_the_papers_number(label, number):
    assert bookparts.paper_equation_number(label) == number


@pytest.mark.parametrize("name, number", [
    ("fig-paper-3", "3 (redrawn)"), ("fig-paper-12-a", "12 (redrawn)"), ("fig-rotation-map", None),
    ("fig-paper-x", None)])
def test_a_redrawn_figure_keeps_the_papers_number(name, number):
    assert bookparts.paper_figure_number(name) == number


def test_chapter_numbers_come_from_the_file_name():
    assert bookparts.chapter_number("notebooks/06-arrays") == "6"
    assert bookparts.chapter_number("book/ledger") is None


def test_appendix_figures_carry_the_appendix_letter():
    assert bookparts.paper_figure_number("fig-paper-a1") == "A1 (redrawn)"


def test_a_paper_figure_redrawn_twice_is_numbered_by_chapter_so_no_number_repeats():
    from types import SimpleNamespace

    env = SimpleNamespace(toc_fignumbers={
        "notebooks/05-isotropic-homogenization": {"figure": {"fig-nine": (1,), "fig-paper-8-theory": (2,)}},
        "notebooks/10-section4-random-specimens": {"figure": {"fig-paper-8": (1,), "fig-paper-9": (2,), "fig-x": (3,)}},
        "notebooks/03-bcc-with-rotation": {"figure": {"fig-paper-4": (1,)}},
    })
    assert bookparts.redrawn_more_than_once(env.toc_fignumbers) == {"8 (redrawn)"}
    bookparts.renumber(None, env)
    numbers = {i: n for by_type in env.toc_fignumbers.values() for i, n in by_type["figure"].items()}
    assert numbers["fig-paper-8-theory"] == ("5", 2) and numbers["fig-paper-8"] == ("10", 1)
    assert numbers["fig-paper-9"] == ("9 (redrawn)",) and numbers["fig-paper-4"] == ("4 (redrawn)",)
    assert numbers["fig-x"] == ("10", 2)
    texts = [".".join(map(str, n)) for n in numbers.values()]
    assert len(texts) == len(set(texts))
