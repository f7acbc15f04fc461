"""Fitting the fractional-derivative model (Eq. 2-5) to DMA data: storage and loss modulus
against frequency at several temperatures.

The fit minimises the residuals of log10 G' and log10 G'' over every point (each point at its own
measured temperature), first globally by :func:`rotorlib.optimize.hybrid_minimize` (differential
evolution with a fixed seed, then Nelder-Mead), then by a trust-region least-squares refinement
(``scipy.optimize.least_squares``) whose Jacobian gives the 95 % intervals.

Parameters searched (the WLF reference T0 is fixed at ``T_ref``):
``log10 G0``, ``log10 G1``, ``log10 w_p`` (the reduced frequency [rad/s] of the loss peak, so that
b1 = sqrt(G0 / G1) w_p^-beta -- far less correlated with beta than b1 itself), ``beta``,
``phi1``, ``phi2``, and for the five-parameter model (:class:`rotorlib.pritz.PritzMaterial`)
``r = alpha / beta``.

**Intervals.** cov = s^2 (J^T J)^-1 with s^2 = sum(r^2) / (n - p) (n residuals, p parameters),
95 % = estimate +- t(0.975, n - p) sigma in the searched coordinates (log10 for G0, G1, b1:
asymmetric intervals in Pa), b1 and alpha by the delta method. They assume independent residuals
of equal variance (multiplicative measurement noise) and a model that fits: with a poor fit
(``rms_log10`` > :data:`POOR_FIT_RMS`) they are too narrow to mean much, and ``warnings`` says so.

Notebook: 17_your_material.ipynb
"""
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from . import checks
from .dma import MAX_LOSS_FACTOR, group_isotherms
from .viscoelastic import FractionalMaterial
from .pritz import PritzMaterial
from .tts import shift_isotherms
from .units import ZERO_CELSIUS

if TYPE_CHECKING:                      # pandas is imported where a table is built (import time)
    import pandas as pd

POOR_FIT_RMS = 0.05        #: decades (12 % in modulus): rms_log10 above it is reported as a poor fit
BOUND_TOL = 1e-3           #: a parameter within this fraction of its search span of a bound is "on a bound"
WLF_SHIFT_TOL = 0.5        #: decades: model-free and fitted shifts (above Tg) further apart than this are reported
MODELS = ("four", "five")
GLOBAL_MAXITER = 80       #: generations of the global stage (the least-squares refinement finishes the job)


