"""Interactive explorer of the VE support design: thin ipywidgets wrappers over pure functions.

* :func:`explorer_state` -- pure computation (no plotting, no widgets): the unbalance response
  at the probe over the whole 1000-speed grid, the transmissibility of both supports, the peak
  and the static sag for a design (h1 [mm], h2 [mm], m [kg]) at a sheet temperature [degC]
  and material;
* :func:`explorer` -- the live UI: one figure on an ipympl canvas kept for the life of the UI
  (only the artists' data change; most updates redraw only the curves over a kept background),
  a slider paired with a validated text box per number, a material menu, a readout and a
  message line;
* :func:`time_update` -- median computation time of one update [s]; :func:`time_redraw` --
  median in-kernel time to update the artists, render and encode the changed pixels [s].
  (The browser's share is measured by ``tests/test_browser.py``, :mod:`rotorlib.paper.bench.browser`.)

Units are converted here, at the edge (:mod:`rotorlib.units`): the widgets speak mm, kg, degC,
rpm and um; everything below is SI. One :class:`~rotorlib.paper.objective.SupportObjective`
per case holds the primary-system solver (exact low-rank GEP); a temperature or material
change only re-evaluates G(Omega, T) on the grid (:meth:`SupportObjective.at`, cached), the
transmissibility of the isotropic VE chain has a closed form (:func:`ve_transmissibility`), so
an update's computation costs well under a millisecond.

The sheet temperature is limited to the material's stated validity range
(:meth:`rotorlib.viscoelastic.FractionalMaterial.validity_range`; an assumption, row
``common,vem_validity`` of ``data/assumptions.csv``), not merely kept above the WLF singularity.

Why the UI holds no ``ipywidgets.Output``: nbclient (nbmake, nbconvert, voila) mimics an Output
widget by sending ``comm_msg`` updates on the shell channel while it waits for the cell's
``execute_reply`` there; jupyter_client sends through a blocking shadow of the asyncio socket,
which can swallow the socket's edge-triggered wake-up, so nbclient then sleeps until its cell
timeout although the reply has arrived. Messages therefore go to an ``HTML`` widget and the plot
is an ipympl canvas.

Notebook: 10_explorer.ipynb
"""
import html
import statistics
import time
import traceback
from functools import lru_cache
from typing import Any

import numpy as np

from .. import checks
from ..viscoelastic import TABLE4_MATERIALS, load_table4
from ..units import celsius_to_kelvin, kelvin_to_celsius, m_to_mm, m_to_um, mm_to_m, rad_s_to_rpm
from . import cases, results, stored
from .figures.explorer import ExplorerFigure, live_figure, plot_explorer, plot_temperature_sweep  # noqa: F401

MATERIALS = TABLE4_MATERIALS  #: Table 4 materials offered by the explorer
#: where the temperature range comes from (shown next to the T control)
VALIDITY_SOURCE = "assumed: data/assumptions.csv, row common,vem_validity"
BAND_C = (0.0, 50.0)  #: degC, the service band of the robust objective (the band readout line)
CONTROLS = ("h1", "h2", "m", "T", "material")  #: the explorer's controls, in display order


@lru_cache(maxsize=None)
def _materials():
    return load_table4()


_USER_MATERIALS: dict[str, Any] = {}   #: materials added to the menu by :func:`register_material` (e.g. fitted from DMA data)


def register_material(mat):
    """Add a material of your own (e.g. ``fit_fractional_material(...).material``) to the explorer's
    menu under its name; returns the name. Its validity range limits the T control, and the band
    readout covers the part of 0-50 degC inside it.

    Examples
    --------
    >>> from rotorlib.viscoelastic import material_example
    >>> from dataclasses import replace
    >>> register_material(replace(material_example(), name="my rubber"))
    'my rubber'
    >>> "my rubber" in material_names()
    True
    >>> del _USER_MATERIALS["my rubber"]          # (keep the doctest's menu entry out of other tests)

    Notebook: 17_your_material.ipynb
    """
    from ..viscoelastic import FractionalMaterial
    checks.instance("material", mat, FractionalMaterial)
    if mat.name in MATERIALS:
        checks.fail("material.name", None, f"differ from the Table 4 names {MATERIALS}", repr(mat.name))
    _USER_MATERIALS[mat.name] = mat
    return mat.name


def material_names():
    """The explorer's menu: the Table 4 materials, then the registered ones.

    >>> material_names()[:2]
    ['Butylic', 'Neoprene']

    Notebook: 17_your_material.ipynb
    """
    return list(MATERIALS) + [k for k in _USER_MATERIALS if k not in MATERIALS]


def material(name):
    """The Table 4 material called ``name`` ('Butylic' or 'Neoprene'), or one added by
    :func:`register_material`.

    Notebook: 10_explorer.ipynb
    """
    if name in _USER_MATERIALS:
        return _USER_MATERIALS[name]
    mats = _materials()
    checks.member("material_name", name, mats, what=repr(sorted(mats)))
    return mats[name]


def temperature_range_c(material_name):
    """(lowest, highest) sheet temperature [degC] the explorer accepts for a material: the stated
    validity range of its Table 4 fit (:meth:`FractionalMaterial.validity_range`; source
    :data:`VALIDITY_SOURCE`).

    Notebook: 10_explorer.ipynb
    """
    lo, hi = material(material_name).validity_range()
    return float(np.round(kelvin_to_celsius(lo), 9)), float(np.round(kelvin_to_celsius(hi), 9))


