"""stability._Banded shares its spin-free part between the spins of one RotorSystem: the bands it
assembles must be those of a fresh build, bit for bit, at every spin.

Notebook: 11_stability.ipynb
"""
import importlib

import numpy as np
import pytest

from rotorlib.paper import cases

stability = importlib.import_module("rotorlib.stability")


def _bands(system, spin, z):
    springs = stability._Springs(system, spin)
    bd = stability._Banded(system, spin, springs)
    B, kv = bd.T(z)
    return bd, B, bd.dT(z), bd.scale(z, kv)


def test_shared_part_gives_the_fresh_bands():
    s = cases.system("didactic", "ve", design=(0.01, 0.012, 8.0))
    z = np.array([-20.0 + 300.0j, -5.0 + 900.0j])
    stability._BANDED.pop(s, None)
    first = _bands(s, 100.0, z)
    shared = _bands(s, 700.0, z)                       # from the kept part
    stability._BANDED.pop(s, None)
    fresh = _bands(s, 700.0, z)
    for a, b in zip(shared[1:], fresh[1:]):
        assert a.tobytes() == b.tobytes()
    assert shared[0].norm_G == fresh[0].norm_G != first[0].norm_G
    assert shared[0].basis is first[0].basis          # shared, and read only
    with pytest.raises(ValueError):
        shared[0].basis[0, 0] = 1.0
