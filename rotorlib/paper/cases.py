"""The paper's two rotors and their supports, built from ``data/`` (Tables 1-7 and assumptions.csv; see data/README.md).

Notebooks: 03_rotor_model.ipynb, 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
from functools import lru_cache

import numpy as np
import pandas as pd

from .. import checks
from ..material import DATA_DIR, FractionalMaterial, load_table4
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

CASES = ("didactic", "commercial")


@lru_cache(maxsize=None)
def assumptions():
    """The assumed values of data/assumptions.csv (reasons: data/README.md): {(case, item): (value, unit, source)}."""
    df = pd.read_csv(DATA_DIR / "assumptions.csv", dtype=str)
    return {(r.case, r.item): (r.value, r.unit, r.source) for r in df.itertuples()}


def assumption(case, item):
    """One assumption converted to SI (floats, lists of floats for ';'-separated values)."""
    if case not in CASES + ("common",):
        raise ValueError(f"case must be one of {CASES}; got {case!r}")
    table = assumptions()
    if not isinstance(item, str) or (case, item) not in table:
        items = sorted(i for c, i in table if c == case)
        raise ValueError(f"item must be one of the {case!r} assumptions {items}; got {item!r}")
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
        raise ValueError(f"case must be one of {CASES}; got {case!r}")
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
    raise ValueError(f"case must be one of {CASES}; got {case!r}")


def unbalances(case):
    """Unbalance loads (Table 3 or Table 7)."""
    if case not in CASES:
        raise ValueError(f"case must be one of {CASES}; got {case!r}")
    return _unbalances(table("table3_loads_didactic" if case == "didactic" else "table7_loads_commercial"))


def speed_grid(case, n_speeds=None):
    """The workbook's one speed grid [rad/s]: ``n_speeds`` (default 1000, data/assumptions.csv)
    equally spaced speeds excluding 0, up to 15000 rpm (didactic) or 10000 rpm (commercial).

    Notebooks: 06_modal_response.ipynb, 08_optimization.ipynb
    """
    if case not in CASES:
        raise ValueError(f"case must be one of {CASES}; got {case!r}")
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
KINDS = ("roller", "roller_sheet", "ve", "journal", "journal_sensitivity", "journal_ve")  #: support kinds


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
        raise ValueError(f"case must be 'commercial' (the only case with journal bearings); got {case!r}")
    if bearing not in JOURNAL_BEARINGS:
        raise ValueError(f"bearing must be one of {JOURNAL_BEARINGS}; got {bearing!r}")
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
        raise ValueError(f"design (h1 [m], h2 [m], m [kg]) is needed for kind={kind!r}")
    d = checks.finite("design", design, "m, m, kg")
    if d.shape != (3,):
        raise ValueError(f"design must be (h1 [m], h2 [m], m [kg]), shape (3,); got shape {d.shape}")
    for name, v, unit in (("h1", d[0], "m"), ("h2", d[1], "m"), ("m", d[2], "kg")):
        checks.positive(f"design: {name}", v, unit)
    return tuple(float(v) for v in d)


def system(case, kind, design=None, temperature_K=None, material=None):
    """A RotorSystem for a paper case.

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    kind : {'roller', 'roller_sheet', 've', 'journal', 'journal_sensitivity', 'journal_ve'}
        Support type: the roller bearing (didactic), the roller bearing in one VE sheet
        (didactic), the VE support of Fig. 1 with ``design`` = (h1 [m], h2 [m], m [kg]), the
        short journal bearing (commercial; calibrated data, onset ~10000 rpm), the same with
        the sensitivity-case data (:func:`journal_data`), or the calibrated journal bearing
        mounted in the VE support (film -> shell -> sheet -> tuning mass -> sheet -> frame,
        ``design`` as for 've'; commercial).
    design : sequence of 3 floats, optional
        (h1 [m], h2 [m], m [kg]) for kinds 've' and 'journal_ve'.
    temperature_K : float, optional
        Sheet temperature [K] (default 298.15 K).
    material : FractionalMaterial or MaterialFit, optional
        Sheet material (default Butylic rubber): a Table 4 material or one fitted from DMA data
        (notebook 17_your_material).

    Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb, 11_stability.ipynb
    """
    r = rotor(case)
    if not isinstance(kind, str) or kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}; got {kind!r}")
    if kind in ("journal", "journal_sensitivity", "journal_ve") and case != "commercial":
        raise ValueError(f"kind {kind!r} exists for case 'commercial' only (the paper's journal bearings); "
                         f"got case {case!r}")
    if kind == "roller_sheet" and case != "didactic":
        raise ValueError(f"kind 'roller_sheet' exists for case 'didactic' only (data/assumptions.csv gives the "
                         f"sleeve thickness of the didactic rotor only); got case {case!r}")
    uses = {"design": kind in ("ve", "journal_ve"), "sheets": kind in ("roller_sheet", "ve", "journal_ve")}
    if design is not None and not uses["design"]:
        raise ValueError(f"design (h1 [m], h2 [m], m [kg]) applies to kinds 've' and 'journal_ve' only; "
                         f"got design={design!r} with kind={kind!r}")
    if material is not None:
        material = _sheet(case, material)        # a FractionalMaterial, or a MaterialFit's material
    if temperature_K is not None:
        temperature_K = checks.positive_scalar("temperature_K", temperature_K, "K")
    for name, value in (("temperature_K", temperature_K), ("material", material)):
        if value is not None and not uses["sheets"]:
            raise ValueError(f"{name} applies to the kinds with viscoelastic sheets ('roller_sheet', 've', "
                             f"'journal_ve') only; got {name}={value!r} with kind={kind!r}")
    if temperature_K is not None:
        (sheet_material(case) if material is None else material).check_temperature(temperature_K)
    pos = support_positions(case)
    T = temperature() if temperature_K is None else temperature_K
    ubs = unbalances(case)
    if kind == "roller":
        kb = bearing_spring(case)
        sup = [LinearBearing(kb.Kmat[0, 0], cxx=kb.Cmat[0, 0], name="roller bearing")] * len(pos)
    elif kind == "roller_sheet":
        mat = _sheet(case, material)
        sheet = ShearSheet(mat, assumption(case, "sheet_area"), assumption(case, "sleeve_thickness"), T)
        sup = [SleeveBearing(bearing_spring(case), assumption(case, "shell_mass"), sheet)] * len(pos)
    elif kind == "ve":
        h1, h2, m = _design(design, kind)
        sup = [ve_support(case, h1, h2, m, T, material)] * len(pos)
    elif kind in ("journal", "journal_sensitivity"):
        data = journal_data(case, "calibrated" if kind == "journal" else "sensitivity")
        sup = [JournalBearing(load, **data) for load in journal_loads(case)]
    elif kind == "journal_ve":
        h1, h2, m = _design(design, kind)
        sup = [journal_ve_support(case, h1, h2, m, load, T, material) for load in journal_loads(case)]
    else:
        raise ValueError(f"kind must be one of {KINDS}; got {kind!r}")
    return RotorSystem(r, list(zip(pos, sup)), ubs)


def design_bounds(case):
    """Design bounds [(h1_lo, h1_hi), (h2_lo, h2_hi), (m_lo, m_hi)] in m, m, kg."""
    h = (assumption(case, "h_min"), assumption(case, "h_max"))
    m = (assumption(case, "m_min"), assumption(case, "m_max"))
    return [h, h, m]
