"""Shared fixtures of the rotorlib validation suite, and the test tiers.

Expensive objects -- the paper systems, the direct (DOF-addition) responses on the 1000-speed
grid and the didactic optimum -- are built once per session (per xdist worker) and shared by
test_response, test_optimize and test_paper_cases. So are the two computations of the workbook's
summary: ``report.summary()`` in this process (``model_summary_json``: test_readme's table,
test_reproducibility) and the main job run by an installed wheel in a fresh process from another folder
(``wheel``, ``installed_wheel``, ``wheel_main_job``: test_wheel, test_reproducibility); the tests that use them
share one xdist group, so one worker computes each once.

One hook, ``pytest_collection_modifyitems``, sorts the tests into tiers without editing the test
files: every test of ``tests/test_browser.py`` (already marked ``browser``) and every test listed
in ``SLOW_TESTS`` is also marked ``slow``; notebooks/conftest.py marks the notebooks. So
``pytest -m "not slow"`` runs the unit tests and docstring examples only (CONTRIBUTING.md, *Test
tiers*). The book's tests (marked ``book``: they build the whole book) are left out of every run whose
``-m`` does not name ``book`` -- ``pytest -m book`` runs them.
"""
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import venv
import warnings
from pathlib import Path
from types import SimpleNamespace
from unittest import mock

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # allow `pytest tests/` without PYTHONPATH or an install
    sys.path.insert(0, str(ROOT))

import rotorlib.paper as paper  # noqa: E402
import scipy.linalg  # noqa: E402,F401  -- load SciPy's own BLAS copy before limiting it
from threadpoolctl import threadpool_limits  # noqa: E402

# One BLAS thread per test process, for the whole session. `pytest` runs one xdist worker per core, so
# OpenBLAS's own worker threads (2 by default on 2 cores) only wait for the core the other worker holds:
# a dense eig of a 136 x 136 state matrix called by a test (not through rotorlib, which limits itself,
# rotorlib/threads.py) took 7x longer with 2 threads than with 1 on the loaded 2-core machine. Tests that
# are about thread counts (test_threads.py, test_degenerate.py) set their own inside a context.
_ONE_BLAS_THREAD = threadpool_limits(limits=1, user_api="blas")
from rotorlib.paper import results  # noqa: E402
import rotorlib.modal as modal  # noqa: E402
from rotorlib.response import response_direct  # noqa: E402


@pytest.fixture(scope="session")
def didactic_grid():
    """The didactic speed grid [rad/s] (1000 speeds, 15..15000 rpm)."""
    return paper.speed_grid("didactic")


@pytest.fixture(scope="session")
def didactic_optimum():
    """The paper-style (unconstrained) hybrid optimum of the didactic VE support."""
    return results.optimum("didactic")


@pytest.fixture(scope="session")
def didactic_systems(didactic_optimum):
    """The didactic RotorSystems: roller bearing, roller + VE sheet, optimised VE support,
    and a mid-bounds VE support (h1 = h2 = 5 mm, m = 5 kg)."""
    return {
        "roller": paper.system("didactic", "roller"),
        "roller_sheet": paper.system("didactic", "roller_sheet"),
        "ve_opt": paper.system("didactic", "ve", design=tuple(didactic_optimum.x)),
        "ve_mid": paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0)),
    }


class _DirectCache:
    """Direct DOF-addition responses at the probe on the full grid, computed on demand."""

    def __init__(self, systems, omega):
        self.systems, self.omega, self._done = systems, omega, {}

    def __getitem__(self, kind):
        if kind not in self._done:
            self._done[kind] = response_direct(self.systems[kind], self.omega, probe=paper.probe("didactic"))
        return self._done[kind]


@pytest.fixture(scope="session")
def didactic_direct(didactic_systems, didactic_grid):
    """``didactic_direct[kind]`` -> Response (nf, 2) at the 0.4 m probe, DOF addition solved directly."""
    return _DirectCache(didactic_systems, didactic_grid)


# ------------------------------------------------------------------ the summary, computed in two processes
@pytest.fixture(scope="session")
def _summary_in_process():
    """``report.summary()`` computed once in this test process, with the two parts it merged recorded on the way:
    ``json`` (the summary as the main job writes it, ``report.summary_json``), ``rest`` and ``part`` (JSON text of
    what ``_summary_without_stability()`` and ``stability_part()`` returned inside that call, before the merge)."""
    from rotorlib.paper import report
    seen = {}

    def recorded(name, real):
        def call():
            out = real()
            seen[name] = report.summary_json(out)     # a copy: summary() merges into the first part in place
            return out
        return call

    with mock.patch.object(report, "_summary_without_stability", recorded("rest", report._summary_without_stability)), \
            mock.patch.object(report, "stability_part", recorded("part", report.stability_part)):
        text = report.summary_json(report.summary())
    return SimpleNamespace(json=text, **seen)


