"""The JSON record every benchmark writes beside its text output (issue 23): commit, machine, versions, figures.

A benchmark takes ``started = record.start()`` before it measures (the time, the
load averages and the commit then) and ends with ``record.publish(text,
args.output, args.replace, figures=..., command=..., started=started)``: the table
to ``destination(args.output, args.replace)``, and beside it, same stem, ``.json``,
the record (``write_record``). The record holds

- ``command``: the benchmark's command line (as its table prints it) and ``argv``,
  the interpreter's own (``sys.orig_argv``), with ``cwd``;
- ``date``: ``started`` and ``finished``, ISO 8601 with the UTC offset;
- ``commit``: ``sha``, ``short``, ``dirty`` (tracked files changed then) and ``changed``
  (those files), read when the benchmark started;
- ``machine``: the CPU model (/proc/cpuinfo), ``cores`` (``os.cpu_count``) and
  ``cores_usable`` (this process's affinity), ``memory_bytes`` (MemTotal), ``os``,
  ``loadavg_before`` and ``loadavg_after`` (1, 5, 15 min);
- ``versions``: python, numpy, scipy, pyamg, sympy, ase, mkl, pypardiso (None where not installed; read from the
  installed distributions, nothing imported);
- ``figures``: every number the text shows, as JSON numbers (numpy scalars and arrays
  converted; NaN and infinities written as null, -0.0 as 0.0).

The rule of every benchmark here: a committed record is not overwritten unless
asked (``--replace``). ``destination`` sends the table to ``NAME.new.txt`` beside
``NAME.txt`` when ``NAME.txt`` or ``NAME.json`` exists, and ``write_record``
refuses an existing file unless ``replace=True`` (``FileExistsError``).

A benchmark that prints its text (arrays.py, random_sweep.py, ...) runs inside
``with record.tee() as printed:`` (stdout unchanged, a copy kept), has the options
of ``add_output_options`` (``--output PATH``, ``--replace``) and ends with
``record.finish(printed, args, ...)``: with ``--output`` the printed text goes to PATH
and the record beside it; without, nothing is written.

Standard library only: the drivers of packing_moduli.py, solvers.py and
million.py import neither numpy nor the package, so that a child's memory is its own.
"""
import contextlib
import datetime
import io
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: The distributions whose versions every record holds (None where one is not installed).
VERSIONED = ("numpy", "scipy", "pyamg", "sympy", "ase", "mkl", "pypardiso")
FORMAT = "benchmarks/record.py 1"


# ------------------------------------------------------------------------------------------------ the pieces
def revision(root=ROOT):
    """The commit checked out and whether the tree has uncommitted changes to tracked files.

    ``{"sha", "short", "dirty", "changed"}``; ``sha`` is None outside a git checkout.
    """
    def git(*args):
        try:
            done = subprocess.run(["git", *args], cwd=root, capture_output=True, text=True)
        except OSError:
            return None
        return done.stdout if done.returncode == 0 else None

    sha = (git("rev-parse", "HEAD") or "").strip() or None
    status = git("status", "--porcelain", "--untracked-files=no") or ""
    changed = [line[3:].split(" -> ")[-1] for line in status.splitlines() if line.strip()]
    return {"sha": sha, "short": sha[:7] if sha else None, "dirty": bool(changed), "changed": changed}


def revision_text(commit=None):
    """The commit as the tables print it: the short hash, and the package's files changed since it."""
    commit = revision() if commit is None else commit
    package = [path for path in commit["changed"] if path.startswith("derivations/")]
    return (commit["short"] or "?") + (f" + uncommitted changes in {', '.join(package)}" if package else "")


def loadavg():
    """The 1, 5 and 15 minute load averages, or None where the system has none."""
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return None


def _proc(path, key):
    try:
        for line in Path(path).read_text().splitlines():
            if line.startswith(key):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def machine():
    """The CPU model, cores, memory and OS of this machine (the load averages are the record's, before and after)."""
    memory = _proc("/proc/meminfo", "MemTotal")
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count()
    return {"cpu": _proc("/proc/cpuinfo", "model name") or platform.processor() or None,
            "cores": os.cpu_count(), "cores_usable": usable,
            "memory_bytes": int(memory.split()[0]) * 1024 if memory else None,
            "os": platform.platform(), "machine": platform.machine()}


def versions(names=VERSIONED):
    """``{"python": ..., name: version or None}`` for each distribution named, read from its metadata."""
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": platform.python_version()}
    for name in names:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def now():
    return datetime.datetime.now().astimezone()


@dataclass(frozen=True)
class Started:
    """What a record needs from before the measurement: the time, the load averages and the commit."""

    time: datetime.datetime
    loadavg: list
    commit: dict

    @property
    def revision(self):
        """The commit as the tables print it (``revision_text``)."""
        return revision_text(self.commit)


def start():
    """Call before measuring: the time, the load averages and the commit then."""
    return Started(now(), loadavg(), revision())


