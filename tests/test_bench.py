"""rotorlib.bench (the command line) and the paper section (rotorlib.paper.bench.routes): structure and
accuracy of the benchmark on a reduced grid (NOT timed).

No test here depends on how fast the machine is: the timings are only checked for being
positive and finite numbers, the accuracies against the direct DOF-addition solution
(route 2) are checked against fixed tolerances.
"""
import json
import math

import numpy as np
import pytest

from rotorlib.bench import main, section_names
from rotorlib.paper.bench import routes as bench

N_SPEEDS = 50  # reduced grid (same speed range as the paper's 1000-speed grid)
ROUTES = ("modal_dof", "direct", "gep_modal", "gep_modal_residual", "gep_modal_all", "lowrank")


@pytest.fixture(scope="module")
def res():
    return bench.run_benchmark(runs=1, quick=True, n_speeds=N_SPEEDS)


def test_structure(res):
    assert set(res) >= {"settings", "environment", "cases", "optimisation", "targets", "wall_time_s", "methods"}
    assert res["settings"]["quick"] is True and res["settings"]["n_speeds"] == N_SPEEDS
    assert set(res["cases"]) == {"didactic", "commercial"}
    for case, c in res["cases"].items():
        assert c["n_speeds"] == N_SPEEDS
        assert set(c["design"]) == set(ROUTES)
        for k, v in c["design"].items():
            for key in ("median_s", "min_s", "max_s", "full_grid_s", "ratio_to_modal_dof"):
                assert math.isfinite(v[key]) and v[key] > 0, (case, k, key)
            assert v["min_s"] <= v["median_s"] <= v["max_s"]
            assert len(v["times_s"]) == v["runs"] == 1
        # quick: route (1) on every 10th speed, its full-grid time extrapolated
        m1 = c["design"]["modal_dof"]
        assert m1["speed_stride"] == bench.QUICK_STRIDE and m1["extrapolated"] is True
        assert m1["n_speeds_timed"] == len(range(0, N_SPEEDS, bench.QUICK_STRIDE))
        assert m1["ratio_to_modal_dof"] == pytest.approx(1.0)
        assert c["design"]["lowrank"]["calls_per_run"] == bench.TIMEIT_NUMBER
        # route (3) is truncated: fewer modes than the primary system has
        g = c["design"]["gep_modal"]
        assert 0 < g["n_modes"] < g["n_modes_total"] == c["design"]["gep_modal_all"]["n_modes"]
        assert c["ratios"]["modal_dof_over_lowrank"] > 0 and c["ratios"]["direct_over_lowrank"] > 0
        assert "optimum" in c and len(c["optimum"]["x"]) == 3
    opt = res["optimisation"]["didactic"]
    assert opt["objective_evaluations"] >= opt["nfev_global"] + opt["nfev_local"] > 0
    assert set(res["targets"]) == {"lowrank_call_didactic", "lowrank_call_commercial", "optimisation_didactic"}
    env = res["environment"]
    assert env["cpu_count"] >= 1 and "OPENBLAS_NUM_THREADS" in env["env"]


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_accuracy_against_direct(res, case):
    """Routes (2), (3b), (4) exact to 1e-9 relative, the paper's modal DOF route (1) to 1e-8."""
    for where in ("design", "optimum"):
        d = res["cases"][case][where] if where == "design" else res["cases"][case][where]["methods"]
        assert d["direct"]["max_rel_diff"] == 0.0
        assert d["lowrank"]["max_rel_diff"] <= 1e-9 and d["lowrank"]["peak_rel_diff"] <= 1e-9
        assert d["modal_dof"]["max_rel_diff"] <= 1e-8 and d["modal_dof"]["peak_rel_diff"] <= 1e-8
        # the objective value itself equals the direct solution's peak
        assert d["lowrank"]["objective_value_m"] == pytest.approx(d["direct"]["peak_m"], rel=1e-9)
    full = res["cases"][case]["design"]["gep_modal_all"]
    assert full["max_rel_diff"] <= 1e-9 and full["peak_rel_diff"] <= 1e-9
    # the static residual of the dropped modes makes the same truncation at least 10x more accurate
    d = res["cases"][case]["design"]
    assert d["gep_modal_residual"]["n_modes"] == d["gep_modal"]["n_modes"]
    assert d["gep_modal_residual"]["max_rel_diff"] < 0.1 * d["gep_modal"]["max_rel_diff"]


