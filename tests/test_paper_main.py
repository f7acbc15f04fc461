"""python -m rotorlib.paper's task partition (rotorlib/paper/jobs.py): every figure is drawn exactly once,
by one task, and the options are checked. (The main job itself runs once, from the installed wheel, in the
``wheel_main_job`` fixture of tests/conftest.py that tests/test_reproducibility.py and tests/test_wheel.py share.)"""
from concurrent.futures import Future

import pytest

from rotorlib.paper import __main__ as main_job
from rotorlib.paper import jobs
from rotorlib.paper.figures.service import SERVICE_FIGURES
from rotorlib.paper.report import FIGURES


def test_every_figure_is_drawn_by_exactly_one_task():
    groups = (list(jobs.SUMMARY_FIGURES) + list(jobs.STABILITY_FIGURES) + list(jobs.CAMPBELL_FIGURES) + ["service_pareto"]
              + jobs.other_figures())
    assert sorted(groups) == sorted(set(FIGURES) | set(SERVICE_FIGURES))
    assert len(groups) == len(set(groups))
    import rotorlib.paper.figures as figures
    assert all(callable(getattr(figures, n)) for n in groups)


@pytest.mark.parametrize("n", [1, 2, 3, 50])
def test_figure_chunks_partition_the_other_figures(n):
    chunks = jobs.figure_chunks(n)
    assert sum(chunks, []) == jobs.other_figures() and all(chunks) and len(chunks) <= n
    twelve = [i for i, c in enumerate(chunks) for name in c if name.startswith("fig12")]
    assert len(set(twelve)) == 1                 # fig12a and fig12b share the commercial responses: one task


def test_a_new_figure_lands_in_the_figures_task(monkeypatch):
    import rotorlib.paper.report as report
    monkeypatch.setattr(report, "FIGURES", list(report.FIGURES) + ["fig99_new"])
    assert jobs.other_figures()[-1] == "fig99_new" and "fig99_new" in jobs.all_figures()


def test_serial_executor_hands_back_results_and_errors():
    ex = main_job._Serial()
    assert ex.submit(lambda a, b=1: a + b, 2, b=3).result() == 5
    f = ex.submit(lambda: 1 / 0)
    assert isinstance(f, Future) and isinstance(f.exception(), ZeroDivisionError)


@pytest.mark.parametrize("bad", ["0", "-2"])
def test_jobs_must_be_positive(bad, capsys):
    with pytest.raises(SystemExit):
        main_job.main(["--jobs", bad, "--no-figures"])
    assert "--jobs must be >= 1" in capsys.readouterr().err


def test_the_stability_part_merged_in_is_the_whole_summary(summary_parts, model_summary_json):
    """The main job computes the summary's stability entries in another task and merges them in: the two parts
    (the ones ``report.summary()`` merged in this process, tests/conftest.py) merged again must give summary() itself
    (the same nested keys and values, to the last bit), the rest must hold no stability entry and the part only
    stability entries. (That the main job's own tasks give these bytes is tests/test_reproducibility.py's check.)"""
    from rotorlib.paper import report
    rest, part = summary_parts
    assert "stability" not in rest["didactic"] and "stability" not in rest["commercial"]
    assert "instability_onset_rpm" not in rest["commercial"]["journal"]
    assert report.summary_json(report.merge(rest, part)) == model_summary_json
    assert set(part) == {"didactic", "commercial"} and set(part["didactic"]) == {"stability"}
    assert set(part["commercial"]) == {"stability", "journal", "journal_sensitivity"}
    assert set(part["commercial"]["journal"]) == {"instability_onset_rpm", "instability_mode_hz"}


def test_summary_merges_its_two_parts(monkeypatch):
    """summary() is the part without stability with the stability part merged in, and summary(stability=False) the
    first part alone (stand-in parts: the real ones are the test above's)."""
    from rotorlib.paper import report
    monkeypatch.setattr(report, "_summary_without_stability", lambda: {"didactic": {"ve": {"peak_m": 1.0}}, "units": "SI"})
    monkeypatch.setattr(report, "stability_part", lambda: {"didactic": {"stability": {"ve": [0.0, 1.0]}}})
    assert report.summary() == {"didactic": {"ve": {"peak_m": 1.0}, "stability": {"ve": [0.0, 1.0]}}, "units": "SI"}
    assert report.summary(stability=False) == {"didactic": {"ve": {"peak_m": 1.0}}, "units": "SI"}
