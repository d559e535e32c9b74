"""The motion families of issue 12 on the simulated robot: the Cartesian variants
(skills/library/cartesian_variants.xml), joint space (joint_variants.xml), cylindrical
and spherical motions and pivot (curvilinear_motions.xml). Each runs in the tabletop
scene and is judged by where the robot went."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.session import Session

HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])  # the panda's robot.home

SKILLS = """<library>
  <clone id="t_partial" prototype="partial_lin">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
  </clone>
  <clone id="t_relative_partial" prototype="relative_partial_lin">
    <member id="tool">grip_point</member>
  </clone>
  <clone id="t_velocity" prototype="cartesian_velocity">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="axes">x</member>
  </clone>

  <clone id="t_ptp" prototype="ptp">
    <member id="positions">0.3, -0.6, 0, -2.2, 0, 1.6, 0.5</member>
  </clone>
  <clone id="t_relative_ptp_twice" prototype="sequence_skill">
    <member id="skills">
      <clone id="first" prototype="relative_ptp">
        <member id="offsets">0.2, 0, 0, 0, 0, 0, -0.1</member>
      </clone>
      <clone id="second" prototype="relative_ptp">
        <member id="offsets">0.2, 0, 0, 0, 0, 0, -0.1</member>
      </clone>
    </member>
  </clone>
  <clone id="t_relative_ptp" prototype="relative_ptp">
    <member id="offsets">0.2, 0, 0, 0, 0, 0, -0.1</member>
  </clone>
  <clone id="t_relative_mixed" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="tasks">
      <clone id="mixed" prototype="task">
        <member id="coordinates">x, z</member>
        <member id="desired">0.01, -8</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="coordinates">x</member>
            <member id="controller"><clone prototype="position_controller"/></member>
          </clone>
          <clone prototype="controller_assignment">
            <member id="coordinates">z</member>
            <member id="controller"><clone prototype="force_controller"/></member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="scripts">
      <clone prototype="relative_desired_script"/>
    </member>
  </clone>
  <clone id="t_joint_tracking" prototype="concurrency_skill">
    <member id="skills">
      <clone id="track" prototype="joint_tracking">
        <member id="positions">-0.2, -0.7, 0.1, -2.3, 0, 1.5, 0.9</member>
      </clone>
      <clone id="timer" prototype="idle_duration"><member id="duration">2.5</member></clone>
    </member>
  </clone>
  <clone id="t_joint_velocity" prototype="joint_velocity">
    <member id="velocity">0, 0, 0, 0, 0, 0, 0.3</member>
  </clone>

  <clone id="t_cylindrical_tracking" prototype="concurrency_skill">
    <member id="skills">
      <clone id="track" prototype="cylindrical_tracking">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="axes">r, theta, z</member>
        <member id="offsets">0.2, -2.2, 0.3</member>
      </clone>
      <clone id="timer" prototype="idle_duration"><member id="duration">3</member></clone>
    </member>
  </clone>
  <clone id="t_cylindrical_velocity" prototype="cylindrical_velocity">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
  </clone>
  <clone id="t_helix" prototype="helix">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="velocity">0.3, -0.01</member>
  </clone>
  <clone id="t_spherical_tracking" prototype="concurrency_skill">
    <member id="skills">
      <clone id="track" prototype="spherical_tracking">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="axes">r, azimuth, elevation</member>
        <member id="offsets">0.4, -2.2, 0.9</member>
      </clone>
      <clone id="timer" prototype="idle_duration"><member id="duration">3</member></clone>
    </member>
  </clone>
  <clone id="t_spherical_velocity" prototype="spherical_velocity">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="axes">r, elevation</member>
    <member id="velocity">0, -0.2</member>
  </clone>
  <clone id="t_pivot" prototype="pivot">
    <member id="tool">grip_point</member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = Path(tmp_path_factory.mktemp("families")) / "motion_tests.xml"
    path.write_text(SKILLS)
    return wb.load(path, library=True, robot="panda")


def pose(p: dict[str, list[float]]) -> pin.SE3:
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


