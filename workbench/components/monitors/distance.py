"""``distance_monitor``: the distance between two frames compares to a threshold."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ...instantiate import natives
from ..base import Monitor, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class DistanceMonitor(Monitor):
    """Raises its event when |p(frame) − p(reference)| is below (``less``) or
    above (``greater``) `distance` metres."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        frame, reference = arguments.get("frame"), arguments.get("reference")
        if not frame or not reference:
            raise ValueError("frame and reference must be defined")
        if arguments.get("comparison", "less") not in ("less", "greater"):
            raise ValueError("comparison must be less or greater")
        arguments["distance"] = float(arguments.get("distance", 0.01))
        for name in (frame, reference):
            if name not in skill.frames:
                raise problem(param, f"unknown frame '{name}'")
        return arguments

    def __init__(self, frame: str, reference: str, distance: float = 0.01,
                 comparison: str = "less", event: str | None = None) -> None:
        super().__init__(event)
        self.frame, self.reference = frame, reference
        self.distance, self.comparison = distance, comparison

    def check(self, cycle: Cycle) -> str | None:
        d = float(np.linalg.norm(cycle.tree.pose(self.frame).translation
                                 - cycle.tree.pose(self.reference).translation))
        hit = d < self.distance if self.comparison == "less" else d > self.distance
        return self.event if hit else None
