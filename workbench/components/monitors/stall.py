"""``stall_monitor``: a coordinate has stopped moving (skills/library/assembly.xml).

The physical end of a pressing motion: a peg that stops going in (jammed, or
bottomed out), a block that has settled on its rail. Measured in the skill's
own loop, relative to where the coordinate was when the skill started, so a
workpiece that is not where it was taught changes nothing.
"""

from __future__ import annotations

from collections import deque
from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Monitor, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill, SkillScope
    from ...model import Parameter

_EPS = 1e-9


class StallMonitor(Monitor):
    """Raises its event once feature coordinate `coordinate` of the skill has
    changed by less than `distance` over the last `duration` seconds (it has
    stopped; never before the skill ran that long) -- and only if, by then, it
    has travelled at least `min_travel` from its value at the skill's start
    (a magnitude; undefined: any travel).

    So a stop can mean more than one thing: a block that stopped after sinking
    onto the rail is latched (`min_travel`), one that stopped sooner is not.
    """

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        coordinate = arguments.get("coordinate")
        if not coordinate:
            raise ValueError("coordinate is undefined")
        if coordinate not in skill.coordinates:
            raise problem(param, f"unknown coordinate '{coordinate}' (the skill measures "
                                 f"{', '.join(skill.coordinates) or 'nothing'})")
        for name in ("distance", "duration"):
            if arguments.get(name) is None:
                raise ValueError(f"{name} is undefined")
        if float(arguments["duration"]) <= 0:
            raise ValueError("duration must be > 0 s")
        return arguments

    def __init__(self, coordinate: str, distance: float, duration: float,
                 min_travel: float | None = None, event: str | None = None) -> None:
        super().__init__(event)
        self.coordinate = coordinate
        self.distance, self.duration = float(distance), float(duration)
        self.min_travel = None if min_travel is None else float(min_travel)
        self._index = -1
        self._history: deque[tuple[float, float]] = deque()
        self._start = 0.0

    def bind(self, skill: Skill) -> None:
        super().bind(skill)
        self._index = skill.coordinate_names.index(self.coordinate)

    def start(self, cycle: Cycle) -> None:
        self._index = self.skill.coordinate_names.index(self.coordinate)  # refreshed loops
        self._history.clear()
        self._start = self._value()

    def _value(self) -> float:
        return float(self.skill.values[self._index])

    def travel(self) -> float:
        """How far the coordinate is from its value at the skill's start (magnitude)."""
        return abs(self._value() - self._start)

    def check(self, cycle: Cycle) -> str | None:
        now, value = cycle.time, self._value()
        history = self._history
        history.append((now, value))
        horizon = now - self.duration + _EPS
        while len(history) > 1 and history[1][0] <= horizon:
            history.popleft()   # keep the newest sample at least `duration` old
        then, old = history[0]
        if then > horizon or abs(value - old) >= self.distance:
            return None
        if self.min_travel is not None and abs(value - self._start) < self.min_travel:
            return None
        return self.event
