"""The explorer's in-browser latency, as measured by ``tests/test_browser.py``.

The browser test drives notebook 10 in JupyterLab (headless Chromium, Playwright) and writes
``browser-latency.json`` into ``$ROTORLIB_BENCH_DIR`` (default: the current directory): per
rotor and control, the median time [ms] from the input event (key press on a slider, Enter in
a text box, a menu choice) to the updated plot pixels in the page, and the number of moves.
This module reads and formats that file; ``python -m rotorlib.bench`` prints it. The file is
generated (git-ignored, never committed): every table made from it says where and when it was
measured, and whether that is the machine reading it (:func:`provenance`).

File layout (``schema`` 1)::

    {"schema": 1, "target_ms": 100, "browser": "...", "jupyterlab": "...", "machine": "...",
     "host": "...", "created": "ISO time", "wall_s": {"lab_run_all": s, "dashboard_open": s, ...},
     "latency_ms": {"didactic": {"h1": {"median_ms": ..., "max_ms": ..., "moves": n}, ...,
                                 "typed (h1, h2, m, T)": {...}},
                    "commercial": {...}, "voila": {"h1": {...}, "material": {...}}}}

Notebook: 10_explorer.ipynb
"""
import json
import os
import pathlib
import platform

from ... import checks

FILE_NAME = "browser-latency.json"  #: written by tests/test_browser.py
TARGET_MS = 100.0  #: ms, goal for the median latency of every control (notebook 10, section 5)


def this_machine():
    """The machine description the latency file records: architecture, CPU count, OS and kernel release.

    Examples
    --------
    >>> f"{os.cpu_count()} CPUs" in this_machine()
    True

    Notebook: 10_explorer.ipynb
    """
    return f"{platform.machine()}, {os.cpu_count()} CPUs, {platform.system()} {platform.release()}"


def provenance(data, now=None):
    """Where and when a latency file was measured, against the machine and time reading it.

    Parameters
    ----------
    data : dict
        A latency file (:func:`read_browser_latency`).
    now : datetime.datetime, optional
        The reading time (default: now, UTC).

    Returns
    -------
    dict
        ``created`` (ISO time or None), ``age_h`` (hours between ``created`` and ``now``, None if
        unknown), ``machine`` and ``host`` as recorded (None if not), ``same_machine`` (True only when
        both the recorded machine and host equal this one's), ``rows`` and ``over_target`` (number of
        medians above the file's target), ``target_ms``.

    Examples
    --------
    >>> import datetime
    >>> d = {"schema": 1, "target_ms": 100.0, "created": "2026-12-15T15:25:47+0000", "machine": "other", "host": "h",
    ...      "latency_ms": {"didactic": {"h1": {"median_ms": 95.7, "moves": 6}, "T": {"median_ms": 120.0, "moves": 6}}}}
    >>> p = provenance(d, now=datetime.datetime(2026, 12, 16, 15, 25, 47, tzinfo=datetime.timezone.utc))
    >>> p["age_h"], p["same_machine"], p["over_target"], p["rows"]
    (24.0, False, 1, 2)

    Notebook: 10_explorer.ipynb
    """
    import datetime
    target = float(data.get("target_ms", TARGET_MS))
    medians = [v["median_ms"] for controls in data["latency_ms"].values() for v in controls.values()]
    created, age = data.get("created"), None
    if created:
        try:
            t = datetime.datetime.strptime(created, "%Y-%m-%dT%H:%M:%S%z")
        except ValueError:
            t = None
        if t is not None:
            now = now or datetime.datetime.now(datetime.timezone.utc)
            age = round((now - t).total_seconds() / 3600.0, 2)
    machine, host = data.get("machine"), data.get("host")
    return {"created": created, "age_h": age, "machine": machine, "host": host,
            "same_machine": bool(machine == this_machine() and host is not None and host == platform.node()),
            "rows": len(medians), "over_target": sum(m > target for m in medians), "target_ms": target}


