"""The test tiers work together: notebooks are marked ``slow`` (so ``pytest -m "not slow"`` leaves them
out), and notebooks/conftest.py's timeout guard still fails a notebook that outlasts
``--nbmake-timeout`` when the notebooks run in parallel under pytest-xdist.

The guard's case is a notebook whose cells each finish inside the per-cell timeout but whose total
does not (what a stalled cell looks like to nbclient: it passes after waiting out the timeout).

Each pytest subprocess costs an interpreter with pytest's plugins (nbmake's nbformat alone takes ~2 CPU-s to
import here), so the checks start as few as give their evidence: the guard's run (``guard_run``, a real
``pytest -n 2`` that executes its notebooks) and one more interpreter (``collections``, :data:`_DRIVER`) that
first checks the deferred IRI grammar in its fresh state and then runs, one after the other, each
``--collect-only`` the collection checks read (``pytest.main`` per collection, as a separate ``pytest`` command
would: a fresh configuration, the plugins of the command line or the environment); the items each collection
selected and deselected, with their markers, are recorded by a small plugin (``_PROBE``).
"""
import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.xdist_group("tiers")   # one worker, in file order: see guard_run


# the quick notebook's cell: its kernel (started by nbmake in an xdist worker of a pytest subprocess) read the test
# profile that rotorlib/_pytest_startup.py set up in the outermost pytest process: no debugger, no history database,
# the BLAS thread count the profile set (1) or the run asked for, in effect when numpy loads
_PROFILE_CHECK = ("import os, sys\n"
                  "assert os.environ['IPYTHONDIR'] == os.environ['ROTORLIB_TEST_IPYTHONDIR'], os.environ.get('IPYTHONDIR')\n"
                  "assert sys.modules.get('debugpy', 'absent') is None, 'the kernel imported debugpy'\n"
                  "assert not get_ipython().history_manager.enabled, 'the kernel keeps a history database'\n"
                  "import numpy, threadpoolctl\n"
                  "blas = [i['num_threads'] for i in threadpoolctl.threadpool_info() if i['user_api'] == 'blas']\n"
                  "assert blas and all(n == int(os.environ['OPENBLAS_NUM_THREADS']) for n in blas), blas")


def _notebook(path, sleeps):
    cells = [{"cell_type": "code", "id": f"c{i}", "metadata": {}, "outputs": [], "execution_count": None,
              "source": _PROFILE_CHECK if s is None else f"import time\ntime.sleep({s})"} for i, s in enumerate(sleeps)]
    path.write_text(json.dumps({"cells": cells, "metadata": {"kernelspec": {"name": "python3",
                    "display_name": "Python 3", "language": "python"}}, "nbformat": 4, "nbformat_minor": 5}))


# a plugin for the pytest collections: one JSON line per item -- selected (after every hook) or deselected
# (pytest's -m, or tests/conftest.py's book hook) -- with its markers, into $ROTORLIB_PROBE_OUT
_PROBE = """import json, os
def _write(kind, items):
    with open(os.environ["ROTORLIB_PROBE_OUT"], "a") as f:
        for i in items:
            f.write(json.dumps([kind, i.nodeid, sorted({m.name for m in i.iter_markers()})]) + "\\n")
def pytest_deselected(items):
    _write("deselected", items)
def pytest_collection_finish(session):
    _write("selected", session.items)
"""

# the collections' interpreter (`python _DRIVER SPEC RESULT`): first, if SPEC asks, _IRI_CHECK in its fresh state (no
# pytest imported yet); then each of SPEC's runs [name, argv, cwd, env] as `pytest argv` run in `cwd` with `env`
# would: pytest.main(argv), its output captured, the environment restored afterwards and the conftest modules it
# imported forgotten (the repository's notebooks/conftest.py and the temporary copy have the same module name under
# --import-mode=importlib), so that no run reuses another's hooks. RESULT: {"iri": traceback or None,
# name: {"code": exit status, "out": what pytest printed}}.
_DRIVER = r"""import contextlib, io, json, os, sys, traceback
with open(sys.argv[1]) as f:
    spec = json.load(f)
result = {"iri": None}
if spec["iri"] is not None:
    try:
        exec(compile(spec["iri"], "<iri check>", "exec"), {})
    except BaseException:
        result["iri"] = traceback.format_exc()
import pytest
for name, argv, cwd, env in spec["runs"]:
    saved, before = dict(os.environ), set(sys.modules)
    os.environ.update(env)
    os.chdir(cwd)
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        code = pytest.main(argv)
    result[name] = {"code": int(code), "out": out.getvalue()}
    os.environ.clear()
    os.environ.update(saved)
    for m in set(sys.modules) - before:
        if m.rsplit(".", 1)[-1] == "conftest":
            del sys.modules[m]
with open(sys.argv[2], "w") as f:
    json.dump(result, f)
"""