def validity_note():
    """The reason given in data/assumptions.csv for the temperature range (row common,vem_validity).

    Notebook: 10_explorer.ipynb
    """
    return cases.assumptions()[("common", "vem_validity")][2]


def design_bounds_display(case):
    """Design bounds in the explorer's units: {'h1_mm': (lo, hi), 'h2_mm': (lo, hi), 'm_kg': (lo, hi)}.

    Notebook: 10_explorer.ipynb
    """
    (h1lo, h1hi), (h2lo, h2hi), (mlo, mhi) = cases.design_bounds(case)
    return {"h1_mm": (float(m_to_mm(h1lo)), float(m_to_mm(h1hi))),
            "h2_mm": (float(m_to_mm(h2lo)), float(m_to_mm(h2hi))),
            "m_kg": (float(mlo), float(mhi))}


def check_temperature_c(T_C, material_name):
    """T [degC] as float; ValueError outside the material's validity range (message names the range
    and its source).

    Notebook: 10_explorer.ipynb
    """
    T = float(checks.finite("T", T_C, "degC"))
    lo, hi = temperature_range_c(material_name)
    if not lo <= T <= hi:
        checks.fail("T", "degC", f"be in [{lo:g}, {hi:g}] for {material_name}, the stated validity range of "
                    f"its Table 4 fit ({VALIDITY_SOURCE})", repr(T))
    return T


def check_inputs(h1_mm, h2_mm, m_kg, T_C, material_name, case):
    """Validate explorer inputs: returns (h1 [mm], h2 [mm], m [kg], T [degC]) as floats.

    Raises ValueError naming the parameter, its unit and its range (design bounds of the case;
    the material's validity range for T).

    Notebook: 10_explorer.ipynb
    """
    checks.member("case", case, cases.CASES)
    b = design_bounds_display(case)
    h1 = checks.in_range("h1", h1_mm, "mm", *b["h1_mm"], low_open=False, high_open=False)
    h2 = checks.in_range("h2", h2_mm, "mm", *b["h2_mm"], low_open=False, high_open=False)
    m = checks.in_range("m", m_kg, "kg", *b["m_kg"], low_open=False, high_open=False)
    material(material_name)
    return h1, h2, m, check_temperature_c(T_C, material_name)


def _objective(case, material_name, T_K):
    """The objective of a case at a material and sheet temperature [K], for the explorer.

    The case's default objective comes from the workbook's cache (``results.objective(case)``);
    variants are its :meth:`SupportObjective.at` (shared primary-system solver, only G(Omega, T)
    recomputed), kept in :func:`_variant` -- ``results.objective(case, material, T)`` builds the same
    object but re-reads Table 4 from disk for each new temperature (10+ ms a slider step).
    """
    base = results.objective(case)
    if not getattr(base, "_rotorlib_explorer_warm", False):
        # static_sag caches its design-independent weight share on the instance and .at() copies it:
        # computing it once here spares every variant the static FE solve (55 ms, commercial rotor)
        base.static_sag(base.bounds.mean(axis=1))
        base._rotorlib_explorer_warm = True
    if material_name == base.material.name and T_K == round(base.temperature, 9):
        return base
    return _variant(case, material_name, T_K)


@lru_cache(maxsize=1024)
def _variant(case, material_name, T_K):
    return results.objective(case).at(T_K, material(material_name))


def explorer_state(h1_mm, h2_mm, m_kg, T_C, material_name="Butylic", case="didactic"):
    """Everything the explorer shows for one design, as arrays (pure: no plotting).

    Parameters
    ----------
    h1_mm, h2_mm : float
        Sheet thicknesses [mm], inside the case's design bounds.
    m_kg : float
        Tuning mass [kg], inside the case's design bounds.
    T_C : float
        Sheet temperature [degC], in :func:`temperature_range_c` (the material's validity range).
    material_name : {'Butylic', 'Neoprene'}
    case : {'didactic', 'commercial'}

    Returns
    -------
    dict
        ``speeds_rpm`` (nf,), ``amplitude_um`` (nf,) (the larger of |u| and |w| at the probe,
        the quantity of Eq. (39)), ``amplitude_x_um``, ``amplitude_z_um`` (nf,),
        ``transmissibility`` (nf, 2) (supports 1, 2; z), ``peak_um``, ``peak_rpm``,
        ``transmissibility_peak`` (2,), ``static_sag_mm`` (the objective's ``static_sag``: the
        larger of the two supports), and the inputs (``h1_mm``, ``h2_mm``, ``m_kg``, ``T_C``,
        ``material``, ``case``, ``probe_m``).

    Raises
    ------
    ValueError
        For a value outside its range (message names the parameter, unit and range).

    Notebook: 10_explorer.ipynb
    """
    h1, h2, m, T = check_inputs(h1_mm, h2_mm, m_kg, T_C, material_name, case)
    T_K = round(float(celsius_to_kelvin(T)), 9)
    f = _objective(case, material_name, T_K)
    x = np.array([float(mm_to_m(h1)), float(mm_to_m(h2)), m])
    q, xU = f.response(x)
    tr = ve_transmissibility(f, x, xU)
    amp = np.abs(q)
    if not (np.all(np.isfinite(amp)) and np.all(np.isfinite(tr))):
        checks.error(f"the response is not finite for h1 = {h1} mm, h2 = {h2} mm, m = {m} kg, T = {T} degC, "
                     f"{material_name}")
    a = amp.max(axis=1)
    i = int(np.argmax(a))
    rpm = rad_s_to_rpm(f.omega)
    return {"case": case, "material": material_name, "h1_mm": h1, "h2_mm": h2, "m_kg": m, "T_C": T,
            "probe_m": cases.probe(case),
            "speeds_rpm": rpm, "amplitude_um": m_to_um(a),
            "amplitude_x_um": m_to_um(amp[:, 0]), "amplitude_z_um": m_to_um(amp[:, 1]),
            "transmissibility": tr, "peak_um": float(m_to_um(a[i])), "peak_rpm": float(rpm[i]),
            "transmissibility_peak": tr.max(axis=0), "static_sag_mm": float(m_to_mm(f.static_sag(x)))}


