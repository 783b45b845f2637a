"""The literature results of Section 5, re-derived: Hertz-Mindlin alpha, the uniform-strain average over an
isotropic contact distribution (Walton 1987; Cambou et al. 1995, Voigt), the static localization of
Cambou et al. (1995), Eqs. (17)-(19), and the two hypotheses of Chang et al. (1995) at alpha = 1.

Contacts of unit normal n carry the linear law of ``stiffness``; averages over
the contact orientations use the exact moments of ``tensors.sphere_average``
(an isotropic distribution) or, for an anisotropic packing, its fabric
F = <n n>.  A contact of the random packing has branch vector l = D n, and
there are beta contacts per unit volume, so sigma_ij = beta D <f_i n_j>
(Eq. 18, the orientation average normalised to 1).
"""
import fractions
import numbers

import numpy as np
import sympy

from . import tensors
from .stiffness import contact_matrix
from .symbols import D, K_n, K_t, alpha, beta, mu, nu_s
from .tensors import check_matrix, check_number

__all__ = ["NU_S_RANGE", "E_s", "a_c", "delta_n", "R_eff", "hertz_normal_stiffness", "mindlin_tangential_stiffness",
           "hertz_mindlin_alpha", "hertz_mindlin_alpha_range", "isotropic_kinematic_moduli",
           "isotropic_kinematic_poisson_ratio", "symmetric_stress", "cambou_force", "representation_force",
           "equilibrium_family", "rational_rotation", "cambou_force_is_isotropic_and_linear",
           "orientation_average_of_force_moment", "cambou_normalization", "contact_displacement",
           "cambou_complementary_energy", "cambou_poisson_ratio", "normal_deviatoric_fraction", "fabric_symbols",
           "kinematic_stiffness_isotropic_contacts", "static_compliance_isotropic_contacts",
           "chang_poisson_ratios_at_alpha_one"]

#: The grain Poisson's ratios of Hertz-Mindlin contact: a stable isotropic solid, -1 < nu_s <= 1/2, closed at -1
#: as the limit the paper's range 2/3 <= alpha <= 4/3 takes (alpha -> 4/3; K_n and K_t both grow without bound there).
NU_S_RANGE = (sympy.Integer(-1), sympy.Rational(1, 2))
_NU_S = nu_s


def _check_nu_s(value, name):
    if isinstance(value, sympy.Basic) and not value.is_number:
        raise ValueError(f"{name} = {value} must be a number: the range of alpha is evaluated at numbers "
                         "(hertz_mindlin_alpha() is the formula in nu_s)")
    return check_number(value, name, low=NU_S_RANGE[0], high=NU_S_RANGE[1],
                        fix="the grains must be a stable elastic solid; alpha = 2(1 - nu_s)/(2 - nu_s) goes on falling "
                            "past nu_s = 1/2, to 0 at nu_s = 1, and has a pole at nu_s = 2")


def _check_mu(value):
    return check_number(value, "mu", low=0, high=1, fix="Cambou's mu lies in 0 <= mu <= 1: the normal forces carry "
                                                        "from 2/5 (mu = 1) to all (mu = 0) of the deviatoric stress")


def _check_normal(n):
    n = check_matrix(n, "n", shape=(3, 1))
    if all(x.is_number for x in n):
        length = float(sum(x**2 for x in n))
        if not abs(length - 1) <= 1e-9:
            raise ValueError(f"n = {list(n)} must be a unit vector: |n|^2 = {length:.6g} (divide it by its length)")
    return n


def _check_stress(sigma):
    return check_matrix(sigma, "sigma", shape=(3, 3), symmetric=True)


def _check_fabric(F, *, invertible):
    F = check_matrix(F, "F", shape=(3, 3), symmetric=True)
    if sympy.simplify(F.trace() - 1) != 0:
        raise ValueError(f"F = <n n> must have trace 1 (its normals are unit vectors); its trace is {F.trace()}")
    if all(x.is_number for x in F):
        lowest = float(np.linalg.eigvalsh(np.array(F.evalf(), dtype=float))[0])
        if not (lowest > 0 if invertible else lowest >= -1e-12):
            need = ("positive definite (the static force sigma F^-1 n needs F^-1)" if invertible
                    else "positive semi-definite (a mean of n n)")
            raise ValueError(f"F must be {need}; its smallest eigenvalue is {lowest:.6g}")
    return F


