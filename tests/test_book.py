"""The static HTML book (``python -m rotorlib.book``), read as a person would, offline.

Fast checks (no build): the chapter order follows notebooks/00_index.ipynb and picks up notebooks
it does not list; the results page is the README's section; the staged sources; notebooks executed
two at a time into the cache that myst-nb reads.

The ``book`` tests build the whole book once per session (``rotorlib.book.build``) into a temporary
folder, with the executed notebooks kept in the git-ignored ``build/book-cache/`` (a cold build runs
every notebook, a few minutes; an unchanged notebook is then re-used), serve it from a local HTTP
server on 127.0.0.1 and open every page in headless Chromium (Playwright, Debian's ``chromium``):
no console error, no failed request and no request to any other host, every image with a non-zero
size, every equation typeset by the MathJax copy shipped with the book (no raw TeX left in the
visible text), and every internal link (table of contents included) pointing at an existing page
and anchor. A static check greps every page for external ``http(s)`` asset URLs. Screenshots of a
few pages go to ``$ROTORLIB_BOOK_SHOTS`` (default ``build/book-shots/``).

Without chromium (or playwright) the browser tests skip with one line, except in CI (``CI=true``),
where that fails. The default ``pytest`` leaves the ``book`` tests out (tests/conftest.py): ``pytest -m book``
builds and reads the book, ``ROTORLIB_BOOK_DIR=build/book pytest -m book`` reads one already built
(what ``.ci/run`` does after ``python -m rotorlib.book --out build/book``).
"""
import functools
import http.server
import json
import os
import re
import shutil
import tempfile
import threading
import urllib.parse
from html.parser import HTMLParser
from pathlib import Path

import pytest

from rotorlib import book

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM_ARGS = ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
PAGE_TIMEOUT_MS = 180_000     # one page's load and typesetting (seconds on an idle machine; a loaded one is slower)
SHOTS = {"index.html": "index", "notebooks/04_support_models.html": "derivation",
         "notebooks/09_commercial_rotor.html": "figures", "notebooks/10_explorer.html": "explorer",
         "api/rotorlib.response.html": "api", "notebooks/00_index.html": "assumptions"}


