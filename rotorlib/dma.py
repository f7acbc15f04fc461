"""Reading DMA (dynamic mechanical analysis) data: storage and loss modulus against frequency at
several temperatures, into SI units, one row per measured point, grouped into isotherms.

A DMA file is a CSV table with a header line of column names and the units either on a second
header line (``f,E_stor,E_loss,T`` then ``Hz,MPa,MPa,C``) or in the names (``f [Hz]``,
``E' (MPa)``, ``T_C``), or given as ``units={column: unit}``. Recognised columns (case-insensitive):

* frequency: ``f``, ``freq``, ``frequency`` -- Hz or rad/s;
* temperature: ``T``, ``temp``, ``temperature`` -- degC (``C``, ``°C``, ``degC``) or K;
* storage modulus: a name containing ``stor`` or ending in a single prime (``E'``, ``G'``);
* loss modulus: a name containing ``loss`` (not ``loss factor``) or ending in a double prime;
* or, instead of the loss modulus, a loss factor: ``tan``, ``tan_delta``, ``loss_factor``, ``eta`` -- unit ``-``.

Moduli in Pa, kPa, MPa, GPa (or N/m^2, N/mm^2). Tensile (E) or shear (G) is read from the first
letter of the storage column (``E...`` / ``G...``) or given as ``modulus=``.

**Isotherms.** An instrument's temperature drifts a little during a frequency sweep. Points are
grouped by single-linkage on temperature: sorted by temperature, a new isotherm starts wherever
two neighbouring temperatures differ by more than ``temperature_tolerance`` (default 2 K); an
isotherm that then spans more than twice the tolerance, or that holds one frequency twice, is
refused (two sweeps run together). Each point keeps its own measured temperature (the fit uses
it); the isotherm's temperature is the mean of its points'.

Notebook: 17_your_material.ipynb
"""
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from . import checks
from .units import GPA, MPA, ZERO_CELSIUS

if TYPE_CHECKING:                      # pandas is imported where a table is read (import time)
    import pandas as pd

MODULUS_UNITS = {"Pa": 1.0, "kPa": 1e3, "MPa": MPA, "GPa": GPA, "N/m^2": 1.0, "N/m2": 1.0,
                 "N/mm^2": MPA, "N/mm2": MPA}            #: Pa per unit
TEMPERATURE_UNITS = ("C", "°C", "degC", "K")
FREQUENCY_UNITS = {"Hz": 1.0, "rad/s": 1.0 / (2.0 * np.pi)}   #: Hz per unit
LOSS_FACTOR_UNITS = ("-", "1", "")
#: Largest loss factor tan(delta) = loss / storage accepted [-]: a solid damping compound stays well below it
#: (rubbers peak near 1-2); above it the sample is a liquid or the columns are swapped or mis-scaled.
MAX_LOSS_FACTOR = 5.0
DEFAULT_TEMPERATURE_TOLERANCE = 2.0   #: K, largest gap between neighbouring temperatures of one isotherm

COLUMNS = ("line", "frequency_hz", "temperature_k", "storage_pa", "loss_pa", "loss_factor", "isotherm",
           "isotherm_temperature_k")   #: columns of the DataFrame :func:`read_dma_csv` returns


def _role(name):
    """The role of a column name: 'frequency', 'temperature', 'storage', 'loss', 'loss_factor' or None."""
    n = name.strip().lower()
    if re.fullmatch(r"(f|freq|frequency)(_?hz|_?rad/s)?", n):
        return "frequency"
    if re.fullmatch(r"(t|temp|temperature)(_?c|_?k|_?degc|_?°c)?", n):
        return "temperature"
    if re.search(r"tan|loss[ _-]?factor|^eta$", n):
        return "loss_factor"
    if "stor" in n or re.fullmatch(r"[eg][ _]?'", n) or n.endswith("prime") and not n.endswith("dprime"):
        return "storage"
    if "loss" in n or re.fullmatch(r"[eg][ _]?(''|\")", n) or n.endswith("dprime"):
        return "loss"
    return None


