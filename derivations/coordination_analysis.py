"""Chapter 13's analysis of the coordination caches: moduli and xi over the seeds, the master-curve test,
Section 2's xi_rotation, and the size check (beyond the paper).

Everything reads the caches of ``derivations.coordination`` and solves nothing:
``read_cache()`` (2000 spheres, SEEDS x GROWTHS, every alpha of ALPHAS) and
``read_size_cache()`` (10 000 and 29 660 spheres at SIZE_GROWTHS). A state is
one seed at one radius growth g.

- ``grid`` arranges a value of every 2000-sphere state as a (growth, seed)
  array, NaN where the state has none; ``quantity`` does so for one modulus or
  one xi; ``over_seeds`` reduces such an array to a mean and a standard
  deviation per growth (``shear_over_bulk``, ``xi_curves``).
- ``master_test`` asks whether xi(z, alpha) is one curve: for each alpha, a
  cubic in z through every seed against the seeds' scatter at fixed growth;
  over alpha, the spread of the seed means against that scatter
  (``collapse_test`` is the same on any arrays).
- ``xi_rotation``: the alpha* / alpha at which the packing with rotation
  prohibited gives the rotation-free value (Section 2's definition of xi),
  by interpolating the cache's prohibited moduli over alpha.
- The size check: ``specimens`` of n spheres at a growth, ``of_size``,
  ``mean_sd``, ``deviation`` (a larger packing against the 2000-sphere seeds),
  ``xi_matrix``, ``seed_sd``, ``size_errors`` (Welch's standard errors).
- ``power_law``: the exponent a of y ~ (z - z0)^a.

Every function that reads a cache takes ``rows=`` (the 2000-sphere rows) and,
for the size check, ``sizes=`` (the larger packings' rows), so that it runs
on rows of one's own; by default the committed caches.

>>> mean, sd = shear_over_bulk("prohibited", 1.0)  # K_t = K_n, rotation prohibited: nu = 0, G / kappa = 3/2
>>> bool(np.all(np.abs(mean - 1.5) < 1e-9))
True
"""
import numpy as np
import scipy.interpolate

from . import coordination, fitting, validate
from .homogenize import EQUATIONS
from .packing_moduli.report import equivalent_alpha

__all__ = ["COLLAPSE", "INTERPOLANTS", "MIN_GROWTHS", "POSITIVE", "READ_OFF", "ROTATIONS", "XI_ALPHAS", "at_growth",
           "collapse_test", "deviation", "grid", "master_test", "mean_sd", "moduli_of", "of_size", "over_seeds",
           "power_law", "quantity", "rms", "seed_sd", "shear_over_bulk", "shear_over_bulk_at", "size_errors",
           "specimens", "xi_at", "xi_curves", "xi_matrix", "xi_rotation"]

#: The two solutions of every state: spheres free to rotate, or their rotations prohibited.
ROTATIONS = ("free", "prohibited")
#: The cache's alphas with tangential springs (alpha > 0): the ones that have a xi.
POSITIVE = tuple(a for a in coordination.ALPHAS if a > 0)
#: Where a xi is read off: Poisson's ratio or the shear modulus -> the cache's entry.
READ_OFF = {"nu": "xi_from_nu", "G": "xi_from_G"}
#: The alphas collapse at a growth when their spread is at most this many seed standard deviations (ours).
COLLAPSE = 2.0
#: A cubic in z is fitted to an alpha only through at least this many growths where every seed has a xi (of 9).
MIN_GROWTHS = 5
#: The alphas of the size check's xi (the larger packings are solved at 0, 0.5, 1 and 2).
XI_ALPHAS = (0.5, 1.0, 2.0)
#: The smooth interpolants of ``xi_rotation``: monotone cubic (PCHIP) and Akima's, its cross-check.
INTERPOLANTS = {"pchip": scipy.interpolate.PchipInterpolator, "akima": scipy.interpolate.Akima1DInterpolator}
#: The moduli ``xi_rotation`` can match.
MATCHED = ("nu", "G_over_kappa", "G", "kappa")


def _rows(rows):
    return coordination.read_cache() if rows is None else rows


def _sizes(sizes):
    return coordination.read_size_cache() if sizes is None else sizes


def _callable(value, name):
    if not callable(value):
        raise ValueError(f"{name} = {value!r} must be a function of a state's row (e.g. lambda row: row['z'])")
    return value


