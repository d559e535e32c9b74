"""Kinematic loops over the same chains share one evaluation per configuration
(the skills of a concurrency over one tool and target), and never a stale one."""

from __future__ import annotations

import gc

import numpy as np
import pinocchio as pin
import pytest

from workbench.kinematics import FrameTree, KinematicLoop
from workbench.kinematics.chains import CartesianChain, CylindricalChain, JointChain


def loop(tree: FrameTree, target: str = "component_1",
         feature: type = CartesianChain) -> KinematicLoop:
    """grip_point relative to `target`, through the panda (as a cartesian skill's loop)."""
    return KinematicLoop(
        tree,
        robot_chains=[JointChain("panda_link0", "panda_flange", name="robot.chain"),
                      CartesianChain("panda_flange", "grip_point", name="ch_tool")],
        feature_chains=[CartesianChain("panda_link0", target, name="ch_target"),
                        feature(target, "grip_point", "feature", name="ch_feature")])


def test_two_loops_over_the_same_frames_give_one_evaluation_until_the_robot_moves(
        tree: FrameTree, home: np.ndarray) -> None:
    first, second = loop(tree), loop(tree)
    state = first.evaluate()
    assert second.evaluate() is state
    moved = home + 0.05
    tree.update(moved)
    again = second.evaluate()
    assert again is not state and first.evaluate() is again
    assert not np.allclose(again.values, state.values)  # the new configuration's values
    fresh = FrameTree(tree.model, tree.joints)  # the same model, evaluated afresh
    fresh.update(moved)
    assert np.array_equal(loop(fresh).evaluate().values, again.values)


def test_loops_of_other_chains_or_frames_are_evaluated_apart(tree: FrameTree) -> None:
    state = loop(tree).evaluate()
    other_target = loop(tree, "component_2").evaluate()
    cylindrical = loop(tree, feature=CylindricalChain).evaluate()
    assert other_target is not state and cylindrical is not state
    assert not np.allclose(other_target.values, state.values)
    assert cylindrical.names == ("r", "theta", "z", "roll", "pitch", "yaw")


def test_an_evaluation_is_read_only_so_no_loop_changes_anothers(tree: FrameTree) -> None:
    state = loop(tree).evaluate()
    with pytest.raises(ValueError, match="read-only"):
        state.values[0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        state.jacobian[0, 0] = 1.0


def test_a_frame_made_again_elsewhere_is_seen_without_moving_the_robot(tree: FrameTree) -> None:
    tree.add_frame("spot", "component_1", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.1])))
    over_spot = loop(tree, "spot")
    before = over_spot.evaluate().values.copy()
    tree.remove_frame("spot")
    tree.add_frame("spot", "component_1", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.3])))
    over_spot.attach()  # the new frame, as a skill's start attaches its loops
    after = over_spot.evaluate().values
    assert after[2] == pytest.approx(before[2] - 0.2)  # the tool is 0.2 m lower in it


def test_a_removed_frame_made_again_is_seen_by_a_new_loop_even_at_the_same_address(
        tree: FrameTree) -> None:
    # a frame's key is its id: CPython gives a new frame the address of one just freed
    for _ in range(5):
        tree.add_frame("spot", "component_1", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.1])))
        before = float(loop(tree, "spot").evaluate().values[2])
        tree.remove_frame("spot")
        gc.collect()
        tree.add_frame("spot", "component_1", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.3])))
        assert loop(tree, "spot").evaluate().values[2] == pytest.approx(before - 0.2)
        tree.remove_frame("spot")


def test_temporary_frames_made_and_removed_all_session_leave_no_bookkeeping_behind(
        tree: FrameTree) -> None:
    kept = len(tree._tokens)
    for i in range(50):  # each skill start makes a frame, each stop removes it
        tree.add_frame(f"start_{i}", "grip_point", pin.SE3.Identity())
        loop(tree, f"start_{i}").evaluate()
        tree.remove_frame(f"start_{i}")
    assert len(tree._tokens) == kept
