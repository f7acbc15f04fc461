"""ShearSheet.laplace reuses the last G(s, T) only for the same material, temperature and points bit for bit
(rotorlib/supports/viscoelastic.py ``_sheet_modulus``).

Notebook: 11_stability.ipynb
"""
import importlib

import numpy as np

from rotorlib import load_table4
from rotorlib.viscoelastic import FractionalMaterial

sv = importlib.import_module("rotorlib.supports.viscoelastic")


def test_kept_modulus_only_for_the_same_inputs(monkeypatch):
    mats = load_table4()
    but, neo = mats["Butylic"], mats["Neoprene"]
    fresh = FractionalMaterial.shear_modulus_laplace
    calls = [0]

    def counting(self, s, T):
        calls[0] += 1
        return fresh(self, s, T)
    monkeypatch.setattr(FractionalMaterial, "shear_modulus_laplace", counting)
    sv._LAST_MODULUS[0] = None
    s = np.array([-3.0 + 200.0j, -1.0 + 900.0j])
    for h in (0.01, 0.02):                                  # a support's two sheets: one continuation
        got = sv.ShearSheet(but, 1e-3, h).laplace(s)[..., 0, 0]
        assert np.array_equal(got, np.asarray(fresh(but, s, 298.15)) * (1e-3 / h))
    assert calls[0] == 1
    others = ((neo, 298.15, s), (but, 310.0, s), (but, 298.15, s.copy()), (but, 298.15, s + 1e-12j))
    for k, (mat, T, pts) in enumerate(others):
        got = sv.ShearSheet(mat, 1e-3, 0.01, T).laplace(pts)[..., 0, 0]
        assert np.array_equal(got, np.asarray(fresh(mat, pts, T)) * (1e-3 / 0.01))
    assert calls[0] == 1 + 4                              # only the last inputs are kept: each of these is new
    again = sv.ShearSheet(but, 1e-3, 0.03).laplace((s + 1e-12j).copy())[..., 0, 0]   # the same bits again: kept
    assert calls[0] == 5 and np.array_equal(again, np.asarray(fresh(but, s + 1e-12j, 298.15)) * (1e-3 / 0.03))
