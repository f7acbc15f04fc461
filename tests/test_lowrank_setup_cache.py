"""LowRankGEP set-ups share their primary solve when its inputs are the same bit for bit
(rotorlib/response.py ``_primary_solve``): the shared result must be the fresh one, and inputs one
ulp apart must be solved again.

Notebook: 07_gep_response.ipynb
"""
import numpy as np

from rotorlib import response
from rotorlib.paper import cases
from rotorlib.response import LowRankGEP

W = cases.speed_grid("didactic", 40)
SYSTEM = cases.system("didactic", "ve", design=(0.01, 0.012, 8.0))


def _fresh(**kw):
    response._SOLVES.clear()
    return LowRankGEP(SYSTEM, W, **kw)


def test_probe_and_every_dof_solvers_share_the_solve_bit_for_bit():
    probe = cases.probe("didactic")
    alone_probe = _fresh(probe=probe)
    alone_all = _fresh(dofs=np.arange(SYSTEM.n))
    response._SOLVES.clear()
    a = LowRankGEP(SYSTEM, W, probe=probe)
    b = LowRankGEP(SYSTEM, W, dofs=np.arange(SYSTEM.n))        # the second: from the kept solve
    assert len(response._SOLVES) == 1
    for x, y in ((a, alone_probe), (b, alone_all)):
        for name in ("H_UU", "g", "H_OU", "h0"):
            assert getattr(x, name).tobytes() == getattr(y, name).tobytes(), name
    d = SYSTEM.probe_dofs(probe)
    assert np.array_equal(b.h0[:, d], a.h0)
    assert not response._SOLVES[0][-1].flags.writeable


def test_other_inputs_are_solved_again():
    response._SOLVES.clear()
    a = LowRankGEP(SYSTEM, W)
    w2 = W.copy()
    w2[-1] = np.nextafter(w2[-1], np.inf)
    b = LowRankGEP(SYSTEM, w2)
    c = LowRankGEP(SYSTEM, W, reference_stiffness=2e7 * (1 + 0.2j))
    assert len(response._SOLVES) == 2              # the last two kept
    assert not np.array_equal(b.h0[-1], a.h0[-1]) and np.array_equal(b.h0[:-1], a.h0[:-1])
    assert not np.array_equal(c.h0, a.h0)
    assert c.h0.tobytes() == _fresh(reference_stiffness=2e7 * (1 + 0.2j)).h0.tobytes()
