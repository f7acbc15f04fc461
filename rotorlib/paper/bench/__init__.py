"""The paper's sections of ``python -m rotorlib.bench`` (registered here, run by :mod:`rotorlib.bench`).

* ``paper`` -- :mod:`~rotorlib.paper.bench.routes`: the paper's objective four ways on both rotors,
  and the hybrid optimisation (notebook 07);
* ``stability`` -- :mod:`~rotorlib.paper.bench.stability`: :func:`rotorlib.complex_modes` on the
  paper rotors (notebook 11);
* ``service`` -- :mod:`~rotorlib.paper.bench.service`: the design-for-service computations (notebook 12);
* ``time`` -- :mod:`~rotorlib.paper.bench.time_domain`: the time integration (notebooks 15, 16);
* ``browser`` -- :mod:`~rotorlib.paper.bench.browser`: the explorer's in-browser latency, read from
  the file ``pytest -m browser`` writes (notebook 10).

Each section imports its module only when it runs, so importing this package is cheap.

Notebook: 07_gep_response.ipynb
"""
from ...bench.registry import Options, register


@register("paper", order=10, help="the paper's objective four ways on both rotors, and the hybrid optimisation")
def _paper(options: Options) -> tuple[dict, str]:
    from .routes import format_table, run_benchmark
    res = run_benchmark(runs=options.runs, quick=options.quick, n_speeds=options.n_speeds)
    return res, format_table(res)


@register("stability", order=30, help="complex modes of the paper rotors at one spin")
def _stability(options: Options) -> tuple[dict, str]:
    from .stability import bench_complex_modes, format_table
    res = bench_complex_modes(runs=options.runs)
    return res, format_table(res)


@register("service", order=40, help="robust objective, robust optimum and Pareto front (0-50 degC)")
def _service(options: Options) -> tuple[dict, str]:
    from .service import format_service, run_service
    res = run_service(runs=min(options.runs, 3))
    return res, format_service(res)


@register("time", order=60, help="the time integration's run times (run-up, oil whip)")
def _time(options: Options) -> tuple[dict, str]:
    from .time_domain import format_time, run_time
    res = run_time(runs=min(options.runs, 3))
    return res, format_time(res)


@register("browser", order=70, help="the in-browser slider latency `pytest -m browser` last wrote")
def _browser(options: Options) -> tuple[dict | None, str]:
    """Read the file ``pytest -m browser`` writes (no browser is started here)."""
    from . import browser
    path = browser.find_latency_file()
    if path is None:
        return None, (f"not measured: no {browser.FILE_NAME} in $ROTORLIB_BENCH_DIR or the current directory "
                      "(`pytest -m browser` writes it)")
    return browser.read_browser_latency(path), browser.format_browser_latency(path)
