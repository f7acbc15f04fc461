"""The test run's notebook kernels forked from a pre-imported process (rotorlib/_kernel_forkserver.py, installed by
rotorlib/_pytest_startup.py): a forked kernel is a fresh kernel of the test profile, in the launch's folder and
environment, shows inline figures, is independent of its siblings and is stopped as jupyter_client stops a kernel;
a launch the server cannot reproduce falls back to jupyter_client's own.
"""
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from rotorlib import _kernel_forkserver as forkserver

jupyter_client = pytest.importorskip("jupyter_client")
from jupyter_client.manager import KernelManager  # noqa: E402

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def _run(kc, code):
    """Execute ``code`` in the kernel of client ``kc``; return its stream text and the MIME types it displayed."""
    text, mimes = [], []

    def hook(msg):
        c = msg["content"]
        if msg["msg_type"] == "stream":
            text.append(c["text"])
        elif msg["msg_type"] in ("display_data", "execute_result"):
            mimes.extend(c["data"])
        elif msg["msg_type"] == "error":
            raise AssertionError("\n".join(c["traceback"]))

    kc.execute_interactive(code, timeout=60, output_hook=hook)
    return "".join(text), mimes


@pytest.fixture
def kernel(monkeypatch):
    """A started kernel (python3, as nbmake starts one) in the notebooks' folder: (manager, client)."""
    monkeypatch.setattr(forkserver, "ENABLED", True)     # whatever this session collected (rotorlib/_pytest_startup.py)
    made = []

    def start(cwd=NOTEBOOKS, **env):
        km = KernelManager(kernel_name="python3")
        km.start_kernel(cwd=str(cwd), env=dict(os.environ, **env))
        kc = km.client()
        kc.start_channels()
        kc.wait_for_ready(timeout=60)
        made.append((km, kc))
        return km, kc

    yield start
    for km, kc in made:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


pytestmark = [pytest.mark.xdist_group("forkserver"),      # one worker (whose notebooks' server it may reuse)
              pytest.mark.skipif(os.name != "posix" or os.environ.get(forkserver.OFF) == "0"
                                 or any(os.environ.get(v, "1") != "1" for v in forkserver.THREAD_VARIABLES),
                                 reason="kernels are forked on POSIX with one BLAS thread only")]


def test_a_forked_kernel_is_a_fresh_kernel_of_the_test_profile(kernel):
    km, kc = kernel()
    process = km.provisioner.process
    assert isinstance(process, forkserver.ForkedKernel)
    server = forkserver._SERVERS[str(NOTEBOOKS)]
    out, _ = _run(kc, "import os, sys, threadpoolctl\n"
                      "print(os.getcwd()); print(os.getppid()); print(os.getpid() == os.getpgid(0))\n"
                      "print('numpy' in sys.modules, sys.modules.get('debugpy', 'absent'))\n"
                      "print(os.environ['PYTEST_CURRENT_TEST'].split(' ')[0])\n"
                      "print(max(i['num_threads'] for i in threadpoolctl.threadpool_info()))\n"
                      "print(os.environ['MPLBACKEND']); print(os.environ.get('IPYTHONDIR'))\n"
                      "from ipykernel.kernelapp import IPKernelApp; app = IPKernelApp.instance()\n"
                      "print(sys.argv[1:3] == ['-f', app.connection_file] or sys.argv); print(app.parent_handle)\n"
                      "print(get_ipython().history_manager.enabled)")
    lines = out.splitlines()
    assert lines[0] == str(NOTEBOOKS)                        # the launch's folder
    assert int(lines[1]) == server.process.pid != process.pid    # forked by the server
    assert lines[2] == "True"                                 # a session (and process group) of its own
    assert lines[3] == "True None"                            # pre-imported; the profile's debugger switch-off
    assert lines[4] == os.environ["PYTEST_CURRENT_TEST"].split(" ")[0]    # this launch's environment, not the first's
    assert lines[5] == "1"                                    # one BLAS thread (the test profile)
    assert lines[6] == forkserver.INLINE_BACKEND
    assert lines[7] == os.environ["IPYTHONDIR"]
    assert lines[8] == "True"                                 # argv as `python -m ipykernel_launcher -f <file>`
    assert lines[9] == str(os.getpid())                       # the launch's JPY_PARENT_PID, not the server's
    assert lines[10] == "False"                               # the profile's history switch-off
    _, mimes = _run(kc, "%matplotlib inline\nimport matplotlib.pyplot as plt\nplt.plot([0, 1], [1, 0]);")
    assert "image/png" in mimes                               # inline figures, as in a launched kernel


