"""Checks of arguments and files at the package's public boundary, written once for every stage.

Each check returns the value it accepts (converted: a float, an int, a float
array) and otherwise raises a ``ValueError`` whose message names the
argument, the bad value, what is allowed and, where there is one, the fix. A
file that fails its schema raises :class:`InvalidFile`, a ``ValueError``
that names the file. Every comparison here is written so that NaN fails it.

>>> from derivations import validate
>>> validate.real(0.25, "nu", low=-1, high=0.5, high_open=True)
0.25
>>> validate.real(0.7, "nu", low=-1, high=0.5, high_open=True)
Traceback (most recent call last):
...
ValueError: nu = 0.7 is out of range: it must be a finite number with -1 <= nu < 0.5
"""
import json
import math
import numbers
import os
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["InvalidFile", "choice", "finite_array", "integer", "is_count", "is_real", "is_symbolic", "read_json",
           "real", "file_target", "write_atomically"]


class InvalidFile(ValueError):
    """A file the package reads does not match what it should hold; ``path`` names it.

    >>> str(InvalidFile("specimen.npz", "it has no array 'positions'"))
    "specimen.npz: it has no array 'positions'"
    """

    def __init__(self, path, problem):
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{path}: {problem}")


def _show(value):
    """The value as the caller would write it: numpy scalars without their np.float64(...) wrapper."""
    return repr(value.item()) if isinstance(value, np.generic) else repr(value)


def _fix(fix):
    return f" ({fix})" if fix else ""


def _bounds(name, low, high, low_open, high_open):
    parts = []
    if low is not None:
        parts.append(f"{low} {'<' if low_open else '<='} ")
    parts.append(name)
    if high is not None:
        parts.append(f" {'<' if high_open else '<='} {high}")
    return "".join(parts)


def real(value, name, *, low=None, high=None, low_open=False, high_open=False, fix=None):
    """``value`` as a float if it is a finite real number within the bounds, else a ValueError naming it.

    ``low``/``high``: bounds (None for none); ``low_open``/``high_open``: strict.
    ``fix``: a hint appended to the message. Booleans and strings are refused.

    >>> real(2, "n_steps", low=0)
    2.0
    >>> real(float("nan"), "alpha", low=0)
    Traceback (most recent call last):
    ...
    ValueError: alpha = nan must be a finite number with 0 <= alpha
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        raise ValueError(f"{name} = {_show(value)} must be a real number, not {type(value).__name__}{_fix(fix)}")
    rule = _bounds(name, low, high, low_open, high_open)
    try:
        x = float(value)
    except OverflowError:  # an int beyond the floats
        raise ValueError(f"{name} = {str(value)[:12]}... ({len(str(value))} digits) is too large: it must be a finite number"
                         + (f" with {rule}" if rule != name else "") + _fix(fix)) from None
    if not math.isfinite(x):
        raise ValueError(f"{name} = {_show(value)} must be a finite number" + (f" with {rule}" if rule != name else "") + _fix(fix))
    inside = ((low is None or (x > low if low_open else x >= low))
              and (high is None or (x < high if high_open else x <= high)))
    if not inside:
        raise ValueError(f"{name} = {_show(value)} is out of range: it must be a finite number with {rule}{_fix(fix)}")
    return x


def integer(value, name, *, low=None, high=None, fix=None):
    """``value`` as an int if it is a whole number (not a bool, not a fractional float) within [low, high].

    >>> integer(3.0, "n", low=1)
    3
    >>> integer(2.5, "n", low=1)
    Traceback (most recent call last):
    ...
    ValueError: n = 2.5 must be a whole number
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        raise ValueError(f"{name} = {_show(value)} must be a whole number, not {type(value).__name__}{_fix(fix)}")
    if not isinstance(value, (numbers.Integral, np.integer)) and not (math.isfinite(float(value)) and float(value) == int(value)):
        raise ValueError(f"{name} = {_show(value)} must be a whole number{_fix(fix)}")
    n = int(value)
    if (low is not None and not n >= low) or (high is not None and not n <= high):
        raise ValueError(f"{name} = {_show(value)} is out of range: it must be a whole number with "
                         f"{_bounds(name, low, high, False, False)}{_fix(fix)}")
    return n


def choice(value, name, allowed, *, fix=None):
    """``value`` if it is one of ``allowed``, else a ValueError listing them.

    >>> choice("bcc", "kind", ("fcc", "bcc", "sc"))
    'bcc'
    >>> choice("hcp", "kind", ("fcc", "bcc", "sc"))
    Traceback (most recent call last):
    ...
    ValueError: kind = 'hcp' is not one of 'fcc', 'bcc', 'sc'
    """
    try:
        ok = value in allowed
    except TypeError:  # an unhashable value asked of a set or dict
        ok = False
    if not ok:
        raise ValueError(f"{name} = {_show(value)} is not one of {', '.join(repr(a) for a in allowed)}{_fix(fix)}")
    return value


