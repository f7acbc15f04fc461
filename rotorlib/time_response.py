"""The rotor in time: run-up, run-down and constant-speed runs of any RotorSystem.

Equations (composed DOF-addition system of Eq. (6)-(9), q on the rotor and support-mass DOFs):

    M q'' + (C(Omega) + Omega G) q' + (K(Omega) + Omega' K_a) q = F_u(t) + f_sheets + f_film,

* Omega(t) G q' -- the gyroscopic term at the instantaneous spin (G skew, per unit spin);
* Omega'(t) K_a q -- the angular-acceleration term. The kinetic energy holds
  Omega int rho I_p psi' theta dy, whose Lagrange derivative for psi is
  d/dt (Omega rho I_p theta) = Omega rho I_p theta' + Omega' rho I_p theta: K_a is the psi-row part
  of G (the entries G[psi, theta] = +I_p, the theta-rows dropped);
* the unbalance m e at phase phi, theta(t) = int Omega dt:
  F_u = m e (Omega^2 sin(theta + phi) - Omega' cos(theta + phi)),
  F_w = m e (Omega^2 cos(theta + phi) + Omega' sin(theta + phi)) (minus the mass times the
  acceleration of the eccentric point e (sin, cos)(theta + phi)); at constant speed it is the
  phasor of :meth:`RotorSystem.unbalance_force`;
* springs of the chains: a :class:`LinearSpring` as K, C; a :class:`LossFactorSpring`
  K (1 + i eta) -- a model defined for harmonic motion only, its time-domain counterpart is not
  causal -- as the equivalent viscous damper C = eta K / max(Omega, OMEGA_HYSTERETIC) at the
  instantaneous spin (exact for the synchronous steady state, the response the model is used for;
  free vibrations at other frequencies get the damping of the spin frequency); a
  :class:`ShearSheet` through its passive generalised-Maxwell realisation
  (:mod:`rotorlib.realization`): k0 in parallel with branches k_j, each with an internal variable,
  tau_j z_j' = d - z_j; a :class:`JournalSpring` with K(Omega), C(Omega) at the instantaneous spin
  (``journal="linear"``), or with the nonlinear Ocvirk film force about the static journal position
  at the first spin (``journal="nonlinear"``, :func:`rotorlib.journal.ocvirk_force`), mounted
  directly or inside a chain.

Integrator: the 3-stage Radau IIA collocation method (order 5, L-stable: the stiff internal
variables and the unresolved shaft modes are damped, the resolved ones are not), fixed step in each
output interval, simplified Newton iterations with a frozen, factorised iteration matrix (refreshed
when the spin has moved or the iteration slows), started from the last step's collocation polynomial
extrapolated. The step is the largest that divides the output interval and keeps the method's
amplitude-and-phase error per period at ``f_max_hz`` below ``rtol`` (by default at the highest spin
reached so far). The stage system is condensed to the Nr displacement DOFs (the sheet branches are
diagonal) and its solution is precomputed as one matrix per eigenvalue of the method. The spin-dependent
matrices of the stages (journal coefficients, hysteretic damping) are built per step of a varying spin and
once per distinct spin where it is constant (a constant-speed run builds them once).

Optionally (``n_modes=``) the run is integrated in a Craig-Bampton basis (:mod:`rotorlib.reduction`):
the shaft translations at the supports and unbalances and the support masses physical, the rest of
the shaft in its lowest fixed-interface modes -- a few tens of DOFs instead of hundreds, with the
error of the truncated modes (tests/test_time_response.py, rotorlib/paper/bench/time_domain.py).

Notebooks: 15_run_up.ipynb, 16_oil_whip.ipynb
"""
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np
import scipy.linalg as sla
from scipy.interpolate import PchipInterpolator

from . import checks
from .supports import LossFactorSpring
from .journal import _ocvirk, static_journal_position
from .realization import DEFAULT_BAND_HZ, realize_sheet
from .reduction import craig_bampton
from .supports import JournalSpring, LinearSpring, ShearSheet
from .system import RotorSystem
from .threads import single_threaded

DEBUG = False                 #: print the Newton increments (development aid)
MAX_STEPS = 2_000_000        #: largest number of integration steps of one run
OMEGA_HYSTERETIC = 2 * np.pi  #: rad/s, floor of the spin in a loss-factor spring's equivalent damping
JOURNAL_TABLE = 512           #: speeds of the journal-coefficient table of a linear run
NEWTON_MAX = 7                #: simplified-Newton iterations before the iteration matrix is refreshed
NEWTON_TOL = 1e-9             #: relative Newton increment that ends the iteration
STALL_TOL = 1e-7              #: Newton increments below this (relative) that stop shrinking: rounding level
REFRESH_SPIN = 2e-3            #: spin change (relative to the top spin) that refreshes the iteration matrix
BLOCK_STEPS = 4096            #: steps whose stage spins and unbalance forces are evaluated together
SLOW_ITERATIONS = 3           #: Newton iterations from which the iteration matrix is refreshed at the next step

# ---------------------------------------------------------------- Radau IIA, 3 stages
_S6 = np.sqrt(6.0)
RADAU_C = np.array([(4 - _S6) / 10, (4 + _S6) / 10, 1.0])
RADAU_A = np.array([[(88 - 7 * _S6) / 360, (296 - 169 * _S6) / 1800, (-2 + 3 * _S6) / 225],
                    [(296 + 169 * _S6) / 1800, (88 + 7 * _S6) / 360, (-2 - 3 * _S6) / 225],
                    [(16 - _S6) / 36, (16 + _S6) / 36, 1 / 9]])
_AINV = np.linalg.inv(RADAU_A)
_lam, _T = np.linalg.eig(_AINV)
_o = [int(np.argmin(np.abs(_lam.imag)))] + [int(i) for i in np.argsort(-_lam.imag) if abs(_lam[i].imag) > 1e-9][:1]
_o.append([i for i in range(3) if i not in _o][0])
RADAU_LAM, RADAU_T = _lam[_o], _T[:, _o]
RADAU_T[:, 2] = np.conj(RADAU_T[:, 1])
RADAU_TI = np.linalg.inv(RADAU_T)
RADAU_T0 = RADAU_T[:, :1].real.copy()


def _predictor():
    """(3, 3): stage increments of the next step (same h) from the last step's, by extrapolating its
    collocation polynomial (through 0 at c = 0 and the stages at c_i) to 1 + c_j, less the new base."""
    nodes = np.concatenate([[0.0], RADAU_C])
    P = np.empty((3, 3))
    for j, x in enumerate(1.0 + RADAU_C):
        for i in range(3):
            others = np.delete(nodes, i + 1)
            P[j, i] = np.prod((x - others) / (nodes[i + 1] - others))
    P[:, 2] -= 1.0
    return P


