"""A lone cell pre-compressed to an initial overlap, linearised about the pre-stressed state (Section 2.2).

Pre-compression to an initial overlap delta0 puts every sphere centre of the
cell at distance L = 2R - delta0 from its neighbours (the lattice scaled by
L / 2R) and gives every contact the normal force N0 = K_n delta0.  An
increment of the wall displacements then meets, besides the contact springs,
the geometric stiffness of that preload: the force N0 acts along a branch
that rotates, so a transverse relative displacement w of the two centres
turns it by w / L and changes the force by -(N0 / L) (I - n n^T) w
(e.g. Bathe, *Finite Element Procedures*, the truss geometric stiffness).
The frictionless walls keep their orientation, so their reactions stay
normal and add no geometric term.  The contact point sits at the middle of
the branch (lever arm L / 2 from each centre), which is the frame-indifferent
choice: a rigid rotation of two touching spheres strains no spring.
"""
import math
import numbers

import numpy as np

from . import boundary, contacts, lattice, response, solve, stiffness, validate

__all__ = ["LEVERS", "check_overlap", "poisson_ratio", "prestressed_assembly", "prestressed_stiffness",
           "tangent_eigenvalues", "uniaxial_response"]

#: Lever arm of the contact point: the middle of the branch, L/2 (frame-indifferent), or the radius R
#: (as in LAMMPS's gran/hooke/history, whose tangential velocity and torque use the radius).
LEVERS = ("midpoint", "radius")


def check_overlap(overlap, *, R=1.0):
    """Return the initial overlap delta0 if 0 <= delta0 < 2R (a finite number), else raise ValueError.

    >>> check_overlap(0.02)
    0.02
    """
    R = lattice.check_radius(R)
    if isinstance(overlap, bool) or not isinstance(overlap, numbers.Real) or not math.isfinite(overlap) \
            or not 0 <= overlap < 2 * R:
        raise ValueError(f"initial overlap delta0 = {overlap!r} must be a finite number with 0 <= delta0 < 2R = {2 * R}")
    return float(overlap)


def prestressed_assembly(crystal, overlap, *, lever="midpoint"):
    """The tangent stiffness of the cell with centre distances L = 2R - delta0 (Section 2.2), as a ``stiffness.Assembly``.

    The contact blocks of ``stiffness.assemble`` with the lever arm L/2 (or R),
    plus, per unit K_n, the geometric stiffness of the preload N0 = K_n delta0
    (``stiffness.geometric_blocks``), so that K = K_n A + K_t B as for any assembly.

    >>> from derivations import lattice
    >>> asm = prestressed_assembly(lattice.cell("bcc"), 0.0)
    >>> float(abs(asm.A - prestressed_assembly(lattice.cell("bcc"), 0.0, lever="radius").A).max())
    0.0
    """
    R = float(lattice.check_crystal(crystal, "the pre-compressed cell").radii[0])
    overlap = check_overlap(overlap, R=R)
    if lever not in LEVERS:
        raise ValueError(f"lever = {lever!r}: allowed are {', '.join(map(repr, LEVERS))}")
    net = contacts.network(crystal)
    L = 2 * R - overlap
    arm = (L / 2) / R if lever == "midpoint" else 1.0
    return stiffness.assemble(net, lever=arm, geometric=overlap / L)


def prestressed_stiffness(crystal, overlap, *, K_n=1.0, K_t=1.0, lever="midpoint"):
    """(K, positions): the dense tangent stiffness (6N x 6N, dofs u and R theta) at K_n, K_t, and the shortened centres.

    >>> from derivations import lattice
    >>> K, x = prestressed_stiffness(lattice.cell("bcc"), 0.02)
    >>> K.shape, bool(np.allclose(K, K.T)), round(float(x[:, 0].max()), 6)  # the cell edge a (L / 2R)
    ((54, 54), True, 2.286307)
    """
    K_n = validate.real(K_n, "K_n", low=0, low_open=True)
    K_t = validate.real(K_t, "K_t", low=0)
    asm = prestressed_assembly(crystal, overlap, lever=lever)
    R = float(crystal.radii[0])
    K = (K_n * asm.A + K_t * asm.B).toarray()
    return K, crystal.positions * ((2 * R - overlap) / (2 * R))