def _applied_force(f):
    """|sum m_k e_k e^{i phi_k}| Omega^2 on the objective's grid [N] (design-independent, cached on f)."""
    a = f.__dict__.get("_rotorlib_explorer_applied")
    if a is None:
        a = f.__dict__["_rotorlib_explorer_applied"] = f.system.applied_force_magnitude(f.omega)
    return a


def ve_transmissibility(f, x, xU):
    """Transmissibility (nf, 2) in z of the two VE supports of design x, in closed form.

    The VE support of Fig. 1 is an isotropic chain -- bearing k_b(Omega), shell mass m_bs,
    sheet 1 (k_1 = G(Omega, T) A / h_1), tuning mass m, sheet 2 (k_2 = G A / h_2), frame -- so
    its 2x2 recursion (:meth:`rotorlib.supports.ChainSupport.frame_force`) is scalar per
    direction: with d_m = k_1 + k_2 - Omega^2 m and d_s = k_b + k_1 - Omega^2 m_bs - k_1^2 / d_m,
    the shell moves x_s = k_b x_U / d_s, the tuning mass x_m = k_1 x_s / d_m, and the frame takes
    F_T = k_2 x_m. Transmissibility = |F_T,z| / |sum m_k e_k Omega^2 e^{i phi_k}|, as
    :func:`rotorlib.response.transmissibility` (``tests/test_widgets.py`` checks the two agree).

    Parameters
    ----------
    f : SupportObjective
        The objective (case, temperature, material) of the explorer state.
    x : array_like (3,)
        Design (h1 [m], h2 [m], m [kg]).
    xU : ndarray (nf, 4)
        Support-node motion [m] (u, w of support 1, then support 2) from ``f.response(x)``.

    Returns
    -------
    ndarray (nf, 2)

    Notebook: 10_explorer.ipynb
    """
    h1, h2, m = (float(v) for v in f.check_design(x))
    k1, k2 = f.GA / h1, f.GA / h2
    d_m = k1 + k2 - f.w2 * m
    d_s = f.kb + k1 - f.w2 * f.shell_mass - k1 * k1 / d_m
    gain = k2 * (k1 / d_m) * (f.kb / d_s)                 # F_T / x_U, (nf,)
    return np.abs(gain[:, None] * xU[:, 1::2]) / _applied_force(f)[:, None]


def reference_state(case="didactic"):
    """The explorer state of the paper-style optimum (``results.optimum(case)``, default 25 degC, Butylic;
    its design read from :func:`rotorlib.paper.stored.optimum`, not searched again in every process).

    Notebook: 10_explorer.ipynb
    """
    x = stored.optimum(case).x
    b = design_bounds_display(case)
    clip = lambda v, k: float(np.clip(v, *b[k]))  # noqa: E731 - the optimum sits on the bounds to rounding
    return explorer_state(clip(m_to_mm(x[0]), "h1_mm"), clip(m_to_mm(x[1]), "h2_mm"), clip(x[2], "m_kg"),
                          float(kelvin_to_celsius(cases.temperature())), cases.sheet_material(case).name, case)


def parse_number(name, unit, text):
    """A number typed into a text box, as float; ValueError in the house style for anything else.

    Parameters
    ----------
    name : str
        The control's name (in the message).
    unit : str
        Its unit, e.g. 'mm', 'kg', 'degC' (in the message; no conversion).
    text : str or float
        What was typed.

    Notebook: 10_explorer.ipynb
    """
    if isinstance(text, str):
        try:
            return float(text.strip())
        except ValueError:
            pass
        checks.fail(name, unit, "be a real number", repr(text))
    return float(checks.finite(name, text, unit))


