"""``threshold_monitor``: a measured coordinate or force compares to a threshold."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ...coordination.events import THRESHOLD_REACHED
from ...instantiate import natives
from ...kinematics.loop import WRENCH_COMPONENTS
from ..base import Monitor, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill, SkillScope
    from ...model import Parameter

COMPARISONS = ("greater", "less", "abs_greater", "abs_less")
MAGNITUDES = ("force", "torque")


class ThresholdMonitor(Monitor):
    """Watches a feature coordinate of the skill (``z``, …) or a component of the
    wrench at its feature frame (``fx`` … ``tz``, ``force`` for |f|, ``torque``
    for |τ|), tared at the start of the run; raises its event after `samples`
    cycles in a row for which the comparison holds."""

    DEFAULT_EVENT = THRESHOLD_REACHED

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        arguments["event"] = arguments.get("event") or cls.DEFAULT_EVENT
        if arguments.get("comparison", "abs_greater") not in COMPARISONS:
            raise ValueError(f"comparison must be one of {', '.join(COMPARISONS)}")
        if arguments.get("threshold") is None:
            raise ValueError("threshold is undefined")
        coordinate = arguments.get("coordinate")
        if not coordinate:
            raise ValueError("coordinate is undefined")
        arguments["threshold"] = float(arguments["threshold"])
        arguments["samples"] = int(arguments.get("samples", 1))
        known = set(WRENCH_COMPONENTS) | set(MAGNITUDES)
        if coordinate in known:
            if not skill.loops:
                raise problem(param, f"'{coordinate}' needs a kinematic loop in {skill.path} "
                                     "to express the wrench at its feature frame")
        elif coordinate not in skill.coordinates:
            raise problem(param, f"unknown coordinate '{coordinate}' (the skill measures "
                                 f"{', '.join(list(skill.coordinates) + sorted(known))})")
        return arguments

    def __init__(self, coordinate: str, threshold: float, comparison: str = "abs_greater",
                 samples: int = 1, event: str | None = None) -> None:
        super().__init__(event)
        self.coordinate, self.comparison = coordinate, comparison
        self.threshold, self.samples = threshold, samples
        self._count = 0
        self._index = -1

    def bind(self, skill: Skill) -> None:
        super().bind(skill)
        if self.coordinate in skill.coordinate_names:
            self._index = skill.coordinate_names.index(self.coordinate)

    def start(self, cycle: Cycle) -> None:
        self._count = 0
        if self.coordinate in self.skill.coordinate_names:  # refreshed loops may reorder
            self._index = self.skill.coordinate_names.index(self.coordinate)

    def measured(self, cycle: Cycle) -> float:
        skill = self.skill
        c = self.coordinate
        if c in WRENCH_COMPONENTS or c in MAGNITUDES:
            w = skill.wrench if skill.wrench is not None else np.zeros(6)
            if c == "force":
                return float(np.linalg.norm(w[:3]))
            if c == "torque":
                return float(np.linalg.norm(w[3:]))
            return float(w[WRENCH_COMPONENTS.index(c)])
        return float(skill.values[self._index])

    def check(self, cycle: Cycle) -> str | None:
        v = self.measured(cycle)
        t = self.threshold
        hit = {"greater": v > t, "less": v < t, "abs_greater": abs(v) > t,
               "abs_less": abs(v) < t}[self.comparison]
        self._count = self._count + 1 if hit else 0
        return self.event if self._count >= self.samples else None
