"""Modes at a new spin speed warm-started from the modes at the previous one (Campbell continuation).

A Campbell diagram follows a few branches over many closely spaced spins. Solving each spin from
scratch (dense eig of the 2N state matrix, or a Krylov space large enough to vouch for "the
lowest n") costs far more than the branches need: the modes at the next spin are small
perturbations of the previous ones. :func:`warm_modes` projects the quadratic eigenproblem
(K + s C + s^2 M) q = 0 (Eq. (11)-(17)) on the span of the previous modes, expands that space
with one Newton (Rayleigh-quotient) direction per unconverged mode,
t = Z(theta)^-1 (C + 2 theta M) u with Z(s) = K + s C + s^2 M (one banded solve each), and
repeats until every wanted Ritz pair has a backward error below :data:`WARM_TOL`. It returns
None -- and :func:`rotorlib.modal.campbell` falls back to the exact solver -- when a pair does
not converge within :data:`WARM_ITERATIONS` expansions, or two pairs converge to one mode.

Notebook: 05_campbell.ipynb
"""
import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
from scipy.optimize import linear_sum_assignment

WARM_TOL = 1e-12        #: backward error ||Z(s) q||_1 / ((|K| + |s||C| + |s|^2|M|) ||q||_1) of an accepted pair
WARM_ITERATIONS = 4     #: subspace expansions before giving up (the exact solver takes over)
WARM_DISTINCT = 1e-7    #: two accepted eigenvalues closer than this (relative) with parallel shapes: refused

_zgbsv = sla.get_lapack_funcs("gbsv", dtype=complex)


def _band(layout, X):
    """LAPACK band storage (3 b + 1, N) of a dense (N, N) matrix in the layout's banded order."""
    N, b = X.shape[0], layout.bandwidth
    Xp = np.asarray(X)[np.ix_(layout.order, layout.order)]
    ab = np.zeros((3 * b + 1, N), dtype=complex)
    for d in range(-b, b + 1):            # ab[2b + i - j, j] = X[i, j]
        diag = np.diagonal(Xp, -d)
        if d >= 0:
            ab[2 * b + d, :N - d] = diag
        else:
            ab[2 * b + d, -d:] = diag
    return ab


class PencilFamily:
    """Pencils of a system with viscous supports at any spin, assembled from parts built once.

    K(spin) = K_rotor + supports' K_s(spin), C(spin) = spin G + supports' C_s(spin), M constant
    (:func:`rotorlib.modal.system_matrices`): the rotor's matrices are converted to sparse and band
    storage once, and each spin only adds the supports' 2 x 2 blocks.

    Parameters
    ----------
    system : RotorSystem
        Every support viscous (``support.viscous``).
    layout : rotorlib.response.BandedLayout

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib import rotor_example
    >>> from rotorlib.modal import system_matrices
    >>> from rotorlib.response import banded_layout
    >>> s = rotor_example()
    >>> P = PencilFamily(s, banded_layout(s)).at(300.0)
    >>> M, C, K = system_matrices(s, 300.0)
    >>> bool(abs(P.K - K).max() == 0 and abs(P.C - C).max() < 1e-12 * abs(C).max())
    True

    Notebook: 05_campbell.ipynb
    """

    def __init__(self, system, layout):
        r = system.rotor
        self.system, self.layout = system, layout
        self.M = sp.csr_array(r.M.astype(complex))
        self.K0 = sp.csr_array(r.K.astype(complex))
        self.G = sp.csr_array(r.G.astype(complex))
        self.bM, self.bK0, self.bG = (_band(layout, X) for X in (r.M, r.K, r.G))
        self.nM = float(abs(self.M).sum(axis=0).max())
        b = layout.bandwidth
        self._nodes = []
        for node, _ in system.supports:
            d = r.translation_dofs(node)
            pi, pj = layout.position[d][:, None], layout.position[d][None, :]
            self._nodes.append((np.repeat(d, 2), np.tile(d, 2), (2 * b + pi - pj).ravel(), np.broadcast_to(pj, (2, 2)).ravel()))

    def at(self, spin):
        """The :class:`Pencil` at ``spin`` [rad/s]."""
        P = Pencil.__new__(Pencil)
        P.layout, P.N, P.b = self.layout, self.M.shape[0], self.layout.bandwidth
        bK, bC = self.bK0.copy(), spin * self.bG
        ri, ci, vk, vc = [], [], [], []
        for (node, sup), (i, j, br, bc) in zip(self.system.supports, self._nodes):
            Ks, Cs = sup.kc(spin)
            Ks, Cs = np.asarray(Ks, dtype=complex).ravel(), np.asarray(Cs, dtype=complex).ravel()
            np.add.at(bK, (br, bc), Ks)
            np.add.at(bC, (br, bc), Cs)
            ri.append(i), ci.append(j), vk.append(Ks), vc.append(Cs)
        N = P.N
        if ri:
            ri, ci = np.concatenate(ri), np.concatenate(ci)
            P.K = self.K0 + sp.csr_array((np.concatenate(vk), (ri, ci)), shape=(N, N))
            P.C = spin * self.G + sp.csr_array((np.concatenate(vc), (ri, ci)), shape=(N, N))
        else:
            P.K, P.C = self.K0, spin * self.G
        P.M = self.M
        P.norms = (self.nM, float(abs(P.C).sum(axis=0).max()), float(abs(P.K).sum(axis=0).max()))
        P._bands = [self.bM, bC, bK]
        return P


