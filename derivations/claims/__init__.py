"""The claims stage: what computes each reproduced claim of the ledger, from the package alone.

No computed value comes from the paper: only the few numbers the paper itself
uses as inputs (the glass beads' measured nu, alpha ~ 0.9) are read, through
``derivations.paper``.

One module per chapter, in the book's order (``ch01_cubic_cells`` ...
``ch11_literature``, then ``ch12_packings`` for the book's own claims about its command, checked against
LAMMPS and jax-md, and ``ch13_coordination`` for the published
results beyond the paper that chapter 13 compares with); each holds the functions its chapter shows and calls,
and a ``CLAIMS`` map from claim id to the computation of the value.
``REGISTRY`` gathers them; ``derivations.ledger.compute(claim_id)`` calls it.
Nothing here imports the ledger.

>>> from derivations.claims import REGISTRY
>>> REGISTRY["count-bcc-cell"]()
9
"""
from . import (ch01_cubic_cells, ch02_fcc_rotation, ch03_bcc_rotation, ch04_sc_shear, ch05_homogenization, ch06_arrays,
               ch07_precompression, ch08_dem, ch09_packings, ch10_specimens, ch11_literature, ch12_packings,
               ch13_coordination)

__all__ = ["CHAPTERS", "REGISTRY"]

#: The chapter modules, in the book's order.
CHAPTERS = (ch01_cubic_cells, ch02_fcc_rotation, ch03_bcc_rotation, ch04_sc_shear, ch05_homogenization, ch06_arrays,
            ch07_precompression, ch08_dem, ch09_packings, ch10_specimens, ch11_literature, ch12_packings,
            ch13_coordination)


def _gather():
    registry = {}
    for chapter in CHAPTERS:
        twice = set(registry) & set(chapter.CLAIMS)
        if twice:
            raise ValueError(f"claims {sorted(twice)} are computed in two chapters")
        registry.update(chapter.CLAIMS)
    return registry


REGISTRY = _gather()
