"""The paper's schematic figures drawn with the primitives of :mod:`rotorlib.plots.schematics`:
Figs. 1, 2, 3, 4 and 6.

Nothing here is computed from the model except the shape functions of Fig. 4b; the
drawings illustrate the support (Fig. 1), the two ways of inserting it into the rotor
(DOF addition, Fig. 2; GEP, Figs. 3 and 6) and the beam element (Fig. 4).

Notebooks: 02_timoshenko_element.ipynb, 04_support_models.ipynb
"""
import numpy as np
from matplotlib.patches import Circle, FancyBboxPatch, Polygon, Rectangle

from ...element import shape_functions
from ...plots.common import plt
from ...plots.schematics import (C_FRAME, C_MASS, C_SHAFT, C_SHELL, C_VEM, _canvas, _chain, _rotor_line,
                                 arrow, curved_arrow, ground, node, spring)
from .registry import figure


# ====================================================================== Fig. 1
@figure
def fig01_viscoelastic_support(ax=None):
    """Fig. 1: the viscoelastic support (axial half-section, symmetric about the shaft axis).

    Shaft in a roller bearing (k_b, c_b), the bearing shell (m_bs), the first pair of VEM
    sheets, the tuning mass m, the second pair of VEM sheets and the rigid frame. The sheets
    are loaded in shear by the radial motion (u, w) of the parts they join.

    Returns (fig, ax). Notebook: 04_support_models.ipynb
    """
    fig, ax = _canvas((9.5, 6.2), (-7.2, 10.2), (-4.6, 4.6), ax)
    # shaft
    ax.add_patch(Rectangle((-5.4, -0.5), 9.2, 1.0, fc=C_SHAFT, ec="k", lw=1.0, zorder=1))
    ax.plot([-5.9, 4.3], [0, 0], "k-.", lw=0.7, zorder=2)
    for sgn in (1, -1):
        # rolling elements and races
        ax.add_patch(Rectangle((-0.7, sgn * 0.5 - (0.08 if sgn < 0 else 0)), 1.4, 0.08, fc="0.4", ec="k", lw=0.6))
        ax.add_patch(Circle((0.0, sgn * 0.76), 0.2, fc="0.55", ec="k", lw=0.8, zorder=3))
        # bearing shell
        ax.add_patch(Rectangle((-0.9, min(sgn * 0.97, sgn * 2.0)), 1.8, 1.03, fc=C_SHELL, ec="k", lw=1.0, zorder=2))
        # VEM sheets 1 (on the axial faces of the shell)
        for x0 in (-1.25, 0.9):
            ax.add_patch(Rectangle((x0, min(sgn * 1.15, sgn * 2.0)), 0.35, 0.85, fc=C_VEM, ec="k", lw=0.8,
                                   hatch="...", zorder=2))
        # tuning mass (U-shaped ring around the shell)
        u = np.array([(-1.85, 1.0), (-1.85, 2.6), (1.85, 2.6), (1.85, 1.0), (1.25, 1.0), (1.25, 2.3),
                      (-1.25, 2.3), (-1.25, 1.0)])
        ax.add_patch(Polygon(u * [1, sgn], closed=True, fc=C_MASS, ec="k", lw=1.0, zorder=2))
        # VEM sheets 2
        for x0 in (-2.2, 1.85):
            ax.add_patch(Rectangle((x0, min(sgn * 1.35, sgn * 2.6)), 0.35, 1.25, fc=C_VEM, ec="k", lw=0.8,
                                   hatch="...", zorder=2))
        # rigid frame
        f = np.array([(-2.9, 1.0), (-2.9, 3.6), (2.9, 3.6), (2.9, 1.0), (2.2, 1.0), (2.2, 3.2), (-2.2, 3.2),
                      (-2.2, 1.0)])
        ax.add_patch(Polygon(f * [1, sgn], closed=True, fc=C_FRAME, ec="k", lw=1.0, hatch="///", zorder=2))
    ground(ax, -3.6, 3.6, -3.6, depth=0.35)
    # labels (right side)
    lab = dict(fontsize=10, va="center")
    # (anchor, text position, text): anchors ordered top to bottom like the texts, so no two
    # leader lines cross
    items = [((2.6, 3.45), (4.5, 3.9), "Rigid frame (infinite stiffness)"),
             ((2.02, 2.45), (4.5, 3.0), "VEM sheet 2, k(Ω)$_2$ (in shear)"),
             ((1.55, 1.9), (4.5, 2.1), "Support tuning mass m"),
             ((1.07, 1.45), (4.5, 1.25), "VEM sheet 1, k(Ω)$_1$ (in shear)"),
             ((0.5, 1.15), (4.5, 0.6), "Bearing shell m$_{bs}$"),
             ((3.5, -0.2), (4.5, -0.3), "Shaft (at rotor node I)"),
             ((0.15, -0.8), (4.5, -1.2), "Roller bearing: stiffness k$_b$, damping c$_b$")]
    for p, q, t in items:
        ax.annotate(t, p, xytext=q, arrowprops=dict(arrowstyle="-", lw=0.7, color="0.2"), **lab)
    # shear: radial motion of the parts parallel to the sheet planes
    arrow(ax, (-4.0, 1.2), (-4.0, 2.6), color="tab:red", style="<|-|>")
    ax.text(-4.25, 1.9, "radial motion\nu, w: shears\nthe sheets", ha="right", va="center", fontsize=9,
            color="tab:red")
    ax.text(1.5, -4.35, "axial half-sections, symmetric about the shaft axis y (support symmetric in x and z)",
            ha="center", fontsize=8.5, color="0.3")
    ax.set_title("Fig. 1 — Viscoelastic support")
    return fig, ax


