"""Notebook 10's explorer as a person meets it: JupyterLab and the voila dashboard in headless Chromium.

Playwright drives Debian's ``chromium`` (no browser download; one browser for the module, a fresh
context -- cookies, cache, storage -- per page): the test starts JupyterLab on
127.0.0.1 on a free port, opens a copy of notebooks/10_explorer.ipynb, runs all cells, moves
every control of both rotors' explorers at least twice (arrow keys on two of the didactic rotor's
sliders and page keys on the other two, arrow keys on the commercial rotor's, Enter in the text boxes,
the material menu), and
asserts that the plot's pixels changed after every move, that refused values (out of range, not a
number) leave the plot unchanged, put their box back at the value in use and keep one message line
per box without moving the plot, and that no widget error, page error or console error appeared;
then it saves the notebook with its outputs (as JupyterLab's autosave does), closes it, shuts its
kernel down, opens the saved file again from the file browser (a new panel, widget manager and
kernel: the widget models are gone) and, once the widget manager has given up on every saved view,
asserts a clean still with a one-line hint per explorer and no "Error displaying widget". Each move's latency
is measured in the page, from the input event to the first animation frame whose canvas pixels
differ (``requestAnimationFrame`` polling of the ipympl canvas). Then the teaching dashboard
(``python -m rotorlib.paper.dashboard``, voila; started with the JupyterLab test, so that it and its
preheated kernel come up meanwhile) is opened, once voila, its kernel and the browser are idle: the time
from the navigation to the explorer drawn is measured with the CPU the browser and the server used meanwhile and the share of a
core a busy loop got just before (all recorded; only a stall, three times ``DASHBOARD_OPEN_S`` scaled by
that share, fails), the page must ask nothing of any other host (the test machine is offline), show
no code, and be live (one slider and the menu moved). The medians go to
``browser-latency.json`` in ``$ROTORLIB_BENCH_DIR`` (default: the current directory), a generated
file, never committed; the latency goal is judged from that file (``python -m rotorlib.bench``
prints it), not asserted here.

Without chromium (or playwright) the test skips with one line -- except in CI (``CI=true``),
where that fails. Every server the test starts is stopped by its process group: asked to (SIGTERM) when its
test is done, waited for (SIGKILL if it lingers) at the session's end.
"""
import functools
import http.cookiejar
import json
import os
import pathlib
import platform
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request

import pytest

from rotorlib.paper.bench import browser as bench_browser

pytestmark = pytest.mark.browser

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "10_explorer.ipynb"
ROTORS = ("didactic", "commercial")
NUMBERS = ("h1", "h2", "m", "T")
CHROMIUM_ARGS = ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]
# the servers' kernels talk to them over Unix sockets (in JUPYTER_RUNTIME_DIR), not TCP: jupyter_client picks a
# kernel's TCP ports by binding port 0 and releasing it, and the kernel binds them later -- in between, another
# kernel starting on the machine or one of the browser's many outgoing connections may take one (seen once in a
# full run: "ZMQError: Address already in use" in lab.log, the kernel dead, the test timed out). What the page
# sees, the websocket to the server, is the same.
KERNEL_TRANSPORT = ["--KernelManager.transport=ipc"]
MOVE_TIMEOUT_MS = 30_000      # a move whose plot has not changed by then fails the test
RUN_ALL_TIMEOUT_MS = 240_000
# moves per control in JupyterLab: one (away, back) pair per slider -- arrow keys (one step) on h1 and m, page keys
# (several steps) on h2 and T of the didactic rotor (PAGE_KEYS), arrow keys on the commercial one's (the page keys'
# code path is the same) -- so that every control of each rotor has 2 moves for its median and both kinds of key
# are pressed; N_MATERIAL menu choices (there and back). Each move is asserted (the plot changed, no error); the
# latency file holds each control's median and maximum over its moves.
PAGE_KEYS = {"didactic": ("h2", "T"), "commercial": ()}
N_MATERIAL = 2
LATENCY = {}                  # rotor -> control -> [ms], filled by the tests, written to the JSON file
WALL = {}

# In the page: arm a latency measurement for the next input event of a kind (optionally one key):
# snapshot the canvas pixels, note the event's time (capture phase, before any handler), then poll
# on every animation frame until the pixels differ.
ARM_JS = """([root, evType, key]) => {
  const cv = document.querySelector(root + ' .rotorlib-canvas canvas');
  const ctx = cv.getContext('2d');
  const snap = () => new Uint32Array(ctx.getImageData(0, 0, cv.width, cv.height).data.buffer);
  const before = snap();
  const st = window.__rl = {t0: null, t1: null, changed: false, frames: 0, cancelled: false};
  const onEv = (e) => { if (st.t0 === null && (!key || e.key === key)) st.t0 = performance.now(); };
  document.addEventListener(evType, onEv, {capture: true});
  const tick = () => {
    if (st.cancelled) return;
    st.frames++;
    if (st.t0 !== null) {
      const now = snap();
      let diff = now.length !== before.length;
      for (let i = 0; !diff && i < now.length; i++) diff = now[i] !== before[i];
      if (diff) { st.t1 = performance.now(); st.changed = true;
                  document.removeEventListener(evType, onEv, {capture: true}); return; }
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}"""