# ----------------------------------------------------------------------------- Hertz-Mindlin (Part I Eq. 8)

#: Young's modulus of the grain material, the contact radius a and the overlap delta of the Hertz contact.
E_s, a_c, delta_n, R_eff = sympy.symbols("E_s a delta R_eff", positive=True)


def hertz_normal_stiffness():
    """K_n = dF/d delta of Hertz's F = (4/3) E* sqrt(R_eff) delta^(3/2), 1/E* = 2(1 - nu_s^2)/E_s, as 2 E* a.

    >>> hertz_normal_stiffness()  # 2 E* a
    -E_s*a/(nu_s**2 - 1)
    """
    E_star = E_s / (2 * (1 - nu_s**2))
    F = sympy.Rational(4, 3) * E_star * sympy.sqrt(R_eff) * delta_n ** sympy.Rational(3, 2)
    stiffness = sympy.diff(F, delta_n)
    return sympy.simplify(stiffness.subs(delta_n, a_c**2 / R_eff))  # a^2 = R_eff delta


def mindlin_tangential_stiffness():
    """K_t = 8 G* a of Mindlin's no-slip contact of two equal spheres, 1/G* = 2 (2 - nu_s)/G_s.

    >>> mindlin_tangential_stiffness()
    8*E_s*a/((4 - 2*nu_s)*(2*nu_s + 2))
    """
    G_s = E_s / (2 * (1 + nu_s))
    return 8 * G_s / (2 * (2 - nu_s)) * a_c


def hertz_mindlin_alpha(*, nu_s=None):
    """alpha = K_t/K_n of two equal spheres in Hertz-Mindlin contact: 2 (1 - nu_s)/(2 - nu_s) (Section 5).

    ``nu_s``: a grain Poisson's ratio in -1 <= nu_s <= 1/2 (``NU_S_RANGE``) to evaluate it at (exact for
    a rational); None gives the formula.

    >>> hertz_mindlin_alpha(), hertz_mindlin_alpha(nu_s=sympy.Rational(3, 10))
    (2*(nu_s - 1)/(nu_s - 2), 14/17)
    >>> hertz_mindlin_alpha(nu_s=0.7)
    Traceback (most recent call last):
    ...
    ValueError: nu_s = 0.7 is out of range: it must be a finite number with -1 <= nu_s <= 1/2 (the grains must be a stable elastic solid; alpha = 2(1 - nu_s)/(2 - nu_s) goes on falling past nu_s = 1/2, to 0 at nu_s = 1, and has a pole at nu_s = 2)
    """
    ratio = sympy.factor(sympy.simplify(mindlin_tangential_stiffness() / hertz_normal_stiffness()))
    if nu_s is None:
        return ratio
    return ratio.subs(_NU_S, _check_nu_s(nu_s, "nu_s"))


def hertz_mindlin_alpha_range(nu_low, nu_high):
    """(min alpha, max alpha) for grains with nu_low <= nu_s <= nu_high (alpha falls as nu_s rises, checked).

    >>> hertz_mindlin_alpha_range(sympy.Rational(1, 5), sympy.Rational(3, 10))
    (14/17, 8/9)

    Both ends are numbers in -1 <= nu_s <= 1/2 (``NU_S_RANGE``) with nu_low <= nu_high.
    """
    _check_nu_s(nu_low, "nu_low")
    _check_nu_s(nu_high, "nu_high")
    if not float(nu_low) <= float(nu_high):
        raise ValueError(f"nu_low = {nu_low} > nu_high = {nu_high}: give the lower grain Poisson's ratio first")
    ratio = hertz_mindlin_alpha()
    slope = sympy.factor(sympy.diff(ratio, nu_s))
    if not all(slope.subs(nu_s, x) < 0 for x in (nu_low, nu_high, (nu_low + nu_high) / 2)) or \
            sympy.solve(sympy.numer(slope), nu_s):
        raise AssertionError(f"d alpha/d nu_s = {slope} is not negative throughout")
    return ratio.subs(nu_s, nu_high), ratio.subs(nu_s, nu_low)


