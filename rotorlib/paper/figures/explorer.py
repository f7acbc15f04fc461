"""Figures of the explorer (notebook 10): a design's response and transmissibility, and a
temperature sweep. Inputs are explorer states (:func:`rotorlib.paper.explorer.explorer_state`),
already in edge units (rpm, um, degC).

The live explorer keeps one :class:`ExplorerFigure` for the life of the UI and only changes its
artists' data (``set_data``, axis limits); nothing here lays out or rebuilds a figure per update.

Notebook: 10_explorer.ipynb
"""
from functools import lru_cache

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import LogLocator, NullFormatter

from ... import checks
from ...plots.common import COLORS, new_figure

FIGSIZE = (11.0, 4.0)  #: in, the explorer figure
DPI = 80  #: dots per inch of the live canvas (fewer pixels to render and send per update)
TRANSMISSIBILITY_COLORS = ("tab:green", "tab:purple")


def _state_label(s):
    return (f"h1 {s['h1_mm']:.1f} mm, h2 {s['h2_mm']:.1f} mm, m {s['m_kg']:.1f} kg, "
            f"{s['T_C']:.0f} °C, {s['material']}")


def _log_limits(arrays, low_floor=None, pad=1.6):
    """(bottom, top) of a log axis holding every positive value of ``arrays``, padded by ``pad``."""
    hi = max(float(np.max(a)) for a in arrays)
    lo = min(float(np.min(a[a > 0])) for a in arrays)
    if low_floor is not None:
        lo = max(lo, low_floor)
    return lo / pad, hi * pad


