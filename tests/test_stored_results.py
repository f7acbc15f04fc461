"""The stored heavy results (data/stored_results.json, read by notebooks 11 and 14) equal the model's.

Every entry of :mod:`rotorlib.paper.stored` is recomputed here and compared with the file: the same
numbers to 1e-6 relative (1e-3 for optimum locations, which a flat optimum may move with rounding), the
same labels and counts. A stale or hand-edited file fails.
"""
import numpy as np
import pytest

from rotorlib.paper import stored


def _same(a, b, path="value", rtol=1e-6):
    if isinstance(a, dict):
        assert isinstance(b, dict) and sorted(a) == sorted(b), path
        for k in a:
            tol = 1e-3 if k in ("x", "x_new", "x_global", "design") else rtol
            _same(a[k], b[k], f"{path}.{k}", tol)
    elif hasattr(a, "__dataclass_fields__"):
        assert type(a) is type(b), path
        for k in a.__dataclass_fields__:
            if k in ("time_s", "n_evaluations", "nfev_global", "nfev_local"):
                continue          # wall time, and evaluation counts of a re-run that may stop one step apart
            tol = 1e-3 if k in ("x", "x_global", "design") else rtol
            _same(getattr(a, k), getattr(b, k), f"{path}.{k}", tol)
    elif isinstance(a, (list, tuple)) and not (len(a) and isinstance(a[0], (int, float, np.floating))):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{path}[{i}]", rtol)
    elif isinstance(a, np.ndarray) and a.dtype.kind in "OUS":
        assert a.shape == np.shape(b) and (a == np.asarray(b)).all(), path
    elif a is None or isinstance(a, (str, bool, np.bool_)):
        assert a == b, (path, a, b)
    else:
        x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        assert x.shape == y.shape, path
        np.testing.assert_allclose(x, y, rtol=rtol, atol=0, equal_nan=True, err_msg=path)


def test_every_entry_is_stored_with_the_current_fingerprint():
    data = stored._read()
    for name in stored.names():
        assert name in data, f"{name} missing: run python -m rotorlib.paper.stored"
        assert data[name]["fingerprint"] == stored.fingerprint(name), f"{name} is stale: run python -m rotorlib.paper.stored"


@pytest.mark.parametrize("name", stored.names())
def test_stored_entry_equals_the_model(name):
    data = stored._read()
    assert name in data
    _same(stored.compute(name), stored._decode(data[name]["value"]))


def test_a_changed_input_is_recomputed(monkeypatch):
    """A fingerprint that does not match (an edited data table) makes get() compute instead of reading."""
    calls = []
    monkeypatch.setattr(stored, "fingerprint", lambda name: "changed")
    monkeypatch.setattr(stored, "compute", lambda name: calls.append(name) or "computed")
    entries = stored._entries()
    monkeypatch.setattr(stored, "_entries", lambda: {k: ((lambda k=k: calls.append(k) or "computed"), v[1])
                                                     for k, v in entries.items()})
    assert stored.get("bounds_table.didactic") == "computed" and calls == ["bounds_table.didactic"]


def test_encoding_round_trip():
    from rotorlib.optimize import OptimizationResult
    r = OptimizationResult(x=np.array([1.0, 2.0]), fun=float("inf"), x_global=np.array([1.0, np.nan]), fun_global=1.0,
                           nfev_global=3, nfev_local=4, time_s=0.5)
    back = stored._decode(stored._encode({"r": r, "t": (1, "a"), "w": np.array(["forward", ""], dtype=object)}))
    assert back["t"] == (1, "a") and back["w"].tolist() == ["forward", ""]
    assert np.isinf(back["r"].fun) and np.isnan(back["r"].x_global[1]) and back["r"].nfev_local == 4
