"""``duration_monitor``: the skill has run for `duration` seconds."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class DurationMonitor(Monitor):
    """Raises its event in the first cycle at which the skill has run `duration` s
    (to within half a cycle, so 0.5 s at 250 Hz ends after 125 cycles)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        duration = arguments.get("duration", 1.0)
        if duration < 0:
            raise ValueError("duration must not be negative")
        arguments["duration"] = float(duration)
        return arguments

    def __init__(self, duration: float = 1.0, event: str | None = None) -> None:
        super().__init__(event)
        self.duration = duration

    def check(self, cycle: Cycle) -> str | None:
        skill_time = cycle.time - self.skill.started_at
        return self.event if skill_time >= self.duration - 0.5 * cycle.dt else None
