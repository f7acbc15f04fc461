"""Fitting a material to DMA data: speed, and the round trip from the paper's Table 4 materials.

* :func:`dma_like` -- synthetic DMA data from a material: 10 frequencies 0.1-100 Hz (log-spaced,
  as an instrument sweeps), isotherms every ``step`` K across the material's validity range,
  multiplicative log-normal noise on storage and loss modulus independently.
* :func:`round_trip` -- fit such data (WLF reference at the true T0, so that the parameters compare
  one to one) and say which true parameters fall inside the reported 95 % intervals and how far
  the fitted modulus strays from the true one over the data's range.
* :func:`coverage` -- the share of trials over many seeds whose interval holds each true parameter.
* :func:`run_fit` -- the ``fit`` section of ``python -m rotorlib.bench``: the time of a fit of the
  210-point public DMA data set (data/README.md), four- and five-parameter, medians of ``runs``
  in this process. Target: <= 5 s for ~200 points.

Measured once (``coverage(200)``: 200 seeds per material, noise 1/2/3 % in turn, 400 fits; a loaded
2-core machine, 845 s): the share of trials whose 95 % interval holds the true value is
G0 0.955, G1 0.945, b1 0.945, beta 0.930, phi1 0.975, phi2 0.945 (Butylic) and
G0 0.925, G1 0.965, b1 0.960, beta 0.945, phi1 0.960, phi2 0.960 (Neoprene); the largest error of
the fitted G' or G'' over the data's range was 2.08 times the noise's standard deviation (in log10).
tests/test_material_fit.py repeats the study on 10 seeds per material.

Notebook: 17_your_material.ipynb
"""
from collections.abc import Sequence
from typing import Any

import numpy as np

from .. import checks
from ..dma import example_path, read_dma_csv
from ..viscoelastic import FractionalMaterial, material_example
from ..material_fit import fit_fractional_material
from .registry import Options, register
from .timing import median_time

TARGET_FIT_S = 5.0          #: s, a fit of ~200 points
PARAMETERS = ("G0", "G1", "b1", "beta", "phi1", "phi2")