# ====================================================================== Fig. 2
@figure
def fig02_compound_system(ax=None):
    """Fig. 2: the compound system by DOF addition (Eq. 6-9).

    Rotor FE nodes 1..n; at nodes I and J a support chain k_b (+ c_b) - m_bs - k(Omega)_1 - m
    - k(Omega)_2 - ground, whose two masses add the DOFs u_{n+1} .. u_{n+4} (and the same in w).

    Returns (fig, ax). Notebook: 04_support_models.ipynb
    """
    fig, ax = _canvas((10.0, 6.4), (-2.0, 12.0), (-5.0, 2.0), ax)
    n_nodes = 11
    xs = _rotor_line(ax, 0.0, 10.0, 0.0, n_nodes, disc_at=5, node_labels={0: "Node 1", 10: "Node n"})
    ax.text(5.0, 1.05, "Rotor (FE model: M, G, K)", ha="center", fontsize=10)
    for idx, name, dofs in ((1, "I", ("u$_{n+1}$", "u$_{n+2}$")), (9, "J", ("u$_{n+3}$", "u$_{n+4}$"))):
        x = xs[idx]
        node(ax, (x, 0.0), None, fc="tab:red", r=0.12)
        ax.text(x, 0.5, f"Node {name}", ha="center", fontsize=10, color="tab:red")
        m_lab = "m$_1$" if name == "I" else "m$_2$"
        _chain(ax, x, -0.14, ("k$_b$, c$_b$", "m$_{bs}$", f"k(Ω)$_{{{name}1}}$", m_lab, f"k(Ω)$_{{{name}2}}$"),
               dof_labels=dofs)
    ax.text(5.0, -2.0, "added DOFs per direction:\nshell and tuning mass\nof each support\n"
            "(Eq. 6–9: K$_{ad}$, M$_{ad}$)", ha="center", va="center", fontsize=9, color="0.25")
    ax.text(5.0, -4.6, "dimension d + 2s per direction: rotor DOFs + 2 masses × s supports", ha="center",
            fontsize=9, color="0.3")
    ax.set_title("Fig. 2 — Compound system (rotor + supports I and J, DOF addition)")
    return fig, ax