def provenance_text(data, now=None):
    """One sentence: who measured the file, where and when, and whether here (:func:`provenance`).

    Examples
    --------
    >>> d = {"schema": 1, "created": None, "latency_ms": {"voila": {"h1": {"median_ms": 50.0, "moves": 2}}}}
    >>> for part in provenance_text(d).split("; "):
    ...     print(part)
    Measured by tests/test_browser.py at an unrecorded time on an unrecorded machine -- not known to be this machine
    0 of 1 medians over the 100 ms target.

    Notebook: 10_explorer.ipynb
    """
    p = provenance(data, now)
    when = "at an unrecorded time" if not p["created"] else (
        f"at {p['created']}" + (f" ({_age(p['age_h'])} before this reading)" if p["age_h"] is not None else ""))
    where = f"on {p['machine']}" + (f" (host {p['host']})" if p["host"] else "") if p["machine"] else \
        "on an unrecorded machine"
    here = ("this machine" if p["same_machine"] else
            f"not known to be this machine{f' ({this_machine()}, host {platform.node()})' if p['machine'] else ''}")
    return (f"Measured by tests/test_browser.py {when} {where} -- {here}; {p['over_target']} of {p['rows']} medians "
            f"over the {p['target_ms']:g} ms target.")


def _age(hours):
    if hours < 1:
        return f"{60 * hours:.0f} min"
    if hours < 48:
        return f"{hours:.1f} h"
    return f"{hours / 24:.1f} days"


def latency_path(directory=None):
    """Path of the latency file: ``directory``, else ``$ROTORLIB_BENCH_DIR``, else the current directory.

    Notebook: 10_explorer.ipynb
    """
    d = directory if directory is not None else os.environ.get("ROTORLIB_BENCH_DIR", ".")
    return pathlib.Path(d) / FILE_NAME


def find_latency_file():
    """The latency file a reader most likely means, or None: in ``$ROTORLIB_BENCH_DIR``, else the
    current directory, else its parent (a notebook runs in notebooks/, the test in the repository root).

    Notebook: 10_explorer.ipynb
    """
    env = os.environ.get("ROTORLIB_BENCH_DIR")
    dirs = [pathlib.Path(env)] if env else [pathlib.Path.cwd(), pathlib.Path.cwd().parent]
    for d in dirs:
        if (d / FILE_NAME).is_file():
            return d / FILE_NAME
    return None


def read_browser_latency(path=None):
    """The latency file as a dict (see the module docstring); ValueError if it is missing or malformed.

    Parameters
    ----------
    path : str or Path, optional
        The file, or a directory holding it (default :func:`latency_path`).

    Notebook: 10_explorer.ipynb
    """
    p = latency_path() if path is None else pathlib.Path(path)
    if p.is_dir():
        p = p / FILE_NAME
    if not p.exists():
        checks.fail("path", None, f"name an existing {FILE_NAME} (written by `pytest -m browser`)", repr(str(p)))
    try:
        data, bad = json.loads(p.read_text()), None
    except json.JSONDecodeError as e:
        data, bad = None, str(e)
    if bad is not None:
        checks.fail("path", None, "be a valid JSON file", f"{str(p)!r}, which is not valid JSON ({bad})")
    if not isinstance(data, dict) or data.get("schema") != 1 or not isinstance(data.get("latency_ms"), dict):
        checks.fail("path", None, "hold a schema-1 browser latency file (keys 'schema', 'latency_ms')", repr(str(p)))
    return data


def format_browser_latency(path=None, markdown=False):
    """The in-browser latency table as text: one row per rotor and control, median [ms], max [ms],
    number of moves, and whether the median meets the target.

    Parameters
    ----------
    path : str or Path, optional
        The file or its directory (default :func:`latency_path`).
    markdown : bool
        A Markdown table (notebook) instead of aligned plain text (terminal).

    Returns
    -------
    str

    Notebook: 10_explorer.ipynb
    """
    data = read_browser_latency(path)
    target = float(data.get("target_ms", TARGET_MS))
    head = ("rotor", "control", "median [ms]", "max [ms]", "moves", f"median <= {target:g} ms")
    rows = []
    for rotor, controls in data["latency_ms"].items():
        for control, v in controls.items():
            rows.append((rotor, control, f"{v['median_ms']:.0f}", f"{v.get('max_ms', float('nan')):.0f}",
                         str(v["moves"]), "yes" if v["median_ms"] <= target else "NO"))
    where = ", ".join(str(data[k]) for k in ("browser", "jupyterlab") if data.get(k))
    note = (provenance_text(data) + " Latency: input event (key press, Enter, menu choice) to the updated plot "
            f"pixels in the page, headless Chromium ({where or 'browser not recorded'}).")
    wall = data.get("wall_s") or {}
    if wall:
        note += " Test wall time [s]: " + ", ".join(f"{k} {v:g}" for k, v in wall.items()) + "."
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return note + "\n\n" + "\n".join(lines)
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:{'<' if i < 2 else '>'}{w}}}" for i, w in enumerate(widths))
    return "\n".join([note, fmt.format(*head)] + [fmt.format(*r) for r in rows])
