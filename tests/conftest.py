"""Fixtures shared by the test files."""
import functools
import os
import time

import pytest

from derivations import ledger


@pytest.fixture(scope="session")
def computed_once(tmp_path_factory):
    """ledger.compute with each claim computed once for the whole run: the ledger tests and the book's ledger page
    (built by tests/test_rendered_book.py) share the values.

    Under pytest-xdist the two run in different workers (``--dist loadscope``), and each would compute every claim
    (some 55 s). Instead the workers share them out through the run's temporary folder: the first to need a value
    goes through the claims (the second worker from the other end), takes each one no worker has taken (a file
    created exclusively), computes it and writes it (``ledger_values``, the JSON the book reads); then it reads the
    rest as the others write them. A claim whose computation fails is marked so and computed again, alone, by the
    test that asks for it (which then fails on its own); one whose value does not come within ``SHARE_TIMEOUT``
    seconds too."""
    compute = functools.lru_cache(maxsize=None)(ledger.compute)
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    if not worker:
        return compute
    from derivations import ledger_values
    from derivations.claims import REGISTRY

    folder = tmp_path_factory.getbasetemp().parent / "ledger-values"  # one folder per run, all workers'
    folder.mkdir(exist_ok=True)
    values = {}

    def share():
        order = list(REGISTRY)[::-1 if int(worker.lstrip("gw") or 0) % 2 else 1]
        for claim_id in order:
            try:
                os.close(os.open(folder / f"{claim_id}.taken", os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            except FileExistsError:
                continue
            try:
                text = ledger_values.dump_values({claim_id: compute(claim_id)})
            except Exception:  # noqa: BLE001 (the claim's own test computes it again and fails alone)
                (folder / f"{claim_id}.failed").touch()
                continue
            (folder / f"{claim_id}.partial").write_text(text)
            (folder / f"{claim_id}.partial").replace(folder / f"{claim_id}.json")
        deadline = time.monotonic() + SHARE_TIMEOUT
        for claim_id in order:
            done = folder / f"{claim_id}.json"
            while not (done.exists() or (folder / f"{claim_id}.failed").exists()) and time.monotonic() < deadline:
                time.sleep(0.05)
            if done.exists():
                values.update(ledger_values.load_values(done.read_text(), where=str(done)))

    def once(claim_id):
        if not values:
            share()
        return values[claim_id] if claim_id in values else compute(claim_id)
    return once


SHARE_TIMEOUT = 600.0  # seconds a worker waits for the claims another worker took


@pytest.fixture(scope="module")
def periodic_random_cell():
    """The book's periodic specimen periodic-3430-s1 at g = 0.02 as a packing (3423 spheres)."""
    from derivations import packing

    return packing.specimen_packing(packing.specimen("periodic-3430-s1", 0.02))
