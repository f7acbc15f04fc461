"""The :class:`Spring` base: what a support element must give, and the checks every spring shares.

A spring is a 2x2 complex dynamic stiffness on the translations (x, z) of the point it joins
(a rotor node or a support mass) to the next point of its chain (:class:`rotorlib.ChainSupport`).
The rest of rotorlib reads a spring only through the members declared here:

* ``dynamic(omega, spin=None)`` -- every frequency-domain path (GEP, DOF addition, responses);
  abstract;
* ``static()`` -- the static sag and deflection (:meth:`rotorlib.ChainSupport.static_deflection`);
  abstract;
* ``laplace(s, spin=None)`` -- the exact complex modes (:func:`rotorlib.complex_modes`); default:
  a TypeError saying what to implement;
* ``viscous`` -- modal analysis without a trial frequency, continuation in spin; default False;
* ``kc(spin)`` -- the (K, C) of a viscous spring; default: a TypeError;
* ``isotropic`` -- the scalar shortcuts (the closed form of Eq. (10)); default False;
* ``scalar(omega)`` -- the one complex stiffness of an isotropic spring; default
  ``dynamic(omega)[:, 0, 0]``.

A class that leaves ``dynamic`` or ``static`` out cannot be instantiated (a TypeError naming
what is missing); the defaults are the conservative choices: not viscous (the modal analysis
then asks for a trial frequency instead of assuming K + i Omega C), not isotropic (the general
2x2 forms are used), no continuation to complex s (the stability code says which method to
write).

Notebook: 04_support_models.ipynb
"""
from __future__ import annotations

import abc
from typing import Any, Optional

import numpy as np
import numpy.typing as npt

from .. import checks

EYE2 = np.eye(2)

ArrayLike = npt.ArrayLike
ComplexArray = npt.NDArray[np.complex128]
FloatArray = npt.NDArray[np.float64]

SPRING_METHODS = ("dynamic", "static")   #: the members a spring must implement (abstract in :class:`Spring`)


def _omega(omega: ArrayLike) -> FloatArray:
    return checks.speeds("omega", omega)


def _spin(spin: Optional[ArrayLike], omega: FloatArray) -> FloatArray:
    if spin is None:
        return omega  # simplified Campbell: spin = excitation frequency
    s = checks.speeds("spin", spin)
    if s.size == 1:
        return np.broadcast_to(s, omega.shape)
    if s.shape != omega.shape:
        checks.error(f"spin [rad/s] must be a scalar or have omega's shape {omega.shape}; got shape {s.shape}")
    return s


def _laplace_variable(s: ArrayLike) -> ComplexArray:
    """Check a Laplace variable: complex, finite, any shape [1/s]."""
    if type(s) is np.ndarray and s.dtype == complex and np.isfinite(s).all():   # fast path
        return s
    return checks.finite_complex("s", s, "1/s")


def _laplace_spin(spin: Optional[ArrayLike]) -> Optional[float]:
    """None, or a single spin speed [rad/s] >= 0, as float."""
    if spin is None:
        return None
    if type(spin) is float and 0.0 <= spin < np.inf:   # fast path
        return spin
    v = checks.speeds("spin", spin)
    if v.size != 1:
        checks.error(f"spin [rad/s] must be a single speed for a Laplace-domain stiffness; got {v.size} values")
    return float(v[0])


def _node_motion(q_node: ArrayLike, nf: int) -> ComplexArray:
    """Check a node-motion phasor array: (nf, 2) complex [m], finite."""
    q = checks.finite_complex("q_node", q_node, "m")
    if q.size != 2 * nf:
        checks.error(f"q_node [m] must hold (u, w) at each of the {nf} frequencies, shape ({nf}, 2); "
                     f"got shape {q.shape}")
    return q.reshape(nf, 2)


