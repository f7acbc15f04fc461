"""Input checks shared by every public constructor and function: the one place error messages are built.

Each check raises ``ValueError`` -- or :class:`InputTypeError` (a ``TypeError`` that is also a
``ValueError``, so ``except ValueError`` keeps working) for a value of the wrong kind -- whose
message names the parameter, its unit and the valid range, in one style::

    omega [rad/s] must be >= 0 (speeds are magnitudes); got -10.0

Families a check refuses, whatever the parameter:

* not a number: strings, booleans, ``None``, objects (``np.asarray("1", dtype=float)`` would turn a
  typo into a number);
* complex where real is meant (a numpy complex stiffness would lose its imaginary part);
* arrays where scalars are meant (``ShaftSection([0.5, 0.6], 0.02)``), wrong shapes;
* NaN and infinity;
* values outside the physical range of their unit (:data:`LIMITS`), beyond which derived
  quantities over- or underflow (a 1e-300 m sheet has G A / h = inf);
* empty, unsorted or unbounded speed grids (:func:`grid`, :data:`MAX_SPEED`).

Notebook: 00_index.ipynb
"""
import math
from pathlib import Path
from collections.abc import Iterable, Sequence
from typing import Any, Literal, NoReturn, TypeVar

import numpy as np
from numpy.typing import NDArray

T = TypeVar("T")
FloatArray = NDArray[np.float64]      #: a float array returned by the checks
ComplexArray = NDArray[np.complex128]  #: a complex array returned by the checks
FloatOrArray = float | np.ndarray          #: a real scalar or array (what a scalar-or-array check returns)
ComplexOrArray = complex | np.ndarray    #: a complex scalar or array
Bounds = Literal["unit"] | tuple[float | None, float | None] | None  #: a range: the unit's LIMITS, (low, high) or none

MAX_SPEED = 1e7          #: rad/s, upper bound of every speed / frequency grid (~1e8 rpm; Omega^2 stays finite)
MIN_SPEED = 1e-6         #: rad/s, lower bound of a strictly positive speed grid (Omega^2 must not underflow)
MAX_GRID = 10 ** 6       #: largest number of points in one speed grid [-]
MAX_COUNT = 10 ** 6      #: largest value of any count (modes, trial points, iterations, ...) [-]

#: Physical range (low, high) of a positive quantity, by unit; outside it derived quantities
#: (stiffnesses G A / h and E I / L^3, forces m e Omega^2, ...) over- or underflow. ``None``: no bound.
LIMITS = {
    "m": (1e-9, 1e3),          # lengths, diameters, thicknesses, clearances
    "m^2": (1e-20, 1e6),       # areas
    "m^4": (1e-40, 1e6),       # second moments of area
    "kg": (1e-9, 1e9),         # masses
    "kg/m^3": (1e-3, 1e6),     # densities
    "kg m^2": (None, 1e9),     # rotary inertias
    "Pa": (1e-3, 1e13),        # moduli
    "N/m": (None, 1e15),       # stiffnesses
    "N s/m": (None, 1e12),     # viscous damping
    "kg m": (None, 1e3),       # unbalance m e
    "N": (None, 1e12),         # loads
    "Pa s": (None, 1e6),       # viscosities
    "m/s^2": (None, 1e6),      # accelerations (gravity)
    "K": (None, 1e4),          # temperatures
}


class InputTypeError(TypeError, ValueError):
    """A value of the wrong kind (text, bool, None, complex where real is meant, an array where a
    scalar is meant). Both a ``TypeError`` and a ``ValueError``."""


# ====================================================================== message building
def _num(v: object) -> str:
    """A number as plain Python text (no ``np.float64(...)`` wrapper)."""
    if isinstance(v, (bool, np.bool_)):
        return repr(bool(v))
    if isinstance(v, (int, np.integer)):
        return repr(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, (complex, np.complexfloating)):
        return repr(complex(v))
    return repr(v)


def describe(value: Any) -> str:
    """Short text for a value in a message: a number, ``array of shape (2,)``, a type name."""
    if value is None or isinstance(value, (str, bytes, bool, np.bool_, int, float, complex, np.number)):
        return _num(value)
    try:
        arr = np.asarray(value)
    except Exception:  # pragma: no cover - exotic objects
        return f"a {type(value).__name__}"
    if arr.dtype.kind == "O" and arr.ndim == 0:
        return f"a {type(value).__name__}"
    if arr.ndim == 0:
        return _num(arr.item())
    return f"array of shape {arr.shape}"