# ------------------------------------------------------------------------------------ set-up
def _browser():
    """(sync_playwright, chromium path), or skip (fail in CI) with one line."""
    ci = os.environ.get("CI", "").lower() == "true"
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        (pytest.fail if ci else pytest.skip)("playwright is not installed (pip install playwright)")
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        (pytest.fail if ci else pytest.skip)("chromium not found: install Debian's chromium (apt-get install chromium)")
    return sync_playwright, path


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_ready(port, path, proc, timeout=120.0):
    """Wait until the server answers GET `path` with 200 (or, for path None, accepts a connection)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc.poll() is not None:
            raise RuntimeError(f"server exited with {proc.returncode} before it was ready on port {port}")
        try:
            if path is None:
                with socket.create_connection(("127.0.0.1", port), timeout=2):
                    return
            with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=2) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.3)
    raise RuntimeError(f"server not ready on port {port} within {timeout:.0f} s")


def _start_session(port, path):
    """Start the notebook's kernel on the server (POST /api/sessions, the kernel its metadata names), as JupyterLab
    does when it opens a notebook that has none; the page then connects to that session."""
    kernel = json.loads((ROOT / "notebooks" / path).read_text())["metadata"]["kernelspec"]["name"]
    jar = http.cookiejar.CookieJar()
    opener = urllib.request.build_opener(urllib.request.HTTPCookieProcessor(jar))
    opener.open(f"http://127.0.0.1:{port}/lab", timeout=60).close()          # sets the _xsrf cookie
    xsrf = next(c.value for c in jar if c.name == "_xsrf")
    body = json.dumps({"path": path, "name": path, "type": "notebook", "kernel": {"name": kernel}}).encode()
    req = urllib.request.Request(f"http://127.0.0.1:{port}/api/sessions", data=body, method="POST",
                                 headers={"Content-Type": "application/json", "X-XSRFToken": xsrf})
    with opener.open(req, timeout=60) as r:
        assert r.status == 201, r.status


def _stop(proc):
    """Stop a server started in its own session: SIGTERM to its process group (jupyter_server and
    voila then shut their kernels down), SIGKILL if it lingers."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)


@pytest.fixture(scope="module")
def workdir(_reaper):
    d = pathlib.Path(tempfile.mkdtemp(prefix="rotorlib-browser-"))
    (d / "root").mkdir()
    shutil.copy(NOTEBOOK, d / "root" / NOTEBOOK.name)     # Lab may autosave: never touch the repository's copy
    settings = d / "config" / "lab" / "user-settings" / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True)
    (settings / "notification.jupyterlab-settings").write_text(json.dumps({"fetchNews": "false",
                                                                           "checkForUpdates": False}))
    yield d
    _reaper[1].append(d)          # removed once the servers working in it have exited


def _env(workdir):
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(workdir / "config"), JUPYTER_RUNTIME_DIR=str(workdir / "runtime"),
               JUPYTERLAB_SETTINGS_DIR=str(workdir / "config" / "lab" / "user-settings"),
               JUPYTERLAB_WORKSPACES_DIR=str(workdir / "config" / "lab" / "workspaces"),
               OPENBLAS_NUM_THREADS=os.environ.get("OPENBLAS_NUM_THREADS", "1"))
    env.pop("MPLBACKEND", None)       # the kernel picks its own (inline); CI exports Agg for the test process
    # the servers' kernels are a user's: IPython's defaults (debugger, history) in a fresh IPYTHONDIR, not the
    # test-only profile rotorlib._pytest_startup gives nbmake's kernels (JupyterLab's debugger panel asks a kernel
    # without debugpy for its state and logs a console error)
    env["IPYTHONDIR"] = str(workdir / "ipython")
    env.pop("ROTORLIB_TEST_IPYTHONDIR", None)
    return env


def _start_server(cmd, workdir, log_name):
    """Start a server in its own session (stopped by :func:`_stop`), its output into ``workdir/log_name``; the
    caller waits for it (:func:`_wait_ready`) once it has started the browser, which comes up meanwhile."""
    log = open(workdir / log_name, "w")
    return subprocess.Popen(cmd, cwd=workdir / "root", env=_env(workdir), stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)


class Servers:
    """The servers of the module. :meth:`dashboard` starts the dashboard's voila server once (idempotent): the
    JupyterLab test starts it early, so that voila and its preheated kernel come up while that test waits on its
    browser; the dashboard test starts it (if not yet) and waits for it. :meth:`stop_later` asks a server to stop
    (SIGTERM to its group) without waiting: its shutdown overlaps what follows. All are asked to stop at the
    module's end and waited for at the session's end."""

    def __init__(self, workdir):
        self.workdir, self.voila, self.port, self.stopping = workdir, None, None, []

    def dashboard(self):
        if self.voila is None:
            self.port = _free_port()
            self.voila = _start_server([sys.executable, "-m", "rotorlib.paper.dashboard", "--no-browser",
                                        f"--port={self.port}", "--Voila.ip=127.0.0.1", "--Voila.port_retries=0",
                                        *KERNEL_TRANSPORT],
                                       self.workdir, "dashboard.log")
        return self.voila, self.port

    def stop_later(self, proc):
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
        self.stopping.append(proc)

    def close(self):
        if self.voila is not None and self.voila not in self.stopping:
            self.stop_later(self.voila)