# ------------------------------------------------------------------------------ fast, no build
def _fake_index(folder, listed):
    rows = "\n".join(f"| [{n[:-6]}]({n}) | x | x | x |" for n in listed)
    nb = {"cells": [{"cell_type": "markdown", "metadata": {}, "source": "# 00\n"},
                    {"cell_type": "markdown", "metadata": {},
                     "source": "| Notebook | Paper section | Equations | Figures / tables |\n|---|---|---|---|\n" + rows}],
          "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    (folder / "00_index.ipynb").write_text(json.dumps(nb))


def test_order_follows_the_index_and_keeps_unlisted_notebooks(tmp_path):
    for name in ["01_a.ipynb", "02_b.ipynb", "03_c.ipynb", "16_new.ipynb", "15_run.ipynb", "notes.ipynb",
                 "1_bad.ipynb"]:
        (tmp_path / name).write_text("{}")
    # the index lists 03 before 01, a notebook that does not exist, and not 02, 15, 16
    _fake_index(tmp_path, ["00_index.ipynb", "03_c.ipynb", "01_a.ipynb", "99_gone.ipynb"])
    names = [p.name for p in book.notebook_order(tmp_path)]
    assert names == ["00_index.ipynb", "03_c.ipynb", "01_a.ipynb", "02_b.ipynb", "15_run.ipynb", "16_new.ipynb"]


def test_order_of_the_repository_is_its_index_table():
    names = [p.name for p in book.notebook_order(ROOT / "notebooks")]
    present = sorted(p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    assert sorted(names) == present                        # every notebook is a chapter, once
    index = json.loads((ROOT / "notebooks" / "00_index.ipynb").read_text())
    table = next("".join(c["source"]) for c in index["cells"] if "| Notebook |" in "".join(c["source"]))
    listed = [n for n in re.findall(r"\((\d\d_\w+\.ipynb)\)", table) if n in present]
    assert names[:len(listed)] == list(dict.fromkeys(listed))


def test_results_page_is_the_readme_section():
    readme = (ROOT / "README.md").read_text()
    page = book.results_page(readme)
    rows = [line for line in readme.split("## Results", 1)[1].split("\n## ", 1)[0].splitlines()
            if line.startswith("| `")]
    assert len(rows) > 20 and all(r in page for r in rows)
    with pytest.raises(ValueError, match="Results"):
        book.results_page("# no results here\n")


def test_stage_lays_out_every_page(tmp_path):
    chapters = book.stage(ROOT, tmp_path)
    assert chapters == [f"notebooks/{p.stem}" for p in book.notebook_order(ROOT / "notebooks")]
    index = (tmp_path / "index.md").read_text()
    assert "%NOTEBOOKS%" not in index and all(c in index for c in chapters)
    assert (tmp_path / "results.md").exists() and (tmp_path / "data" / "README.md").exists()
    assert (tmp_path / "api" / "index.md").exists() and (tmp_path / "api" / "rotorlib.system.md").exists()
    (tmp_path / "notebooks" / "77_stale.ipynb").write_text("{}")       # gone from the repository
    book.stage(ROOT, tmp_path)
    assert not (tmp_path / "notebooks" / "77_stale.ipynb").exists()
    with pytest.raises(ValueError, match="root"):
        book.stage(tmp_path / "nowhere", tmp_path / "x")


def _tiny_notebook(path, source):
    nb = {"cells": [{"cell_type": "code", "id": "c0", "metadata": {}, "outputs": [], "execution_count": None,
                     "source": source}],
          "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
          "nbformat": 4, "nbformat_minor": 5}
    path.write_text(json.dumps(nb))
    return path


@pytest.mark.slow
def test_notebooks_execute_in_parallel_into_the_cache_myst_nb_reads(tmp_path):
    """Two notebooks run at the same time (each kernel waits for the other's file: a serial run would time
    out), in their own folder; their outputs are then found by the lookup myst-nb's cache mode makes;
    a second call runs nothing; a notebook that raises fails with its name and is not cached."""
    from jupyter_cache import get_cache
    a = _tiny_notebook(tmp_path / "a.ipynb", "import os, time, pathlib\npathlib.Path('a.flag').touch()\n"
                       "t = time.time()\nwhile not os.path.exists('b.flag') and time.time() - t < 60: time.sleep(0.05)\n"
                       "print('saw b', os.path.exists('b.flag'))")
    b = _tiny_notebook(tmp_path / "b.ipynb", "import os, time, pathlib\npathlib.Path('b.flag').touch()\n"
                       "t = time.time()\nwhile not os.path.exists('a.flag') and time.time() - t < 60: time.sleep(0.05)\n"
                       "print('saw a', os.path.exists('a.flag'))")
    cache = tmp_path / "cache"
    ran = book.execute_notebooks([a, b], cache, workers=2, timeout=120)
    assert set(ran) == {str(a), str(b)} and all(v is not None and v > 0 for v in ran.values()), ran
    db = get_cache(str(cache))
    for path, other in ((a, "b"), (b, "a")):
        _, merged = db.merge_match_into_notebook(book._read_notebook(path))     # what myst-nb calls
        assert merged.cells[0].outputs[0]["text"].strip() == f"saw {other} True"
    assert book.execute_notebooks([a, b], cache, workers=2) == {str(a): None, str(b): None}
    bad = _tiny_notebook(tmp_path / "bad.ipynb", "raise ZeroDivisionError('on purpose')")
    with pytest.raises(RuntimeError, match=r"bad\.ipynb(.|\n)*on purpose"):
        book.execute_notebooks([bad], cache, workers=2)
    with pytest.raises(KeyError):
        db.match_cache_notebook(book._read_notebook(bad))
    with pytest.raises(ValueError, match="paths"):
        book.execute_notebooks([tmp_path / "missing.ipynb"], cache)


# ------------------------------------------------------------------------------ the built book
def _browser():
    ci = os.environ.get("CI", "").lower() == "true"
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        (pytest.fail if ci else pytest.skip)("playwright is not installed (pip install playwright)")
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        (pytest.fail if ci else pytest.skip)("chromium not found: install Debian's chromium (apt-get install chromium)")
    return sync_playwright, path


@pytest.fixture(scope="session")
def built_book():
    """The book, built once per session (executed notebooks re-used from build/book-cache/), or the
    already built book in ``$ROTORLIB_BOOK_DIR`` (e.g. build/book after ``python -m rotorlib.book``)."""
    given = os.environ.get("ROTORLIB_BOOK_DIR")
    if given:
        assert (Path(given) / "index.html").exists(), f"ROTORLIB_BOOK_DIR={given} holds no built book"
        yield Path(given).resolve()
        return
    out = Path(tempfile.mkdtemp(prefix="rotorlib-book-"))
    try:
        res = book.build(out / "html", book.DEFAULT_CACHE)
        yield res["index"].parent
    finally:
        shutil.rmtree(out, ignore_errors=True)


@pytest.fixture(scope="session")
def served(built_book):
    """A local HTTP server on 127.0.0.1 serving the built book; yields its base URL."""
    handler = functools.partial(_QuietHandler, directory=str(built_book))
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    th = threading.Thread(target=srv.serve_forever, daemon=True)
    th.start()
    try:
        yield f"http://127.0.0.1:{srv.server_address[1]}/"
    finally:
        srv.shutdown()
        srv.server_close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class _Assets(HTMLParser):
    """src/href of script, link, img, iframe, source, video and audio tags, and every <a href>."""

    def __init__(self):
        super().__init__()
        self.assets, self.links, self.ids = [], [], set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag in ("script", "img", "iframe", "source", "video", "audio", "embed") and a.get("src"):
            self.assets.append((tag, a["src"]))
        if tag == "link" and a.get("href"):
            self.assets.append((tag, a["href"]))
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])


