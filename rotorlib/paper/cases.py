"""The paper's two rotors and their supports, built from ``data/`` (Tables 1-7 and assumptions.csv; see data/README.md).

Notebooks: 03_rotor_model.ipynb, 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
import csv
from functools import lru_cache

import numpy as np

from .. import _filecache, checks
from ..viscoelastic import DATA_DIR, FractionalMaterial, load_table4
from ..rotor import Disc, Rotor, ShaftSection
from ..supports import (
    ChainSupport,
    JournalBearing,
    JournalSpring,
    LinearBearing,
    LinearSpring,
    ShearSheet,
    SleeveBearing,
    VESupport,
)
from ..system import RotorSystem, Unbalance
from ..units import G_MM, GPA, MM, RPM, UM
from . import kinds as _kinds
from .kinds import CASES, register_kind



@lru_cache(maxsize=None)
def assumptions():
    """The assumed values of data/assumptions.csv (reasons: data/README.md): {(case, item): (value, unit, source)}."""
    # the csv module, not pandas: module constants read this table at import (results.SAG_LIMIT, ...), and importing
    # pandas then would fix its display defaults before a notebook's kernel exists (rotorlib/_kernel_forkserver.py)
    with open(DATA_DIR / "assumptions.csv", newline="", encoding="utf-8") as f:
        return {(r["case"], r["item"]): (r["value"], r["unit"], r["source"]) for r in csv.DictReader(f)}


def assumption(case, item):
    """One assumption converted to SI (floats, lists of floats for ';'-separated values)."""
    if case not in CASES + ("common",):
        checks.error(f"case must be one of {CASES}; got {case!r}")
    table = assumptions()
    if not isinstance(item, str) or (case, item) not in table:
        items = sorted(i for c, i in table if c == case)
        checks.error(f"item must be one of the {case!r} assumptions {items}; got {item!r}")
    value, unit, _ = table[(case, item)]
    factor = {"mm": MM, "um": UM, "rpm": RPM}.get(unit, 1.0)
    if ";" in value:
        return [float(v) * factor for v in value.split(";")]
    try:
        return float(value) * factor
    except ValueError:
        return value


def table(name):
    """A data/ table as a DataFrame (paper units, as printed)."""
    import pandas as pd
    return pd.read_csv(DATA_DIR / f"{name}.csv")


def _sections(df):
    return [ShaftSection(length=r.length_mm * MM, outer_diameter=r.outer_diameter_mm * MM, E=r.E_GPa * GPA,
                         poisson=r.poisson, density=r.density_kg_m3) for r in df.itertuples()]


def _discs(df, bore):
    return [Disc(position=r.position_mm * MM, outer_diameter=r.outer_diameter_mm * MM,
                 thickness=r.thickness_mm * MM, density=r.density_kg_m3, inner_diameter=bore)
            for r in df.itertuples()]


def _unbalances(df):
    return [Unbalance(position=r.position_mm * MM, magnitude=r.unbalance_g_mm * G_MM, phase=np.deg2rad(r.phase_deg))
            for r in df.itertuples()]


def rotor(case):
    """The paper's rotor: 'didactic' (Tables 1-2, Fig. 8) or 'commercial' (Tables 5-6, Fig. 11).

    Notebook: 03_rotor_model.ipynb
    """
    if not isinstance(case, str) or case not in CASES:
        checks.error(f"case must be one of {CASES}; got {case!r}")
    return _rotor(case)


@lru_cache(maxsize=None)
def _rotor(case):
    if case == "didactic":
        return Rotor(_sections(table("table1_shaft_didactic")),
                     _discs(table("table2_disc_didactic"), assumption("didactic", "disc_bore")),
                     element_ends=assumption("didactic", "mesh_ends"))
    if case == "commercial":
        return Rotor(_sections(table("table5_shaft_commercial")),
                     _discs(table("table6_discs_commercial"), assumption("commercial", "disc_bore")),
                     element_ends=assumption("commercial", "mesh_ends"))
    checks.error(f"case must be one of {CASES}; got {case!r}")


def unbalances(case):
    """Unbalance loads (Table 3 or Table 7)."""
    if case not in CASES:
        checks.error(f"case must be one of {CASES}; got {case!r}")
    name = "table3_loads_didactic" if case == "didactic" else "table7_loads_commercial"
    # the Unbalance objects (frozen) parsed once per content of the table (rotorlib/_filecache.py), a new list each call
    return list(_filecache.parsed(DATA_DIR / f"{name}.csv", lambda _: tuple(_unbalances(table(name))), "unbalances"))


def speed_grid(case, n_speeds=None):
    """The workbook's one speed grid [rad/s]: ``n_speeds`` (default 1000, data/assumptions.csv)
    equally spaced speeds excluding 0, up to 15000 rpm (didactic) or 10000 rpm (commercial).

    Notebooks: 06_modal_response.ipynb, 08_optimization.ipynb
    """
    if case not in CASES:
        checks.error(f"case must be one of {CASES}; got {case!r}")
    vmax = assumption(case, "max_speed")
    n = int(assumption("common", "n_speeds")) if n_speeds is None else checks.integer("n_speeds", n_speeds, 2, 10 ** 6)
    return vmax * np.arange(1, n + 1) / n


def probe(case):
    """Observation position [m]."""
    return assumption(case, "probe_position")


def support_positions(case):
    return assumption(case, "support_positions")


def temperature():
    return assumption("common", "temperature")


def sheet_material(case):
    return load_table4()[assumption(case, "sheet_material")]


def _sheet(case, material):
    """The sheet material: the case's (None), a FractionalMaterial (Table 4 or fitted from DMA data,
    notebook 17) or a MaterialFit (its material)."""
    from ..material_fit import MaterialFit
    if material is None:
        return sheet_material(case)
    if isinstance(material, MaterialFit):
        material = material.material
    if not isinstance(material, FractionalMaterial):
        checks.fail("material", None, "be a FractionalMaterial (Table 4 or fitted) or a MaterialFit",
                    type(material).__name__, kind=checks.InputTypeError)
    return material


def bearing_spring(case):
    """The bearing k_b (+ i Omega c_b) used alone and inside the supports."""
    c = assumption(case, "bearing_damping")
    return LinearSpring(assumption(case, "bearing_stiffness"), cxx=c)


def ve_support(case, h1, h2, m, temperature_K=None, material=None):
    """The paper's VE support (Fig. 1) with design (h1 [m], h2 [m], m [kg])."""
    T = temperature() if temperature_K is None else temperature_K
    mat = _sheet(case, material)
    A = assumption(case, "sheet_area")
    return VESupport(bearing_spring(case), assumption(case, "shell_mass"), ShearSheet(mat, A, h1, T), m,
                     ShearSheet(mat, A, h2, T), name="VE support")


