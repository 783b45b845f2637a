"""The mechanics of granular-rotation-book (Fleischmann, Plesha & Drugan, Part II: particle rotation).

One data flow, one module (or small sub-package) a stage:

    spheres -> contacts -> laws -> stiffness -> boundary -> solve -> response -> homogenize -> claims

- ``spheres``: every sphere set as one validated ``Packing`` (``geometry``:
  the one neighbour search and wall rule); ``lattice`` builds the FCC, BCC
  and SC cells and n x n x n arrays (ase), ``packing`` random specimens, and
  ``packing_moduli`` reads a user's file, all into that form.
- ``contacts``: the touching pairs, branch vectors, unit normals, overlaps
  and face weights, as a ``ContactNetwork``; rattlers removed.
- ``laws``: what each contact resists, as LAMMPS's ``pair granular`` writes it
  (a normal and a tangential sub-model: linear, Hertz-Mindlin, soft sphere,
  or a table), applied to a network.
- ``stiffness``: the one linear contact law (k_n, k_t) and its backends,
  ``assemble_exact`` (sympy Rationals), ``assemble`` (scipy sparse) and
  ``assemble_operator`` (6 x 6 blocks, for 10^6 spheres).
- ``boundary``: frictionless walls, affine boundaries, the periodic cell, the
  mirror octant, and which rotations are free.
- ``solve``: the exact solver (``solve_exact``) and the sparse ones
  (``Problem`` with PARDISO, multigrid, PETSc; ``bulk_tensor``), the memory
  budget, and the zero-energy-mode analysis they share.
- ``response``: what a solution of either kind answers: wall forces,
  Poisson's ratio, xi and zeta, rotations, the boundary's work.
- ``homogenize`` (with ``tensors``, ``moduli``, ``voigt``): the cubic moduli and their
  isotropic averages (Section 3); ``literature`` the models of Section 5.
- ``claims``: for each stated number of the paper, the one function that
  computes it, by chapter; ``paper`` reads the stated numbers and ``ledger``
  compares the two (``python -m derivations.ledger``).

The experiments of the paper sit on top: ``cells`` (Sections 2.1-2.3, exact),
``arrays`` (Figs. 3 and 5, cached sweeps), ``precompression`` (Section 2.2),
``dem`` (LAMMPS, and the outside engines of chapter 12), ``loading``, ``slip``, ``rotations``,
``fitting`` and ``measurements`` (Section 4 on our specimens); beyond it, ``coordination`` and
``coordination_analysis`` (chapter 13) and ``packing_moduli`` (the command ``granular-moduli``). ``show`` and
``ledger_display`` turn results into typeset output for the book.

>>> from derivations import cells, response
>>> response.xi(cells.face_forces("fcc")[0], cells.face_forces("fcc", rotation="prohibited")[0])
11/15

See ``ARCHITECTURE.md`` for which module holds each step.
"""
