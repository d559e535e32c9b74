"""iTaSC control: tasks, controllers and a strict-priority solver (DESIGN §6).

- `Task` (task.py): constrains coordinates of a kinematic loop to desired
  values; a controller per coordinate group; per cycle its rows ``J``, the
  desired coordinate velocities and ``errors`` (desired - actual). A
  `mink.Task`; `update_tasks`, the one path that updates tasks each cycle.
  `JointTask` (joint_task.py): the same on joint coordinates.
- controllers/: `PositionController`, `VelocityFeedforwardController`,
  `ForceController` (prototypes ``position_controller``,
  ``velocity_feedforward_controller``, ``force_controller``).
- `PrioritySolver` (solver.py): the strict hierarchy under hard joint bounds,
  DAQP's hierarchical mode or a cascade of QPs; `LevelReport` per level.
- `Stack` (stack.py): the per-cycle entry, ``Stack.solve(levels, dt, q,
  wrench) -> SolveResult(qdot, ok, status, levels)``.
- `WeightedSolver` (weighted.py): the same tasks through `mink.solve_ik`,
  weighted, for comparison.

Typical use, per skill at start and then per cycle::

    tree = FrameTree(build_kinematic_model("panda", "tabletop"), joints)
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])   # workbench.spec
    task = task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)
    stack = Stack.from_robot(lib["robot"], tree)
    result = stack.solve([[task]], dt=0.004, q=q)
"""

from .controllers import (
    Controller,
    ForceController,
    PositionController,
    VelocityFeedforwardController,
)
from .joint_task import JointTask
from .solver import LevelReport, PrioritySolver
from .stack import SolveResult, Stack
from .task import Task, TaskSpec, update_tasks
from .weighted import WeightedSolver

__all__ = [
    "Controller",
    "ForceController",
    "JointTask",
    "LevelReport",
    "PositionController",
    "PrioritySolver",
    "SolveResult",
    "Stack",
    "Task",
    "TaskSpec",
    "VelocityFeedforwardController",
    "WeightedSolver",
    "update_tasks",
]
