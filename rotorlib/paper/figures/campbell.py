"""Campbell diagrams of the didactic rotor on viscoelastic supports (Fig. 5 a, b, c).

With frequency-dependent supports the state-space eigenproblem, Eq. (13)-(17), holds the
stiffness K_c(Omega) at a *trial* excitation frequency Omega. At a fixed spin the damped
frequencies omega_i(Omega) form the auxiliary Campbell diagram (Fig. 5b); a true natural
frequency is where omega_i(Omega) = Omega. Those crossings against spin give the Campbell
diagram (Fig. 5a); the whole surface omega_i(spin, Omega) is the 3D Campbell (Fig. 5c).
The surface and its crossings are computed by :func:`rotorlib.modal.campbell_surface` and
:func:`rotorlib.modal.surface_crossings`; Fig. 5b's auxiliary Campbell and its refined crossings by
:func:`auxiliary_campbell_fast` and :func:`refined_crossings` (one spin of the same surface: the didactic
rotor on VE supports is isotropic, so campbell_surface's split solver applies). Units at the edge: spin in
rpm, frequencies in Hz.

Notebook: 05_campbell.ipynb
"""
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq
from matplotlib.cm import ScalarMappable
from matplotlib.colors import BoundaryNorm

from ... import checks
from ...modal import (campbell_surface, crossings, modal_analysis, split_degenerate,
                      surface_crossings)
from ...plots.campbell import WHIRL_STYLE, branches
from ...plots.common import new_figure, plt
from ...units import hz_to_rad_s, rad_s_to_hz, rad_s_to_rpm, rpm_to_rad_s
from .. import results
from ..cases import system
from .registry import figure


#: default grids of Fig. 5 (13 x 36 = 468 modal analyses of the 76-DOF system). The trial range reaches
#: 120 Hz so that every branch found at rest -- the highest, forward, pair rises from 96 Hz to
#: 105 Hz at 6000 rpm -- stays inside the computed window and on the plot over the whole spin range.
FIG5_SPINS_RPM = np.linspace(0.0, 6000.0, 13)


FIG5_TRIAL_HZ = np.linspace(2.0, 120.0, 36)


FIG5B_SPIN_RPM = 3000.0


FIG5B_TRIAL_HZ = np.linspace(1.0, 120.0, 54)


N_MODES = 8


def didactic_ve_system(design=None):
    """The didactic rotor on the optimised VE supports (``rotorlib.paper.results.optimum``).

    Parameters
    ----------
    design : tuple (h1 [m], h2 [m], m [kg]), optional
        Default: the paper-style optimum of notebook 08.
    """
    if design is None:
        design = tuple(results.optimum("didactic").x)
    return system("didactic", "ve", design=tuple(design))


@lru_cache(maxsize=1)
def _default_surface():
    """The Fig. 5 surface of the default system on the default grid, cached (shared by Figs. 5a and 5c)."""
    return campbell_surface(didactic_ve_system(), rpm_to_rad_s(FIG5_SPINS_RPM), hz_to_rad_s(FIG5_TRIAL_HZ))


def auxiliary_campbell_fast(system, spin, trial_omegas, n_modes=N_MODES):
    """:func:`rotorlib.modal.auxiliary_campbell` [rad/s], (n_trial, n_modes), as one spin of
    :func:`rotorlib.modal.campbell_surface` (the same modes -- the n_modes lowest of
    :func:`rotorlib.modal.modal_analysis` at each trial frequency -- by its fast path for an
    isotropic system).

    Parameters
    ----------
    system : RotorSystem
    spin : float
        Spin speed [rad/s], >= 0.
    trial_omegas : array_like
        Trial frequencies [rad/s], > 0.
    n_modes : int
        Modes kept [-].

    Examples
    --------
    >>> from rotorlib.modal import auxiliary_campbell
    >>> s = didactic_ve_system()
    >>> a = auxiliary_campbell_fast(s, 300.0, [200.0, 400.0], n_modes=4)
    >>> bool(np.allclose(a, auxiliary_campbell(s, 300.0, [200.0, 400.0], n_modes=4), rtol=1e-9))
    True

    Notebook: 05_campbell.ipynb
    """
    spin = float(checks.nonnegative("spin", spin, "rad/s"))
    return campbell_surface(system, [spin], trial_omegas, n_modes=n_modes).frequencies[0]


