"""Short (Ocvirk) plain journal bearing: linearised stiffness and damping.

Notebook: 09_commercial_rotor.ipynb

Source
------
M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of
Rotating Machines*, Cambridge University Press, 2010, Section 5.5
(hydrodynamic bearings, short-bearing theory) and Example 5.5.1.
The same formula set is implemented in ROSS (``petrobras/ross``,
``ross/fluid_flow/fluid_flow_coefficients.py``,
``calculate_short_stiffness_matrix`` / ``calculate_short_damping_matrix``).

The formulas were additionally re-derived independently in
``tests/test_journal.py``: the Ocvirk short-bearing film force (half-Sommerfeld
/ Guembel pi-film, squeeze velocity included) is integrated numerically and
differentiated with respect to the journal displacement and velocity; the
result agrees with the closed form below to ~1e-7 and fixes the frame in which
Friswell's coefficients are written.

Frames
------
Friswell's coefficients are written in a frame (u, v) with v vertical *up*
(the static load W on the journal points along -v, the film carries it along
+v) and the journal turning from +u toward +v.  In that frame

    K_F = (W/c) [[a_uu, a_uv], [a_vu, a_vv]],
    C_F = (W/(c Omega)) [[b_uu, b_uv], [b_uv, b_vv]].

rotorlib uses (x, z) with gravity along -z and spin turning +z toward +x.  A
rotation taking +z to +x takes -x to +z, so Friswell's (u, v) = (-x, z), i.e.
q_F = T q with T = diag(-1, 1) and

    K = T K_F T,   C = T C_F T,

which flips the sign of the cross-coupled terms (K_xz = -K_uv,
K_zx = -K_vu, C_xz = -C_uv) and leaves the direct terms unchanged.  The force
the film exerts on the shaft for a perturbation q = (u, w) about the static
equilibrium is f = -K q - C dq/dt.  At the static equilibrium the journal
centre sits at x = -e sin(phi), z = -e cos(phi) (e = eps*c): it is displaced
from the load line by the attitude angle phi in the direction of spin.
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass

import numpy as np

from . import checks

__all__ = ["ShortBearingState", "ocvirk_force", "short_bearing", "static_journal_position"]

_PI2 = math.pi**2


@dataclass(frozen=True)
class ShortBearingState:
    """Operating state and linearised coefficients of a short journal bearing.

    Attributes
    ----------
    eccentricity_ratio : float or numpy.ndarray
        Static eccentricity ratio eps = e/c, dimensionless, in (0, 1).
    attitude_angle : float or numpy.ndarray
        Attitude angle phi [rad] between the load line and the line of
        centres, measured in the direction of spin; tan(phi) =
        pi*sqrt(1-eps^2)/(4 eps).
    sommerfeld : float or numpy.ndarray
        Modified Sommerfeld number Ss = D Omega mu L^3 / (8 W c^2),
        dimensionless.
    K : numpy.ndarray
        Stiffness matrix [N/m], shape (..., 2, 2), in rotorlib's (x, z) frame,
        rows/columns ordered [u, w].  Not symmetric.
    C : numpy.ndarray
        Damping matrix [N s/m], shape (..., 2, 2), in rotorlib's (x, z) frame,
        rows/columns ordered [u, w].  Symmetric.

    Notebook: 09_commercial_rotor.ipynb
    """

    eccentricity_ratio: float | np.ndarray
    attitude_angle: float | np.ndarray
    sommerfeld: float | np.ndarray
    K: np.ndarray
    C: np.ndarray


def _check_scalar(value, name: str, unit: str, note: str = "") -> float:
    """``value`` as a finite real scalar > 0 inside its unit's physical range (:func:`rotorlib.checks.positive_scalar`)."""
    return checks.positive_scalar(name, value, unit, note=note, spell_out=True)


def _check_spin(spin) -> np.ndarray:
    """Spin [rad/s]: a scalar or a non-empty 1-D array, finite, > 0 (:func:`rotorlib.checks.grid`)."""
    arr = checks.finite("spin", spin, "rad/s")
    # no bounds: the closed form holds for Sommerfeld numbers in (1e-150, 1e150) (checked below)
    out = checks.grid("spin", arr, "rad/s", allow_zero=False, max_value=None, min_positive=None,
                      note=" (a journal bearing has no film at zero speed)")
    return out.reshape(()) if arr.ndim == 0 else out


