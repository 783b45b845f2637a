"""The full stiffness tensor of a large periodic packing at one alpha, lean enough for 10^6 spheres on one machine.

``bulk_tensor(network, alpha)`` computes what ``packing_moduli.PeriodicCell
(solver="multigrid").tensor(alpha)`` computes (the six unit strains of Voigt
order imposed on the periodic cell, the fluctuations solved with sphere 0's
translation held, column J the symmetric mean stress of strain J), without
the two 12 x 12-block matrices A and B, their free-dof copies and a
``Problem`` per strain, which need some 35 GB at 10^6 spheres:

- the spheres are numbered along a Z-order curve first (``ordering``: a
  packing's own order is often random in space, and the sparse products then
  miss the cache; along the curve they take half the time);
- K = A + alpha B is assembled once as 6 x 6 blocks (``stiffness.assemble_operator``),
  the held dofs turned into identity rows in place; no geometric stiffness
  (a pre-stress, ``PeriodicCell(prestress=True)``);
- the six strain loads and, after the solve, the six stresses are sums over
  the contacts, computed ``CHUNK`` contacts at a time;
- one multigrid hierarchy (``multigrid.Hierarchy``, the spheres aggregated
  along their contacts) preconditions CG for the six loads in lockstep
  (``multigrid.block_cg``), with K's products on MKL where it is there.

The memory and time are estimated first (``budget.estimate``) and a solve
that does not fit is refused (``budget.check_fits``). No zero-energy modes are
searched for (a load on one does not converge: ``ConvergenceError``).

>>> from derivations import contacts, lattice
>>> t = bulk_tensor(contacts.network(lattice.unit_cell("sc")), 0.5)
>>> (t.voigt * 4).round(10).tolist()[0], round(float(t.voigt[3, 3] * 4), 10)  # C1 = K_n/(2R), C3 = K_t/(4R)
([2.0, 0.0, 0.0, 0.0, 0.0, 0.0], 0.5)
"""
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from .. import boundary, contacts, stiffness, voigt
from .budget import check_fits, estimate
from .aggregation import block_graph
from .kernels import SparseOperator
from .multigrid import SETUPS, Hierarchy, block_cg, check_tolerance, rigid_modes
from .ordering import renumbered, spatial_order

__all__ = ["BULK_SOLVERS", "CHUNK", "BulkTensor", "bulk_tensor", "strain_loads"]

CHUNK = 1 << 18  # contacts per chunk of the loads and stresses
BULK_SOLVERS = ("multigrid", "petsc")


def _voigt_strains():
    """(6, 3, 3): the unit strains of Voigt order (``voigt.voigt_strain``), shears as engineering strains."""
    return np.array([voigt.voigt_strain(k, exact=False) for k in range(6)])


@dataclass
class BulkTensor:
    """The 6 x 6 stiffness (Voigt) at one alpha and how it was found (``bulk_tensor``).

    ``voigt``: column J the mean stress of unit strain J; ``iterations``: CG's
    (the six loads in lockstep); ``residual``: the largest relative residual
    |b - K x| / |b| of a load, in double; ``seconds``: wall seconds of each
    stage; ``estimate``: the ``budget.Estimate`` made before; ``levels``: the
    multigrid's sizes; ``asymmetry``: max |sigma - sigma^T| / max |sigma| of the
    worst strain (as ``PeriodicCell.asymmetry``: the lever arms of overlapping
    contacts, the moments held rotations carry).

    >>> from derivations import contacts, lattice
    >>> t = bulk_tensor(contacts.network(lattice.unit_cell("bcc")), 1.0)
    >>> t.spheres, t.free_dofs, t.residual <= 1e-10
    (2, 9, True)
    """

    voigt: np.ndarray
    alpha: float
    rotation: str
    spheres: int
    contacts: int
    free_dofs: int
    iterations: int
    residual: float
    asymmetry: float
    estimate: object
    levels: list
    seconds: dict = field(default_factory=dict)
    solver: str = "multigrid"
    ranks: list = field(default_factory=list)  # solver "petsc": per rank its rows, seconds and peak memory
    log: str = ""  # solver "petsc" with log_view: PETSc's performance summary


