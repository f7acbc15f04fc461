"""The tasks of ``python -m rotorlib.paper``, grouped so that they can run in parallel processes.

Each task is a function of plain arguments that returns plain data (picklable), so that a
``concurrent.futures`` process pool can run it. Results that several figures share are
cached per process (``functools.lru_cache`` in :mod:`rotorlib.paper.results`, ``design``,
``stability_maps``), so a figure goes into the task that already computed what it needs:

* ``summary`` -- :func:`rotorlib.paper.report.summary` without its stability entries (the responses,
  the optima, the robust optima), then the figures drawn from those caches (``SUMMARY_FIGURES``);
* ``stability`` -- the stability maps and the summary's entries from them
  (:func:`rotorlib.paper.report.stability_part`, put in with :func:`rotorlib.paper.report.merge`), then the
  figures drawn from those maps (``STABILITY_FIGURES``);
* ``campbell`` -- Fig. 5a-c, which share one Campbell surface;
* ``front`` -- one Pareto front each (the three are independent), then ``service_pareto`` is
  drawn from the fronts the tasks returned;
* ``figures`` -- every other figure (a new figure in ``report.FIGURES`` lands here without edits), in
  ``FIGURE_CHUNKS`` tasks (:func:`figure_chunks`), so that a worker done with its long task draws a share;
* ``timings`` -- the timing rows of claims.md (:func:`rotorlib.paper.report.timings`), submitted last.

Running the tasks serially in one process (``--jobs 1``) gives the same files: each task computes
the same numbers whichever process runs it (summary.json and every PNG were byte-identical between a
serial and a 2-process run; ``tests/test_paper_main.py`` checks the task partition).

Notebook: 00_index.ipynb
"""
import time
from pathlib import Path

from ..threads import single_threaded

SUMMARY_FIGURES = ("service_band_sweep", "service_price_of_robustness",
                   "service_strain")  #: figures drawn after the summary (from its robust optima)
STABILITY_FIGURES = ("fig13a_stability_didactic", "fig13b_stability_commercial", "fig13c_campbell_commercial",
                     "fig14a_campbell_damping", "fig14b_root_locus_commercial")  #: drawn after the stability maps
CAMPBELL_FIGURES = ("fig05a_campbell", "fig05b_auxiliary_campbell", "fig05c_campbell_3d")  #: one surface
FRONTS = (("didactic", False), ("commercial", False), ("commercial", True))  #: (case, area) of service_pareto
DPI = 110  #: resolution of the PNG files [dots per inch]


def all_figures():
    """Every figure the main job writes, in order: ``report.FIGURES`` then the service figures.

    Examples
    --------
    >>> names = all_figures()
    >>> names[0], "service_pareto" in names
    ('fig01_viscoelastic_support', True)
    """
    from .figures.service import SERVICE_FIGURES
    from .report import FIGURES
    return list(FIGURES) + list(SERVICE_FIGURES)


@single_threaded
def shared_setup():
    """Compute what every task needs -- the paper-style optima of both cases (cached per process,
    :func:`rotorlib.paper.results.optimum`) -- so that forked workers inherit it instead of each
    recomputing it. Returns the two optima."""
    from . import results
    return tuple(results.optimum(case) for case in ("didactic", "commercial"))


def _agg():
    import matplotlib
    matplotlib.use("Agg")


