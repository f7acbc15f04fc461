"""Stability maps of the paper's cases: every mode's log decrement against spin (notebook 11).

A map holds, at each spin speed of a grid up to three times the paper's range (didactic
0-45 000 rpm, commercial 0-30 000 rpm), *every* eigenvalue of the free vibration in the region
f_min <= f_d <= f_max (didactic 500 Hz, commercial 200 Hz), |zeta| <= 0.5, computed exactly by
:func:`rotorlib.complex_modes` (the nonlinear eigenproblem of the DOF-added system continued to
complex s, with the argument-principle completeness count). The onset of instability is the
lowest spin at which the least log decrement in the region reaches zero: the first sign change
on the grid, refined by Brent's method (each evaluation one complex_modes call). Maps are cached
per process (figures, summary.json and notebook 11 share them).

Cases (``MAP_KINDS``):

* didactic: 'roller', 'roller_sheet', 've' (paper-style optimum, ``results.optimum``),
  've_sag_limited' (the optimum with static sag <= 1 mm);
* commercial: 'journal' (calibrated bearing), 've' (paper-style optimum), 'journal_ve' (the
  calibrated journal bearing mounted in the VE support of the paper-style optimum design), and
  'journal_sensitivity' (the first assumed bearing; summary only).

Notebook: 11_stability.ipynb
"""
import warnings
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq

from .. import checks
from ..stability import complex_modes
from ..units import rpm_to_rad_s
from . import cases, results

MAP_RPM = {"didactic": 45000.0, "commercial": 30000.0}   #: rpm, top of each map: 3x the paper's range
MAP_HZ = {"didactic": 500.0, "commercial": 200.0}         #: Hz, top of each map's frequency region
ZETA_MAX = 0.5                                            #: largest |damping ratio| of the region
F_MIN_HZ = 1.0                                            #: Hz, bottom of the region
N_SPEEDS = 12                                             #: speeds of a map (step = top / N_SPEEDS)
N_SPEEDS_KIND = {"journal_sensitivity": 8}                #: coarser grid for the summary-only map
ONSET_XTOL_RPM = 1.0                                      #: rpm, tolerance of the onset root
MAP_KINDS = {"didactic": ("roller", "roller_sheet", "ve", "ve_sag_limited"),
             "commercial": ("journal", "ve", "journal_ve")}   #: the maps of notebook 11
SUMMARY_KINDS = {"didactic": MAP_KINDS["didactic"],
                 "commercial": MAP_KINDS["commercial"] + ("journal_sensitivity",)}  #: kinds in summary.json
LABELS = {"roller": "roller bearing", "roller_sheet": "roller bearing + VE sheet", "ve": "VE support (optimum)",
          "ve_sag_limited": "VE support (sag <= 1 mm)", "journal": "journal bearing (calibrated)",
          "journal_sensitivity": "journal bearing (sensitivity case)",
          "journal_ve": "journal bearing in VE support"}


def design(case, kind):
    """The support design (h1 [m], h2 [m], m [kg]) a map kind uses, or None (no VE design).

    've' and 'journal_ve': the paper-style optimum ``results.optimum(case)``; 've_sag_limited':
    ``results.optimum(case, sag_limit=results.SAG_LIMIT)``.

    Notebook: 11_stability.ipynb
    """
    _check(case, kind)
    if kind in ("ve", "journal_ve"):
        return tuple(float(v) for v in results.optimum(case).x)
    if kind == "ve_sag_limited":
        return tuple(float(v) for v in results.optimum(case, sag_limit=results.SAG_LIMIT).x)
    return None


def map_system(case, kind, design_override=None):
    """The RotorSystem of a map kind (:data:`SUMMARY_KINDS`); ``design_override`` (h1 [m], h2 [m],
    m [kg]) replaces the default design of the kinds 've', 've_sag_limited' and 'journal_ve'.

    Notebook: 11_stability.ipynb
    """
    d = design(case, kind)
    if design_override is not None:
        if d is None:
            checks.fail("design_override", None, "be None unless kind is a VE kind ('ve', 've_sag_limited', "
                        "'journal_ve')", f"a design with kind {kind!r}")
        d = tuple(float(v) for v in design_override)
    return cases.system(case, "ve" if kind == "ve_sag_limited" else kind, design=d)


def _check(case, kind):
    checks.member("case", case, tuple(SUMMARY_KINDS))
    checks.member("kind", kind, SUMMARY_KINDS[case], note=f" for case {case!r}")