JOURNAL_BEARINGS = ("calibrated", "sensitivity")  #: journal-bearing data sets in data/assumptions.csv


def __getattr__(name):
    """``KINDS``: the registered support kinds, read live from :mod:`rotorlib.paper.kinds` (a kind
    registered later is in it)."""
    if name == "KINDS":
        return _kinds.kinds()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def journal_data(case="commercial", bearing="calibrated"):
    """Plain journal-bearing data of a case, SI: dict(diameter [m], length [m], clearance [m],
    viscosity [Pa s]) (data/assumptions.csv).

    Parameters
    ----------
    case : {'commercial'}
    bearing : {'calibrated', 'sensitivity'}
        'calibrated': the default, onset of instability at ~10000 rpm as the paper states
        (c/R = 3 per mille, L/D = 0.5, ISO VG 32 at 55 degC); 'sensitivity': the workbook's
        first assumed bearing (c = 75 um, mu = 0.0208 Pa s; onset ~4300 rpm).

    Notebooks: 09_commercial_rotor.ipynb, 11_stability.ipynb
    """
    if case != "commercial":
        checks.error(f"case must be 'commercial' (the only case with journal bearings); got {case!r}")
    if bearing not in JOURNAL_BEARINGS:
        checks.error(f"bearing must be one of {JOURNAL_BEARINGS}; got {bearing!r}")
    pre = "journal_" if bearing == "calibrated" else "journal_sensitivity_"
    return dict(diameter=assumption(case, "journal_diameter"), length=assumption(case, pre + "length"),
                clearance=assumption(case, pre + "clearance"), viscosity=assumption(case, pre + "viscosity"))


