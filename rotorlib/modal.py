"""Modal analysis in state space, Campbell and auxiliary Campbell diagrams.

Eq. (11)-(17): the composed system M_c q'' + C_c q' + K_c q = 0 in state form
A y' + B y = 0, A = [[C_c, M_c], [M_c, 0]], B = [[K_c, 0], [0, -M_c]], with
C_c = Omega_rpm G1_c + bearing damping. For frequency-dependent (viscoelastic) supports K_c
depends on the excitation frequency: the eigenproblem is solved with K_c at a trial
frequency (auxiliary Campbell, Fig. 5b) and a true natural frequency is where the computed
frequency equals the trial one.

Notebook: 05_campbell.ipynb
"""
import contextlib
import contextvars
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike
from scipy.optimize import brentq, linear_sum_assignment

from . import _bits, checks
from .system import RotorSystem
from .threads import single_threaded


@dataclass
class Modes:
    """Modes of a rotor system at one spin speed (positive-frequency eigenvalues only).

    Attributes
    ----------
    spin : float
        [rad/s].
    eigenvalues : ndarray (m,)
        s = -zeta wn + i wd [1/s], sorted by wd.
    shapes : ndarray (n_dof, m)
        Right eigenvectors on the composed system's DOFs (rotor DOFs first).
    whirl : list of str
        'forward' or 'backward' (from the rotor nodes' orbits).
    n_rigid : int
        Rigid-body modes [-] found and left out of the modes: zero eigenvalue pairs of the state
        matrix (|s| <= :data:`RIGID_RTOL` x sqrt(||K|| / ||M||), a scale-aware test), e.g. 4 for
        a free-free rotor at rest, 2 for a rotor pivoting on one bearing. Their computed
        frequencies and damping ratios are rounding noise, so they are counted, not reported.

    Notebook: 05_campbell.ipynb
    """

    spin: float
    eigenvalues: np.ndarray
    shapes: np.ndarray
    whirl: list
    n_rigid: int = 0

    @property
    def damped_frequency(self) -> np.ndarray:
        """wd [rad/s]."""
        return self.eigenvalues.imag

    @property
    def frequency_hz(self) -> np.ndarray:
        """Damped natural frequencies [Hz]."""
        return self.eigenvalues.imag / (2 * np.pi)

    @property
    def natural_frequency(self) -> np.ndarray:
        """Undamped wn = |s| [rad/s]."""
        return np.abs(self.eigenvalues)

    @property
    def damping_ratio(self) -> np.ndarray:
        """zeta = -Re s / |s| [-]."""
        return -self.eigenvalues.real / np.abs(self.eigenvalues)

    @property
    def log_dec(self) -> np.ndarray:
        """Logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2) [-]."""
        z = self.damping_ratio
        return 2 * np.pi * z / np.sqrt(np.clip(1 - z ** 2, 1e-300, None))


