"""The figures read as a reader would: what each figure promises (a tick label, a legend entry, a colour
that shows) is checked on the drawn artists, with small synthetic inputs so that no model is solved.

Each test names the defect it guards against (seen on the notebooks' inline figures).
"""
from types import SimpleNamespace

import matplotlib
import numpy as np
import pytest
from matplotlib.colors import to_rgba

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rotorlib.paper import stability_maps as sm  # noqa: E402
from rotorlib.paper.figures import (fig12a_commercial_z, fig13b_stability_commercial,  # noqa: E402
                                    fig14b_root_locus_commercial, service_price_of_robustness)
from rotorlib.paper.figures import stability as fstab  # noqa: E402
from rotorlib.plots.common import new_figure, readable_log_ticks  # noqa: E402
from rotorlib.plots.material import ISOTHERM_CMAP  # noqa: E402
from rotorlib.plots.response import journal_coefficients_plot  # noqa: E402
from rotorlib.response import Response  # noqa: E402
from rotorlib.units import rpm_to_rad_s  # noqa: E402


def _luminance(c):
    r, g, b, _ = to_rgba(c)
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def _labels(axis):
    return [t.get_text() for t in axis.get_majorticklabels() if t.get_text()]


@pytest.mark.parametrize("lo, hi", [(12.0, 60.0), (0.45, 0.7), (3.0, 30000.0)])
def test_log_axis_within_a_decade_has_labels(lo, hi):
    # defect: the Pareto figure's peak axes (within one decade) had no tick label at all
    fig, ax = new_figure()
    ax.semilogy([0, 1], [lo, hi])
    ax.set_ylim(lo, hi)
    ticks = readable_log_ticks(ax.yaxis)
    fig.canvas.draw()
    assert len(ticks) >= 2 and all(lo <= t <= hi for t in ticks)
    assert len(_labels(ax.yaxis)) >= 2 and not any("10^" in s or "×" in s for s in _labels(ax.yaxis))
    plt.close(fig)


def test_readable_log_ticks_refuses_a_linear_axis_with_zero():
    fig, ax = new_figure()
    ax.plot([0, 1], [0, 1])
    with pytest.raises(ValueError, match="axis"):
        readable_log_ticks(ax.yaxis)
    plt.close(fig)


def _rows():
    base = {"nominal_design_peak_m": 0.48e-6, "nominal_peak_m": 0.50e-6, "nominal_design_worst_peak_m": 0.70e-6,
            "worst_peak_m": 0.67e-6}
    return {(c, m): {k: v * (1 if m == "Butylic" else 6.0) * (1 if c == "commercial" else 25.0)
                     for k, v in base.items()}
            for c in ("didactic", "commercial") for m in ("Butylic", "Neoprene")}


def test_price_of_robustness_ticks_and_a_legend_that_matches_the_bars():
    # defects: '6x10^1' ticks, no tick near the 0.5 um bars, a grey/green legend for purple bars
    fig, axes = service_price_of_robustness(rows=_rows())
    fig.canvas.draw()
    com = axes[1]
    vals = [float(s) for s in _labels(com.yaxis)]
    assert any(0.3 <= v <= 0.6 for v in vals), vals            # a labelled tick near the 0.5 um bars
    legend = fig.legends[0]
    texts = [t.get_text() for t in legend.get_texts()]
    assert {"Butylic", "Neoprene"} <= set(texts)                 # the colour is the material ...
    for patch, text in zip(legend.get_patches(), texts):         # ... and the design keys are neutral grey
        if "optimum" in text or "peak" in text:
            r, g, b, _ = patch.get_facecolor()
            assert abs(r - g) < 1e-6 and abs(g - b) < 1e-6, text
    plt.close(fig)


def _resp(rpm_end, n=400):
    omega = rpm_to_rad_s(np.linspace(10.0, rpm_end, n))
    q = np.column_stack([1e-6 / (1 + 1j * omega / 500.0), 2e-6 / (1 + 1j * omega / 700.0)])
    return Response(omega, q, np.array([0, 1]))


