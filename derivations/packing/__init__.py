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
spheres are REMOVED from the mechanical network (``specimen_packing``
leaves them out); they are counted and reported, never dropped silently.

    python -m derivations.packing --rebuild        # regenerate every configuration into data/specimens.new/ (minutes)
    python -m derivations.packing --statistics     # recompute the index into data/specimens/specimens.new.json
    python -m derivations.packing --rebuild --only periodic-100000-s1   # a large one (about an hour of CPU)

Neither overwrites the committed files: each says where it wrote and whether
the result equals the committed one; add ``--replace`` to write over them.

The large stored configurations (``LARGE_CONFIGURATIONS``: 100 000 spheres,
periodic, seed 1, for the benchmarks) are stored, seeded and checked on load
like the others, but rebuilt only when named with ``--only``, and kept out of
``CONFIGURATIONS``, of the index specimens.json and of every chapter's table.
"""
import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

from .. import validate

from .configurations import (CONFIGURATIONS, CONTAINERS, Configuration, GROWTHS, GROWTH_RATE, INDEX_FILE, INDEX_ROW,
                             LARGE_CONFIGURATIONS, SPECIMEN_DIR, STORED_ARRAYS, check_container, check_count, check_growth,
                             check_tolerance, generate)
from .statistics import (OVERLAP_TOLERANCE, Z_MIN, clusters, contact_density_D3, fabric, fabric_anisotropy, overlaps,
                         pairs_within, rattlers)
from .storage import load_configuration, read_configuration, read_index, save_configuration
from .specimens import (CONTACT_TOLERANCE, Specimen, boundary_spheres, characterise, check_no_overlap,
                        mechanical_network, specimen, specimen_contacts, specimen_packing, specimen_wall_masks,
                        wall_planes, wall_reach)

__all__ = ["CONTAINERS", "SPECIMEN_DIR", "NEW_DIR", "NEW_INDEX_FILE", "INDEX_FILE", "GROWTH_RATE", "CONFIGURATIONS",
           "LARGE_CONFIGURATIONS", "GROWTHS",
           "STORED_ARRAYS", "INDEX_ROW", "read_configuration", "read_index", "check_count", "check_container", "check_growth", "check_tolerance", "Configuration", "generate",
           "save_configuration", "load_configuration", "CONTACT_TOLERANCE", "OVERLAP_TOLERANCE", "Z_MIN",
           "Specimen", "specimen", "pairs_within", "overlaps", "check_no_overlap", "wall_planes",
           "wall_reach", "specimen_wall_masks", "specimen_contacts", "rattlers", "clusters",
           "mechanical_network", "fabric", "fabric_anisotropy", "contact_density_D3", "characterise",
           "specimen_packing", "boundary_spheres", "stored_specimens", "write_index", "rebuild", "main"]


#: Where ``--rebuild`` writes its configurations and index unless told ``--replace`` (beside data/specimens/).
NEW_DIR = SPECIMEN_DIR.with_name("specimens.new")
#: Where ``--statistics`` writes the index unless told ``--replace`` (beside specimens.json).
NEW_INDEX_FILE = INDEX_FILE.with_name("specimens.new.json")


def stored_specimens(*, index_file=INDEX_FILE):
    """The recorded statistics of every stored specimen (list of dicts, from specimens.json, checked on load).

    >>> rows = stored_specimens()
    >>> len(rows), rows[0]["name"]
    (56, 'box-3430-s1-g0')
    """
    return read_index(index_file=index_file)["specimens"]


def write_index(*, index_file=INDEX_FILE, directory=SPECIMEN_DIR):
    """Recompute the statistics of every configuration in ``directory`` at every growth and write specimens.json.

    The file is written atomically (a temporary file renamed over it).
    Skipped as a doctest: it characterises all seven stored configurations at eight growths (seconds).

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:  # doctest: +SKIP
    ...     len(write_index(index_file=Path(folder) / "specimens.json"))
    56
    """
    if not isinstance(index_file, (str, os.PathLike)) or str(index_file) == "":
        raise ValueError(f"index_file = {index_file!r} must be a file path (str or pathlib.Path)")
    index_file = Path(index_file)
    if not index_file.parent.is_dir():
        raise ValueError(f"index_file = {str(index_file)!r}: its folder {str(index_file.parent)!r} does not exist "
                         "(create it first, or give a path in an existing folder)")
    if index_file.is_dir():
        raise ValueError(f"index_file = {str(index_file)!r} is a directory: give a file path")
    rows = []
    for name in _progress(list(CONFIGURATIONS), "statistics"):
        load_configuration.cache_clear()
        config = load_configuration(name, Path(directory))
        for g in GROWTHS:
            rows.append(characterise(Specimen(config, check_growth(g))))
    protocol = ("radii scaled by 1 + g about fixed centres; contact: centre distance <= 2R(1 + tol); rattlers "
                f"(< {Z_MIN} sphere + wall contacts, repeated) and spheres outside the largest cluster removed")
    text = json.dumps({"protocol": protocol, "growths": list(GROWTHS), "specimens": rows}, indent=1) + "\n"
    validate.write_atomically(index_file, text)
    return rows


def _progress(items, desc):
    """tqdm progress over items when run interactively, the plain items otherwise."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(items, desc=desc)
    return items


