"""Plot helpers for the rotor in time: run-up envelopes, waterfalls, orbit animations.

Each returns matplotlib objects and never shows; units at the edge (rpm, um, Hz).

Notebooks: 15_run_up.ipynb, 16_oil_whip.ipynb
"""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import animation

from ..units import m_to_um, rad_s_to_rpm
from .common import FIGSIZE, figure_and_axes


def plot_runup(runs, steady=None, ax=None, title=None):
    """Amplitude at the probe [um, log] against spin [rpm] for runs, with steady-state curves.

    Parameters
    ----------
    runs : sequence of (label, spin [rad/s] (nt,), amplitude [m] (nt,))
    steady : sequence of (label, spin [rad/s], amplitude [m]), optional
        Drawn dashed.
    ax : matplotlib Axes, optional

    Returns
    -------
    (fig, ax)

    Examples
    --------
    >>> fig, ax = plot_runup([("run", np.linspace(0, 600, 50), np.full(50, 1e-5))])
    >>> ax.get_xlabel()
    'Spin [rpm]'

    Notebook: 15_run_up.ipynb
    """
    fig, ax = figure_and_axes(ax, FIGSIZE)
    for lab, w, a in runs:
        ax.plot(rad_s_to_rpm(np.asarray(w)), m_to_um(np.asarray(a)), lw=0.8, label=lab)
    for lab, w, a in steady or ():
        ax.plot(rad_s_to_rpm(np.asarray(w)), m_to_um(np.asarray(a)), "k--", lw=1.0, label=lab)
    ax.set_yscale("log")
    ax.set_xlabel("Spin [rpm]")
    ax.set_ylabel("Amplitude at the probe [µm]")
    if title:
        ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return fig, ax


def plot_waterfall(spins, freqs, amp, ax=None, title=None, whip_hz=None, floor=1e-3):
    """Waterfall as an image: frequency [Hz] against spin [rpm], colour = log10 amplitude [um],
    with the 1x line (forward whirl at the spin frequency) and an optional whip frequency line.

    Returns (fig, ax).

    Examples
    --------
    >>> s = np.linspace(100, 1000, 5); f = np.linspace(-200, 200, 41)
    >>> fig, ax = plot_waterfall(s, f, np.full((5, 41), 1e-6))
    >>> ax.get_ylabel()
    'Whirl frequency [Hz] (< 0: backward)'

    Notebook: 16_oil_whip.ipynb
    """
    fig, ax = figure_and_axes(ax, FIGSIZE)
    rpm = rad_s_to_rpm(np.asarray(spins))
    a = np.log10(np.maximum(m_to_um(np.asarray(amp)), floor))
    im = ax.pcolormesh(rpm, freqs, a.T, shading="nearest", cmap="viridis")
    fig.colorbar(im, ax=ax, label="log10 amplitude [µm]")
    ax.plot(rpm, rpm / 60.0, "w--", lw=0.8, label="1x")
    if whip_hz is not None:
        ax.axhline(whip_hz, color="r", ls=":", lw=1.0, label=f"unstable mode {whip_hz:.1f} Hz")
    ax.set_xlabel("Spin [rpm]")
    ax.set_ylabel("Whirl frequency [Hz] (< 0: backward)")
    ax.legend(fontsize=8, loc="lower right")
    if title:
        ax.set_title(title)
    return fig, ax


def plot_waterfall_time(times, spins, freqs, amp, ax=None, title=None, whip_hz=None, floor=1e-3):
    """Waterfall against time: frequency [Hz] against the windows' centre time [s], colour = log10
    amplitude [um], with the 1x line (the spin frequency at each window) and an optional whip
    frequency line; for runs that dwell at one speed, where a waterfall against spin folds up.

    Parameters
    ----------
    times : (nw,) window centres [s]; spins : (nw,) their mean spin [rad/s]
    freqs : (nf,) [Hz]; amp : (nw, nf) [m] (rotorlib.spectra.waterfall)
    ax : matplotlib Axes, optional
    whip_hz : float, optional
        Drawn as a dotted line [Hz].

    Returns
    -------
    (fig, ax)

    Examples
    --------
    >>> t = np.linspace(0.5, 9.5, 10); f = np.linspace(0, 250, 26)
    >>> fig, ax = plot_waterfall_time(t, np.full(10, 1000.0), f, np.full((10, 26), 1e-6), whip_hz=36.0)
    >>> ax.get_xlabel()
    't [s]'

    Notebook: 16_oil_whip.ipynb
    """
    fig, ax = figure_and_axes(ax, FIGSIZE)
    a = np.log10(np.maximum(m_to_um(np.asarray(amp)), floor))
    im = ax.pcolormesh(np.asarray(times), freqs, a.T, shading="nearest", cmap="viridis")
    fig.colorbar(im, ax=ax, label="log10 amplitude [µm]")
    ax.plot(times, rad_s_to_rpm(np.asarray(spins)) / 60.0, "w--", lw=0.8, label="1x")
    if whip_hz is not None:
        ax.axhline(whip_hz, color="r", ls=":", lw=1.0, label=f"unstable mode {whip_hz:.1f} Hz")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("Whirl frequency [Hz] (< 0: backward)")
    ax.legend(fontsize=8, loc="lower right")
    if title:
        ax.set_title(title)
    return fig, ax


