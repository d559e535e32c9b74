"""``duration_monitor``: the skill has run for `duration` seconds."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle


class DurationMonitor(Monitor):
    """Raises its event in the first cycle at which the skill has run `duration` s
    (to within half a cycle, so 0.5 s at 250 Hz ends after 125 cycles)."""

    def __init__(self, duration: float = 1.0, event: str | None = None) -> None:
        super().__init__(event)
        if duration < 0:
            raise ValueError("duration must not be negative")
        self.duration = float(duration)

    def check(self, cycle: Cycle) -> str | None:
        return self.event if cycle.skill_time >= self.duration - 0.5 * cycle.dt else None
