"""Reproducibility: a seeded optimisation is bit-identical; two independent processes give byte-identical
summary.json.

The two processes: this test process computes ``report.summary()`` from the source tree (tests/conftest.py's
``model_summary_json``, which test_readme.py also reads), and the main job (``python -m rotorlib.paper``) runs in
a fresh interpreter from the wheel installed in a fresh venv, started from an unrelated folder
(``wheel_main_job``, which test_wheel.py also checks). Nothing is shared between them but the code: different
interpreters, install locations, working directories, and what ran before in each (this process has run other
tests first).
"""
import json

import numpy as np

from rotorlib.optimize import hybrid_minimize
from rotorlib.paper.objective import SupportObjective


def test_seeded_optimisation_is_bit_identical():
    f1, f2 = SupportObjective("didactic"), SupportObjective("didactic")
    r1 = hybrid_minimize(f1, f1.bounds, seed=7, batch=f1.batch)
    r2 = hybrid_minimize(f2, f2.bounds, seed=7, batch=f2.batch)
    assert np.array_equal(r1.x, r2.x) and r1.fun == r2.fun
    assert r1.nfev_global == r2.nfev_global and r1.nfev_local == r2.nfev_local


def test_two_processes_give_identical_summary(wheel_main_job, model_summary_json):
    written = (wheel_main_job / "summary.json").read_bytes()
    assert written == model_summary_json.encode()
    s = json.loads(written)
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