@pytest.fixture(scope="session")
def _reaper():
    """(servers asked to stop, folders): at the session's end the servers are waited for (SIGKILL if they linger),
    then the folders removed -- so that a server's shutdown (its kernels' too: several seconds on a loaded machine)
    overlaps the tests that follow instead of holding the worker."""
    procs, dirs = [], []
    yield procs, dirs
    for proc in procs:
        _stop(proc)
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)
    assert all(proc.returncode is not None for proc in procs)


@pytest.fixture(scope="module")
def servers(workdir, _reaper):
    s = Servers(workdir)
    yield s
    s.close()
    _reaper[0].extend(s.stopping)


class PageWatch:
    """Collect page errors, console errors and failed requests of a page.

    A failed request to another host (the test machine is offline) is listed in ``external`` and
    its console line is not counted here: JupyterLab may ask for news or extensions, which says
    nothing about the explorer; the dashboard test asserts that ``external`` stays empty. Any
    failed request to the local server, and every other console error, is an error."""

    def __init__(self, page):
        self.errors, self.external, self._failed_local = [], [], []
        page.on("pageerror", lambda e: self.errors.append(f"page error: {e}"))
        page.on("console", self._console)
        page.on("requestfailed", self._failed)

    def _failed(self, request):
        if request.url.startswith(("http://127.0.0.1", "ws://127.0.0.1")):
            self.errors.append(f"request failed: {request.url} ({request.failure})")
        else:
            self.external.append(request.url)

    def _console(self, m):
        if m.type != "error":
            return
        url = (m.location or {}).get("url", "")
        offline = "net::ERR_NAME_NOT_RESOLVED" in m.text or "net::ERR_INTERNET_DISCONNECTED" in m.text
        if offline and not url.startswith("http://127.0.0.1"):
            return                                            # an external resource, listed in .external
        self.errors.append(f"console {m.type}: {m.text} ({url})")

    def check(self, where):
        assert not self.errors, f"{where}: " + "; ".join(self.errors[:5])


def _kernel_ready(page, timeout_s=120.0):
    """Wait until the notebook's kernel reports idle in the status bar; accept the default kernel
    if JupyterLab asks for one."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        dialog = page.locator(".jp-Dialog")
        if dialog.count() and dialog.first.is_visible():
            page.locator(".jp-Dialog .jp-mod-accept").first.click()
        bar = page.locator("#jp-main-statusbar")
        if bar.count() and "| Idle" in bar.inner_text() and \
                page.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']").count():
            return
        page.wait_for_timeout(250)
    raise AssertionError(f"the notebook's kernel did not become idle within {timeout_s:.0f} s")


WARM_URL = "data:text/html,<p>the browser is up</p>"


class Chromium:
    """One headless Chromium for the module, launched on first use (by the JupyterLab test, while its server
    starts), and a fresh browser context per page: its own cookies, cache and storage, as a new profile has.
    :meth:`warm` opens a context ahead of its test, on a blank page (a new window's processes start up for
    several CPU-seconds): the JupyterLab test does so for the dashboard's visitor."""

    def __init__(self):
        self.pw = self.browser = None
        self.warmed = {}

    def new_context(self):
        if self.browser is None:
            sync_playwright, chromium = _browser()
            self.pw = sync_playwright().start()
            self.browser = self.pw.chromium.launch(executable_path=chromium, headless=True, args=CHROMIUM_ARGS)
        return self.browser.new_context(viewport={"width": 1400, "height": 1000})

    def warm(self, name):
        if name not in self.warmed:
            ctx = self.new_context()
            page = ctx.new_page()
            page.goto(WARM_URL)
            self.warmed[name] = ctx, page
        return self.warmed[name]

    def close(self):
        if self.browser is not None:
            self.browser.close()
        if self.pw is not None:
            self.pw.stop()


@pytest.fixture(scope="module")
def chromium():
    c = Chromium()
    yield c
    c.close()


def _open_page(chromium, failing, name):
    """(context, page, watch): a page in a fresh browser context (the one warmed for `name`, if any), watched
    for errors and kept for the failure report."""
    if name in chromium.warmed:
        ctx, page = chromium.warmed.pop(name)
    else:
        ctx = chromium.new_context()
        page = ctx.new_page()
    failing.pages.append((page, name))
    return ctx, page, PageWatch(page)


# ------------------------------------------------------------------------------------ moves
def _measure(page, root, ev, key, action, what):
    """Latency [ms] from the next `ev` input event (key `key`) to changed canvas pixels."""
    page.evaluate(ARM_JS, [root, ev, key])
    action()
    try:
        page.wait_for_function("() => window.__rl.changed", timeout=MOVE_TIMEOUT_MS, polling="raf")
    except Exception:
        st = page.evaluate("() => ({t0: window.__rl.t0, frames: window.__rl.frames})")
        page.evaluate("() => { window.__rl.cancelled = true; }")
        raise AssertionError(f"{what}: the plot did not change within {MOVE_TIMEOUT_MS / 1e3:.0f} s "
                             f"(input event seen: {st['t0'] is not None}, frames polled: {st['frames']})") from None
    return page.evaluate("() => window.__rl.t1 - window.__rl.t0")


