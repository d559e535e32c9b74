"""``distance_monitor``: the distance between two frames compares to a threshold."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill


class DistanceMonitor(Monitor):
    """Raises its event when |p(frame) − p(reference)| is below (``less``) or
    above (``greater``) `distance` metres."""

    def __init__(self, frame: str | None = None, reference: str | None = None,
                 distance: float = 0.01, comparison: str = "less",
                 event: str | None = None) -> None:
        super().__init__(event)
        if not frame or not reference:
            raise ValueError("frame and reference must be defined")
        if comparison not in ("less", "greater"):
            raise ValueError("comparison must be less or greater")
        self.frame, self.reference = frame, reference
        self.distance, self.comparison = float(distance), comparison

    def bind(self, skill: Skill) -> None:
        for name in (self.frame, self.reference):
            if name not in skill.build.tree:
                raise self.error(f"unknown frame '{name}'")

    def check(self, cycle: Cycle) -> str | None:
        d = float(np.linalg.norm(cycle.tree.pose(self.frame).translation
                                 - cycle.tree.pose(self.reference).translation))
        hit = d < self.distance if self.comparison == "less" else d > self.distance
        return self.event if hit else None
