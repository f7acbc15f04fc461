"""Arrays compared bit for bit: the keys of the library's caches of results that depend on their inputs only.

A cache may hand back a result only for the same numbers bit for bit (the same LAPACK calls on the same
numbers give the same numbers, so no answer changes): :func:`key` makes a hashable key of arrays (dtype,
shape and every byte; -0.0 differs from 0.0), :func:`same` compares two arrays without copying their bytes.
Used by ``stability._factor_cache``, ``modal._dense_kept``, ``response._primary_solve`` and
``supports.viscoelastic._sheet_modulus``.
"""
from __future__ import annotations

from typing import Any

import numpy as np


def key(*arrays: Any) -> tuple:
    """A hashable key of ``arrays`` (array-likes): equal keys mean the same dtype, shape and bytes.

    Examples
    --------
    >>> key(np.zeros(2)) == key(np.zeros(2)), key(np.zeros(2)) == key(-np.zeros(2))
    (True, False)
    """
    return tuple((a.dtype.str, a.shape, a.tobytes()) for a in map(np.asarray, arrays))


def same(a: np.ndarray, b: np.ndarray) -> bool:
    """a and b hold the same numbers bit for bit (shape, dtype and every byte; -0.0 differs from 0.0), compared as
    8-byte words where they fit.

    Examples
    --------
    >>> same(np.ones(3), np.ones(3)), same(np.zeros(1), -np.zeros(1)), same(np.ones(2), np.ones(3))
    (True, False, False)
    """
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    a, b = np.ascontiguousarray(a).reshape(-1), np.ascontiguousarray(b).reshape(-1)
    word = np.uint64 if a.nbytes % 8 == 0 else np.uint8
    return bool(np.array_equal(a.view(word), b.view(word)))
