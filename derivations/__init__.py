"""The mechanics of granular-rotation-book (Fleischmann, Plesha & Drugan, Part II: particle rotation).

One data flow, one module (or small sub-package) a stage:

    lattice -> contacts -> stiffness -> boundary -> solve -> response -> homogenize -> claims

- ``lattice``: the FCC, BCC and SC cells and n x n x n arrays (ase); ``packing``
  builds random specimens in the same form.
- ``contacts``: the touching pairs, unit normals and face weights;
  ``contacts.network`` is the set of active contacts (gaps removed) that both
  solvers take.
- ``stiffness``: the one linear contact law (K_n, K_t) and its two backends,
  ``assemble_exact`` (sympy Rationals) and ``assemble`` (scipy sparse).
- ``boundary``: frictionless walls, affine boundaries, the periodic cell, the
  mirror octant, and which rotations are free.
- ``solve``: the exact solver (``solve_exact``) and the sparse one
  (``Problem``, PARDISO), with the zero-energy-mode analysis they share.
- ``response``: what a solution of either kind answers: wall forces,
  Poisson's ratio, xi and zeta, rotations, the boundary's work.
- ``homogenize`` (with ``tensors``, ``moduli``): the cubic moduli and their
  isotropic averages (Section 3); ``literature`` the models of Section 5.
- ``claims``: for each stated number of the paper, the one function that
  computes it, by chapter; ``paper`` reads the stated numbers and ``ledger``
  compares the two (``python -m derivations.ledger``).

The experiments of the paper sit on top: ``cells`` (Sections 2.1-2.3, exact),
``arrays`` (Figs. 3 and 5, cached sweeps), ``precompression`` (Section 2.2),
``dem`` (LAMMPS), ``loading``, ``slip``, ``rotations``, ``fitting`` and ``measurements`` (Section 4 on
our specimens). ``show`` and
``ledger_display`` turn results into typeset output for the book.

>>> from derivations import cells, response
>>> response.xi(cells.face_forces("fcc")[0], cells.face_forces("fcc", rotation="prohibited")[0])
11/15

See ``ARCHITECTURE.md`` for which module holds each step.
"""
