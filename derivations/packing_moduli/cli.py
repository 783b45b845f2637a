"""The command ``granular-moduli FILE``: the elastic moduli of a packing, with particle rotation free or prohibited.

It reads the packing (``read_packing``), gives each contact the stiffness of
the contact law the packing was simulated with (``--law``: ``linear``, the
book's; ``hertz-mindlin``, LAMMPS's ``hertz/material`` with ``tangential
mindlin``; ``soft-sphere``, jax-md's and the jamming literature's; ``table``,
any other law as a file of pairs with their k_n and k_t), optionally with the
pre-stress of the contact forces (``--prestress``), and prints, as text or as
JSON (``--json``, whose schema ships as ``derivations/data/granular-moduli.schema.json``),
the packing's state (stress, pressure, coordination, overlaps) and for each
rotation condition and alpha:

- a periodic packing: ``stiffness_voigt`` (6 x 6, Voigt order xx, yy, zz, yz,
  xz, xy, engineering shear strains), its eigen-stiffnesses (a negative one:
  the packing in its fixed cell is unstable to that strain, a result), its
  isotropic projection (kappa, G, nu), the affine bulk modulus of Eq. (9),
  the anisotropy, the xi each of Eqs. (10)-(16) needs for that nu and that G;
- a packing between walls: the Poisson's ratios under uniaxial strain along
  x, y and z, and the xi each scheme needs for their mean;
- with ``--rotation both``, also ``xi_rotation`` (Section 2's xi);
- the sizes, the solver and the zero-energy modes found.

>>> main(["--help"]) == 0  # doctest: +ELLIPSIS
usage: granular-moduli ...
True
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from .. import validate
from ..solve.choice import AUTO_MULTIGRID_DOFS, SOLVERS
from ..spheres import CONTACT_TOLERANCE

__all__ = ["LAWS", "build_parser", "law_of", "main", "read_contact_table"]

#: The contact laws by their names on the command line.
LAWS = ("linear", "hertz-mindlin", "soft-sphere", "table")

EPILOG = """\
contact laws (--law):
  linear         the book's: a normal spring --kn and a tangential spring --kt (or --alpha = K_t/K_n),
                 every contact within the tolerance (LAMMPS hooke + linear_history, no slip)
  hertz-mindlin  --young E --poisson NU of the grains: k_n = 2 E* sqrt(R* delta), k_t = 8 G* sqrt(R* delta)
                 (LAMMPS hertz/material E 0 NU tangential mindlin NULL); contacts without overlap carry nothing
  soft-sphere    --epsilon EPS --exponent A: U = EPS/A (1 - d/sigma)^A, sigma = R_i + R_j (jax-md soft_sphere),
                 frictionless
  table          --table FILE: lines 'i j k_n k_t [f_n]', spheres by the file's ids (LAMMPS) or from 0

examples:
  granular-moduli packing.xyz                                   extended XYZ with a per-atom 'radii' array
  granular-moduli packing.data --periodic --alpha 0.5 1         LAMMPS data file (atom_style sphere)
  granular-moduli packing.data --periodic --law hertz-mindlin --young 70e9 --poisson 0.2
  granular-moduli jammed.xyz --law soft-sphere --prestress --json   elastic constants as jax-md's athermal_moduli

which tensor: without --prestress, the contact springs alone at the file's geometry (the small-strain limit of the
DEM with the forces of the reference state left out); with it, the geometric stiffness of the contact forces is
added, and the tensor is the elastic constants C = (1/V) d2U/de de in the linear strain. The stress-strain slope a
DEM strain probe measures differs from C by terms of the order of the pressure.

solvers: --solver direct (MKL PARDISO, or scipy's SuperLU where pypardiso is not installed: the run says so;
finds and reports the zero-energy modes) or multigrid (conjugate gradients with algebraic multigrid, pyamg)
or petsc (MPI, --ranks N; optional); auto, the default, takes multigrid from %d free dofs.