# ====================================================================== Fig. 3
@figure
def fig03_support_equivalence(ax=None):
    """Fig. 3: the support chain condensed into one equivalent dynamic stiffness k_eq(Omega), Eq. (10).

    Returns (fig, ax). Notebook: 04_support_models.ipynb
    """
    fig, ax = _canvas((9.5, 6.4), (-2.5, 12.0), (-5.4, 2.3), ax)
    x = 1.0
    node(ax, (x, 0.0), None, fc="tab:red", r=0.13)
    arrow(ax, (x, 1.5), (x, 0.2), color="tab:blue")
    ax.text(x + 0.2, 1.2, "F(Ω)", color="tab:blue", fontsize=11)
    arrow(ax, (x - 0.8, 0.8), (x - 0.8, 0.0), color="tab:red", lw=1.0)
    ax.text(x - 0.95, 0.45, "X(Ω)", color="tab:red", ha="right", fontsize=11)
    yg = _chain(ax, x, -0.13, ("k$_b$", "m$_{bs}$", "k(Ω)$_1$", "m", "k(Ω)$_2$"), damper_first=False,
                dof_labels=("X$_{bs}$", "X$_m$"))
    ax.text(x, 1.9, "support chain (3 nodes)", ha="center", fontsize=10)
    # equivalence arrow
    ax.annotate("", xy=(6.2, -1.6), xytext=(3.6, -1.6), arrowprops=dict(arrowstyle="simple,head_width=1.2,"
                                                                           "head_length=1.0,tail_width=0.5",
                                                                           fc="0.75", ec="k"))
    ax.text(4.9, -0.75, "Newton's 2nd law\nFourier transform\nk$_{eq}$ = F(Ω) / X(Ω)", ha="center", fontsize=9.5)
    # equivalent spring
    xe = 8.5
    node(ax, (xe, 0.0), None, fc="tab:red", r=0.13)
    arrow(ax, (xe, 1.5), (xe, 0.2), color="tab:blue")
    ax.text(xe + 0.2, 1.2, "F(Ω)", color="tab:blue", fontsize=11)
    arrow(ax, (xe - 0.8, 0.8), (xe - 0.8, 0.0), color="tab:red", lw=1.0)
    ax.text(xe - 0.95, 0.45, "X(Ω)", color="tab:red", ha="right", fontsize=11)
    spring(ax, (xe, -0.13), (xe, yg), n_coils=8, width=0.3, label="k$_{eq}$(Ω)", color="tab:purple", fontsize=12)
    ground(ax, xe - 0.8, xe + 0.8, yg)
    ax.text(xe, 1.9, "equivalent (GEP)", ha="center", fontsize=10)
    ax.text(4.75, -5.1, r"$k_{eq}(\Omega) = k_b - \dfrac{k_b^2}{k_b + k(\Omega)_1 - \Omega^2 m_{bs}"
                        r" - \dfrac{k(\Omega)_1^2}{k(\Omega)_1 + k(\Omega)_2 - \Omega^2 m}}$     (10)",
            ha="center", va="center", fontsize=12)
    ax.set_title("Fig. 3 — Equivalence between support models")
    return fig, ax


# ====================================================================== Fig. 4
def _dof_set(ax, p, i, scale=1.0):
    """u (along x, oblique), w (along z, up), theta (about x), psi (about z) at a node."""
    x, y = p
    s = scale
    arrow(ax, (x, y), (x, y + 1.5 * s), color="tab:blue")
    ax.text(x + 0.12, y + 1.55 * s, f"w$_{i}$", color="tab:blue", fontsize=11, va="bottom")
    d = np.array([-0.75, -0.75]) * s
    arrow(ax, (x, y), (x + d[0], y + d[1]), color="tab:green")
    ax.text(x + d[0] - 0.1, y + d[1] - 0.1, f"u$_{i}$", color="tab:green", fontsize=11, ha="right", va="top")
    curved_arrow(ax, (x, y + 1.0 * s), 0.32 * s, 0.11 * s, -np.pi * 0.35, np.pi * 1.35, color="tab:purple",
                 label=f"ψ$_{i}$", label_at=(x + 0.55 * s, y + 1.05 * s))
    c = (x + 0.5 * d[0], y + 0.5 * d[1])
    curved_arrow(ax, c, 0.3 * s, 0.3 * s, np.pi * 0.1, np.pi * 1.6, color="tab:orange", label=f"θ$_{i}$",
                 label_at=(c[0] - 0.5 * s, c[1] + 0.22 * s))