@pytest.mark.parametrize("end_rpm, shown", [(12000.0, True), (9000.0, False)])
def test_fig12_legend_lists_only_what_the_axes_show(end_rpm, shown):
    # defect: the legend listed the dashed beyond-onset curve and the onset line, the axis ended before them
    fig, (a, p) = fig12a_commercial_z(responses={"journal": _resp(end_rpm), "ve": _resp(end_rpm)},
                                      design=(2e-3, 29e-3, 200.0), onset_rpm=9996.0)
    texts = [t.get_text() for t in a.get_legend().get_texts()]
    assert any("onset" in t for t in texts) is shown
    assert p.get_xlim()[1] == pytest.approx(end_rpm, rel=1e-3)
    assert a.get_title().startswith("Fig. 12a — ")
    plt.close(fig)


def _fake_map(kind, scale, onset=None):
    speeds = np.linspace(0.0, 30000.0, 7)
    f = np.tile([30.0, 90.0, 160.0], (7, 1))
    ld = np.tile([0.02, 0.5, 2.5], (7, 1)) * scale
    lam = -ld / (2 * np.pi) * 2 * np.pi * f + 2j * np.pi * f
    return SimpleNamespace(case="commercial", kind=kind, speeds_rpm=speeds, frequency_hz=f, log_dec=ld,
                           damping_ratio=ld / (2 * np.pi), whirl=np.full(f.shape, "forward", dtype=object),
                           onset_rpm=onset, onset_frequency_hz=30.0 if onset else None,
                           onset_whirl="forward" if onset else None, min_log_decrement=float(ld.min()),
                           max_rpm=30000.0, f_max_hz=200.0, eigenvalues=lam)


def test_stability_maps_share_one_range_with_head_room_and_keep_legends_off_the_data():
    # defects: markers cut off at the top, panels on different symlog ranges, legends over the data,
    # no title on Figs. 13a-c / 14b
    maps = {k: _fake_map(k, s) for k, s in zip(sm.MAP_KINDS["commercial"], (1.0, 3.0, 0.3))}
    fig, axes = fig13b_stability_commercial(maps=maps)
    panels = [ax for ax in axes.ravel() if ax.get_visible()]
    assert len({ax.get_ylim() for ax in panels}) == 1
    top = panels[0].get_ylim()[1]
    assert top > 1.5 * max(float(m.log_dec.max()) for m in maps.values())
    assert all(ax.get_legend() is None for ax in panels) and len(fig.legends) == 1
    assert fig._suptitle.get_text().startswith("Fig. 13b — ")
    plt.close(fig)


def test_zero_damping_is_not_white_and_rays_are_labelled():
    # defects: 13c's near-zero-damping modes white on white; 14b's dotted rays unlabelled
    zero = fstab.CMAP(fstab._norm()(0.0))
    assert _luminance(zero) < 0.8
    maps = {k: _fake_map(k, 1.0) for k in sm.MAP_KINDS["commercial"]}
    fig, axes = fig14b_root_locus_commercial(maps=maps)
    texts = [t.get_text() for ax in axes.ravel() for t in ax.texts]
    assert {"ζ = 0.1", "ζ = 0.3", "ζ = 0.5"} <= set(texts)
    assert fig._suptitle.get_text().startswith("Fig. 14b — ")
    # three panels laid out in 2 columns (readable inline), not 1 x 3; one axes per panel returned
    assert axes.size == 3
    assert len({round(ax.get_position().x0, 3) for ax in axes.ravel()}) == 2
    plt.close(fig)


def test_journal_coefficient_sign_change_is_marked():
    # defect: K_xz crossing zero on the symlog axis read as a kink (an error)
    rpm = np.linspace(100.0, 10000.0, 100)
    K = np.zeros((100, 2, 2))
    K[:, 0, 0], K[:, 1, 1] = 2e8, 5e8
    K[:, 0, 1] = 1e8 * (1 - rpm / 7400.0)       # changes sign at 7400 rpm
    K[:, 1, 0] = -3e8
    C = np.ones((100, 2, 2)) * 1e5
    fig, (a, _) = journal_coefficients_plot(rpm, K, C)
    notes = [t.get_text() for t in a.texts if "changes sign" in t.get_text()]
    assert len(notes) == 1 and "K_xz = 0 at 7400 rpm" in notes[0]
    assert any("linear" in t.get_text() for t in a.texts)       # the symlog's linear band is named
    plt.close(fig)


def test_isotherm_colours_are_not_pale():
    # defect: notebook 01's isotherm labels were pale (the middle of 'coolwarm' is light grey)
    assert max(_luminance(ISOTHERM_CMAP(x)) for x in np.linspace(0.0, 0.85, 9)) < 0.8