def _pytest_args(tmp_path, *args):
    """pytest's arguments for tmp_path/notebooks with notebooks/conftest.py and only the plugins the tiers need
    (nbmake, xdist): the other installed plugins (hypothesis, pytest-benchmark, anyio, ...) would cost each process
    and its xdist workers seconds of imports and play no part here (see _env)."""
    return ["-p", "rotorlib._pytest_startup", "-p", "nbmake.pytest_plugin", "-p", "xdist.plugin",
            "-p", "no:cacheprovider", "--import-mode=importlib", "--nbmake", "-q", "-c", os.devnull,
            "--rootdir", str(tmp_path), *args, str(tmp_path / "notebooks")]


def _pytest_cmd(tmp_path, *args):
    return [sys.executable, "-m", "pytest", *_pytest_args(tmp_path, *args)]


def _env():
    # no entry-point plugins but those named with -p (the xdist workers inherit the variable and the -p options)
    return {**os.environ, "PYTHONPATH": str(ROOT), "PYTEST_DISABLE_PLUGIN_AUTOLOAD": "1"}


def _make_nbdir(path):
    (path / "notebooks").mkdir()
    shutil.copy(ROOT / "notebooks" / "conftest.py", path / "notebooks" / "conftest.py")
    _notebook(path / "notebooks" / "quick.ipynb", [None])              # one cell: _PROFILE_CHECK
    _notebook(path / "notebooks" / "stalls.ipynb", [2.2, 2.2, 2.2])   # each cell < 6 s, total > 6 s
    return path


GUARD = "test_timeout_guard_fails_a_slow_notebook_under_xdist"


