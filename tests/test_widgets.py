"""The explorer (notebook 10) without a browser: a pure state function with checked inputs, a
temperature range that is the material's validity range, a closed-form transmissibility equal
to the general chain recursion, a live figure updated in place whose blit gives the pixels of a
full draw, every control of both rotors driven with no callback error, typed invalid values
refused with a message and no redraw, and any exception inside a callback recorded (so that it
fails here and in the notebook's Checks cell). Timings are measured, not asserted tightly (they
belong to `python -m rotorlib.bench` and notebook 10)."""
import io
import json
import os
import pathlib

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from rotorlib.paper import results
from rotorlib.paper.bench import browser as bench_browser
from rotorlib.paper import explorer as widgets
from rotorlib.paper.figures import explorer as explorer_figures
from rotorlib.units import celsius_to_kelvin, kelvin_to_celsius

CASES = ("didactic", "commercial")

# one xdist worker runs the whole module: the two explorers of the module fixture ``ui`` are built once each,
# not once in every worker that receives one of their tests
pytestmark = pytest.mark.xdist_group("widgets")


# ------------------------------------------------------------------------ the pure state
def test_state_shapes_and_physics():
    s = widgets.explorer_state(10.0, 10.0, 5.0, 25.0, "Butylic")
    assert s["speeds_rpm"].shape == (1000,) and s["transmissibility"].shape == (1000, 2)
    assert np.all(np.isfinite(s["amplitude_um"])) and s["peak_um"] == pytest.approx(s["amplitude_um"].max())
    # the same numbers as the objective the optimiser uses (the workbook's cache)
    f = results.objective("didactic")
    assert s["peak_um"] == pytest.approx(1e6 * f([10e-3, 10e-3, 5.0]), rel=1e-12)
    assert s["static_sag_mm"] == pytest.approx(1e3 * f.static_sag([10e-3, 10e-3, 5.0]), rel=1e-12)


@pytest.mark.parametrize("case", CASES)
def test_state_at_another_temperature_and_material_equals_the_workbook_objective(case):
    """The explorer's variant cache and results.objective(case, material, T) give the same numbers."""
    b = widgets.design_bounds_display(case)
    h1, h2, m = (float(np.mean(b[k])) for k in ("h1_mm", "h2_mm", "m_kg"))
    s = widgets.explorer_state(h1, h2, m, 41.0, "Neoprene", case)
    f = results.objective(case, "Neoprene", round(float(celsius_to_kelvin(41.0)), 9))
    assert s["peak_um"] == pytest.approx(1e6 * f([h1 * 1e-3, h2 * 1e-3, m]), rel=1e-12)


@pytest.mark.parametrize("args, match", [
    ((0.5, 10.0, 5.0, 25.0, "Butylic"), r"h1 \[mm\] must be in \[1.0, 20.0\]"),
    ((10.0, 25.0, 5.0, 25.0, "Butylic"), r"h2 \[mm\]"),
    ((10.0, 10.0, 0.1, 25.0, "Butylic"), r"m \[kg\]"),
    ((10.0, 10.0, 5.0, -150.0, "Butylic"), r"T \[degC\] must be in \[-20, 80\] .*validity range"),
    ((10.0, 10.0, 5.0, -21.0, "Butylic"), r"T \[degC\].*data/assumptions.csv"),
    ((10.0, 10.0, 5.0, 80.5, "Neoprene"), r"T \[degC\]"),
    ((10.0, 10.0, 5.0, float("nan"), "Butylic"), r"T \[degC\] must be finite"),
    ((10.0, 10.0, 5.0, "25", "Butylic"), r"T \[degC\] must be a real number"),
    ((10.0, 10.0, 5.0, 25.0, "Silicone"), r"material"),
])
def test_bad_values_raise_clear_errors(args, match):
    with pytest.raises(ValueError, match=match):
        widgets.explorer_state(*args)


