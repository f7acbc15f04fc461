"""The workbook as a static HTML book: ``python -m rotorlib.book [--out DIR]``.

Every ``notebooks/NN_*.ipynb`` becomes a chapter, in the order of the table of
``notebooks/00_index.ipynb`` (notebooks it does not list follow, by number), executed by myst-nb with
its outputs, figures, tables and equations; the README's results table and ``data/README.md`` are
pages, and the API reference is generated from the docstrings (numpydoc). The configuration is
``docs/conf.py`` (Sphinx, myst-nb, sphinx-book-theme); MathJax, fonts and theme assets are copied into
the build, so the folder reads in a browser with no network and can be served by any static host.

Executed notebooks are kept in a jupyter-cache (default ``build/book-cache/``, git-ignored) keyed by
the notebook's content: an unchanged notebook is not run again.

This module needs the repository (its ``notebooks/``, ``docs/`` and ``data/``), not only the package.

Notebook: 00_index.ipynb (the map the book follows)
"""
import argparse
import filecmp
import importlib
import json
import pkgutil
import re
import shutil
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "build" / "book"
DEFAULT_CACHE = ROOT / "build" / "book-cache"
_NOTEBOOK_RE = re.compile(r"^\d\d_\w+\.ipynb$")
_LINK_RE = re.compile(r"\((\d\d_\w+\.ipynb)\)")
#: book pages of docs/ (executed MyST notebooks) placed right after a chapter in the table of contents
COMPANIONS = {"notebooks/10_explorer": ["explorer_stills"]}


def notebook_order(notebooks_dir):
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


def results_page(readme_text):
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
        raise ValueError("readme_text: README.md has no '## Results' section (the book's results page)")
    intro = "From the repository's README.md.\n\n"
    return "# Results\n\n" + intro + m.group(1).strip() + "\n"


def api_modules(package="rotorlib"):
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


def api_pages(package="rotorlib"):
    """The API reference as markdown pages: an index with the package's ``__all__`` and one
    page per module (autodoc with numpydoc).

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
    pages["api/index.md"] = (
        "# API reference\n\n"
        f"Generated from the docstrings of `{package}` (NumPy style; SI units throughout). "
        f"Every name of `{package}.__all__` is importable as `{package}.<name>`; its documentation is "
        "on the page of the module that defines it.\n\n"
        "```{eval-rst}\n"
        f".. automodule:: {package}\n   :no-members:\n\n"
        f".. autosummary::\n   :nosignatures:\n\n{table}\n```\n\n"
        f"```{{toctree}}\n:maxdepth: 1\n:caption: Modules\n\n{toc}\n```\n")
    for mod in mods[1:]:
        pages[f"api/{mod}.md"] = (f"# `{mod}`\n\n```{{eval-rst}}\n.. automodule:: {mod}\n"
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


def stage(root, src):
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
            raise ValueError(f"root: {root} has no {folder}/ folder (the book is built from the repository)")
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


def build(out=DEFAULT_OUT, cache=DEFAULT_CACHE, root=ROOT, quiet=True):
    """Build the book: stage the sources, execute what changed (cache), write HTML to ``out``.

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

    Returns
    -------
    dict
        ``index`` (path of index.html), ``seconds`` (wall time [s]), ``warnings`` (count).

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
    from sphinx.application import Sphinx
    from sphinx.util.docutils import docutils_namespace

    t0 = time.perf_counter()
    out, cache, root = Path(out).resolve(), Path(cache).resolve(), Path(root).resolve()
    src = cache / "src"
    stage(root, src)
    overrides = {"nb_execution_cache_path": str(cache / "jupyter_cache")}
    warnings = _Counter()
    with docutils_namespace():
        app = Sphinx(str(src), str(root / "docs"), str(out), str(cache / "doctrees"), "html",
                     confoverrides=overrides, status=None if quiet else sys.stdout, warning=warnings,
                     freshenv=False, keep_going=True)
        app.build()
    if app.statuscode:
        raise RuntimeError(f"the book's build failed (Sphinx status {app.statuscode}); warnings:\n"
                           + "".join(warnings.lines[-20:]))
    return {"index": out / "index.html", "seconds": time.perf_counter() - t0, "warnings": len(warnings.lines),
            "warning_lines": list(warnings.lines)}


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


def main(argv=None):
    """Command line: ``python -m rotorlib.book [--out DIR] [--cache DIR] [--verbose]``.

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
    ap.add_argument("--verbose", action="store_true", help="Sphinx's progress messages")
    args = ap.parse_args(argv)
    res = build(args.out, args.cache, quiet=not args.verbose)
    size = sum(p.stat().st_size for p in Path(args.out).rglob("*") if p.is_file())
    print(f"book: {res['index']} ({size / 1e6:.1f} MB, {res['seconds']:.0f} s, {res['warnings']} warnings)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
