"""Figures: the phase shown on amplitude/phase plots, and the layout faults a review of the figures found.

The phase checks compare with numpy's own angle (the displayed phase must equal it modulo
360 deg) on phasor paths built here; the layout checks measure the drawn figures (text
bounding boxes from the renderer, leader-line segments, legend entries) rather than trust
the code that placed them.
"""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from rotorlib.plots.response import display_phase_deg, phase_deg  # noqa: E402


def _wrapped_equal(a, b):
    d = (np.asarray(a) - np.asarray(b) + 180.0) % 360.0 - 180.0
    return np.max(np.abs(d))


def test_display_phase_equals_the_angle_modulo_360():
    rng = np.random.default_rng(1)
    q = np.cumprod(np.exp(1j * rng.normal(0.0, 0.3, 500))) * rng.uniform(0.5, 2.0, 500)
    d = display_phase_deg(q)
    assert _wrapped_equal(d, np.degrees(np.angle(q))) < 1e-9
    assert np.all(np.abs(d) <= 180.0 + 15.0 + 1e-9)


def test_phase_hovering_at_minus_180_is_not_split():
    """The Fig. 12a fault: a phase that dips a few degrees below -180 deg must not jump to +180."""
    t = np.linspace(0.0, 1.0, 400)
    deg = -170.0 - 13.0 * np.sin(np.pi * t)          # -170 .. -183 .. -170
    q = np.exp(1j * np.radians(deg))
    assert np.max(np.abs(np.diff(phase_deg(q)))) > 300.0        # the plain wrap flickers
    d = display_phase_deg(q)
    assert np.max(np.abs(np.diff(d))) < 1.0                       # the displayed one is continuous
    assert abs(d.min() - (-183.0)) < 0.1


def test_a_steady_rotation_wraps_once_per_turn_and_never_back():
    deg = np.linspace(10.0, -700.0, 2000)             # two turns down
    d = display_phase_deg(np.exp(1j * np.radians(deg)))
    jumps = np.diff(d)[np.abs(np.diff(d)) > 180.0]
    assert len(jumps) == 2 and np.allclose(jumps, 360.0, atol=1.0)


@pytest.mark.parametrize("kw, msg", [(dict(slack=-1.0), r"slack \[deg\]"), (dict(slack=180.0), r"slack \[deg\]")])
def test_display_phase_rejects_bad_slack(kw, msg):
    with pytest.raises(ValueError, match=msg):
        display_phase_deg(np.ones(3, complex), **kw)


def test_display_phase_rejects_2d_input():
    with pytest.raises(ValueError, match="1-D"):
        display_phase_deg(np.ones((3, 2), complex))


# ------------------------------------------------------------------------------ layout
def _overlaps(boxes):
    out = []
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            a, b = boxes[i], boxes[j]
            if a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1:
                out.append((i, j))
    return out


@pytest.mark.parametrize("name", ["fig08_didactic_mesh", "fig11_commercial_mesh"])
def test_mesh_node_labels_do_not_overlap_and_are_not_hidden(name):
    from rotorlib.paper import figures
    fig, ax = getattr(figures, name)()
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    labels = [t for t in ax.texts if t.get_text().isdigit()]
    rotor_nodes = {str(2 * k) for k in range(len(labels))}
    assert {t.get_text() for t in labels} == rotor_nodes                  # every element end is numbered
    boxes = [t.get_window_extent(r) for t in labels]
    assert not _overlaps(boxes), [(labels[i].get_text(), labels[j].get_text()) for i, j in _overlaps(boxes)]
    assert min(t.get_fontsize() for t in labels) >= 8.0
    # no node number under a support triangle or the probe marker
    from matplotlib.patches import Polygon
    covers = [p.get_window_extent(r) for p in ax.patches if isinstance(p, Polygon)]
    covers += [ln.get_window_extent(r) for ln in ax.lines if ln.get_marker() == "*"]
    for b in boxes:
        assert not any(b.x0 < c.x1 and c.x0 < b.x1 and b.y0 < c.y1 and c.y0 < b.y1 for c in covers)
    plt.close(fig)


