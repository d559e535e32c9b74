"""``gripper_script``: open or close the gripper; busy until the fingers stop."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Script

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class GripperScript(Script):
    """At start, commands the finger opening `opening` (m); `busy` while the
    fingers move (a `gripper_monitor` ends the skill when they have stopped)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        opening = arguments.get("opening")
        if opening is None or opening < 0:
            raise ValueError("opening must be defined and not negative")
        arguments["opening"] = float(opening)
        return arguments

    def __init__(self, opening: float) -> None:
        self.opening = opening

    def start(self, cycle: Cycle) -> None:
        cycle.robot.gripper(self.opening)