def test_format_table(res):
    t = bench.format_table(res)
    assert t.count("| Method |") >= 2 and "(4) exact low-rank GEP" in t and "every 10th speed" in t
    assert "didactic" in t and "commercial" in t and "Hybrid optimisation" in t


def test_main_writes_json(res, tmp_path, capsys, monkeypatch):
    """The command line hands --runs, --quick and --n-speeds to the paper section, prints its table and writes
    its result as JSON. The section's benchmark is the module's (``res``, run by the same function with the same
    options but 50 speeds), so the run is not repeated here."""
    calls = []

    def recorded(**kwargs):
        calls.append(kwargs)
        return res
    monkeypatch.setattr(bench, "run_benchmark", recorded)
    out = tmp_path / "bench.json"
    assert main(["--sections", "paper", "--quick", "--runs", "1", "--n-speeds", "20", "--json", str(out)]) == 0
    assert calls == [dict(runs=1, quick=True, n_speeds=20)]
    data = json.loads(out.read_text())["paper"]
    assert data == json.loads(json.dumps(res))
    assert data["settings"]["runs"] == 1 and data["settings"]["quick"] is True
    assert set(data["cases"]) == {"didactic", "commercial"}
    assert np.isfinite(data["cases"]["didactic"]["design"]["lowrank"]["median_s"])
    printed = capsys.readouterr().out
    assert "BLAS/LAPACK" in printed and "| Method |" in printed


def test_bad_input():
    with pytest.raises(ValueError, match="runs"):
        bench.run_benchmark(runs=0)
    with pytest.raises(ValueError, match="quick_stride"):
        bench.run_benchmark(runs=1, quick=True, quick_stride=0)
    with pytest.raises(ValueError, match="n_speeds"):
        bench.cases.speed_grid("didactic", 1)
    with pytest.raises(SystemExit):
        main(["--runs", "0"])
    with pytest.raises(SystemExit):
        main(["--sections", "paper,nonsense"])


def test_bench_browser_section_reads_the_latency_file(tmp_path, monkeypatch, capsys):
    """`python -m rotorlib.bench --sections browser` prints the file `pytest -m browser` wrote, or says
    it is missing (it starts no browser)."""
    import json
    monkeypatch.setenv("ROTORLIB_BENCH_DIR", str(tmp_path))
    assert main(["--sections", "browser"]) == 0
    assert "not measured" in capsys.readouterr().out
    data = {"schema": 1, "target_ms": 100.0,
            "latency_ms": {"didactic": {"h1": {"median_ms": 80.0, "max_ms": 90.0, "moves": 6},
                                        "T": {"median_ms": 120.0, "max_ms": 130.0, "moves": 6}}}}
    (tmp_path / "browser-latency.json").write_text(json.dumps(data))
    assert main(["--sections", "browser", "--json", str(tmp_path / "b.json")]) == 0
    out = capsys.readouterr().out
    assert "didactic" in out and " NO" in out and " yes" in out
    assert json.loads((tmp_path / "b.json").read_text())["browser"]["latency_ms"]["didactic"]["T"]["median_ms"] == 120.0


def test_sections_registered_in_order():
    """The general benches register from rotorlib.bench, the paper's from rotorlib.paper.bench; the
    command line runs them in this order."""
    assert section_names() == ("paper", "general", "stability", "service", "fit", "time", "browser")
    from rotorlib.bench import sections
    where = {s.name: s.run.__module__ for s in sections()}
    assert where["general"] == "rotorlib.bench.general" and where["fit"] == "rotorlib.bench.fit"
    assert {where[k] for k in ("paper", "stability", "service", "time", "browser")} == {"rotorlib.paper.bench"}