def _held(n_spheres, rotation, alpha, anchor=0):
    """(N, 6) bool: the held dofs: sphere ``anchor``'s translation, and the rotations when prohibited (or alpha = 0)."""
    held = np.zeros((n_spheres, 6), bool)
    held[anchor, :3] = True
    if rotation == "prohibited" or alpha == 0:
        held[:, 3:] = True
    return held


def _hold(K, held):
    """K (BSR, 6 x 6 blocks) with the held dofs' rows and columns zeroed and ones on their diagonal, in place."""
    n = K.shape[0] // 6
    spheres = np.flatnonzero(held.any(axis=1))
    keep = (~held).astype(K.dtype)
    block_rows = np.repeat(np.arange(n), np.diff(K.indptr))
    touched = np.flatnonzero(np.isin(block_rows, spheres) | np.isin(K.indices, spheres)) \
        if len(spheres) < n else np.arange(len(K.indices))
    for start in range(0, len(touched), 1 << 16):
        t = touched[start:start + (1 << 16)]
        K.data[t] *= keep[block_rows[t]][:, :, None] * keep[K.indices[t]][:, None, :]
    diagonal = np.flatnonzero(block_rows == K.indices)  # one block a sphere, in sphere order
    s, k = np.nonzero(held)
    K.data[diagonal[s], k, k] = 1.0
    return K


def _contact_forces(net, alpha, delta, c):
    """(m_c, k, 3) the spring forces of the contacts c at alpha, for k relative displacements each (the one law,
    ``stiffness.contact_force``, with the contacts' weighted stiffnesses)."""
    return stiffness.contact_force(net.normals[c], delta, (net.weights * net.k_n)[c], alpha * (net.weights * net.k_t)[c])


def strain_loads(net, alpha, strains, *, lever=1.0):
    """(6N, k): the load -sum_c B_c^T w D_c (E l_c) of each mean strain E of ``strains`` (k, 3, 3) on the fluctuations.

    >>> from derivations import contacts, lattice
    >>> from derivations import voigt
    >>> strains = [voigt.voigt_strain(k, exact=False) for k in range(6)]
    >>> b = strain_loads(contacts.network(lattice.unit_cell("sc")), 1.0, strains)
    >>> b.shape, bool(np.allclose(b, 0))  # a crystal's affine strain is in equilibrium
    ((6, 6), True)
    """
    strains = np.asarray(strains, float)
    i, j, N = net.contacts.i, net.contacts.j, net.n_spheres
    out = np.zeros((N, 6, len(strains)))
    for start in range(0, len(net), CHUNK):
        c = slice(start, min(start + CHUNK, len(net)))
        El = np.einsum("kpq,mq->mkp", strains, net.contacts.branch[c])  # (m, k, 3)
        f = _contact_forces(net, alpha, El, c)
        moment = lever * np.cross(net.normals[c][:, None, :], f)  # -X^T f = lever n x f
        for s, sign in ((i[c], 1.0), (j[c], -1.0)):  # -B^T f: (f, lever n x f) on i, (-f, lever n x f) on j
            for k in range(3):
                for J in range(len(strains)):
                    out[:, k, J] += np.bincount(s, weights=sign * f[:, J, k], minlength=N)
                    out[:, 3 + k, J] += np.bincount(s, weights=moment[:, J, k], minlength=N)
    return out.reshape(6 * N, len(strains))


