"""The ``general`` section of ``python -m rotorlib.bench``: a general rotor, the dense paths against the fast ones.

The rotor (:func:`general_system`): a 1 m, 50 mm steel shaft in 40 Timoshenko elements
(81 nodes, 324 DOFs), two rigid discs, two linear bearings (one of them anisotropic) with
light damping, two unbalances. In one process, with the library's BLAS limit
(:mod:`rotorlib.threads`), each task is timed ``runs`` times by both routes and the
medians are compared:

* unbalance response at 1000 speeds, all rotor DOFs: :func:`~rotorlib.response.response_direct`
  ``method="dense"`` (batched dense LU, today's) against ``"banded"``; wall time and peak
  traced memory (:mod:`tracemalloc`, NumPy's allocations included);
* modal analysis at one speed, 6 modes: :func:`~rotorlib.modal.modal_analysis`
  ``method="dense"`` (full eig of the 648 x 648 state matrix) against ``"shift-invert"``;
* Campbell diagram, 61 speeds, 6 modes: :func:`~rotorlib.modal.campbell` dense and
  untracked (today's) against the tracked, warm-started continuation
  (:mod:`rotorlib.continuation`), on the 40-element mesh and on a 20-element one;
* ``import rotorlib`` in a fresh interpreter.

Accuracy of each new route against the dense one is reported with the times
(max relative difference of the response; of the eigenvalues).

:func:`run_general` returns every number (SI, seconds, bytes); :func:`format_general`
renders the markdown table.

Notebook: 07_gep_response.ipynb
"""
import subprocess
import sys
import time
import tracemalloc
from collections.abc import Callable
from typing import Any

import numpy as np

from .. import checks
from ..modal import campbell, modal_analysis
from ..response import response_direct
from ..rotor import Disc, Rotor, ShaftSection
from ..supports import LinearBearing
from ..system import RotorSystem, Unbalance
from ..threads import single_threaded
from .registry import Options, register
from .timing import format_seconds, stats, timed

SHAFT_LENGTH = 1.0       #: m
SHAFT_DIAMETER = 0.05    #: m
BEARINGS = (0.05, 0.95)  #: m, bearing positions
SPEED_RANGE = (10.0, 3000.0)   #: rad/s, unbalance-response grid (about 95 .. 28600 rpm)
SPIN_RANGE = (0.0, 1500.0)     #: rad/s, Campbell spins (0 .. 14300 rpm)


def general_system(n_elements: int = 40) -> RotorSystem:
    """The bench's general rotor on two linear bearings, as a RotorSystem.

    Steel shaft (E = 210 GPa, nu = 0.3, rho = 7850 kg/m^3) of SHAFT_LENGTH and SHAFT_DIAMETER;
    discs at 0.3 m (250 x 40 mm) and 0.7 m (300 x 50 mm); bearings at 0.05 m
    (k = 2e7 N/m, c = 500 N s/m, isotropic) and 0.95 m (k_xx = 3e7, k_zz = 2.5e7 N/m,
    c = 800 N s/m); unbalances 1e-4 kg m on both discs (phases 0 and 1 rad).

    Parameters
    ----------
    n_elements : int
        Shaft elements [-], >= 4 (40: 324 DOFs).

    Returns
    -------
    RotorSystem

    Examples
    --------
    >>> s = general_system()
    >>> s.n, s.n_composed
    (324, 324)

    Notebook: 07_gep_response.ipynb
    """
    n_elements = checks.integer("n_elements", n_elements, low=4, high=2000)
    shaft = ShaftSection(SHAFT_LENGTH, SHAFT_DIAMETER)
    discs = [Disc(0.3, 0.25, 0.04), Disc(0.7, 0.30, 0.05)]
    r = Rotor([shaft], discs, n_elements=n_elements, nodes_at=list(BEARINGS))
    sup = [(BEARINGS[0], LinearBearing(2e7, cxx=500.0, name="bearing A")),
           (BEARINGS[1], LinearBearing(3e7, 2.5e7, cxx=800.0, name="bearing B"))]
    return RotorSystem(r, sup, [Unbalance(0.3, 1e-4), Unbalance(0.7, 1e-4, 1.0)])


def _peak_memory(fun: Callable[[], object]) -> int:
    """Peak traced memory [bytes] of one call (tracemalloc; NumPy reports its buffers)."""
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        base = tracemalloc.get_traced_memory()[0]
        fun()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return int(peak - base)