_PREDICT = _predictor()


def radau_stability(z: complex) -> complex:
    """Stability function R(z) = 1 + z b^T (I - z A)^-1 1 of the 3-stage Radau IIA method [-].

    Examples
    --------
    >>> bool(abs(radau_stability(0.3j) - np.exp(0.3j)) < 2e-7)     # order 5: local error ~ z^6
    True

    Notebook: 15_run_up.ipynb
    """
    z = complex(z)
    return complex(1 + z * RADAU_A[2] @ np.linalg.solve(np.eye(3) - z * RADAU_A, np.ones(3)))


def step_for_accuracy(rtol: float, f_max_hz: float) -> float:
    """Largest step [s] whose amplitude-and-phase error per period at f_max_hz is <= rtol.

    The error of one step on y' = i w y is |R(i w h) - e^{i w h}|; a period takes 2 pi / (w h)
    steps.

    Parameters
    ----------
    rtol : float
        Relative error per period [-], in [1e-12, 1e-2].
    f_max_hz : float
        Highest frequency resolved [Hz], > 0.

    Examples
    --------
    >>> h = step_for_accuracy(1e-6, 100.0)
    >>> round(float(h) * 1e3, 3)                     # ms
    0.411

    Notebook: 15_run_up.ipynb
    """
    rtol = checks.in_range("rtol", rtol, "-", 1e-12, 1e-2, low_open=False, high_open=False)
    f = checks.positive_scalar("f_max_hz", f_max_hz, "Hz")
    return float(_step_per_radian(float(rtol)) / (2 * np.pi * f))


@lru_cache(maxsize=64)
def _step_per_radian(rtol):
    """The largest w h [rad] whose error per period is <= rtol (bisection in log; once per rtol per process)."""
    def err(y):
        return abs(radau_stability(1j * y) - np.exp(1j * y)) * 2 * np.pi / y

    lo, hi = 1e-4, 2.0
    for _ in range(60):
        mid = np.sqrt(lo * hi)
        lo, hi = (mid, hi) if err(mid) <= rtol else (lo, mid)
    return lo


# ---------------------------------------------------------------- result
@dataclass
class TimeResponse:
    """A time response: outputs at the times asked for.

    Attributes
    ----------
    t : ndarray (nt,)
        Output times [s].
    spin : ndarray (nt,)
        Spin Omega [rad/s] at t.
    theta : ndarray (nt,)
        Unbalance phase angle int_{t0}^{t} Omega dt [rad].
    q : ndarray (nt, 2)
        Displacements u, w at the probe [m].
    probe : float or None
        Probe position [m].
    y : ndarray (nt, n_state)
        Every state at every output: composed displacements q_c [m] (N), velocities [m/s] (N),
        internal sheet variables [m] (``n_internal``).
    n_steps : int
        Integration steps taken; ``step`` [s] the step; ``n_factor`` the factorisations.

    Notebook: 15_run_up.ipynb
    """

    t: np.ndarray
    spin: np.ndarray
    theta: np.ndarray
    q: np.ndarray
    probe: object
    y: np.ndarray
    n_steps: int
    step: float
    n_factor: int
    model: Any = field(repr=False, default=None)

    @property
    def n_dof(self):
        """Composed DOFs N (rotor and support masses)."""
        return self.model.N

    @property
    def displacement(self):
        """Every composed DOF's displacement, (nt, N) [m]."""
        return self.y[:, :self.model.N]

    @property
    def velocity(self):
        """Every composed DOF's velocity, (nt, N) [m/s]."""
        return self.y[:, self.model.N:2 * self.model.N]

    def state(self, i):
        """(displacements [m] (N,), velocities [m/s] (N,), internal variables [m]) at output i."""
        i = checks.integer("i", i, -len(self.t), len(self.t) - 1, count=False)
        N = self.model.N
        return self.y[i, :N], self.y[i, N:2 * N], self.y[i, 2 * N:]

    @property
    def amplitude(self):
        """|q| = sqrt(u^2 + w^2) at the probe, (nt,) [m]."""
        return np.hypot(self.q[:, 0], self.q[:, 1])

    def energy(self) -> dict:
        """Energy balance of the run [J], cumulative from t[0] (trapezoid over the outputs).

        Returns dict: ``stored`` (kinetic + strain energy of the springs, shaft and sheets, minus its
        value at t[0]), ``unbalance`` (work of the unbalance forces), ``drive`` (work of the
        angular-acceleration term -Omega' K_a q and of the non-symmetric part of the stiffness, the
        circulatory journal forces), ``dissipated`` (viscous dampers and sheet branches). The balance
        is unbalance + drive = dissipated + stored; gyroscopic forces do no work.
        Needs outputs fine enough for the trapezoid rule; not for ``journal="nonlinear"``.
        """
        return self.model.energy(self)


# ---------------------------------------------------------------- the model
def _incidence(N, a, b):
    """2 x N matrix P with P q = q[a] - q[b] (b None: the frame)."""
    P = np.zeros((2, N))
    P[[0, 1], a] = 1.0
    if b is not None:
        P[[0, 1], b] = -1.0
    return P


