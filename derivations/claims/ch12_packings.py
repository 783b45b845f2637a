"""Chapter 12, your packing's moduli: the book's own claims about ``granular-moduli``, each against an outside engine.

Not the paper's claims: what the command computes on the packings its users
have, checked against the engines they trust (issue 22). Each value is a
relative deviation from the engine's, stated 0 with the issue's tolerance:

- LAMMPS (``dem.hertz``: LAMMPS's own 3000-sphere Hertz-Mindlin packing, friction
  0.5, 100 kPa, and its strain-controlled probe with the tangential history
  kept): with ``--law hertz-mindlin`` the command's kappa and G within 1.5 %,
  its pressure within 2 % of LAMMPS's virial; with one uniform K_n (the
  contacts' mean Hertz-Mindlin stiffness) kappa is not (``differs``).
- jax-md (``dem.jaxmd``: ten jammed soft-sphere packings and jax-md's
  ``athermal_moduli``): with ``--prestress`` the 6 x 6 within 1e-5 (relative
  Frobenius) of jax-md's; without it, within 1e-8 of the spring network, and
  not jax-md's (``differs``); the packings whose fixed box is unstable (a
  negative eigenvalue of C) are jax-md's.

The runs are those of the command (``packing_moduli.moduli_of``), done once per
process (``hertz_runs``, ``jaxmd_runs``); LAMMPS and jax-md are not run here:
their results are the stored reference of ``dem.hertz`` and ``dem.jaxmd``.

>>> abs(CLAIMS["tool-hertz-pressure"]()) < 1e-9  # the pressure of the law's forces is LAMMPS's virial
True
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import contacts, laws
from ..dem import hertz, jaxmd
from .registry import Claims

__all__ = ["CLAIMS", "HertzRuns", "JaxmdRun", "hertz_runs", "hertz_stiffness_statistics", "jaxmd_runs", "relative",
           "frobenius"]

CLAIMS = Claims()


def relative(value, reference):
    """value / reference - 1, the relative deviation from the engine's value.

    >>> round(relative(101.0, 100.0), 12)
    0.01
    """
    return float(value) / float(reference) - 1


def frobenius(C, reference):
    """|C - reference| / |reference| in the Frobenius norm of the 6 x 6 Voigt matrices.

    >>> round(frobenius(np.eye(6) * 1.01, np.eye(6)), 12)
    0.01
    """
    C, reference = np.asarray(C, float), np.asarray(reference, float)
    return float(np.linalg.norm(C - reference) / np.linalg.norm(reference))


@dataclass(frozen=True)
class HertzRuns:
    """The command on LAMMPS's Hertz-Mindlin packing: the per-contact law (``own``), one uniform K_n, K_t (``uniform``)
    and the per-contact law with rotation prohibited (``prohibited``), each a ``Moduli``; LAMMPS's ``cache``; the law
    and the contact stiffnesses it gave (``k_n``, ``k_t`` over the contacts with stiffness).

    >>> runs = hertz_runs()
    >>> len(runs.k_n) == runs.own.state["active_contacts"]  # every contact with an overlap, none other
    True
    >>> bool(abs(runs.uniform.results[0].alpha - runs.k_t.mean() / runs.k_n.mean()) < 1e-12)  # the uniform law's ratio
    True
    """
    cache: dict
    law: object
    own: object
    uniform: object
    prohibited: object
    k_n: np.ndarray
    k_t: np.ndarray
    f_n: np.ndarray
    length: np.ndarray  # |l| of each contact with stiffness


@lru_cache(maxsize=1)
def hertz_runs():
    """The three runs of the command on ``dem.hertz.HERTZ_DATA`` (about 10 s together; once per process).

    >>> runs = hertz_runs()
    >>> runs.own.state["spheres"], runs.own.state["active_contacts"] == runs.cache["state"]["contacts"]
    (3000, True)
    """
    from ..packing_moduli import moduli_of, read_packing

    cache = hertz.read_hertz()
    settings = cache["settings"]
    packing = read_packing(hertz.HERTZ_DATA, periodic=True)
    law = laws.hertz_mindlin(young=settings["E"], poisson=settings["nu"])
    network = laws.apply(law, contacts.network(packing))
    loaded = network.k_n > 0
    k_n, k_t = network.k_n[loaded], network.k_t[loaded]
    length = np.linalg.norm(network.contacts.branch, axis=1)[loaded]
    own = moduli_of(packing, law=law)
    uniform = moduli_of(packing, law=laws.linear(K_n=float(k_n.mean()), K_t=float(k_t.mean())))
    prohibited = moduli_of(packing, law=law, rotation="prohibited")
    return HertzRuns(cache, law, own, uniform, prohibited, k_n, k_t, network.f_n[loaded], length)


def hertz_stiffness_statistics():
    """How the Hertz-Mindlin contact stiffness spreads over LAMMPS's packing and follows the load.

    ``spread``: (smallest, largest) k_n over the mean; ``cv``: its coefficient of
    variation; ``affine``: the affine normal sum sum k_n l^2 over the same with
    the mean k_n (how much of the uniform law's error is affine);
    ``correlation``: of k_n with the normal force f_n; ``stiffest_fifth``: the
    share of the pressure (sum f_n |l|) carried by the stiffest fifth of the contacts.

    >>> s = hertz_stiffness_statistics()
    >>> s["correlation"] > 0.9, 0 < s["affine"] - 1 < 0.02
    (True, True)
    """
    runs = hertz_runs()
    k, f, l = runs.k_n, runs.f_n, runs.length
    mean = float(k.mean())
    stiff = k > np.quantile(k, 0.8)
    return {"spread": (float(k.min()) / mean, float(k.max()) / mean), "cv": float(k.std()) / mean,
            "affine": float((k * l**2).sum() / (mean * (l**2).sum())),
            "correlation": float(np.corrcoef(k, f)[0, 1]),
            "stiffest_fifth": float(f[stiff] @ l[stiff] / (f @ l))}


def hertz_kappa():
    """kappa of the command with the per-contact law, relative to LAMMPS's probe K.

    >>> abs(hertz_kappa()) < 0.015
    True
    """
    runs = hertz_runs()
    return relative(runs.own.results[0].isotropic["kappa"], runs.cache["probe"]["K"])


def hertz_shear():
    """G (isotropic projection) of the command with the per-contact law, relative to LAMMPS's probe G (its isotropic
    projection of the same six columns).

    >>> abs(hertz_shear()) < 0.015
    True
    """
    runs = hertz_runs()
    return relative(runs.own.results[0].isotropic["G"], runs.cache["probe"]["G_iso"])


def hertz_pressure():
    """The pressure of the contact forces the law gives at the file's geometry, relative to LAMMPS's virial.

    >>> abs(hertz_pressure()) < 0.02
    True
    """
    runs = hertz_runs()
    return relative(runs.own.state["pressure"], runs.cache["state"]["pressure"])


def hertz_uniform_kappa():
    """kappa with one uniform K_n, K_t (the mean Hertz-Mindlin stiffness of the contacts), relative to LAMMPS's K.

    >>> hertz_uniform_kappa() < -0.015
    True
    """
    runs = hertz_runs()
    return relative(runs.uniform.results[0].isotropic["kappa"], runs.cache["probe"]["K"])


@dataclass(frozen=True)
class JaxmdRun:
    """The command on one stored jax-md packing, with and without the pre-stress, against jax-md's tensors.

    >>> run = jaxmd_runs()[0]
    >>> run.with_prestress < 1e-5 < run.without_prestress, run.unstable
    (True, (False, False))
    """
    name: str
    row: dict
    C: np.ndarray  # --prestress
    C_without: np.ndarray
    C_jaxmd: np.ndarray
    C_jaxmd_without: np.ndarray
    pressure: float
    pressure_jaxmd: float

    @property
    def with_prestress(self):
        """|C - C_jax-md| / |C_jax-md| with the pre-stress."""
        return frobenius(self.C, self.C_jaxmd)

    @property
    def springs(self):
        """|C_without - the spring network's| / |the spring network's|: the command without the pre-stress."""
        return frobenius(self.C_without, self.C_jaxmd_without)

    @property
    def without_prestress(self):
        """|C_without - C_jax-md| / |C_jax-md|: what leaving out the pre-stress costs."""
        return frobenius(self.C_without, self.C_jaxmd)

    @property
    def unstable(self):
        """(ours, jax-md's): whether the fixed box is unstable, a negative eigenvalue of C (Voigt, with pre-stress)."""
        return bool(np.linalg.eigvalsh(self.C).min() < 0), bool(np.linalg.eigvalsh(self.C_jaxmd).min() < 0)


@lru_cache(maxsize=1)
def jaxmd_runs():
    """The command on every stored jax-md packing, with ``--prestress`` and without (a few seconds; once per process).

    >>> [run.name for run in jaxmd_runs()][:2]
    ['mono_N128_a2_p1e-2', 'mono_N128_a2_p1e-3']
    """
    from ..packing_moduli import moduli_of

    out = []
    for name in jaxmd.names():
        ref = jaxmd.read_reference(name)
        with_ = moduli_of(ref.packing, law=ref.law, prestress=True)
        without = moduli_of(ref.packing, law=ref.law)
        out.append(JaxmdRun(name, ref.row, np.array(with_.results[0].stiffness_voigt),
                            np.array(without.results[0].stiffness_voigt), ref.C_voigt, ref.C_voigt_no_prestress,
                            with_.state["pressure"], ref.pressure))
    return out


def jaxmd_with_prestress():
    """The largest relative Frobenius deviation, over the ten packings, of the command with ``--prestress`` from
    jax-md's ``athermal_moduli``.

    >>> jaxmd_with_prestress() < 1e-5
    True
    """
    return max(run.with_prestress for run in jaxmd_runs())


def jaxmd_springs():
    """The largest deviation of the command without the pre-stress from the spring network (jax-md's files).

    >>> jaxmd_springs() < 1e-8
    True
    """
    return max(run.springs for run in jaxmd_runs())


def jaxmd_without_prestress():
    """The smallest deviation, over the ten packings, of the tensor without the pre-stress from jax-md's.

    >>> jaxmd_without_prestress() > 0.05
    True
    """
    return min(run.without_prestress for run in jaxmd_runs())


def jaxmd_same_unstable_packings():
    """Whether the packings whose fixed box the command finds unstable (with the pre-stress) are jax-md's.

    >>> jaxmd_same_unstable_packings()
    True
    """
    return all(ours == theirs for ours, theirs in (run.unstable for run in jaxmd_runs()))


CLAIMS.add("tool-hertz-kappa", hertz_kappa)
CLAIMS.add("tool-hertz-shear", hertz_shear)
CLAIMS.add("tool-hertz-pressure", hertz_pressure)
CLAIMS.add("tool-hertz-uniform-kappa", hertz_uniform_kappa)
CLAIMS.add("tool-jaxmd-prestress", jaxmd_with_prestress)
CLAIMS.add("tool-jaxmd-springs", jaxmd_springs)
CLAIMS.add("tool-jaxmd-without-prestress", jaxmd_without_prestress)
CLAIMS.add("tool-jaxmd-unstable", jaxmd_same_unstable_packings)
