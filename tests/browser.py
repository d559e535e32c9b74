"""Screenshots of a page with Debian's headless Chromium (DESIGN §13).

`scripts/setup.sh` installs ``chromium`` where apt-get is available; without
it the browser tests fail with a message naming that step (they do not skip:
a skipped browser test would hide that the viewer was never looked at).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import tempfile
from pathlib import Path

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
        args = [chromium(), "--headless=new", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--no-sandbox", f"--user-data-dir={profile}",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--hide-scrollbars", "--no-first-run",
                f"--virtual-time-budget={budget_ms}", f"--screenshot={out}",
                f"--window-size={size[0]},{size[1]}", target]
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
