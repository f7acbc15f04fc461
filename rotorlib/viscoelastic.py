"""Viscoelastic material: four-parameter fractional-derivative model with WLF shift.

Implements Eq. (1)-(5) of Ribeiro, Pereira & Bavastri (2015).
Notebook: 01_viscoelastic_material.ipynb
"""
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from . import _filecache, checks
from .checks import ComplexOrArray, FloatOrArray
from .units import MPA

def _data_dir():
    """The data directory: the installed package rotorlib.data (a wheel), else the repository's data/."""
    from importlib import resources
    try:
        d = Path(str(resources.files("rotorlib.data")))
        if (d / "table4_vem.csv").is_file():
            return d
    except (ModuleNotFoundError, TypeError):  # pragma: no cover - running from a bare checkout
        pass
    return Path(__file__).resolve().parent.parent / "data"


DATA_DIR = _data_dir()  #: directory of the paper's tables and data/assumptions.csv


@dataclass(frozen=True)
class FractionalMaterial:
    """Four-parameter fractional-derivative shear modulus with WLF temperature shift.

    Eq. (5): G(Omega, T) = (G0 + G1 b1 (i Omega alpha(T))^beta) / (1 + b1 (i Omega alpha(T))^beta)
    Eq. (2): log10 alpha(T) = -phi1 (T - T0) / (T - T0 + phi2)

    Parameters
    ----------
    name : str
        Label.
    G0 : float
        Rubbery (static, Omega -> 0) shear modulus [Pa], 0 < G0 < G1.
    G1 : float
        Glassy (Omega -> infinity) shear modulus [Pa].
    b1 : float
        Fractional parameter [s^beta], > 0.
    beta : float
        Fractional order [-], 0 < beta <= 1 (beta = 1: the standard linear solid).
    phi1 : float
        WLF constant [-], > 0.
    phi2 : float
        WLF constant [K], > 0.
    T0 : float
        WLF reference temperature [K], > 0.
    T_valid : tuple of float, optional
        Temperature range (low, high) [K] over which the fit is trusted (the service range);
        above T0 - phi2, low < high. Default None: any temperature above the WLF singularity.
        The model is defined above T0 - phi2; :meth:`check_service_temperature` refuses
        temperatures outside ``T_valid``.
    f_valid : tuple of float, optional
        Frequency range (low, high) [Hz] of the data the fit was made from (a fitted material,
        notebook 17), 0 < low < high; None: not stated (Table 4). Kept with ``T_valid`` as the
        material's validity range, shown, not enforced.

    Examples
    --------
    >>> m = FractionalMaterial("rubber", G0=0.18e6, G1=241e6, b1=0.0045, beta=0.424, phi1=9.91,
    ...                        phi2=119.0, T0=273.0, T_valid=(253.15, 353.15))
    >>> round(float(m.loss_factor(2 * 3.141592653589793 * 100.0, 298.15)), 3)
    0.719
    >>> m.check_service_temperature(200.0)
    Traceback (most recent call last):
    ...
    ValueError: T [K] must be in [253.15, 353.15] K, the validity range of the rubber fit (-20 to 80 degC); got 200.0

    Notebook: 01_viscoelastic_material.ipynb
    """

    name: str
    G0: float
    G1: float
    b1: float
    beta: float
    phi1: float
    phi2: float
    T0: float
    T_valid: tuple | None = None
    f_valid: tuple | None = None

    def __post_init__(self):
        if not isinstance(self.name, str):
            checks.fail("name", None, "be a str", type(self.name).__name__, kind=checks.InputTypeError)
        checks.positive_scalar("G0", self.G0, "Pa")
        checks.positive_scalar("G1", self.G1, "Pa")
        if not self.G1 > self.G0:
            checks.fail("G1", "Pa", "be > G0 (glassy above rubbery modulus)", f"G0={self.G0!r}, G1={self.G1!r}")
        checks.positive_scalar("b1", self.b1, "s^beta")
        checks.in_range("beta", self.beta, "-", 0.0, 1.0, high_open=False)
        checks.positive_scalar("phi1", self.phi1, "-")
        checks.positive_scalar("phi2", self.phi2, "K")
        checks.positive_scalar("T0", self.T0, "K")
        if self.T_valid is not None:
            tv = checks.finite("T_valid", self.T_valid, "K")
            if tv.shape != (2,) or not self.T_min < tv[0] < tv[1]:
                checks.fail("T_valid", "K", f"be (low, high) with T0 - phi2 = {self.T_min:.2f} K < low < high",
                            repr(self.T_valid))
            object.__setattr__(self, "T_valid", (float(tv[0]), float(tv[1])))
        if self.f_valid is not None:
            fv = checks.finite("f_valid", self.f_valid, "Hz")
            if fv.shape != (2,) or not 0 < fv[0] < fv[1]:
                checks.fail("f_valid", "Hz", "be (low, high) with 0 < low < high", repr(self.f_valid))
            object.__setattr__(self, "f_valid", (float(fv[0]), float(fv[1])))

    @property
    def T_min(self):
        """WLF singularity T0 - phi2 [K]; valid temperatures are strictly above it."""
        return self.T0 - self.phi2

    def check_temperature(self, T: float) -> float:
        """Return T [K] as float, raising ValueError at or below absolute zero, at or below the WLF
        singularity T0 - phi2, or outside the fit's validity range ``T_valid`` (when stated).

        Every evaluation of the model (shift factor, moduli, the sheets of a support, the paper's
        objectives) goes through this check, so no temperature outside the fit gives a number.

        >>> from rotorlib.viscoelastic import material_example
        >>> material_example().check_temperature(5000.0)
        Traceback (most recent call last):
        ...
        ValueError: T [K] must be in [253.15, 353.15] K, the validity range of the Butylic fit (-20 to 80 degC); got 5000.0
        """
        Ta = checks.finite("T", T, "K")
        if Ta.ndim != 0:
            checks.fail("T", "K", "be a single temperature", f"shape {Ta.shape}")
        T = checks.real_scalar("T", Ta, "K", high=checks.LIMITS["K"][1])
        if T <= self.T_min:
            checks.fail("T", "K", f"be > T0 - phi2 = {self.T_min:.2f} K (WLF singularity of {self.name})", repr(T))
        if T <= 0.0:
            checks.fail("T", "K", f"be > 0 K (absolute zero; the WLF singularity T0 - phi2 = "
                        f"{self.T_min:.2f} K of {self.name} lies below it)", repr(T))
        # 1e-9 K of slack: a range edge given in degC (e.g. celsius_to_kelvin(-20.0) = 253.14999999999998 K) is inside
        if self.T_valid is not None and not self.T_valid[0] - 1e-9 <= T <= self.T_valid[1] + 1e-9:
            lo, hi = self.T_valid
            checks.fail("T", "K", f"be in [{lo:g}, {hi:g}] K, the validity range of the {self.name} fit "
                        f"({lo - 273.15:.0f} to {hi - 273.15:.0f} degC)", repr(T))
        return T

    def validity_range(self) -> tuple[float, float]:
        """(low, high) temperature [K] over which the fit is trusted: ``T_valid``, or (just above
        the WLF singularity, inf) when none is stated."""
        if self.T_valid is None:
            return (float(np.nextafter(max(self.T_min, 0.0), np.inf)), float("inf"))
        return self.T_valid

    def check_service_temperature(self, T: float) -> float:
        """Return T [K] as float, raising ValueError outside :meth:`validity_range` (and at or below
        the WLF singularity).

        Notebook: 10_explorer.ipynb
        """
        return self.check_temperature(T)

    def shift_factor(self, T: float) -> float:
        """WLF shift factor alpha(T) [-], Eq. (2). alpha < 1 above T0 (warmer = softer)."""
        T = self.check_temperature(T)
        try:
            return 10.0 ** (-self.phi1 * (T - self.T0) / (T - self.T0 + self.phi2))
        except OverflowError:   # within a few K of the singularity: alpha > 1.8e308
            return np.inf

    def log10_shift_factor(self, T: float) -> float:
        """log10 alpha(T) [-], Eq. (2); finite wherever T is valid (alpha itself may overflow)."""
        T = self.check_temperature(T)
        return -self.phi1 * (T - self.T0) / (T - self.T0 + self.phi2)

    def reduced_frequency(self, omega: ArrayLike, T: float) -> FloatOrArray:
        """Reduced frequency Omega_r = Omega alpha(T) [rad/s], Eq. (3)."""
        omega = checks.nonnegative("omega", omega, "rad/s")
        alpha = self.shift_factor(T)
        if np.isinf(alpha):     # overflowed shift factor: Omega_r = inf, except 0 at Omega = 0
            return np.where(np.asarray(omega) > 0, np.inf, 0.0)
        return np.asarray(omega) * alpha

    def shear_modulus(self, omega: ArrayLike, T: float) -> ComplexOrArray:
        """Complex shear modulus G(Omega, T) [Pa], Eq. (5).

        Parameters
        ----------
        omega : float or array_like
            Excitation frequency [rad/s], >= 0.
        T : float
            Temperature [K], > T0 - phi2.

        Notebook: 01_viscoelastic_material.ipynb
        """
        omega_r = self.reduced_frequency(omega, T)
        with np.errstate(all="ignore"):
            x = self.b1 * (1j * omega_r) ** self.beta
            g = (self.G0 + self.G1 * x) / (1.0 + x)
        if np.all(np.isfinite(g)):
            return g
        # Omega_r or x overflowed (T within a few K of the WLF singularity): x from logarithms,
        # G = G1 - (G1 - G0) / (1 + x), which tends to the glassy G1 without inf / inf.
        w = np.asarray(checks.nonnegative("omega", omega, "rad/s"), dtype=float)
        with np.errstate(divide="ignore"):
            ln_x = np.log(self.b1) + self.beta * (np.log(w) + np.log(10.0) * self.log10_shift_factor(T))
        x = np.exp(np.minimum(ln_x, 700.0)) * np.exp(0.5j * np.pi * self.beta)
        return np.where(np.isfinite(g), g, self.G1 - (self.G1 - self.G0) / (1.0 + x))[()]

    def shear_modulus_laplace(self, s: ArrayLike, T: float) -> ComplexOrArray:
        """Shear modulus continued to the complex Laplace variable s, G(s, T) [Pa].

        G(s, T) = (G0 + G1 b1 (s alpha(T))^beta) / (1 + b1 (s alpha(T))^beta), the analytic
        continuation of Eq. (5) (i Omega -> s), so that G(i Omega, T) = shear_modulus(Omega, T).
        (s alpha)^beta takes the principal branch, cut on the negative real axis; for
        0 < beta <= 1 the denominator has no zero off the cut (its zeros need
        |arg s| = pi / beta >= pi), so G is analytic on C minus the cut.

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s] (s = -zeta omega_n + i omega_d); finite.
        T : float
            Temperature [K], > T0 - phi2.

        Returns
        -------
        complex or ndarray
            G(s, T) [Pa], the shape of ``s``.

        Notebook: 11_stability.ipynb
        """
        s = np.asarray(s) if type(s) is np.ndarray and s.dtype == complex else checks.finite_complex("s", s, "1/s")
        if not np.isfinite(s).all():
            checks.finite_complex("s", s, "1/s")
        ln_alpha = np.log(10.0) * self.log10_shift_factor(T)
        # x = b1 (s alpha)^beta from logarithms (alpha may overflow near the WLF singularity); |x| is
        # capped at e^300, where G = G1 to machine precision, so nothing overflows
        zero = s == 0
        ln_x = np.log(self.b1) + self.beta * (np.log(np.where(zero, 1.0, s)) + ln_alpha)
        x = np.where(zero, 0.0, np.exp(np.minimum(ln_x.real, 300.0) + 1j * ln_x.imag))
        return ((self.G0 + self.G1 * x) / (1.0 + x))[()]

    def storage_modulus(self, omega: ArrayLike, T: float) -> FloatOrArray:
        """Re G(Omega, T) [Pa]."""
        return np.asarray(self.shear_modulus(omega, T)).real[()]

    def loss_factor(self, omega: ArrayLike, T: float) -> FloatOrArray:
        """Loss factor eta = Im G / Re G [-]."""
        g = np.asarray(self.shear_modulus(omega, T))
        return (g.imag / g.real)[()]

    def peak_loss_reduced_frequency(self) -> float:
        """Reduced frequency [rad/s] at which the loss factor peaks.

        For the fractional model, eta(x) with x = b1 (i w)^beta peaks where
        |x| = sqrt(G0/G1) (derived in notebook 01), i.e.
        w_r = (sqrt(G0/G1) / b1)^(1/beta).
        """
        return (np.sqrt(self.G0 / self.G1) / self.b1) ** (1.0 / self.beta)

    def peak_loss_factor(self) -> float:
        """Maximum loss factor of the model [-] (closed form, notebook 01)."""
        r = np.sqrt(self.G1 / self.G0)
        s, c = np.sin(self.beta * np.pi / 2), np.cos(self.beta * np.pi / 2)
        # eta(|x|=r0) with r0 = sqrt(G0/G1):  (G1-G0) r0 s / (G0 + (G0+G1) r0 c + G1 r0^2)
        r0 = 1.0 / r
        return (self.G1 - self.G0) * r0 * s / (self.G0 + (self.G0 + self.G1) * r0 * c + self.G1 * r0 ** 2)