@dataclass
class MaterialFit:
    """A fractional-derivative material fitted to DMA data, with its uncertainty and checks.

    Attributes
    ----------
    material : FractionalMaterial
        Shear-modulus material (a :class:`rotorlib.pritz.PritzMaterial` for ``model="five"``),
        usable wherever a Table 4 material is; ``T_valid`` [K] and ``f_valid`` [Hz] are the data's ranges.
    model : str
        "four" (Eq. 5) or "five" (Pritz 2003).
    parameters : dict
        {name: value} in SI: G0, G1 [Pa], b1 [s^beta], beta [-], phi1 [-], phi2 [K], T0 [K]
        (fixed: the reference temperature), and alpha [-] for the five-parameter model.
    confidence : dict
        {name: (low, high)} 95 % intervals (not for T0), method in ``confidence_method``.
    confidence_method : str
    rms_log10 : float
        rms over every point of the residuals of log10 G' and log10 G'' [decades].
    isotherms : pandas.DataFrame
        One row per isotherm: ``temperature_k``, ``temperature_c``, ``n_points``, ``rms_log10``,
        ``log10_aT_fit`` (WLF, Eq. 2, relative to the reference isotherm), ``log10_aT_data``
        (model-free, :mod:`rotorlib.tts`), ``overlap_rms`` (mismatch of that isotherm with the next).
    shift_factors : pandas.DataFrame
        The shift columns of ``isotherms`` (temperature, fitted, model-free, difference).
    reference_isotherm : int
    tg_k : float or None
        Glass-transition estimate [K]: temperature of the loss-modulus peak at the measured
        frequency nearest 1 Hz (None when that peak is at the first or last isotherm).
    residuals : ndarray
        (n, 2): log10 G' and log10 G'' model minus data at each point [decades].
    data : dict
        The points the fit used, SI: frequency_hz, temperature_k, storage_pa, loss_pa (shear), isotherm.
    warnings : list of str
    time_s : float
        Wall time of the fit [s].

    Examples
    --------
    >>> from rotorlib.bench.fit import round_trip
    >>> fit = round_trip("Neoprene", noise=0.01, seed=3)["fit"]
    >>> fit.model, len(fit.isotherms), sorted(fit.confidence) == sorted(set(fit.parameters) - {"T0"})
    ('four', 11, True)
    >>> print(fit.summary().splitlines()[0].split(",")[0])
    Neoprene (fitted): four-parameter fractional model
    >>> bool(abs(fit.rms_log10 - np.log10(1.01)) < 5e-4)       # the rms residual is the 1 % noise, in decades
    True
    >>> min(fit.rms_log10_isotherms.values()) > 0
    True

    Notebook: 17_your_material.ipynb
    """

    material: FractionalMaterial
    model: str
    parameters: dict
    confidence: dict
    confidence_method: str
    rms_log10: float
    isotherms: "pd.DataFrame"
    shift_factors: "pd.DataFrame"
    reference_isotherm: int
    tg_k: float | None
    residuals: np.ndarray
    data: dict
    warnings: list = field(default_factory=list)
    time_s: float = 0.0

    @property
    def rms_log10_isotherms(self) -> dict[float, float]:
        """{isotherm temperature [degC]: rms of its log10 residuals [decades]}."""
        return {round(float(t), 3): float(r) for t, r in zip(self.isotherms["temperature_c"], self.isotherms["rms_log10"])}

    def summary(self) -> str:
        """A few lines of text: the parameters with their intervals, the rms, the ranges, the warnings.

        Notebook: 17_your_material.ipynb
        """
        units = dict(G0="Pa", G1="Pa", b1="s^beta", beta="-", phi1="-", phi2="K", T0="K", alpha="-")
        lines = [f"{self.material.name}: {self.model}-parameter fractional model, rms(log10) = "
                 f"{self.rms_log10:.4f} over {len(self.residuals)} points"]
        for k, v in self.parameters.items():
            ci = self.confidence.get(k)
            ci_txt = f"  [{ci[0]:.4g}, {ci[1]:.4g}]" if ci is not None else "  (fixed)"
            lines.append(f"  {k:5s} = {v:.4g} {units[k]}{ci_txt}")
        lo, hi = self.material.validity_range()          # the fit's T_valid
        f_lo, f_hi = self.material.f_valid or (0.0, float("inf"))
        lines.append(f"  valid {lo - ZERO_CELSIUS:.1f} to {hi - ZERO_CELSIUS:.1f} degC, {f_lo:g} to {f_hi:g} Hz")
        lines += [f"  warning: {w}" for w in self.warnings]
        return "\n".join(lines)


# ---------------------------------------------------------------------------------------------- model
def _log_moduli(theta, lw, T, T0, five):
    """log10 G' and log10 G'' (each (P, n)) for parameter columns theta (p, P) at ln omega lw (n,), T (n,)."""
    th = np.atleast_2d(np.asarray(theta, dtype=float).T).T            # (p, P)
    lg0, lg1, lwp, beta, phi1, phi2 = (th[i][:, None] for i in range(6))
    log10_a = -phi1 * (T - T0) / (T - T0 + phi2)                       # Eq. (2)
    ln_b1 = np.log(10.0) * (0.5 * (lg0 - lg1) - beta * lwp)
    ln_x = ln_b1 + beta * (lw + np.log(10.0) * log10_a) + 0.5j * np.pi * beta
    G0, G1 = 10.0 ** lg0, 10.0 ** lg1
    # |x| capped at e^+-300: G is then G0 or the high-frequency branch to machine precision, nothing overflows
    ln_x = np.clip(ln_x.real, -300.0, 300.0) + 1j * ln_x.imag
    x = np.exp(ln_x)
    with np.errstate(invalid="ignore", divide="ignore"):
        g = (G0 + G1 * x) / (1.0 + (np.exp(th[6][:, None] * ln_x) if five else x))
        return np.log10(g.real), np.log10(g.imag)