def message(name: str, unit: str | None, requirement: str, got: object = None, note: str = "") -> str:
    """The house-style message ``"{name} [{unit}] must {requirement}{note}; got {got}"``.

    ``unit`` None leaves the bracket out (for non-numeric parameters such as ``kind``).
    """
    head = name if unit is None else f"{name} [{unit}]"
    tail = "" if got is None else f"; got {got}"
    return f"{head} must {requirement}{note}{tail}"


def fail(name: str, unit: str | None, requirement: str, got: object = None, note: str = "",
         kind: type[Exception] = ValueError) -> NoReturn:
    """Raise ``kind`` (ValueError or InputTypeError) with :func:`message`."""
    raise kind(message(name, unit, requirement, got, note))


def error(text: str, kind: type[Exception] = ValueError) -> NoReturn:
    """Raise ``kind`` with a free-form message (for relations between parameters that name
    every parameter involved, e.g. ``inner_diameter [m] must be < outer_diameter``)."""
    raise kind(text)


def _range_text(low: float | None, high: float | None, low_open: bool = False, high_open: bool = False) -> str:
    if low is not None and high is not None:
        return f"in {'(' if low_open else '['}{_num(low)}, {_num(high)}{')' if high_open else ']'}"
    if low is not None:
        return f"{'>' if low_open else '>='} {_num(low)}"
    return f"{'<' if high_open else '<='} {_num(high)}"


# ====================================================================== numbers
_REAL_SCALARS = (float, int, np.float64, np.float32, np.int64, np.int32)


def _numeric_objects(raw: np.ndarray) -> bool:
    """True for an object array whose entries are all real numbers (e.g. a list of numpy scalars)."""
    if raw.dtype.kind != "O":
        return False
    return all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
               for v in raw.ravel())


def _not_real(name: str, unit: str, value: Any) -> NoReturn:
    fail(name, unit, "be a real number", describe(value) if not isinstance(value, (str, bytes)) else repr(value),
         kind=InputTypeError)


def finite(name: str, value: Any, unit: str = "-") -> FloatArray:
    """Return ``value`` as a float array (any shape); raise if it is not real or not finite.

    Strings, booleans, ``None`` and objects are refused (InputTypeError); so is a complex value
    with a non-zero imaginary part (it would be dropped silently).
    """
    if type(value) in _REAL_SCALARS:          # fast path: a plain number
        try:
            v = float(value)
        except OverflowError:
            v = float("inf")
        if not math.isfinite(v):
            fail(name, unit, "be finite (no NaN or inf)", _num(v))
        return np.asarray(v)
    arr = _real_array(name, value, unit, " (a complex value would lose its imaginary part; use a loss-factor "
                                         "spring or a complex-valued parameter for damping)")
    if not np.isfinite(arr).all():
        if arr.ndim == 0:
            fail(name, unit, "be finite (no NaN or inf)", _num(float(arr)))
        idx = tuple(int(i) for i in np.unravel_index(int(np.flatnonzero(~np.isfinite(arr))[0]), arr.shape))
        pos = idx[0] if len(idx) == 1 else idx
        fail(name, unit, "be finite (no NaN or inf)", f"{_num(float(arr[idx]))} at index {pos} "
                                                       f"(array of shape {arr.shape})")
    return arr


def real_values(name: str, value: Any, unit: str = "-") -> FloatArray:
    """Return ``value`` as a float array; like :func:`finite` (no text, bool, None, objects or complex
    with a non-zero imaginary part) but NaN and inf pass through (unit conversions of padded data)."""
    if type(value) in _REAL_SCALARS:
        return np.asarray(float(value) if not isinstance(value, int) or abs(value) < 2 ** 1023 else math.inf)
    return _real_array(name, value, unit, " (a complex value would lose its imaginary part)")