class ExplorerFigure:
    """The explorer's two panels -- probe amplitude [um] and transmissibility [-] vs speed [rpm] --
    drawn once; :meth:`update` changes the data of the existing artists and the axis limits.

    Parameters
    ----------
    state : dict
        An explorer state (:func:`rotorlib.paper.explorer.explorer_state`), drawn in colour.
    reference : dict, optional
        A second state drawn dashed in grey, fixed (the paper-style optimum in the explorer).
    figure : matplotlib.figure.Figure, optional
        Figure to draw into (the live explorer passes one attached to an ipympl canvas); default
        a new pyplot figure of size :data:`FIGSIZE`.
    title : bool
        Write the design into the figure title (static figures); the live explorer leaves it to
        its readout.

    Attributes
    ----------
    fig : Figure
    axes : ndarray of 2 Axes (amplitude, transmissibility)
    lines : dict of the artists that :meth:`update` changes

    Examples
    --------
    >>> from rotorlib.paper.explorer import explorer_state
    >>> from matplotlib.figure import Figure
    >>> s = explorer_state(10.0, 10.0, 5.0, 25.0, "Butylic")
    >>> ef = ExplorerFigure(s, figure=Figure())
    >>> line = ef.lines["amplitude"]
    >>> ef.update(explorer_state(12.0, 10.0, 5.0, 25.0, "Butylic")) is ef.fig   # same figure, new data
    True
    >>> ef.lines["amplitude"] is line
    True

    Notebook: 10_explorer.ipynb
    """

    def __init__(self, state, reference=None, figure=None, title=True):
        if figure is None:
            fig, axes = new_figure(1, 2, figsize=FIGSIZE)
        else:
            fig = figure
            axes = np.array(fig.subplots(1, 2))
        self.fig, self.axes, self.reference, self.title = fig, axes, reference, bool(title)
        a, t = axes
        self.lines = {}
        if reference is not None:
            a.plot(reference["speeds_rpm"], reference["amplitude_um"], color="0.45", ls="--", lw=1.5,
                   label=f"paper-style optimum (peak {reference['peak_um']:.3g} µm)")
            for j, ls in enumerate(("--", ":")):
                t.plot(reference["speeds_rpm"], reference["transmissibility"][:, j], color="0.45", ls=ls, lw=1.2,
                       label=f"optimum, support {j + 1}")
        self.lines["amplitude"], = a.plot(state["speeds_rpm"], state["amplitude_um"], color=COLORS["ve"], lw=2.0,
                                          label="this design")
        self.lines["peak"], = a.plot([state["peak_rpm"]], [state["peak_um"]], "o", color=COLORS["ve"],
                                     label="its peak")
        for j, col in enumerate(TRANSMISSIBILITY_COLORS):
            self.lines[f"tr{j}"], = t.plot(state["speeds_rpm"], state["transmissibility"][:, j], color=col, lw=1.8,
                                           label=f"support {j + 1}")
        a.set_ylabel(f"displacement amplitude at {state['probe_m']:.2f} m [µm]")
        t.set_ylabel("transmitted / applied force [-]")
        for x, title in zip(axes, ("unbalance response", "transmissibility (z)")):
            x.set_yscale("log")
            # minor ticks at 2 and 5 per decade only: every tick is a few artists, and a full redraw
            # (when a limit changes) costs ~20 % less than with the default eight per decade
            x.yaxis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
            x.yaxis.set_minor_formatter(NullFormatter())
            x.set_xlabel("speed [rpm]")
            x.set_xlim(0.0, float(state["speeds_rpm"][-1]))
            x.grid(True, which="both", alpha=0.3)
            # above the axes, clear of the curves: an update redraws only what lies inside the axes
            x.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0.0, 1.01), ncol=2, frameon=False,
                     borderaxespad=0.0, handlelength=2.5)
            x.set_title(title, pad=34 if reference is not None else 22, fontsize=10)
        self.suptitle = fig.suptitle("", fontsize=10)
        self._has_limits, self._background, self._background_key = False, None, None
        self._backgrounds = {}        # (canvas size, dpi, title, y limits) -> rendered background
        self._limits(state)
        self._title(state)
        fig.tight_layout()            # once: the axes keep these positions for the life of the figure
        fig.set_layout_engine("none")

    @property
    def dynamic(self):
        """The artists an update changes (the design's curves and its peak marker)."""
        return [self.lines["amplitude"], self.lines["peak"]] + [self.lines[f"tr{j}"]
                                                               for j in range(len(TRANSMISSIBILITY_COLORS))]

    @property
    def overlay(self):
        """Artists drawn above the curves inside the axes (the spines): redrawn after them on a
        blit, so that a blit gives the same pixels as a full draw. (The legends sit above the axes.)"""
        return [sp for ax in self.axes for sp in ax.spines.values() if sp.get_visible()]

    def _wanted(self, state):
        """Data ranges the axes must show: ((amp lo, amp hi), (tr lo, tr hi))."""
        ref = self.reference
        amps = [state["amplitude_um"]] + ([ref["amplitude_um"]] if ref is not None else [])
        # the response spans decades below the peak; 1e-3 of the smaller peak keeps the resonance readable
        floor = 1e-3 * min(state["peak_um"], ref["peak_um"] if ref is not None else np.inf)
        trs = [state["transmissibility"]] + ([ref["transmissibility"]] if ref is not None else [])
        return _log_limits(amps, low_floor=floor, pad=1.0), _log_limits(trs, pad=1.0)

    def _limits(self, state):
        """Set the y limits only when the data leave them or leave them mostly empty, so that most
        updates keep the axes -- and their ticks -- unchanged. Limits are whole decades (log axes,
        at least a factor 2 of headroom each side, at most 2 decades), so that the same few pairs
        recur and their rendered backgrounds can be reused (:meth:`render`). Returns True when a
        limit changed."""
        changed = False
        for ax, (lo, hi) in zip(self.axes, self._wanted(state)):
            cur = ax.get_ylim() if self._has_limits else None
            if cur is None or not (cur[0] <= lo and cur[1] >= hi * 1.1 and cur[0] >= lo / 100.0 and cur[1] <= hi * 100.0):
                ax.set_ylim(10.0 ** np.floor(np.log10(lo / 2.0)), 10.0 ** np.ceil(np.log10(hi * 2.0)))
                changed = True
        self._has_limits = True
        self.limits_changed = changed
        return changed

    def _title(self, state):
        if self.title:
            self.suptitle.set_text(f"{state['case']} rotor - {_state_label(state)} - "
                                   f"static sag (support weight included) {state['static_sag_mm']:.2f} mm")

    def update(self, state):
        """Show another state in the same artists (data and, when needed, axis limits; no layout,
        no new artists). Returns the figure; a caller that does not use :meth:`render` asks the
        canvas to redraw (``draw_idle``)."""
        x = state["speeds_rpm"]
        self.lines["amplitude"].set_data(x, state["amplitude_um"])
        self.lines["peak"].set_data([state["peak_rpm"]], [state["peak_um"]])
        for j in range(len(TRANSMISSIBILITY_COLORS)):
            self.lines[f"tr{j}"].set_data(x, state["transmissibility"][:, j])
        if self._limits(state):
            self._background = None
        self._title(state)
        return self.fig

    def render(self):
        """Render the figure into its Agg-based canvas's buffer (Agg, webagg, ipympl): the axes,
        ticks, grid and reference curves are drawn in full only when the limits, the title or the
        canvas size changed, and kept as a background; otherwise the background is restored and
        only :attr:`dynamic` is drawn over it. Backgrounds are kept per (canvas size, title, y limits),
        so returning to limits seen before is a blit too. Returns 'full' or 'blit'. The caller sends
        the buffer (``canvas.blit()`` on ipympl).
        """
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        canvas = self.fig.canvas
        if not isinstance(canvas, FigureCanvasAgg):
            raise TypeError(f"render needs an Agg-based canvas; got {type(canvas).__name__}")
        key = (canvas.get_width_height(physical=True), self.fig.dpi, self.suptitle.get_text(),
               tuple(tuple(ax.get_ylim()) for ax in self.axes))
        if self._background is None or self._background_key != key:
            self._background = self._backgrounds.get(key)
            self._background_key = key if self._background is not None else None
        if self._background is None:
            hidden = self.dynamic + self.overlay
            for a in hidden:
                a.set_visible(False)
            try:
                FigureCanvasAgg.draw(canvas)        # into the buffer only (no send on webagg/ipympl)
                self._background = canvas.copy_from_bbox(self.fig.bbox)
                self._background_key = key
                if len(self._backgrounds) >= 24:        # a few MB each at most; keep the recent ones
                    self._backgrounds.pop(next(iter(self._backgrounds)))
                self._backgrounds[key] = self._background
            finally:
                for a in hidden:
                    a.set_visible(True)
            mode = "full"
        else:
            canvas.restore_region(self._background)
            mode = "blit"
        # the same order as a full draw: curves (zorder 2), then spines (2.5) and legends (5)
        for a in self.dynamic + self.overlay:
            a.axes.draw_artist(a)
        return mode


