"""``threshold_monitor``: a measured coordinate or force compares to a threshold."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill

WRENCH = {"fx": 0, "fy": 1, "fz": 2, "tx": 3, "ty": 4, "tz": 5}
COMPARISONS = ("greater", "less", "abs_greater", "abs_less")


class ThresholdMonitor(Monitor):
    """Watches a feature coordinate of the skill (``z``, …) or a component of the
    wrench at its feature frame (``fx`` … ``tz``, ``force`` for |f|, ``torque``
    for |τ|), tared at the start of the run; raises its event after `samples`
    cycles in a row for which the comparison holds."""

    def __init__(self, coordinate: str | None = None, comparison: str = "abs_greater",
                 threshold: float | None = None, samples: int = 1,
                 event: str | None = None) -> None:
        super().__init__(event or "threshold_reached")
        if comparison not in COMPARISONS:
            raise ValueError(f"comparison must be one of {', '.join(COMPARISONS)}")
        if threshold is None:
            raise ValueError("threshold is undefined")
        if not coordinate:
            raise ValueError("coordinate is undefined")
        self.coordinate, self.comparison = coordinate, comparison
        self.threshold, self.samples = float(threshold), int(samples)
        self._count = 0
        self._index = -1

    def bind(self, skill: Skill) -> None:
        known = set(WRENCH) | {"force", "torque"}
        if self.coordinate in known:
            if not skill.loop_params:
                raise self.error(f"'{self.coordinate}' needs a kinematic loop in {skill.path} "
                                 "to express the wrench at its feature frame")
            return
        if self.coordinate not in skill.coordinate_names:
            raise self.error(f"unknown coordinate '{self.coordinate}' (the skill measures "
                             f"{', '.join(list(skill.coordinate_names) + sorted(known))})")
        self._index = skill.coordinate_names.index(self.coordinate)

    def start(self, cycle: Cycle) -> None:
        self._count = 0
        skill = cycle.skill
        if skill is not None and self.coordinate in skill.coordinate_names:
            self._index = skill.coordinate_names.index(self.coordinate)

    def measured(self, cycle: Cycle) -> float:
        skill = cycle.skill
        assert skill is not None
        c = self.coordinate
        if c in WRENCH or c in ("force", "torque"):
            w = skill.wrench if skill.wrench is not None else np.zeros(6)
            if c == "force":
                return float(np.linalg.norm(w[:3]))
            if c == "torque":
                return float(np.linalg.norm(w[3:]))
            return float(w[WRENCH[c]])
        return float(skill.values[self._index])

    def check(self, cycle: Cycle) -> str | None:
        v = self.measured(cycle)
        t = self.threshold
        hit = {"greater": v > t, "less": v < t, "abs_greater": abs(v) > t,
               "abs_less": abs(v) < t}[self.comparison]
        self._count = self._count + 1 if hit else 0
        return self.event if self._count >= self.samples else None
