"""A loop's wrench is expressed from the frames as they are at each call.

`KinematicLoop.wrench` keeps the handles of its frames (the loop's at `attach`,
the sensor's once looked up): a handle of a model frame stays valid, so the
wrench must still follow the sensor frame each call names, and a temporary
frame (which a script removes and adds again elsewhere) must be looked up again.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from workbench.kinematics import CartesianChain, FrameTree, JointChain, KinematicLoop
from workbench.sim.scene import build_kinematic_model

JOINTS = [f"panda_joint{i}" for i in range(1, 8)]


@pytest.fixture()
def tree() -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"), JOINTS)
    tree.update(np.array([0.1, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6]))
    return tree


def _loop(tree: FrameTree) -> KinematicLoop:
    return KinematicLoop(
        tree,
        robot_chains=[JointChain("panda_link0", "panda_flange", name="robot.chain"),
                      CartesianChain("panda_flange", "grip_point", "object", name="ch_tool")],
        feature_chains=[CartesianChain("panda_link0", "component_1", "object", name="ch_t"),
                        CartesianChain("component_1", "grip_point", "feature", name="ch_f")])


def _expected(tree: FrameTree, sensor: str, reading: np.ndarray) -> np.ndarray:
    """By hand: force and torque in world axes, the torque taken about the tool, both
    turned into the target's axes."""
    rotation_s, origin_s = tree.world(sensor)
    rotation_t, _ = tree.world("component_1")
    _, origin_g = tree.world("grip_point")
    force = rotation_s @ reading[:3]
    torque = rotation_s @ reading[3:] + np.cross(origin_s - origin_g, force)
    return np.concatenate([rotation_t.T @ force, rotation_t.T @ torque])


def test_a_loop_expresses_the_wrench_of_whichever_sensor_frame_each_call_names(
        tree: FrameTree) -> None:
    loop = _loop(tree)
    reading = np.array([1.0, -2.0, 3.0, 0.1, 0.2, -0.3])
    for sensor in ("ft_site", "panda_link5", "ft_site", "panda_flange"):
        assert np.allclose(loop.wrench(sensor, reading), _expected(tree, sensor, reading),
                           atol=1e-12), sensor


def test_a_temporary_sensor_frame_added_again_elsewhere_is_read_where_it_is_now(
        tree: FrameTree) -> None:
    loop = _loop(tree)
    reading = np.array([0.5, 4.0, -1.0, 0.2, -0.1, 0.05])
    tree.add_frame("probe", "panda_flange", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.05])))
    first = loop.wrench("probe", reading)
    assert np.allclose(first, _expected(tree, "probe", reading), atol=1e-12)
    tree.remove_frame("probe")
    tree.add_frame("probe", "panda_flange",
                   pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 1.0), np.array([0.0, 0.1, 0.0])))
    again = loop.wrench("probe", reading)
    assert np.allclose(again, _expected(tree, "probe", reading), atol=1e-12)
    assert np.abs(again - first).max() > 0.1  # the frame moved: another wrench