def dma_like(material: FractionalMaterial, noise: float = 0.02, seed: int = 0, step: float = 10.0,
             n_freq: int = 10) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Synthetic DMA data from ``material``: (frequency_hz, temperature_c, storage_pa, loss_pa).

    Parameters
    ----------
    material : FractionalMaterial
        With a ``T_valid`` range [K] (isotherms span it, ``step`` K apart).
    noise : float
        Relative standard deviation [-] of the multiplicative noise, e.g. 0.01-0.03.
    seed : int
        Seed of the noise.
    step : float
        Isotherm spacing [K].
    n_freq : int
        Frequencies per isotherm, log-spaced over 0.1-100 Hz.

    Examples
    --------
    >>> f, t, gs, gl = dma_like(material_example(), noise=0.0)
    >>> f.size, float(t.min()), float(t.max())
    (110, -20.0, 80.0)

    Notebook: 17_your_material.ipynb
    """
    rng = np.random.default_rng(seed)
    lo, hi = material.validity_range()
    temps = np.arange(lo, hi + 1e-9, step)
    f = np.logspace(-1, 2, n_freq)
    G = np.concatenate([material.shear_modulus(2 * np.pi * f, T) for T in temps])
    e1, e2 = rng.standard_normal((2, G.size)) * np.log1p(noise)
    return (np.tile(f, temps.size), np.repeat(np.round(temps - 273.15, 9), f.size), G.real * np.exp(e1), G.imag * np.exp(e2))


def round_trip(name: str = "Butylic", noise: float = 0.02, seed: int = 0) -> dict[str, Any]:
    """Fit :func:`dma_like` data of a Table 4 material; return a dict: ``inside`` {parameter: bool},
    ``max_log10_error`` (largest |log10 G_fit / G_true| of G' and G'' over the data's points and a
    denser grid of the same range [decades]), ``noise_log10`` (the noise's standard deviation in
    log10 [decades]), ``rms_log10``, ``fit``.

    Examples
    --------
    >>> r = round_trip("Butylic", noise=0.02, seed=1)
    >>> r["max_log10_error"] < r["noise_log10"]
    True

    Notebook: 17_your_material.ipynb
    """
    true = material_example(name)
    f, t, gs, gl = dma_like(true, noise, seed)
    fit = fit_fractional_material(f, t, gs, gl, T_ref_c=true.T0 - 273.15, name=f"{name} (fitted)", seed=seed)
    inside = {k: bool(fit.confidence[k][0] <= getattr(true, k) <= fit.confidence[k][1]) for k in PARAMETERS}
    ff = np.logspace(-1, 2, 31)
    err = 0.0
    for T in np.unique(t) + 273.15:
        for w in (2 * np.pi * ff,):
            a, b = fit.material.shear_modulus(w, T), true.shear_modulus(w, T)
            err = max(err, float(np.max(np.abs(np.log10(a.real / b.real)))),
                      float(np.max(np.abs(np.log10(a.imag / b.imag)))))
    return dict(inside=inside, max_log10_error=err, noise_log10=float(np.log10(1 + noise)),
                rms_log10=fit.rms_log10, fit=fit)


def coverage(n_seeds: int = 20, names: Sequence[str] = ("Butylic", "Neoprene"),
             noises: Sequence[float] = (0.01, 0.02, 0.03)) -> dict[str, Any]:
    """Share of round trips whose 95 % interval holds each true parameter, over ``n_seeds`` seeds per
    material (noise cycling through ``noises``): {name: {parameter: share}}, and the largest
    modulus error relative to the noise, under ``"max_error_over_noise"``.

    Examples
    --------
    >>> c = coverage(n_seeds=1, names=("Butylic",))
    >>> c["Butylic"]["beta"], c["max_error_over_noise"] < 2.0
    (1.0, True)

    Notebook: 17_your_material.ipynb
    """
    out: dict[str, Any] = {}
    worst = 0.0
    for name in names:
        hits = {k: 0 for k in PARAMETERS}
        for s in range(n_seeds):
            r = round_trip(name, noises[s % len(noises)], seed=s)
            for k in PARAMETERS:
                hits[k] += r["inside"][k]
            worst = max(worst, r["max_log10_error"] / r["noise_log10"])
        out[name] = {k: hits[k] / n_seeds for k in PARAMETERS}
    out["max_error_over_noise"] = worst
    out["n_seeds"] = n_seeds
    return out


def run_fit(runs: int = 3) -> dict[str, Any]:
    """Time the fit of the public DMA data set (210 points, tensile, 21 isotherms): four- and
    five-parameter models, median of ``runs`` in this process. Returns a dict (seconds).

    Examples
    --------
    >>> r = run_fit(runs=1)
    >>> r["n_points"], r["five_rms_log10"] < r["four_rms_log10"]
    (210, True)

    Notebook: 17_your_material.ipynb
    """
    runs = checks.integer("runs", runs, low=1)
    df = read_dma_csv(example_path())
    out: dict[str, Any] = {"n_points": int(len(df)), "target_s": TARGET_FIT_S, "runs": runs}
    for model in ("four", "five"):
        out[f"{model}_s"], times, fit = median_time(lambda: fit_fractional_material(df, model=model), runs)
        out[f"{model}_times_s"] = times
        out[f"{model}_rms_log10"] = fit.rms_log10
    out["meets_target"] = bool(max(out["four_s"], out["five_s"]) <= TARGET_FIT_S)
    return out


def format_fit(res: dict[str, Any]) -> str:
    """Markdown lines for :func:`run_fit`'s result.

    Examples
    --------
    >>> r = dict(n_points=210, runs=1, four_s=1.0, five_s=2.0, four_rms_log10=0.19, five_rms_log10=0.08, target_s=5.0)
    >>> print(format_fit(r).splitlines()[-1])
    | five-parameter (Pritz) | 2.00 | 0.0800 | 5 |

    Notebook: 17_your_material.ipynb
    """
    return "\n".join([
        f"Fit of the public DMA data set ({res['n_points']} points), median of {res['runs']} runs:",
        "",
        "| model | time [s] | rms log10 | target [s] |",
        "|---|---|---|---|",
        f"| four-parameter (Eq. 5) | {res['four_s']:.2f} | {res['four_rms_log10']:.4f} | {res['target_s']:g} |",
        f"| five-parameter (Pritz) | {res['five_s']:.2f} | {res['five_rms_log10']:.4f} | {res['target_s']:g} |",
    ])


@register("fit", order=50, help="fitting the fractional model to the 210-point public DMA data set")
def _section(options: Options) -> tuple[dict, str]:
    res = run_fit(runs=min(options.runs, 3))
    return res, format_fit(res)