def _parse(path):
    p = _Assets()
    p.feed(path.read_text(encoding="utf-8", errors="replace"))
    return p


def _pages(root):
    """The book's pages (the theme's template fragments under _static/ are not pages)."""
    return sorted(p for p in root.rglob("*.html") if p.relative_to(root).parts[0] not in ("_static", "_sources"))


@pytest.mark.book
def test_book_has_every_chapter_and_no_external_asset(built_book):
    chapters = book.notebook_order(ROOT / "notebooks")
    for nb in chapters:
        assert (built_book / "notebooks" / f"{nb.stem}.html").exists(), nb.name
    for page in ("index.html", "results.html", "data/README.html", "api/index.html", "api/rotorlib.response.html"):
        assert (built_book / page).exists(), page
    assert (built_book / "_static" / "mathjax" / "tex-chtml.js").exists()
    external = []
    for page in _pages(built_book):
        for tag, url in _parse(page).assets:
            if re.match(r"^(https?:)?//", url):
                external.append(f"{page.relative_to(built_book)}: <{tag}> {url}")
    assert not external, external[:10]
    # no page references a CDN anywhere (widget managers, require.js, MathJax, fonts)
    cdn = [p.name for p in _pages(built_book) if re.search(r"cdn\.jsdelivr|cdnjs|unpkg\.com|fonts\.googleapis",
                                                          p.read_text(errors="replace"))]
    assert not cdn, cdn


