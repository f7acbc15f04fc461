"""Unbalance-response and transmissibility figures: Figs. 7, 9, 10 and 12, plus notebook helpers.

Each ``figNN_*`` function computes what it needs with the paper defaults (rotorlib.paper),
accepts precomputed data as keyword arguments, returns ``(fig, ax)`` and never shows.
Speeds in rpm, amplitudes in um, phases in degrees (continuous along a curve, wrapped only
where it runs past +-195 deg: :func:`display_phase_deg`).

Notebooks: 06_modal_response.ipynb, 07_gep_response.ipynb, 08_optimization.ipynb,
09_commercial_rotor.ipynb
"""
import numpy as np

from .. import checks
from ..units import m_to_mm, m_to_um, rad_s_to_rpm
from .common import amplitude_phase_axes, new_figure

COMPONENT_NAMES = {0: "x (u)", 1: "z (w)"}


def phase_deg(q):
    """Phase of displacement phasors [deg], wrapped to (-180, 180].

    Parameters
    ----------
    q : array_like of complex
        Displacement phasors [m].

    Notebook: 06_modal_response.ipynb
    """
    d = np.degrees(np.angle(np.asarray(q)))
    return np.where(d <= -180.0, d + 360.0, d)


PHASE_SLACK_DEG = 15.0  #: a displayed phase may run this far past +-180 deg before it wraps


def display_phase_deg(q, slack=PHASE_SLACK_DEG):
    """Phase of a response curve for plotting [deg]: continuous along the curve, wrapped only
    when it runs more than ``slack`` past +-180 deg.

    ``phase_deg`` wraps every sample into (-180, 180], so a curve that hovers at -180 deg
    flickers between -180 and +180 (a stray +180 segment). Here the phase is unwrapped along
    the speed axis, shifted by the multiple of 360 deg that keeps most of the curve inside
    [-180 - slack, 180 + slack], and wrapped with hysteresis: a jump of 360 deg happens only
    where the curve leaves that band, so it never jumps back and forth.

    Parameters
    ----------
    q : array_like of complex, shape (n,)
        Displacement phasors [m] along increasing speed.
    slack : float
        Overshoot [deg] allowed beyond +-180 deg, >= 0 (default 15 deg: the phase axes span
        -200..200 deg).

    Returns
    -------
    ndarray (n,)
        Phase [deg], equal to ``phase_deg(q)`` modulo 360 deg.

    Notebook: 06_modal_response.ipynb
    """
    q = checks.finite_complex("q", q, "m")
    if q.ndim != 1:
        checks.fail("q", "m", "be a 1-D array of phasors along the speed axis", f"shape {q.shape}")
    slack = checks.in_range("slack", slack, "deg", 0.0, 180.0, low_open=False)
    if q.size == 0:
        return np.zeros(0)
    u = np.degrees(np.unwrap(np.angle(q)))
    lim = 180.0 + slack
    shifts = 360.0 * np.arange(np.floor((-lim - u.max()) / 360.0), np.ceil((lim - u.min()) / 360.0) + 1)
    outside = [np.count_nonzero(np.abs(u + k) > lim) for k in shifts]
    best = min(range(len(shifts)), key=lambda i: (outside[i], abs(np.median(u) + shifts[i])))
    out = np.empty_like(u)
    off = shifts[best]
    for i, v in enumerate(u):
        if v + off > lim:
            off -= 360.0
        elif v + off < -lim:
            off += 360.0
        out[i] = v + off
    return out


def _break_wraps(y):
    """Insert NaN where a displayed phase jumps by more than 180 deg (no vertical lines)."""
    y = np.array(y, dtype=float)
    jump = np.nonzero(np.abs(np.diff(y)) > 180.0)[0]
    return np.insert(y, jump + 1, np.nan), jump