class Spring(abc.ABC):
    """Base of every support element: a 2x2 dynamic stiffness on (x, z) [N/m].

    Subclass it and implement :meth:`dynamic` and :meth:`static`; override :meth:`laplace`
    for the exact complex modes, set ``viscous = True`` and implement :meth:`kc` when the
    stiffness is exactly K(spin) + i Omega C(spin), set ``isotropic = True`` when it is
    k I (then :meth:`scalar` works). Every chain support (:class:`rotorlib.ChainSupport`)
    accepts only Spring instances, so a missing method is reported where the spring is made
    or passed in, not deep inside an analysis.

    Attributes
    ----------
    viscous : bool
        True when the dynamic stiffness is exactly K(spin) + i Omega C(spin) with K, C from
        :meth:`kc` (default False: the analyses then treat it as frequency dependent).
    isotropic : bool
        True when the stiffness is k(Omega) I (default False).

    Examples
    --------
    A user spring: a linear spring written from scratch, with only the two required methods.

    >>> import numpy as np
    >>> class MySpring(Spring):
    ...     def dynamic(self, omega, spin=None):
    ...         return np.broadcast_to(1e6 * np.eye(2), (np.size(omega), 2, 2)).astype(complex)
    ...     def static(self):
    ...         return 1e6 * np.eye(2)
    >>> sp = MySpring()
    >>> sp.viscous, sp.isotropic                      # the documented defaults
    (False, False)
    >>> class Incomplete(Spring):
    ...     def dynamic(self, omega, spin=None):
    ...         return np.zeros((np.size(omega), 2, 2))
    >>> Incomplete()
    Traceback (most recent call last):
    ...
    rotorlib.checks.InputTypeError: Incomplete must implement static() to be a rotorlib Spring (a support element gives \
dynamic(omega, spin=None) -> (nf, 2, 2) complex [N/m] and static() -> (2, 2) [N/m])

    Notebook: 04_support_models.ipynb
    """

    viscous: bool = False
    isotropic: bool = False

    def __new__(cls, *args: Any, **kwargs: Any) -> "Spring":
        missing = sorted(getattr(cls, "__abstractmethods__", ()))
        if missing:
            checks.error(f"{cls.__name__} must implement {', '.join(m + '()' for m in missing)} to be a rotorlib "
                         f"Spring (a support element gives dynamic(omega, spin=None) -> (nf, 2, 2) complex [N/m] and "
                         f"static() -> (2, 2) [N/m])", kind=checks.InputTypeError)
        return super().__new__(cls)

    @abc.abstractmethod
    def dynamic(self, omega: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        """Dynamic stiffness at real frequencies, shape (nf, 2, 2) complex [N/m].

        Parameters
        ----------
        omega : array_like
            Excitation frequencies [rad/s], >= 0.
        spin : array_like, optional
            Spin speeds [rad/s] (a scalar or omega's shape); None: spin = omega.
        """

    @abc.abstractmethod
    def static(self) -> npt.NDArray[Any]:
        """Static (Omega -> 0) stiffness, 2x2 [N/m] (its real part is used for the sag)."""

    def laplace(self, s: ArrayLike, spin: Optional[float] = None) -> ComplexArray:
        """Dynamic stiffness continued to complex s [1/s], shape s.shape + (2, 2) [N/m].

        Default: not available -- a TypeError saying what to implement (there is no general way
        to continue a stiffness known on the real frequency axis). Override it to use the spring
        with :func:`rotorlib.complex_modes`; it must equal :meth:`dynamic` at s = i Omega.
        """
        return checks.error(f"{type(self).__name__} cannot be continued to complex s; implement laplace(s, spin=None) "
                     f"returning its 2x2 dynamic stiffness [N/m] at the Laplace variable s [1/s] (an array of shape "
                     f"s.shape + (2, 2), equal to dynamic(omega) at s = i omega)", kind=TypeError)

    def kc(self, spin: Optional[float] = None) -> tuple[npt.NDArray[Any], npt.NDArray[Any]]:
        """(K [N/m], C [N s/m]) 2x2 at a spin speed [rad/s], for a viscous spring.

        Default: a TypeError (only a spring with ``viscous = True`` has them; it must override this).
        """
        return checks.error(f"{type(self).__name__}.kc(spin) [N/m, N s/m] is not defined: only a viscous spring "
                     f"(viscous = True, dynamic = K + i omega C) gives (K, C); set viscous = True and implement "
                     f"kc(spin) if it is one", kind=TypeError)

    def scalar(self, omega: ArrayLike) -> ComplexArray:
        """The one complex stiffness of an isotropic spring, shape (nf,) [N/m].

        Default: ``dynamic(omega)[:, 0, 0]``; a ValueError for a spring that is not isotropic.
        """
        if not self.isotropic:
            checks.error(f"scalar() needs an isotropic spring ({type(self).__name__} is not: kxx != kzz or cross "
                         "terms); use dynamic() for the 2x2 form")
        return np.asarray(self.dynamic(_omega(omega)))[:, 0, 0]


def check_spring(name: str, sp: Any) -> Spring:
    """``sp`` must be a :class:`Spring`; an InputTypeError naming ``name`` and what is missing otherwise.

    Examples
    --------
    >>> from rotorlib import LinearSpring
    >>> check_spring("bearing", LinearSpring(1e7)).viscous
    True
    >>> check_spring("bearing", 1e7)
    Traceback (most recent call last):
    ...
    rotorlib.checks.InputTypeError: bearing must be a spring: a rotorlib.Spring (LinearSpring, ShearSheet, \
JournalSpring, LossFactorSpring or a subclass of rotorlib.Spring implementing dynamic(omega, spin=None) [N/m] and \
static() [N/m]); got float

    Notebook: 04_support_models.ipynb
    """
    if not isinstance(sp, Spring):
        has = [m for m in SPRING_METHODS if callable(getattr(sp, m, None))]
        note = (f" (it has {', '.join(m + '()' for m in has)}: derive it from rotorlib.Spring)" if has else "")
        checks.fail(name, None, "be a spring: a rotorlib.Spring (LinearSpring, ShearSheet, JournalSpring, "
                    "LossFactorSpring or a subclass of rotorlib.Spring implementing dynamic(omega, spin=None) [N/m] "
                    "and static() [N/m])",
                    type(sp).__name__, note=note, kind=checks.InputTypeError)
    return sp