class _Model:
    """The first-order system y' = f(t, y), y = (q, v, z), of a RotorSystem in time."""

    _spin_d: Any            #: Omega'(t) [rad/s^2], set by time_response
    q_floor: float          #: m, displacement scale of the error control
    v_floor: float          #: m/s, velocity scale of the error control

    def __init__(self, system, journal, band_hz, spin_range, n_modes=None):
        self.system = system
        self.journal = journal
        N = self.N = system.n_composed
        n = system.n
        M = np.zeros((N, N))
        M[:n, :n] = system.rotor.M
        G = np.zeros((N, N))
        G[:n, :n] = system.rotor.G
        Ka = np.zeros((N, N))
        psi = np.array([system.rotor.node_dofs(k)[3] for k in range(system.rotor.n_nodes)])
        Ka[psi, :n] = system.rotor.G[psi]                     # psi rows of G: Omega' rho I_p theta
        K = np.zeros((N, N))
        K[:n, :n] = system.rotor.K
        C = np.zeros((N, N))
        hyst, journals, Pz, gz, tz = [], [], [], [], []
        for (node, sup), idof in zip(system.supports, system.internal_dofs):
            chain = [system.rotor.translation_dofs(node)] + [idof[j] for j in range(sup.n_internal)]
            for j, sp in enumerate(sup.springs):
                P = _incidence(N, chain[j], chain[j + 1] if j + 1 < len(chain) else None)
                if isinstance(sp, LinearSpring):
                    K += P.T @ sp.Kmat @ P
                    C += P.T @ sp.Cmat @ P
                elif isinstance(sp, LossFactorSpring):
                    K += P.T @ sp.Kstorage @ P
                    hyst.append(P.T @ (sp.eta * sp.Kstorage) @ P)
                elif isinstance(sp, ShearSheet):
                    k0, kb, tau, _ = realize_sheet(sp, band_hz)
                    K += P.T @ P * (k0 + kb.sum())
                    for kk, tt in zip(kb, tau):
                        Pz.append(P)
                        gz.append([kk, kk])
                        tz.append([tt, tt])
                elif isinstance(sp, JournalSpring):
                    journals.append((sp, P))
                else:
                    raise TypeError(f"support {sup.name!r}: springs[{j}] ({type(sp).__name__}) has no time-domain "
                                    "model; time_response handles LinearSpring, LossFactorSpring, ShearSheet and "
                                    "JournalSpring")
            for j, m_ in enumerate(sup.masses):
                M[idof[j], idof[j]] += m_
        self.M, self.G, self.Ka, self.K0, self.C0 = M, G, Ka, K, C
        self.Hyst = sum(hyst) if hyst else None
        nz = self.nz = 2 * len(Pz)
        self.Pz = np.vstack(Pz) if Pz else np.zeros((0, N))           # (nz, N)
        self.gz = np.concatenate(gz) if gz else np.zeros(0)            # N/m
        self.tz = np.concatenate(tz) if tz else np.zeros(0)            # s
        self.n_state = 2 * N + nz
        self.journals = journals
        if journals:
            self.Pj = np.vstack([P for _, P in journals])              # (2J, N)
        # unbalance DOFs
        self.ub = [(int(system.rotor.translation_dofs(system.rotor.node_at(u.position))[0]), u.magnitude, u.phase)
                   for u in system.unbalances]
        self.ub_me = np.array([me for _, me, _ in self.ub])
        self.ub_phase = np.array([ph for _, _, ph in self.ub])
        # the integration coordinates: the composed DOFs, or a Craig-Bampton basis q = T p
        self.n_modes = n_modes
        if n_modes is None:
            self.T = None
            Tb = np.eye(N)
        else:
            bnd = [int(d) for d, _, _ in self.ub] + [int(d) + 1 for d, _, _ in self.ub]
            for (node, sup), idof in zip(system.supports, system.internal_dofs):
                bnd += [int(d) for d in system.rotor.translation_dofs(node)]
            bnd += list(range(system.n, N))
            self.T = Tb = craig_bampton(M, K, bnd, n_modes)
        self.Nr = Nr = Tb.shape[1]
        self.n_int = 2 * Nr + nz
        Mr = Tb.T @ M @ Tb
        Minv = np.linalg.inv(Mr)
        self.Minv = Minv
        self.MK0, self.MC0 = Minv @ (Tb.T @ K @ Tb), Minv @ (Tb.T @ C @ Tb)
        self.MG, self.MKa = Minv @ (Tb.T @ G @ Tb), Minv @ (Tb.T @ Ka @ Tb)
        self.Pzr = self.Pz @ Tb                                         # (nz, Nr)
        self.MBz = Minv @ (self.Pzr.T * self.gz)                        # (Nr, nz)
        self.MHyst = None if self.Hyst is None else Minv @ (Tb.T @ self.Hyst @ Tb)
        if journals:
            self.Pjr = self.Pj @ Tb                                     # (2J, Nr)
            self.MPj = Minv @ self.Pjr.T                                # (Nr, 2J)
        self.TF = Minv @ Tb.T                                           # M_r^-1 T^T: force on the composed DOFs -> p''
        self.Mub = np.array([[self.TF[:, d], self.TF[:, d + 1]] for d, _, _ in self.ub]).reshape(-1, Nr) \
            if self.ub else None
        self.Tproj = None if self.T is None else self.TF @ M             # M-orthogonal projection q -> p
        self._journal_setup(spin_range)

    # ------------------------------------------------------------ journals
    def _journal_setup(self, spin_range):
        if not self.journals:
            return
        lo, hi = spin_range
        if lo <= 0:
            checks.error(f"spin [rad/s] must stay > 0 with a journal bearing (it has no film at zero speed); "
                         f"the run's spin reaches {lo!r} rad/s")
        if self.journal == "linear":
            if hi - lo < 1e-9 * hi:
                self.jgrid = None
                self.jK = np.array([sp.kc(lo)[0] for sp, _ in self.journals])
                self.jC = np.array([sp.kc(lo)[1] for sp, _ in self.journals])
            else:
                grid = np.linspace(lo, hi, JOURNAL_TABLE)
                self.jgrid = grid
                st = [sp.state(grid) for sp, _ in self.journals]
                self.jKt = np.stack([s.K for s in st], axis=1)         # (ng, J, 2, 2)
                self.jCt = np.stack([s.C for s in st], axis=1)
        else:
            self.e0 = np.array([static_journal_position(spin=lo, **sp.params) for sp, _ in self.journals])
            self.jload = np.array([[0.0, sp.params["load"]] for sp, _ in self.journals])
            self.jgeo = [(0.5 * sp.params["diameter"], sp.params["length"], sp.params["clearance"],
                          sp.params["viscosity"]) for sp, _ in self.journals]
            self.jR, self.jL, self.jc, self.jmu = (np.array([g[k] for g in self.jgeo])[:, None] for k in range(4))

    def journal_kc(self, spin):
        """Linear film K, C (J, 2, 2) at spin (scalar) or (ns, J, 2, 2) at an array of spins."""
        spin = np.asarray(spin, dtype=float)
        if self.jgrid is None:
            K, C = self.jK, self.jC
            if spin.ndim:
                return np.broadcast_to(K, spin.shape + K.shape), np.broadcast_to(C, spin.shape + C.shape)
            return K, C
        g = self.jgrid
        x = np.clip((spin - g[0]) / (g[1] - g[0]), 0, len(g) - 1 - 1e-12)
        i = np.floor(x).astype(int)
        f = (x - i)[..., None, None, None]
        return (self.jKt[i] * (1 - f) + self.jKt[i + 1] * f, self.jCt[i] * (1 - f) + self.jCt[i + 1] * f)

    def film_force(self, d, dd, spin):
        """Nonlinear film force deviation (..., J, 2) [N] on the inner DOFs for relative motion d, dd (..., J, 2)."""
        x = self.e0 + d
        if np.any(np.hypot(x[..., 0], x[..., 1]) >= self.jc[:, 0]):
            j = int(np.flatnonzero(np.any(np.hypot(x[..., 0], x[..., 1]) >= self.jc[:, 0], axis=tuple(range(x.ndim - 2))))[0])
            checks.error(f"time_response: journal bearing {j} reached its clearance c = {float(self.jc[j, 0])!r} m "
                         "(eccentricity ratio >= 1: the journal touches the bearing; the film model ends there)")
        sp = np.asarray(spin, dtype=float)
        sp = sp if sp.ndim == 0 else sp[..., None, None]
        return _ocvirk(x, dd, sp, self.jR, self.jL, self.jc, self.jmu, 96) - self.jload

    def film_kc(self, d, dd, spin):
        """Tangent K, C (J, 2, 2) of the nonlinear film at relative motion d, dd (J, 2) [N/m, N s/m]."""
        K = np.zeros((len(self.journals), 2, 2))
        C = np.zeros_like(K)
        c = np.array([g[2] for g in self.jgeo])
        for k in range(2):
            hx = 1e-6 * c[:, None] * np.eye(2)[k]
            K[:, :, k] = -(self.film_force(d + hx, dd, spin) - self.film_force(d - hx, dd, spin)) / (2 * hx[:, k:k + 1])
            hv = 1e-6 * c[:, None] * max(float(spin), 1.0) * np.eye(2)[k]
            C[:, :, k] = -(self.film_force(d, dd + hv, spin) - self.film_force(d, dd - hv, spin)) / (2 * hv[:, k:k + 1])
        return K, C

    # ------------------------------------------------------------ right-hand side
    # (the integration state is y = (p, p', z): p the composed DOFs q, or the Craig-Bampton
    #  coordinates with q = T p; Nr of them, n_int = 2 Nr + nz states)
    def unbalance(self, spin, dspin, theta, full=False):
        """Unbalance force contributions M^-1 F_u (..., Nr) at spin, spin rate and angle arrays
        (``full``: the forces F_u [N] on the composed DOFs, (..., N))."""
        if self.Mub is None:
            return np.zeros(np.shape(spin) + ((self.N if full else self.Nr),))
        a = np.asarray(theta)[..., None] + self.ub_phase
        s, c = np.sin(a), np.cos(a)
        w2 = np.asarray(spin)[..., None] ** 2
        dw = np.asarray(dspin)[..., None]
        fu = self.ub_me * (w2 * s - dw * c)
        fw = self.ub_me * (w2 * c + dw * s)
        f = np.stack([fu, fw], axis=-1).reshape(fu.shape[:-1] + (-1,))
        if full:
            E = np.zeros((f.shape[-1], self.N))
            for j, (d, _, _) in enumerate(self.ub):
                E[2 * j, d] += 1.0
                E[2 * j + 1, d + 1] += 1.0
            return f @ E
        return f @ self.Mub

    def rhs(self, Y, spin, dspin, forcing):
        """f for stacked states Y (s, n_int) at stage spins (s,), spin rates (s,) and M^-1 F_u (s, Nr)."""
        N = self.Nr
        if not hasattr(self, "A0T"):
            self.A0T = np.ascontiguousarray(self._constant_matrix().T)
            self.MGT, self.MKaT = self.MG.T.copy(), self.MKa.T.copy()
        out = Y @ self.A0T
        q, v = Y[:, :N], Y[:, N:2 * N]
        acc = out[:, N:2 * N]
        acc += forcing
        acc -= (spin[:, None] * v) @ self.MGT
        if np.any(dspin):
            acc -= (dspin[:, None] * q) @ self.MKaT
        if self.MHyst is not None:
            acc -= (v @ self.MHyst.T) / np.maximum(spin, OMEGA_HYSTERETIC)[:, None]
        if self.journals:
            J = len(self.journals)
            d = (q @ self.Pjr.T).reshape(-1, J, 2)
            dd = (v @ self.Pjr.T).reshape(-1, J, 2)
            if self.journal == "linear":
                Kj, Cj = self.journal_kc(spin)
                f = -np.einsum("sjab,sjb->sja", Kj, d) - np.einsum("sjab,sjb->sja", Cj, dd)
            else:
                f = self.film_force(d, dd, spin)
            acc += f.reshape(len(spin), -1) @ self.MPj.T
        return out

    def _constant_matrix(self):
        """The first-order matrix without the spin, spin-rate, hysteretic and journal terms."""
        save = self.journals, self.MHyst
        self.journals, self.MHyst = [], None
        try:
            return self.jacobian(0.0, 0.0)
        finally:
            self.journals, self.MHyst = save

    def jacobian(self, spin, dspin, y=None):
        """Linear(ised) first-order matrix (n_int, n_int) at one spin (integration state y for the nonlinear film)."""
        N, nz = self.Nr, self.nz
        J = np.zeros((self.n_int, self.n_int))
        J[:N, N:2 * N] = np.eye(N)
        MK, MC = self.blocks(spin, dspin, y)
        J[N:2 * N, :N] = -MK
        J[N:2 * N, N:2 * N] = -MC
        if nz:
            J[N:2 * N, 2 * N:] = self.MBz
            J[2 * N:, :N] = self.Pzr / self.tz[:, None]
            J[2 * N:, 2 * N:] = -np.diag(1.0 / self.tz)
        return J

    def blocks(self, spin, dspin, y=None):
        """M^-1 K_eff, M^-1 C_eff (Nr, Nr) of the linear(ised) system at one spin (sheet branches apart)."""
        N = self.Nr
        MK = self.MK0 + dspin * self.MKa
        MC = self.MC0 + spin * self.MG
        if self.MHyst is not None:
            MC = MC + self.MHyst / max(spin, OMEGA_HYSTERETIC)
        if self.journals:
            nj = len(self.journals)
            if self.journal == "linear":
                Kj, Cj = self.journal_kc(spin)
            else:
                d = (y[:N] @ self.Pjr.T).reshape(nj, 2)
                dd = (y[N:2 * N] @ self.Pjr.T).reshape(nj, 2)
                Kj, Cj = self.film_kc(d, dd, spin)
            Kb = sla.block_diag(*Kj)
            Cb = sla.block_diag(*Cj)
            MK = MK + self.MPj @ Kb @ self.Pjr
            MC = MC + self.MPj @ Cb @ self.Pjr
        return MK, MC

    def steady_state(self, spin):
        """Integration state at t0 on the steady synchronous response at constant spin (theta = 0), (n_int,)."""
        if spin == 0 or self.Mub is None:
            return np.zeros(self.n_int)
        save = self.journal
        if self.journals and self.journal == "nonlinear":       # linearised about the static position
            self.journal = "linear"
            jK, jC = (np.array(a) for a in zip(*[sp.kc(spin) for sp, _ in self.journals]))
            self.jgrid, self.jK, self.jC = None, jK, jC
        J = self.jacobian(spin, 0.0)
        self.journal = save
        b = np.zeros(self.n_int, dtype=complex)
        F = self.system.unbalance_force(np.array([spin]))[0]          # phasor on the rotor DOFs
        Fc = np.zeros(self.N, dtype=complex)
        Fc[:self.system.n] = F
        b[self.Nr:2 * self.Nr] = self.TF @ Fc
        Y = np.linalg.solve(1j * spin * np.eye(self.n_int) - J, b)
        return Y.real

    def to_full(self, Y):
        """Integration states (..., n_int) -> states (..., n_state): q = T p, q' = T p', z."""
        if self.T is None:
            return Y
        Nr = self.Nr
        return np.concatenate([Y[..., :Nr] @ self.T.T, Y[..., Nr:2 * Nr] @ self.T.T, Y[..., 2 * Nr:]], axis=-1)

    def from_full(self, y):
        """A state (n_state,) -> the integration state (n_int,) (M-orthogonal projection onto the basis)."""
        if self.T is None:
            return y
        N = self.N
        return np.concatenate([self.Tproj @ y[:N], self.Tproj @ y[N:2 * N], y[2 * N:]])

    # ------------------------------------------------------------ energy
    def energy(self, r):
        if self.journals and self.journal == "nonlinear":
            checks.error("energy() is for linear runs; journal='nonlinear' is not supported")
        N = self.N
        q, v, z = r.y[:, :N], r.y[:, N:2 * N], r.y[:, 2 * N:]
        K = self.K0.copy()
        Ks = 0.5 * (K + K.T)
        ds = q @ self.Pz.T - z if self.nz else np.zeros((len(r.t), 0))
        stored = 0.5 * (np.einsum("ti,ij,tj->t", v, self.M, v) + np.einsum("ti,ij,tj->t", q, Ks, q)
                        - np.einsum("tk,k,tk->t", q @ self.Pz.T, self.gz, q @ self.Pz.T)
                        + np.einsum("tk,k,tk->t", ds, self.gz, ds))
        # (K0 holds k0 + sum k_j on each sheet; the branch energy is 1/2 k_j (d - z_j)^2, so the
        #  1/2 k_j d^2 counted in K0 is replaced)
        spin = r.spin
        dspin = self._spin_d(r.t)
        Fu = self.unbalance(spin, dspin, r.theta, full=True)
        p_unb = np.einsum("ti,ti->t", Fu, v)
        Cs = 0.5 * (self.C0 + self.C0.T)
        p_dis = np.einsum("ti,ij,tj->t", v, Cs, v) + (np.einsum("tk,k,tk->t", ds, self.gz / self.tz, ds)
                                                      if self.nz else 0.0)
        p_drv = -dspin * np.einsum("ti,ij,tj->t", v, self.Ka, q)
        if self.Hyst is not None:
            p_dis = p_dis + np.einsum("ti,ij,tj->t", v, self.Hyst, v) / np.maximum(spin, OMEGA_HYSTERETIC)
        if self.journals:
            nj = len(self.journals)
            Kj, Cj = self.journal_kc(spin)
            d = (q @ self.Pj.T).reshape(-1, nj, 2)
            dd = (v @ self.Pj.T).reshape(-1, nj, 2)
            Ksym = 0.5 * (Kj + np.swapaxes(Kj, -1, -2))
            Kskew = Kj - Ksym
            Csym = 0.5 * (Cj + np.swapaxes(Cj, -1, -2))
            p_drv = p_drv - np.einsum("tja,tjab,tjb->t", dd, Kskew, d)
            p_dis = p_dis + np.einsum("tja,tjab,tjb->t", dd, Csym, dd)
            # the film's symmetric stiffness changes with speed: its stored energy 1/2 d K_sym d is
            # counted, and d/dt of it is not all power of the displacement when K depends on time
            stored = stored + 0.5 * np.einsum("tja,tjab,tjb->t", d, Ksym, d)
            dK = np.gradient(Ksym, r.t, axis=0)
            p_drv = p_drv + 0.5 * np.einsum("tja,tjab,tjb->t", d, dK, d)

        def cum(p):
            return np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(r.t))])

        return dict(stored=stored - stored[0], unbalance=cum(p_unb), drive=cum(p_drv), dissipated=cum(p_dis))