def refined_crossings(system, spin, trial_omegas, aux, xtol=1e-8):
    """:func:`rotorlib.modal.crossings` refined on the model: [(mode index, frequency [rad/s])].

    The sign changes of omega_i(Omega) - Omega on the trial grid, each refined by Brent's method to
    ``xtol`` (relative) with omega_i(Omega) from :func:`auxiliary_campbell_fast` at one trial frequency
    (what :func:`~rotorlib.modal.crossings` does with :func:`~rotorlib.modal.modal_analysis`).

    Parameters
    ----------
    system : RotorSystem
    spin : float
        Spin speed [rad/s], >= 0.
    trial_omegas : array_like
        Increasing trial frequencies [rad/s] of ``aux``.
    aux : ndarray (n_trial, n_modes)
        The auxiliary Campbell [rad/s] on ``trial_omegas``.
    xtol : float
        Relative tolerance [-] of the refined frequencies.

    Examples
    --------
    >>> s = didactic_ve_system()
    >>> trial = hz_to_rad_s(np.linspace(5.0, 40.0, 8))
    >>> aux = auxiliary_campbell_fast(s, 0.0, trial, n_modes=2)
    >>> fast = refined_crossings(s, 0.0, trial, aux)
    >>> slow = crossings(trial, aux, s, 0.0)
    >>> [i for i, _ in fast] == [i for i, _ in slow], bool(np.allclose([x for _, x in fast], [x for _, x in slow], rtol=1e-7))
    (True, True)

    Notebook: 05_campbell.ipynb
    """
    trial = checks.grid("trial_omegas", trial_omegas, allow_zero=False, increasing=True)
    out = []
    for i, x in crossings(trial, aux):
        j = int(np.clip(np.searchsorted(trial, x, side="right") - 1, 0, len(trial) - 2))
        def f(w, i=i):
            fr = auxiliary_campbell_fast(system, spin, [w], n_modes=i + 1)[0]
            return fr[i] - w
        try:
            x = brentq(f, trial[j], trial[j + 1], xtol=xtol * trial[j + 1])
        except ValueError:
            pass
        out.append((i, x))
    return out


@figure
def fig05a_campbell(system=None, surface=None, points=None, max_hz=None):
    """Fig. 5a: Campbell diagram of the didactic rotor on the optimised VE supports.

    Natural frequencies (crossings of the auxiliary Campbell, Eq. 13-17) [Hz] against spin
    0-6000 rpm; forward / backward whirl marked; the 1x line. (The paper's axis stops at
    80 Hz; ours shows every branch of the trial range.)

    Parameters
    ----------
    system : RotorSystem, optional
        Default :func:`didactic_ve_system`.
    surface : CampbellSurface, optional
        Precomputed :func:`campbell_surface` (default grid: 13 spins x 36 trial frequencies,
        0-6000 rpm x 2-120 Hz).
    points : list, optional
        Precomputed :func:`surface_crossings`.
    max_hz : float, optional
        Upper limit of the frequency axis [Hz]; default the top of the trial range
        (``FIG5_TRIAL_HZ``, 120 Hz), so that no computed branch leaves the plot.

    Returns (fig, ax). Notebook: 05_campbell.ipynb
    """
    if points is None:
        if surface is None:
            surface = _default_surface() if system is None else campbell_surface(
                system, rpm_to_rad_s(FIG5_SPINS_RPM), hz_to_rad_s(FIG5_TRIAL_HZ))
        points = surface_crossings(surface)
    fig, ax = new_figure()
    for j, (wh, st) in enumerate(WHIRL_STYLE.items()):
        s, br = branches(points, wh)
        if len(s):
            rpm = rad_s_to_rpm(s)
            # markers on alternate spins (forward on even, backward on odd): a forward / backward pair
            # that coincides (at rest, or on a branch that does not split) shows both markers
            ax.plot(rpm, rad_s_to_hz(br), color=st["color"], marker=st["marker"], ms=5, lw=1.2,
                    markevery=(j % 2, 2))
            ax.plot([], [], color=st["color"], marker=st["marker"], label=st["label"])
    spins_rpm = rad_s_to_rpm(np.array(sorted({p[0] for p in points})))
    ax.plot(spins_rpm, spins_rpm / 60.0, "k--", lw=1, label="1× (ω = Ω$_{rpm}$)")
    if max_hz is None:
        max_hz = float(FIG5_TRIAL_HZ.max()) if surface is None else float(rad_s_to_hz(surface.trial_omegas.max()))
    ax.set_xlim(0, spins_rpm.max())
    ax.set_ylim(0, max_hz)
    ax.set_xlabel("Spin speed [rpm]")
    ax.set_ylabel("Natural frequency [Hz]")
    ax.set_title("Fig. 5a — Campbell diagram, didactic rotor on VE supports", pad=24)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=3, fontsize=8, frameon=False)  # above the branches
    return fig, ax


