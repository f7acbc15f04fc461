"""pytest start-up for this repository's suite (``-p rotorlib._pytest_startup`` in pyproject.toml's addopts).

Loaded by ``-p`` before the plugins of the environment, in every pytest process (the controller, each xdist
worker, the suite's own pytest subprocesses); nothing else in rotorlib imports it (the kernel fork server reads
its :data:`KERNEL_PRELUDE`). It does five things,
each for the tests only (``tests/test_tiers.py`` checks them):

* It lets the run write Python's bytecode caches (``__pycache__``, git-ignored) where ``PYTHONDONTWRITEBYTECODE``
  forbids them -- as on the reference machine, whose environment sets it: every process of a run (two xdist
  workers, their kernels' fork servers, JupyterLab's, voila's and the book's kernels, the suite's pytest
  subprocesses) would otherwise compile rotorlib's sources again, and pytest's assertion rewriting of the test
  modules, ~1.7 CPU-s per worker before its first test. Only the pytest processes write them; the variable stays
  as the run found it, so the kernels and servers they start only read them. ``ROTORLIB_TEST_WRITE_BYTECODE=0``
  keeps the environment's choice.
* It defers one third-party cost until it is needed: ``rfc3987_syntax`` compiles its Lark grammar when it is
  imported, about 1.5 CPU-s, and nbmake imports nbformat -> jsonschema -> rfc3987_syntax in every pytest
  process; the stand-in of :mod:`rotorlib._iri_stand_in` imports the real module on its first call, so
  jsonschema's "iri" formats behave exactly as before and only a process that checks an IRI pays for the
  grammar (none of the suite's does).
* The kernels the tests start (nbmake's and the book test's: they inherit this process's environment; the browser
  tests give JupyterLab and voila a fresh IPYTHONDIR of their own, so their kernels are a user's) read a test-only
  IPython profile: ``IPYTHONDIR`` points at a temporary
  folder made once per run (:func:`kernel_profile`; the xdist workers and the suite's subprocesses inherit it;
  the process that made it removes it at exit) whose ``ipython_kernel_config.py`` (:data:`KERNEL_CONFIG`) starts
  the kernel without its debugger (ipykernel imports debugpy, ~0.2 CPU-s, only to offer debugging, which no test
  uses), without a history database (nothing reads it; parallel kernels no longer share one sqlite file) and with
  one BLAS thread unless the run sets a count (``OPENBLAS_NUM_THREADS`` ...): with one xdist worker per core, a
  kernel's second OpenBLAS thread only waits for the other worker's core (the full run took 151-177 s with the
  kernels on OpenBLAS's default two threads, 124 s with ``OPENBLAS_NUM_THREADS=1`` for the whole run, on the 2-core
  machine; the book, ``python -m rotorlib.book``, still runs every notebook with the default threads). A user's own
  profile and startup files no longer reach the test kernels either.
* nbmake's kernels are stopped at once when a notebook has run (nbclient's ``shutdown_kernel = "immediate"``,
  :func:`quick_kernel_shutdown`; nbmake does not expose the option): the graceful default interrupts the idle
  kernel, asks it to shut down and polls for its exit, ~0.3 CPU-s and ~0.4 s per notebook spent tearing down an
  interpreter whose results have already been read.
* nbmake's kernels are forked from a process that has imported ipykernel, NumPy, SciPy, pandas, sympy, matplotlib
  and rotorlib once (:mod:`rotorlib._kernel_forkserver`, where it gives the kernel a launch would give: same
  interpreter, folder, environment, one BLAS thread): each notebook still runs in a fresh process, without the
  ~2 CPU-s of imports every notebook's kernel paid before it computed anything. ``tests/test_kernel_forkserver.py``
  checks what a forked kernel is.
"""
import atexit
import os
import shutil
import sys
import tempfile

WRITE_BYTECODE = "ROTORLIB_TEST_WRITE_BYTECODE"   #: "0": keep the environment's PYTHONDONTWRITEBYTECODE
ENVIRONMENT_DONT_WRITE_BYTECODE = os.environ.get("PYTHONDONTWRITEBYTECODE")   #: as the run found it (left so)
if os.environ.get(WRITE_BYTECODE, "1") != "0":
    sys.dont_write_bytecode = False       # before the imports below (rotorlib/__init__.py imports only numpy)