def readout_html(state, reference, compute_ms=None, band=None):
    """The explorer's readout for a state, as HTML: what each number is and where it is measured.

    Parameters
    ----------
    state, reference : dict
        Explorer states (the design shown and the paper-style optimum).
    compute_ms : float, optional
        Kernel time of the computation [ms] (response on the grid, transmissibility, sag).
    band : tuple, optional
        (worst peak [um], at T [degC]) over :data:`BAND_C` from the robust objective; the line is
        left out when None.

    Notebook: 10_explorer.ipynb
    """
    red = 100.0 * (1.0 - state["peak_um"] / reference["peak_um"])
    nf = len(state["speeds_rpm"])
    trp = state["transmissibility_peak"]
    rows = [
        ("peak displacement amplitude", f"{state['peak_um']:.3g} µm at {state['peak_rpm']:.0f} rpm "
         f"(largest of |u|, |w| at {state['probe_m']:.2f} m over {nf} speeds, "
         f"{state['speeds_rpm'][0]:.0f}–{state['speeds_rpm'][-1]:.0f} rpm; "
         + (f"{'+' if red < 0 else '−'}{abs(red):.1f} % vs the paper-style optimum, {reference['peak_um']:.3g} µm)"
            if abs(red) >= 0.05 else f"the paper-style optimum's, {reference['peak_um']:.3g} µm)")),
        ("static sag (support weight included)", f"{state['static_sag_mm']:.2f} mm (the larger of the two supports)"),
        ("max transmissibility", f"{trp[0]:.3g} (support 1), {trp[1]:.3g} (support 2): transmitted / applied "
         "force in z, maximum over the speed grid"),
    ]
    if band is not None:
        rows.append((f"worst peak over the {BAND_C[0]:.0f}–{BAND_C[1]:.0f} °C band",
                     f"{band[0]:.3g} µm at {band[1]:.0f} °C"))
    if compute_ms is not None:
        rows.append(("computed in", f"{compute_ms:.1f} ms in the kernel (response, transmissibility and sag on "
                     "the grid; drawing and the transfer to the browser come on top)"))
    cells = "".join(f"<tr><td style='padding:0 1em 0 0;white-space:nowrap'><b>{k}</b></td>"
                    f"<td style='padding:0'>{html.escape(v)}</td></tr>" for k, v in rows)
    return f"<table style='font-size:90%;line-height:1.35'>{cells}</table>"


def band_peak(state):
    """Worst peak [um] of the state's design over the 0-50 degC service band, and where [degC].

    The sheet temperature control does not enter: the band is the robust objective's
    (:func:`rotorlib.paper.design.band_worst`, about 1 ms), for the state's material.

    Notebook: 12_design_for_service.ipynb
    """
    from . import design
    x = (mm_to_m(state["h1_mm"]), mm_to_m(state["h2_mm"]), state["m_kg"])
    band_K = tuple(celsius_to_kelvin(t) for t in BAND_C)
    if state["material"] in _USER_MATERIALS:      # a registered material: the band inside its validity range
        mat = _USER_MATERIALS[state["material"]]
        lo, hi = mat.validity_range()
        band_K = (max(band_K[0], lo), min(band_K[1], hi))
        F = design.BandObjective(results.objective(state["case"]).at(None, mat), band_K)
        peak, T = F.worst(np.asarray(x, dtype=float))
        return float(m_to_um(np.ravel(peak)[0])), float(kelvin_to_celsius(np.ravel(T)[0]))
    peak, T = design.band_worst(state["case"], x, state["material"], band_K)
    return float(m_to_um(np.ravel(peak)[0])), float(kelvin_to_celsius(np.ravel(T)[0]))


def explorer(case="didactic", band_peak=band_peak, material=None):
    """The live explorer: h1, h2 [mm], m [kg], T [degC] and the sheet material.

    Each number has a slider (inside the case's design bounds; T inside the material's validity
    range, whose source is shown) and a text box beside it: a typed value outside the range or
    not a number is refused -- nothing is redrawn, the box goes back to the value in use (so boxes
    and plot always agree), and a line under the controls, one per refused box, says why; that
    message area has a fixed height, so the plot never moves. A slider updates on release
    (``continuous_update=False``), a text box on Enter or leaving it.

    The plot is one matplotlib figure on an ipympl canvas, kept for the life of the UI: an
    update sets the artists' data (and the axis limits, when the curves leave them), renders
    into the canvas buffer -- only the curves over a kept background unless a limit changed
    (:meth:`ExplorerFigure.render`) -- and sends the changed pixels (``canvas.blit()``; going
    through ``draw_idle`` would add a browser round trip and a full redraw per move). The
    paper-style optimum is drawn for reference. Displayed, the UI also emits a still of its
    figure with a one-line hint that the controls need a live kernel: static renderings (nbconvert
    HTML) and a notebook reopened after JupyterLab saved its outputs show it (and CSS hides the dead
    widget view there); JupyterLab and voila hide the still once the live canvas renders.
    :meth:`display_live` shows the widget alone (the dashboard, ``rotorlib.paper.dashboard``).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    band_peak : callable or None, optional
        ``band_peak(state) -> (peak [um], T [degC])``: the worst peak over the 0-50 degC band
        (robust objective), shown as a readout line; default :func:`band_peak`; None: no line.
    material : FractionalMaterial, optional
        A material of your own added to the menu (:func:`register_material`), e.g. fitted from DMA data.

    Returns
    -------
    ExplorerUI (an ipywidgets.VBox)
        ``.state`` the last state shown; ``.rejection`` the message of the last rejected input
        (None after an accepted one); ``.rejections`` {control: message} of the boxes whose last
        typed value was refused (cleared when that control takes a value); ``.last_error`` the last
        exception raised inside a callback (never cleared: any one is a bug) with ``.last_traceback``;
        ``.errors`` all of them;
        ``.set(name, value)`` acts as a user typing ``value`` into a control.

    Notebook: 10_explorer.ipynb
    """
    if material is not None:
        register_material(material)
    return _ui_class()(case, band_peak=band_peak)


