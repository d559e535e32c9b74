"""``log_script``: records coordinates and forces of its skill while it runs."""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from ...coordination.cycle import LOG_WINDOW
from ...errors import WorkbenchError
from ...instantiate import natives, output_path
from ...kinematics.loop import WRENCH_COMPONENTS
from ..base import Script, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter

MAGNITUDES = ("force", "torque")


class LogScript(Script):
    """Every `period` seconds while its skill runs, records `values` (feature
    coordinates of the skill, wrench components ``fx`` … ``tz`` at its feature
    frame, ``force`` or ``torque`` for a magnitude): one line
    ``time: skill path: name=value ...`` in the run's log (``session.runner.cycle.log``)
    and, with `file`, one CSV row (``time`` then the values; the file is rewritten
    when the skill starts). `rows` holds the last `LOG_WINDOW` rows (the file all)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        values = list(arguments.get("values") or [])
        if not values:
            raise ValueError("values is undefined")
        if not skill.loops:
            raise problem(param, f"{skill.path} has no kinematic loop to log from")
        known = list(skill.coordinates) + list(WRENCH_COMPONENTS) + list(MAGNITUDES)
        for v in values:
            if v not in known:
                # at the line that says it: the user's values, not the library's reference
                stated = param["values"].resolved()
                raise WorkbenchError(f"{param.path}: unknown value '{v}' (the skill has "
                                     f"{', '.join(known)})", stated.where)
        period = float(arguments.get("period", 0.1))
        if period < 0:
            raise ValueError("period must not be negative")
        # a file from a DSL file is written below the working folder only (untrusted files)
        out = output_path(param["file"]) if arguments.get("file") else None
        return {"values": values, "period": period, "file": None if out is None else str(out)}

    def __init__(self, values: list[str], period: float = 0.1, file: str | None = None) -> None:
        self.values, self.period, self.file = values, period, file
        self.rows: deque[list[float]] = deque(maxlen=LOG_WINDOW)
        self._next = 0.0
        self._out: IO[str] | None = None

    def start(self, cycle: Cycle) -> None:
        self.rows.clear()
        self._next = cycle.time
        if self.file:
            try:
                # line-buffered: each row is in the file as it is logged, also while a
                # run is paused or after it timed out (the skill then has not stopped)
                self._out = Path(self.file).open("w", buffering=1)
            except OSError as err:
                raise self.error(f"cannot write {self.file}: {err.strerror}") from None
            self._out.write(",".join(["time", *self.values]) + "\n")

    def _value(self, name: str) -> float:
        skill = self.skill
        if name in WRENCH_COMPONENTS or name in MAGNITUDES:
            w = skill.wrench if skill.wrench is not None else np.zeros(6)
            if name == "force":
                return float(np.linalg.norm(w[:3]))
            if name == "torque":
                return float(np.linalg.norm(w[3:]))
            return float(w[WRENCH_COMPONENTS.index(name)])
        return float(skill.values[skill.coordinate_names.index(name)])

    def step(self, cycle: Cycle) -> None:
        if cycle.time + 1e-9 < self._next:
            return
        self._next += self.period if self.period > 0 else cycle.dt
        row = [self._value(v) for v in self.values]
        self.rows.append([cycle.time, *row])
        cycle.log.append(f"{cycle.time:.3f}: {self.skill.path}: "
                         + " ".join(f"{n}={v:.6g}" for n, v in zip(self.values, row, strict=True)))
        if self._out is not None:
            self._out.write(",".join(f"{x:.9g}" for x in self.rows[-1]) + "\n")

    def stop(self, cycle: Cycle) -> None:
        if self._out is not None:
            self._out.close()
            self._out = None
