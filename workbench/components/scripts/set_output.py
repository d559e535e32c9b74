"""``set_output_script``: write a digital output when the skill starts."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Script

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class SetOutputScript(Script):
    """At start, sets the robot's digital output `output` to `value`."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        if not arguments.get("output"):
            raise ValueError("output is undefined")
        arguments["value"] = bool(arguments.get("value", True))
        return arguments

    def __init__(self, output: str, value: bool = True) -> None:
        self.output, self.value = output, value

    def start(self, cycle: Cycle) -> None:
        cycle.robot.set_output(self.output, self.value)
