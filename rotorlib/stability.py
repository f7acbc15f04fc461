"""Exact complex modes of rotor systems on frequency-dependent supports (stability).

The problem
-----------
A free vibration q(t) = q e^{s t} of the DOF-addition system (Eq. (6)-(9)), with every support
spring continued from s = i Omega to complex s (``spring.laplace(s, spin)``; for the fractional
sheets Eq. (1)-(5) with (s alpha tau)^beta on its principal branch, cut on the negative real
axis), solves the nonlinear eigenvalue problem

    T_c(s) q = [s^2 M_c + s spin G_c + K_c(s)] q = 0.                                  (1)

An eigenvalue s = -zeta omega_n + i omega_d gives the damped frequency omega_d, the damping ratio
zeta = -Re s / |s| and the log decrement delta = -2 pi Re s / Im s; zeta < 0 is an unstable mode.
Eigenvalues come in conjugate pairs; those with Im s > 0 are reported. :func:`complex_modes`
returns *every* eigenvalue in the region

    f_min <= Im s / 2 pi <= f_max,   |zeta| <= zeta_max,                               (2)

a trapezoid of the s-plane (|Re s| <= t Im s, t = zeta_max / sqrt(1 - zeta_max^2)).

The method, and why it is complete
----------------------------------
Completeness rests on counting, not on seeding: the argument principle counts the zeros of the
analytic function det T_c(s) of the DOF-added system inside a contour, a Beyn contour integral
finds them, and the two are reconciled. Both use the low-rank structure: the supports touch only
r = 2 x (support nodes) rotor DOFs, so every contour point costs an r x r problem.

1. *Low-rank split.* Condensing each chain (Eq. (10) at complex s) gives T_gep(s) = P(s) +
   U dK(s) U^T with the conservative gyroscopic reference system P(s) = s^2 M + s spin G + K +
   U K_ref U^T (the rotor on real reference springs K_ref at the support DOFs U; any K_ref > 0
   is exact) and dK(s) = blockdiag(K_eq,j(s) - K_ref,j). P(s) is solved exactly once per spin:
   with K_p = K + U K_ref U^T = L_K L_K^T and M = L_M L_M^T positive definite and G skew,
   Meirovitch's state form gives the real skew matrix S = [[0, -X^T], [X, spin L_M^-1 G L_M^-T]],
   X = L_M^-1 L_K, whose eigenvalues +-i nu_k (the 2n modes of P) have orthonormal vectors. An
   orthogonal Hessenberg reduction (LAPACK dgehrd) makes S skew-tridiagonal, diag(i^k) makes that
   a real symmetric tridiagonal matrix with a zero diagonal, whose positive eigenpairs are the
   singular triplets of an n x n bidiagonal matrix (Golub-Kahan; LAPACK gesdd), and Q is applied to the 2 r support
   columns only; the exact modal sum H(s) = U^T P(s)^-1 U = sum_k (2 s Re R_k - 2 nu_k Im R_k) /
   (s^2 + nu_k^2) (r x r residues R_k) then costs O(n r^2) per point.
2. *Count (argument principle) on the DOF-added system.* With D_j(s) the internal-DOF block of
   chain j and F(s) = I + dK(s) H(s), the Schur complement and the matrix-determinant lemma give

       det T_c(s) = det M * prod_k (s^2 + nu_k^2) * det F(s) * prod_j det D_j(s).       (3)

   T_c(s) is analytic off the cut (the fractional G(s) has no poles there for beta <= 1; linear
   and journal springs are polynomials in s), so the winding number of (3) along a closed
   contour is the number of eigenvalues inside, with multiplicity. The factors i nu_k near the
   region are kept in (3) (they cancel the poles of det F); the far ones wind zero times and are
   dropped. The phase is sampled on the contour (geometrically along the rays |Re s| = t Im s)
   and every step whose phase change exceeds pi/4 is bisected, so a single zero next to an edge
   is always resolved; a *cluster* (e.g. a forward/backward pair) within about 1 % of an edge
   length from an edge could still alias, so the eigenvalues already found guard the edges with
   extra samples, and the final count is made on a different polygon (see 5).
3. *Beyn's contour integral (block Hankel / Sakurai-Sugiura moments).* The r x r receptance at the
   support DOFs R(s) = U^T T_gep(s)^-1 U = H(s) F(s)^-1 is the rotor block of T_c(s)^-1 and so is
   analytic except at the eigenvalues (the condensed K_eq(s) has poles at the supports' internal
   resonances; R does not). Gauss-Legendre quadrature of its moments along each contour and
   block Hankel matrices of size r K > m (m the count of step 2) give the m eigenvalues, double
   ones included (an isotropic rotor at zero spin has residues of rank 2 <= r); up to two more
   significant directions are kept (an eigenvalue just outside an edge leaks into the moments).
4. *Refinement on the full system (1).* Every Beyn eigenvalue is refined by Newton's method for
   nonlinear eigenproblems (nonlinear inverse iteration, Ruhe 1973), u = T_c(s)^-1 T_c'(s) v,
   s <- s - 1 / (v^H u), on the banded DOF-added T_c(s) (internal DOFs ordered next to their
   support node, LAPACK banded LU), to rounding level; it is converged when the normwise
   backward error ||T_c(s) v|| / ((|s|^2 ||M_c|| + |s| spin ||G_c|| + ||K_c(s)||) ||v||)
   <= 1e-12 (Frobenius norms). The springs' derivatives come from a Cauchy integral of
   ``laplace`` on a small circle.
5. *Reconcile.* The region, enlarged by a small margin so that no wanted eigenvalue sits on a
   contour, is cut into frequency strips about as high as they are wide (levels away from the
   nu_k), each with a count of at most max(2 r, 6) (else it is split). Refined eigenvalues are
   pooled across strips (one found from a neighbour strip counts too); an eigenvalue pooled twice
   counts twice only with an independent eigenvector (a multiple eigenvalue). A strip whose count
   is not matched is recounted with the new guards, then split and re-solved with twice the
   quadrature nodes. Finally the argument principle is applied on the exact boundary of the
   region (2): ``count`` is that number. If it disagrees with the eigenvalues found, the whole
   search is repeated with every edge moved (levels by half a strip, slanted edges outward).
   ``complete`` says that the counts agree with the eigenvalues found and that all converged;
   otherwise a RuntimeWarning says so. An eigenvalue that fails to converge is reported with
   ``converged=False`` and a warning, never dropped. A mode without motion at the support DOFs
   is an eigenvalue of P itself; the nu_k inside a strip with a deficit are tried as Newton
   starts.

Why not seed Newton from the auxiliary-Campbell crossings: a mode whose crossing is missed by the
trial grid, or an overdamped mode that never crosses, is silently lost. Why not count on T_gep:
K_eq(s) has poles in the region (internal resonances), so the winding of det T_gep is zeros minus
poles; the count is made on det T_c (3), the DOF-added system. Why not a banded LU of T_c at every
contour point: about 30-100 us each against 5 us for the r x r route, for ~2000 points.
Assumptions: the springs' ``laplace`` is analytic in the region (a user spring with poles there
makes the count zeros minus poles and is reported as incomplete); the rotor has no damping matrix
of its own (rotorlib's has none) and M, K + U K_ref U^T are positive definite.

Energy identity (the ``energy`` test): multiplying q^H T_c(s) q = 0 by conj(s) and taking the real
part (q^H G_c q is imaginary, G_c skew) gives, with the rotor stiffness K_r and the supports' part
K_S(s) = K_c(s) - K_r,

    zeta |s| (|s|^2 q^H M_c q + q^H K_r q) = Re(conj(s) q^H K_S(s) q),                  (4)

i.e. -d/dt of the kinetic + rotor strain energy of the modal motion = the power flowing into the
supports. Since the bracket is positive, sign(zeta) = sign(net energy into the supports per
cycle), :func:`energy_balance`.

Notebook: 11_stability.ipynb
"""
import math
import warnings
import weakref
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import scipy.linalg as sla
from scipy.linalg.blas import zgbmv
from scipy.linalg.lapack import dgehrd, dormqr, zgbtrf, zgbtrs