class Pencil:
    """K + s C + s^2 M of a system at one spin, as sparse matrices and banded storage.

    Parameters
    ----------
    layout : rotorlib.response.BandedLayout
        DOF order that keeps the matrices banded.
    M, C, K : ndarray (N, N)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices on the composed DOFs
        (:func:`rotorlib.modal.system_matrices`).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib import rotor_example
    >>> from rotorlib.modal import system_matrices
    >>> from rotorlib.response import banded_layout
    >>> s = rotor_example()
    >>> P = Pencil(banded_layout(s), *system_matrices(s, 300.0))
    >>> x = np.ones(s.n_composed)
    >>> M, C, K = system_matrices(s, 300.0)
    >>> bool(np.allclose(P.solve(2j, (K + 2j * C - 4 * M) @ x), x))
    True

    Notebook: 05_campbell.ipynb
    """

    def __init__(self, layout, M, C, K):
        self.layout = layout
        self.N = M.shape[0]
        self.b = layout.bandwidth
        self.M, self.C, self.K = (sp.csr_array(np.asarray(X, dtype=complex)) for X in (M, C, K))
        self.norms = tuple(float(abs(X).sum(axis=0).max()) for X in (self.M, self.C, self.K))
        self._bands = [_band(layout, X) for X in (M, C, K)]

    def solve(self, s, rhs):
        """Z(s)^-1 rhs for one complex s [1/s]; rhs (N,) or (N, k) on the composed DOFs."""
        bM, bC, bK = self._bands
        ab = bK + s * bC + (s * s) * bM
        pos = self.layout.position
        _, _, x, info = _zgbsv(self.b, self.b, ab, np.asarray(rhs, dtype=complex)[self.layout.order],
                               overwrite_ab=True, overwrite_b=False)
        if info != 0:
            return None
        return x[pos]

    def backward_error(self, lam, Q):
        """Normwise backward error of the pairs (lam_j, Q[:, j]) [-]."""
        R = self.K @ Q + (self.C @ Q) * lam + (self.M @ Q) * lam ** 2
        nM, nC, nK = self.norms
        a = np.abs(lam)
        return np.abs(R).sum(axis=0) / ((nK + a * nC + a * a * nM) * np.abs(Q).sum(axis=0))