def run(lib: wb.Library, skill: str, timeout: float = 10) -> tuple[Session, wb.RunResult]:
    s = Session(lib, scene="tabletop")
    result = s.run(skill, timeout=timeout)
    assert result.event == "succeeded", result.message
    return s, result


def tool_in_target(result: wb.RunResult) -> np.ndarray:
    """grip_point's position in component_2 (the real poses at the end of the run)."""
    rel = pose(result.frames["component_2"]).inverse() * pose(result.frames["grip_point"])
    return np.asarray(rel.translation)


def grip_path(s: Session, result: wb.RunResult) -> np.ndarray:
    """grip_point's position (base frame, the control model) at every cycle."""
    path = []
    for q in result.trace.q:
        s.tree.update(q)
        path.append(s.tree.pose("grip_point").translation.copy())
    return np.array(path)


def cylindrical(p: np.ndarray) -> tuple[float, float, float]:
    return float(np.hypot(p[0], p[1])), float(np.arctan2(p[1], p[0])), float(p[2])


def spherical(p: np.ndarray) -> tuple[float, float, float]:
    r = float(np.linalg.norm(p))
    return r, float(np.arctan2(p[1], p[0])), float(np.arcsin(p[2] / r))


# ------------------------------------------------------------------ Cartesian

def test_partial_lin_reaches_the_height_and_leaves_the_other_axes_free(
        lib: wb.Library) -> None:
    _, result = run(lib, "t_partial")
    p = tool_in_target(result)
    assert p[2] == pytest.approx(0.1, abs=0.0015)          # the default: z 10 cm above
    assert np.hypot(p[0], p[1]) > 0.1                      # x, y not driven to the target


def test_relative_partial_lin_moves_2_cm_along_the_tool_axis_only(lib: wb.Library) -> None:
    s, result = run(lib, "t_relative_partial")
    path = grip_path(s, result)
    move = path[-1] - path[0]
    assert abs(move[2]) == pytest.approx(0.02, abs=0.0015)  # the tool points down
    assert np.linalg.norm(move[:2]) < 0.01


def test_cartesian_velocity_moves_at_its_speed_for_its_duration(lib: wb.Library) -> None:
    s, result = run(lib, "t_velocity")
    assert result.sim_time == pytest.approx(1.0, abs=0.01)
    path = grip_path(s, result)
    move = path[-1] - path[0]                              # component_2's x is the base's
    assert move[0] == pytest.approx(0.02, abs=0.002)


# ------------------------------------------------------------------ joint space

def test_ptp_brings_every_joint_to_its_position(lib: wb.Library) -> None:
    _, result = run(lib, "t_ptp")
    q = np.asarray(result.trace.q)
    assert np.abs(q[-1] - [0.3, -0.6, 0, -2.2, 0, 1.6, 0.5]).max() < 0.003


def test_relative_ptp_turns_by_its_offsets_from_each_start(lib: wb.Library) -> None:
    _, result = run(lib, "t_relative_ptp_twice")
    q = np.asarray(result.trace.q)
    path = np.asarray(result.trace.path)
    second = np.flatnonzero([p.endswith("second") for p in path])[0]
    step = np.array([0.2, 0, 0, 0, 0, 0, -0.1])
    assert np.abs(q[second] - (HOME + step)).max() < 0.003    # the first from home
    assert np.abs(q[-1] - (q[second] + step)).max() < 0.003   # the second from there


