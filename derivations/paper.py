"""The paper's statements as the ledger records them: ``data/claims.yaml``, read and validated.

Each entry says where the paper states a number or a checkable statement,
what it states, with which tolerance, and whether the book reproduces it.
This module only reads the file: ``derivations.ledger`` compares the entries
with the package's computations, and ``derivations.claims`` (which computes
them) reads from here the few stated values the paper itself uses as inputs,
so that nothing that computes a claim depends on the ledger.

>>> claim("count-bcc-cell").value
9
"""
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import sympy
import yaml

from .symbols import NAMESPACE

__all__ = ["CLAIMS_FILE", "FIELDS", "KINDS", "STATUSES", "Claim", "claim", "claims"]

CLAIMS_FILE = Path(__file__).with_name("data") / "claims.yaml"
STATUSES = ("reproduced", "differs", "not reproducible here", "pending")
KINDS = ("exact", "number", "count", "claim")
FIELDS = ("id", "where", "statement", "kind", "stated", "tolerance", "status", "reason", "notebook")


@dataclass(frozen=True)
class Claim:
    """One stated number or checkable statement of the paper (an entry of ``data/claims.yaml``).

    >>> c = claim("eq7-bcc-xi")
    >>> c.kind, c.value, c.status
    ('exact', 0, 'reproduced')
    """

    id: str
    where: str
    statement: str
    kind: str
    stated: object
    tolerance: float
    status: str
    reason: str
    notebook: str

    @property
    def value(self):
        """The stated value: a sympy expression (exact), float (number), int (count) or the claim itself."""
        if self.kind == "exact":
            return sympy.sympify(str(self.stated), locals=NAMESPACE, rational=True)
        if self.kind == "number":
            return float(self.stated)
        if self.kind == "count":
            return int(self.stated)
        return self.stated


def _validate(entry, position):
    keys = tuple(entry)
    if keys != FIELDS:
        raise ValueError(f"ledger entry {position} ({entry.get('id')!r}) has keys {keys}; expected {FIELDS}")
    if entry["kind"] not in KINDS:
        raise ValueError(f"ledger entry {entry['id']!r}: kind {entry['kind']!r} is not one of {KINDS}")
    if entry["status"] not in STATUSES:
        raise ValueError(f"ledger entry {entry['id']!r}: status {entry['status']!r} is not one of {STATUSES}")
    if entry["kind"] == "number" and not float(entry["tolerance"]) > 0:
        raise ValueError(f"ledger entry {entry['id']!r}: a number needs a positive tolerance, got {entry['tolerance']!r}")
    if entry["status"] != "reproduced" and not entry["reason"]:
        raise ValueError(f"ledger entry {entry['id']!r} is {entry['status']!r} and needs a reason")


@lru_cache(maxsize=None)
def claims(path=CLAIMS_FILE):
    """All claims by id, in the order of the file, each entry validated."""
    entries = yaml.safe_load(Path(path).read_text())
    out = {}
    for position, entry in enumerate(entries):
        _validate(entry, position)
        if entry["id"] in out:
            raise ValueError(f"ledger id {entry['id']!r} appears twice")
        out[entry["id"]] = Claim(**entry)
    return out


def claim(claim_id):
    """The claim with this id (KeyError naming it if the ledger has none).

    >>> claim("count-fcc-2").value
    63
    """
    try:
        return claims()[claim_id]
    except KeyError:
        raise KeyError(f"no claim {claim_id!r} in the ledger {CLAIMS_FILE.name}") from None
