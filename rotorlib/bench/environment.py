"""The machine a benchmark ran on: BLAS/LAPACK, thread settings and CPU, and its one-paragraph text.

Every section of ``python -m rotorlib.bench`` is printed below :func:`format_environment` of the
process, so a table always says where it was measured.

Notebook: 07_gep_response.ipynb
"""
import os
import platform
import sys
from typing import Any

import numpy as np

ENV_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS",
                   "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS", "GOTO_NUM_THREADS")


def environment() -> dict[str, Any]:
    """BLAS/LAPACK, thread settings and CPU of this process, as a JSON-ready dict.

    From ``numpy.show_config(mode="dicts")`` (and ``threadpoolctl`` if importable), the thread
    environment variables and the CPU count.

    Returns
    -------
    dict
        ``python``, ``platform``, ``numpy``, ``scipy``, ``cpu_count``, ``cpu_affinity``, ``cpu_model``,
        ``env`` (the thread variables), ``blas``, ``simd_found``, ``threadpoolctl``.

    Examples
    --------
    >>> env = environment()
    >>> env["cpu_count"] >= 1 and "OPENBLAS_NUM_THREADS" in env["env"]
    True

    Notebook: 07_gep_response.ipynb
    """
    import scipy
    info: dict[str, Any] = {"python": sys.version.split()[0], "platform": platform.platform(),
                            "numpy": np.__version__, "scipy": scipy.__version__, "cpu_count": os.cpu_count(),
                            "env": {k: os.environ.get(k) for k in ENV_THREAD_VARS}}
    try:
        info["cpu_affinity"] = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # pragma: no cover - not on Linux
        info["cpu_affinity"] = None
    info["cpu_model"] = platform.processor() or None
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    info["cpu_model"] = line.split(":", 1)[1].strip()
                    break
    except OSError:  # pragma: no cover - not on Linux
        pass
    try:
        cfg: Any = np.show_config(mode="dicts")
        deps = cfg.get("Build Dependencies", {})
        info["blas"] = {
            k: {"name": deps.get(k, {}).get("name"), "version": deps.get(k, {}).get("version"),
                "configuration": deps.get(k, {}).get("openblas configuration")}
            for k in ("blas", "lapack")}
        simd = cfg.get("SIMD Extensions", {})
        info["simd_found"] = simd.get("found")
    except Exception as exc:  # pragma: no cover - very old numpy
        info["blas"] = {"error": repr(exc)}
    try:
        import threadpoolctl
        info["threadpoolctl"] = threadpoolctl.threadpool_info()
    except ImportError:  # pragma: no cover - a dependency
        info["threadpoolctl"] = None
    return info


def format_environment(env: dict[str, Any]) -> str:
    """One-paragraph text of :func:`environment` (BLAS, threads, CPU).

    Parameters
    ----------
    env : dict
        What :func:`environment` returned.

    Examples
    --------
    >>> "BLAS/LAPACK" in format_environment(environment())
    True

    Notebook: 07_gep_response.ipynb
    """
    b = env.get("blas", {}).get("blas", {}) or {}
    threads = ", ".join(f"{k}={v}" for k, v in env["env"].items() if v is not None) or "none set"
    lines = [f"Python {env['python']}, NumPy {env['numpy']}, SciPy {env['scipy']} on {env['platform']}",
             f"BLAS/LAPACK: {b.get('name')} {b.get('version')} ({b.get('configuration')})",
             f"Thread variables: {threads}",
             f"CPUs: {env['cpu_count']} (usable {env['cpu_affinity']}), {env['cpu_model']}"]
    if env.get("threadpoolctl"):
        lines.append("threadpoolctl: " + "; ".join(f"{p.get('internal_api')} {p.get('version')} "
                                                   f"threads={p.get('num_threads')}"
                                                   for p in env["threadpoolctl"]))
    else:
        lines.append("threadpoolctl: not installed")
    return "\n".join(lines)