@pytest.fixture(scope="session")
def model_summary_json(_summary_in_process):
    """``report.summary()`` computed in this test process, as the main job writes it (``report.summary_json``:
    sorted keys, floats to the last bit). JSON text, immutable: ``json.loads`` it for the values."""
    return _summary_in_process.json


@pytest.fixture(scope="session")
def summary_parts(_summary_in_process):
    """The two parts ``report.summary()`` merged in this process, as fresh dicts: (``summary(stability=False)``,
    ``stability_part()``) -- the ones the main job computes in two tasks (rotorlib/paper/jobs.py)."""
    return json.loads(_summary_in_process.rest), json.loads(_summary_in_process.part)


_WHEEL_SKIP_TOP = {".git", ".venv", "venv", "build", "dist", "figures", "notebooks", ".hypothesis", ".pytest_cache"}
_WHEEL_SKIP_ANY = {"__pycache__", ".ipynb_checkpoints"}


def _wheel_ignore(directory, names):
    top = Path(directory).resolve() == ROOT
    return [n for n in names if n in _WHEEL_SKIP_ANY or n.endswith(".egg-info") or (top and n in _WHEEL_SKIP_TOP)]


def run_checked(cmd, cwd, env=None, timeout=900):
    """subprocess.run(cmd) that asserts a zero exit status and shows the command's output otherwise."""
    res = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert res.returncode == 0, f"{' '.join(map(str, cmd))} failed ({res.returncode}):\n{res.stdout}\n{res.stderr}"
    return res


