"""The workbook as a static HTML book: ``python -m rotorlib.book [--out DIR]``.

Every ``notebooks/NN_*.ipynb`` becomes a chapter, in the order of the table of
``notebooks/00_index.ipynb`` (notebooks it does not list follow, by number), executed by myst-nb with
its outputs, figures, tables and equations; the README's results table and ``data/README.md`` are
pages, and the API reference is generated from the docstrings (numpydoc). The configuration is
``docs/conf.py`` (Sphinx, myst-nb, sphinx-book-theme); MathJax, fonts and theme assets are copied into
the build, so the folder reads in a browser with no network and can be served by any static host.

Executed notebooks are kept in a jupyter-cache (default ``build/book-cache/``, git-ignored) keyed by
the notebook's content: an unchanged notebook is not run again. The notebooks that are not in the cache
are executed before Sphinx starts, several at a time (:func:`execute_notebooks`, one kernel per worker,
by default one worker per core up to two); Sphinx then reads every chapter from the cache.

This module needs the repository (its ``notebooks/``, ``docs/`` and ``data/``), not only the package.

Notebook: 00_index.ipynb (the map the book follows)
"""
from __future__ import annotations

import argparse
import concurrent.futures
import filecmp
import hashlib
import importlib
import inspect
import json
import multiprocessing
import os
import pkgutil
import re
import shutil
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from rotorlib import checks

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "build" / "book"
DEFAULT_CACHE = ROOT / "build" / "book-cache"
_NOTEBOOK_RE = re.compile(r"^\d\d_\w+\.ipynb$")
_LINK_RE = re.compile(r"\((\d\d_\w+\.ipynb)\)")
#: book pages of docs/ (executed MyST notebooks) placed right after a chapter in the table of contents
COMPANIONS = {"notebooks/10_explorer": ["explorer_stills"]}
#: s, per cell: a cell that produces no output for this long fails the build (docs/conf.py uses the same)
EXECUTION_TIMEOUT_S = 600
#: default number of notebooks executed at a time (one kernel each): one per core, at most two
DEFAULT_WORKERS = max(1, min(2, os.cpu_count() or 1))
_TIMES_FILE = "execution-times.json"     # in the cache folder: the last execution time of each notebook


def notebook_order(notebooks_dir: str | Path) -> list[Path]:
    """The book's chapters: every ``NN_*.ipynb`` of a folder, in the order of 00_index's table.

    The order is that of the first link to each notebook in the markdown cell of
    ``00_index.ipynb`` that holds the table (``| Notebook | ...``); notebooks that exist but are
    not listed there follow in the order of their names; listed notebooks that do not exist are
    left out.

    Parameters
    ----------
    notebooks_dir : str or pathlib.Path
        The folder of the notebooks (``notebooks/``).

    Returns
    -------
    list of pathlib.Path
        The notebook files, 00_index first when it exists.

    Notebook: 00_index.ipynb

    Examples
    --------
    >>> [p.name for p in notebook_order(ROOT / "notebooks")][:3]
    ['00_index.ipynb', '01_viscoelastic_material.ipynb', '02_timoshenko_element.ipynb']
    """
    folder = Path(notebooks_dir)
    present = {p.name: p for p in folder.glob("[0-9][0-9]_*.ipynb") if _NOTEBOOK_RE.match(p.name)}
    listed = []
    index = folder / "00_index.ipynb"
    if index.exists():
        cells = json.loads(index.read_text(encoding="utf-8"))["cells"]
        table = next(("".join(c["source"]) for c in cells if c["cell_type"] == "markdown"
                      and "| Notebook |" in "".join(c["source"])), "")
        for name in ["00_index.ipynb"] + _LINK_RE.findall(table):
            if name in present and name not in listed:
                listed.append(name)
    rest = sorted(set(present) - set(listed))
    return [present[n] for n in listed + rest]


