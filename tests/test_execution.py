"""Skills run on the simulated robot: the paper's listings as a user runs them (issue 5)."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.session import Session


def load(robot: str = "panda", *extra: Path) -> wb.Library:
    return wb.load(DATA / "usage.xml", DATA / "execution.xml", *extra, library=True, robot=robot)


def pose(p: dict[str, list[float]] | tuple[np.ndarray, np.ndarray]) -> pin.SE3:
    """A pose from the run's JSON form or from `MujocoRobot.truth_frames()`."""
    pos, quat = (p["pos"], p["quat"]) if isinstance(p, dict) else p
    w, x, y, z = quat
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(pos))


def relative(frames: dict, base: str, tip: str) -> pin.SE3:
    return pose(frames[base]).inverse() * pose(frames[tip])


@pytest.fixture
def helpers_allowed() -> Iterator[None]:
    """tests.helpers' components allowed for one test only (the allowlist is global)."""
    with wb.instantiate.allowing_package("tests.helpers"):
        yield
    assert "tests.helpers" not in wb.instantiate.allowed_packages()


@pytest.fixture(params=["panda", "ur5e"])
def session(request: pytest.FixtureRequest) -> Session:
    return Session(load(request.param), scene="tabletop")


def test_my_lin_motion_ends_10cm_above_component_1_leaving_the_rest_free(
        session: Session) -> None:
    result = session.run("my_lin_motion", timeout=10)
    assert result.event == "succeeded"
    rel = relative(result.frames, "component_1", "grip_point")  # the plant's truth
    assert rel.translation[2] == pytest.approx(0.100, abs=1e-3)
    # x, y and the orientation were left free: only z was ever controlled
    assert result.trace.tasks() == ["my_lin_motion.tasks.tracking_task"]
    assert result.trace.coordinates() == ["z"]
    assert np.linalg.norm(rel.translation[:2]) > 0.05  # nothing pulled it over the part


def test_my_approach_passes_above_then_ends_at_component_1(session: Session) -> None:
    result = session.run("my_approach", timeout=20)
    assert result.event == "succeeded"
    rel = relative(result.frames, "component_1", "grip_point")
    assert np.linalg.norm(rel.translation) < 1e-3
    assert np.linalg.norm(pin.log3(rel.rotation)) < 0.01
    # when the first lin_motion succeeded, the tool was 0.1 m above the target
    (t_above, path, event), (_t, path2, _e) = result.trace.events
    assert path.endswith("above") and event == "succeeded" and path2.endswith("onto")
    i = result.trace.time.index(t_above)
    session.tree.update(result.trace.q[i])
    above = session.tree.relative("component_1", "grip_point")
    assert np.allclose(above.translation, [0, 0, 0.1], atol=1e-3)


def test_hold_pose_holds_within_1mm_under_a_20N_push() -> None:
    s = Session(load(), scene="tabletop")
    s.start("hold_grip")
    start = pose(s.robot.truth_frames()["grip_point"]).translation
    hand = f"{s.robot_param['name'].value}_hand"
    s.step(25)
    s.robot.apply_wrench(hand, force=(0.0, 20.0, 0.0), duration=1.0)
    worst = 0.0
    for _ in range(500):
        s.step()
        now = pose(s.robot.truth_frames()["grip_point"]).translation
        worst = max(worst, float(np.linalg.norm(now - start)))
    s.stop()
    assert worst < 1e-3
    assert "hold_temp_frame" not in s.tree  # the script removed its frame at stop
    # the push was really felt: without hold_pose the servo alone yields more
    assert np.max(np.linalg.norm(np.asarray(s.runner.trace.wrench)[:, :3], axis=1)) > 15  # type: ignore


def test_relative_lin_moves_relative_to_its_start_pose(session: Session) -> None:
    start = pose(session.robot.truth_frames()["grip_point"])
    result = session.run("up_5cm", timeout=10)
    assert result.event == "succeeded"
    end = pose(result.frames["grip_point"])
    moved = start.inverse() * end
    assert moved.translation[2] == pytest.approx(0.05, abs=1e-3)
    assert np.linalg.norm(moved.translation[:2]) < 3e-3
    assert "relative_lin_start" not in session.tree


