"""Trajectory-profiled motions (issue 12): lin_trajectory and ptp_trajectory
(skills/library/trajectories.xml), a jerk-limited ruckig trajectory tracked by the
position controller with feed-forward. Each runs in the tabletop scene; the desired
profile is read back from the trace (error + actual coordinates) and must respect its
limits at every cycle to rounding; the measured motion within a stated tolerance."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.session import Session

HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])  # the panda's robot.home
PTP_GOAL = [0.3, -0.6, 0.0, -2.2, 0.0, 1.6, 0.5]
LIN_GOAL = np.array([0.05, 0.1, 0.15])   # grip_point in component_2 (m)

SKILLS = f"""<library>
  <clone id="t_lin" prototype="lin_trajectory">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="axes">x, y, z</member>
    <member id="offsets">{", ".join(map(str, LIN_GOAL))}</member>
  </clone>
  <clone id="t_plain_lin" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_2</member>
    <member id="axes">x, y, z</member>
    <member id="offsets">{", ".join(map(str, LIN_GOAL))}</member>
  </clone>
  <clone id="t_ptp" prototype="ptp_trajectory">
    <member id="positions">{", ".join(map(str, PTP_GOAL))}</member>
  </clone>
  <clone id="t_turn" prototype="ptp_trajectory">
    <member id="positions">0.8, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785</member>
  </clone>