# ----------------------------------------------------------------------------- uniform strain, isotropic contacts


def isotropic_kinematic_moduli(*, K_n=K_n, K_t=K_t):
    """(kappa, G) of C_ijkl = beta D^2 <sym(D_ik n_j n_l)> over isotropic normals (Walton 1987; Cambou et al. 1995).

    >>> isotropic_kinematic_moduli()
    (D**2*K_n*beta/9, D**2*beta*(2*K_n + 3*K_t)/30)
    """
    check_number(K_n, "K_n", low=0, low_open=True, fix="the normal contact stiffness must be positive")
    check_number(K_t, "K_t", low=0, fix="the tangential contact stiffness must be >= 0")
    n = tensors.unit_vector_symbols()
    Dc = contact_matrix(sympy.Matrix(n), K_n, K_t)
    average = {}
    for i in range(3):
        for j in range(3):
            for k in range(3):
                for l in range(3):
                    average[i, j, k, l] = tensors.sphere_average(Dc[i, k] * n[j] * n[l], n)
    C = tensors.to_mandel(tensors.symmetrized(lambda i, j, k, l: beta * D**2 * average[i, j, k, l]))
    a, b = tensors.isotropic_part(C)
    return sympy.simplify(a / 3), sympy.simplify(b / 2)


def isotropic_kinematic_poisson_ratio():
    """nu(alpha) of the uniform-strain average over isotropic contacts.

    >>> isotropic_kinematic_poisson_ratio()
    -(alpha - 1)/(alpha + 4)
    """
    k, G = isotropic_kinematic_moduli()
    return sympy.factor(sympy.simplify(((3 * k - 2 * G) / (2 * (3 * k + G))).subs(K_t, alpha * K_n)))


# ----------------------------------------------------------------------------- Cambou et al. (1995), Eqs. (17)-(19)


def symmetric_stress(*, name="sigma"):
    """A generic symmetric stress of six independent symbols.

    >>> s = symmetric_stress(name="tau")
    >>> s[1, 2], s.is_symmetric()
    (tau_23, True)
    """
    if not (isinstance(name, str) and name.isidentifier()):
        raise ValueError(f"name = {name!r} must be a Python identifier, the stem of the six symbols name_11 ... name_33")
    s = {}
    for i in range(3):
        for j in range(i, 3):
            s[i, j] = s[j, i] = sympy.Symbol(f"{name}_{i + 1}{j + 1}", real=True)
    return sympy.Matrix(3, 3, lambda i, j: s[i, j])


def cambou_force(sigma, n, *, mu=mu):
    """Eq. (17) as printed: f = mu sigma n + (1 - mu)/2 [5 n.sigma.n - tr sigma] n.

    >>> cambou_force(sympy.diag(1, 2, 3), [0, 0, 1]).T
    Matrix([[0, 0, 9/2 - 3*mu/2]])

    sigma: a symmetric 3 x 3 stress; n: a unit normal (checked where numeric); mu: 0 <= mu <= 1 where numeric.
    """
    sigma, n, mu = _check_stress(sigma), _check_normal(n), _check_mu(mu)
    return mu * sigma * n + (1 - mu) / 2 * (5 * (n.T * sigma * n)[0] - sigma.trace()) * n


def representation_force(sigma, n, a, b, c):
    """The general vector linear in sigma and isotropic in n (|n| = 1): a sigma n + (b n.sigma.n + c tr sigma) n (Spencer 1987).

    >>> representation_force(sympy.diag(1, 2, 3), [0, 0, 1], 1, 2, 3).T  # 3 + (2*3 + 3*6)
    Matrix([[0, 0, 27]])
    """
    sigma, n = _check_stress(sigma), _check_normal(n)
    for value, name in ((a, "a"), (b, "b"), (c, "c")):
        check_number(value, name)
    return a * sigma * n + (b * (n.T * sigma * n)[0] + c * sigma.trace()) * n