def plot_explorer(state, reference=None):
    """Draw an explorer state: probe amplitude [um] and transmissibility of both supports vs speed.

    A still of what the live explorer shows (:class:`ExplorerFigure` on a new pyplot figure).

    Parameters
    ----------
    state : dict
        From :func:`rotorlib.paper.explorer.explorer_state`.
    reference : dict, optional
        A second state drawn dashed in grey (the paper-style optimum in the explorer).

    Returns
    -------
    fig, axes (2,)

    Notebook: 10_explorer.ipynb
    """
    ef = ExplorerFigure(state, reference)
    return ef.fig, ef.axes


def _import_ipympl():
    """ipympl's backend module, imported without its side effect: importing the ipympl package
    switches matplotlib's backend to ipympl (``matplotlib.use``), which would turn every later
    pyplot figure of the notebook into a widget. The backend in use before is restored."""
    import sys

    import matplotlib
    if "ipympl.backend_nbagg" in sys.modules:
        return sys.modules["ipympl.backend_nbagg"]
    pyplot = sys.modules.get("matplotlib.pyplot")
    old = pyplot.get_backend() if pyplot is not None else matplotlib.rcParams._get("backend")
    import ipympl.backend_nbagg as nbagg
    if pyplot is not None:
        if pyplot.get_backend() != old:
            pyplot.switch_backend(old)
    else:
        matplotlib.rcParams["backend"] = old
    return nbagg