def test_idle_duration_ends_after_its_duration_within_one_cycle(session: Session) -> None:
    result = session.run("half_second", timeout=5)
    assert result.event == "succeeded"
    assert abs(result.sim_time - 0.5) <= session.robot.period + 1e-9


def test_wait_for_input_ends_when_the_input_rises(session: Session) -> None:
    session.robot.reset()
    session.start("wait_ready", reset=False)
    session.robot.schedule_input("part_ready", True, at_time=0.3)
    result = session.runner.run(timeout=5)  # type: ignore[union-attr]
    assert result.event == "succeeded"
    assert 0.3 <= result.sim_time <= 0.3 + 2 * session.robot.period + 1e-9


def test_set_output_sets_it(session: Session) -> None:
    assert not session.robot.outputs().get("lamp", False)
    result = session.run("lamp_on", timeout=5)
    assert result.event == "succeeded"
    assert session.robot.outputs()["lamp"] is True


def test_an_unhandled_event_ends_the_whole_application() -> None:
    result = Session(load()).run("oops_app", timeout=5)
    assert result.event == "oops"
    assert [e for _t, _p, e in result.trace.events] == ["succeeded", "oops"]
    assert not any("never" in p for p in result.trace.path)


def test_statechart_transitions_to_target_then_outcome() -> None:
    result = Session(load()).run("chart", timeout=5)
    assert result.event == "done"
    paths = result.trace.path
    assert paths[0] == "chart/a" and paths[-1] == "chart/b"
    assert result.sim_time == pytest.approx(0.2, abs=0.01)


def test_concurrency_ends_with_the_first_event_inside() -> None:
    result = Session(load()).run("side_by_side", timeout=5)
    assert result.event == "fast_done"
    assert result.trace.path[0] == "side_by_side/(slow | fast)"
    assert result.sim_time == pytest.approx(0.1, abs=0.01)


@pytest.mark.usefixtures("helpers_allowed")
def test_a_failing_solver_ends_with_error_and_stops_the_robot_that_cycle(tmp_path: Path) -> None:
    f = tmp_path / "broken.xml"
    f.write_text("""<library>
  <type id="nan_controller" prototype="position_controller">
    <meta>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">tests.helpers.broken</member>
          <member id="class">NanController</member>
        </clone>
      </member>
    </meta>
  </type>
  <clone id="broken_lin" prototype="my_lin_motion">
    <member id="tasks">
      <member id="tracking_task">
        <member id="controller_assignments">
          <member id="position">
            <member id="controller">
              <clone prototype="nan_controller"/>
            </member>
          </member>
        </member>
      </member>
    </member>
  </clone>
</library>""")
    s = Session(load("panda", f))
    result = s.run("broken_lin", timeout=2)
    assert result.event == "error"
    assert result.cycles == 1
    assert np.all(result.trace.qdot[-1] == 0.0)
    assert np.all(np.isfinite(result.trace.qdot[-1]))


def test_an_implementation_outside_the_allowed_packages_is_refused(tmp_path: Path) -> None:
    f = tmp_path / "evil.xml"
    f.write_text("""<library>
  <type id="evil_monitor" prototype="monitor">
    <meta>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">os</member>
          <member id="class">system</member>
        </clone>
      </member>
    </meta>
  </type>
  <clone id="evil" prototype="idle">
    <member id="monitors"><clone prototype="evil_monitor"/></member>
  </clone>
</library>""")
    lib = load("panda", f)
    with pytest.raises(wb.WorkbenchError) as err:
        Session(lib).run("evil", timeout=1)
    assert "evil.xml:6: error: implementation 'os.system'" in str(err.value)
    assert "outside the allowed packages" in str(err.value)


