"""The teaching dashboard: the explorer of notebook 10 as a page, served by voila.

``python -m rotorlib.paper.dashboard`` (from a checkout of the repository) serves
``dashboard/explorer.ipynb`` -- a few lines of guidance, the didactic rotor's explorer (sliders,
text boxes, the live plot) and its readout; no code, no timing tables, no checks. Arguments
after the command go to voila: ``--no-browser`` for a server, ``--port=8866``,
``--Voila.ip=0.0.0.0`` to listen beyond this machine.

What the command adds to a plain ``voila dashboard/explorer.ipynb``:

* the template ``rotorlib`` (``dashboard/jupyter/voila/templates/rotorlib``, found through
  ``JUPYTER_PATH``): voila's ``lab`` template without its two Font Awesome stylesheets from a
  CDN, so that the page makes no request beyond the local server (offline, each would fail);
* a preheated kernel (``--preheat_kernel=True --pool_size=1``): voila runs the dashboard's
  cells before anyone asks, so a visit shows the explorer in about a second instead of waiting
  for the kernel, the imports and the paper-style optimum (a few seconds); after each visit the
  pool starts the next kernel in the background.

Notebook: 10_explorer.ipynb (the explorer explained; the dashboard is its live part)
"""
import os
import pathlib
import sys

from .. import checks

ROOT = pathlib.Path(__file__).resolve().parents[2]  #: the repository checkout
NOTEBOOK = ROOT / "dashboard" / "explorer.ipynb"  #: the dashboard's notebook
JUPYTER_DIR = ROOT / "dashboard" / "jupyter"  #: holds voila/templates/rotorlib (prepended to JUPYTER_PATH)
TEMPLATE = "rotorlib"  #: the voila template of the dashboard
#: s before the kernel pool starts the next kernel after a visit (voila: 1 s): its imports and the paper-style
#: optimum then run after the visitor's page is drawn, not while it loads
FILL_DELAY_S = 20.0


def voila_arguments(extra=()):
    """The voila command line of the dashboard (without the program name), ``extra`` appended.

    Parameters
    ----------
    extra : sequence of str
        More voila arguments, e.g. ``["--no-browser", "--port=8866"]`` (later ones win).

    Returns
    -------
    list of str

    Examples
    --------
    >>> args = voila_arguments(["--no-browser"])
    >>> args[0].endswith("explorer.ipynb"), "--template=rotorlib" in args, args[-1]
    (True, True, '--no-browser')

    Notebook: 10_explorer.ipynb
    """
    extra = list(extra)
    if not all(isinstance(a, str) for a in extra):
        checks.error(f"extra must be a sequence of str (voila arguments); got {extra!r}")
    return [str(NOTEBOOK), f"--template={TEMPLATE}", "--preheat_kernel=True", "--pool_size=1",
            f"--VoilaKernelManager.fill_delay={FILL_DELAY_S:g}", *extra]


def voila_environment(env=None):
    """A copy of ``env`` (default ``os.environ``) with :data:`JUPYTER_DIR` first on ``JUPYTER_PATH``,
    where voila looks for templates.

    Examples
    --------
    >>> e = voila_environment({"JUPYTER_PATH": "/somewhere"})
    >>> e["JUPYTER_PATH"].split(os.pathsep) == [str(JUPYTER_DIR), "/somewhere"]
    True

    Notebook: 10_explorer.ipynb
    """
    env = dict(os.environ if env is None else env)
    paths = [p for p in env.get("JUPYTER_PATH", "").split(os.pathsep) if p]
    env["JUPYTER_PATH"] = os.pathsep.join([str(JUPYTER_DIR)] + [p for p in paths if p != str(JUPYTER_DIR)])
    return env


def main(argv=None):
    """Serve the dashboard with voila (blocks until stopped, Ctrl+C).

    Parameters
    ----------
    argv : sequence of str, optional
        Extra voila arguments (default ``sys.argv[1:]``), appended to :func:`voila_arguments`.

    Examples
    --------
    >>> main(["--no-browser", "--port=8866"])   # doctest: +SKIP
    [Voila] Voilà is running at: http://localhost:8866/

    Notebook: 10_explorer.ipynb
    """
    if not NOTEBOOK.is_file():
        raise SystemExit(f"the dashboard notebook {NOTEBOOK} is missing: run this from a checkout of the repository")
    os.environ.update(voila_environment())
    from voila.app import Voila
    Voila.launch_instance(argv=voila_arguments(sys.argv[1:] if argv is None else argv))


if __name__ == "__main__":
    main()