def rebuild(*, names=None, directory=SPECIMEN_DIR):
    """Regenerate the stored configurations (all, or the named ones) into ``directory``, then its index.

    ``names``: of ``CONFIGURATIONS`` or ``LARGE_CONFIGURATIONS``; the default,
    every configuration of ``CONFIGURATIONS`` (a large one is rebuilt only
    when named). The index (``directory``/specimens.json) is rewritten when
    the directory holds every configuration of ``CONFIGURATIONS`` and one of
    them was rebuilt; the return value is its rows, else None. Unknown names
    are refused before anything is generated. Skipped as a doctest: it
    regenerates the stored configurations (minutes; periodic-100000-s1 took
    3313 s of CPU).

    >>> len(rebuild(directory=NEW_DIR))  # doctest: +SKIP
    56
    >>> rebuild(names=["box-1-s9"])
    Traceback (most recent call last):
    ...
    ValueError: unknown configurations ['box-1-s9']: stored are box-3430-s1, box-3430-s2, box-3430-s3, periodic-3430-s1, box-29660-s1, box-29660-s2, box-29660-s3, periodic-100000-s1
    """
    if names is not None and (isinstance(names, str) or not all(isinstance(x, str) for x in names)):
        raise ValueError(f"names = {names!r} must be a list of configuration names (e.g. ['box-3430-s1']), "
                         "not a single string")
    registered = {**CONFIGURATIONS, **LARGE_CONFIGURATIONS}
    unknown = sorted(set(names or ()) - set(registered))
    if unknown:
        raise ValueError(f"unknown configurations {unknown}: stored are {', '.join(registered)}")
    directory = Path(directory)
    names = list(names or CONFIGURATIONS)
    for name in _progress(names, "packing"):
        n, container, seed = registered[name]
        start = time.process_time()
        config = check_no_overlap(generate(n, container=container, seed=seed, name=name))
        save_configuration(config, directory=directory)
        print(f"{name}: phi = {config.packing_fraction:.4f}, {time.process_time() - start:.0f} s CPU", file=sys.stderr)
    load_configuration.cache_clear()
    if any(name in CONFIGURATIONS for name in names) and \
            all((directory / f"{name}.npz").exists() for name in CONFIGURATIONS):
        return write_index(index_file=directory / INDEX_FILE.name, directory=directory)
    return None