KERNEL_IDLE_JS = "() => !document.querySelector(\".jp-Notebook-ExecutionIndicator[data-status='busy']\")"


def _unchanged(page, root, action, answered, ms=400):
    """True if the canvas pixels stay unchanged from `action` until `ms` after `answered()` returns (it waits for
    the kernel's answer to the action) and the kernel is idle (the callback has finished: all it sent is in the
    page). ExplorerUI.update sends a redraw before it resets the boxes, so a redraw would be in the page when the
    answer is; `ms` gives the browser the frames to decode and paint it: 3 times a whole move (input event, kernel,
    paint: ~130 ms) on an idle machine."""
    page.evaluate(ARM_JS, [root, "keydown", "Enter"])
    action()
    answered()
    page.wait_for_function(KERNEL_IDLE_JS, timeout=MOVE_TIMEOUT_MS, polling=50)
    page.wait_for_timeout(ms)
    changed = page.evaluate("() => { window.__rl.cancelled = true; return window.__rl.changed; }")
    return not changed


def _settle(page, root, quiet_ms=600, timeout_s=90.0):
    """Wait until the kernel is idle and the canvas has not changed for `quiet_ms` (the view's
    initial full draws, queued behind the cells, are done: the kernel was busy answering them, so once
    it is idle only the browser's paint can be pending; `quiet_ms` is over 4 times a whole move on an idle
    machine; on the reference machine on 2026-12-21, at loads of 3-5 per CPU, none of 5 settles in 2 runs saw
    a change in its first window, then 1.5 s)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        if page.locator(".jp-Notebook-ExecutionIndicator[data-status='busy']").count() == 0:
            page.evaluate(ARM_JS, [root, "rotorlib-never", None])
            page.evaluate("() => { window.__rl.t0 = performance.now(); }")     # watch from now on
            page.wait_for_timeout(quiet_ms)
            if not page.evaluate("() => { window.__rl.cancelled = true; return window.__rl.changed; }"):
                return
        else:
            page.wait_for_timeout(200)
    raise AssertionError(f"{root}: the page did not settle within {timeout_s:.0f} s")


def _message(page, root):
    return page.locator(f"{root} .rotorlib-message").inner_text()


def _check_no_internal_error(page, root, what):
    msg = _message(page, root)
    assert "Internal error" not in msg, f"{what}: {msg}"


def _slider_moves(page, root, name, n_pairs, page_keys=False):
    """Keyboard moves of one slider: pairs of (away from the nearer bound, back), arrow keys
    (one step) alternating with page keys (several steps), page keys first if `page_keys`. Returns the latencies [ms]."""
    handle = page.locator(f"{root} .rotorlib-{name}-slider .noUi-handle")
    handle.scroll_into_view_if_needed()
    lo, hi, now = (float(handle.get_attribute(a)) for a in ("aria-valuemin", "aria-valuemax", "aria-valuenow"))
    up = now < 0.5 * (lo + hi)
    out = []
    for k in range(n_pairs):
        step = ("ArrowRight", "ArrowLeft") if (k + page_keys) % 2 == 0 else ("PageUp", "PageDown")
        for key in (step if up else step[::-1]):
            handle.focus()
            out.append(_measure(page, root, "keydown", key, lambda: page.keyboard.press(key),
                                f"{root} {name} slider, {key}"))
            _check_no_internal_error(page, root, f"{root} {name} {key}")
    return out


def _typed_move(page, root, name):
    """Type a valid value (30 % or 70 % into the range, whichever is farther from the current one)."""
    handle = page.locator(f"{root} .rotorlib-{name}-slider .noUi-handle")
    lo, hi, now = (float(handle.get_attribute(a)) for a in ("aria-valuemin", "aria-valuemax", "aria-valuenow"))
    a, b = lo + 0.3 * (hi - lo), lo + 0.7 * (hi - lo)
    text = f"{a if abs(a - now) > abs(b - now) else b:.1f}"
    box = page.locator(f"{root} .rotorlib-{name}-box input")
    box.scroll_into_view_if_needed()

    def act():
        box.fill(text)
        box.press("Enter")
    lat = _measure(page, root, "keydown", "Enter", act, f"{root} {name} box, typed {text!r}")
    _check_no_internal_error(page, root, f"{root} {name} typed")
    assert "Not updated" not in _message(page, root), _message(page, root)
    return lat


def _material_moves(page, root, n):
    select = page.locator(f"{root} .rotorlib-material select")
    select.scroll_into_view_if_needed()
    out = []
    for k in range(n):
        target = "Neoprene" if select.input_value() == "Butylic" else "Butylic"
        out.append(_measure(page, root, "change", None, lambda: select.select_option(target),
                            f"{root} material -> {target}"))
        _check_no_internal_error(page, root, f"{root} material")
    return out


def _rejections(page, root):
    """Typed values a slider would clamp: no redraw, the box goes back to the value in use, one
    message line per refused box (all of them still explained after the next refusal), and the
    plot does not move on the page when a message appears."""
    canvas = page.locator(f"{root} .rotorlib-canvas canvas").first
    y0 = canvas.bounding_box()["y"]
    refused = []
    for name, text, expect in (("h1", "25", "h1 [mm] must be in"), ("m", "abc", "must be a real number"),
                               ("T", "-140", "T [degC] must be in")):
        box = page.locator(f"{root} .rotorlib-{name}-box input")
        box.scroll_into_view_if_needed()
        y0 = canvas.bounding_box()["y"]
        before = box.input_value()

        def act():
            box.fill(text)
            box.press("Enter")

        def box_back():            # the kernel put the box back at the value in use
            page.wait_for_function("([sel, v]) => document.querySelector(sel).value === v",
                                   arg=[f"{root} .rotorlib-{name}-box input", before], timeout=10_000)
        assert _unchanged(page, root, act, box_back), f"{root}: typing {text!r} into {name} redrew the plot"
        refused.append((name, expect))
        for n, e in refused:
            line = page.locator(f"{root} .rotorlib-message-{n}")
            assert line.count() == 1 and "Not updated" in line.inner_text() and e in line.inner_text(), \
                f"{root}: after typing {text!r} into {name}, the {n} line shows {line.all_inner_texts()!r}"
        assert canvas.bounding_box()["y"] == y0, f"{root}: the message for {name} moved the plot"
    return [n for n, _ in refused]


# In the page: true once at least `n` saved widget views are there and the widget manager has given up on each one's
# model -- jupyterlab-manager's final word, after its 2 s search in the new kernel: the view reads "Error displaying
# widget: model not found" (class jupyter-widgets) -- and no view still reads "Loading widget...".
GIVEN_UP_JS = """(n) => {
  const outs = [...document.querySelectorAll('.jp-OutputArea-output')];
  const dead = outs.filter(o => o.classList.contains('jupyter-widgets') && o.textContent.startsWith('Error displaying widget'));
  return dead.length >= n && !outs.some(o => o.textContent.startsWith('Loading widget'));
}"""


def _reopen_after_save(page, workdir):
    """Save the notebook with its outputs (what JupyterLab's autosave does), close it, shut its kernel down and
    open the saved file again from the file browser: a new notebook panel reads the file from disk, with a new
    widget manager and a new kernel, so the widget models are gone -- as for a reader who opens the saved notebook
    later. Each explorer must show a clean still with its one-line hint -- no "Error displaying widget: model not
    found", no "Loading widget..." -- once the widget manager has given up on every saved view."""
    saved = workdir / "root" / NOTEBOOK.name
    page.keyboard.press("Escape")
    page.keyboard.press("Control+s")
    t0 = time.monotonic()
    while "application/vnd.jupyter.widget-view+json" not in saved.read_text():
        assert time.monotonic() - t0 < 30, "the notebook was not saved with its outputs within 30 s"
        page.wait_for_timeout(250)
    tab = page.locator(".lm-DockPanel-tabBar .lm-TabBar-tab", has_text=NOTEBOOK.name)
    while "jp-mod-dirty" in (tab.get_attribute("class") or ""):       # until the save has finished
        # JupyterLab's autosave may have written the file while Ctrl+S was on its way: it then asks whether to
        # overwrite the file with the notebook open here -- which is what saving means
        dialog = page.locator(".jp-Dialog", has_text="File Changed")
        if dialog.count() and dialog.first.is_visible():
            dialog.locator("button", has_text="Overwrite").click()
        assert time.monotonic() - t0 < 60, "the notebook's save did not finish within 60 s"
        page.wait_for_timeout(100)
    tab.locator(".lm-TabBar-tabCloseIcon").click()
    tab.wait_for(state="detached", timeout=30_000)     # closed without a question: nothing was left unsaved
    assert page.locator(".jp-Notebook").count() == 0, "the notebook is still open after its tab was closed"
    page.evaluate("""async () => {
        const x = document.cookie.match(/_xsrf=([^;]+)/);
        const headers = x ? {'X-XSRFToken': decodeURIComponent(x[1])} : {};
        for (const s of await (await fetch('/api/sessions')).json())
            await fetch('/api/sessions/' + s.id, {method: 'DELETE', headers});
        if ((await (await fetch('/api/kernels')).json()).length) throw new Error('a kernel is still running');
    }""")
    page.locator(".jp-DirListing-item", has_text=NOTEBOOK.name).dblclick()
    _kernel_ready(page)
    stills = page.locator(".rotorlib-explorer-still")
    page.wait_for_function(f"() => document.querySelectorAll('.rotorlib-explorer-still').length >= {len(ROTORS)}",
                           timeout=60_000)
    page.wait_for_function(GIVEN_UP_JS, arg=len(ROTORS), timeout=60_000, polling=100)
    assert stills.count() == len(ROTORS), stills.count()
    for k in range(stills.count()):
        still = stills.nth(k)
        still.scroll_into_view_if_needed()
        assert still.is_visible() and still.locator("img").bounding_box()["height"] > 100
        hint = still.locator("p").inner_text()
        assert "sliders need a running kernel" in hint and still.locator("p").bounding_box()["height"] < 30, hint
    for bad in ("Error displaying widget", "Loading widget", "Model not found"):
        hits = page.get_by_text(bad)
        assert not any(hits.nth(k).is_visible() for k in range(hits.count())), f"reopened notebook shows {bad!r}"


def _record(rotor, control, values):
    LATENCY.setdefault(rotor, {}).setdefault(control, []).extend(values)


@functools.lru_cache(maxsize=None)
def _browser_version(chromium):
    try:
        return subprocess.run([chromium, "--version"], capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "chromium"


def _write_latency(chromium):
    out = pathlib.Path(os.environ.get("ROTORLIB_BENCH_DIR", ".")) / "browser-latency.json"
    from jupyterlab import __version__ as lab_version
    browser = _browser_version(chromium)
    data = {"schema": 1, "target_ms": 100.0, "browser": browser, "jupyterlab": f"JupyterLab {lab_version}",
            "machine": bench_browser.this_machine(), "host": platform.node(),
            "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "load_per_cpu": round(os.getloadavg()[0] / (os.cpu_count() or 1), 2), "wall_s": WALL,
            "latency_ms": {rotor: {c: {"median_ms": round(statistics.median(v), 1), "max_ms": round(max(v), 1),
                                       "moves": len(v)} for c, v in controls.items()}
                           for rotor, controls in LATENCY.items()}}
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1) + "\n")
    return out


