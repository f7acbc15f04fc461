"""results.case_response keeps its last few results: the cache must give what a fresh solve gives,
and must not confuse inputs (a design one ulp apart, a kind registered anew under the same key).

Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
import numpy as np
import pytest

from rotorlib import LinearBearing
from rotorlib.paper import cases, results
from rotorlib.paper.kinds import register_kind, unregister_kind

DESIGN = (0.01, 0.012, 8.0)   # m, m, kg: inside the didactic bounds


def _fresh(case, kind, design=None):
    """The same solve without the cache (the system built anew, the solver's general path)."""
    s = cases.system(case, kind, design=design)
    return results._solver(case).response(s)


def test_cached_response_is_the_fresh_solve_and_read_only():
    s1, r1 = results.case_response("didactic", "ve", DESIGN)
    s2, r2 = results.case_response("didactic", "ve", tuple(np.array(DESIGN)))   # numpy floats: same key
    assert s2 is s1 and r2 is r1
    assert np.array_equal(r1.q, _fresh("didactic", "ve", DESIGN).q)
    with pytest.raises(ValueError):
        r1.q[0, 0] = 0.0
    # what the callers derive from it is theirs to change
    p = results.probe_response("didactic", "ve", DESIGN)
    p.q[0, 0] = 0.0
    assert np.array_equal(r1.q, _fresh("didactic", "ve", DESIGN).q)


def test_a_design_one_ulp_apart_is_solved_again():
    _, r1 = results.case_response("didactic", "ve", DESIGN)
    other = (DESIGN[0], DESIGN[1], float(np.nextafter(DESIGN[2], 10.0)))
    _, r2 = results.case_response("didactic", "ve", other)
    assert r2 is not r1
    assert np.array_equal(r2.q, _fresh("didactic", "ve", other).q)


def test_bad_input_still_raises_every_time():
    for _ in range(2):
        with pytest.raises(ValueError, match="design"):
            results.case_response("didactic", "ve", (0.01, -0.01, 8.0))
        with pytest.raises(ValueError, match="design"):
            results.case_response("didactic", "roller", DESIGN)


def test_a_kind_registered_anew_is_not_confused():
    def build(stiffness):
        def _b(case, design, temperature_K, material):
            return LinearBearing(stiffness, cxx=1e3, name="toy bearing")
        return _b
    register_kind("cache_toy", label="Toy", color="tab:gray")(build(1e8))
    try:
        _, soft = results.case_response("didactic", "cache_toy")
    finally:
        unregister_kind("cache_toy")
    register_kind("cache_toy", label="Toy", color="tab:gray")(build(1e9))
    try:
        _, stiff = results.case_response("didactic", "cache_toy")
        assert np.array_equal(stiff.q, _fresh("didactic", "cache_toy").q)
        assert not np.array_equal(stiff.q, soft.q)
    finally:
        unregister_kind("cache_toy")