def test_a_package_allowed_for_a_block_or_until_disallowed_is_refused_after(
        tmp_path: Path) -> None:
    f = tmp_path / "gizmo.xml"
    f.write_text("""<library>
  <clone id="gizmo_script" prototype="script">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.broken</member>
      <member id="class">FailingScript</member>
    </clone></member></meta>
  </clone>
</library>""")
    gizmo = load("panda", f)["gizmo_script"]
    with wb.instantiate.allowing_package("tests.helpers"):
        assert wb.instantiate.implementation_class(gizmo).__name__ == "FailingScript"
    with pytest.raises(wb.WorkbenchError, match="outside the allowed packages"):
        wb.instantiate.implementation_class(gizmo)
    wb.instantiate.allow_package("tests.helpers")
    try:
        assert wb.instantiate.implementation_class(gizmo).__name__ == "FailingScript"
    finally:
        wb.instantiate.disallow_package("tests.helpers")
    with pytest.raises(wb.WorkbenchError, match="gizmo.xml:4: error: .*outside the allowed"):
        wb.instantiate.implementation_class(gizmo)
    with pytest.raises(wb.WorkbenchError, match="cannot be disallowed"):
        wb.instantiate.disallow_package("workbench")


def test_the_paper_module_name_maps_onto_the_component_library() -> None:
    lib = wb.load(DATA / "listings.xml", robot="panda")
    result = Session(lib).run("my_lin_motion", timeout=10)
    assert result.event == "succeeded"  # Listing 1's component_library.monitors.basic


def test_a_frame_missing_from_the_scene_names_the_chain(tmp_path: Path) -> None:
    f = tmp_path / "lost.xml"
    f.write_text("""<library>
  <clone id="lost" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_9</member>
  </clone>
</library>""")
    with pytest.raises(wb.WorkbenchError) as err:
        Session(load("panda", f)).run("lost", timeout=1)
    # named at the user's line that gave the frame, with the library's chain
    assert ("lost.xml:4: error: chains 'ch_target' tip, 'ch_feature' base: unknown frame "
            "'component_9'") in str(err.value)
    assert "(in chain at skills/library/cartesian.xml:" in str(err.value)


def test_breakpoint_pause_edit_and_resume() -> None:
    lib = load()
    s = Session(lib)
    s.start("my_approach", breakpoints=["succeeded"])
    s.resume(timeout=10)
    assert s.paused_on == "succeeded" and s.active == "my_approach/onto"
    # edited while paused: the running sub-skill re-reads its parameters when resumed
    lib["my_approach"].skills["onto"].tasks.tracking_task.desired = "0, 0, 0.02, 0, 0, 0"
    result = s.resume(timeout=10)
    assert result.event == "succeeded"
    rel = relative(result.frames, "component_1", "grip_point")
    assert rel.translation[2] == pytest.approx(0.02, abs=1.5e-3)


def test_overrides_apply_to_one_run_only() -> None:
    lib = load()
    s = Session(lib)
    result = s.run("my_lin_motion", timeout=10, overrides={"my_lin_motion.offsets": 0.05})
    assert result.event == "succeeded"
    assert relative(result.frames, "component_1", "grip_point").translation[2] == \
        pytest.approx(0.05, abs=1e-3)
    assert lib["my_lin_motion"].offsets.value == [0.1]
    assert not lib.undo() or lib["my_lin_motion"].offsets.value == [0.1]


def test_rate_is_settable() -> None:
    result = Session(load(), rate=500).run("half_second", timeout=2)
    assert result.cycles == pytest.approx(250, abs=1)
    assert math.isclose(result.sim_time, 0.5, abs_tol=1 / 500 + 1e-9)


def test_a_required_parameter_left_undefined_is_named_before_the_run(tmp_path: Path) -> None:
    f = tmp_path / "half.xml"
    f.write_text('<library>\n<clone id="half" prototype="lin_motion">\n'
                 '  <member id="target">component_1</member>\n</clone>\n</library>')
    with pytest.raises(wb.WorkbenchError) as err:
        Session(load("panda", f)).run("half", timeout=1)
    assert "'half.tool' is required but undefined" in str(err.value)
    assert "skills/library/cartesian.xml:" in str(err.value)


