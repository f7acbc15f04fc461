"""Unit conversions: the one place where rpm, mm, um, g mm and degC meet SI.

Everything inside rotorlib is SI (m, kg, N, s, rad/s, K). Plots, tables and widgets
convert at the edge with the functions below. They take real numbers or arrays (NaN padding
passes through); text, booleans, None and complex values are refused
(:func:`rotorlib.checks.real_values`).

Notebook: 00_index.ipynb
"""
import numpy as np
from numpy.typing import ArrayLike

from . import checks
from .checks import FloatArray

RPM = 2.0 * np.pi / 60.0          #: rad/s per rpm
MM = 1e-3                         #: m per mm
UM = 1e-6                         #: m per micrometre
G_MM = 1e-6                       #: kg m per g mm (unbalance)
MPA = 1e6                         #: Pa per MPa
GPA = 1e9                         #: Pa per GPa
ZERO_CELSIUS = 273.15             #: K at 0 degC
GRAVITY = 9.80665                 #: m/s^2, standard gravity (along -z)


def rpm_to_rad_s(rpm: ArrayLike) -> FloatArray:
    """Spin speed in rpm -> rad/s."""
    return checks.real_values("rpm", rpm, "rpm") * RPM


def rad_s_to_rpm(omega: ArrayLike) -> FloatArray:
    """Circular frequency in rad/s -> rpm."""
    return checks.real_values("omega", omega, "rad/s") / RPM


def rad_s_to_hz(omega: ArrayLike) -> FloatArray:
    """Circular frequency in rad/s -> Hz."""
    return checks.real_values("omega", omega, "rad/s") / (2.0 * np.pi)


def hz_to_rad_s(f: ArrayLike) -> FloatArray:
    """Frequency in Hz -> rad/s."""
    return checks.real_values("f", f, "Hz") * 2.0 * np.pi


def celsius_to_kelvin(t_c: ArrayLike) -> FloatArray:
    """Temperature in degC -> K; refuses a temperature at or below absolute zero (-273.15 degC).

    >>> float(celsius_to_kelvin(25.0))
    298.15
    """
    t = checks.real_values("t_c", t_c, "degC")
    _above_absolute_zero("t_c", t, "degC", -ZERO_CELSIUS)
    return t + ZERO_CELSIUS


def kelvin_to_celsius(t_k: ArrayLike) -> FloatArray:
    """Temperature in K -> degC; refuses a temperature at or below 0 K.

    >>> float(kelvin_to_celsius(273.15))
    0.0
    """
    t = checks.real_values("t_k", t_k, "K")
    _above_absolute_zero("t_k", t, "K", 0.0)
    return t - ZERO_CELSIUS


def _above_absolute_zero(name: str, t: FloatArray, unit: str, zero: float) -> None:
    bad = np.asarray(t) <= zero            # NaN padding passes
    if np.any(bad):
        checks.fail(name, unit, f"be above absolute zero ({zero:g} {unit})", checks.describe(np.asarray(t)[bad].ravel()[0]))


def m_to_mm(x: ArrayLike) -> FloatArray:
    """Length in m -> mm."""
    return checks.real_values("x", x, "m") / MM


def mm_to_m(x: ArrayLike) -> FloatArray:
    """Length in mm -> m."""
    return checks.real_values("x", x, "mm") * MM


def m_to_um(x: ArrayLike) -> FloatArray:
    """Length in m -> micrometres."""
    return checks.real_values("x", x, "m") / UM
