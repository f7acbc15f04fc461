"""Viscoelastic material plots (Eq. 1-5): storage modulus, loss factor, reduced-frequency nomogram.

Not paper figures (the paper shows none for the material). Frequencies at the edge in Hz,
moduli in MPa, temperatures in degC; the model is evaluated in SI (rad/s, Pa, K).

Notebook: 01_viscoelastic_material.ipynb
"""
import numpy as np

from ..viscoelastic import load_table4
from ..units import MPA, celsius_to_kelvin, hz_to_rad_s, kelvin_to_celsius, rad_s_to_hz
from .common import new_figure, plt

DEFAULT_TEMPERATURES_C = (0.0, 25.0, 50.0, 75.0)   #: isotherms of the plots [degC]
DEFAULT_FREQUENCY_HZ = np.logspace(-1, 4, 300)     #: 0.1 Hz .. 10 kHz
ROTOR_BAND_HZ = (0.0, 250.0)                       #: 0..15000 rpm, the didactic rotor's speed range


def _materials(materials):
    if materials is None:
        return list(load_table4().values())
    return list(materials.values()) if isinstance(materials, dict) else list(materials)


def plot_modulus_vs_frequency(materials=None, temperatures_K=None, frequency_hz=None, band_hz=ROTOR_BAND_HZ):
    """Storage modulus Re G [MPa] and loss factor eta [-] against frequency at several temperatures.

    Eq. (5) with the WLF shift of Eq. (2). One column per material (default: both Table 4
    materials), isotherms as curves, the rotor's speed band shaded.

    Parameters
    ----------
    materials : dict or sequence of FractionalMaterial, optional
    temperatures_K : sequence of float, optional
        Temperatures [K] (default 0, 25, 50, 75 degC), each above the material's T0 - phi2.
    frequency_hz : array_like, optional
        Frequencies [Hz], > 0 (default 0.1 Hz - 10 kHz, log spaced).
    band_hz : (float, float) or None
        Frequency band [Hz] to shade.

    Returns
    -------
    fig, ax : ax is a (2, n_materials) array (row 0 storage modulus, row 1 loss factor).

    Notebook: 01_viscoelastic_material.ipynb
    """
    mats = _materials(materials)
    T = celsius_to_kelvin(DEFAULT_TEMPERATURES_C) if temperatures_K is None else np.atleast_1d(temperatures_K)
    f = DEFAULT_FREQUENCY_HZ if frequency_hz is None else np.asarray(frequency_hz, dtype=float)
    w = hz_to_rad_s(f)
    fig, ax = plt.subplots(2, len(mats), figsize=(4.0 * len(mats) + 1.0, 6.0), sharex=True, squeeze=False)
    cmap = plt.get_cmap("coolwarm")
    for j, mat in enumerate(mats):
        for i, t in enumerate(T):
            c = cmap(i / max(len(T) - 1, 1))
            lab = f"{float(kelvin_to_celsius(t)):.0f} °C"
            ax[0, j].loglog(f, mat.storage_modulus(w, t) / MPA, color=c, label=lab)
            ax[1, j].semilogx(f, mat.loss_factor(w, t), color=c, label=lab)
        ax[0, j].axhline(mat.G0 / MPA, color="k", ls=":", lw=1)
        ax[0, j].axhline(mat.G1 / MPA, color="k", ls=":", lw=1)
        ax[0, j].annotate("G$_1$ (glassy)", (f[0], mat.G1 / MPA), xytext=(3, -11), textcoords="offset points",
                          fontsize=8)
        ax[0, j].annotate("G$_0$ (rubbery)", (f[0], mat.G0 / MPA), xytext=(3, 3), textcoords="offset points",
                          fontsize=8)
        ax[0, j].set_title(mat.name)
        ax[0, j].set_ylabel("Storage modulus Re G [MPa]")
        ax[1, j].set_ylabel("Loss factor η [-]")
        ax[1, j].set_xlabel("Frequency [Hz]")
        for a in ax[:, j]:
            if band_hz is not None:
                a.axvspan(max(band_hz[0], f[0]), band_hz[1], color="0.85", zorder=0)
            a.grid(True, which="both", alpha=0.3)
        ax[0, j].set_ylim(mat.G0 / MPA / 2, mat.G1 / MPA * 2)
    ax[1, 0].legend(fontsize=8, title="T", title_fontsize=8)
    if band_hz is not None:
        ax[1, -1].text(band_hz[1], ax[1, -1].get_ylim()[1] * 0.95, " rotor band ", ha="right", va="top", fontsize=8)
    fig.tight_layout()
    return fig, ax


