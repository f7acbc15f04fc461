"""Supports: dynamic stiffnesses acting on the translations (u, w) of one rotor node.

Every support is a chain  rotor node -- spring 0 -- mass 0 -- spring 1 -- ... -- frame.
A spring is a 2x2 complex dynamic stiffness on (x, z) at each frequency. The chain enters
the rotor either by adding its masses as DOFs (Eq. (6)-(9)) or condensed into one
equivalent dynamic stiffness at the node (GEP, Eq. (10)); back-substitution recovers the
internal motion and the force into the frame.

Notebook: 04_support_models.ipynb
"""
import numpy as np

from . import checks
from .material import FractionalMaterial

EYE2 = np.eye(2)


def _omega(omega):
    return checks.speeds("omega", omega)


def _spin(spin, omega):
    if spin is None:
        return omega  # simplified Campbell: spin = excitation frequency
    s = checks.speeds("spin", spin)
    if s.size == 1:
        return np.broadcast_to(s, omega.shape)
    if s.shape != omega.shape:
        raise ValueError(f"spin [rad/s] must be a scalar or have omega's shape {omega.shape}; got shape {s.shape}")
    return s


def _laplace_variable(s):
    """Check a Laplace variable: complex, finite, any shape [1/s]."""
    if type(s) is np.ndarray and s.dtype == complex and np.isfinite(s).all():   # fast path
        return s
    return checks.finite_complex("s", s, "1/s")


def _laplace_spin(spin):
    """None, or a single spin speed [rad/s] >= 0, as float."""
    if spin is None:
        return None
    if type(spin) is float and 0.0 <= spin < np.inf:   # fast path
        return spin
    v = checks.speeds("spin", spin)
    if v.size != 1:
        raise ValueError(f"spin [rad/s] must be a single speed for a Laplace-domain stiffness; got {v.size} values")
    return float(v[0])


def _node_motion(q_node, nf):
    """Check a node-motion phasor array: (nf, 2) complex [m], finite."""
    q = checks.finite_complex("q_node", q_node, "m")
    if q.size != 2 * nf:
        raise ValueError(f"q_node [m] must hold (u, w) at each of the {nf} frequencies, shape ({nf}, 2); "
                         f"got shape {q.shape}")
    return q.reshape(nf, 2)