@dataclass
class StabilityMap:
    """Every mode in a region of the s-plane at each speed of a grid, and the onset of instability.

    Attributes
    ----------
    case, kind : str
        Paper case and support kind (:data:`SUMMARY_KINDS`).
    speeds_rpm : ndarray (ns,)
        Spin speeds [rpm] (edge unit).
    frequency_hz, damping_ratio, log_dec : ndarray (ns, m_max)
        Damped frequency [Hz], damping ratio [-] and log decrement [-] of every eigenvalue in the
        region at each speed, sorted by frequency; NaN-padded.
    whirl : ndarray (ns, m_max) of str
        'forward' / 'backward' ('' in the padding).
    complete : ndarray (ns,) of bool
        complex_modes' completeness check at each speed (count by the argument principle equals
        the eigenvalues found, all converged).
    onset_rpm : float or None
        Lowest speed [rpm] at which the least log decrement reaches 0 (None: stable on the whole
        grid range).
    onset_frequency_hz : float or None
        Damped frequency [Hz] of the mode that loses stability there.
    onset_whirl : str or None
    min_log_decrement : float
        Least log decrement [-] over the grid (and the onset evaluations).
    max_rpm, f_max_hz, zeta_max : float
        The map's region: speeds up to max_rpm [rpm], frequencies f_min..f_max [Hz], |zeta| <= zeta_max.
    n_evaluations : int
        complex_modes calls spent (grid + onset refinement).

    Examples
    --------
    >>> m = stability_map("didactic", "roller", n_speeds=2)
    >>> m.onset_rpm is None, bool(m.complete.all()), float(m.speeds_rpm[-1])
    (True, True, 45000.0)

    Notebook: 11_stability.ipynb
    """

    case: str
    kind: str
    speeds_rpm: np.ndarray
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    log_dec: np.ndarray
    whirl: np.ndarray
    complete: np.ndarray
    onset_rpm: object
    onset_frequency_hz: object
    onset_whirl: object
    min_log_decrement: float
    max_rpm: float
    f_max_hz: float
    zeta_max: float
    n_evaluations: int

    @property
    def stable(self):
        """True when no mode in the region is unstable up to ``max_rpm``."""
        return self.onset_rpm is None

    @property
    def eigenvalues(self):
        """s = -zeta omega_d / sqrt(1 - zeta^2) + i omega_d [rad/s], (ns, m_max) complex, NaN-padded."""
        wd = 2 * np.pi * self.frequency_hz
        return -self.damping_ratio * wd / np.sqrt(1 - self.damping_ratio ** 2) + 1j * wd


def _modes(system, rpm, f_max_hz):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # incompleteness is recorded, not hidden
        return complex_modes(system, float(rpm_to_rad_s(rpm)), f_max_hz, zeta_max=ZETA_MAX, f_min_hz=F_MIN_HZ)


def _least(m):
    if len(m) == 0:
        return np.inf, None, None
    i = int(np.argmin(m.log_dec))
    return float(m.log_dec[i]), float(m.frequency_hz[i]), m.whirl[i]


@lru_cache(maxsize=None)
def _cached_map(case, kind, n_speeds, max_rpm, f_max_hz, design_override=None):
    s = map_system(case, kind, design_override)
    speeds = max_rpm * np.arange(1, n_speeds + 1) / n_speeds
    modes = [_modes(s, v, f_max_hz) for v in speeds]
    n_eval = len(modes)
    least = [_least(m) for m in modes]
    m_max = max([len(m) for m in modes] + [1])
    shape = (len(speeds), m_max)
    fr, zt, ld = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
    wh = np.full(shape, "", dtype=object)
    for i, m in enumerate(modes):
        k = len(m)
        fr[i, :k], zt[i, :k], ld[i, :k], wh[i, :k] = m.frequency_hz, m.damping_ratio, m.log_dec, m.whirl
    complete = np.array([m.complete for m in modes], dtype=bool)
    lds = [x[0] for x in least]
    min_ld = float(np.min(lds))
    onset = f_on = w_on = None
    for a, b, fa, fb in zip(speeds[:-1], speeds[1:], lds[:-1], lds[1:]):
        if fa > 0 >= fb:
            seen = {}          # brentq returns a speed it has evaluated: its modes are not solved again

            def g(v):
                seen[float(v)] = lo = _least(_modes(s, v, f_max_hz))
                return lo[0]
            onset = float(brentq(g, a, b, xtol=ONSET_XTOL_RPM))
            n_eval += len(seen)
            if onset not in seen:
                seen[onset] = _least(_modes(s, onset, f_max_hz))
                n_eval += 1
            ld_on, f_on, w_on = seen[onset]
            min_ld = min(min_ld, ld_on)
            break
    if onset is None and lds[0] <= 0:
        onset, f_on, w_on = float(speeds[0]), least[0][1], least[0][2]
    return StabilityMap(case=case, kind=kind, speeds_rpm=speeds, frequency_hz=fr, damping_ratio=zt, log_dec=ld,
                        whirl=wh, complete=complete, onset_rpm=onset, onset_frequency_hz=f_on, onset_whirl=w_on,
                        min_log_decrement=min_ld, max_rpm=float(max_rpm), f_max_hz=float(f_max_hz),
                        zeta_max=ZETA_MAX, n_evaluations=int(n_eval))


