"""Know before you start: the memory and time a solve will take, and a clear refusal when it does not fit this machine.

``estimate(n_free_dofs, n_contacts, solver=...)`` returns an ``Estimate``
(bytes, seconds, and the parts they add up from) from the system's size
alone, before anything heavy is built; ``check_fits(estimate)`` compares it
with the memory the machine can give now (``available_memory``: MemAvailable
of /proc/meminfo) and raises ValueError naming both instead of letting the
solve die of an out-of-memory kill. ``Solver`` (``dispatch``) and
``bulk.bulk_tensor`` check before they factorise or aggregate.

The model counts what each solver holds, per 6 x 6 block of K (one per
sphere and two per contact: nb = N + 2m, N = free dofs / 6) and per dof;
its coefficients were measured on this project's 2-core, 24 GB machine
(benchmarks/solvers.txt, 2026-12-25):

- "multigrid" (CG + smoothed aggregation, six loads): K in double (BSR while
  assembled, CSR for CG), its single-precision copy for the V-cycle, the
  prolongators and the coarse level (some 0.6 of level 0), the setup's
  sparse products, and the CG vectors of six loads; seconds linear in nb;
- "direct" (PARDISO): the factor's fill, which grows as dofs^(4/3) in a 3-D
  periodic network (335 M entries at 177 435 dofs, benchmarks/packing_moduli.txt),
  and its flops as dofs^2 (2.4 TFLOP there, at some 38 GFLOP/s);
- "petsc": this process's K (BSR, then CSR) and the files it writes (the
  ranks map them and read their own rows), then the ranks' rows and GAMG's
  levels: measured at 10^5 spheres on 2 ranks (598 167 dofs; 2026-12-25) as
  3.0 GB for the ranks with GAMG's smoothed aggregation (5000 bytes a dof),
  1.6 GB with plain aggregation (``smoothed=False``:
  ``-pc_gamg_agg_nsmooths 0``, 2600 bytes a dof), 0.8 GB for this process.

Estimates are within a factor of about 1.5 of the measured peaks from 10^3
to 10^6 spheres (the table in benchmarks/solvers.txt); ``check_fits`` keeps a
``margin`` for what the estimate misses.

>>> e = estimate(6_000_000, 3_500_000, solver="multigrid")
>>> round(e.bytes / 1e9, 1), e.solver
(17.2, 'multigrid')
>>> check_fits(e, available=8e9)
Traceback (most recent call last):
...
ValueError: the multigrid solve of 6000000 free dofs and 3500000 contacts needs about 17.2 GB (estimated before building anything); this machine has 8.0 GB available (MemAvailable, /proc/meminfo), less a margin of 10%: use a machine with more memory, or the distributed solver (solver="petsc") on several nodes
"""
from dataclasses import dataclass, field

__all__ = ["Estimate", "available_memory", "check_fits", "estimate"]

BUDGET_SOLVERS = ("multigrid", "direct", "petsc")

# multigrid, bytes per 6 x 6 block of K and per dof (fitted to benchmarks/solvers.txt, 2026-12-25)
BYTES_PER_BLOCK = 1150.0  # K: BSR double 288 + CSR double 432 + CSR single 288, and the coarse level's share
BYTES_PER_DOF = 1300.0  # prolongators (double and single), the setup's products, CG's and the V-cycle's vectors
BASE_BYTES = 250e6  # the interpreter, numpy, scipy, pyamg
SECONDS_PER_BLOCK = 4.0e-6  # assembly, setup and some 18 CG iterations of six loads, 2 cores
# petsc: the ranks' bytes per dof (their rows, GAMG's levels), smoothed and plain aggregation (10^5 spheres, 2 ranks)
GAMG_BYTES_PER_DOF = {True: 5000.0, False: 2600.0}
# direct (PARDISO), from benchmarks/packing_moduli.txt (periodic random packing, 29 660 spheres)
FILL_REFERENCE = (177_435, 335e6)  # free dofs, entries of the factor
FLOPS_REFERENCE = 2.366e12
FLOPS_PER_SECOND = 38e9


@dataclass(frozen=True)
class Estimate:
    """What a solve is expected to take: ``bytes`` (peak resident memory), ``seconds`` (wall, on 2 cores), and
    ``parts`` (name -> bytes) they are made of, for ``solver`` on ``free_dofs`` dofs and ``contacts`` contacts.

    >>> e = estimate(60_000, 35_000)
    >>> e.summary()[:40]
    'multigrid, 60000 free dofs, 35000 contac'
    """

    solver: str
    free_dofs: int
    contacts: int
    bytes: float
    seconds: float
    ranks: int = 1
    parts: dict = field(default_factory=dict)

    def summary(self):
        """One line: the solver, the sizes, the bytes and seconds."""
        return (f"{self.solver}, {self.free_dofs} free dofs, {self.contacts} contacts: about {self.bytes / 1e9:.2f} GB "
                f"and {self.seconds:.0f} s" + (f" on {self.ranks} ranks" if self.solver == "petsc" else ""))


