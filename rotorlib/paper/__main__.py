"""python -m rotorlib.paper [--out DIR] [--no-figures]: regenerate every result of the workbook.

Writes the paper's figures fig01...fig12, the stability figures fig13-fig14 and the design-for-service
figures service_*.png, claims.md and summary.json (SI; speeds in rpm) into DIR
(default: ./figures, git-ignored), showing progress.
"""
import argparse
import sys
import time
from pathlib import Path

from ..threads import single_threaded


@single_threaded
def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m rotorlib.paper", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="figures", help="output directory (default: figures/)")
    ap.add_argument("--no-figures", action="store_true", help="only summary.json and claims.md")
    ap.add_argument("--no-timings", action="store_true", help="skip the timing rows of claims.md")
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from . import report
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()

    def step(msg):
        print(f"[{time.perf_counter() - t_start:6.1f} s] {msg}", flush=True)

    step("summary: responses, optima (hybrid DE + Nelder-Mead), natural frequencies ...")
    s = report.summary()
    (out / "summary.json").write_text(report.summary_json(s))
    step(f"wrote {out / 'summary.json'}")
    t = None
    if not args.no_timings:
        step("timing the objective: exact low-rank GEP vs the paper's DOF-addition modal route ...")
        t = report.timings()
    (out / "claims.md").write_text(report.claims_markdown(s, t))
    step(f"wrote {out / 'claims.md'}")
    if not args.no_figures:
        from . import figures
        from .figures.service import SERVICE_FIGURES
        names = list(report.FIGURES) + list(SERVICE_FIGURES)
        n = len(names)
        for i, name in enumerate(names, 1):
            t0 = time.perf_counter()
            fn = getattr(figures, name)
            fig, _ = fn()
            fig.savefig(out / f"{name}.png", dpi=110, bbox_inches="tight")
            plt.close(fig)
            step(f"[{i:2d}/{n}] {name}.png ({time.perf_counter() - t0:.1f} s)")
    d, c = s["didactic"], s["commercial"]
    print(f"didactic: roller {d['roller']['peak_m'] * 1e6:.1f} um, roller+sheet {d['roller_sheet']['peak_m'] * 1e6:.2f} um, "
          f"VE {d['ve']['peak_m'] * 1e6:.2f} um -> {d['reduction_vs_roller_pct']:.2f} % (paper 97.5 %)")
    print(f"commercial: journal {max(c['journal']['peak_x_m'], c['journal']['peak_z_m']) * 1e6:.3f} um, "
          f"VE {c['ve']['peak_m'] * 1e6:.3f} um -> {c['reduction_vs_journal_pct']:.2f} % (paper 86.4 %)")
    step(f"done: {out.resolve()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