@pytest.mark.book
def test_internal_links_resolve(built_book):
    """A link checker: every relative <a href> points at a file of the book, and its #anchor at an id."""
    parsed = {p: _parse(p) for p in _pages(built_book)}
    broken, n = [], 0
    for page, p in parsed.items():
        for href in p.links:
            if re.match(r"^[a-z][a-z0-9+.-]*:", href, flags=re.I):   # http:, mailto:, data: ...
                continue
            n += 1
            url, _, frag = href.partition("#")
            target = page if not url else (page.parent / urllib.parse.unquote(url)).resolve()
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{page.relative_to(built_book)} -> {href}")
            elif frag and target.suffix == ".html":
                ids = parsed[target].ids if target in parsed else _parse(target).ids
                if urllib.parse.unquote(frag) not in ids:
                    broken.append(f"{page.relative_to(built_book)} -> {href} (no such anchor)")
    assert n > 500, n
    assert not broken, broken[:10]
    print(f"\nbook link check: {len(parsed)} pages, {n} internal links, none broken")


# In the page: wait for MathJax, then report what a reader sees
PAGE_JS = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  const imgs = Array.from(document.images);
  await Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
  const clone = document.querySelector('main') || document.body;
  const parts = [];
  const walk = (el) => {
    for (const n of el.childNodes) {
      if (n.nodeType === 3) { parts.push(n.textContent); continue; }
      if (n.nodeType !== 1) continue;
      const tag = n.tagName.toLowerCase();
      if (['pre', 'code', 'script', 'style', 'mjx-container', 'mjx-assistive-mml', 'textarea'].includes(tag)) continue;
      if (n.classList.contains('highlight') || n.classList.contains('output')) {
        if (tag === 'div' && n.classList.contains('highlight')) continue; }
      walk(n);
    }
  };
  walk(clone);
  return {
    images: imgs.map(i => ({src: i.currentSrc.slice(0, 80), w: i.naturalWidth, h: i.naturalHeight})),
    math: document.querySelectorAll('.math').length,
    typeset: document.querySelectorAll('mjx-container').length,
    merror: document.querySelectorAll('mjx-merror, [data-mjx-error]').length,
    text: parts.join(' '),
    mathjax: !!window.MathJax,
  };
}"""
# TeX a reader would see raw: display delimiters, common commands, or $...$ around text (the pages have no prices)
RAW_TEX = re.compile(r"\$\$|\\frac|\\\(|\\\[|\\begin\{|\$(?=\S)[^$\n]{1,160}?(?<=\S)\$")


@pytest.mark.book
def test_every_page_in_a_browser(served, built_book):
    sync_playwright, chromium = _browser()
    shots = Path(os.environ.get("ROTORLIB_BOOK_SHOTS", ROOT / "build" / "book-shots"))
    shots.mkdir(parents=True, exist_ok=True)
    pages = [p.relative_to(built_book).as_posix() for p in _pages(built_book)]
    problems, counts = [], {"pages": 0, "images": 0, "equations": 0}
    with sync_playwright() as pw:
        br = pw.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        ctx = br.new_context(viewport={"width": 1280, "height": 900})
        page = ctx.new_page()
        page.set_default_timeout(PAGE_TIMEOUT_MS)
        page.set_default_navigation_timeout(PAGE_TIMEOUT_MS)
        events = []
        page.on("console", lambda m: events.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
        page.on("pageerror", lambda e: events.append(f"page error: {e}"))
        # a favicon request still under way when the test moves to the next page is aborted by the browser
        page.on("requestfailed", lambda r: None if r.url.endswith("favicon.svg") and "ERR_ABORTED" in (r.failure or "")
                else events.append(f"request failed: {r.url} ({r.failure})"))
        page.on("request", lambda r: None if r.url.startswith((served, "data:", "blob:", "about:"))
                else events.append(f"request to another host: {r.url}"))
        for rel in pages:
            events.clear()
            resp = page.goto(served + rel, wait_until="load")
            if resp is None or resp.status != 200:
                problems.append(f"{rel}: HTTP {resp.status if resp else None}")
                continue
            info = page.evaluate(PAGE_JS)
            counts["pages"] += 1
            counts["images"] += len(info["images"])
            counts["equations"] += info["typeset"]
            bad = [i["src"] for i in info["images"] if not (i["w"] > 0 and i["h"] > 0)]
            if bad:
                problems.append(f"{rel}: images without size {bad[:3]}")
            if info["math"] and not info["mathjax"]:
                problems.append(f"{rel}: {info['math']} equations and no MathJax")
            if info["typeset"] < info["math"] or info["merror"]:
                problems.append(f"{rel}: {info['typeset']} typeset of {info['math']} equations, {info['merror']} errors")
            raw = RAW_TEX.findall(info["text"])
            if raw:
                problems.append(f"{rel}: raw TeX on the page {raw[:3]}")
            if events:
                problems.append(f"{rel}: " + "; ".join(events[:3]))
            if rel in SHOTS:
                page.screenshot(path=str(shots / f"{SHOTS[rel]}.png"), full_page=False)
        br.close()
    print(f"\nbook in the browser: {counts['pages']} pages, {counts['images']} images, "
          f"{counts['equations']} typeset equations")
    for line in problems:
        print("  ", line)
    assert not problems, problems[:10]
    assert counts["pages"] == len(pages) and counts["images"] >= 30 and counts["equations"] >= 300, counts


# JupyterLab's rules for tables in rendered HTML output (jp-RenderedHTMLCommon: 12 px text, 0.5 em
# padding, right-aligned cells), enough to lay a table out as the notebook's output area does
JLAB_TABLE_CSS = """body {font-family: sans-serif; font-size: 14px; margin: 0}
.jp-RenderedHTMLCommon table {border-collapse: collapse; border-spacing: 0; border: none; font-size: 12px;
  table-layout: fixed; margin-left: auto; margin-right: auto}
