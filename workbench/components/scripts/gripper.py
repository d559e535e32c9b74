"""``gripper_script``: open or close the gripper; busy until the fingers stop."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Script

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class GripperScript(Script):
    """At start, commands the finger opening `opening` (m); `busy` while the
    fingers move (a `gripper_monitor` ends the skill when they have stopped)."""

    def __init__(self, opening: float | None = None) -> None:
        if opening is None or opening < 0:
            raise ValueError("opening must be defined and not negative")
        self.opening = float(opening)

    def start(self, cycle: Cycle) -> None:
        cycle.robot.gripper(self.opening)
