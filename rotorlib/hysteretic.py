"""Loss-factor (hysteretic, structural) springs: k (1 + i eta), independent of frequency.

A common model of rubber mounts, elastomer rings and structural damping when only a
stiffness and a loss factor are known: the force lags the displacement by the same angle
arctan(eta) at every frequency, and the energy dissipated per cycle, pi eta k X^2, does not
depend on frequency (a viscous damper's, pi c Omega X^2, grows with it). Compare
:class:`rotorlib.supports.ShearSheet`, whose G(Omega, T) A / h carries the frequency and
temperature dependence of a real viscoelastic material.

The model is meant for harmonic motion at Omega >= 0 (its time-domain counterpart is not
causal); the modal analysis uses it at the positive-frequency eigenvalues, which is where it
is defined.

Notebook: 04_support_models.ipynb
"""
import numpy as np

from . import checks
from .supports import ChainSupport, _omega  # _omega: the frequency check of every spring

MAX_LOSS_FACTOR = 10.0  #: largest loss factor eta [-] accepted (rubbers reach ~1-2)


class LossFactorSpring:
    """Hysteretic spring K (1 + i eta) on (x, z), the same at every frequency.

    Parameters
    ----------
    kxx : float
        Direct storage stiffness [N/m], > 0.
    eta : float
        Loss factor [-], in [0, 10] (the tangent of the loss angle; 0 is a lossless spring).
    kzz : float, optional
        Storage stiffness along z [N/m], > 0 (default ``kxx``).

    Usable wherever a spring is: in a :class:`rotorlib.ChainSupport` chain, or as a bearing
    (:class:`LossFactorBearing`). ``viscous`` is True because its dynamic stiffness is exactly
    K + i Omega C with a constant complex K = K' (1 + i eta) and C = 0, so the modal analysis
    needs no trial frequency.

    Examples
    --------
    >>> spring = LossFactorSpring(kxx=1e6, eta=0.2)
    >>> spring.dynamic([10.0, 1000.0])[:, 0, 0]          # N/m, the same at both frequencies
    array([1000000.+200000.j, 1000000.+200000.j])
    >>> spring.loss_angle                                 # rad, arctan(eta)
    0.19739555984988078

    Notebook: 04_support_models.ipynb
    """

    viscous = True

    def __init__(self, kxx, eta, kzz=None):
        kxx = checks.positive_scalar("kxx", kxx, "N/m")
        kzz = kxx if kzz is None else checks.positive_scalar("kzz", kzz, "N/m")
        self.eta = checks.real_scalar("eta", eta, "-", 0.0, MAX_LOSS_FACTOR)
        self.Kstorage = np.diag([kxx, kzz])
        self.Kmat = self.Kstorage * (1.0 + 1j * self.eta)     # complex 2x2 [N/m]
        self.Cmat = np.zeros((2, 2))

    @property
    def isotropic(self):
        return bool(self.Kstorage[0, 0] == self.Kstorage[1, 1])

    @property
    def loss_angle(self):
        """Loss angle arctan(eta) [rad] by which the force leads the displacement."""
        return float(np.arctan(self.eta))

    def kc(self, spin=None):
        """(K (1 + i eta), 0): complex stiffness [N/m] and zero viscous damping [N s/m], 2x2."""
        return self.Kmat, self.Cmat

    def scalar(self, omega):
        """k (1 + i eta) for an isotropic spring, shape (nf,) [N/m]."""
        if not self.isotropic:
            checks.error("scalar() needs an isotropic spring (kxx = kzz); use dynamic() for the 2x2 form")
        omega = _omega(omega)
        return np.full(omega.shape, self.Kmat[0, 0])

    def dynamic(self, omega, spin=None):
        """Dynamic stiffness (nf, 2, 2) [N/m] at frequencies omega [rad/s], >= 0."""
        omega = _omega(omega)
        return np.broadcast_to(self.Kmat, omega.shape + (2, 2)).copy()

    def static(self):
        """Static stiffness [N/m], 2x2: the storage part K (the loss part is a harmonic-motion model)."""
        return self.Kstorage

    def laplace(self, s, spin=None):
        """Dynamic stiffness continued to complex s [1/s]: the constant K (1 + i eta), shape s.shape + (2, 2).

        The continuation from the positive-frequency axis (s = i Omega, Omega > 0), where the
        model is defined; it matches :meth:`dynamic` there.

        Notebook: 04_support_models.ipynb
        """
        s = checks.finite_complex("s", s, "1/s")
        if s.size == 0:
            checks.fail("s", "1/s", "hold at least one value", "an empty array")
        return np.broadcast_to(self.Kmat, s.shape + (2, 2)).copy()

    def __repr__(self):
        k = self.Kstorage
        return f"LossFactorSpring(kxx={k[0, 0]!r}, eta={self.eta!r}, kzz={k[1, 1]!r})"


class LossFactorBearing(ChainSupport):
    """A bearing (or a mount) with a loss-factor spring only: no added DOFs; see :class:`LossFactorSpring`.

    Examples
    --------
    >>> b = LossFactorBearing(kxx=2e7, eta=0.1)
    >>> complex(b.dynamic_stiffness([100.0])[0, 1, 1])          # N/m
    (20000000+2000000j)

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, kxx, eta, kzz=None, name="loss-factor bearing"):
        super().__init__([LossFactorSpring(kxx, eta, kzz)], (), name)