def results_page(readme_text: str) -> str:
    """The page "Results": the README's ``## Results`` section (its table and notes), verbatim.

    Parameters
    ----------
    readme_text : str
        The text of README.md.

    Returns
    -------
    str
        A markdown page titled "Results".

    Raises
    ------
    ValueError
        If the README has no ``## Results`` section.

    Notebook: 00_index.ipynb (the README's table, checked against the model by tests/test_readme.py)

    Examples
    --------
    >>> page = results_page("# T\\n\\n## Results\\n\\n| a | b |\\n|---|---|\\n| 1 | 2 |\\n\\n## Next\\n")
    >>> page.splitlines()[0], "| 1 | 2 |" in page, "Next" in page
    ('# Results', True, False)
    """
    m = re.search(r"^## Results[ \t]*\n(.*?)(?=^## |\Z)", readme_text, flags=re.M | re.S)
    if m is None:
        checks.error("readme_text: README.md has no '## Results' section (the book's results page)")
    intro = "From the repository's README.md.\n\n"
    return "# Results\n\n" + intro + m.group(1).strip() + "\n"


def api_modules(package: str = "rotorlib") -> list[str]:
    """The public modules of a package, for the API reference (names starting with ``_`` left out).

    Parameters
    ----------
    package : str, optional
        The package's import name.

    Returns
    -------
    list of str
        Dotted module names, the package first, then sorted.

    Notebook: 00_index.ipynb (the API reference of the book)

    Examples
    --------
    >>> mods = api_modules()
    >>> mods[0], "rotorlib.response" in mods, "rotorlib.paper.__main__" in mods
    ('rotorlib', True, False)
    """
    pkg = importlib.import_module(package)
    names = [package]
    for info in pkgutil.walk_packages(pkg.__path__, prefix=package + "."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return [names[0]] + sorted(names[1:])


def _docstring_sources(modname, package):
    """The source files a module's API page shows docstrings from: the module's own file and those of
    the package's classes its classes inherit from (inherited docstrings)."""
    mod = importlib.import_module(modname)
    files = {inspect.getsourcefile(mod)}
    for obj in list(vars(mod).values()):
        if inspect.isclass(obj) and obj.__module__ == modname:
            for base in obj.__mro__[1:]:
                if (base.__module__ or "").split(".")[0] == package:
                    files.add(inspect.getsourcefile(base))
    return sorted(f for f in files if f)


def _fingerprint(files):
    """A MyST comment line's text: the sha256 of the files' contents (an API page changes, and Sphinx
    re-reads it, exactly when a docstring it shows may have changed)."""
    h = hashlib.sha256()
    for f in files:
        h.update(Path(f).read_bytes())
    return f"docstrings from {len(files)} file(s), sha256 {h.hexdigest()[:16]}"


def api_pages(package: str = "rotorlib") -> dict[str, str]:
    """The API reference as markdown pages: an index with the package's ``__all__`` and one
    page per module (autodoc with numpydoc). Each page's first line, a MyST comment, fingerprints the
    source files whose docstrings it shows, so a page changes (and Sphinx re-reads it) only when one
    of them does.

    Parameters
    ----------
    package : str, optional
        The package's import name.

    Returns
    -------
    dict
        ``{relative file name: markdown text}``, ``api/index.md`` included.

    Notebook: 00_index.ipynb (the API reference of the book)

    Examples
    --------
    >>> pages = api_pages()
    >>> "api/index.md" in pages and "api/rotorlib.response.md" in pages
    True
    >>> ".. automodule:: rotorlib.response" in pages["api/rotorlib.response.md"]
    True
    >>> pages["api/rotorlib.response.md"].splitlines()[0].startswith("% docstrings from")
    True
    """
    pkg = importlib.import_module(package)
    mods = api_modules(package)
    exported = []
    for name in getattr(pkg, "__all__", []):
        obj = getattr(pkg, name)
        home = getattr(obj, "__module__", None)
        if home and home.startswith(package + ".") and hasattr(importlib.import_module(home), name) \
                and callable(obj):
            exported.append(f"{home[len(package) + 1:]}.{name}")      # relative to the current module
    pages = {}
    toc = "\n".join(mods[1:])
    table = "\n".join(f"   ~{n}" for n in exported)
    every = sorted({f for m in mods for f in _docstring_sources(m, package)})
    pages["api/index.md"] = (
        f"% {_fingerprint(every)}\n"
        "# API reference\n\n"
        f"Generated from the docstrings of `{package}` (NumPy style; SI units throughout). "
        f"Every name of `{package}.__all__` is importable as `{package}.<name>`; its documentation is "
        "on the page of the module that defines it.\n\n"
        "```{eval-rst}\n"
        f".. automodule:: {package}\n   :no-members:\n\n"
        f".. autosummary::\n   :nosignatures:\n\n{table}\n```\n\n"
        f"```{{toctree}}\n:maxdepth: 1\n:caption: Modules\n\n{toc}\n```\n")
    for mod in mods[1:]:
        pages[f"api/{mod}.md"] = (f"% {_fingerprint(_docstring_sources(mod, package))}\n"
                                  f"# `{mod}`\n\n```{{eval-rst}}\n.. automodule:: {mod}\n"
                                  f"   :members:\n   :show-inheritance:\n```\n")
    return pages


def _write(path, text):
    """Write a file only when its content changes (Sphinx then re-reads only what changed)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _copy(src, dest):
    dest.parent.mkdir(parents=True, exist_ok=True)
    if not dest.exists() or not filecmp.cmp(src, dest, shallow=False):
        shutil.copy2(src, dest)


def stage(root: str | Path, src: str | Path) -> list[str]:
    """Lay out the book's source folder: ``docs/*.md``, the notebooks in chapter order, data/README.md,
    the results page and the API pages (the repository's relative links keep working).

    Parameters
    ----------
    root : str or pathlib.Path
        The repository (with ``docs/``, ``notebooks/``, ``data/`` and ``README.md``).
    src : str or pathlib.Path
        The folder to fill (created; files no longer in the book are removed from it).

    Returns
    -------
    list of str
        The chapters' document names (``notebooks/00_index`` ...), in order.

    Notebook: 00_index.ipynb

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     chapters = stage(ROOT, d)
    ...     (Path(d) / "index.md").exists(), (Path(d) / "data" / "README.md").exists()
    (True, True)
    >>> chapters[0]
    'notebooks/00_index'
    """
    root, src = Path(root), Path(src)
    for folder in ("docs", "notebooks", "data"):
        if not (root / folder).is_dir():
            checks.error(f"root: {root} has no {folder}/ folder (the book is built from the repository)")
    wanted = set()
    chapters = [f"notebooks/{p.stem}" for p in notebook_order(root / "notebooks")]
    for p in notebook_order(root / "notebooks"):
        _copy(p, src / "notebooks" / p.name)
        wanted.add(src / "notebooks" / p.name)
    toc = []
    for c in chapters:                       # a book page that accompanies a notebook follows it
        toc += [c] + [page for page in COMPANIONS.get(c, []) if (root / "docs" / f"{page}.md").exists()]
    for p in sorted((root / "docs").glob("*.md")):
        text = p.read_text(encoding="utf-8")
        if p.name == "index.md":
            text = text.replace("%NOTEBOOKS%", "\n".join(toc))
        _write(src / p.name, text)
        wanted.add(src / p.name)
    _copy(root / "data" / "README.md", src / "data" / "README.md")
    wanted.add(src / "data" / "README.md")
    _write(src / "results.md", results_page((root / "README.md").read_text(encoding="utf-8")))
    wanted.add(src / "results.md")
    for name, text in api_pages().items():
        _write(src / name, text)
        wanted.add(src / name)
    for p in list(src.rglob("*")):
        if p.is_file() and p.suffix in (".md", ".ipynb") and p not in wanted:
            p.unlink()
    return chapters


def _read_notebook(path):
    """The notebook as myst-nb reads it: an ``.ipynb`` file, or a MyST markdown notebook (``.md``)."""
    import nbformat
    text = Path(path).read_text(encoding="utf-8")
    if Path(path).suffix == ".ipynb":
        return nbformat.reads(text, as_version=4)
    from myst_nb.core.read import read_myst_markdown_notebook
    return read_myst_markdown_notebook(text, path=str(path))


def book_notebooks(src: str | Path) -> list[Path]:
    """The files of a staged book that myst-nb executes: every ``.ipynb`` and every MyST markdown
    notebook (a ``.md`` page whose top matter says ``file_format: mystnb`` or names a kernel).

    Parameters
    ----------
    src : str or pathlib.Path
        The staged source folder (:func:`stage`).

    Returns
    -------
    list of pathlib.Path
        Sorted.

    Notebook: 00_index.ipynb

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     _ = stage(ROOT, d)
    ...     names = [p.name for p in book_notebooks(d)]
    >>> "00_index.ipynb" in names, "explorer_stills.md" in names, "results.md" in names
    (True, True, False)
    """
    from myst_nb.core.read import is_myst_markdown_notebook
    src = Path(src)
    if not src.is_dir():
        checks.error(f"src: {src} is not a folder (the staged book, rotorlib.book.stage)")
    found = [p for p in src.rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts]
    found += [p for p in src.rglob("*.md") if is_myst_markdown_notebook(p.read_text(encoding="utf-8"))]
    return sorted(found)


def _execute_one(path, timeout):
    """Worker: run one notebook in its own folder, as myst-nb's cache mode does (a fresh kernel);
    returns (executed notebook as JSON text, seconds, traceback text or None)."""
    from ._iri_stand_in import install
    install()          # a spawned worker: nbformat's jsonschema would compile the IRI grammar (~1.5 CPU-s) for nothing
    import nbformat
    from jupyter_cache.executors.utils import single_nb_execution
    nb = _read_notebook(path)
    try:
        res = single_nb_execution(nb, cwd=str(Path(path).parent), timeout=timeout, allow_errors=False,
                                  meta_override=True)
    except Exception as e:             # noqa: BLE001 - a dead kernel, a kernel that does not start: reported by name
        return "", 0.0, f"{type(e).__name__}: {e}"
    return nbformat.writes(res.nb), res.time, res.exc_string


def execute_notebooks(paths: Sequence[str | Path], cache: str | Path, workers: int = DEFAULT_WORKERS,
                      timeout: float = EXECUTION_TIMEOUT_S) -> dict[str, float | None]:
    """Execute the notebooks that a jupyter-cache does not hold yet, ``workers`` at a time, and cache them.

    Each notebook runs in a fresh kernel with its own folder as the working directory (what myst-nb's
    ``nb_execution_mode = "cache"`` does one notebook after the other); the executed copies go into the
    cache under the same key myst-nb looks up (the notebook's code and kernel), so Sphinx afterwards only
    reads them. Notebooks run longest first (their last time in the cache), so the workers finish together.

    Parameters
    ----------
    paths : sequence of str or pathlib.Path
        The notebooks (``.ipynb`` or MyST markdown notebooks), e.g. :func:`book_notebooks`.
    cache : str or pathlib.Path
        The jupyter-cache folder (created if absent).
    workers : int, optional
        Notebooks executed at a time, >= 1 (default: one per core, at most 2).
    timeout : float, optional
        Per cell [s]: a cell silent for longer fails.

    Returns
    -------
    dict
        ``{str(path): seconds}`` for each notebook executed now, ``None`` for one already cached.

    Raises
    ------
    RuntimeError
        If a notebook raises (its name and the traceback's end; nothing of it is cached).

    Notebook: 00_index.ipynb (the book executes every chapter this way)

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     execute_notebooks([], Path(d) / "cache")
    {}
    >>> execute_notebooks([], "cache", workers=0)
    Traceback (most recent call last):
    ...
    ValueError: workers [-] must be an integer >= 1; got 0
    """
    from ._iri_stand_in import install
    install()          # before jupyter-cache imports nbformat (rotorlib._iri_stand_in)
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    workers = checks.integer("workers", workers, low=1)
    timeout = checks.positive_scalar("timeout", timeout, "s")
    paths = [Path(p).resolve() for p in paths]
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        checks.error(f"paths: no such notebook file(s): {missing[:3]}")
    db = get_cache(str(cache))
    done: dict[str, Any] = {}
    todo: list[Path] = []
    for p in paths:
        try:
            db.match_cache_notebook(_read_notebook(p))
            done[str(p)] = None
        except KeyError:
            todo.append(p)
    if not todo:
        return done
    last = {}
    for rec in sorted(db.list_cache_records(), key=lambda r: r.created):     # the latest run of a file wins
        last[rec.uri] = (rec.data or {}).get("execution_seconds", 0.0)
    todo.sort(key=lambda p: -last.get(str(p), p.stat().st_size / 1e6))
    failed = []

    def _store(p, text, seconds, error):
        import nbformat
        if error is not None:
            failed.append(f"{p.name}:\n" + "\n".join(error.strip().splitlines()[-15:]))
            return
        db.cache_notebook_bundle(CacheBundleIn(nbformat.reads(text, as_version=4), str(p),
                                               data={"execution_seconds": seconds}),
                                 check_validity=False, overwrite=True)
        done[str(p)] = seconds

    if workers == 1 or len(todo) == 1:
        for p in todo:
            _store(p, *_execute_one(str(p), timeout))
            if failed:
                break
    else:
        ctx = multiprocessing.get_context("spawn")   # a clean interpreter per worker (no forked Sphinx state)
        with concurrent.futures.ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=ctx) as pool:
            futures = {pool.submit(_execute_one, str(p), timeout): p for p in todo}
            for fut in concurrent.futures.as_completed(futures):
                _store(futures[fut], *fut.result())
                if failed:
                    for f in futures:
                        f.cancel()
                    break
    if failed:
        raise RuntimeError("a notebook of the book failed to execute (nothing of it was cached):\n"
                           + "\n\n".join(failed))
    return done


def build(out: str | Path = DEFAULT_OUT, cache: str | Path = DEFAULT_CACHE, root: str | Path = ROOT,
          quiet: bool = True, workers: int = DEFAULT_WORKERS) -> dict:
    """Build the book: stage the sources, execute what changed (cache, ``workers`` notebooks at a time),
    write HTML to ``out`` (Sphinx reading and writing with ``workers`` processes too).

    Parameters
    ----------
    out : str or pathlib.Path, optional
        The output folder; ``out/index.html`` is the book's first page (default ``build/book``).
    cache : str or pathlib.Path, optional
        Working folder: the staged sources, Sphinx's doctrees and the jupyter-cache of executed
        notebooks (default ``build/book-cache``; keep it to re-use the executed notebooks).
    root : str or pathlib.Path, optional
        The repository.
    quiet : bool, optional
        Only warnings and errors from Sphinx.
    workers : int, optional
        Notebooks executed at a time and Sphinx's processes, >= 1 (default: one per core, at most 2).

    Returns
    -------
    dict
        ``index`` (path of index.html), ``seconds`` (wall time [s]), ``warnings`` (count),
        ``warning_lines``, ``executed`` (``{notebook: seconds}`` of those run now, :func:`execute_notebooks`),
        ``execute_seconds`` and ``sphinx_seconds`` (wall time [s] of the two phases).

    Raises
    ------
    RuntimeError
        If Sphinx fails (a notebook that raises fails the build).

    Notebook: 00_index.ipynb

    Examples
    --------
    >>> callable(build)          # building takes minutes: tests/test_book.py builds it once
    True
    """
    from ._iri_stand_in import install
    install()          # before myst-nb imports nbformat (rotorlib._iri_stand_in); Sphinx's forked workers inherit it
    from sphinx.application import Sphinx
    from sphinx.util.docutils import docutils_namespace

    workers = checks.integer("workers", workers, low=1)
    t0 = time.perf_counter()
    out, cache, root = Path(out).resolve(), Path(cache).resolve(), Path(root).resolve()
    src = cache / "src"
    stage(root, src)
    jcache = cache / "jupyter_cache"
    ran = execute_notebooks(book_notebooks(src), jcache, workers=workers)
    executed = {Path(k).relative_to(src).as_posix(): v for k, v in ran.items() if v is not None}
    t1 = time.perf_counter()
    overrides = {"nb_execution_cache_path": str(jcache)}
    warnings = _Counter()
    with docutils_namespace():
        app = Sphinx(str(src), str(root / "docs"), str(out), str(cache / "doctrees"), "html",
                     confoverrides=overrides, status=None if quiet else sys.stdout,
                     warning=warnings,  # a write()-only counter stands in for a stream
                     freshenv=False, keep_going=True, parallel=workers if workers > 1 else 0)
        app.build()
    if app.statuscode:
        raise RuntimeError(f"the book's build failed (Sphinx status {app.statuscode}); warnings:\n"
                           + "".join(warnings.lines[-20:]))
    t2 = time.perf_counter()
    return {"index": out / "index.html", "seconds": t2 - t0, "warnings": len(warnings.lines),
            "warning_lines": list(warnings.lines), "executed": executed,
            "execute_seconds": t1 - t0, "sphinx_seconds": t2 - t1}


class _Counter:
    """A file-like sink for Sphinx's warnings that also echoes them to stderr."""

    def __init__(self):
        self.lines = []

    def write(self, text):
        if text.strip():
            self.lines.append(text)
        sys.stderr.write(text)

    def flush(self):
        sys.stderr.flush()


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python -m rotorlib.book [--out DIR] [--cache DIR] [--workers N] [--verbose]``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status (0: built).

    Notebook: 00_index.ipynb

    Examples
    --------
    >>> try:
    ...     main(["--help"])
    ... except SystemExit as e:
    ...     print("exit", e.code)         # doctest: +ELLIPSIS
    usage: python -m rotorlib.book ...
    exit 0
    """
    ap = argparse.ArgumentParser(prog="python -m rotorlib.book", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(DEFAULT_OUT), help="output folder, index.html at its top "
                                                            "(default: build/book/)")
    ap.add_argument("--cache", default=str(DEFAULT_CACHE),
                    help="staged sources, doctrees and executed notebooks (default: build/book-cache/)")
    ap.add_argument("--workers", type=int, default=DEFAULT_WORKERS,
                    help=f"notebooks executed at a time, and Sphinx's processes (default: {DEFAULT_WORKERS})")
    ap.add_argument("--verbose", action="store_true", help="Sphinx's progress messages")
    args = ap.parse_args(argv)
    res = build(args.out, args.cache, quiet=not args.verbose, workers=args.workers)
    size = sum(p.stat().st_size for p in Path(args.out).rglob("*") if p.is_file())
    ex = res["executed"]
    print(f"book: {len(ex)} notebooks executed ({sum(ex.values()):.0f} s of kernel time, "
          f"{res['execute_seconds']:.0f} s wall), Sphinx {res['sphinx_seconds']:.0f} s")
    for name, sec in sorted(ex.items(), key=lambda kv: -kv[1]):
        print(f"  {sec:6.1f} s  {name}")
    print(f"book: {res['index']} ({size / 1e6:.1f} MB, {res['seconds']:.0f} s, {res['warnings']} warnings)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
