"""A real JupyterLab server for the tests: on 127.0.0.1, a free port, a token,
and stopped afterwards with every process it started (its kernels too).

What it would write into the user's home goes to a temporary folder instead:
the runtime files (kernel connection files), the workspaces, the user
settings (so the settings a test reads are the project's, `overrides.json`
from scripts/setup.sh, not the machine user's), and the notebook trust
database with its secret.
"""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

TOKEN = "workbench-test"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass(frozen=True)
class Lab:
    """A running server: its base URL, token, port, process id and private folder."""

    base: str
    token: str
    port: int
    pid: int
    home: Path

    def url(self, path: str) -> str:
        """``path`` on the server, with the token (``/lab/tree/x.ipynb``)."""
        sep = "&" if "?" in path else "?"
        return f"{self.base}{path}{sep}token={self.token}"

    def trust(self, notebook: Path) -> None:
        """Sign `notebook` (an .ipynb) in this server's trust database: JupyterLab shows
        the rich outputs of trusted notebooks only (an untrusted one shows a widget's
        text repr, not the widget)."""
        import nbformat
        from nbformat.sign import NotebookNotary

        nb = nbformat.read(notebook, as_version=4)
        notary = NotebookNotary(db_file=str(self.home / "trust.db"),
                                secret_file=str(self.home / "secret"))
        notary.sign(nb)
        nbformat.write(nb, notebook)


@contextlib.contextmanager
def lab(notebook_dir: Path, start_s: float = 60.0) -> Iterator[Lab]:
    """JupyterLab serving `notebook_dir` until the block ends."""
    import psutil
    import pytest

    port = free_port()
    with tempfile.TemporaryDirectory(prefix="wb-lab-") as tmp:
        home = Path(tmp)
        cmd = [sys.executable, "-m", "jupyterlab", "--ip=127.0.0.1", f"--port={port}",
               "--no-browser", f"--notebook-dir={notebook_dir}",
               f"--IdentityProvider.token={TOKEN}", "--ServerApp.port_retries=0",
               f"--LabApp.user_settings_dir={home / 'settings'}",
               f"--LabApp.workspaces_dir={home / 'workspaces'}",
               f"--NotebookNotary.db_file={home / 'trust.db'}",
               f"--NotebookNotary.secret_file={home / 'secret'}"]
        if os.geteuid() == 0:
            cmd.append("--allow-root")
        env = {**os.environ, "JUPYTER_RUNTIME_DIR": str(home / "runtime")}
        log = (home / "server.log").open("w")
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log, env=env)
        base = f"http://127.0.0.1:{port}"
        server = Lab(base, TOKEN, port, proc.pid, home)
        try:
            end = time.monotonic() + start_s
            while True:
                try:
                    urllib.request.urlopen(server.url("/api/status"), timeout=1)
                    break
                except OSError:
                    if proc.poll() is not None or time.monotonic() > end:
                        pytest.fail(f"jupyter lab did not start (exit {proc.poll()}): "
                                    + (home / "server.log").read_text()[-2000:])
                    time.sleep(0.25)
            yield server
        finally:
            # the kernels it started, to wait for once it stopped (it shuts them down)
            children: list[psutil.Process] = []
            with contextlib.suppress(psutil.Error):
                children = psutil.Process(proc.pid).children(recursive=True)
            proc.terminate()
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            _gone, alive = psutil.wait_procs(children, timeout=10)
            for child in alive:
                with contextlib.suppress(psutil.Error):
                    child.kill()
            log.close()
