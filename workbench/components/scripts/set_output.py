"""``set_output_script``: write a digital output when the skill starts."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Script

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class SetOutputScript(Script):
    """At start, sets the robot's digital output `output` to `value`."""

    def __init__(self, output: str | None = None, value: bool = True) -> None:
        if not output:
            raise ValueError("output is undefined")
        self.output, self.value = output, bool(value)

    def start(self, cycle: Cycle) -> None:
        cycle.robot.set_output(self.output, self.value)
