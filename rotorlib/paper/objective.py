"""The optimisation objective of Eq. (39) on the exact low-rank GEP solver.

Notebooks: 07_gep_response.ipynb, 08_optimization.ipynb
"""
import numpy as np

from .. import checks
from ..viscoelastic import FractionalMaterial
from ..response import LowRankGEP, transmissibility
from ..supports import gep_stiffness
from ..system import RotorSystem
from ..units import GRAVITY
from . import cases

BATCH_CHUNK = 256  #: designs per block in SupportObjective.batch (memory ~ BATCH_CHUNK x grid x 64 B)
SCREEN_STRIDE = 8  #: every SCREEN_STRIDE-th grid speed: the lower bound of :meth:`SupportObjective.screen`
_DESIGN_LOW = np.array([checks.LIMITS["m"][0], checks.LIMITS["m"][0], checks.LIMITS["kg"][0]])   #: h1, h2, m
_DESIGN_HIGH = np.array([checks.LIMITS["m"][1], checks.LIMITS["m"][1], checks.LIMITS["kg"][1]])
_AREA_DESIGN_LOW = np.array([*_DESIGN_LOW, checks.LIMITS["m^2"][0]], dtype=float)     #: h1, h2, m, A
_AREA_DESIGN_HIGH = np.array([*_DESIGN_HIGH, checks.LIMITS["m^2"][1]], dtype=float)


def _in_box(x, low, high):
    """x as a float array if it is a finite real (n,) or (n, P) array with low <= x <= high row by row
    (n = len(low)), else None: the fast path of the objectives' design checks (their full check, with its
    message, runs only when this returns None)."""
    a = np.asarray(x)
    if a.dtype.kind in "iuf" and a.ndim in (1, 2) and a.shape[0] == len(low) and a.size:
        a = a.astype(float, copy=False)
        lo, hi = (low, high) if a.ndim == 1 else (low[:, None], high[:, None])
        if np.isfinite(a).all() and (a >= lo).all() and (a <= hi).all():
            return a
    return None


REFERENCE_STIFFNESS = {"didactic": 1e7 * (1 + 0.2j), "commercial": 5e7 * (1 + 0.2j)}  #: N/m