def moduli_of(row, rotation, alpha):
    """The cache's entry of one state at one alpha (kappa, G, nu, G/kappa, the xi's ...).

    >>> round(moduli_of(coordination.read_cache()[0], "free", 1.0)["nu"], 3)
    0.103
    """
    rotation = validate.choice(rotation, "rotation", ROTATIONS)
    for m in row[rotation]["moduli"]:
        if m["alpha"] == alpha:
            return m
    held = ", ".join(repr(m["alpha"]) for m in row[rotation]["moduli"])
    raise ValueError(f"alpha = {alpha!r} is not one of the state's alphas {held}")


def grid(value, *, rows=None):
    """value(row) of every state as a (growth, seed) array; NaN where value gives None.

    >>> grid(lambda row: row["z"]).shape
    (9, 5)
    """
    value = _callable(value, "value")
    out = np.full((len(coordination.GROWTHS), len(coordination.SEEDS)), np.nan)
    for row in _rows(rows):
        v = value(row)
        out[coordination.GROWTHS.index(row["g"]), coordination.SEEDS.index(row["seed"])] = np.nan if v is None else v
    return out


def quantity(rotation, alpha, key, *, equation=None, rows=None):
    """One modulus (or, with an equation of Eqs. 10-16, one xi) of every state as a (growth, seed) array.

    >>> bool(np.nanmax(np.abs(quantity("prohibited", 1.0, "nu"))) < 1e-9)  # K_t = K_n, no rotation: nu = 0
    True
    """
    rotation = validate.choice(rotation, "rotation", ROTATIONS)
    if equation is not None:
        equation = validate.choice(equation, "equation", tuple(EQUATIONS))

    def value(row):
        v = moduli_of(row, rotation, alpha).get(key)
        return v if equation is None or v is None else v[equation]
    return grid(value, rows=rows)


def over_seeds(values):
    """Mean and standard deviation (ddof 1) over the seeds, per growth; NaN where a seed lacks the value.

    >>> over_seeds(np.array([[1.0, 3.0], [2.0, np.nan]]))
    (array([ 2., nan]), array([1.41421356,        nan]))
    """
    values = np.asarray(values, dtype=float)
    if values.ndim != 2 or values.shape[1] < 2:
        raise ValueError(f"values has shape {values.shape}; it must be (growths, seeds) with at least 2 seeds")
    mean, sd = np.full(len(values), np.nan), np.full(len(values), np.nan)
    for k, v in enumerate(values):
        if not np.isnan(v).any():
            mean[k], sd[k] = v.mean(), v.std(ddof=1)
    return mean, sd


def at_growth(g, *, rows=None):
    """The states (rows) at radius growth g, one per seed.

    >>> [row["seed"] for row in at_growth(0.0)]
    [1, 2, 3, 4, 5]
    """
    rows = _rows(rows)
    g = validate.choice(g, "g", tuple(sorted({r["g"] for r in rows})), fix="the cache's growths")
    return [r for r in rows if r["g"] == g]


def shear_over_bulk(rotation, alpha, *, rows=None):
    """G / kappa of every growth at one alpha: (mean, sd) over the seeds, one entry a growth.

    >>> mean, sd = shear_over_bulk("free", 0.0)  # the jammed networks are floppy at alpha = 0
    >>> bool(np.isnan(mean[0])), bool(0 < mean[1] < mean[-1])
    (True, True)
    """
    return over_seeds(quantity(rotation, alpha, "G_over_kappa", rows=rows))


def _xi(rotation, alpha, equation, source, rows):
    source = validate.choice(source, "source", tuple(READ_OFF))
    return quantity(rotation, alpha, READ_OFF[source], equation=equation, rows=rows)


def xi_curves(rotation, equation, source, *, alphas=POSITIVE, rows=None):
    """{alpha: (mean, sd) over the seeds per growth} of xi of Eq. ``equation`` read off ``source`` ("nu" or "G").

    >>> curves = xi_curves("prohibited", "15", "nu")  # nu = 0 at alpha = 1: xi = 1 exactly
    >>> bool(np.all(np.abs(curves[1.0][0] - 1) < 1e-9))
    True
    """
    return {a: over_seeds(_xi(rotation, a, equation, source, rows)) for a in alphas}


def rms(x):
    """The root mean square of the values x.

    >>> rms([3.0, -4.0, 3.0, -4.0])
    3.5355339059327378
    """
    x = validate.finite_array(x, "x")
    if x.size == 0:
        raise ValueError("x is empty: the root mean square needs at least one value")
    return float(np.sqrt(np.mean(np.square(x))))


