"""The command line of the ledger: ``python -m derivations.ledger`` (the table), ``--json``, ``--csv``.

The command's output into a pipe whose reader stopped (``| head -1``) ends it quietly with
exit 0; a full disk or a closed standard output is a one-line error and exit 1.

>>> CSV_COLUMNS[:3]  # what --csv prints, column by column
('id', 'where', 'statement')
"""
import argparse
import errno
import os
import sys

from .. import ledger as core
from ..ledger_display import format_value
from .export import CSV_COLUMNS, csv_table, json_text

__all__ = ["main"]


def main(argv=None):
    """Print the ledger table and its status counts, or (--json) every entry with its values, or (--csv) as CSV.

    >>> try:
    ...     main(["--jso"])  # abbreviations are refused
    ... except SystemExit as stop:
    ...     stop.code
    2
    """
    if argv is not None and not (isinstance(argv, (list, tuple)) and all(isinstance(a, str) for a in argv)):
        raise ValueError(f"argv = {argv!r} must be a list of the command's arguments as text (e.g. ['--json']), "
                         "or None for the command line's own")
    parser = argparse.ArgumentParser(prog="python -m derivations.ledger", description=core.__doc__.splitlines()[0],
                                     allow_abbrev=False)
    output = parser.add_mutually_exclusive_group()
    output.add_argument("--json", action="store_true", help="print every entry with its stated and computed value")
    output.add_argument("--csv", action="store_true",
                        help="print every entry as CSV: " + ", ".join(CSV_COLUMNS))
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # --help printed (or a usage error, on stderr): its text still has to reach stdout
        if stop.code == 0 and sys.stdout is not None and _emit("", parser.prog) != 0:
            raise SystemExit(1) from None
        raise
    try:
        core.claims()
    except ValueError as error:  # a corrupted claims file: say which and what, exit non-zero
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return 1
    if args.json:
        return _emit(json_text(), parser.prog)
    if args.csv:
        return _emit(csv_table(), parser.prog)
    width = max(len(i) for i in core.claims())
    lines = [f"{c.id:<{width}}  {c.status:<22}  {format_value(c.value)}" for c in core.claims().values()]
    counts = "  ".join(f"{s}: {n}" for s, n in core.status_counts().items())
    return _emit("\n".join(lines) + f"\n\n{counts} (total {len(core.claims())})\n", parser.prog)


#: What to do when the output cannot be written, by the error's errno.
_WRITE_FIXES = {errno.ENOSPC: "free some space on its disk, or write it to another: > /elsewhere/ledger.txt",
                errno.EDQUOT: "free some of the disk quota, or write it to another disk",
                errno.EBADF: "give the command an output to write to: a file (> ledger.txt) or a pipe (| less)"}


def _emit(text, prog):
    """Write the command's output and flush it: its exit code.

    0 when written, and when the reader of a pipe stopped reading (``| head -1``: not an error of the
    command, as ``granular-moduli`` treats it); 1, with one line on stderr, when it cannot be written
    (a full disk, a closed or read-only standard output, an encoding that lacks a character).
    """
    try:
        if sys.stdout is None:  # Python starts with sys.stdout None when file descriptor 1 is closed
            raise OSError(errno.EBADF, "standard output is closed")
        sys.stdout.write(text)
        sys.stdout.flush()
    except BrokenPipeError:
        _discard_stdout()
        return 0
    except (OSError, UnicodeEncodeError) as error:
        _discard_stdout()
        if isinstance(error, UnicodeEncodeError):
            reason = (f"its encoding {error.encoding} cannot write {error.object[error.start:error.end]!r} "
                      "(set PYTHONIOENCODING=utf-8)")
        else:
            reason = f"{error.strerror or error} ({_WRITE_FIXES.get(error.errno, 'write it to a file: > ledger.txt')})"
        print(f"{prog}: error: cannot write the output to standard output: {reason}", file=sys.stderr)
        return 1
    return 0


def _discard_stdout():
    """Point file descriptor 1 at /dev/null: the interpreter's last flush of stdout at exit then has nowhere to fail."""
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (AttributeError, OSError, ValueError):  # no stdout at all, or one that is not a file (a test's capture)
        pass