# ---------------------------------------------------------------- spin schedules
def _spin_schedule(t, spin):
    """(Omega(t) interpolant) from an array at t or a callable; checks the values."""
    if callable(spin):
        n = max(len(t), 2000)
        ts = np.linspace(t[0], t[-1], n) if len(t) < n else t
        try:
            vals = np.asarray(spin(ts), dtype=float)
        except (TypeError, ValueError):      # a scalar-only callable
            vals = None
        if vals is None or vals.shape != ts.shape:
            vals = np.array([float(spin(float(x))) for x in ts])
    else:
        ts = t
        vals = checks.finite("spin", spin, "rad/s")
        if vals.ndim == 0:
            vals = np.full(len(t), float(vals))
        if vals.shape != t.shape:
            checks.error(f"spin [rad/s] must be a callable Omega(t), a single speed or an array of t's length "
                         f"{len(t)}; got shape {vals.shape}")
    if not np.all(np.isfinite(vals)):
        checks.error("spin [rad/s] must be finite at every time; got NaN or inf")
    if np.any(vals < 0) or np.any(vals > checks.MAX_SPEED):
        checks.error(f"spin [rad/s] must be in [0, {checks.MAX_SPEED:g}] rad/s at every time; got values in "
                     f"[{float(np.min(vals))!r}, {float(np.max(vals))!r}]")
    if np.all(vals == vals[0]):
        c = float(vals[0])
        return (lambda x: np.full(np.shape(x), c), lambda x: np.zeros(np.shape(x)),
                lambda x: c * (np.asarray(x) - t[0]), (c, c))
    p = PchipInterpolator(ts, vals)
    dp = p.derivative()
    ip = p.antiderivative()
    i0 = float(ip(t[0]))
    return p, dp, (lambda x: ip(x) - i0), (float(np.min(vals)), float(np.max(vals)))


