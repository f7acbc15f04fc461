"""Spectra of time signals: the waterfall (spectrum against speed) of a run-up.

Notebooks: 15_run_up.ipynb, 16_oil_whip.ipynb
"""
import numpy as np
from numpy.typing import ArrayLike

from . import checks


def waterfall(t: ArrayLike, spin: ArrayLike, x: ArrayLike, window_s: float, n_windows: int = 40,
              return_times: bool = False) -> tuple[np.ndarray, ...]:
    """Amplitude spectra of a signal in windows along a run: the waterfall of a run-up.

    Each window (Hann, ``window_s`` long, ``n_windows`` centres spread over the run) gives the
    single-sided amplitude spectrum of the complex whirl signal x (e.g. w + i u: forward whirl at
    positive, backward at negative frequency) at the window's mean spin.

    Parameters
    ----------
    t : array_like (nt,)
        Equally spaced times [s].
    spin : array_like (nt,)
        Spin [rad/s] at t.
    x : array_like (nt,)
        Signal [m], real or complex.
    window_s : float
        Window length [s], > 0, at most the run's length.
    n_windows : int
        Number of windows, 1..1000.
    return_times : bool
        Also return the windows' centre times [s] (for a run that dwells at one speed).

    Returns
    -------
    spins : ndarray (n_windows,)
        Mean spin of each window [rad/s].
    freqs : ndarray (nf,)
        Frequencies [Hz] (negative: backward whirl for a complex signal).
    amp : ndarray (n_windows, nf)
        Amplitude [m] (a sinusoid of amplitude A filling the window gives A).
    times : ndarray (n_windows,)
        Centre time of each window [s] (only with ``return_times``).

    Examples
    --------
    >>> t = np.arange(0, 2.0, 1e-3)
    >>> s, f, a = waterfall(t, 100.0 * t, 3e-6 * np.exp(2j * np.pi * 50.0 * t), 0.5, n_windows=3)
    >>> round(float(f[np.argmax(a[1])]), 1), round(float(a[1].max()) * 1e6, 2)     # Hz, um
    (50.0, 3.0)

    Notebook: 15_run_up.ipynb
    """
    t = checks.finite("t", t, "s")
    spin = checks.finite("spin", spin, "rad/s")
    x = np.asarray(checks.finite_complex("x", x, "m"))
    if t.ndim != 1 or spin.shape != t.shape or x.shape != t.shape or len(t) < 4:
        checks.error(f"t [s], spin [rad/s] and x [m] must be 1-D of the same length >= 4; got {t.shape}, "
                     f"{spin.shape}, {x.shape}")
    dt = np.diff(t)
    if not np.allclose(dt, dt[0], rtol=1e-6, atol=0):
        j = int(np.argmax(np.abs(dt - dt[0])))
        checks.fail("t", "s", "be equally spaced (relative tolerance 1e-6)",
                    f"a step of {float(dt[j])!r} s at index {j + 1} after steps of {float(dt[0])!r} s")
    step = float(dt[0])
    window_s = checks.positive_scalar("window_s", window_s, "s")
    m = int(round(window_s / step))
    if not 4 <= m <= len(t):
        checks.fail("window_s", "s", f"be between 4 samples and the run's length {t[-1] - t[0]:g} s", repr(window_s))
    n_windows = checks.integer("n_windows", n_windows, 1, 1000)
    starts = np.linspace(0, len(t) - m, n_windows).round().astype(int)
    win = np.hanning(m)
    freqs = np.fft.fftshift(np.fft.fftfreq(m, step))
    amp = np.empty((n_windows, m))
    spins = np.empty(n_windows)
    for k, a in enumerate(starts):
        seg = x[a:a + m] * win
        amp[k] = np.abs(np.fft.fftshift(np.fft.fft(seg))) / win.sum()
        spins[k] = spin[a:a + m].mean()
    if not np.iscomplexobj(x):
        keep = freqs >= 0
        freqs, amp = freqs[keep], 2 * amp[:, keep]
    if return_times:
        return spins, freqs, amp, t[starts] + 0.5 * (m - 1) * step
    return spins, freqs, amp


def order_amplitude(t: ArrayLike, theta: ArrayLike, x: ArrayLike, window_s: float,
                    order: float = 1) -> tuple[np.ndarray, np.ndarray]:
    """Amplitude of the ``order`` x spin component of a signal along a run (order tracking), with
    its slow drift removed: in consecutive windows of ``window_s``, a least-squares fit
    x = a + b (t - t_c) + c cos(order theta) + d sin(order theta); the amplitude is hypot(c, d).

    Parameters
    ----------
    t : array_like (nt,)
        Times [s], increasing.
    theta : array_like (nt,)
        Spin angle int Omega dt [rad] at t.
    x : array_like (nt,)
        Real signal [m].
    window_s : float
        Window length [s], > 0; each window needs at least 8 samples and a full turn of order x theta.
    order : float
        Multiple of the spin, > 0 (1: the synchronous, unbalance line).

    Returns
    -------
    t_c : ndarray (nw,)
        Window centres [s].
    amp : ndarray (nw,)
        Amplitude of the order component [m].

    Examples
    --------
    >>> t = np.arange(0, 1.0, 1e-3)
    >>> th = 2 * np.pi * (50 * t + 10 * t ** 2)                      # a run-up from 50 Hz
    >>> x = 1e-6 * np.cos(th + 0.3) + 5e-5 * t                        # the 1x line on a drift
    >>> tc, a = order_amplitude(t, th, x, 0.1)
    >>> bool(np.allclose(a, 1e-6, rtol=1e-3))
    True

    Notebook: 16_oil_whip.ipynb
    """
    t = checks.finite("t", t, "s")
    theta = checks.finite("theta", theta, "rad")
    x = checks.finite("x", x, "m")
    if t.ndim != 1 or theta.shape != t.shape or x.shape != t.shape:
        checks.error(f"t [s], theta [rad] and x [m] must be 1-D of the same length; got {t.shape}, "
                     f"{theta.shape}, {x.shape}")
    window_s = checks.positive_scalar("window_s", window_s, "s")
    order = checks.positive_scalar("order", order, "-")
    edges = np.arange(t[0], t[-1] + 1e-12, window_s)
    tc, amp = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        k = (t >= a) & (t < b)
        if k.sum() < 8 or order * np.ptp(theta[k]) < 2 * np.pi:
            checks.error(f"window_s [s] must hold at least 8 samples and one turn of {order:g} x theta; "
                         f"got {window_s!r} s (window at {a:g} s)")
        tm = 0.5 * (a + b)
        A = np.c_[np.ones(k.sum()), t[k] - tm, np.cos(order * theta[k]), np.sin(order * theta[k])]
        c = np.linalg.lstsq(A, x[k], rcond=None)[0]
        tc.append(tm)
        amp.append(np.hypot(c[2], c[3]))
    return np.array(tc), np.array(amp)
