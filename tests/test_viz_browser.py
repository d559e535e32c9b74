"""Chromium sees what the viewer draws of a session: the live page before and
after a skill moved the robot, and a run's saved page with no server running
(issue 10). With ``WORKBENCH_WRITE_SCREENSHOT=1`` the picture of the moved
robot is written to docs/viewer.png (the README shows it)."""

from __future__ import annotations

import os
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import psutil
import pytest

import workbench as wb
from tests.browser import read_png, screenshot
from workbench.viz import MeshcatServer, Viewer

DOCS_PICTURE = Path(__file__).resolve().parents[1] / "docs" / "viewer.png"
TRIAD = {"x": (0xE6, 0x19, 0x4B), "y": (0x3C, 0xB4, 0x4B), "z": (0x43, 0x63, 0xD8)}
LOOP = {"robot path": (0xF2, 0x8C, 0x28), "feature path": (0x1E, 0x88, 0xE5)}


def pixels_of(picture: np.ndarray, rgb: tuple[int, int, int], tolerance: float = 0.03) -> int:
    """How many pixels have this colour (the markers are unlit: drawn in their own colour)."""
    return int((np.abs(picture - np.array(rgb) / 255).max(axis=2) < tolerance).sum())


def robot_white(picture: np.ndarray) -> float:
    """The share of the picture in the robot's lit white (its links are 0.92 grey)."""
    low, high = picture.min(axis=2), picture.max(axis=2)
    return float(((low > 0.85) & (high - low < 0.08)).mean())


def changed(a: np.ndarray, b: np.ndarray) -> float:
    return float((np.abs(a - b).max(axis=2) > 0.1).mean())


def listening() -> set[int]:
    return {c.laddr.port for c in psutil.Process().net_connections("tcp")
            if c.status == psutil.CONN_LISTEN}


@pytest.fixture(scope="module")
def pictures(tmp_path_factory) -> dict[str, np.ndarray]:
    """An empty meshcat scene and the peg-in-hole session drawn (live, two at a time:
    the machine has two cores), the robot moved by the skill (live), then the run's
    saved page with every server closed."""
    out = tmp_path_factory.mktemp("viewer")
    lib = wb.load(library=True, robot="panda")
    empty, viewer = MeshcatServer(), Viewer()
    try:
        session = wb.Session(lib, scene="peg_in_hole", viewer=viewer)
        with ThreadPoolExecutor(2) as pool:
            list(pool.map(screenshot, [empty.url, viewer.url],
                          [out / "empty.png", out / "drawn.png"]))
        session.start("peg_in_hole", breakpoints=["succeeded"])
        session.resume()  # above the hole: the robot has moved
        session.step(140)  # touching: the guarded approach's loops and targets show
        assert session.active == "peg_in_hole/touch/(move | hold | guard)"
        assert viewer.publisher.flush()
        screenshot(viewer.url, out / "moved.png")
        result = session.resume(timeout=10)
        while result.status == "paused":
            result = session.resume(timeout=10)
        assert result.event == "succeeded"
    finally:
        empty.close()
        viewer.close()
    ours = {empty.port, viewer.server.port}
    page = result.save_html(out / "run.html")
    assert not listening() & ours  # nothing of ours serves the page
    screenshot(page, out / "saved.png")
    if os.environ.get("WORKBENCH_WRITE_SCREENSHOT") == "1":
        DOCS_PICTURE.parent.mkdir(exist_ok=True)
        shutil.copyfile(out / "moved.png", DOCS_PICTURE)
    return {name: read_png(out / f"{name}.png") for name in ("empty", "drawn", "moved", "saved")}


def test_chromium_shows_the_robot_and_the_taught_frames_where_meshcat_alone_shows_nothing(
        pictures):
    empty, drawn = pictures["empty"], pictures["drawn"]
    assert drawn.shape == (600, 800, 3)
    assert robot_white(empty) < 0.002
    assert robot_white(drawn) > 0.03  # the arm: several per cent of the picture
    for axis, rgb in TRIAD.items():  # the frames' triads
        assert pixels_of(empty, rgb) < 5, axis
        assert pixels_of(drawn, rgb) > 15, axis
    assert changed(empty, drawn) > 0.3  # table, floor, robot: not meshcat's empty grid


def test_after_the_skill_moved_the_robot_the_picture_differs_and_shows_its_loop(pictures):
    drawn, moved = pictures["drawn"], pictures["moved"]
    assert changed(drawn, moved) > 0.02
    assert robot_white(moved) > 0.03
    for path, rgb in LOOP.items():  # the active loop: both of its paths
        assert pixels_of(drawn, rgb) < 5, path
        assert pixels_of(moved, rgb) > 100, path


def test_the_saved_page_shows_the_scene_with_no_server_running(pictures):
    empty, saved = pictures["empty"], pictures["saved"]
    assert robot_white(saved) > 0.03
    assert pixels_of(saved, TRIAD["x"]) > 15
    assert changed(empty, saved) > 0.3
