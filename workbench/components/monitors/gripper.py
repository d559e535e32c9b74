"""``gripper_monitor``: the gripper's fingers have stopped moving."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class GripperMonitor(Monitor):
    """Raises its event once the fingers have stopped, at least `settle` s after
    the skill started (the command needs a moment to set them moving). With
    `min_opening`, fingers that stopped closer than that closed on nothing:
    `missed_event` is raised instead (a grasp that missed its part)."""

    def __init__(self, settle: float = 0.05, min_opening: float | None = None,
                 missed_event: str | None = None, event: str | None = None) -> None:
        super().__init__(event)
        self.settle = float(settle)
        self.min_opening = None if min_opening is None else float(min_opening)
        self.missed_event = missed_event or "grasp_failed"

    def check(self, cycle: Cycle) -> str | None:
        if cycle.skill_time < self.settle or cycle.robot.gripper_moving():
            return None
        if self.min_opening is not None and cycle.state.gripper < self.min_opening:
            return self.missed_event
        return self.event