def _params_to_material(theta, T0, five, name, T_valid, f_valid):
    lg0, lg1, lwp, beta, phi1, phi2 = (float(v) for v in theta[:6])
    b1 = 10.0 ** (0.5 * (lg0 - lg1) - beta * lwp)
    kw = dict(name=name, G0=10.0 ** lg0, G1=10.0 ** lg1, b1=b1, beta=beta, phi1=phi1, phi2=phi2, T0=T0,
              T_valid=T_valid, f_valid=f_valid)
    if five:
        return PritzMaterial(**kw, stress_order=float(theta[6]) * beta)
    return FractionalMaterial(**kw)


# ---------------------------------------------------------------------------------------------- input
def _inputs(frequency_hz, temperature_c, storage_pa, loss_pa, modulus, isotherm):
    import pandas as pd

    if isinstance(frequency_hz, pd.DataFrame):
        df = frequency_hz
        missing = [c for c in ("frequency_hz", "temperature_k", "storage_pa", "loss_pa") if c not in df.columns]
        if missing:
            checks.fail("frequency_hz", None, "be arrays or a DataFrame from read_dma_csv",
                        f"a DataFrame without {missing}")
        if modulus is None:
            modulus = df.attrs.get("modulus", "shear")
        iso = df["isotherm"].to_numpy() if "isotherm" in df.columns and isotherm is None else isotherm
        return (df["frequency_hz"].to_numpy(float), df["temperature_k"].to_numpy(float),
                df["storage_pa"].to_numpy(float), df["loss_pa"].to_numpy(float), modulus, iso)
    f = np.asarray(checks.positive("frequency_hz", frequency_hz, "Hz"), dtype=float)
    if f.ndim != 1:
        checks.fail("frequency_hz", "Hz", "be a 1-D array of the measured frequencies (or a DataFrame from "
                    "read_dma_csv)", checks.describe(frequency_hz))
    t = np.asarray(checks.finite("temperature_c", temperature_c, "degC"), dtype=float) + ZERO_CELSIUS
    gs = np.asarray(checks.positive("storage_pa", storage_pa, "Pa"), dtype=float)
    gl = np.asarray(checks.positive("loss_pa", loss_pa, "Pa"), dtype=float)
    for n, v, given in (("temperature_c", t, temperature_c), ("storage_pa", gs, storage_pa), ("loss_pa", gl, loss_pa)):
        if v.shape != f.shape:
            checks.fail(n, None, f"be a 1-D array of the shape of frequency_hz {f.shape}", checks.describe(given))
    if np.any(t <= 0):
        checks.fail("temperature_c", "degC", "be > -273.15 (above absolute zero)", float(t.min() - ZERO_CELSIUS))
    return f, t, gs, gl, "shear" if modulus is None else modulus, isotherm