class SupportObjective:
    """f(x): peak probe displacement amplitude [m] over the speed grid for x = (h1, h2, m).

    Everything that does not depend on the design -- the primary system's receptances on
    the grid (:class:`rotorlib.response.LowRankGEP`), the sheet modulus G(Omega, T) A and the
    bearing's k_b + i Omega c_b -- is computed once here. A call evaluates Eq. (10) on the
    grid and one closed-form forward-whirl solve: O(grid) array operations.

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    temperature_K : float, optional
        Sheet temperature [K] (default 298.15 K).
    material : FractionalMaterial, optional
        Sheet material (default Butylic).
    omega : array_like, optional
        Speed grid [rad/s] (default the case's 1000-speed grid).

    Notebook: 08_optimization.ipynb
    """

    def __init__(self, case, temperature_K=None, material=None, omega=None):
        if case not in cases.CASES:
            checks.error(f"case must be one of {cases.CASES}; got {case!r}")
        self.case = case
        self.omega = cases.speed_grid(case) if omega is None else checks.speeds("omega", omega, allow_zero=False)
        self.temperature = cases.temperature() if temperature_K is None else _temperature(temperature_K)
        self.material = cases.sheet_material(case) if material is None else _material(material)
        self.material.check_temperature(self.temperature)
        self.area = cases.assumption(case, "sheet_area")
        self.shell_mass = cases.assumption(case, "shell_mass")
        self.bounds = np.array(cases.design_bounds(case))
        # any VE design fixes the support nodes; the values are not used by the solver
        template = cases.system(case, "ve", design=self.bounds.mean(axis=1))
        self.system = template
        self.solver = LowRankGEP(template, self.omega, probe=cases.probe(case),
                                 reference_stiffness=REFERENCE_STIFFNESS[case])
        self.GA = self.material.shear_modulus(self.omega, self.temperature) * self.area    # (nf,) N
        kb = cases.bearing_spring(case)
        self.kb = kb.scalar(self.omega)                                                   # (nf,)
        self.w2 = self.omega ** 2
        self.n_supports = len(template.supports)
        self.ncalls = 0
        self._setup_fast()

    def _setup_fast(self):
        """Design-independent coefficients of the exact closed form used by __call__ and batch.

        Both supports carry the same k_eq, so with s = k_eq - k_ref the forward-whirl 2x2
        solve of :meth:`LowRankGEP.forward_two_supports` (s0 = s1 = s) collapses to
            q = h0 - s (A + s B) / (1 + s (t + s d)),
        t = h00 + h11, d = h00 h11 - h01 h10, A = o0 g0 + o1 g1,
        B = o0 (h11 g0 - h01 g1) + o1 (h00 g1 - h10 g0)  (same algebra, no truncation).
        Eq. (10) is pre-split as k_eq = kb - kb^2 / (a0 + k1 - k1^2 / (k1 + k2 - Omega^2 m)),
        a0 = kb - Omega^2 m_bs.
        """
        s = self.solver
        self._fast = None
        fc = s.forward_coefficients
        if fc is not None:
            h00, h01, h10, h11, g0, g1, o0, o1 = fc
            c0, c1 = h11 * g0 - h01 * g1, h00 * g1 - h10 * g0
            self._fast = dict(t=h00 + h11, d=h00 * h11 - h01 * h10, A=o0 * g0 + o1 * g1, B=o0 * c0 + o1 * c1,
                              h0=np.ascontiguousarray(s.h0.T))
        self._kb2 = self.kb ** 2
        self._a0 = self.kb - self.w2 * self.shell_mass

    def _design(self, x, population=None):
        """Cheap check of a design; the full :meth:`check_design` (and its message) only on failure."""
        a = _in_box(x, _DESIGN_LOW, _DESIGN_HIGH)
        if a is not None and (population is None or a.ndim == (2 if population else 1)):
            return a
        return self.check_design(x, population)

    def _grid_arrays(self, stride=None, skip=False):
        """The design-independent arrays of :meth:`_peak_fast` on the grid, or on every ``stride``-th
        speed, or (``skip``) on every speed but those (cached; shared with the objectives of :meth:`at`,
        which differ only in G A). The last entry: the grid indices (a slice for the whole grid)."""
        F = self._fast
        if stride is None:
            return (self.w2, self._a0, self._kb2, self.kb - self.solver.k_ref, F["d"], F["t"], F["B"], F["A"],
                    F["h0"], slice(None))
        cache = self.__dict__.setdefault("_sub_grids", {})
        key = (int(stride), bool(skip))
        if key not in cache:
            i = np.arange(0, len(self.omega), int(stride))
            if skip:
                i = np.setdiff1d(np.arange(len(self.omega)), i)
            full = self._grid_arrays()[:-1]
            cache[key] = tuple(np.ascontiguousarray(a[..., i]) for a in full) + (i,)
        return cache[key]

    def _peak_fast(self, h1, h2, m, GA=None, stride=None, arg=False, skip=False):
        """Peak |q| [m] over grid and outputs; h1, h2, m floats or (P, 1) arrays -> float or (P,).

        ``GA`` (default this objective's G(Omega, T) A on the grid, (nf,)) may be any array
        (..., nf) of sheet moduli times area [N] broadcasting against h1, h2, m: e.g. (nT, nf)
        for several temperatures at once (:class:`rotorlib.paper.design.BandObjective`).
        ``stride``: only every ``stride``-th grid speed (a lower bound of the peak, :meth:`screen`);
        with ``skip``, every speed but those (the max of both peaks is the peak, bit for bit). GA may
        then be given on those speeds already.
        ``arg``: also return the index of the peak's speed on the (strided) grid.
        """
        arrays = self._grid_arrays(stride, skip)
        GA = self.GA if GA is None else GA
        if stride is not None and GA.shape[-1] == len(self.omega):
            GA = np.ascontiguousarray(GA[..., arrays[-1]])      # (fancy indexing may return another memory order)
        return self._kernel(arrays[:-1], h1, h2, m, GA, arg)

    def _window_arrays(self, centre, half):
        """The grid arrays of :meth:`_kernel` at the speeds ``centre - half .. centre + half`` of each
        design (clipped to the grid): (P, w) and (P, o, w) arrays, and the indices (P, w)."""
        idx = np.clip(np.asarray(centre)[:, None] + np.arange(-half, half + 1)[None, :], 0, len(self.omega) - 1)
        full = self._grid_arrays()[:-1]
        per = tuple(a[idx] for a in full[:6])
        out = tuple(np.ascontiguousarray(np.moveaxis(a[:, idx], 0, 1)) for a in full[6:])
        return per + out, idx

    def _window_peak(self, X, centre, half, GA=None):
        """Peak |q| [m] of designs X (3, P) over the grid speeds within ``half`` steps of the grid
        index ``centre`` (P,) of each: a lower bound of the peak over the whole grid, (P,).
        ``GA``: (nf,) or (P, nf) sheet moduli times area [N] (default this objective's)."""
        arrays, idx = self._window_arrays(centre, half)
        GA = self.GA if GA is None else GA
        GA = GA[idx] if GA.ndim == 1 else np.take_along_axis(GA, idx, axis=1)
        return self._kernel(arrays, X[0][:, None], X[1][:, None], X[2][:, None], GA)

    @staticmethod
    def _kernel(arrays, h1, h2, m, GA, arg=False):
        """The closed form of :meth:`_setup_fast` on given grid arrays (see :meth:`_grid_arrays`)."""
        # the formulas of _setup_fast, written in place (fewer temporaries: ~1.4x faster than the
        # plain expression, which the tests keep as the reference) and with one shared division
        w2, a0, kb2, kbr, Fd, Ft, FB, FA, h0 = arrays
        inv1, inv2 = 1.0 / h1, 1.0 / h2
        k1 = GA * inv1
        den = GA * (inv1 + inv2)
        den -= w2 * m                                                    # k1 + k2 - Omega^2 m
        t = k1 * k1
        t /= den
        np.subtract(k1, t, out=t)
        t += a0                                                          # a0 + k1 - k1^2 / (k1 + k2 - Omega^2 m)
        sp = kb2 / t
        np.subtract(kbr, sp, out=sp)                                     # s = k_eq - k_ref
        D = Fd * sp
        D += Ft
        D *= sp
        D += 1.0                                                         # 1 + s (t + s d)
        np.divide(sp, D, out=D)                                          # r = s / (1 + s (t + s d))
        if FB.ndim == 2:
            # grid arrays (o, nf): one output at a time on (..., nf) arrays (the same operations on the
            # same numbers as on (..., o, nf) arrays, without the broadcast over o: ~5-10 % faster)
            a = q = None
            for o in range(FB.shape[0]):
                q = np.multiply(FB[o], sp, out=q)
                q += FA[o]
                q *= D
                np.subtract(h0[o], q, out=q)                             # q = h0 - s (A + s B) / (1 + s (t + s d))
                q2 = q.view(float)
                q2 *= q2
                a2 = q2[..., 0::2] + q2[..., 1::2]
                a = a2 if a is None else np.maximum(a, a2, out=a)        # (..., nf): the larger output
        else:                                                            # windows (P, o, w): short rows
            q = FB * sp[..., None, :]
            q += FA
            q *= D[..., None, :]
            np.subtract(h0, q, out=q)
            q2 = q.view(float)
            q2 *= q2
            a2 = q2[..., 0::2] + q2[..., 1::2]
            if not arg:
                return np.sqrt(np.max(a2, axis=(-2, -1)))
            a = a2.max(axis=-2)
        if not arg:
            return np.sqrt(np.max(a, axis=-1))
        j = np.argmax(a, axis=-1)
        return np.sqrt(np.take_along_axis(a, j[..., None], axis=-1)[..., 0]), j

    def at(self, temperature_K=None, material=None):
        """The same objective at another sheet temperature [K] and/or material, sharing the
        primary-system solver (only G(Omega, T) on the grid is recomputed: ~0.1 ms).

        Notebook: 10_explorer.ipynb
        """
        new = object.__new__(SupportObjective)
        new.__dict__.update(self.__dict__)
        new.temperature = self.temperature if temperature_K is None else _temperature(temperature_K)
        new.material = self.material if material is None else _material(material)
        new.material.check_temperature(new.temperature)
        new.GA = new.material.shear_modulus(self.omega, new.temperature) * self.area
        new.ncalls = 0
        return new

    def support(self, x):
        """The :class:`rotorlib.supports.VESupport` of design x at this objective's temperature and material."""
        h1, h2, m = self.check_design(x, population=False)
        return cases.ve_support(self.case, float(h1), float(h2), float(m), self.temperature, self.material)

    def transmissibility(self, x, direction="z"):
        """Transmissibility (nf, n_supports) of design x (:func:`rotorlib.response.transmissibility`
        on the support-node motion of the exact low-rank solve).

        Notebook: 10_explorer.ipynb
        """
        _, xU = self.response(x)
        sup = self.support(x)
        design_system = RotorSystem(self.system.rotor, [(p, sup) for p in cases.support_positions(self.case)],
                                    self.system.unbalances)
        return transmissibility(design_system, self.omega, xU, direction)

    def check_design(self, x, population=None):
        """x as (h1 [m], h2 [m], m [kg]); ValueError for a wrong shape, NaN/inf, non-positive entries or
        entries outside the physical range of their unit (:data:`rotorlib.checks.LIMITS`).

        ``population`` True: x must be (3, P) (a population, :meth:`batch`); False: (3,) (one design);
        None: either."""
        try:
            arr = np.asarray(x)
            numeric = arr.dtype.kind in "iuf"
        except (TypeError, ValueError):
            numeric = False
        if not numeric:
            checks.error(f"x must be real numbers (h1 [m], h2 [m], m [kg]); got {x!r}")
        x = arr.astype(float)
        if x.ndim not in (1, 2) or x.shape[0] != 3:
            checks.error(f"x must be (h1 [m], h2 [m], m [kg]), shape (3,) or (3, P); got shape {x.shape}")
        if population is not None and x.ndim != (2 if population else 1):
            want = "a population (h1 [m], h2 [m], m [kg]) of shape (3, P)" if population else \
                "one design (h1 [m], h2 [m], m [kg]) of shape (3,)"
            checks.fail("x", None, f"be {want}", f"shape {x.shape}")
        if x.ndim == 2 and x.shape[1] == 0:
            checks.fail("x", None, "hold at least one design, shape (3, P) with P >= 1", f"shape {x.shape}")
        for name, v, unit in (("h1", x[0], "m"), ("h2", x[1], "m"), ("m", x[2], "kg")):
            if not np.all(np.isfinite(v)):
                bad = v if v.ndim == 0 else v[~np.isfinite(v)][0]
                checks.error(f"x: {name} [{unit}] must be finite (no NaN or inf); got {float(bad)!r}")
            if np.any(v <= 0):
                bad = v if v.ndim == 0 else v[v <= 0][0]
                checks.error(f"x: {name} [{unit}] must be > 0; got {float(bad)!r}")
            checks.positive(f"x: {name}", v, unit)       # the unit's physical range (no overflow of G A / h)
        return x

    def k_eq(self, x):
        """Eq. (10) on the grid for design(s) x: (nf,) or (P, nf) complex [N/m]."""
        h1, h2, m = self.check_design(x)
        h1, h2, m = (np.asarray(v)[..., None] for v in (h1, h2, m))
        return gep_stiffness(self.kb, self.GA / h1, self.GA / h2, self.shell_mass, m, self.omega)

    def response(self, x):
        """Probe response (nf, 2) [m] (u, w phasors) and support-node motion (nf, 4) for design x."""
        ke = self.k_eq(self.check_design(x, population=False))
        return self.solver.solve_isotropic(np.stack([ke] * self.n_supports, axis=1))

    def __call__(self, x):
        """Peak amplitude [m] (the larger of |u| and |w| at the probe over the grid)."""
        if self._fast is not None:
            a = self._design(x, population=False)
            v = float(self._peak_fast(a[0], a[1], a[2]))
            if np.isfinite(v):
                self.ncalls += 1
                return v
        self.ncalls += 1
        ke = self.k_eq(self.check_design(x, population=False))   # checked path: raises the precise error (e.g. infinite k_eq)
        return self.solver.peak_isotropic(np.stack([ke] * self.n_supports, axis=1))

    def batch(self, X):
        """Peak amplitude [m] for a population X of shape (3, P): returns (P,).

        Evaluated BATCH_CHUNK designs at a time, so memory stays bounded for any P."""
        X = self._design(X, population=True)
        if X.shape[1] > BATCH_CHUNK:
            return np.concatenate([self.batch(X[:, a:a + BATCH_CHUNK]) for a in range(0, X.shape[1], BATCH_CHUNK)])
        if self._fast is not None and X.ndim == 2:
            v = self._peak_fast(X[0][:, None], X[1][:, None], X[2][:, None])
            if np.isfinite(v).all():
                self.ncalls += X.shape[1]
                return v
        X = self.check_design(X, population=True)
        ke = self.k_eq(X)                                   # (P, nf)
        s = self.solver
        if not s.forward_ok or self.n_supports != 2:
            return np.array([self(X[:, p]) for p in range(X.shape[1])])
        sp = ke - s.k_ref
        _, _, q = s.forward_two_supports(sp, sp)               # (P, o, nf)
        self.ncalls += X.shape[1]
        return np.sqrt(np.max(q.real ** 2 + q.imag ** 2, axis=(1, 2)))

    def screen(self, X, ceiling):
        """(values, exact) for a population X (3, P) against ceilings [m] (P,), for
        :func:`rotorlib.optimize.hybrid_minimize`: the peak over every ``SCREEN_STRIDE``-th grid speed
        is a lower bound of the peak; where it does not exceed the ceiling, the peak over every grid
        speed within ``SCREEN_STRIDE`` steps of that coarse peak is a second, usually exact, one (a late
        generation's trial a hair above its ceiling is rejected from 2 x SCREEN_STRIDE + 1 speeds).
        A design whose bound exceeds its ceiling keeps that bound (``exact`` False), the others get
        :meth:`batch`'s exact peak.

        Examples
        --------
        >>> f = didactic_objective()
        >>> X = np.array([[5e-3, 0.02], [5e-3, 0.02], [5.0, 15.0]])
        >>> v, exact = f.screen(X, np.array([0.0, np.inf]))     # the first must beat 0 m: it cannot
        >>> exact.tolist(), bool(v[0] > 0.0), bool(v[1] == f.batch(X)[1])
        ([False, True], True, True)

        Notebook: 08_optimization.ipynb
        """
        X = self._design(X, population=True)
        c = np.asarray(ceiling, dtype=float).reshape(X.shape[1])
        if self._fast is None:
            return self.batch(X), np.ones(X.shape[1], bool)
        lb, j = (np.concatenate(v) for v in zip(*[
            self._peak_fast(X[0][a:a + BATCH_CHUNK, None], X[1][a:a + BATCH_CHUNK, None],
                            X[2][a:a + BATCH_CHUNK, None], stride=SCREEN_STRIDE, arg=True)
            for a in range(0, X.shape[1], BATCH_CHUNK)]))
        rest = np.flatnonzero(~(lb > c))
        if rest.size:          # second stage: every grid speed around the coarse peak of each design
            with np.errstate(invalid="ignore"):
                lb[rest] = np.maximum(lb[rest], self._window_peak(X[:, rest], j[rest] * SCREEN_STRIDE, SCREEN_STRIDE))
        exact = ~(np.isfinite(lb) & (lb > c))
        v = lb.copy()
        if exact.any():
            v[exact] = self.batch(X[:, exact])
        return v, exact

    def sag_terms(self):
        """Design-independent parts of :meth:`static_sag`: (W / k_b [m], W + m_bs g [N], g [m/s^2]),
        W the larger support's weight share [N] (computed once: a static FE solve).

        Notebook: 12_design_for_service.ipynb
        """
        if not hasattr(self, "_sag"):
            share = float(np.max(self.system.weight_shares()))             # design-independent, once
            kb0 = float(cases.bearing_spring(self.case).Kmat[0, 0])
            self._sag = (share / kb0, share + self.shell_mass * GRAVITY, GRAVITY)
        return self._sag

    def static_sag(self, x):
        """Static sag [m] of the supports (the larger of the two) for design(s) x, with the
        support's own weight (rubbery limit G -> G0): the bearing carries the rotor's share W,
        sheet 1 W + m_bs g, sheet 2 W + (m_bs + m) g,

            sag = W / k_b + (W + m_bs g) h1 / (G0 A) + (W + (m_bs + m) g) h2 / (G0 A).

        The same number as :meth:`rotorlib.system.RotorSystem.static_sag` (via
        :meth:`rotorlib.supports.ChainSupport.static_deflection`), in closed form.

        Notebooks: 08_optimization.ipynb, 12_design_for_service.ipynb
        """
        h1, h2, m = self._design(x)
        c0, w1, g = self.sag_terms()
        return c0 + (w1 * h1 + (w1 + g * m) * h2) / (self.material.G0 * self.area)

    def least_sag(self, bounds=None):
        """(least static sag [m], the design reaching it) inside ``bounds`` (default the case's):
        the sag grows with h1, h2 and m, so it is the lower corner of the box.

        Notebook: 12_design_for_service.ipynb
        """
        b = self.bounds if bounds is None else np.asarray(bounds, dtype=float)
        x = b[:, 0].copy()
        return float(self.static_sag(x)), x

    def with_area(self, area_bounds=None):
        """This objective with the sheet area A [m^2] as a fourth design variable
        (:class:`AreaObjective`; default bounds the case's ``area_min``, ``area_max``).

        Notebook: 12_design_for_service.ipynb
        """
        return AreaObjective(self, area_bounds)

    def sag_penalty(self, limit):
        """g(x) = max(0, sag(x)/limit - 1): zero where the sag constraint holds."""
        limit = checks.positive_scalar("limit", limit, "m")

        def g(x):
            return np.maximum(0.0, self.static_sag(x) / limit - 1.0)
        return g