# ====================================================================== springs
class LinearSpring:
    """Linear bearing spring: K + i Omega C with constant 2x2 K [N/m] and C [N s/m].

    Parameters
    ----------
    kxx, kzz : float
        Direct stiffness [N/m], > 0.
    kxz, kzx : float
        Cross-coupled stiffness [N/m] (default 0).
    cxx, czz : float
        Direct damping [N s/m], >= 0 (default 0).
    cxz, czx : float
        Cross-coupled damping [N s/m] (default 0).


    Notebook: 04_support_models.ipynb
    """

    viscous = True

    def __init__(self, kxx, kzz=None, kxz=0.0, kzx=0.0, cxx=0.0, czz=None, cxz=0.0, czx=0.0):
        kxx = checks.positive_scalar("kxx", kxx, "N/m")
        kzz = kxx if kzz is None else checks.positive_scalar("kzz", kzz, "N/m")
        cxx = checks.nonnegative_scalar("cxx", cxx, "N s/m")
        czz = cxx if czz is None else checks.nonnegative_scalar("czz", czz, "N s/m")
        for n, v, u in (("kxz", kxz, "N/m"), ("kzx", kzx, "N/m"), ("cxz", cxz, "N s/m"), ("czx", czx, "N s/m")):
            checks.real_scalar(n, v, u, -checks.LIMITS[u][1], checks.LIMITS[u][1])
        self.Kmat = np.array([[kxx, kxz], [kzx, kzz]], dtype=float)
        self.Cmat = np.array([[cxx, cxz], [czx, czz]], dtype=float)

    @property
    def isotropic(self):
        return (self.Kmat[0, 1] == 0 and self.Kmat[1, 0] == 0 and self.Kmat[0, 0] == self.Kmat[1, 1]
                and self.Cmat[0, 1] == 0 and self.Cmat[1, 0] == 0 and self.Cmat[0, 0] == self.Cmat[1, 1])

    def kc(self, spin=None):
        """(K, C) 2x2 [N/m], [N s/m] (independent of spin)."""
        return self.Kmat, self.Cmat

    def scalar(self, omega):
        """k + i Omega c for an isotropic spring, shape (nf,)."""
        if not self.isotropic:
            raise ValueError("scalar() needs an isotropic spring (kxx = kzz, cxx = czz, no cross terms); "
                             "use dynamic() for the 2x2 form")
        omega = checks.speeds("omega", omega)
        return self.Kmat[0, 0] + 1j * omega * self.Cmat[0, 0]

    def dynamic(self, omega, spin=None):
        """Dynamic stiffness (nf, 2, 2) [N/m] at frequencies omega [rad/s]."""
        omega = _omega(omega)
        return self.Kmat + 1j * omega[:, None, None] * self.Cmat

    def static(self):
        return self.Kmat

    def laplace(self, s, spin=None):
        """Dynamic stiffness continued to complex s: K + s C, shape s.shape + (2, 2) [N/m].

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s]; s = i Omega gives :meth:`dynamic`.
        spin : float, optional
            Spin speed [rad/s] (unused: K and C do not depend on it).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        _laplace_spin(spin)
        return self.Kmat + s[..., None, None] * self.Cmat


class ShearSheet:
    """Viscoelastic sheet in shear: k(Omega, T) = G(Omega, T) A / h, isotropic in (x, z).

    Parameters
    ----------
    material : FractionalMaterial
    area : float
        Sheared area A [m^2], > 0.
    thickness : float
        Sheet thickness h [m], > 0.
    temperature : float
        [K], above the material's WLF singularity.

    Notebook: 04_support_models.ipynb
    """

    viscous = False

    def __init__(self, material, area, thickness, temperature=298.15):
        if not isinstance(material, FractionalMaterial):
            raise ValueError(f"material must be a FractionalMaterial; got {type(material).__name__}")
        self.material = material
        self.area = checks.positive_scalar("area", area, "m^2")
        self.thickness = checks.positive_scalar("thickness", thickness, "m")
        self.temperature = material.check_temperature(temperature)
        self.isotropic = True

    def scalar(self, omega):
        """G(Omega, T) A / h, shape (nf,) [N/m]."""
        omega = _omega(omega)
        return self.material.shear_modulus(omega, self.temperature) * self.area / self.thickness

    def dynamic(self, omega, spin=None):
        omega = _omega(omega)
        return self.scalar(omega)[:, None, None] * EYE2

    def static(self):
        return self.material.G0 * self.area / self.thickness * EYE2

    def laplace(self, s, spin=None):
        """Dynamic stiffness continued to complex s: G(s, T) A / h I, shape s.shape + (2, 2) [N/m].

        G(s, T) is :meth:`FractionalMaterial.shear_modulus_laplace` (principal branch of
        (s alpha)^beta, cut on the negative real axis); s = i Omega gives :meth:`dynamic`.

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s].
        spin : float, optional
            Spin speed [rad/s] (unused).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        _laplace_spin(spin)
        k = self.material.shear_modulus_laplace(s, self.temperature) * (self.area / self.thickness)
        return np.asarray(k)[..., None, None] * EYE2


def _check_spring(name, sp):
    """``sp`` must be a spring: an object with dynamic(omega, spin) and static()."""
    if not (callable(getattr(sp, "dynamic", None)) and callable(getattr(sp, "static", None))):
        checks.fail(name, None, "be a spring (LinearSpring, ShearSheet, JournalSpring, ...)", type(sp).__name__,
                    kind=checks.InputTypeError)
    return sp