@pytest.fixture(scope="module", autouse=True)
def guard_run(request, tmp_path_factory):
    """The timeout guard's pytest run, started when this module's first test starts (this module is one xdist
    group, so its tests run in file order on one worker) and read by the guard's test, the module's last: the
    subprocess spends most of its ~11 s in the stalling notebook's sleeps, which the other tests here overlap
    instead of leaving a core idle. Not started when the guard's test is not selected (e.g. `-m "not slow"`)."""
    if importlib.util.find_spec("xdist") is None or not any(
            i.name == GUARD for i in request.session.items):
        yield None
        return
    d = _make_nbdir(tmp_path_factory.mktemp("guard"))
    p = subprocess.Popen(_pytest_cmd(d, "-n", "2", "--nbmake-timeout=6"), cwd=d, env=_env(),
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    yield p
    if p.poll() is None:
        p.kill()
        p.communicate()


NOT_SLOW, BOOK, NB10, IRI = ("test_not_slow_leaves_the_notebooks_out", "test_the_book_runs_only_when_asked",
                             "test_notebook_10_runs_once_with_the_browser_test",
                             "test_the_deferred_iri_formats_check_as_before")
# what the two collections of the repository's configuration collect: the book's tests (for BOOK); notebook 10,
# another notebook and the browser tests (for NB10)
_REPO_FILES = ["tests/test_book.py", "tests/test_browser.py", "notebooks/10_explorer.ipynb",
               "notebooks/03_rotor_model.ipynb"]

# the deferred IRI grammar in a fresh interpreter (the driver's first act, before pytest is imported): with the
# stand-in, a scan of every module's ``__file__`` (what hypothesis's collection hook does) leaves the grammar
# uncompiled, and jsonschema's formats give the real module's answers (the grammar is compiled on the first check)
_IRI_CHECK = (
    "import sys, rotorlib._pytest_startup, nbformat, jsonschema\n"
    "assert 'rfc3987_syntax.syntax_helpers' not in sys.modules\n"
    "for m in list(sys.modules.values()):   # what hypothesis's collection hook reads of every module\n"
    "    getattr(m, '__file__', None), getattr(m, '__wrapped__', None)\n"
    "assert 'rfc3987_syntax.syntax_helpers' not in sys.modules, 'a scan of sys.modules compiled the grammar'\n"
    "fc = jsonschema.Draft7Validator.FORMAT_CHECKER\n"
    "got = [fc.conforms(v, f) for v, f in [('http://example.com/\u00e4', 'iri'), ('not an iri ::', 'iri'),\n"
    "       ('../a?b#c', 'iri-reference'), ('http://exa mple.com', 'iri')]]\n"
    "import rfc3987_syntax.syntax_helpers as h\n"
    "want = [h.is_valid_syntax('iri', 'http://example.com/\u00e4'), h.is_valid_syntax('iri', 'not an iri ::'),\n"
    "        h.is_valid_syntax('iri_reference', '../a?b#c'), h.is_valid_syntax('iri', 'http://exa mple.com')]\n"
    "assert got == want == [True, False, True, False], (got, want)\n")


@pytest.fixture(scope="module")
def collections(request, tmp_path_factory):
    """What the selected ones of NOT_SLOW, BOOK, NB10 and IRI read, from one interpreter (:data:`_DRIVER`): ``iri``
    (the traceback of _IRI_CHECK, None when it passed) and, per collection, (exit status, pytest's output,
    {"selected": {nodeid: markers}, "deselected": {nodeid: markers}}):

    * ``default``: `pytest --collect-only -n 0` of :data:`_REPO_FILES` with the repository's configuration;
    * ``notebook``: the same with `-m notebook`, without the book's file;
    * ``not_slow``: `-m "not slow" --collect-only` of the two temporary notebooks with notebooks/conftest.py and
      only the tiers' plugins (as in the guard's run).

    Only the parts the selected tests read are run (`-m "not slow"` keeps NB10's two collections only)."""
    wanted = {i.name for i in request.session.items} & {NOT_SLOW, BOOK, NB10, IRI}
    tmp = tmp_path_factory.mktemp("collections")
    (tmp / "probe").mkdir()
    (tmp / "probe" / "rotorlib_probe.py").write_text(_PROBE)
    probe = ["-p", "rotorlib_probe"]
    runs = []
    if BOOK in wanted or NB10 in wanted:
        runs.append(["default", ["--collect-only", "-q", "-n", "0", *probe, *_REPO_FILES], str(ROOT), {}])
    if NB10 in wanted:
        runs.append(["notebook", ["--collect-only", "-q", "-n", "0", "-m", "notebook", *probe, *_REPO_FILES[1:]],
                     str(ROOT), {}])
    if NOT_SLOW in wanted:
        d = _make_nbdir(tmp_path_factory.mktemp("notslow"))
        runs.append(["not_slow", [*_pytest_args(d, "-n", "0", "-m", "not slow", "--collect-only"), *probe], str(d),
                     {"PYTEST_DISABLE_PLUGIN_AUTOLOAD": "1"}])
    for name, _, _, env in runs:
        env["ROTORLIB_PROBE_OUT"] = str(tmp / f"{name}.jsonl")
    iri = _IRI_CHECK if IRI in wanted else None      # (the test skips without rfc3987_syntax)
    (tmp / "driver.py").write_text(_DRIVER)
    (tmp / "spec.json").write_text(json.dumps({"iri": iri, "runs": runs}))
    r = subprocess.run([sys.executable, str(tmp / "driver.py"), str(tmp / "spec.json"), str(tmp / "result.json")],
                       cwd=tmp, capture_output=True, text=True, timeout=240,
                       env={**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp / "probe"), str(ROOT)])})
    assert r.returncode == 0 and (tmp / "result.json").exists(), r.stdout + r.stderr
    result = json.loads((tmp / "result.json").read_text())
    got = {"iri": result["iri"]}
    for name, *_ in runs:
        seen = {"selected": {}, "deselected": {}}
        out = tmp / f"{name}.jsonl"
        for line in (out.read_text().splitlines() if out.exists() else []):
            kind, nodeid, marks = json.loads(line)
            seen[kind][nodeid] = set(marks)
        got[name] = (result[name]["code"], result[name]["out"], seen)
    return got


def test_not_slow_leaves_the_notebooks_out(collections):
    """`-m "not slow"` deselects both notebooks, and they carry the ``notebook`` marker (what `-m notebook`
    selects by): one collection (``collections["not_slow"]``), its items' markers read by the probe plugin."""
    code, out, seen = collections["not_slow"]
    assert "2 deselected" in out, out
    assert not seen["selected"], seen
    assert sorted(n.rsplit("/", 1)[-1].split("::")[0] for n in seen["deselected"]) == ["quick.ipynb", "stalls.ipynb"], seen
    assert all({"slow", "notebook"} <= marks for marks in seen["deselected"].values()), seen


