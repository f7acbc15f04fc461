"""The test run's notebook kernels forked from a pre-imported process (``rotorlib._pytest_startup`` installs it).

Every notebook nbmake runs starts a fresh IPython kernel: a new interpreter that imports ipykernel, NumPy, SciPy,
pandas, sympy, matplotlib and rotorlib before the notebook computes anything, ~2 CPU-s of the ~3.5 s a notebook's
kernel start and first cell take (18 notebooks, twice the whole run's imports). This module makes that cost once
per pytest process: a *fork server* (``python -m rotorlib._kernel_forkserver FD``, started on the first kernel
launch with that kernel's environment and working folder) imports those modules once and forks one child per
kernel; the child sets the launch's environment, working folder and argv and runs ``ipykernel_launcher`` as
``python -m ipykernel_launcher -f <connection file>`` would. Each notebook still runs top to bottom in a fresh
process that has run no code of any other notebook; what the process shares with its siblings is only the imported
modules (and their import-time state), copied at the fork.

It applies only where the result is the same as a launched kernel's (:func:`launch_kernel` falls back to
jupyter_client's own launch otherwise): a ``python -m ipykernel_launcher`` command of this interpreter, no
redirected streams, the same working folder and the same environment (``JPY_*`` aside) the fork server imported
its modules with, one BLAS thread (forking a process with a running BLAS thread pool is not a risk worth taking;
the test kernels' profile sets one thread unless the run sets a count), POSIX; and only in a pytest session where
a process will start more than one kernel (:data:`ENABLED`). ``ROTORLIB_TEST_KERNEL_FORK=0`` turns it off. The
modules whose import reads what only a kernel has (:data:`NOT_PRELOADED`: pandas's display defaults, ipywidgets'
comm target, ...) are left for the kernel to import. The kernels of JupyterLab, voila and the book
(``python -m rotorlib.book``) are launched by other processes and never forked: they are what a user's kernel is.

Checked: every notebook's outputs (text, tables, PNG bytes) are those of launched kernels but for timings and
object addresses, and ``tests/test_kernel_forkserver.py`` checks what a forked kernel is.

Protocol (one JSON object per line over a socket pair): ``{"fork": argv, "env": {...}, "cwd": path}`` ->
``{"pid": N}``; ``{"status": N}`` -> ``{"code": exit code or null while it runs}``. The server exits when the
socket closes (its pytest process ended); each kernel runs in a session of its own, as jupyter_client's launch
makes it, so jupyter_client signals its process group.
"""
import json
import os
import select
import signal
import socket
import subprocess
import sys
import threading
import time

#: modules the fork server imports before it forks (what the notebooks' first cells import, scipy.stats that the
#: differential evolution of five notebooks imports, jinja2 that pandas's table styles of ten need: about 1800
#: modules); a module a notebook does not use costs its kernel nothing, it is already in memory
PRELOAD = (
    "ipykernel.ipkernel", "ipykernel.zmqshell", "IPython.display",
    "numpy", "scipy.linalg", "scipy.sparse", "scipy.sparse.linalg", "scipy.optimize", "scipy.integrate",
    "scipy.interpolate", "scipy.special", "scipy.stats", "sympy", "matplotlib", "matplotlib.pyplot", "jinja2",
    "rotorlib.derivations", "rotorlib.material_fit", "rotorlib.dma", "rotorlib.stability", "rotorlib.time_response",
    "rotorlib.plots", "rotorlib.paper.cases", "rotorlib.paper.results", "rotorlib.paper.stored",
    "rotorlib.paper.design", "rotorlib.paper.report", "rotorlib.paper.time_cases", "rotorlib.paper.explorer",
    "rotorlib.paper.figures", "rotorlib.paper.bench.browser",
)
#: the variables that are the thread count of a BLAS/OpenMP pool, read when NumPy loads OpenBLAS
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS")
#: not preloaded (the server refuses to fork if an import brought one in): modules whose import reads what a kernel
#: has and the server has not -- ipykernel.kernelapp (its class attributes read the launch's ``JPY_PARENT_PID``),
#: matplotlib_inline.backend_inline (hooks the figures into the IPython shell it finds), pandas (its display
#: defaults depend on whether it runs in a Jupyter kernel: 20 columns or the terminal's width), ipywidgets (registers
#: its comm target with the shell it finds)
NOT_PRELOADED = ("ipykernel.kernelapp", "matplotlib_inline.backend_inline", "pandas", "ipywidgets")
#: what ipykernel puts in MPLBACKEND when it starts (kernelapp.init_gui_pylab), before any notebook code
INLINE_BACKEND = "module://matplotlib_inline.backend_inline"
OFF = "ROTORLIB_TEST_KERNEL_FORK"
#: set by rotorlib._pytest_startup once pytest has collected: False when no process will start two kernels
ENABLED = True
PRELUDE_VARIABLE = "ROTORLIB_TEST_KERNEL_PRELUDE"   #: how the server gets the test profile's pre-import lines
PRELOAD_VARIABLE = "ROTORLIB_TEST_KERNEL_PRELOAD"   #: and what it imports (comma-separated; :data:`PRELOAD`)


