"""Each monitor and script of the component library, on the simulated robot."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.session import Session


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "components.xml", library=True, robot="panda")


def test_threshold_monitor_on_a_feature_coordinate(lib: wb.Library) -> None:
    s = Session(lib)
    result = s.run("down_until_low", timeout=10)
    assert result.event == "low_enough"
    s.tree.update(result.trace.q[-1])
    z = s.tree.relative("component_1", "grip_point").translation[2]
    assert 0.07 < z < 0.08  # ended as soon as z < 0.08, well before the 0.02 target


def test_distance_monitor(lib: wb.Library) -> None:
    s = Session(lib)
    result = s.run("near_part", timeout=10)
    assert result.event == "near"
    s.tree.update(result.trace.q[-1])
    d = np.linalg.norm(s.tree.relative("component_1", "grip_point").translation)
    assert 0.045 < d < 0.05


def test_frame_in_box_monitor(lib: wb.Library) -> None:
    s = Session(lib)
    result = s.run("into_box", timeout=10)
    assert result.event == "in_box"
    s.tree.update(result.trace.q[-1])
    p = s.tree.relative("component_2", "grip_point").translation
    assert np.all(np.abs(p[:2]) <= 0.02) and 0 <= p[2] <= 0.03


def test_gripper_skills_wait_for_the_fingers(lib: wb.Library) -> None:
    s = Session(lib)
    assert s.robot.read().gripper == pytest.approx(0.04, abs=2e-3)
    result = s.run("close_then_open", timeout=10, reset=True)
    assert result.event == "succeeded"
    (t_closed, _p, _e), (t_open, _p2, _e2) = result.trace.events
    assert t_closed > 0.06  # it waited for the fingers to travel
    assert s.robot.read().gripper == pytest.approx(0.04, abs=2e-3)
    i = result.trace.time.index(t_closed)
    s2 = Session(lib)
    s2.start("close_gripper")
    s2.step(i + 1)
    assert s2.robot.read().gripper < 0.005


def test_force_threshold_is_tared_and_feels_a_push(lib: wb.Library) -> None:
    s = Session(lib)
    s.start("push_and_feel")
    assert s.step(50) is None  # the hand's own weight is tared away: no event
    s.robot.apply_wrench("panda_hand", force=(0.0, 0.0, 15.0), duration=1.0)
    event = None
    for _ in range(100):
        event = s.step()
        if event:
            break
    assert event == "pushed"


def test_tare_script_zeroes_the_reading(lib: wb.Library) -> None:
    s = Session(lib)
    s.start("wait_then_tare")
    cycle = s.runner.cycle  # type: ignore[union-attr]
    cycle.tare = np.zeros(6)  # forget the tare taken when the run started
    s.step(5)
    assert np.linalg.norm(cycle.wrench[:3]) > 5  # the hand weighs ~0.6 kg
    assert s.step(100) == "succeeded"
    assert np.linalg.norm(cycle.wrench[:3]) < 0.05


def test_a_bad_monitor_coordinate_is_an_error_at_its_line(lib: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(lib).run("bad_threshold")
    assert "components.xml:" in str(err.value) and "unknown coordinate 'q'" in str(err.value)