def amplitude_phase_plot(curves, component=1, title=None, max_rpm=None, min_um=None):
    """Amplitude [um, log] over phase [deg] against speed [rpm] for several responses.

    Parameters
    ----------
    curves : sequence of (label, Response, style dict)
        Probe responses (:class:`rotorlib.response.Response` with q of shape (nf, 2): u, w);
        the style dict goes to ``Axes.plot`` (e.g. color, ls, marker, markevery).
    component : {0, 1}
        0: x (u), 1: z (w).
    title : str, optional
    max_rpm : float, optional
        Right end of the speed axis [rpm] (default: the last speed).
    min_um : float, optional
        Bottom of the amplitude axis [um] (the paper's figures start at 1e-1 um).

    Returns
    -------
    fig, (ax_amp, ax_phase)

    Notebooks: 06_modal_response.ipynb, 07_gep_response.ipynb
    """
    if component not in (0, 1):
        checks.fail("component", None, "be 0 (x, u) or 1 (z, w)", repr(component))
    fig, (a, p) = amplitude_phase_axes(title)
    right = 0.0
    for label, resp, style in curves:
        rpm = rad_s_to_rpm(resp.omega)
        q = resp.q[:, component]
        a.plot(rpm, m_to_um(np.abs(q)), label=label, **style)
        if style.get("ls", "-") in ("none", ""):
            p.plot(rpm, display_phase_deg(q), label=label, **style)
        else:
            ph, jump = _break_wraps(display_phase_deg(q))
            p.plot(np.insert(rpm, jump + 1, np.nan), ph, label=label, **style)
        right = max(right, float(rpm[-1]))
    p.set_xlim(0.0, max_rpm if max_rpm is not None else right)
    p.set_yticks([-180, -90, 0, 90, 180])
    if min_um is not None:
        a.set_ylim(bottom=min_um)
    a.legend(loc="best", fontsize=9)
    return fig, (a, p)


# ------------------------------------------------------------------------------ notebook helpers
def truncation_error_plot(n_modes, errors, n_total=None):
    """Relative error of the truncated GEP modal route (Eq. 33-36) against the number of kept modes.

    Parameters
    ----------
    n_modes : array_like of int
        Kept modes.
    errors : dict
        {label: array of max relative errors [-]} (one curve per primary system).
    n_total : int, optional
        Number of primary modes (drawn as a vertical line).

    Notebook: 07_gep_response.ipynb
    """
    fig, ax = new_figure()
    for (label, err), mk in zip(errors.items(), ("o", "s", "^", "v")):
        ax.semilogy(n_modes, np.maximum(err, 1e-17), marker=mk, label=label)
    if n_total is not None:
        ax.axvline(n_total, color="0.5", ls=":", label=f"all {n_total} modes")
    ax.set_xlabel("primary modes kept [-]")
    ax.set_ylabel("max |q - q_exact| / max |q_exact| [-]")
    ax.set_title("GEP in the primary modal basis: truncation error at 0.4 m")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9)
    return fig, ax


def design_map_plot(h1, m, peak, h2=None, optimum=None, optimum_peak=None):
    """Excess of the peak amplitude over the optimum [%] on a (h1, m) map of the design space.

    Parameters
    ----------
    h1 : array_like (n1,)
        Sheet-1 thicknesses [m].
    m : array_like (nm,)
        Tuning masses [kg].
    peak : array_like (n1, nm)
        Objective (peak amplitude) [m] at the fixed h2.
    h2 : float, optional
        The fixed sheet-2 thickness [m] (for the title).
    optimum : sequence, optional
        Design (h1 [m], h2 [m], m [kg]) to mark.
    optimum_peak : float, optional
        Objective at the optimum [m] (default the map's minimum).

    Notebook: 08_optimization.ipynb
    """
    fig, ax = new_figure()
    P = np.asarray(peak)
    ref = P.min() if optimum_peak is None else optimum_peak
    excess = 100.0 * (P / ref - 1.0)
    levels = [0, 1, 2, 5, 10, 20, 50, 100, 200]
    cs = ax.contourf(m_to_mm(h1), m, excess.T, levels=levels, cmap="viridis_r", extend="max")
    ax.contour(m_to_mm(h1), m, excess.T, levels=levels[1:], colors="k", linewidths=0.4)
    fig.colorbar(cs, ax=ax, label=f"peak above the optimum ({m_to_um(ref):.3g} µm) [%]")
    if optimum is not None:
        ax.plot(m_to_mm(optimum[0]), optimum[2], "r*", ms=14, mec="k", clip_on=False, label="hybrid optimum")
        ax.legend(fontsize=9, loc="lower left")
    ax.set_xlabel("h1 [mm]")
    ax.set_ylabel("m [kg]")
    ax.set_title("Objective (Eq. 39) over h1 and m" + ("" if h2 is None else f", h2 = {m_to_mm(h2):.1f} mm"))
    return fig, ax