def _real_array(name: str, value: Any, unit: str, complex_note: str) -> FloatArray:
    """``value`` (not a plain number) as a float array: text, bool, None, objects, ragged sequences
    and complex values with a non-zero imaginary part are refused (InputTypeError); NaN and inf pass."""
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        _not_real(name, unit, value)
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError):          # ragged nested sequences
        fail(name, unit, "be a real number or a regular (non-ragged) array of them", f"a {type(value).__name__}",
             kind=InputTypeError)
    if raw.dtype.kind == "b" or (raw.dtype.kind in "USVO" and not _numeric_objects(raw)):
        _not_real(name, unit, value)
    if raw.dtype.kind == "c":
        if np.any(raw.imag != 0):
            fail(name, unit, "be real", describe(value), note=complex_note, kind=InputTypeError)
        raw = raw.real
    try:
        return np.asarray(raw, dtype=float)
    except (TypeError, ValueError, OverflowError):
        _not_real(name, unit, value)


def _limits(unit: str, bounds: Bounds) -> tuple[float | None, float | None]:
    if bounds == "unit":
        return LIMITS.get(unit, (None, None))
    return (None, None) if bounds is None else bounds


def _check_bounds(name: str, arr: np.ndarray, unit: str, low: float | None, high: float | None,
                  note: str = "") -> None:
    if low is None and high is None:
        return
    bad = np.zeros(arr.shape, dtype=bool)
    if low is not None:
        bad |= arr < low
    if high is not None:
        bad |= arr > high
    if bad.any():
        v = float(arr) if arr.ndim == 0 else float(arr[bad].ravel()[0])
        fail(name, unit, "be " + _range_text(low, high), _num(v),
             note=note or " (the physical range of the unit; beyond it derived quantities over- or underflow)")


def _sign_check(name: str, arr: np.ndarray, unit: str, strict: bool, note: str = "") -> None:
    if arr.size == 0:
        fail(name, unit, "hold at least one value", "an empty array")
    bad = arr <= 0 if strict else arr < 0
    if bad.any():
        v = float(arr) if arr.ndim == 0 else float(arr[bad].ravel()[0])
        fail(name, unit, "be > 0" if strict else "be >= 0", _num(v), note=note)


def positive(name: str, value: Any, unit: str, bounds: Bounds = "unit") -> Any:
    """Finite and > 0 (scalar or array; returns float or array), inside the unit's :data:`LIMITS`
    (``bounds="unit"``), ``bounds=(low, high)`` or unbounded (``bounds=None``)."""
    arr = finite(name, value, unit)
    _sign_check(name, arr, unit, strict=True)
    _check_bounds(name, arr, unit, *_limits(unit, bounds))
    return float(arr) if arr.ndim == 0 else arr


def nonnegative(name: str, value: Any, unit: str, bounds: Bounds = "unit") -> Any:
    """Finite and >= 0 (scalar or array), bounded as :func:`positive`."""
    arr = finite(name, value, unit)
    _sign_check(name, arr, unit, strict=False)
    low, high = _limits(unit, bounds)
    _check_bounds(name, arr, unit, None, high)
    return float(arr) if arr.ndim == 0 else arr


def _scalar(name: str, arr: np.ndarray, unit: str, value: Any) -> None:
    if arr.ndim != 0:
        fail(name, unit, "be a single number (a scalar)", describe(value), kind=InputTypeError)


def real_scalar(name: str, value: Any, unit: str = "-", low: float | None = None, high: float | None = None,
                low_open: bool = False, high_open: bool = False, note: str = "") -> float:
    """A finite real scalar (not an array, not complex), optionally inside [low, high]; returns float."""
    arr = finite(name, value, unit)
    _scalar(name, arr, unit, value)
    v = float(arr)
    ok = ((low is None or (v > low if low_open else v >= low)) and
          (high is None or (v < high if high_open else v <= high)))
    if not ok:
        fail(name, unit, "be " + _range_text(low, high, low_open, high_open), _num(v), note=note)
    return v


def positive_scalar(name: str, value: Any, unit: str, bounds: Bounds = "unit", note: str = "",
                    spell_out: bool = False) -> float:
    """A finite real scalar > 0 inside the unit's :data:`LIMITS` (see :func:`positive`); returns float.

    ``spell_out``: a value that is not a finite real scalar gets the one message
    ``"{name} [{unit}] must be a finite real number > 0{note}; got ..."``."""
    try:
        arr = finite(name, value, unit)
        _scalar(name, arr, unit, value)
    except ValueError as exc:
        if not spell_out:
            raise
        if isinstance(value, (float, np.floating)) and not math.isfinite(value):
            fail(name, unit, "be finite and > 0", _num(value), note=note)
        fail(name, unit, "be a finite real number > 0", repr(value) if isinstance(value, str) else describe(value),
             note=note, kind=type(exc))
    _sign_check(name, arr, unit, strict=True, note=note)
    _check_bounds(name, arr, unit, *_limits(unit, bounds))
    return float(arr)