def _compared(new, old):
    """'identical to' or 'differs from' the committed file ``old``, for the command line's report.

    Configurations (npz) are compared by content: the archive's bytes carry the time it was written.
    """
    if not new.exists():
        return "but it is missing"
    if not old.exists():
        same = False
    elif new.suffix == ".npz":
        a, b = read_configuration(new), read_configuration(old)
        same = (a.n, a.container, a.seed, a.L, a.R0, a.status) == (b.n, b.container, b.seed, b.L, b.R0, b.status) \
            and np.array_equal(a.positions, b.positions)
    else:
        same = new.read_bytes() == old.read_bytes()
    return f"{'identical to' if same else 'differs from'} the committed {old}"


def main(argv=None):
    """``python -m derivations.packing``: with no option it prints its usage and exits with status 2.

    ``--rebuild`` regenerates the configurations into data/specimens.new/ and
    ``--statistics`` the index into data/specimens/specimens.new.json, beside
    the committed files; ``--replace`` writes over the committed ones.

    >>> main([])  # the usage goes to stderr
    2
    >>> try:
    ...     main(["--stat"])  # abbreviations are refused
    ... except SystemExit as stop:
    ...     stop.code
    2
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.packing", description=__doc__.splitlines()[0],
                                     allow_abbrev=False)
    parser.add_argument("--rebuild", action="store_true",
                        help=f"regenerate every configuration of the index (not the large ones: name them with "
                             f"--only) and the index, into {NEW_DIR}")
    parser.add_argument("--only", nargs="+", metavar="NAME",
                        help="with --rebuild: only these configurations (also the large ones, "
                             f"{', '.join(LARGE_CONFIGURATIONS)}, which --rebuild alone leaves out)")
    parser.add_argument("--statistics", action="store_true",
                        help=f"recompute the index of the stored files into {NEW_INDEX_FILE}")
    parser.add_argument("--replace", action="store_true",
                        help=f"with --rebuild or --statistics: write over the committed files in {SPECIMEN_DIR}")
    args = parser.parse_args(argv)
    if args.rebuild and args.statistics:
        parser.error("--rebuild recomputes the index too: give --rebuild or --statistics, not both")
    if args.only is not None and not args.rebuild:
        parser.error("--only NAME needs --rebuild (it names the configurations to regenerate)")
    if args.replace and not (args.rebuild or args.statistics):
        parser.error("--replace needs --rebuild or --statistics (it says where they write)")
    if args.only:
        unknown = sorted(set(args.only) - set(CONFIGURATIONS) - set(LARGE_CONFIGURATIONS))
        if unknown:
            parser.error(f"--only: unknown configurations {unknown}: stored are "
                         f"{', '.join([*CONFIGURATIONS, *LARGE_CONFIGURATIONS])}")
    if args.rebuild:
        directory = SPECIMEN_DIR if args.replace else NEW_DIR
        rows = rebuild(names=args.only, directory=directory)
        wrote = [directory / f"{name}.npz" for name in (args.only or CONFIGURATIONS)]
        for path in wrote:
            print(f"wrote {path}" + ("" if args.replace else f", {_compared(path, SPECIMEN_DIR / path.name)}"))
        if rows is None and not any(name in CONFIGURATIONS for name in args.only or CONFIGURATIONS):
            print(f"the index was not written: {', '.join(args.only)} {'is' if len(args.only) == 1 else 'are'} "
                  f"not in it (LARGE_CONFIGURATIONS)")
        elif rows is None:
            print(f"the index was not written: {directory} does not hold every configuration "
                  f"(rebuild the others there, or rerun with --replace)")
        else:
            index = directory / INDEX_FILE.name
            print(f"wrote {index}" + ("" if args.replace else f", {_compared(index, INDEX_FILE)}"))
    elif args.statistics:
        index = INDEX_FILE if args.replace else NEW_INDEX_FILE
        write_index(index_file=index)
        print(f"wrote {index}" + ("" if args.replace else f", {_compared(index, INDEX_FILE)}; "
                                  "rerun with --replace to write over it"))
    else:
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: nothing to do: give --rebuild or --statistics (see --help)", file=sys.stderr)
        return 2
    return 0