class _Item:
    def __init__(self, nodeid, book):
        self.nodeid, self._book = nodeid, book

    def get_closest_marker(self, name):
        return object() if name == "book" and self._book else None


def _kept(markexpr="", args=()):
    """The node ids tests/conftest.py's book hook keeps of two book tests and one other test."""
    from tests.conftest import _leave_out_the_book
    gone = []
    config = SimpleNamespace(option=SimpleNamespace(markexpr=markexpr), args=list(args),
                             hook=SimpleNamespace(pytest_deselected=lambda items: gone.extend(items)))
    items = [_Item("tests/test_book.py::test_a", True), _Item("tests/test_book.py::test_b[x]", True),
             _Item("tests/test_book.py::test_fast", False)]
    _leave_out_the_book(config, items)
    assert len(items) + len(gone) == 3
    return {i.nodeid.split("::")[1] for i in items}


def test_book_hook_keeps_the_book_only_when_asked():
    assert _kept() == {"test_fast"}                                   # the default run
    assert _kept("not slow") == {"test_fast"}                         # (the book is also marked slow)
    assert _kept("browser or slow") == {"test_fast"}
    assert _kept("book") == {"test_a", "test_b[x]", "test_fast"}      # -m then selects
    assert _kept("not book") == {"test_a", "test_b[x]", "test_fast"}  # ... and here excludes them
    assert _kept("notebook") == {"test_fast"}                         # a word, not a substring
    assert _kept(args=["tests/test_book.py::test_b"]) == {"test_b[x]", "test_fast"}


@pytest.mark.slow
def test_the_book_runs_only_when_asked(collections):
    """With the repository's configuration: the book's tests are out of the default `pytest` -- deselected by
    tests/conftest.py's hook, after collection, with the ``book`` marker on each -- and `-m book` selects exactly
    them. One collection of the default run (``collections["default"]``): the probe plugin sees what the hook
    deselects and the markers of every item; `-m book` then selects by that marker (pytest's own -m, with the hook
    standing aside, test_book_hook_keeps_the_book_only_when_asked)."""
    from tests import test_book as tb
    book_tests = {name for name in dir(tb) if name.startswith("test_")
                  and any(m.name == "book" for m in getattr(getattr(tb, name), "pytestmark", []))}
    assert len(book_tests) >= 4, book_tests          # the four build-reading tests of tests/test_book.py
    code, out, seen = collections["default"]
    assert code == 0, out
    selected, deselected = ({n.split("::", 1)[1]: m for n, m in seen[k].items() if n.startswith("tests/test_book.py::")}
                            for k in ("selected", "deselected"))
    assert selected and not set(selected) & book_tests, selected           # the fast checks stay
    assert set(deselected) == book_tests, deselected                       # ... the book's are left out
    assert all("book" in m for m in deselected.values()) and not any("book" in m for m in selected.values())
    # what `-m book` selects: the items marked book, i.e. exactly the deselected ones
    assert {n for n, m in {**selected, **deselected}.items() if "book" in m} == book_tests


def test_notebook_10_runs_once_with_the_browser_test(collections):
    """notebooks/conftest.py leaves nbmake's run of notebook 10 out when the JupyterLab test, which runs all its cells
    and asserts its checks, is selected and can run; `-m notebook` (no browser test) still runs it with nbmake. Two
    collections of the repository's configuration on notebook 10, another notebook and the browser tests
    (``collections["default"]``, which also collects the book's file for the book's test, and
    ``collections["notebook"]``)."""
    from notebooks import conftest as nbconf

    def files(name):
        code, out, seen = collections[name]
        assert code == 0, out
        return {k: {n.split("::")[0].rsplit("/", 1)[-1] for n in v} for k, v in seen.items()}

    default = files("default")
    assert "03_rotor_model.ipynb" in default["selected"] and "test_browser.py" in default["selected"], default
    if nbconf._browser_available():
        assert "10_explorer.ipynb" in default["deselected"] and "10_explorer.ipynb" not in default["selected"], default
    else:
        assert "10_explorer.ipynb" in default["selected"], default
    only_notebooks = files("notebook")
    assert {"10_explorer.ipynb", "03_rotor_model.ipynb"} <= only_notebooks["selected"], only_notebooks
    assert "test_browser.py" not in only_notebooks["selected"], only_notebooks


