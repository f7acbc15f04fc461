"""Rational (generalised-Maxwell / Prony) realisation of a fractional shear modulus, for time integration.

The four-parameter fractional modulus of Eq. (5),
G(s) = (G0 + G1 b1 (s alpha)^beta) / (1 + b1 (s alpha)^beta), has memory: its time-domain law
is a fractional differential equation. A passive rational approximation

    G_hat(s) = G0 + sum_k g_k s tau_k / (1 + s tau_k),    g_k >= 0,  tau_k > 0,

is a spring G0 in parallel with Maxwell branches (spring g_k in series with a dashpot g_k tau_k).
Each branch adds one first-order internal variable per direction (the dashpot's stretch z_k,
tau_k dz_k/dt = d - z_k for a sheet stretched by d), so the sheet is an ordinary linear system in
time. Passivity: with every g_k >= 0 the loss modulus Im G_hat(i w) is >= 0 at every frequency
(each branch dissipates), and the static value G_hat(0) = G0 is the exact rubbery modulus.

The relaxation times are fixed (``PER_DECADE`` a decade, log-spaced from a tenth of the shortest
to ten times the longest period of the band); the weights g_k come from a non-negative least
squares fit of G_hat / G - 1 over the band, reweighted (Lawson's iteration) toward the smallest
largest relative error. For beta = 1 the model *is* a standard linear solid and the realisation is
exact: one branch g = G1 - G0, tau = b1 alpha.

Outside the band: below it G_hat tends to the exact G0 (the error falls to 0 at w = 0); above it
G_hat tends to G0 + sum g_k < G1, i.e. the realisation is softer and less lossy than the
fractional law at frequencies the band does not cover (the fractional G creeps toward G1 over many
decades). The band therefore must cover every frequency the run excites: by default 0.5 Hz - 5 kHz.

Notebook: 15_run_up.ipynb
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import nnls

from . import checks

DEFAULT_BAND_HZ = (0.5, 5000.0)  #: Hz, default band of the fit
PER_DECADE = 4                   #: relaxation times per decade
N_FIT = 400                      #: fit frequencies (log-spaced over the band)
LAWSON_ITERATIONS = 30           #: reweighting passes toward the minimax relative error


@dataclass(frozen=True)
class MaxwellRealization:
    """A passive generalised-Maxwell modulus G0 + sum_k g_k s tau_k / (1 + s tau_k).

    Attributes
    ----------
    G0 : float
        Static (rubbery) modulus [Pa], exact.
    weights : ndarray (n,)
        Branch moduli g_k [Pa], >= 0 (passivity).
    tau : ndarray (n,)
        Relaxation times tau_k [s], > 0.
    band : tuple of float
        (w_lo, w_hi) [rad/s], the band of the fit.
    max_error : float
        Largest |G_hat / G - 1| [-] over the band (checked on a grid 4x finer than the fit's).

    Examples
    --------
    >>> from rotorlib import load_table4
    >>> r = realize_modulus(load_table4()["Butylic"], 298.15)
    >>> bool(r.max_error < 5e-4), bool(np.all(r.weights >= 0))
    (True, True)
    >>> w = 2 * np.pi * 60.0
    >>> bool(abs(r.modulus(w) / load_table4()["Butylic"].shear_modulus(w, 298.15) - 1) < 5e-4)
    True

    Notebook: 15_run_up.ipynb
    """

    G0: float
    weights: np.ndarray
    tau: np.ndarray
    band: tuple
    max_error: float

    def modulus(self, omega):
        """G_hat(i omega) [Pa] at frequencies omega [rad/s] >= 0."""
        w = np.asarray(checks.nonnegative("omega", omega, "rad/s"), dtype=float)
        x = 1j * w[..., None] * self.tau
        return (self.G0 + (x / (1.0 + x)) @ self.weights)[()]

    def laplace(self, s):
        """G_hat(s) [Pa] at complex s [1/s] (poles at s = -1/tau_k on the negative real axis)."""
        s = np.asarray(checks.finite_complex("s", s, "1/s"))
        x = s[..., None] * self.tau
        return (self.G0 + (x / (1.0 + x)) @ self.weights)[()]

    @property
    def G_inf(self):
        """High-frequency limit G0 + sum g_k [Pa] (<= the fractional model's G1)."""
        return float(self.G0 + self.weights.sum())

    @property
    def n_branches(self):
        """Number of Maxwell branches (internal variables per direction)."""
        return len(self.weights)


def _check_band(band_hz):
    b = checks.finite("band_hz", band_hz, "Hz")
    if b.shape != (2,) or not 0 < b[0] < b[1]:
        checks.error(f"band_hz [Hz] must be (low, high) with 0 < low < high; got {band_hz!r}")
    if b[1] / b[0] > 1e8:
        checks.error(f"band_hz [Hz] must span at most 8 decades (high / low <= 1e8); got {band_hz!r}")
    return float(b[0]), float(b[1])


def realize_modulus(material, temperature: float, band_hz=DEFAULT_BAND_HZ,
                    per_decade: int = PER_DECADE) -> MaxwellRealization:
    """Passive generalised-Maxwell realisation of a FractionalMaterial's G(s, T) over a band.

    Parameters
    ----------
    material : FractionalMaterial
        Eq. (5) with the WLF shift of Eq. (2).
    temperature : float
        [K], above the material's WLF singularity.
    band_hz : (float, float)
        Band of the fit [Hz], 0 < low < high, at most 8 decades (default 0.5 Hz - 5 kHz).
    per_decade : int
        Relaxation times per decade, 1..12 (default 4).

    Returns
    -------
    MaxwellRealization
        Exact (one branch) for beta = 1.

    Examples
    --------
    >>> from rotorlib import FractionalMaterial
    >>> sls = FractionalMaterial("SLS", G0=1e6, G1=5e6, b1=1e-3, beta=1.0, phi1=9.0, phi2=120.0, T0=298.15)
    >>> r = realize_modulus(sls, 298.15)
    >>> r.n_branches, float(r.weights[0]), float(r.tau[0]), r.max_error   # g = G1 - G0, tau = b1 alpha
    (1, 4000000.0, 0.001, 0.0)

    Notebook: 15_run_up.ipynb
    """
    from .viscoelastic import FractionalMaterial
    checks.instance("material", material, FractionalMaterial)
    T = material.check_temperature(temperature)
    lo, hi = _check_band(band_hz)
    per_decade = checks.integer("per_decade", per_decade, 1, 12)
    return _realize(material, T, lo, hi, per_decade)


@lru_cache(maxsize=64)
def _realize(material, T, lo_hz, hi_hz, per_decade):
    wlo, whi = 2 * np.pi * lo_hz, 2 * np.pi * hi_hz
    alpha = material.shift_factor(T)
    if material.beta == 1.0:
        tau = np.array([material.b1 * alpha])
        return MaxwellRealization(material.G0, np.array([material.G1 - material.G0]), tau, (wlo, whi), 0.0)
    w = np.logspace(np.log10(wlo), np.log10(whi), N_FIT)
    G = material.shear_modulus(w, T)
    n_tau = int(round(per_decade * np.log10(100.0 * whi / wlo))) + 1
    tau = np.logspace(np.log10(0.1 / whi), np.log10(10.0 / wlo), n_tau)
    x = 1j * w[:, None] * tau
    B = x / (1.0 + x)
    lw = np.ones(len(w))
    best = None
    for _ in range(LAWSON_ITERATIONS):
        wt = lw / np.abs(G)
        A = np.vstack([B.real * wt[:, None], B.imag * wt[:, None]])
        b = np.concatenate([(G.real - material.G0) * wt, G.imag * wt])
        g = nnls(A, b, maxiter=50 * n_tau)[0]
        err = np.abs(material.G0 + B @ g - G) / np.abs(G)
        if best is None or err.max() < best[1]:
            best = (g, err.max())
        lw = lw * np.sqrt(err / err.max())
        lw /= lw.max()
    g = best[0]
    keep = g > 0
    tau, g = tau[keep], g[keep]
    wc = np.logspace(np.log10(wlo), np.log10(whi), 4 * N_FIT)
    Gc = material.shear_modulus(wc, T)
    xc = 1j * wc[:, None] * tau
    err = float(np.max(np.abs(material.G0 + (xc / (1 + xc)) @ g - Gc) / np.abs(Gc)))
    return MaxwellRealization(material.G0, g, tau, (wlo, whi), err)


def realize_sheet(sheet, band_hz=DEFAULT_BAND_HZ, per_decade: int = PER_DECADE) -> tuple:
    """The sheet stiffness k(s) = G(s, T) A / h as (k0 [N/m], branch stiffnesses [N/m], tau [s], realisation).

    Parameters
    ----------
    sheet : ShearSheet
    band_hz, per_decade
        As :func:`realize_modulus`.

    Examples
    --------
    >>> from rotorlib import ShearSheet, load_table4
    >>> k0, kb, tau, r = realize_sheet(ShearSheet(load_table4()["Butylic"], area=0.01, thickness=5e-3))
    >>> k0                                                 # N/m, G0 A / h
    360000.0

    Notebook: 15_run_up.ipynb
    """
    from .supports import ShearSheet
    checks.instance("sheet", sheet, ShearSheet)
    r = realize_modulus(sheet.material, sheet.temperature, band_hz, per_decade)
    f = sheet.area / sheet.thickness
    return r.G0 * f, r.weights * f, r.tau, r
