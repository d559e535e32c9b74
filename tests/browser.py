"""Screenshots of a page with Debian's headless Chromium (DESIGN §13).

- `screenshot(url, png)`: one picture after a virtual time budget (a page that
  draws by itself, like meshcat's);
- `page()`: a tab driven over the DevTools protocol, for a page that waits on
  a server in real time (JupyterLab starting a kernel, restoring widgets):
  wait until an expression is true, read the DOM, take the picture of an
  element. Virtual time does not wait for network replies, so a budget would
  take the picture before the page is ready.

`scripts/setup.sh` installs ``chromium`` where apt-get is available; without
it the browser tests fail with a message naming that step (they do not skip:
a skipped browser test would hide that the viewer was never looked at).
"""

from __future__ import annotations

import base64
import contextlib
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np


def chromium() -> str:
    found = shutil.which("chromium")
    if found is None:
        raise RuntimeError("chromium is not installed: run scripts/setup.sh "
                           "(it installs Debian's chromium with apt-get)")
    return found


def screenshot(url_or_file: str | Path, out_png: str | Path, size: tuple[int, int] = (800, 600),
               budget_ms: int = 5000, timeout_s: float = 90.0) -> Path:
    """Render `url_or_file` headless (WebGL through SwiftShader) into `out_png`.

    `budget_ms` is Chromium's virtual time budget: how long the page may run
    (load, connect, draw) before the picture is taken. The browser and all its
    helper processes are ended afterwards, and its temporary profile removed.
    """
    target = str(url_or_file)
    if "://" not in target:
        target = Path(target).resolve().as_uri()
    out = Path(out_png).resolve()
    out.unlink(missing_ok=True)
    with tempfile.TemporaryDirectory(prefix="wb-chromium-", ignore_cleanup_errors=True) as profile:
        args = [*_flags(profile, size), f"--virtual-time-budget={budget_ms}",
                f"--screenshot={out}", target]
        # A session of its own: on a timeout the whole process group goes (the
        # GPU and renderer helpers too), not only the launcher.
        proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                start_new_session=True)
        try:
            _, err = proc.communicate(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            _kill_group(proc.pid)
            proc.communicate()
            raise RuntimeError(f"chromium took over {timeout_s} s on {target}") from None
        finally:
            _kill_group(proc.pid)
            _end_stragglers(profile)
    if proc.returncode != 0 or not out.exists() or out.stat().st_size == 0:
        tail = err.decode("utf-8", "replace").strip().splitlines()[-5:]
        raise RuntimeError(f"chromium made no screenshot of {target} "
                           f"(exit {proc.returncode}): " + " | ".join(tail))
    return out


def _flags(profile: str, size: tuple[int, int]) -> list[str]:
    return [chromium(), "--headless=new", "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader", "--no-sandbox", f"--user-data-dir={profile}",
            "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--hide-scrollbars", "--no-first-run",
            f"--window-size={size[0]},{size[1]}"]


class Page:
    """One tab of a headless Chromium, over the DevTools protocol (`page`)."""

    def __init__(self, socket: Any) -> None:
        self._socket = socket
        self._id = 0

    def call(self, method: str, **params: Any) -> dict[str, Any]:
        """A DevTools command and its result (the events arriving meanwhile are dropped)."""
        self._id += 1
        self._socket.send(json.dumps({"id": self._id, "method": method, "params": params}))
        while True:
            reply = json.loads(self._socket.recv())
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise RuntimeError(f"chromium: {method}: {reply['error']}")
                return reply["result"]

    def goto(self, url: str) -> None:
        self.call("Page.navigate", url=url)

    def evaluate(self, expression: str) -> Any:
        """The value of a JavaScript expression in the page (JSON-able values only)."""
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True,
                           awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"chromium: {expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def wait_for(self, expression: str, timeout_s: float = 60.0, every_s: float = 0.25) -> Any:
        """Poll `expression` (real time) until it is truthy; its value. Raises
        RuntimeError with its last value after `timeout_s`."""
        end = time.monotonic() + timeout_s
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() > end:
                raise RuntimeError(f"after {timeout_s} s still {value!r}: {expression}")
            time.sleep(every_s)

    def screenshot(self, out_png: str | Path, clip: dict[str, float] | None = None) -> Path:
        """The viewport (or `clip`: x, y, width, height in CSS pixels) as a PNG file."""
        params: dict[str, Any] = {"format": "png"}
        if clip is not None:
            params["clip"] = {**clip, "scale": 1}
        out = Path(out_png)
        out.write_bytes(base64.b64decode(self.call("Page.captureScreenshot", **params)["data"]))
        return out


@contextlib.contextmanager
def page(size: tuple[int, int] = (1280, 1600), start_s: float = 30.0) -> Iterator[Page]:
    """A headless Chromium with one blank tab, ended (all its processes, its
    temporary profile) when the block ends."""
    import urllib.request

    import websocket  # websocket-client, pinned in requirements.lock

    with tempfile.TemporaryDirectory(prefix="wb-chromium-", ignore_cleanup_errors=True) as profile:
        # port 0: Chromium picks a free port (on 127.0.0.1) and writes it into the profile
        args = [*_flags(profile, size), "--remote-debugging-port=0", "about:blank"]
        # stderr to a file, not a pipe: a long session's log must not fill a pipe and stall it
        log = tempfile.TemporaryFile()
        proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=log,
                                start_new_session=True)
        socket = None
        try:
            ready = Path(profile) / "DevToolsActivePort"
            end = time.monotonic() + start_s
            while not (ready.exists() and ready.read_text().count("\n") >= 1):
                if proc.poll() is not None or time.monotonic() > end:
                    log.seek(0)
                    tail = log.read().decode("utf-8", "replace").strip().splitlines()[-5:]
                    raise RuntimeError(f"chromium did not start (exit {proc.poll()}): "
                                       + " | ".join(tail))
                time.sleep(0.1)
            port = ready.read_text().split()[0]
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json", timeout=10) as r:
                tabs = json.loads(r.read())
            tab = next(t for t in tabs if t["type"] == "page")
            # no Origin header: Chromium refuses DevTools sockets from other origins
            socket = websocket.create_connection(tab["webSocketDebuggerUrl"], timeout=60,
                                                 suppress_origin=True)
            yield Page(socket)
        finally:
            if socket is not None:
                socket.close()
            _kill_group(proc.pid)
            proc.wait()
            log.close()
            _end_stragglers(profile)


def _kill_group(pgid: int) -> None:
    try:
        os.killpg(pgid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _end_stragglers(profile: str) -> None:
    """The crash handlers start sessions of their own (out of reach of the group
    kill); they name the profile on their command line."""
    import psutil

    left = []
    for p in psutil.process_iter(["cmdline"]):
        if any(profile in arg for arg in p.info["cmdline"] or ()):
            left.append(p)
            with contextlib.suppress(psutil.Error):
                p.kill()
    psutil.wait_procs(left, timeout=5)


def read_png(path: str | Path) -> np.ndarray:
    """The picture as an (h, w, 3) float array in 0..1."""
    import matplotlib.image

    return np.asarray(matplotlib.image.imread(str(path)))[..., :3]