#: the message area: one fixed line per number control, so a message never moves what is below
_MESSAGE_STYLE = "color:#b00;font-size:85%;line-height:1.35;height:5.4em;overflow:hidden"
#: where the live canvas renders, the still is hidden; where it cannot (a notebook reopened after
#: JupyterLab saved its outputs: no widget model any more), the dead widget view -- "Loading widget..."
#: or "Error displaying widget: model not found", an output marked jupyter-widgets (JupyterLab 4.7) or
#: by the widget mime type -- is hidden and the still shows instead
_WIDGET_VIEW = (".jp-OutputArea-child:has(> .jp-OutputArea-output.jupyter-widgets, "
                "> .jp-OutputArea-output[data-mime-type='application/vnd.jupyter.widget-view+json'])")
_STILL_CSS = ("<style>.jp-OutputArea:has(.jupyter-matplotlib) .rotorlib-explorer-still, "
              ".output_area:has(.jupyter-matplotlib) .rotorlib-explorer-still {display: none} "
              f".jp-OutputArea:has(.rotorlib-explorer-still):not(:has(.jupyter-matplotlib)) "
              f"{_WIDGET_VIEW}:not(:has(.widget-box)) {{display: none}}</style>")
#: shown in the message area while no typed value is refused
TYPING_HINT = ("Type a value into a box and press Enter; a value outside its range is refused here, one line "
               "per box, and the box goes back to the value in use.")
#: the one-line hint above the still
STILL_HINT = ("Still image of the {case} explorer: its sliders need a running kernel (Run ▸ Run All Cells, or "
              "python -m rotorlib.paper.dashboard).")


def still_html(fig, note):
    """HTML of a figure as an embedded PNG with a note above it, hidden by CSS wherever a live
    ipympl canvas renders in the same output area (JupyterLab, voila) -- the static-HTML
    stand-in for the explorer.

    Notebook: 10_explorer.ipynb
    """
    import base64
    import io
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return (f"{_STILL_CSS}<div class='rotorlib-explorer-still'><p style='margin:0 0 4px 0'><i>{html.escape(note)}</i></p>"
            f"<img src='data:image/png;base64,{data}' style='max-width:100%'/></div>")