def test_siblings_are_independent_and_stop_as_jupyter_client_stops_them(kernel):
    (km1, kc1), (km2, kc2) = kernel(), kernel()
    p1, p2 = km1.provisioner.process, km2.provisioner.process
    assert isinstance(p1, forkserver.ForkedKernel) and isinstance(p2, forkserver.ForkedKernel) and p1.pid != p2.pid
    _run(kc1, "x_only_here = 1")
    out, _ = _run(kc2, "print('x_only_here' in globals())")
    assert out.strip() == "False"
    assert km1.is_alive() and p1.poll() is None
    km1.interrupt_kernel()                                    # SIGINT to its process group: the kernel lives on
    out, _ = _run(kc1, "print(x_only_here)")
    assert out.strip() == "1"
    km1.shutdown_kernel(now=True)                             # what nbmake's immediate shutdown does: SIGKILL
    assert p1.wait(timeout=10) == -signal.SIGKILL
    assert not km1.is_alive() and km2.is_alive()
    with pytest.raises(ProcessLookupError):
        os.kill(p1.pid, 0)                                    # gone and reaped, no zombie
    km2.shutdown_wait_time = 60.0     # jupyter_client's grace before SIGTERM (half of it) is 2.5 s: short on a busy machine
    # ipykernel (7.4) races on a shutdown request, launched or forked alike: its control thread flushes the kernel's
    # output after the reply while the main thread's exit function (IPKernelApp.close) stops the IOPub thread that
    # flush waits for -- in ~1 of 6 shutdowns on a loaded machine, which then wait out the flush's 10 s timeout
    # (posit-dev/positron#7142 reports the same hang); a 1 s timeout bounds that wait without changing the exit
    _run(kc2, "import sys\nsys.stdout.flush_timeout = sys.stderr.flush_timeout = 1.0")
    km2.shutdown_kernel()                                     # the graceful way: a shutdown request, a clean exit
    assert p2.wait(timeout=10) == 0


def _launch(cwd=NOTEBOOKS, **env):
    """``python -m ipykernel_launcher --version`` through the installed launch (a process that starts as a kernel
    would and exits at once; cheaper than a kernel where only the route taken is checked): its process, finished."""
    process = forkserver.launch_kernel([sys.executable, "-m", "ipykernel_launcher", "--version"],
                                       env=dict(os.environ, **env), cwd=str(cwd))
    assert process.wait(timeout=60) == 0
    return process


def test_a_launch_it_cannot_reproduce_is_jupyter_clients(monkeypatch):
    assert isinstance(_launch(ROTORLIB_SOME_OTHER_VARIABLE="1"), subprocess.Popen)   # not the server's environment
    monkeypatch.setattr(forkserver, "ENABLED", True)
    assert isinstance(_launch(), forkserver.ForkedKernel)
    monkeypatch.setenv(forkserver.OFF, "0")                   # the variable turns it off
    assert isinstance(_launch(), subprocess.Popen)
    monkeypatch.delenv(forkserver.OFF)
    monkeypatch.setattr(forkserver, "ENABLED", False)         # so does a session with no more notebooks than processes
    assert isinstance(_launch(), subprocess.Popen)


def test_a_server_per_folder_and_a_dead_one_means_launched_kernels(monkeypatch, tmp_path):
    monkeypatch.setattr(forkserver, "ENABLED", True)
    monkeypatch.setattr(forkserver, "PRELOAD", ("ipykernel.ipkernel",))     # a light server: only its route matters
    assert isinstance(_launch(cwd=tmp_path), forkserver.ForkedKernel)
    server = forkserver._SERVERS[str(tmp_path.resolve())]    # another folder: a server of its own
    assert server is not forkserver._SERVERS.get(str(NOTEBOOKS))
    server.process.kill()
    server.process.wait(timeout=10)
    assert isinstance(_launch(cwd=tmp_path), subprocess.Popen) and server.why_not


@pytest.mark.parametrize("notebooks, workers, enabled", [(18, "2", True), (2, "2", False), (2, None, True),
                                                         (1, None, False), (0, "2", False)])
def test_enabled_when_a_process_will_start_two_kernels(monkeypatch, notebooks, workers, enabled):
    from types import SimpleNamespace

    from rotorlib import _pytest_startup
    monkeypatch.setattr(forkserver, "ENABLED", not enabled)
    monkeypatch.setattr(_pytest_startup, "_DECIDED", [])      # as in a process whose first session this is
    if workers is None:
        monkeypatch.delenv("PYTEST_XDIST_WORKER_COUNT", raising=False)
    else:
        monkeypatch.setenv("PYTEST_XDIST_WORKER_COUNT", workers)
    items = [SimpleNamespace(nodeid=f"notebooks/{i:02d}_x.ipynb::{i:02d}_x.ipynb") for i in range(notebooks)]
    items += [SimpleNamespace(nodeid="tests/test_x.py::test_y"), SimpleNamespace(nodeid="rotorlib/x.py::x.f")]
    _pytest_startup.pytest_collection_finish(SimpleNamespace(items=items))
    assert forkserver.ENABLED is enabled
    _pytest_startup.pytest_collection_finish(SimpleNamespace(items=[]))     # a later (inner) session: no say
    assert forkserver.ENABLED is enabled

