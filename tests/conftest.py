"""Fixtures shared by the test files."""
import functools

import pytest

from derivations import ledger


@pytest.fixture(scope="session")
def computed_once():
    """ledger.compute with each claim computed once for the whole session: the ledger tests and the book's ledger page
    (built by tests/test_rendered_book.py) share the values."""
    return functools.lru_cache(maxsize=None)(ledger.compute)


@pytest.fixture(scope="module")
def periodic_random_cell():
    """The book's periodic specimen periodic-3430-s1 at g = 0.02 as a packing (3423 spheres)."""
    from derivations import packing

    return packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.02))