def nonnegative_scalar(name: str, value: Any, unit: str, bounds: Bounds = "unit", note: str = "") -> float:
    """A finite real scalar >= 0 (upper bound from the unit's :data:`LIMITS`); returns float."""
    arr = finite(name, value, unit)
    _scalar(name, arr, unit, value)
    _sign_check(name, arr, unit, strict=False, note=note)
    _check_bounds(name, arr, unit, None, _limits(unit, bounds)[1])
    return float(arr)


def in_range(name: str, value: Any, unit: str, low: float | None, high: float | None, low_open: bool = True,
             high_open: bool = True) -> float:
    """Finite real scalar inside (low, high) (open or closed ends as asked); returns float."""
    return real_scalar(name, value, unit, low, high, low_open, high_open)


def finite_complex(name: str, value: Any, unit: str = "-") -> ComplexArray:
    """Return ``value`` as a complex array; raise if any entry is NaN or infinite or not a number."""
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        fail(name, unit, "be a complex (or real) number", describe(value) if not isinstance(value, (str, bytes))
             else repr(value), kind=InputTypeError)
    try:
        raw = np.asarray(value)
        if raw.dtype.kind == "b" or (raw.dtype.kind in "USVO" and not all(
                isinstance(v, (int, float, complex, np.number)) and not isinstance(v, (bool, np.bool_))
                for v in raw.ravel())):
            raise TypeError
        arr = np.asarray(raw, dtype=complex)
    except (TypeError, ValueError):
        fail(name, unit, "be a complex (or real) number or an array of them", describe(value) if not
             isinstance(value, (str, bytes)) else repr(value), kind=InputTypeError)
    if not np.all(np.isfinite(arr)):
        fail(name, unit, "be finite (no NaN or inf)", describe(value))
    return arr


def complex_bounded(name: str, value: Any, unit: str) -> ComplexArray:
    """A complex array, finite, with every |entry| <= the upper bound of the unit's :data:`LIMITS`."""
    arr = finite_complex(name, value, unit)
    high = LIMITS.get(unit, (None, None))[1]
    if high is not None and arr.size and np.max(np.abs(arr)) > high:
        v = arr.ravel()[int(np.argmax(np.abs(arr)))]
        fail(name, unit, f"have magnitudes <= {_num(high)}", _num(complex(v)),
             note=" (the physical range of the unit; beyond it the solve over- or underflows)")
    return arr


def complex_scalar(name: str, value: Any, unit: str = "-") -> complex:
    """A finite complex (or real) scalar; returns complex."""
    arr = finite_complex(name, value, unit)
    _scalar(name, arr, unit, value)
    return complex(arr)


def integer(name: str, value: Any, low: int | None = None, high: int | None = None, count: bool = True) -> int:
    """A whole number (int, or a float with no fractional part) in [low, high] and, for a ``count``
    (sizes, iterations), <= :data:`MAX_COUNT`; returns int."""
    if isinstance(value, (bool, np.bool_)) or value is None or isinstance(value, (str, bytes)):
        fail(name, "-", "be an integer", describe(value) if not isinstance(value, (str, bytes)) else repr(value),
             kind=InputTypeError)
    try:
        nd = np.ndim(value)
    except (TypeError, ValueError):
        nd = -1
    if isinstance(value, (complex, np.complexfloating)) or nd != 0:
        fail(name, "-", "be an integer", describe(value), kind=InputTypeError)
    if isinstance(value, (int, np.integer)):
        v = int(value)
    else:
        try:
            f = float(value)
        except (TypeError, ValueError, OverflowError):
            fail(name, "-", "be an integer", describe(value), kind=InputTypeError)
        if not np.isfinite(f) or f != int(f):
            fail(name, "-", "be an integer", _num(f))
        v = int(f)
    if low is not None and v < low or high is not None and v > high:
        fail(name, "-", f"be an integer {_range_text(low, high)}", _num(v))
    if count and v > MAX_COUNT:
        fail(name, "-", f"be an integer <= {MAX_COUNT}", _num(v),
             note=" (a count this large is an input error: it would exhaust memory or never finish)")
    return v


