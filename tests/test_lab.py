"""JupyterLab serves the tutorials as notebooks (jupytext), on 127.0.0.1 only, and
starts without asking whether to fetch news (`make lab`; the settings are
scripts/setup.sh's overrides.json)."""

from __future__ import annotations

import json
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.lab_server import Lab, lab

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
TUTORIALS = sorted(p.name for p in NOTEBOOKS.glob("*.py"))


@pytest.fixture(scope="module")
def server() -> Iterator[Lab]:
    with lab(NOTEBOOKS) as running:
        yield running


def get(url: str) -> dict:
    with urllib.request.urlopen(url, timeout=10) as r:
        return json.loads(r.read())


def test_the_tutorials_open_as_notebooks(server: Lab) -> None:
    assert len(TUTORIALS) >= 5
    for name in TUTORIALS:
        model = get(server.url(f"/api/contents/{name}?type=notebook&content=1"))
        assert model["type"] == "notebook", name
        cells = model["content"]["cells"]
        assert any(c["cell_type"] == "markdown" for c in cells), name
        assert any("import workbench as wb" in c["source"] for c in cells), name


def test_lab_listens_on_loopback_only(server: Lab) -> None:
    import psutil

    listening = [c.laddr.ip for c in psutil.net_connections("inet")
                 if c.status == psutil.CONN_LISTEN and c.laddr.port == server.port]
    assert listening and all(ip == "127.0.0.1" for ip in listening)


def setting(server: Lab, plugin: str, key: str) -> object:
    """What the lab uses: the user's setting, else the default, which the server has
    already replaced with overrides.json's."""
    got = get(server.url(f"/lab/api/settings/{plugin}"))
    return got["settings"].get(key, got["schema"]["properties"][key].get("default"))


def test_lab_never_asks_to_fetch_news_and_opens_py_files_as_notebooks(server: Lab) -> None:
    news = "@jupyterlab/apputils-extension:notification"
    assert setting(server, news, "fetchNews") == "false"  # "none" asks on first start
    assert setting(server, news, "checkForUpdates") is False
    viewers = setting(server, "@jupyterlab/docmanager-extension:plugin", "defaultViewers")
    assert viewers["python"] == "Jupytext Notebook"  # type: ignore[index]