units follow from the law: K_n in force/length gives moduli in force/area; E in Pa and lengths in m give Pa.
""" % AUTO_MULTIGRID_DOFS


def _positive(name):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (math.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(f"{name} = {text}: must be a finite number > 0")
        return value
    return parse


def build_parser():
    """The argument parser of ``granular-moduli`` (no abbreviations).

    >>> build_parser().parse_args(["p.xyz", "--alpha", "0.5", "1"]).alpha
    [0.5, 1.0]
    """
    parser = argparse.ArgumentParser(
        prog="granular-moduli", allow_abbrev=False, formatter_class=argparse.RawDescriptionHelpFormatter,
        description="The elastic moduli of a packing of spheres under its contact law, particle rotation free or "
                    "prohibited (the book granular-rotation-book, after Fleischmann, Plesha & Drugan, Part II). "
                    "A periodic packing gives the full 6 x 6 stiffness; a packing between walls the Poisson's "
                    "ratios under uniaxial strain.", epilog=EPILOG)
    parser.add_argument("file", help="the packing: anything ase.io.read reads (extended XYZ, ...), a LAMMPS data file "
                                     "(atom_style sphere) or a LAMMPS dump with a radius or diameter column")
    parser.add_argument("--format", help="the file format, as ase names it (extxyz, lammps-data, lammps-dump-text); "
                                         "default: from the file name")
    parser.add_argument("--radius", type=_positive("--radius"), help="one radius for every sphere (when the file has none)")
    cell = parser.add_mutually_exclusive_group()
    cell.add_argument("--periodic", action="store_true", help="the packing is periodic in its box (LAMMPS data files "
                                                              "say nothing about it)")
    cell.add_argument("--walls", action="store_true", help="the packing sits between frictionless walls")
    parser.add_argument("--law", choices=LAWS, default="linear", help="the contact law (default linear)")
    parser.add_argument("--kn", type=_positive("--kn"), help="linear law: normal stiffness K_n, force/length (default 1)")
    stiff = parser.add_mutually_exclusive_group()
    stiff.add_argument("--kt", type=float, nargs="+", help="linear law: tangential stiffness K_t (one or more values)")
    stiff.add_argument("--alpha", type=float, nargs="+", help="linear law: alpha = K_t / K_n (one or more; default 1)")
    parser.add_argument("--young", type=_positive("--young"), help="hertz-mindlin: Young's modulus E of the grains")
    parser.add_argument("--poisson", type=float, help="hertz-mindlin: Poisson's ratio of the grains, -1 < nu < 1/2")
    parser.add_argument("--epsilon", type=_positive("--epsilon"), help="soft-sphere: the energy scale (default 1)")
    parser.add_argument("--exponent", type=float, help="soft-sphere: the exponent A > 1 (default 2, harmonic)")
    parser.add_argument("--table", help="table: the file of pairs with their k_n, k_t")
    parser.add_argument("--prestress", action="store_true",
                        help="add the geometric stiffness of the contact forces: the elastic constants (see below)")
    parser.add_argument("--rotation", choices=("free", "prohibited", "both"), default="free",
                        help="particle rotation (default free); both also gives xi_rotation")
    parser.add_argument("--contact-tolerance", type=float, default=CONTACT_TOLERANCE,
                        help=f"relative contact tolerance: a contact where d <= (R_i + R_j)(1 + tol) "
                             f"(default {CONTACT_TOLERANCE:g})")
    parser.add_argument("--solver", choices=SOLVERS, default="auto",
                        help=f"direct, multigrid, petsc or auto (default: multigrid from {AUTO_MULTIGRID_DOFS} free dofs)")
    parser.add_argument("--ranks", type=int, default=2, help="MPI ranks of --solver petsc (default 2)")
    parser.add_argument("--fields", metavar="OUT.extxyz",
                        help="write per sphere, for each unit strain, the non-affine displacement and the rotation "
                             "(extended XYZ, for OVITO)")
    parser.add_argument("--json", action="store_true", help="print the results as JSON on stdout")
    parser.add_argument("--quiet", action="store_true", help="no progress messages on stderr")
    return parser


def read_contact_table(path, packing):
    """A ``laws.ContactTable`` from a text file of lines 'i j k_n k_t [f_n]' ('#' comments): spheres by the packing's
    ids when it has them (a LAMMPS file), else by index from 0.

    >>> import tempfile
    >>> from pathlib import Path
    >>> from derivations import lattice
    >>> path = Path(tempfile.mkdtemp()) / "k.txt"
    >>> _ = path.write_text("# i j k_n k_t\\n0 1 2.0 1.0\\n")
    >>> read_contact_table(path, lattice.cell("sc")).k_n.tolist()
    [2.0]
    """
    from .. import laws
    from .files import readable

    path = readable(path)
    rows = []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        text = line.split("#", 1)[0].split()
        if not text:
            continue
        if len(text) not in (4, 5):
            raise validate.InvalidFile(path, f"line {number} has {len(text)} columns: 'i j k_n k_t' or 'i j k_n k_t f_n'")
        try:
            i, j = int(text[0]), int(text[1])
            values = [float(v) for v in text[2:]]
        except ValueError:
            raise validate.InvalidFile(path, f"line {number} {line.strip()!r}: two whole numbers and two or three "
                                             "numbers are needed") from None
        if not all(math.isfinite(v) for v in values):
            raise validate.InvalidFile(path, f"line {number}: the stiffnesses and force must be finite")
        rows.append((i, j, *values, *([0.0] if len(values) == 2 else [])))
    if not rows:
        raise validate.InvalidFile(path, "it names no contact")
    if len({len(r) for r in rows}) > 1:
        raise validate.InvalidFile(path, "every line needs the same columns")
    ids = packing.arrays.get("id")
    pairs = np.array([r[:2] for r in rows], np.int64)
    if ids is not None:
        index = {int(v): k for k, v in enumerate(ids)}
        unknown = [p for p in pairs.ravel().tolist() if p not in index]
        if unknown:
            raise validate.InvalidFile(path, f"sphere id {unknown[0]} is not in the packing")
        pairs = np.vectorize(index.get)(pairs)
    elif pairs.size and not (pairs.min() >= 0 and pairs.max() < len(packing)):
        raise validate.InvalidFile(path, f"sphere indices run from 0 to {len(packing) - 1}; the table names "
                                         f"{int(pairs.min())} to {int(pairs.max())}")
    values = np.array([r[2:] for r in rows], float)
    try:
        return laws.ContactTable(pairs, values[:, 0], values[:, 1], values[:, 2], source=str(path))
    except ValueError as error:
        raise validate.InvalidFile(path, str(error)) from None


def law_of(args, parser, packing=None, /):
    """(law, alphas, units): the contact law the arguments name, the linear law's alphas, and the units it implies.

    >>> args = build_parser().parse_args(["p.xyz", "--law", "hertz-mindlin", "--young", "70e9", "--poisson", "0.2"])
    >>> law, alphas, units = law_of(args, build_parser())
    >>> law.name, alphas, units["stress"]
    ('hertz/material E = 70000000000.0, nu = 0.2 + mindlin', None, 'Pa if E is in Pa and lengths in m')
    """
    from .. import laws

    given = {name: getattr(args, name) is not None for name in ("kn", "kt", "alpha", "young", "poisson", "epsilon",
                                                                 "exponent", "table")}
    allowed = {"linear": ("kn", "kt", "alpha"), "hertz-mindlin": ("young", "poisson"),
               "soft-sphere": ("epsilon", "exponent"), "table": ("table",)}[args.law]
    stray = [f"--{name}" for name, was in given.items() if was and name not in allowed]
    if stray:
        parser.error(f"{', '.join(stray)}: not a coefficient of --law {args.law} (its coefficients are "
                     f"{', '.join('--' + a for a in allowed)})")
    def flag_error(flag, value, error):
        parser.error(f"--{flag} {value!r}: {str(error).split(': ', 1)[-1]}")

    for flag in ("kn", "young", "epsilon"):
        if getattr(args, flag) is not None:
            try:
                laws.check_scale(getattr(args, flag), f"--{flag}", fix="a stiffness, modulus or energy scale")
            except ValueError as error:
                flag_error(flag, getattr(args, flag), error)
    if args.law == "linear":
        kn = 1.0 if args.kn is None else args.kn
        values = args.kt if args.kt is not None else args.alpha
        flag = "kt" if args.kt is not None else "alpha"
        for v in values or []:
            if not (math.isfinite(v) and v >= 0):
                parser.error(f"--{flag} {v!r}: must be a finite number >= 0")
            try:
                laws.check_ratio(v / kn if flag == "kt" else v, "--kt / --kn" if flag == "kt" else "--alpha")
            except ValueError as error:
                flag_error(flag, v, error)
        alphas = None if values is None else [v / kn for v in values] if args.kt is not None else list(values)
        return laws.linear(K_n=kn), alphas or [1.0], {"stiffness": "force/length (K_n)", "length": "as in the file",
                                                      "stress": "force/area"}
    if args.law == "hertz-mindlin":
        if args.young is None or args.poisson is None:
            parser.error("--law hertz-mindlin needs --young E and --poisson NU of the grains")
        if not (math.isfinite(args.poisson) and -1 < args.poisson < 0.5):
            parser.error(f"--poisson {args.poisson!r}: the grains' Poisson's ratio must satisfy -1 < nu < 1/2")
        return laws.hertz_mindlin(young=args.young, poisson=args.poisson), None, {
            "stiffness": "E in Pa", "length": "m if the file's lengths are in m",
            "stress": "Pa if E is in Pa and lengths in m"}
    if args.law == "soft-sphere":
        exponent = 2.0 if args.exponent is None else args.exponent
        if not (math.isfinite(exponent) and 1 < exponent <= 100):
            parser.error(f"--exponent {exponent!r}: the soft potential's exponent must satisfy 1 < A <= 100")
        return laws.soft_sphere(epsilon=1.0 if args.epsilon is None else args.epsilon, exponent=exponent), None, {
            "stiffness": "epsilon / length^2", "length": "as in the file", "stress": "epsilon / length^3"}
    if args.table is None:
        parser.error("--law table needs --table FILE")
    return read_contact_table(args.table, packing), None, {"stiffness": "as in the table (force/length)",
                                                          "length": "as in the file", "stress": "force/area"}


def coarse_warning(packing, law, /):
    """A warning (or "") when the file's coordinates are rounded more coarsely than the contact tolerance resolves.

    Names the pairs that lie within the rounding of touching (``state.doubt_band``), which the file cannot tell
    apart from contacts, and the two fixes.

    >>> from derivations import lattice, laws
    >>> coarse_warning(lattice.unit_cell("fcc"), laws.linear())
    ''
    """
    from .state import doubt_band

    springs_at_gaps = getattr(getattr(law, "normal", law), "springs_at_gaps", False)
    pairs, band = doubt_band(packing, overlap_law=not springs_at_gaps)
    if not pairs:
        return ""
    precision = float(packing.meta.get("coordinate_precision", 0.0))
    needed = band / float(packing.radii.min())  # the tolerance at which state.doubt_band stops doubting
    return (f"the file's coordinates are rounded to about {precision:.2g}, coarser than the contact tolerance "
            f"{packing.tol:g} resolves: {pairs} pairs lie within that rounding of touching, and may be counted as "
            "contacts wrongly or lost; write the file with more digits (LAMMPS: dump_modify ... format float %.17g, "
            f"or write_data), or give --contact-tolerance {needed:.2g} or more if the pairs do touch")


def _print(text):
    """Print the output; False if stdout is closed, full or cannot be written (then stderr says why)."""
    try:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()
        return True
    except BrokenPipeError:  # the reader (head, less) stopped reading: not an error of the command
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return True
    except (OSError, ValueError, AttributeError) as error:  # /dev/full, a closed stdout
        print(f"granular-moduli: error: the results could not be written to standard output ({error})",
              file=sys.stderr)
        return False


def main(argv=None):
    """Run ``granular-moduli``; returns the exit status: 0, 2 for misuse and for a file it cannot use, 1 when an
    iterative solver does not converge or the output cannot be written (stderr says why).

    >>> main(["no-such-file.xyz", "--quiet"])
    2
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)  # --help answers before the mechanics is loaded
        from . import analysis, readers
        from ..solve import ConvergenceError
        from ..solve.distributed import petsc_available

        if not (math.isfinite(args.contact_tolerance) and 0 < args.contact_tolerance < 0.5):
            parser.error(f"--contact-tolerance {args.contact_tolerance!r}: must satisfy 0 < tol < 0.5")
        if not 1 <= args.ranks <= 1024:
            parser.error(f"--ranks {args.ranks}: the MPI ranks must be a whole number from 1 to 1024")
        if args.ranks != 2 and args.solver != "petsc":
            parser.error(f"--ranks {args.ranks}: only --solver petsc runs on MPI ranks")
        if args.solver == "petsc" and not petsc_available():
            parser.error("--solver petsc: PETSc is not installed (bash scripts/install-petsc.sh, as root)")
        if args.fields is not None:
            try:
                validate.file_target(args.fields, name="--fields")
            except ValueError as error:
                parser.error(str(error))
        if args.law != "table":
            law, alphas, units = law_of(args, parser)
    except SystemExit as stop:  # --help (0) or misuse (2): argparse has printed why
        return int(stop.code or 0)

    def note(message):
        if not args.quiet:
            print(f"granular-moduli: {message}", file=sys.stderr, flush=True)

    periodic = True if args.periodic else (False if args.walls else None)
    coarse = ""  # what to add to an error when the file's rounding may have lost contacts
    try:
        packing = readers.read_packing(args.file, radius=args.radius, format=args.format, tol=args.contact_tolerance,
                                       periodic=periodic)
        note(f"read {len(packing)} spheres from {args.file}")
        if args.law == "table":
            try:
                law, alphas, units = law_of(args, parser, packing)
            except SystemExit as stop:
                return int(stop.code or 0)
        coarse = coarse_warning(packing, law)
        if coarse:
            print(f"granular-moduli: warning: {coarse}", file=sys.stderr, flush=True)
        out = analysis.moduli_of(packing, law=law, alphas=alphas if args.law == "linear" else None,
                                 rotation=args.rotation, prestress=args.prestress, solver=args.solver,
                                 ranks=args.ranks, note=note, fields=args.fields, units=units)
    except ValueError as error:
        print(f"granular-moduli: error: {error}" + (f" (note: {coarse})" if coarse else ""), file=sys.stderr)
        return 2
    except ConvergenceError as error:  # an iterative solver: a load excites a zero-energy mode
        print(f"granular-moduli: error: {error} (--solver direct)" + (f" (note: {coarse})" if coarse else ""),
              file=sys.stderr)
        return 1
    except (RuntimeError, MemoryError) as error:  # a numerical failure: say so, without a traceback
        print(f"granular-moduli: error: the solve failed: {type(error).__name__}: {error}"
              + (f" (note: {coarse})" if coarse else " (please report it with the file)"), file=sys.stderr)
        return 1
    from .results import text_report

    text = json.dumps(out.as_dict(), indent=1) if args.json else text_report(out)
    return 0 if _print(text) else 1