def _shot(page, workdir, name, failure=False):
    """A screenshot of the page into `workdir` (a failure's, always) and into $ROTORLIB_BROWSER_SHOTS, if set; without
    it, a passing test's screenshots would go nowhere (`workdir` is removed), so none is taken."""
    keep = os.environ.get("ROTORLIB_BROWSER_SHOTS")
    if not (keep or failure):
        return
    path = workdir / f"{name}.png"
    page.screenshot(path=str(path), full_page=False)
    if keep:
        pathlib.Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.copy(path, pathlib.Path(keep) / path.name)


# ------------------------------------------------------------------------------------ tests
class Diagnose:
    """On an exception inside the block: a screenshot of each registered page and the servers' log
    tails, printed with the failure."""

    def __init__(self, workdir):
        self.workdir, self.pages = workdir, []

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            return False
        for page, name in self.pages:
            try:
                _shot(page, self.workdir, f"failure-{name}", failure=True)
                print(f"screenshot: {self.workdir / f'failure-{name}.png'}")
            except Exception as e:          # noqa: BLE001 - best-effort diagnostics
                print(f"no screenshot: {e}")
        for log in self.workdir.glob("*.log"):
            print(f"--- {log.name} (tail)\n" + "\n".join(log.read_text().splitlines()[-30:]))
        return False