from . import _bits, checks
from .modal import Modes, _whirl
from .optimize import SEED  # the Newton start vectors' seed (results are deterministic)
from .system import RotorSystem
from .threads import single_threaded

TOL = 1e-12            #: normwise backward error at which an eigenpair counts as converged
POLISH = 1e-15         #: Newton goes on (while it improves) down to this backward error
MAX_NEWTON = 30        #: Newton iterations per eigenvalue
HOPELESS = (8, 1e-6)   #: give a candidate up after this many iterations above this backward error
BEYN_EXTRA = 2         #: Beyn candidates beyond the count (cheap insurance against leakage at an edge)
N_GAUSS = 20           #: Gauss-Legendre nodes (Beyn) on the shortest edge of a strip
N_COUNT = 16           #: initial phase samples (count) on the shortest edge, before bisection
PHASE_STEP = np.pi / 4  #: largest phase change of det T_c between two samples of the count
MAX_BISECT = 40        #: bisection rounds of the phase sampling
MARGIN_F = 0.03        #: relative frequency margin of the search contour around the region
MARGIN_ANGLE = 0.04    #: rad, angular margin of the search contour beyond arcsin(zeta_max)
CLUSTER = 1e-8         #: relative distance under which two eigenvalues are one (multiple) eigenvalue
INDEPENDENT = 1e-3     #: eigenvector part outside the cluster's span that makes it a new (multiple) eigenvector
N_CAUCHY = 8           #: points of the Cauchy-integral derivative of the springs
R_CAUCHY = 0.02        #: its radius relative to |s| (truncation ~ R_CAUCHY^N_CAUCHY, rounding ~ eps / R_CAUCHY)
ENERGY_CHECK = 1e-8     #: largest backward error of a mode handed to energy_balance on its system [-]
MAX_COUNT_POINTS = 500_000  #: most phase samples the count of one region may need (~0.5 kB each: ~0.25 GB, ~3 s)


# ====================================================================== result
@dataclass
class ComplexModes(Modes):
    """All eigenvalues of T_c(s) q = 0 in a region of the s-plane, with completeness information.

    Attributes (besides those of :class:`rotorlib.modal.Modes`)
    -----------------------------------------------------------
    spin : float
        [rad/s].
    eigenvalues : ndarray (m,)
        s = -zeta omega_n + i omega_d [rad/s], Im s > 0, sorted by Im s.
    shapes : ndarray (N, m)
        Right eigenvectors on the composed system's DOFs (rotor DOFs first, then the internal
        masses as in :meth:`RotorSystem.composed_matrices`), unit largest rotor entry.
    whirl : list of str
        'forward' or 'backward' (rotor nodes' orbits).
    converged : ndarray of bool (m,)
        Newton reached the backward error ``TOL``.
    residuals : ndarray (m,)
        Normwise backward error ||T_c(s) q|| / ((|s|^2 ||M_c|| + |s| spin ||G_c|| + ||K_c(s)||) ||q||).
    count : int
        Eigenvalues in the region by the argument principle on det T_c (independent of the
        solver); ``complete`` compares it with ``len(eigenvalues)``.
    count_contour, n_found_contour : int
        The same count and the number found for the enlarged search contour (all strips).
    region : dict
        f_min_hz, f_max_hz [Hz], zeta_max [-].
    strips : list of dict
        Per search strip: f_lo_hz, f_hi_hz, count, found.

    Examples
    --------
    >>> import rotorlib.paper as paper
    >>> from rotorlib import complex_modes
    >>> m = complex_modes(paper.system("didactic", "roller"), spin=0.0, f_max_hz=200.0)
    >>> m.complete, m.count == len(m.eigenvalues)
    (True, True)
    >>> [round(float(f), 2) for f in m.frequency_hz]      # the first bending mode, double at zero spin
    [67.22, 67.22]

    Notebook: 11_stability.ipynb
    """

    converged: np.ndarray | None = None
    residuals: np.ndarray | None = None
    count: int = 0
    count_contour: int = 0
    n_found_contour: int = 0
    region: dict = field(default_factory=dict)
    strips: list = field(default_factory=list)

    @property
    def log_decrement(self) -> np.ndarray:
        """Logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2) = -2 pi Re s / Im s [-]."""
        return self.log_dec

    @property
    def complete(self) -> bool:
        """True when the argument-principle count equals the number found and all converged."""
        return (self.count == len(self.eigenvalues) and self.count_contour == self.n_found_contour
                and bool(np.all(self.converged)))

    def __len__(self):
        return len(self.eigenvalues)


# ====================================================================== the composed system, banded
def _spring_list(system):
    """[(support index, spring index, support)] in assembly order."""
    return [(j, i, sup) for j, (_, sup) in enumerate(system.supports) for i in range(len(sup.springs))]


class _Springs:
    """All springs of a system at complex s: values (nz, n_springs, 2, 2) and derivatives."""

    def __init__(self, system, spin):
        self.system, self.spin = system, spin
        self.n = sum(len(s.springs) for _, s in system.supports)

    def values(self, z):
        z = np.asarray(z, dtype=complex)
        out = np.empty(z.shape + (self.n, 2, 2), dtype=complex)
        i, done = 0, {}
        for _, sup in self.system.supports:
            if id(sup) not in done:              # the same support object at several nodes: once
                done[id(sup)] = sup.spring_laplace(z, self.spin)
            for k in done[id(sup)]:
                out[..., i, :, :] = k
                i += 1
        if not np.all(np.isfinite(out)):
            bad = z[~np.isfinite(out).reshape(z.shape + (-1,)).all(axis=-1)]
            checks.error(f"a support spring's laplace(s, spin) [N/m] is not finite at s = {bad.flat[0]!r} 1/s "
                         f"({bad.size} points): its continuation has a singularity there")
        return out

    def derivatives(self, z):
        """d/ds of the springs at z (1-D) [N s/m] by the Cauchy integral on |w - s| = R_CAUCHY |s|
        (trapezoidal rule, exponentially accurate for analytic springs)."""
        z = np.asarray(z, dtype=complex)
        e = np.exp(2j * np.pi * np.arange(N_CAUCHY) / N_CAUCHY)
        rad = R_CAUCHY * np.maximum(np.abs(z), 1e-12)
        vals = self.values(z[:, None] + rad[:, None] * e)    # (nz, nc, ns, 2, 2)
        w = (1.0 / e)[:, None, None, None] / N_CAUCHY
        return np.sum(vals * w, axis=1) / rad[:, None, None, None]


_BANDED: "weakref.WeakKeyDictionary[RotorSystem, dict]" = weakref.WeakKeyDictionary()   #: _Banded's spin-free part