@pytest.mark.parametrize("name", widgets.MATERIALS)
def test_temperature_range_is_the_materials_validity_range(name):
    mat = widgets.material(name)
    lo, hi = widgets.temperature_range_c(name)
    v_lo, v_hi = (float(kelvin_to_celsius(t)) for t in mat.validity_range())
    assert (lo, hi) == (pytest.approx(v_lo, abs=1e-9), pytest.approx(v_hi, abs=1e-9))
    assert lo > float(kelvin_to_celsius(mat.T_min)) + 50.0      # far above the WLF singularity
    for t in (lo, hi):                                          # both ends compute
        assert np.all(np.isfinite(widgets.explorer_state(10.0, 10.0, 5.0, t, name)["amplitude_um"]))
    assert "vem_validity" in widgets.VALIDITY_SOURCE and "-20..80" in widgets.validity_note()


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("name, T_C", [("Butylic", 25.0), ("Neoprene", -20.0), ("Butylic", 80.0)])
def test_closed_form_transmissibility_equals_the_chain_recursion(case, name, T_C):
    """ve_transmissibility (scalar closed form) against SupportObjective.transmissibility (the
    general 2x2 chain back-substitution of rotorlib.supports on a rebuilt RotorSystem)."""
    f = results.objective(case, name, round(float(celsius_to_kelvin(T_C)), 9))
    for x in np.array(f.bounds).T.tolist() + [list(np.mean(f.bounds, axis=1))]:
        x = np.array(x)
        _, xU = f.response(x)
        np.testing.assert_allclose(widgets.ve_transmissibility(f, x, xU), f.transmissibility(x), rtol=1e-10)


# ------------------------------------------------------------------------ the figure
def test_png_rgba_decodes_to_the_same_pixels():
    from PIL import Image
    rng = np.random.default_rng(1)
    a = np.zeros((37, 53, 4), np.uint8)
    a.reshape(-1, 4)[rng.integers(0, 37 * 53, 300)] = rng.integers(0, 256, (300, 4))
    back = np.asarray(Image.open(io.BytesIO(explorer_figures.png_rgba(a))).convert("RGBA"))
    assert np.array_equal(back, a)
    with pytest.raises(ValueError, match="pixels must be an"):
        explorer_figures.png_rgba(np.zeros((3, 3, 3), np.uint8))


@pytest.mark.parametrize("case", CASES)
def test_a_blit_gives_the_pixels_of_a_full_draw(case):
    """After an update, redrawing only the curves over the kept background must give exactly the
    image a full draw gives; a jump across decades changes a limit and redraws in full."""
    ref = widgets.reference_state(case)
    b = widgets.design_bounds_display(case)
    fig = Figure(figsize=explorer_figures.FIGSIZE, dpi=explorer_figures.DPI)
    FigureCanvasAgg(fig)
    ef = explorer_figures.ExplorerFigure(ref, ref, figure=fig, title=False)
    assert ef.render() == "full"
    near = widgets.explorer_state(np.clip(ref["h1_mm"] - 0.5, *b["h1_mm"]), ref["h2_mm"], ref["m_kg"], 30.0,
                                  "Butylic", case)
    far = widgets.explorer_state(b["h1_mm"][0], b["h2_mm"][0], b["m_kg"][0], -20.0, "Neoprene", case)
    modes = []
    for st in (near, far, near):
        ef.update(st)
        modes.append(ef.render())
        fast = np.asarray(fig.canvas.buffer_rgba()).copy()
        FigureCanvasAgg.draw(fig.canvas)
        assert np.array_equal(fast, np.asarray(fig.canvas.buffer_rgba())), modes
        np.testing.assert_array_equal(ef.lines["amplitude"].get_ydata(), st["amplitude_um"])
    assert modes[0] == "blit"


def test_static_plot_helper_returns_a_figure():
    fig, axes = widgets.plot_explorer(widgets.explorer_state(10.0, 10.0, 5.0, 25.0, "Butylic"),
                                      widgets.reference_state())
    assert len(axes) == 2 and "static sag (support weight included)" in fig._suptitle.get_text()
    import matplotlib.pyplot as plt
    plt.close(fig)


# ------------------------------------------------------------------------ the UI
def _live(ui):
    """Emulate an initialised browser view: from now on each update sends its pixels (ipympl's
    own path, over the comm that exists without a kernel)."""
    ui.canvas.syncing_data_url = False
    return ui


_UIS = {}


def _shared_ui(case):
    """The module's live explorer of a case, built once (the ``ui`` fixture's, and the display test's, which
    only reads it)."""
    if case not in _UIS:
        _UIS[case] = _live(widgets.explorer(case))
    return _UIS[case]


