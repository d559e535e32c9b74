"""Acceleration-limited bounds: limits are met by braking, never by a velocity step."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.control import JointTask, Stack
from workbench.kinematics import FrameTree
from workbench.session import Session
from workbench.sim.scene import build_kinematic_model


@pytest.fixture(scope="module")
def setup() -> tuple[wb.Library, FrameTree]:
    lib = wb.load(library=True, robot="panda")
    tree = FrameTree(build_kinematic_model("panda", "tabletop"), lib["robot"]["joints"].value)
    return lib, tree


def test_a_task_driving_into_a_limit_brakes_within_the_acceleration_limit(setup) -> None:  # noqa: ANN001
    lib, tree = setup
    stack = Stack.from_robot(lib["robot"], tree, acceleration=True)
    q = np.asarray(lib["robot"]["home"].value, dtype=float)
    beyond = q.copy()
    beyond[5] = stack.lower[5] - 0.5  # joint 6, half a radian past its lower limit
    task = JointTask.posture(tree, beyond, gain=50.0)
    dt, a = 0.004, stack.acceleration_limit
    assert a is not None
    previous = np.zeros(7)
    for _ in range(400):
        result = stack.solve([[task]], dt, q=q)
        assert result.ok
        assert np.all(np.abs(result.qdot - previous) <= a * dt + 1e-9)
        previous = result.qdot
        q = q + result.qdot * dt
    assert q[5] >= stack.lower[5] - 1e-9  # met the limit without passing it
    assert q[5] == pytest.approx(stack.lower[5], abs=2e-3)  # and got there
    assert np.linalg.norm(previous) < 1e-6  # at rest


def test_bounds_are_always_feasible_and_within_the_velocity_limits(setup) -> None:  # noqa: ANN001
    lib, tree = setup
    stack = Stack.from_robot(lib["robot"], tree, acceleration=True)
    rng = np.random.default_rng(1)
    for _ in range(2000):
        tree.update(rng.uniform(stack.lower - 0.3, stack.upper + 0.3))
        stack.previous[:] = rng.uniform(-1, 1, 7) * stack.velocity_limit
        lo, hi = stack.velocity_bounds(0.004)
        assert np.all(lo <= hi)
        assert np.all(np.abs(lo) <= stack.velocity_limit + 1e-12)
        assert np.all(np.abs(hi) <= stack.velocity_limit + 1e-12)


def test_a_pitch_beyond_90_degrees_is_refused_at_its_line(tmp_path: Path) -> None:
    f = tmp_path / "tilt.xml"
    f.write_text('<library>\n<clone id="tilt" prototype="lin_motion">\n'
                 '  <member id="tool">grip_point</member>\n'
                 '  <member id="target">component_1</member>\n'
                 '  <member id="offsets">0, 0, 0.3, 0, 1.65, 0</member>\n'
                 '</clone>\n</library>')
    lib = wb.load(f, library=True, robot="panda")
    with pytest.raises(wb.WorkbenchError, match=r"tilt.xml:5: error: .*a pitch of 1.65 rad "
                       r"lies outside \[-pi/2, pi/2\]"):
        Session(lib).run("tilt", timeout=1)


def test_on_the_simulated_robot_a_limit_is_met_by_braking(setup) -> None:  # noqa: ANN001
    from workbench.control.controllers import PositionController
    from workbench.robot.mujoco_driver import MujocoRobot

    lib, tree = setup
    robot = MujocoRobot("panda", "tabletop", rate=250)
    stack = Stack.from_robot(lib["robot"], tree, acceleration=True)
    task = JointTask(tree, ["panda_joint6"], [-1.0], PositionController(gain=50,
                                                                        max_velocity=10))
    a = stack.acceleration_limit
    assert a is not None
    previous, lowest = np.zeros(7), np.inf
    for _ in range(500):
        result = stack.solve([[task]], robot.period, q=robot.read().q)
        # the servo's measured q lags its target: the bounds follow the commanded one
        assert np.all(np.abs(result.qdot - previous) <= a * robot.period + 1e-9)
        previous = result.qdot
        robot.command(result.qdot)
        robot.wait_cycle()
        lowest = min(lowest, robot.read().q[5])
    assert lowest >= stack.lower[5] - 1e-3
    assert robot.read().q[5] == pytest.approx(stack.lower[5], abs=2e-3)
