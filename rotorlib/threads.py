"""BLAS thread limit for the library's small dense kernels.

rotorlib's matrices are small (a few hundred DOFs): a multi-threaded BLAS gains nothing on
them and, on a busy machine, loses a lot -- OpenBLAS's worker threads wait for cores that
other processes hold (measured: ``python -m rotorlib.paper`` 20x slower with the default
threads on a loaded 2-core machine). The hot public entry points therefore run their
numerics with the BLAS libraries limited to :func:`get_limit` threads (default 1), through
:func:`single_threaded`, and restore the caller's own setting on the way out.

* ``@single_threaded`` decorates a function (or ``with single_threaded():`` wraps a block).
  Only the outermost entry touches the BLAS libraries (threadpoolctl); nested entries --
  an objective called by :func:`rotorlib.optimize.hybrid_minimize`, a modal analysis
  called by :func:`rotorlib.modal.campbell` -- cost a counter increment (~0.3 us). The
  outermost entry costs ~2 us when the BLAS already runs at the limit, ~7 us when it
  must be lowered and restored.
* :func:`set_limit` changes the limit (``None`` switches the mechanism off, leaving the
  BLAS as the user set it); :func:`get_limit` reads it. ``ROTORLIB_BLAS_THREADS`` in the
  environment sets the initial limit (an integer >= 1, or ``none``).

The thread count is process-wide (OpenBLAS's pthreads pool), so the nesting counter is
process-wide too: the first thread to enter lowers the limit, the last one to leave
restores it.

Notebook: 00_index.ipynb
"""
import functools
import os
import threading

from . import checks

__all__ = ["single_threaded", "set_limit", "get_limit", "blas_threads"]

_lock = threading.Lock()
_state = {"depth": 0, "saved": None, "controller": None}


def _initial_limit():
    raw = os.environ.get("ROTORLIB_BLAS_THREADS")
    if raw is None or raw.strip() == "":
        return 1
    if raw.strip().lower() == "none":
        return None
    try:
        value = int(raw)
    except (TypeError, ValueError):
        value = 0
    if value < 1:
        checks.fail("ROTORLIB_BLAS_THREADS", "-", "be an integer >= 1 or 'none'", repr(raw))
    return checks.integer("ROTORLIB_BLAS_THREADS", value, low=1)


_limit = [_initial_limit()]


def set_limit(n):
    """Set the number of BLAS threads the library's hot paths run with.

    Parameters
    ----------
    n : int or None
        Threads [-], >= 1 (default of the library: 1); ``None`` disables the limit (the BLAS
        keeps whatever the user or the environment set).

    Returns
    -------
    int or None
        The previous limit.

    Notebook: 00_index.ipynb
    """
    if n is not None:
        n = checks.integer("n", n, low=1)
    with _lock:
        if _state["depth"]:
            raise RuntimeError("set_limit cannot be called while a rotorlib computation is running")
        old, _limit[0] = _limit[0], n
    return old


def get_limit():
    """The current BLAS thread limit of the hot paths (int >= 1, or None when disabled).

    Notebook: 00_index.ipynb
    """
    return _limit[0]


def _blas_controllers():
    """threadpoolctl controllers of the loaded BLAS libraries (scanned once, then cached)."""
    libs = _state["controller"]
    if libs is None:
        try:
            from threadpoolctl import ThreadpoolController
        except ImportError:  # pragma: no cover - threadpoolctl is a dependency
            libs = []
        else:
            import numpy  # noqa: F401  -- make sure both BLAS copies (NumPy's, SciPy's) are loaded
            import scipy.linalg  # noqa: F401
            libs = [lc for lc in ThreadpoolController().lib_controllers if lc.user_api == "blas"]
        _state["controller"] = libs
    return libs


def blas_threads():
    """Current thread count of each loaded BLAS library, as a list of (file name, threads).

    Notebook: 00_index.ipynb
    """
    return [(os.path.basename(lc.filepath), lc.get_num_threads()) for lc in _blas_controllers()]


def _release(libs):
    """Let this thread set OpenBLAS's process-wide limit (threadpoolctl lets only one thread
    control it; the thread that lowered the limit may not be the one that restores it)."""
    for cls in {type(lc) for lc in libs}:
        clear = getattr(cls, "clear_controlling_thread", None)
        if clear is not None:
            clear(force=True)


def _enter():
    with _lock:
        _state["depth"] += 1
        if _state["depth"] > 1:
            return
        limit = _limit[0]
        if limit is None:
            _state["saved"] = None
            return
        saved = []
        libs = _blas_controllers()
        _release(libs)
        for lc in libs:
            n = lc.get_num_threads()
            if n is not None and n > limit:
                lc.set_num_threads(limit)
                saved.append((lc, n))
        _state["saved"] = saved


def _exit():
    with _lock:
        _state["depth"] -= 1
        if _state["depth"] > 0:
            return
        saved, _state["saved"] = _state["saved"], None
        if saved:
            _release([lc for lc, _ in saved])
            for lc, n in saved:
                lc.set_num_threads(n)
            _release([lc for lc, _ in saved])


class _SingleThreaded:
    """Context manager and decorator behind :func:`single_threaded`."""

    def __enter__(self):
        _enter()
        return self

    def __exit__(self, *exc):
        _exit()
        return False

    def __call__(self, fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            _enter()
            try:
                return fn(*args, **kwargs)
            finally:
                _exit()
        wrapper.__wrapped_single_threaded__ = True
        return wrapper


def single_threaded(fn=None):
    """Run a function (decorator) or a block (context manager) with the BLAS thread limit.

    ``@single_threaded`` or ``@single_threaded()`` on a function; ``with single_threaded():``
    around a block. The limit (:func:`get_limit`, default 1 thread) is applied by the
    outermost entry only and the caller's own BLAS setting is restored when it leaves,
    also on an exception.

    Parameters
    ----------
    fn : callable, optional
        The function to wrap (decorator use without parentheses).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib.threads import single_threaded, blas_threads
    >>> @single_threaded
    ... def gram(a):
    ...     return a.T @ a
    >>> gram(np.eye(3)).shape
    (3, 3)
    >>> with single_threaded():
    ...     all(n == 1 for _, n in blas_threads())
    True

    Notebook: 00_index.ipynb
    """
    if fn is None:
        return _SingleThreaded()
    if not callable(fn):
        raise TypeError(f"single_threaded expects a function to wrap; got {type(fn).__name__}")
    return _SingleThreaded()(fn)