@pytest.fixture(scope="module", params=CASES)
def ui(request):
    return _shared_ui(request.param)


def _assert_shows(ui, **expect):
    st = ui.state
    for k, v in expect.items():
        assert st[k] == pytest.approx(v) if isinstance(v, float) else st[k] == v, (k, st[k], v)
    np.testing.assert_array_equal(ui.figure.lines["amplitude"].get_ydata(), st["amplitude_um"])
    np.testing.assert_array_equal(ui.figure.lines["tr1"].get_ydata(), st["transmissibility"][:, 1])
    assert ui.last_error is None, ui.last_traceback


def test_every_control_updates_the_same_figure_without_error(ui):
    fig, line, canvas = ui.fig, ui.figure.lines["amplitude"], ui.canvas
    assert ui.h1.continuous_update is False and ui.h1.readout is False        # the text box is the readout
    assert (ui.T.min, ui.T.max) == widgets.temperature_range_c("Butylic")
    for name, key in (("h1", "h1_mm"), ("h2", "h2_mm"), ("m", "m_kg"), ("T", "T_C")):
        s = ui.sliders[name]
        for v in (s.min, s.max, s.min + 0.37 * (s.max - s.min)):
            s.value = v                                       # a slider move
            _assert_shows(ui, **{key: float(s.value)})
            assert ui.boxes[name].value == format(s.value, ui.spec[name][3])
        text = format(s.min + 0.61 * (s.max - s.min), ".3f")
        ui.set(name, text)                                    # typed + Enter
        _assert_shows(ui, **{key: float(text)})
        assert s.value == pytest.approx(float(text)) and ui.rejection is None
    for mat in ("Neoprene", "Butylic", "Neoprene", "Butylic"):
        ui.set("material", mat)                               # the menu
        _assert_shows(ui, material=mat)
        assert (ui.T.min, ui.T.max) == widgets.temperature_range_c(mat) and mat in ui.t_source.value
    assert ui.fig is fig and ui.figure.lines["amplitude"] is line and ui.canvas is canvas    # one figure
    assert ui.last_render in ("blit", "full") and "static sag (support weight included)" in ui.summary.value
    assert "computed in" in ui.summary.value and "ms in the kernel" in ui.summary.value


def test_band_readout_is_the_robust_objective_of_the_design_shown(ui):
    """The 0-50 degC band line equals design.band_worst for the design and material shown, and does
    not move with the sheet-temperature control (the band does not depend on it)."""
    from rotorlib.paper import design
    from rotorlib.units import mm_to_m, m_to_um
    ui.set("material", "Butylic")
    ui.set("h1", "7.5")
    lines = []
    for T in ("10", "40"):
        ui.set("T", T)
        line = ui.summary.value.split("worst peak over the 0–50 °C band")[1].split("</tr>")[0]
        lines.append(line)
    assert lines[0] == lines[1]
    st = ui.state
    x = (mm_to_m(st["h1_mm"]), mm_to_m(st["h2_mm"]), st["m_kg"])
    peak, T_K = design.band_worst(ui.case, x, "Butylic", tuple(celsius_to_kelvin(t) for t in widgets.BAND_C))
    um, degC = widgets.band_peak(st)
    assert um == pytest.approx(float(m_to_um(np.ravel(peak)[0]))) and f"{um:.3g} µm" in lines[0]
    assert widgets.BAND_C[0] <= degC <= widgets.BAND_C[1] and f"at {degC:.0f} °C" in lines[0]
    assert um >= st["peak_um"] * (1 - 1e-9) or not (0 <= st["T_C"] <= 50)   # the band contains T = 40 degC
    assert ui.last_error is None, ui.last_traceback