def _comparable(env):
    """``env`` without what differs from one kernel launch to the next (jupyter_client's ``JPY_*``, pytest's
    ``PYTEST_CURRENT_TEST``) and without the server's own variable: no preloaded module reads those."""
    return {k: v for k, v in env.items()
            if not k.startswith("JPY_") and k not in ("PYTEST_CURRENT_TEST", PRELUDE_VARIABLE, PRELOAD_VARIABLE)}


def _is_kernel_command(cmd):
    return (len(cmd) >= 3 and cmd[1:3] == ["-m", "ipykernel_launcher"]
            and os.path.realpath(cmd[0]) == os.path.realpath(sys.executable))


# ------------------------------------------------------------------------------------------------ the server
def _same_folder(path):
    try:
        return os.path.samefile(path, os.curdir)
    except OSError:
        return False


def _preload(prelude, modules):
    """Import ``modules`` (:data:`PRELOAD`) as a kernel would have them: after the test profile's prelude and with
    ipykernel's MPLBACKEND, in an environment that the kernels' own start-up repeats."""
    if prelude:
        exec(prelude, {})                       # the test profile's pre-import lines (rotorlib._pytest_startup)
    os.environ.setdefault("MPLBACKEND", INLINE_BACKEND)
    if any(os.environ.get(v) != "1" for v in THREAD_VARIABLES):
        return "the BLAS thread count is not 1"
    import importlib
    for name in modules:
        importlib.import_module(name)
    if any(name in sys.modules for name in NOT_PRELOADED):
        return "an import brought in " + ", ".join(n for n in NOT_PRELOADED if n in sys.modules)
    if threading.active_count() != 1:
        return "an import started a thread"
    return None


def _child(sock, request, ready):
    """In the forked child: become the kernel ``request`` describes; never returns (a failure before the kernel
    runs is printed and exits with 1, so the server never runs on in a child)."""
    code = 1
    try:
        sock.close()
        os.setsid()                             # a session of its own, as jupyter_client's launch makes it
        os.chdir(request["cwd"])
        null = os.open(os.devnull, os.O_RDONLY)  # jupyter_client gives a kernel a closed stdin pipe
        os.dup2(null, 0)
        os.close(null)
        os.environ.clear()
        os.environ.update(request["env"])
        sys.argv = [request["fork"][0]] + request["fork"][3:]
        os.write(ready, b"1")                   # the server answers the fork request now
        os.close(ready)
        import runpy
        try:
            runpy.run_module("ipykernel_launcher", run_name="__main__", alter_sys=True)
            code = 0
        except SystemExit as exit_:
            code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
        # the kernel's exit functions, then out at once: the interpreter's teardown of ~1500 preloaded modules
        # (~1 s) would outlast jupyter_client's grace period for a kernel asked to shut down
        import atexit
        atexit._run_exitfuncs()
    except BaseException:                       # noqa: BLE001 - whatever it is, this process must not go on
        import traceback
        traceback.print_exc()
    finally:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(code)


def serve(fd):
    """The fork server's loop on socket ``fd``; returns 0 when the socket closes (its pytest process has ended)."""
    sock = socket.socket(fileno=fd)
    reader = sock.makefile("r", encoding="utf-8")
    prelude = os.environ.pop(PRELUDE_VARIABLE, "")
    modules = [m for m in os.environ.pop(PRELOAD_VARIABLE, ",".join(PRELOAD)).split(",") if m]
    base = dict(os.environ)
    refused = _preload(prelude, modules)
    codes = {}

    def reap():
        while True:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            codes[pid] = os.waitstatus_to_exitcode(status)

    def reply(obj):
        sock.sendall((json.dumps(obj) + "\n").encode())

    reply({"ready": refused is None, "why": refused})
    while True:
        if not select.select([sock], [], [], 1.0)[0]:
            reap()
            continue
        line = reader.readline()
        if not line:
            return 0
        request = json.loads(line)
        reap()
        if "status" in request:
            reply({"code": codes.get(request["status"])})
            continue
        if refused or _comparable(request["env"]) != _comparable(base) or not _same_folder(request["cwd"]):
            reply({"error": refused or "another environment or working folder"})
            continue
        ready, ready_w = os.pipe()
        pid = os.fork()
        if pid == 0:
            os.close(ready)
            reader.close()
            _child(sock, request, ready_w)
        os.close(ready_w)
        started = os.read(ready, 1)             # the child is in its own session before jupyter_client asks
        os.close(ready)
        if started:
            reply({"pid": pid})
        else:                                   # it failed before it became the kernel (and printed why)
            os.waitpid(pid, 0)
            reply({"error": "the forked child failed before the kernel started"})


