"""Schematic figures of the paper drawn with matplotlib patches: Figs. 1, 2, 3, 4 and 6.

Nothing here is computed from the model except the shape functions of Fig. 4b; the
drawings illustrate the support (Fig. 1), the two ways of inserting it into the rotor
(DOF addition, Fig. 2; GEP, Figs. 3 and 6) and the beam element (Fig. 4).

Notebooks: 02_timoshenko_element.ipynb, 04_support_models.ipynb
"""
import numpy as np
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle

from .common import figure_and_axes

C_SHAFT = "#c9d3e0"
C_SHELL = "#8fa3bf"
C_VEM = "#f0a04b"
C_MASS = "#6b8e6b"
C_FRAME = "#d9d9d9"
C_NODE = "k"


# ====================================================================== primitives
def _canvas(figsize, xlim, ylim, ax=None):
    fig, ax = figure_and_axes(ax, figsize)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def _unit(p0, p1):
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    L = np.hypot(*d)
    t = d / L
    return p0, p1, L, t, np.array([-t[1], t[0]])


def spring(ax, p0, p1, n_coils=6, width=0.25, lead=0.2, color="k", lw=1.2, label=None, label_side=1,
           label_offset=0.25, fontsize=10):
    """Zigzag spring from p0 to p1 (data units), optional label beside it."""
    p0, p1, L, t, n = _unit(p0, p1)
    a = lead * L
    pts = [p0, p0 + a * t]
    m = 2 * n_coils
    for k in range(m):
        s = a + (L - 2 * a) * (k + 0.5) / m
        pts.append(p0 + s * t + (width if k % 2 == 0 else -width) * n)
    pts += [p1 - a * t, p1]
    pts = np.array(pts)
    ax.plot(pts[:, 0], pts[:, 1], color=color, lw=lw, solid_joinstyle="miter")
    if label:
        c = (p0 + p1) / 2 + label_side * (width + label_offset) * n
        ax.text(c[0], c[1], label, ha="left" if label_side * n[0] >= 0 else "right", va="center",
                fontsize=fontsize)


def dashpot(ax, p0, p1, width=0.2, color="k", lw=1.2, label=None, label_side=1, fontsize=10):
    """Viscous damper from p0 to p1."""
    p0, p1, L, t, n = _unit(p0, p1)
    a, b = p0 + 0.4 * L * t, p0 + 0.55 * L * t
    ax.plot(*np.array([p0, a]).T, color=color, lw=lw)
    ax.plot(*np.array([a + width * n, a - width * n]).T, color=color, lw=lw)
    ax.plot(*np.array([a + width * n, a + width * n + 0.3 * L * t]).T, color=color, lw=lw)
    ax.plot(*np.array([a - width * n, a - width * n + 0.3 * L * t]).T, color=color, lw=lw)
    ax.plot(*np.array([b + 0.7 * width * n, b - 0.7 * width * n]).T, color=color, lw=lw * 1.5)
    ax.plot(*np.array([b, p1]).T, color=color, lw=lw)
    if label:
        c = (p0 + p1) / 2 + label_side * (width + 0.2) * n
        ax.text(c[0], c[1], label, ha="left" if label_side * n[0] >= 0 else "right", va="center",
                fontsize=fontsize)


def spring_damper(ax, p0, p1, gap=0.35, label=None, fontsize=10, **kw):
    """A spring and a damper in parallel between p0 and p1 (bars at both ends)."""
    p0, p1, L, t, n = _unit(p0, p1)
    a, b = p0 + 0.15 * L * t, p1 - 0.15 * L * t
    ax.plot(*np.array([p0, a]).T, color="k", lw=1.2)
    ax.plot(*np.array([b, p1]).T, color="k", lw=1.2)
    ax.plot(*np.array([a - gap * n, a + gap * n]).T, color="k", lw=1.2)
    ax.plot(*np.array([b - gap * n, b + gap * n]).T, color="k", lw=1.2)
    spring(ax, a - gap * n, b - gap * n, n_coils=4, width=0.15, lead=0.15, **kw)
    dashpot(ax, a + gap * n, b + gap * n, width=0.13)
    if label:
        c = (p0 + p1) / 2 + (gap + 0.35) * n
        ax.text(c[0], c[1], label, ha="left" if n[0] >= 0 else "right", va="center", fontsize=fontsize)


def mass(ax, center, w, h, label=None, color=C_MASS, fontsize=10, text_color="w"):
    """A lumped mass (rounded box) centred at ``center``."""
    x, y = center
    ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.02,rounding_size=0.06",
                                fc=color, ec="k", lw=1.2, zorder=3))
    if label:
        ax.text(x, y, label, ha="center", va="center", fontsize=fontsize, color=text_color, zorder=4)


