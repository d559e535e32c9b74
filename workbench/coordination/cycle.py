"""What one control cycle offers the skills and their components."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

LOG_WINDOW = 10_000
"""How many lines of a run's log are kept (the last ones): a long run does not grow."""

if TYPE_CHECKING:
    from ..kinematics import FrameTree
    from ..robot import RobotInterface, RobotState


@dataclass
class Cycle:
    """The current cycle: time, the robot's state and interface, the frame tree.

    A component reads the skill it serves from its own ``skill`` (bound when
    the skill was built), not from the cycle.
    """

    time: float
    dt: float
    index: int
    state: RobotState
    tree: FrameTree
    robot: RobotInterface
    tare: np.ndarray = field(default_factory=lambda: np.zeros(6))
    log: deque[str] = field(default_factory=lambda: deque(maxlen=LOG_WINDOW))
    """The run's log lines (faults, log scripts), the last `LOG_WINDOW` of them."""

    @property
    def wrench(self) -> np.ndarray:
        """The sensor wrench (force, torque in the sensor frame), tared."""
        return self.state.wrench - self.tare