class AreaObjective:
    """The support objective with the sheet area A [m^2] as a fourth design variable,
    x = (h1 [m], h2 [m], m [kg], A [m^2]).

    The sheets are massless springs G(Omega, T) A / h, and the static sag uses G0 A / h, so a
    design (h1, h2, m, A) behaves exactly as (h1 A0 / A, h2 A0 / A, m) at the objective's own
    area A0: the peak and the sag are evaluated through that map (the sheet strain,
    relative displacement / h, is not: :func:`sheet_strain`).

    Parameters
    ----------
    objective : SupportObjective
    area_bounds : (float, float), optional
        (A_lo, A_hi) [m^2], 0 < A_lo < A_hi; default the case's ``area_min``, ``area_max``
        (data/assumptions.csv).

    Examples
    --------
    >>> f = didactic_objective()
    >>> f4 = AreaObjective(f)
    >>> bool(f4([0.01, 0.01, 5.0, 0.01]) == f([0.01, 0.01, 5.0]))   # A = A0: the 3-variable objective
    True
    >>> f4.bounds.shape
    (4, 2)

    Notebook: 12_design_for_service.ipynb
    """

    def __init__(self, objective, area_bounds=None):
        if not isinstance(objective, SupportObjective):
            checks.error(f"objective must be a SupportObjective; got {type(objective).__name__}")
        self.base = objective
        self.case = objective.case
        self.area_bounds = check_area_bounds(default_area_bounds(objective.case) if area_bounds is None
                                             else area_bounds)
        self.bounds = np.vstack([objective.bounds, np.array(self.area_bounds)[None]])

    def _design(self, x):
        """Cheap check of a design; the full :meth:`check_design` (and its message) only on failure."""
        a = _in_box(x, _AREA_DESIGN_LOW, _AREA_DESIGN_HIGH)
        return self.check_design(x) if a is None else a

    def check_design(self, x):
        """x as (h1 [m], h2 [m], m [kg], A [m^2]), shape (4,) or (4, P), finite and > 0."""
        try:
            arr = np.asarray(x, dtype=float)
        except (TypeError, ValueError):
            arr = None
        if arr is None:
            checks.error(f"x must be real numbers (h1 [m], h2 [m], m [kg], A [m^2]); got {x!r}")
        if arr.ndim not in (1, 2) or arr.shape[0] != 4:
            checks.error(f"x must be (h1 [m], h2 [m], m [kg], A [m^2]), shape (4,) or (4, P); got shape {arr.shape}")
        for name, v, unit in zip(("h1", "h2", "m", "A"), arr, ("m", "m", "kg", "m^2")):
            checks.positive(f"x: {name}", v, unit)
        return arr

    def equivalent(self, x):
        """The 3-variable design (h1 A0/A, h2 A0/A, m) with the same dynamics and sag, (3,) or (3, P)."""
        x = self._design(x)
        r = self.base.area / x[3]
        return np.array([x[0] * r, x[1] * r, x[2]])

    def __call__(self, x):
        """Peak amplitude [m] of one design (h1, h2, m, A)."""
        return self.base(self.equivalent(x))

    def batch(self, X):
        """Peak amplitude [m] for a population (4, P): (P,)."""
        return self.base.batch(self.equivalent(X))

    def screen(self, X, ceiling):
        """:meth:`SupportObjective.screen` of the equivalent 3-variable designs.

        Examples
        --------
        >>> f4 = AreaObjective(didactic_objective())
        >>> v, exact = f4.screen(np.array([[0.01], [0.01], [5.0], [0.01]]), np.array([np.inf]))
        >>> bool(exact[0] and v[0] == f4([0.01, 0.01, 5.0, 0.01]))
        True

        Notebook: 13_pareto_and_area.ipynb
        """
        return self.base.screen(self.equivalent(X), ceiling)

    def static_sag(self, x):
        """Static sag [m] with the support's own weight (:meth:`SupportObjective.static_sag` at area A)."""
        return self.base.static_sag(self.equivalent(x))

    def least_sag(self, bounds=None):
        """(least static sag [m], design): thinnest sheets, lightest mass, largest area."""
        b = self.bounds if bounds is None else np.asarray(bounds, dtype=float)
        x = np.array([b[0, 0], b[1, 0], b[2, 0], b[3, 1]])
        return float(self.static_sag(x)), x

    def sag_penalty(self, limit):
        """g(x) = max(0, sag(x)/limit - 1)."""
        limit = checks.positive("limit", limit, "m")
        return lambda x: np.maximum(0.0, self.static_sag(x) / limit - 1.0)


