"""JupyterLab serves the tutorials as notebooks (jupytext), on 127.0.0.1 only."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def lab():  # noqa: ANN201
    port, token = free_port(), "workbench-test"
    cmd = [sys.executable, "-m", "jupyterlab", "--ip=127.0.0.1", f"--port={port}",
           "--no-browser", f"--notebook-dir={NOTEBOOKS}", f"--IdentityProvider.token={token}",
           "--ServerApp.port_retries=0"]
    if os.geteuid() == 0:
        cmd.append("--allow-root")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=1)
                break
            except OSError:
                if proc.poll() is not None:
                    pytest.fail(f"jupyter lab exited: {proc.stderr.read()[-2000:]}")
                time.sleep(0.25)
        yield base, token, port
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


def get(url: str) -> dict:
    with urllib.request.urlopen(url, timeout=10) as r:
        return json.loads(r.read())


def test_the_tutorials_open_as_notebooks(lab) -> None:  # noqa: ANN001
    base, token, _port = lab
    for name in ("01_parameter_model.py", "02_running_skills.py"):
        model = get(f"{base}/api/contents/{name}?type=notebook&content=1&token={token}")
        assert model["type"] == "notebook"
        cells = model["content"]["cells"]
        assert any(c["cell_type"] == "markdown" for c in cells)
        assert any("import workbench as wb" in c["source"] for c in cells)


def test_lab_listens_on_loopback_only(lab) -> None:  # noqa: ANN001
    import psutil

    _base, _token, port = lab
    listening = [c.laddr.ip for c in psutil.net_connections("inet")
                 if c.status == psutil.CONN_LISTEN and c.laddr.port == port]
    assert listening and all(ip == "127.0.0.1" for ip in listening)