def _split_unit(name):
    """'E_stor [MPa]' -> ('E_stor', 'MPa'); 'T_C' -> ('T', 'C'); 'f' -> ('f', None)."""
    s = name.strip().lstrip("\ufeff")
    m = re.fullmatch(r"(.*?)\s*[\[(]\s*([^\])]*)\s*[\])]", s)
    if m:
        return m.group(1).strip(), m.group(2).strip()
    m = re.fullmatch(r"(.*?)_(Hz|MPa|GPa|kPa|Pa|C|K|degC)", s)
    if m and _role(m.group(1)) is not None:
        return m.group(1), m.group(2)
    return s, None


def _is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


EXAMPLE_FILE = "dma_pyvisco_freq_raw.csv"   #: the shipped public DMA data set (data/README.md, *DMA data*)


def example_path(name: str = EXAMPLE_FILE) -> Path:
    """Path of a data file shipped with rotorlib (default: the public DMA data set of data/README.md).

    Looks in the installed data directory, then in the repository's data/ beside the package.

    Examples
    --------
    >>> example_path().name
    'dma_pyvisco_freq_raw.csv'

    Notebook: 17_your_material.ipynb
    """
    from .viscoelastic import DATA_DIR

    for d in (DATA_DIR, Path(__file__).resolve().parent.parent / "data"):
        if (d / name).is_file():
            return d / name
    checks.fail("name", None, "be a data file shipped in data/", repr(name))