def _check_times(t):
    t = checks.finite("t", t, "s")
    if t.ndim != 1 or len(t) < 2:
        checks.error(f"t [s] must be a 1-D array of at least 2 output times; got shape {t.shape}")
    if not np.all(np.diff(t) > 0):
        i = int(np.flatnonzero(np.diff(t) <= 0)[0])
        checks.error(f"t [s] must be strictly increasing; got t[{i}] = {float(t[i])!r} >= t[{i + 1}] = {float(t[i + 1])!r}")
    return t


# ---------------------------------------------------------------- public API
@single_threaded
def time_response(system: RotorSystem, t, spin, probe: float, *, q0="steady", journal: str = "linear",
                  rtol: float = 1e-6, f_max_hz: float | None = None, band_hz=DEFAULT_BAND_HZ,
                  n_modes: int | None = None) -> "TimeResponse":
    """Integrate a RotorSystem in time: run-up, run-down or constant speed, with unbalance.

    Parameters
    ----------
    system : RotorSystem
        Any rotor on any supports (linear, loss-factor, fractional sheets, journal bearings).
    t : array_like (nt,)
        Output times [s], strictly increasing, at least 2.
    spin : array_like (nt,), float or callable
        Spin Omega [rad/s] >= 0 at t (interpolated monotonically, PCHIP), a constant, or Omega(t).
    probe : float
        Output position [m] on the shaft (a node; give it in the system's ``probes=``).
    q0 : {'steady', 'rest'} or array_like
        'steady' (default): the exact steady synchronous state of the (realised) system at spin[0],
        internal variables included; 'rest': zero; an array of the composed DOFs (N,) (velocities
        zero, sheet branches relaxed) or of the whole state (n_state,).
    journal : {'linear', 'nonlinear'}
        Journal bearings by their coefficients at the instantaneous spin, or by the nonlinear Ocvirk
        film force about the static journal position at the first spin.
    rtol : float
        Amplitude-and-phase error per period at ``f_max_hz`` [-], in [1e-12, 1e-2] (sets the step).
    f_max_hz : float, optional
        Highest frequency to resolve [Hz]. Default, in each output interval: max(1.25 x the highest
        spin reached so far in Hz, 100 Hz) -- a run-up takes longer steps while it is slow; a
        run-down keeps the step of its top speed.
    band_hz : (float, float)
        Band of the sheets' rational realisation [Hz] (default 0.5 Hz - 5 kHz).
    n_modes : int, optional
        Integrate in a Craig-Bampton basis (:func:`rotorlib.reduction.craig_bampton`): the shaft
        translations at the supports and at the unbalances, and the support masses, kept physical,
        plus the shaft's lowest ``n_modes`` fixed-interface modes [-] (0 .. the shaft's interior DOFs).
        Default None: every composed DOF. The outputs are mapped back to the composed DOFs; an
        initial state given as an array is projected on the basis. The error is the truncated
        modes' (tests/test_time_response.py measures it on the paper's rotors).

    Raises
    ------
    ValueError
        t not increasing, spin negative or NaN, a probe off the shaft or without a node, q0 of the
        wrong shape, a run needing more than ``MAX_STEPS`` steps, a journal touching its bearing.

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib import rotor_example, response_direct
    >>> s = rotor_example()
    >>> t = np.linspace(0.0, 0.05, 51)
    >>> r = time_response(s, t, 300.0, 0.6)                        # 300 rad/s, from the steady state
    >>> ss = response_direct(s, [300.0], probe=0.6).q[0]            # phasor (u, w), m
    >>> bool(np.allclose(r.q[:, 1], (ss[1] * np.exp(1j * r.theta)).real, rtol=0, atol=1e-4 * abs(ss[1])))
    True

    The same run in the Craig-Bampton basis: 16 shaft modes, the support and unbalance nodes kept
    physical -- 22 integrated DOFs instead of 100, the same answer to ~1e-6:

    >>> rr = time_response(s, t, 300.0, 0.6, n_modes=16)
    >>> rr.model.Nr, s.n_composed
    (22, 100)
    >>> bool(np.abs(rr.q - r.q).max() < 1e-5 * np.abs(r.q).max())
    True

    Notebooks: 15_run_up.ipynb, 16_oil_whip.ipynb
    """
    checks.instance("system", system, RotorSystem)
    t = _check_times(t)
    if journal not in ("linear", "nonlinear"):
        checks.error(f"journal must be 'linear' or 'nonlinear'; got {journal!r}")
    pdofs = system.probe_dofs(checks.real_scalar("probe", probe, "m"))
    sp, dsp, th, rng = _spin_schedule(t, spin)
    if n_modes is not None:
        n_modes = checks.integer("n_modes", n_modes, 0, system.n)
    model = _Model(system, journal, band_hz, rng, n_modes=n_modes)
    model._spin_d = dsp
    e_ref = sum(u.magnitude for u in system.unbalances) / max(system.rotor.mass, 1e-9)   # m
    model.q_floor = max(e_ref, 1e-9)
    model.v_floor = model.q_floor * max(rng[1], 1.0)
    if f_max_hz is None:
        # the highest spin so far, per output interval (sampled at 8 points of each; PCHIP does not overshoot)
        sub = t[:-1, None] + np.diff(t)[:, None] * np.linspace(0.0, 1.0, 9)
        top = np.maximum.accumulate(np.max(np.asarray(sp(sub), dtype=float), axis=1))
        f_ref = np.maximum(1.25 * top / (2 * np.pi), 100.0)
    else:
        f_ref = np.full(len(t) - 1, checks.positive_scalar("f_max_hz", f_max_hz, "Hz"))
    hmax = step_for_accuracy(rtol, 1.0) / f_ref                      # the step scales as 1 / frequency
    nsub = np.ceil(np.diff(t) / hmax * (1 - 1e-12)).astype(np.int64)
    if nsub.sum() > MAX_STEPS:
        checks.error(f"time_response: the run needs {int(nsub.sum())} steps of <= {float(hmax.min()):.3g} s (rtol "
                     f"{rtol:g} at up to {float(f_ref.max()):.4g} Hz); at most MAX_STEPS = {MAX_STEPS} steps are "
                     "allowed: shorten t, raise rtol or lower f_max_hz")
    n_state = model.n_state
    y = None
    if isinstance(q0, str):
        if q0 == "steady":
            y = model.steady_state(float(sp(t[0])))             # in the integration coordinates
            yf = model.to_full(y)
        elif q0 == "rest":
            yf = np.zeros(n_state)
        else:
            checks.error(f"q0 must be 'steady', 'rest' or an array; got {q0!r}")
    else:
        a = checks.finite("q0", q0, "m")
        if a.shape == (n_state,):
            yf = a.astype(float).copy()
        elif a.shape == (model.N,):
            yf = np.zeros(n_state)
            yf[:model.N] = a
            if model.nz:
                yf[2 * model.N:] = model.Pz @ a
        else:
            checks.error(f"q0 [m] must be 'steady', 'rest', the composed displacements (shape ({model.N},)) or "
                         f"the whole state (shape ({n_state},)); got shape {a.shape}")
    if y is None:
        y = model.from_full(yf)
    model.q_floor = max(model.q_floor, float(np.max(np.abs(yf[:model.N]))))
    model.v_floor = max(model.v_floor, model.q_floor * max(rng[1], 1.0))
    Y, nfac = _integrate(model, t, nsub, y, sp, dsp, th)
    Y = model.to_full(Y)
    spin_t = np.asarray(sp(t), dtype=float)
    return TimeResponse(t=t, spin=spin_t, theta=np.asarray(th(t), dtype=float), q=Y[:, pdofs],
                        probe=float(probe), y=Y, n_steps=int(nsub.sum()), step=float(np.max(np.diff(t) / nsub)),
                        n_factor=nfac, model=model)