def _make_ui_class():
    import ipywidgets as w
    from IPython.display import HTML, display

    class ExplorerUI(w.VBox):
        """See :func:`explorer`."""

        def __init__(self, case="didactic", band_peak=None):
            checks.member("case", case, cases.CASES)
            self.case, self.band_peak = case, band_peak
            self.state, self.rejection, self.errors, self.rejections = None, None, [], {}
            self.compute_ms, self.last_render = None, None
            self.reference = r = reference_state(case)
            b = design_bounds_display(case)
            lo, hi = temperature_range_c(r["material"])
            mstep = 0.1 if b["m_kg"][1] <= 50 else 1.0
            self.spec = {"h1": ("mm", b["h1_mm"], 0.1, ".1f"), "h2": ("mm", b["h2_mm"], 0.1, ".1f"),
                         "m": ("kg", b["m_kg"], mstep, ".1f"), "T": ("degC", (lo, hi), 1.0, ".0f")}
            start = {"h1": r["h1_mm"], "h2": r["h2_mm"], "m": r["m_kg"], "T": r["T_C"]}
            self.sliders, self.boxes = {}, {}
            rows = []
            for name, (unit, (vlo, vhi), step, fmt) in self.spec.items():
                label = f"{name} [{'°C' if unit == 'degC' else unit}]"
                s = w.FloatSlider(value=start[name], min=vlo, max=vhi, step=step, description=label, readout=False,
                                  continuous_update=False, style={"description_width": "60px"},
                                  layout=w.Layout(width="280px"))
                t = w.Text(value=format(start[name], fmt), continuous_update=False, layout=w.Layout(width="70px"),
                           tooltip=f"type a value in [{vlo:g}, {vhi:g}] {unit} and press Enter")
                s.observe(self._guard(self._on_slider, name), names="value")
                t.observe(self._guard(self._on_box, name), names="value")
                s.add_class(f"rotorlib-{name}-slider")
                t.add_class(f"rotorlib-{name}-box")
                self.sliders[name], self.boxes[name] = s, t
                shown_unit = "°C" if unit == "degC" else unit
                rows.append(w.HBox([s, t, w.HTML(f"<span style='font-size:85%;white-space:nowrap'>&nbsp;{vlo:g} … "
                                                 f"{vhi:g} {shown_unit}</span>")]))
            self.h1, self.h2, self.m, self.T = (self.sliders[k] for k in ("h1", "h2", "m", "T"))
            self.material = w.Dropdown(options=material_names(), value=r["material"], description="material",
                                       style={"description_width": "60px"}, layout=w.Layout(width="220px"))
            self.material.add_class("rotorlib-material")
            self.material.observe(self._guard(self._on_material, "material"), names="value")
            self.t_source = w.HTML(layout=w.Layout(width="360px"))
            self.message = w.HTML(f"<div style='{_MESSAGE_STYLE}'></div>")
            self.message.add_class("rotorlib-message")
            self.summary = w.HTML()
            self.summary.add_class("rotorlib-readout")
            self._set_t_source()
            self.fig, self.canvas = live_figure()
            self.canvas.add_class("rotorlib-canvas")
            self.figure = ExplorerFigure(r, r, figure=self.fig, title=False)
            self._hold = False
            controls = w.HBox([w.VBox(rows[:3]), w.VBox([rows[3], self.material, self.t_source])])
            super().__init__([controls, self.message, self.summary, self.canvas])
            self.add_class(f"rotorlib-explorer-{case}")
            self.update()

        # -- errors: a rejected input is a message; any exception in a callback is recorded
        @property
        def last_error(self):
            """The last exception raised inside a widget callback, or None (never cleared)."""
            return self.errors[-1][0] if self.errors else None

        @property
        def last_traceback(self):
            """Traceback (str) of :attr:`last_error`, or None."""
            return self.errors[-1][1] if self.errors else None

        def _guard(self, fn, name):
            def callback(change):
                try:
                    fn(name, change)
                except Exception as e:        # noqa: BLE001 - recorded, shown, and failed by the tests
                    self._record_error(e, name)
            return callback

        def _record_error(self, e, name):
            self.errors.append((e, traceback.format_exc()))
            self.message.value = (f"<div style='{_MESSAGE_STYLE};overflow-y:auto'><b>Internal error</b> in the "
                                  f"{name} callback: {html.escape(type(e).__name__)}: {html.escape(str(e))} "
                                  "(recorded in ui.last_error)</div>")

        def _reject(self, name, message):
            """Refuse a typed value: the box goes back to the value in use (the slider's, which the
            plot shows) and the control's own line of the message area explains why."""
            self.rejection = message
            self.rejections[name] = message
            if name in self.boxes:
                self._sync_box(name)
            self._show_messages()

        def _show_messages(self):
            """One line per control holding a refused value, in control order (or the typing hint when
            there is none), in an area of fixed height: a message never moves the plot. Each line
            is the refusal without the range's source (shown beside the T control); the full text
            is its tooltip and stays in ``rejections``."""
            lines = []
            if not self.rejections:
                lines.append(f"<div style='color:#666'>{html.escape(TYPING_HINT)}</div>")
            for name in self.boxes:
                msg = self.rejections.get(name)
                if msg is None:
                    continue
                unit = self.spec[name][0]
                shown_unit = "°C" if unit == "degC" else unit
                cur = format(self.sliders[name].value, self.spec[name][3])
                text = (f"Not updated: {msg.replace(f' ({VALIDITY_SOURCE})', '')} — the box is back at {cur} "
                        f"{shown_unit}, the value in use.")
                lines.append(f"<div class='rotorlib-message-{name}' title='{html.escape(msg, quote=True)}' "
                             f"style='white-space:nowrap;overflow:hidden;text-overflow:ellipsis'>"
                             f"{html.escape(text)}</div>")
            self.message.value = (f"<div style='{_MESSAGE_STYLE}'>" + "".join(lines) + "</div>")

        def _set_t_source(self):
            lo, hi = temperature_range_c(self.material.value)
            self.t_source.value = (f"<span style='font-size:80%;line-height:1.2;display:block'>T range {lo:g} … "
                                   f"{hi:g} °C: where the {html.escape(self.material.value)} fit is trusted (assumed; "
                                   "data/assumptions.csv, row common,vem_validity)</span>")

        # -- callbacks
        def _on_slider(self, name, change):
            if self._hold:
                return
            self.rejections.pop(name, None)
            self._sync_box(name)
            self.update()

        def _on_box(self, name, change):
            if self._hold:
                return
            unit, (lo, hi), _, _ = self.spec[name]
            try:
                v = parse_number(name, unit, change["new"])
                if name == "T":
                    v = check_temperature_c(v, self.material.value)
                else:
                    v = checks.in_range(name, v, unit, lo, hi, low_open=False, high_open=False)
            except ValueError as e:
                self._reject(name, str(e))
                return
            self.rejections.pop(name, None)
            self._hold = True
            try:
                self.sliders[name].value = v      # inside the slider's range: no clamping
            finally:
                self._hold = False
            self.update()

        def _on_material(self, name, change):
            self.rejections.pop("T", None)        # the T range changed with the material
            lo, hi = temperature_range_c(change["new"])
            self._set_t_source()
            self._hold = True
            try:
                T = self.T
                T.min, T.max = min(lo, T.min), max(hi, T.max)
                T.min, T.max = lo, hi
                self.spec["T"] = ("degC", (lo, hi)) + self.spec["T"][2:]
                self._sync_box("T")
            finally:
                self._hold = False
            self.update()

        def _sync_box(self, name):
            hold, self._hold = self._hold, True
            try:
                self.boxes[name].value = format(self.sliders[name].value, self.spec[name][3])
            finally:
                self._hold = hold

        # -- public
        def values(self):
            """The controls' values as keyword arguments of :func:`explorer_state`."""
            return dict(h1_mm=self.h1.value, h2_mm=self.h2.value, m_kg=self.m.value, T_C=self.T.value,
                        material_name=self.material.value)

        def set(self, name, value):
            """Act as a user: type ``value`` into control ``name`` ('h1', 'h2', 'm', 'T') and press
            Enter, or pick a material (``name='material'``). Returns the state shown afterwards."""
            if name == "material":
                if not isinstance(value, str) or value not in self.material.options:
                    checks.fail("material", None, f"be one of {tuple(self.material.options)}", repr(value))
                self.material.value = value
            elif name in self.boxes:
                box = self.boxes[name]
                if not isinstance(value, (str, int, float, np.integer, np.floating)) or isinstance(value, bool):
                    checks.fail(name, None, "be what a user types: a str or a real number", repr(value),
                                kind=checks.InputTypeError)
                text = value if isinstance(value, str) else repr(float(value))
                if box.value == text:          # retyping the same text sends no change: force one
                    self._hold, box.value, self._hold = True, "", False
                box.value = text
            else:
                checks.fail("name", None, f"be one of {CONTROLS}", repr(name))
            return self.state

        def update(self):
            """Recompute for the controls' values and update the figure in place."""
            try:
                v = check_inputs(**self.values(), case=self.case)
            except ValueError as e:   # unreachable from the widgets (they stay inside the ranges)
                self.rejection = str(e)
                self.message.value = f"<div style='{_MESSAGE_STYLE}'>Not updated: {html.escape(str(e))}</div>"
                return None
            t0 = time.perf_counter()
            st = explorer_state(*v, self.material.value, self.case)
            self.compute_ms = 1e3 * (time.perf_counter() - t0)
            self.state, self.rejection = st, None
            # the plot first (what the user waits for), then the text
            self.figure.update(st)
            self.last_render = self.figure.render()   # 'blit' (curves only) or 'full' (new limits)
            if not self.canvas.syncing_data_url:
                # a browser view has initialised the canvas: send it the changed pixels. Before that
                # (cell still running, or no browser at all: nbclient) nothing is sent -- ipympl would
                # store the image as a bare base64 string the browser cannot load -- and the view asks
                # for a full draw when it initialises.
                self.canvas.blit()
            for name in self.boxes:               # every box shows the value in use
                self._sync_box(name)
            self._show_messages()
            band = self.band_peak(st) if self.band_peak is not None else None
            self.summary.value = readout_html(st, self.reference, self.compute_ms, band)
            return st

        def still(self):
            """Display a still of the current figure with a one-line hint that the controls need a
            live kernel (:data:`STILL_HINT`; shown by static renderings and reopened notebooks, hidden
            by CSS where the live canvas renders)."""
            display(HTML(still_html(self.fig, STILL_HINT.format(case=self.case))))

        def _ipython_display_(self, **kwargs):
            self.display_live(**kwargs)   # the live widget
            self.still()                  # its static stand-in

        def display_live(self, **kwargs):
            """Display the live widget alone, without the still (the dashboard: always live)."""
            display(w.VBox._repr_mimebundle_(self, **kwargs), raw=True)

    return ExplorerUI