def default_area_bounds(case):
    """(A_lo, A_hi) [m^2] of the optional sheet-area variable (data/assumptions.csv).

    Notebook: 12_design_for_service.ipynb
    """
    return cases.assumption(case, "area_min"), cases.assumption(case, "area_max")


def check_area_bounds(area_bounds):
    """(A_lo, A_hi) [m^2] with 0 < A_lo < A_hi; ValueError naming ``area_bounds`` otherwise.

    Notebook: 12_design_for_service.ipynb
    """
    b = checks.finite("area_bounds", area_bounds, "m^2")
    if b.shape != (2,):
        checks.error(f"area_bounds [m^2] must be a pair (A_lo, A_hi); got shape {b.shape}")
    lo, hi = float(b[0]), float(b[1])
    if not lo > 0:
        checks.error(f"area_bounds [m^2] must be > 0 (a sheet area); got ({lo!r}, {hi!r})")
    if not lo < hi:
        checks.error(f"area_bounds [m^2] must be ordered, 0 < A_lo < A_hi; got ({lo!r}, {hi!r})")
    return lo, hi



def _temperature(T):
    T = checks.finite("temperature_K", T, "K")
    if T.ndim != 0:
        checks.error(f"temperature_K [K] must be a single temperature; got shape {T.shape}")
    return float(T)


def _material(material):
    if not isinstance(material, FractionalMaterial):
        checks.error(f"material must be a FractionalMaterial; got {type(material).__name__}")
    return material


def didactic_objective(temperature_K=None, material=None):
    """f(x) -> peak displacement amplitude [m] of the didactic rotor at 0.4 m, x = (h1 [m], h2 [m], m [kg]).

    On the 1000-speed grid of data/assumptions.csv (15..15000 rpm) and defaults. Meant to be called
    thousands of times (exact low-rank GEP, ~0.1 ms a call).

    >>> f = didactic_objective()
    >>> round(f([5e-3, 5e-3, 5.0]) * 1e6, 1)   # um
    20.0

    Notebook: 08_optimization.ipynb
    """
    return SupportObjective("didactic", temperature_K, material)


def commercial_objective(temperature_K=None, material=None):
    """f(x) -> peak displacement amplitude [m] of the commercial rotor at 0.86 m, x = (h1 [m], h2 [m], m [kg]).

    On the 1000-speed grid 10..10000 rpm (data/assumptions.csv).

    Notebook: 09_commercial_rotor.ipynb
    """
    return SupportObjective("commercial", temperature_K, material)