@pytest.fixture(scope="session")
def wheel(tmp_path_factory):
    """A wheel built from a clean copy of the sources (no stale build/ or egg-info)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    shutil.copytree(ROOT, src, ignore=_wheel_ignore)
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", ".", "-w", str(tmp / "dist"), "-q"]
    if all(importlib.util.find_spec(m) is not None for m in ("setuptools", "wheel")):
        cmd[4:4] = ["--no-build-isolation", "--no-index"]    # offline: this environment's setuptools and wheel
    run_checked(cmd, cwd=src)
    wheels = sorted((tmp / "dist").glob("rotorlib-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


@pytest.fixture(scope="session")
def installed_wheel(wheel, tmp_path_factory):
    """The wheel installed (non-editable) into a fresh venv: ``python`` (the venv's), ``site`` (its
    site-packages), ``work`` (an unrelated empty folder to run from), ``env`` (no PYTHONPATH, no user site) and
    ``run(*args)`` (the venv's python with ``args`` in ``work`` with ``env``; asserts success).

    The venv sees this environment's packages (numpy, scipy, pandas, matplotlib) through a plain path entry,
    so nothing is downloaded; this environment's .pth files -- among them the editable install of this
    checkout -- are not executed, so ``import rotorlib`` finds the wheel."""
    tmp = tmp_path_factory.mktemp("installed")
    env_dir = tmp / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=False).create(env_dir)
    py = env_dir / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    site = Path(run_checked([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                            cwd=tmp).stdout.strip())
    (site / "zz_parent_env.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    run_checked([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "--target", str(site), str(wheel),
                 "-q"], cwd=tmp)
    work = tmp / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env.update(MPLBACKEND="Agg", OPENBLAS_NUM_THREADS="1", PYTHONNOUSERSITE="1")
    return SimpleNamespace(python=py, site=site, work=work, env=env,
                           run=lambda *args: run_checked([str(py), *args], cwd=work, env=env))


@pytest.fixture(scope="session")
def wheel_main_job(installed_wheel):
    """The folder that ``python -m rotorlib.paper --no-figures --no-timings --out X`` wrote (summary.json,
    claims.md), run by the installed wheel's python from ``installed_wheel.work``: a fresh process."""
    out = installed_wheel.work / "X"
    installed_wheel.run("-m", "rotorlib.paper", "--no-figures", "--no-timings", "--out", str(out))
    return out


_SUMMARY_FIXTURES = {"_summary_in_process", "wheel"}


# tests (file::name, without parameters) that take several seconds each on the reference machine;
# `pytest -m "not slow"` leaves them out. Chosen from two runs of `pytest -m "not slow" --durations=60`.
# (Each took >= ~10 s there on a loaded machine, i.e. several seconds on a quiet one.) The full `pytest`
# still runs them.
SLOW_TESTS = frozenset({
    "test_reproducibility.py::test_two_processes_give_identical_summary",
    "test_paper_main.py::test_the_stability_part_merged_in_is_the_whole_summary",   # shares the summary fixture
    "test_wheel.py::test_installed_wheel_runs_the_main_job_from_elsewhere",
    "test_wheel.py::test_wheel_ships_the_data_and_every_package",
    "test_readme.py::test_readme_results_match_model",
    "test_tiers.py::test_timeout_guard_fails_a_slow_notebook_under_xdist",
    "test_tiers.py::test_not_slow_leaves_the_notebooks_out",
    "test_speed_paths.py::test_campbell_dense_and_shift_invert_agree",
    "test_speed_paths.py::test_tracked_campbell_keeps_branches",
    "test_speed_paths.py::test_heavily_damped_modes_go_to_dense",
    "test_speed_paths.py::test_tracking_from_rest_orders_double_modes_by_the_next_spin",
    "test_speed_paths.py::test_banded_response_equals_dense",
    "test_speed_paths.py::test_sorted_campbell_swaps_branches_at_the_crossing",
    "test_speed_paths.py::test_shift_invert_equals_dense_general",
    "test_speed_paths.py::test_first_k_dense_modes_are_the_dense_k_modes",
    "test_stability.py::test_shapes_solve_the_dense_composed_system_and_the_condensed_one",
    "test_stability.py::test_bench_structure",
    "test_stability.py::test_undamped_limit_equals_auxiliary_campbell_crossings",
    "test_stability_maps.py::test_journal_onsets_are_roots_and_match_the_previous_route",
    "test_stability_maps.py::test_summary_entries",
    "test_service.py::test_band_worst_is_not_missed_against_a_dense_sweep",
    "test_service.py::test_pareto_front_is_monotone_feasible_and_spans_the_trade_off",
    "test_widgets.py::test_a_blit_gives_the_pixels_of_a_full_draw",
    "test_widgets.py::test_every_control_updates_the_same_figure_without_error",
    "test_widgets.py::test_display_offers_the_widget_and_a_still_for_static_renderings",
    "test_service.py::test_robust_optimum_trades_nominal_peak_for_the_worst_case",
    "test_bench.py::test_structure",                  # the next three share the bench fixture (~15 s)
    "test_bench.py::test_accuracy_against_direct",
    "test_bench.py::test_format_table",
    "test_bench.py::test_main_writes_json",
    "test_stability_maps.py::test_figures_return_fig_and_axes",
    # the heaviest of `pytest -m "not slow" --durations=60` once the degenerate-basis and stored-results tests were
    # made cheap (2026-12-21, load 20-30 on the 2 cores; 1.5-4.3 s each idle by the integrator's earlier run)
    "test_material_fit.py::test_round_trip_modulus_within_noise",          # their round-trip fits (setup)
    "test_material_fit.py::test_round_trip_interval_coverage",
    "test_time_cases.py::test_cached_growth_rate_is_the_model",
    "test_time_cases.py::test_cached_didactic_runup_is_the_model",
    "test_bad_input.py::test_batch_memory_is_bounded_by_chunking",
    "test_time_response.py::test_sdof_reference_reproduces_lewis_asymptote",
    "test_time_response.py::test_energy_balance",
    "test_typing.py::test_mypy_is_clean",             # 15 CPU-s with a cold cache (a fresh clone), 1 s warm
    "test_speed_paths.py::test_free_free_rotor",      # 4 s per spin at load 3 (2026-12-21, after the moves above)
    # ROSS against rotorlib (skipped without ROSS; .ci/run installs it): importing ROSS costs 5-10 s in the process
    # that runs the first of them (its `rs` fixture), its refined compressor model ~8 s: ~20 s of a fresh clone's
    # fast tier (2026-12-21); the full run still runs every one
    "test_ross.py::test_rotor_example_natural_frequencies",
    "test_ross.py::test_compressor_example_natural_frequencies",
    "test_ross.py::test_didactic_ve_optimum_unbalance_response",
    "test_ross.py::test_commercial_journal_unbalance_response",
    "test_ross.py::test_round_trip_keeps_the_ve_chain",
    "test_ross.py::test_ross_round_trip_is_exact",
    "test_ross.py::test_unrepresentable_elements_are_named",
    "test_ross.py::test_to_ross_bad_input",
    # they start kernels and fork servers (a server imports what every notebook needs, ~3 CPU-s)
    "test_kernel_forkserver.py::test_a_forked_kernel_is_a_fresh_kernel_of_the_test_profile",
    "test_kernel_forkserver.py::test_siblings_are_independent_and_stop_as_jupyter_client_stops_them",
    "test_kernel_forkserver.py::test_a_launch_it_cannot_reproduce_is_jupyter_clients",
    "test_kernel_forkserver.py::test_a_server_per_folder_and_a_dead_one_means_launched_kernels",
})


def pytest_collection_modifyitems(config, items):
    """Mark the browser tests, the book's tests, the tests in ``SLOW_TESTS`` and the ROSS bridge's doctests as
    ``slow`` (the browser tests share one xdist group, the book's another, the tests of the two summary computations
    a third, what imports ROSS a fourth); leave the
    book's tests out unless asked (:func:`_leave_out_the_book`); warn about a ``SLOW_TESTS`` entry that names no
    collected test (renamed or removed)."""
    seen, files = set(), set()
    for item in items:
        path = Path(str(item.fspath))
        if path.name in ("test_ross.py", "ross.py") and path.parent.name in ("tests", "interop"):
            # everything that imports ROSS (5-10 s) on one worker: test_ross and the bridge's doctests; the doctests
            # are slow with them (the fast tier imports no ROSS; the test_ross entries are in SLOW_TESTS)
            item.add_marker(pytest.mark.xdist_group("ross"))
            if path.name == "ross.py":
                item.add_marker(pytest.mark.slow)
        if path.parent.name != "tests":
            continue
        base = item.nodeid.split("[")[0].split("::", 1)[-1]
        files.add(path.name)
        seen.add(f"{path.name}::{base}")
        if item.get_closest_marker("browser"):
            # one xdist worker runs both browser tests (`--dist loadgroup`): one JupyterLab/voila at a time
            item.add_marker(pytest.mark.xdist_group("browser"))
        if _SUMMARY_FIXTURES & set(getattr(item, "fixturenames", ())):
            # one worker computes the in-process summary, builds and installs the wheel and runs its main job once
            item.add_marker(pytest.mark.xdist_group("summary"))
        if item.get_closest_marker("book"):
            # one xdist worker builds the book once (a session fixture) and runs every test that reads it
            item.add_marker(pytest.mark.xdist_group("book"))
        if (item.get_closest_marker("browser") or item.get_closest_marker("book")
                or f"{path.name}::{base}" in SLOW_TESTS):
            item.add_marker(pytest.mark.slow)
    chosen = any("::" in str(a) for a in config.args) or config.option.keyword or config.option.markexpr
    _leave_out_the_book(config, items)
    stale = sorted(t for t in SLOW_TESTS - seen if t.split("::")[0] in files)
    if stale and not chosen:   # a whole file collected, yet the entry matched nothing
        warnings.warn(pytest.PytestWarning(f"tests/conftest.py SLOW_TESTS names tests that were not collected "
                                           f"(renamed?): {stale}"), stacklevel=1)


def _leave_out_the_book(config, items):
    """The book's build (minutes) is not part of the default run: a ``book`` test runs only when ``-m``
    names ``book`` (``pytest -m book``; the expression then decides, so ``-m "not book"`` still excludes
    it) or when the test itself is named on the command line (``tests/test_book.py::test_...``)."""
    if re.search(r"\bbook\b", config.option.markexpr or ""):
        return
    named = {str(a).split("::", 1)[1] for a in config.args if "::" in str(a)}
    out = [i for i in items if i.get_closest_marker("book")
           and not {i.nodeid.split("::", 1)[-1], i.nodeid.split("::", 1)[-1].split("[")[0]} & named]
    if out:
        config.hook.pytest_deselected(items=out)
        gone = {id(i) for i in out}
        items[:] = [i for i in items if id(i) not in gone]


def scramble_degenerate(lam, vec, rng):
    """A random non-orthogonal basis of every cluster of equal eigenvalues (columns sorted by Im): what another
    LAPACK build or BLAS thread count may return inside a degenerate eigenspace (tests/test_degenerate.py,
    tests/test_campbell_surface.py)."""
    vec = np.array(vec, dtype=complex)
    for r in modal.clusters(lam):
        d = len(r)
        if d > 1:
            T = rng.standard_normal((d, d)) + 1j * rng.standard_normal((d, d))
            T[:, 1] = T[:, 0] + 0.05 * T[:, 1]                 # nearly parallel: the reported failure
            vec[:, r.start:r.stop] = vec[:, r.start:r.stop] @ T
    return vec


def scrambling(solver, rng):
    """``solver`` (a modal solver returning (eigenvalues, vectors, n_rigid) or None, e.g. ``modal._modes_dense``)
    wrapped to return its modes sorted by Im with :func:`scramble_degenerate` applied to every degenerate
    eigenspace: monkeypatch it in to play another LAPACK's basis."""
    def mixed(*a, **k):
        got = solver(*a, **k)
        if got is None:
            return None
        lam, vec, n_rigid = got
        o = np.argsort(lam.imag)
        return lam[o], scramble_degenerate(lam[o], vec[:, o], rng), n_rigid
    return mixed

def rel_err(a, b):
    """max |a - b| / max |b| (both complex arrays)."""
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="session")
def relerr():
    """The relative difference used throughout: max |a - b| / max |b|."""
    return rel_err