@lru_cache(maxsize=None)
def _ui_class():
    """The UI class, built on first use (ipywidgets is imported only when the UI is)."""
    return _make_ui_class()


def material_view(materials, T_range_C, T_C=25.0):
    """A temperature slider over both Table 4 materials' storage modulus and loss factor, drawn
    once on an ipympl canvas and moved in place (notebook 01). No ``Output`` widget (see the
    module docstring); an exception in the callback is kept in ``.errors`` (the notebook's checks
    assert it is empty) and shown under the slider.

    Parameters
    ----------
    materials : dict or sequence of FractionalMaterial
    T_range_C : (float, float)
        Slider range [degC], inside every material's validity range.
    T_C : float
        Initial temperature [degC].

    Returns
    -------
    ipywidgets.VBox with ``.slider``, ``.fig``, ``.artists``, ``.errors`` and ``.set(T_C)``.

    Notebook: 01_viscoelastic_material.ipynb
    """
    import ipywidgets as w
    from ..plots.material import draw_material_at_temperature, update_material_at_temperature
    lo, hi = (float(v) for v in T_range_C)
    T_C = checks.in_range("T_C", T_C, "degC", lo, hi, low_open=False, high_open=False)
    fig, canvas = live_figure(figsize=(9.0, 3.6))
    axes = fig.subplots(1, 2)
    artists = draw_material_at_temperature(axes, celsius_to_kelvin(T_C), materials)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    slider = w.FloatSlider(value=T_C, min=lo, max=hi, step=5.0, description="T [°C]", continuous_update=False)
    message = w.HTML()
    box = w.VBox([slider, message, canvas])
    box.slider, box.fig, box.artists, box.errors = slider, fig, artists, []

    def on_change(change):
        try:
            update_material_at_temperature(artists, celsius_to_kelvin(change["new"]))
            canvas.draw_idle()
        except Exception as e:        # noqa: BLE001 - recorded, shown, and failed by the notebook's checks
            box.errors.append((e, traceback.format_exc()))
            message.value = f"<span style='color:#b00'><b>Internal error:</b> {html.escape(repr(e))}</span>"
    slider.observe(on_change, "value")

    def set_T(value):
        slider.value = checks.in_range("T_C", value, "degC", lo, hi, low_open=False, high_open=False)
        return box
    box.set = set_T
    return box