</library>
"""

# the measured motion (the robot's servos lag the command by ~20 ms and catch up):
# how far above each limit it may go
MEASURED_TOLERANCE = {"velocity": 0.15, "acceleration": 0.5, "jerk": 0.6}
# relative: a third difference of samples of ~0.3 m over dt^3 = 6.4e-8 s^3 magnifies their
# rounding (1e-16) to ~1e-9 of a jerk limit of 5
ROUNDING = 1e-8


@pytest.fixture(scope="module")
def skills_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = Path(tmp_path_factory.mktemp("trajectories")) / "trajectory_tests.xml"
    path.write_text(SKILLS)
    return path


@pytest.fixture(scope="module")
def lib(skills_file: Path) -> wb.Library:
    return wb.load(skills_file, library=True, robot="panda")


def run(lib: wb.Library, skill: str, **overrides: object) -> tuple[Session, wb.RunResult]:
    s = Session(lib, scene="tabletop")
    result = s.run(skill, timeout=20, overrides={f"{skill}.{k}": v for k, v in overrides.items()})
    assert result.event == "succeeded", result.message
    return s, result


def errors(result: wb.RunResult, coordinates: list[str]) -> np.ndarray:
    task = result.trace.tasks()[0]
    return np.array([[e[task][c] for c in coordinates] for e in result.trace.errors])


def tool_positions(s: Session, result: wb.RunResult) -> np.ndarray:
    """grip_point in component_2 at every cycle (the control model at the measured q)."""
    out = []
    for q in result.trace.q:
        s.tree.update(q)
        out.append(s.tree.relative("component_2", "grip_point").translation.copy())
    return np.array(out)


def derivatives(p: np.ndarray, dt: float) -> dict[str, np.ndarray]:
    """Per coordinate, the largest |velocity|, |acceleration|, |jerk| of the samples (finite
    differences: each is an average of the continuous derivative, so bounded by its limit)."""
    return {name: np.abs(np.diff(p, k, axis=0) / dt**k).max(axis=0)
            for k, name in ((1, "velocity"), (2, "acceleration"), (3, "jerk"))}


def limits(lib: wb.Library, skill: str, n: int) -> dict[str, np.ndarray]:
    out = {}
    for name in ("velocity", "acceleration", "jerk"):
        values = np.asarray(lib[skill][f"max_{name}"].value, dtype=float)
        out[name] = values[:n] if values.size > 1 else np.full(n, values[0])
    return out


def assert_within(found: dict[str, np.ndarray], bound: dict[str, np.ndarray],
                  tolerance: dict[str, float] | float) -> None:
    for name, values in found.items():
        slack = tolerance if isinstance(tolerance, float) else tolerance[name]
        assert np.all(values <= bound[name] * (1 + slack + ROUNDING)), (name, values, bound[name])


def pose(p: dict[str, list[float]]) -> pin.SE3:
    w, x, y, z = p["quat"]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.asarray(p["pos"]))


def moving(desired: np.ndarray) -> np.ndarray:
    """The cycles at which the desired values still change (the trajectory runs)."""
    return np.flatnonzero(np.abs(np.diff(desired, axis=0)).max(axis=1) > 0)


# ------------------------------------------------------------------ lin_trajectory

@pytest.mark.parametrize("robot", ["panda", "ur5e"])
def test_lin_trajectory_keeps_its_limits_on_a_straight_line_and_ends_at_the_target(
        skills_file: Path, robot: str) -> None:
    lib = wb.load(skills_file, library=True, robot=robot)
    s, result = run(lib, "t_lin")
    dt = result.trace.time[1] - result.trace.time[0]
    actual = tool_positions(s, result)
    desired = errors(result, ["x", "y", "z"]) + actual
    bound = limits(lib, "t_lin", 3)
    assert_within(derivatives(desired, dt), bound, 0.0)                # the profile: exactly
    assert_within(derivatives(actual, dt), bound, MEASURED_TOLERANCE)  # the robot: nearly
    # the limits are reached (a profile far below them would pass the above trivially)
    assert derivatives(desired, dt)["velocity"].max() == pytest.approx(0.1, rel=1e-6)
    # a straight line from the start to the target: every sample on the segment
    start, target = desired[0], LIN_GOAL
    along = (desired - start) @ (target - start) / np.sum((target - start) ** 2)
    off_line = desired - (start + np.outer(along, target - start))
    assert np.abs(off_line).max() < 1e-9
    assert along.min() >= -1e-12 and along.max() <= 1 + 1e-12
    # it ends within the monitor's tolerance (1 mm), judged in the world, not the model
    rel = pose(result.frames["component_2"]).inverse() * pose(result.frames["grip_point"])
    assert np.abs(np.asarray(rel.translation) - LIN_GOAL).max() < 0.001
    # the monitor judged the target, not the trajectory: it ended after the profile did
    assert result.sim_time > dt * (moving(desired)[-1] + 1)


def test_lin_trajectory_follows_its_profile_closely_through_the_feed_forward(
        lib: wb.Library) -> None:
    s, result = run(lib, "t_lin")
    # the position controller alone (gain 5 1/s) would trail 0.1 m/s by 20 mm
    assert np.abs(errors(result, ["x", "y", "z"])).max() < 0.0025


def test_a_plain_lin_motion_breaks_the_limits_the_trajectory_keeps(lib: wb.Library) -> None:
    # the measured check can fail: lin_motion's velocity step jerks the tool far beyond
    s, result = run(lib, "t_plain_lin")
    dt = result.trace.time[1] - result.trace.time[0]
    found = derivatives(tool_positions(s, result), dt)
    bound = limits(lib, "t_lin", 3)
    assert np.all(found["jerk"] > bound["jerk"] * (1 + MEASURED_TOLERANCE["jerk"]) * 10)


# ------------------------------------------------------------------ ptp_trajectory

def test_ptp_trajectory_keeps_its_limits_in_every_joint_and_ends_at_its_positions(
        lib: wb.Library) -> None:
    _, result = run(lib, "t_ptp")
    dt = result.trace.time[1] - result.trace.time[0]
    q = np.asarray(result.trace.q)
    joints = result.trace.coordinates(result.trace.tasks()[0])
    desired = errors(result, joints) + q
    bound = limits(lib, "t_ptp", 7)
    assert_within(derivatives(desired, dt), bound, 0.0)
    assert_within(derivatives(q, dt), bound, MEASURED_TOLERANCE)
    # synchronized: every joint starts and ends its motion together
    turned = desired[-1] - desired[0]
    progress = (desired - desired[0])[:, turned != 0] / turned[turned != 0]
    assert np.abs(progress - progress[:, :1]).max() < 1e-9
    assert np.abs(q[-1] - PTP_GOAL).max() < 0.002     # the monitor's tolerance
    assert np.abs(errors(result, joints)).max() < 0.008   # tracked with feed-forward


@pytest.mark.parametrize(("limit", "value", "duration"), [
    # one joint turns 0.8 rad from rest to rest; reaching both the velocity and the
    # acceleration limit, the profile lasts D/v + v/a + a/j (defaults v 0.5, a 1, j 5)
    (None, None, 0.8 / 0.5 + 0.5 / 1.0 + 1.0 / 5.0),
    ("max_velocity", 0.25, 0.8 / 0.25 + 0.25 / 1.0 + 1.0 / 5.0),
    ("max_acceleration", 0.5, 0.8 / 0.5 + 0.5 / 0.5 + 0.5 / 5.0),
    ("max_jerk", 2.0, 0.8 / 0.5 + 0.5 / 1.0 + 1.0 / 2.0),
])
def test_each_limit_changes_the_duration_of_the_motion_as_a_jerk_limited_profile_does(
        lib: wb.Library, limit: str | None, value: float | None, duration: float) -> None:
    _, result = run(lib, "t_turn", **({limit: value} if limit else {}))
    dt = result.trace.time[1] - result.trace.time[0]
    joints = result.trace.coordinates(result.trace.tasks()[0])
    desired = errors(result, joints) + np.asarray(result.trace.q)
    took = dt * (moving(desired)[-1] + 1)   # the cycle the profile reached its end
    assert abs(took - duration) <= dt + 1e-9
    assert desired[-1] == pytest.approx([0.8, *HOME[1:]], abs=1e-12)


def test_a_target_edited_while_it_moves_is_reached_along_a_new_profile_within_the_limits(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    s.start("t_turn")
    s.step(200)    # 0.8 s: cruising at 0.5 rad/s
    positions = lib["t_turn"]["positions"]
    positions.value = [0.4, *HOME[1:]]
    try:
        result = s.resume(timeout=20)
    finally:
        positions.value = [0.8, *HOME[1:]]
    assert result.event == "succeeded", result.message
    dt = result.trace.time[1] - result.trace.time[0]
    joints = result.trace.coordinates(result.trace.tasks()[0])
    q = np.asarray(result.trace.q)
    desired = errors(result, joints) + q
    # planned again from where the profile was, at speed: no step in any derivative
    assert_within(derivatives(desired, dt), limits(lib, "t_turn", 7), 0.0)
    assert np.abs(q[-1] - [0.4, *HOME[1:]]).max() < 0.002


# ------------------------------------------------------------------ bad limits

@pytest.mark.parametrize(("member", "value", "message"), [
    ("max_velocity", "0", "must be a finite number > 0"),
    ("max_jerk", "-5", "must be a finite number > 0"),
    ("max_acceleration", "1, 2", "has 2 values; expected 1, 7"),
])
def test_a_bad_limit_is_refused_at_its_file_and_line(
        tmp_path: Path, member: str, value: str, message: str) -> None:
    path = tmp_path / "bad.xml"
    path.write_text(f"""<library>
  <clone id="bad" prototype="ptp_trajectory">
    <member id="positions">0.3, -0.6, 0, -2.2, 0, 1.6, 0.5</member>
    <member id="{member}">{value}</member>
  </clone>