def _stresses(net, alpha, q, strains, *, lever=1.0):
    """(k, 3, 3): the mean stress (1/V) sum_c f_c (x) l_c of each solved q[:, J] with its strain added."""
    i, j = net.contacts.i, net.contacts.j
    Q = q.reshape(net.n_spheres, 6, -1)
    sigma = np.zeros((len(strains), 3, 3))
    for start in range(0, len(net), CHUNK):
        c = slice(start, min(start + CHUNK, len(net)))
        n = net.normals[c][:, None, :]
        u_i, t_i = np.swapaxes(Q[i[c], :3], 1, 2), np.swapaxes(Q[i[c], 3:], 1, 2)  # (m, k, 3)
        u_j, t_j = np.swapaxes(Q[j[c], :3], 1, 2), np.swapaxes(Q[j[c], 3:], 1, 2)
        delta = u_j - u_i + lever * np.cross(n, t_i + t_j)
        delta += np.einsum("kpq,mq->mkp", strains, net.contacts.branch[c])
        f = _contact_forces(net, alpha, delta, c)
        sigma += np.einsum("mkp,mq->kpq", f, net.contacts.branch[c])
    return sigma / net.packing.volume


def bulk_tensor(network, alpha, *, rotation="free", tol=1e-10, maxiter=500, setup="spheres", budget=True,
                solver="multigrid", ranks=2, log_view=False, petsc_options=(), reorder=True):
    """The 6 x 6 Voigt stiffness of a periodic ``network`` (its rattlers removed) at alpha, as a ``BulkTensor``.

    ``rotation``: "free" or "prohibited"; ``tol``: CG's relative residual per
    load; ``setup``: the multigrid's aggregation ("spheres" or "pyamg",
    ``multigrid.SETUPS``); ``budget``: refuse a solve whose estimated memory
    exceeds what the machine has (``budget.check_fits``), before building it.
    ``solver``: "multigrid" (this process) or "petsc" (the same K and loads
    solved by PETSc's CG and GAMG on ``ranks`` MPI ranks,
    ``distributed.petsc_run``; ``log_view``: keep PETSc's performance summary;
    ``petsc_options``: PETSc's own command-line options, passed through).
    ``reorder``: number the spheres along a space-filling curve first
    (``ordering.spatial_order``: the sparse products read memory in order; the
    tensor is the same to round-off).

    >>> from derivations import contacts, lattice
    >>> t = bulk_tensor(contacts.network(lattice.unit_cell("fcc")), 0.0) .voigt * 2 ** 0.5  # Part I Eq. (1)
    >>> [round(float(t[0, 0]), 10), round(float(t[0, 1]), 10), round(float(t[3, 3]), 10)]
    [1.0, 0.5, 0.5]
    """
    if not isinstance(network, contacts.ContactNetwork):
        raise ValueError(f"expected a contacts.ContactNetwork (contacts.network(packing)), got {type(network).__name__}")
    if not network.packing.periodic:
        raise ValueError("bulk_tensor needs a periodic packing (the mean strain is imposed through the cell)")
    alpha = stiffness.check_alpha(alpha)
    rotation = boundary.check_rotation(rotation)
    check_tolerance(tol, maxiter)
    if setup not in SETUPS:
        raise ValueError(f"setup = {setup!r}: allowed are " + ", ".join(map(repr, SETUPS)))
    if solver not in BULK_SOLVERS:
        raise ValueError(f"solver = {solver!r}: allowed are " + ", ".join(map(repr, BULK_SOLVERS)))
    clock, seconds = time.perf_counter(), {}

    def lap(name):
        nonlocal clock
        now = time.perf_counter()
        seconds[name] = now - clock
        clock = now

    if not isinstance(reorder, bool):
        raise ValueError(f"reorder = {reorder!r}: True (number the spheres along a space-filling curve) or False")
    N = network.n_spheres
    anchor = 0  # sphere 0's translation is held, wherever the numbering puts it
    if reorder:
        order = spatial_order(network.packing)
        anchor = int(np.flatnonzero(order == 0)[0])
        network = renumbered(network, order)
    held = _held(N, rotation, alpha, anchor)
    free_dofs = int((~held).sum())
    options = list(petsc_options)
    plain = "-pc_gamg_agg_nsmooths" in options[:-1] and options[options.index("-pc_gamg_agg_nsmooths") + 1] == "0"
    guess = estimate(free_dofs, len(network), solver=solver,
                     **({"ranks": ranks, "smoothed": not plain} if solver == "petsc" else {}))
    if budget:
        check_fits(guess)
    K = _hold(stiffness.assemble_operator(network, alpha), held)
    strains = _voigt_strains()
    loads = strain_loads(network, alpha, strains)
    loads[held.ravel()] = 0.0
    lap("assembly")
    if solver == "petsc":
        system = [K, loads]  # handed over: K and the loads are freed once written, before the ranks start
        del K, loads
        return _petsc_tensor(network, alpha, rotation, system, held, free_dofs, strains, guess, seconds, lap,
                             tol=tol, maxiter=maxiter, ranks=ranks, log_view=log_view, options=petsc_options)
    graph = block_graph(K, 6)  # the spheres' contact graph, before K leaves its blocks
    K = sp.csr_matrix(K)
    K.eliminate_zeros()
    M = Hierarchy(K, rigid_modes(network.packing) * ~held.reshape(-1, 1), setup=setup, graph=graph)
    K_op = SparseOperator(K)
    del K, graph
    lap("setup")
    norms = np.linalg.norm(loads, axis=0)
    negligible = 1e-14 * np.sqrt(len(loads)) * max(float(norms.max()), 1e-300)
    loads[:, norms <= negligible] = 0.0  # a crystal's strain loads cancel to round-off: no load
    X, iterations = block_cg(K_op, loads, M, tol=tol, maxiter=maxiter)
    levels = M.sizes
    del M
    residual = np.linalg.norm(loads - K_op @ X, axis=0) / np.where(norms > negligible, norms, 1.0)
    lap("solve")
    return _tensor(network, alpha, rotation, X, strains, free_dofs, iterations, float(residual.max()), guess, levels,
                   seconds, lap)