def _ritz(P, Q):
    """Eigenpairs (theta, vectors on the composed DOFs) of the QEP projected on span(Q), Q orthonormal."""
    Kp = Q.conj().T @ (P.K @ Q)
    Cp = Q.conj().T @ (P.C @ Q)
    Mp = Q.conj().T @ (P.M @ Q)
    m = Q.shape[1]
    A = np.zeros((2 * m, 2 * m), dtype=complex)
    A[:m, m:] = np.eye(m)
    try:
        Minv = np.linalg.inv(Mp)
    except np.linalg.LinAlgError:
        return None, None
    A[m:, :m] = -Minv @ Kp
    A[m:, m:] = -Minv @ Cp
    theta, Y = np.linalg.eig(A)
    return theta, Q @ Y[:m]


def warm_modes(pencil, prev_lam, prev_shapes, tol=WARM_TOL, max_iter=WARM_ITERATIONS):
    """The continuations of the modes (prev_lam, prev_shapes) at the pencil's spin, or None.

    Parameters
    ----------
    pencil : Pencil
        K + s C + s^2 M at the new spin.
    prev_lam : ndarray (p,)
        Eigenvalues [1/s] at the previous spin (or a prediction of the new ones), Im > 0.
    prev_shapes : ndarray (N, p)
        Their shapes on the composed DOFs [-].
    tol : float
        Backward error [-] every returned pair must reach.
    max_iter : int
        Subspace expansions [-] before giving up.

    Returns
    -------
    (lam (p,), shapes (N, p)) with column j the continuation of mode j, or None (not converged,
    or two modes converged to one: use an exact solver).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib import rotor_example
    >>> from rotorlib.modal import modal_analysis, system_matrices
    >>> from rotorlib.response import banded_layout
    >>> s = rotor_example()
    >>> m0 = modal_analysis(s, 300.0, n_modes=4, method="dense")
    >>> lam, shapes = warm_modes(Pencil(banded_layout(s), *system_matrices(s, 320.0)), m0.eigenvalues, m0.shapes)
    >>> exact = modal_analysis(s, 320.0, n_modes=4, method="dense").eigenvalues
    >>> bool(np.allclose(lam, exact, rtol=1e-10))
    True

    Notebook: 05_campbell.ipynb
    """
    prev_lam = np.asarray(prev_lam, dtype=complex)
    V = np.asarray(prev_shapes, dtype=complex)
    p = len(prev_lam)
    if p == 0:
        return None
    scale = np.maximum(np.abs(prev_lam), 1e-300)
    for _ in range(max_iter + 1):
        Q = np.linalg.qr(V)[0]
        theta, U = _ritz(pencil, Q)
        if theta is None:
            return None
        cand = np.nonzero(theta.imag > 0)[0]
        if len(cand) < p:
            return None
        # each previous mode takes the Ritz value nearest to it (relative distance)
        D = np.abs(theta[cand][None, :] - prev_lam[:, None]) / scale[:, None]
        rows, cols = linear_sum_assignment(D)
        pick = cand[cols[np.argsort(rows)]]
        lam, X = theta[pick], U[:, pick]
        X = X / np.linalg.norm(X, axis=0)
        be = pencil.backward_error(lam, X)
        bad = np.nonzero(~(be <= tol))[0]
        if not len(bad):
            # refuse two columns converged to one mode
            G = np.abs(X.conj().T @ X)
            close = np.abs(lam[:, None] - lam[None, :]) <= WARM_DISTINCT * np.abs(lam)[:, None]
            np.fill_diagonal(close, False)
            if np.any(close & (G > 0.99)):
                return None
            return lam, X
        T = []
        for j in bad:                              # Newton direction of each unconverged pair
            t = pencil.solve(lam[j], (pencil.C @ X[:, j]) + 2 * lam[j] * (pencil.M @ X[:, j]))
            if t is None or not np.all(np.isfinite(t)):
                return None
            T.append(t / np.linalg.norm(t))
        V = np.column_stack([Q] + T)
        if V.shape[1] > pencil.N // 2:
            return None
    return None