def draw(name, out, **data):
    """Draw the figure ``name`` of :mod:`rotorlib.paper.figures` into ``out/name.png``.

    Parameters
    ----------
    name : str
        Function name in :mod:`rotorlib.paper.figures`.
    out : str or Path
        Output directory (exists).
    **data
        Precomputed data passed on to the figure function (e.g. ``fronts=`` for ``service_pareto``).

    Returns
    -------
    (name, seconds) : tuple
        The wall time [s] it took.
    """
    _agg()
    import matplotlib.pyplot as plt

    from . import figures
    t0 = time.perf_counter()
    fig, _ = getattr(figures, name)(**data)
    fig.savefig(Path(out) / f"{name}.png", dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return name, time.perf_counter() - t0


@single_threaded
def summary_task(out, with_figures=True):
    """The summary dict, then ``SUMMARY_FIGURES`` drawn from the caches it filled.

    Returns
    -------
    (summary, [(name, seconds), ...], seconds) : tuple
    """
    from . import report
    return _compute_then_draw(lambda: report.summary(stability=False), SUMMARY_FIGURES, out, with_figures)


@single_threaded
def stability_task(out, with_figures=True):
    """The summary's stability entries (:func:`rotorlib.paper.report.stability_part`), then
    ``STABILITY_FIGURES`` drawn from the stability maps it cached.

    Returns
    -------
    (part, [(name, seconds), ...], seconds) : tuple
    """
    from . import report
    return _compute_then_draw(report.stability_part, STABILITY_FIGURES, out, with_figures)


def _compute_then_draw(compute, names, out, with_figures):
    """compute(), then the figures ``names`` drawn from the caches it filled: (result, [(name, seconds)], seconds)."""
    t0 = time.perf_counter()
    result = compute()
    seconds = time.perf_counter() - t0
    return result, [draw(n, out) for n in names] if with_figures else [], seconds


@single_threaded
def figures_task(out, names):
    """Draw ``names`` in order (one process, shared caches). Returns [(name, seconds), ...]."""
    return [draw(n, out) for n in names]


@single_threaded
def front_task(case, area):
    """One Pareto front of ``service_pareto`` (:func:`rotorlib.paper.design.front`).

    Returns
    -------
    ((case, area), ParetoFront, seconds) : tuple
    """
    from . import design
    t0 = time.perf_counter()
    return (case, area), design.front(case, None, area), time.perf_counter() - t0


def other_figures():
    """The figures of no named group (drawn together by one ``figures`` task), in order.

    Examples
    --------
    >>> rest = other_figures()
    >>> "fig07_dof_vs_gep" in rest, "fig05a_campbell" in rest, "service_pareto" in rest
    (True, False, False)
    """
    named = set(SUMMARY_FIGURES) | set(STABILITY_FIGURES) | set(CAMPBELL_FIGURES) | {"service_pareto"}
    return [n for n in all_figures() if n not in named]


FIGURE_CHUNKS = 2  #: tasks the other figures are split into (workers that finish early draw a share)


def figure_chunks(n=FIGURE_CHUNKS):
    """:func:`other_figures` in ``n`` consecutive chunks of about equal length, the panels of one
    figure (e.g. ``fig12a_*``, ``fig12b_*``, which share the commercial responses) kept in one chunk.

    Examples
    --------
    >>> chunks = figure_chunks(2)
    >>> sum(chunks, []) == other_figures(), len(chunks)
    (True, 2)
    """
    names = other_figures()
    n = max(1, min(int(n), len(names)))
    groups = []
    for name in names:                                   # one group per figure number: 'fig12a_x' -> 'fig12'
        key = name.split("_")[0].rstrip("abcdefgh")
        if groups and groups[-1][0] == key:
            groups[-1][1].append(name)
        else:
            groups.append((key, [name]))
    chunks, size = [[] for _ in range(n)], len(names) / n
    k = 0
    for _, members in groups:
        if len(chunks[k]) >= size and k < n - 1:
            k += 1
        chunks[k].extend(members)
    return [c for c in chunks if c]


@single_threaded
def timings_task():
    """The timing rows of claims.md (:func:`rotorlib.paper.report.timings`).

    Returns
    -------
    (timings, seconds) : tuple
    """
    from . import report
    t0 = time.perf_counter()
    return report.timings(), time.perf_counter() - t0


@single_threaded
def figures_task_with(out, name, **data):
    """Draw one figure from precomputed ``data`` (``service_pareto`` from the fronts). Returns [(name, seconds)]."""
    return [draw(name, out, **data)]
