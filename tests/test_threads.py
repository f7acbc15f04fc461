"""BLAS threads: the library's hot paths run single-threaded and give the caller's setting back.

Each hot public entry point is called with the BLAS libraries set to 2 threads by the
"user" (threadpoolctl); a kernel deep inside it is patched to record the thread counts that
threadpoolctl reports (read from the BLAS libraries themselves, not from rotorlib's own
bookkeeping) at the moment it runs. The limit must be 1 there, and 2 again afterwards --
also when the call fails. Controls: with the limit switched off the kernel sees 2, so the
check can fail.

Notebook: 00_index.ipynb
"""
import threading

import numpy as np
import pytest

threadpoolctl = pytest.importorskip("threadpoolctl")

import rotorlib.modal as modal  # noqa: E402
import rotorlib.optimize as optimize  # noqa: E402
import rotorlib.paper as paper  # noqa: E402
import rotorlib.response as response  # noqa: E402
import rotorlib.stability as stability  # noqa: E402
from rotorlib import threads  # noqa: E402
from rotorlib.rotor import Rotor, ShaftSection  # noqa: E402
from rotorlib.supports import LinearBearing  # noqa: E402
from rotorlib.system import RotorSystem, Unbalance  # noqa: E402

USER_THREADS = 2


def blas_counts():
    """Thread count of every loaded BLAS library, as threadpoolctl reads it."""
    return [d["num_threads"] for d in threadpoolctl.threadpool_info() if d["user_api"] == "blas"]


@pytest.fixture
def user_threads():
    """The user's own setting: every BLAS at USER_THREADS threads for the test's duration."""
    with threadpoolctl.threadpool_limits(USER_THREADS, user_api="blas"):
        assert set(blas_counts()) == {USER_THREADS}
        yield


def patch(monkeypatch, owner, name):
    """Replace owner.name (a function, method or bound method) by a wrapper that records the BLAS
    thread counts each time it runs; returns the wrapper (its .seen lists them)."""
    fn = getattr(owner, name)

    def recorder(*args, **kwargs):
        recorder.seen.append(blas_counts())
        return fn(*args, **kwargs)

    recorder.seen = []
    monkeypatch.setattr(owner, name, recorder)
    return recorder


@pytest.fixture(scope="module")
def big_system():
    """A rotor large enough for the shift-invert path of modal_analysis (2 N > 200)."""
    r = Rotor([ShaftSection(1.0, 0.05)], n_elements=20, nodes_at=[0.1, 0.9])
    return RotorSystem(r, [(0.1, LinearBearing(2e7, cxx=300.0)), (0.9, LinearBearing(3e7, cxx=300.0))],
                       [Unbalance(0.5, 1e-4)])


@pytest.fixture(scope="module")
def didactic():
    return paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0))


def _entry_points(big_system, didactic):
    """(label, call, (owner, kernel name)) for every hot public entry point of the core."""
    w = np.linspace(50.0, 1500.0, 20)
    return [
        ("modal_analysis dense", lambda: modal.modal_analysis(didactic, 300.0, trial_omega=500.0, n_modes=4),
         (modal, "_modes_dense")),
        ("modal_analysis shift-invert", lambda: modal.modal_analysis(big_system, 300.0, n_modes=4),
         (modal._ShiftInvert, "apply")),
        ("campbell", lambda: modal.campbell(big_system, [0.0, 200.0], n_modes=3), (modal._ShiftInvert, "apply")),
        ("auxiliary_campbell", lambda: modal.auxiliary_campbell(didactic, 300.0, [200.0, 600.0], n_modes=3),
         (modal, "_modes_dense")),
        ("response_direct", lambda: response.response_direct(didactic, w, probe=0.4), (response, "_solve_band")),
        ("response_direct dense", lambda: response.response_direct(didactic, w, probe=0.4, method="dense"),
         (response, "_dynamic_matrix")),
        ("response_modal_dof", lambda: response.response_modal_dof(didactic, w[:3], probe=0.4),
         (didactic, "composed_matrices")),
        ("response_gep_modal", lambda: response.response_gep_modal(didactic, w, probe=0.4),
         (response, "_normalised_modes")),
        ("LowRankGEP", lambda: (response._SOLVES.clear(),                # its primary solve, not a kept one
                                response.LowRankGEP(didactic, w, probe=0.4).response()),
         (response.PrimarySystem, "solve")),
        ("complex_modes", lambda: stability.complex_modes(didactic, 300.0, f_max_hz=150.0),
         (stability._Reduced, "evaluate")),
    ]