# ====================================================================== chain support
class ChainSupport:
    """Support made of springs and masses in series from the rotor node to the rigid frame.

    Parameters
    ----------
    springs : sequence
        ``len(masses) + 1`` springs (LinearSpring, ShearSheet, JournalSpring, ...) from the
        node outward; the last one connects to the frame.
    masses : sequence of float
        Internal masses [kg], > 0, each moving in x and z (2 DOFs).
    name : str
        Label for plots.

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, springs, masses=(), name="support"):
        self.springs = checks.sequence("springs", springs, "springs")
        for i, sp in enumerate(self.springs):
            _check_spring(f"springs[{i}]", sp)
        self.masses = tuple(checks.positive_scalar(f"masses[{i}]", m, "kg")
                            for i, m in enumerate(checks.sequence("masses", masses, "masses [kg]")))
        if len(self.springs) != len(self.masses) + 1:
            raise ValueError(f"a chain with {len(self.masses)} masses needs {len(self.masses) + 1} springs; "
                             f"got {len(self.springs)}")
        if not isinstance(name, str):
            checks.fail("name", None, "be a str (a label)", type(name).__name__, kind=checks.InputTypeError)
        self.name = name

    @property
    def n_internal(self):
        """Number of internal masses (each adds 2 DOFs: x and z)."""
        return len(self.masses)

    @property
    def viscous(self):
        """True when the dynamic stiffness is exactly K(spin) + i omega C(spin)."""
        # a user spring that does not say it is viscous (no ``viscous`` attribute) is treated as not viscous
        return self.n_internal == 0 and all(getattr(s, "viscous", False) is True for s in self.springs)

    @property
    def isotropic(self):
        return all(getattr(s, "isotropic", False) for s in self.springs)

    def kc(self, spin):
        """(K, C) at a spin speed, for a viscous support without internal masses."""
        if not self.viscous:
            raise ValueError(f"{self.name}: kc() needs a viscous support without internal masses")
        spin = checks.nonnegative_scalar("spin", spin, "rad/s", bounds=(None, checks.MAX_SPEED))
        return self.springs[0].kc(spin)

    def spring_values(self, omega, spin=None):
        """Each spring's (nf, 2, 2) dynamic stiffness [N/m]."""
        omega = _omega(omega)
        spin = _spin(spin, omega)
        return [s.dynamic(omega, spin) for s in self.springs]

    def _recursion(self, omega, spin):
        """Condense from the frame inward. Returns k_eq and the T_j = S_{j+1} - Omega^2 m_j I."""
        ks = self.spring_values(omega, spin)
        w2 = (omega ** 2)[:, None, None]
        S = ks[-1]
        Ts = [None] * self.n_internal
        for j in reversed(range(self.n_internal)):
            T = S - w2 * self.masses[j] * EYE2
            Ts[j] = T
            k = ks[j]
            S = k - k @ np.linalg.solve(k + T, k)
        return S, Ts, ks

    def dynamic_stiffness(self, omega, spin=None):
        """Equivalent dynamic stiffness at the rotor node, (nf, 2, 2) [N/m] (GEP, Eq. (10)).

        Parameters
        ----------
        omega : array_like
            Excitation frequencies [rad/s], >= 0.
        spin : array_like, optional
            Spin speeds [rad/s]; default ``omega`` (simplified Campbell).

        Notebook: 04_support_models.ipynb
        """
        omega = _omega(omega)
        return self._recursion(omega, spin)[0]

    def internal_motion(self, omega, q_node, spin=None):
        """Back-substitution: motion of the internal masses, (nf, n_internal, 2) [m].

        x_j = (k_j + T_j)^-1 k_j x_{j-1}, x_{-1} = node motion ``q_node`` (nf, 2).
        """
        omega = _omega(omega)
        x = _node_motion(q_node, len(omega))
        _, Ts, ks = self._recursion(omega, spin)
        out = np.zeros((len(omega), self.n_internal, 2), dtype=complex)
        for j in range(self.n_internal):
            x = np.linalg.solve(ks[j] + Ts[j], (ks[j] @ x[..., None]))[..., 0]
            out[:, j] = x
        return out

    def frame_force(self, omega, q_node, spin=None):
        """Force transmitted into the frame by the last spring, (nf, 2) [N]."""
        omega = _omega(omega)
        q_node = _node_motion(q_node, len(omega))
        last = q_node if self.n_internal == 0 else self.internal_motion(omega, q_node, spin)[:, -1]
        k_last = self.springs[-1].dynamic(omega, _spin(spin, omega))
        return (k_last @ last[..., None])[..., 0]

    def spring_laplace(self, s, spin=None):
        """Each spring's 2x2 stiffness at complex Laplace variable(s) s [1/s], shape s.shape + (2, 2) [N/m].

        Calls ``laplace(s, spin)`` on every spring; a spring without that method raises a
        TypeError naming this support and the spring.

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        spin = _laplace_spin(spin)
        out = []
        for i, sp in enumerate(self.springs):
            f = getattr(sp, "laplace", None)
            if not callable(f):
                raise TypeError(
                    f"support {self.name!r}: springs[{i}] ({type(sp).__name__}) cannot be continued to complex s; "
                    f"implement laplace(s, spin=None) returning its 2x2 dynamic stiffness [N/m] at the Laplace "
                    f"variable s [1/s] (an array of shape s.shape + (2, 2), equal to dynamic(omega) at s = i omega)")
            k = np.asarray(f(s, spin))
            if k.shape != s.shape + (2, 2):
                raise ValueError(f"support {self.name!r}: springs[{i}].laplace(s, spin) [N/m] must return shape "
                                 f"{s.shape + (2, 2)}; got {k.shape}")
            out.append(k)
        return out

    def laplace_stiffness(self, s, spin=None):
        """Condensed (GEP) stiffness at the rotor node continued to complex s, s.shape + (2, 2) [N/m].

        The recursion of :meth:`dynamic_stiffness` with -Omega^2 replaced by s^2:
        S_n = k_n, S_j = k_j - k_j (k_j + S_{j+1} + s^2 m_j I)^-1 k_j (Eq. (10) at complex s).
        It has poles where an internal block k_j + S_{j+1} + s^2 m_j I is singular (the
        support's own resonances with the rotor node held).

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s].
        spin : float, optional
            Spin speed [rad/s] (needed by speed-dependent springs such as JournalSpring).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        ks = self.spring_laplace(s, spin)
        s2 = (s ** 2)[..., None, None]
        S = ks[-1]
        for j in reversed(range(self.n_internal)):
            k = ks[j]
            S = k - k @ np.linalg.solve(k + S + s2 * self.masses[j] * EYE2, k)
        return S

    def static_stiffness(self):
        """Real static (Omega -> 0) stiffness at the node, 2x2 [N/m] (springs in series)."""
        flex = sum(np.linalg.inv(np.real(s.static())) for s in self.springs)
        return np.linalg.inv(flex)

    def spring_loads(self, load, g=None):
        """Static vertical load [N] each spring carries (gravity along -z), node outward.

        Spring j carries the load at the node plus the weight of the masses between it and the
        rotor: F_j = load + g (m_0 + ... + m_{j-1}) (the frame reacts the total).

        Parameters
        ----------
        load : float
            Static load the rotor puts on the support node [N], >= 0.
        g : float, optional
            Gravitational acceleration [m/s^2], >= 0 (default standard gravity).

        Returns
        -------
        ndarray (len(springs),) [N]

        Notebook: 12_design_for_service.ipynb
        """
        from .units import GRAVITY
        load = checks.nonnegative("load", load, "N")
        if np.ndim(load) != 0:
            raise ValueError(f"load [N] must be a single load; got shape {np.shape(load)}")
        g = GRAVITY if g is None else checks.nonnegative("g", g, "m/s^2")
        carried = np.cumsum((0.0,) + self.masses)              # mass between spring j and the rotor
        return float(load) + float(g) * carried

    def static_deflection(self, load, g=None):
        """Static deflection [m] of the node relative to the frame under its load and the
        support's own weight (positive downward, gravity along -z).

        Each spring j deflects by its real static compliance times the load it carries
        (:meth:`spring_loads`: the node load plus the weight of the masses between it and the
        rotor); the deflections add. For the VE support (Fig. 1): W / k_b + (W + m_bs g) h1 / (G0 A)
        + (W + (m_bs + m) g) h2 / (G0 A).

        Parameters
        ----------
        load : float
            Static load on the node [N], >= 0 (the rotor's weight share).
        g : float, optional
            Gravitational acceleration [m/s^2], >= 0 (default standard gravity; 0 ignores the
            support's own weight).

        Returns
        -------
        float [m]

        Notebook: 12_design_for_service.ipynb
        """
        loads = self.spring_loads(load, g)
        d = np.zeros(2)
        for F, s in zip(loads, self.springs):
            d += np.linalg.solve(np.real(s.static()), np.array([0.0, F]))
        return float(d[1])

    def __repr__(self):
        return f"{type(self).__name__}({self.name!r}, {len(self.springs)} springs, masses={self.masses})"


