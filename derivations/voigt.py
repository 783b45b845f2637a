"""Voigt notation: the order of the six strain and stress components and the unit strain of each.

Shared by the exact derivations (``moduli``, sympy matrices) and the
numerical runs on a user's packing (``packing_moduli``, numpy arrays), so that
both impose the same strains: normal modes 0-2, then the shears 23, 13, 12
with *engineering* strain gamma (eps_ab = eps_ba = gamma / 2).

>>> voigt_strain(3, exact=False)  # gamma_23 = 1
array([[0. , 0. , 0. ],
       [0. , 0. , 0.5],
       [0. , 0.5, 0. ]])
"""
import numbers

from . import validate

__all__ = ["LABELS", "VOIGT", "voigt_strain"]

#: Voigt order of the strain and stress components.
VOIGT = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))
#: Their names: "xx", "yy", "zz", "yz", "xz", "xy".
LABELS = tuple("xyz"[p] + "xyz"[q] for p, q in VOIGT)


def voigt_strain(k, *, magnitude=1, exact=True):
    """The symmetric strain tensor of Voigt mode k (0-2 normal, 3-5 shear with engineering strain gamma = magnitude).

    ``exact=True`` gives a sympy Matrix (``magnitude`` may be a symbol),
    ``exact=False`` a 3 x 3 float array.

    >>> voigt_strain(5, magnitude=2)  # gamma_12 = 2: eps_12 = eps_21 = 1
    Matrix([
    [0, 1, 0],
    [1, 0, 0],
    [0, 0, 0]])
    """
    if isinstance(k, bool) or not isinstance(k, numbers.Integral) or k not in range(6):
        raise ValueError(f"Voigt strain mode k = {k!r}: allowed are 0, 1, 2 (normal) and 3, 4, 5 (shear 23, 13, 12)")
    a, b = VOIGT[k]
    if exact:
        import sympy

        from .tensors import check_number

        check_number(magnitude, "magnitude")
        eps, half = sympy.zeros(3, 3), sympy.Rational(1, 2)
    else:
        import numpy as np

        magnitude = validate.real(magnitude, "magnitude")
        eps, half = np.zeros((3, 3)), 0.5
    if a == b:
        eps[a, a] = magnitude
    else:
        eps[a, b] = eps[b, a] = half * magnitude
    return eps
