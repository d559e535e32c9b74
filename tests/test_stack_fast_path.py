"""The stack's fast path (levels of one plain task each, hierarchical, the report lazy
or none: the execution loop's shape) and its general path (the eager report) give
the same q̇, bit for bit, on the same cycles: within the joint limits, near them
(the braking bounds' near and far branches) and past them, and the lazy report
read later equals the eager one."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from workbench.control import JointTask, Stack
from workbench.kinematics import FrameTree
from workbench.spec import loop_from_parameters, task_from_parameters

DT = 0.004


def _levels(library: wb.Library, tree: FrameTree, name: str) -> list[list]:
    skill = library["cartesian_tracking"].clone(name, tool="grip_point",
                                                target="component_1", axes="x, y, z",
                                                offsets="0.05, -0.03, 0.12")
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    motion = task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)
    home = library["robot"]["home"].value
    posture = JointTask.posture(tree, [h + 0.2 for h in home], gain=1.0)
    return [[motion], [posture]]


@pytest.mark.parametrize("where", ["within", "near", "past"])
def test_the_fast_path_gives_the_general_paths_qdot_and_report(
        library: wb.Library, tree: FrameTree, where: str) -> None:
    robot = library["robot"]
    fast = Stack.from_robot(robot, tree, report="lazy", acceleration=True)
    general = Stack.from_robot(robot, tree, report=True, acceleration=True)
    levels = _levels(library, tree, f"t_fast_path_{where}")
    lower = np.asarray(robot["position_lower"].value, dtype=float)
    upper = np.asarray(robot["position_upper"].value, dtype=float)
    rng = np.random.default_rng({"within": 1, "near": 2, "past": 3}[where])
    q = np.asarray(robot["home"].value, dtype=float)
    taken = 0
    for cycle in range(150):
        if where == "near":  # some joints within a few mrad of a limit
            pick = rng.random(7) < 0.3
            q = np.where(pick, np.where(rng.random(7) < 0.5, lower, upper)
                         + rng.uniform(-0.003, 0.003, 7) * np.where(
                             rng.random(7) < 0.5, 1.0, -1.0), q)
            q = np.clip(q, lower - 0.002, upper + 0.002)
        elif where == "past" and cycle % 10 == 0:  # a joint beyond its limit
            q = q.copy()
            q[cycle // 10 % 7] = upper[cycle // 10 % 7] + 0.01
        else:
            q = q + rng.normal(0.0, 0.002, 7)
        a = fast.solve(levels, DT, q=q)
        b = general.solve(levels, DT, q=q, update=False)  # the same tasks' rows
        assert a.ok == b.ok and a.status == b.status
        assert np.array_equal(a.qdot, b.qdot), (cycle, a.qdot - b.qdot)
        assert np.array_equal(fast.previous, general.previous)
        assert np.array_equal(fast.bounds[0], general.bounds[0])
        assert np.array_equal(fast.bounds[1], general.bounds[1])
        if cycle % 25 == 0:  # the lazy report, read now, is the eager one
            for lazy, eager in zip(a.levels, b.levels, strict=True):
                assert (lazy.tasks, lazy.rows, lazy.rank, lazy.sacrificed, lazy.reason) == (
                    eager.tasks, eager.rows, eager.rank, eager.sacrificed, eager.reason)
                assert lazy.residual == pytest.approx(eager.residual, abs=1e-12)
        taken += 1
    assert taken == 150
