"""``control_error_monitor`` (Listing 1): the control errors stay below thresholds."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...errors import WorkbenchError
from ...model import conventions
from ..base import Monitor

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill


class ControlErrorMonitor(Monitor):
    """Raises its event once |error| < threshold for every watched coordinate,
    `samples` cycles in a row. Errors are the skill's task errors (desired −
    actual); thresholds follow the paper's convention (one per watched
    coordinate, or one per feature coordinate, indexed by name)."""

    def __init__(self, coordinates: list[str] | None = None, errors: list[float] | None = None,
                 samples: int = 10, event: str | None = None) -> None:
        super().__init__(event)
        self.samples = int(samples)
        self.thresholds: dict[str, float] = {}
        self._count = 0

    def bind(self, skill: Skill) -> None:
        assert self.param is not None
        try:
            self.thresholds = conventions.errors_by_coordinate(skill.param, self.param)
        except WorkbenchError as err:
            raise WorkbenchError(err.message, err.where or self.param.where) from None
        controlled = {c for t in skill.tasks for c in t.coordinates}
        missing = [c for c in self.thresholds if c not in controlled]
        if missing:
            raise self.error(f"coordinate '{missing[0]}' is watched but no task of "
                             f"{skill.path} controls it")

    def start(self, cycle: Cycle) -> None:
        self._count = 0

    def check(self, cycle: Cycle) -> str | None:
        errors = cycle.skill.errors if cycle.skill is not None else {}
        if all(abs(errors.get(c, float("inf"))) < thr for c, thr in self.thresholds.items()):
            self._count += 1
        else:
            self._count = 0
        return self.event if self._count >= self.samples else None