.jp-RenderedHTMLCommon td, .jp-RenderedHTMLCommon th {max-width: none; text-align: right; vertical-align: middle;
  padding: 0.5em; line-height: normal; white-space: normal; border: none}"""


@pytest.mark.book
def test_assumptions_table_fits_an_868px_output(built_book):
    """Notebook 00's assumptions table, as executed for the book, laid out in an 868 px wide
    JupyterLab output area: no horizontal scrolling, no cell whose text overflows its column."""
    sync_playwright, chromium = _browser()
    page_html = (built_book / "notebooks" / "00_index.html").read_text(encoding="utf-8")
    m = re.search(r'<style type="text/css">\s*#T_\w+.*?</table>', page_html, flags=re.S)
    assert m, "the assumptions table (a pandas Styler) is not on the page"
    assert "mesh_ends" in m.group(0) and "issue" not in m.group(0).lower()
    doc = (f"<html><head><style>{JLAB_TABLE_CSS}</style></head><body>"
           f"<div id='out' class='jp-RenderedHTMLCommon' style='width: 868px'>{m.group(0)}</div></body></html>")
    with sync_playwright() as pw:
        br = pw.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        pg = br.new_page(viewport={"width": 1000, "height": 800})
        pg.set_content(doc)
        got = pg.evaluate("""() => { const t = document.querySelector('#out table');
          const over = Array.from(t.querySelectorAll('td, th')).filter(c => c.scrollWidth > c.clientWidth + 1)
                            .map(c => c.textContent.slice(0, 40));
          const lines = (c) => { const r = document.createRange(); r.selectNodeContents(c);
                                 return new Set(Array.from(r.getClientRects()).map(b => Math.round(b.top))).size; };
          const broken = Array.from(t.querySelectorAll('tbody tr')).map(r => r.cells[0])
                              .filter(c => lines(c) > 1).map(c => c.textContent);
          return {width: t.getBoundingClientRect().width, scroll: document.querySelector('#out').scrollWidth,
                  over: over, broken: broken}; }""")
        br.close()
    assert got["width"] <= 868 and got["scroll"] <= 868, got
    assert not got["over"], got["over"][:5]
    assert not got["broken"], got["broken"][:5]          # the case names ('commercial') are not split