def finite_array(value, name, *, shape=None, fix=None):
    """``value`` as a float array if it converts, has ``shape`` (None entries match any length) and is all finite.

    The error names the first entry that is not finite.

    >>> finite_array([[0, 1, 2]], "positions", shape=(None, 3)).shape
    (1, 3)
    >>> finite_array([[0, float("nan"), 2]], "positions", shape=(None, 3))
    Traceback (most recent call last):
    ...
    ValueError: positions must be finite: entry (0, 1) is nan
    """
    if isinstance(value, (str, bytes)) or (isinstance(value, (list, tuple)) and any(isinstance(v, str) for v in value)):
        raise ValueError(f"{name} must be an array of numbers; got text{_fix(fix)}")
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of numbers; got {type(value).__name__}{_fix(fix)}") from None
    if shape is not None and (a.ndim != len(shape) or any(s is not None and s != n for s, n in zip(shape, a.shape))):
        want = "(" + ", ".join("any" if s is None else str(s) for s in shape) + ")"
        raise ValueError(f"{name} has shape {a.shape}; it must have shape {want}{_fix(fix)}")
    if a.ndim == 0:
        if not np.isfinite(a):
            raise ValueError(f"{name} = {float(a)} must be finite{_fix(fix)}")
        return a
    bad = np.argwhere(~np.isfinite(a))
    if bad.size:
        where = tuple(int(i) for i in bad[0])
        where = where[0] if len(where) == 1 else where
        raise ValueError(f"{name} must be finite: entry {where} is {a[tuple(bad[0])]}{_fix(fix)}")
    return a


def read_json(path, *, keys=None, fix=None):
    """A JSON file's object, or ``InvalidFile`` naming the file: not JSON, not an object, or (``keys``) other keys.

    ``fix``: how to mend the file (e.g. the rebuild command), added to the message.

    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "cache.json"
    >>> _ = target.write_text('{"sweeps": {}}')
    >>> read_json(target, keys=("sweeps",))
    {'sweeps': {}}
    >>> read_json(target, keys=("version", "sweeps"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    derivations.validate.InvalidFile: ...cache.json: it must be an object with the keys sweeps, version; it has ['sweeps']
    """
    path = Path(path)
    hint = f": {fix}" if fix else ""
    try:
        data = json.loads(path.read_text())
    except (UnicodeDecodeError, ValueError) as error:
        raise InvalidFile(path, f"it is not valid JSON ({error}){hint}") from None
    if not isinstance(data, dict):
        raise InvalidFile(path, f"it must be a JSON object, not {type(data).__name__}{hint}")
    if keys is not None and set(data) != set(keys):
        raise InvalidFile(path, f"it must be an object with the keys {', '.join(sorted(keys))}; it has {sorted(data)}")
    return data


def is_symbolic(value):
    """True for a sympy object (an expression, a number, a matrix), without importing sympy: the numerical path of
    the package (a user's packing, ``granular-moduli``) runs without loading it.

    >>> import sympy
    >>> is_symbolic(sympy.Symbol("x")), is_symbolic(sympy.Matrix([1])), is_symbolic(1.0), is_symbolic([1])
    (True, True, False, False)
    """
    return type(value).__module__.split(".")[0] == "sympy"


def is_real(value, *, low=None):
    """Whether a value read from a file (JSON) is a finite number (not a bool), at least ``low`` if given.

    The test of a file's schema: ``real`` for arguments, ``is_real`` for entries of a file whose error names the file.

    >>> is_real(0.5), is_real(float("nan")), is_real(True), is_real(-1, low=0)
    (True, False, False, False)
    """
    return (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
            and (low is None or value >= low))


def is_count(value):
    """Whether a value read from a file (JSON) is a whole number >= 0 (an int, not a bool).

    >>> is_count(3), is_count(3.0), is_count(False)
    (True, False, False)
    """
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def file_target(path, *, name="path"):
    """The file a writer is to write: a path (str or ``PathLike``) in an existing folder, not a folder itself.

    Writers do not create folders: a mistyped folder is an error, not a new directory.

    >>> file_target("/nonexistent/in.fcc")
    Traceback (most recent call last):
    ...
    ValueError: path = '/nonexistent/in.fcc': its folder '/nonexistent' does not exist (create it first)
    """
    if not isinstance(path, (str, os.PathLike)) or str(path) == "":
        raise ValueError(f"{name} = {path!r} must be a file path (str or pathlib.Path)")
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{name} = {str(path)!r} is a directory: give a file path")
    if path.exists() and not path.is_file():
        raise ValueError(f"{name} = {str(path)!r} is not a regular file (a device, pipe or socket): the writers write "
                         "files, atomically, and would replace it")
    if not path.parent.is_dir():
        raise ValueError(f"{name} = {str(path)!r}: its folder {str(path.parent)!r} does not exist (create it first)")
    if not os.access(path.parent, os.W_OK):
        raise ValueError(f"{name} = {str(path)!r}: its folder {str(path.parent)!r} is not writable")
    return path


def _umask():
    """The process's umask (os.umask can only be read by setting it: set it back at once)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomically(path, data):
    """Write ``data`` (str, bytes, or a function writing to a binary file) to ``path`` all at once.

    It goes to a temporary file beside ``path``, which is then renamed over
    it: a reader never sees half a file, and a failed write leaves the old one.
    The file gets the mode an ordinary ``open`` would give it (0666 less the
    umask, e.g. 0644), not the temporary file's private 0600.

    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "x.json"
    >>> write_atomically(target, "{}\\n") == target, target.read_text()
    (True, '{}\\n')
    >>> oct(target.stat().st_mode & 0o777) == oct(0o666 & ~_umask())
    True
    """
    if not (callable(data) or isinstance(data, (str, bytes))):
        raise ValueError(f"data: str, bytes or a function writing to a binary file; got {type(data).__name__}")
    path = file_target(path)
    try:
        handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as error:
        raise OSError(error.errno, f"cannot write {path}: {error.strerror or error} (in its folder {path.parent})") from None
    try:
        with os.fdopen(handle, "wb") as out:
            if callable(data):
                data(out)
            else:
                out.write(data.encode() if isinstance(data, str) else data)
        os.chmod(temporary, 0o666 & ~_umask())
        os.replace(temporary, path)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise OSError(error.errno, f"cannot write {path}: {error.strerror or error}") from None
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path