def journal_loads(case="commercial"):
    """Static load [N] on each journal bearing, in support order: the support's share of the rotor
    weight (static FE solution on stiff supports; the weight of the support masses goes through the
    sheets, not through the oil film).

    Parameters
    ----------
    case : {'commercial'}

    Notebooks: 09_commercial_rotor.ipynb, 11_stability.ipynb
    """
    base = RotorSystem(rotor(case), [(p, LinearBearing(1e9)) for p in support_positions(case)], unbalances(case))
    return base.weight_shares()


def journal_ve_support(case, h1, h2, m, load, temperature_K=None, material=None, bearing="calibrated"):
    """The journal bearing mounted in the VE support: film -> shell (m_bs) -> sheet 1 -> tuning
    mass (m) -> sheet 2 -> frame, design (h1 [m], h2 [m], m [kg]); ``load`` [N] on the film.

    Notebook: 11_stability.ipynb
    """
    T = temperature() if temperature_K is None else temperature_K
    mat = _sheet(case, material)
    A = assumption(case, "sheet_area")
    return ChainSupport([JournalSpring(load, **journal_data(case, bearing)), ShearSheet(mat, A, h1, T),
                         ShearSheet(mat, A, h2, T)], [assumption(case, "shell_mass"), m],
                        name="journal bearing in VE support")


def _design(design, kind):
    if design is None:
        checks.error(f"design (h1 [m], h2 [m], m [kg]) is needed for kind={kind!r}")
    d = checks.finite("design", design, "m, m, kg")
    if d.shape != (3,):
        checks.error(f"design must be (h1 [m], h2 [m], m [kg]), shape (3,); got shape {d.shape}")
    for name, v, unit in (("h1", d[0], "m"), ("h2", d[1], "m"), ("m", d[2], "kg")):
        checks.positive(f"design: {name}", v, unit)
    return tuple(float(v) for v in d)


def system(case, kind, design=None, temperature_K=None, material=None):
    """A RotorSystem for a paper case.

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    kind : str
        A registered support kind (:func:`rotorlib.paper.kinds.kinds`; :func:`register_kind` adds
        one). The paper's: 'roller' -- the roller bearing (didactic); 'roller_sheet' -- the roller
        bearing in one VE sheet (didactic); 've' -- the VE support of Fig. 1 with ``design`` =
        (h1 [m], h2 [m], m [kg]); 'journal' -- the short journal bearing (commercial; calibrated
        data, onset ~10000 rpm); 'journal_sensitivity' -- the same with the sensitivity-case data
        (:func:`journal_data`); 'journal_ve' -- the calibrated journal bearing mounted in the VE
        support (film -> shell -> sheet -> tuning mass -> sheet -> frame, ``design`` as for 've';
        commercial).
    design : sequence of 3 floats, optional
        (h1 [m], h2 [m], m [kg]) for the kinds that take one ('ve', 'journal_ve').
    temperature_K : float, optional
        Sheet temperature [K] (default 298.15 K).
    material : FractionalMaterial or MaterialFit, optional
        Sheet material (default Butylic rubber): a Table 4 material or one fitted from DMA data
        (notebook 17_your_material).

    Examples
    --------
    >>> s = system("didactic", "roller")
    >>> len(s.supports), s.supports[0][1].name
    (2, 'roller bearing')

    Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb, 11_stability.ipynb
    """
    r = rotor(case)
    k = _kinds.kind(kind)
    if case not in k.cases:
        checks.error(f"kind {kind!r} exists for case {' and '.join(repr(c) for c in k.cases)} only{k.note}; "
                     f"got case {case!r}")
    registered = _kinds.REGISTRY.values()
    if design is not None and not k.design:
        with_design = [repr(x.key) for x in registered if x.design]
        checks.error(f"design (h1 [m], h2 [m], m [kg]) applies to kinds {' and '.join(with_design)} only; "
                     f"got design={design!r} with kind={kind!r}")
    if material is not None:
        material = _sheet(case, material)        # a FractionalMaterial, or a MaterialFit's material
    if temperature_K is not None:
        temperature_K = checks.positive_scalar("temperature_K", temperature_K, "K")
    for name, value in (("temperature_K", temperature_K), ("material", material)):
        if value is not None and not k.sheets:
            with_sheets = ", ".join(repr(x.key) for x in registered if x.sheets)
            checks.error(f"{name} applies to the kinds with viscoelastic sheets ({with_sheets}) only; "
                         f"got {name}={value!r} with kind={kind!r}")
    if temperature_K is not None:
        (sheet_material(case) if material is None else material).check_temperature(temperature_K)
    pos = support_positions(case)
    T = temperature() if temperature_K is None else temperature_K
    d = _design(design, kind) if k.design else None
    sup = k.build(case, d, T, material)
    if isinstance(sup, ChainSupport):
        sup = [sup] * len(pos)
    sup = list(checks.sequence(f"the supports kind {kind!r} builds", sup, "ChainSupport objects"))
    if len(sup) != len(pos):
        checks.error(f"kind {kind!r} built {len(sup)} supports for the {len(pos)} support positions of case {case!r}; "
                     f"its builder must return one ChainSupport or one per position")
    return RotorSystem(r, list(zip(pos, sup)), unbalances(case))