def _sheet_terms(model, h, mu):
    """The sheet branches' parts of :class:`_Iteration`'s matrices, which depend on the step h only (not on
    the spin or the state): d1 (2, nz), M^-1 B diag(d2) P (2, Nr, Nr), P^T diag(d2) (M^-1 B)^T (2, Nr, Nr) and
    d1 (M^-1 B)^T (2, nz, Nr), computed once per step size of a run (a run-up refactorises at every
    few steps, always with the same h) and kept on the model: the last _SHEET_TERMS_KEPT step sizes (a run-up's
    step shrinks interval by interval, so older ones do not come back)."""
    kept = model.__dict__.setdefault("_sheet_terms", {})
    if h not in kept:
        d1 = 1.0 / (mu[:, None] + 1.0 / model.tz)                         # (2, nz)
        d2 = d1 / (mu[:, None] * model.tz)
        MBzT = model.MBz.T
        while len(kept) >= _SHEET_TERMS_KEPT:
            kept.pop(next(iter(kept)))
        kept[h] = (d1, (model.MBz[None, :, :] * d2[:, None, :]) @ model.Pzr,
                   model.Pzr.T[None, :, :] @ (d2[:, :, None] * MBzT), d1[:, :, None] * MBzT)
    return kept[h]


_SHEET_TERMS_KEPT = 4