def _count(value, name):
    if isinstance(value, bool) or not hasattr(value, "__index__") or int(value) < 0:
        raise ValueError(f"{name} = {value!r}: a whole number >= 0 is needed")
    return int(value)


def estimate(n_free_dofs, n_contacts, *, solver="multigrid", ranks=1, smoothed=True):
    """The ``Estimate`` of a solve of ``n_free_dofs`` dofs over ``n_contacts`` contacts (six loads) by ``solver``.

    ``solver``: "multigrid", "direct" or "petsc" ("auto" is resolved by
    ``Solver`` first); ``ranks``: the MPI ranks of "petsc" (1 to 1024);
    ``smoothed``: whether PETSc's GAMG smooths its prolongators (its default).

    >>> round(estimate(177_435, 100_000, solver="direct").bytes / 1e9, 1)  # measured: 5.4 GB (solvers.txt)
    4.8
    >>> estimate(10, 5, solver="amg")
    Traceback (most recent call last):
    ...
    ValueError: solver = 'amg': allowed are 'multigrid', 'direct', 'petsc'
    """
    dofs, m = _count(n_free_dofs, "n_free_dofs"), _count(n_contacts, "n_contacts")
    if solver not in BUDGET_SOLVERS:
        raise ValueError(f"solver = {solver!r}: allowed are " + ", ".join(map(repr, BUDGET_SOLVERS)))
    if isinstance(ranks, bool) or not isinstance(ranks, int) or not 1 <= ranks <= 1024:
        raise ValueError(f"ranks = {ranks!r}: the number of MPI ranks must be a whole number from 1 to 1024")
    blocks = dofs / 6 + 2 * m
    matrix = blocks * 36 * 12  # K as CSR, double: 12 bytes an entry
    if solver == "multigrid":
        parts = {"stiffness and levels": BYTES_PER_BLOCK * blocks, "prolongators and vectors": BYTES_PER_DOF * dofs,
                 "interpreter": BASE_BYTES}
        seconds = SECONDS_PER_BLOCK * blocks
    elif solver == "direct":
        fill = FILL_REFERENCE[1] * (dofs / FILL_REFERENCE[0]) ** (4 / 3)
        parts = {"factor": 12.0 * fill, "matrices (A, B, free blocks, K)": 5 * matrix, "interpreter": BASE_BYTES}
        seconds = FLOPS_REFERENCE * (dofs / FILL_REFERENCE[0]) ** 2 / FLOPS_PER_SECOND
    else:
        parts = {"this process: K, its copy, the files written": 2 * matrix + 8 * 12 * dofs,
                 "ranks: their rows, GAMG's levels": GAMG_BYTES_PER_DOF[bool(smoothed)] * dofs,
                 "interpreters": (ranks + 1) * BASE_BYTES}
        seconds = 2.5 * SECONDS_PER_BLOCK * blocks
    return Estimate(solver, dofs, m, float(sum(parts.values())), float(seconds), ranks, parts)


def available_memory():
    """The memory this machine can give now, in bytes: MemAvailable of /proc/meminfo (None where it is not readable).

    >>> value = available_memory()
    >>> value is None or value > 0
    True
    """
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024
    except OSError:
        return None
    return None


def check_fits(estimate, *, available=None, margin=0.1):
    """Return ``estimate`` if it fits in the ``available`` bytes (default: ``available_memory()``) less ``margin``,
    else raise ValueError naming the estimate and the machine's memory.

    >>> check_fits(estimate(6000, 3000), available=24e9).solver
    'multigrid'
    """
    if not isinstance(estimate, Estimate):
        raise ValueError(f"estimate: expected a budget.Estimate (budget.estimate(...)), got {type(estimate).__name__}")
    if isinstance(margin, bool) or not isinstance(margin, (int, float)) or not 0 <= margin < 1:
        raise ValueError(f"margin = {margin!r}: the share of the memory kept free must be a number with 0 <= margin < 1")
    if available is None:
        available = available_memory()
        if available is None:
            return estimate  # no /proc/meminfo: nothing to compare with
    if estimate.bytes > (1 - margin) * available:
        where = "more memory, or the distributed solver (solver=\"petsc\") on several nodes" \
            if estimate.solver != "petsc" else "more memory per rank, or more nodes"
        raise ValueError(
            f"the {estimate.solver} solve of {estimate.free_dofs} free dofs and {estimate.contacts} contacts needs about "
            f"{estimate.bytes / 1e9:.1f} GB (estimated before building anything); this machine has "
            f"{available / 1e9:.1f} GB available (MemAvailable, /proc/meminfo), less a margin of {margin:.0%}: use a "
            f"machine with {where}")
    return estimate
