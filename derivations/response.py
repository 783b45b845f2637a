"""What a solved cell answers: wall forces, Poisson's ratio, the internal parameter xi, energies, rotations."""
import sympy

from . import boundary
from .symbols import K_n, K_t


def wall_forces(solution):
    """(F11, F22, F33): the normal force the wall on each high face exerts on the spheres touching it."""
    masks = boundary.wall_masks(solution.net.atoms)  # a lattice's faces, or a random specimen's recorded walls
    return tuple(
        sympy.factor(sum(solution.reactions[6 * s + k] for s in range(solution.net.n_spheres) if masks[s, k, 1]))
        for k in range(3)
    )


def poisson_ratio(forces, axis=0):
    """nu = d sigma_lateral / (d sigma_lateral + d sigma_axial) under lateral confinement (Part I Eq. 44)."""
    axial = forces[axis]
    lateral = forces[(axis + 1) % 3]
    return sympy.factor(sympy.cancel(lateral / (axial + lateral)))


def xi(with_rotation, reference):
    """The internal parameter of Section 2: X(K_n, xi K_t) of the reference equals X with rotation, so xi = ratio of K_t terms.

    Both expressions must be linear in K_n and K_t with the same K_n term;
    otherwise no single xi describes the change, and a ValueError says so.
    """
    a, b = sympy.expand(with_rotation), sympy.expand(reference)
    for expr in (a, b):
        if sympy.expand(expr - K_n * expr.coeff(K_n) - K_t * expr.coeff(K_t)) != 0:
            raise ValueError(f"{expr} is not linear in K_n and K_t: no single xi describes it")
    if sympy.simplify(a.coeff(K_n) - b.coeff(K_n)) != 0:
        raise ValueError(f"the K_n terms differ ({a.coeff(K_n)} vs {b.coeff(K_n)}): the change is not K_t -> xi K_t")
    if b.coeff(K_t) == 0:
        raise ValueError(f"the reference {reference} has no K_t term: xi is undefined")
    return sympy.nsimplify(sympy.simplify(a.coeff(K_t) / b.coeff(K_t)))


def boundary_work(solution):
    """Work of the boundary on the cell, 1/2 sum_p q_p r_p (equals the stored energy at equilibrium)."""
    return sympy.factor(sympy.Rational(1, 2) * sum(solution.q[d] * r for d, r in solution.reactions.items()))


def rotating_spheres(solution):
    """Indices of the spheres whose rotation is not zero."""
    return [s for s in range(solution.net.n_spheres) if any(sympy.simplify(x) != 0 for x in solution.rotation(s))]


def tangential_displacements(solution):
    """The tangential relative displacement of every active contact (list of 3-vectors)."""
    return [solution.tangential_displacement(c) for c in range(len(solution.net.contacts))]