def journal_coefficients_plot(speeds_rpm, K, C, label=None):
    """Short journal bearing stiffness [MN/m] and damping [kN s/m] coefficients against speed.

    Parameters
    ----------
    speeds_rpm : array_like (ns,)
        Speeds [rpm].
    K, C : array_like (ns, 2, 2)
        Stiffness [N/m] and damping [N s/m] in rotorlib's (x, z) frame.
    label : str, optional
        Title suffix (e.g. the bearing and its load).

    Notebook: 09_commercial_rotor.ipynb
    """
    fig, (a, b) = new_figure(1, 2, figsize=(11.0, 4.2))
    names = [("xx", 0, 0), ("xz", 0, 1), ("zx", 1, 0), ("zz", 1, 1)]
    speeds_rpm = np.asarray(speeds_rpm, dtype=float)
    for n, i, j in names:
        k = np.asarray(K)[:, i, j] / 1e6
        line, = a.plot(speeds_rpm, k, label=f"K_{n}")
        # a coefficient that changes sign passes through the linear band of the symlog axis, which reads
        # as a kink: mark where it crosses zero so that the shape is read as a sign change
        between = np.flatnonzero(k[:-1] * k[1:] < 0)
        at = np.flatnonzero((k[1:-1] == 0) & (k[:-2] * k[2:] < 0)) + 1          # a speed exactly at the zero
        zeros = [speeds_rpm[c] - k[c] * (speeds_rpm[c + 1] - speeds_rpm[c]) / (k[c + 1] - k[c]) for c in between]
        for x0 in sorted(zeros + [speeds_rpm[c] for c in at]):
            a.plot([x0], [0.0], "o", color=line.get_color(), ms=5, mec="k", mew=0.5)
            a.annotate(f"K_{n} = 0 at {x0:.0f} rpm\n(changes sign)", (x0, 0.0), xytext=(-8, 8), ha="right",
                       textcoords="offset points", fontsize=8, color=line.get_color())
        if n != "zx":
            b.plot(speeds_rpm, np.asarray(C)[:, i, j] / 1e3, label=f"C_{n}" + (" = C_zx" if n == "xz" else ""))
    a.set_ylabel("stiffness [MN/m]\n(symlog: linear within ±10)")
    b.set_ylabel("damping [kN s/m]\n(symlog: linear within ±10)")
    b.set_yscale("symlog", linthresh=10.0)
    a.set_yscale("symlog", linthresh=10.0)
    a.axhline(0.0, color="0.5", lw=0.6)
    # the band where the symlog axis is linear: a curve bends where it enters it (not a kink in the data)
    a.axhspan(-10.0, 10.0, color="0.92", zorder=0, lw=0)
    a.text(0.01, 5.0, "linear scale within ±10", transform=a.get_yaxis_transform(), fontsize=7, color="0.4",
           va="center")
    for x in (a, b):
        x.set_xlabel("speed [rpm]")
        x.grid(True, which="both", alpha=0.3)
        x.legend(fontsize=9)
    fig.suptitle("Short journal bearing coefficients" + (f" — {label}" if label else ""))
    fig.tight_layout()
    return fig, (a, b)


def log_dec_plot(speeds_rpm, log_dec, whirl, frequency_hz=None, onset_rpm=None):
    """Logarithmic decrement of the lowest modes against spin speed (stability map).

    Parameters
    ----------
    speeds_rpm : array_like (ns,)
        Spin speeds [rpm].
    log_dec : array_like (ns, nm)
        Log decrements [-].
    whirl : array_like (ns, nm) of str
        'forward' / 'backward'.
    frequency_hz : array_like (ns, nm), optional
        Damped natural frequencies [Hz] (second panel).
    onset_rpm : float, optional
        Onset speed of instability [rpm] (vertical line).

    Notebook: 09_commercial_rotor.ipynb
    """
    two = frequency_hz is not None
    fig, ax = new_figure(1, 2 if two else 1, figsize=(11.0, 4.2) if two else None)
    axes = np.atleast_1d(ax)
    s = np.repeat(np.asarray(speeds_rpm)[:, None], np.asarray(log_dec).shape[1], axis=1)
    fwd = np.asarray(whirl) == "forward"
    for mask, lab, mk, col in ((fwd, "forward", "o", "tab:red"), (~fwd, "backward", "x", "tab:blue")):
        axes[0].plot(s[mask], np.asarray(log_dec)[mask], mk, color=col, ms=4, ls="none", label=f"{lab} modes")
        if two:
            axes[1].plot(s[mask], np.asarray(frequency_hz)[mask], mk, color=col, ms=4, ls="none", label=f"{lab}")
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[0].set_yscale("symlog", linthresh=0.1)
    axes[0].set_ylabel("log decrement [-]")
    axes[0].set_title("stability: log dec < 0 is unstable")
    if two:
        axes[1].plot(speeds_rpm, np.asarray(speeds_rpm) / 60.0, "k--", lw=0.8, label="1x spin")
        axes[1].set_ylabel("damped natural frequency [Hz]")
        axes[1].set_title("Campbell diagram (journal bearings)")
    for x in axes:
        if onset_rpm is not None:
            x.axvline(onset_rpm, color="0.4", ls=":", label=f"onset {onset_rpm:.0f} rpm")
        x.set_xlabel("spin speed [rpm]")
        x.grid(True, which="both", alpha=0.3)
        x.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return fig, ax