def read_dma_csv(path: str | Path, *, modulus: str | None = None, units: dict[str, str] | None = None,
                 temperature_tolerance: float = DEFAULT_TEMPERATURE_TOLERANCE) -> "pd.DataFrame":
    """Read a DMA table (frequency, temperature, storage and loss modulus or loss factor) into SI.

    Parameters
    ----------
    path : str or Path
        CSV file; see the module docstring for the columns and units it recognises.
    modulus : {"shear", "tensile"}, optional
        Kind of modulus measured; default: from the storage column's first letter (G: shear, E: tensile).
    units : dict, optional
        {column name: unit} for columns whose unit is neither on a second header line nor in the name.
    temperature_tolerance : float, optional
        Largest temperature gap [K] between neighbouring points of one isotherm, in (0, 50]
        (default 2 K; an instrument drifts a few tenths of a kelvin during a sweep).

    Returns
    -------
    pandas.DataFrame
        One row per measured point, columns :data:`COLUMNS`: ``line`` (its line in the file),
        ``frequency_hz`` [Hz], ``temperature_k`` [K] (as measured), ``storage_pa`` and ``loss_pa``
        [Pa], ``loss_factor`` [-], ``isotherm`` (0, 1, ... from the coldest) and
        ``isotherm_temperature_k`` [K] (the mean over its points). ``df.attrs["modulus"]`` is
        "shear" or "tensile"; ``df.attrs["source"]`` the path.

    Raises
    ------
    ValueError
        Naming the line and column: a non-numeric or empty cell, NaN or inf, a zero or negative
        modulus or frequency, a loss factor above :data:`MAX_LOSS_FACTOR`, a duplicated point;
        a missing column or unit, an unknown unit; fewer than two isotherms.

    Examples
    --------
    >>> df = read_dma_csv(example_path())
    >>> len(df), df.attrs["modulus"], df["isotherm"].nunique()
    (210, 'tensile', 21)
    >>> round(float(df["storage_pa"].iloc[0]) / 1e9, 3), round(float(df["isotherm_temperature_k"].iloc[0]) - 273.15, 1)
    (8.097, -49.9)

    Notebook: 17_your_material.ipynb
    """
    import pandas as pd

    if not isinstance(path, (str, Path)) and not hasattr(path, "__fspath__"):
        checks.fail("path", None, "be a path to a CSV file", type(path).__name__, kind=checks.InputTypeError)
    p = Path(path)
    if not p.is_file():
        checks.fail("path", None, "be an existing CSV file", repr(str(p)))
    if modulus is not None:
        checks.one_of("modulus", modulus, ("shear", "tensile"))
    tol = checks.real_scalar("temperature_tolerance", temperature_tolerance, "K", 0.0, 50.0, low_open=True)
    if units is not None and not isinstance(units, dict):
        checks.fail("units", None, "be a dict {column name: unit}", type(units).__name__, kind=checks.InputTypeError)
    units = {} if units is None else {str(k).strip(): str(v).strip() for k, v in units.items()}
    try:
        raw = pd.read_csv(p, header=None, dtype=str, keep_default_na=False, skipinitialspace=True,
                          encoding="utf-8-sig")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        checks.fail("path", None, "be a readable CSV file", f"{str(p)!r} ({type(exc).__name__})")
    src = repr(str(p))
    if len(raw) < 2:
        checks.fail("path", None, "be a CSV file with a header line and data rows", src)
    names = [str(c).strip() for c in raw.iloc[0]]
    # a second header line of units: no cell of it is a number
    unit_line = [str(c).strip() for c in raw.iloc[1]]
    has_unit_line = not any(_is_number(u) for u in unit_line if u)
    first = 2 if has_unit_line else 1
    cols: dict[str, Any] = {}
    for j, full in enumerate(names):
        base, unit = _split_unit(full)
        if has_unit_line:
            unit = unit_line[j] or unit
        unit = units.get(full, units.get(base, unit))
        role = _role(base)
        if role is None:
            continue
        if role in cols:
            checks.fail("path", None, f"be a CSV file with one {role} column", f"{src} with {cols[role][1]!r} "
                                                                              f"and {full!r}")
        cols[role] = (j, full, unit)
    for role in ("frequency", "temperature", "storage"):
        if role not in cols:
            checks.fail("path", None, f"be a DMA CSV file with a {role} column (columns {names})", src)
    if "loss" not in cols and "loss_factor" not in cols:
        checks.fail("path", None, f"be a DMA CSV file with a loss modulus or a loss factor column (columns {names})",
                    src)
    loss_role = "loss" if "loss" in cols else "loss_factor"
    # units
    allowed = {"frequency": tuple(FREQUENCY_UNITS), "temperature": TEMPERATURE_UNITS,
               "storage": tuple(MODULUS_UNITS), "loss": tuple(MODULUS_UNITS), "loss_factor": LOSS_FACTOR_UNITS}
    for role in ("frequency", "temperature", "storage", loss_role):
        j, full, unit = cols[role]
        if unit is None or (unit == "" and role != "loss_factor"):
            checks.fail("path", None, f"state the unit of column {full!r} (a second header line, a name such as "
                                      f"'{full} [{allowed[role][0]}]', or units={{{full!r}: ...}}); one of "
                                      f"{list(allowed[role])}", f"{src} without it")
        if unit not in allowed[role]:
            checks.fail("path", None, f"give column {full!r} a unit among {list(allowed[role])}",
                        f"{unit!r} in {src}")
    kind = modulus
    if kind is None:
        letter = _split_unit(cols["storage"][1])[0].strip()[:1].upper()
        if letter not in ("E", "G"):
            checks.fail("modulus", None, "be given as 'shear' or 'tensile' (the storage column's name does not start "
                                         "with G or E)", f"column {cols['storage'][1]!r} in {src}")
        kind = "shear" if letter == "G" else "tensile"

    def column(role, positive=True):
        j, full, unit = cols[role]
        out = np.empty(len(raw) - first)
        for i in range(first, len(raw)):
            cell = str(raw.iat[i, j]).strip()
            where = f"line {i + 1}, column {full!r} of {src}"
            if not _is_number(cell):
                checks.fail("path", None, "hold a number in every cell", f"{cell!r} at {where}")
            v = float(cell)
            if not np.isfinite(v):
                checks.fail("path", None, "hold finite numbers (no NaN or inf)", f"{cell!r} at {where}")
            if positive and v <= 0:
                checks.fail("path", None, f"hold values > 0 in column {full!r}", f"{cell!r} at {where}")
            out[i - first] = v
        return out

    f = column("frequency") * FREQUENCY_UNITS[cols["frequency"][2]]
    t = column("temperature", positive=False)
    t = t + ZERO_CELSIUS if cols["temperature"][2] != "K" else t
    storage = column("storage") * MODULUS_UNITS[cols["storage"][2]]
    lines = np.arange(first, len(raw)) + 1
    if loss_role == "loss":
        loss = column("loss") * MODULUS_UNITS[cols["loss"][2]]
        eta = loss / storage
    else:
        eta = column("loss_factor")
        loss = eta * storage
    bad = np.flatnonzero(eta > MAX_LOSS_FACTOR)
    if len(bad):
        i = int(bad[0])
        checks.fail("path", None, f"hold a loss at most {MAX_LOSS_FACTOR:g} times the storage modulus (loss factor "
                                  f"of a solid damping compound; larger: a liquid, swapped or mis-scaled columns)",
                    f"loss factor {eta[i]:.4g} at line {lines[i]}, column {cols[loss_role][1]!r} of {src}")
    checks.positive("temperature", t, "K")
    if np.any(t <= 0):
        i = int(np.flatnonzero(t <= 0)[0])
        checks.fail("path", None, "hold temperatures above absolute zero", f"line {lines[i]} of {src}")
    if np.any(f > checks.MAX_SPEED):
        i = int(np.flatnonzero(f > checks.MAX_SPEED)[0])
        checks.fail("path", None, f"hold frequencies <= {checks.MAX_SPEED:g} Hz", f"line {lines[i]} of {src}")
    iso = group_isotherms(t, tol, lines=lines, source=src)
    if iso.max() < 1:
        checks.fail("path", None, "hold at least two isotherms (temperatures more than "
                                  f"temperature_tolerance = {tol:g} K apart)", f"{src} with one")
    # duplicates: one frequency twice in an isotherm
    seen: dict[Any, int] = {}
    for i in range(len(f)):
        key = (int(iso[i]), float(np.round(np.log10(f[i]), 9)))
        if key in seen:
            checks.fail("path", None, "hold each (frequency, isotherm) point once",
                        f"{f[i]:g} Hz at lines {seen[key]} and {lines[i]} of {src} (the same isotherm)")
        seen[key] = int(lines[i])
    t_iso = np.array([t[iso == k].mean() for k in range(iso.max() + 1)])
    df = pd.DataFrame({"line": lines, "frequency_hz": f, "temperature_k": t, "storage_pa": storage,
                       "loss_pa": loss, "loss_factor": eta, "isotherm": iso, "isotherm_temperature_k": t_iso[iso]})
    df.attrs["modulus"] = kind
    df.attrs["source"] = str(p)
    return df