class LinearBearing(ChainSupport):
    """A bearing with stiffness and damping only (no added DOFs). Arguments of LinearSpring.

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, kxx, kzz=None, kxz=0.0, kzx=0.0, cxx=0.0, czz=None, cxz=0.0, czx=0.0, name="bearing"):
        super().__init__([LinearSpring(kxx, kzz, kxz, kzx, cxx, czz, cxz, czx)], (), name)


class SleeveBearing(ChainSupport):
    """Roller bearing in a viscoelastic sleeve: bearing -> shell (m_bs) -> one sheet -> frame.

    Parameters
    ----------
    bearing : LinearSpring
    shell_mass : float
        Bearing shell mass m_bs [kg], > 0.
    sheet : ShearSheet

    Notebook: 08_optimization.ipynb
    """

    def __init__(self, bearing, shell_mass, sheet, name="bearing + VE sheet"):
        _check_spring("bearing", bearing)
        _check_spring("sheet", sheet)
        checks.positive_scalar("shell_mass", shell_mass, "kg")
        super().__init__([bearing, sheet], [shell_mass], name)


class VESupport(ChainSupport):
    """The paper's support: bearing -> shell -> sheet 1 -> tuning mass -> sheet 2 -> frame (Fig. 1).

    Parameters
    ----------
    bearing : LinearSpring
        Bearing spring k_b (+ i Omega c_b).
    shell_mass : float
        m_bs [kg], > 0.
    sheet1, sheet2 : ShearSheet
        Viscoelastic sheets k(Omega)_1, k(Omega)_2.
    tuning_mass : float
        m [kg], > 0.

    Examples
    --------
    >>> from rotorlib import load_table4
    >>> butyl = load_table4()["Butylic"]
    >>> support = VESupport(LinearSpring(2e7, cxx=2e3), 1.0, ShearSheet(butyl, area=0.01, thickness=5e-3),
    ...                     5.0, ShearSheet(butyl, area=0.01, thickness=5e-3))
    >>> support.n_internal                                  # shell mass and tuning mass: 4 extra DOFs
    2
    >>> k = support.k_eq_eq10([0.0, 1000.0])                # Eq. (10), N/m
    >>> round(float(k[0].real) / 1e3, 1)                    # kN/m; static: 1 / (1/k_b + 2 h / (G0 A))
    178.4

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, bearing, shell_mass, sheet1, tuning_mass, sheet2, name="VE support"):
        for n, sp in (("bearing", bearing), ("sheet1", sheet1), ("sheet2", sheet2)):
            _check_spring(n, sp)
        checks.positive_scalar("shell_mass", shell_mass, "kg")
        checks.positive_scalar("tuning_mass", tuning_mass, "kg")
        super().__init__([bearing, sheet1, sheet2], [shell_mass, tuning_mass], name)

    def k_eq_eq10(self, omega):
        """Closed form of Eq. (10) for isotropic springs, shape (nf,) [N/m].

        k_eq = k_b - k_b^2 / (k_b + k1 - Omega^2 m_bs - k1^2 / (k1 + k2 - Omega^2 m))
        """
        omega = _omega(omega)
        if not self.isotropic:
            raise ValueError(f"{self.name}: k_eq_eq10 (Eq. (10)) needs isotropic springs (kxx = kzz, no cross "
                             "terms); use dynamic_stiffness for the 2x2 form")
        return gep_stiffness(self.springs[0].scalar(omega), self.springs[1].scalar(omega),
                             self.springs[2].scalar(omega), self.masses[0], self.masses[1], omega)