def uniaxial_response(kind, overlap, alpha, *, rotation="free", R=1.0, axis=0, lever="midpoint", n=1):
    """Wall-force increments and preload of the pre-compressed cell (or n x n x n array) under uniaxial strain.

    Returns a dict with dF (the increments of the wall forces on the three high
    faces per unit wall displacement, compressive negative), F0 (the preload
    wall forces) and the cell edge a0 = (L/2R) a of the pre-compressed cell.
    Solved by the sparse solver (``solve.Problem``), which reports the
    zero-energy modes and refuses a load that excites one.

    >>> out = uniaxial_response("bcc", 0.0, 0.5, rotation="prohibited")
    >>> [round(float(f), 6) for f in out["dF"]], out["F0"].tolist()  # no preload: Eq. (6)'s cell
    ([-1.333333, -0.333333, -0.333333], [0.0, 0.0, 0.0])
    """
    alpha = stiffness.check_alpha(alpha)
    axis = boundary.check_axis(axis)
    crystal = lattice.array(kind, n, R=R)
    overlap = check_overlap(overlap, R=R)
    asm = prestressed_assembly(crystal, overlap, lever=lever)
    displacement = [0.0, 0.0, 0.0]
    displacement[axis] = -1.0
    bc = boundary.walls(crystal, displacement, rotation=rotation)
    problem = solve.Problem(asm, bc)
    try:
        dF = np.array(response.wall_forces(problem.solve(alpha)))
    finally:
        problem.free_memory()
    # preload: every contact pushes with N0 = K_n delta0, -N0 n on sphere i and +N0 n on sphere j;
    # the walls' reactions balance those forces
    f0 = overlap * asm.normals
    push = np.zeros((len(crystal), 3))
    np.add.at(push, asm.contacts.i, -f0)
    np.add.at(push, asm.contacts.j, f0)
    reactions0 = np.zeros(6 * len(crystal))
    reactions0.reshape(-1, 6)[:, :3] = -push
    F0 = np.array(response.wall_sum(reactions0, bc))
    a0 = n * lattice.lattice_constant(kind, R=R) * (2 * R - overlap) / (2 * R)
    return {"dF": dF, "F0": F0, "a0": a0}


def tangent_eigenvalues(kind, overlap, alpha, *, rotation="free", R=1.0, n=1):
    """Eigenvalues of the tangent stiffness on the free dofs of the walled cell: a negative one would be a buckling mode.

    >>> eig = tangent_eigenvalues("bcc", 0.02, 0.5)
    >>> bool(eig.min() > -1e-12), int((abs(eig) < 1e-12).sum())  # no buckling; the 11 mechanisms of Chapter 3
    (True, 11)
    """
    crystal = lattice.array(kind, n, R=R)
    K, _ = prestressed_stiffness(crystal, check_overlap(overlap, R=R), K_n=1.0, K_t=stiffness.check_alpha(alpha))
    free = boundary.walls(crystal, [0, 0, 0], rotation=rotation).free
    return np.linalg.eigvalsh(K[np.ix_(free, free)])


def poisson_ratio(kind, overlap, alpha, *, rotation="free", R=1.0, stress="force", lever="midpoint", n=1):
    """nu = d sigma_22 / (d sigma_11 + d sigma_22) of the pre-compressed cell or array (Part I Eq. 44).

    ``stress`` = "force": increments of the wall forces (the face areas taken as
    fixed); "cauchy": increments of wall force over the current face area, so
    the lateral stress increment includes the preload acting on a face that
    shrinks with the axial strain.

    >>> round(float(poisson_ratio("bcc", 0.02, 0.5)), 4)  # Section 2.2: 0.508 at an overlap of 0.01 D (D = 2)
    0.5076
    """
    if stress not in ("force", "cauchy"):
        raise ValueError(f"stress = {stress!r}: allowed are 'force' and 'cauchy'")
    out = uniaxial_response(kind, overlap, alpha, rotation=rotation, R=R, lever=lever, n=n)
    dF, F0, a0 = out["dF"], out["F0"], out["a0"]
    if stress == "force":
        d11, d22 = dF[0] / a0**2, dF[1] / a0**2
    else:
        # sigma_11 = F1 / a0^2 (area unchanged); sigma_22 = F2 / (a0 (a0 - d)), differentiated in the compression d at d = 0
        d11 = dF[0] / a0**2
        d22 = dF[1] / a0**2 + F0[1] / a0**3
    return d22 / (d11 + d22)
