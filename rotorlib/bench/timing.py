"""The bench's one timer and one time formatter: every timing in rotorlib goes through here.

* :func:`timed` -- call a function ``runs`` times, wall time of each call (:func:`time.perf_counter`);
* :func:`stats` -- median, min, max of those times as a JSON-ready dict;
* :func:`median_time` -- the median of :func:`timed` and every time;
* :func:`format_seconds` -- a time as text in s, ms or µs.

Used by ``python -m rotorlib.bench`` (:mod:`rotorlib.bench`), the run times of ``python -m rotorlib.paper``
(:mod:`rotorlib.paper.report`) and the notebooks that time a route.

Notebook: 07_gep_response.ipynb
"""
import time
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import numpy as np

from .. import checks

T = TypeVar("T")


def timed(fun: Callable[[], T], runs: int) -> tuple[list[float], T]:
    """Call ``fun()`` ``runs`` times in this process; return (wall time of each call [s], last result).

    Parameters
    ----------
    fun : callable
        Called without arguments.
    runs : int
        Number of calls [-], >= 1.

    Returns
    -------
    times : list of float
        Wall time [s] of each call, :func:`time.perf_counter`.
    result
        What the last call returned.

    Examples
    --------
    >>> times, out = timed(lambda: sum(range(100)), 3)
    >>> len(times), out, all(t >= 0 for t in times)
    (3, 4950, True)

    Notebook: 07_gep_response.ipynb
    """
    runs = checks.integer("runs", runs, low=1)
    times: list[float] = []
    out: Any = None
    for _ in range(runs):
        t0 = time.perf_counter()
        out = fun()
        times.append(time.perf_counter() - t0)
    return times, out


def stats(times: Sequence[float]) -> dict[str, Any]:
    """Median, min and max of wall times [s], as a JSON-ready dict.

    Parameters
    ----------
    times : sequence of float
        Wall times [s], at least one, each finite and >= 0.

    Returns
    -------
    dict
        ``times_s`` (the list), ``median_s``, ``min_s``, ``max_s`` [s] and ``runs`` [-].

    Examples
    --------
    >>> stats([0.3, 0.1, 0.2])["median_s"], stats([0.3, 0.1, 0.2])["runs"]
    (0.2, 3)

    Notebook: 07_gep_response.ipynb
    """
    t = checks.nonnegative("times", np.asarray(times, dtype=float), "s", bounds=None)
    if np.ndim(t) != 1:
        checks.fail("times", "s", "be a non-empty 1-D sequence of times", checks.describe(times))
    return {"times_s": t.tolist(), "median_s": float(np.median(t)), "min_s": float(t.min()),
            "max_s": float(t.max()), "runs": int(len(t))}


def median_time(fun: Callable[[], T], runs: int) -> tuple[float, list[float], T]:
    """Median wall time [s] of ``runs`` calls of ``fun()``, every time [s] and the last result.

    Parameters
    ----------
    fun : callable
        Called without arguments.
    runs : int
        Number of calls [-], >= 1.

    Examples
    --------
    >>> med, times, out = median_time(lambda: 2 + 2, 5)
    >>> out, len(times), min(times) <= med <= max(times)
    (4, 5, True)

    Notebook: 07_gep_response.ipynb
    """
    times, out = timed(fun, runs)
    return float(np.median(times)), times, out


def format_seconds(t: float, digits: int = 3) -> str:
    """A time as text: seconds from 1 s, milliseconds from 1 ms, microseconds below.

    Parameters
    ----------
    t : float
        Time [s], finite and >= 0.
    digits : int
        Significant digits [-], >= 1.

    Examples
    --------
    >>> format_seconds(2.5), format_seconds(0.0123), format_seconds(4.2e-6)
    ('2.5 s', '12.3 ms', '4.2 µs')

    Notebook: 07_gep_response.ipynb
    """
    t = checks.nonnegative_scalar("t", t, "s", bounds=None)
    digits = checks.integer("digits", digits, low=1, high=17)
    if t >= 1.0:
        return f"{t:.{digits}g} s"
    if t >= 1e-3:
        return f"{t * 1e3:.{digits}g} ms"
    return f"{t * 1e6:.{digits}g} µs"