def plot_material_at_temperature(temperature_K, materials=None, frequency_hz=None, band_hz=ROTOR_BAND_HZ):
    """Both Table 4 materials at one temperature: storage modulus and loss factor (for the slider).

    Parameters
    ----------
    temperature_K : float
        [K], above every material's WLF singularity T0 - phi2.

    Returns (fig, (ax_modulus, ax_loss)). Notebook: 01_viscoelastic_material.ipynb
    """
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
    draw_material_at_temperature(axes, temperature_K, materials, frequency_hz, band_hz)
    fig.tight_layout()
    return fig, tuple(axes)


def draw_material_at_temperature(axes, temperature_K, materials=None, frequency_hz=None, band_hz=ROTOR_BAND_HZ):
    """Draw :func:`plot_material_at_temperature` into two existing axes; returns the artists that
    :func:`update_material_at_temperature` changes (a live slider moves them in place).

    Notebook: 01_viscoelastic_material.ipynb
    """
    a, b = axes
    mats = _materials(materials)
    f = DEFAULT_FREQUENCY_HZ if frequency_hz is None else np.asarray(frequency_hz, dtype=float)
    art = {"f": f, "materials": mats, "lines": []}
    for mat, c in zip(mats, ("tab:purple", "tab:green", "tab:brown")):
        g, = a.loglog(f, f * 0 + 1.0, color=c, label=mat.name)
        eta, = b.semilogx(f, f * 0, color=c, label=mat.name)
        peak, = b.plot([], [], "o", color=c, mfc="none")
        art["lines"].append((g, eta, peak))
    for x in (a, b):
        if band_hz is not None:
            x.axvspan(max(band_hz[0], f[0]), band_hz[1], color="0.85", zorder=0)
        x.grid(True, which="both", alpha=0.3)
        x.set_xlabel("Frequency [Hz]")
    a.set_ylabel("Storage modulus Re G [MPa]")
    b.set_ylabel("Loss factor η [-]")
    a.legend(fontsize=8)
    art["title"] = a.figure.suptitle("")
    update_material_at_temperature(art, temperature_K)
    return art


def update_material_at_temperature(artists, temperature_K):
    """Move the curves drawn by :func:`draw_material_at_temperature` to another temperature [K]
    (artists' data and the y limits; nothing is rebuilt).

    Notebook: 01_viscoelastic_material.ipynb
    """
    f, w = artists["f"], hz_to_rad_s(artists["f"])
    gmin, gmax, emax = np.inf, 0.0, 0.0
    for mat, (g, eta, peak) in zip(artists["materials"], artists["lines"]):
        G = mat.storage_modulus(w, temperature_K) / MPA
        e = mat.loss_factor(w, temperature_K)
        g.set_ydata(G)
        eta.set_ydata(e)
        fp = rad_s_to_hz(mat.peak_loss_reduced_frequency() / mat.shift_factor(temperature_K))
        peak.set_data(([fp], [mat.peak_loss_factor()]) if f[0] <= fp <= f[-1] else ([], []))
        gmin, gmax, emax = min(gmin, G.min()), max(gmax, G.max()), max(emax, e.max(), mat.peak_loss_factor())
    a, b = artists["lines"][0][0].axes, artists["lines"][0][1].axes
    a.set_ylim(gmin / 1.5, gmax * 1.5)
    b.set_ylim(0.0, 1.08 * emax)
    artists["title"].set_text(f"T = {float(kelvin_to_celsius(temperature_K)):.1f} °C ({float(temperature_K):.2f} K);"
                              " circles: loss-factor peak; grey: rotor band")
    return artists


ISOTHERM_CMAP = plt.get_cmap("plasma")   #: colours of the nomogram's isotherms (a 0-0.85 slice: no pale yellow)