def equilibrium_family():
    """(a, b, c) of the representation form with <f n> = sigma/3 for every sigma, as functions of a = mu (Eq. 17).

    >>> equilibrium_family()
    (mu, -5*(mu - 1)/2, (mu - 1)/2)
    """
    b, c = sympy.symbols("b c", real=True)
    sigma = symmetric_stress()
    n = tensors.unit_vector_symbols()
    f = representation_force(sigma, n, mu, b, c)
    moment = sympy.Matrix(3, 3, lambda i, j: tensors.sphere_average(f[i] * n[j], n))
    components = sorted(sigma.free_symbols, key=str)
    # each component of <f n> - sigma/3 is linear in the six stresses: every coefficient must vanish
    conditions = [c_ for e in (moment - sigma / 3) if e != 0 for c_ in sympy.Poly(e, *components).coeffs()]
    solution = sympy.solve(conditions, [b, c], dict=True)
    if len(solution) != 1:
        raise AssertionError(f"the equilibrium family is not unique: {solution}")
    return mu, sympy.factor(solution[0][b]), sympy.factor(solution[0][c])


def rational_rotation(*, p=1, q=2, r=3):
    """An exact rotation matrix, the Cayley transform (I - W)^-1 (I + W) of a rational skew matrix W.

    >>> Q = rational_rotation()
    >>> Q.T * Q == sympy.eye(3), Q.det()
    (True, 1)

    p, q, r: integers or fractions (a float would give an inexact rotation).
    """
    for value, name in ((p, "p"), (q, "q"), (r, "r")):
        exact = isinstance(value, (numbers.Integral, fractions.Fraction)) or isinstance(value, sympy.Rational)
        if isinstance(value, bool) or not exact:
            raise ValueError(f"{name} = {value!r} must be an integer or a fraction (sympy.Rational), "
                             "so that the rotation is exact")
    p, q, r = (sympy.Rational(v) if isinstance(v, fractions.Fraction) else v for v in (p, q, r))
    W = sympy.Matrix([[0, -r, q], [r, 0, -p], [-q, p, 0]]) / 7
    return (sympy.eye(3) - W).inv() * (sympy.eye(3) + W)


def cambou_force_is_isotropic_and_linear():
    """True if Eq. (17) satisfies f(Q sigma Q^T, Q n) = Q f(sigma, n) and is linear in sigma (checked exactly).

    >>> cambou_force_is_isotropic_and_linear()
    True
    """
    Q = rational_rotation()
    sigma, tau = symmetric_stress(name="sigma"), symmetric_stress(name="tau")
    n = tensors.unit_vector_symbols()
    on_unit = {n[2] ** 2: 1 - n[0] ** 2 - n[1] ** 2}
    rotated = cambou_force(Q * sigma * Q.T, Q * sympy.Matrix(n)) - Q * cambou_force(sigma, n)
    isotropic = all(sympy.expand(sympy.expand(e).subs(on_unit)) == 0 for e in rotated)
    lam = sympy.Symbol("lambda", real=True)
    linear = (cambou_force(lam * sigma + tau, n) - lam * cambou_force(sigma, n) - cambou_force(tau, n)).expand()
    return isotropic and linear == sympy.zeros(3, 1)


def orientation_average_of_force_moment(sigma, *, mu=mu):
    """<f_i n_j> over isotropic contact normals for the Eq. (17) forces (the integral of Eq. 18 per unit measure).

    >>> orientation_average_of_force_moment(sympy.diag(1, 0, 0))  # sigma/3, whatever mu
    Matrix([
    [1/3, 0, 0],
    [  0, 0, 0],
    [  0, 0, 0]])
    """
    sigma, mu = _check_stress(sigma), _check_mu(mu)
    n = tensors.unit_vector_symbols()
    f = cambou_force(sigma, n, mu=mu)
    return sympy.Matrix(3, 3, lambda i, j: sympy.factor(tensors.sphere_average(f[i] * n[j], n)))