def stability_map(case, kind, n_speeds=None, max_rpm=None, f_max_hz=None, design=None):
    """The stability map of a paper case (cached per process).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    kind : str
        One of :data:`SUMMARY_KINDS` [case].
    n_speeds : int, optional
        Speeds of the grid, max_rpm * k / n_speeds for k = 1..n_speeds (default :data:`N_SPEEDS`,
        or :data:`N_SPEEDS_KIND`);
        zero spin is left out (a journal bearing has no film there).
    max_rpm : float, optional
        Top speed [rpm] (default :data:`MAP_RPM`: three times the paper's range).
    f_max_hz : float, optional
        Top of the frequency region [Hz] (default :data:`MAP_HZ`).
    design : sequence of 3 floats, optional
        (h1 [m], h2 [m], m [kg]) in place of the kind's default design (VE kinds only).

    Returns
    -------
    StabilityMap

    Notebook: 11_stability.ipynb
    """
    _check(case, kind)
    n = N_SPEEDS_KIND.get(kind, N_SPEEDS) if n_speeds is None else checks.integer("n_speeds", n_speeds, 2, 10 ** 4)
    vmax = MAP_RPM[case] if max_rpm is None else float(checks.positive("max_rpm", max_rpm, "rpm"))
    fmax = MAP_HZ[case] if f_max_hz is None else float(checks.positive("f_max_hz", f_max_hz, "Hz"))
    if not fmax > F_MIN_HZ:
        checks.fail("f_max_hz", "Hz", f"be > f_min = {F_MIN_HZ} Hz", repr(fmax))
    d = None
    if design is not None:
        d = checks.finite("design", design, "m, m, kg")
        if d.shape != (3,):
            checks.fail("design", "m, m, kg", "be (h1 [m], h2 [m], m [kg]), shape (3,)", f"shape {d.shape}")
        d = tuple(float(v) for v in d)
    return _cached_map(case, kind, int(n), vmax, fmax, d)


def onset_rpm(case, kind):
    """Onset of instability [rpm] of a paper case on its default map, or None (stable up to 3x
    the paper's range).

    Notebook: 11_stability.ipynb
    """
    return stability_map(case, kind).onset_rpm


def summary(case, maps=None):
    """{kind: {'onset_rpm', 'onset_frequency_hz', 'onset_whirl', 'min_log_decrement', 'max_rpm',
    'f_max_hz', 'complete'}} for summary.json (``<case>.stability.<kind>.*``).

    ``maps`` ({kind: StabilityMap}, optional) supplies precomputed default maps (e.g. those stored
    by :mod:`rotorlib.paper.stored`); the other kinds are computed.

    Notebook: 11_stability.ipynb
    """
    checks.member("case", case, tuple(SUMMARY_KINDS))
    maps = {} if maps is None else dict(maps)
    out = {}
    for kind in SUMMARY_KINDS[case]:
        m = maps[kind] if kind in maps else stability_map(case, kind)
        out[kind] = {"onset_rpm": m.onset_rpm, "onset_frequency_hz": m.onset_frequency_hz,
                     "onset_whirl": m.onset_whirl, "min_log_decrement": m.min_log_decrement,
                     "max_rpm": m.max_rpm, "f_max_hz": m.f_max_hz, "complete": bool(m.complete.all())}
    return out



# ---------------------------------------------------------------------------------------------
# The journal bearing in a VE support, optimised for stability (notebook 11)
OPT_SPEEDS_RPM = (15000.0, 30000.0)   #: rpm, speeds at which the optimisation evaluates the margin
OPT_SETTINGS = dict(popsize=4, maxiter=6, tol=1e-3, local_maxfev=30, local_xatol=1e-3, local_fatol=1e-3)  #: DE / NM


@lru_cache(maxsize=1)
def _journal_ve_solver():
    from ..response import LowRankGEP
    from .objective import REFERENCE_STIFFNESS
    s0 = cases.system("commercial", "journal_ve", design=np.array(cases.design_bounds("commercial")).mean(axis=1))
    return LowRankGEP(s0, cases.speed_grid("commercial"), dofs=s0.probe_dofs(cases.probe("commercial")),
                      reference_stiffness=REFERENCE_STIFFNESS["commercial"])


def journal_ve_peak(x):
    """Unbalance peak [m] at 0.86 m (larger of |u|, |w| over 10-10000 rpm) of the journal bearing in the
    VE support of design x = (h1 [m], h2 [m], m [kg]) (exact low-rank GEP, general path: the film is
    anisotropic).

    Notebook: 11_stability.ipynb
    """
    s = cases.system("commercial", "journal_ve", design=tuple(float(v) for v in x))
    return float(np.abs(_journal_ve_solver().response(s).q).max())