# ---------------------------------------------------------------------------------------------- fit
def fit_fractional_material(frequency_hz: "ArrayLike | pd.DataFrame", temperature_c: ArrayLike | None = None,
                            storage_pa: ArrayLike | None = None, loss_pa: ArrayLike | None = None, *,
                            modulus: str | None = None, poisson: float = 0.5, T_ref_c: float | None = None,
                            name: str = "fitted", model: str = "four", isotherm: ArrayLike | None = None,
                            temperature_tolerance: float = 2.0,
                            temperature_range_c: tuple[float, float] | None = None, seed: int = 0) -> "MaterialFit":
    """Fit the fractional-derivative model with WLF shift (Eq. 2-5) to DMA data.

    Parameters
    ----------
    frequency_hz : array_like or pandas.DataFrame
        Frequency of each point [Hz], > 0; or the DataFrame of :func:`rotorlib.read_dma_csv`
        (then the next three arguments are not given).
    temperature_c : array_like
        Measured temperature of each point [degC].
    storage_pa, loss_pa : array_like
        Storage and loss modulus of each point [Pa], > 0, loss <= 5 x storage.
    modulus : {"shear", "tensile"}, optional
        What was measured; default "shear" (or the DataFrame's). Tensile data are converted to
        shear, G = E / (2 (1 + poisson)).
    poisson : float
        Poisson's ratio [-] for tensile data, in [0, 0.5] (default 0.5, incompressible rubber).
    T_ref_c : float, optional
        WLF reference temperature T0 [degC]; default the isotherm nearest the middle of the data's range.
    name : str
        Name of the material.
    model : {"four", "five"}
        Four-parameter model (Eq. 5, :class:`rotorlib.viscoelastic.FractionalMaterial`) or Pritz's
        five-parameter model (:class:`rotorlib.pritz.PritzMaterial`).
    isotherm : array_like of int, optional
        Isotherm of each point; default grouped by :func:`rotorlib.dma.group_isotherms`
        with ``temperature_tolerance`` [K].
    temperature_tolerance : float
        [K], see ``isotherm``.
    temperature_range_c : (float, float), optional
        Fit only the isotherms whose temperature [degC] lies in (low, high) (e.g. the range where
        WLF applies, above the glass transition); default every isotherm.
    seed : int
        Seed of the global search (the fit is reproducible; any seed gives the same optimum).

    Returns
    -------
    MaterialFit

    Examples
    --------
    >>> from rotorlib.viscoelastic import material_example
    >>> m = material_example("Butylic")
    >>> f = np.tile(np.logspace(-1, 2, 7), 5); T = np.repeat([-20.0, 5.0, 30.0, 55.0, 80.0], 7)
    >>> G = np.concatenate([m.shear_modulus(2 * np.pi * f[:7], t + 273.15) for t in (-20.0, 5.0, 30.0, 55.0, 80.0)])
    >>> fit = fit_fractional_material(f, T, G.real, G.imag, T_ref_c=m.T0 - 273.15, name="Butylic again")
    >>> fit.rms_log10 < 1e-6, round(fit.material.beta, 3), round(fit.material.phi1, 2)
    (True, 0.424, 9.91)
    >>> np.round(fit.material.T_valid, 2).tolist(), fit.material.f_valid
    ([253.15, 353.15], (0.1, 100.0))

    Notebook: 17_your_material.ipynb
    """
    import time

    import pandas as pd
    from scipy.optimize import least_squares
    from scipy.stats import t as student_t

    from .optimize import hybrid_minimize

    t_start = time.perf_counter()
    f, T, gs, gl, modulus, iso = _inputs(frequency_hz, temperature_c, storage_pa, loss_pa, modulus, isotherm)
    checks.one_of("modulus", modulus, ("shear", "tensile"))
    checks.one_of("model", model, MODELS)
    if not isinstance(name, str):
        checks.fail("name", None, "be a str", type(name).__name__, kind=checks.InputTypeError)
    nu = checks.real_scalar("poisson", poisson, "-", 0.0, 0.5)
    seed = checks.integer("seed", seed, low=0, count=False)
    bad = np.flatnonzero(gl > MAX_LOSS_FACTOR * gs)
    if len(bad):
        checks.fail("loss_pa", "Pa", f"be <= {MAX_LOSS_FACTOR:g} x storage_pa (a solid's loss factor)",
                    f"loss factor {gl[bad[0]] / gs[bad[0]]:.4g} at point {int(bad[0])}")
    five = model == "five"
    n_par = 7 if five else 6
    if 2 * f.size < 2 * n_par:
        checks.fail("frequency_hz", None, f"hold at least {n_par} points (the {model}-parameter model)", f.size)
    if modulus == "tensile":
        gs, gl = gs / (2.0 * (1.0 + nu)), gl / (2.0 * (1.0 + nu))
    iso = group_isotherms(T, temperature_tolerance) if iso is None else np.asarray(iso)
    if iso.shape != f.shape or iso.dtype.kind not in "iu":
        checks.fail("isotherm", None, "be integer labels, one per point", checks.describe(iso))
    if temperature_range_c is not None:
        rng = checks.finite("temperature_range_c", temperature_range_c, "degC")
        if rng.shape != (2,) or not rng[0] < rng[1]:
            checks.fail("temperature_range_c", "degC", "be (low, high) with low < high", checks.describe(rng))
        t_mean = {k: T[iso == k].mean() - ZERO_CELSIUS for k in np.unique(iso)}
        keep = np.array([rng[0] <= t_mean[k] <= rng[1] for k in iso])
        if not keep.any():
            checks.fail("temperature_range_c", "degC", "contain at least two isotherms", f"{rng.tolist()!r}")
        f, T, gs, gl, iso = f[keep], T[keep], gs[keep], gl[keep], iso[keep]
    labels, iso = np.unique(iso, return_inverse=True)
    n_iso = labels.size
    T_iso = np.array([T[iso == k].mean() for k in range(n_iso)])
    order = np.argsort(T_iso)
    rank = np.empty(n_iso, dtype=int)
    rank[order] = np.arange(n_iso)
    iso, T_iso = rank[iso], T_iso[order]
    if n_iso < 2:
        checks.fail("temperature_c", "degC", "span at least two isotherms (the WLF shift needs two temperatures)",
                    f"one at {T_iso[0] - ZERO_CELSIUS:.2f}")
    for k in range(n_iso):
        fk = np.round(np.log10(f[iso == k]), 9)
        if np.unique(fk).size != fk.size:
            checks.fail("frequency_hz", "Hz", "hold each frequency once per isotherm",
                        f"a repeated frequency at {T_iso[k] - ZERO_CELSIUS:.2f} degC")
    T_lo, T_hi = float(T.min()), float(T.max())
    if T_ref_c is None:
        ref = int(np.argmin(np.abs(T_iso - 0.5 * (T_lo + T_hi))))
        T0 = float(T_iso[ref])
    else:
        T0 = checks.real_scalar("T_ref_c", T_ref_c, "degC", -ZERO_CELSIUS, 1e4, low_open=True) + ZERO_CELSIUS
        ref = int(np.argmin(np.abs(T_iso - T0)))

    # model-free shifts (a check the fit never sees) and the reduced-frequency span they imply
    la_data, overlap_rms = shift_isotherms(f, gs, gl, iso, ref)
    lw = np.log(2.0 * np.pi * f)
    lgs, lgl = np.log10(gs), np.log10(gl)
    y = np.concatenate([lgs, lgl])

    # search box
    lo_s, hi_s = float(lgs.min()), float(lgs.max())
    phi2_lo = T0 - T_lo + 5.0                  # the WLF singularity T0 - phi2 stays >= 5 K below the data
    lwr = np.log10(2 * np.pi * f) + np.nan_to_num(la_data, nan=0.0)[iso]
    bounds = [(lo_s - 2.0, hi_s), (lo_s, hi_s + 2.0), (float(lwr.min()) - 4.0, float(lwr.max()) + 4.0),
              (0.05, 1.0), (0.1, 100.0), (phi2_lo, max(2000.0, 2 * phi2_lo))]
    if five:
        bounds.append((0.05, 1.0))
    B = np.array(bounds)

    def resid(theta):
        a, b = _log_moduli(theta, lw, T, T0, five)
        return np.concatenate([a[0], b[0]]) - y

    def batch(X):
        a, b = _log_moduli(X, lw, T, T0, five)
        r = np.concatenate([a, b], axis=1) - y
        v = np.sum(r * r, axis=1)
        v = np.where(np.isfinite(v) & (X[1] > X[0]), v, 1e6)      # G1 > G0
        return v

    def sse(theta):
        return float(batch(np.asarray(theta)[:, None])[0])

    glob = hybrid_minimize(sse, B, seed=seed, batch=batch, popsize=10, maxiter=GLOBAL_MAXITER, tol=1e-3,
                           local_maxfev=2000)
    ls = least_squares(resid, np.clip(glob.x, B[:, 0], B[:, 1]), bounds=(B[:, 0], B[:, 1]), method="trf",
                       x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=2000)
    theta = ls.x if 2 * ls.cost <= glob.fun else glob.x
    if not theta[1] > theta[0]:
        theta = glob.x
    T_valid = (T_lo, T_hi)
    if T_valid[0] == T_valid[1]:          # pragma: no cover - excluded by the two-isotherm check
        T_valid = (T_lo - 0.5, T_hi + 0.5)
    mat = _params_to_material(theta, T0, five, name, T_valid, (float(f.min()), float(f.max())))

    # residuals from the material itself (what every user of the material gets)
    G = np.array([complex(mat.shear_modulus(2 * np.pi * fi, ti)) for fi, ti in zip(f, T)])
    res = np.c_[np.log10(G.real) - lgs, np.log10(G.imag) - lgl]
    rms = float(np.sqrt(np.mean(res ** 2)))

    # intervals: Jacobian at the optimum, residual variance, Student t
    J = ls.jac if np.allclose(theta, ls.x) else least_squares(resid, theta, bounds=(B[:, 0], B[:, 1]),
                                                              max_nfev=1).jac
    n_res, p = 2 * f.size, n_par
    dof = max(n_res - p, 1)
    s2 = float(np.sum(res ** 2)) / dof
    cov = s2 * np.linalg.pinv(J.T @ J)
    tq = float(student_t.ppf(0.975, dof))
    sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
    names6 = ["lgG0", "lgG1", "lwp", "beta", "phi1", "phi2"]
    # b1 = sqrt(G0/G1) w_p^-beta: log10 b1 = (lgG0 - lgG1)/2 - beta lwp
    g_b1 = np.zeros(p)
    g_b1[:4] = [0.5, -0.5, -theta[3], -theta[2]]
    sd_b1 = float(np.sqrt(max(float(g_b1 @ cov @ g_b1), 0.0)))
    lgb1 = 0.5 * (theta[0] - theta[1]) - theta[3] * theta[2]
    params = dict(G0=mat.G0, G1=mat.G1, b1=mat.b1, beta=mat.beta, phi1=mat.phi1, phi2=mat.phi2, T0=T0)
    conf = dict(G0=(10 ** (theta[0] - tq * sd[0]), 10 ** (theta[0] + tq * sd[0])),
                G1=(10 ** (theta[1] - tq * sd[1]), 10 ** (theta[1] + tq * sd[1])),
                b1=(10 ** (lgb1 - tq * sd_b1), 10 ** (lgb1 + tq * sd_b1)),
                beta=(theta[3] - tq * sd[3], theta[3] + tq * sd[3]),
                phi1=(theta[4] - tq * sd[4], theta[4] + tq * sd[4]),
                phi2=(theta[5] - tq * sd[5], theta[5] + tq * sd[5]))
    if five:
        g_a = np.zeros(p)
        g_a[3], g_a[6] = theta[6], theta[3]
        sd_a = float(np.sqrt(max(float(g_a @ cov @ g_a), 0.0)))
        params["alpha"] = mat.stress_order
        conf["alpha"] = (mat.stress_order - tq * sd_a, mat.stress_order + tq * sd_a)
    conf = {k: (float(a), float(b)) for k, (a, b) in conf.items()}
    method = (f"linearised least squares: cov = s^2 (J^T J)^-1 at the optimum, s^2 = residual variance over "
              f"{dof} degrees of freedom, 95 % = +- t(0.975, {dof}) = {tq:.3f} sigma (G0, G1, b1 in log10, "
              f"b1{' and alpha' if five else ''} by the delta method)")

    # per isotherm: rms and shift factors
    la_fit = np.array([mat.log10_shift_factor(t) for t in T_iso]) - mat.log10_shift_factor(T_iso[ref])
    rms_iso = np.array([np.sqrt(np.mean(res[iso == k] ** 2)) for k in range(n_iso)])
    table = pd.DataFrame({"temperature_k": T_iso, "temperature_c": T_iso - ZERO_CELSIUS,
                          "n_points": np.bincount(iso, minlength=n_iso), "rms_log10": rms_iso,
                          "log10_aT_fit": la_fit, "log10_aT_data": la_data,
                          "overlap_rms": np.r_[overlap_rms, np.nan]})
    shifts = table[["temperature_k", "temperature_c", "log10_aT_fit", "log10_aT_data"]].copy()
    shifts["difference"] = shifts["log10_aT_fit"] - shifts["log10_aT_data"]

    # glass transition: loss-modulus peak at the frequency nearest 1 Hz
    lf = np.log10(f)
    g1hz = []
    for k in range(n_iso):
        sel = np.flatnonzero(iso == k)
        g1hz.append(gl[sel[np.argmin(np.abs(lf[sel]))]])
    kmax = int(np.argmax(g1hz))
    tg = float(T_iso[kmax]) if 0 < kmax < n_iso - 1 else None

    # warnings
    warns = []
    names = names6 + (["alpha/beta"] if five else [])
    for i, nm in enumerate(names):
        span = B[i, 1] - B[i, 0]
        if theta[i] - B[i, 0] < BOUND_TOL * span or B[i, 1] - theta[i] < BOUND_TOL * span:
            shown = {"lgG0": "log10 G0", "lgG1": "log10 G1", "lwp": "log10 loss-peak reduced frequency"}.get(nm, nm)
            warns.append(f"parameter {shown} is on a bound of its search box ({theta[i]:.4g} in "
                         f"[{B[i, 0]:.4g}, {B[i, 1]:.4g}]): its interval is not meaningful")
    if rms > POOR_FIT_RMS:
        warns.append(f"poor fit: rms_log10 = {rms:.3f} > {POOR_FIT_RMS} decades; the {model}-parameter model does "
                     f"not follow the data (worst isotherm {T_iso[np.argmax(rms_iso)] - ZERO_CELSIUS:.1f} degC, "
                     f"rms {rms_iso.max():.3f}); the intervals are then too narrow"
                     + ("; try model='five'" if not five else ""))
    if tg is not None and T_lo < tg - 1.0:
        n_below = int(np.sum(T_iso < tg - 1.0))
        warns.append(f"WLF used below the glass transition: {n_below} isotherm(s) below Tg ~ {tg - ZERO_CELSIUS:.1f} "
                     f"degC (loss-modulus peak at 1 Hz); WLF is an empirical fit there")
    wp = mat.peak_loss_reduced_frequency()
    lwr_lo, lwr_hi = float(lwr.min()), float(lwr.max())
    if not lwr_lo <= np.log10(wp) <= lwr_hi:
        warns.append(f"extrapolation: the model's loss peak (reduced frequency {wp:.3g} rad/s at T0) lies outside "
                     f"the data's reduced-frequency range [{10 ** lwr_lo:.3g}, {10 ** lwr_hi:.3g}] rad/s; G0 or G1 "
                     f"is extrapolated")
    above = (T_iso >= (tg if tg is not None else -np.inf)) & np.isfinite(la_data)
    if above.any():
        # compare shifts relative to the warmest-but-nearest-to-Tg isotherm of the WLF range
        k0 = int(np.flatnonzero(above)[0])
        dev = np.abs((la_fit - la_fit[k0]) - (la_data - la_data[k0]))[above]
        if dev.max() > WLF_SHIFT_TOL:
            warns.append(f"WLF and the model-free shifts differ by up to {dev.max():.2f} decades above Tg "
                         f"(tolerance {WLF_SHIFT_TOL})")
    data = dict(frequency_hz=f, temperature_k=T, storage_pa=gs, loss_pa=gl, isotherm=iso)
    return MaterialFit(material=mat, model=model, parameters=params, confidence=conf, confidence_method=method,
                       rms_log10=rms, isotherms=table, shift_factors=shifts, reference_isotherm=ref, tg_k=tg,
                       residuals=res, data=data, warnings=warns, time_s=time.perf_counter() - t_start)