@pytest.mark.parametrize("name, text, match", [
    ("h1", "31", r"h1 \[mm\] must be in"), ("h1", "0", r"h1 \[mm\] must be in"),
    ("h2", "", r"h2 \[mm\] must be a real number"), ("m", "abc", r"m \[kg\] must be a real number; got 'abc'"),
    ("m", "nan", r"m \[kg\] must be finite"), ("m", "inf", r"m \[kg\] must be finite"),
    ("T", "-140", r"T \[degC\] must be in \[-20, 80\]"), ("T", "85", r"T \[degC\] must be in"),
])
def test_typed_invalid_values_show_a_message_and_do_not_redraw(ui, name, text, match):
    ui.set("T", "25")
    shown, ydata = ui.state, ui.figure.lines["amplitude"].get_ydata().copy()
    slider = ui.sliders[name].value
    assert ui.set(name, text) is shown                       # no new state ...
    assert ui.rejection is not None and __import__("re").search(match, ui.rejection), ui.rejection
    assert "Not updated" in ui.message.value and f"rotorlib-message-{name}" in ui.message.value
    assert ui.boxes[name].value == format(slider, ui.spec[name][3])   # the box is back at the value in use ...
    assert ui.sliders[name].value == slider                   # ... no clamped slider value ...
    np.testing.assert_array_equal(ui.figure.lines["amplitude"].get_ydata(), ydata)   # ... no redraw
    assert ui.last_error is None
    ui.set(name, format(slider, ".3f"))
    assert name not in ui.rejections                          # an accepted value clears that box's message


def test_each_refused_box_keeps_its_own_message_in_an_area_of_fixed_height(ui):
    """Three refusals: three lines, each naming its control, each box back at the value in use; the
    area's height is the same with none, one or three messages (the plot below never moves); an
    accepted value clears only its own box's line, a material change the T line."""
    ui.set("material", "Butylic")
    ui.set("T", "25")
    style = widgets._MESSAGE_STYLE
    assert style in ui.message.value and "height:5.4em" in style and "overflow:hidden" in style
    assert widgets.TYPING_HINT in ui.message.value and not ui.rejections
    in_use = {n: b.value for n, b in ui.boxes.items()}
    for name, text in (("h1", "999"), ("m", "abc"), ("T", "-140")):
        ui.set(name, text)
        assert style in ui.message.value
    assert sorted(ui.rejections) == ["T", "h1", "m"] and {n: b.value for n, b in ui.boxes.items()} == in_use
    for name in ("h1", "m", "T"):
        assert ui.message.value.count(f"rotorlib-message-{name}'") == 1
    assert widgets.TYPING_HINT not in ui.message.value
    assert widgets.VALIDITY_SOURCE in ui.rejections["T"]                       # the full text is kept ...
    line_T = ui.message.value.split("rotorlib-message-T")[1].split("</div>")[0]
    assert "the box is back at 25 °C" in line_T and line_T.count(widgets.VALIDITY_SOURCE) == 1   # ... as the tooltip only
    ui.set("h1", in_use["h1"])
    assert sorted(ui.rejections) == ["T", "m"] and "rotorlib-message-h1" not in ui.message.value
    ui.set("material", "Neoprene")
    assert sorted(ui.rejections) == ["m"]
    ui.set("material", "Butylic")
    m = ui.sliders["m"]
    m.value = m.min if m.value == m.max else m.max     # a move (the commercial optimum sits on the upper bound)
    assert not ui.rejections and widgets.TYPING_HINT in ui.message.value and ui.last_error is None


def test_a_callback_exception_is_recorded_not_swallowed(monkeypatch):
    """An exception inside any callback (here: the material change) is kept in ui.errors /
    ui.last_error with its traceback and shown as an internal error -- the Checks cell of
    notebook 10 and test_every_control... assert there is none."""
    ui = widgets.explorer("didactic")
    real = widgets.explorer_state

    def broken(*a, **k):
        if a[4] == "Neoprene":
            raise RuntimeError("injected failure in the material path")
        return real(*a, **k)
    monkeypatch.setattr(widgets, "explorer_state", broken)
    ui.set("material", "Neoprene")
    assert isinstance(ui.last_error, RuntimeError) and "injected failure" in ui.last_traceback
    assert "Internal error" in ui.message.value and "material" in ui.message.value
    monkeypatch.setattr(widgets, "explorer_state", real)
    ui.set("material", "Butylic")
    assert isinstance(ui.last_error, RuntimeError)             # never cleared: any one is a bug