def import_time(runs: int = 5) -> list[float]:
    """Wall time [s] of ``import rotorlib`` in fresh interpreters (list of ``runs`` times).

    Notebook: 07_gep_response.ipynb
    """
    runs = checks.integer("runs", runs, low=1)
    code = "import time; t = time.perf_counter(); import rotorlib; print(time.perf_counter() - t)"
    out = []
    for _ in range(runs):
        res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        out.append(float(res.stdout.strip().splitlines()[-1]))
    return out


@single_threaded
def run_general(runs: int = 5, n_elements: int = 40, n_speeds: int = 1000, n_spins: int = 61, n_modes: int = 6,
                import_runs: int | None = None, memory: bool = True) -> dict[str, Any]:
    """Time today's dense paths against the banded / shift-invert ones on :func:`general_system`.

    Parameters
    ----------
    runs : int
        Timed runs per task and route [-], >= 1 (medians reported).
    n_elements : int
        Shaft elements of the rotor [-] (40: 324 DOFs).
    n_speeds : int
        Speeds of the unbalance-response grid [-] on SPEED_RANGE [rad/s].
    n_spins : int
        Spins of the Campbell diagram [-] on SPIN_RANGE [rad/s].
    n_modes : int
        Modes of the modal analysis and the Campbell diagram [-].
    import_runs : int, optional
        Fresh interpreters for the import time [-] (default ``runs``; 0 skips it).
    memory : bool
        Also measure the peak traced memory of the responses (one extra call each).

    Returns
    -------
    dict
        JSON-ready: ``settings``, ``rotor`` (DOFs, bandwidth), ``tasks`` (per task:
        ``today`` and ``new`` timing stats, ``ratio`` = median today / median new, accuracy,
        memory), ``import`` (times). SI units, times in s, memory in bytes.

    Notebook: 07_gep_response.ipynb
    """
    runs = checks.integer("runs", runs, low=1)
    n_speeds = checks.integer("n_speeds", n_speeds, low=2)
    n_spins = checks.integer("n_spins", n_spins, low=2)
    n_modes = checks.integer("n_modes", n_modes, low=1)
    import_runs = runs if import_runs is None else checks.integer("import_runs", import_runs, low=0)
    from ..response import banded_layout
    t0 = time.perf_counter()
    s = general_system(n_elements)
    omega = np.linspace(*SPEED_RANGE, n_speeds)
    spins = np.linspace(*SPIN_RANGE, n_spins)
    spin1 = 0.5 * SPIN_RANGE[1]
    res: dict[str, Any] = {"settings": {"runs": runs, "n_speeds": n_speeds, "speed_range_rad_s": list(SPEED_RANGE),
                        "n_spins": n_spins, "spin_range_rad_s": list(SPIN_RANGE), "n_modes": n_modes,
                        "modal_spin_rad_s": spin1, "timer": "time.perf_counter, in process, medians",
                        "memory": "tracemalloc peak of one call (NumPy buffers)"},
           "rotor": {"n_elements": int(s.rotor.n_elements), "n_dof": int(s.n_composed),
                     "bandwidth": int(banded_layout(s).bandwidth), "mass_kg": float(s.rotor.mass)},
           "tasks": {}}

    # ---------------------------------------------------------------- unbalance response
    def resp(method: str) -> Callable[[], Any]:
        return lambda: response_direct(s, omega, method=method)
    t_new, r_new = timed(resp("banded"), runs)
    t_old, r_old = timed(resp("dense"), runs)
    diff = float(np.max(np.abs(r_new.q - r_old.q)) / np.max(np.abs(r_old.q)))
    task: dict[str, Any] = {"label": f"unbalance response, {n_speeds} speeds (all DOFs)", "today": stats(t_old),
            "new": stats(t_new), "accuracy": {"max_rel_diff": diff}}
    if memory:
        task["today"]["peak_memory_bytes"] = _peak_memory(resp("dense"))
        task["new"]["peak_memory_bytes"] = _peak_memory(resp("banded"))
    res["tasks"]["response"] = task

    # ---------------------------------------------------------------- modal analysis, one speed
    def modes(method: str) -> Callable[[], Any]:
        return lambda: modal_analysis(s, spin1, n_modes=n_modes, method=method)
    modes("shift-invert")()                          # warm-up (layout cache, LAPACK handles)
    t_new, m_new = timed(modes("shift-invert"), runs)
    t_old, m_old = timed(modes("dense"), runs)
    res["tasks"]["modal"] = {
        "label": f"modal analysis, one speed, {n_modes} modes", "today": stats(t_old), "new": stats(t_new),
        "accuracy": {"max_rel_diff_eigenvalues": float(np.max(np.abs(m_new.eigenvalues / m_old.eigenvalues - 1))),
                     "whirl_equal": m_new.whirl == m_old.whirl}}

    # ---------------------------------------------------------------- Campbell
    def camp(method: str, track: bool) -> Callable[[], Any]:
        return lambda: campbell(s, spins, n_modes=n_modes, method=method, track=track)
    t_new, (f_new, _) = timed(camp("shift-invert", True), runs)
    t_old, (f_old, _) = timed(camp("dense", False), runs)
    same_set = float(np.max(np.abs(np.sort(f_new, axis=1) / f_old - 1)))
    f_exact, _ = campbell(s, spins, n_modes=n_modes, method="shift-invert", track=True, warm=False)
    res["tasks"]["campbell"] = {
        "label": f"Campbell, {n_spins} speeds, {n_modes} modes", "today": stats(t_old), "new": stats(t_new),
        "accuracy": {"max_rel_diff_sorted_frequencies": same_set,
                     "max_rel_diff_warm_vs_exact_tracked": float(np.max(np.abs(f_new / f_exact - 1)))},
        "note": "today: dense eig, columns sorted by frequency; new: warm-started continuation from the previous "
                "spins (rotorlib.continuation, exact shift-invert at the first spin and as fallback), tracked"}

    # ---------------------------------------------------------------- Campbell on a coarser mesh
    # (a smaller rotor must never be slower than a larger one: the warm start has no size cliff)
    s_half = general_system(max(6, n_elements // 2))

    def camp_half(method: str, track: bool, warm: bool = True) -> Callable[[], Any]:
        return lambda: campbell(s_half, spins, n_modes=n_modes, method=method, track=track, warm=warm)
    t_new, (f_new, _) = timed(camp_half("shift-invert", True), runs)
    t_old, (f_old, _) = timed(camp_half("dense", False), runs)
    _, (f_exact, _) = timed(camp_half("shift-invert", True, warm=False), 1)
    res["tasks"]["campbell_coarse"] = {
        "label": f"Campbell, {n_spins} speeds, {n_modes} modes, {s_half.rotor.n_elements} elements "
                 f"({s_half.n_composed} DOFs)", "today": stats(t_old), "new": stats(t_new),
        "accuracy": {"max_rel_diff_sorted_frequencies": float(np.max(np.abs(np.sort(f_new, axis=1) / f_old - 1))),
                     "max_rel_diff_warm_vs_exact_tracked": float(np.max(np.abs(f_new / f_exact - 1)))},
        "note": "today: dense eig, columns sorted; new: warm-started continuation (rotorlib.continuation), tracked"}

    for v in res["tasks"].values():
        v["ratio"] = v["today"]["median_s"] / v["new"]["median_s"]
        if "peak_memory_bytes" in v["new"]:
            v["memory_ratio"] = v["today"]["peak_memory_bytes"] / max(v["new"]["peak_memory_bytes"], 1)
    if import_runs:
        res["import"] = stats(import_time(import_runs))
    res["wall_time_s"] = time.perf_counter() - t0
    return res


def format_general(result: dict[str, Any]) -> str:
    """Markdown table of :func:`run_general`: today vs new, medians, ratios, memory.

    Notebook: 07_gep_response.ipynb
    """
    r = result["rotor"]
    lines = [f"General rotor: {r['n_dof']} DOFs ({r['n_elements']} elements, half bandwidth {r['bandwidth']}), "
             f"medians of {result['settings']['runs']} runs, one process.", "",
             "| task | today (dense) | new | today / new | accuracy |", "|---|---|---|---|---|"]

    for v in result["tasks"].values():
        acc = ", ".join(f"{k} {val:.1e}" if isinstance(val, float) else f"{k} {val}"
                        for k, val in v["accuracy"].items())
        old, new = format_seconds(v["today"]["median_s"]), format_seconds(v["new"]["median_s"])
        if "peak_memory_bytes" in v["new"]:
            old += f", {v['today']['peak_memory_bytes'] / 2 ** 20:.0f} MiB"
            new += f", {v['new']['peak_memory_bytes'] / 2 ** 20:.1f} MiB"
        ratio = f"{v['ratio']:.0f}x" if v["ratio"] >= 10 else f"{v['ratio']:.1f}x"
        if "memory_ratio" in v:
            ratio += f" (memory {v['memory_ratio']:.0f}x)"
        lines.append(f"| {v['label']} | {old} | {new} | {ratio} | {acc} |")
    if "import" in result:
        lines.append(f"| import rotorlib | {format_seconds(result['import']['median_s'])} | (same) | - | - |")
    return "\n".join(lines)


@register("general", order=20, help="a 324-DOF general rotor: dense paths against banded response and shift-invert modes")
def _section(options: Options) -> tuple[dict, str]:
    res = run_general(runs=min(options.runs, 3))
    return res, format_general(res)