def gep_stiffness(kb, k1, k2, m_bs, m, omega):
    """Eq. (10): equivalent dynamic stiffness [N/m] of the two-sheet support (scalars/arrays).

    Notebook: 04_support_models.ipynb
    """
    m_bs = checks.positive("m_bs", m_bs, "kg")
    m = checks.positive("m", m, "kg")
    w2 = checks.nonnegative("omega", omega, "rad/s", bounds=(None, checks.MAX_SPEED)) ** 2
    if np.size(w2) == 0:
        checks.fail("omega", "rad/s", "hold at least one value", "an empty array")
    kb, k1, k2 = (checks.complex_bounded(name, v, "N/m") for name, v in (("kb", kb), ("k1", k1), ("k2", k2)))
    try:
        np.broadcast_shapes(*(np.shape(v) for v in (kb, k1, k2, m_bs, m, w2)))
    except ValueError:
        checks.fail("kb, k1, k2, m_bs, m, omega", None, "broadcast together (scalars, or arrays of compatible shapes)",
                    ", ".join(str(np.shape(v)) for v in (kb, k1, k2, m_bs, m, w2)))
    with np.errstate(all="ignore"):
        out = kb - kb ** 2 / (kb + k1 - w2 * m_bs - k1 ** 2 / (k1 + k2 - w2 * m))
    if not np.isfinite(out).all():
        checks.fail("k_eq", "N/m", "be finite: an undamped internal resonance falls exactly on a grid frequency omega "
                    "[rad/s] (add damping to k1 or k2, or move the grid)", "inf", note="")
    return out