# ====================================================================== grids and shapes
def grid(name: str, value: Any, unit: str = "rad/s", allow_zero: bool = True, increasing: bool = False,
         max_value: float | None = MAX_SPEED, max_size: int = MAX_GRID, note: str = "",
         min_positive: float | None = MIN_SPEED) -> FloatArray:
    """A 1-D grid of speeds or frequencies: non-empty, finite, >= 0 (or >= ``min_positive`` > 0 without
    ``allow_zero``), <= ``max_value``, at most ``max_size`` points, strictly increasing if ``increasing``.
    A scalar becomes a one-point grid. Returns a float array."""
    arr = np.atleast_1d(finite(name, value, unit)).astype(float)
    if arr.ndim != 1:
        fail(name, unit, "be a scalar or 1-D array", f"shape {arr.shape}")
    if arr.size == 0:
        fail(name, unit, "hold at least one value", "an empty array")
    if arr.size > max_size:
        fail(name, unit, f"hold at most {max_size} values", f"{arr.size}")
    if allow_zero and np.any(arr < 0):
        fail(name, unit, "be >= 0", _num(float(arr.min())), note=note or " (speeds are magnitudes)")
    if not allow_zero and np.any(arr <= 0):
        fail(name, unit, "be > 0", _num(float(arr.min())), note=note)
    if not allow_zero and min_positive is not None and np.any(arr < min_positive):
        fail(name, unit, f"be >= {_num(min_positive)}", _num(float(arr.min())),
             note=" (positive, and large enough that Omega^2 does not underflow)")
    if max_value is not None and np.any(arr > max_value):
        fail(name, unit, f"be <= {_num(max_value)}", _num(float(arr.max())),
             note=" (beyond it Omega^2 terms lose all precision or overflow)")
    if increasing and arr.size > 1 and np.any(np.diff(arr) <= 0):
        j = int(np.flatnonzero(np.diff(arr) <= 0)[0])
        fail(name, unit, "be strictly increasing", f"{_num(arr[j])} then {_num(arr[j + 1])} at index {j + 1}")
    return arr


def speeds(name: str, value: Any, allow_zero: bool = True) -> FloatArray:
    """1-D grid of finite speeds/frequencies in rad/s: non-empty, >= 0 (or > 0), <= :data:`MAX_SPEED`."""
    return grid(name, value, "rad/s", allow_zero=allow_zero)


def shape(name: str, value: Any, expected: Sequence[int | None], unit: str = "-") -> np.ndarray:
    """Check ``np.shape(value) == expected`` (entries None match any length); returns the array."""
    arr = np.asarray(value)
    ok = arr.ndim == len(expected) and all(e is None or e == s for e, s in zip(expected, arr.shape))
    if not ok:
        txt = "(" + ", ".join("n" if e is None else str(e) for e in expected) + ("," if len(expected) == 1 else "") + ")"
        fail(name, unit, f"have shape {txt}", f"shape {arr.shape}")
    return arr


def instance(name: str, value: T, cls: type | tuple[type, ...], what: str | None = None) -> T:
    """``value`` must be an instance of ``cls`` (a class or tuple); InputTypeError otherwise."""
    if not isinstance(value, cls):
        if what is None:
            names = [c.__name__ for c in (cls if isinstance(cls, tuple) else (cls,))]
            what = "a " + " or a ".join(names)
        fail(name, None, f"be {what}", type(value).__name__, kind=InputTypeError)
    return value


def one_of(name: str, value: T, options: Sequence[object]) -> T:
    """``value`` must be one of ``options`` (strings or numbers); returns it."""
    ok = isinstance(value, (str, int, float)) and not isinstance(value, bool) and any(
        type(value) is type(o) and value == o for o in options)
    if not ok:
        listed = ", ".join(repr(o) for o in options[:-1]) + f" or {options[-1]!r}" if len(options) > 1 \
            else repr(options[0])
        fail(name, None, f"be {listed}", repr(value) if isinstance(value, (str, int, float)) else describe(value))
    return value