def test_display_offers_the_widget_and_a_still_for_static_renderings():
    ui = _shared_ui("didactic")                 # displaying reads the explorer, it changes nothing
    html = widgets.still_html(ui.fig, "the sliders need a live kernel")
    assert "data:image/png;base64," in html and "need a live kernel" in html
    assert ".jupyter-matplotlib" in html and "display: none" in html      # hidden where the canvas renders
    # where no canvas renders (a reopened notebook: no widget model), the dead widget view is hidden
    assert "application/vnd.jupyter.widget-view+json" in html and ":not(:has(.widget-box))" in html
    from IPython.core.interactiveshell import InteractiveShell
    shell = InteractiveShell.instance()
    published = []
    shell.display_pub.publish = lambda data, *a, **k: published.append(data)
    ui._ipython_display_()
    assert "application/vnd.jupyter.widget-view+json" in published[0]
    assert widgets.STILL_HINT.format(case="didactic") in published[1]["text/html"].replace("&#x27;", "'")
    assert "\n" not in widgets.STILL_HINT and len(widgets.STILL_HINT) < 160       # one line
    published.clear()
    ui.display_live()                                                        # the dashboard: the widget alone
    assert len(published) == 1 and "application/vnd.jupyter.widget-view+json" in published[0]


def test_timings_are_measured():
    t = widgets.time_update(n=3)
    r = widgets.time_redraw(n=1)          # one redraw of each kind: measured, not a benchmark (python -m rotorlib.bench)
    assert 0 < t < 5.0 and 0 < r["blit"] < 5.0


# ------------------------------------------------------------------------ the latency file
def test_browser_latency_file_is_read_and_formatted(tmp_path):
    with pytest.raises(ValueError, match="written by `pytest -m browser`"):
        bench_browser.read_browser_latency(tmp_path)
    (tmp_path / bench_browser.FILE_NAME).write_text("{not json")
    with pytest.raises(ValueError, match="not valid JSON"):
        bench_browser.read_browser_latency(tmp_path)
    data = {"schema": 1, "target_ms": 100.0, "browser": "Chromium", "latency_ms": {
        "didactic": {"h1": {"median_ms": 42.0, "max_ms": 80.0, "moves": 6}},
        "commercial": {"material": {"median_ms": 130.5, "max_ms": 300.0, "moves": 4}}}}
    (tmp_path / bench_browser.FILE_NAME).write_text(json.dumps(data))
    text = bench_browser.format_browser_latency(tmp_path)
    assert "didactic" in text and "42" in text and "NO" in text and "yes" in text
    md = bench_browser.format_browser_latency(tmp_path / bench_browser.FILE_NAME, markdown=True)
    assert md.startswith("Measured by tests/test_browser.py at an unrecorded time") and md.count("\n|") >= 3
    assert "1 of 2 medians over the 100 ms target" in md


def test_a_latency_table_says_where_and_when_it_was_measured(tmp_path):
    """A file from another machine is never presented as measured here; one written here (same
    machine description and host) is; its age is the time since its creation."""
    import datetime
    import platform
    base = {"schema": 1, "target_ms": 100.0, "latency_ms": {"didactic": {"h1": {"median_ms": 150.0, "moves": 6}}}}
    now = datetime.datetime(2026, 12, 20, 12, 0, 0, tzinfo=datetime.timezone.utc)
    other = dict(base, machine="x86_64, 2 CPUs, Linux 1.0-elsewhere", host="elsewhere", created="2026-12-15T12:00:00+0000")
    p = bench_browser.provenance(other, now=now)
    assert p["same_machine"] is False and p["age_h"] == 120.0 and p["over_target"] == 1
    text = bench_browser.provenance_text(other, now=now)
    assert "5.0 days before this reading" in text and "not known to be this machine" in text and "elsewhere" in text
    here = dict(base, machine=bench_browser.this_machine(), host=platform.node(), created="2026-12-20T11:30:00+0000")
    assert bench_browser.provenance(here, now=now)["same_machine"] is True
    assert "(30 min before this reading)" in bench_browser.provenance_text(here, now=now)
    assert bench_browser.provenance(dict(here, host=None), now=now)["same_machine"] is False   # no host: not known


