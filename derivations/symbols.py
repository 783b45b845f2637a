r"""The paper's symbols, as sympy Symbols (one definition for every module and notebook).

>>> import sympy
>>> from derivations.symbols import K_n, K_t, alpha, alpha_star, NAMESPACE
>>> (K_t / K_n).subs(K_t, alpha * K_n)
alpha
>>> print(sympy.latex(alpha_star))
\alpha^{*}

Ledger strings parse to these symbols only with ``locals=NAMESPACE`` (a bare ``alpha`` has no assumptions):

>>> sympy.sympify("alpha", locals=NAMESPACE) is alpha, sympy.sympify("alpha") == alpha
(True, False)
"""
import sympy

__all__ = ["D", "Delta", "K_n", "K_t", "NAMESPACE", "R", "alpha", "alpha_star", "beta", "delta11", "delta_t", "mu", "nu",
           "nu_s", "theta", "theta2", "theta3", "xi"]

K_n, K_t = sympy.symbols("K_n K_t", positive=True)  # normal and tangential contact stiffness
R, D = sympy.symbols("R D", positive=True)  # sphere radius and diameter, D = 2R
alpha = sympy.Symbol("alpha", nonnegative=True)  # K_t / K_n


class _Starred(sympy.Symbol):
    """A symbol that typesets with a star: ``alpha_star`` prints as alpha* (plain text keeps its name)."""

    def _latex(self, printer):
        return printer._print(sympy.Symbol(self.name.removesuffix("_star"))) + "^{*}"


# xi * alpha, Section 3. Being a _Starred, it differs from a plain Symbol("alpha_star"): parse ledger
# strings with sympify(..., locals=NAMESPACE), as ledger.Claim.value does, so that names map to these symbols.
alpha_star = _Starred("alpha_star", nonnegative=True)
xi = sympy.Symbol("xi", nonnegative=True)  # internal parameter (the paper's zeta too)
nu, nu_s = sympy.symbols("nu nu_s", real=True)  # Poisson's ratio of the aggregate, of the grains
mu = sympy.Symbol("mu", real=True)  # Cambou et al.'s internal parameter, Eq. (17)
beta = sympy.Symbol("beta", positive=True)  # contacts per unit volume
delta11 = sympy.Symbol("delta11", positive=True)  # imposed compression of the cell (> 0), Section 2.1
theta2, theta3 = sympy.symbols("theta2 theta3", real=True)  # rotation increments, Appendix A
Delta, delta_t, theta = sympy.symbols("Delta delta_t theta", real=True)  # SC shear of Section 2.3 (Fig. 6)

#: Names a stated value in the ledger may use, for ``sympy.sympify(..., locals=NAMESPACE)``.
NAMESPACE = {
    s.name: s
    for s in (K_n, K_t, R, D, alpha, alpha_star, xi, nu, nu_s, mu, beta, delta11, theta2, theta3, Delta, delta_t, theta)
}
