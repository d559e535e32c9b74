"""Faults in the loop (issue 14, part 1): a flaky driver (`FaultyRobot` around the
simulated panda), components with bugs, a solver going wrong. In every case the
robot is told zero velocity in the cycle the fault appears, the run ends with
``error`` (or ``force_limit_exceeded``), the message and the cause say what and
where, the trace has the cycle, the skill's scripts clean up (its temporary
frame removed, the lamp its stop turns off), and the same session then runs
the skill again normally."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.execution.result import RunResult
from workbench.robot.faulty import FaultyRobot
from workbench.session import Session

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")  # no numpy noise either

PERIOD = 0.004  # 250 Hz
AT = 60         # the cycle a fault appears in: mid-motion (up_5cm takes ~190 cycles)

COMPONENTS = """<library>
  <type id="lamp_script" prototype="script">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.faulty_components</member>
      <member id="class">OutputWhileRunning</member>
    </clone></member></meta>
    <data><clone id="output" prototype="string">lamp</clone></data>
  </type>
  <type id="raising_monitor" prototype="monitor">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.faulty_components</member>
      <member id="class">RaisingMonitor</member>
    </clone></member></meta>
    <data><clone id="at" prototype="float">0.24</clone></data>
  </type>
  <type id="raising_script" prototype="script">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.faulty_components</member>
      <member id="class">RaisingScript</member>
    </clone></member></meta>
    <data><clone id="at" prototype="float">0.24</clone></data>
  </type>
  <type id="late_nan_controller" prototype="position_controller">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.faulty_components</member>
      <member id="class">LateNanController</member>
    </clone></member></meta>
  </type>
  <clone id="lit_up" prototype="up_5cm">
    <member id="scripts"><clone id="lamp" prototype="lamp_script"/></member>
  </clone>
  <clone id="lit_up_buggy_monitor" prototype="lit_up">
    <member id="monitors"><clone id="buggy" prototype="raising_monitor"/></member>
  </clone>
  <clone id="lit_up_buggy_script" prototype="lit_up">
    <member id="scripts"><clone id="buggy" prototype="raising_script"/></member>
  </clone>
  <clone id="lit_up_late_nan" prototype="lit_up">
    <member id="tasks"><member id="tracking_task"><member id="controller_assignments">
      <member id="position"><member id="controller"><clone prototype="late_nan_controller"/>
      </member></member></member></member></member>
  </clone>
  <clone id="retry_chart" prototype="statechart_skill">
    <member id="skills">
      <clone id="move" prototype="lit_up">
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">error</member><member id="target">pause</member>
          </clone>
          <clone prototype="transition">
            <member id="event">force_limit_exceeded</member><member id="target">pause</member>
          </clone>
        </member>
      </clone>
      <clone id="pause" prototype="idle_duration"><member id="duration">0.1</member></clone>
    </member>
  </clone>
  <clone id="drive_and_move" prototype="sequence_skill">
    <member id="skills">
      <clone id="on" prototype="set_output">
        <member id="output">screwdriver_on</member>
      </clone>
      <clone id="move" prototype="up_5cm"/>
    </member>
  </clone>
  <clone id="lit_idle" prototype="idle_duration">
    <member id="duration">3</member>
    <member id="scripts"><clone id="lamp" prototype="lamp_script"/></member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def components(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("faults") / "components.xml"
    path.write_text(COMPONENTS)
    return path


@pytest.fixture(autouse=True)
def helpers_allowed() -> Iterator[None]:
    with wb.instantiate.allowing_package("tests.helpers"):
        yield


@pytest.fixture
def session(components: Path) -> Session:
    lib = wb.load(DATA / "usage.xml", DATA / "execution.xml", components, library=True,
                  robot="panda")
    s = Session(lib)
    s.robot = FaultyRobot(s.robot)
    return s


def run_into_fault(s: Session, skill: str = "lit_up", before: int = AT // 2) -> RunResult:
    """Start `skill`, check that it moves with the lamp on, then run it to its end."""
    s.start(skill)
    s.step(before)
    robot: Any = s.robot
    assert robot.outputs()["lamp"] is True
    assert np.any(robot.commands[-1][1] != 0.0)  # moving
    return s.resume(timeout=5)


def assert_stopped_safely(s: Session, result: RunResult, cycle: int, event: str = "error",
                          next_skill: str = "lit_up") -> None:
    """Zero velocity in `cycle` (and moving the cycle before), the run ended with
    `event` there, the trace has the cycle, the scripts cleaned up, and the next
    run is normal."""
    robot: Any = s.robot
    assert result.event == event, result.message
    assert result.cycles == cycle + 1
    sent = robot.commanded(cycle)
    assert sent and all(np.all(qdot == 0.0) for qdot in sent)
    assert np.any(robot.commanded(cycle - 1)[-1] != 0.0)
    t = cycle * PERIOD
    assert result.trace.time[-1] == pytest.approx(t)
    assert np.all(result.trace.qdot[-1] == 0.0)
    assert result.trace.events[-1][0] == pytest.approx(t)
    assert result.trace.events[-1][2] == event
    assert result.cause is not None and result.cause.time == pytest.approx(t)
    assert f"in cycle {cycle} ({t:.3f} s)" in (result.message or "") or result.cause.kind in (
        "monitor", "script")
    assert "relative_lin_start" not in s.tree  # the temporary frame's script stopped
    assert robot.outputs()["lamp"] is False      # the lamp script's stop ran
    assert robot.outputs()["screwdriver_on"] is False  # the descriptor's safe outputs
    again = s.run(next_skill, timeout=5)
    assert again.event == "succeeded", again.message
    assert not robot.faults


READINGS = [
    ("wrench", 2, np.nan, "the robot's wrench reading is not finite: fz = nan"),
    ("wrench", 3, np.inf, "the robot's wrench reading is not finite: tx = inf"),
    ("q", 1, np.nan, "the robot's joint position reading is not finite: panda_joint2 = nan"),
    ("q", 6, -np.inf, "the robot's joint position reading is not finite: panda_joint7 = -inf"),
    ("qd", 3, np.nan, "the robot's joint velocity reading is not finite: panda_joint4 = nan"),
    ("qd", 0, np.inf, "the robot's joint velocity reading is not finite: panda_joint1 = inf"),
]


@pytest.mark.parametrize(("reading", "index", "value", "text"), READINGS)
def test_a_reading_that_is_not_finite_stops_the_robot_that_cycle_and_says_which(
        session: Session, reading: str, index: int, value: float, text: str) -> None:
    robot: Any = session.robot
    robot.inject(reading, value, index=index, at_cycle=AT)
    result = run_into_fault(session)
    assert text in (result.message or "")
    assert result.cause is not None and result.cause.kind == "robot"
    assert result.cause.component == reading
    assert re.fullmatch(r".*robots/panda/robot\.xml:\d+", result.cause.where or "")
    assert_stopped_safely(session, result, AT)


def test_a_nan_wrench_for_a_single_cycle_still_ends_the_run(session: Session) -> None:
    # today's bug: a NaN wrench mid-motion was ignored and the skill succeeded
    robot: Any = session.robot
    robot.inject("wrench", np.nan, at_time=AT * PERIOD, cycles=1)
    result = run_into_fault(session)
    assert "fx = nan, fy = nan, fz = nan, tx = nan, ty = nan, tz = nan" in (result.message or "")
    assert_stopped_safely(session, result, AT)


def test_a_one_radian_encoder_jump_stops_the_robot_and_names_the_joint(
        session: Session) -> None:
    robot: Any = session.robot
    robot.jump(3, 1.0, at_cycle=AT)
    result = run_into_fault(session)
    message = result.message or ""
    assert "joint position reading jumped farther than the joint can move" in message
    assert re.search(r"panda_joint4 by 1\.0\d* rad", message), message
    assert "2.175 rad/s x 0.004 s x 2" in message
    assert "panda_joint1" not in message  # only the joint that jumped
    assert_stopped_safely(session, result, AT)


@pytest.mark.parametrize(("factor", "event"), [(1.5, "succeeded"), (2.5, "error")])
def test_a_joint_reading_may_move_up_to_twice_its_velocity_limit_in_a_cycle(
        session: Session, factor: float, event: str) -> None:
    # an offset that stays (a slipped encoder): one step of `factor` x 2.175 rad/s x 4 ms
    robot: Any = session.robot
    robot.jump(1, factor * 2.175 * PERIOD, at_cycle=AT, cycles=None)
    result = session.run("up_5cm", timeout=5)
    assert result.event == event, result.message


def test_a_force_over_the_robots_limit_ends_with_force_limit_exceeded(
        session: Session) -> None:
    robot: Any = session.robot
    robot.spike([0.0, 0.0, -200.0], at_cycle=AT, cycles=3)
    result = run_into_fault(session)
    message = result.message or ""
    assert result.cause is not None and result.cause.kind == "safety"
    assert re.search(r"the force at the wrist, (199|200)\.\d N .* is over the robot's "
                     r"max_contact_force 150 N", message), message
    assert re.fullmatch(r".*robots/panda/robot\.xml:\d+", result.cause.where or "")
    assert result.cause.where != session.robot_param.where  # the member's own line
    assert_stopped_safely(session, result, AT, event="force_limit_exceeded")


def test_a_force_growing_slowly_past_the_limit_is_caught_in_the_cycle_it_passes_it(
        session: Session) -> None:
    robot: Any = session.robot
    for k in range(40):  # 5 N more each cycle from cycle 40 on, held: a steady push
        robot.spike([0.0, 0.0, -5.0], at_cycle=40 + k, cycles=None)
    result = session.run("up_5cm", timeout=5)
    assert result.event == "force_limit_exceeded", result.message
    forces = [float(np.linalg.norm(w[:3])) for w in result.trace.wrench[-2:]]
    assert forces[0] <= 150.0 < forces[1]
    assert 65 <= result.cycles - 1 <= 75  # ~30 steps of 5 N


def test_a_force_under_the_limit_and_a_sensor_bias_over_it_leave_the_run_alone(
        components: Path) -> None:
    lib = wb.load(DATA / "usage.xml", DATA / "execution.xml", components, library=True,
                  robot="panda")
    s = Session(lib, wrench_bias=[0.0, 0.0, 400.0, 0.0, 0.0, 0.0])  # tared at the start
    s.robot = robot = FaultyRobot(s.robot)
    robot.spike([0.0, 0.0, -140.0], at_cycle=AT, cycles=3)
    result = s.run("up_5cm", timeout=5)
    assert result.event == "succeeded", result.message


def test_the_force_limit_is_the_robots_parameter_and_says_where_it_was_set(
        session: Session) -> None:
    session.library["robot"].max_contact_force = 100.0
    line = f"{Path(__file__).name}:{_line() - 1}"
    robot: Any = session.robot
    robot.spike([0.0, 0.0, -140.0], at_cycle=AT, cycles=3)
    result = session.run("up_5cm", timeout=5)
    assert result.event == "force_limit_exceeded"
    assert "max_contact_force 100 N" in (result.message or "")
    assert result.cause is not None and (result.cause.where or "").endswith(line)


def test_no_transition_takes_a_safety_stop(session: Session) -> None:
    robot: Any = session.robot
    robot.spike([0.0, 0.0, -200.0], at_cycle=AT, cycles=3)
    result = session.run("retry_chart", timeout=5)
    assert result.event == "force_limit_exceeded"
    assert not any("pause" in path for path in result.trace.path)
    robot.jump(0, 1.0, at_cycle=AT)
    result = session.run("retry_chart", timeout=5)
    assert result.event == "error" and "panda_joint1 by 1.0" in (result.message or "")
    assert not any("pause" in path for path in result.trace.path)


def test_the_ur5e_stops_on_its_own_limits_too(components: Path) -> None:
    lib = wb.load(DATA / "usage.xml", DATA / "execution.xml", components, library=True,
                  robot="ur5e")
    s = Session(lib)
    s.robot = robot = FaultyRobot(s.robot)
    robot.jump(2, 0.1, at_cycle=AT)
    result = run_into_fault(s)
    assert re.search(r"ur5e_joint3 by 0\.09\d* rad", result.message or ""), result.message
    assert "3.1416 rad/s x 0.004 s x 2" in (result.message or "")
    assert_stopped_safely(s, result, AT)
    robot.spike([160.0, 0.0, 0.0], at_cycle=AT)
    result = run_into_fault(s)
    assert "robots/ur5e/robot.xml:" in (result.message or "")
    assert "max_contact_force 150 N" in (result.message or "")
    assert_stopped_safely(s, result, AT, event="force_limit_exceeded")


def test_a_monitor_whose_code_raises_stops_the_robot_and_gives_its_file_and_line(
        session: Session, components: Path) -> None:
    result = run_into_fault(session, "lit_up_buggy_monitor")
    assert result.cause is not None and result.cause.kind == "monitor"
    assert result.cause.component == "buggy"
    line = line_of('prototype="raising_monitor"/>')
    assert result.cause.where == f"{components}:{line}"
    assert "ZeroDivisionError: the user's monitor divided by zero at 0.240 s" in (
        result.message or "")
    assert_stopped_safely(session, result, AT)


def test_a_script_whose_step_raises_stops_the_robot_and_gives_its_file_and_line(
        session: Session, components: Path) -> None:
    result = run_into_fault(session, "lit_up_buggy_script")
    assert result.cause is not None and result.cause.kind == "script"
    assert result.cause.component == "buggy"
    line = line_of('prototype="raising_script"/>')
    assert result.cause.where == f"{components}:{line}"
    assert "KeyError: 'gizmo'" in (result.message or "")
    assert_stopped_safely(session, result, AT)


def test_a_solver_failing_mid_motion_stops_the_robot_that_cycle(session: Session) -> None:
    result = run_into_fault(session, "lit_up_late_nan")  # NaN after 50 calls
    assert result.cause is not None and result.cause.kind == "solver"
    assert "error raised by the solver (tasks of lit_up_late_nan)" in (result.message or "")
    assert "solver failed" in (result.message or "")
    assert "not finite: the rows of task 'tracking_task' (" in (result.message or "")
    assert not result.trace.solves[-1].ok
    assert_stopped_safely(session, result, 49)  # the first call: when the skill starts


class BuggySolver:
    """The real solver, its q̇ changed from cycle `at` on: joint `joint` at `velocity`
    (a solver bug; the loop's limit check is what stands between it and the robot)."""

    def __init__(self, solver: Any, joint: int, velocity: float, at: int) -> None:
        self.solver, self.joint, self.velocity, self.at = solver, joint, velocity, at
        self.calls = 0

    def solve(self, *args: Any) -> tuple[Any, ...]:
        qdot, ok, status, reports = self.solver.solve(*args)
        if self.calls >= self.at:
            qdot = qdot.copy()
            qdot[self.joint] = self.velocity
        self.calls += 1
        return qdot, ok, status, reports

    def __getattr__(self, name: str) -> Any:
        return getattr(self.solver, name)


def test_a_commanded_velocity_over_a_joints_limit_is_refused_with_zero(
        session: Session) -> None:
    runner = session.start("lit_up")
    runner.stack.solver = BuggySolver(runner.stack.solver, 1, 3.0, at=AT)
    session.step(AT // 2)
    result = session.resume(timeout=5)
    message = result.message or ""
    assert "error raised by the solver (tasks of lit_up)" in message
    assert "panda_joint2 at 3.0000 rad/s is over its velocity limit 2.175 rad/s" in message
    assert_stopped_safely(session, result, AT)


def test_a_commanded_velocity_taking_a_joint_past_its_position_limit_is_refused(
        session: Session) -> None:
    # joint 6 driven down at 2 rad/s from its home (1.571 rad) to its lower limit (-0.0175)
    runner = session.start("lit_idle")
    runner.stack.solver = BuggySolver(runner.stack.solver, 5, -2.0, at=0)
    session.step(5)
    result = session.resume(timeout=3)
    assert result.event == "error", result.message
    message = result.message or ""
    assert "panda_joint6 at -2.0000 rad/s would go from" in message
    assert "past its position limit -0.0175 rad" in message
    q6 = result.trace.q[-1][5]
    assert -0.0175 - 1e-3 <= q6 < -0.0175 + 2.0 * PERIOD + 1e-3  # stopped just before it
    cycle = result.cycles - 1
    robot: Any = session.robot
    assert all(np.all(qdot == 0.0) for qdot in robot.commanded(cycle))
    assert robot.commanded(cycle - 1)[-1][5] == pytest.approx(-2.0)
    assert robot.outputs()["lamp"] is False
    assert session.run("lit_up", timeout=5).event == "succeeded"


def test_a_read_that_raises_stops_the_robot_that_cycle_and_says_so(session: Session) -> None:
    robot: Any = session.robot
    robot.break_read(AT, ConnectionError("the driver lost its link"))
    result = run_into_fault(session)
    assert result.cause is not None and result.cause.kind == "robot"
    assert ("the robot's read() raised ConnectionError: the driver lost its link in cycle 60 "
            "(0.240 s); zero velocity commanded") in (result.message or "")
    assert_stopped_safely(session, result, AT)


def test_a_nan_reading_before_the_first_cycle_starts_nothing(session: Session) -> None:
    robot: Any = session.robot
    robot.inject("q", np.nan, index=0, at_cycle=0)
    result = session.run("lit_up", timeout=5)
    assert result.event == "error"
    assert "panda_joint1 = nan in cycle 0 (0.000 s)" in (result.message or "")
    assert robot.commanded(0) and all(np.all(q == 0.0) for q in robot.commanded(0))
    assert "lamp" not in robot.outputs()  # the skill never started
    assert session.run("lit_up", timeout=5).event == "succeeded"


def test_faults_are_injected_through_checked_arguments(session: Session) -> None:
    robot: Any = session.robot
    with pytest.raises(wb.WorkbenchError, match="reading 'force' is none of q, qd, wrench"):
        robot.inject("force", 1.0, at_cycle=1)
    with pytest.raises(wb.WorkbenchError, match="give at_cycle or at_time"):
        robot.inject("q", 1.0)
    with pytest.raises(wb.WorkbenchError, match="index 7 out of range for q"):
        robot.inject("q", 1.0, index=7, at_cycle=1)
    with pytest.raises(wb.WorkbenchError, match="a number or 6 numbers"):
        robot.inject("wrench", [1.0, 2.0], at_cycle=1)


def line_of(text: str) -> int:
    """The line of COMPONENTS holding `text` (where the loader says it is)."""
    return next(i for i, line in enumerate(COMPONENTS.splitlines(), 1) if text in line)


def _line() -> int:
    import inspect

    frame = inspect.currentframe()
    assert frame is not None and frame.f_back is not None
    return frame.f_back.f_lineno


def test_a_fault_sets_the_descriptors_safe_outputs_a_normal_end_leaves_them(
        session: Session) -> None:
    # the screwdriver switched on by a skill stays on through the motion after it; a
    # fault in that motion switches it off (robots/panda/robot.xml's safe_outputs)
    robot: Any = session.robot
    assert session.run("drive_and_move", timeout=5).event == "succeeded"
    assert robot.outputs()["screwdriver_on"] is True  # a normal end: as the skills set it
    robot.jump(3, 1.0, at_cycle=AT)
    session.start("drive_and_move")
    session.step(AT // 2)
    assert robot.outputs()["screwdriver_on"] is True
    result = session.resume(timeout=5)
    assert result.event == "error", result.message
    assert robot.outputs()["screwdriver_on"] is False
    assert any("safe output 'screwdriver_on' set to false" in line
               for line in session.runner.cycle.log)


def test_stopping_a_run_sets_the_safe_outputs(session: Session) -> None:
    robot: Any = session.robot
    session.start("drive_and_move")
    session.step(AT // 2)
    assert robot.outputs()["screwdriver_on"] is True
    session.stop()
    assert robot.outputs()["screwdriver_on"] is False
    loop: Any = session.runner
    assert f"{loop.time:.3f}: safe output 'screwdriver_on' set to false" in loop.cycle.log
    assert f"stopped after {loop.time:.3f} s" in (loop.result().message or "")


def test_a_safe_output_that_is_not_a_bool_is_refused_at_its_line(tmp_path: Path) -> None:
    text = (wb.robot_descriptor("panda")).read_text().replace(
        '<clone id="screwdriver_on" prototype="bool">false</clone>',
        '<clone id="screwdriver_on" prototype="string">off</clone>')
    path = tmp_path / "robot.xml"
    path.write_text(text.replace('<member id="model">panda.xml</member>',
                                 f'<member id="model">{wb.robot_descriptor("panda").parent}'
                                 '/panda.xml</member>'))
    lib = wb.load(path)
    with pytest.raises(wb.WorkbenchError) as err:
        wb.robot.RobotDescription.from_parameter(lib["robot"])
    line = text.splitlines().index(next(x for x in text.splitlines()
                                        if 'id="screwdriver_on"' in x)) + 1
    assert str(err.value) == (f"{wb.dsl.reader.display_path(path)}:{line}: error: robot "
                              "descriptor: safe output 'screwdriver_on' is 'off', not true or "
                              "false")
