"""More of issue 8's surviving mutants of workbench/control and workbench/coordination
(docs/mutation/control_coordination.md): a level with more rows than joints, a joint
that may not move, a joint past its limit heading back; a stale event followed by a
live one, a statechart inside a sequence, an empty statechart, a state without id, a
state left by a transition, an edit while paused before a skill with a temporary
frame starts, and a user's components given the cycle as their interface says."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import workbench as wb
from workbench.control import PrioritySolver, Stack
from workbench.execution.result import RunResult
from workbench.kinematics import FrameTree
from workbench.session import Session

DT = 1 / 250  # the session's default rate


def rows(*values: list[float]) -> np.ndarray:
    return np.array(values, dtype=float)


# -- PrioritySolver ------------------------------------------------------------------

@pytest.mark.parametrize("method", ["hierarchical", "sequential"])
def test_a_level_with_more_rows_than_joints_is_reported_with_its_rank_and_residual(
        method: str) -> None:
    # three consistent rows on two joints (two 6-D tasks on a 6-joint arm, in small)
    x, ok, _, reports = PrioritySolver(2, method).solve(
        [rows([1, 0], [0, 1], [1, 1])], [np.array([0.1, 0.2, 0.3])], -np.ones(2), np.ones(2))
    assert ok and x == pytest.approx([0.1, 0.2], abs=1e-5)
    assert [(r.rows, r.rank, r.sacrificed) for r in reports] == [(3, 2, False)]
    assert reports[0].residual == pytest.approx(0.0, abs=1e-5)


# -- Stack ---------------------------------------------------------------------------

def test_a_zero_velocity_limit_is_accepted_and_holds_that_joint_still(
        tree: FrameTree) -> None:
    n = tree.n_joints
    velocity = np.ones(n)
    velocity[-1] = 0.0  # the last joint may not move at all
    stack = Stack(tree, -3.0 * np.ones(n), 3.0 * np.ones(n), velocity)
    lo, hi = stack.velocity_bounds(0.004)
    assert (lo[-1], hi[-1]) == (0.0, 0.0)
    assert np.all(lo[:-1] < 0.0) and np.all(hi[:-1] > 0.0)


def test_past_a_limit_a_joint_heading_back_keeps_its_pace_within_the_acceleration_step(
        library: wb.Library, tree: FrameTree) -> None:
    stack = Stack.from_robot(library["robot"], tree, acceleration=True)
    dt = 0.004
    step = stack.acceleration_limit * dt
    commanded = np.asarray(library["robot"]["home"].value, dtype=float).copy()
    # joint 4 past its upper limit moving down, joint 5 past its lower one moving up:
    # both already head back, faster than one step of acceleration
    commanded[4] = stack.upper[4] + 0.01
    commanded[5] = stack.lower[5] - 0.01
    tree.update(commanded)
    stack.commanded = commanded.copy()
    stack.previous[:] = 0.0
    stack.previous[4], stack.previous[5] = -3 * step[4], 3 * step[5]
    lo, hi = (b.copy() for b in stack.velocity_bounds(dt))
    # it may go on at any pace within a·dt of the last command, never further out
    assert (lo[4], hi[4]) == pytest.approx((-4 * step[4], -2 * step[4]), abs=1e-12)
    assert (lo[5], hi[5]) == pytest.approx((2 * step[5], 4 * step[5]), abs=1e-12)


# -- the coordination rules ----------------------------------------------------------

def library_of(tmp_path: Path, skills: str) -> wb.Library:
    path = tmp_path / "skills.xml"
    path.write_text(f"<library>\n{skills}\n</library>\n")
    return wb.load(path, library=True, robot="panda")


def idle(name: str, seconds: float, event: str | None = None, inner: str = "") -> str:
    """An idle_duration clone (its timer raising `event`, if given)."""
    timer = ("" if event is None else
             f'<member id="monitors"><member id="timer"><member id="event">{event}'
             "</member></member></member>")
    ident = f' id="{name}"' if name else ""
    return (f'<clone{ident} prototype="idle_duration"><member id="duration">{seconds}'
            f"</member>{timer}{inner}</clone>")


def events(result: RunResult) -> list[tuple[float, str, str]]:
    """(time rounded to the cycle, skill id, event) of each event processed."""
    return [(round(t, 3), path.rsplit(".", 1)[-1], e) for t, path, e in result.trace.events]


def test_a_stale_event_does_not_hold_back_a_live_one_raised_after_it_in_the_same_cycle(
        tmp_path: Path) -> None:
    # at 0.1 s: a's succeeded ends `pair`, so b's b_done (raised next) is stale; r1's
    # succeeded, raised after it, is live and starts r2 in that same cycle
    lib = library_of(tmp_path, f"""
  <clone id="root" prototype="concurrency_skill"><member id="skills">
    <clone id="left" prototype="sequence_skill"><member id="skills">
      <clone id="pair" prototype="concurrency_skill"><member id="skills">
        {idle("a", 0.1)}{idle("b", 0.1, "b_done")}
      </member></clone>
      {idle("rest", 1.0)}
    </member></clone>
    <clone id="right" prototype="sequence_skill"><member id="skills">
      {idle("r1", 0.1)}{idle("r2", 0.1, "right_done")}
    </member></clone>
  </member></clone>""")
    result = Session(lib).run("root", timeout=2)
    assert result.event == "right_done"
    assert events(result) == [(0.1, "a", "succeeded"), (0.1, "r1", "succeeded"),
                              (0.2, "r2", "right_done")]


def test_a_statechart_inside_a_sequence_hands_its_end_to_the_sequence(
        tmp_path: Path) -> None:
    lib = library_of(tmp_path, f"""
  <clone id="root" prototype="sequence_skill"><member id="skills">
    <clone id="chart" prototype="statechart_skill"><member id="skills">
      {idle("a", 0.1)}
    </member></clone>
    {idle("after", 0.1)}
  </member></clone>""")
    result = Session(lib).run("root", timeout=2)
    # a's succeeded ends the chart (no transition takes it); the sequence goes on
    assert result.event == "succeeded"
    assert events(result) == [(0.1, "a", "succeeded"), (0.2, "after", "succeeded")]
    assert result.sim_time == pytest.approx(0.2 + DT, abs=1e-9)


def test_an_empty_statechart_succeeds_in_its_first_cycle(tmp_path: Path) -> None:
    lib = library_of(tmp_path, '<clone id="nothing" prototype="statechart_skill"/>')
    result = Session(lib).run("nothing", timeout=1)
    assert result.event == "succeeded"
    assert events(result) == [(0.0, "nothing", "succeeded")]


def test_a_state_without_id_takes_its_own_transitions(tmp_path: Path) -> None:
    # the first state (the initial one) has no id: its transition is found by its label
    move_on = ('<member id="transitions"><clone prototype="transition">'
               '<member id="event">succeeded</member><member id="target">b</member>'
               "</clone></member>")
    lib = library_of(tmp_path, f"""
  <clone id="chart" prototype="statechart_skill"><member id="skills">
    {idle("", 0.1, inner=move_on)}{idle("b", 0.1, "via_b")}
  </member></clone>""")
    result = Session(lib).run("chart", timeout=2)
    assert result.event == "via_b"
    assert [e for _t, _s, e in events(result)] == ["succeeded", "via_b"]


def test_a_state_left_by_a_transition_removes_its_temporary_frame(tmp_path: Path) -> None:
    mark = ('<member id="scripts"><clone prototype="temp_frame_script">'
            '<member id="frame">mark</member><member id="source">grip_point</member>'
            '<member id="parent" reference_id="robot.base_link"/></clone></member>'
            '<member id="transitions"><clone prototype="transition">'
            '<member id="event">succeeded</member><member id="target">b</member>'
            "</clone></member>")
    lib = library_of(tmp_path, f"""
  <clone id="chart" prototype="statechart_skill"><member id="skills">
    {idle("a", 0.1, inner=mark)}{idle("b", 0.1, "done")}
  </member></clone>""")
    s = Session(lib)
    s.start("chart")
    s.step(round(0.15 / DT))
    assert s.active == "chart/b" and "mark" not in s.tree
    assert s.resume(timeout=2).event == "done"


def test_an_edit_while_paused_leaves_a_skill_not_yet_started_alone(tmp_path: Path) -> None:
    # `hold` makes its target frame when it starts: before, its loop has nothing to attach
    lib = library_of(tmp_path, f"""
  <clone id="root" prototype="sequence_skill"><member id="skills">
    {idle("wait", 0.2)}
    <clone id="hold" prototype="hold_pose"><member id="tool">grip_point</member>
      <member id="monitors"><clone prototype="duration_monitor">
        <member id="duration">0.1</member></clone></member>
    </clone>
  </member></clone>""")
    s = Session(lib)
    s.start("root")
    s.step(5)
    hold = lib["root"]["skills"]["hold"]["tasks"]["tracking_task"]["controller_assignments"]
    hold["position"]["controller"].gain = 20  # the skills refresh on resume
    result = s.resume(timeout=2)
    assert result.event == "succeeded"
    assert events(result) == [(0.2, "wait", "succeeded"), (0.3, "hold", "succeeded")]


# -- a user's components: the interface of workbench.components.base -----------------

class Notebook:
    """A user's script without `bind` (it needs no skill): notes each call's cycle time."""

    def __init__(self) -> None:
        self.notes: list[tuple[str, float]] = []

    def start(self, cycle: Any) -> None:
        self.notes.append(("start", cycle.time))

    def step(self, cycle: Any) -> None:
        self.notes.append(("step", cycle.time))

    def stop(self, cycle: Any) -> None:
        self.notes.append(("stop", cycle.time))


class SkillNotebook(Notebook):
    """A user's script that reads the skill it serves at start."""

    def bind(self, skill: Any) -> None:
        self.skill = skill

    def start(self, cycle: Any) -> None:
        super().start(cycle)
        self.started = self.skill.path


