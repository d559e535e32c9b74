"""Chromium sees the panel of notebook 05 rendered by JupyterLab: its widgets (not
their text repr) and its statechart (issue 11).

The notebook is executed with its widget state saved (nbclient
``store_widget_state=True``), written as an .ipynb, trusted (JupyterLab shows a
widget only in a trusted notebook) and opened in a real JupyterLab on
127.0.0.1, whose own widget manager restores the widgets from that state:
nothing is fetched from the network. A headless Chromium, driven over the
DevTools protocol, waits (in real time) until the panel is drawn, reads its
DOM and takes the panel's picture.

The kernel of that lab has not run the notebook, so its widgets are not live:
ipywidgets marks each with a broken-chain icon. The picture hides those marks
(a stylesheet added to the page) to show the panel as a user's live one looks.
With ``WORKBENCH_WRITE_SCREENSHOT=1`` the picture is written to docs/panel.png
(the README shows it).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any

import jupytext
import nbformat
import numpy as np
import pytest
from nbclient import NotebookClient

from tests.browser import Page, page, read_png
from tests.lab_server import lab

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "05_widgets_and_export.py"
DOCS_PICTURE = ROOT / "docs" / "panel.png"

CLUSTER_FILL = (0xF1, 0xF5, 0xFB)  # a sequence's box in the diagram (widgets.diagram)
BUTTON = (0xEE, 0xEE, 0xEE)  # a widget button in JupyterLab's light theme (--jp-layout-color2)
TIMELINE_BARS = ((98, 160, 202), (255, 165, 86))  # C0 and C1 at alpha 0.7 on white

_FACTS = """(() => {
  const panel = document.querySelector('.wb-panel');
  if (!panel) return null;
  const all = (sel) => Array.from(panel.querySelectorAll(sel));
  const r = panel.getBoundingClientRect();
  const outputs = Array.from(document.querySelectorAll('.jp-OutputArea-output'));
  return {
    buttons: all('button').map(b => b.textContent.trim()).filter(t => t),
    inputs: all('input[type=text], input:not([type])').map(i => i.value),
    svg: all('svg').length,
    states: all('svg text').map(t => t.textContent.trim()),
    images: all('img').map(i => i.complete ? i.naturalWidth : 0),
    sliders: all('.widget-slider').length,
    status: all('.wb-status').map(s => s.textContent),
    repr: outputs.some(o => o.innerText.includes('<panel of')),
    rect: {x: r.x, y: r.y, width: r.width, height: r.height},
  };
})()"""

# Drawn: the panel restored with its buttons and the plots' picture decoded -- or, what
# a notebook not trusted shows, the panel's text repr in its place (the tests say so).
_DRAWN = """(() => {
  const p = document.querySelector('.wb-panel');
  const panel = !!p && p.querySelectorAll('button').length >= 6
    && Array.from(p.querySelectorAll('img')).some(i => i.complete && i.naturalWidth > 0);
  const repr = Array.from(document.querySelectorAll('.jp-OutputArea-output'))
    .some(o => o.innerText.includes('<panel of'));
  return panel || repr;
})()"""

_HIDE_MARKS = """(() => {
  const style = document.createElement('style');
  style.textContent = '.jupyter-widgets-disconnected::before { content: none !important; '
    + 'padding: 0 !important; }';
  document.head.appendChild(style);
  document.querySelector('.wb-panel').scrollIntoView({block: 'start'});
  return true;
})()"""


def executed_with_widget_state(out: Path) -> Path:
    """Notebook 05 run top to bottom (in notebooks/), saved with its widgets' state."""
    nb = jupytext.read(NOTEBOOK)
    client = NotebookClient(nb, timeout=120, kernel_name="python3", store_widget_state=True,
                            resources={"metadata": {"path": str(NOTEBOOK.parent)}})
    client.execute()
    assert "application/vnd.jupyter.widget-state+json" in nb.metadata["widgets"]
    # a plain .ipynb: with jupytext's pairing metadata (py:percent) the lab would look
    # for the .py it was paired with, and refuse to open it
    nb.metadata.pop("jupytext", None)
    path = out / "05_widgets_and_export.ipynb"
    nbformat.write(nb, path)
    return path


