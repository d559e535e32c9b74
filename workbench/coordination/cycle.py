"""What one control cycle offers the skills and their components."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..kinematics import FrameTree
    from ..robot import RobotInterface, RobotState
    from .skill import Skill


@dataclass
class Cycle:
    """The current cycle: time, the robot's state, the frame tree, and the skill being served.

    ``skill`` is set by each skill before it calls its components, so a
    monitor reads ``cycle.skill.errors`` of the skill that holds it.
    """

    time: float
    dt: float
    index: int
    state: RobotState
    tree: FrameTree
    robot: RobotInterface
    tare: np.ndarray = field(default_factory=lambda: np.zeros(6))
    skill: Skill | None = None
    log: list[str] = field(default_factory=list)

    @property
    def wrench(self) -> np.ndarray:
        """The sensor wrench (force, torque in the sensor frame), tared."""
        return self.state.wrench - self.tare

    @property
    def skill_time(self) -> float:
        """Seconds since the served skill started."""
        return self.time - self.skill.started_at if self.skill is not None else 0.0
