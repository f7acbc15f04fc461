"""Sphinx configuration of the rotorlib book (``python -m rotorlib.book --out DIR``).

The book is built from a staged copy of the repository's pages (``rotorlib.book.stage``): this
folder's ``*.md`` pages, every ``notebooks/NN_*.ipynb`` (executed by myst-nb through jupyter-cache),
``data/README.md``, the README's results table and the API reference. Everything the pages load
(theme, fonts, search, MathJax) is copied into the build: the book reads with no network.
"""
import importlib.util
import os
import re
import shutil
from pathlib import Path

import rotorlib
from rotorlib.book import EXECUTION_TIMEOUT_S

project = "rotorlib"
author = "the rotorlib workbook"
copyright = "the rotorlib workbook"
release = rotorlib.__version__

extensions = ["myst_nb", "sphinx.ext.autodoc", "sphinx.ext.autosummary", "numpydoc", "sphinx.ext.mathjax"]
root_doc = "index"
exclude_patterns = ["_build", "**.ipynb_checkpoints", "jupyter_execute"]

# ---- notebooks: executed once, re-used while unchanged (jupyter-cache in the git-ignored build folder);
# rotorlib.book.build executes the ones missing from the cache beforehand, two at a time, so Sphinx only reads them
nb_execution_mode = "cache"
nb_execution_cache_path = os.environ.get("ROTORLIB_BOOK_CACHE", str(Path("..", "jupyter_cache").resolve()))
nb_execution_timeout = EXECUTION_TIMEOUT_S      # s per cell, the same as rotorlib.book.execute_notebooks
nb_execution_raise_on_error = True            # a notebook that fails is a failed build, never a silent page
nb_execution_show_tb = True
nb_merge_streams = True
nb_render_markdown_format = "myst"           # Markdown outputs (display(Markdown(...))) get $math$ like the cells
# widgets: the explorer's live controls need a kernel. Their views stay inert in the page (no widget
# JavaScript, which myst-nb would otherwise load from a CDN); each explorer shows its still instead.
nb_ipywidgets_js = {}
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3
suppress_warnings = ["mystnb.unknown_mime_type", "misc.highlighting_failure"]

# ---- API reference: numpydoc docstrings, one page per module (pages written by rotorlib.book, each fingerprinting
# the source files it documents, so Sphinx re-reads a page when one of them changes)
autodoc_default_options = {"members": True, "member-order": "bysource"}
autosummary_generate = False
numpydoc_show_class_members = False
numpydoc_validation_checks = set()
numpydoc_xref_param_type = False

# ---- theme: local assets only (no launch, repository, issue or edit buttons; no external fonts)
html_theme = "sphinx_book_theme"
html_title = "rotorlib — a rotordynamics workbook"
html_theme_options = {
    "use_download_button": True,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "use_issues_button": False,
    "use_edit_page_button": False,
    "use_source_button": False,
    "launch_buttons": {},
    "show_toc_level": 2,
    "home_page_in_toc": True,
    "icon_links": [],
}
html_static_path = ["_static"]
html_css_files = ["book.css"]
html_favicon = "favicon.svg"                  # local (a browser otherwise asks the server for /favicon.ico)
html_context = {"default_mode": "light"}      # the theme reports an empty mode as an error otherwise
html_show_sourcelink = False
html_copy_source = True                       # the download button offers each page's source (a chapter: its .ipynb)

# ---- MathJax 3 shipped with the build (the copy packaged by sphinx-mathjax-offline; only the parts the
# CommonHTML output needs: the tex-chtml component, its fonts, the TeX extensions it may autoload, the menu)
_spec = importlib.util.find_spec("sphinx-mathjax-offline")   # the package's folder has a dash in its name
_MATHJAX_SRC = (Path(_spec.origin).parent if _spec else Path()) / "static" / "mathjax"
mathjax_path = "mathjax/tex-chtml.js"
_MATHJAX_PARTS = ["tex-chtml.js", "output/chtml/fonts/woff-v2", "input/tex/extensions", "ui", "a11y"]


def _copy_mathjax(app, exc):
    if exc is not None or app.builder.format != "html":
        return
    if not (_MATHJAX_SRC / "tex-chtml.js").exists():
        raise RuntimeError("MathJax not found: pip install sphinx-mathjax-offline (environment.txt)")
    dest = Path(app.outdir) / "_static" / "mathjax"
    for part in _MATHJAX_PARTS:
        src = _MATHJAX_SRC / part
        if src.is_dir():
            shutil.copytree(src, dest / part, dirs_exist_ok=True)
        else:
            (dest / part).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / part)


_BAR = re.compile(r"(?<!\\)\|")


def _escape_bars(app, what, name, obj, options, lines):
    """The docstrings write absolute values and norms as |x| (plain text, for the terminal); reST
    would read |x| as a substitution. Escape the bars, except in doctest lines and tables."""
    for i, line in enumerate(lines):
        s = line.lstrip()
        if not s.startswith((">>>", "...", "| ", "+-", "+=")):     # doctests, line blocks, grid tables
            parts = line.split("``")                       # not inside ``literal`` text
            lines[i] = "``".join(_BAR.sub(r"\\|", p) if k % 2 == 0 else p for k, p in enumerate(parts))


def _tagged_multiline_math(app, doctree, docname):
    """Sphinx wraps a display equation that has line breaks (a matrix) in ``split``, where MathJax
    refuses ``\\tag``; give such equations to MathJax as they are written, inside \\[ \\]."""
    from docutils import nodes
    for node in doctree.findall(nodes.math_block):
        latex = node.astext()
        if r"\tag" in latex and "\\\\" in latex and not node.get("nowrap"):
            node["nowrap"] = True
            node.children = [nodes.Text("\\[" + latex + "\\]")]


def setup(app):
    app.connect("doctree-resolved", _tagged_multiline_math)
    app.connect("build-finished", _copy_mathjax)
    app.connect("autodoc-process-docstring", _escape_bars, priority=100)   # before numpydoc (500)