def test_explorer_live_in_jupyterlab(workdir, servers, chromium, request):
    """Run notebook 10 in JupyterLab, move every control of both explorers, measure latency."""
    _, chromium_path = _browser()
    dashboard_next = any(item.name == "test_dashboard_opens_offline_and_is_live" for item in request.session.items
                         ) and servers.voila is None     # selected, and not run yet
    if dashboard_next:
        servers.dashboard()       # for the dashboard test: voila and its preheated kernel come up meanwhile
    t_start = time.monotonic()
    port = _free_port()
    lab = _start_server([sys.executable, "-m", "jupyter", "lab", "--no-browser", "--allow-root",
                         f"--ServerApp.port={port}", "--ServerApp.ip=127.0.0.1", "--ServerApp.token=",
                         "--ServerApp.password=", "--ServerApp.port_retries=0", "--ServerApp.root_dir=.",
                         *KERNEL_TRANSPORT],
                        workdir, "lab.log")
    try:
        with Diagnose(workdir) as failing:
            ctx, page, watch = _open_page(chromium, failing, "lab")     # while the server starts
            if dashboard_next:
                chromium.warm("dashboard")     # the dashboard's visitor: a browser window already up and idle
            _wait_ready(port, "/api/status", lab)
            WALL["lab_server_and_browser_up"] = round(time.monotonic() - t_start, 1)
            _start_session(port, NOTEBOOK.name)      # the kernel starts while the page loads; the page joins it
            page.goto(f"http://127.0.0.1:{port}/lab/tree/{NOTEBOOK.name}")
            _kernel_ready(page)
            WALL["lab_page_and_kernel_up"] = round(time.monotonic() - t_start, 1)
            page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
            page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
            page.wait_for_selector(".jp-OutputArea-output:has-text('all checks passed')", timeout=RUN_ALL_TIMEOUT_MS)
            WALL["lab_cells_run"] = round(time.monotonic() - t_start, 1)
            assert page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.error']").count() == 0
            for bad in ("Error displaying widget", "Model not found"):
                assert page.get_by_text(bad).count() == 0, bad
            for rotor in ROTORS:
                page.wait_for_function(f"() => {{ const c = document.querySelector('.rotorlib-explorer-{rotor} "
                                       f".rotorlib-canvas canvas'); return c && c.width > 0; }}", timeout=60_000)
            watch.check("after running all cells")
            t_run = time.monotonic()
            for rotor in ROTORS:
                root = f".rotorlib-explorer-{rotor}"
                page.locator(root).scroll_into_view_if_needed()
                _settle(page, root)
                if rotor == "didactic":
                    _rejections(page, root)
                    page.locator(f"{root} .rotorlib-message").scroll_into_view_if_needed()
                    _shot(page, workdir, "lab-refused")
                for name in NUMBERS:
                    _record(rotor, name, _slider_moves(page, root, name, n_pairs=1, page_keys=name in PAGE_KEYS[rotor]))
                _record(rotor, "material", _material_moves(page, root, N_MATERIAL))
                _record(rotor, "typed (h1, h2, m, T)", [_typed_move(page, root, name) for name in NUMBERS])
                page.locator(root).scroll_into_view_if_needed()
                _shot(page, workdir, f"lab-{rotor}")
                watch.check(f"after moving the {rotor} explorer")
            # the kernel's side: no callback raised (ExplorerUI.errors)
            page.locator(".jp-Cell").last.locator(".jp-InputPrompt").click()     # select it (command mode)
            page.keyboard.press("Escape")
            page.keyboard.press("b")                                               # new cell below
            page.keyboard.press("Enter")                                           # edit it
            page.keyboard.insert_text("print('callback errors:', len(ui.errors) + len(ui_c.errors))")
            page.keyboard.press("Shift+Enter")
            out = page.locator(".jp-OutputArea-output:has-text('callback errors:')")
            out.wait_for(timeout=60_000)
            assert out.inner_text().strip() == "callback errors: 0", out.inner_text()
            watch.check("after the moves")
            t_moves = time.monotonic()
            _reopen_after_save(page, workdir)
            _shot(page, workdir, "lab-reopened")
            # jupyterlab-manager logs each saved widget view whose model is gone ("widget model not
            # found") to the console; what the reader sees instead -- the still, no error text -- is
            # what _reopen_after_save asserts
            watch.errors = [e for e in watch.errors if "widget model not found" not in e]
            watch.check("after reopening the saved notebook")
            ctx.close()
        WALL["lab_run_all"] = round(t_run - t_start, 1)
        WALL["lab_moves"] = round(t_moves - t_run, 1)
        WALL["lab_reopen"] = round(time.monotonic() - t_moves, 1)
    finally:
        servers.stop_later(lab)   # its shutdown (and its kernel's) overlaps the next test; waited for at the end
        _write_latency(chromium_path)