</library>
""")
    lib = wb.load(path, library=True, robot="panda")
    with pytest.raises(wb.WorkbenchError, match=message) as err:
        Session(lib, scene="tabletop").run("bad", timeout=1)
    assert "bad.xml:4" in str(err.value)


def test_lin_trajectory_turns_the_short_way_round_to_an_angle_given_a_turn_away(
        lib: wb.Library) -> None:
    s = Session(lib, scene="tabletop")
    rel = s.tree.relative("component_2", "grip_point")
    roll, pitch, yaw = pin.rpy.matrixToRpy(rel.rotation)
    goal = [*rel.translation, roll, pitch, yaw - 0.3 + 2 * np.pi]   # 0.3 rad back, written
    result = s.run("t_lin", timeout=20, overrides={"t_lin.axes": "x, y, z, roll, pitch, yaw",
                                                   "t_lin.offsets": goal})
    assert result.event == "succeeded", result.message
    yaws = []
    for q, e in zip(result.trace.q, result.trace.errors, strict=True):
        s.tree.update(q)
        actual = pin.rpy.matrixToRpy(s.tree.relative("component_2", "grip_point").rotation)[2]
        yaws.append(actual + e[result.trace.tasks()[0]]["yaw"])
    turned = np.diff(np.unwrap(yaws))
    assert np.sum(np.abs(turned)) == pytest.approx(0.3, abs=0.005)   # not 2 pi - 0.3
    final = pin.rpy.matrixToRpy(s.tree.relative("component_2", "grip_point").rotation)[2]
    assert np.angle(np.exp(1j * (final - (yaw - 0.3)))) == pytest.approx(0.0, abs=0.005)