@figure
def fig05b_auxiliary_campbell(system=None, spin_rpm=FIG5B_SPIN_RPM, trial_hz=None, aux=None, points=None,
                              n_modes=N_MODES):
    """Fig. 5b: auxiliary Campbell diagram at a fixed spin.

    omega_i [Hz] computed with K_c at each trial frequency Omega [Hz] (1-120 Hz), the line
    omega = Omega and its crossings (the true natural frequencies at that spin).

    Parameters
    ----------
    system : RotorSystem, optional
        Default :func:`didactic_ve_system`.
    spin_rpm : float
        Spin speed [rpm] (edge unit), >= 0.
    trial_hz : array_like, optional
        Trial frequencies [Hz] (default ``FIG5B_TRIAL_HZ``: 54 points, 1-120 Hz).
    aux : ndarray (nt, n_modes), optional
        Precomputed :func:`rotorlib.modal.auxiliary_campbell` [rad/s] on ``trial_hz``.
    points : list of (mode, frequency [rad/s]), optional
        Precomputed :func:`rotorlib.modal.crossings`.

    Returns (fig, ax). Notebook: 05_campbell.ipynb
    """
    trial = hz_to_rad_s(FIG5B_TRIAL_HZ if trial_hz is None else trial_hz)
    spin = float(rpm_to_rad_s(checks.nonnegative("spin_rpm", spin_rpm, "rpm")))
    if aux is None or points is None:
        system = didactic_ve_system() if system is None else system
        if aux is None:
            aux = auxiliary_campbell_fast(system, spin, trial, n_modes=n_modes)
        if points is None:
            points = refined_crossings(system, spin, trial, aux)
    whirl = None
    if system is not None:
        m = modal_analysis(system, spin, trial_omega=float(np.median(trial)), n_modes=aux.shape[1])
        pts = split_degenerate([[0.0, k, f, w] for k, (f, w) in enumerate(zip(m.damped_frequency, m.whirl))])
        whirl = [p[3] for p in sorted(pts, key=lambda p: p[1])]
    fig, ax = new_figure()
    th = rad_s_to_hz(trial)
    for k in range(aux.shape[1]):
        st = WHIRL_STYLE.get(whirl[k], {}) if whirl is not None and k < len(whirl) else {}
        ax.plot(th, rad_s_to_hz(aux[:, k]), color=st.get("color", "0.3"), lw=1.3,
                ls="-" if st.get("marker") == "^" else "--")
    for wh, st in WHIRL_STYLE.items():
        ax.plot([], [], color=st["color"], ls="-" if wh == "forward" else "--", label=f"ω$_i$(Ω), {wh}")
    ax.plot(th, th, "k-", lw=1, label="ω = Ω")
    xs = rad_s_to_hz(np.array([x for _, x in points]))
    ax.plot(xs, xs, "o", mfc="none", mec="k", ms=8, label="crossings (natural frequencies)")
    for x in np.unique(np.round(xs, 1)):
        ax.annotate(f"{x:.1f} Hz", (x, x), xytext=(7, -13), textcoords="offset points", fontsize=8)
    ax.set_xlim(0, th.max())
    ax.set_ylim(0, th.max())
    ax.set_xlabel("Trial excitation frequency Ω [Hz]")
    ax.set_ylabel("Natural frequency ω$_i$ [Hz]")
    ax.set_title(f"Fig. 5b — Auxiliary Campbell diagram at {float(spin_rpm):.0f} rpm")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    return fig, ax