class _Banded:
    """T_c(s) of Eq. (1) in LAPACK band storage; internal DOFs ordered after their support node.

    Everything but the spin (the band of M_c, G_c, K_c's rotor part, the springs' scatter, the norms) is
    built once per RotorSystem object (a stability map solves one system at a dozen spins) and shared:
    the arrays are read only (:meth:`assemble` builds new bands)."""

    def __init__(self, system, spin, springs):
        base = _BANDED.get(system)
        if base is None:                       # the spin-independent part: once per system
            self._build(system, springs)
            for a in self.__dict__.values():
                if isinstance(a, np.ndarray):
                    a.setflags(write=False)
            _BANDED[system] = dict(self.__dict__)
        else:
            self.__dict__.update(base)
        self.spin, self.springs = spin, springs
        self.norm_G = self.norm_G1 * spin

    def _build(self, system, springs):
        rotor = system.rotor
        n, N = system.n, system.n_composed
        self.N, self.n = N, n
        internal = {node: idof.reshape(-1) for (node, _), idof in zip(system.supports, system.internal_dofs)}
        order = []
        for node in range(rotor.n_nodes):
            order.extend(rotor.node_dofs(node))
            order.extend(internal.get(node, []))
        order = np.asarray(order, dtype=int)
        pos = np.empty(N, dtype=int)
        pos[order] = np.arange(N)
        self.order = order
        Mc, Gc, K0 = np.zeros((N, N)), np.zeros((N, N)), np.zeros((N, N))
        Mc[:n, :n], Gc[:n, :n], K0[:n, :n] = rotor.M, rotor.G, rotor.K
        blocks, isp = [], 0
        for (node, sup), idof in zip(system.supports, system.internal_dofs):
            chain = [rotor.translation_dofs(node)] + [idof[j] for j in range(sup.n_internal)]
            for j, m in enumerate(sup.masses):
                Mc[idof[j], idof[j]] += m
            for j in range(len(sup.springs)):
                a = chain[j]
                blocks.append((isp, 1.0, a, a))
                if j + 1 < len(chain):
                    b = chain[j + 1]
                    blocks += [(isp, 1.0, b, b), (isp, -1.0, a, b), (isp, -1.0, b, a)]
                isp += 1
        rows, cols = np.nonzero((Mc != 0) | (Gc != 0) | (K0 != 0))
        kl = int(np.max(np.abs(pos[rows] - pos[cols]))) if rows.size else 0
        tr, tc, src, sgn = [], [], [], []
        for isp_, sg, a, b in blocks:
            for p in range(2):
                for q in range(2):
                    i, j = pos[a[p]], pos[b[q]]
                    kl = max(kl, abs(int(i) - int(j)))
                    tr.append(i)
                    tc.append(j)
                    src.append(4 * isp_ + 2 * p + q)
                    sgn.append(sg)
        self.kl = kl
        self.Mb, self.Gb, self.Kb = (self._band(A[np.ix_(order, order)]) for A in (Mc, Gc, K0))
        self.basis = np.stack([self.Mb.ravel(), self.Gb.ravel(), self.Kb.ravel()])       # (3, (2kl+1) N)
        # scatter of the springs' entries onto the band (duplicates summed through a small matrix)
        brow = kl + np.asarray(tr, dtype=int) - np.asarray(tc, dtype=int)
        key = brow * N + np.asarray(tc, dtype=int)
        ukey, inv = np.unique(key, return_inverse=True)
        self.t_row, self.t_col = ukey // N, ukey % N
        S = np.zeros((len(ukey), 4 * springs.n))
        np.add.at(S, (inv, np.asarray(src, dtype=int)), np.asarray(sgn))
        self.scatter = S.T.copy()                            # (4 n_springs, n_targets)
        self.norm_M = np.linalg.norm(Mc)
        self.norm_G1 = np.linalg.norm(Gc)                 # x spin: norm_G
        self.norm_K = np.linalg.norm(K0)
        self.Mc, self.Gc, self.K0 = Mc, Gc, K0

    def _band(self, A):
        kl, N = self.kl, A.shape[0]
        B = np.zeros((2 * kl + 1, N))
        for d in range(-kl, kl + 1):           # A[i, j] -> B[kl + i - j, j]
            diag = np.diagonal(A, offset=-d)   # i - j = d
            if d >= 0:
                B[kl + d, :N - d] = diag
            else:
                B[kl + d, -d:] = diag
        return B

    def assemble(self, z, kv, c2, c1, c0):
        """Band (m, 2kl+1, N) of c2(z) M + c1(z) spin G + c0 K_rotor + springs(kv)."""
        z = np.atleast_1d(z)
        coef = np.stack([np.asarray(c2, dtype=complex), np.asarray(c1, dtype=complex) * self.spin,
                         np.full(len(z), c0, dtype=complex)], axis=1)                      # (m, 3)
        flat = np.empty((len(z), self.basis.shape[1]), dtype=complex)
        flat.real = coef.real @ self.basis
        flat.imag = coef.imag @ self.basis
        B = flat.reshape((len(z),) + self.Mb.shape)
        B[:, self.t_row, self.t_col] += kv.reshape(len(z), -1) @ self.scatter
        return B

    def T(self, z, kv=None):
        z = np.atleast_1d(np.asarray(z, dtype=complex))
        kv = self.springs.values(z) if kv is None else kv
        return self.assemble(z, kv, z ** 2, z, 1.0), kv

    def dT(self, z):
        """T_c'(z) band (springs differentiated by a Cauchy integral)."""
        z = np.atleast_1d(np.asarray(z, dtype=complex))
        return self.assemble(z, self.springs.derivatives(z), 2 * z, np.ones_like(z), 0.0)

    def scale(self, z, kv):
        """|s|^2 ||M_c|| + |s| spin ||G_c|| + ||K_c(s)|| (Frobenius), per point."""
        z = np.atleast_1d(z)
        ks = np.sqrt(2.0 * np.sum(np.abs(kv.reshape(len(z), -1)) ** 2, axis=1))   # each spring enters 2-4 times
        return np.abs(z) ** 2 * self.norm_M + np.abs(z) * self.norm_G + self.norm_K + 2.0 * ks

    def matvec(self, B, v):
        return zgbmv(self.N, self.N, self.kl, self.kl, 1.0, B, v)

    def lu(self, B):
        kl = self.kl
        ab = np.zeros((3 * kl + 1, self.N), dtype=complex)
        ab[kl:] = B
        lu, piv, info = zgbtrf(ab, kl, kl, overwrite_ab=1)
        return lu, piv, info

    def solve(self, lu, piv, b):
        x, info = zgbtrs(lu, self.kl, self.kl, b.reshape(self.N, -1), piv)
        return x.reshape(b.shape)

    def to_composed(self, v):
        """Vector(s) in band order -> the composed system's DOF order (rotor DOFs first)."""
        out = np.empty_like(v)
        out[self.order] = v
        return out


# ====================================================================== the reduced (low-rank) system
_FACTORS: dict = {}    #: the last few factorisations of _mass_factors / _stiffness_factors, by their exact inputs
_FACTORS_KEPT = 8


def _factor_cache(key, compute):
    """compute() for the inputs ``key`` (a tuple of arrays), kept for the next solve with equal inputs
    (the speeds of one stability map share the rotor's M and G, and K_ref when the supports do not
    depend on the spin): the same LAPACK calls on the same numbers give the same numbers."""
    k = _bits.key(*key)
    if k in _FACTORS:
        return _FACTORS[k]
    out = compute()
    for a in out:
        a.setflags(write=False)
    if len(_FACTORS) >= _FACTORS_KEPT:
        _FACTORS.pop(next(iter(_FACTORS)))
    _FACTORS[k] = out
    return out


def _cholesky_or_fail(A):
    try:
        return np.linalg.cholesky(A)
    except np.linalg.LinAlgError:
        checks.error("complex_modes needs a rotor whose mass matrix is positive definite and whose stiffness "
                     "is positive definite once held at two nodes (a connected shaft)")


def _unit_columns(n, dofs):
    U = np.zeros((n, len(dofs)))
    U[dofs, np.arange(len(dofs))] = 1.0
    return U


def _mass_factors(M, G, dofs):
    """(L_M, L_M^-1 G L_M^-T, L_M^-1 U) of the rotor, U the unit columns of the support DOFs."""
    def compute():
        LM = _cholesky_or_fail(M)
        Y = sla.solve_triangular(LM, G, lower=True)
        Gh = sla.solve_triangular(LM, Y.T, lower=True).T                 # L_M^-1 G L_M^-T
        return LM, Gh, sla.solve_triangular(LM, _unit_columns(len(M), dofs), lower=True)
    return _factor_cache((M, G, dofs), compute)


def _stiffness_factors(K, dofs, kref, LM):
    """(L_K, L_M^-1 L_K, L_K^-1 U) of K_p = K + U K_ref U^T."""
    def compute():
        Kp = K.copy()
        Kp[dofs, dofs] += kref
        LK = _cholesky_or_fail(Kp)
        X = sla.solve_triangular(LM, LK, lower=True)                     # L_M^-1 L_K
        return LK, X, sla.solve_triangular(LK, _unit_columns(len(K), dofs), lower=True)
    return _factor_cache((K, dofs, kref, LM), compute)


