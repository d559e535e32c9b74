"""``digital_input_monitor``: a digital input reads a value."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class DigitalInputMonitor(Monitor):
    """Raises its event when digital input `input` reads `value` (an input never
    set reads false)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        if not arguments.get("input"):
            raise ValueError("input is undefined")
        arguments["value"] = bool(arguments.get("value", True))
        return arguments

    def __init__(self, input: str, value: bool = True,  # noqa: A002
                 event: str | None = None) -> None:
        super().__init__(event)
        self.input, self.value = input, value

    def check(self, cycle: Cycle) -> str | None:
        return self.event if cycle.state.inputs.get(self.input, False) == self.value else None