def cambou_normalization(*, mu=mu):
    """The factor c with beta D <f n> = c sigma for the printed Eq. (17) forces, checked for a generic sigma.

    >>> cambou_normalization()
    D*beta/3
    """
    _check_mu(mu)
    sigma = symmetric_stress()
    moment = beta * D * orientation_average_of_force_moment(sigma, mu=mu)
    c = sympy.simplify(moment[0, 0] / sigma[0, 0]) if moment[0, 1] == 0 else sympy.simplify(moment[0, 1] / sigma[0, 1])
    if (moment - c * sigma).applyfunc(sympy.simplify) != sympy.zeros(3, 3):
        raise AssertionError(f"beta D <f n> is not proportional to sigma: {moment}")
    return c


def contact_displacement(f, n, *, K_n=K_n, K_t=K_t):
    """The relative displacement of a linear contact carrying f: normal part / K_n plus tangential part / K_t.

    >>> contact_displacement(sympy.Matrix([1, 2, 3]), [0, 0, 1]).T
    Matrix([[1/K_t, 2/K_t, 3/K_n]])

    K_n > 0 and K_t > 0 where numeric: the compliances 1/K_n, 1/K_t must exist.
    """
    f, n = check_matrix(f, "f", shape=(3, 1)), _check_normal(n)
    check_number(K_n, "K_n", low=0, low_open=True, fix="the compliance 1/K_n needs K_n > 0")
    check_number(K_t, "K_t", low=0, low_open=True, fix="the compliance 1/K_t needs K_t > 0")
    f_normal = (f.T * n)[0] * n
    return f_normal / K_n + (f - f_normal) / K_t


def cambou_complementary_energy(sigma, *, mu=mu):
    """W* = (beta/2) <f . delta> per unit volume with f = Eq. (17) scaled to satisfy Eq. (18).

    >>> sympy.factor(cambou_complementary_energy(sympy.diag(1, 0, 0)))
    3*(2*K_n*mu**2 + 3*K_t*mu**2 - 10*K_t*mu + 10*K_t)/(10*D**2*K_n*K_t*beta)
    """
    sigma, mu = _check_stress(sigma), _check_mu(mu)
    n = tensors.unit_vector_symbols()
    f = cambou_force(sigma, n, mu=mu) / cambou_normalization(mu=mu)
    delta = contact_displacement(f, n)
    return beta / 2 * tensors.sphere_average(sympy.expand((f.T * delta)[0] * K_n * K_t), n) / (K_n * K_t)


def cambou_poisson_ratio():
    """nu(alpha, mu) of the static localization: eps = dW*/d sigma under a uniaxial stress (Eq. 19).

    Skipped as a doctest (about three seconds of symbolic averaging; tests/test_literature.py checks it):

    >>> cambou_poisson_ratio()  # doctest: +SKIP
    (3*alpha*mu**2 - 10*alpha*mu + 5*alpha + 2*mu**2)/(2*(3*alpha*mu**2 - 10*alpha*mu + 10*alpha + 2*mu**2))
    """
    s1, s2, s3 = sympy.symbols("s1 s2 s3", real=True)
    W = cambou_complementary_energy(sympy.diag(s1, s2, s3))
    strain = [sympy.diff(W, s) for s in (s1, s2, s3)]
    uniaxial = {s1: 1, s2: 0, s3: 0}
    ratio = -strain[1].subs(uniaxial) / strain[0].subs(uniaxial)
    return sympy.factor(sympy.simplify(ratio.subs(K_t, alpha * K_n)))