TABLE4_MATERIALS = ("Butylic", "Neoprene")  #: the paper's Table 4 materials, by name (data/table4_vem.csv)
TABLE4_COLUMNS = ("material", "G0_MPa", "G1_MPa", "b1_s_beta", "beta", "phi1", "phi2_K", "T0_K",
                  "T_valid_min_K", "T_valid_max_K")


def load_table4(path: str | Path | None = None) -> dict[str, "FractionalMaterial"]:
    """Read Table 4 (Neoprene, Butylic) into a dict of FractionalMaterial (SI units).

    Parameters
    ----------
    path : str or Path, optional
        A CSV file with the columns of data/table4_vem.csv (default: that file); one row per
        material, finite numbers. A missing file, a header-only file, a duplicated material, a
        duplicated or missing column (the validity range T_valid_min_K, T_valid_max_K included)
        raises ValueError. Material names are read as text.

    Examples
    --------
    >>> sorted(load_table4()) == sorted(TABLE4_MATERIALS)
    True

    Notebook: 01_viscoelastic_material.ipynb
    """
    path = DATA_DIR / "table4_vem.csv" if path is None else path
    checks.csv_file(path)
    # parsed once per content of the file (rotorlib/_filecache.py); the materials are frozen, the dict a fresh copy
    return dict(_filecache.parsed(path, lambda _: _read_table4(path), "table4"))


