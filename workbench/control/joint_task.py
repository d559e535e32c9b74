"""Joint-space tasks: coordinates are arm joint names (e.g. a posture).

A `JointTask` is a `Task` over the loop of joint coordinates
(`KinematicLoop.of_joints`: a joint chain as the feature chain, as
``robot.chain`` is in a joint-space skill): values the joints' positions, a
constant selection Jacobian. `JointTask.posture` is the usual lowest
priority level ("keep this posture"). Joint errors are not wrapped.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..kinematics.frames import FrameTree
from ..kinematics.loop import KinematicLoop
from .controllers import Controller, PositionController
from .task import Task


class JointTask(Task):
    """A task on joint coordinates (a posture, or some joints held)."""

    def __init__(self, tree: FrameTree, joints: Sequence[str] | None = None,
                 desired: Mapping[str, float] | Sequence[float] | None = None,
                 controller: Controller | None = None, *, name: str = "joint_task",
                 where: str | None = None) -> None:
        loop = KinematicLoop.of_joints(tree, joints)
        controller = controller or PositionController(gain=1.0, max_velocity=np.inf)
        controller.bind(loop.coordinates, where)
        super().__init__(loop, loop.coordinates, desired, [(loop.coordinates, controller)],
                         name=name, where=where, dofs=tree.dof_index)

    @classmethod
    def posture(cls, tree: FrameTree, q: Sequence[float], gain: float = 1.0,
                max_velocity: float = np.inf) -> JointTask:
        """All arm joints towards `q` (the robot's home, say)."""
        return cls(tree, None, list(q), PositionController(gain, max_velocity),
                   name="posture")
