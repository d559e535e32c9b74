"""Joint-space tasks: coordinates are arm joint names (e.g. a posture).

`JointCoordinates` plays the loop's role for joints: ``coordinates`` are the
joint names, ``evaluate()`` returns their positions and a constant selection
Jacobian. `JointTask` is a `Task` over it; `JointTask.posture` is the usual
lowest priority level ("keep this posture"). Joint errors are not wrapped.

A skill whose loop lists ``robot.chain`` among its feature chains has joint
coordinates in its `KinematicLoop` already; a `Task` over that loop is the
same thing built from the parameter model.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from workbench.control.controllers import Controller
from workbench.control.controllers.position import PositionController
from workbench.control.task import Task
from workbench.errors import WorkbenchError
from workbench.kinematics.frames import FrameTree
from workbench.kinematics.loop import LoopState


class JointCoordinates:
    """Positions of some arm joints of a `FrameTree`, as a loop's coordinates."""

    def __init__(self, tree: FrameTree, joints: Sequence[str] | None = None) -> None:
        self.tree = tree
        self.coordinates: tuple[str, ...] = tuple(joints or tree.joints)
        unknown = [j for j in self.coordinates if j not in tree.joints]
        if unknown:
            raise WorkbenchError(f"unknown joint '{unknown[0]}' (the arm joints are "
                                 f"{', '.join(tree.joints)})")
        self._select = np.array([tree.joints.index(j) for j in self.coordinates], dtype=int)
        self._jacobian = np.zeros((len(self._select), tree.n_joints))
        self._jacobian[np.arange(len(self._select)), self._select] = 1.0
        self._qpos = tree.data.qpos
        self._qpos_index = tree._qpos_index

    def evaluate(self) -> LoopState:
        """The joints' positions at the tree's configuration, and d(q_sel)/dq."""
        values = self._qpos[self._qpos_index][self._select]
        return LoopState(values, self.coordinates, self._jacobian)


class JointTask(Task):
    """A task on joint coordinates (a posture, or some joints held)."""

    def __init__(self, tree: FrameTree, joints: Sequence[str] | None = None,
                 desired: Mapping[str, float] | Sequence[float] | None = None,
                 controller: Controller | None = None, *, name: str = "joint_task",
                 where: str | None = None) -> None:
        coordinates = JointCoordinates(tree, joints)
        controller = controller or PositionController(gain=1.0, max_velocity=np.inf)
        controller.bind(coordinates.coordinates, where)
        super().__init__(coordinates, coordinates.coordinates, desired,
                         [(coordinates.coordinates, controller)], name=name, where=where,
                         dofs=tree._dof_index)

    @classmethod
    def posture(cls, tree: FrameTree, q: Sequence[float], gain: float = 1.0,
                max_velocity: float = np.inf) -> JointTask:
        """All arm joints towards `q` (the robot's home, say)."""
        return cls(tree, None, list(q), PositionController(gain, max_velocity),
                   name="posture")
