"""The coordination rules DESIGN leaves to the code (workbench.coordination.skill's
docstring), each run on the simulated robot: which events count, in which order,
which transition wins, whose task has the higher priority; with the breakpoints
and the threshold monitor's `samples` (issue 8)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.execution.result import RunResult
from workbench.session import Session

DT = 1 / 250  # the session's default rate


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "semantics.xml", library=True, robot="panda")


def events(result: RunResult) -> list[tuple[float, str, str]]:
    """(time rounded to the cycle, skill id, event) of each event processed."""
    return [(round(t, 3), path.rsplit(".", 1)[-1], e) for t, path, e in result.trace.events]


def ended_at(result: RunResult) -> float:
    """The time of the cycle whose event ended the run."""
    return round(result.sim_time - DT, 3)


def test_an_event_of_a_skill_stopped_earlier_in_the_same_cycle_is_dropped(
        lib: wb.Library) -> None:
    # a's succeeded ends the concurrency and starts `next`; b's b_done, raised in the same
    # cycle, comes from a skill no longer running
    result = Session(lib).run("stale_after_stop", timeout=2)
    assert (result.event, ended_at(result)) == ("succeeded", 0.2)
    assert events(result) == [(0.1, "a", "succeeded"), (0.2, "next", "succeeded")]


def test_an_event_of_a_skill_restarted_earlier_in_the_same_cycle_is_dropped(
        lib: wb.Library) -> None:
    # a's succeeded re-enters `pair` (b starts afresh); b_done was raised by the old b
    result = Session(lib).run("stale_after_restart", timeout=2)
    assert result.event == "enough"
    assert [e for e in events(result) if e[2] != "enough"] == \
        [(0.1, "a", "succeeded"), (0.2, "a", "succeeded")]


def test_a_skills_own_monitors_are_checked_before_its_sub_skills(lib: wb.Library) -> None:
    # the sequence's alarm and its only sub-skill's succeeded fall in the same cycle:
    # the alarm comes first and ends the run, the sub-skill's succeeded is never processed
    result = Session(lib).run("parent_and_child", timeout=2)
    assert (result.event, ended_at(result)) == ("alarm", 0.1)
    assert events(result) == [(0.1, "parent_and_child", "alarm")]


def test_monitors_are_checked_depth_first_a_sub_skills_subtree_before_its_next_sibling(
        lib: wb.Library) -> None:
    result = Session(lib).run("deep_then_flat", timeout=2)
    assert result.event == "deep_done"
    assert events(result) == [(0.1, "deep", "deep_done")]


def test_every_event_of_a_cycle_is_processed_in_that_cycle(lib: wb.Library) -> None:
    # l1 and r1 succeed in the same cycle: both sequences step on at once, so r2 starts
    # at 0.1 s and its right_done ends the run at 0.2 s (not a cycle later)
    result = Session(lib).run("two_steps", timeout=2)
    assert (result.event, ended_at(result)) == ("right_done", 0.2)
    assert events(result) == [(0.1, "l1", "succeeded"), (0.1, "r1", "succeeded"),
                              (0.2, "r2", "right_done")]
    after = result.trace.time.index(next(t for t in result.trace.time if t > 0.1 + DT / 2))
    assert result.trace.path[after] == "two_steps/(left/l2 | right/r2)"


def test_a_states_own_transition_wins_over_the_statecharts_for_the_same_event(
        lib: wb.Library) -> None:
    # a's own transition on succeeded goes to b; the statechart's (source a) goes to c
    result = Session(lib).run("own_first", timeout=2)
    assert result.event == "via_b"
    assert "own_first/c" not in result.trace.path


def test_the_statecharts_transitions_apply_to_events_a_state_does_not_handle_itself(
        lib: wb.Library) -> None:
    # a handles only `tock` itself; its `tick` takes the statechart's transition to c
    result = Session(lib).run("chart_level_for_other_events", timeout=2)
    assert result.event == "via_c"
    assert events(result) == [(0.1, "a", "tick"), (0.2, "c", "succeeded")]


def test_a_skills_own_task_has_priority_over_its_sub_skills_on_the_same_coordinate(
        lib: wb.Library) -> None:
    # the concurrency holds z of the tool 3 cm above its start, its sub-skill 3 cm below
    s = Session(lib)
    s.robot.reset()
    start = _pose(s.robot.truth_frames()["grip_point"])
    result = s.run("tug_of_war", timeout=2)
    assert result.event == "succeeded"
    moved = start.inverse() * _pose(result.frames["grip_point"])
    assert moved.translation[2] == pytest.approx(0.03, abs=1e-3)


def test_a_breakpoint_pauses_on_its_event_only(lib: wb.Library) -> None:
    s = Session(lib)
    s.start("ring_chart", breakpoints=["ring"])
    paused = s.resume(timeout=2)
    # a's succeeded at 0.1 s went by; b's ring at 0.2 s paused, with c already started
    assert paused.status == "paused" and s.paused_on == "ring"
    assert ended_at(paused) == 0.2 and s.active == "ring_chart/c"
    assert [e for _t, _s, e in events(paused)] == ["succeeded", "ring"]
    result = s.resume(timeout=2)
    assert (result.status, result.event, ended_at(result)) == ("ended", "done", 0.3)


def test_a_threshold_held_for_fewer_than_samples_cycles_in_a_row_never_raises(
        lib: wb.Library) -> None:
    s = Session(lib)
    s.start("feel_pushes")
    assert s.step(50) is None
    # twelve pushes of 20 N for 2 cycles each, 3 cycles apart: 24 cycles above 10 N in all,
    # never 3 in a row (`samples`)
    for _ in range(12):
        s.robot.apply_wrench("panda_hand", force=(0.0, 0.0, 20.0), duration=2 * DT)
        assert s.step(5) is None
    assert _peak_force(s) > 15  # the pushes were felt
    s.robot.apply_wrench("panda_hand", force=(0.0, 0.0, 20.0), duration=3 * DT)
    assert s.step(5) == "pushed"  # 3 cycles in a row are enough


def _peak_force(s: Session) -> float:
    assert s.runner is not None
    return float(np.max(np.linalg.norm(np.asarray(s.runner.trace.wrench)[:, :3], axis=1)))


def _pose(p: dict[str, list[float]] | tuple[np.ndarray, np.ndarray]) -> pin.SE3:
    pos, quat = (p["pos"], p["quat"]) if isinstance(p, dict) else p
    w, x, y, z = quat
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(pos))
