"""``python -m rotorlib.bench [--sections S,...] [--json FILE] [--runs N] [--quick] [--n-speeds N]``.

Prints the machine (:func:`rotorlib.bench.environment.format_environment`), then each chosen section
(:mod:`rotorlib.bench.registry`) as markdown; ``--json FILE`` keeps every number (SI, seconds).

Notebook: 07_gep_response.ipynb
"""
import argparse
import json
import time
from collections.abc import Sequence
from typing import Any

from .environment import environment, format_environment
from .registry import Options, sections


def main(argv: Sequence[str] | None = None) -> int:
    """Command line of the benchmark: run the chosen sections, print them, optionally write JSON.

    Sections (in order): ``paper`` (the objective four ways on both paper rotors, and the hybrid
    optimisation), ``general`` (a 324-DOF general rotor: the dense paths against the banded response
    and shift-invert modes), ``stability`` (:func:`rotorlib.complex_modes` on the paper rotors),
    ``service`` (the robust objective over 0-50 degC, a robust optimum, a 40-point Pareto front),
    ``fit`` (fitting the fractional model to the 210-point public DMA data set, notebook 17),
    ``time`` (the time integration, notebooks 15-16) and ``browser`` (the in-browser latency that
    ``pytest -m browser`` wrote). Every time is a median of ``--runs`` runs in this process; ratios
    compare routes timed in the same run.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success (a bad argument exits through argparse with status 2).

    Examples
    --------
    >>> main(["--sections", "nonsense"])
    Traceback (most recent call last):
    ...
    SystemExit: 2

    Notebook: 07_gep_response.ipynb
    """
    known = sections()
    names = [s.name for s in known]
    ap = argparse.ArgumentParser(prog="python -m rotorlib.bench",
                                 description="rotorlib's speed benchmark: " + "; ".join(
                                     f"{s.name}: {s.help}" for s in known))
    ap.add_argument("--sections", default=",".join(names),
                    help=f"comma-separated sections to run (default all: {','.join(names)})")
    ap.add_argument("--json", metavar="FILE", help="write every number (SI, seconds) to FILE as JSON")
    ap.add_argument("--runs", type=int, default=5, help="timed runs per method (default 5; 3 for the general rotor)")
    ap.add_argument("--quick", action="store_true",
                    help="shorter workloads where a section has them (the paper's route (1) on every 10th speed, "
                         "its full-grid time extrapolated)")
    ap.add_argument("--n-speeds", type=int, default=None, metavar="N",
                    help="speeds in the paper's grids (same range; default the paper's 1000) -- for tests")
    a = ap.parse_args(argv)
    if a.runs < 1:
        ap.error("--runs must be >= 1")
    if a.n_speeds is not None and a.n_speeds < 2:
        ap.error("--n-speeds must be >= 2")
    chosen = [x.strip() for x in a.sections.split(",") if x.strip()]
    unknown = sorted(set(chosen) - set(names))
    if unknown or not chosen:
        ap.error(f"--sections must be a comma-separated subset of {','.join(names)}; got {a.sections!r}")
    options = Options(runs=a.runs, quick=a.quick, n_speeds=a.n_speeds)
    t0 = time.perf_counter()
    out: dict[str, Any] = {"environment": environment()}
    print(format_environment(out["environment"]))
    print()
    for s in known:
        if s.name not in chosen:
            continue
        res, text = s.run(options)
        out[s.name] = res
        print(f"## {s.name}\n")
        print(text)
        print(flush=True)
    out["wall_time_s"] = time.perf_counter() - t0
    print(f"Benchmark wall time: {out['wall_time_s']:.1f} s")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=1, default=str)
        print(f"Wrote {a.json}")
    return 0
