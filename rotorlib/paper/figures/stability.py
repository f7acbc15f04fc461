"""Stability figures (not in the paper; notebook 11): damping-coloured Campbell diagrams and log-dec maps.

* :func:`fig14a_campbell_damping` -- the companion of Fig. 5a: the same rotor (didactic, VE optimum)
  and speed range, but the exact complex modes (:func:`rotorlib.complex_modes`), each point
  coloured by its damping ratio;
* :func:`fig13a_stability_didactic`, :func:`fig13b_stability_commercial` -- log decrement of every
  mode in the region against spin, up to 3x the paper's range, onset of instability marked;
* :func:`fig13c_campbell_commercial` -- Campbell diagrams of the commercial rotor from the same
  maps, coloured by damping ratio, onset marked;
* :func:`fig14b_root_locus_commercial` -- the root locus over speed (eigenvalues in the s-plane,
  coloured by spin) of the same maps.

The maps come from :mod:`rotorlib.paper.stability_maps` (cached). Spin in rpm, frequencies in Hz.

Notebook: 11_stability.ipynb
"""
import warnings
from functools import lru_cache

import numpy as np
from matplotlib.colors import LinearSegmentedColormap, Normalize, TwoSlopeNorm

from ... import checks
from ...plots.common import new_figure, plt
from ...stability import complex_modes
from ...units import rad_s_to_hz, rad_s_to_rpm, rpm_to_rad_s
from .. import stability_maps as sm
from .campbell import FIG5_SPINS_RPM, didactic_ve_system
from .registry import figure

ZETA_NORM = dict(vmin=-0.1, vcenter=0.0, vmax=0.5)   #: colour scale of the damping ratio [-]
#: damping-ratio colours: red (unstable) - amber (zeta = 0, no white: a mode of no damping stays visible on a
#: white background) - green - blue (well damped)
CMAP = LinearSegmentedColormap.from_list("zeta", [(0.0, "#b2182b"), (0.35, "#e08214"), (0.5, "#d9b300"),
                                                  (0.6, "#66a61e"), (0.72, "#1b9e77"), (0.85, "#2c7fb8"),
                                                  (1.0, "#253494")])
LINTHRESH = 0.1   #: log-dec maps: the symlog axis is linear within +-LINTHRESH, logarithmic beyond
PANEL_SIZE = (4.4, 3.5)                               #: inches per panel of the multi-panel figures
FREQ_CMAP = "viridis"                                 #: colour of the damped frequency on the log-dec maps
MARKERS = {"forward": "o", "backward": "s"}           #: whirl direction markers


def _norm():
    return TwoSlopeNorm(**ZETA_NORM)


def _whirl_scatter(ax, x, y, c, whirl, cmap=CMAP, norm=None, s=18):
    """Scatter y(x) coloured by c (default: damping ratio scale), forward / backward whirl with
    different markers; returns the last scatter (for a colour bar) or None."""
    x, y, c, whirl = (np.asarray(a).ravel() for a in (x, y, c, whirl))
    norm = _norm() if norm is None else norm
    art = None
    for wh, mk in MARKERS.items():
        sel = (whirl == wh) & np.isfinite(y)
        if sel.any():
            art = ax.scatter(x[sel], y[sel], c=c[sel], marker=mk, cmap=cmap, norm=norm, s=s,
                             edgecolors="k", linewidths=0.3)
    for wh, mk in MARKERS.items():   # legend entries in neutral colour
        ax.plot([], [], marker=mk, ls="none", color="0.6", mec="k", mew=0.3, label=f"{wh} whirl")
    return art


def _mark_onset(ax, m, freq=False):
    if m.onset_rpm is None:
        return
    ax.axvline(m.onset_rpm, color="k", ls=":", lw=1.0, label=f"onset {m.onset_rpm:.0f} rpm")
    if freq and m.onset_frequency_hz is not None:
        ax.plot([m.onset_rpm], [m.onset_frequency_hz], marker="*", ms=13, color="k", ls="none")


