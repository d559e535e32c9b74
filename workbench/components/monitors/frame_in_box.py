"""``frame_in_box_monitor``: a frame's origin lies inside a box around a reference frame."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill


class FrameInBoxMonitor(Monitor):
    """Raises its event while the origin of `frame`, expressed in `reference`,
    lies within [lower, upper] (metres, per axis) — or, with ``inside`` false,
    once it leaves the box."""

    def __init__(self, frame: str | None = None, reference: str | None = None,
                 lower: list[float] | None = None, upper: list[float] | None = None,
                 inside: bool = True, event: str | None = None) -> None:
        super().__init__(event)
        if not frame or not reference:
            raise ValueError("frame and reference must be defined")
        if lower is None or upper is None or len(lower) != 3 or len(upper) != 3:
            raise ValueError("lower and upper need three values each (x, y, z)")
        self.frame, self.reference = frame, reference
        self.lower, self.upper = np.asarray(lower, float), np.asarray(upper, float)
        if np.any(self.lower > self.upper):
            raise ValueError("lower must not exceed upper")
        self.inside = bool(inside)

    def bind(self, skill: Skill) -> None:
        for name in (self.frame, self.reference):
            if name not in skill.build.tree:
                raise self.error(f"unknown frame '{name}'")

    def check(self, cycle: Cycle) -> str | None:
        p = cycle.tree.relative(self.reference, self.frame).translation
        within = bool(np.all(p >= self.lower) and np.all(p <= self.upper))
        return self.event if within == self.inside else None