class _Reduced:
    """Exact modal sum of the reference system P(s) and the r x r functions R(s), phase of det T_c(s)."""

    def __init__(self, system, spin, springs, s_ref):
        rotor = system.rotor
        n = system.n
        self.system, self.spin, self.springs = system, spin, springs
        nodes = [node for node, _ in system.supports]
        extra = []
        if len(nodes) < 2:   # reference springs need two nodes to hold the free-free rotor
            for cand in (0, rotor.n_nodes - 1, rotor.n_nodes // 2):
                if cand not in nodes and len(nodes) + len(extra) < 2:
                    extra.append(cand)
        self.dofs = np.array([rotor.translation_dofs(nd) for nd in nodes + extra], dtype=int).reshape(-1)
        self.r = len(self.dofs)
        self.n_sup = len(nodes)
        # reference stiffness: |K_eq| at the middle of the search band (any positive value is exact)
        kref = []
        for _, sup in system.supports:
            with np.errstate(all="ignore"):
                k = np.abs(np.diagonal(sup.laplace_stiffness(np.array([s_ref]), spin)[0]))
            k = k[np.isfinite(k) & (k > 0)]
            kref.append(float(np.mean(k)) if k.size else float(np.max(np.abs(np.diagonal(rotor.K)))) * 1e-3)
        base = float(np.mean(kref)) if kref else float(np.max(np.abs(np.diagonal(rotor.K)))) * 1e-3
        kref += [base] * len(extra)
        self.kref = np.repeat(np.asarray(kref), 2)
        LM, Gh, Cm = _mass_factors(rotor.M, rotor.G, self.dofs)
        LK, X, Ck = _stiffness_factors(rotor.K, self.dofs, self.kref, LM)
        S = np.zeros((2 * n, 2 * n))
        S[:n, n:] = -X.T
        S[n:, :n] = X
        S[n:, n:] = spin * Gh
        # S is real skew: an orthogonal Hessenberg reduction Q^T S Q is skew-tridiagonal (sub-diagonal e),
        # and D = diag(i^k) turns it into -i J with J real symmetric tridiagonal (off-diagonal e), so
        # S = W diag(-i nu) W^H with W = Q D V, J = V diag(nu) V^T. Only the projections of W on the
        # support DOFs are needed, so Q is applied (from its reflectors) to those 2 r columns only.
        # The spectrum is +-nu with conjugate vectors (P(conj s) = conj P(s)): nu > 0 is kept and the
        # conjugate residues are added in closed form below.
        n2 = 2 * n
        ht, tau, info = dgehrd(S, lwork=64 * n2)
        if info != 0:   # pragma: no cover - LAPACK argument error
            raise RuntimeError(f"dgehrd failed (info = {info})")
        e = np.diagonal(ht, -1).copy()
        Ct = np.zeros((n2, 2 * self.r))
        Ct[:n, :self.r] = Ck                                               # a = (L_K^-1 U)^T W_top
        Ct[n:, self.r:] = Cm                                               # b^H = (L_M^-1 U)^T W_bot
        Ct[1:] = dormqr("L", "T", ht[1:, :-1], tau, Ct[1:], lwork=64 * 2 * self.r)[0]     # Q^T C^T
        # J has a zero diagonal: with x = v[0::2], y = v[1::2], J v = nu v reads L y = nu x, L^T x = nu y
        # for the n x n lower bidiagonal L (diagonal e[0::2], sub-diagonal e[1::2]), so the positive
        # eigenpairs of J are the singular triplets of L, v = (u, w) / sqrt 2 interleaved (Golub-Kahan):
        # an n x n SVD instead of the 2n x 2n tridiagonal eigenproblem.
        L = np.diag(e[0::2]) + np.diag(e[1::2], -1)
        Uu, sv, Vt = sla.svd(L, lapack_driver="gesdd", check_finite=False)
        order = np.argsort(sv, kind="stable")
        keep = order[sv[order] > 0]
        nu = sv[keep]
        d = np.array([1.0, 1j, -1.0, -1j])[np.arange(n2) % 4]                 # D = diag(i^k)
        CD = Ct.T * d[None, :]
        P = (CD[:, 0::2] @ Uu[:, keep] + CD[:, 1::2] @ Vt[keep].T) * np.sqrt(0.5)   # C W, (2 r, n)
        self.nu = nu
        self.lam = 1j * nu                                                 # eigenvalues of P(s), Im > 0
        a, b = P[:self.r], P[self.r:].conj().T                             # (r, n), (n, r)
        ab = (a.T[:, :, None] * b[:, None, :]).reshape(len(nu), self.r * self.r)
        # a b^T / (s - i nu) + conj(a b^T) / (s + i nu) = (2 s Re(ab) - 2 nu Im(ab)) / (s^2 + nu^2)
        self.coef = np.ascontiguousarray(np.concatenate([2.0 * ab.real, -2.0 * nu[:, None] * ab.imag]).T)
        self.nu2 = nu ** 2
        self.eye = np.eye(self.r)

    def H(self, z):
        """U^T P(z)^-1 U, (nz, r, r) (exact modal sum over all 2n modes)."""
        z = np.ascontiguousarray(z, dtype=complex)
        nz, k = len(z), len(self.nu2)
        D = np.empty((2 * k, nz), dtype=complex)
        np.divide(1.0, z[None, :] ** 2 + self.nu2[:, None], out=D[k:])
        np.multiply(D[k:], z[None, :], out=D[:k])
        # real coefficients times complex columns: one real matrix product on the float view
        Hz = (self.coef @ D.view(np.float64)).view(complex)          # (r^2, nz)
        return np.ascontiguousarray(Hz.T).reshape(nz, self.r, self.r)

    def evaluate(self, z, near, need_R=True):
        """Phase of det T_c(z) (up to a constant) and, if asked, R(z) = H F^-1, (nz, r, r)."""
        z = np.asarray(z, dtype=complex)
        H = self.H(z)
        dK = np.zeros((len(z), self.r, self.r), dtype=complex)
        phase = np.zeros(len(z))
        z2 = z ** 2
        done = {}                                  # the same support object at several nodes: once
        for j, (_, sup) in enumerate(self.system.supports):
            if id(sup) in done:
                S, ph_j = done[id(sup)]
                phase += ph_j
                dK[:, 2 * j, 2 * j], dK[:, 2 * j, 2 * j + 1] = S[0], S[1]
                dK[:, 2 * j + 1, 2 * j], dK[:, 2 * j + 1, 2 * j + 1] = S[2], S[3]
                continue
            ph_j = np.zeros(len(z))
            # 2x2 algebra on the entries (a, b, c, d) = [[a, b], [c, d]], each an (nz,) array
            ks = [k.reshape(len(z), 4).T for k in sup.spring_laplace(z, self.spin)]
            S = ks[-1]
            for i in reversed(range(sup.n_internal)):
                k = ks[i]
                zm = z2 * sup.masses[i]
                pa, pb, pc, pd = k[0] + S[0] + zm, k[1] + S[1], k[2] + S[2], k[3] + S[3] + zm
                det = pa * pd - pb * pc
                ph_j += np.angle(det)
                ia, ib, ic, id_ = pd / det, -pb / det, -pc / det, pa / det
                # S = k - k P^-1 k
                xa, xb = ia * k[0] + ib * k[2], ia * k[1] + ib * k[3]
                xc, xd = ic * k[0] + id_ * k[2], ic * k[1] + id_ * k[3]
                S = (k[0] - (k[0] * xa + k[1] * xc), k[1] - (k[0] * xb + k[1] * xd),
                     k[2] - (k[2] * xa + k[3] * xc), k[3] - (k[2] * xb + k[3] * xd))
            dK[:, 2 * j, 2 * j], dK[:, 2 * j, 2 * j + 1] = S[0], S[1]
            dK[:, 2 * j + 1, 2 * j], dK[:, 2 * j + 1, 2 * j + 1] = S[2], S[3]
            phase += ph_j
            done[id(sup)] = (S, ph_j)
        dK[:, np.arange(self.r), np.arange(self.r)] -= self.kref
        if not np.all(np.isfinite(dK)):
            checks.error("a support's Laplace-domain stiffness [N/m] is not finite on the search contour; "
                         "its continuation has a singularity in the region")
        F = self.eye + dK @ H
        phase += np.angle(np.linalg.det(F))
        if len(near):
            phase += np.sum(np.angle(z[:, None] - near[None, :]), axis=1)
        if not need_R:
            return phase, None
        R = np.swapaxes(np.linalg.solve(np.swapaxes(F, 1, 2), np.swapaxes(H, 1, 2)), 1, 2)
        return phase, R


# ====================================================================== contour pieces
def _edges(y0, y1, t):
    """The four corners of the strip y0 <= Im s <= y1, |Re s| <= t Im s, counter-clockwise."""
    return np.array([-t * y0 + 1j * y0, t * y0 + 1j * y0, t * y1 + 1j * y1, -t * y1 + 1j * y1])


@lru_cache(maxsize=None)
def _leggauss(n):
    return np.polynomial.legendre.leggauss(n)


def _gauss_edges(corners, n_short):
    """Gauss-Legendre nodes and weights dz on each edge of the closed polygon."""
    lengths = np.abs(np.roll(corners, -1) - corners)
    out = []
    for k in range(len(corners)):
        a, b = corners[k], corners[(k + 1) % len(corners)]
        ne = int(min(8 * n_short, max(n_short, math.ceil(n_short * lengths[k] / lengths.min()))))
        x, w = _leggauss(ne)
        out.append(((a + b) / 2 + (b - a) / 2 * x, (b - a) / 2 * w))
    return out


def _guards(corners, known, reach=0.05):
    """The known eigenvalues closer to an edge of the polygon than ``reach`` x its length."""
    known = np.asarray(known, dtype=complex).reshape(-1)
    if not known.size:
        return known
    near = np.zeros(known.shape, dtype=bool)
    for k in range(len(corners)):
        a, e = corners[k], corners[(k + 1) % len(corners)] - corners[k]
        tp = np.clip(np.real((known - a) * np.conj(e)) / abs(e) ** 2, 0, 1)
        near |= np.abs(known - (a + tp * e)) < reach * abs(e)
    return known[near]


def _count_points(corners, n_short, known=()):
    """Samples around the closed polygon for the phase count: corners, about n_short points on the
    shortest edge (more on longer ones), and a fan of points near every ``known`` eigenvalue close
    to an edge (spacing a quarter of its distance), so that its phase sweep is resolved."""
    known = np.asarray(known, dtype=complex).reshape(-1)
    fan = np.array([0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0])
    fan = np.concatenate([-fan[:0:-1], fan])
    out = []
    for k in range(len(corners)):
        a, b = corners[k], corners[(k + 1) % len(corners)]
        e = b - a
        ra, rb = abs(a), abs(b)
        if abs(np.imag(a * np.conj(b))) < 1e-12 * ra * rb and max(ra, rb) > 1.5 * min(ra, rb):
            # an edge along a ray through 0 (|Re s| = t Im s): the local width grows like |s|, so
            # space the samples geometrically, about n_short per local width
            rho = 1.0 + (np.abs(corners[1] - corners[0]) / abs(corners[0])) / n_short   # width / |s| is constant
            nk = max(n_short, math.ceil(math.log(max(ra, rb) / min(ra, rb)) / math.log(rho)))
            r = np.geomspace(ra, rb, nk + 1)[:-1]
            tau = [(r - ra) / (rb - ra)]
        else:   # a level Im s = const: its own length is the local size
            tau = [np.arange(n_short) / n_short]
        if known.size:
            tp = np.real((known - a) * np.conj(e)) / abs(e) ** 2
            d = np.abs(known - (a + np.clip(tp, 0, 1) * e)) / abs(e)
            for t0, dk in zip(tp[d < 0.3], d[d < 0.3]):
                tau.append(t0 + fan * max(dk, 1e-12))
        tau = np.unique(np.concatenate(tau))
        tau = tau[(tau >= 0) & (tau < 1)]
        out.append((a + tau * e, k + tau))
    return np.concatenate([o[0] for o in out]), np.concatenate([o[1] for o in out])


def _winding(z, keys, phase_fn, ph=None, max_rounds=MAX_BISECT):
    """Winding number of exp(i phase) along the closed polygon through the points ``z`` (ordered by
    ``keys`` = edge index + position on the edge; corners included). Steps with a phase change
    > PHASE_STEP are bisected. ``ph``: phases already known at ``z`` (else computed).

    Returns (winding number, reliable, z, keys, phases) with the bisection points included."""
    order = np.argsort(keys, kind="stable")
    z, keys = np.asarray(z, dtype=complex)[order], np.asarray(keys, dtype=float)[order]
    ph = phase_fn(z) if ph is None else np.asarray(ph, dtype=float)[order]
    ok = False
    for _ in range(max_rounds):
        d = np.angle(np.exp(1j * (np.append(ph[1:], ph[0]) - ph)))
        bad = np.abs(d) > PHASE_STEP
        if not bad.any():
            ok = True
            break
        if len(z) > 100000:
            break
        nxt = np.append(np.arange(1, len(z)), 0)
        end = np.floor(keys[-1]) + 1.0                    # the key of the closing corner (= key 0)
        kb = np.where(nxt[bad] == 0, (keys[bad] + end) / 2, (keys[bad] + keys[nxt[bad]]) / 2)
        mid = (z[bad] + z[nxt[bad]]) / 2
        z, keys, ph = np.append(z, mid), np.append(keys, kb), np.append(ph, phase_fn(mid))
        order = np.argsort(keys, kind="stable")
        z, keys, ph = z[order], keys[order], ph[order]
    d = np.angle(np.exp(1j * (np.append(ph[1:], ph[0]) - ph)))
    return int(round(np.sum(d) / (2 * np.pi))), ok, z, keys, ph


def _inside(lam, y0, y1, t):
    return (lam.imag >= y0) & (lam.imag < y1) & (np.abs(lam.real) <= t * lam.imag)


def _n_in_region(pool, y_min, y_max, t):
    lam = np.array([p["lam"] for p in pool], dtype=complex)
    return int(np.sum((lam.imag >= y_min) & (lam.imag <= y_max) & (np.abs(lam.real) <= t * lam.imag)))


# ====================================================================== the solver
class _Solver:
    def __init__(self, system, spin, y_lo, y_hi, t_c):
        self.system, self.spin, self.y_lo, self.y_hi = system, spin, y_lo, y_hi
        self.springs = _Springs(system, spin)
        self.band = _Banded(system, spin, self.springs)
        s_ref = 1j * math.sqrt(y_lo * y_hi)
        self.red = _Reduced(system, spin, self.springs, s_ref)
        lam = self.red.lam
        self.near = lam[(lam.imag > 0.5 * y_lo) & (lam.imag < 2.0 * y_hi)]
        self.rng = np.random.default_rng(SEED)
        self.pool = []      # dicts: lam, v (band order), res, conv
        self.failed = []

    # ---------------------------------------------------------------- phase / count
    def phase(self, z):
        return self.red.evaluate(z, self.near, need_R=False)[0]

    def known(self):
        return np.array([p["lam"] for p in self.pool + self.failed], dtype=complex)

    def count(self, corners, n_short=N_COUNT, samples=False):
        """Eigenvalues inside the polygon (argument principle on det T_c), whether reliable, and the
        number of known eigenvalues that guarded its edges (and, if ``samples``, the samples)."""
        guards = _guards(corners, self.known())
        z, keys = _count_points(corners, n_short, guards)
        m, ok, z, keys, ph = _winding(z, keys, self.phase)
        return (m, ok, len(guards), (z, keys, ph)) if samples else (m, ok, len(guards))

    # ---------------------------------------------------------------- Beyn
    def gauss(self, corners, n_short):
        """Gauss-Legendre nodes on the polygon: z, dz, keys, phase and R(z)."""
        gauss = _gauss_edges(corners, n_short)
        z = np.concatenate([g[0] for g in gauss])
        dz = np.concatenate([g[1] for g in gauss])
        keys = np.concatenate([k + (_leggauss(len(g[0]))[0] + 1) / 2 for k, g in enumerate(gauss)])
        ph, R = self.red.evaluate(z, self.near, need_R=True)
        return z, dz, keys, ph, R

    def beyn(self, corners, m, gl):
        """m eigenvalue estimates inside the polygon from the block Hankel moments of R(s)."""
        r = self.red.r
        z, dz, _, _, R = gl
        c = corners.mean()
        rho = np.max(np.abs(corners - c))
        x = (z - c) / rho
        K = max(2, math.ceil((m + BEYN_EXTRA + 1) / r))
        w = dz / (2j * np.pi)
        A = np.einsum("pk,kij->pij", w[None, :] * x[None, :] ** np.arange(2 * K)[:, None], R)
        H0 = np.block([[A[i + j] for j in range(K)] for i in range(K)])
        H1 = np.block([[A[i + j + 1] for j in range(K)] for i in range(K)])
        Uh, sig, Vh = np.linalg.svd(H0)
        if not sig[0] > 0:
            return np.zeros(0, dtype=complex)
        # up to BEYN_EXTRA directions beyond the count when they are significant: an eigenvalue just
        # outside an edge leaks into the moments and must not push one inside out of the basis
        k = min(m, int(np.sum(sig > sig[0] * 1e-13)))
        k += int(np.sum(sig[k:k + BEYN_EXTRA] > sig[0] * 1e-8))
        if k == 0:
            return np.zeros(0, dtype=complex)
        B = Uh[:, :k].conj().T @ H1 @ Vh[:k].conj().T / sig[:k]
        lam = c + rho * np.linalg.eigvals(B)
        if k > m:   # keep the extra ones only near the strip (the others belong elsewhere)
            d = np.abs(lam - c) / rho
            keep = np.argsort(d)[:m]
            lam = np.concatenate([lam[keep], lam[np.setdiff1d(np.arange(k), keep)][
                d[np.setdiff1d(np.arange(k), keep)] < 1.25]])
        return lam

    # ---------------------------------------------------------------- Newton on T_c
    def newton(self, lam0, v0=None):
        """Refine eigenvalue estimates on the full banded T_c; returns list of dicts."""
        bd = self.band
        lam = np.array(lam0, dtype=complex)
        m = len(lam)
        if m == 0:
            return []
        if v0 is None:
            V = self.rng.standard_normal((m, bd.N)) + 1j * self.rng.standard_normal((m, bd.N))
        else:
            V = np.array(v0, dtype=complex)
        V /= np.linalg.norm(V, axis=1)[:, None]
        res = np.full(m, np.inf)
        best = [None] * m                                    # (res, lam, v) with the smallest residual
        iters = np.zeros(m, dtype=int)
        active = np.ones(m, dtype=bool)
        for it in range(MAX_NEWTON + 1):
            idx = np.nonzero(active)[0]
            if idx.size == 0:
                break
            z = lam[idx]
            ok = np.isfinite(z) & (z.imag > 0.25 * self.y_lo) & (np.abs(z) < 4 * self.y_hi)   # left the region
            if not ok.all():
                active[idx[~ok]] = False
                idx, z = idx[ok], z[ok]
                if idx.size == 0:
                    break
            B, kv = bd.T(z)
            sc = bd.scale(z, kv)
            step = []
            for a, i in enumerate(idx):
                r = np.linalg.norm(bd.matvec(B[a], V[i])) / sc[a]
                prev, res[i] = res[i], r
                if it > 0 and (best[i] is None or r < best[i][0]):
                    best[i] = (r, lam[i], V[i].copy())
                # stop at rounding level, or once converged and no longer improving; polish otherwise
                hopeless = it >= HOPELESS[0] and best[i][0] > HOPELESS[1]
                if it > 0 and (r <= POLISH or (best[i][0] <= TOL and r > 0.1 * prev)) or it == MAX_NEWTON or hopeless:
                    active[i] = False
                else:
                    step.append(a)
            if not step:
                continue
            dB = bd.dT(z[step])
            for a, i, dBa in zip(step, idx[step], dB):
                v = V[i]
                lu, piv, info = bd.lu(B[a])
                if info != 0:   # exactly singular at lam: step off it and iterate again
                    lam[i] *= 1 + 1e-13
                    continue
                u = bd.solve(lu, piv, bd.matvec(dBa, v))
                den = np.vdot(v, u)
                nu = np.linalg.norm(u)
                if not (np.isfinite(nu) and nu > 0 and den != 0 and np.isfinite(den)):
                    active[i] = False
                    continue
                lam[i] = lam[i] - 1.0 / den
                V[i] = u / nu
                iters[i] += 1
        out = []
        for i in range(m):
            r, li, vi = best[i] if best[i] is not None else (res[i], lam[i], V[i])
            out.append(dict(lam=li, v=vi, res=float(r), conv=bool(r <= TOL), start=complex(lam0[i]),
                            iters=int(iters[i])))
        return out

    # ---------------------------------------------------------------- pool
    def add(self, items):
        """Pool converged eigenpairs (and, apart, the others): an eigenvalue already pooled is added
        again only with an eigenvector outside the span of the pooled ones (a multiple eigenvalue)."""
        for it in items:
            if not np.isfinite(it["lam"]):
                continue
            pool = self.pool if it["conv"] else self.failed
            tol = CLUSTER if it["conv"] else 1e-6
            lam, v = it["lam"], it["v"]
            members = [p for p in pool if abs(p["lam"] - lam) <= tol * abs(lam)]
            if members:
                Q, _ = np.linalg.qr(np.array([p["v"] for p in members]).T)
                rest = v - Q @ (Q.conj().T @ v)
                if np.linalg.norm(rest) <= INDEPENDENT * np.linalg.norm(v):
                    continue
            pool.append(it)

    def unresolved(self):
        """Non-converged candidates that are not (within 1e-6) a converged eigenvalue."""
        if not self.pool:
            return list(self.failed)
        lam = np.array([p["lam"] for p in self.pool])
        return [f for f in self.failed if np.min(np.abs(lam - f["lam"])) > 1e-6 * abs(f["lam"])]

    def found_in(self, y0, y1, t, failed=False):
        """Pooled eigenvalues inside the strip (with the unresolved non-converged ones if ``failed``)."""
        items = self.pool + (self.unresolved() if failed else [])
        if not items:
            return 0
        lam = np.array([p["lam"] for p in items])
        return int(np.sum(_inside(lam, y0, y1, t)))

    def settled(self, s):
        """The strip's count is matched, or (once it has been re-solved) its deficit is made of
        eigenvalues that do not converge (re-solving again cannot help those)."""
        return s["count"] == s["found"] or (s["depth"] >= 1 and
                                            s["count"] == self.found_in(s["y0"], s["y1"], s["t"], failed=True))

    # ---------------------------------------------------------------- strips
    def solve_strip(self, y0, y1, t, n_short, depth=0):
        """Count, Beyn and Newton on one strip; splits it if the count is too large."""
        corners = _edges(y0, y1, t)
        m, reliable, ng, (zc, kc, pc) = self.count(corners, samples=True)
        strip = dict(y0=y0, y1=y1, t=t, count=m, reliable=reliable, n_short=n_short, depth=depth, guards=ng)
        if m <= 0:
            strip["count"] = 0
            return [strip]
        if m > max(2 * self.red.r, 6) and depth < 6:
            ym = self._split_level(y0, y1)
            return (self.solve_strip(y0, ym, t, n_short, depth + 1)
                    + self.solve_strip(ym, y1, t, n_short, depth + 1))
        gl = self.gauss(corners, n_short)
        # the Gauss nodes sample the phase too: count again on the union of both samplings
        m2, ok2, *_ = _winding(np.concatenate([zc, gl[0]]), np.concatenate([kc, gl[2]]), self.phase,
                               ph=np.concatenate([pc, gl[3]]))
        strip["count"], strip["reliable"] = m2, reliable and ok2
        if m2 > 0:
            self.add(self.newton(self.beyn(corners, m2, gl)))
        return [strip]

    def _split_level(self, y0, y1):
        """A level between y0 and y1 far from the known eigenvalues and reference poles."""
        known = [p["lam"].imag for p in self.pool] + list(self.near.imag)
        cand = np.linspace(y0, y1, 41)[12:29]
        if not known:
            return 0.5 * (y0 + y1)
        known = np.asarray(known)
        dist = np.min(np.abs(cand[:, None] - known[None, :]), axis=1)
        return float(cand[np.argmax(dist)])

    def reconcile(self, strips):
        """Recount every strip with the eigenvalues found so far as guards (a double eigenvalue just
        beside an edge can hide from a coarse phase sampling), then split and re-solve (twice the
        quadrature nodes, the new level away from the known eigenvalues) the strips whose count is
        not matched by the pool."""
        for _ in range(4):
            known = self.known()
            for s in strips:
                corners = _edges(s["y0"], s["y1"], s["t"])
                if len(_guards(corners, known)) != s["guards"]:   # new eigenvalues beside its edges
                    s["count"], s["reliable"], s["guards"] = self.count(corners)
                s["found"] = self.found_in(s["y0"], s["y1"], s["t"])
            bad = [s for s in strips if not self.settled(s)]
            if not bad:
                break
            for s in bad:
                # candidates the Hankel step cannot see (a mode without motion at the supports is an
                # eigenvalue of the reference system): its poles inside the strip
                pc = self.near[_inside(self.near, s["y0"], s["y1"], s["t"])]
                if len(pc):
                    self.add(self.newton(pc * (1 + 1e-7)))
            new = []
            for s in strips:
                s["found"] = self.found_in(s["y0"], s["y1"], s["t"])
                if self.settled(s):
                    new.append(s)
                    continue
                ym = self._split_level(s["y0"], s["y1"])
                n2 = min(2 * s["n_short"], 8 * N_GAUSS)
                new += self.solve_strip(s["y0"], ym, s["t"], n2, s["depth"] + 1)
                new += self.solve_strip(ym, s["y1"], s["t"], n2, s["depth"] + 1)
            strips = new
        for s in strips:
            s["found"] = self.found_in(s["y0"], s["y1"], s["t"])
        return strips

    def search(self, levels, t):
        strips = []
        for y0, y1 in zip(levels[:-1], levels[1:]):
            strips += self.solve_strip(float(y0), float(y1), t, N_GAUSS)
        return self.reconcile(strips)


def _levels(y_lo, y_hi, t, avoid):
    """Strip levels from y_lo to y_hi, each strip about as high as it is wide (ratio q)."""
    q = max(1.0 + 2.0 * t, 1.6)
    ns = max(1, math.ceil(math.log(y_hi / y_lo) / math.log(q)))
    lv = np.geomspace(y_lo, y_hi, ns + 1)
    if len(avoid):
        for i in range(1, ns):
            cand = lv[i] * np.linspace(0.9, 1.1, 21)
            dist = np.min(np.abs(cand[:, None] - avoid[None, :]), axis=1)
            lv[i] = cand[np.argmax(dist)]
    return lv


# ====================================================================== public API
def count_points_estimate(f_min_hz: float, f_max_hz: float, zeta_max: float) -> float:
    """Phase samples [-] the argument-principle count of :func:`complex_modes` needs, before bisection.

    Along each slanted edge |Re s| = t Im s the samples are spaced geometrically, about
    ``2 N_COUNT`` per local width 2 zeta_max |s| (the second pass's density), so their number is
    log(f_max / f_min) / log(1 + zeta_max / N_COUNT) per edge: it grows as 1 / zeta_max.

    Parameters
    ----------
    f_min_hz, f_max_hz : float
        Band [Hz], 0 < f_min_hz < f_max_hz.
    zeta_max : float
        Largest |damping ratio| [-], in (0, 1).

    Returns
    -------
    float

    Examples
    --------
    >>> round(count_points_estimate(1.0, 500.0, 0.5))
    472
    >>> count_points_estimate(1.0, 500.0, 1e-5) > MAX_COUNT_POINTS      # refused by complex_modes
    True
    >>> count_points_estimate(1.0, 500.0, 5e-324)                       # 1 + zeta_max / N_COUNT == 1
    inf

    Notebook: 11_stability.ipynb
    """
    y_lo, y_hi = f_min_hz * (1 - MARGIN_F), f_max_hz * (1 + MARGIN_F)
    step = math.log1p(zeta_max / N_COUNT)
    if step <= 0.0:           # zeta_max so small (a denormal) that 1 + zeta_max / N_COUNT rounds to 1
        return math.inf
    return 2.0 * math.log(y_hi / y_lo) / step + 4.0 * N_COUNT


@single_threaded
def complex_modes(system: RotorSystem, spin: float, f_max_hz: float, zeta_max: float = 0.5,
                  f_min_hz: float = 1.0) -> "ComplexModes":
    """Every eigenvalue of the free vibration with f_min <= Im s / 2 pi <= f_max and |zeta| <= zeta_max.

    Solves the nonlinear eigenproblem T_c(s) q = [s^2 M_c + s spin G_c + K_c(s)] q = 0 of the
    DOF-addition system (Eq. (6)-(9) continued to complex s, every support spring through its
    ``laplace(s, spin)``), counting the eigenvalues by the argument principle and finding them by a
    Beyn contour integral, then refining each by Newton's method to a backward error of 1e-12
    (module docstring).

    Parameters
    ----------
    system : RotorSystem
        Rotor and supports; every spring must implement ``laplace(s, spin=None)``.
    spin : float
        Spin speed Omega [rad/s], >= 0.
    f_max_hz : float
        Upper damped frequency of the region [Hz], > f_min_hz.
    zeta_max : float
        Largest |damping ratio| of the region [-], in (0, 1) (unstable modes, zeta < 0, included).
    f_min_hz : float
        Lower damped frequency of the region [Hz], > 0 (default 1 Hz: keeps the contour away from
        s = 0, where the fractional branch cut starts).

    Returns
    -------
    ComplexModes
        Eigenvalues [rad/s] sorted by damped frequency, shapes on the composed DOFs, damping
        ratio, log decrement, whirl, convergence, residuals and the independent count.

    Raises
    ------
    ValueError
        Bad region or spin; a spring's continuation that is not finite on the contour.
    TypeError
        A support spring without ``laplace`` (the message names the support).

    Warns
    -----
    RuntimeWarning
        An eigenvalue did not converge, or the count and the eigenvalues found disagree.

    Notebook: 11_stability.ipynb
    """
    checks.instance("system", system, RotorSystem)
    spin = checks.one_speed("spin", spin)
    f_min_hz = checks.positive_scalar("f_min_hz", f_min_hz, "Hz", bounds=(1e-3, checks.MAX_SPEED / (2 * np.pi)))
    f_max_hz = checks.real_scalar("f_max_hz", f_max_hz, "Hz", high=checks.MAX_SPEED / (2 * np.pi))
    if not f_max_hz > f_min_hz:
        checks.fail("f_max_hz", "Hz", f"be > f_min_hz = {f_min_hz!r} Hz", repr(f_max_hz))
    zeta_max = checks.in_range("zeta_max", zeta_max, "-", 0.0, 1.0)
    # every support must be continuable: fail early, naming it
    for _, sup in system.supports:
        sup.spring_laplace(np.array([1j * 2 * np.pi * f_min_hz]), spin)

    theta = math.asin(zeta_max)
    t = zeta_max / math.sqrt(1 - zeta_max ** 2)
    theta_c = min(theta + MARGIN_ANGLE, theta + 0.5 * (np.pi / 2 - theta))
    t_c = math.tan(theta_c)
    y_min, y_max = 2 * np.pi * f_min_hz, 2 * np.pi * f_max_hz
    n_est = count_points_estimate(f_min_hz, f_max_hz, zeta_max)
    if n_est > MAX_COUNT_POINTS:
        checks.fail("zeta_max", "-", f"be large enough for the band {f_min_hz:g}-{f_max_hz:g} Hz: the count along the "
                    f"slanted edges |Re s| = zeta_max |s| samples about n_edge ~ 1 / zeta_max points, here "
                    f"{n_est:.3g} (limit MAX_COUNT_POINTS = {MAX_COUNT_POINTS}, ~0.5 kB each); raise zeta_max or "
                    "narrow the band (f_max_hz / f_min_hz)", repr(zeta_max))
    y_lo, y_hi = y_min * (1 - MARGIN_F), y_max * (1 + MARGIN_F)
    solver = _Solver(system, spin, y_lo, y_hi, t_c)

    # pass 1; if the count on the exact region disagrees, pass 2 on strips shifted by half a strip
    lv = _levels(y_lo, y_hi, t_c, solver.near.imag)
    strips = solver.search(lv, t_c)
    corners = _edges(y_min, y_max, t)
    count, reliable, _ = solver.count(corners)
    if (count != _n_in_region(solver.pool + solver.unresolved(), y_min, y_max, t)
            or not all(solver.settled(s) for s in strips)):
        # (a cluster of eigenvalues just beside an edge can hide from the phase sampling: move every
        # edge, the levels by half a strip and the slanted edges outward)
        mids = np.sqrt(lv[:-1] * lv[1:])
        t_c2 = math.tan(min(theta + 2 * MARGIN_ANGLE, theta + 0.6 * (np.pi / 2 - theta)))
        strips = solver.search(np.concatenate([[y_lo], mids, [y_hi]]), t_c2)
        count, reliable, _ = solver.count(corners, n_short=2 * N_COUNT)
    count_contour = int(sum(s["count"] for s in strips))
    found_contour = int(sum(s["found"] for s in strips))

    # eigenvalues in the region; fill unmatched strips with the non-converged candidates
    items = [p for p in solver.pool]
    for s in strips:
        deficit = s["count"] - s["found"]
        if deficit > 0:
            cands = [f for f in solver.unresolved() if _inside(np.array([f["lam"]]), s["y0"], s["y1"], s["t"])[0]]
            cands.sort(key=lambda f: f["res"])
            items += cands[:deficit]
    lam = np.array([p["lam"] for p in items], dtype=complex)
    keep = (lam.imag >= y_min) & (lam.imag <= y_max) & (np.abs(lam.real) <= t * lam.imag) if len(lam) else \
        np.zeros(0, dtype=bool)
    items = [p for p, k in zip(items, keep) if k]
    items.sort(key=lambda p: p["lam"].imag)

    bd = solver.band
    m = len(items)
    lam = np.array([p["lam"] for p in items], dtype=complex)
    conv = np.array([p["conv"] for p in items], dtype=bool)
    res = np.array([p["res"] for p in items], dtype=float)
    if m:
        Vb = np.array([p["v"] for p in items]).T
        _circular_whirl(system, bd, lam, Vb, res)
        V = bd.to_composed(Vb)
        idx = np.argmax(np.abs(V[:system.n]), axis=0)
        V = V / V[idx, np.arange(m)]
    else:
        V = np.zeros((system.n_composed, 0), dtype=complex)
    out = ComplexModes(spin=spin, eigenvalues=lam, shapes=V, whirl=_whirl(system, V), converged=conv,
                       residuals=res, count=int(count), count_contour=count_contour, n_found_contour=found_contour,
                       region=dict(f_min_hz=f_min_hz, f_max_hz=f_max_hz, zeta_max=zeta_max),
                       strips=[dict(f_lo_hz=s["y0"] / (2 * np.pi), f_hi_hz=s["y1"] / (2 * np.pi), count=s["count"],
                                    found=s["found"]) for s in strips])
    if not conv.all():
        bad = ", ".join(f"{z.imag / (2 * np.pi):.4g} Hz (residual {r:.1e})" for z, r, c in zip(lam, res, conv) if not c)
        warnings.warn(f"complex_modes: {int((~conv).sum())} eigenvalue(s) did not converge to the backward error "
                      f"{TOL:g}: {bad}; they are reported with converged=False", RuntimeWarning, stacklevel=2)
    n_unconv = int(sum(min(s["count"] - s["found"], solver.found_in(s["y0"], s["y1"], s["t"], failed=True) - s["found"])
                       for s in strips if s["count"] > s["found"]))
    if count != m or count_contour != found_contour + n_unconv or not reliable:
        warnings.warn(f"complex_modes: the argument principle counts {count} eigenvalue(s) in the region but "
                      f"{m} were found (search contour: {count_contour} counted, {found_contour} converged, "
                      f"{n_unconv} not converged) at spin {spin!r} rad/s; the result may be incomplete "
                      f"(ComplexModes.complete is False)", RuntimeWarning, stacklevel=2)
    return out


def _circular_whirl(system, bd, lam, V, res):
    """Within every multiple eigenvalue (members equal to CLUSTER), choose the eigenvectors of extreme
    forward / backward whirl (circular orbits for an isotropic rotor at zero spin), in place, if
    their recomputed backward errors stay within TOL."""
    n = system.n
    rotor_rows = np.argsort(bd.order)[:n]            # band rows of the rotor DOFs, in composed order
    i = 0
    while i < len(lam):
        j = i + 1
        while j < len(lam) and abs(lam[j] - lam[i]) <= CLUSTER * abs(lam[i]):
            j += 1
        if j - i > 1:
            Q = V[:, i:j]
            q = Q[rotor_rows]
            fwd, bwd = q[1::4] + 1j * q[0::4], q[1::4] - 1j * q[0::4]
            Af, Ab = fwd.conj().T @ fwd, bwd.conj().T @ bwd
            try:
                _, C = sla.eigh(Af, Af + Ab)
            except np.linalg.LinAlgError:
                i = j
                continue
            Qn = Q @ C[:, ::-1]                       # most forward first
            Qn /= np.linalg.norm(Qn, axis=0)
            B, kv = bd.T(lam[i:j])
            sc = bd.scale(lam[i:j], kv)
            rn = np.array([np.linalg.norm(bd.matvec(B[k], Qn[:, k])) / sc[k] for k in range(j - i)])
            if np.all(rn <= np.maximum(TOL, res[i:j])):
                V[:, i:j], res[i:j] = Qn, rn
        i = j


@single_threaded
def energy_balance(system: RotorSystem, modes: "ComplexModes") -> dict[str, np.ndarray]:
    """Energy identity (4) of the module docstring for each mode of ``modes``.

    For the modal motion q e^{s t}: E = (|s|^2 q^H M_c q + q^H K_r q) / 2 (kinetic + rotor strain,
    [J] per unit modal amplitude squared) and P = Re(conj(s) q^H K_S(s) q) (power flowing into the
    support springs [W]); the identity is zeta = P / (2 |s| E), so sign(zeta) = sign(P). The
    energy the supports take from the rotor over one cycle of the real motion Re(q e^{s t}) is
    W = pi P / omega_d [J].

    Parameters
    ----------
    system : RotorSystem
    modes : ComplexModes
        From :func:`complex_modes` on ``system``.

    Returns
    -------
    dict of ndarray (m,)
        ``energy`` E [J], ``power`` P [W], ``dissipation_per_cycle`` W [J] and ``zeta_energy``
        = P / (2 |s| E) [-] (equal to modes.damping_ratio).

    Notebook: 11_stability.ipynb
    """
    checks.instance("system", system, RotorSystem)
    checks.instance("modes", modes, ComplexModes, "a ComplexModes (from complex_modes)")
    s = modes.eigenvalues
    if modes.shapes.shape != (system.n_composed, len(s)):
        checks.fail("modes", None, f"be complex_modes of this system: their shapes have {modes.shapes.shape[0]} DOFs, "
                    f"the system has {system.n_composed}")
    Mc, Gc, Kc = system.composed_laplace(s, modes.spin)
    n = system.n
    # the modes must be eigenpairs of this system at modes.spin (not of another design or spin)
    for i, q in enumerate(modes.shapes.T):
        T = s[i] ** 2 * Mc + s[i] * modes.spin * Gc + Kc[i]
        be = np.linalg.norm(T @ q, 1) / ((np.abs(s[i]) ** 2 * np.abs(Mc).sum(0).max()
                                          + np.abs(s[i]) * modes.spin * np.abs(Gc).sum(0).max()
                                          + np.abs(Kc[i]).sum(0).max()) * np.linalg.norm(q, 1))
        if not be <= ENERGY_CHECK:
            checks.fail("modes", None, f"be complex_modes of this system at spin {modes.spin!r} rad/s",
                        f"mode {i} ({s[i].imag / (2 * np.pi):.4g} Hz) with a backward error {be:.1e} on it "
                        f"(> {ENERGY_CHECK:g}); were they computed for another system, design or spin?")
    Kr = np.zeros_like(Mc)
    Kr[:n, :n] = system.rotor.K
    E = np.empty(len(s))
    P = np.empty(len(s))
    for i, q in enumerate(modes.shapes.T):
        E[i] = 0.5 * (abs(s[i]) ** 2 * np.real(np.vdot(q, Mc @ q)) + np.real(np.vdot(q, Kr @ q)))
        P[i] = np.real(np.conj(s[i]) * np.vdot(q, (Kc[i] - Kr) @ q))
    return dict(energy=E, power=P, dissipation_per_cycle=np.pi * P / s.imag, zeta_energy=P / (2 * np.abs(s) * E))