def test_only_skills_run() -> None:
    with pytest.raises(wb.WorkbenchError, match="is a monitor, not a skill"):
        Session(load()).run("duration_monitor")


def test_commanded_velocity_respects_the_acceleration_limits(session: Session) -> None:
    result = session.run("my_approach", timeout=20)
    qdot = np.asarray(result.trace.qdot)
    steps = np.abs(np.diff(np.vstack([np.zeros(qdot.shape[1]), qdot]), axis=0))
    limit = np.asarray(session.robot_param["acceleration_limit"].value) * session.robot.period
    assert np.all(steps[:-1] <= limit + 1e-9)  # the last cycle stops: zero at once


def test_a_paused_or_stopped_run_says_so() -> None:
    s = Session(load())
    s.start("my_approach", breakpoints=["succeeded"])
    paused = s.resume(timeout=10)
    assert paused.status == "paused" and paused.event is None
    assert "paused" in repr(paused) and "my_approach/onto" in str(paused.message)
    stopped = s.stop()
    assert stopped.status == "stopped" and "stopped after" in str(stopped.message)
    timed_out = s.run("hold_grip", timeout=0.1)
    assert timed_out.status == "timed out" and timed_out.event is None


def test_session_mistakes_are_explained() -> None:
    lib = load()
    with pytest.raises(wb.WorkbenchError, match="the robot comes with the library"):
        Session(lib, robot="ur5e")
    s = Session(lib)
    with pytest.raises(wb.WorkbenchError, match="did you mean 'succeeded'"):
        s.start("my_approach", breakpoints=["succeded"])
    with pytest.raises(wb.WorkbenchError, match="positive number of seconds"):
        s.run("my_lin_motion", timeout=-1)


def test_a_bad_override_names_the_callers_line() -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Session(load()).run("my_lin_motion", overrides={"my_lin_motion.offsets": "abc"})
    assert str(err.value).startswith("tests/test_execution.py:")
    assert "'abc' is not a float" in str(err.value)


@pytest.mark.usefixtures("helpers_allowed")
def test_a_skill_failing_to_start_mid_run_stops_everything_cleanly(tmp_path: Path) -> None:
    f = tmp_path / "gizmo.xml"
    f.write_text("""<library>
  <type id="gizmo_script" prototype="script">
    <meta><member id="implementation"><clone prototype="python">
      <member id="module">tests.helpers.broken</member>
      <member id="class">FailingScript</member>
    </clone></member></meta>
  </type>
  <clone id="gizmo_app" prototype="concurrency_skill">
    <member id="skills">
      <clone id="hold" prototype="hold_pose"><member id="tool">grip_point</member></clone>
      <clone id="steps" prototype="sequence_skill">
        <member id="skills">
          <clone id="wait" prototype="idle_duration"><member id="duration">0.1</member></clone>
          <clone id="use" prototype="idle">
            <member id="scripts"><clone prototype="gizmo_script"/></member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>""")
    s = Session(load("panda", f))
    result = s.run("gizmo_app", timeout=5)
    assert result.event == "error"
    assert "RuntimeError: the gizmo is not connected" in str(result.message)
    assert result.sim_time == pytest.approx(0.1, abs=0.01)
    assert "hold_temp_frame" not in s.tree  # hold_pose's script cleaned up
    assert not any(sk.active for sk in s.runner.root.walk())  # type: ignore[union-attr]


def test_two_concurrent_skills_making_the_same_frame_are_refused(tmp_path: Path) -> None:
    f = tmp_path / "twice.xml"
    f.write_text("""<library>
  <clone id="twice" prototype="concurrency_skill">
    <member id="skills">
      <clone id="h1" prototype="hold_pose"><member id="tool">grip_point</member></clone>
      <clone id="h2" prototype="hold_pose"><member id="tool">grip_point</member></clone>
    </member>
  </clone>
</library>""")
    with pytest.raises(wb.WorkbenchError, match="both make the temporary frame "
                                                "'hold_temp_frame'"):
        Session(load("panda", f)).run("twice")


