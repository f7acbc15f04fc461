"""Figures of the design for service (notebooks 12-13): peak over the temperature band for the
nominal and the robust optimum, the price of robustness, the Pareto fronts peak vs static sag and
the sheet strain. Each function computes what it needs with the defaults of
:mod:`rotorlib.paper.design` (or takes it as keyword arguments), returns ``(fig, axes)`` and never shows.

Notebook: 12_design_for_service.ipynb
"""
import numpy as np
from matplotlib.colors import to_rgba
from matplotlib.patches import Patch

from ...plots.common import new_figure, readable_log_ticks
from ...units import kelvin_to_celsius, m_to_mm, m_to_um
from .. import cases, design, results, stored
from . import registry
from .registry import figure

SERVICE_FIGURES = registry.SERVICE_FIGURES   #: filled by @figure(group="service") below, in definition order
MAT_COLORS = {"Butylic": "tab:green", "Neoprene": "tab:purple"}
CASE_LIST = ("didactic", "commercial")


@figure(group="service")
def service_band_sweep(sweeps=None):
    """Peak amplitude [um] against sheet temperature [degC] over the band: the 25 degC (nominal)
    optimum and the robust optimum of each material, both rotors (2 x 2 panels).

    Parameters
    ----------
    sweeps : dict, optional
        {(case, material): :func:`rotorlib.paper.design.band_sweep`}; default computed.

    Returns
    -------
    fig, axes (2, 2)

    Notebook: 12_design_for_service.ipynb
    """
    if sweeps is None:
        sweeps = {(c, m): design.band_sweep(c, m) for c in CASE_LIST for m in design.MATERIALS}
    fig, axes = new_figure(2, 2, figsize=(12.0, 7.5))
    for i, case in enumerate(CASE_LIST):
        for j, mat in enumerate(design.MATERIALS):
            ax = axes[i, j]
            s = sweeps[(case, mat)]
            T = kelvin_to_celsius(s["T_K"])
            ax.plot(T, m_to_um(s["nominal_peak_m"]), color="0.35", ls="--", lw=1.8, label="optimum at 25 °C")
            ax.plot(T, m_to_um(s["robust_peak_m"]), color=MAT_COLORS[mat], lw=2.2,
                    label="robust optimum (worst over band)")
            for key, col in (("nominal_worst", "0.35"), ("robust_worst", MAT_COLORS[mat])):
                pk, tw = s[key]
                ax.plot([float(kelvin_to_celsius(tw))], [float(m_to_um(pk))], "o", color=col, ms=7)
            ax.axvline(float(kelvin_to_celsius(s["nominal_T_K"])), color="0.6", ls=":", lw=1)
            ax.set_title(f"{case} rotor, {mat}", fontsize=10)
            ax.set_xlabel("sheet temperature [°C]")
            ax.set_ylabel("peak at the probe [µm]")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
    fig.suptitle("Design for service — peak of the unbalance response over the service band (dots: worst case)",
                 fontsize=11)
    fig.tight_layout()
    return fig, axes


@figure(group="service")
def service_price_of_robustness(rows=None):
    """Price of robustness: each material's robust and nominal optimum, at 25 degC and at its worst
    temperature in the band, as bars [um], both rotors.

    Parameters
    ----------
    rows : dict, optional
        {(case, material): :func:`rotorlib.paper.design.robust_summary`}; default computed.

    Returns
    -------
    fig, axes (2,)

    Notebook: 12_design_for_service.ipynb
    """
    if rows is None:
        rows = {(c, m): design.robust_summary(c, m) for c in CASE_LIST for m in design.MATERIALS}
    fig, axes = new_figure(1, 2, figsize=(12.0, 4.8), layout="constrained")
    w = 0.2
    for ax, case in zip(axes, CASE_LIST):
        top, bottom = 0.0, np.inf
        for j, mat in enumerate(design.MATERIALS):
            r = rows[(case, mat)]
            vals = [r["nominal_design_peak_m"], r["nominal_peak_m"], r["nominal_design_worst_peak_m"],
                    r["worst_peak_m"]]
            xs = j + w * (np.arange(4) - 1.5)
            # colour: the material; pale: the 25 degC optimum, full: the robust one; hatched: worst in band
            for x, v, a, h in zip(xs, vals, (0.35, 1.0, 0.35, 1.0), ("", "", "//", "//")):
                ax.bar(x, m_to_um(v), width=w * 0.95, color=to_rgba(MAT_COLORS[mat], a), hatch=h,
                       edgecolor="k", lw=0.5)
            top, bottom = max(top, m_to_um(max(vals))), min(bottom, m_to_um(min(vals)))
            ax.text(j, m_to_um(max(vals)) * 1.12,
                    f"at 25 °C: +{100 * (r['nominal_peak_m'] / r['nominal_design_peak_m'] - 1):.1f} %\n"
                    f"worst: {100 * (r['worst_peak_m'] / r['nominal_design_worst_peak_m'] - 1):+.1f} %",
                    ha="center", fontsize=8)
        ax.set_xticks(range(len(design.MATERIALS)), design.MATERIALS)
        ax.set_yscale("log")
        ax.set_ylim(bottom * 0.6, top * 2.2)
        readable_log_ticks(ax.yaxis)
        ax.set_ylabel("peak at the probe [µm]")
        ax.set_title(f"{case} rotor: price of robustness (robust vs 25 °C optimum)", fontsize=10)
        ax.grid(True, axis="y", which="major", alpha=0.3)
    legend = [Patch(fc=to_rgba("0.3", 0.35), ec="k", lw=0.5, label="25 °C optimum"),
              Patch(fc="0.3", ec="k", lw=0.5, label="robust (0-50 °C) optimum"),
              Patch(fc="w", ec="k", lw=0.5, label="peak at 25 °C"),
              Patch(fc="w", ec="k", lw=0.5, hatch="//", label="worst peak in the band")]
    legend += [Patch(fc=c, ec="k", lw=0.5, label=m) for m, c in MAT_COLORS.items()]
    fig.legend(handles=legend, loc="outside lower center", ncols=6, fontsize=8, frameon=False)
    fig.suptitle("Design for service — price of robustness", fontsize=11)
    return fig, axes