def _cpu_times():
    """{pid: (parent pid, CPU time [s] used so far)} of every process (utime + stime from /proc/PID/stat)."""
    tick, out = os.sysconf("SC_CLK_TCK"), {}
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        out[int(stat.parent.name)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) / tick)   # fields 4, 14, 15
    return out


def _tree(procs, root, skip=()):
    """{pid: CPU [s]} of `root` and its descendants, without the subtrees of the pids in `skip`. (A tree, not a
    process group: jupyter_client starts each kernel in a session of its own.)"""
    kids = {}
    for pid, (parent, _) in procs.items():
        kids.setdefault(parent, []).append(pid)
    out, todo = {}, [root]
    while todo:
        pid = todo.pop()
        if pid not in skip:
            out[pid] = procs[pid][1] if pid in procs else 0.0
            todo += kids.get(pid, [])
    return out


def _cpu_split(server, others=()):
    """(CPU [s] used so far by the server and its kernels, {pid: CPU [s]} of the browser's processes: this
    process's other descendants -- Playwright's driver and the Chromium it starts -- but the server and the
    processes `others`, with theirs)."""
    procs = _cpu_times()
    browser = _tree(procs, os.getpid(), skip={server.pid, *(p.pid for p in others)})
    browser.pop(os.getpid(), None)
    return sum(_tree(procs, server.pid).values()), browser


def _wait_quiet(server, stopping=(), server_s=1.5, browser_s=1.0, step_s=0.25, timeout_s=120.0):
    """Wait until the servers asked to stop (`stopping`) have exited, the server and its kernels have used (almost)
    no CPU for the last `server_s` (voila's preheated kernel has run the dashboard's cells; else fail after
    `timeout_s`) and the browser's processes almost none for the last `browser_s` (given up, as a busy machine
    may never be quiet, after `timeout_s`). One window of samples for all: the conditions hold at the same moment."""
    t0, samples = time.monotonic(), []
    while True:
        now = time.monotonic()
        srv_cpu, brw_cpu = _cpu_split(server, stopping)
        samples.append((now, srv_cpu, sum(brw_cpu.values())))

        def used(window_s, k):       # CPU-s over the last window_s, None while the samples are shorter
            old = [s for s in samples if s[0] <= now - window_s]
            return None if not old else samples[-1][k] - old[-1][k]
        srv, brw = used(server_s, 1), used(browser_s, 2)
        server_quiet = srv is not None and srv < 0.05 * server_s and all(p.poll() is not None for p in stopping)
        if server_quiet and ((brw is not None and brw < 0.1 * browser_s) or now - t0 > timeout_s):
            return
        if now - t0 > timeout_s:
            raise AssertionError(f"the dashboard's server was still busy after {timeout_s:.0f} s")
        time.sleep(step_s)


def _cpu_share(seconds=0.5):
    """Wall time per CPU second of a busy loop in this process now: 1 on a free core, ~N when N jobs share it."""
    t0, c0 = time.perf_counter(), time.process_time()
    while time.process_time() - c0 < seconds:
        pass
    return (time.perf_counter() - t0) / (time.process_time() - c0)


