r"""Reference elastic constants of jammed soft-sphere packings from jax-md (for the ``--prestress`` option).

Runs ONLY in a venv of its own that has jax and jax-md (it does not import the project's package)::

    python3.11 -m venv /work/jaxmd-venv && /work/jaxmd-venv/bin/pip install jax-md numpy scipy
    /work/jaxmd-venv/bin/python benchmarks/jaxmd_reference.py --out derivations/data/reference/jaxmd

Options: ``--out DIR`` (default ``derivations/data/reference/jaxmd``), ``--only NAME`` (one packing; the index
row is merged into an existing ``index.json``), ``--replace`` (allow overwriting files that git tracks),
``--table FILE`` (default ``benchmarks/jaxmd_reference.txt`` when ``--out`` is the default, else
``DIR/jaxmd_reference.txt``; its JSON record, ``benchmarks/record.py``: commit, machine, versions, every
figure, beside it with ``.json``, under the same rule), ``--list``.

Model and units
---------------
Spheres of diameters sigma_i in a periodic cube of edge L (``jax_md.space.periodic(L)``), all-pairs energy
``jax_md.energy.soft_sphere_pair(displacement, sigma=diameters, epsilon=1, alpha=alpha)``::

    U = sum_{i<j} (eps/alpha) (1 - r_ij/sigma_ij)^alpha   for r_ij < sigma_ij,   sigma_ij = (sigma_i + sigma_j)/2

(jax-md's default combinator for per-particle parameters is the mean), i.e. sigma_ij = r_i + r_j with radii
r_i = sigma_i/2.  Units: eps = 1 and the SMALL sphere diameter = 1 (monodisperse: every diameter is 1;
bidisperse: 50:50 diameters 1 and 1.4).  Pressure and moduli are in eps/sigma_small^3.
Note: jax-md's ``maybe_downcast`` turns Python floats and NumPy arrays passed as ``sigma``/``epsilon``/``alpha``
into float32 even with x64 enabled (measured: a 1e-9 change of sigma was lost); this script passes jnp float64
arrays.

Protocol (seeded, deterministic on one machine)
-----------------------------------------------
Uniform random positions (numpy ``default_rng(seed)``) at packing fraction ``phi_start``; jax-md FIRE
(``minimize.fire_descent``, run in ``lax.while_loop`` chunks until max |F_i,a| < ``FIRE_FTOL``); then the
packing fraction is changed by rescaling the box and the positions affinely and re-minimising, using a secant
step on y = p^(1/(alpha-1)) (about linear in phi near jamming) kept inside a bracket, until
|p/p_target - 1| < ``P_RTOL``.  The final state is polished with Newton steps (exact Hessian, pseudo-inverse
on its numerical range) until max |F| stops decreasing (about 1e-15 here).  Nothing is removed: spheres with
fewer than 4 contacts (``rattler_like``) stay in all the calculations.

What jax-md computes (jax_md/elasticity.py, version 0.2.29)
-----------------------------------------------------------
``athermal_moduli(energy_fn, check_convergence=True, cg_tol=1e-12)(R, L)`` deforms the displacements of the
(unchanged) positions by ``perturbation = I + gamma * strain_tensor`` (``energy_fn_general``; space.periodic
applies ``dR = raw_transform(perturbation, dR)``, i.e. dR -> (I + gamma e) dR) for 21 symmetric strain tensors
e, forms ``d2U_dgamma2 - d2U_dRdgamma . (H + tether*I)^-1 . d2U_dRdgamma`` (CG, tether 1e-10), divides by
``vol_0 = quantity.volume(dim, box)`` (the undeformed volume) and recombines the 21 responses into C_ijkl with
the minor and major symmetries.  So C_ijkl = (1/V0) d^2 U_relaxed / d eps_ij d eps_kl with the deformation
gradient F = I + eps (eps symmetric, LINEAR strain), second derivative at eps = 0, relaxed (non-affine)
positions.  This contains the pre-stress (geometric) terms.  In terms of the Lagrangian (Green) strain
coefficients C^E and the Cauchy stress sigma0 (tension positive):

    C_ijkl = C^E_ijkl + (1/4)(d_ik s_jl + d_jk s_il + d_il s_jk + d_jl s_ik),   s = sigma0

and the slope of the Cauchy stress of the re-minimised deformed box (box and positions deformed by F = I+eps,
stress divided by the DEFORMED volume) is

    d sigma_ij / d eps_kl = C_ijkl + (1/2)(s_ik d_jl + d_ik s_jl) [sym. in kl] - d_kl s_ij .

For isotropic sigma0 = -p I: B11 = C11, B12 = C12 + p, B44 = C44 - p/2 (Voigt), so the bulk modulus of the
slope is kappa + 2p/3 and its shear modulus G - p/2.  The finite-strain check (``finite_strain_check``)
measures this slope and reports both differences.

Voigt matrix: order xx, yy, zz, yz, xz, xy with engineering shear strains, C_voigt[I, J] = C_ijkl with
I = (ij), J = (kl) (no factors: with engineering shears the quadratic form e^T C_voigt e = eps:C:eps).
kappa = (C11+C22+C33 + 2(C12+C13+C23))/9, G = ((C11+C22+C33) - (C12+C13+C23) + 3(C44+C55+C66))/15.

Stress: ``quantity.stress(energy_fn, R, L)`` returns -(1/V0) dU/d eps (``1 / vol_0 * (VxV - dUdV(zero))`` with
VxV = 0): COMPRESSION POSITIVE (a jammed packing has positive diagonal); stored as ``stress``.
``quantity.pressure`` = -(1/(3 V0)) dU/d(isotropic eps): positive.

The independent NumPy implementation (same formulas for both C's)
-----------------------------------------------------------------
Contacts c = pairs with r < sigma_ij; branch vector r_c = x_j - x_i (minimum image), d = |r_c|, n = r_c/d,
t = U'(d) = -(eps/sigma_ij)(1-d/sigma_ij)^(alpha-1) (< 0), k = U''(d) = (alpha-1)(eps/sigma_ij^2)(1-d/sigma_ij)^(alpha-2).
Energy U(F, u) = sum_c U_c(|F r_c + u_j - u_i|); for a symmetric strain e (the Voigt unit strains, 1/2 off the
diagonal):

    Born   A_IJ = sum_c k d^2 (n.e_I.n)(n.e_J.n) + t d [ (e_I n).(e_J n) - (n.e_I.n)(n.e_J.n) ]
    field  Xi_j[:, I] = k d n (n.e_I.n) + t (e_I n - n (n.e_I.n)),   Xi_i = -Xi_j
    Hessian block K_c = k n n^T + (t/d)(I - n n^T)  (H_ii += K, H_jj += K, H_ij = H_ji = -K)
    C_voigt = (1/V) (A - Xi^T H^+ Xi)

H^+ is the pseudo-inverse on the eigenvectors of the dense 3N x 3N H with |lambda| > 1e-10 lambda_max (the
dropped numerical kernel is the 3 rigid translations plus the free directions of spheres with too few contacts;
counted in ``kernel_modes``), i.e. the solve on the free dofs with the rigid translations removed.
``C_voigt_numpy_full`` (t kept) must agree with jax-md's C; ``max_abs_diff_numpy_vs_jaxmd`` records it.
``C_voigt_no_prestress`` is the same with t = 0 everywhere: every contact a linear spring of stiffness
k_c = U''(r_c) along the branch, no geometric term, non-affine relaxation in that spring network (the quantity
the project's command gives today).  Stress (tension positive) sigma = (1/V) sum_c t d n n^T.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import scipy.linalg

import jax

jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
from jax import lax  # noqa: E402
from jax_md import elasticity, energy, minimize, quantity, space  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "benchmarks"))
import record  # noqa: E402 (standard library only)

DEFAULT_OUT = REPO / "derivations" / "data" / "reference" / "jaxmd"
DEFAULT_TABLE = REPO / "benchmarks" / "jaxmd_reference.txt"

FIRE_FTOL = 1e-11          # FIRE stops at max |F| below this (then Newton polish)
FIRE_FTOL_SEARCH = 1e-9    # during the pressure search
FIRE_CHUNK = 20000
FIRE_MAX = 2_000_000
P_RTOL = 0.02
CG_TOL = 1e-12
KERNEL_RTOL = 1e-10
CHECK_NAME = "bi_N128_a2_p1e-3"
CHECK_STRAIN = 1e-6
CHECK_COMPONENTS = (0, 2, 3, 5)   # Voigt xx, zz, yz, xy

# name, N, dispersity, alpha, target pressure, seed, phi_start
SPECS = [
    ("mono_N128_a2_p1e-2", 128, "mono", 2.0, 1e-2, 11, 0.70),
    ("mono_N128_a2_p1e-3", 128, "mono", 2.0, 1e-3, 12, 0.70),
    ("mono_N128_a2_p1e-4", 128, "mono", 2.0, 1e-4, 13, 0.70),
    ("bi_N128_a2_p1e-3", 128, "bi", 2.0, 1e-3, 21, 0.70),
    ("bi_N256_a2_p1e-2", 256, "bi", 2.0, 1e-2, 31, 0.70),
    ("bi_N256_a2_p1e-3", 256, "bi", 2.0, 1e-3, 32, 0.70),
    ("bi_N256_a2_p1e-4", 256, "bi", 2.0, 1e-4, 33, 0.70),
    ("mono_N256_a2_p1e-3", 256, "mono", 2.0, 1e-3, 34, 0.70),
    ("bi_N256_a2.5_p1e-3", 256, "bi", 2.5, 1e-3, 41, 0.70),
    ("bi_N512_a2_p1e-3", 512, "bi", 2.0, 1e-3, 51, 0.70),
]

VOIGT = [(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)]


def log(*a):
    print(time.strftime("%H:%M:%S"), *a, flush=True)


def unit_strains():
    """The 6 symmetric strain tensors of unit Voigt strain (engineering shear: 1/2 off the diagonal)."""
    E = np.zeros((6, 3, 3))
    for I, (a, b) in enumerate(VOIGT):
        if a == b:
            E[I, a, a] = 1.0
        else:
            E[I, a, b] = E[I, b, a] = 0.5
    return E


def to_voigt(C):
    return np.array([[C[a, b, c, d] for (c, d) in VOIGT] for (a, b) in VOIGT])


def iso_moduli(Cv):
    kappa = (Cv[0, 0] + Cv[1, 1] + Cv[2, 2] + 2 * (Cv[0, 1] + Cv[0, 2] + Cv[1, 2])) / 9
    G = ((Cv[0, 0] + Cv[1, 1] + Cv[2, 2]) - (Cv[0, 1] + Cv[0, 2] + Cv[1, 2])
         + 3 * (Cv[3, 3] + Cv[4, 4] + Cv[5, 5])) / 15
    return float(kappa), float(G)


# ----------------------------------------------------------------------------------------------------------
# jax-md pieces


def jax_energy(L, diam, alpha):
    disp, shift = space.periodic(L)
    efn = energy.soft_sphere_pair(disp, sigma=jnp.asarray(diam, jnp.float64),
                                  epsilon=jnp.asarray(1.0, jnp.float64), alpha=jnp.asarray(alpha, jnp.float64))
    return efn, shift


def make_fire(diam, alpha):
    """A jitted FIRE run: (R, L, F, ftol, maxsteps) -> (R, max|F|, steps), F the displacement perturbation."""

    def run(R, L, Fpert, ftol, maxsteps):
        efn, shift = jax_energy(L, diam, alpha)
        init, apply = minimize.fire_descent(efn, shift, dt_start=0.05, dt_max=0.2)
        st = init(R, perturbation=Fpert)

        def cond(c):
            s, i = c
            return (jnp.max(jnp.abs(s.force)) > ftol) & (i < maxsteps)

        def body(c):
            s, i = c
            return apply(s, perturbation=Fpert), i + 1

        st, n = lax.while_loop(cond, body, (st, 0))
        return st.position, jnp.max(jnp.abs(st.force)), n

    return jax.jit(run)


# ----------------------------------------------------------------------------------------------------------
# NumPy contact mechanics


class Packing:
    def __init__(self, diam, alpha):
        self.diam = np.asarray(diam, float)
        self.alpha = float(alpha)
        N = len(diam)
        self.I, self.J = np.triu_indices(N, 1)
        self.sig_all = 0.5 * (self.diam[self.I] + self.diam[self.J])

    def contacts(self, R, L, F=None):
        dx = R[self.J] - R[self.I]
        dx -= L * np.round(dx / L)
        r = dx if F is None else dx @ F.T
        d = np.sqrt((r * r).sum(1))
        m = d < self.sig_all
        i, j, r, d, sig = self.I[m], self.J[m], r[m], d[m], self.sig_all[m]
        x = 1.0 - d / sig
        a = self.alpha
        t = -x ** (a - 1) / sig
        k = (a - 1) * x ** (a - 2) / sig ** 2
        return dict(i=i, j=j, r=r, d=d, n=r / d[:, None], t=t, k=k, U=float((x ** a / a).sum()))

    def gradient(self, R, L, F=None):
        c = self.contacts(R, L, F)
        f = c["t"][:, None] * c["n"]           # dU/dx_j (physical)
        if F is not None:
            f = f @ F                          # reference coordinates: F^T f
        g = np.zeros_like(R)
        np.add.at(g, c["j"], f)
        np.add.at(g, c["i"], -f)
        return g, c

    def hessian(self, c, N, F=None, prestress=True):
        n, d = c["n"], c["d"]
        nn = n[:, :, None] * n[:, None, :]
        K = c["k"][:, None, None] * nn
        if prestress:
            K = K + (c["t"] / d)[:, None, None] * (np.eye(3)[None] - nn)
        if F is not None:
            K = np.einsum("ai,cab,bj->cij", F, K, F)
        H = np.zeros((N, 3, N, 3))
        Hd = np.zeros((N, 3, 3))
        np.add.at(Hd, c["i"], K)
        np.add.at(Hd, c["j"], K)
        H[c["i"], :, c["j"], :] = -K
        H[c["j"], :, c["i"], :] = -K
        ar = np.arange(N)
        H[ar, :, ar, :] += Hd
        return H.reshape(3 * N, 3 * N)

    def moduli(self, c, N, V, prestress=True):
        """C_voigt = (A - Xi^T H^+ Xi)/V (docstring); returns C, kernel size, extreme kept eigenvalues."""
        E = unit_strains()
        n, d, k = c["n"], c["d"], c["k"]
        t = c["t"] if prestress else np.zeros_like(c["t"])
        En = np.einsum("Iab,cb->cIa", E, n)            # (e_I n) per contact
        nEn = np.einsum("ca,cIa->cI", n, En)           # n.e_I.n
        A = np.einsum("c,cI,cJ->IJ", k * d * d, nEn, nEn) \
            + np.einsum("c,cIa,cJa->IJ", t * d, En, En) - np.einsum("c,cI,cJ->IJ", t * d, nEn, nEn)
        xi = (k * d)[:, None, None] * n[:, None, :] * nEn[:, :, None] \
            + t[:, None, None] * (En - n[:, None, :] * nEn[:, :, None])      # (c, I, a)
        Xi = np.zeros((N, 6, 3))
        np.add.at(Xi, c["j"], xi)
        np.add.at(Xi, c["i"], -xi)
        Xi = Xi.transpose(0, 2, 1).reshape(3 * N, 6)
        H = self.hessian(c, N, prestress=prestress)
        w, v = scipy.linalg.eigh(H)
        keep = np.abs(w) > KERNEL_RTOL * np.abs(w).max()
        P = v[:, keep].T @ Xi
        C = (A - P.T @ (P / w[keep, None])) / V
        return 0.5 * (C + C.T), dict(kernel_modes=int((~keep).sum()), lowest_kept=float(w[keep].min()),
                                     lowest_kept_abs=float(np.abs(w[keep]).min()),
                                     largest_dropped=float(np.abs(w[~keep]).max()) if (~keep).any() else 0.0)

    def stress_tension(self, c, V):
        return np.einsum("c,ca,cb->ab", c["t"] * c["d"], c["n"], c["n"]) / V

    def newton(self, R, L, F=None, maxit=25):
        """Newton polish of a minimum (exact Hessian, pseudo-inverse on its range); stops when max|F| stalls."""
        N = len(R)
        g, c = self.gradient(R, L, F)
        fmax = np.abs(g).max()
        for it in range(maxit):
            H = self.hessian(c, N, F)
            w, v = scipy.linalg.eigh(H)
            keep = np.abs(w) > KERNEL_RTOL * np.abs(w).max()
            if (w < -KERNEL_RTOL * np.abs(w).max()).any():
                log(f"    newton: negative Hessian eigenvalue {w.min():.3e}; stop")
                break
            step = -(v[:, keep] @ ((v[:, keep].T @ g.ravel()) / w[keep])).reshape(N, 3)
            R2 = np.mod(R + step, L)
            g2, c2 = self.gradient(R2, L, F)
            f2 = np.abs(g2).max()
            if not f2 < fmax:
                break
            R, g, c, fmax = R2, g2, c2, f2
        return R, fmax


# ----------------------------------------------------------------------------------------------------------


def diameters(N, dispersity):
    if dispersity == "mono":
        return np.ones(N)
    d = np.ones(N)
    d[N // 2:] = 1.4
    return d


def box_edge(diam, phi):
    return float((np.pi / 6 * (diam ** 3).sum() / phi) ** (1 / 3))


def phi_of(diam, L):
    return float(np.pi / 6 * (diam ** 3).sum() / L ** 3)


def relax(fire, pk, R, L, ftol, newton):
    total = 0
    I3 = jnp.eye(3)
    t0 = time.perf_counter()
    while True:
        Rj, fmax, n = fire(jnp.asarray(R), L, I3, ftol, FIRE_CHUNK)
        R = np.asarray(Rj)
        total += int(n)
        fmax = float(fmax)
        if fmax <= ftol or total >= FIRE_MAX:
            break
    if newton:
        R, fmax = pk.newton(R, L)
    return R, fmax, total, time.perf_counter() - t0


def build(spec):
    name, N, disp, alpha, p_target, seed, phi0 = spec
    diam = diameters(N, disp)
    pk = Packing(diam, alpha)
    fire = make_fire(jnp.asarray(diam), alpha)
    rng = np.random.default_rng(seed)
    L = box_edge(diam, phi0)
    R = rng.uniform(0.0, L, size=(N, 3))
    beta = alpha - 1.0
    hist = []          # (phi, p)
    lo, hi = None, None  # phi bracket: p(lo) < target < p(hi)
    phi = phi0
    steps = 0
    for it in range(40):
        L_new = box_edge(diam, phi)
        R = R * (L_new / L)
        L = L_new
        R, fmax, n, dt = relax(fire, pk, R, L, FIRE_FTOL_SEARCH, newton=False)
        steps += n
        c = pk.contacts(R, L)
        p = -np.trace(pk.stress_tension(c, L ** 3)) / 3
        log(f"  {name}: iter {it} phi {phi:.6f} p {p:.4e} fire steps {n} max|F| {fmax:.1e} ({dt:.1f} s)")
        hist.append((phi, p))
        if abs(p / p_target - 1) < P_RTOL:
            break
        jammed = p > 1e-3 * p_target
        if p > p_target:
            hi = phi if hi is None else min(hi, phi)
        else:
            lo = phi if lo is None else max(lo, phi)
        js = [(f, q) for f, q in hist if q > 1e-3 * p_target]
        if len(js) >= 2 and jammed:
            (f1, q1), (f2, q2) = js[-2], js[-1]
            y1, y2, yt = q1 ** (1 / beta), q2 ** (1 / beta), p_target ** (1 / beta)
            new = f2 + (yt - y2) * (f2 - f1) / (y2 - y1) if y2 != y1 else None
        elif jammed:
            new = phi - 0.6 * (phi - 0.62) * (1 - (p_target / p) ** (1 / beta))
        else:
            new = None
        if new is None or (lo is not None and new <= lo) or (hi is not None and new >= hi):
            if lo is not None and hi is not None:
                new = 0.5 * (lo + hi)
            elif hi is not None:
                new = phi - 0.01
            else:
                new = phi + 0.01
        phi = new
    else:
        raise RuntimeError(f"{name}: pressure search did not converge")
    R, fmax, n, dt = relax(fire, pk, R, L, FIRE_FTOL, newton=True)
    steps += n
    log(f"  {name}: final polish max|F| {fmax:.2e} ({dt:.1f} s); fire steps in all {steps}")
    return dict(R=R, L=L, diam=diam, pk=pk, fire=fire, fire_steps=steps, search_iters=len(hist))


def measure(name, spec, st):
    _, N, disp, alpha, p_target, seed, _ = spec
    R, L, diam, pk = st["R"], st["L"], st["diam"], st["pk"]
    V = L ** 3
    efn, _ = jax_energy(L, diam, alpha)
    Rj = jnp.asarray(R)
    E = float(efn(Rj))
    fmax_jax = float(jnp.max(jnp.abs(quantity.force(efn)(Rj))))
    stress = np.asarray(quantity.stress(efn, Rj, L))
    pressure = float(quantity.pressure(efn, Rj, L))
    emt = jax.jit(elasticity.athermal_moduli(efn, check_convergence=True, cg_tol=CG_TOL))
    t0 = time.perf_counter()
    C, conv = emt(Rj, L)
    C = np.asarray(jax.block_until_ready(C))
    t_first = time.perf_counter() - t0
    t0 = time.perf_counter()
    C2, _ = emt(Rj, L)
    jax.block_until_ready(C2)
    t_second = time.perf_counter() - t0
    conv = bool(conv)
    Cv = to_voigt(C)
    log(f"  {name}: athermal_moduli {t_first:.1f} s (first call, with compilation), {t_second:.1f} s (second); "
        f"converged {conv}")
    c = pk.contacts(R, L)
    Cnp, info_full = pk.moduli(c, N, V, prestress=True)
    Cnp0, info_sp = pk.moduli(c, N, V, prestress=False)
    ncont = np.bincount(np.concatenate([c["i"], c["j"]]), minlength=N)
    kappa, G = iso_moduli(Cv)
    kappa0, G0 = iso_moduli(Cnp0)
    stress_np = -pk.stress_tension(c, V)
    Bv = Cv + slope_correction(-stress)        # stress-strain slope (Cauchy stress of the deformed box)
    kappaB, GB = iso_moduli(Bv)
    overlap = 1 - c["d"] / (0.5 * (diam[c["i"]] + diam[c["j"]]))
    row = dict(
        name=name, N=N, dispersity=disp, exponent=alpha, seed=seed, pressure_target=p_target,
        pressure=pressure, phi=phi_of(diam, L), L=L, energy=E, energy_per_sphere=E / N,
        contacts=int(len(c["d"])), z=2 * len(c["d"]) / N,
        rattler_like=int((ncont < 4).sum()), no_contact=int((ncont == 0).sum()),
        z_without_rattler_like=float(ncont[ncont >= 4].sum() / max(1, (ncont >= 4).sum())),
        max_force=fmax_jax, max_overlap=float(overlap.max()), min_overlap=float(overlap.min()),
        contacts_overlap_below_1em8=int((overlap < 1e-8).sum()),
        kappa=kappa, G=G, kappa_no_prestress=kappa0, G_no_prestress=G0, G_ratio_no_over_with=G0 / G,
        lowest_eig_C_voigt=float(np.linalg.eigvalsh(0.5 * (Cv + Cv.T)).min()),
        lowest_eig_C_voigt_no_prestress=float(np.linalg.eigvalsh(Cnp0).min()),
        kappa_slope=kappaB, G_slope=GB, lowest_eig_slope_sym=float(np.linalg.eigvalsh(0.5 * (Bv + Bv.T)).min()),
        athermal_moduli_s=t_first, athermal_moduli_s_compiled=t_second, cg_converged=conv,
        max_abs_diff_numpy_vs_jaxmd=float(np.abs(Cnp - Cv).max()),
        max_abs_diff_stress_numpy_vs_jaxmd=float(np.abs(stress_np - stress).max()),
        kernel_modes_full=info_full["kernel_modes"], kernel_modes_springs=info_sp["kernel_modes"],
        lowest_kept_hessian_eig_full=info_full["lowest_kept"],
        lowest_kept_hessian_eig_springs=info_sp["lowest_kept"],
        fire_steps=st["fire_steps"], search_iterations=st["search_iters"],
    )
    log(f"  {name}: p {pressure:.4e} phi {row['phi']:.5f} z {row['z']:.3f} rattler-like {row['rattler_like']} "
        f"kappa {kappa:.4e} G {G:.4e} | no prestress kappa {kappa0:.4e} G {G0:.4e} ratio {G0 / G:.3f} | "
        f"numpy-jaxmd {row['max_abs_diff_numpy_vs_jaxmd']:.1e}")
    arrays = dict(positions=R, radii=0.5 * diam, diameters=diam, L=np.float64(L), eps=np.float64(1.0),
                  alpha=np.float64(alpha), C_voigt=Cv, C_ijkl=C, C_voigt_no_prestress=Cnp0,
                  C_voigt_numpy_full=Cnp, stress=stress, pressure=np.float64(pressure), energy=np.float64(E),
                  contacts=np.int64(row["contacts"]), contact_pairs=np.stack([c["i"], c["j"]], 1).astype(np.int32),
                  seed=np.int64(seed), max_force=np.float64(fmax_jax),
                  stress_sign=np.array("compression positive: stress = -(1/V) dU/d eps (jax_md.quantity.stress)"),
                  versions=np.array(json.dumps(versions())))
    return row, arrays, efn


def slope_correction(s0):
    """Voigt matrix of d sigma_I/d eps_J - C_IJ for the Cauchy stress (tension positive s0), see the docstring."""
    E = unit_strains()
    M = np.zeros((6, 6))
    for J in range(6):
        e = E[J]
        corr = 0.5 * (s0 @ e + e @ s0) - np.trace(e) * s0
        M[:, J] = [corr[a, b] for a, b in VOIGT]
    return M


def finite_strain_check(name, st, C_voigt, stress_cp, h=CHECK_STRAIN):
    """Deform box and positions by F = I + (+-h) e_J, Newton re-minimise, slope of the Cauchy stress."""
    R, L, pk = st["R"], st["L"], st["pk"]
    V0 = L ** 3
    E = unit_strains()
    s0 = -stress_cp                                   # tension positive
    out = dict(packing=name, h=h, components={}, note=(
        "slope = d sigma_I/d eps_J of the Cauchy stress (tension positive) of the deformed, re-minimised box, "
        "central difference at +-h; predicted = C_IJ + [(1/2)(s_ik d_jl + d_ik s_jl) sym. in kl - d_kl s_ij] "
        "with s the initial tension-positive stress"))
    for J in CHECK_COMPONENTS:
        cols = []
        fm = []
        for sgn in (+1, -1):
            F = np.eye(3) + sgn * h * E[J]
            R2, fmax = pk.newton(R.copy(), L, F)
            c = pk.contacts(R2, L, F)
            fm.append(float(fmax))
            cols.append(np.einsum("c,ca,cb->ab", c["t"] * c["d"], c["n"], c["n"]) / (V0 * np.linalg.det(F)))
        ds = (cols[0] - cols[1]) / (2 * h)
        slope = np.array([ds[a, b] for a, b in VOIGT])
        pred_corr = slope_correction(s0)[:, J]
        out["components"][["xx", "yy", "zz", "yz", "xz", "xy"][J]] = dict(
            slope=slope.tolist(), C_column=C_voigt[:, J].tolist(),
            slope_minus_C=(slope - C_voigt[:, J]).tolist(), predicted_slope_minus_C=pred_corr.tolist(),
            residual=(slope - C_voigt[:, J] - pred_corr).tolist(), max_force_after=fm)
        log(f"  check {name} strain {J}: slope-C {np.round(slope - C_voigt[:, J], 8)} predicted "
            f"{np.round(pred_corr, 8)} max|F| {max(fm):.1e}")
    res = np.array([v["residual"] for v in out["components"].values()])
    diff = np.array([v["slope_minus_C"] for v in out["components"].values()])
    cols = np.array([v["C_column"] for v in out["components"].values()])
    out["max_abs_residual"] = float(np.abs(res).max())
    out["max_abs_slope_minus_C"] = float(np.abs(diff).max())
    out["max_abs_C_in_columns"] = float(np.abs(cols).max())
    out["pressure"] = float(np.trace(stress_cp) / 3)
    return out


# ----------------------------------------------------------------------------------------------------------


VERSIONED = ("jax", "jaxlib", "jax-md", "numpy", "scipy")


def versions():
    return record.versions(VERSIONED)


def machine():
    m = record.machine()
    return dict(nproc=str(m["cores_usable"]), cpu=m["cpu"] or "?", platform=m["os"], jax_devices=str(jax.devices()),
                loadavg_at_start=record.loadavg())


def tracked(path):
    try:
        r = subprocess.run(["git", "-C", str(path.parent), "ls-files", "--error-unmatch", path.name],
                           capture_output=True)
        return r.returncode == 0
    except OSError:
        return path.exists()


def write_table(path, index, started, command):
    """The table of ``index`` to ``path``, and its JSON record beside it (``record.py``; ``main`` refused tracked files
    before it measured, unless --replace)."""
    m, v = index["meta"]["machine"], index["meta"]["versions"]
    lines = [
        "jax-md reference elastic constants (benchmarks/jaxmd_reference.py)",
        f"machine: nproc {m['nproc']}, CPU {m['cpu']}, {m['platform']}, devices {m['jax_devices']}",
        f"load average (1, 5, 15 min) at start {m.get('loadavg_at_start')}, after the last packing "
        f"{m.get('loadavg_last')} (the machine was shared: times are wall clock on a loaded machine)",
        "versions: " + ", ".join(f"{k} {x}" for k, x in v.items()),
        f"command: {index['meta'].get('command', '')}",
        "units: eps = 1, small-sphere diameter = 1; p, kappa, G in eps/sigma^3; times in s (wall clock)",
        "athermal_moduli(energy_fn, check_convergence=True, cg_tol=1e-12), all-pairs soft_sphere_pair, float64",
        "t_am = first call (tracing + XLA compilation + run), t_am2 = second call (run only); t_build = FIRE + "
        "pressure search + Newton polish",
        "",
        f"{'name':22s} {'N':>4s} {'alpha':>5s} {'p':>9s} {'phi':>7s} {'z':>6s} {'<4c':>4s} {'kappa':>10s} "
        f"{'G':>10s} {'G_nopre':>10s} {'ratio':>6s} {'eigmin':>10s} {'t_am':>6s} {'t_am2':>6s} {'t_build':>7s} "
        f"{'total':>6s}",
    ]
    for r in index["packings"]:
        lines.append(
            f"{r['name']:22s} {r['N']:4d} {r['exponent']:5.1f} {r['pressure']:9.3e} {r['phi']:7.4f} {r['z']:6.3f} "
            f"{r['rattler_like']:4d} {r['kappa']:10.4e} {r['G']:10.4e} {r['G_no_prestress']:10.4e} "
            f"{r['G_ratio_no_over_with']:6.3f} {r['lowest_eig_C_voigt']:10.3e} {r['athermal_moduli_s']:6.1f} "
            f"{r['athermal_moduli_s_compiled']:6.1f} {r.get('build_s', 0):7.1f} {r.get('total_s', 0):6.1f}")
    fc = index.get("finite_strain_check")
    if fc:
        lines += ["", f"finite-strain check on {fc['packing']} (h = +-{fc['h']:g}, Newton re-minimised): "
                  f"max |slope - C| = {fc['max_abs_slope_minus_C']:.3e} (p = {fc['pressure']:.3e}), "
                  f"max |slope - C - predicted pre-stress terms| = {fc['max_abs_residual']:.3e}, "
                  f"max |C| in those columns {fc['max_abs_C_in_columns']:.3e}"]
    if "wall_clock_total_s" in index["meta"]:
        lines.append(f"wall clock of the last run: {index['meta']['wall_clock_total_s']:.0f} s "
                     f"({index['meta'].get('last_run', '')})")
    path.write_text("\n".join(lines) + "\n")
    figures = {"packings": index["packings"], "finite_strain_check": index.get("finite_strain_check"),
               "wall_clock_total_s": index["meta"].get("wall_clock_total_s"), "last_run": index["meta"].get("last_run"),
               "jax_devices": m["jax_devices"], "units": index["meta"]["units"]}
    record.write_record(path.with_suffix(".json"), figures=figures, command=command, started=started, replace=True,
                        extra_versions=VERSIONED)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--only", action="append", help="packing name (repeatable)")
    ap.add_argument("--replace", action="store_true", help="overwrite files tracked by git")
    ap.add_argument("--table", type=Path, default=None)
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args(argv)
    if args.list:
        for s in SPECS:
            print(s[0])
        return 0
    out = args.out.resolve()
    table = args.table or (DEFAULT_TABLE if out == DEFAULT_OUT.resolve() else out / "jaxmd_reference.txt")
    specs = [s for s in SPECS if not args.only or s[0] in args.only]
    if args.only and len(specs) != len(args.only):
        ap.error(f"unknown packing in {args.only}; --list shows the names")
    out.mkdir(parents=True, exist_ok=True)
    targets = [out / f"{s[0]}.npz" for s in specs] + [out / "index.json", table, table.with_suffix(".json")]
    blocked = [p for p in targets if p.exists() and tracked(p)]
    if blocked and not args.replace:
        print("refusing to overwrite files tracked by git (use --replace):", *map(str, blocked), sep="\n  ")
        return 2
    started = record.start()
    command = ["python", "benchmarks/jaxmd_reference.py", *(sys.argv[1:] if argv is None else argv)]
    idx_path = out / "index.json"
    index = json.loads(idx_path.read_text()) if idx_path.exists() else {"packings": []}
    index["meta"] = dict(versions=versions(), machine=machine(), units="eps = 1, small sphere diameter = 1",
                         command="/work/jaxmd-venv/bin/python benchmarks/jaxmd_reference.py " + " ".join(
                             sys.argv[1:] if argv is None else argv),
                         stress_sign="stress = jax_md.quantity.stress: compression positive",
                         C="jax_md.elasticity.athermal_moduli: (1/V0) d^2 U/d eps d eps, F = I + eps, relaxed")
    log("versions", index["meta"]["versions"], "machine", index["meta"]["machine"])
    t_all = time.perf_counter()
    for spec in specs:
        name = spec[0]
        log(f"packing {name}: N {spec[1]} {spec[2]} alpha {spec[3]} p_target {spec[4]:g} seed {spec[5]}")
        t0 = time.perf_counter()
        st = build(spec)
        t_build = time.perf_counter() - t0
        row, arrays, _ = measure(name, spec, st)
        row["build_s"] = t_build
        if name == CHECK_NAME:
            index["finite_strain_check"] = finite_strain_check(name, st, arrays["C_voigt"], arrays["stress"])
        row["total_s"] = time.perf_counter() - t0
        np.savez_compressed(out / f"{name}.npz", **arrays)
        rows = [r for r in index["packings"] if r["name"] != name] + [row]
        order = {s[0]: i for i, s in enumerate(SPECS)}
        index["packings"] = sorted(rows, key=lambda r: order.get(r["name"], 99))
        index["meta"]["wall_clock_total_s"] = time.perf_counter() - t_all
        index["meta"]["last_run"] = time.strftime("%Y-%m-%d %H:%M:%S")
        index["meta"]["machine"]["loadavg_last"] = record.loadavg()
        idx_path.write_text(json.dumps(index, indent=1) + "\n")
        write_table(table, index, started, command)
        log(f"packing {name} done in {row['total_s']:.1f} s")
    log(f"all done in {time.perf_counter() - t_all:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
