"""Orbits of a rotor node from its (u, w) response phasors: ellipse axes, whirl direction, phase.

A node with phasors (u, w) [m] moves as x(t) = Re(u e^{i Omega t}), z(t) = Re(w e^{i Omega t}).
In the complex coordinate zeta = z + i x (z real, x imaginary: the spin turns +z toward +x,
counter-clockwise in that plane) the motion splits into a forward and a backward circle,

    zeta(t) = A e^{i Omega t} + B e^{-i Omega t},  A = (w + i u) / 2,  B = conj(w - i u) / 2,

so the orbit is an ellipse with semi-major axis |A| + |B| and semi-minor axis ||A| - |B||,
forward whirl when |A| > |B|, backward when |A| < |B|, a straight line when they are equal.
The major axis lies at angle (arg A + arg B) / 2 from +z toward +x, reached at spin angle
Omega t = (arg B - arg A) / 2. The same split labels the modes' whirl in
:func:`rotorlib.modal_analysis`.

Notebook: 06_modal_response.ipynb
"""
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from . import checks
from .checks import FloatOrArray

LINEAR_RTOL = 1e-9  #: relative |A| - |B| below which an orbit is a straight line (whirl 'linear') [-]


@dataclass(frozen=True)
class Orbit:
    """Elliptical orbit(s) of a node under harmonic motion; every attribute has the input's shape.

    Attributes
    ----------
    semi_major, semi_minor : ndarray
        Semi-axes a >= b >= 0 [m].
    whirl : ndarray of str
        'forward' (the node turns with the spin, +z toward +x), 'backward' or 'linear'.
    inclination : ndarray
        Angle of the major axis from +z toward +x [rad], in (-pi/2, pi/2] (0 for a circle).
    phase : ndarray
        Spin angle Omega t [rad], in [0, 2 pi), at which the node passes the end of the major
        axis at ``inclination`` (for a circle: the +z axis).
    forward_radius, backward_radius : ndarray
        |A| and |B| [m], radii of the forward and backward circular components.

    Examples
    --------
    >>> o = orbit(-1e-5j, 2e-5)          # x = 1e-5 sin(Omega t), z = 2e-5 cos(Omega t)
    >>> round(float(o.semi_major), 12), round(float(o.semi_minor), 12), str(o.whirl), float(o.inclination)
    (2e-05, 1e-05, 'forward', 0.0)

    Notebook: 06_modal_response.ipynb
    """

    semi_major: np.ndarray
    semi_minor: np.ndarray
    whirl: np.ndarray
    inclination: np.ndarray
    phase: np.ndarray
    forward_radius: np.ndarray
    backward_radius: np.ndarray

    @property
    def ellipticity(self) -> FloatOrArray:
        """Signed minor / major ratio [-]: +1 forward circle, -1 backward circle, 0 straight line."""
        a = np.asarray(self.semi_major)
        with np.errstate(invalid="ignore", divide="ignore"):
            r = np.where(a > 0, (np.asarray(self.forward_radius) - np.asarray(self.backward_radius)) /
                         np.where(a > 0, a, 1.0), 0.0)
        return r[()]