class Stopwatch:
    """A user's monitor timing its skill from the cycle its `start` is given."""

    def __init__(self, event: str | None = None) -> None:
        self.event = event or "succeeded"
        self.stopped: float | None = None

    def bind(self, skill: Any) -> None:
        self.skill = skill

    def start(self, cycle: Any) -> None:
        self.started = cycle.time

    def check(self, cycle: Any) -> str | None:
        return self.event if cycle.time - self.started >= 0.1 - 0.5 * cycle.dt else None

    def stop(self, cycle: Any) -> None:
        self.stopped = cycle.time


HERE = __name__  # tests.test_mutants_control_more


@pytest.fixture
def own_components_allowed() -> Iterator[None]:
    """This module's components allowed for one test only (the allowlist is global)."""
    with wb.instantiate.allowing_package(HERE):
        yield
    assert HERE not in wb.instantiate.allowed_packages()


def component_type(name: str, base: str, klass: str) -> str:
    return (f'<type id="{name}" prototype="{base}"><meta><member id="implementation">'
            f'<clone prototype="python"><member id="module">{HERE}</member>'
            f'<member id="class">{klass}</member></clone></member></meta></type>')


@pytest.mark.usefixtures("own_components_allowed")
def test_a_users_components_get_the_cycle_at_start_step_and_stop(tmp_path: Path) -> None:
    lib = library_of(tmp_path, f"""
  {component_type("notebook", "script", "Notebook")}
  {component_type("skill_notebook", "script", "SkillNotebook")}
  {component_type("stopwatch", "monitor", "Stopwatch")}
  <clone id="noted" prototype="idle">
    <member id="scripts"><clone prototype="notebook"/><clone prototype="skill_notebook"/>
    </member>
    <member id="monitors"><clone prototype="stopwatch"/></member>
  </clone>""")
    s = Session(lib)
    result = s.run("noted", timeout=1)
    assert result.event == "succeeded"
    skill = s.runner.root  # type: ignore[union-attr]
    plain, bound = skill.scripts
    watch = skill.monitors[0]
    end = round(result.sim_time - DT, 3)  # the cycle whose event ended the run
    assert end == pytest.approx(0.1)
    for notebook in (plain, bound):
        kinds = [k for k, _t in notebook.notes]
        times = [t for _k, t in notebook.notes]
        assert kinds[0] == "start" and kinds[-1] == "stop" and set(kinds[1:-1]) == {"step"}
        assert times == sorted(times) and (times[0], round(times[-1], 3)) == (0.0, end)
    assert bound.started == "noted"
    assert (watch.started, round(watch.stopped, 3)) == (0.0, end)