from rotorlib import _kernel_forkserver as forkserver  # noqa: E402 - after the bytecode switch
from rotorlib._iri_stand_in import install  # noqa: E402

#: the test kernels' ``ipython_kernel_config.py`` (read by ipykernel's IPKernelApp only, not by IPython's shell)
#: the lines of the test kernels' profile that must run before ipykernel and NumPy are imported (the kernel fork
#: server of :mod:`rotorlib._kernel_forkserver` runs them too, before it imports what it forks kernels from)
KERNEL_PRELUDE = """import os
import sys

sys.modules["debugpy"] = None        # ipykernel's `import debugpy` fails, so the kernel starts without its debugger
# one BLAS thread per kernel unless the run sets a count: the test run has one xdist worker per core, and a kernel's
# extra OpenBLAS threads only wait for the core the other worker holds (tests/conftest.py does the same in-process)
for _name in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_name, "1")
# ROSS (notebook 18) imports nbformat -> jsonschema -> rfc3987_syntax: the stand-in spares the grammar, as in pytest
from rotorlib._iri_stand_in import install as _install_iri_stand_in
_install_iri_stand_in()
"""
#: the test kernels' ``ipython_kernel_config.py`` (read by ipykernel's IPKernelApp only, not by IPython's shell)
KERNEL_CONFIG = ("# Written by rotorlib._pytest_startup for the kernels of rotorlib's test run only (a temporary "
                 "IPYTHONDIR).\n" + KERNEL_PRELUDE +
                 "c.HistoryManager.enabled = False     # noqa: F821 - `c` is the config object IPython passes to this file\n")
PROFILE_MARK = "ROTORLIB_TEST_IPYTHONDIR"   #: the folder this module made (inherited by workers and subprocesses)


def kernel_profile():
    """Point ``IPYTHONDIR`` at the test kernels' profile (:data:`KERNEL_CONFIG`): the folder an ancestor pytest process
    made (``$ROTORLIB_TEST_IPYTHONDIR``), else a new temporary one, removed when this process exits. Returns it."""
    made = os.environ.get(PROFILE_MARK)
    if made and os.environ.get("IPYTHONDIR") == made and \
            os.path.isfile(os.path.join(made, "profile_default", "ipython_kernel_config.py")):
        return made
    folder = tempfile.mkdtemp(prefix="rotorlib-test-ipython-")
    os.makedirs(os.path.join(folder, "profile_default"))
    with open(os.path.join(folder, "profile_default", "ipython_kernel_config.py"), "w", encoding="utf-8") as f:
        f.write(KERNEL_CONFIG)
    os.environ["IPYTHONDIR"] = os.environ[PROFILE_MARK] = folder
    atexit.register(shutil.rmtree, folder, True)
    return folder


def quick_kernel_shutdown():
    """Make nbclient's ``NotebookClient.shutdown_kernel`` default ``"immediate"`` (nbmake builds its clients with the
    defaults). Returns whether nbclient is installed (nbmake imports it in every pytest process anyway)."""
    try:
        from nbclient import NotebookClient
    except ImportError:
        return False
    NotebookClient.shutdown_kernel.default_value = "immediate"
    return True


_DECIDED: list = []    #: [True] once this process's first session has decided


def pytest_collection_finish(session):
    """Fork nbmake's kernels (:mod:`rotorlib._kernel_forkserver`) only when a process will start more than one: the
    session has more notebooks than it has processes running tests (xdist workers). A fork server costs more than
    one kernel's start (it imports what every notebook needs), so with one notebook per process it only adds. The
    process's first session decides (a pytest run inside a test, ``pytest.main``, does not)."""
    if _DECIDED:
        return
    _DECIDED.append(True)
    notebooks = sum(1 for item in session.items if item.nodeid.split("::")[0].endswith(".ipynb"))
    processes = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    forkserver.ENABLED = notebooks > processes


install()
kernel_profile()
quick_kernel_shutdown()
forkserver.install()