def collapse_test(xi, z, *, min_growths=MIN_GROWTHS):
    """Is xi(z, alpha) one curve? xi: {alpha: (growth, seed) array, NaN where none}; z: the (growth, seed) array.

    Returns a dict: ``alphas`` (those with at least ``min_growths`` growths where every seed has a xi, the
    fitted ones), ``own`` (rms residual of one cubic in z per alpha through every seed), ``within`` (the seeds'
    scatter at fixed growth: rms of the standard deviations, ddof 1), ``joint`` (rms residual of one cubic
    for all alphas together) and ``ratios`` (per growth where two or more alphas are complete, the spread of the
    seed means over alpha over the seeds' standard deviation pooled (rms) over alpha). One curve per alpha
    describes the seeds when ``own <= within``; the alphas collapse at a growth when its ratio is at most
    ``COLLAPSE``.

    >>> z = np.linspace(5.8, 9.0, 6)[:, None] + np.array([0.0, 0.01, -0.01])  # 6 growths x 3 seeds
    >>> noise = np.array([0.001, -0.002, 0.001])
    >>> one_curve = {a: 0.5 + 0.05 * z + noise for a in (0.5, 1.0)}
    >>> apart = {a: 0.5 + 0.05 * z + 0.1 * a + noise for a in (0.5, 1.0)}  # shifted by alpha
    >>> float(collapse_test(one_curve, z)["ratios"].max()), bool(collapse_test(apart, z)["ratios"].min() > COLLAPSE)
    (0.0, True)
    """
    z = validate.finite_array(z, "z")
    if z.ndim != 2 or z.shape[1] < 2:
        raise ValueError(f"z has shape {z.shape}; it must be (growths, seeds) with at least 2 seeds")
    min_growths = validate.integer(min_growths, "min_growths", low=4, high=len(z),
                                   fix="a cubic in z needs 4 growths, and there are only as many as rows of z")
    X = {}
    for a, values in xi.items():
        X[a] = np.asarray(values, dtype=float)
        if X[a].shape != z.shape:
            raise ValueError(f"xi at alpha = {a!r} has shape {X[a].shape}; it must have z's shape {z.shape}")
    alphas = list(X)
    complete = {a: ~np.isnan(X[a]).any(axis=1) for a in alphas}
    fitted = [a for a in alphas if complete[a].sum() >= min_growths]
    if not fitted:
        raise ValueError(f"no alpha has min_growths = {min_growths} growths where every seed has a xi "
                         f"(complete growths: {', '.join(f'{a!r}: {int(c.sum())}' for a, c in complete.items())})")
    # 1. one cubic per alpha through all seeds, against the seeds' scatter at fixed growth
    own_residuals, within = [], []
    for a in fitted:
        x, zz = X[a][complete[a]], z[complete[a]]
        own_residuals.append(x.ravel() - np.polyval(np.polyfit(zz.ravel(), x.ravel(), 3), zz.ravel()))
        within.append(x.std(axis=1, ddof=1))
    # the same with one cubic for every alpha together
    x_all = np.concatenate([X[a][complete[a]].ravel() for a in fitted])
    z_all = np.concatenate([z[complete[a]].ravel() for a in fitted])
    joint = x_all - np.polyval(np.polyfit(z_all, x_all, 3), z_all)
    # 2. spread over alpha at each growth against the seed scatter there
    ratios = []
    for k in range(len(z)):
        present = [a for a in alphas if complete[a][k]]
        if len(present) < 2:
            continue
        means = [X[a][k].mean() for a in present]
        sd = rms([X[a][k].std(ddof=1) for a in present])
        ratios.append((max(means) - min(means)) / sd if sd > 0 else np.inf)
    return {"alphas": fitted, "own": rms(np.concatenate(own_residuals)), "within": rms(np.concatenate(within)),
            "joint": rms(joint), "ratios": np.array(ratios)}


def master_test(rotation, equation, source, *, alphas=POSITIVE, rows=None, min_growths=MIN_GROWTHS):
    """``collapse_test`` of the cache's xi of Eq. ``equation`` read off ``source`` ("nu" or "G") against z.

    >>> t = master_test("free", "15", "nu")
    >>> bool(t["own"] <= t["within"]), bool(t["ratios"].min() > COLLAPSE)  # one curve per alpha; no collapse over alpha
    (True, True)
    """
    xi = {a: _xi(rotation, a, equation, source, rows) for a in alphas}
    return collapse_test(xi, grid(lambda row: row["z"], rows=rows), min_growths=min_growths)


