"""The stiffness stage: the one linear contact law (K_n, K_t) and the two backends that assemble it.

Every contact has a normal spring K_n and a tangential spring K_t (Section 2;
Part I Section 2). The law is written once, in ``blocks``, for sympy and numpy alike:
``n`` is a unit normal, a sympy Matrix (3 x 1) for the exact cells or a numpy
array (3,) or (m, 3) for arrays. Both backends (``assembly``) assemble the stiffness
K = K_n A + K_t B = sum_c w_c B_c^T D_c B_c from ``contact_block``:

- ``assemble_exact(network)``: rational matrices (sympy ``DomainMatrix``) for
  the exact solver (``derivations.solve.solve_exact``);
- ``assemble(network)``: scipy CSR matrices for the sparse solver
  (``derivations.solve.Problem``).

``operator``'s ``assemble_operator`` builds K = A + alpha B at one alpha as
6 x 6 blocks, for packings too large for the two CSR matrices.

The degrees of freedom of a sphere are (u, R theta), its translation and its
rotation times the radius (the paper's R delta theta, Appendix A).

The package re-exports the modules' public names. The backends look the law up
in ``blocks`` at each call, so a change of ``blocks.contact_matrix`` (or of
``blocks.geometric_blocks``) reaches both of them.

>>> import sympy
>>> from derivations import stiffness
>>> from derivations.symbols import K_n, K_t
>>> stiffness.contact_matrix(sympy.Matrix([1, 0, 0]), K_n, K_t)
Matrix([
[K_n,   0,   0],
[  0, K_t,   0],
[  0,   0, K_t]])
"""
from .blocks import (check_alpha, contact_block, contact_force, contact_matrix, cross_matrix, geometric_blocks,
                     geometric_forces, relative_displacement_operator)
from .assembly import Assembly, assemble, assemble_exact, compatibility_exact
from .operator import CHUNK_CONTACTS, assemble_operator

__all__ = ["Assembly", "assemble", "assemble_exact", "assemble_operator", "check_alpha", "compatibility_exact",
           "contact_block", "contact_force", "contact_matrix", "cross_matrix", "geometric_blocks", "geometric_forces",
           "relative_displacement_operator", "CHUNK_CONTACTS"]
