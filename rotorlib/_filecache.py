"""Parsed data files, kept while their bytes are unchanged.

A data table or the results store is read again by every call that needs it (``load_table4`` 488 times and
``rotorlib.paper.stored.get`` ~145 times in one fast-tier run, 3 ms and 6 ms a parse). :func:`parsed` reads the
file's bytes on every call -- cheap for these small files -- and parses them only when they differ from the bytes
it parsed last for that path, so an edited file is always read anew (no modification-time guess: a rewrite within
one clock tick is still seen). Parse failures are not kept: the next call parses, and raises, again. What it keeps
is shared: callers must not mutate it (give out copies or immutable values).
"""
from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

_KEPT: dict[tuple[str, str], tuple[bytes, Any]] = {}   #: (path, kind) -> (the bytes parsed, what parse returned)


def parsed(path: str | os.PathLike, parse: Callable[[bytes], Any], kind: str = "") -> Any:
    """``parse(data)`` of the bytes of ``path``, from the last call with the same bytes if there was one.

    Parameters
    ----------
    path : str or path-like
        The file (read whole on every call; an error reading it propagates).
    parse : callable
        Turns the file's bytes into the value; the same ``kind`` must always mean the same parse.
    kind : str
        Tells apart two parses of one file.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "x.txt"
    >>> _ = p.write_text("1 2")
    >>> calls = []
    >>> def parse(b):
    ...     calls.append(b)
    ...     return tuple(int(x) for x in b.split())
    >>> parsed(p, parse), parsed(p, parse), len(calls)
    ((1, 2), (1, 2), 1)
    >>> _ = p.write_text("3 4")                      # new bytes: parsed again
    >>> parsed(p, parse), len(calls)
    ((3, 4), 2)
    """
    key = (os.path.realpath(path), kind)
    data = Path(key[0]).read_bytes()
    kept = _KEPT.get(key)
    if kept is not None and kept[0] == data:
        return kept[1]
    value = parse(data)
    _KEPT[key] = (data, value)
    return value