# ------------------------------------------------------------------------------------------------ the client
class ForkedKernel:
    """What jupyter_client's LocalProvisioner uses of a kernel's ``Popen``, for a kernel the fork server forked
    (it is the server's child, not this process's, so its exit status comes from the server)."""

    stdin = stdout = stderr = None

    def __init__(self, pid, server):
        self.pid, self.returncode, self._server = pid, None, server

    def poll(self):
        if self.returncode is None:
            self.returncode = self._server.status(self.pid)
        return self.returncode

    def wait(self, timeout=None):
        end = None if timeout is None else time.monotonic() + timeout
        while self.poll() is None:
            if end is not None and time.monotonic() > end:
                raise subprocess.TimeoutExpired(f"kernel {self.pid}", timeout)
            time.sleep(0.02)
        return self.returncode

    def send_signal(self, signum):
        if self.poll() is None:
            os.kill(self.pid, signum)

    def terminate(self):
        self.send_signal(signal.SIGTERM)

    def kill(self):
        self.send_signal(signal.SIGKILL)


class ForkServer:
    """The fork server of this process (started by :func:`launch_kernel` on the first kernel it can fork)."""

    def __init__(self, env, cwd, prelude="", preload=PRELOAD):
        mine, theirs = socket.socketpair()
        env = dict(env, **{PRELUDE_VARIABLE: prelude, PRELOAD_VARIABLE: ",".join(preload)})
        self.process = subprocess.Popen([sys.executable, "-m", "rotorlib._kernel_forkserver", str(theirs.fileno())],
                                        pass_fds=[theirs.fileno()], env=env, cwd=cwd, stdin=subprocess.DEVNULL)
        theirs.close()
        self._sock, self._reader, self._lock = mine, mine.makefile("r", encoding="utf-8"), threading.Lock()
        hello = self._read()
        self.why_not = None if hello.get("ready") else hello.get("why", "it did not start")

    def _read(self):
        line = self._reader.readline()
        if not line:
            raise ConnectionError("the kernel fork server has exited")
        return json.loads(line)

    def _ask(self, obj):
        with self._lock:
            self._sock.sendall((json.dumps(obj) + "\n").encode())
            return self._read()

    def fork(self, cmd, env, cwd):
        """A :class:`ForkedKernel` running ``cmd`` (``python -m ipykernel_launcher ...``), or None where the server
        cannot fork it as launched."""
        try:
            answer = self._ask({"fork": list(cmd), "env": env, "cwd": cwd})
        except (OSError, ValueError) as err:    # the server is gone: launch this kernel and the next ones
            self.why_not = f"the fork server failed: {err}"
            return None
        return ForkedKernel(answer["pid"], self) if "pid" in answer else None

    def status(self, pid):
        try:
            return self._ask({"status": pid})["code"]
        except (OSError, ValueError):           # the server is gone: its children were handed to init
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                return -signal.SIGKILL
            return None

    def close(self):
        """Close the socket (the server then exits) and wait for the server."""
        self._reader.close()                    # a socket's file stays open while a makefile() of it is
        self._sock.close()
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()


#: this process's fork servers by working folder (a notebook's kernel starts in the notebook's folder)
_SERVERS: "dict[str, ForkServer | None]" = {}


def _server(env, cwd):
    """The fork server for kernels started in ``cwd``, started now with ``env`` if there is none yet; None if it
    could not start."""
    if cwd not in _SERVERS:
        from rotorlib._pytest_startup import KERNEL_PRELUDE, PROFILE_MARK
        prelude = KERNEL_PRELUDE if env.get("IPYTHONDIR") and env.get("IPYTHONDIR") == env.get(PROFILE_MARK) else ""
        try:
            _SERVERS[cwd] = ForkServer(_comparable(env), cwd, prelude, PRELOAD)
        except (OSError, ValueError):
            _SERVERS[cwd] = None
        else:
            import atexit
            atexit.register(_SERVERS[cwd].close)
    return _SERVERS[cwd]


def launch_kernel(cmd, stdin=None, stdout=None, stderr=None, env=None, independent=False, cwd=None, **kw):
    """jupyter_client's ``launch_kernel`` (``jupyter_client.launcher``), forking the kernel from this process's fork
    server where that gives the same kernel (see the module's docstring), else launching it as jupyter_client does.
    Installed into ``jupyter_client.provisioning.local_provisioner`` by :func:`install`."""
    from jupyter_client.launcher import launch_kernel as launch
    if (ENABLED and os.environ.get(OFF, "1") != "0" and os.name == "posix" and not independent and not kw
            and (stdin, stdout, stderr) == (None, None, None) and _is_kernel_command(cmd)):
        folder = os.path.realpath(os.fspath(cwd) if cwd is not None else os.getcwd())
        forked_env = dict(os.environ if env is None else env, JPY_PARENT_PID=str(os.getpid()))
        server = _server(forked_env, folder)
        kernel = server.fork(cmd, forked_env, folder) if server is not None and server.why_not is None else None
        if kernel is not None:
            return kernel
    # as jupyter_client launches it (the arguments untouched)
    return launch(cmd, stdin=stdin, stdout=stdout, stderr=stderr, env=env, independent=independent, cwd=cwd, **kw)


def install():
    """Make jupyter_client's local provisioner launch kernels through :func:`launch_kernel`. Returns whether
    jupyter_client is installed."""
    try:
        from jupyter_client.provisioning import local_provisioner
    except ImportError:
        return False
    local_provisioner.launch_kernel = launch_kernel
    return True


if __name__ == "__main__":
    sys.exit(serve(int(sys.argv[1])))