@figure
def fig05c_campbell_3d(system=None, surface=None, points=None, n_surfaces=N_MODES):
    """Fig. 5c: 3D Campbell diagram, omega_i over (spin [rpm], trial frequency [Hz]).

    Surfaces of the lowest ``n_surfaces`` modes, the plane omega = Omega (grey) and the
    crossing curves (the Campbell diagram of Fig. 5a) drawn on them.

    Parameters
    ----------
    system : RotorSystem, optional
    surface : CampbellSurface, optional
        Default: 13 spins (0-6000 rpm) x 36 trial frequencies (2-120 Hz).
    points : list, optional
        Precomputed :func:`surface_crossings`.

    Returns (fig, ax) with a 3D axes. Notebook: 05_campbell.ipynb
    """
    if surface is None:
        surface = _default_surface() if system is None else campbell_surface(
            system, rpm_to_rad_s(FIG5_SPINS_RPM), hz_to_rad_s(FIG5_TRIAL_HZ))
    if points is None:
        points = surface_crossings(surface)
    fig = plt.figure(figsize=(8.0, 6.2))
    ax = fig.add_subplot(projection="3d")
    S, W = np.meshgrid(rad_s_to_rpm(surface.spins) / 1000.0, rad_s_to_hz(surface.trial_omegas), indexing="ij")
    n = min(n_surfaces, surface.frequencies.shape[2])
    n_pairs = (n + 1) // 2
    cmap = plt.get_cmap("viridis", n_pairs)   # one colour per pair of surfaces (i = 2p-1, 2p)
    for k in range(n):
        ax.plot_surface(S, W, rad_s_to_hz(surface.frequencies[:, :, k]), color=cmap(k // 2),
                        alpha=0.35, linewidth=0.15, edgecolor="0.3", shade=False)
    ax.plot_wireframe(S, W, W, color="0.55", linewidth=0.3, rstride=2, cstride=3)
    zmax = float(rad_s_to_hz(surface.trial_omegas).max())
    for wh, st in WHIRL_STYLE.items():
        s, br = branches(points, wh)
        if len(s):
            for k in range(br.shape[1]):
                f = rad_s_to_hz(br[:, k])
                ok = np.isfinite(f) & (f <= zmax)
                ax.plot(rad_s_to_rpm(s[ok]) / 1000.0, f[ok], f[ok], color=st["color"], lw=2.2, marker=st["marker"],
                        ms=3, zorder=10)
            ax.plot([], [], color=st["color"], marker=st["marker"], label=f"ω$_i$ = Ω: {wh} whirl")
    ax.plot([], [], color="0.55", lw=0.8, label="plane ω = Ω")
    ax.set_xlabel("Spin speed [rpm × 1000]")
    ax.set_ylabel("Trial frequency Ω [Hz]")
    ax.set_zlabel("Natural frequency ω$_i$ [Hz]")
    ax.set_zlim(0, zmax)
    ax.set_title("Fig. 5c — 3D Campbell diagram: surfaces ω$_i$(Ω$_{rpm}$, Ω)")
    ax.view_init(elev=18, azim=-50)
    ax.legend(loc="upper left", fontsize=8)
    sm = ScalarMappable(norm=BoundaryNorm(np.arange(n_pairs + 1) + 0.5, n_pairs), cmap=cmap)
    cb = fig.colorbar(sm, ax=ax, shrink=0.6, pad=0.1, ticks=np.arange(1, n_pairs + 1))
    cb.set_ticklabels([f"{2 * p - 1}-{2 * p}" for p in range(1, n_pairs + 1)])
    cb.set_label("surface ω$_i$, i (sorted at each point, in pairs)")
    return fig, ax
