"""The strict stack's answer for known cases (workbench.control.stack, solver): the
per-level report of a conflict, the joint-limit bounds near and beyond a limit, and a
force task solved without the wrench it needs (issue 8)."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from workbench.control import JointTask, PositionController, Stack
from workbench.kinematics import FrameTree
from workbench.spec import loop_from_parameters, task_from_parameters

DT = 0.004




def toward(tree: FrameTree, targets: dict[str, float], name: str) -> JointTask:
    """Joints driven at (target - q) rad/s each: gain 1, unbounded."""
    return JointTask(tree, list(targets), list(targets.values()),
                     PositionController(gain=1.0, max_velocity=np.inf), name=name)


def test_the_report_names_each_levels_rank_residual_and_why_it_was_sacrificed(
        stack: Stack, tree: FrameTree, home: np.ndarray) -> None:
    q1, q2, q3, q4 = home[:4]
    first = toward(tree, {"panda_joint1": q1 + 0.1}, "first")
    # joint 1 the other way (lost to `first`), joint 2 and 3 free: rank 2 of 3 rows
    second = toward(tree, {"panda_joint1": q1 - 0.2, "panda_joint2": q2 + 0.05}, "second")
    beside = toward(tree, {"panda_joint3": q3 + 0.05}, "beside")
    fast = toward(tree, {"panda_joint4": q4 + 5.0}, "fast")  # 5 rad/s: above the limit
    result = stack.solve([[first], [second, beside], [fast]], DT, q=home)
    assert result.ok and result.status == "optimal"
    assert result.qdot == pytest.approx([0.1, 0.05, 0.05, stack.velocity_limit[3], 0, 0, 0])
    one, two, three = result.levels
    assert (one.level, one.tasks, one.rows, one.rank, one.sacrificed, one.reason) == \
        (1, ("first",), 1, 1, False, None)
    assert one.residual == pytest.approx(0.0, abs=1e-9)
    assert (two.level, two.tasks, two.rows, two.rank, two.sacrificed, two.reason) == \
        (2, ("second", "beside"), 3, 2, True, "priority")
    assert two.residual == pytest.approx(0.3)  # joint 1 at +0.1 instead of -0.2
    assert (three.level, three.tasks, three.rows, three.rank, three.sacrificed,
            three.reason) == (3, ("fast",), 1, 1, True, "limits")
    assert three.residual == pytest.approx(5.0 - stack.velocity_limit[3])


def test_a_joint_approaching_its_limit_slows_and_never_passes_it(
        stack: Stack, tree: FrameTree, home: np.ndarray) -> None:
    q = home.copy()
    q[3] = stack.upper[3] - 0.05
    out = toward(tree, {"panda_joint4": stack.upper[3] + 10.0}, "out")  # beyond the limit
    speeds = []
    for _ in range(60):
        result = stack.solve([[out]], DT, q=q)
        speeds.append(result.qdot[3])
        # each cycle covers at most limit_gain of the distance left
        assert result.qdot[3] <= stack.limit_gain * (stack.upper[3] - q[3]) / DT + 1e-9
        q = q + result.qdot * DT
    assert q[3] <= stack.upper[3]
    assert q[3] == pytest.approx(stack.upper[3], abs=1e-6)
    assert speeds[0] == pytest.approx(stack.velocity_limit[3])  # far enough: full speed
    assert speeds[-1] < 1e-3  # braked


@pytest.mark.parametrize("side", ["upper", "lower"])
def test_a_joint_started_beyond_its_limit_is_pushed_back_at_full_speed(
        stack: Stack, tree: FrameTree, home: np.ndarray, side: str) -> None:
    q = home.copy()
    limit = stack.upper[0] if side == "upper" else stack.lower[0]
    inward = -1.0 if side == "upper" else 1.0
    q[0] = limit - inward * 0.01  # a centiradian outside
    stay = toward(tree, {"panda_joint1": q[0]}, "stay")  # asks to stay where it is
    result = stack.solve([[stay]], DT, q=q)
    assert result.ok
    assert result.qdot[0] == pytest.approx(inward * stack.velocity_limit[0])
    lo, hi = stack.bounds
    assert lo[0] == hi[0] == pytest.approx(result.qdot[0])


def test_just_beyond_a_limit_the_joint_heads_back_as_far_as_it_is_out(
        stack: Stack, tree: FrameTree, home: np.ndarray) -> None:
    q = home.copy()
    q[0] = stack.upper[0] + 0.001
    stay = toward(tree, {"panda_joint1": q[0]}, "stay")
    result = stack.solve([[stay]], DT, q=q)
    assert result.qdot[0] == pytest.approx(-stack.limit_gain * 0.001 / DT)


def test_a_force_task_solved_without_the_wrench_is_refused_at_the_task(
        library: wb.Library, tree: FrameTree, home: np.ndarray) -> None:
    skill = library["apply_force"].clone("press_here", tool="grip_point",
                                         target="component_1", force="-5")
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    task = task_from_parameters(skill["tasks"]["force_task"], skill=skill, loop=loop)
    message = ("task 'force_task' is force controlled: pass the sensor's wrench (and give "
               "the stack the sensor frame)")
    with_sensor = Stack.from_robot(library["robot"], tree)
    with pytest.raises(wb.WorkbenchError) as err:
        with_sensor.solve([[task]], DT, q=home)  # no wrench
    assert (err.value.message, err.value.where) == (message, task.where)
    assert task.where is not None and task.where.endswith(":55")  # skills/library/force.xml
    without_sensor = Stack.from_robot(library["robot"], tree, sensor_frame=None)
    with pytest.raises(wb.WorkbenchError) as err:
        without_sensor.solve([[task]], DT, q=home, wrench=np.zeros(6))
    assert (err.value.message, err.value.where) == (message, task.where)
    # with both, it presses: 5 N short of -5 N asks to move down (-z of component_1)
    result = with_sensor.solve([[task]], DT, q=home, wrench=np.zeros(6))
    assert result.ok and task.velocity[0] < 0
