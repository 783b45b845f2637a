"""Doctests and notebooks compare printed text: a zero's sign is round-off, so -0.0 and 0.0 read the same.

The sign of a computed zero depends on the order of floating-point operations, which differs between
CPUs and BLAS builds (issue 26: the suite failed on an AMD EPYC machine where a doctest printed -0.0).
Every doctest of the package and the tests is compared with its negative zeros made positive; nothing
else changes (``tests/nbval-sanitize.cfg`` does the same for the notebooks).

>>> normalise_zeros("[-0.0, -0.05, 1e-0, -10.0]")
'[0.0, -0.05, 1e-0, -10.0]'
"""
import doctest
import re

NEGATIVE_ZERO = re.compile(r"(?<![\w.])-0(\.0+)?(?![\d.eE])")


def normalise_zeros(text):
    """``text`` with every printed negative zero (-0, -0.0, -0.00, ...) written without its sign."""
    return NEGATIVE_ZERO.sub(lambda m: "0" + (m.group(1) or ""), text)


_check_output = doctest.OutputChecker.check_output


def _check_output_without_signed_zeros(self, want, got, optionflags):
    return _check_output(self, normalise_zeros(want), normalise_zeros(got), optionflags)


doctest.OutputChecker.check_output = _check_output_without_signed_zeros
