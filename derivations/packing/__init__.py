"""Random packings of equal spheres for Section 4: generation, the compression protocol, characterisation.

The paper's six specimens (3430 and 29 660 spheres, Section 4) are not
available, so the book makes its own. A *configuration* is a jammed random
packing of equal spheres of radius R0 made by spheropack
(Lubachevsky-Stillinger, ``density="max"``, seeded), in a cube with hard
walls ("box") or periodic ("periodic"); positions are scaled so that R0 = 1.
A *specimen* is a configuration brought to a mechanical coordination by the
protocol of this module:

    every radius is scaled up by the factor 1 + g (centres fixed), R = R0 (1 + g),
    and every pair with centre distance <= 2R (1 + tol) is a linear contact
    (K_n, K_t); g = 0 is the jammed packing itself.

Walls (box only, the paper's frictionless walls through the centres of the
outermost spheres): spheropack's hard walls are at 0 and L, so the centres of
the spheres jammed against a wall lie on the plane R0 from it; these planes,
at R0 and L - R0, are the specimen's wall planes. A sphere is on a wall when
its grown sphere touches or overlaps the container wall under the same rule as
a sphere-sphere contact: centre within R (1 + tol) of the container wall.

Rattlers: a sphere that keeps fewer than ``Z_MIN`` = 4 contacts (sphere and
wall contacts together, the d + 1 rule for a frictionless sphere in 3-D) is a
rattler; the rule is applied repeatedly, because removing a rattler takes a
contact from its neighbours. Spheres outside the largest connected cluster of
the remaining contact network are set aside too. Rattlers and set-aside
spheres are REMOVED from the mechanical network (``to_atoms`` leaves them
out); they are counted and reported, never dropped silently.

    python -m derivations.packing --rebuild        # regenerate every stored configuration (minutes)
    python -m derivations.packing --statistics     # recompute data/specimens/specimens.json from the stored ones
"""
import argparse
import json
import sys
import time
from pathlib import Path

from .configurations import (CONFIGURATIONS, CONTAINERS, Configuration, GROWTHS, GROWTH_RATE, INDEX_FILE,
                             SPECIMEN_DIR, check_container, check_count, check_growth, check_tolerance,
                             generate, load_configuration, save_configuration)
from .specimens import (CONTACT_TOLERANCE, OVERLAP_TOLERANCE, Specimen, Z_MIN, atoms_contacts,
                        atoms_wall_masks, boundary_spheres, characterise, check_no_overlap, clusters,
                        contact_density_D3, fabric, fabric_anisotropy, mechanical_network, overlaps,
                        pairs_within, rattlers, specimen, specimen_contacts, specimen_wall_masks, to_atoms,
                        wall_masks, wall_planes, wall_reach)

__all__ = ["CONTAINERS", "SPECIMEN_DIR", "INDEX_FILE", "GROWTH_RATE", "CONFIGURATIONS", "GROWTHS",
           "check_count", "check_container", "check_growth", "check_tolerance", "Configuration", "generate",
           "save_configuration", "load_configuration", "CONTACT_TOLERANCE", "OVERLAP_TOLERANCE", "Z_MIN",
           "Specimen", "specimen", "pairs_within", "overlaps", "check_no_overlap", "wall_planes", "wall_masks",
           "wall_reach", "specimen_wall_masks", "specimen_contacts", "rattlers", "clusters",
           "mechanical_network", "fabric", "fabric_anisotropy", "contact_density_D3", "characterise",
           "to_atoms", "atoms_wall_masks", "atoms_contacts", "boundary_spheres", "stored_specimens",
           "write_index", "rebuild", "main"]


def stored_specimens(*, index_file=INDEX_FILE):
    """The recorded statistics of every stored specimen (list of dicts, from specimens.json).

    >>> rows = stored_specimens()
    >>> len(rows), rows[0]["name"]
    (56, 'box-3430-s1-g0')
    """
    return json.loads(Path(index_file).read_text())["specimens"]


def write_index(*, index_file=INDEX_FILE):
    """Recompute the statistics of every stored configuration at every growth and write specimens.json.

    Skipped as a doctest: it characterises all seven stored configurations at eight growths (seconds).

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:  # doctest: +SKIP
    ...     len(write_index(index_file=Path(folder) / "specimens.json"))
    56
    """
    rows = []
    for name in _progress(list(CONFIGURATIONS), "statistics"):
        load_configuration.cache_clear()
        for g in GROWTHS:
            rows.append(characterise(specimen(name, g)))
    protocol = ("radii scaled by 1 + g about fixed centres; contact: centre distance <= 2R(1 + tol); rattlers "
                f"(< {Z_MIN} sphere + wall contacts, repeated) and spheres outside the largest cluster removed")
    Path(index_file).write_text(json.dumps({"protocol": protocol, "growths": list(GROWTHS), "specimens": rows},
                                           indent=1) + "\n")
    return rows


def _progress(items, desc):
    """tqdm progress over items when run interactively, the plain items otherwise."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(items, desc=desc)
    return items


def rebuild(*, names=None):
    """Regenerate the stored configurations (all, or the named ones) and the statistics index.

    Skipped as a doctest: it regenerates the stored configurations (minutes) and rewrites their files.

    >>> len(rebuild())  # doctest: +SKIP
    56
    """
    for name in _progress(list(names or CONFIGURATIONS), "packing"):
        n, container, seed = CONFIGURATIONS[name]
        start = time.process_time()
        config = check_no_overlap(generate(n, container=container, seed=seed, name=name))
        save_configuration(config)
        print(f"{name}: phi = {config.packing_fraction:.4f}, {time.process_time() - start:.0f} s CPU", file=sys.stderr)
    load_configuration.cache_clear()
    if all((SPECIMEN_DIR / f"{name}.npz").exists() for name in CONFIGURATIONS):
        return write_index()
    return None


def main(argv=None):
    """``python -m derivations.packing``: with no option it prints its help and writes nothing.

    >>> main([])  # doctest: +ELLIPSIS
    usage: python -m derivations.packing [-h] ...
    0
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.packing", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild", action="store_true", help="regenerate every stored configuration and the index")
    parser.add_argument("--only", nargs="*", help="with --rebuild: only these configurations")
    parser.add_argument("--statistics", action="store_true", help="recompute specimens.json from the stored files")
    args = parser.parse_args(argv)
    if args.rebuild:
        rebuild(names=args.only)
    elif args.statistics:
        write_index()
    else:
        parser.print_help()
    return 0
