"""``digital_input_monitor``: a digital input reads a value."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class DigitalInputMonitor(Monitor):
    """Raises its event when digital input `input` reads `value` (an input never
    set reads false)."""

    def __init__(self, input: str | None = None, value: bool = True,  # noqa: A002
                 event: str | None = None) -> None:
        super().__init__(event)
        if not input:
            raise ValueError("input is undefined")
        self.input, self.value = input, bool(value)

    def check(self, cycle: Cycle) -> str | None:
        return self.event if cycle.state.inputs.get(self.input, False) == self.value else None
