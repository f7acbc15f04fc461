"""The paper's results computed from the model: responses, optima, transmissibility, summary.

Shared by the notebooks, the figures and ``python -m rotorlib.paper``; expensive results
are cached per process.

Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import checks
from ..modal import modal_analysis
from ..optimize import SEED, OptimizationResult, hybrid_minimize  # SEED: every optimisation's seed
from ..response import LowRankGEP, Response, response_direct, transmissibility
from ..units import rad_s_to_rpm
from . import cases
from . import kinds as _kinds
from .objective import REFERENCE_STIFFNESS, AreaObjective, SupportObjective

SAG_LIMIT = cases.assumption("common", "sag_limit")  #: m, constrained optimum (data/assumptions.csv)


@lru_cache(maxsize=None)
def _base_objective(case):
    return SupportObjective(case)


def default_material_as_none(case, material_name):
    """None for the case's own sheet material named explicitly (e.g. 'Butylic'), else material_name:
    one cache entry (one objective, one optimisation) per problem, however the material is named.

    Examples
    --------
    >>> default_material_as_none("didactic", "Butylic"), default_material_as_none("didactic", "Neoprene")
    (None, 'Neoprene')

    Notebook: 12_design_for_service.ipynb
    """
    if case in cases.CASES and isinstance(material_name, str) and \
            material_name == cases.assumption(case, "sheet_material"):
        return None
    return material_name


@lru_cache(maxsize=512)
def objective(case, material_name=None, temperature_K=None):
    """The workbook's one cache of :class:`SupportObjective`: a case at a sheet material (Table 4
    name, default the case's) and temperature [K] (default 298.15 K). Variants share the primary
    system's receptances of the default objective (:meth:`SupportObjective.at`: only G(Omega, T)
    on the grid is recomputed).

    Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb, 10_explorer.ipynb
    """
    base = _base_objective(case)
    material_name = default_material_as_none(case, material_name)
    if material_name is None and temperature_K is None:
        return base
    from ..viscoelastic import load_table4
    mat = None
    if material_name is not None:
        table = load_table4()
        if material_name not in table:
            checks.error(f"material_name must be one of the Table 4 materials {sorted(table)}; "
                         f"got {material_name!r}")
        mat = table[material_name]
    return base.at(temperature_K, mat)


@dataclass
class DesignResult(OptimizationResult):
    """:class:`rotorlib.optimize.OptimizationResult` of a support design, with its static sag.

    Extra attributes
    ----------------
    sag_limit_m : float or None
        The sag limit [m] asked for (None: unconstrained).
    sag_m : float
        Static sag of ``x`` [m] (with the support's own weight).
    least_sag_m : float
        Least static sag reachable inside the bounds [m].
    feasible : bool
        False when no design inside the bounds meets ``sag_limit_m`` (``least_sag_m`` > limit):
        then no optimisation is run, ``x`` is the least-sag design (not an optimum) and ``fun``
        its peak; nothing pretends to be a constrained optimum.

    Examples
    --------
    >>> r = DesignResult(x=np.array([2e-3, 2e-3, 5.0]), fun=6.9e-7, x_global=None, fun_global=6.9e-7, nfev_global=0,
    ...                  nfev_local=0, time_s=0.0, sag_limit_m=1e-3, sag_m=3.65e-3, least_sag_m=3.65e-3, feasible=False)
    >>> r.feasible, r.least_sag_m > r.sag_limit_m
    (False, True)

    Notebooks: 08_optimization.ipynb, 12_design_for_service.ipynb
    """

    sag_limit_m: float | None = None
    sag_m: float | None = None
    least_sag_m: float | None = None
    feasible: bool = True


def optimum(case, material_name=None, temperature_K=None, sag_limit=None, seed=SEED, area_bounds=None):
    """Hybrid optimum (Eq. 37-39) of the VE support design (h1 [m], h2 [m], m [kg]).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    material_name : str, optional
        Sheet material (Table 4 name); default the case's (Butylic).
    temperature_K : float, optional
        Sheet temperature [K]; default 298.15 K.
    sag_limit : float, optional
        Static-sag constraint [m] (None: the paper-style, unconstrained optimum). A limit no
        design inside the bounds can meet gives ``feasible=False`` (see :class:`DesignResult`).
    seed : int
        Seed of the global stage.
    area_bounds : (float, float), optional
        (A_lo, A_hi) [m^2]: the sheet area becomes a fourth design variable, x = (h1, h2, m, A)
        (:class:`rotorlib.paper.objective.AreaObjective`); default off (A = the case's sheet_area).

    Returns
    -------
    DesignResult

    Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb, 12_design_for_service.ipynb
    """
    if area_bounds is not None:
        area_bounds = tuple(float(v) for v in np.ravel(checks.finite("area_bounds", area_bounds, "m^2")))
    return _optimum(case, default_material_as_none(case, material_name), temperature_K, sag_limit, seed, area_bounds)


@lru_cache(maxsize=None)
def _optimum(case, material_name, temperature_K, sag_limit, seed, area_bounds):
    f = objective(case, material_name, temperature_K)
    if area_bounds is not None:
        f = AreaObjective(f, area_bounds)
    least, xl = f.least_sag()
    if sag_limit is None:
        r = hybrid_minimize(f, f.bounds, seed=seed, batch=f.batch, screen=f.screen)
        return DesignResult(**r.__dict__, sag_m=float(f.static_sag(r.x)), least_sag_m=least)
    limit = checks.positive("sag_limit", sag_limit, "m")
    if least > limit:
        peak = float(f(xl))
        return DesignResult(x=xl, fun=peak, x_global=xl, fun_global=peak, nfev_global=0, nfev_local=0, time_s=0.0,
                            sag_limit_m=limit, sag_m=least, least_sag_m=least, feasible=False)
    r = hybrid_minimize(f, f.bounds, seed=seed, batch=f.batch, penalty=f.sag_penalty(limit), screen=f.screen)
    x = make_feasible(f, r.x, limit, xl)
    return DesignResult(**dict(r.__dict__, x=x, fun=float(f(x))), sag_limit_m=limit, sag_m=float(f.static_sag(x)),
                        least_sag_m=least)


def make_feasible(f, x, limit, x_least):
    """x itself if its static sag is <= ``limit`` [m]; else the point on the segment from x to the
    least-sag design ``x_least`` where the sag reaches the limit (the penalised optimiser may end
    a hair outside the constraint).

    Notebook: 12_design_for_service.ipynb
    """
    from scipy.optimize import brentq
    x = np.asarray(x, dtype=float)
    if f.static_sag(x) <= limit:
        return x
    target = limit * (1.0 - 1e-12)
    t = brentq(lambda t: float(f.static_sag(x + t * (x_least - x))) - target, 0.0, 1.0, xtol=1e-15)
    y = x + t * (x_least - x)
    while f.static_sag(y) > limit and t < 1.0:
        t = min(1.0, t + 1e-9)
        y = x + t * (x_least - x)
    return y


@lru_cache(maxsize=None)
def _solver(case):
    s = cases.system(case, "ve", design=np.array(cases.design_bounds(case)).mean(axis=1))
    return LowRankGEP(s, cases.speed_grid(case), dofs=np.arange(s.n),
                      reference_stiffness=REFERENCE_STIFFNESS[case])


_RESPONSES: dict = {}   #: the last few results of case_response, by (case, kind, its builder, design)
_RESPONSES_KEPT = 8


def _response_key(case, kind, design):
    """The cache key of :func:`case_response`, or None (inputs that are not a plain case, a registered
    kind and None or three real numbers are computed, and their errors raised, without the cache).
    The kind's builder is part of the key: a kind unregistered and registered anew is not confused."""
    k = _kinds.REGISTRY.get(kind) if isinstance(kind, str) else None
    if not isinstance(case, str) or case not in cases.CASES or k is None:
        return None
    if design is None:
        return case, kind, k.build, None
    d = np.asarray(design)
    if d.shape != (3,) or d.dtype.kind not in "iuf":
        return None
    return case, kind, k.build, tuple(float(v) for v in d)


def case_response(case, kind, design=None):
    """Unbalance response of a paper case on its speed grid, all rotor DOFs.

    Returns (system, Response with q of shape (nf, n)). Isotropic supports use the exact
    low-rank GEP; the journal bearing (cross-coupled) uses the same solver's general path.
    The last few results are kept (the summary asks for the probe response and the
    transmissibility of the same case): the same objects are returned again, their ``q`` read-only.

    Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb
    """
    if kind == "ve" and design is None:
        design = tuple(optimum(case).x)
    key = _response_key(case, kind, design)
    kept = None if key is None else _RESPONSES.get(key)
    if kept is not None:
        return kept
    s = cases.system(case, kind, design=design)
    out = (s, _solver(case).response(s))
    if key is not None:
        out[1].q.setflags(write=False)
        while len(_RESPONSES) >= _RESPONSES_KEPT:
            _RESPONSES.pop(next(iter(_RESPONSES), None), None)
        _RESPONSES[key] = out
    return out


def probe_response(case, kind, design=None):
    """(u, w) at the case's probe as a :class:`Response` (nf, 2)."""
    s, r = case_response(case, kind, design)
    d = s.probe_dofs(cases.probe(case))
    return Response(r.omega, r.q[:, d], d)


def case_transmissibility(case, kind, design=None, direction="z"):
    """Transmissibility (nf, n_supports) of a paper case (definition: data/README.md, "Transmissibility").

    Notebook: 08_optimization.ipynb
    """
    s, r = case_response(case, kind, design)
    return transmissibility(s, r.omega, r.q, direction)


def peak(resp, component=None):
    """(peak amplitude [m], speed [rpm]) of a probe response; component 0 (u), 1 (w) or None (both)."""
    a = resp.amplitude if component is None else resp.amplitude[:, [component]]
    i = np.unravel_index(np.argmax(a), a.shape)[0]
    return float(a.max()), float(rad_s_to_rpm(resp.omega[i]))


def natural_frequencies_hz(case="didactic", kind="roller", spin=0.0, n=6):
    """First n damped natural frequencies [Hz] at a spin [rad/s] (viscous supports)."""
    return modal_analysis(cases.system(case, kind), spin, n_modes=n).frequency_hz


def gep_vs_dof_max_rel_diff(case="didactic", design=None):
    """max |q_GEP - q_DOF| / max |q_DOF| at the probe over the grid (exact low-rank GEP vs direct DOF addition)."""
    design = tuple(optimum(case).x) if design is None else design
    s = cases.system(case, "ve", design=design)
    w = cases.speed_grid(case)
    a = response_direct(s, w, probe=cases.probe(case))
    b = probe_response(case, "ve", design)
    return float(np.max(np.abs(a.q - b.q)) / np.max(np.abs(a.q)))


# ---------------------------------------------------------------------------------------------
# Added for notebooks 07-10 (material / temperature variants, truncation, grid check); stability maps:
# rotorlib.paper.stability_maps

def design_grid(case, n=8):
    """Objective on a coarse n x n x n grid over the design bounds (equally spaced, ends included).

    Returns (X (3, n**3) designs [m, m, kg], peak (n**3,) [m]).

    Notebook: 08_optimization.ipynb
    """
    f = objective(case)
    axes = [np.linspace(lo, hi, int(n)) for lo, hi in f.bounds]
    X = np.array(np.meshgrid(*axes, indexing="ij")).reshape(3, -1)
    return X, f.batch(X)


def gep_truncation_errors(case="didactic", n_modes=(4, 8, 12, 16, 24, 32, 48), reference_stiffness=None,
                          design=None, stride=10):
    """Max relative error at the probe of the truncated GEP modal route (Eq. 33-36) vs the direct
    DOF-addition solution, keeping the n lowest primary modes, on every ``stride``-th grid speed.

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    n_modes : sequence of int
        Numbers of kept modes.
    reference_stiffness : complex, optional
        k_ref [N/m] of the primary system (default the workbook's, REFERENCE_STIFFNESS[case]).
    design : sequence, optional
        VE design (h1 [m], h2 [m], m [kg]); default the paper-style optimum.
    stride : int

    Returns
    -------
    ndarray (len(n_modes),)

    Notebook: 07_gep_response.ipynb
    """
    from ..response import PrimarySystem, response_gep_modal
    design = tuple(optimum(case).x) if design is None else tuple(design)
    kr = REFERENCE_STIFFNESS[case] if reference_stiffness is None else reference_stiffness
    s = cases.system(case, "ve", design=design)
    w = cases.speed_grid(case)[::int(stride)]
    ref = response_direct(s, w, probe=cases.probe(case))
    prim = PrimarySystem(s, kr)
    out = []
    for k in n_modes:
        r = response_gep_modal(s, w, probe=cases.probe(case), n_modes=int(k), primary=prim)
        out.append(np.max(np.abs(r.q - ref.q)) / np.max(np.abs(ref.q)))
    return np.array(out)