def orbit(u: ArrayLike, w: ArrayLike) -> "Orbit":
    """Orbit ellipse(s) of a node from its displacement phasors u (along x) and w (along z) [m].

    Parameters
    ----------
    u, w : complex or array_like
        Phasors [m] of the node's translations, x(t) = Re(u e^{i Omega t}), z(t) = Re(w e^{i Omega t});
        the same shape (e.g. ``response.q[:, 0]`` and ``response.q[:, 1]`` of a probe response).

    Returns
    -------
    Orbit
        Axes [m], whirl direction, inclination and phase [rad], each of the inputs' shape.

    Examples
    --------
    A circle, a line at 45 degrees and a backward ellipse:

    >>> o = orbit([-1j, 1.0, 1j], [1.0, 1.0, 2.0])
    >>> o.semi_major.round(4).tolist(), o.semi_minor.round(4).tolist()
    ([1.0, 1.4142, 2.0], [1.0, 0.0, 1.0])
    >>> o.whirl.tolist()
    ['forward', 'linear', 'backward']
    >>> o.inclination.round(4).tolist()                     # rad, from +z toward +x
    [0.0, 0.7854, 0.0]

    Notebook: 06_modal_response.ipynb
    """
    uu = checks.finite_complex("u", u, "m")
    ww = checks.finite_complex("w", w, "m")
    if uu.shape != ww.shape:
        checks.fail("w", "m", f"have the shape of u {uu.shape}", f"shape {ww.shape}")
    # work on phasors scaled by the larger of |u|, |w| (exact in binary: a power of two), so that
    # (w + i u) / 2 and the radii never overflow for finite inputs
    big = np.maximum(np.abs(uu), np.abs(ww))
    scale = np.ldexp(1.0, np.clip(np.frexp(big)[1] - 1, -1022, 1023))   # big / scale in [1, 2) (or below: subnormals)
    uu, ww = uu / scale, ww / scale
    A = (ww + 1j * uu) / 2.0
    B = np.conj(ww - 1j * uu) / 2.0
    ra, rb = np.abs(A), np.abs(B)
    a = ra + rb
    b = np.abs(ra - rb)
    with np.errstate(over="ignore"):
        a_si = a * scale
    if not np.all(np.isfinite(a_si)):
        checks.fail("u, w", "m", "be small enough that the orbit's semi-major axis |A| + |B| stays below 1.8e308 m",
                    f"max(|u|, |w|) = {float(np.max(big)):.3g} m")
    tol = LINEAR_RTOL * a
    whirl = np.where(ra - rb > tol, "forward", np.where(rb - ra > tol, "backward", "linear"))
    whirl = np.where(a == 0, "linear", whirl)
    alpha, beta = np.angle(A), np.angle(B)
    circle_f = rb <= LINEAR_RTOL * ra          # forward circle: every direction is a major axis
    circle_b = ra <= LINEAR_RTOL * rb
    theta = 0.5 * (alpha + beta)
    tmaj = 0.5 * (beta - alpha)                # spin angle at which zeta = a e^{i theta}
    theta = np.where(circle_f | circle_b, 0.0, theta)
    tmaj = np.where(circle_f, -alpha, np.where(circle_b, beta, tmaj))
    # fold the axis angle into (-pi/2, pi/2]: the end at theta - k pi is reached k half-turns later
    k = np.ceil(theta / np.pi - 0.5)
    k = np.where(theta - k * np.pi <= -0.5 * np.pi + 1e-12, k - 1.0, k)
    theta = theta - k * np.pi
    tmaj = tmaj + k * np.pi
    phase = np.mod(tmaj, 2.0 * np.pi)
    phase = np.where(phase >= 2.0 * np.pi, 0.0, phase)
    theta = np.where(a == 0, 0.0, theta)
    phase = np.where(a == 0, 0.0, phase)
    return Orbit(semi_major=a_si[()], semi_minor=(b * scale)[()], whirl=whirl[()], inclination=(theta + 0.0)[()],
                 phase=phase[()], forward_radius=(ra * scale)[()], backward_radius=(rb * scale)[()])


def orbit_points(u: ArrayLike, w: ArrayLike, n_points: int = 73) -> tuple[np.ndarray, np.ndarray]:
    """Sampled orbit x(t), z(t) [m] over one revolution (for plots): arrays (n_points,) + u's shape.

    Parameters
    ----------
    u, w : complex or array_like
        Phasors [m], as for :func:`orbit`.
    n_points : int
        Samples over Omega t in [0, 2 pi], 3 .. 100000 (the first and last coincide).

    Notebook: 06_modal_response.ipynb
    """
    uu = checks.finite_complex("u", u, "m")
    ww = checks.finite_complex("w", w, "m")
    if uu.shape != ww.shape:
        checks.fail("w", "m", f"have the shape of u {uu.shape}", f"shape {ww.shape}")
    n = checks.integer("n_points", n_points, 3, 100000)
    e = np.exp(1j * np.linspace(0.0, 2.0 * np.pi, n)).reshape((n,) + (1,) * uu.ndim)
    return np.real(uu * e), np.real(ww * e)