# ------------------------------------------------------------------------------ Fig. 14a
@lru_cache(maxsize=4)
def campbell_damping_modes(design=None, spins_rpm=tuple(FIG5_SPINS_RPM), max_hz=100.0, zeta_max=0.9):
    """Exact complex modes of the didactic rotor on VE supports at the Fig. 5a spins (cached).

    Parameters
    ----------
    design : tuple (h1 [m], h2 [m], m [kg]), optional
        Default: the paper-style optimum.
    spins_rpm : tuple of float
        Spin speeds [rpm].
    max_hz : float
        Top of the frequency region [Hz] (from 1 Hz).
    zeta_max : float
        Largest |damping ratio| of the region [-] (0.9: every branch Fig. 5a shows).

    Returns
    -------
    list of ComplexModes, one per spin.

    Notebook: 11_stability.ipynb
    """
    s = didactic_ve_system(design)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return [complex_modes(s, float(rpm_to_rad_s(v)), max_hz, zeta_max=zeta_max) for v in spins_rpm]


@figure
def fig14a_campbell_damping(modes=None, spins_rpm=None, max_hz=100.0, crossings=None):
    """Companion of Fig. 5a: Campbell diagram of the didactic rotor on the optimised VE supports
    from the exact complex modes, each point coloured by its damping ratio zeta [-].

    Fig. 5a gives the crossings of the auxiliary Campbell diagram, frequencies only; here every
    eigenvalue s of the continued problem T(s) q = 0 with 1 Hz <= Im s / 2 pi <= ``max_hz`` and
    |zeta| <= 0.9 is shown at its damped frequency.

    Parameters
    ----------
    modes : list of ComplexModes, optional
        Precomputed, one per speed of ``spins_rpm`` (default :func:`campbell_damping_modes`).
    spins_rpm : array_like, optional
        Spin speeds [rpm] of ``modes`` (default Fig. 5a's 0-6000 rpm grid).
    max_hz : float
        Top of the frequency axis [Hz].
    crossings : list, optional
        Fig. 5a's points (:func:`rotorlib.modal.surface_crossings`) to overlay as black dots.

    Returns (fig, ax). Notebook: 11_stability.ipynb
    """
    spins_rpm = np.asarray(FIG5_SPINS_RPM if spins_rpm is None else spins_rpm, dtype=float)
    if modes is None:
        modes = campbell_damping_modes(None, tuple(float(v) for v in spins_rpm), float(max_hz))
    if len(modes) != len(spins_rpm):
        checks.fail("modes", None, f"hold one ComplexModes per speed of spins_rpm ({len(spins_rpm)})", f"{len(modes)}")
    fig, ax = new_figure()
    x = np.concatenate([np.full(len(m), v) for m, v in zip(modes, spins_rpm)])
    f = np.concatenate([m.frequency_hz for m in modes])
    z = np.concatenate([m.damping_ratio for m in modes])
    w = np.concatenate([np.asarray(m.whirl, dtype=object) for m in modes])
    art = _whirl_scatter(ax, x, f, z, w, s=26)
    if crossings:
        ax.plot(rad_s_to_rpm(np.array([p[0] for p in crossings])), rad_s_to_hz(np.array([p[2] for p in crossings])),
                "k.", ms=3, label="Fig. 5a crossings")
    ax.plot(spins_rpm, spins_rpm / 60.0, "k--", lw=1, label="1× (ω = Ω$_{rpm}$)")
    if art is not None:
        fig.colorbar(art, ax=ax, label="damping ratio ζ [-]")
    ax.set_xlim(spins_rpm.min(), spins_rpm.max())
    ax.set_ylim(0, max_hz * 1.04)                 # head-room: a marker at max_hz is not cut
    ax.set_xlabel("Spin speed [rpm]")
    ax.set_ylabel("Damped natural frequency [Hz]")
    ax.set_title("Fig. 14a — Campbell diagram coloured by damping (exact complex modes),\n"
                 "didactic rotor on the optimised VE supports", pad=26)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=4, fontsize=8, frameon=False)
    return fig, ax


