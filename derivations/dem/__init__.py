"""The DEM cross-check in LAMMPS: the same spheres, contact law and walls as the linear solver (Sections 2.1-2.2).

``lammps_input`` writes a LAMMPS input for a set of equal spheres between
walls that is at rest under its pre-compression (a ``spheres.Packing`` of equal
radii R between walls: the cells and arrays of ``derivations.lattice``): Hookean normal spring K_n and
linear tangential spring K_t with history (GRANULAR package, ``pair_style
granular`` with ``hooke`` and ``linear_history``), friction coefficient mu so
high that nothing slips.  The spheres are drawn with the diameter 2R +
delta0 at the lattice centres, so every contact starts pre-compressed to the
overlap delta0 with normal force K_n delta0 (see derivations.precompression).

Frictionless walls through the centres of the outermost spheres: a sphere on
a wall has its wall-normal velocity prescribed (zero, or the loading velocity
on the loaded wall) and its wall-normal force zeroed by ``fix setforce``, the
sum of which it records; its tangential motion and rotation stay free, so
the wall carries no tangential force.  Loading is quasi-static: the loaded
wall moves at velocity v for a displacement delta, stops, and the cell
relaxes under contact damping and a weak viscous damping until it is at
rest; the wall forces are read at rest before and after, and nu follows
from their increments (Part I Eq. 44).  The viscous drag is defined before the
setforce fixes, so the walls' normal velocities stay prescribed; at rest the
drag is zero and the recorded sums are the contact forces alone.  Rotation free: ``fix nve/sphere``;
prohibited: ``fix nve`` (the angular velocities stay zero).

The same input file runs under MPI on a cluster: ``mpirun -np N lmp -in file``.

Which sphere sets: the protocol reads the wall forces at rest before loading,
so every sphere must be in equilibrium under the pre-compression delta0 of
its contacts (the wall-normal force of a wall sphere is the wall's). A lattice
is, by symmetry. A random specimen of ``derivations.packing`` is not: its
contact normals are random and (for g > 0) its overlaps 2R - d unequal, so the
pre-compressed spheres carry net forces of order K_n delta0 and move by more
than the loading increment before any load; it is refused, with the sphere
and its net force named, as are a periodic specimen (no walls) and unequal radii.

    python -m derivations.dem --rebuild-cache     # every case of CASES into data/cache/dem.new.json (--replace: dem.json)
    python -m derivations.dem --write-input FILE  # the LAMMPS input of the lone FCC cell
    python -m derivations.dem --rebuild-periodic  # the periodic packing's tensors into data/cache/dem_periodic.new.json

The full stiffness tensor of a small periodic random packing, strained in
LAMMPS with ``fix deform`` against the linear solver: ``dem.periodic``.
"""
import argparse
import sys

from .. import lattice, validate
from .inputs import SETTINGS, check_settings, default_settings, lammps_input, write_input
from .runs import (ALPHAS, CACHE, CASES, NEW_CACHE, REBUILD, RESULT_FIELDS, cached, case_key, contact_forces, read_cache,
                   rebuild_cache, run, run_case, wall_forces)
from .periodic import (NEW_PERIODIC_CACHE, PERIODIC_ALPHAS, PERIODIC_CACHE, PERIODIC_REBUILD, PERIODIC_ROTATIONS,
                       PERIODIC_SETTINGS, TOLERANCE_FACTOR, periodic_packing, periodic_comparison, periodic_difference,
                       periodic_linear, periodic_measured, periodic_settings, periodic_tolerance, read_periodic,
                       rebuild_periodic, relax_periodic, strain_periodic)

__all__ = ["CACHE", "NEW_CACHE", "SETTINGS", "RESULT_FIELDS", "default_settings", "check_settings", "lammps_input",
           "write_input", "wall_forces", "contact_forces", "run", "ALPHAS", "CASES", "case_key", "run_case",
           "rebuild_cache", "read_cache", "cached", "main", "REBUILD",
           "PERIODIC_CACHE", "NEW_PERIODIC_CACHE", "PERIODIC_REBUILD", "PERIODIC_SETTINGS", "PERIODIC_ALPHAS",
           "PERIODIC_ROTATIONS", "TOLERANCE_FACTOR", "periodic_settings", "relax_periodic", "strain_periodic",
           "rebuild_periodic", "read_periodic", "periodic_packing", "periodic_measured", "periodic_linear",
           "periodic_tolerance", "periodic_difference", "periodic_comparison"]


def main(argv=None):
    """``python -m derivations.dem``: with no option it prints its usage and exits with status 2.

    ``--rebuild-cache`` runs every case into ``NEW_CACHE``, beside the committed
    cache, unless given ``--replace``; ``--write-input FILE`` writes the input
    of the lone FCC cell.

    >>> main([])  # the usage goes to stderr
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.dem", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild-cache", action="store_true",
                        help=f"run every case in LAMMPS and write {NEW_CACHE.name}")
    parser.add_argument("--rebuild-periodic", action="store_true",
                        help=f"measure the periodic packing's tensors in LAMMPS and write {NEW_PERIODIC_CACHE.name}")
    parser.add_argument("--replace", action="store_true",
                        help=f"with --rebuild-cache or --rebuild-periodic: write over the committed {CACHE.name} "
                             f"or {PERIODIC_CACHE.name}")
    parser.add_argument("--write-input", metavar="FILE", help="write the LAMMPS input of the lone FCC cell to FILE")
    args = parser.parse_args(argv)
    if args.replace and not (args.rebuild_cache or args.rebuild_periodic):
        parser.error("--replace needs --rebuild-cache or --rebuild-periodic (it says where the rebuild writes)")
    if not (args.rebuild_cache or args.rebuild_periodic or args.write_input is not None):
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --rebuild-cache, --rebuild-periodic or --write-input FILE "
              "(see --help)", file=sys.stderr)
        return 2
    if args.write_input is not None:
        try:
            validate.file_target(args.write_input, name="--write-input")
        except ValueError as error:
            parser.error(str(error))
    if args.rebuild_cache:
        path = CACHE if args.replace else NEW_CACHE
        results = rebuild_cache(path=path)
        print(f"{len(results)} runs written to {path}" + ("" if args.replace else (
            f", beside the committed {CACHE.name} (unchanged): rerun with --replace to write over it")))
    if args.rebuild_periodic:
        path = PERIODIC_CACHE if args.replace else NEW_PERIODIC_CACHE
        data = rebuild_periodic(path=path)
        print(f"{len(data['runs'])} tensors written to {path}" + ("" if args.replace else (
            f", beside the committed {PERIODIC_CACHE.name} (unchanged): rerun with --replace to write over it")))
    if args.write_input is not None:
        print(write_input(lattice.cell("fcc"), args.write_input))
    return 0


