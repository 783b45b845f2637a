"""The coefficients a contact law accepts: the ranges of stiffnesses and ratios, and values per sphere type.

A stiffness, modulus or energy scale (K_n, K_t, E, eps) lies within
``STIFFNESS_RANGE``, in whatever units; a ratio K_t / K_n is 0 or within
``RATIO_RANGE``. Outside them a solve does not fail loudly, it rounds: the
products overflow or underflow, or tangential springs vanish in the round-off
of the normal ones. A LAMMPS data file's sphere types may carry their own
coefficients (``per_type``, ``of_spheres``).

>>> check_ratio(0.25)
0.25
"""
import numpy as np

from . import validate

__all__ = ["RATIO_RANGE", "STIFFNESS_RANGE", "check_ratio", "check_scale", "of_spheres", "per_type"]

#: Stiffnesses, moduli and energy scales (K_n, K_t, E, eps) lie in this range, in whatever units the file's lengths
#: and the law use: two hundred decades, beyond which the products of a solve overflow or underflow.
STIFFNESS_RANGE = (1e-100, 1e100)
#: K_t / K_n (alpha, or a factor on a law's tangential stiffness) is 0 (frictionless) or in this range: below it the
#: tangential springs are lost in the round-off of the normal ones (and the rotations float), above it they swamp them.
RATIO_RANGE = (1e-9, 1e6)


def check_scale(value, name, *, fix):
    """``value`` as a float if it is a finite stiffness, modulus or energy scale within ``STIFFNESS_RANGE``.

    >>> check_scale(70e9, "E", fix="Young's modulus")
    70000000000.0
    >>> check_scale(1e308, "K_n", fix="the normal stiffness")
    Traceback (most recent call last):
    ...
    ValueError: K_n = 1e+308 is out of range: it must be a finite number with 1e-100 <= K_n <= 1e+100 (the normal stiffness; outside this range, in any units, the solve's products overflow or underflow)
    """
    low, high = STIFFNESS_RANGE
    return validate.real(value, name, low=low, high=high,
                         fix=f"{fix}; outside this range, in any units, the solve's products overflow or underflow")


def check_ratio(value, name="alpha", /):
    """``value`` as a float if it is 0 or a ratio K_t / K_n within ``RATIO_RANGE``.

    >>> check_ratio(0), check_ratio(0.5)
    (0.0, 0.5)
    >>> check_ratio(1e-300)
    Traceback (most recent call last):
    ...
    ValueError: alpha = 1e-300 is out of range: K_t / K_n must be 0 (frictionless) or between 1e-09 and 1e+06 (below, the tangential springs are lost in the round-off of the normal ones; above, they swamp them)
    """
    value = validate.real(value, name, low=0, fix="K_t / K_n >= 0")
    low, high = RATIO_RANGE
    if value != 0 and not low <= value <= high:
        raise ValueError(f"{name} = {value!r} is out of range: K_t / K_n must be 0 (frictionless) or between {low:g} "
                         f"and {high:g} (below, the tangential springs are lost in the round-off of the normal ones; "
                         "above, they swamp them)")
    return value



def per_type(value, name, low, high, fix):
    """One coefficient, or a dict {LAMMPS sphere type: coefficient}: each a float with low < value < high.

    >>> per_type({1: 70e9, 2: 200e9}, "young", 0, None, "Young's modulus E (Pa)")
    {1: 70000000000.0, 2: 200000000000.0}
    >>> per_type({0: 1.0}, "young", 0, None, "Young's modulus E (Pa)")
    Traceback (most recent call last):
    ...
    ValueError: type = 0 is out of range: it must be a whole number with 1 <= type (a LAMMPS sphere type of young)
    """
    if isinstance(value, dict):
        if not value:
            raise ValueError(f"{name} = {{}}: give one value, or one per sphere type")
        return {validate.integer(t, "type", low=1, fix=f"a LAMMPS sphere type of {name}"):
                validate.real(v, f"{name}[{t}]", low=low, high=high, low_open=True, high_open=True, fix=fix)
                for t, v in value.items()}
    return validate.real(value, name, low=low, high=high, low_open=True, high_open=True, fix=fix)


def of_spheres(value, packing, name):
    """(N,) the value of each sphere: the one value, or its type's (``packing.arrays['type']``).

    >>> from derivations import lattice
    >>> of_spheres(0.2, lattice.unit_cell("fcc"), "poisson").tolist()
    [0.2, 0.2, 0.2, 0.2]
    """
    if not isinstance(value, dict):
        return np.full(len(packing), value)
    types = packing.arrays.get("type")
    if types is None:
        raise ValueError(f"{name} is given per sphere type, but the packing has no types (a LAMMPS data file has them)")
    missing = sorted(set(np.unique(types).tolist()) - set(value))
    if missing:
        raise ValueError(f"{name} gives no value for sphere type(s) {missing}: give one for every type in the file")
    return np.array([value[int(t)] for t in types], float)