# ------------------------------------------------------------------------------ Fig. 13
def _map_panel(ax, m, what="log_dec"):
    s = np.repeat(m.speeds_rpm[:, None], m.log_dec.shape[1], axis=1)
    if what == "log_dec":   # colour: damped frequency (the damping is the ordinate)
        art = _whirl_scatter(ax, s, m.log_dec, m.frequency_hz, m.whirl, cmap=FREQ_CMAP,
                             norm=Normalize(0.0, m.f_max_hz))
    else:                   # colour: damping ratio
        art = _whirl_scatter(ax, s, m.frequency_hz, m.damping_ratio, m.whirl)
    _mark_onset(ax, m, freq=what != "log_dec")
    if what == "log_dec":
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_yscale("symlog", linthresh=LINTHRESH)
        ax.set_ylabel(f"log decrement δ [-]\n(linear within ±{LINTHRESH:g})", fontsize=9)
        verdict = (f"unstable above {m.onset_rpm:.0f} rpm ({m.onset_frequency_hz:.1f} Hz, {m.onset_whirl})"
                   if m.onset_rpm is not None else
                   f"stable to {m.max_rpm:.0f} rpm, least δ = {m.min_log_decrement:.3f}")
        ax.set_title(f"{sm.LABELS[m.kind]}\n{verdict}", fontsize=9)
    else:
        ax.plot(m.speeds_rpm, m.speeds_rpm / 60.0, "k--", lw=0.8)
        ax.set_ylim(0, m.f_max_hz)
        ax.set_ylabel("damped frequency [Hz]")
        ax.set_title(sm.LABELS[m.kind], fontsize=9)
    ax.set_xlim(0, m.max_rpm)
    ax.set_xlabel("spin speed [rpm]")
    ax.grid(True, which="both", alpha=0.3)
    return art


def _maps_figure(case, maps, what, title):
    kinds = sm.MAP_KINDS[case]
    maps = dict(maps or {})
    for k in kinds:
        if k not in maps:
            maps[k] = sm.stability_map(case, k)
    fig, axes, panels = _panel_grid(len(kinds))
    art = None
    for ax, k in zip(panels, kinds):
        art = _map_panel(ax, maps[k], what) or art
    if what == "log_dec":   # one y range for every panel, with head-room for the top markers
        ld = np.concatenate([np.ravel(maps[k].log_dec) for k in kinds])
        ld = ld[np.isfinite(ld)]
        lo, hi = min(float(ld.min()), 0.0), max(float(ld.max()), LINTHRESH)
        top = hi * 2.0 if hi > LINTHRESH else hi + LINTHRESH
        bottom = -LINTHRESH if lo >= -LINTHRESH / 2 else (lo * 2.0 if lo < -LINTHRESH else lo - LINTHRESH / 2)
        for ax in panels:
            ax.set_ylim(bottom, top)
    _figure_legend(fig, panels)
    if art is not None:
        fig.colorbar(art, ax=panels, shrink=0.9,
                     label="damped frequency [Hz]" if what == "log_dec" else "damping ratio ζ [-]")
    fig.suptitle(title)
    return fig, axes


def _panel_grid(n):
    """(fig, axes, the n panels in use): 2 columns from 3 panels on, so that a notebook shows each panel
    at a readable size; an unused fourth slot is hidden and ``axes`` then holds the n panels (1-D)."""
    ncols = 1 if n == 1 else 2
    nrows = (n + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(PANEL_SIZE[0] * ncols + 1.2, PANEL_SIZE[1] * nrows + 0.6),
                             squeeze=False, layout="constrained")
    panels = list(axes.ravel()[:n])
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    if len(panels) < axes.size:          # the caller gets one axes per panel (a hidden slot is not one)
        axes = np.array(panels, dtype=object)
    return fig, axes, panels


def _figure_legend(fig, panels):
    """One legend for the figure, below the panels (never over the data), from every panel's entries."""
    seen = {}
    for ax in panels:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    if seen:
        fig.legend(list(seen.values()), list(seen), loc="outside lower center", ncols=min(4, len(seen)),
                   fontsize=8, frameon=False)


@figure
def fig13a_stability_didactic(maps=None):
    """Stability maps of the didactic rotor: log decrement of every mode in 1-500 Hz (|zeta| <= 0.5)
    against spin 0-45 000 rpm (3x the paper's range), for the roller bearing, the roller bearing
    in a VE sheet, the VE optimum and the sag-limited VE optimum; each point coloured by its damped
    frequency, forward / backward whirl by marker.

    Parameters
    ----------
    maps : dict, optional
        {kind: StabilityMap} precomputed (:func:`rotorlib.paper.stability_maps.stability_map`).

    Returns (fig, axes). Notebook: 11_stability.ipynb
    """
    return _maps_figure("didactic", maps, "log_dec",
                        "Fig. 13a — stability maps, didactic rotor (exact complex modes, 1-500 Hz, |ζ| ≤ 0.5)")


