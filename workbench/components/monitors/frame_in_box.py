"""``frame_in_box_monitor``: a frame's origin lies inside a box around a reference frame."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ...instantiate import natives
from ..base import Monitor, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class FrameInBoxMonitor(Monitor):
    """Raises its event while the origin of `frame`, expressed in `reference`,
    lies within [lower, upper] (metres, per axis) — or, with ``inside`` false,
    once it leaves the box."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        frame, reference = arguments.get("frame"), arguments.get("reference")
        lower, upper = arguments.get("lower"), arguments.get("upper")
        if not frame or not reference:
            raise ValueError("frame and reference must be defined")
        if lower is None or upper is None or len(lower) != 3 or len(upper) != 3:
            raise ValueError("lower and upper need three values each (x, y, z)")
        if any(lo > up for lo, up in zip(lower, upper, strict=True)):
            raise ValueError("lower must not exceed upper")
        arguments["inside"] = bool(arguments.get("inside", True))
        for name in (frame, reference):
            if name not in skill.frames:
                raise problem(param, f"unknown frame '{name}'")
        return arguments

    def __init__(self, frame: str, reference: str, lower: list[float], upper: list[float],
                 inside: bool = True, event: str | None = None) -> None:
        super().__init__(event)
        self.frame, self.reference = frame, reference
        self.lower, self.upper = np.asarray(lower, float), np.asarray(upper, float)
        self.inside = inside

    def check(self, cycle: Cycle) -> str | None:
        p = cycle.tree.relative(self.reference, self.frame).translation
        within = bool(np.all(p >= self.lower) and np.all(p <= self.upper))
        return self.event if within == self.inside else None