# ------------------------------------------------------------------------------------------------ figures
def plain(value, where="figures"):
    """``value`` as JSON data: numbers stay numbers (numpy's converted), NaN and infinities None, -0.0 is 0.0.

    Anything else that is not a string, bool, None, list, tuple or dict (a Path, an
    object) is refused, naming where it sits: a figure is written as a number.
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return None if not math.isfinite(value) else (0.0 if value == 0 else float(value))
    if isinstance(value, dict):
        return {str(k): plain(v, f"{where}[{k!r}]") for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if hasattr(value, "tolist"):  # numpy scalars and arrays (numpy is not imported here)
        return plain(value.tolist(), where)
    raise TypeError(f"{where}: {type(value).__name__} {value!r} is not a number, string, list or dict")


# ------------------------------------------------------------------------------------------------ writing
def destination(path, replace):
    """Where a table goes: ``path``, or ``NAME.new.SUFFIX`` beside it when ``path`` or its ``.json`` exists and not
    ``replace`` (a committed record is not overwritten unless asked)."""
    path = Path(path)
    if replace or not (path.exists() or path.with_suffix(".json").exists()):
        return path
    return path.with_name(path.stem + ".new" + path.suffix)


def write_atomically(path, text):
    """Write ``text`` to ``path`` through a temporary file beside it (no half-written file is left)."""
    path = Path(path)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w") as out:
            out.write(text)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path


def record(*, figures, command=None, started=None, extra_versions=()):
    """The record as a dict (``write_record`` writes it)."""
    begun = started if started is not None else Started(now(), None, revision())
    return {
        "format": FORMAT,
        "command": [str(a) for a in (sys.orig_argv if command is None else command)],
        "argv": list(sys.orig_argv),
        "cwd": os.getcwd(),
        "date": {"started": begun.time.isoformat(timespec="seconds"),
                 "finished": now().isoformat(timespec="seconds")},
        "commit": begun.commit,
        "machine": {**machine(), "loadavg_before": begun.loadavg, "loadavg_after": loadavg()},
        "versions": versions(VERSIONED + tuple(n for n in extra_versions if n not in VERSIONED)),
        "figures": plain(figures),
    }


def write_record(path, *, figures, command=None, started=None, replace=False, extra_versions=()):
    """Write the JSON record of a benchmark to ``path``; refuse an existing file unless ``replace``.

    ``figures``: every number the benchmark's text shows (a dict); ``command``: its
    command line (default ``sys.orig_argv``); ``started``: ``start()``'s value from
    before the measurement (default: now, load before unknown); ``extra_versions``:
    distributions beyond ``VERSIONED`` (jax, ...). Returns the path written.
    """
    path = Path(path)
    if path.exists() and not replace:
        raise FileExistsError(f"{path} exists: not overwritten (--replace overwrites it)")
    data = record(figures=figures, command=command, started=started, extra_versions=extra_versions)
    return write_atomically(path, json.dumps(data, indent=1, allow_nan=False) + "\n")


def publish(text, output, replace, *, figures, command, started, log=None, extra_versions=()):
    """The common ending: the table to ``destination(output, replace)``, the record beside it; the table's path.

    ``.new`` files are scratch (gitignored), so they are overwritten; the file
    named by ``output`` only when it does not exist or ``replace``.
    """
    output = Path(output)
    target = destination(output, replace)
    if target != output and log is not None:
        log(f"{output.name} or {output.with_suffix('.json').name} exists: the table and its record are written "
            f"beside them, to {target.name} and {target.with_suffix('.json').name} (--replace overwrites)")
    write_atomically(target, text)
    write_record(target.with_suffix(".json"), figures=figures, command=command, started=started,
                 replace=replace or target != output, extra_versions=extra_versions)
    return target


# ------------------------------------------------------------------------------------------------ printing benchmarks
class Tee(io.TextIOBase):
    """A text stream that writes through to ``stream`` and keeps a copy (``getvalue()``)."""

    def __init__(self, stream):
        self.stream, self.kept = stream, io.StringIO()

    def write(self, text):
        self.stream.write(text)
        self.kept.write(text)
        return len(text)

    def flush(self):
        self.stream.flush()

    def getvalue(self):
        return self.kept.getvalue()


@contextlib.contextmanager
def tee():
    """``with tee() as printed:`` everything printed inside still reaches stdout, and ``printed.getvalue()`` is it."""
    out = Tee(sys.stdout)
    with contextlib.redirect_stdout(out):
        yield out


def add_output_options(parser):
    """``--output PATH`` and ``--replace`` for a benchmark that prints its text: with ``--output`` the printed text
    goes to PATH too and the JSON record beside it (``publish``'s rule)."""
    parser.add_argument("--output", type=Path, default=None, metavar="PATH",
                        help="also write the printed text to PATH and the JSON record beside it (PATH with .json); "
                             "an existing one is kept and the two go to NAME.new.* unless --replace")
    parser.add_argument("--replace", action="store_true", help="overwrite the --output file and its record")


def check_output(parser, args):
    """Refuse (``parser.error``) an ``--output`` whose folder does not exist, before anything is measured."""
    if args.output is not None and not args.output.parent.is_dir():
        parser.error(f"--output {args.output}: the folder {args.output.parent} does not exist")


def finish(printed, args, *, figures, command, started):
    """The ending of a printing benchmark: with ``--output``, its text and record written (``publish``)."""
    if args.output is None:
        return None
    target = publish(printed.getvalue(), args.output, args.replace, figures=figures, command=command, started=started,
                     log=lambda text: print(text, file=sys.stderr, flush=True))
    print(f"written to {target} and {target.with_suffix('.json')}", file=sys.stderr, flush=True)
    return target
