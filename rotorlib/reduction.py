"""Craig-Bampton reduction of a structural model: boundary DOFs kept physical, the rest in modes.

For M q'' + K q = f with the DOFs split into boundary b (kept) and interior i (reduced),

    q = T p,   T = [[I, 0], [Psi, Phi]] (rows b, i),   Psi = -K_ii^-1 K_ib,   K_ii Phi = M_ii Phi diag(w^2),

Psi are the static constraint modes (the interior's static answer to a unit boundary displacement)
and Phi the lowest ``n_modes`` fixed-interface modes (boundary clamped). Forces on boundary DOFs
and the static response to them are exact; the truncation error is that of the interior's
dynamics above the highest mode kept. Every matrix of the model is projected, T^T X T; the
gyroscopic and damping matrices, the supports and the journal films stay exact on the boundary.

Used by :func:`rotorlib.time_response` (``n_modes=``) with the boundary = the supports' shaft
nodes (translations), the support masses and the unbalance nodes.

Notebook: 15_run_up.ipynb
"""
import numpy as np
import scipy.linalg as sla

from . import checks


def craig_bampton(M, K, boundary, n_modes: int) -> np.ndarray:
    """Craig-Bampton basis T (n, n_b + n_modes): q = T p, p = (boundary DOFs, modal amplitudes).

    Parameters
    ----------
    M, K : ndarray (n, n)
        Mass [kg] and stiffness [N/m] matrices (symmetric; K's interior block positive definite:
        the boundary must hold the interior, e.g. two supports on a shaft).
    boundary : sequence of int
        DOFs kept physical, each in [0, n).
    n_modes : int
        Fixed-interface modes kept, in [0, number of interior DOFs].

    Returns
    -------
    ndarray (n, n_b + n_modes)
        Columns: one per boundary DOF (in the order of ``boundary``, duplicates removed), then the
        modes in rising frequency, each scaled to a largest entry of +1 (so a modal
        amplitude is in the units of the DOFs it moves most).

    Examples
    --------
    A spring-mass chain fixed at the far end, one boundary DOF: with every interior mode kept the
    basis is complete and the reduced eigenvalues are the full ones; with one mode the lowest
    eigenvalue is close from above.

    >>> import numpy as np
    >>> n = 6
    >>> K = 2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1)
    >>> M = np.eye(n)
    >>> T = craig_bampton(M, K, [0], n - 1)
    >>> full = np.linalg.eigvalsh(K)
    >>> red = np.sort(np.linalg.eigvals(np.linalg.solve(T.T @ M @ T, T.T @ K @ T)).real)
    >>> bool(np.allclose(red, full))
    True
    >>> T1 = craig_bampton(M, K, [0], 1)
    >>> lo = np.min(np.linalg.eigvals(np.linalg.solve(T1.T @ M @ T1, T1.T @ K @ T1)).real)
    >>> bool(full[0] <= lo < 1.01 * full[0])
    True

    Notebook: 15_run_up.ipynb
    """
    M = np.asarray(checks.finite("M", M, "kg"), dtype=float)
    K = np.asarray(checks.finite("K", K, "N/m"), dtype=float)
    n = M.shape[0]
    if M.shape != (n, n) or K.shape != (n, n):
        checks.error(f"M [kg] and K [N/m] must be square and of the same shape; got {M.shape} and {K.shape}")
    kept: list[int] = []
    for d in boundary:
        d = checks.integer("boundary", d, 0, n - 1, count=False)
        if d not in kept:
            kept.append(d)
    b = np.array(kept, dtype=int)
    inner = np.setdiff1d(np.arange(n), b)
    n_modes = checks.integer("n_modes", n_modes, 0, len(inner))
    T = np.zeros((n, len(b) + n_modes))
    T[b, np.arange(len(b))] = 1.0
    if len(inner) == 0:
        return T
    Kii = 0.5 * (K[np.ix_(inner, inner)] + K[np.ix_(inner, inner)].T)
    Mii = 0.5 * (M[np.ix_(inner, inner)] + M[np.ix_(inner, inner)].T)
    try:
        cf = sla.cho_factor(Kii)
    except np.linalg.LinAlgError:
        cf = None
    if cf is None:
        checks.error("craig_bampton: the interior stiffness K_ii [N/m] is not positive definite: the boundary "
                     "DOFs must hold the interior (e.g. supports at two or more shaft nodes)")
    T[inner, :len(b)] = -sla.cho_solve(cf, K[np.ix_(inner, b)])
    if n_modes:
        _, phi = sla.eigh(Kii, Mii, subset_by_index=[0, n_modes - 1])
        i = np.argmax(np.abs(phi), axis=0)
        T[inner, len(b):] = phi / phi[i, np.arange(n_modes)]       # largest entry 1: amplitudes in the DOFs' units
    return T