def member(name: str, value: T, options: Iterable[Any], what: str | None = None,
           note: str = "") -> T:
    """``value`` must be one of ``options`` (a tuple, list, set or the keys of a dict); returns it.

    The message is ``"{name} must be one of {what}{note}; got {value!r}"``, ``what`` defaulting to
    ``tuple(options)``. Unlike :func:`one_of`, the test is ``value in options`` (a NumPy string
    matches), and an unhashable or array value is refused with the same message.

    >>> member("case", "didactic", ("didactic", "commercial"))
    'didactic'
    >>> member("case", "big", ("didactic", "commercial"))
    Traceback (most recent call last):
    ...
    ValueError: case must be one of ('didactic', 'commercial'); got 'big'
    """
    v: Any = value
    try:
        ok = not isinstance(v, (bool, np.bool_)) and bool(v in options)
    except (TypeError, ValueError):          # unhashable (a list against a dict) or an array
        ok = False
    if not ok:
        listed = repr(tuple(options)) if what is None else what
        fail(name, None, f"be one of {listed}{note}", repr(v) if np.ndim(v) == 0 else describe(v))
    return value


def one_speed(name: str, value: Any, unit: str = "rad/s") -> float:
    """A single speed or frequency [rad/s]: finite, >= 0, <= :data:`MAX_SPEED`; a one-element array
    is accepted. Returns float.

    >>> one_speed("spin", [300.0])
    300.0
    >>> one_speed("spin", [1.0, 2.0])
    Traceback (most recent call last):
    ...
    ValueError: spin [rad/s] must be a single speed; got 2 values
    """
    v = grid(name, value, unit)
    if v.size != 1:
        fail(name, unit, "be a single speed", f"{v.size} values")
    return float(v[0])


def sequence(name: str, value: Any, what: str) -> tuple[Any, ...]:
    """A list or tuple (or other non-string iterable) -> tuple; InputTypeError otherwise."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
        fail(name, None, f"be a sequence of {what}", type(value).__name__, kind=InputTypeError)
    return tuple(value)


def callable_(name: str, value: T) -> T:
    """``value`` must be callable."""
    if not callable(value):
        fail(name, None, "be callable", type(value).__name__, kind=InputTypeError)
    return value


# ====================================================================== files
def csv_file(path: str | Path, name: str = "path") -> Path:
    """``path`` as a Path, checked to name an existing file (what :func:`csv_table` checks first)."""
    if not isinstance(path, (str, Path)) and not hasattr(path, "__fspath__"):
        fail(name, None, "be a path to a CSV file", type(path).__name__, kind=InputTypeError)
    p = Path(path)
    if not p.is_file():
        fail(name, None, "be an existing CSV file", repr(str(p)))
    return p


def csv_table(path: str | Path, columns: Sequence[str], name: str = "path", key: str | None = None,
              numeric: Sequence[str] = ()) -> Any:
    """Read a CSV data table with pandas and check it: the file exists, it has the ``columns``,
    at least one data row, no duplicated ``key`` and finite numbers in the ``numeric`` columns.
    Returns the DataFrame."""
    import pandas as pd

    p = csv_file(path, name)
    try:
        # key column as text: a numeric name ("123") stays the string "123", not a NumPy integer
        df = pd.read_csv(p, dtype={key: str} if key is not None else None)
        import csv
        with open(p, newline="", encoding="utf-8") as fh:
            header = next(csv.reader(fh), [])
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        fail(name, None, f"be a readable CSV file with the columns {list(columns)}",
             f"{repr(str(p))} ({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''})")
    twice = sorted({c.strip() for c in header if [h.strip() for h in header].count(c.strip()) > 1})
    if twice:      # pandas would rename the second copy ("x.1") and read only the first
        fail(name, None, "be a CSV file with each column once", f"{repr(str(p))} with the column(s) {twice} twice")
    missing = [c for c in columns if c not in df.columns]
    if missing:
        fail(name, None, f"be a CSV file with the columns {list(columns)}", f"{repr(str(p))} without {missing}")
    if len(df) == 0:
        fail(name, None, "be a CSV file with at least one data row", f"{repr(str(p))} (header only)")
    if key is not None:
        dup = df[key][df[key].duplicated()]
        if len(dup):
            fail(name, None, f"be a CSV file with one row per {key}", f"{repr(str(p))} with {key} "
                                                                        f"{dup.iloc[0]!r} twice")
        if df[key].isna().any():
            fail(name, None, f"be a CSV file with a {key} on every row", f"{repr(str(p))} with an empty {key}")
    for c in numeric:
        vals = pd.to_numeric(df[c], errors="coerce")
        bad = ~np.isfinite(vals.to_numpy(dtype=float))
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            fail(name, None, f"be a CSV file with finite numbers in column {c!r}",
                 f"{_num(df[c].iloc[i])} in data row {i + 1} of {repr(str(p))}")
    return df