def time_update(n=20, case="didactic"):
    """Median computation time [s] of one explorer update (no drawing).

    Each of the n timed updates changes every input -- h1, h2, m, a new temperature (so the
    objective cache misses and G(Omega, T) is recomputed) and alternately the material -- and
    computes the response over the whole speed grid plus the transmissibility and the static
    sag, as a control change does. The case's objective is built once before timing (as when
    the UI opens).

    Parameters
    ----------
    n : int
        Number of timed updates, >= 1.
    case : {'didactic', 'commercial'}

    Notebook: 10_explorer.ipynb
    """
    n = checks.integer("n", n, low=1)
    b = design_bounds_display(case)
    explorer_state(np.mean(b["h1_mm"]), np.mean(b["h2_mm"]), np.mean(b["m_kg"]), 25.0, "Butylic", case)  # warm-up
    times = []
    for k in range(n):
        u = (k + 0.5) / n
        mat = MATERIALS[k % 2]
        args = (b["h1_mm"][0] + u * np.diff(b["h1_mm"])[0], b["h2_mm"][1] - u * np.diff(b["h2_mm"])[0],
                b["m_kg"][0] + u * np.diff(b["m_kg"])[0], 10.0 + 40.0 * u + 1e-3 * k, mat, case)
        t0 = time.perf_counter()
        explorer_state(*args)
        times.append(time.perf_counter() - t0)
    return float(statistics.median(times))


def time_redraw(n=10, case="didactic", kinds=("blit", "full")):
    """Median in-kernel time [s] to show a new state in the explorer's figure, per kind of redraw:
    update the artists (:meth:`ExplorerFigure.update`), render into the canvas buffer
    (:meth:`ExplorerFigure.render`: 'blit' redraws only the design's curves, 'full' the whole
    figure when an axis limit changed) and encode the changed pixels as PNG, on the live explorer's
    canvas class (ipympl; nothing is sent without a browser). The browser's part is not included
    (``tests/test_browser.py`` measures the whole path, input event to pixels).

    Parameters
    ----------
    n : int
        Number of timed redraws of each kind, >= 1.
    case : {'didactic', 'commercial'}
    kinds : sequence of {'blit', 'full'}
        The kinds to time (default both; a full redraw costs about ten blits, so leave it out when its
        time is not shown).

    Returns
    -------
    dict
        {'blit': median [s], 'full': median [s]} for the ``kinds`` asked (n updates each: small h1
        steps, then jumps between the two ends of the mass range with the kept backgrounds dropped,
        as for limits not seen before).

    Notebook: 10_explorer.ipynb
    """
    n = checks.integer("n", n, low=1)
    kinds = tuple(kinds)
    if not kinds or any(k not in ("blit", "full") for k in kinds):
        checks.error(f"kinds must be a non-empty sequence of 'blit' and 'full'; got {kinds!r}")
    b = design_bounds_display(case)
    ref = reference_state(case)
    fig, canvas = live_figure()
    ef = ExplorerFigure(ref, ref, figure=fig, title=False)
    ef.render()
    canvas.get_diff_image()
    h1 = np.clip(ref["h1_mm"] + 0.1 * (np.arange(n) + 1) * (1 if ref["h1_mm"] < b["h1_mm"][1] - 5 else -1), *b["h1_mm"])
    small = [explorer_state(v, ref["h2_mm"], ref["m_kg"], ref["T_C"], ref["material"], case) for v in h1] \
        if "blit" in kinds else []
    jumps = [explorer_state(b["h1_mm"][0], b["h2_mm"][0], b["m_kg"][k % 2], ref["T_C"], ref["material"], case)
             for k in range(n)] if "full" in kinds else []
    times = {"blit": [], "full": []}
    for k, st in enumerate(small + jumps):
        if k >= len(small):               # a limit change to limits not seen before: no kept background
            ef._backgrounds.clear()
            ef._background = None
        t0 = time.perf_counter()
        ef.update(st)
        mode = ef.render()
        canvas._png_is_old = True
        canvas.get_diff_image()
        times[mode].append(time.perf_counter() - t0)
    return {k: (float(statistics.median(v)) if v else float("nan")) for k, v in times.items() if k in kinds}


def temperature_sweep(h1_mm, h2_mm, m_kg, T_C, material_name="Butylic", case="didactic"):
    """Peak probe amplitude [um] and static sag [mm] of one design over sheet temperatures [degC].

    Pure (no plotting); one :func:`explorer_state` per temperature (each inside the material's
    validity range). Returns dict(T_C (nT,), peak_um (nT,), peak_rpm (nT,), static_sag_mm (nT,)).

    Notebook: 10_explorer.ipynb
    """
    T_C = np.atleast_1d(checks.finite("T_C", T_C, "degC"))
    st = [explorer_state(h1_mm, h2_mm, m_kg, float(t), material_name, case) for t in T_C]
    return {"T_C": T_C, "peak_um": np.array([s["peak_um"] for s in st]),
            "peak_rpm": np.array([s["peak_rpm"] for s in st]),
            "static_sag_mm": np.array([s["static_sag_mm"] for s in st]), "material": material_name, "case": case,
            "design": (float(h1_mm), float(h2_mm), float(m_kg))}