def xi_rotation(row, alpha, key, *, kind="pchip", alphas=POSITIVE):
    """alpha* / alpha with the prohibited key(alpha*) equal to the free key(alpha): Section 2's xi of one state.

    The prohibited moduli are known at ``alphas`` only: interpolated over them by ``kind`` ("pchip", monotone
    cubic, or "akima"), and alpha* sought within them (``packing_moduli.report.equivalent_alpha``); None where
    the free value lies outside the prohibited ones' range.

    >>> bcc = lambda a: (1 - a) / (2 + a)  # the lone BCC cell's nu, Eq. (6): nu = 1/4 at alpha = 2/5
    >>> row = {"prohibited": {"moduli": [{"alpha": a, "nu": bcc(a)} for a in POSITIVE]},
    ...        "free": {"moduli": [{"alpha": 1.0, "nu": 0.25}]}}
    >>> round(xi_rotation(row, 1.0, "nu"), 3), round(xi_rotation(row, 1.0, "nu", kind="akima"), 3)
    (0.4, 0.4)
    >>> round(xi_rotation(coordination.read_cache()[0], 1.0, "nu"), 2)  # a jammed packing of the cache
    0.54
    """
    kind = validate.choice(kind, "kind", tuple(INTERPOLANTS))
    key = validate.choice(key, "key", MATCHED)
    alpha = validate.real(alpha, "alpha", low=0, low_open=True,
                          fix="without tangential springs a rotation does nothing")
    at = np.array(alphas, dtype=float)
    if at.ndim != 1 or len(at) < 2 or not np.all(np.diff(at) > 0):
        raise ValueError(f"alphas = {alphas!r} must be at least two increasing values (the interpolation's nodes)")
    values = np.array([moduli_of(row, "prohibited", a)[key] for a in alphas])
    curve = INTERPOLANTS[kind](at, values)
    target = moduli_of(row, "free", alpha)[key]
    found = equivalent_alpha(curve, target, low=at[0], high=at[-1])
    return None if found is None else found / alpha


def power_law(z, y, *, z0):
    """The exponent a of the power law y ~ (z - z0)^a fitted by least squares in log-log (``fitting.line_fit``).

    >>> z = np.array([6.1, 6.3, 6.8])
    >>> round(power_law(z, 2.0 * (z - 6.0) ** 1.5, z0=6.0), 12)
    1.5
    """
    z, y = validate.finite_array(z, "z"), validate.finite_array(y, "y")
    z0 = validate.real(z0, "z0")
    if not (np.all(z > z0) and np.all(y > 0)):
        raise ValueError(f"a power law of z - z0 needs every z > z0 = {z0!r} and every y > 0; got z from "
                         f"{z.min()!r} and y from {y.min()!r}")
    return fitting.line_fit(np.log(z - z0), np.log(y)).slope


# the size check: the 2000-sphere seeds (rows) against the larger packings (sizes)

def specimens(n, g, *, rows=None, sizes=None):
    """The states of n spheres at growth g, one per seed: 2000 spheres from ``rows``, larger ones from ``sizes``.

    >>> [row["seed"] for row in specimens(10000, 0.02)]
    [1, 2, 3]
    """
    rows, sizes = _rows(rows), _sizes(sizes)
    n = validate.choice(n, "n", tuple(sorted({r["n"] for r in (*rows, *sizes)})), fix="the sizes of the caches")
    source = rows if n == coordination.SIZE else sizes
    g = validate.choice(g, "g", tuple(sorted({r["g"] for r in source if r["n"] == n})),
                        fix=f"the growths of the {n}-sphere packings")
    return [r for r in source if r["n"] == n and r["g"] == g]


def of_size(n, g, value, *, rows=None, sizes=None):
    """value(row) of every seed of n spheres at growth g, as an array.

    >>> of_size(29660, 0.1, lambda row: row["seed"])
    array([1.])
    """
    value = _callable(value, "value")
    return np.array([value(r) for r in specimens(n, g, rows=rows, sizes=sizes)], dtype=float)


def mean_sd(values):
    """Mean and standard deviation (ddof 1) over the seeds; the sd is NaN for a single seed.

    >>> mean_sd(np.array([1.0, 3.0])), mean_sd(np.array([2.0]))
    ((2.0, 1.4142135623730951), (2.0, nan))
    """
    values = validate.finite_array(values, "values", shape=(None,))
    if len(values) == 0:
        raise ValueError("values is empty: a mean needs at least one seed")
    return float(values.mean()), (float(values.std(ddof=1)) if len(values) > 1 else np.nan)


def shear_over_bulk_at(alpha, *, rotation="free"):
    """The value G / kappa at alpha of a state: a function of its row, for ``of_size`` and ``deviation``.

    >>> round(shear_over_bulk_at(1.0, rotation="prohibited")(coordination.read_cache()[0]), 9)
    1.5
    """
    rotation = validate.choice(rotation, "rotation", ROTATIONS)
    return lambda row: moduli_of(row, rotation, alpha)["G_over_kappa"]