# ====================================================================== the paper's support kinds
@register_kind("roller", label="Roller bearing", color="tab:blue", cases=("didactic", "commercial"))
def _roller(case, design, temperature_K, material):
    kb = bearing_spring(case)
    return LinearBearing(kb.Kmat[0, 0], cxx=kb.Cmat[0, 0], name="roller bearing")


@register_kind("roller_sheet", label="Roller bearing + VE sheet", color="tab:orange", cases=("didactic",),
               sheets=True, note=" (data/assumptions.csv gives the sleeve thickness of the didactic rotor only)")
def _roller_sheet(case, design, temperature_K, material):
    sheet = ShearSheet(_sheet(case, material), assumption(case, "sheet_area"), assumption(case, "sleeve_thickness"),
                       temperature_K)
    return SleeveBearing(bearing_spring(case), assumption(case, "shell_mass"), sheet)


@register_kind("ve", label="VE support", color="tab:green", design=True, sheets=True)
def _ve(case, design, temperature_K, material):
    h1, h2, m = design
    return ve_support(case, h1, h2, m, temperature_K, material)


_JOURNAL_NOTE = " (the paper's journal bearings)"


@register_kind("journal", label="Journal bearing", color="tab:red", cases=("commercial",), note=_JOURNAL_NOTE)
def _journal(case, design, temperature_K, material):
    return [JournalBearing(load, **journal_data(case, "calibrated")) for load in journal_loads(case)]


@register_kind("journal_sensitivity", label="Journal bearing (sensitivity case)", color="tab:brown",
               cases=("commercial",), note=_JOURNAL_NOTE)
def _journal_sensitivity(case, design, temperature_K, material):
    return [JournalBearing(load, **journal_data(case, "sensitivity")) for load in journal_loads(case)]


@register_kind("journal_ve", label="Journal bearing in VE support", color="tab:purple", cases=("commercial",),
               design=True, sheets=True, note=_JOURNAL_NOTE)
def _journal_ve(case, design, temperature_K, material):
    h1, h2, m = design
    return [journal_ve_support(case, h1, h2, m, load, temperature_K, material) for load in journal_loads(case)]


def design_bounds(case):
    """Design bounds [(h1_lo, h1_hi), (h2_lo, h2_hi), (m_lo, m_hi)] in m, m, kg."""
    h = (assumption(case, "h_min"), assumption(case, "h_max"))
    m = (assumption(case, "m_min"), assumption(case, "m_max"))
    return [h, h, m]
