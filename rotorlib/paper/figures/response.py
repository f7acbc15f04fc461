"""The paper's unbalance-response and transmissibility figures: Figs. 7, 9, 10 and 12.

Each ``figNN_*`` function computes what it needs with the paper defaults (rotorlib.paper),
accepts precomputed data as keyword arguments, returns ``(fig, ax)`` and never shows.
Speeds in rpm, amplitudes in um, phases in degrees (continuous along a curve:
:func:`rotorlib.plots.response.display_phase_deg`).

Notebooks: 07_gep_response.ipynb, 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
import numpy as np

from ...plots.common import COLORS, new_figure
from ...plots.response import COMPONENT_NAMES, amplitude_phase_plot
from ...units import m_to_mm, rad_s_to_rpm, rpm_to_rad_s
from .. import cases, results
from ..kinds import color, label
from ...response import Response, response_direct
from .registry import figure


def _design_label(x):
    return f"h1 = {m_to_mm(x[0]):.2f} mm, h2 = {m_to_mm(x[1]):.2f} mm, m = {x[2]:.2f} kg"


# ------------------------------------------------------------------------------ Fig. 7
@figure
def fig07_dof_vs_gep(dof=None, gep=None, design=None, component=1):
    """Fig. 7: unbalance response at 0.4 m, DOF addition (direct) vs exact GEP (LowRankGEP).

    Didactic rotor on two VE supports of the paper-style optimum design (or ``design``),
    0-15000 rpm. The GEP curve carries markers so both curves stay visible on top of each other.

    Parameters
    ----------
    dof, gep : Response, optional
        Precomputed probe responses (nf, 2) [m]: DOF addition (Eq. 25) and GEP (Eq. 29-36).
    design : sequence, optional
        (h1 [m], h2 [m], m [kg]); default the paper-style optimum ``results.optimum('didactic')``.
    component : {0, 1}
        0: x (u), 1: z (w) (for forward whirl |u| = |w|).

    Notebook: 07_gep_response.ipynb
    """
    if design is None:
        design = tuple(results.optimum("didactic").x)
    design = tuple(float(v) for v in design)
    if dof is None:
        s = cases.system("didactic", "ve", design=design)
        dof = response_direct(s, cases.speed_grid("didactic"), probe=cases.probe("didactic"))
    if gep is None:
        gep = results.probe_response("didactic", "ve", design)
    curves = [("DOF addition (Eq. 25)", dof, dict(color=COLORS["dof"], lw=2.0)),
              ("GEP (Eq. 29-36, exact low rank)", gep,
               dict(color=COLORS["gep"], ls="none", marker="o", ms=4, mfc="none", markevery=20))]
    fig, ax = amplitude_phase_plot(curves, component,
                                   title=f"Fig. 7 — didactic rotor, VE supports, probe 0.4 m, {COMPONENT_NAMES[component]}\n"
                                         f"(optimised design: {_design_label(design)})", min_um=1e-1)
    return fig, ax


# ------------------------------------------------------------------------------ Fig. 9
KINDS_DIDACTIC = ("roller", "roller_sheet", "ve")


def _didactic_cases(given, design, compute, *args):
    """(design, {kind: result}) for the three didactic supports: the given results, the rest
    computed by ``compute(case, kind, design or None, *args)``; design defaults to the optimum."""
    if design is None:
        design = tuple(results.optimum("didactic").x)
    design = tuple(float(v) for v in design)
    out = dict(given or {})
    for k in KINDS_DIDACTIC:
        if k not in out:
            out[k] = compute("didactic", k, design if k == "ve" else None, *args)
    return design, out


@figure
def fig09_bearing_comparison(responses=None, design=None, component=1):
    """Fig. 9: unbalance response at 0.4 m for the roller bearing, the roller bearing in a VE
    sheet and the optimised VE support (didactic rotor, 0-15000 rpm).

    Parameters
    ----------
    responses : dict, optional
        {'roller' | 'roller_sheet' | 've': Response (nf, 2)} precomputed probe responses [m].
    design : sequence, optional
        VE support (h1 [m], h2 [m], m [kg]); default the paper-style optimum.
    component : {0, 1}

    Notebook: 08_optimization.ipynb
    """
    design, responses = _didactic_cases(responses, design, results.probe_response)
    curves = [(label(k) + (" (optimised)" if k == "ve" else ""), responses[k], dict(color=color(k), lw=1.8))
              for k in KINDS_DIDACTIC]
    return amplitude_phase_plot(curves, component,
                                title=f"Fig. 9 — didactic rotor, probe 0.4 m, {COMPONENT_NAMES[component]}", min_um=1e-1)


# ------------------------------------------------------------------------------ Fig. 10
@figure
def fig10_transmissibility(transmissibilities=None, omega=None, design=None, direction="z"):
    """Fig. 10: transmitted / applied force at both supports, same three cases as Fig. 9.

    Definition (data/README.md, "Transmissibility"): |F_T,j| / |sum_k m_k e_k Omega^2 e^{i phi_k}|,
    F_T,j the force into the frame at support j. As in the paper, one legend entry per case
    ("Transmissibility 1 and 2"); the two supports are told apart by line style (solid:
    support 1, dashed: support 2, stated in a note). The amplitude axis spans whole decades
    around the data (the paper's axis starts at 1e-1; our VE support transmits less than that).

    Parameters
    ----------
    transmissibilities : dict, optional
        {'roller' | 'roller_sheet' | 've': array (nf, 2)} precomputed [-].
    omega : array_like, optional
        Their speed grid [rad/s] (default the didactic grid).
    design : sequence, optional
        VE support (h1 [m], h2 [m], m [kg]); default the paper-style optimum.
    direction : {'x', 'z'}

    Notebook: 08_optimization.ipynb
    """
    design, tr = _didactic_cases(transmissibilities, design, results.case_transmissibility, direction)
    rpm = rad_s_to_rpm(cases.speed_grid("didactic") if omega is None else omega)
    positions = cases.support_positions("didactic")
    fig, ax = new_figure()
    for k in KINDS_DIDACTIC:
        for j, ls in enumerate(("-", "--")):
            ax.plot(rpm, tr[k][:, j], color=color(k), ls=ls, lw=1.6,
                    label=f"Transmissibility 1 and 2 - {label(k)}" if j == 0 else None)
    ax.set_yscale("log")
    lo = min(float(np.min(tr[k])) for k in KINDS_DIDACTIC)
    hi = max(float(np.max(tr[k])) for k in KINDS_DIDACTIC)
    ax.set_ylim(10.0 ** np.floor(np.log10(lo)), 10.0 ** np.ceil(np.log10(hi)))
    ax.set_xlim(0.0, float(rpm[-1]))
    ax.set_xlabel("Frequency [rpm]")
    ax.set_ylabel("Transmitted force / applied force [-]")
    ax.set_title(f"Fig. 10 — didactic rotor, transmissibility ({direction})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    ax.text(0.01, 0.02, f"solid: support 1 ({positions[0]:g} m)   dashed: support 2 ({positions[1]:g} m)",
            transform=ax.transAxes, fontsize=8, color="0.25", ha="left", va="bottom",
            bbox=dict(fc="w", ec="none", alpha=0.8, pad=1.5))
    return fig, ax


# ------------------------------------------------------------------------------ Fig. 12
def _split_at(resp, rpm):
    """(part up to rpm, part from rpm) of a Response [rpm edge unit]; the two share the point at rpm
    (linear interpolation of the phasors), so the solid and dashed parts join."""
    w0 = float(rpm_to_rad_s(rpm))
    i = int(np.searchsorted(resp.omega, w0))
    if i == 0 or i >= len(resp.omega):
        return resp, None
    t = (w0 - resp.omega[i - 1]) / (resp.omega[i] - resp.omega[i - 1])
    q0 = resp.q[i - 1] + t * (resp.q[i] - resp.q[i - 1])
    below = Response(np.append(resp.omega[:i], w0), np.vstack([resp.q[:i], q0]), resp.dofs)
    above = Response(np.insert(resp.omega[i:], 0, w0), np.vstack([q0, resp.q[i:]]), resp.dofs)
    return below, above


FIG12_MAX_RPM = 12000.0  #: right end of Fig. 12's speed axis [rpm]: past the journal bearing's onset (9996 rpm)


def _beyond_grid(kind, design, max_rpm):
    """Probe response of a commercial case from the end of its speed grid to ``max_rpm`` [rpm], same
    speed step, by direct DOF addition (:func:`rotorlib.response_direct`); None if the grid reaches it."""
    grid = cases.speed_grid("commercial")
    step = grid[1] - grid[0]
    omega = np.arange(grid[-1] + step, float(rpm_to_rad_s(max_rpm)) + 0.5 * step, step)
    if not len(omega):
        return None
    s = cases.system("commercial", kind, design=design if kind == "ve" else None)
    return response_direct(s, omega, probe=cases.probe("commercial"))


def _joined(a, b):
    """Response ``a`` followed by ``b`` (same DOFs; b's speeds above a's)."""
    return a if b is None else Response(np.concatenate([a.omega, b.omega]), np.vstack([a.q, b.q]), a.dofs)


def _fig12(component, responses, design, panel, onset_rpm=None, max_rpm=FIG12_MAX_RPM):
    if design is None:
        design = tuple(results.optimum("commercial").x)
    design = tuple(float(v) for v in design)
    responses = dict(responses or {})
    for kind in ("journal", "ve"):   # the paper's grid ends at 10 000 rpm: extend it to show the onset
        if kind not in responses:
            base = results.probe_response("commercial", kind, design if kind == "ve" else None)
            responses[kind] = _joined(base, _beyond_grid(kind, design, max_rpm))
    if onset_rpm is None:
        from ..stability_maps import onset_rpm as _onset
        onset_rpm = _onset("commercial", "journal")
    journal, beyond = responses["journal"], None
    if onset_rpm is not None and onset_rpm is not False:
        journal, beyond = _split_at(responses["journal"], onset_rpm)
    jstyle = dict(color=color("journal"), lw=1.8)
    curves = [("VE support (optimised)", responses["ve"], dict(color=color("ve"), lw=1.8)),
              (label("journal"), journal, jstyle)]
    if beyond is not None:
        curves.append(("... beyond the oil-whip onset (unstable: formal steady state)", beyond,
                       dict(jstyle, ls="--", lw=1.4)))
    fig, (a, p) = amplitude_phase_plot(
        curves, component, title=f"Fig. 12{panel} — commercial rotor, probe 0.86 m, {COMPONENT_NAMES[component]}\n"
                                 f"(VE design: {_design_label(design)})", min_um=1e-2)
    right = float(rad_s_to_rpm(max(r.omega[-1] for r in responses.values())))
    p.set_xlim(0.0, right)
    if onset_rpm is not None and onset_rpm is not False and onset_rpm < right:
        for x in (a, p):
            x.axvline(onset_rpm, color="k", ls=":", lw=1.0,
                      label=f"journal onset of instability {onset_rpm:.0f} rpm" if x is a else None)
    # legend entries only for what the axes show (a curve beyond the onset, the onset line)
    handles = [(h, lab) for h, lab in zip(*a.get_legend_handles_labels())
               if not hasattr(h, "get_xdata") or np.any(np.asarray(h.get_xdata(), dtype=float) < right)]
    a.legend(*zip(*handles), loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2, fontsize=8, frameon=False)
    a.set_title(a.get_title(), pad=30)
    return fig, (a, p)


@figure
def fig12a_commercial_z(responses=None, design=None, onset_rpm=None):
    """Fig. 12 (a): commercial rotor, z (w) at 0.86 m: short journal bearing vs the optimised VE
    support, amplitude [um] and phase [deg], 0-12000 rpm (``FIG12_MAX_RPM``: the paper's
    0-10000 rpm grid, extended past the journal bearing's onset by direct DOF addition). The
    journal-bearing curve is dashed beyond its onset of instability (a vertical dotted line), where
    the linear steady state is formal: the rotor would not settle into it. The legend lists only
    what the axes show.

    Parameters
    ----------
    responses : dict, optional
        {'journal' | 've': Response (nf, 2)} precomputed probe responses [m] (the axis ends at
        their last speed; a case not given is computed to ``FIG12_MAX_RPM``).
    design : sequence, optional
        VE support (h1 [m], h2 [m], m [kg]); default the paper-style optimum.
    onset_rpm : float or False, optional
        Journal-bearing onset of instability [rpm]; default from
        :func:`rotorlib.paper.stability_maps.onset_rpm`; False: not marked.

    Notebook: 09_commercial_rotor.ipynb
    """
    return _fig12(1, responses, design, "a", onset_rpm)


@figure
def fig12b_commercial_x(responses=None, design=None, onset_rpm=None):
    """Fig. 12 (b): as :func:`fig12a_commercial_z` for x (u).

    Notebook: 09_commercial_rotor.ipynb
    """
    return _fig12(0, responses, design, "b", onset_rpm)
