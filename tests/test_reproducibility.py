"""Reproducibility: a seeded optimisation is bit-identical; two runs of the main job give
byte-identical summary.json (the main job, ``python -m rotorlib.paper``)."""
import subprocess
import sys

import numpy as np

from rotorlib.optimize import hybrid_minimize
from rotorlib.paper.objective import SupportObjective


def test_seeded_optimisation_is_bit_identical():
    f1, f2 = SupportObjective("didactic"), SupportObjective("didactic")
    r1 = hybrid_minimize(f1, f1.bounds, seed=7, batch=f1.batch)
    r2 = hybrid_minimize(f2, f2.bounds, seed=7, batch=f2.batch)
    assert np.array_equal(r1.x, r2.x) and r1.fun == r2.fun
    assert r1.nfev_global == r2.nfev_global and r1.nfev_local == r2.nfev_local


def test_two_runs_of_main_job_give_identical_summary(tmp_path):
    outs = []
    for k in range(2):
        d = tmp_path / f"run{k}"
        subprocess.run([sys.executable, "-m", "rotorlib.paper", "--out", str(d), "--no-figures", "--no-timings"],
                       check=True, capture_output=True, timeout=600)
        outs.append((d / "summary.json").read_bytes())
    assert outs[0] == outs[1]
    import json
    s = json.loads(outs[0])
    for key in ("roller", "roller_sheet"):
        assert set(s["didactic"][key]) >= {"peak_m", "peak_rpm"}
    assert set(s["didactic"]["ve"]["design"]) == {"h1_m", "h2_m", "m_kg"}
    assert set(s["didactic"]["ve"]) >= {"peak_m", "peak_rpm", "static_sag_m"}
    for key in ("reduction_vs_roller_pct", "gep_vs_dof_max_rel_diff", "natural_frequencies_hz"):
        assert key in s["didactic"]
    assert len(s["didactic"]["natural_frequencies_hz"]) == 6
    assert set(s["commercial"]["journal"]) >= {"peak_x_m", "peak_x_rpm", "peak_z_m", "peak_z_rpm"}
    assert set(s["commercial"]["ve"]) >= {"peak_m", "static_sag_m"}
    assert "reduction_vs_journal_pct" in s["commercial"]