def test_relative_ptp_edited_while_it_runs_still_counts_from_its_start(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    s.start("t_relative_ptp")
    s.step(50)
    offsets = lib["t_relative_ptp"]["offsets"]
    offsets.value = [0, 0, 0, 0, 0, 0, 0.15]
    try:
        result = s.resume(timeout=10)
    finally:
        offsets.value = [0.2, 0, 0, 0, 0, 0, -0.1]
    assert result.event == "succeeded", result.message
    q = np.asarray(result.trace.q)
    assert np.abs(q[-1] - (HOME + [0, 0, 0, 0, 0, 0, 0.15])).max() < 0.003


def test_relative_desired_counts_positions_from_the_start_but_keeps_forces(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    x0 = s.tree.relative("component_2", "grip_point").translation[0]
    s.start("t_relative_mixed")
    s.step(1)
    task = s.runner.root.tasks[0]  # type: ignore[union-attr]
    assert task.desired == pytest.approx([x0 + 0.01, -8.0], abs=1e-6)


def test_joint_tracking_holds_the_joints_at_its_positions(lib: wb.Library) -> None:
    _, result = run(lib, "t_joint_tracking")
    q = np.asarray(result.trace.q)
    assert np.abs(q[-1] - [-0.2, -0.7, 0.1, -2.3, 0, 1.5, 0.9]).max() < 0.003


def test_joint_velocity_turns_only_the_joint_given_a_velocity(lib: wb.Library) -> None:
    _, result = run(lib, "t_joint_velocity")
    q = np.asarray(result.trace.q)
    turned = q[-1] - q[0]
    assert turned[6] == pytest.approx(0.3, abs=0.02)       # 0.3 rad/s for 1 s
    assert np.abs(turned[:6]).max() < 0.002


# ------------------------------------------------------------------ cylindrical, spherical

def test_cylindrical_tracking_reaches_radius_angle_and_height(lib: wb.Library) -> None:
    _, result = run(lib, "t_cylindrical_tracking")
    r, theta, z = cylindrical(tool_in_target(result))
    assert (r, theta, z) == pytest.approx((0.2, -2.2, 0.3), abs=0.002)


def test_cylindrical_velocity_turns_the_tool_about_the_target_axis(lib: wb.Library) -> None:
    s, result = run(lib, "t_cylindrical_velocity")
    c2 = pose(result.frames["component_2"]).translation       # fixed on the table
    path = grip_path(s, result) - c2
    turned = cylindrical(path[-1])[1] - cylindrical(path[0])[1]
    assert turned == pytest.approx(0.2, abs=0.01)            # default 0.2 rad/s, 1 s


def test_helix_turns_and_sinks_at_constant_radius(lib: wb.Library) -> None:
    s, result = run(lib, "t_helix")
    c2 = pose(result.frames["component_2"]).translation
    path = grip_path(s, result) - c2
    start, end = cylindrical(path[0]), cylindrical(path[-1])
    assert end[1] - start[1] == pytest.approx(0.3, abs=0.01)
    assert end[2] - start[2] == pytest.approx(-0.01, abs=0.001)
    radii = np.hypot(path[:, 0], path[:, 1])
    assert np.abs(radii - start[0]).max() < 0.001           # held all the way


def test_spherical_tracking_reaches_distance_azimuth_and_elevation(lib: wb.Library) -> None:
    _, result = run(lib, "t_spherical_tracking")
    got = spherical(tool_in_target(result))
    assert got == pytest.approx((0.4, -2.2, 0.9), abs=0.002)


def test_spherical_velocity_lowers_the_elevation_at_constant_distance(
        lib: wb.Library) -> None:
    s, result = run(lib, "t_spherical_velocity")
    c2 = pose(result.frames["component_2"]).translation
    path = grip_path(s, result) - c2
    start, end = spherical(path[0]), spherical(path[-1])
    assert end[2] - start[2] == pytest.approx(-0.2, abs=0.01)
    assert end[0] == pytest.approx(start[0], abs=0.002)


def test_pivot_turns_the_tool_about_its_point_which_stays_put(lib: wb.Library) -> None:
    s, result = run(lib, "t_pivot")
    path = grip_path(s, result)
    assert np.linalg.norm(path - path[0], axis=1).max() < 0.001
    s.tree.update(np.asarray(result.trace.q[0]))
    before = s.tree.pose("grip_point").rotation.copy()
    s.tree.update(np.asarray(result.trace.q[-1]))
    after = s.tree.pose("grip_point").rotation
    turn = pin.log3(before.T @ after)
    assert turn == pytest.approx([0, 0.2, 0], abs=0.006)    # pitch, in the tool's axes