def plot_nomogram(material, temperatures_K=None, reduced_hz=None, frequency_limits_hz=(1e-1, 1e4)):
    """Reduced-frequency nomogram (ISO 10112 style) of one material.

    Bottom axis: reduced frequency f_r = f alpha(T) [Hz] (Eq. 3); left axis: storage modulus
    [MPa] and loss factor; right axis: frequency f [Hz]; the slanted lines are isotherms
    log f = log f_r - log alpha(T). To read the material at (f, T): go across from f on the
    right axis to the isotherm T, then down to f_r and up to the curves.

    Parameters
    ----------
    material : FractionalMaterial
    temperatures_K : sequence of float, optional
        Isotherms [K] (default every 20 degC from -20 degC, inside the material's validity range
        ``material.validity_range()``; -20..80 degC for the Table 4 materials).
    reduced_hz : array_like, optional
        Reduced frequencies [Hz] of the curves.
    frequency_limits_hz : (float, float)
        Range of the right axis [Hz].

    Returns (fig, (ax, ax_loss, ax_freq)). Notebook: 01_viscoelastic_material.ipynb
    """
    if temperatures_K is None:
        lo, hi = material.validity_range()
        temperatures_K = [t for t in celsius_to_kelvin(np.arange(-20.0, 101.0, 20.0))
                          if t > material.T_min + 1.0 and lo - 1e-9 <= t <= hi + 1e-9]
    fr = np.logspace(-6, 10, 400) if reduced_hz is None else np.asarray(reduced_hz, dtype=float)
    wr = hz_to_rad_s(fr)
    x = material.b1 * (1j * wr) ** material.beta     # Eq. (5) at T = T0 (alpha = 1): G(Omega_r)
    G = (material.G0 + material.G1 * x) / (1.0 + x)
    fig, ax = new_figure(figsize=(7.5, 5.0))
    ax.loglog(fr, G.real / MPA, "k-", lw=2, label="Re G [MPa]")
    ax.set_xlabel("Reduced frequency f$_r$ = f α(T) [Hz]")
    ax.set_ylabel("Storage modulus Re G [MPa]")
    ax.set_ylim(material.G0 / MPA / 3, material.G1 / MPA * 3)
    axl = ax.twinx()
    axl.spines["right"].set_position(("axes", 1.13))
    axl.semilogx(fr, G.imag / G.real, "k--", lw=2, label="loss factor η")
    axl.set_ylabel("Loss factor η [-]")
    axl.set_ylim(0, 1.1 * np.max(G.imag / G.real))
    axf = ax.twinx()
    axf.set_yscale("log")
    axf.set_ylim(*frequency_limits_hz)
    axf.set_ylabel("Frequency f [Hz]")
    tt = list(temperatures_K)
    for i, t in enumerate(tt):
        # cold (dark blue) to hot (orange): saturated colours, none pale against the white background
        col = ISOTHERM_CMAP(0.85 * i / max(len(tt) - 1, 1))
        a = material.shift_factor(t)
        fline = np.array(frequency_limits_hz)
        axf.plot(fline * a, fline, color=col, lw=1.3)
        # label at the top end if visible
        xt = frequency_limits_hz[1] * a
        if fr[0] < xt < fr[-1]:
            axf.annotate(f"{float(kelvin_to_celsius(t)):.0f} °C", (xt, frequency_limits_hz[1]), xytext=(0, 3),
                         textcoords="offset points", fontsize=8, ha="center", rotation=45, color=col,
                         fontweight="bold")
    ax.set_xlim(fr[0], fr[-1])
    ax.grid(True, which="major", alpha=0.3)
    ax.set_title(f"Reduced-frequency nomogram: {material.name} (T$_0$ = {material.T0:.1f} K)", pad=28)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = axl.get_legend_handles_labels()
    # on the top-most axes with an opaque frame: over the isotherms, not under them
    axf.legend(h1 + h2, l1 + l2, loc="center left", fontsize=8, framealpha=1.0)
    fig.tight_layout()
    return fig, (ax, axl, axf)


def plot_support_stiffness(supports, frequency_hz=None, labels=None):
    """Equivalent dynamic stiffness of supports at the rotor node (GEP, Eq. 10): |k_eq| [N/m] and
    its phase arg k_eq [deg] (0: elastic, 90: purely dissipative) against frequency.

    Parameters
    ----------
    supports : ChainSupport or sequence of ChainSupport
        Isotropic supports; the (x, x) entry of ``dynamic_stiffness`` is drawn.
    frequency_hz : array_like, optional
        Frequencies [Hz], > 0 (default 1-250 Hz, the didactic rotor's band).
    labels : sequence of str, optional

    Returns (fig, (ax_abs, ax_phase)). Notebook: 04_support_models.ipynb
    """
    sups = list(supports) if isinstance(supports, (list, tuple)) else [supports]
    f = np.linspace(1.0, 250.0, 400) if frequency_hz is None else np.asarray(frequency_hz, dtype=float)
    w = hz_to_rad_s(f)
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.0, 5.6), sharex=True)
    for k, s in enumerate(sups):
        kx = s.dynamic_stiffness(w)[:, 0, 0]
        lab = labels[k] if labels is not None else getattr(s, "name", f"support {k + 1}")
        a.semilogy(f, np.abs(kx), label=lab)
        b.plot(f, np.rad2deg(np.angle(kx)), label=lab)
    a.set_ylabel("|k$_{eq}$(Ω)| [N/m]")
    b.set_ylabel("arg k$_{eq}$ [°]")
    b.set_xlabel("Frequency [Hz]")
    for x in (a, b):
        x.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)
    a.set_title("Equivalent dynamic stiffness of the support at the rotor node (Eq. 10)")
    fig.tight_layout()
    return fig, (a, b)