def test_sub_skills_may_use_a_frame_their_parent_makes(tmp_path: Path) -> None:
    f = tmp_path / "parent_frame.xml"
    f.write_text("""<library>
  <clone id="from_start" prototype="sequence_skill">
    <member id="scripts">
      <clone prototype="temp_frame_script">
        <member id="frame">seq_start</member>
        <member id="source">grip_point</member>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>
    <member id="skills">
      <clone id="up" prototype="lin_motion">
        <member id="tool">grip_point</member><member id="target">seq_start</member>
        <member id="offsets">0, 0, 0.03, 0, 0, 0</member>
      </clone>
      <clone id="back" prototype="lin_motion">
        <member id="tool">grip_point</member><member id="target">seq_start</member>
      </clone>
    </member>
  </clone>
</library>""")
    s = Session(load("panda", f))
    start = pose(s.robot.truth_frames()["grip_point"])
    result = s.run("from_start", timeout=10)
    assert result.event == "succeeded"
    assert np.linalg.norm((start.inverse() * pose(result.frames["grip_point"])).translation) \
        < 2e-3
    assert "seq_start" not in s.tree


def test_all_events_of_a_cycle_are_processed_in_order(tmp_path: Path) -> None:
    f = tmp_path / "same_cycle.xml"
    f.write_text("""<library>
  <clone id="same_cycle" prototype="concurrency_skill">
    <member id="skills">
      <clone id="steps" prototype="sequence_skill">
        <member id="skills">
          <clone id="one" prototype="idle_duration"><member id="duration">0.1</member></clone>
          <clone id="two" prototype="idle_duration"><member id="duration">0.1</member></clone>
        </member>
      </clone>
      <clone id="guard" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="monitors"><member id="timer"><member id="event">guard_done</member></member>
        </member>
      </clone>
    </member>
  </clone>
</library>""")
    result = Session(load("panda", f)).run("same_cycle", timeout=2)
    assert result.event == "guard_done"
    (t1, p1, e1), (t2, p2, e2) = result.trace.events
    assert t1 == t2 and (p1.endswith("one"), e1) == (True, "succeeded")
    assert (p2.endswith("guard"), e2) == (True, "guard_done")


@pytest.mark.parametrize("method", ["sequential", "weighted"])
def test_the_other_solvers_run_the_same_skill(method: str) -> None:
    result = Session(load(), method=method).run("my_approach", timeout=20)
    assert result.event == "succeeded"
    assert np.linalg.norm(relative(result.frames, "component_1", "grip_point").translation) \
        < 1e-3
    with pytest.raises(wb.WorkbenchError, match="solver method 'fastest'"):
        Session(load(), method="fastest").run("my_approach")


def test_joint_motion_reaches_its_joint_positions(tmp_path: Path) -> None:
    target = [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5]
    f = tmp_path / "bend.xml"
    f.write_text('<library><clone id="bend" prototype="joint_motion">'
                 f'<member id="positions">{", ".join(map(str, target))}</member>'
                 '</clone></library>')
    s = Session(load("panda", f))
    result = s.run("bend", timeout=10)
    assert result.event == "succeeded"
    assert np.allclose(s.robot.read().q, target, atol=3e-3)


def test_move_home_on_either_robot(session: Session) -> None:
    home = np.asarray(session.robot_param["home"].value)
    session.robot.reset()
    session.start("up_5cm", reset=False)
    session.resume(timeout=10)  # away from home first
    assert np.max(np.abs(session.robot.read().q - home)) > 0.01
    result = session.run("move_home", timeout=10, reset=False)
    assert result.event == "succeeded"
    assert np.allclose(session.robot.read().q, home, atol=3e-3)