def xi_at(alpha, *, equation="15", source="nu", rotation="free"):
    """The value xi of Eq. ``equation`` read off ``source`` at alpha of a state: a function of its row.

    >>> round(xi_at(1.0, rotation="prohibited")(coordination.read_cache()[0]), 9)  # nu = 0: xi = 1
    1.0
    """
    rotation = validate.choice(rotation, "rotation", ROTATIONS)
    equation = validate.choice(equation, "equation", tuple(EQUATIONS))
    source = validate.choice(source, "source", tuple(READ_OFF))
    return lambda row: moduli_of(row, rotation, alpha)[READ_OFF[source]][equation]


def deviation(n, g, value, *, rows=None, sizes=None):
    """Each seed of n spheres: its distance from the 2000-sphere seed mean, in standard errors.

    Without a size effect a specimen of n spheres differs from the mean of the 2000-sphere seeds by
    the error of that mean (s^2/5, s their sd) and by its own specimen-to-specimen scatter, which for
    a quantity averaged over n spheres scales as 1/n: s^2 2000/n.

    >>> d = deviation(10000, 0.1, lambda row: row["z"])
    >>> d.shape, bool(np.all(np.abs(d) < 4))
    ((3,), True)
    """
    reference = of_size(coordination.SIZE, g, value, rows=rows, sizes=sizes)
    mean, sd = mean_sd(reference)
    error = sd * np.sqrt(1 / len(reference) + coordination.SIZE / n)
    return (of_size(n, g, value, rows=rows, sizes=sizes) - mean) / error


def xi_matrix(n, g, *, alphas=XI_ALPHAS, rows=None, sizes=None):
    """xi of Eq. (15) read off nu, rotation free: one row per seed of n spheres at growth g, one column per alpha.

    >>> xi_matrix(10000, 0.1).shape
    (3, 3)
    """
    return np.array([[xi_at(a)(r) for a in alphas] for r in specimens(n, g, rows=rows, sizes=sizes)], dtype=float)


def seed_sd(n, g, *, alphas=XI_ALPHAS, rows=None, sizes=None):
    """(sd, how): the seeds' sd of ``xi_matrix``, pooled (rms) over alphas, "measured"; for a single seed the
    2000-sphere one times sqrt(2000/n), "scaled from 2000".

    >>> seed_sd(10000, 0.1)[1], seed_sd(29660, 0.1)[1]
    ('measured', 'scaled from 2000')
    """
    X = xi_matrix(n, g, alphas=alphas, rows=rows, sizes=sizes)
    if len(X) > 1:
        return float(np.sqrt(np.mean(X.std(axis=0, ddof=1) ** 2))), "measured"
    return seed_sd(coordination.SIZE, g, alphas=alphas, rows=rows, sizes=sizes)[0] * np.sqrt(coordination.SIZE / n), \
        "scaled from 2000"


def size_errors(g, value, *, several=10000, single=29660, rows=None, sizes=None):
    """(``several``-sphere seed mean, the one ``single``-sphere value) minus the 2000-sphere mean, in standard errors.

    Welch's standard error from each size's own seed scatter, sqrt(s_2000^2/5 + s_several^2/3); for the single
    packing, the ``several``-sphere scatter stands for its own (an overestimate): sqrt(s_2000^2/5 + s_several^2).

    >>> [bool(abs(e) < 3) for e in size_errors(0.1, lambda row: row["z"])]
    [True, True]
    """
    s = of_size(coordination.SIZE, g, value, rows=rows, sizes=sizes)
    m = of_size(several, g, value, rows=rows, sizes=sizes)
    big = of_size(single, g, value, rows=rows, sizes=sizes)
    if len(s) < 2 or len(m) < 2:
        raise ValueError(f"a standard error needs at least 2 seeds; at g = {g!r} there are {len(s)} of "
                         f"{coordination.SIZE} spheres and {len(m)} of several = {several!r}")
    if len(big) != 1:
        raise ValueError(f"single = {single!r} must be a size with one packing at g = {g!r}; it has {len(big)}")
    (big,) = big
    se_m = np.sqrt(s.var(ddof=1) / len(s) + m.var(ddof=1) / len(m))
    se_big = np.sqrt(s.var(ddof=1) / len(s) + m.var(ddof=1))
    return (m.mean() - s.mean()) / se_m, (big - s.mean()) / se_big