def png_rgba(pixels, level=1):
    """Encode an (h, w, 4) uint8 RGBA array as PNG bytes: no row filter, zlib at ``level``.

    The live canvas sends a PNG of the changed pixels per update (the rest transparent-black,
    mostly zeros); PIL's encoder spends ~15 ms choosing row filters on such an image, zlib at
    level 1 alone ~3 ms. Any PNG decoder reads the result (``tests/test_widgets.py`` decodes it
    with PIL).

    Notebook: 10_explorer.ipynb
    """
    import struct
    import zlib
    a = np.asarray(pixels)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] != 4:
        checks.fail("pixels", None, "be an (h, w, 4) uint8 array", f"{a.dtype} of shape {a.shape}")
    h, w, _ = a.shape
    raw = np.zeros((h, 4 * w + 1), np.uint8)          # each row: filter type 0, then RGBA bytes
    raw[:, 1:] = a.reshape(h, 4 * w)

    def chunk(tag, body):
        return struct.pack(">I", len(body)) + tag + body + struct.pack(">I", zlib.crc32(tag + body) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw.tobytes(), level)) + chunk(b"IEND", b""))


@lru_cache(maxsize=None)
def _live_canvas_class():
    """ipympl's canvas widget with a faster PNG encoding of the changed pixels (:func:`png_rgba`
    instead of PIL: the same image, a fifth of the time)."""
    Canvas = _import_ipympl().Canvas

    class LiveCanvas(Canvas):
        def get_diff_image(self):
            # matplotlib's FigureCanvasWebAggCore.get_diff_image (3.11), encoded by png_rgba
            if not self._png_is_old:
                return None
            pixels = np.asarray(self.get_renderer().buffer_rgba())
            buff = pixels.view(np.uint32).squeeze(2)
            if self._force_full or buff.shape != self._last_buff.shape or (pixels[:, :, 3] != 255).any():
                self.set_image_mode("full")
                output = buff
            else:
                self.set_image_mode("diff")
                output = np.where(buff != self._last_buff, buff, 0)
            self._last_buff = buff.copy()
            self._force_full = False
            self._png_is_old = False
            return png_rgba(output.view(dtype=np.uint8).reshape((*output.shape, 4)))

    return LiveCanvas


def live_figure(figsize=FIGSIZE):
    """A matplotlib Figure on an ipympl canvas widget (not registered with pyplot, so it works
    whatever ``%matplotlib`` backend the notebook uses); returns (fig, canvas).

    Notebook: 10_explorer.ipynb
    """
    FigureManager = _import_ipympl().FigureManager
    fig = Figure(figsize=figsize, dpi=DPI)
    canvas = _live_canvas_class()(fig)
    FigureManager(canvas, 0)          # the manager wires the canvas's messages; not put in pyplot's registry
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.resizable = False
    return fig, canvas


def plot_temperature_sweep(sweeps, reference_T_C=None, band_C=None):
    """Peak amplitude [um, log] against sheet temperature [degC] for one or more sweeps.

    Parameters
    ----------
    sweeps : sequence of (label, dict from :func:`rotorlib.paper.explorer.temperature_sweep`)
    reference_T_C : float, optional
        Temperature the design was optimised at [degC] (vertical line).
    band_C : (float, float), optional
        A temperature band [degC] to shade (e.g. the 0-50 degC service band).

    Returns
    -------
    fig, ax

    Notebook: 10_explorer.ipynb
    """
    fig, ax = new_figure()
    for label, s in sweeps:
        ax.semilogy(s["T_C"], s["peak_um"], marker="o", ms=3, label=label)
    if band_C is not None:
        ax.axvspan(*band_C, color="0.9", zorder=0, label=f"{band_C[0]:.0f}-{band_C[1]:.0f} °C band")
    if reference_T_C is not None:
        ax.axvline(reference_T_C, color="0.4", ls=":", label=f"optimised at {reference_T_C:.0f} °C")
    ax.set_xlabel("sheet temperature [°C]")
    ax.set_ylabel("peak amplitude at the probe [µm]")
    ax.set_title("Detuning with temperature: peak of the unbalance response over the speed grid")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9)
    return fig, ax