def system_matrices(system: RotorSystem, spin: float,
                    trial_omega: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(M, C, K) of Eq. (11) at a spin [rad/s]: C = spin G1 + bearing damping, K with the
    supports (viscous supports), or the composed DOF-addition matrices with K_c at
    ``trial_omega`` [rad/s] (frequency-dependent supports; their damping is in Im K_c).

    Notebook: 05_campbell.ipynb
    """
    r = system.rotor
    if trial_omega is None:
        if not all(getattr(s, "viscous", False) is True for _, s in system.supports):
            checks.error("trial_omega [rad/s] is needed: some supports depend on frequency "
                         "(use auxiliary_campbell or natural_frequencies_fd)")
        M, K, C = r.M.copy(), r.K.astype(complex), spin * r.G
        C = C.astype(complex)
        for node, s in system.supports:
            Ks, Cs = s.kc(spin)
            d = r.translation_dofs(node)[:, None], r.translation_dofs(node)
            K[d] += Ks
            C[d] += Cs
        return M, C, K
    Mc, Gc, Kc = system.composed_matrices(np.array([trial_omega]), spin=np.array([spin]))
    return Mc, spin * Gc.astype(complex), Kc[0]


def _whirl(system, shapes):
    n = system.rotor.n_dof
    U, W = shapes[0:n:4], shapes[1:n:4]
    fwd = np.sum(np.abs(W + 1j * U) ** 2, axis=0)
    bwd = np.sum(np.abs(W - 1j * U) ** 2, axis=0)
    return ["forward" if f >= b else "backward" for f, b in zip(fwd, bwd)]


def _scalar_speed(name, value):
    return checks.one_speed(name, value)


METHODS = ("auto", "dense", "shift-invert")
AUTO_SHIFT_INVERT = 200   #: state-space size 2 N above which method="auto" uses shift-invert (with n_modes)
KRYLOV_BLOCK = 4          #: block size of the shift-invert Krylov space (>= multiplicity of an eigenvalue)
KRYLOV_TOL = 1e-12        #: relative residual of a returned Ritz pair of the shift-invert operator
LOCATE_TOL = 1e-6         #: relative residual of a Ritz pair that only bounds the search radius
BACKWARD_TOL = 1e-9       #: backward error of a returned mode on (K + s C + s^2 M) q = 0
TRUST_RATIO = 3.0         #: a mode missed below the k-th frequency wd_k would need |Re s| >= TRUST_RATIO wd_k
KRYLOV_MAX = 600          #: largest Krylov space before falling back to the dense eigensolver
KRYLOV_SHARE = 0.6        #: ... or share of the state-space size 2 N (beyond it dense eig is cheaper)
DOUBT_ZETA = 0.9          #: a heavily damped mode (zeta >= this) near the shift sends the analysis to dense


CLUSTER_RTOL = 1e-8   #: eigenvalues this close (relative) form one multiple eigenvalue (a degenerate eigenspace)


def clusters(lam: ArrayLike, rtol: float = CLUSTER_RTOL) -> list[range]:
    """Runs of consecutive eigenvalues equal to ``rtol`` (relative): the degenerate eigenspaces.

    Parameters
    ----------
    lam : array_like (m,)
        Eigenvalues [1/s] (or frequencies [rad/s]), sorted by damped frequency.
    rtol : float
        Relative distance [-] under which two neighbours count as one multiple eigenvalue.

    Returns
    -------
    list of range
        One range of indices per cluster, singletons included, covering 0..m-1 in order.

    Examples
    --------
    >>> [list(r) for r in clusters([1.0, 1.0 + 1e-12, 2.0, 3.0])]
    [[0, 1], [2], [3]]

    Notebook: 05_campbell.ipynb
    """
    lam = np.asarray(lam)
    out, i = [], 0
    while i < len(lam):
        j = i + 1
        while j < len(lam) and np.isfinite(lam[j]) and abs(lam[j] - lam[j - 1]) <= rtol * max(abs(lam[j]), abs(lam[i])):
            j += 1
        out.append(range(i, j))
        i = j
    return out


def whirl_basis(system, Q):
    """Basis of a degenerate eigenspace ordered from most backward to most forward whirl.

    The eigensolver returns an arbitrary (possibly non-orthogonal) basis inside a multiple
    eigenvalue's eigenspace -- which one depends on the LAPACK build, the CPU kernel and the
    thread count. This replaces it by a basis defined by the space alone: the stationary
    vectors of the forward-whirl fraction sum |w + i u|^2 / sum (|w + i u|^2 + |w - i u|^2)
    over the rotor nodes (a generalised Hermitian eigenproblem on the space), i.e. the
    circular backward and forward orbits of an isotropic rotor at rest.

    Parameters
    ----------
    system : RotorSystem
    Q : ndarray (n_composed, d)
        Any basis of the eigenspace [-] (d >= 1).

    Returns
    -------
    ndarray (n_composed, d)
        Columns of unit norm, most backward first (the backward branch is the lower one
        once the rotor spins).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib.paper import cases
    >>> s = cases.system("didactic", "roller")
    >>> m = modal_analysis(s, 0.0, n_modes=2, method="dense")
    >>> mixed = m.shapes @ np.array([[1.0, 0.9], [0.3j, 1.0]])   # another basis of the same pair
    >>> B = whirl_basis(s, mixed)
    >>> _whirl(s, B)
    ['backward', 'forward']

    Notebook: 05_campbell.ipynb
    """
    Q = np.linalg.qr(np.asarray(Q, dtype=complex))[0]
    n = system.rotor.n_dof
    fwd, bwd = Q[1:n:4] + 1j * Q[0:n:4], Q[1:n:4] - 1j * Q[0:n:4]
    Af, Ab = fwd.conj().T @ fwd, bwd.conj().T @ bwd
    try:
        _, Y = sla.eigh(Af, Af + Ab)          # ascending forward fraction: most backward first
    except np.linalg.LinAlgError:             # the space does not move the rotor's translations
        return Q
    V = Q @ Y
    return V / np.linalg.norm(V, axis=0)


def _canonical(system, lam, vec):
    """Replace the basis of every degenerate eigenspace by :func:`whirl_basis` (in place order)."""
    for r in clusters(lam):
        if len(r) > 1:
            sl = slice(r.start, r.stop)
            vec[:, sl] = whirl_basis(system, vec[:, sl])
    return vec


def _finish(system, spin, lam, vec, n_modes, n_rigid=0):
    """Sort by damped frequency, keep n_modes, fix the basis of degenerate eigenspaces, normalise
    the shapes, label the whirl."""
    order = np.argsort(lam.imag)
    lam, vec = lam[order], np.array(vec[:, order], dtype=complex)
    if n_modes is not None:
        # a cluster cut by n_modes is completed first, so that its basis is that of the whole space
        cl = clusters(lam)
        stop = next((r.stop for r in cl if r.stop >= n_modes), len(lam))
        lam, vec = lam[:stop], _canonical(system, lam[:stop], vec[:, :stop])
        lam, vec = lam[:n_modes], vec[:, :n_modes]
    else:
        vec = _canonical(system, lam, vec)
    # normalise each shape to unit max translation, real-valued at its largest entry
    idx = np.argmax(np.abs(vec[:system.rotor.n_dof]), axis=0)
    vec = vec / vec[idx, np.arange(vec.shape[1])]
    return Modes(spin, lam, vec, _whirl(system, vec), n_rigid=int(n_rigid))


RIGID_RTOL = 1e-6   #: |s| below this x sqrt(||K||_1 / ||M||_1) is a rigid-body (zero) eigenvalue [-]


def rigid_tolerance(M: np.ndarray, K: np.ndarray) -> float:
    """|s| [1/s] at or below which an eigenvalue of (M, C, K) is a rigid-body zero eigenvalue.

    A zero eigenvalue of the state matrix (a Jordan block for a rigid-body motion) comes out of
    the eigensolver as rounding noise of size ~ sqrt(eps) x the spectrum's scale
    sqrt(||K|| / ||M||) (1.5e-3 rad/s for a 1.2 m free steel rotor, with a random damping
    ratio up to 0.71); the tolerance is :data:`RIGID_RTOL` (70 x that noise) times the scale.

    Parameters
    ----------
    M, K : ndarray (N, N)
        Mass [kg] and stiffness [N/m] matrices.

    Returns
    -------
    float

    Examples
    --------
    >>> import numpy as np
    >>> round(rigid_tolerance(np.eye(2), 1e10 * np.eye(2)), 12)    # 1e-6 x 1e5 rad/s
    0.1

    Notebook: 05_campbell.ipynb
    """
    nM = float(np.abs(M).sum(axis=0).max())
    nK = float(np.abs(K).sum(axis=0).max())
    return RIGID_RTOL * float(np.sqrt(nK / nM)) if nM > 0 else 0.0


def _modes_dense(M, C, K, min_frequency):
    """Every mode with wd > min_frequency: dense eig of the (2N, 2N) state matrix, and the number
    of rigid-body modes (zero eigenvalue pairs, :func:`rigid_tolerance`), which are left out.

    When M, C and K have no imaginary part (viscous supports; :func:`system_matrices` stores C and K
    complex) the state matrix is real and LAPACK's real solver is used (its conjugate pairs are exactly
    conjugate; about a third of the complex solver's time); a complex K_c takes the complex solver."""
    n = M.shape[0]
    real = not any(np.iscomplexobj(X) and np.any(X.imag) for X in (M, C, K))
    Minv = np.linalg.inv(M.real if real else M)
    Asys = np.zeros((2 * n, 2 * n), dtype=float if real else complex)
    Asys[:n, n:] = np.eye(n)
    Asys[n:, :n] = -Minv @ (K.real if real else K)
    Asys[n:, n:] = -Minv @ (C.real if real else C)
    lam, vec = np.linalg.eig(Asys)
    lam, vec = lam.astype(complex, copy=False), vec.astype(complex, copy=False)
    rigid = np.abs(lam) <= rigid_tolerance(M, K)
    keep = (lam.imag > min_frequency) & ~rigid
    return lam[keep], vec[:n, keep], int(rigid.sum()) // 2


class _ShiftInvert:
    """The state-space pencil A y = s B y, A = [[0, I], [-K, -C]], B = blockdiag(I, M), in shift-invert.

    (A - sigma B)^-1 B is applied exactly through the banded N x N quadratic dynamic stiffness
    Z(sigma) = K + sigma C + sigma^2 M (one banded LU, DOFs in
    :class:`~rotorlib.response.BandedLayout` order): for (A - sigma B) z = B v,
    z1 = -Z(sigma)^-1 (M (v2 + sigma v1) + C v1), z2 = v1 + sigma z1. The velocity half of
    the state is scaled by 1 / w_s (w_s ~ the wanted frequencies) so that both halves of an
    eigenvector have the same size, which keeps the Krylov process free of spurious Ritz
    values. sigma = -delta is real and negative: it orders undamped eigenvalues i w by |w|
    (the nearest are the lowest frequencies) and keeps Z(sigma) regular for a free-free rotor
    (zero eigenvalues). Real M, C, K (viscous supports) run in real arithmetic.
    """

    def __init__(self, layout, M, C, K, ws=None):
        import scipy.sparse as sp
        M, C, K = (np.asarray(X) for X in (M, C, K))
        self.layout = layout
        self.N = N = M.shape[0]
        i, j = np.nonzero((M != 0) | (C != 0) | (K != 0))          # the band's entries, once
        vals = [X[i, j] for X in (M, C, K)]
        real = not any(np.iscomplexobj(v) and np.any(v.imag) for v in vals)
        self.dtype = float if real else complex
        vals = [(v.real if real and np.iscomplexobj(v) else v).astype(self.dtype) for v in vals]
        pi, pj = layout.position[i], layout.position[j]
        self.M, self.C, self.K = (sp.csr_array((v, (pi, pj)), shape=(N, N)) for v in vals)
        self.norms = tuple(float(np.bincount(pj, np.abs(v), minlength=N).max()) for v in vals)
        d = i == j
        dM, dK = np.zeros(N), np.zeros(N)
        dM[i[d]], dK[i[d]] = np.abs(vals[0][d]), np.abs(vals[2][d])
        ok = (dM > 0) & (dK > 0)
        self.w_mesh = float(np.sqrt(np.median(dK[ok] / dM[ok]))) if ok.any() else 1.0
        self.delta = 1e-4 * self.w_mesh
        self.ws = self.delta if ws is None else float(ws)
        self._band_entries = (2 * layout.bandwidth + pi - pj, pj, vals)
        self._factor()

    def _factor(self):
        self._gbtrf, self._gbtrs = sla.get_lapack_funcs(("gbtrf", "gbtrs"), dtype=self.dtype)
        b = self.layout.bandwidth
        rows, cols, (vM, vC, vK) = self._band_entries
        for _ in range(8):
            s = -self.delta
            Z = np.zeros((self.layout.rows, self.N), dtype=self.dtype)
            np.add.at(Z, (rows, cols), vK + s * vC + s * s * vM)
            lu, piv, info = self._gbtrf(Z, b, b)
            if info == 0:
                self.sigma, self._lu, self._piv = s, lu, piv
                return
            self.delta *= 1.37          # an eigenvalue sits exactly on the shift: move it
        checks.error("shift-invert: the dynamic stiffness is singular at every trial shift; use method='dense'")

    def frequency_scale(self, n_modes, rng, steps=3):
        """Rough |s| of the n_modes-th mode, from block inverse iteration on the undamped (K, M).

        Used only to balance the state (w_s); a wrong guess costs speed, not accuracy.
        """
        p = n_modes + KRYLOV_BLOCK
        b = self.layout.bandwidth
        X = rng.standard_normal((self.N, p)).astype(self.dtype)
        for _ in range(steps):
            X = np.linalg.qr(X)[0]
            X, _ = self._gbtrs(self._lu, b, b, self.M @ X, self._piv)
        X = np.linalg.qr(X)[0]
        Kr, Mr = X.conj().T @ (self.K @ X), X.conj().T @ (self.M @ X)
        w2 = np.abs(sla.eigvals(Kr, Mr))
        w2 = np.sort(w2[np.isfinite(w2)])
        if not len(w2):
            return self.delta
        return float(max(np.sqrt(w2[min(n_modes, len(w2)) - 1]), self.delta))

    def apply(self, V):
        """(A - sigma B)^-1 B V for a block V (2N, b) in scaled state coordinates."""
        N, s, ws = self.N, self.sigma, self.ws
        v1, v2 = V[:N], ws * V[N:]
        rhs = self.M @ (v2 + s * v1) + self.C @ v1
        b = self.layout.bandwidth
        z1, info = self._gbtrs(self._lu, b, b, -rhs, self._piv)
        out = np.empty_like(V)
        out[:N] = z1
        out[N:] = (v1 + s * z1) / ws
        return out

    def backward_error(self, lam, Q):
        """||(K + s C + s^2 M) q||_1 / ((|K| + |s| |C| + |s|^2 |M|) ||q||_1) per column."""
        R = self.K @ Q + (self.C @ Q) * lam + (self.M @ Q) * lam ** 2
        nK, nC, nM = self.norms
        a = np.abs(lam)
        return np.abs(R).sum(axis=0) / ((nK + a * nC + a * a * nM) * np.abs(Q).sum(axis=0))


def _orthonormal_block(Q, m, W, rng):
    """Orthogonalise W against Q[:, :m] (twice) and QR it; rank-deficient columns get random ones.

    Returns (block, coefficients h (m, b), R (b, b))."""
    Qm = Q[:, :m]
    h = (W.conj().T @ Qm).conj().T
    W = W - Qm @ h
    h2 = (W.conj().T @ Qm).conj().T
    W = W - Qm @ h2
    h = h + h2
    V, R = np.linalg.qr(W)
    scale = max(float(np.abs(h).max(initial=0.0)), float(np.abs(R).max(initial=0.0)), 1e-300)
    bad = np.abs(np.diag(R)) < 1e-13 * scale
    if bad.any():                 # an invariant subspace was found: continue with random directions
        for j in np.nonzero(bad)[0]:
            x = rng.standard_normal(Q.shape[0]).astype(Q.dtype)
            for _ in range(2):
                x -= Qm @ (Qm.conj().T @ x)
                others = np.delete(np.arange(V.shape[1]), j)
                x -= V[:, others] @ (V[:, others].conj().T @ x)
            V[:, j] = x / np.linalg.norm(x)
            R[j, :] = 0.0
    return V, h, R


_LAST: dict[str, Any] = {}   #: diagnostics of the last modal_analysis: method used, Krylov dimension, restarts


def _krylov(op, n_modes, min_frequency, rng):
    """Block Krylov shift-invert run; returns (lam, shapes in banded order, first wd estimate) or None."""
    N, b = op.N, KRYLOV_BLOCK
    dim = 2 * N
    m_max = min(dim - b, KRYLOV_MAX, int(KRYLOV_SHARE * dim))
    if m_max < 12 * n_modes + 4 * b:
        return None, None
    cap = min(m_max, 16 * n_modes + 8 * b)
    Q = np.zeros((dim, cap + b), dtype=op.dtype, order="F")
    H = np.zeros((cap + b, cap), dtype=op.dtype)
    X = rng.standard_normal((dim, b)).astype(op.dtype)
    Q[:, :b] = np.linalg.qr(X)[0]
    m = b
    check_at = 4 * n_modes + 4 * b
    estimate = None
    while m <= m_max:
        if m > cap:                                  # grow the basis storage
            cap = min(m_max, 2 * cap)
            Q2 = np.zeros((dim, cap + b), dtype=op.dtype, order="F")
            Q2[:, :Q.shape[1]] = Q
            H2 = np.zeros((cap + b, cap), dtype=op.dtype)
            H2[:H.shape[0], :H.shape[1]] = H
            Q, H = Q2, H2
        W = op.apply(Q[:, m - b:m])
        V, h, R = _orthonormal_block(Q, m, W, rng)
        H[:m, m - b:m] = h
        H[m:m + b, m - b:m] = R
        Q[:, m:m + b] = V
        m += b
        if m - b < check_at and m <= m_max:
            continue
        mm = m - b                                   # Rayleigh-Ritz on the first mm basis vectors
        check_at = mm + max(2 * b, mm // 5)
        theta, S = np.linalg.eig(H[:mm, :mm])
        resid = np.linalg.norm(H[mm:mm + b, mm - b:mm] @ S[mm - b:mm], axis=0)
        order = np.argsort(-np.abs(theta))
        theta, S, resid = theta[order], S[:, order], resid[order]
        lam_all = op.sigma + 1.0 / theta
        if estimate is None:                         # rough scale of the wanted band (for w_s)
            p = np.sort(lam_all.imag[lam_all.imag > min_frequency])
            estimate = float(p[min(n_modes, len(p)) - 1]) if len(p) else None
            if estimate is not None and not 0.1 <= estimate / op.ws <= 10.0:
                return None, estimate
        located = resid <= LOCATE_TOL * np.abs(theta)
        j = int(np.argmin(located)) if not located.all() else len(located)   # leading located Ritz values
        if j == 0:
            continue
        lam = lam_all[:j]
        if np.any(np.abs(lam) <= getattr(op, "rigid_tol", 0.0)):
            _LAST["doubt"] = "rigid-body mode"           # zero eigenvalues: counted by the dense solver
            return None, None
        radius = float(np.abs(lam[-1] - op.sigma))
        pos = np.nonzero(lam.imag > min_frequency)[0]
        if len(pos) < n_modes:
            continue
        pos = pos[np.argsort(lam[pos].imag)][:n_modes]
        wd_k = float(lam[pos[-1]].imag)
        if radius ** 2 - wd_k ** 2 < (TRUST_RATIO * wd_k + op.delta) ** 2:
            continue
        if np.any(resid[pos] > KRYLOV_TOL * np.abs(theta[pos])):
            continue
        heavy = (lam.imag > min_frequency) & (-lam.real >= DOUBT_ZETA * np.abs(lam))
        if heavy.any():
            # heavily damped modes exist; others like them may sit far from the shift (large
            # |Re s|, small wd) where no Krylov radius reaches: let the dense solver decide
            _LAST["doubt"] = "heavily damped mode"
            return None, None
        Y = Q[:, :mm] @ S[:, pos]
        _LAST["krylov_dim"] = mm
        return (lam[pos], Y[:N]), estimate
    return None, estimate


def _modes_shift_invert(system, M, C, K, n_modes, min_frequency, seed=0):
    """The n_modes lowest-wd modes by block Krylov shift-invert, or None if it cannot vouch for them.

    The Krylov space of (A - sigma B)^-1 B grows by blocks of KRYLOV_BLOCK until the Ritz
    values nearest sigma are located (relative residual < LOCATE_TOL) out to a radius R that
    holds the n_modes lowest positive-frequency ones with room, and those are converged
    (< KRYLOV_TOL). Every eigenvalue closer to sigma than R has then been found (Krylov
    order; the block handles multiplicities up to KRYLOV_BLOCK), so a missed mode with wd
    below the k-th wd_k would need |Re s - sigma| >= sqrt(R^2 - wd_k^2) >= TRUST_RATIO wd_k +
    delta: a damping ratio above 0.95 or a growth rate above 3 wd_k. The modes returned also
    pass a backward-error check on K + s C + s^2 M; otherwise None (the caller uses dense).
    """
    from .response import banded_layout
    lay = banded_layout(system)
    rng = np.random.default_rng(seed)
    op = _ShiftInvert(lay, M, C, K)
    op.rigid_tol = rigid_tolerance(M, K)
    op.ws = op.frequency_scale(n_modes, rng)
    _LAST["ws"] = op.ws
    found, estimate = _krylov(op, n_modes, min_frequency, rng)
    _LAST["restarts"] = 0
    if found is None and estimate is not None:
        op.ws = estimate                                                  # restart with a better scale
        _LAST["restarts"] = 1
        found, _ = _krylov(op, n_modes, min_frequency, rng)
    if found is None:
        return None
    lam, shapes = found
    if np.max(op.backward_error(lam, shapes)) > BACKWARD_TOL:
        return None
    return lam, shapes[lay.position], 0


@single_threaded
def modal_analysis(system: RotorSystem, spin: float = 0.0, trial_omega: float | None = None, n_modes: int | None = None,
                   min_frequency: float = 1e-3, method: str = "auto") -> "Modes":
    """Damped modes of the rotor system at a spin speed (state space, Eq. (13)-(17)).

    Parameters
    ----------
    system : RotorSystem
    spin : float
        Spin speed Omega_rpm [rad/s], >= 0.
    trial_omega : float, optional
        Excitation frequency [rad/s] at which frequency-dependent supports are evaluated
        (their complex stiffness K_c(Omega)); required if any support is not viscous.
    n_modes : int, optional
        Return the n_modes lowest positive-frequency modes.
    min_frequency : float
        Damped frequencies below this [rad/s] (rigid-body, overdamped) are dropped.
    method : {'auto', 'dense', 'shift-invert'}
        'dense': every eigenvalue of the (2N, 2N) state matrix (numpy eig), the reference.
        'shift-invert' (needs ``n_modes``): a block Krylov space of the shift-inverted
        state-space pencil, applied through one banded LU of the N x N dynamic stiffness;
        it returns the same modes (to ~1e-10) at a fraction of the cost and falls back to
        dense when it cannot vouch for "the n_modes lowest" (see :data:`TRUST_RATIO`).
        'auto' (default): shift-invert when ``n_modes`` is given and 2 N > AUTO_SHIFT_INVERT.

    Returns
    -------
    Modes

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib.paper import cases
    >>> s = cases.system("commercial", "journal")
    >>> a = modal_analysis(s, 300.0, n_modes=6)
    >>> b = modal_analysis(s, 300.0, n_modes=6, method="dense")
    >>> bool(np.allclose(a.eigenvalues, b.eigenvalues, rtol=1e-9)), a.whirl == b.whirl
    (True, True)
    >>> from rotorlib import rotor_example
    >>> modes = modal_analysis(rotor_example(), spin=300.0, n_modes=4)
    >>> modes.frequency_hz.round(1).tolist(), modes.whirl      # Hz
    ([56.1, 56.9, 196.8, 205.4], ['backward', 'forward', 'backward', 'forward'])

    Notebook: 05_campbell.ipynb
    """
    checks.instance("system", system, RotorSystem)
    spin = _scalar_speed("spin", spin)
    if trial_omega is not None:
        trial_omega = _scalar_speed("trial_omega", trial_omega)
    if n_modes is not None:
        n_modes = checks.integer("n_modes", n_modes, low=1)
    min_frequency = checks.nonnegative_scalar("min_frequency", min_frequency, "rad/s")
    checks.member("method", method, METHODS)
    if method == "shift-invert" and n_modes is None:
        checks.fail("n_modes", "-", "be given with method='shift-invert'", "None",
                    note=" (it computes the lowest n_modes modes)")
    M, C, K = system_matrices(system, spin, trial_omega)
    use_si = method == "shift-invert" or (method == "auto" and n_modes is not None
                                           and 2 * M.shape[0] > AUTO_SHIFT_INVERT)
    _LAST.clear()
    # one mode more than asked, so that a double eigenvalue cut by n_modes gets its whole eigenspace
    found = (_modes_shift_invert(system, M, C, K, n_modes + 1, min_frequency)   # use_si implies n_modes is given
             if use_si and n_modes is not None else None)
    _LAST["method"] = "shift-invert" if found is not None else "dense"
    if found is None:
        found = _dense_kept(M, C, K, min_frequency)
    lam, vec, n_rigid = found
    return _finish(system, spin, lam, vec, n_modes, n_rigid)


_DENSE_KEPT: contextvars.ContextVar = contextvars.ContextVar("rotorlib_modal_dense_kept", default=None)


@contextlib.contextmanager
def _keep_dense():
    """Within this block (of :func:`natural_frequencies_fd`, :func:`crossings`), the dense eig of the same
    (M, C, K, min_frequency), bit for bit, is computed once: Brent's method starts from the trial
    frequencies the auxiliary Campbell has solved already, and the modes crossing in one bracket share
    its ends. LAPACK gives the same bits for the same matrices, so no answer changes."""
    if _DENSE_KEPT.get() is not None:             # nested: the outer block's
        yield
        return
    token = _DENSE_KEPT.set({})
    try:
        yield
    finally:
        _DENSE_KEPT.reset(token)


def _dense_kept(M, C, K, min_frequency):
    """:func:`_modes_dense`, or within :func:`_keep_dense` its result for the same inputs (``_finish``
    reads the arrays and copies what it keeps)."""
    kept = _DENSE_KEPT.get()
    if kept is None:
        return _modes_dense(M, C, K, min_frequency)
    key = _bits.key(M, C, K) + (float(min_frequency),)
    if key not in kept:
        kept[key] = _modes_dense(M, C, K, min_frequency)
    return kept[key]


def mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion |a_i^H b_j|^2 / (|a_i|^2 |b_j|^2) of complex shapes, (n_a, n_b) in [0, 1].

    Parameters
    ----------
    a, b : ndarray (n_dof, n_a), (n_dof, n_b)
        Mode shapes as columns (complex) [-].

    Notebook: 05_campbell.ipynb
    """
    a, b = np.asarray(a), np.asarray(b)
    na = np.sum(np.abs(a) ** 2, axis=0)
    nb = np.sum(np.abs(b) ** 2, axis=0)
    return np.abs(a.conj().T @ b) ** 2 / np.maximum(np.outer(na, nb), 1e-300)


TRACK_EXTRA = 4      #: modes computed beyond n_modes at each spin, so a tracked branch can leave the lowest n
TRACK_MAC_MIN = 0.5  #: below this best score a spin is recomputed with a larger pool
TRACK_DEGENERATE_RTOL = CLUSTER_RTOL  #: frequencies this close (relative) at a spin form a double mode for tracking
MAX_SPINS = 100_000  #: most spin speeds one campbell call accepts (work ~ n_spins modal analyses)


def _orth(X):
    """Orthonormal basis of the columns of X (one column: X / |X|)."""
    if X.shape[1] == 1:
        return X / max(float(np.linalg.norm(X)), 1e-300)
    return np.linalg.qr(X)[0]


def subspace_scores(prev, prev_groups, cur, cur_groups):
    """Shape correlation of tracked branches with new modes that ignores the basis of a degenerate space.

    A branch group g (columns of ``prev`` spanning one eigenspace, orthonormal basis P_g) and a
    cluster h of new modes (orthonormal basis Q_h) score ||Q_h^H P_g||_F^2 / min(d_g, d_h) --
    the mean squared cosine of their principal angles, which is the MAC (:func:`mac`) for two
    single modes. Every column of g gets that score with every column of h, so no choice of
    basis inside a multiple eigenvalue can move an assignment.

    Parameters
    ----------
    prev : ndarray (n, p)
        Shapes of the tracked branches [-].
    prev_groups : list of sequences of int
        Partition of 0..p-1 into eigenspaces.
    cur : ndarray (n, q)
        Shapes of the new modes [-].
    cur_groups : list of sequences of int
        Partition of 0..q-1 into eigenspaces (e.g. :func:`clusters` of the eigenvalues).

    Returns
    -------
    ndarray (p, q)
        Scores in [0, 1].

    Examples
    --------
    >>> import numpy as np
    >>> e = np.eye(3)
    >>> a = e[:, :2] @ np.array([[1.0, 1.0], [0.0, 0.1]])      # a skewed basis of span(e0, e1)
    >>> subspace_scores(a, [[0, 1]], e, [[0], [1], [2]]).round(6).tolist()
    [[1.0, 1.0, 0.0], [1.0, 1.0, 0.0]]

    Notebook: 05_campbell.ipynb
    """
    S = np.zeros((prev.shape[1], cur.shape[1]))
    Qs = [(list(h), _orth(cur[:, list(h)])) for h in cur_groups]
    for g in prev_groups:
        g = list(g)
        P = _orth(prev[:, g])
        for h, Q in Qs:
            S[np.ix_(g, h)] = np.sum(np.abs(Q.conj().T @ P) ** 2) / min(len(g), len(h))
    return S


@single_threaded
def campbell(system: RotorSystem, spins: ArrayLike, n_modes: int = 6, trial_omega: float | None = None,
             track: bool = True, method: str = "auto", progress: bool = False,
             warm: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Campbell diagram: damped natural frequencies [rad/s] against spin, (n_spins, n_modes).

    For viscous supports this is exact; for frequency-dependent supports use
    :func:`campbell_fd`, which finds the crossings of the auxiliary Campbell diagram.

    Parameters
    ----------
    system : RotorSystem
    spins : array_like
        Spin speeds [rad/s], >= 0, at most :data:`MAX_SPINS` of them. Any order: the branches
        are followed in increasing spin and the rows returned in the order given.
    n_modes : int
        Branches [-], >= 1.
    trial_omega : float, optional
        [rad/s], see :func:`modal_analysis`.
    track : bool
        True (default): column j follows one branch -- the j-th lowest mode at the lowest spin --
        across the spins by shape correlation with the previous spin, so that a forward and a
        backward branch keep their columns where they cross (a column's frequency may then
        rise above another's). Degenerate eigenspaces (a double mode at rest, a crossing
        exactly on a grid spin) are compared as subspaces (:func:`subspace_scores`) and given a
        basis fixed by the space (:func:`whirl_basis`), so the result does not depend on the
        basis LAPACK happens to return; the branches of a double mode are ordered by their
        frequencies at the next spin. False: column j is the j-th lowest mode at each spin
        (branches swap columns at crossings).
    method : {'auto', 'dense', 'shift-invert'}
        Eigensolver of :func:`modal_analysis` (first spin, and wherever the warm start fails).
    progress : bool
        Show a progress bar on stderr (tqdm if installed).
    warm : bool
        With ``track``: start each spin from the branches' modes at the previous spins
        (:func:`rotorlib.continuation.warm_modes`: a projected problem plus Newton corrections,
        every pair's backward error <= 1e-12), falling back to the exact ``method`` when a pair
        does not converge, two branches meet, or a shape moves too much. False: the exact
        solver at every spin.

    Returns
    -------
    freqs : ndarray (n_spins, n_modes)
        Damped natural frequencies [rad/s] (NaN where fewer modes exist).
    whirl : ndarray (n_spins, n_modes) of str
        'forward' / 'backward'.

    Examples
    --------
    >>> from rotorlib import rotor_example
    >>> freqs, whirl = campbell(rotor_example(), [0.0, 500.0, 1000.0], n_modes=2)
    >>> (freqs / (2 * np.pi)).round(1).tolist()             # Hz: the pair splits with spin
    [[56.2, 56.8], [56.0, 57.0], [55.7, 57.3]]

    Notebook: 05_campbell.ipynb
    """
    from .progress import progress_bar
    spins = checks.speeds("spins", spins)
    n_modes = checks.integer("n_modes", n_modes, low=1)
    if not isinstance(track, (bool, np.bool_)):
        raise TypeError(f"track must be True or False; got {type(track).__name__}")
    if not isinstance(progress, (bool, np.bool_)):
        checks.fail("progress", None, "be True or False", checks.describe(progress), kind=checks.InputTypeError)
    if len(spins) > MAX_SPINS:
        checks.fail("spins", "rad/s", f"hold at most {MAX_SPINS} speeds (each costs one modal analysis); "
                    "split the range into several calls", f"{len(spins)} speeds")
    if isinstance(system, RotorSystem) and n_modes > 2 * system.n_composed:
        checks.fail("n_modes", "-", f"be at most 2 x {system.n_composed} DOFs", repr(n_modes))
    order = np.argsort(spins, kind="stable")
    out = np.full((len(spins), n_modes), np.nan)
    wh = np.full((len(spins), n_modes), "", dtype=object)
    n_rot = system.rotor.n_dof if isinstance(system, RotorSystem) else None
    prev, prev_groups = None, None
    hist: list[Any] = []                 # (spin, eigenvalues, composed shapes) of the branches at the last two spins
    use_warm = bool(warm) and track and isinstance(system, RotorSystem)
    lay = None
    if use_warm:
        from .response import banded_layout
        lay = banded_layout(system)
    for i in progress_bar(order, progress, "campbell"):
        s = spins[i]
        if use_warm and len(hist) and len(hist[-1][1]) == n_modes:
            got = _warm_row(system, lay, s, trial_omega, hist, prev, n_rot)
            if got is not None:
                lam, X, whirl = got
                out[i], wh[i, :] = lam.imag, whirl
                prev = X[:n_rot]
                prev_groups = [[j] for j in range(n_modes)]
                hist = (hist + [(s, lam, X)])[-2:]
                _LAST_CAMPBELL["warm"] += 1
                continue
        _LAST_CAMPBELL["exact"] += 1
        pool = n_modes + (TRACK_EXTRA if track else 0)
        m = _basis_fixed(system, modal_analysis(system, s, trial_omega=trial_omega, n_modes=pool, method=method))
        if not track or prev is None:
            k = min(n_modes, len(m.eigenvalues))
            out[i, :k] = m.damped_frequency[:k]
            wh[i, :k] = m.whirl[:k]
            if track and k:
                prev = m.shapes[:n_rot, :k]
                prev_groups = [[j for j in r if j < k] for r in clusters(m.eigenvalues)]
                prev_groups = [g for g in prev_groups if g]
                if k < n_modes:          # fewer modes than branches: the rest stay empty
                    prev = np.concatenate([prev, np.zeros((prev.shape[0], n_modes - k), complex)], axis=1)
                    prev_groups += [[j] for j in range(k, n_modes)]
                hist = [(s, m.eigenvalues[:k], m.shapes[:, :k])]
            continue
        target, m = _track_step(system, s, trial_omega, method, m, pool, prev, prev_groups, n_rot)
        shapes = prev.copy()
        for r, c in target.items():
            out[i, r] = m.damped_frequency[c]
            wh[i, r] = m.whirl[c]
            shapes[:, r] = m.shapes[:n_rot, c]
        # the branches' groups at this spin: rows that landed in one degenerate eigenspace
        member = {c: k for k, h in enumerate(clusters(m.eigenvalues)) for c in h}
        by: dict[Any, Any] = {}
        for r in range(n_modes):
            by.setdefault(member[target[r]] if r in target else ("none", r), []).append(r)
        prev, prev_groups = shapes, list(by.values())
        if len(target) == n_modes and all(len(g) == 1 for g in prev_groups):
            cols = [target[r] for r in range(n_modes)]
            hist = (hist + [(s, m.eigenvalues[cols], m.shapes[:, cols])])[-2:]
        else:
            hist = []             # a branch missing or a degenerate space: the next spin is solved exactly
    return out, wh


_PENCILS: dict[int, Any] = {}   #: {id(system): (system, PencilFamily)} of the last systems (one entry kept)
_LAST_CAMPBELL = {"warm": 0, "exact": 0}   #: spins of the last campbell calls solved warm / exactly (diagnostics)


def _warm_row(system, lay, s, trial_omega, hist, prev, n_rot):
    """(eigenvalues, composed shapes, whirl) of the tracked branches at spin s from the last spins, or None."""
    from .continuation import Pencil, PencilFamily, warm_modes
    s1, lam1, X1 = hist[-1]
    pred = lam1
    V = X1
    if len(hist) == 2 and hist[0][0] != s1:
        s0, lam0, X0 = hist[0]
        pred = lam1 + (lam1 - lam0) * (s - s1) / (s1 - s0)     # secant prediction of the eigenvalues
        V = np.column_stack([X1, X0])
    fam = _PENCILS.get(id(system))
    if trial_omega is None and all(getattr(sup, "viscous", False) is True for _, sup in system.supports):
        if fam is None or fam[0] is not system:
            _PENCILS.clear()
            fam = _PENCILS[id(system)] = (system, PencilFamily(system, lay))
        pencil = fam[1].at(s)
    else:
        pencil = Pencil(lay, *system_matrices(system, s, trial_omega))
    got = warm_modes(pencil, pred, V)
    if got is None:
        return None
    lam, X = got
    if any(len(r) > 1 for r in clusters(lam[np.argsort(lam.imag)])) or np.any(lam.imag <= 0):
        return None               # branches meet at this spin: let the exact solver split the space
    idx = np.argmax(np.abs(X[:n_rot]), axis=0)
    X = X / X[idx, np.arange(X.shape[1])]
    if np.min(np.diag(mac(prev, X[:n_rot]))) < TRACK_MAC_MIN:
        return None
    return lam, X, _whirl(system, X)


def _basis_fixed(system, m):
    """``m`` with every degenerate eigenspace in its :func:`whirl_basis` (whatever basis ``m`` came with)."""
    if not isinstance(system, RotorSystem) or all(len(r) == 1 for r in clusters(m.eigenvalues)):
        return m
    shapes = _canonical(system, m.eigenvalues, np.array(m.shapes, dtype=complex))
    return Modes(m.spin, m.eigenvalues, shapes, _whirl(system, shapes))


def _track_step(system, s, trial_omega, method, m, pool, prev, prev_groups, n_rot):
    """{branch row: mode column} of the modes ``m`` at one spin; ``m`` may be recomputed with a larger pool."""
    for attempt in range(2):
        cur_groups = clusters(m.eigenvalues)
        S = subspace_scores(prev, prev_groups, m.shapes[:n_rot], cur_groups)
        rows, cols = linear_sum_assignment(-S)
        if attempt or not len(rows) or S[rows, cols].min() >= TRACK_MAC_MIN or len(m.eigenvalues) < pool:
            break
        m = _basis_fixed(system, modal_analysis(system, s, trial_omega=trial_omega, n_modes=2 * pool, method=method))
    target = dict(zip(rows.tolist(), cols.tolist()))
    # inside a new degenerate eigenspace: the (basis-fixed) modes go to the branches they resemble most
    for h in cur_groups:
        if len(h) < 2:
            continue
        rs = [r for r, c in target.items() if c in h]
        cs = [target[r] for r in rs]
        if len(rs) > 1:
            sub = mac(prev[:, rs], m.shapes[:n_rot, cs])
            a, b = linear_sum_assignment(-sub)
            for x, y in zip(a, b):
                target[rs[x]] = cs[y]
    # branches that were one degenerate eigenspace at the previous spin (e.g. a double mode at rest):
    # their shapes cannot tell them apart, so the lower branch takes the lower frequency
    for g in prev_groups:
        rs = sorted(r for r in g if r in target)
        if len(rs) > 1:
            for r, c in zip(rs, sorted(target[r] for r in rs)):
                target[r] = c
    return target, m


@single_threaded
def auxiliary_campbell(system: RotorSystem, spin: float, trial_omegas: ArrayLike, n_modes: int = 6,
                       method: str = "auto") -> np.ndarray:
    """Auxiliary Campbell (Fig. 5b): damped frequencies [rad/s] with K_c at each trial frequency.

    Returns an array (n_trial, n_modes); a true natural frequency is where a curve crosses
    the line omega = trial omega. ``method`` is the eigensolver of :func:`modal_analysis`.

    Notebook: 05_campbell.ipynb
    """
    trial_omegas = checks.speeds("trial_omegas", trial_omegas, allow_zero=False)
    n_modes = checks.integer("n_modes", n_modes, low=1)
    out = np.full((len(trial_omegas), n_modes), np.nan)
    for i, w in enumerate(trial_omegas):
        m = modal_analysis(system, spin, trial_omega=w, n_modes=n_modes, method=method)
        out[i, :len(m.eigenvalues)] = m.damped_frequency
    return out


def crossings(trial_omegas: ArrayLike, aux: ArrayLike, system: RotorSystem | None = None, spin: float | None = None,
              refine: bool = True, xtol: float = 1e-8) -> list[tuple[int, float]]:
    """True natural frequencies [rad/s] from an auxiliary Campbell: roots of w_i(W) - W.

    Sign changes of w_i(W) - W on the trial grid, refined with Brent's method on the
    modal analysis when ``system`` and ``spin`` are given. Returns a list of (mode index,
    frequency).

    Notebook: 05_campbell.ipynb
    """
    trial_omegas = checks.grid("trial_omegas", trial_omegas, allow_zero=False, increasing=True)
    aux = np.asarray(aux)
    if aux.dtype.kind not in "iuf":   # NaN allowed (modes not found), complex or text is not
        checks.fail("aux", "rad/s", "be an array of real frequencies", checks.describe(aux), kind=checks.InputTypeError)
    aux = aux.astype(float)
    if aux.ndim != 2 or aux.shape[0] != len(trial_omegas):
        checks.fail("aux", "rad/s", f"have shape (n_trial, n_modes) with n_trial = {len(trial_omegas)}", f"{aux.shape}")
    with _keep_dense():
        return _crossings(trial_omegas, aux, system, spin, refine, xtol)


def _crossings(trial_omegas, aux, system, spin, refine, xtol):
    out = []
    for i in range(aux.shape[1]):
        d = aux[:, i] - trial_omegas
        ok = np.isfinite(d)
        for j in np.nonzero(ok[:-1] & ok[1:] & (np.sign(d[:-1]) != np.sign(d[1:])))[0]:
            a, b = trial_omegas[j], trial_omegas[j + 1]
            x = a - d[j] * (b - a) / (d[j + 1] - d[j])
            if refine and system is not None:
                def f(w, i=i):
                    fr = modal_analysis(system, spin, trial_omega=w, n_modes=i + 1).damped_frequency
                    return (fr[i] if len(fr) > i else np.nan) - w
                try:
                    x = brentq(f, a, b, xtol=xtol * b)
                except ValueError:
                    pass
            out.append((i, x))
    return out


@single_threaded
def natural_frequencies_fd(system: RotorSystem, spin: float, max_frequency: float, n_modes: int = 6,
                           n_trial: int = 60) -> np.ndarray:
    """Natural frequencies [rad/s] of a system with frequency-dependent supports at a spin.

    Scans the auxiliary Campbell on ``n_trial`` trial frequencies up to ``max_frequency``
    [rad/s] and refines the crossings. Returns a sorted array.

    Notebook: 05_campbell.ipynb
    """
    n_trial = checks.integer("n_trial", n_trial, low=2)
    max_frequency = checks.positive_scalar("max_frequency", max_frequency, "rad/s",
                                           bounds=(n_trial * checks.MIN_SPEED, checks.MAX_SPEED))
    trial = np.linspace(max_frequency / n_trial, max_frequency, n_trial)
    with _keep_dense():                     # Brent's method starts from the scan's trial frequencies
        aux = auxiliary_campbell(system, spin, trial, n_modes=n_modes)
        return np.sort([x for _, x in crossings(trial, aux, system, spin)])


# ====================================================================== Campbell surface (Fig. 5)
DEGENERATE_RTOL = 1e-6  #: relative gap [-] below which two frequencies count as one repeated pair


@dataclass
class CampbellSurface:
    """Damped frequencies omega_i(spin, trial Omega) of a system with frequency-dependent supports.

    Attributes
    ----------
    spins : ndarray (ns,)
        Spin speeds [rad/s].
    trial_omegas : ndarray (nt,)
        Trial excitation frequencies [rad/s] at which K_c(Omega) is evaluated.
    frequencies : ndarray (ns, nt, n_modes)
        Damped natural frequencies [rad/s] (NaN where fewer modes were found).
    whirl : ndarray (ns, nt, n_modes) of str
        'forward' / 'backward' per mode.

    Notebook: 05_campbell.ipynb
    """

    spins: np.ndarray
    trial_omegas: np.ndarray
    frequencies: np.ndarray
    whirl: np.ndarray


@single_threaded
def campbell_surface(system: RotorSystem, spins: ArrayLike, trial_omegas: ArrayLike,
                     n_modes: int = 8) -> "CampbellSurface":
    """3D Campbell surface: modal analysis (Eq. 13-17) on a grid of spin x trial frequency.

    Every grid point is the ``n_modes`` lowest positive-frequency modes of
    :func:`modal_analysis` (dense) with K_c at the trial frequency: frequencies and whirl labels.
    A system that a quarter turn about the shaft axis leaves unchanged (an axisymmetric rotor on
    isotropic supports, e.g. the didactic rotor on VE supports; checked on M, C and K_c) is solved
    in two halves: the turn's eigenspaces (the backward and the forward circular orbits) split the
    state space of size 2 N exactly into two of size N (:func:`_isotropic_surface_row`), and the
    whirl of a mode is the half it lives in. Each half is solved densely (eigenvalues only) at
    every :data:`SURFACE_ANCHOR_STEP`-th trial frequency and the last; in between its lowest
    modes and a buffer of :data:`SURFACE_POOL_EXTRA` more are followed by Newton's method on
    (K + s C + s^2 M) q = 0 to rounding level, and an interval whose followed modes do not
    arrive on the next anchor's dense set (all of its lowest included), or whose steps fail to
    converge or lose a shape, is solved densely instead. Notebook 05 and
    ``tests/test_campbell_surface.py`` check the result against :func:`modal_analysis` at every
    point. Any other system runs :func:`modal_analysis` at every point.

    Parameters
    ----------
    system : RotorSystem
        With frequency-dependent supports (e.g. the VE support).
    spins : array_like
        Spin speeds Omega_rpm [rad/s], >= 0.
    trial_omegas : array_like
        Trial excitation frequencies Omega [rad/s], > 0.
    n_modes : int
        Lowest positive-frequency modes kept [-], >= 1.

    Returns
    -------
    CampbellSurface
        Cost: len(spins) * len(trial_omegas) modal analyses (~20 ms each for 76 DOFs), or
        about 1/6 of that for an isotropic system (Fig. 5's 13 x 36 grid: ~2 s instead of 13 s).
        A mode that moves no rotor translation has no whirl; its label is its half's.

    Examples
    --------
    >>> from rotorlib.paper import cases
    >>> s = cases.system("didactic", "ve", design=(0.01, 0.01, 5.0))
    >>> surf = campbell_surface(s, [0.0, 300.0], [100.0, 400.0], n_modes=4)
    >>> m = modal_analysis(s, 300.0, trial_omega=400.0, n_modes=4, method="dense")
    >>> bool(np.allclose(surf.frequencies[1, 1], m.damped_frequency, rtol=1e-9)), list(surf.whirl[1, 1]) == m.whirl
    (True, True)
    >>> list(surf.whirl[0, 0])            # at rest: each pair is one backward and one forward orbit
    ['backward', 'forward', 'backward', 'forward']

    Notebook: 05_campbell.ipynb
    """
    spins = checks.speeds("spins", spins)
    trial = checks.speeds("trial_omegas", trial_omegas, allow_zero=False)
    n_modes = checks.integer("n_modes", n_modes, low=1)
    checks.instance("system", system, RotorSystem)
    freqs = np.full((len(spins), len(trial), n_modes), np.nan)
    whirl = np.full(freqs.shape, "", dtype=object)
    pairs = _quarter_turn_pairs(system)
    for i, s in enumerate(spins):
        row = None
        if pairs is not None:
            Mc, Gc, Kc = system.composed_matrices(trial, spin=np.array([s]))
            row = _isotropic_surface_row(pairs, Mc, s * Gc.astype(complex), Kc, trial, n_modes)
        if row is not None:
            freqs[i], whirl[i] = row
            continue
        for j, w in enumerate(trial):
            m = modal_analysis(system, s, trial_omega=w, n_modes=n_modes)
            k = len(m.eigenvalues)
            freqs[i, j, :k] = m.damped_frequency
            whirl[i, j, :k] = m.whirl
    return CampbellSurface(spins, trial, freqs, whirl)


ISOTROPY_RTOL = 1e-12   #: relative defect [-] of M, C, K under a quarter turn below which the split solver is used


def _quarter_turn_pairs(system):
    """DOF pairs (a, b) that a quarter turn about the shaft axis maps into each other, or None.

    The turn R takes q_a -> q_b and q_b -> -q_a for every pair: the rotor's (u, w) and
    (theta, psi) at each node and the (x, z) of each internal mass (all composed DOFs, each once).
    The second candidate pairs (u, w) with (psi, theta), for a rotation sign convention with
    psi = -du/dy; :func:`_split` decides which (if any) the system's matrices commute with.
    """
    r = system.rotor
    inner = [d for idof in system.internal_dofs for d in np.asarray(idof, dtype=int).reshape(-1, 2)]
    out = []
    for rot in ((2, 3), (3, 2)):
        a, b = [], []
        for node in range(r.n_nodes):
            d = r.node_dofs(node)
            a += [d[0], d[rot[0]]]
            b += [d[1], d[rot[1]]]
        a += [int(x) for x, _ in inner]
        b += [int(z) for _, z in inner]
        a, b = np.array(a, dtype=int), np.array(b, dtype=int)
        if np.array_equal(np.sort(np.concatenate([a, b])), np.arange(system.n_composed)):
            out.append((a, b))
    return out or None


def _split(pair, X):
    """The halves of X (..., N, N) on the quarter turn's eigenspaces, or None if X does not commute with it.

    With T_+- columns (e_a -+ i e_b) / sqrt(2) (R T_+- = +-i T_+-), T^H X T = (X_aa + X_bb) / 2 +- i (X_ba - X_ab) / 2;
    X commutes with R (and the two halves hold all of X) when X_aa = X_bb and X_ab = -X_ba to
    :data:`ISOTROPY_RTOL` (relative to max |X|). Returns (X on the +i space, X on the -i space).
    """
    a, b = pair
    scale = max(float(np.abs(X).max()), 1e-300)
    Xaa, Xbb = X[..., a[:, None], a], X[..., b[:, None], b]
    Xab, Xba = X[..., a[:, None], b], X[..., b[:, None], a]
    if max(float(np.abs(Xaa - Xbb).max()), float(np.abs(Xab + Xba).max())) > ISOTROPY_RTOL * scale:
        return None
    P, Q = 0.5 * (Xaa + Xbb), 0.5j * (Xba - Xab)
    return P + Q, P - Q


SURFACE_ANCHOR_STEP = 6     #: every 6th trial frequency (and the last) of a spin is solved densely; the rest are continued
SURFACE_POOL_EXTRA = 2      #: modes continued in each half beyond n_modes (a buffer no outside mode can cross unseen)
SURFACE_NEWTON_TOL = 1e-13  #: backward error ||Z(s) q||_1 / ((|K| + |s||C| + |s|^2|M|) ||q||_1) of a continued mode
SURFACE_NEWTON_STEP = 1e-11  #: relative size of the last Newton step of a continued eigenvalue
SURFACE_NEWTON_FLOOR = 1e-15  #: ... or a backward error at rounding level (the eigenvalue as exact as it gets)
SURFACE_NEWTON_LOOSE = 1e-9  #: ... or a backward error this small before a step whose quadratic rate leaves
SURFACE_NEWTON_LEFT = 1e-14  #: ... an estimated relative error below this
SURFACE_NEWTON_MAX = 8      #: Newton steps of a continued mode before its interval is solved densely
SURFACE_MAC_MIN = 0.9       #: a continued shape must keep this MAC with its predecessor
SURFACE_SECANT = 3          #: points of the polynomial that predicts a continued mode from the previous steps
SURFACE_MATCH_RTOL = 1e-8   #: a continued eigenvalue and a dense one this close (relative) are one mode


class _Half:
    """One half (an eigenspace of the quarter turn) of the composed system at one spin: M, C (n, n), K (nt, n, n)."""

    def __init__(self, M, C, K, min_frequency, rigid_tol):
        self.M, self.C, self.K = M, C, K
        self.min_frequency, self.rigid_tol = min_frequency, rigid_tol
        self.nM, self.nC = (float(np.abs(X).sum(axis=0).max()) for X in (M, C))
        self.nK = np.abs(K).sum(axis=1).max(axis=1)

    def dense(self, js):
        """The modes kept at trial points js: eigenvalues of the half's (2n, 2n) state matrix as
        :func:`_modes_dense` forms it, rigid-body zeros and wd <= min_frequency left out, sorted by wd."""
        n = self.M.shape[0]
        Minv = np.linalg.inv(self.M)
        A = np.zeros((len(js), 2 * n, 2 * n), dtype=complex)
        A[:, :n, n:] = np.eye(n)
        A[:, n:, :n] = -Minv @ self.K[js]
        A[:, n:, n:] = -Minv @ self.C
        out = []
        for j, lam in zip(js, np.linalg.eigvals(A)):
            lam = lam[(lam.imag > self.min_frequency) & ~(np.abs(lam) <= self.rigid_tol[j])]
            out.append(lam[np.argsort(lam.imag, kind="stable")])
        return out

    def newton(self, j, lam, X, c):
        """Newton's method (nonlinear inverse iteration) on Z(s) x = 0, c^H x = 1, at trial point j for every
        column, from the eigenvalues lam (p,) and shapes X (n, p). Stops when every step is below
        SURFACE_NEWTON_STEP (relative; quadratic convergence leaves an error ~ its square) at a point whose
        backward error is <= SURFACE_NEWTON_TOL; returns (lam, X with c^H x = 1), or None."""
        M, C, K = self.M, self.C, self.K[j]
        x, last = X, None
        for _ in range(SURFACE_NEWTON_MAX):
            Z = K[None] + lam[:, None, None] * C[None] + (lam ** 2)[:, None, None] * M[None]
            R = np.einsum("pij,jp->ip", Z, x)
            a = np.abs(lam)
            be = np.abs(R).sum(axis=0) / ((self.nK[j] + a * self.nC + a * a * self.nM) * np.abs(x).sum(axis=0))
            dZx = C @ x + 2 * lam * (M @ x)
            try:
                u = np.linalg.solve(Z, dZx.T[:, :, None])[:, :, 0].T
            except np.linalg.LinAlgError:
                return None
            cu = np.sum(c.conj() * u, axis=0)
            if not np.all(np.isfinite(u)) or np.any(cu == 0):
                return None
            step = np.abs(1.0 / cu) / np.maximum(np.abs(lam), 1e-300)
            lam, x = lam - 1.0 / cu, u / cu
            ok = (be <= SURFACE_NEWTON_FLOOR) | ((be <= SURFACE_NEWTON_TOL) & (step <= SURFACE_NEWTON_STEP))
            if last is not None:
                # quadratic convergence: the error left after a step d is ~ (d / d_prev^2) d^2
                left = step ** 3 / np.maximum(last, 1e-300) ** 2
                ok |= (be <= SURFACE_NEWTON_LOOSE) & (left <= SURFACE_NEWTON_LEFT) & (step < 1e-3 * last)
            if np.all(ok):
                return lam, x
            last = step
        return None

    def seed(self, j, lam):
        """Unit shapes (n, p) of the (exact, dense) eigenvalues lam at trial point j: one inverse iteration from a
        fixed start, then Newton; or None."""
        n = self.M.shape[0]
        x0 = np.exp(2j * np.pi * np.arange(n) / (n + 0.5))        # a fixed, deterministic start vector
        a = np.abs(lam)
        Z = self.K[j][None] + lam[:, None, None] * self.C[None] + (lam ** 2)[:, None, None] * self.M[None]
        Z = Z + np.eye(n)[None] * (1e-14 * (self.nK[j] + a * self.nC + a * a * self.nM))[:, None, None]
        u = np.linalg.solve(Z, np.broadcast_to(x0, (len(lam), n))[:, :, None])[:, :, 0].T
        u = u / np.linalg.norm(u, axis=0)
        got = self.newton(j, lam, u, u)
        return None if got is None else got[1] / np.linalg.norm(got[1], axis=0)


def _match(cont, dense):
    """Index of the dense eigenvalue each continued one is (relative distance <= SURFACE_MATCH_RTOL), or None."""
    if not len(dense):
        return None if len(cont) else np.zeros(0, dtype=int)
    d = np.abs(cont[:, None] - dense[None, :]) / np.abs(dense)[None, :]
    idx = np.argmin(d, axis=1)
    if np.any(d[np.arange(len(cont)), idx] > SURFACE_MATCH_RTOL) or len(set(idx.tolist())) < len(idx):
        return None
    return idx


def _continue_half(half, order, anchors, dense, limit):
    """The kept modes of one half at every trial point (in ``order``, increasing trial frequency).

    ``dense`` holds the half's modes at the anchors (:meth:`_Half.dense`), ``limit`` the wd [rad/s] of the
    n_modes-th mode of both halves together there. From each anchor the half's modes up to its limit and
    SURFACE_POOL_EXTRA more (the pool) are followed by Newton's method (:meth:`_Half.newton`) from a secant
    prediction of eigenvalue and shape to the next anchor. An interval is accepted when every step
    converged, kept each shape (MAC >= SURFACE_MAC_MIN with the previous step) and no two modes met, and
    the followed modes arrive at the next anchor on distinct dense eigenvalues that include all of the
    half's modes up to that anchor's limit; otherwise its points are solved densely.

    Returns (list of eigenvalue arrays sorted by wd, list of the pool's top wd [rad/s] at each continued
    point -- the merged n_modes must stay below it -- or None where every mode of the half was followed
    or the point is dense).
    """
    nt = len(order)
    out, top = [None] * nt, [None] * nt
    for a in anchors:
        out[a] = dense[a]
    known, hist = {}, []                   # dense index at the current anchor -> unit shape; secant history
    for a, b in zip(anchors[:-1], anchors[1:]):
        inner = list(range(a + 1, b))
        pool = min(int(np.sum(dense[a].imag <= limit[a])) + SURFACE_POOL_EXTRA, len(dense[a]))
        got = None
        if pool and inner:
            new = [i for i in range(pool) if i not in known]
            if new:
                hist = []
            X0 = np.zeros((half.M.shape[0], pool), dtype=complex)
            for i in range(pool):
                if i in known:
                    X0[:, i] = known[i]
            seeded = half.seed(order[a], dense[a][new]) if new else np.zeros((half.M.shape[0], 0))
            if seeded is not None:
                X0[:, new] = seeded
                hist = [(w, lam[:pool], X[:, :pool]) for w, lam, X in hist] if hist and hist[-1][1].shape[0] >= pool \
                    else []
                got = _follow(half, order, dense[a][:pool], X0, a, b, hist)
        known, ok = {}, got is not None
        if ok:
            steps, hist = got
            lam_b, X_b = steps[b]
            idx = _match(lam_b, dense[b])
            need = int(np.sum(dense[b].imag <= limit[b]))
            ok = idx is not None and set(range(need)) <= set(idx.tolist())
        if ok:
            known = {int(i): X_b[:, c] / np.linalg.norm(X_b[:, c]) for c, i in enumerate(idx)}
            if not np.array_equal(idx, np.arange(len(idx))):
                hist = []                        # the pool at b is not the followed set in order: restart the secant
            for k in inner:
                lam = steps[k][0]
                out[k] = lam[np.argsort(lam.imag, kind="stable")]
                top[k] = float(out[k][-1].imag) if len(dense[a]) > pool else None
        else:
            hist = []
            if inner:
                out[a + 1:b] = half.dense([order[k] for k in inner])
                half.fallbacks += len(inner)
    return out, top


def _follow(half, order, lam0, X0, a, b, hist):
    """({step: (eigenvalues, shapes)}, secant history) of the modes (lam0, unit shapes X0), exact at anchor
    step a, followed to steps a+1..b from the history [(trial [rad/s], eigenvalues, shapes)] (at most the
    two previous steps, the last one at a); or None."""
    omega = half.omega
    lam, X = lam0, X0
    c = X0                                                        # the normalisation c^H x = 1 of the interval
    if len(hist) >= 2:                                            # carried over from the previous interval
        hist = [(w, l_, x_ / np.sum(c.conj() * x_, axis=0)) for w, l_, x_ in hist]
        hist[-1] = (omega[order[a]], lam0, X0)
    else:
        hist = [(omega[order[a]], lam, X)]
    got = {}
    for k in range(a + 1, b + 1):
        w = omega[order[k]]
        ws = [h[0] for h in hist]                                 # Lagrange extrapolation through the history
        wt = [np.prod([(w - ws[m]) / (ws[i] - ws[m]) for m in range(len(ws)) if m != i]) for i in range(len(ws))]
        pred = sum(f * h[1] for f, h in zip(wt, hist))
        xp = sum(f * h[2] for f, h in zip(wt, hist))
        new = half.newton(order[k], pred, xp, c)
        if new is None:
            return None
        lam_k, X_k = new
        unit_prev, unit = X / np.linalg.norm(X, axis=0), X_k / np.linalg.norm(X_k, axis=0)
        mac_ = np.abs(np.sum(unit_prev.conj() * unit, axis=0)) ** 2
        if np.any(mac_ < SURFACE_MAC_MIN) or np.any(lam_k.imag <= half.min_frequency) \
                or np.any(np.abs(lam_k) <= half.rigid_tol[order[k]]):
            return None
        close = np.abs(lam_k[:, None] - lam_k[None, :]) <= SURFACE_MATCH_RTOL * np.abs(lam_k)[:, None]
        np.fill_diagonal(close, False)
        if close.any():
            return None
        got[k], lam, X = (lam_k, X_k), lam_k, X_k
        hist = (hist + [(w, lam_k, X_k)])[-SURFACE_SECANT:]
    return got, hist


def _isotropic_surface_row(pairs, M, C, K, trial, n_modes, min_frequency=1e-3):
    """One spin's row of :func:`campbell_surface` for a system invariant under a quarter turn, or None.

    (K + s C + s^2 M) q = 0 with M, C, K commuting with the turn R splits into the same problem
    on R's eigenspaces: q = T_+ y (R q = i q) or q = T_- y. On T_+ each rotor node moves as
    u = y / sqrt(2), w = -i y / sqrt(2), so |w + i u| = 0: a backward circular orbit when
    wd > 0 (``_whirl``'s forward share is exactly zero); on T_- a forward one. The modes of the
    composed system are those of the two halves together (:func:`_continue_half` on each: dense
    eigenvalues of the half's (N, N) state matrix at every :data:`SURFACE_ANCHOR_STEP`-th trial
    frequency, Newton continuation between), merged and sorted by wd; inside a degenerate eigenspace
    (:func:`clusters`, e.g. each pair at rest) the backward mode comes first, as
    :func:`whirl_basis` orders it in :func:`modal_analysis`.

    Parameters: pairs from :func:`_quarter_turn_pairs`; M (N, N), C (N, N), K (nt, N, N) on the
    composed DOFs [kg, N s/m, N/m] (the composed system at one spin and the trial frequencies
    ``trial`` [rad/s]). Returns (freqs (nt, n_modes) [rad/s], whirl (nt, n_modes)), or None when no
    candidate turn commutes with M, C and K.
    """
    for pair in pairs:
        got = [_split(pair, X) for X in (M, C, K)]
        if all(g is not None for g in got):
            break
    else:
        return None
    nt = K.shape[0]
    rigid_tol = np.array([rigid_tolerance(M, K[j]) for j in range(nt)])
    order = np.argsort(trial, kind="stable")
    anchors = sorted(set(range(0, nt, SURFACE_ANCHOR_STEP)) | {nt - 1})
    if np.any(np.diff(np.asarray(trial, dtype=float)[order]) <= 0):
        anchors = list(range(nt))                                 # a repeated trial frequency: every point dense
    halves, dense = [], []
    for h in range(2):                                          # 0: the +i space (backward), 1: the -i space (forward)
        half = _Half(got[0][h], got[1][h], got[2][h], min_frequency, rigid_tol)
        half.omega, half.fallbacks = np.asarray(trial, dtype=float), 0
        halves.append(half)
        dense.append(dict(zip(anchors, half.dense([order[a] for a in anchors]))))
    limit = {}
    for a in anchors:
        both = np.sort(np.concatenate([dense[0][a].imag, dense[1][a].imag]))
        limit[a] = float(both[n_modes - 1]) if len(both) >= n_modes else np.inf
    per, tops = [], []
    for h in range(2):
        res, top = _continue_half(halves[h], order, anchors, dense[h], limit)
        lam, tp = [None] * nt, [None] * nt
        for k, j in enumerate(order):
            lam[j], tp[j] = res[k], top[k]
        per.append(lam), tops.append(tp)
    freqs = np.full((nt, n_modes), np.nan)
    whirl = np.full((nt, n_modes), "", dtype=object)
    for j in range(nt):
        for attempt in range(2):
            lj = np.concatenate([per[0][j], per[1][j]])
            wj = np.array(["backward"] * len(per[0][j]) + ["forward"] * len(per[1][j]), dtype=object)
            o = np.argsort(lj.imag, kind="stable")
            lj, wj = lj[o], wj[o]
            k = min(n_modes, len(lj))
            # a continued half vouches only for modes below the top of its followed pool
            if attempt or not any(t[j] is not None and (k < n_modes or lj[k - 1].imag >= t[j]) for t in tops):
                break
            for h in range(2):
                per[h][j] = halves[h].dense([j])[0]
                halves[h].fallbacks += 1
        for r in clusters(lj):
            if len(r) > 1:                                      # backward first inside a degenerate eigenspace
                sl = slice(r.start, r.stop)
                wj[sl] = sorted(wj[sl], key=lambda w: w != "backward")
        freqs[j, :k] = lj.imag[:k]
        whirl[j, :k] = wj[:k]
    _LAST_SURFACE["fallbacks"] += sum(h.fallbacks for h in halves)
    return freqs, whirl


_LAST_SURFACE = {"fallbacks": 0}   #: trial points of the last campbell_surface calls re-solved densely (diagnostics)


def surface_crossings(surface: "CampbellSurface", system: RotorSystem | None = None,
                      refine: bool = False) -> list[tuple[Any, ...]]:
    """Natural frequencies (crossings omega_i(Omega) = Omega) at every spin of a surface.

    Parameters
    ----------
    surface : CampbellSurface
    system : RotorSystem, optional
        Needed only with ``refine=True`` (Brent's method on the modal analysis, slower).
    refine : bool
        False: linear interpolation of omega_i(Omega) - Omega between trial points.

    Returns
    -------
    list of (spin [rad/s], mode index, frequency [rad/s], whirl) tuples.

    Notebook: 05_campbell.ipynb
    """
    out: list[tuple[Any, ...]] = []
    for i, s in enumerate(surface.spins):
        pts = []
        for mode, x in crossings(surface.trial_omegas, surface.frequencies[i], system=system, spin=s,
                                 refine=refine and system is not None):
            j = int(np.argmin(np.abs(surface.trial_omegas - x)))
            pts.append([float(s), int(mode), float(x), surface.whirl[i, j, mode]])
        out.extend(tuple(p) for p in split_degenerate(pts))
    return out


def split_degenerate(pts, rtol=DEGENERATE_RTOL):
    """Crossing points [spin, mode, frequency, whirl] sorted by frequency, a repeated pair labelled
    one backward and one forward mode.

    At zero spin the two whirl directions of a mode have the same frequency and the
    eigensolver returns an arbitrary combination of them, so its whirl label means nothing.

    Notebook: 05_campbell.ipynb
    """
    pts = sorted(pts, key=lambda p: p[2])
    k = 0
    while k + 1 < len(pts):
        if abs(pts[k + 1][2] - pts[k][2]) <= rtol * abs(pts[k][2]):
            pts[k][3], pts[k + 1][3] = "backward", "forward"
            k += 2
        else:
            k += 1
    return pts
