"""``gripper_monitor``: the gripper's fingers have stopped moving."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class GripperMonitor(Monitor):
    """Raises its event once the fingers have stopped, at least `settle` s after
    the skill started (the command needs a moment to set them moving)."""

    def __init__(self, settle: float = 0.05, event: str | None = None) -> None:
        super().__init__(event)
        self.settle = float(settle)

    def check(self, cycle: Cycle) -> str | None:
        if cycle.skill_time < self.settle:
            return None
        return None if cycle.robot.gripper_moving() else self.event