def test_the_latency_file_is_generated_not_committed():
    import subprocess
    root = pathlib.Path(__file__).resolve().parents[1]
    assert bench_browser.FILE_NAME in (root / ".gitignore").read_text().split()
    try:
        tracked = subprocess.run(["git", "ls-files", bench_browser.FILE_NAME], cwd=root, capture_output=True,
                                 text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        pytest.skip("git is not available")
    assert tracked.strip() == ""


# ------------------------------------------------------------------------ the dashboard
def test_dashboard_command_and_notebook():
    """`python -m rotorlib.paper.dashboard`: voila on dashboard/explorer.ipynb with the offline template
    and a preheated kernel; the notebook is guidance and one cell showing the live explorer alone."""
    from rotorlib.paper import dashboard
    args = dashboard.voila_arguments(["--no-browser", "--port=9999"])
    assert args[0] == str(dashboard.NOTEBOOK) and "--template=rotorlib" in args and "--preheat_kernel=True" in args
    assert args[-2:] == ["--no-browser", "--port=9999"]
    with pytest.raises(ValueError, match="extra must be a sequence of str"):
        dashboard.voila_arguments([9999])
    env = dashboard.voila_environment({})
    templates = pathlib.Path(env["JUPYTER_PATH"].split(os.pathsep)[0]) / "voila" / "templates"
    assert (templates / "rotorlib" / "index.html.j2").is_file()
    nb = json.loads(dashboard.NOTEBOOK.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert len(code) == 1 and "display_live()" in "".join(code[0]["source"]) and not code[0]["outputs"]
    assert all("id" in c for c in nb["cells"]) and "widgets" not in nb["metadata"]
    guide = "".join(nb["cells"][0]["source"])
    assert guide.startswith("# ") and "Sliders" in guide and "10_explorer" in guide


def _voila_paths():
    """voila's own ``voila/paths.py`` (the template search of the installed voila), loaded from its file without
    running ``voila/__init__.py``, which imports voila's server extension and with it jupyter_server: ~0.25 CPU-s
    in a test process, for a module that needs only nbconvert and jupyter_core. (If the file ever needs its
    package, the plain import is used.)"""
    import importlib.util
    spec = importlib.util.find_spec("voila")
    try:
        if spec is None or not spec.submodule_search_locations:
            raise ImportError("voila is not installed")          # the plain import below says so
        file = pathlib.Path(spec.submodule_search_locations[0]) / "paths.py"
        mod_spec = importlib.util.spec_from_file_location("_voila_paths_for_tests", file)
        mod = importlib.util.module_from_spec(mod_spec)
        mod_spec.loader.exec_module(mod)
        return mod
    except ImportError:
        import voila.paths
        return voila.paths


def test_dashboard_template_removes_every_cdn_link_of_voilas_lab_template():
    """The template's replace filters must match voila's installed lab template text exactly (else
    they silently remove nothing): every external stylesheet link of that block is one of them."""
    import re
    from rotorlib.paper import dashboard
    ours = (dashboard.JUPYTER_DIR / "voila" / "templates" / "rotorlib" / "index.html.j2").read_text()
    removed = re.findall(r"replace\('(<link [^']+>)', ''\)", ours)
    paths = _voila_paths().collect_template_paths(["voila", "nbconvert"], "lab")
    candidates = [pathlib.Path(p) / "index.html.j2" for p in paths]
    lab = next(c for c in candidates if c.is_file() and "fontawesome" in c.read_text())
    links = re.findall(r"<link [^>]*https?://[^>]*>", lab.read_text())
    assert links and sorted(links) == sorted(removed), (links, removed)


def test_material_view_moves_its_curves_in_place_and_records_errors():
    """Notebook 01's temperature slider: one figure, curves moved in place; a callback exception is
    kept in .errors (no Output widget swallows it); out-of-range values are refused."""
    from rotorlib.viscoelastic import load_table4
    mats = load_table4()
    v = widgets.material_view(mats, (-20.0, 80.0))
    line = v.artists["lines"][0][0]
    v.set(60.0)
    assert v.artists["lines"][0][0] is line and v.errors == []
    m0 = v.artists["materials"][0]
    np.testing.assert_allclose(line.get_ydata() * 1e6, m0.storage_modulus(2 * np.pi * v.artists["f"], celsius_to_kelvin(60.0)))
    with pytest.raises(ValueError, match=r"T_C \[degC\] must be in"):
        v.set(95.0)

    v.artists["lines"] = None                                  # break the callback's data
    v.set(25.0)
    assert len(v.errors) == 1 and isinstance(v.errors[0][0], TypeError) and "Internal error" in v.children[1].value