@figure
def fig04_beam_element():
    """Fig. 4: the 3-node quadratic Timoshenko element with DOFs u, w, theta, psi at each node,
    and (b) its C0 quadratic shape functions N1, N2, N3 on xi in [-1, 1].

    Returns (fig, (ax_element, ax_shape)). Notebook: 02_timoshenko_element.ipynb
    """
    fig = plt.figure(figsize=(9.0, 6.6))
    gs = fig.add_gridspec(2, 1, height_ratios=[2.0, 1.0], hspace=0.25)
    ax = fig.add_subplot(gs[0])
    _canvas(None, (-3.6, 9.6), (-1.9, 2.9), ax)
    # element body
    ax.add_patch(FancyBboxPatch((0.0, -0.35), 8.0, 0.7, boxstyle="round,pad=0.0,rounding_size=0.25", fc=C_SHAFT,
                                ec="k", lw=1.0, zorder=1))
    ax.plot([-0.5, 8.9], [0, 0], "k-.", lw=0.6)
    for i, xn in enumerate((0.0, 4.0, 8.0), start=1):
        node(ax, (xn, 0.0), None, r=0.11)
        ax.text(xn + 0.15, -0.55, f"node {i}", fontsize=9, va="top")
        ax.text(xn + 0.15, -0.95, f"ξ = {i - 2:+d}" if i != 2 else "ξ = 0", fontsize=9, va="top", color="0.3")
        _dof_set(ax, (xn, 0.0), i)
    arrow(ax, (0.0, -1.55), (8.0, -1.55), style="<|-|>", lw=0.8)
    ax.text(4.0, -1.75, "L$_e$ (node 2 at the midpoint)", ha="center", va="top", fontsize=9)
    # triad
    o = np.array([-2.6, 1.4])
    arrow(ax, o, o + (1.0, 0.0))
    ax.text(*(o + (1.1, 0.0)), "y", va="center", fontsize=10)
    ax.text(*(o + (-0.9, -2.9)), "y: shaft axis (spin Ω)\nx: toward the viewer", va="top", fontsize=8, color="0.3")
    arrow(ax, o, o + (0.0, 1.0))
    ax.text(*(o + (0.0, 1.15)), "z", ha="center", fontsize=10)
    arrow(ax, o, o + (-0.5, -0.5))
    ax.text(*(o + (-0.6, -0.6)), "x", ha="right", va="top", fontsize=10)
    ax.set_title("Fig. 4 — (a) Beam finite element: 3 nodes, 4 DOFs per node (u, w, θ, ψ)")
    # shape functions
    axs = fig.add_subplot(gs[1])
    xi = np.linspace(-1, 1, 201)
    N, _ = shape_functions(xi)
    for k, lab in enumerate(("N$_1$ = ξ(ξ−1)/2", "N$_2$ = 1 − ξ²", "N$_3$ = ξ(ξ+1)/2")):
        axs.plot(xi, N[:, k], lw=1.8, label=lab)
    axs.axhline(0, color="k", lw=0.6)
    axs.set_xlabel("ξ = 2 (y − y$_2$) / L$_e$")
    axs.set_ylabel("N$_i$(ξ)")
    axs.set_title("(b) C0 quadratic shape functions (the same for u, w, θ and ψ)", fontsize=10)
    axs.set_ylim(-0.25, 1.5)
    axs.set_yticks([0.0, 0.25, 0.5, 0.75, 1.0])
    axs.legend(fontsize=8, loc="upper center", ncol=3, frameon=False)   # above the curves (all peak at 1)
    axs.grid(True, alpha=0.3)
    return fig, np.array([ax, axs])


# ====================================================================== Fig. 6
@figure
def fig06_primary_vs_compound():
    """Fig. 6: (a) primary system with pre-defined boundaries (reference springs k_ref at I and J),
    its modes computed once (Eq. 30-32); (b) compound system with GEP, k_eq(Omega) at I and J
    (Eq. 29, 33-36).

    Returns (fig, (ax_a, ax_b)). Notebook: 04_support_models.ipynb
    """
    fig, axs = plt.subplots(2, 1, figsize=(8.5, 7.6))
    for ax, which in zip(axs, ("a", "b")):
        _canvas(None, (-1.8, 11.8), (-3.4, 1.5), ax)
        xs = _rotor_line(ax, 0.0, 10.0, 0.0, 11, disc_at=5, node_labels={0: "Node 1", 10: "Node n"})
        for idx, name in ((1, "I"), (9, "J")):
            x = xs[idx]
            node(ax, (x, 0.0), None, fc="tab:red", r=0.12)
            ax.text(x, 0.5, f"Node {name}", ha="center", fontsize=10, color="tab:red")
            if which == "a":
                spring(ax, (x, -0.14), (x, -2.3), n_coils=6, width=0.25, label="k$_{ref}$", color="0.3")
            else:
                spring(ax, (x, -0.14), (x, -2.3), n_coils=6, width=0.25, label="k$_{eq}$(Ω)", color="tab:purple",
                       fontsize=11)
            ground(ax, x - 0.7, x + 0.7, -2.3)
        if which == "a":
            ax.set_title("(a) Primary system with pre-defined boundaries")
            ax.text(5.0, -1.6, "M q̈ + G q̇ + K q = f   (30)\nmodes Λ, Θ, Ψ computed once (31)–(32)",
                    ha="center", va="center", fontsize=9.5)
        else:
            ax.set_title("(b) Compound system with GEP")
            ax.text(5.0, -1.6, "M q̈ + G q̇ + (K + K$_{eq}$(Ω)) q = f   (29)\n"
                    "Q = Θ D(Ω)$^{-1}$ Ψ$^T$ F   (33)–(36)", ha="center", va="center", fontsize=9.5)
    axs[0].text(5.0, -3.1, "the reference springs are part of the primary system; (b) then adds k$_{eq}$ − k$_{ref}$",
                ha="center", fontsize=8, color="0.3")
    fig.suptitle("Fig. 6 — Primary and compound system through GEP", y=0.98)
    fig.tight_layout()
    return fig, axs
