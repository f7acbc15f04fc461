"""Progress bars for long runs (tqdm when it is installed, a plain stderr counter otherwise).

Notebook: 05_campbell.ipynb
"""
import sys
import time

__all__ = ["progress_bar"]


def progress_bar(iterable, show=False, what="", total=None, stream=None, every=0.5):
    """Iterate over ``iterable``, showing a progress bar on stderr when ``show`` is True.

    Parameters
    ----------
    iterable : iterable
        The work items.
    show : bool
        False (default): the items pass through untouched, at no cost.
    what : str
        Label of the bar.
    total : int, optional
        Number of items [-] (default ``len(iterable)`` when it has one).
    stream : file-like, optional
        Where the plain counter writes (default sys.stderr); tqdm writes to stderr.
    every : float
        Seconds [s] between two updates of the plain counter.

    Yields
    ------
    The items of ``iterable``.

    Examples
    --------
    >>> import io
    >>> buf = io.StringIO()
    >>> sum(progress_bar(range(4), show=True, what="demo", stream=buf, every=0.0))
    6
    >>> buf.getvalue().strip().splitlines()[-1]
    'demo: 4/4'

    Notebook: 05_campbell.ipynb
    """
    if not show:
        yield from iterable
        return
    if total is None and hasattr(iterable, "__len__"):
        total = len(iterable)
    if stream is None:
        try:
            from tqdm.auto import tqdm
        except ImportError:
            pass
        else:
            yield from tqdm(iterable, total=total, desc=what)
            return
    stream = sys.stderr if stream is None else stream
    t_last = -float("inf")
    n = 0
    of = f"/{total}" if total is not None else ""
    for n, item in enumerate(iterable, 1):
        yield item
        now = time.monotonic()
        if now - t_last >= every or n == total:
            stream.write(f"\r{what}: {n}{of}")
            stream.flush()
            t_last = now
    stream.write("\n")
    stream.flush()
