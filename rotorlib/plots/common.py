"""Shared plotting conventions (figure sizes, axis labels in edge units).

Every function here returns matplotlib objects and never calls plt.show().
"""
import matplotlib.pyplot as plt

from .. import checks
from ..units import m_to_um, rad_s_to_hz, rad_s_to_rpm  # noqa: F401

FIGSIZE = (7.0, 4.2)
FIGSIZE_TALL = (7.0, 6.0)
COLORS = {"roller": "tab:blue", "roller_sheet": "tab:orange", "ve": "tab:green", "journal": "tab:red",
          "dof": "tab:blue", "gep": "tab:orange"}
LABELS = {"roller": "Roller bearing", "roller_sheet": "Roller bearing + VE sheet", "ve": "VE support",
          "journal": "Journal bearing"}


def new_figure(nrows=1, ncols=1, figsize=None, **kw):
    """A new (fig, ax) pair with the workbook's defaults."""
    fig, ax = plt.subplots(nrows, ncols, figsize=figsize or (FIGSIZE if nrows == 1 else FIGSIZE_TALL), **kw)
    return fig, ax


def figure_and_axes(ax=None, figsize=None):
    """(fig, ax): ``ax``'s figure when an axes is given, else a new figure of ``figsize`` (default FIGSIZE)."""
    if ax is None:
        return plt.subplots(figsize=figsize or FIGSIZE)
    return ax.figure, ax


def amplitude_phase_axes(title=None):
    """(fig, (ax_amp, ax_phase)): log amplitude [um] over phase [deg], speed [rpm] below, as in Figs. 7, 9, 12."""
    fig, (a, p) = plt.subplots(2, 1, figsize=FIGSIZE_TALL, sharex=True, gridspec_kw=dict(height_ratios=[2, 1]))
    a.set_yscale("log")
    a.set_ylabel("Displ. [µm]")
    p.set_ylabel("Phase [°]")
    p.set_xlabel("Frequency [rpm]")
    p.set_ylim(-200, 200)
    for x in (a, p):
        x.grid(True, which="both", alpha=0.3)
    if title:
        a.set_title(title)
    return fig, (a, p)


def readable_log_ticks(axis, fmt="{:g}"):
    """Label a logarithmic axis with plain numbers (0.5, 1, 2, 5, 10 ...) that a reader can read,
    also when the data span less than a decade (matplotlib then labels no tick at all).

    Call it after the data and limits are set. The labelled ticks are 1, 2, 5 per decade (1, 2, 3, 5
    when the axis spans less than about two decades, 1-9 when less than a third of one); the minor
    ticks stay unlabelled; an axis that would get fewer than four labels gets 1, 1.5, 2, 3, 4, 5, 7.

    Parameters
    ----------
    axis : matplotlib.axis.Axis
        ``ax.xaxis`` or ``ax.yaxis`` of a log-scaled axes.
    fmt : str
        Format of a label (default ``"{:g}"``).

    Returns
    -------
    list of float
        The labelled tick values inside the limits.

    Notebook: 13_pareto_and_area.ipynb

    Examples
    --------
    >>> fig, ax = new_figure()
    >>> _ = ax.semilogy([1, 2], [12.0, 60.0])
    >>> _ = ax.set_ylim(11.0, 70.0)
    >>> readable_log_ticks(ax.yaxis)
    [15.0, 20.0, 30.0, 40.0, 50.0, 70.0]
    >>> plt.close(fig)
    """
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter
    import numpy as np
    ax = axis.axes
    lo, hi = sorted(ax.get_xlim() if axis is ax.xaxis else ax.get_ylim())   # the getters apply autoscaling
    if not (lo > 0 and np.isfinite(hi)):
        checks.fail("axis", None, "be a log axis with positive finite limits", f"({lo!r}, {hi!r})")
    span = np.log10(hi / lo)
    decades = range(int(np.floor(np.log10(lo))), int(np.ceil(np.log10(hi))) + 1)

    def inside(subs):
        return [t for t in (float(f"{m * 10.0 ** e:.12g}") for e in decades for m in subs) if lo <= t <= hi]

    ticks = inside((1, 2, 5) if span > 2.2 else ((1, 2, 3, 5) if span > 0.5 else tuple(range(1, 10))))
    if len(ticks) < 4:                       # a short axis: finer steps, still round numbers
        ticks = inside((1, 1.5, 2, 3, 4, 5, 7) if span > 0.5 else tuple(range(1, 10)))
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_major_formatter(FuncFormatter(lambda v, _: fmt.format(v)))
    axis.set_minor_formatter(NullFormatter())
    return ticks