def test_hot_paths_run_single_threaded(monkeypatch, user_threads, big_system, didactic):
    for label, call, (owner, name) in _entry_points(big_system, didactic):
        with monkeypatch.context() as mp:
            rec = patch(mp, owner, name)
            call()
        assert rec.seen, f"{label}: the patched kernel {name} never ran"
        assert all(set(c) == {1} for c in rec.seen), f"{label}: BLAS threads inside {rec.seen[:3]}"
        assert set(blas_counts()) == {USER_THREADS}, f"{label}: the user's setting was not restored"


def test_hybrid_minimize_runs_the_objective_single_threaded(user_threads):
    seen = []

    def fun(x):
        seen.append(blas_counts())
        return float(np.sum((x - 0.3) ** 2))

    optimize.hybrid_minimize(fun, [(0.0, 1.0), (0.0, 1.0)], popsize=4, maxiter=3, local_maxfev=10)
    assert seen and all(set(c) == {1} for c in seen)
    assert set(blas_counts()) == {USER_THREADS}


def test_setting_restored_after_an_error(monkeypatch, user_threads, didactic):
    """A failure inside the limited region (here: an injected error in the kernel) restores the
    user's threads."""
    def boom(*args, **kwargs):
        assert set(blas_counts()) == {1}
        raise RuntimeError("injected")

    monkeypatch.setattr(response, "_solve_band", boom)
    with pytest.raises(RuntimeError, match="injected"):
        response.response_direct(didactic, [100.0, 200.0], probe=0.4)
    assert set(blas_counts()) == {USER_THREADS}


def test_disabled_limit_leaves_the_blas_alone(monkeypatch, user_threads, didactic):
    """Control: with the limit switched off, the kernel sees the user's 2 threads."""
    rec = patch(monkeypatch, response, "_solve_band")
    old = threads.set_limit(None)
    try:
        response.response_direct(didactic, [100.0, 200.0], probe=0.4)
    finally:
        threads.set_limit(old)
    assert rec.seen and all(set(c) == {USER_THREADS} for c in rec.seen)


def test_nesting_and_context_manager(user_threads):
    """Nested limited calls keep the limit until the outermost one leaves."""
    inner_seen = []

    @threads.single_threaded
    def inner():
        inner_seen.append(blas_counts())

    @threads.single_threaded()
    def outer():
        inner()
        inner_seen.append(blas_counts())      # still limited after the inner call returned

    outer()
    with threads.single_threaded():
        inner()
        assert set(blas_counts()) == {1}
    assert all(set(c) == {1} for c in inner_seen) and len(inner_seen) == 3
    assert set(blas_counts()) == {USER_THREADS}


def test_concurrent_python_threads_restore_the_setting(user_threads):
    """Two Python threads overlapping in limited regions: the last one out restores 2 threads."""
    gate = threading.Barrier(2)
    seen = []

    @threads.single_threaded
    def work():
        gate.wait(timeout=10)
        seen.append(blas_counts())
        gate.wait(timeout=10)

    ts = [threading.Thread(target=work) for _ in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(timeout=20)
    assert len(seen) == 2 and all(set(c) == {1} for c in seen)
    assert set(blas_counts()) == {USER_THREADS}


def test_set_limit_checks_its_input():
    with pytest.raises(ValueError, match=r"n \[-\] must be an integer >= 1"):
        threads.set_limit(0)
    with pytest.raises(TypeError, match="function"):
        threads.single_threaded(3)
    assert threads.get_limit() == 1
