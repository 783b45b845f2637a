"""Fixtures shared by the test files."""
import functools

import pytest

from derivations import ledger


@pytest.fixture(scope="session")
def computed_once():
    """ledger.compute with each claim computed once for the whole session: the ledger tests and the book's ledger page
    (built by tests/test_rendered_book.py) share the values."""
    return functools.lru_cache(maxsize=None)(ledger.compute)
