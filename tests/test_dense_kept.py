"""natural_frequencies_fd and crossings solve the dense eig of the same matrices once (rotorlib/modal.py
``_keep_dense``): the same answers bit for bit as with every eig computed anew, with fewer eigs.

Notebooks: 05_campbell.ipynb, 11_stability.ipynb
"""
import contextlib
import importlib

import numpy as np

from rotorlib.paper import cases
from rotorlib.units import hz_to_rad_s

modal = importlib.import_module("rotorlib.modal")


def _counted(monkeypatch):
    calls = [0]
    dense = modal._modes_dense

    def counting(*a):
        calls[0] += 1
        return dense(*a)
    monkeypatch.setattr(modal, "_modes_dense", counting)
    return calls


def test_natural_frequencies_fd_same_bits_fewer_eigs(monkeypatch):
    s = cases.system("didactic", "ve", design=(0.01, 0.012, 8.0))
    calls = _counted(monkeypatch)
    kept = modal.natural_frequencies_fd(s, 300.0, max_frequency=hz_to_rad_s(40.0), n_modes=2, n_trial=5)
    n_kept = calls[0]
    calls[0] = 0
    with monkeypatch.context() as mp:
        mp.setattr(modal, "_keep_dense", contextlib.nullcontext)        # every eig anew
        anew = modal.natural_frequencies_fd(s, 300.0, max_frequency=hz_to_rad_s(40.0), n_modes=2, n_trial=5)
    assert kept.tobytes() == anew.tobytes() and len(kept) >= 2
    assert n_kept < calls[0]                      # Brent's first two evaluations are scan points
    assert modal._DENSE_KEPT.get() is None        # nothing kept after the call


def test_crossings_with_an_outside_aux_same_bits(monkeypatch):
    s = cases.system("didactic", "roller")
    trial = np.linspace(100.0, 1000.0, 4)
    aux = modal.auxiliary_campbell(s, 200.0, trial, n_modes=2)
    kept = modal.crossings(trial, aux, s, 200.0)
    with monkeypatch.context() as mp:
        mp.setattr(modal, "_keep_dense", contextlib.nullcontext)
        anew = modal.crossings(trial, aux, s, 200.0)
    assert np.array(kept).tobytes() == np.array(anew).tobytes() and len(kept) >= 2