def _tensor(network, alpha, rotation, X, strains, free_dofs, iterations, residual, guess, levels, seconds, lap,
            **more):
    """The ``BulkTensor`` of the solved fluctuations X: column J the symmetric mean stress of strain J."""
    sigma = _stresses(network, alpha, X, strains)
    asymmetry = float(max(np.abs(s - s.T).max() / max(np.abs(s).max(), 1e-300) for s in sigma))
    sigma = (sigma + np.swapaxes(sigma, 1, 2)) / 2
    C = np.array([[sigma[J][p, q] for J in range(6)] for p, q in voigt.VOIGT])
    lap("stress")
    return BulkTensor(C, alpha, rotation, network.n_spheres, len(network), free_dofs, iterations, residual, asymmetry,
                      guess, levels, seconds, **more)


def _petsc_tensor(network, alpha, rotation, system, held, free_dofs, strains, guess, seconds, lap, *, tol, maxiter,
                  ranks, log_view, options):
    """``bulk_tensor`` by PETSc: ``system`` = [K (held dofs as identity rows), loads] written, freed, then solved on
    ``ranks`` MPI ranks (their residuals in double are theirs: this process keeps no copy of K meanwhile)."""
    import tempfile

    from .distributed import check_converged, run_system, write_system

    with tempfile.TemporaryDirectory(prefix="petsc-") as folder:
        K = sp.csr_matrix(system.pop(0))
        K.eliminate_zeros()
        write_system(folder, K, system.pop(0), rigid_modes(network.packing) * ~held.reshape(-1, 1), tol=tol,
                     maxiter=maxiter)
        del K
        run = run_system(folder, ranks=ranks, options=options, log_view=log_view)
    check_converged(run)
    lap("solve")
    per_rank = [{"rows": rows, "setup": s[0], "setup_and_solves": s[1], "peak_bytes": b}
                for rows, s, b in zip(run.rows, run.seconds, run.peak_bytes)]
    return _tensor(network, alpha, rotation, run.X, strains, free_dofs, max(run.iterations),
                   max(run.residuals), guess, [], seconds, lap, solver="petsc", ranks=per_rank, log=run.log)
