"""The weighted comparison solver (workbench.control.weighted, `method="weighted"`): the
higher-priority task wins a conflict, and the robot's configuration and velocity limits
bound the answer as they bound the strict stack's (issue 8)."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from workbench.control import JointTask, PositionController, Stack, WeightedSolver
from workbench.kinematics import FrameTree

DT = 0.004




def toward(tree: FrameTree, joint: str, target: float, name: str) -> JointTask:
    """One joint driven at (target - q) rad/s: gain 1, unbounded."""
    return JointTask(tree, [joint], [target],
                     PositionController(gain=1.0, max_velocity=np.inf), name=name)


def weighted(stack: Stack, levels: list[list[JointTask]]) -> np.ndarray:
    solver = WeightedSolver(stack)
    stack.update(levels, DT)
    return solver.solve(solver.weigh(levels), DT)


def test_the_higher_priority_task_wins_a_conflict_nearly_entirely(
        stack: Stack, tree: FrameTree, home: np.ndarray) -> None:
    up = toward(tree, "panda_joint1", home[0] + 0.1, "up")      # asks +0.1 rad/s
    down = toward(tree, "panda_joint1", home[0] - 0.1, "down")  # asks -0.1 rad/s
    first = weighted(stack, [[up], [down]])[0]
    second = weighted(stack, [[down], [up]])[0]
    # weights 1 and 1/100: the first level gets all but ~2e-4 of what it asks
    assert first == pytest.approx(0.1, rel=1e-3) and first < 0.1
    assert second == pytest.approx(-0.1, rel=1e-3) and second > -0.1


def test_each_level_weighs_a_hundred_times_less_than_the_one_above(
        stack: Stack, tree: FrameTree, home: np.ndarray) -> None:
    tasks = [toward(tree, "panda_joint1", home[0], "a"),
             toward(tree, "panda_joint2", home[1], "b"),
             toward(tree, "panda_joint3", home[2], "c")]
    solver = WeightedSolver(stack)
    weighed = solver.weigh([[tasks[0]], [tasks[1], tasks[2]]])
    assert weighed == tasks
    assert [t.cost.tolist() for t in weighed] == [[1.0], [0.01], [0.01]]


def test_the_velocity_limit_bounds_the_weighted_answer(stack: Stack, tree: FrameTree,
                                                       home: np.ndarray) -> None:
    fast = toward(tree, "panda_joint1", home[0] + 10.0, "fast")  # asks 10 rad/s
    qdot = weighted(stack, [[fast]])
    assert qdot[0] == pytest.approx(stack.velocity_limit[0])  # 2.175 rad/s on the panda


def test_a_joint_near_its_limit_is_slowed_as_the_strict_stack_slows_it(
        library: wb.Library, tree: FrameTree, home: np.ndarray) -> None:
    stack = Stack.from_robot(library["robot"], tree, limit_gain=0.5)
    q = home.copy()
    q[3] = stack.upper[3] - 0.001  # joint 4, a millimetre-radian from its upper limit
    tree.update(q)
    beyond = toward(tree, "panda_joint4", q[3] + 1.0, "beyond")  # asks 1 rad/s
    qdot = weighted(stack, [[beyond]])
    # one cycle may cover the stack's limit_gain of the distance left
    assert qdot[3] == pytest.approx(stack.limit_gain * 0.001 / DT, rel=1e-3)
    assert qdot[3] == pytest.approx(stack.solve([[beyond]], DT).qdot[3], rel=1e-3)