@figure
def fig13b_stability_commercial(maps=None):
    """Stability maps of the commercial rotor: log decrement of every mode in 1-200 Hz (|zeta| <= 0.5)
    against spin 0-30 000 rpm (3x the paper's range) for the calibrated journal bearing, the VE
    optimum and the journal bearing mounted in that VE support; the onset of instability marked;
    each point coloured by its damped frequency, forward / backward whirl by marker.

    Parameters
    ----------
    maps : dict, optional
        {kind: StabilityMap} precomputed.

    Returns (fig, axes). Notebook: 11_stability.ipynb
    """
    return _maps_figure("commercial", maps, "log_dec",
                        "Fig. 13b — stability maps, commercial rotor (exact complex modes, 1-200 Hz, |ζ| ≤ 0.5)")


@figure
def fig13c_campbell_commercial(maps=None):
    """Campbell diagrams of the commercial rotor (damped frequency of every mode in the region
    against spin, 0-30 000 rpm) coloured by damping ratio; the onset of instability marked by a
    vertical line and a star at the mode that loses stability.

    Parameters
    ----------
    maps : dict, optional
        {kind: StabilityMap} precomputed.

    Returns (fig, axes). Notebook: 11_stability.ipynb
    """
    return _maps_figure("commercial", maps, "frequency",
                        "Fig. 13c — Campbell diagrams coloured by damping, commercial rotor (1× dashed)")


# ------------------------------------------------------------------------------ Fig. 14b
@figure
def fig14b_root_locus_commercial(maps=None):
    """Root locus over speed of the commercial rotor: every eigenvalue of the map region in the
    s-plane (Re s [1/s] against the damped frequency Im s / 2 pi [Hz]), coloured by spin speed, for
    the journal bearing, the VE optimum and the journal bearing in the VE support. Re s > 0 is
    unstable; the dotted rays are zeta = 0.1, 0.3 and 0.5.

    Parameters
    ----------
    maps : dict, optional
        {kind: StabilityMap} precomputed.

    Returns (fig, axes). Notebook: 11_stability.ipynb
    """
    kinds = sm.MAP_KINDS["commercial"]
    maps = dict(maps or {})
    for k in kinds:
        if k not in maps:
            maps[k] = sm.stability_map("commercial", k)
    fig, axes, panels = _panel_grid(len(kinds))
    art = None
    for ax, k in zip(panels, kinds):
        m = maps[k]
        lam = m.eigenvalues
        spin = np.repeat(m.speeds_rpm[:, None], lam.shape[1], axis=1)
        ok = np.isfinite(lam)
        art = ax.scatter(lam.real[ok], lam.imag[ok] / (2 * np.pi), c=spin[ok], cmap="plasma", s=16,
                         vmin=0.0, vmax=m.max_rpm, edgecolors="k", linewidths=0.2)
        ax.axvline(0.0, color="k", lw=0.9)
        ax.set_ylim(0, m.f_max_hz)
        _zeta_rays(ax, m.f_max_hz)
        ax.set_xlabel("Re s [1/s]  (> 0: unstable)")
        ax.set_ylabel("Im s / 2π [Hz]")
        verdict = f"onset {m.onset_rpm:.0f} rpm" if m.onset_rpm is not None else f"stable to {m.max_rpm:.0f} rpm"
        ax.set_title(f"{sm.LABELS[k]}\n{verdict}", fontsize=9)
        ax.grid(True, alpha=0.3)
    fig.colorbar(art, ax=panels, label="spin speed [rpm]", shrink=0.9)
    fig.suptitle("Fig. 14b — root locus over speed, commercial rotor (exact complex modes, 1-200 Hz, |ζ| ≤ 0.5)")
    return fig, axes


def _zeta_rays(ax, f_max_hz, zetas=(0.1, 0.3, 0.5)):
    """Dotted rays of constant damping ratio, Re s = -zeta / sqrt(1 - zeta^2) Im s, each labelled where it
    leaves the axes (the x range is the data's, fixed before the rays are drawn)."""
    x0, x1 = ax.get_xlim()
    for z in zetas:
        slope = -z / np.sqrt(1 - z ** 2) * 2 * np.pi          # Re s per Hz of Im s / 2 pi
        f_end = min(f_max_hz, x0 / slope) if slope < 0 else f_max_hz
        ax.plot([0.0, slope * f_end], [0.0, f_end], color="0.45", ls=":", lw=0.9)
        ax.annotate(f"ζ = {z:g}", (slope * f_end, f_end), xytext=(3, -10) if f_end < f_max_hz else (2, -9),
                    textcoords="offset points", fontsize=7, color="0.3")
    ax.set_xlim(x0, x1)