class _Iteration:
    """The simplified-Newton matrices of one step size and one linearisation, condensed.

    For each eigenvalue lambda of A^-1 (one real, one of a complex pair), mu = lambda / h, the
    transformed stage system (mu I - J) (dq, dv, dz) = (r1, r2, r3) is solved by eliminating
    dq = (r1 + dv) / mu and dz = (r3 + P dq / tau) / (mu + 1 / tau) (the sheet branches are diagonal):
    [mu I + M^-1 C + M^-1 K / mu - M^-1 B diag(1 / (mu tau (mu + 1 / tau))) P] dv = rhs, an Nr x Nr
    system (Nr integration DOFs) whatever the number of sheet branches. The right-hand side is
    linear in (r1, r2, r3), so dv = (r1, r2, r3) G_k with one (n_int, Nr) matrix G_k per eigenvalue,
    precomputed: a solve is one stacked product and the back-substitution of dq and dz.
    """

    def __init__(self, model, h, MK, MC):
        self.model, self.h = model, h
        N = model.Nr
        mu = np.array([RADAU_LAM[0].real, RADAU_LAM[1]], dtype=complex) / h
        S = mu[:, None, None] * np.eye(N) + MC + MK / mu[:, None, None]
        R = np.zeros((2, model.n_int, N), dtype=complex)
        R[:, :N] = -MK.T[None, :, :] / mu[:, None, None]
        R[:, N:2 * N] = np.eye(N)
        if model.nz:
            d1, SB, RB, RZ = _sheet_terms(model, h, mu)
            S = S - SB
            R[:, :N] += RB
            R[:, 2 * N:] = RZ
            self.d1 = d1
            self.d1t = d1 / model.tz
        Sinv = np.linalg.inv(S)
        self.G = R @ np.swapaxes(Sinv, 1, 2)                                # (2, n_int, Nr)
        self.mu = mu[:, None]

    def solve(self, W):
        """(dq, dv, dz) (2, n_int) of the two transformed stage systems with right-hand sides W (2, n_int)."""
        m = self.model
        N = m.Nr
        dv = np.matmul(W[:, None, :], self.G)[:, 0]
        dq = (W[:, :N] + dv) / self.mu
        if m.nz:
            return np.concatenate([dq, dv, self.d1 * W[:, 2 * N:] + self.d1t * (dq @ m.PzrTc)], axis=1)
        return np.concatenate([dq, dv], axis=1)


def _stage_matrices(model, om, dom):
    """The acceleration rows of the linear part at stage spins om, spin rates dom (...,):
    (..., 2 Nr, Nr) matrices B with p'' = (p, p') B + z M^-1 B_z^T + M^-1 F_u (+ the nonlinear film)."""
    N = model.Nr
    B = np.broadcast_to(model.B0, om.shape + model.B0.shape).copy()
    B[..., N:2 * N, :] -= om[..., None, None] * model.MGT
    if np.any(dom):
        B[..., :N, :] -= dom[..., None, None] * model.MKaT
    if model.MHyst is not None:
        B[..., N:2 * N, :] -= model.MHyst.T / np.maximum(om, OMEGA_HYSTERETIC)[..., None, None]
    if model.journals and model.journal == "linear":
        nj = len(model.journals)
        Kj, Cj = model.journal_kc(om)                                    # (..., J, 2, 2)
        Pj = model.Pjr.reshape(nj, 2, N)
        MPjT = model.MPj.T                                                 # (2J, Nr)
        # (P_j^T K_j^T M^-1 P_j^T summed over the journals, as two stacked products: (K_j P_j)^T, then M^-1 P^T)
        B[..., :N, :] -= np.swapaxes((Kj @ Pj).reshape(om.shape + (2 * nj, N)), -1, -2) @ MPjT
        B[..., N:2 * N, :] -= np.swapaxes((Cj @ Pj).reshape(om.shape + (2 * nj, N)), -1, -2) @ MPjT
    return B


