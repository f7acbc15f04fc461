"""The explorer's in-browser latency, as measured by ``tests/test_browser.py``.

The browser test drives notebook 10 in JupyterLab (headless Chromium, Playwright) and writes
``browser-latency.json`` into ``$ROTORLIB_BENCH_DIR`` (default: the current directory): per
rotor and control, the median time [ms] from the input event (key press on a slider, Enter in
a text box, a menu choice) to the updated plot pixels in the page, and the number of moves.
This module reads and formats that file; ``python -m rotorlib.bench`` prints it.

File layout (``schema`` 1)::

    {"schema": 1, "target_ms": 100, "browser": "...", "jupyterlab": "...", "machine": "...",
     "created": "ISO time", "wall_s": {"lab": s, "voila": s},
     "latency_ms": {"didactic": {"h1": {"median_ms": ..., "max_ms": ..., "moves": n}, ...,
                                 "typed (h1, h2, m, T)": {...}},
                    "commercial": {...}, "voila": {"h1": {...}, "material": {...}}}}

Notebook: 10_explorer.ipynb
"""
import json
import os
import pathlib

FILE_NAME = "browser-latency.json"  #: written by tests/test_browser.py
TARGET_MS = 100.0  #: ms, goal for the median latency of every control (issue 11)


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
        raise ValueError(f"path must name an existing {FILE_NAME} (written by `pytest -m browser`); got {str(p)!r}")
    try:
        data = json.loads(p.read_text())
    except json.JSONDecodeError as e:
        raise ValueError(f"path {str(p)!r} is not valid JSON: {e}") from None
    if not isinstance(data, dict) or data.get("schema") != 1 or not isinstance(data.get("latency_ms"), dict):
        raise ValueError(f"path {str(p)!r} must hold a schema-1 browser latency file (keys 'schema', 'latency_ms')")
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
    where = ", ".join(str(data[k]) for k in ("browser", "jupyterlab", "machine", "created") if data.get(k))
    note = ("Latency: input event (key press, Enter, menu choice) to the updated plot pixels in the page, "
            f"headless Chromium driven by tests/test_browser.py ({where}).")
    wall = data.get("wall_s") or {}
    if wall:
        note += " Test wall time [s]: " + ", ".join(f"{k} {v:g}" for k, v in wall.items()) + "."
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return "\n".join(lines) + "\n\n" + note
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:{'<' if i < 2 else '>'}{w}}}" for i, w in enumerate(widths))
    return "\n".join([note, fmt.format(*head)] + [fmt.format(*r) for r in rows])


def main():
    """Print the table (or a one-line note when no file has been written yet)."""
    try:
        print(format_browser_latency())
    except ValueError as e:
        print(f"browser latency: not measured ({e})")


if __name__ == "__main__":
    main()