def support_example(kind="ve"):
    """Supports of the didactic rotor for doctests: 'roller', 'sleeve' or 've'.

    >>> s = support_example("ve")
    >>> s.n_internal
    2

    Notebook: 04_support_models.ipynb
    """
    from .material import material_example
    mat = material_example("Butylic")
    kb = LinearSpring(2e7, cxx=2000.0)
    if kind == "roller":
        return LinearBearing(2e7, cxx=2000.0, name="roller bearing")
    if kind == "sleeve":
        return SleeveBearing(kb, 1.0, ShearSheet(mat, 0.01, 5e-3))
    if kind == "ve":
        return VESupport(kb, 1.0, ShearSheet(mat, 0.01, 5e-3), 5.0, ShearSheet(mat, 0.01, 5e-3))
    raise ValueError(f"kind must be 'roller', 'sleeve' or 've'; got {kind!r}")


class JournalSpring:
    """Short (Ocvirk) plain journal bearing: K(spin) + i Omega C(spin), recomputed at every speed.

    Parameters
    ----------
    load : float
        Static load carried [N], > 0 (gravity along -z).
    diameter, length, clearance : float
        Journal diameter, bearing length and radial clearance [m], > 0.
    viscosity : float
        Oil viscosity [Pa s], > 0.

    Coefficients from :func:`rotorlib.journal.short_bearing` (Friswell et al. 2010, Sec. 5.5),
    written in rotorlib's (x, z) frame. Not isotropic; zero spin is rejected.

    Notebook: 09_commercial_rotor.ipynb
    """

    viscous = True
    isotropic = False

    def __init__(self, load, diameter, length, clearance, viscosity):
        from .journal import short_bearing
        self._short = short_bearing
        self.params = dict(load=load, diameter=diameter, length=length, clearance=clearance, viscosity=viscosity)
        short_bearing(spin=100.0, **self.params)  # validates the parameters

    def state(self, spin):
        """ShortBearingState at spin speed(s) [rad/s], > 0."""
        return self._short(spin=spin, **self.params)

    def kc(self, spin):
        st = self.state(float(spin))
        return st.K, st.C

    def dynamic(self, omega, spin=None):
        omega = _omega(omega)
        spin = _spin(spin, omega)
        st = self.state(np.asarray(spin, dtype=float))
        return st.K + 1j * omega[:, None, None] * st.C

    def static(self):
        raise ValueError("spin [rad/s] must be > 0 for a journal bearing: it has no static stiffness at zero speed")

    def laplace(self, s, spin=None):
        """Dynamic stiffness continued to complex s: K(spin) + s C(spin), shape s.shape + (2, 2) [N/m].

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s].
        spin : float
            Spin speed [rad/s], > 0 (required: the coefficients depend on it).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        spin = _laplace_spin(spin)
        if spin is None:
            raise ValueError("spin [rad/s] is needed for a journal bearing's Laplace-domain stiffness (K and C "
                             "depend on it); got None")
        cache = getattr(self, "_laplace_kc", None)   # (spin, K, C) of the last call: solvers call at one spin
        if cache is None or cache[0] != spin:
            cache = (spin,) + tuple(self.kc(spin))
            self._laplace_kc = cache
        return cache[1] + s[..., None, None] * cache[2]


class JournalBearing(ChainSupport):
    """Plain short journal bearing as a support (no added DOFs); see :class:`JournalSpring`.

    Notebook: 09_commercial_rotor.ipynb
    """

    def __init__(self, load, diameter, length, clearance, viscosity, name="journal bearing"):
        super().__init__([JournalSpring(load, diameter, length, clearance, viscosity)], (), name)
