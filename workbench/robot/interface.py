"""What the controller sees of a robot (DESIGN §8): a joint velocity interface,
joint positions and velocities, the wrist wrench, digital IO and the gripper.

`RobotState` holds only what a real robot driver gives; the controller never
reads a plant's internals. Ground truth for reports (poses of taught frames
and workpieces, peak wrenches) is offered by the simulated robot separately
(`workbench.sim.world.World.truth_frames` and friends), never through here.

`workbench.robot.faulty.FaultyRobot` wraps any of these to inject faults into its
readings (NaN, a joint jump, a force spike), as a flaky driver would.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field

import numpy as np


@dataclass
class RobotState:
    """One reading of the robot, taken at the start of a control cycle.

    The arrays are copies: keeping a state keeps its values.
    """

    time: float                 # s since reset
    q: np.ndarray               # arm joint positions (n,), in the descriptor's joint order
    qd: np.ndarray              # arm joint velocities (n,)
    wrench: np.ndarray          # (6,): force (N), torque (Nm) at the F/T sensor site, in the
    #                             site frame, MuJoCo's sign: what the robot side exerts on the
    #                             tool side (a hanging tool reads +m·g along world up; pushing
    #                             the tool with F reads -F)
    inputs: dict[str, bool] = field(default_factory=dict)   # digital inputs
    gripper: float = 0.0        # measured finger opening (m, each finger, as commanded)


class RobotInterface(abc.ABC):
    """A robot driven at a fixed control rate through joint velocities.

    One control cycle: ``state = robot.read()``; compute; ``robot.command(qdot)``;
    ``robot.wait_cycle()``. A command is held until the next one.

    Attributes every implementation sets:

    - ``joints``: the arm's joint names, in the order of ``q``, ``qd`` and ``qdot``;
    - ``rate``: the control rate (Hz), ``period`` = 1 / ``rate`` (s).
    """

    joints: list[str]
    rate: float
    period: float

    @abc.abstractmethod
    def read(self) -> RobotState:
        """The current state (joints, wrench, inputs, gripper opening)."""

    @abc.abstractmethod
    def command(self, qdot: np.ndarray) -> None:
        """Command arm joint velocities (rad/s, ``len(joints)``), held until the next
        command; implementations clip to the robot's velocity limits."""

    @abc.abstractmethod
    def set_output(self, name: str, value: bool) -> None:
        """Set digital output `name`."""

    @abc.abstractmethod
    def outputs(self) -> dict[str, bool]:
        """The digital outputs as last set (a copy)."""

    @abc.abstractmethod
    def gripper(self, opening: float) -> None:
        """Command the gripper: opening of each finger (m), clipped to its range."""

    @abc.abstractmethod
    def gripper_moving(self) -> bool:
        """Whether the fingers are still moving after the last gripper command."""

    @abc.abstractmethod
    def wait_cycle(self) -> None:
        """Advance to the next control cycle (a simulation steps its physics; a real
        driver blocks on its clock)."""

    @property
    def n(self) -> int:
        """Number of arm joints."""
        return len(self.joints)
