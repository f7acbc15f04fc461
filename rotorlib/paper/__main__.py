"""python -m rotorlib.paper [--out DIR] [--no-figures] [--jobs N]: regenerate every result of the workbook.

Writes the paper's figures fig01...fig12, the stability figures fig13-fig14 and the design-for-service
figures service_*.png, claims.md and summary.json (SI; speeds in rpm) into DIR
(default: ./figures, git-ignored), showing progress. The independent parts (summary, stability
maps, Campbell surface, the three Pareto fronts, the other figures: :mod:`rotorlib.paper.jobs`) run in ``--jobs``
processes (default: one per core, at most 4); the timing rows of claims.md are one more task,
submitted last, so that it fills a worker that would otherwise wait for the others (it times
single-threaded code inside one process; the other worker holds the other core).
"""
import argparse
import os
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from multiprocessing import get_all_start_methods, get_context
from pathlib import Path

from ..threads import single_threaded
from . import jobs


class _Serial:
    """The executor interface, run in this process (``--jobs 1``)."""

    def submit(self, fn, *args, **kwargs):
        from concurrent.futures import Future
        f = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001  (handed to the caller through the future)
            f.set_exception(exc)
        return f

    def shutdown(self, wait=True, cancel_futures=False):
        pass


def _executor(n_jobs):
    if n_jobs <= 1:
        return _Serial()
    if "fork" in get_all_start_methods():
        # fork: the workers inherit this process's caches -- the two optima that every task needs are
        # computed here once (jobs.shared_setup) instead of once per worker -- and skip the start-up imports
        jobs.shared_setup()
        return ProcessPoolExecutor(max_workers=n_jobs, mp_context=get_context("fork"), initializer=jobs._agg)
    return ProcessPoolExecutor(max_workers=n_jobs, mp_context=get_context("spawn"), initializer=jobs._agg)


def run(out, figures=True, n_jobs=1, step=print, timings=False):
    """Run the summary, (optionally) every figure and (optionally) the timing rows with ``n_jobs``
    processes; return ``(summary dict, timings dict or None)``.

    The tasks are submitted longest first (summary, stability maps, Campbell surface, Pareto fronts, other
    figures, the timings); ``service_pareto`` is drawn as soon as the three fronts are back, and the
    stability entries are put into the summary when both are back.
    """
    ex = _executor(n_jobs)
    try:
        pending = {ex.submit(jobs.summary_task, str(out), figures): "summary",
                   ex.submit(jobs.stability_task, str(out), figures): "stability"}
        if figures:
            pending[ex.submit(jobs.figures_task, str(out), list(jobs.CAMPBELL_FIGURES))] = "campbell"
            for case, area in sorted(jobs.FRONTS, key=lambda k: not k[1]):   # the 4-variable front (longest) first
                pending[ex.submit(jobs.front_task, case, area)] = "front"
            for chunk in jobs.figure_chunks():
                pending[ex.submit(jobs.figures_task, str(out), chunk)] = "figures"
        if timings:
            pending[ex.submit(jobs.timings_task)] = "timings"
        fronts, s, t, part = {}, None, None, None
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                kind = pending.pop(fut)
                res = fut.result()
                if kind == "summary":
                    s, drawn, t_sum = res
                    step(f"summary (responses, optima, robust optima) ({t_sum:.1f} s)")
                elif kind == "stability":
                    part, drawn, t_part = res
                    step(f"stability maps ({t_part:.1f} s)")
                elif kind == "front":
                    key, front, t_front = res
                    fronts[key] = front
                    step(f"Pareto front {key[0]}{' with the sheet area' if key[1] else ''} ({t_front:.1f} s)")
                    if len(fronts) == len(jobs.FRONTS):
                        ordered = {k: fronts[k] for k in jobs.FRONTS}
                        pending[ex.submit(jobs.figures_task_with, str(out), "service_pareto",
                                          fronts=ordered)] = "figures"
                    continue
                elif kind == "timings":
                    t, t_timings = res
                    step(f"timed the objective: exact low-rank GEP vs the paper's DOF-addition modal route "
                         f"({t_timings:.1f} s)")
                    continue
                else:
                    drawn = res
                for name, sec in drawn:
                    step(f"{name}.png ({sec:.1f} s)")
        from .report import merge
        return merge(s, part), t
    finally:
        ex.shutdown(wait=True, cancel_futures=True)


@single_threaded
def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m rotorlib.paper", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="figures", help="output directory (default: figures/)")
    ap.add_argument("--no-figures", action="store_true", help="only summary.json and claims.md")
    ap.add_argument("--no-timings", action="store_true", help="skip the timing rows of claims.md")
    ap.add_argument("--jobs", type=int, default=min(4, os.cpu_count() or 1),
                    help="worker processes (default: one per core, at most 4; 1 runs everything in this process)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs must be >= 1; got {args.jobs}")
    jobs._agg()

    from . import report
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()

    def step(msg):
        print(f"[{time.perf_counter() - t_start:6.1f} s] {msg}", flush=True)

    n = args.jobs if not args.no_figures else 1
    step(f"summary{'' if args.no_figures else ' and ' + str(len(jobs.all_figures())) + ' figures'} "
         f"in {n} process{'es' if n > 1 else ''} ...")
    s, t = run(out, figures=not args.no_figures, n_jobs=n, step=step, timings=not args.no_timings)
    (out / "summary.json").write_text(report.summary_json(s))
    step(f"wrote {out / 'summary.json'}")
    (out / "claims.md").write_text(report.claims_markdown(s, t))
    step(f"wrote {out / 'claims.md'}")
    d, c = s["didactic"], s["commercial"]
    print(f"didactic: roller {d['roller']['peak_m'] * 1e6:.1f} um, "
          f"roller+sheet {d['roller_sheet']['peak_m'] * 1e6:.2f} um, "
          f"VE {d['ve']['peak_m'] * 1e6:.2f} um -> {d['reduction_vs_roller_pct']:.2f} % (paper 97.5 %)")
    print(f"commercial: journal {max(c['journal']['peak_x_m'], c['journal']['peak_z_m']) * 1e6:.3f} um, "
          f"VE {c['ve']['peak_m'] * 1e6:.3f} um -> {c['reduction_vs_journal_pct']:.2f} % (paper 86.4 %)")
    step(f"done: {out.resolve()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