def journal_ve_margin(x, speeds_rpm=OPT_SPEEDS_RPM):
    """Least log decrement [-] of the journal bearing in the VE support of design x = (h1 [m], h2 [m],
    m [kg]) over the modes in the map region (1-200 Hz, |zeta| <= 0.5) at ``speeds_rpm`` [rpm]
    (default :data:`OPT_SPEEDS_RPM`: 15000 and 30000 rpm); negative: unstable.

    Notebook: 11_stability.ipynb
    """
    s = cases.system("commercial", "journal_ve", design=tuple(float(v) for v in x))
    return min(_least(_modes(s, v, MAP_HZ["commercial"]))[0] for v in speeds_rpm)


@dataclass
class JournalVEOptimum:
    """The VE support around the journal bearing optimised for stability under an unbalance limit.

    Attributes
    ----------
    result : OptimizationResult
        :func:`rotorlib.hybrid_minimize` on f = exp(-delta) with the penalty
        g = max(0, peak / peak_limit - 1) (f (1 + 100 g) is minimised), in the search variables
        (1/h1 [1/m], 1/h2 [1/m], m [kg]).
    design : tuple
        (h1 [m], h2 [m], m [kg]).
    margin : float
        Least log decrement [-] at the optimisation speeds (the objective's delta).
    peak_m, peak_limit_m : float
        Unbalance peak of the design and the limit, the journal bearing's own peak [m].
    map : StabilityMap
        The full map of the optimised design (onset, least log decrement over 0-30000 rpm).
    reference : dict
        The same numbers for the paper-style VE optimum design ('design', 'margin', 'peak_m').

    Examples
    --------
    The optimisation takes about half a minute (notebook 11 runs it); the result's fields:

    >>> list(JournalVEOptimum.__dataclass_fields__)
    ['result', 'design', 'margin', 'peak_m', 'peak_limit_m', 'map', 'reference']

    Notebook: 11_stability.ipynb
    """

    result: object
    design: tuple
    margin: float
    peak_m: float
    peak_limit_m: float
    map: StabilityMap
    reference: dict


@lru_cache(maxsize=None)
def journal_ve_stability_optimum(seed=results.SEED):
    """Optimise the VE support around the (calibrated) journal bearing for stability.

    The journal bearing alone loses stability at ~10000 rpm; mounted in the VE support it is stable to
    30000 rpm (3x the paper's range) at every design tried, so the onset cannot be pushed further inside
    the map and the optimisation maximises the stability margin instead: the least log decrement
    delta(x) of the modes in the region at :data:`OPT_SPEEDS_RPM`, under the unbalance limit peak(x)
    <= the journal bearing's own peak. Formulation: :func:`rotorlib.hybrid_minimize` (seeded
    differential evolution + Nelder-Mead, :data:`OPT_SETTINGS`, a small budget: each evaluation is one
    complex_modes call) with a penalty, minimising exp(-delta) (1 + 100 g), g = max(0, peak / limit - 1),
    over (1/h1, 1/h2, m): the sheets act through their stiffness G A / h, and the stiff end of the
    thickness range, where the margin is largest, gets its share of the samples. The optimum is then
    checked on its full stability map.

    Parameters
    ----------
    seed : int
        Seed of the global stage.

    Returns
    -------
    JournalVEOptimum

    Notebook: 11_stability.ipynb
    """
    from ..optimize import hybrid_minimize
    rj = results.probe_response("commercial", "journal")
    limit = max(results.peak(rj, 0)[0], results.peak(rj, 1)[0])

    def f(x):
        return float(np.exp(-journal_ve_margin(x)))

    def g(x):
        return max(0.0, journal_ve_peak(x) / limit - 1.0)
    (h_lo, h_hi), _, m_b = cases.design_bounds("commercial")

    def to_x(y):   # search variables y = (1/h1, 1/h2, m): uniform in sheet stiffness G A / h
        return (1.0 / y[0], 1.0 / y[1], y[2])
    res = hybrid_minimize(lambda y: f(to_x(y)), [(1.0 / h_hi, 1.0 / h_lo)] * 2 + [tuple(m_b)], seed=seed,
                          penalty=lambda y: g(to_x(y)), **OPT_SETTINGS)
    x = tuple(float(v) for v in to_x(res.x))
    ref = design("commercial", "journal_ve")
    return JournalVEOptimum(result=res, design=x, margin=journal_ve_margin(x), peak_m=journal_ve_peak(x),
                            peak_limit_m=limit, map=stability_map("commercial", "journal_ve", design=x),
                            reference=dict(design=ref, margin=journal_ve_margin(ref), peak_m=journal_ve_peak(ref)))