def normal_deviatoric_fraction(*, mu=mu):
    """phi with beta D <(f.n) n n> = phi sigma for every deviatoric sigma (Eq. 17 scaled by Eq. 18).

    >>> normal_deviatoric_fraction()
    -(3*mu - 5)/5
    """
    _check_mu(mu)
    sigma = symmetric_stress()
    sigma = sigma.subs(sigma[2, 2], -sigma[0, 0] - sigma[1, 1])
    n = tensors.unit_vector_symbols()
    f = cambou_force(sigma, n, mu=mu) / cambou_normalization(mu=mu)
    nv = sympy.Matrix(n)
    normal_part = sympy.Matrix(3, 3, lambda i, j: beta * D * tensors.sphere_average((f.T * nv)[0] * n[i] * n[j], n))
    phi = sympy.simplify(normal_part[0, 1] / sigma[0, 1])
    if (normal_part - phi * sigma).applyfunc(sympy.simplify) != sympy.zeros(3, 3):
        raise AssertionError("the normal contact forces do not carry a fixed fraction of the deviatoric stress")
    return sympy.factor(phi)


# ----------------------------------------------------------------------------- Chang et al. (1995) at alpha = 1


def fabric_symbols():
    """A generic fabric F = <n n> of an anisotropic packing in its principal axes: diag(F1, F2, F3), F1 + F2 + F3 = 1.

    >>> fabric_symbols().trace()
    1
    """
    F1, F2 = sympy.symbols("F1 F2", positive=True)
    return sympy.diag(F1, F2, 1 - F1 - F2)


def kinematic_stiffness_isotropic_contacts(F, *, K=K_n):
    """C_ijkl = beta D^2 K sym(d_ik F_jl): the uniform-strain stiffness when K_t = K_n = K (D_c = K I).

    >>> C = kinematic_stiffness_isotropic_contacts(sympy.eye(3) / 3)  # an isotropic fabric
    >>> C == C[0, 0] * sympy.eye(6), C[0, 0]
    (True, D**2*K_n*beta/3)

    F: symmetric, trace 1 and, where numeric, positive semi-definite; K > 0 where numeric.
    """
    F = _check_fabric(F, invertible=False)
    check_number(K, "K", low=0, low_open=True, fix="the contact stiffness must be positive")
    T = tensors.symmetrized(lambda i, j, k, l: beta * D**2 * K * sympy.eye(3)[i, k] * F[j, l])
    return tensors.to_mandel(T)


def static_compliance_isotropic_contacts(F, *, K=K_n):
    """The static (best-fit force f = sigma F^-1 n/(beta D)) compliance when K_t = K_n = K, from W* = (beta/2)<f.f>/K.

    >>> static_compliance_isotropic_contacts(sympy.eye(3) / 3)
    [3/(D**2*K_n*beta), 0, 0]

    F: symmetric, trace 1 and, where numeric, positive definite (F^-1 is used); K > 0 where numeric.
    """
    F = _check_fabric(F, invertible=True)
    check_number(K, "K", low=0, low_open=True, fix="the contact stiffness must be positive")
    sigma = symmetric_stress()
    Finv = F.inv()
    # <n_a n_b> = F_ab for the contact normals of the packing.
    W = beta / (2 * K) / (beta * D) ** 2 * (Finv * sigma * sigma * Finv * F).trace()
    s1, s2, s3 = sigma[0, 0], sigma[1, 1], sigma[2, 2]
    uniaxial = {s: 0 for s in sigma.free_symbols} | {s1: 1}
    strain = [sympy.diff(W, s).subs(uniaxial) for s in (s1, s2, s3)]
    return [sympy.simplify(e) for e in strain]


def chang_poisson_ratios_at_alpha_one():
    """Lateral over axial response at K_t = K_n for a generic fabric: (kinematic nu_12, kinematic C_1122, static nu_12).

    >>> chang_poisson_ratios_at_alpha_one()
    (0, 0, 0)
    """
    F = fabric_symbols()
    C = kinematic_stiffness_isotropic_contacts(F)
    S = C.inv()
    kinematic_nu = sympy.simplify(-S[1, 0] / S[0, 0])
    strain = static_compliance_isotropic_contacts(F)
    static_nu = sympy.simplify(-strain[1] / strain[0])
    return kinematic_nu, sympy.simplify(C[0, 1]), static_nu