@figure(group="service")
def service_pareto(fronts=None):
    """Pareto fronts peak [um] against static sag [mm] (with the support's weight), both rotors;
    the commercial one also with the sheet area as a fourth variable. Markers: the paper-style
    optimum (``results.optimum(case)``, read from :func:`rotorlib.paper.stored.optimum`); line: the 1 mm
    sag limit.

    Parameters
    ----------
    fronts : dict, optional
        {(case, area): :class:`rotorlib.paper.design.ParetoFront`}; default computed
        (:func:`rotorlib.paper.design.front`).

    Returns
    -------
    fig, axes (2,)

    Notebook: 13_pareto_and_area.ipynb
    """
    keys = [("didactic", False), ("commercial", False), ("commercial", True)]
    if fronts is None:
        fronts = {k: design.front(k[0], None, k[1]) for k in keys}
    fig, axes = new_figure(1, 2, figsize=(12.0, 4.5))
    for ax, case in zip(axes, CASE_LIST):
        for (c, area), pf in fronts.items():
            if c != case:
                continue
            lab = ("sheet area A free (4th variable)" if area else
                   f"A = {results.objective(case).area:g} m² (paper design variables)")
            ax.plot(m_to_mm(pf.sag_m), m_to_um(pf.peak_m), "o-" if not area else "s-", ms=3, lw=1.3,
                    color="tab:orange" if area else "tab:blue", label=f"{lab}, {len(pf.sag_m)} optima")
        o = stored.optimum(case)            # results.optimum(case), stored: not a hybrid search per process
        sag = float(results.objective(case).static_sag(o.x))   # live, as results.optimum computes its sag_m
        ax.plot([m_to_mm(sag)], [m_to_um(o.fun)], "*", ms=12, color="k", label="paper-style optimum")
        ax.axvline(m_to_mm(results.SAG_LIMIT), color="tab:red", ls=":", label="1 mm sag")
        ax.set_xscale("log")
        ax.set_yscale("log")
        readable_log_ticks(ax.xaxis)
        readable_log_ticks(ax.yaxis)   # the peaks can span less than a decade
        ax.set_xlabel("static sag with the support's weight [mm]")
        ax.set_ylabel("peak at the probe [µm]")
        ax.set_title(f"{case} rotor: peak vs sag (Butylic, ε-constraint)", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Design for service — Pareto fronts: peak against static sag", fontsize=11)
    fig.tight_layout()
    return fig, axes


@figure(group="service")
def service_strain(strains=None):
    """Dynamic shear strain amplitude of the sheets of the paper-style optimum against speed, both
    rotors (support 1; sheet 1 solid, sheet 2 dashed), with the linear-viscoelastic limit.

    Parameters
    ----------
    strains : dict, optional
        {case: :func:`rotorlib.paper.design.sheet_strain`}; default the paper-style optima.

    Returns
    -------
    fig, axes (2,)

    Notebook: 12_design_for_service.ipynb
    """
    from ...units import rad_s_to_rpm
    if strains is None:
        strains = {c: design.sheet_strain(c, results.optimum(c).x) for c in CASE_LIST}
    fig, axes = new_figure(1, 2, figsize=(12.0, 4.2))
    for ax, case in zip(axes, CASE_LIST):
        s = strains[case]
        rpm = rad_s_to_rpm(cases.speed_grid(case))
        for j, col in enumerate(("tab:blue", "tab:orange")):
            for k, ls in enumerate(("-", "--")):
                ax.semilogy(rpm, 100 * s["strain"][:, j, k], color=col, ls=ls, lw=1.4,
                            label=f"support {j + 1}, sheet {k + 1}")
        ax.axhline(100 * s["limit"], color="tab:red", ls=":", label=f"linear limit {100 * s['limit']:.2g} %")
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("shear strain amplitude [%]")
        ax.set_title(f"{case} rotor, paper-style optimum: max {100 * s['max_strain']:.3g} % at "
                     f"{s['max_strain_rpm']:.0f} rpm", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig, axes