def fit_example(name: str = "Butylic", noise: float = 0.02, seed: int = 1) -> MaterialFit:
    """A fitted material to try things on: the four-parameter fit of synthetic DMA data of a Table 4
    material (:func:`rotorlib.bench.fit.round_trip`: 10 frequencies 0.1-100 Hz, an isotherm every 10 K
    across the material's validity range, ``noise`` relative log-normal noise [-], seeded by ``seed``).

    Built once per arguments and shared (the plotting examples of :mod:`rotorlib.plots.fit` draw the same
    fit): read it, do not modify it.

    Parameters
    ----------
    name : str
        Table 4 material, "Butylic" or "Neoprene".
    noise : float
        Relative standard deviation of the noise [-].
    seed : int
        Seed of the noise and of the fit.

    Returns
    -------
    MaterialFit

    Examples
    --------
    >>> fit = fit_example()
    >>> fit.model, fit.material.name, fit is fit_example("Butylic", 0.02, 1)
    ('four', 'Butylic (fitted)', True)

    Notebook: 17_your_material.ipynb
    """
    return _fit_example(str(name), float(noise), int(seed))


@lru_cache(maxsize=8)
def _fit_example(name, noise, seed):
    from .bench.fit import round_trip          # (the synthetic data and the round trip live with the fit benchmark)
    return round_trip(name, noise, seed)["fit"]