def _segments_cross(p, q):
    def ccw(a, b, c):
        return (c[1] - a[1]) * (b[0] - a[0]) > (b[1] - a[1]) * (c[0] - a[0])
    (a, b), (c, d) = p, q
    return ccw(a, c, d) != ccw(b, c, d) and ccw(a, b, c) != ccw(a, b, d)


def test_fig01_leader_lines_do_not_cross():
    from rotorlib.paper.figures import fig01_viscoelastic_support
    fig, ax = fig01_viscoelastic_support()
    leaders = [(np.array(t.xy, float), np.array(t.xyann, float)) for t in ax.texts
               if hasattr(t, "xyann") and t.arrow_patch is not None and t.get_text()]
    assert len(leaders) >= 7
    crossing = [(i, j) for i in range(len(leaders)) for j in range(i + 1, len(leaders))
                if _segments_cross(leaders[i], leaders[j])]
    assert not crossing, crossing
    plt.close(fig)


def test_fig04_legend_covers_no_shape_function():
    from rotorlib.paper.figures import fig04_beam_element
    fig, (_, axs) = fig04_beam_element()
    fig.canvas.draw()
    box = axs.get_legend().get_window_extent(fig.canvas.get_renderer())
    for line in axs.get_lines():
        xy = axs.transData.transform(np.column_stack(line.get_data()))
        inside = (xy[:, 0] > box.x0) & (xy[:, 0] < box.x1) & (xy[:, 1] > box.y0) & (xy[:, 1] < box.y1)
        assert not inside.any(), line.get_label()
    plt.close(fig)


def test_fig10_has_one_legend_entry_per_case_and_decade_limits():
    from rotorlib.paper import cases
    from rotorlib.paper.figures import fig10_transmissibility
    w = cases.speed_grid("didactic", 50)
    tr = {k: np.column_stack([np.linspace(a, b, 50), np.linspace(a, b, 50) * 0.7])
          for k, (a, b) in {"roller": (0.5, 70.0), "roller_sheet": (0.5, 2.0), "ve": (0.5, 3e-3)}.items()}
    fig, ax = fig10_transmissibility(transmissibilities=tr, omega=w, design=(0.01, 0.01, 5.0))
    assert len(ax.get_legend().get_texts()) == 3
    lo, hi = ax.get_ylim()
    assert np.isclose(np.log10(lo), np.round(np.log10(lo))) and np.isclose(np.log10(hi), np.round(np.log10(hi)))
    assert lo <= 2.1e-3 and hi >= 70.0
    plt.close(fig)


def test_the_offline_player_draws_each_frame_once_and_the_same_pixels():
    """offline_jshtml stops the animation's own redraw between frames (the writer's savefig draws each one): the
    frames are the PNGs of the plain ``to_jshtml`` to the byte, each drawn once (orbit_animation lays the figure
    out once, so savefig does not lay it out again per frame), and the canvas has its own draw_idle back after."""
    import re

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from rotorlib.plots.time import offline_jshtml, orbit_animation
    t = np.linspace(0.0, 0.1, 201)
    q = np.c_[np.sin(300 * t), np.cos(310 * t)] * 1e-5
    y = np.linspace(0.0, 1.0, 5)

    def frames(export):
        fig, _, anim = orbit_animation(t, 300.0 + 0 * t, q, y, np.outer(q[:, 1], np.ones(5)), frames=4, dpi=30)
        draws = []
        real = FigureCanvasAgg.draw
        FigureCanvasAgg.draw = lambda self, *a, **k: (draws.append(1), real(self, *a, **k))[1]
        try:
            html = export(anim)
        finally:
            FigureCanvasAgg.draw = real
        assert "draw_idle" not in vars(fig.canvas)
        plt.close(fig)
        return re.findall(r'frames\[\d+\] = "([^"]+)"', html), len(draws)

    plain, n_plain = frames(lambda a: a.to_jshtml())
    offline, n_offline = frames(offline_jshtml)
    assert len(plain) == 4 and offline == plain
    assert n_offline == len(offline) < n_plain, (n_offline, n_plain)        # one draw per frame
