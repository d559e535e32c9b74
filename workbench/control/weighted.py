"""The same tasks, weighted instead of prioritized: one `mink.solve_ik` call.

For comparison with the strict hierarchy (`workbench.control.stack`): every
`Task` is a `mink.Task` whose error and Jacobian ask for ``J q̇ = velocity``
(see `workbench.control.task`), so after the tasks are updated for the cycle
(`Stack.update`), mink solves ``min sum_k w_k² ||J_k q̇ - v_k||²`` under its
`ConfigurationLimit` and `VelocityLimit`. Level k (0 = highest) weighs
``level_weight ** -k``: a high-priority task wins a conflict only as far as
its weight allows, and every task is disturbed a little by the others -- the
difference a strict hierarchy removes.
"""

from __future__ import annotations

from collections.abc import Sequence

import mink
import numpy as np

from .stack import Stack
from .task import Task


class WeightedSolver:
    """`mink.solve_ik` over a stack's tasks, limits and configuration."""

    def __init__(self, stack: Stack, level_weight: float = 100.0, damping: float = 1e-6,
                 solver: str = "daqp") -> None:
        tree = stack.tree
        self.stack = stack
        self.configuration = tree.configuration
        model = self.configuration.model
        self.limits = [
            mink.ConfigurationLimit(model, gain=stack.limit_gain),
            mink.VelocityLimit(model, dict(zip(tree.joints, stack.velocity_limit.tolist(),
                                               strict=True))),
        ]
        self.level_weight = level_weight
        self.damping = damping
        self.solver = solver
        self._dofs = tree.dof_index

    def weigh(self, levels: Sequence[Sequence[Task]]) -> list[Task]:
        """The tasks in one list, each task's cost set from its level."""
        tasks = []
        for k, level in enumerate(levels):
            for task in level:
                task.cost = np.full(len(task.coordinates), self.level_weight ** -k)
                tasks.append(task)
        return tasks

    def solve(self, tasks: Sequence[Task], dt: float) -> np.ndarray:
        """Arm joint velocities from one `mink.solve_ik` call (tasks already updated)."""
        v = mink.solve_ik(self.configuration, tasks, dt, self.solver, damping=self.damping,
                          limits=self.limits)
        return v[self._dofs]