def group_isotherms(temperature_k: ArrayLike, tolerance: float = DEFAULT_TEMPERATURE_TOLERANCE,
                    lines: ArrayLike | None = None, source: str = "the data") -> np.ndarray:
    """Isotherm index of each point (0 = coldest): single-linkage on temperature.

    Parameters
    ----------
    temperature_k : array_like
        Measured temperature of each point [K].
    tolerance : float
        Largest gap [K] between neighbouring sorted temperatures within one isotherm.
    lines, source : optional
        File line of each point and the file, for the messages.

    Returns
    -------
    ndarray of int

    Examples
    --------
    >>> group_isotherms([298.1, 298.3, 308.0, 297.9, 308.2])
    array([0, 0, 1, 0, 1])

    Notebook: 17_your_material.ipynb
    """
    t = checks.finite("temperature_k", temperature_k, "K")
    if t.ndim != 1 or t.size == 0:
        checks.fail("temperature_k", "K", "be a non-empty 1-D array", checks.describe(temperature_k))
    tol = checks.positive_scalar("tolerance", tolerance, "K")
    lines = np.arange(1, t.size + 1) if lines is None else np.asarray(lines)
    order = np.argsort(t, kind="stable")
    ts = t[order]
    label_sorted = np.concatenate([[0], np.cumsum(np.diff(ts) > tol)])
    iso = np.empty(t.size, dtype=int)
    iso[order] = label_sorted
    for k in range(int(label_sorted[-1]) + 1):
        members = t[iso == k]
        if members.max() - members.min() > 2.0 * tol:
            i = int(np.flatnonzero(iso == k)[np.argmax(members)])
            checks.fail("temperature_tolerance", "K", f"separate the isotherms: one group spans "
                                                      f"{members.min() - ZERO_CELSIUS:.2f} to "
                                                      f"{members.max() - ZERO_CELSIUS:.2f} degC, more than twice "
                                                      f"the tolerance {tol:g} K", f"line {lines[i]} of {source}")
    return iso