def test_every_slow_test_entry_names_a_test_function():
    """Each ``SLOW_TESTS`` entry (tests/conftest.py) is ``file::name`` of a test function that exists, so a renamed
    test cannot drop out of the slow tier unnoticed (collection only warns, and only when the file is collected)."""
    import ast
    import importlib.util
    spec = importlib.util.spec_from_file_location("_tiers_conftest", ROOT / "tests" / "conftest.py")
    conf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conf)
    assert conf.SLOW_TESTS, "SLOW_TESTS is empty"
    defs = {}                                       # file -> the names of its functions (each file parsed once)
    for entry in sorted(conf.SLOW_TESTS):
        file, name = entry.split("::")
        path = ROOT / "tests" / file
        assert path.is_file(), entry
        if file not in defs:
            defs[file] = {n.name for n in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
                          if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))}
        assert name in defs[file] and name.startswith("test_"), entry


def test_the_startup_plugin_defers_the_iri_grammar():
    """pyproject's addopts load rotorlib/_pytest_startup.py first: in this pytest process rfc3987_syntax is the
    stand-in, although nbmake imported nbformat and jsonschema before any conftest. (Whether its grammar has been
    compiled since depends on the tests this worker ran: a Jupyter server's schemas check formats; the fresh
    interpreter of the next test shows that the imports themselves do not compile it.)"""
    pytest.importorskip("rfc3987_syntax")
    assert "jsonschema" in sys.modules and "nbformat" in sys.modules
    assert "stand-in" in (sys.modules["rfc3987_syntax"].__doc__ or "")


def test_the_startup_plugin_lets_the_run_write_bytecode():
    """In this pytest process Python writes bytecode caches, whatever PYTHONDONTWRITEBYTECODE says (the reference
    machine sets it), and the variable itself is the one the run was started with (the kernels only read them)."""
    from rotorlib import _pytest_startup as startup
    assert sys.dont_write_bytecode is (os.environ.get(startup.WRITE_BYTECODE, "1") == "0")
    assert os.environ.get("PYTHONDONTWRITEBYTECODE") == startup.ENVIRONMENT_DONT_WRITE_BYTECODE


def test_the_startup_plugin_sets_up_the_test_kernels():
    """In this pytest process (and so in every kernel it starts): IPYTHONDIR is the plugin's test profile, whose kernel
    config is the plugin's, and nbclient stops nbmake's kernels at once. (That a kernel reads the profile is checked by
    the guard run's quick notebook, _PROFILE_CHECK, in an xdist worker of a pytest subprocess.)"""
    import nbformat
    from nbclient import NotebookClient

    from rotorlib import _pytest_startup as startup
    folder = Path(os.environ["IPYTHONDIR"])
    assert str(folder) == os.environ[startup.PROFILE_MARK] and folder.is_dir()
    assert (folder / "profile_default" / "ipython_kernel_config.py").read_text() == startup.KERNEL_CONFIG
    assert NotebookClient(nbformat.v4.new_notebook()).shutdown_kernel == "immediate"


@pytest.mark.slow
def test_the_deferred_iri_formats_check_as_before(collections):
    """With the stand-in, a scan of every module's ``__file__`` (hypothesis does one when pytest collects) leaves the
    grammar uncompiled, and jsonschema's "iri" and "iri-reference" formats give the answers of the real module (the
    grammar is compiled on the first check), in a fresh interpreter: :data:`_IRI_CHECK`, the first thing the
    collections' interpreter runs, before it imports pytest."""
    pytest.importorskip("rfc3987_syntax")
    assert collections["iri"] is None, collections["iri"]


# last in the file: the other tests of this module run while its subprocess (started by guard_run) sleeps
def test_timeout_guard_fails_a_slow_notebook_under_xdist(guard_run):
    pytest.importorskip("xdist")
    # the quick notebook (a kernel start and one cell, _PROFILE_CHECK, ~1.5 s idle) must pass even on a loaded machine:
    # 6 s leaves room for a kernel start four times slower than idle; the slow one's cells (2.2 s each) are each well
    # inside it, their total (6.6 s, plus its kernel start) is not
    assert guard_run is not None
    out, _ = guard_run.communicate(timeout=240)
    assert guard_run.returncode == 1, out
    assert "1 failed, 1 passed" in out, out
    assert "stalls.ipynb took" in out and "longer than the per-cell timeout" in out, out
    assert "quick.ipynb took" not in out, out