def _read_table4(path: str | Path) -> dict[str, "FractionalMaterial"]:
    df = checks.csv_table(path, TABLE4_COLUMNS, key="material", numeric=TABLE4_COLUMNS[1:])
    out = {}
    for _, r in df.iterrows():
        tv = (float(r["T_valid_min_K"]), float(r["T_valid_max_K"]))
        try:
            out[r["material"]] = FractionalMaterial(
                name=str(r["material"]), G0=r["G0_MPa"] * MPA, G1=r["G1_MPa"] * MPA, b1=float(r["b1_s_beta"]),
                beta=float(r["beta"]), phi1=float(r["phi1"]), phi2=float(r["phi2_K"]), T0=float(r["T0_K"]),
                T_valid=tv)
        except ValueError as exc:
            checks.fail("path", None, f"be a CSV file of valid materials (row {r['material']!r}: {exc})", repr(str(path)))
    return out


def material_example(name: str = "Butylic") -> "FractionalMaterial":
    """A Table 4 material (default Butylic rubber), for doctests and tests.

    >>> m = material_example()
    >>> round(m.G0 / 1e6, 2), round(m.G1 / 1e6, 0)
    (0.18, 241.0)

    Notebook: 01_viscoelastic_material.ipynb
    """
    table = load_table4()
    checks.member("name", name, table, what=f"the Table 4 materials {sorted(table)}")
    return table[name]