def _solve_eccentricity(ss: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Solve Friswell's equilibrium quartic for eps^2, vectorised.

    The equation eps^8 - 4 eps^6 + (6 - Ss^2 (16 - pi^2)) eps^4
    - (4 + pi^2 Ss^2) eps^2 + 1 = 0 is, with x = eps^2 and y = 1 - x,

        F(x) = (1 - x)^4 - Ss^2 x (pi^2 + (16 - pi^2) x) = 0
             = y^4 - Ss^2 (1 - y) (16 - (16 - pi^2) y) = 0.

    F is strictly decreasing in x on (0, 1) (F(0) = 1 > 0, F(1) = -16 Ss^2 < 0),
    so the root is unique.  To keep full relative precision at both ends the
    smaller of x and y is taken as unknown u in (0, 1/2]; it is bracketed by
    bisection on log2(u) in [-1021, -1] and polished by Newton steps (quadratic
    convergence from a relative error ~1e-6).  Valid for 1e-150 < Ss < 1e150.

    Returns
    -------
    x, y : numpy.ndarray
        eps^2 and 1 - eps^2, both in (0, 1).
    """
    s2 = ss * ss
    a = 16.0 - _PI2
    x = np.empty_like(ss)
    y = np.empty_like(ss)
    # branch: root x <= 1/2  <=>  F(1/2) <= 0
    use_x = (0.0625 - s2 * 0.5 * (_PI2 + 0.5 * a)) <= 0.0

    # both residuals are written increasing in the unknown u
    def g_x(u, s2):
        return s2 * u * (_PI2 + a * u) - (1.0 - u) ** 4

    def dg_x(u, s2):
        return s2 * (_PI2 + 2.0 * a * u) + 4.0 * (1.0 - u) ** 3

    def g_y(u, s2):
        return u**4 - s2 * (1.0 - u) * (16.0 - a * u)

    def dg_y(u, s2):
        return 4.0 * u**3 + s2 * (16.0 - a * u + a * (1.0 - u))

    for mask, g, dg in ((use_x, g_x, dg_x), (~use_x, g_y, dg_y)):
        if not np.any(mask):
            continue
        s2m = s2[mask]
        lo = np.full_like(s2m, -1021.0)
        hi = np.full_like(s2m, -1.0)
        for _ in range(32):
            mid = 0.5 * (lo + hi)
            pos = g(np.exp2(mid), s2m) > 0.0
            hi = np.where(pos, mid, hi)
            lo = np.where(pos, lo, mid)
        ulo, uhi = np.exp2(lo), np.exp2(hi)
        u = np.exp2(0.5 * (lo + hi))
        for _ in range(3):
            u = np.clip(u - g(u, s2m) / dg(u, s2m), ulo, uhi)
        if g is g_x:
            x[mask], y[mask] = u, 1.0 - u
        else:
            x[mask], y[mask] = 1.0 - u, u
    return x, y


def short_bearing(load, spin, diameter, length, clearance, viscosity) -> ShortBearingState:
    """Linearised coefficients of a short (Ocvirk) plain journal bearing.

    Implements Friswell, Penny, Garvey & Lees, *Dynamics of Rotating
    Machines* (Cambridge University Press, 2010), Section 5.5, short-bearing
    theory (checked against their Example 5.5.1: D = 100 mm, L = 30 mm,
    c = 0.1 mm, mu = 0.1 Pa s, W = 525 N, 1500 rev/min gives
    K = [[12.81, 16.39], [-25.06, 8.815]] MN/m and
    C = [[232.9, -81.92], [-81.92, 294.9]] kN s/m in Friswell's (u, v)
    frame, book p. 200 as transcribed in github.com/TuubaLord/UJO; reproduced
    here to 4 figures and by an independent numerical derivation, see
    ``tests/test_journal.py``).  The result is returned in rotorlib's (x, z) frame; see the
    module docstring for the transformation (cross-coupled terms change sign).

    Notebook: 09_commercial_rotor.ipynb

    Parameters
    ----------
    load : float
        Static load W [N] carried by the bearing, > 0.  Gravity acts along
        -z; the bearing carries the load upward (+z).
    spin : float or array_like
        Journal spin speed Omega [rad/s], > 0; scalar or 1-D array
        (vectorised: the speed is the leading axis of ``K`` and ``C``).  The
        spin turns +z toward +x.
    diameter : float
        Journal diameter D [m], > 0.
    length : float
        Bearing axial length L [m], > 0.  Short-bearing theory is intended for
        L/D <~ 0.5; a ``UserWarning`` is issued for L/D > 1.
    clearance : float
        Radial clearance c [m], 0 < c < D/2.
    viscosity : float
        Dynamic viscosity of the lubricant mu [Pa s], > 0.

    Returns
    -------
    ShortBearingState
        Eccentricity ratio eps [-], attitude angle phi [rad], modified
        Sommerfeld number Ss [-], stiffness ``K`` [N/m] and damping ``C``
        [N s/m], shape (2, 2) for scalar ``spin`` or (n, 2, 2) for a 1-D
        ``spin`` of length n, in the (x, z) frame with rows/columns [u, w].
        The film force on the shaft is f = -K q - C dq/dt, q = (u, w).

    Raises
    ------
    ValueError
        If an input is not finite, not positive, not real, if ``spin`` has
        more than one dimension, if ``clearance`` >= ``diameter``/2, or if the
        modified Sommerfeld number is outside (1e-150, 1e150), where Ss^2
        under/overflows.  (Internally eps^2 and 1 - eps^2 are both solved for
        to full relative precision; the returned ``eccentricity_ratio`` float
        rounds to 1.0 for Ss < ~1e-32, but ``K``, ``C`` and the attitude
        angle stay accurate.)

    Notes
    -----
    With Ss = D Omega mu L^3 / (8 W c^2), eps solves
    eps^8 - 4 eps^6 + (6 - Ss^2 (16 - pi^2)) eps^4 - (4 + pi^2 Ss^2) eps^2 + 1 = 0
    (unique root in (0, 1)), tan(phi) = pi sqrt(1 - eps^2) / (4 eps),
    h0 = (pi^2 (1 - eps^2) + 16 eps^2)^(-3/2) and, in Friswell's (u, v) frame
    (v up, spin from +u to +v)::

        a_uu = 4 h0 (pi^2 (2 - eps^2) + 16 eps^2)
        a_uv = h0 pi (pi^2 (1 - eps^2)^2 - 16 eps^4) / (eps sqrt(1 - eps^2))
        a_vu = -h0 pi (pi^2 (1 - eps^2)(1 + 2 eps^2) + 32 eps^2 (1 + eps^2))
               / (eps sqrt(1 - eps^2))
        a_vv = 4 h0 (pi^2 (1 + 2 eps^2) + 32 eps^2 (1 + eps^2) / (1 - eps^2))
        b_uu = 2 pi h0 sqrt(1 - eps^2) (pi^2 (1 + 2 eps^2) - 16 eps^2) / eps
        b_uv = b_vu = -8 h0 (pi^2 (1 + 2 eps^2) - 16 eps^2)
        b_vv = 2 pi h0 (pi^2 (1 - eps^2)^2 + 48 eps^2) / (eps sqrt(1 - eps^2))

    K_F = (W/c) a, C_F = (W/(c Omega)) b.  As eps -> 0 (high speed) the
    stiffness becomes purely cross-coupled, |K_xz| = |K_zx| ->
    pi mu R L^3 Omega / (4 c^3), and C -> pi mu R L^3 / (2 c^3) * I
    (R = D/2).  The cross-coupling feeds energy into forward whirl
    (K_zx > K_xz in (x, z)).  The static journal centre is at
    x = -eps c sin(phi), z = -eps c cos(phi).
    """
    W = _check_scalar(load, "load", "N")
    D = _check_scalar(diameter, "diameter", "m")
    L = _check_scalar(length, "length", "m")
    c = _check_scalar(clearance, "clearance", "m", " (radial clearance)")
    mu = _check_scalar(viscosity, "viscosity", "Pa s")
    if c >= 0.5 * D:
        checks.fail("clearance", "m", f"be > 0 and smaller than the journal radius diameter/2 = {0.5 * D!r} m",
                    repr(c))
    if L / D > 1.0:
        warnings.warn(
            f"length/diameter = {L / D:.3g} > 1: the short-bearing (Ocvirk) "
            "approximation is intended for L/D <~ 0.5",
            UserWarning,
            stacklevel=2,
        )
    om = _check_spin(spin)
    scalar = om.ndim == 0
    om1 = np.atleast_1d(om)

    with np.errstate(all="ignore"):
        ss = D * om1 * mu * L**3 / (8.0 * W * c**2)
        x, y = _solve_eccentricity(ss)  # eps^2, 1 - eps^2
    # Ss^2 must neither under- nor overflow; also catches NaN from the solver
    bad = ~((ss > 1e-150) & (ss < 1e150) & (x > 0.0) & (y > 0.0))
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        checks.error(
            "operating point outside the numerically representable range: the modified Sommerfeld number "
            "Ss = D Omega mu L^3 / (8 W c^2) of diameter, spin, viscosity, length, load and clearance "
            f"must be in (1e-150, 1e150); got {ss[i]:g} (spin {om1[i]:g} rad/s; otherwise the eccentricity "
            "ratio rounds to 0 or 1)"
        )
    e = np.sqrt(x)
    s = np.sqrt(y)
    es = e * s
    h0 = (_PI2 * y + 16.0 * x) ** -1.5
    p = _PI2 * (1.0 + 2.0 * x)

    a_uu = 4.0 * h0 * (_PI2 * (1.0 + y) + 16.0 * x)
    a_uv = h0 * math.pi * (_PI2 * y * y - 16.0 * x * x) / es
    a_vu = -h0 * math.pi * (p * y + 32.0 * x * (1.0 + x)) / es
    a_vv = 4.0 * h0 * (p + 32.0 * x * (1.0 + x) / y)
    b_uu = 2.0 * math.pi * h0 * s * (p - 16.0 * x) / e
    b_uv = -8.0 * h0 * (p - 16.0 * x)
    b_vv = 2.0 * math.pi * h0 * (_PI2 * y * y + 48.0 * x) / es

    kf = W / c
    cf = W / (c * om1)
    K = np.empty(om1.shape + (2, 2))
    C = np.empty(om1.shape + (2, 2))
    # Friswell (u, v) = (-x, z): K = T K_F T with T = diag(-1, 1)
    K[:, 0, 0] = kf * a_uu
    K[:, 0, 1] = -kf * a_uv
    K[:, 1, 0] = -kf * a_vu
    K[:, 1, 1] = kf * a_vv
    C[:, 0, 0] = cf * b_uu
    C[:, 0, 1] = -cf * b_uv
    C[:, 1, 0] = -cf * b_uv
    C[:, 1, 1] = cf * b_vv

    phi = np.arctan2(math.pi * s, 4.0 * e)
    if scalar:
        return ShortBearingState(
            eccentricity_ratio=float(e[0]),
            attitude_angle=float(phi[0]),
            sommerfeld=float(ss[0]),
            K=K[0],
            C=C[0],
        )
    return ShortBearingState(
        eccentricity_ratio=e, attitude_angle=phi, sommerfeld=ss, K=K, C=C
    )


# ====================================================================== nonlinear film force
OCVIRK_POINTS = 96  #: Gauss-Legendre points over the pressurised half of the film


def ocvirk_force(q, qdot, spin: float, diameter: float, length: float, clearance: float, viscosity: float,
                 n_points: int = OCVIRK_POINTS) -> np.ndarray:
    """Nonlinear short-bearing (Ocvirk, pi-film) force of the oil film on the journal [N].

    Short-bearing Reynolds equation (the circumferential pressure flow dropped), surface speed
    R Omega, journal centre at q = (x, z) from the bearing centre moving at qdot; theta measured
    on the bearing from +z toward +x (the spin direction), outward normal n = (sin theta, cos theta):

        h = c - q . n,   d/dy (h^3 dp/dy) = 12 mu g,   g = (Omega / 2) dh/dtheta + dh/dt,
        p = 6 mu g (y^2 - L^2 / 4) / h^3  (p >= 0 where g < 0; the rest cavitates: Guembel's pi-film),
        F = -int int p n R dtheta dy = R mu L^3 int_{g<0} g n / h^3 dtheta.

    g = A sin(theta) + B cos(theta), A = Omega z / 2 - xdot, B = -Omega x / 2 - zdot, is a pure
    sinusoid, so the pressurised arc is exactly half the circle; it is integrated by Gauss-Legendre.
    Linearised about the static equilibrium, this force gives :func:`short_bearing`'s K and C
    (the film force on the shaft for a small perturbation is -K dq - C d(qdot); tests/test_ocvirk.py).

    Parameters
    ----------
    q : array_like (..., 2)
        Journal centre (x, z) relative to the bearing centre [m], |q| < clearance.
    qdot : array_like (..., 2)
        Its velocity [m/s].
    spin : float
        Journal spin Omega [rad/s], >= 0 (turning +z toward +x).
    diameter, length, clearance : float
        Journal diameter D, bearing length L, radial clearance c [m], > 0.
    viscosity : float
        Oil viscosity mu [Pa s], > 0.
    n_points : int
        Quadrature points, 8..4096 (default 96; the error is below 1e-9 relative for eccentricity
        ratios up to 0.9).

    Returns
    -------
    ndarray (..., 2)
        Film force on the journal (x, z) [N].

    Examples
    --------
    >>> st = short_bearing(load=525.0, spin=157.08, diameter=0.1, length=0.03, clearance=1e-4, viscosity=0.1)
    >>> e, phi = st.eccentricity_ratio * 1e-4, st.attitude_angle
    >>> q0 = np.array([-e * np.sin(phi), -e * np.cos(phi)])      # static journal position (x, z), m
    >>> f = ocvirk_force(q0, np.zeros(2), 157.08, 0.1, 0.03, 1e-4, 0.1)
    >>> [round(float(v), 6) for v in f]                           # N: carries the 525 N load, upward
    [0.0, 525.0]

    Notebook: 16_oil_whip.ipynb
    """
    D = _check_scalar(diameter, "diameter", "m")
    L = _check_scalar(length, "length", "m")
    c = _check_scalar(clearance, "clearance", "m", " (radial clearance)")
    mu = _check_scalar(viscosity, "viscosity", "Pa s")
    spin = checks.nonnegative_scalar("spin", spin, "rad/s")
    n_points = checks.integer("n_points", n_points, 8, 4096)
    q = np.asarray(checks.finite("q", q, "m"), dtype=float)
    qd = np.asarray(checks.finite("qdot", qdot, "m/s"), dtype=float)
    if q.shape[-1:] != (2,) or qd.shape != q.shape:
        checks.error(f"q [m] and qdot [m/s] must have the same shape (..., 2); got {q.shape} and {qd.shape}")
    ecc = np.hypot(q[..., 0], q[..., 1])
    if np.any(ecc >= c):
        checks.fail("q", "m", f"lie inside the clearance circle, |q| < clearance = {c!r} m (eccentricity ratio < 1)",
                    repr(float(np.max(ecc))), note=" (the journal would touch the bearing)")
    return _ocvirk(q, qd, spin, 0.5 * D, L, c, mu, n_points)


@functools.lru_cache(maxsize=8)
def _gauss(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * math.pi * (1.0 + x), 0.5 * math.pi * w


@functools.lru_cache(maxsize=8)
def _gauss_film(n):
    """(cos xi, sin xi, [w sin xi cos xi, w sin^2 xi] (n, 2)) of the Gauss-Legendre rule over (0, pi)."""
    xi, w = _gauss(n)
    c, s = np.cos(xi), np.sin(xi)
    return c, s, np.stack([w * s * c, w * s * s], axis=1)


def _ocvirk(q, qd, spin, R, L, c, mu, n_points):
    """ocvirk_force without checks (the time integrator's inner loop).

    With rho (cos psi, sin psi) = (A, B) the pressurised arc theta = pi - psi + xi, xi in (0, pi), has
    g = -rho sin(xi) and h = c + a cos(xi) + b sin(xi), a = (z A - x B) / rho, b = (x A + z B) / rho, so
    F = R mu L^3 (-(B I1 - A I2), A I1 + B I2) with I1, I2 = int sin(xi) (cos xi, sin xi) / h^3 dxi:
    one product with the rule's weights, no trigonometry per point.
    """
    x, z = q[..., 0, None], q[..., 1, None]
    A = 0.5 * spin * z - qd[..., 0, None]
    B = -0.5 * spin * x - qd[..., 1, None]
    rho = np.hypot(A, B)
    rho = np.where(rho > 0.0, rho, 1.0)            # rho = 0: no film wedge, A = B = 0 and the force is 0
    a = (z * A - x * B) / rho
    b = (x * A + z * B) / rho
    cx, sx, W = _gauss_film(n_points)
    ih = 1.0 / (c + a * cx + b * sx)
    ints = (ih * ih * ih) @ W                       # (..., 2): I1, I2
    I1, I2 = ints[..., 0:1], ints[..., 1:2]
    k = R * mu * L ** 3
    return np.concatenate([-k * (B * I1 - A * I2), k * (A * I1 + B * I2)], axis=-1)


def static_journal_position(load: float, spin: float, diameter: float, length: float, clearance: float,
                            viscosity: float) -> np.ndarray:
    """Static equilibrium of the journal centre (x, z) [m] under a load W along -z (short bearing).

    x = -eps c sin(phi), z = -eps c cos(phi) with eps and phi of :func:`short_bearing`.

    Parameters
    ----------
    load : float
        [N], > 0.
    spin : float
        [rad/s], > 0.
    diameter, length, clearance : float
        [m], > 0.
    viscosity : float
        [Pa s], > 0.

    Returns
    -------
    ndarray (2,) [m]

    Examples
    --------
    >>> p = static_journal_position(525.0, 157.08, 0.1, 0.03, 1e-4, 0.1)
    >>> bool(p[0] < 0 and p[1] < 0)                 # below the centre, shifted against +x by the attitude
    True

    Notebook: 16_oil_whip.ipynb
    """
    st = short_bearing(load=load, spin=spin, diameter=diameter, length=length, clearance=clearance,
                       viscosity=viscosity)
    e = st.eccentricity_ratio * clearance
    return np.array([-e * math.sin(st.attitude_angle), -e * math.cos(st.attitude_angle)])
