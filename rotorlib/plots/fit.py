"""Plots of DMA data and of a material fitted to it (each returns (fig, ax), never shows).

Frequencies in Hz, moduli in MPa, temperatures in degC at the edge.

Notebook: 17_your_material.ipynb
"""
import matplotlib.pyplot as plt
import numpy as np

from ..units import MPA, ZERO_CELSIUS
from .common import new_figure


def _colors(n):
    cmap = plt.get_cmap("coolwarm")
    return [cmap(i / max(n - 1, 1)) for i in range(n)]


def plot_isotherms(df, title=None):
    """Raw isotherms of a DMA table: storage and loss modulus [MPa] against frequency [Hz].

    Parameters
    ----------
    df : pandas.DataFrame
        From :func:`rotorlib.read_dma_csv` (its own modulus kind, E or G).
    title : str, optional

    Returns
    -------
    (fig, (ax_storage, ax_loss))

    Examples
    --------
    >>> from rotorlib.dma import read_dma_csv, example_path
    >>> fig, ax = plot_isotherms(read_dma_csv(example_path()))
    >>> len(ax[0].lines)
    21

    Notebook: 17_your_material.ipynb
    """
    sym = "E" if df.attrs.get("modulus") == "tensile" else "G"
    fig, ax = new_figure(1, 2, figsize=(10.0, 4.2))
    n = int(df["isotherm"].max()) + 1
    for k, c in zip(range(n), _colors(n)):
        d = df[df["isotherm"] == k].sort_values("frequency_hz")
        lab = f"{float(d['isotherm_temperature_k'].iloc[0]) - ZERO_CELSIUS:.0f} °C"
        ax[0].loglog(d["frequency_hz"], d["storage_pa"] / MPA, "o-", ms=3, color=c, label=lab)
        ax[1].loglog(d["frequency_hz"], d["loss_pa"] / MPA, "o-", ms=3, color=c, label=lab)
    ax[0].set_ylabel(f"Storage modulus {sym}' [MPa]")
    ax[1].set_ylabel(f"Loss modulus {sym}'' [MPa]")
    for a in ax:
        a.set_xlabel("Frequency f [Hz]")
        a.grid(True, which="both", alpha=0.3)
    ax[1].legend(fontsize=6, ncol=2, loc="best")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig, ax


def plot_shift_factors(fit):
    """Fitted WLF shift log10 a_T (Eq. 2) against the model-free one from overlapping isotherms.

    Both relative to the fit's reference isotherm; the estimated glass transition is marked.

    Parameters
    ----------
    fit : MaterialFit

    Returns
    -------
    (fig, ax)

    Examples
    --------
    >>> from rotorlib.material_fit import fit_example
    >>> fig, ax = plot_shift_factors(fit_example())                   # Butylic, 2 % noise: one fit shared by these examples
    >>> ax.get_ylabel()
    'log10 a_T [-]'

    Notebook: 17_your_material.ipynb
    """
    s = fit.shift_factors
    fig, ax = new_figure()
    ax.plot(s["temperature_c"], s["log10_aT_data"], "ko", label="model-free (overlapping isotherms)")
    tt = np.linspace(fit.material.T_valid[0], fit.material.T_valid[1], 200)
    ref_T = float(s["temperature_k"].iloc[fit.reference_isotherm])
    la = np.array([fit.material.log10_shift_factor(t) for t in tt]) - fit.material.log10_shift_factor(ref_T)
    ax.plot(tt - ZERO_CELSIUS, la, "r-", label=f"WLF fit ({fit.model}-parameter)")
    if fit.tg_k is not None:
        ax.axvline(fit.tg_k - ZERO_CELSIUS, color="0.5", ls=":", label="Tg (loss peak at 1 Hz)")
    ax.set_xlabel("Temperature [°C]")
    ax.set_ylabel("log10 a_T [-]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig, ax


def plot_fit_nomogram(fit, title=None):
    """Fig. 3-style master curves: storage and loss modulus and loss factor against reduced
    frequency f a(T) [Hz], the model (line) over the data points (markers, shifted by the fitted WLF).

    Parameters
    ----------
    fit : MaterialFit
    title : str, optional

    Returns
    -------
    (fig, (ax_modulus, ax_loss_factor))

    Examples
    --------
    >>> from rotorlib.material_fit import fit_example
    >>> fig, ax = plot_fit_nomogram(fit_example())                   # Butylic, 2 % noise: one fit shared by these examples
    >>> ax[0].get_xscale()
    'log'

    Notebook: 17_your_material.ipynb
    """
    m, d = fit.material, fit.data
    a = np.array([m.shift_factor(t) for t in d["temperature_k"]])
    fr = d["frequency_hz"] * a
    lo, hi = np.log10(fr.min()) - 1.0, np.log10(fr.max()) + 1.0
    frm = np.logspace(lo, hi, 400)
    G = m.shear_modulus(2 * np.pi * frm, m.T0)
    fig, ax = new_figure(2, 1, figsize=(7.0, 7.0), sharex=True)
    n = int(d["isotherm"].max()) + 1
    for k, c in zip(range(n), _colors(n)):
        sel = d["isotherm"] == k
        ax[0].loglog(fr[sel], d["storage_pa"][sel] / MPA, "o", ms=3, color=c)
        ax[0].loglog(fr[sel], d["loss_pa"][sel] / MPA, "s", ms=3, mfc="none", color=c)
        ax[1].semilogx(fr[sel], d["loss_pa"][sel] / d["storage_pa"][sel], "o", ms=3, color=c)
    ax[0].loglog(frm, G.real / MPA, "k-", lw=2, label="G' model")
    ax[0].loglog(frm, G.imag / MPA, "k--", lw=2, label="G'' model")
    ax[1].semilogx(frm, G.imag / G.real, "k-", lw=2, label="η model")
    ax[0].set_ylabel("Shear modulus [MPa]")
    ax[1].set_ylabel("Loss factor η [-]")
    ax[1].set_xlabel(f"Reduced frequency f a(T) [Hz], T0 = {m.T0 - ZERO_CELSIUS:.1f} °C")
    ax[0].legend(title="markers: data (colour = isotherm)", fontsize=8)
    for x in ax:
        x.grid(True, which="both", alpha=0.3)
    if title:
        ax[0].set_title(title)
    return fig, ax


def plot_residuals(fit):
    """Residuals log10(model / data) of G' and G'' against temperature, per point.

    Parameters
    ----------
    fit : MaterialFit

    Returns
    -------
    (fig, ax)

    Examples
    --------
    >>> from rotorlib.material_fit import fit_example
    >>> fig, ax = plot_residuals(fit_example())                   # Butylic, 2 % noise: one fit shared by these examples
    >>> len(ax.lines[0].get_xdata())
    110

    Notebook: 17_your_material.ipynb
    """
    d = fit.data
    fig, ax = new_figure()
    t = d["temperature_k"] - ZERO_CELSIUS
    ax.plot(t, fit.residuals[:, 0], "o", ms=3, label="log10 G' model / data")
    ax.plot(t, fit.residuals[:, 1], "s", ms=3, mfc="none", label="log10 G'' model / data")
    ax.axhline(0.0, color="k", lw=1)
    ax.set_xlabel("Temperature [°C]")
    ax.set_ylabel("Residual [decades]")
    ax.set_title(f"{fit.model}-parameter model: rms {fit.rms_log10:.3f} decades")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig, ax