#: the glyphs of matplotlib's JavaScript player buttons, drawn from the page's own fonts (no icon font)
_PLAYER_CSS = """<style>
.anim-buttons .fa {font-style: normal; font-family: sans-serif; display: inline-block; min-width: 1em}
.anim-buttons .fa-minus:before {content: "\\2212"} .anim-buttons .fa-plus:before {content: "+"}
.anim-buttons .fa-fast-backward:before {content: "\\21E4"} .anim-buttons .fa-step-backward:before {content: "\\2039"}
.anim-buttons .fa-play:before {content: "\\25B6"} .anim-buttons .fa-pause:before {content: "\\275A\\275A"}
.anim-buttons .fa-step-forward:before {content: "\\203A"} .anim-buttons .fa-fast-forward:before {content: "\\21E5"}
.anim-buttons .fa-flip-horizontal {transform: scaleX(-1)}
</style>"""


def offline_jshtml(anim, **kwargs):
    """``anim.to_jshtml(**kwargs)`` without its one external request: matplotlib's player links the
    Font Awesome style sheet from a CDN for its button icons; here the link is replaced by a small
    inline style that draws the same buttons with plain Unicode glyphs, so the player works offline
    (JupyterLab, voila, a static HTML export, the book).

    Parameters
    ----------
    anim : matplotlib.animation.Animation
    **kwargs
        Passed to ``to_jshtml`` (fps, embed_frames, default_mode).

    Returns
    -------
    str
        Self-contained HTML: no ``http`` link.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots(dpi=20)
    >>> line, = ax.plot([0, 1], [0, 1])
    >>> html = offline_jshtml(FuncAnimation(fig, lambda k: (line,), frames=2))
    >>> plt.close(fig)
    >>> "http" in html, "anim-buttons" in html
    (False, True)

    Notebook: 15_run_up.ipynb
    """
    import re
    # a frame is drawn once, by the writer's savefig: the animation's own draw_idle after each frame (an immediate
    # full draw on a non-interactive canvas) would only draw it a second time, so it waits meanwhile
    canvas = anim._fig.canvas
    own, before = "draw_idle" in vars(canvas), canvas.draw_idle
    canvas.draw_idle = lambda *args, **kw: None
    try:
        html = anim.to_jshtml(**kwargs)
    finally:
        if own:
            canvas.draw_idle = before
        else:
            del canvas.draw_idle                 # the class's method again
    html, n = re.subn(r"<link[^>]*font-awesome[^>]*>", lambda m: _PLAYER_CSS, html)
    if n != 1 or "http" in html:    # matplotlib changed its player: fail loudly rather than ship a CDN link
        raise RuntimeError("matplotlib's JavaScript player no longer has the one Font Awesome link "
                           "offline_jshtml replaces; update rotorlib/plots/time.py")
    return html


def orbit_animation(t, spin, q_probe, y_nodes, w_nodes, frames=80, trail_s=0.05, dpi=60, interval=80):
    """Animation of a run: the orbit at the probe (with a trailing trace) and the deflected shaft.

    Parameters
    ----------
    t : (nt,) [s]; spin : (nt,) [rad/s]
    q_probe : (nt, 2) u, w at the probe [m]
    y_nodes : (nn,) node positions [m]; w_nodes : (nt, nn) vertical deflection of every node [m]
    frames : int, <= 200 (JavaScript animations embed every frame)
    trail_s : float, the orbit trace's length [s]

    Returns
    -------
    (fig, axes, anim)
        anim is a matplotlib FuncAnimation; ``anim.to_jshtml()`` gives a self-contained HTML player.

    Examples
    --------
    >>> t = np.linspace(0, 0.1, 101)
    >>> q = np.c_[np.sin(60 * t), np.cos(60 * t)] * 1e-5
    >>> fig, ax, anim = orbit_animation(t, 60 + 0 * t, q, np.linspace(0, 1, 5), np.outer(q[:, 1], np.ones(5)), frames=5)
    >>> len(ax)
    2

    Notebook: 15_run_up.ipynb
    """
    frames = int(min(max(frames, 2), 200))
    idx = np.linspace(0, len(t) - 1, frames).round().astype(int)
    fig, (ao, ash) = plt.subplots(1, 2, figsize=(8.0, 3.4), dpi=dpi, gridspec_kw=dict(width_ratios=[1, 1.6]))
    um = m_to_um(np.asarray(q_probe))
    lim = 1.1 * np.abs(um).max()
    ao.set_xlim(-lim, lim)
    ao.set_ylim(-lim, lim)
    ao.set_aspect("equal")
    ao.set_xlabel("u [µm]")
    ao.set_ylabel("w [µm]")
    trace, = ao.plot([], [], lw=0.8)
    dot, = ao.plot([], [], "o", ms=4)
    wn = m_to_um(np.asarray(w_nodes))
    wl = 1.1 * np.abs(wn).max()
    ash.set_xlim(float(y_nodes[0]), float(y_nodes[-1]))
    ash.set_ylim(-wl, wl)
    ash.set_xlabel("Axial position [m]")
    ash.set_ylabel("w [µm]")
    shaft, = ash.plot(y_nodes, wn[0], "-o", ms=2, lw=1.2)
    label = ash.text(0.02, 0.92, "", transform=ash.transAxes, fontsize=8)
    ntrail = max(int(round(trail_s / (t[1] - t[0]))), 2)
    fig.tight_layout()
    fig.set_layout_engine(None)      # laid out once: the frames' savefig would otherwise draw every frame first

    def draw(k):
        i = idx[k]
        a = max(0, i - ntrail)
        trace.set_data(um[a:i + 1, 0], um[a:i + 1, 1])
        dot.set_data(um[i:i + 1, 0], um[i:i + 1, 1])
        shaft.set_ydata(wn[i])
        label.set_text(f"t = {t[i]:.3f} s, {rad_s_to_rpm(spin[i]):.0f} rpm")
        return trace, dot, shaft, label

    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=interval, blit=False)
    draw(0)
    return fig, (ao, ash), anim