def ground(ax, x0, x1, y, depth=0.25, n=None, side=-1, lw=1.5):
    """A rigid ground: a line from (x0, y) to (x1, y) with hatch strokes on ``side`` (-1 below)."""
    ax.plot([x0, x1], [y, y], color="k", lw=lw)
    n = n or max(int((x1 - x0) / 0.18), 3)
    xs = np.linspace(x0, x1, n + 1)
    for a in xs[:-1]:
        ax.plot([a, a + depth * 0.8], [y + side * depth, y], color="k", lw=0.8)


def node(ax, p, label=None, offset=(0.0, 0.3), fontsize=10, r=0.09, fc=C_NODE, ha="center"):
    """A mesh node (dot) with an optional label."""
    ax.add_patch(Circle(p, r, fc=fc, ec="k", zorder=5))
    if label:
        ax.text(p[0] + offset[0], p[1] + offset[1], label, ha=ha, va="center", fontsize=fontsize, zorder=6)


def arrow(ax, p0, p1, color="k", lw=1.4, style="-|>", mutation_scale=12, **kw):
    ax.annotate("", xy=p1, xytext=p0, arrowprops=dict(arrowstyle=style, color=color, lw=lw,
                                                       mutation_scale=mutation_scale, shrinkA=0, shrinkB=0, **kw))


def curved_arrow(ax, center, rx, ry, t0, t1, color="k", lw=1.3, label=None, label_at=None, fontsize=10):
    """Elliptical arc from angle t0 to t1 [rad] with an arrowhead at t1 (a rotation DOF)."""
    t = np.linspace(t0, t1, 40)
    x = center[0] + rx * np.cos(t)
    y = center[1] + ry * np.sin(t)
    ax.plot(x[:-2], y[:-2], color=color, lw=lw)
    arrow(ax, (x[-4], y[-4]), (x[-1], y[-1]), color=color, lw=lw, mutation_scale=10)
    if label:
        lx, ly = label_at if label_at is not None else (x[len(x) // 2], y[len(y) // 2])
        ax.text(lx, ly, label, ha="center", va="center", fontsize=fontsize, color=color)


def _chain(ax, x, y_top, labels, spacing=1.25, mass_w=1.2, mass_h=0.55, dof_labels=None, damper_first=True,
           fontsize=10):
    """Vertical support chain hanging from (x, y_top): spring, mass, spring, mass, spring, ground.

    labels : (k_b, m_bs, k1, m, k2) strings.
    Returns the y of the ground line.
    """
    kb, mbs, k1, m, k2 = labels
    y = y_top
    y1 = y - spacing
    if damper_first:
        spring_damper(ax, (x, y), (x, y1 + mass_h / 2), label=kb, fontsize=fontsize)
    else:
        spring(ax, (x, y), (x, y1 + mass_h / 2), label=kb, fontsize=fontsize)
    mass(ax, (x, y1), mass_w, mass_h, mbs, color=C_SHELL, fontsize=fontsize)
    y2 = y1 - spacing
    spring(ax, (x, y1 - mass_h / 2), (x, y2 + mass_h / 2), label=k1, color="#b5651d", fontsize=fontsize)
    mass(ax, (x, y2), mass_w, mass_h, m, color=C_MASS, fontsize=fontsize)
    y3 = y2 - spacing
    spring(ax, (x, y2 - mass_h / 2), (x, y3), label=k2, color="#b5651d", fontsize=fontsize)
    ground(ax, x - 0.8, x + 0.8, y3)
    if dof_labels:
        for yy, lab in zip((y1, y2), dof_labels):
            ax.text(x - mass_w / 2 - 0.15, yy, lab, ha="right", va="center", fontsize=fontsize - 1, color="0.25")
    return y3


def _rotor_line(ax, x0, x1, y, n_nodes, disc_at=None, disc_h=1.4, node_labels=None, shaft_h=0.28):
    """A discretised rotor: shaft band with nodes, optional disc. Returns the node x positions."""
    ax.add_patch(Rectangle((x0, y - shaft_h / 2), x1 - x0, shaft_h, fc=C_SHAFT, ec="k", lw=1.0, zorder=1))
    xs = np.linspace(x0, x1, n_nodes)
    if disc_at is not None:
        xd = xs[disc_at]
        ax.add_patch(Rectangle((xd - 0.12, y - disc_h / 2), 0.24, disc_h, fc=C_SHELL, ec="k", lw=1.0, zorder=2))
    ax.plot([x0 - 0.3, x1 + 0.3], [y, y], "k-.", lw=0.6, zorder=2)
    for i, xx in enumerate(xs):
        lab = node_labels.get(i) if node_labels else None
        if i == 0:
            node(ax, (xx, y), lab, offset=(-0.35, 0.0), ha="right")
        elif i == len(xs) - 1:
            node(ax, (xx, y), lab, offset=(0.35, 0.0), ha="left")
        else:
            node(ax, (xx, y), lab, offset=(0.0, 0.45))
    return xs