DRAWN_JS = """(root) => { const c = document.querySelector(root + ' .rotorlib-canvas canvas');
  if (!c || !c.width) return false;
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  for (let i = 3; i < d.length; i += 4 * 97) if (d[i]) return true;
  return false; }"""
DASHBOARD_OPEN_S = 5.0        # s, navigation to the explorer drawn: the target on an idle machine (recorded, see below)


def test_dashboard_opens_offline_and_is_live(workdir, servers, chromium):
    """`python -m rotorlib.paper.dashboard`: a page with the explorer, its readout and guidance, no code,
    no request beyond the local server, drawn within DASHBOARD_OPEN_S of the navigation."""
    _, chromium_path = _browser()
    t_start = time.monotonic()
    voila, port = servers.dashboard()       # started by the JupyterLab test, if that ran first
    try:
        with Diagnose(workdir) as failing:
            ctx, page, watch = _open_page(chromium, failing, "dashboard")     # while voila starts (if not yet)
            root = ".rotorlib-explorer-didactic"
            # the visitor's browser is already running: a first page brings up Chromium's renderer, GPU and
            # network processes (with a fresh profile, their start-up would otherwise be counted in the
            # dashboard's time: most of the browser's CPU during the navigation, measured on the reference machine);
            # after the JupyterLab test, the browser itself is up, and this context is new
            if page.url != WARM_URL:
                page.goto(WARM_URL)
            _wait_ready(port, None, voila)
            WALL["dashboard_server_up"] = round(time.monotonic() - t_start, 1)
            _wait_quiet(voila, servers.stopping)    # JupyterLab has exited, voila's preheated kernel has run the
            #                                         page's cells, the browser is idle
            WALL["dashboard_quiet"] = round(time.monotonic() - t_start, 1)
            load = os.getloadavg()[0] / (os.cpu_count() or 1)
            share = _cpu_share()
            s0, b0 = _cpu_split(voila, servers.stopping)
            t0 = time.monotonic()
            page.goto(f"http://127.0.0.1:{port}/", timeout=RUN_ALL_TIMEOUT_MS)
            page.wait_for_function(DRAWN_JS, arg=root, timeout=RUN_ALL_TIMEOUT_MS, polling=50)
            opened = time.monotonic() - t0
            s1, b1 = _cpu_split(voila, servers.stopping)
            browser_cpu = sum(b1[p] - b0.get(p, 0.0) for p in b1)
            # where the time goes: the browser's processes (voila's page, ~100 scripts), or the server and its kernel
            # (voila renders and runs the notebook before the visit: preheated kernel); and how busy the machine was
            WALL["dashboard_open"] = round(opened, 2)
            WALL["dashboard_open_load_per_cpu"] = round(load, 2)
            WALL["dashboard_open_browser_cpu_s"] = round(browser_cpu, 2)
            WALL["dashboard_open_server_cpu_s"] = round(s1 - s0, 2)
            WALL["dashboard_open_wall_per_cpu_s"] = round(share, 2)
            print(f"dashboard: explorer drawn {opened:.2f} s after the navigation (1-min load {load:.2f} per CPU; "
                  f"a busy loop got 1/{share:.1f} of a core); CPU meanwhile: browser {browser_cpu:.2f} s, "
                  f"voila and its kernel {s1 - s0:.2f} s")
            body = page.locator("body").inner_text()
            assert "explorer(" not in body and page.locator(".jp-CodeCell .jp-InputArea, .jp-CodeMirrorEditor").count() == 0
            for text in ("Sliders", "Boxes", "peak displacement amplitude", "static sag"):
                assert text in body, f"the dashboard does not show {text!r}"
            for text in ("all checks passed", "Executing", "median", "Traceback"):
                assert text not in body, f"the dashboard shows {text!r}"
            assert page.locator(".rotorlib-explorer-still").count() == 0      # always live: no still
            _settle(page, root)
            _record("dashboard", "h1", _slider_moves(page, root, "h1", n_pairs=1))
            _record("dashboard", "material", _material_moves(page, root, 2))
            _shot(page, workdir, "dashboard")
            watch.check("dashboard")
            assert not watch.external, f"the dashboard asked other hosts (offline: failed): {sorted(set(watch.external))}"
            ctx.close()
        WALL["dashboard"] = round(time.monotonic() - t_start, 1)
    finally:
        servers.stop_later(voila)
        _write_latency(chromium_path)
    # the 5 s target is a figure of the reference machine when idle (README, *Teaching dashboard*; recorded in
    # browser-latency.json with the CPU it took), not a pass mark: a page that needs a few CPU-seconds of the
    # browser cannot promise a wall time on a shared machine. What fails is a stall: more than three times the
    # target, scaled by the share of a core a busy loop got just before the navigation.
    bound = 3 * DASHBOARD_OPEN_S * max(1.0, share)
    assert opened <= bound, (f"the dashboard took {opened:.1f} s to draw the explorer (bound {bound:.0f} s; a busy loop "
                             f"got 1/{share:.1f} of a core, 1-min load {load:.2f} per CPU)")
