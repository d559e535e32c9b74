"""``gripper_monitor``: the gripper's fingers have stopped moving."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from ...coordination.events import GRASP_FAILED
from ...instantiate import natives
from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class GripperMonitor(Monitor):
    """Raises its event once the fingers have stopped, at least `settle` s after
    the skill started (the command needs a moment to set them moving). With
    `min_opening`, fingers that stopped closer than that closed on nothing:
    `missed_event` is raised instead (a grasp that missed its part)."""

    @classmethod
    def events(cls, values: Mapping[str, Any]) -> list[str]:
        """Its event; `missed_event` (default ``grasp_failed``) only with `min_opening`."""
        found = [values.get("event") or cls.DEFAULT_EVENT]
        missed = values.get("missed_event") or GRASP_FAILED
        if values.get("min_opening") is not None and missed not in found:
            found.append(missed)
        return found

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        arguments["settle"] = float(arguments.get("settle", 0.05))
        if arguments.get("min_opening") is not None:
            arguments["min_opening"] = float(arguments["min_opening"])
        arguments["missed_event"] = arguments.get("missed_event") or GRASP_FAILED
        return arguments

    def __init__(self, settle: float = 0.05, min_opening: float | None = None,
                 missed_event: str = GRASP_FAILED, event: str | None = None) -> None:
        super().__init__(event)
        self.settle = settle
        self.min_opening = min_opening
        self.missed_event = missed_event

    def check(self, cycle: Cycle) -> str | None:
        if cycle.time - self.skill.started_at < self.settle or cycle.robot.gripper_moving():
            return None
        if self.min_opening is not None and cycle.state.gripper < self.min_opening:
            return self.missed_event
        return self.event