def settle(tab: Page) -> dict[str, Any]:
    """Wait until the panel is drawn, hide the disconnection marks, scroll it into view;
    what its DOM holds."""
    try:
        tab.wait_for(_DRAWN, timeout_s=90)
    except RuntimeError as err:
        said = tab.evaluate("Array.from(document.querySelectorAll('.jp-Dialog'))"
                            ".map(d => d.innerText).join(' | ')")
        raise AssertionError(f"the panel was not drawn; the lab's dialogs: {said!r}; "
                             f"the panel's DOM: {tab.evaluate(_FACTS)}") from err
    if tab.evaluate("!!document.querySelector('.wb-panel')"):
        tab.evaluate(_HIDE_MARKS)
    tab.evaluate("new Promise(r => requestAnimationFrame(() => setTimeout(r, 500)))")
    return tab.evaluate(_FACTS)


@pytest.fixture(scope="module")
def shown(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], np.ndarray]:
    folder = tmp_path_factory.mktemp("lab")
    notebook = executed_with_widget_state(folder)
    picture = folder / "panel.png"
    with lab(folder) as server:
        server.trust(notebook)
        with page(size=(1280, 3000)) as tab:
            tab.goto(server.url(f"/lab/tree/{notebook.name}"))
            facts = settle(tab)
            r = facts["rect"] if facts else None
            tab.screenshot(picture, clip=None if not r else {
                "x": r["x"], "y": r["y"], "width": r["width"],
                "height": min(r["height"], 3000 - r["y"])})
    if os.environ.get("WORKBENCH_WRITE_SCREENSHOT") == "1":
        DOCS_PICTURE.parent.mkdir(exist_ok=True)
        shutil.copyfile(picture, DOCS_PICTURE)
    return facts, read_png(picture)


def pixels_of(picture: np.ndarray, rgb: tuple[int, int, int], tolerance: float = 0.01) -> int:
    return int((np.abs(picture - np.array(rgb) / 255).max(axis=2) < tolerance).sum())


def test_jupyterlab_renders_the_saved_panel_as_widgets_not_as_its_text_repr(shown) -> None:  # noqa: ANN001
    facts, _picture = shown
    assert facts is not None, "no panel in the page (its text repr instead?)"
    assert not facts["repr"]
    assert {"run", "step", "pause", "stop", "export", "expert"} <= set(facts["buttons"])
    # the rows' boxes hold the values the notebook left: the tuned offsets, the frames
    assert "grip_point" in facts["inputs"] and "component_1" in facts["inputs"]
    assert "0.0, 0.0, 0.05, 0.0, 0.0, 0.0" in facts["inputs"]
    assert facts["status"] == ["ended with 'succeeded' · t = 3.480 s"]
    # the run's plots: a slider and the picture, decoded
    assert facts["sliders"] >= 1
    assert max(facts["images"]) > 300


def test_the_panel_shows_the_statechart_of_my_approach_as_svg(shown) -> None:  # noqa: ANN001
    facts, _picture = shown
    assert facts is not None, "no panel in the page"
    assert facts["svg"] >= 1
    for state in ("my_approach", "above", "onto", "succeeded"):
        assert state in facts["states"], state


def test_the_picture_shows_buttons_the_diagram_and_the_plots(shown) -> None:  # noqa: ANN001
    _facts, picture = shown
    assert picture.shape[0] > 800 and picture.shape[1] > 600
    assert pixels_of(picture, BUTTON) > 5000  # the grey buttons, the skills group's header
    assert pixels_of(picture, CLUSTER_FILL) > 10000  # the sequence's box around its states
    # the plots' picture: the timeline's bars of above and onto (matplotlib's first two
    # colours at alpha 0.7 on white), large areas unlike its thin lines
    for bar in TIMELINE_BARS:
        assert pixels_of(picture, bar, 0.03) > 2000, bar
