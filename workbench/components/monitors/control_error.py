"""``control_error_monitor`` (Listing 1): the control errors stay below thresholds."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...errors import WorkbenchError
from ...instantiate import natives
from ...model import conventions
from ..base import Monitor, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


_INF = float("inf")


class ControlErrorMonitor(Monitor):
    """Raises its event once |error| < threshold for every watched coordinate,
    `samples` cycles in a row. Errors are the skill's task errors (desired −
    actual); thresholds follow the paper's convention (one per watched
    coordinate, or one per feature coordinate, indexed by name)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        arguments["samples"] = int(arguments.get("samples", 10))
        try:
            thresholds = conventions.errors_by_coordinate(skill.param, param)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, err.where or param.where) from None
        controlled = {c for t in skill.tasks for c in t.coordinates}
        missing = [c for c in thresholds if c not in controlled]
        if missing:
            raise problem(param, f"coordinate '{missing[0]}' is watched but no task of "
                                 f"{skill.path} controls it")
        arguments["thresholds"] = thresholds
        return arguments

    def __init__(self, coordinates: list[str] | None = None, errors: list[float] | None = None,
                 samples: int = 10, event: str | None = None,
                 thresholds: dict[str, float] | None = None) -> None:
        super().__init__(event)
        self.samples = samples
        self.thresholds: dict[str, float] = dict(thresholds or {})
        self._count = 0

    def start(self, cycle: Cycle) -> None:
        self._count = 0

    def check(self, cycle: Cycle) -> str | None:
        errors = self.skill.errors
        for c, thr in self.thresholds.items():  # a plain loop: cheaper than all() of a generator
            if not abs(errors.get(c, _INF)) < thr:
                self._count = 0
                break
        else:
            self._count += 1
        return self.event if self._count >= self.samples else None