def _integrate(model, t, nsub, y, sp, dsp, th):
    """Fixed-step Radau IIA over every output interval; returns (integration states at t (nt, n_int), factorisations).

    Per Newton iteration: the stage states, one stacked product for the three stages' accelerations
    (the spin-dependent matrices of each stage built once a step), the sheet branches, the film
    force if nonlinear, and the two condensed solves (:class:`_Iteration`).
    """
    n = model.n_int
    Nr = model.Nr
    nz = model.nz
    out = np.empty((len(t), n))
    out[0] = y
    it_m = None
    slow = False
    nfac = 0
    F = np.zeros((3, n))
    Z = np.zeros((3, n))
    tol = NEWTON_TOL
    spin_top = max(float(np.max(sp(t))), 1.0)
    model.PzrT = np.ascontiguousarray(model.Pzr.T)
    model.PzrTc = model.PzrT.astype(complex)
    model.MBzT = np.ascontiguousarray(model.MBz.T)
    model.MGT, model.MKaT = model.MG.T.copy(), model.MKa.T.copy()
    B0 = np.zeros((2 * Nr, Nr))
    B0[:Nr] = -model.MK0.T
    B0[Nr:2 * Nr] = -model.MC0.T
    model.B0 = B0
    itz = 1.0 / model.tz if nz else None
    film = bool(model.journals) and model.journal == "nonlinear"
    if film:
        nj = len(model.journals)
        PjT = np.ascontiguousarray(model.Pjr.T)
        MPjT = np.ascontiguousarray(model.MPj.T)
    TI2 = RADAU_TI[:2]
    TC = np.concatenate([RADAU_T0, 2.0 * RADAU_T[:, 1:2]], axis=1)           # (3, 2): D (2, n) -> dZ (3, n)
    k_prev_ok, h_pred, Z_last = False, None, None
    wts = np.empty(n)
    h_prev = None
    starts = np.concatenate([[0], np.cumsum(nsub)])
    per_stage = model.MHyst is not None or (bool(model.journals) and model.journal == "linear")
    B_const = {}                 # (spin, spin rate) -> stage matrices (3, 2 Nr, Nr) of a constant-spin interval
    block_end = 0
    for i in range(len(t) - 1):
        if i >= block_end:
            # spins, spin rates and unbalance forces at every stage of the next intervals (<= BLOCK_STEPS steps)
            block_end = max(i + 1, int(np.searchsorted(starts, starts[i] + BLOCK_STEPS, side="right")) - 1)
            block_end = min(block_end, len(t) - 1)
            ns = nsub[i:block_end]
            first = np.repeat(starts[i:block_end], ns)
            hs = np.repeat(np.diff(t[i:block_end + 1]) / ns, ns)
            t0s = np.repeat(t[i:block_end], ns) + (np.arange(starts[i], starts[block_end]) - first) * hs
            TS = t0s[:, None] + RADAU_C * hs[:, None]                         # (steps, 3)
            OM, DOM = np.asarray(sp(TS), float), np.asarray(dsp(TS), float)
            FU = model.unbalance(OM, DOM, np.asarray(th(TS), float))
            base = starts[i]
        h = (t[i + 1] - t[i]) / nsub[i]
        m = int(nsub[i])
        if h_prev is None or abs(h - h_prev) > 1e-12 * h:
            TIA = TI2 @ _AINV / h
            h_prev = h
        j0 = starts[i] - base
        om_all, dom_all, f_all = OM[j0:j0 + m], DOM[j0:j0 + m], FU[j0:j0 + m]
        B_all = B_one = None
        if per_stage:
            if np.all(om_all == om_all[0, 0]) and np.all(dom_all == dom_all[0, 0]):
                # one spin and spin rate at every stage of the interval (a constant-speed run): the stage
                # matrices of that spin, built once per distinct spin of the run and shared by its steps
                key = (float(om_all[0, 0]), float(dom_all[0, 0]))
                B_one = B_const.get(key)
                if B_one is None:
                    B_one = B_const[key] = _stage_matrices(model, om_all[:1], dom_all[:1])[0]   # (3, 2 Nr, Nr)
            else:
                B_all = _stage_matrices(model, om_all, dom_all)                  # (m, 3, 2 Nr, Nr)
        # Newton-test weights for the interval: q and z by a displacement scale, q' by a velocity scale
        ay = np.abs(y)
        sq = max(float(ay[:Nr].max()), model.q_floor)
        sv = max(float(ay[Nr:2 * Nr].max()), model.v_floor)
        wts[:Nr] = 1.0 / sq
        wts[Nr:2 * Nr] = 1.0 / sv
        wts[2 * Nr:] = 1.0 / sq
        for k in range(m):
            om, dom, forcing = om_all[k], dom_all[k], f_all[k]
            if per_stage:
                Bst = B_one if B_all is None else B_all[k]
            else:
                om_c, dom_c = om[:, None], dom[:, None]
                ramp = bool(dom.any())
            for attempt in range(3):
                if (it_m is None or abs(h - it_m.h) > 1e-9 * h or attempt > 0 or slow
                        or abs(float(om[1]) - it_m.spin) > REFRESH_SPIN * spin_top):
                    it_m = _Iteration(model, h, *model.blocks(float(om[1]), float(dom[1]), y + Z[1]))
                    it_m.spin = float(om[1])
                    nfac += 1
                    slow = False
                if attempt == 0 and k_prev_ok and abs(h - h_pred) <= 1e-12 * h:
                    Z = _PREDICT @ Z_last                     # the last step's collocation polynomial, extrapolated
                else:
                    Z = np.zeros((3, n))
                ok = False
                prev = None
                for it in range(NEWTON_MAX):
                    Y = y + Z
                    F[:, :Nr] = Y[:, Nr:2 * Nr]
                    if per_stage:
                        acc = np.matmul(Y[:, None, :2 * Nr], Bst)[:, 0]
                    else:                          # only the gyroscopic and angular-acceleration terms vary
                        acc = Y[:, :2 * Nr] @ B0
                        acc -= om_c * (Y[:, Nr:2 * Nr] @ model.MGT)
                        if ramp:
                            acc -= dom_c * (Y[:, :Nr] @ model.MKaT)
                    acc += forcing
                    if nz:
                        acc += Y[:, 2 * Nr:] @ model.MBzT
                    if film:
                        d = (Y[:, :Nr] @ PjT).reshape(3, nj, 2)
                        dd = (Y[:, Nr:2 * Nr] @ PjT).reshape(3, nj, 2)
                        acc += model.film_force(d, dd, om).reshape(3, -1) @ MPjT
                    F[:, Nr:2 * Nr] = acc
                    if nz:
                        F[:, 2 * Nr:] = (Y[:, :Nr] @ model.PzrT - Y[:, 2 * Nr:]) * itz
                    D = it_m.solve(TI2 @ F - TIA @ Z)
                    dZ = (TC @ D).real
                    Z += dZ
                    nrm = float(np.abs(dZ * wts).max())
                    if DEBUG:
                        print(it, nrm)
                    rho = nrm / prev if prev else 1.0
                    if nrm < tol or (rho < 0.5 and rho / (1 - rho) * nrm < tol):   # Hairer's estimate
                        ok = True
                        break
                    if prev is not None and nrm > 0.5 * prev and it > 1:
                        ok = nrm < STALL_TOL            # stalled at the rounding level: converged
                        break
                    prev = nrm
                slow = it >= SLOW_ITERATIONS    # the frozen matrix lags: refresh it at the next step
                if ok:
                    break
            else:
                checks.error(f"time_response: the implicit step did not converge at t = {float(t[i] + k * h)!r} s "
                             "(the journal film may be near contact); lower rtol or check the system")
            y = y + Z[2]
            Z_last, h_pred, k_prev_ok = Z, h, True
        out[i + 1] = y
    return out, nfac
