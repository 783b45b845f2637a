"""The elastic moduli of any packing, with particle rotation free or prohibited: the ``granular-moduli`` tool.

A researcher's own packing (a DEM snapshot of spheres of any radii, read by
``read_packing`` from anything ``ase.io.read`` reads, or a LAMMPS data or
dump file, into a ``spheres.Packing``) enters the book's road at its top and
goes down the same stages as the book's specimens (``ARCHITECTURE.md``),
under the contact law it was simulated with (``derivations.laws``):

- ``problems``: the packing's network under its law, rattlers removed, assembled;
- ``tensor``: the full 6 x 6 stiffness of a periodic packing (``PeriodicCell``,
  ``stiffness_tensors``), with or without the pre-stress;
- ``walls``: the uniaxial ratios of a packing between walls (``BetweenWalls``, ``uniaxial``);
- ``report``: what it means in the paper's terms: the isotropic projection
  (kappa, G, nu), how far from isotropic, the xi each of Eqs. (10)-(16) needs;
- ``state``: the packing's stress, pressure, coordination and overlaps;
- ``analysis``: one run of the command (``moduli_of``), as ``results.Moduli``
  (the one result schema: the JSON, its schema file and the text report);
- ``fields``: the per-sphere fields for OVITO;
- ``readers``: the files (extended XYZ, LAMMPS data and dump);
- ``cli``: the command ``granular-moduli FILE`` (also ``python -m derivations.packing_moduli``).

>>> from derivations import lattice
>>> stiffness_tensors(lattice.unit_cell("sc"), [1.0]).voigt.shape
(1, 6, 6)
"""
from ..lazy import lazy_names

#: Where each public name lives: a submodule is imported when one of its names is first used (PEP 562), so that the
#: command starts (and ``--help`` answers) without loading the solvers.
_WHERE = {"as_packing": "readers", "read_packing": "readers", "write_packing": "readers", "PackingState": "state",
          "PeriodicCell": "tensor", "Tensors": "tensor", "stiffness_tensors": "tensor", "BetweenWalls": "walls",
          "Uniaxial": "walls", "uniaxial": "walls", "Moduli": "results", "Row": "results", "moduli_of": "analysis",
          "main": "cli"}

__all__ = sorted(_WHERE)


__getattr__, __dir__ = lazy_names(__name__, _WHERE)
