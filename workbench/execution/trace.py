"""The per-cycle record of a run (time, active skill path, q, q̇, wrench, each
task's errors, what the threshold monitors measured, the solver's report) and
its events, for plots.

Task errors are kept per task: ``errors[i]`` maps each active task of cycle
`i`, named by its parameter path (``my_approach.skills.above.tasks.tracking_task``),
to its ``{coordinate: desired - actual}``, in priority order (highest first). Two
tasks on coordinates of the same name -- a skill and its sub-skill, two skills
of a concurrency -- stay apart. `Trace.error` reads one coordinate's series:
of one task, or, with no task named, of the highest-priority task that controls
it in each cycle (what the solver satisfies first).

A `Watch` is a monitor that compares something to a threshold, as the plots
draw it: a ``threshold_monitor`` (what it measures is recorded each cycle
while its skill runs, ``measured[i]``) or a ``control_error_monitor`` (one
watch per coordinate, on its skill's task errors).

A long run keeps a window: the last `Trace.window` cycles (`WINDOW`, 10,000 by
default: 40 s at 250 Hz; None keeps them all), so that memory and the time a
cycle takes stay flat however long it runs. Older cycles are dropped a tenth
of the window at a time (one at a time would move the whole window every
cycle), so up to a tenth more is kept; `Trace.dropped` counts them, and row
``i`` is cycle ``dropped + i`` of the run. The events are kept in full.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from ..caller import caller_place
from ..errors import WorkbenchError

_NEVER = float("inf")  # no window: no length drops

WINDOW = 10_000
"""The cycles a trace keeps by default (module doc): about 3 kB each with the solve."""


@dataclass(frozen=True)
class Watch:
    """A monitor's threshold on one quantity (module doc)."""

    monitor: str
    """The monitor's parameter path."""
    name: str
    skill: str
    """The parameter path of the skill it serves."""
    coordinate: str
    """``fx`` … ``tz``, ``force``, ``torque`` or a feature coordinate; for a control
    error monitor, the task coordinate whose error it bounds."""
    threshold: float
    comparison: str
    """``greater``, ``less``, ``abs_greater`` or ``abs_less`` (control error: ``abs_less``)."""
    event: str
    kind: str
    """``threshold`` (its values in `Trace.measured`) or ``control_error``."""


def watches_of(skill: Any) -> tuple[list[Watch], list[tuple[str, Any]]]:
    """The watches of a running skill's monitors, and those whose measured value the
    trace samples each cycle (monitor path, monitor)."""
    found: list[Watch] = []
    sampled: list[tuple[str, Any]] = []
    for m in skill.monitors:
        if callable(getattr(m, "measured", None)) and hasattr(m, "threshold"):
            found.append(Watch(m.path, m.name, skill.path, m.coordinate, float(m.threshold),
                               m.comparison, m.event, "threshold"))
            sampled.append((m.path, m))
        elif isinstance(getattr(m, "thresholds", None), dict):
            found.extend(Watch(m.path, m.name, skill.path, c, float(t), "abs_less", m.event,
                               "control_error") for c, t in m.thresholds.items())
    return found, sampled


@dataclass
class Trace:
    """Per control cycle: time, active skill path, q, commanded q̇, tared wrench,
    each task's errors, what threshold monitors measured, the solve (`levels(i)`:
    the priority stack's report), and the events raised (``(time, skill path,
    event)``). ``robot`` is the robot's description (joint names, limits) and
    ``watches`` the monitors with thresholds the run's skills held.

    The per-cycle lists hold the last ``window`` cycles (module doc; settable at
    any time, it applies from the next cycle on); ``dropped`` counts those left
    out before them. ``events`` and ``watches`` are kept in full."""

    time: list[float] = field(default_factory=list)
    path: list[str] = field(default_factory=list)
    q: list[np.ndarray] = field(default_factory=list)
    qdot: list[np.ndarray] = field(default_factory=list)
    wrench: list[np.ndarray] = field(default_factory=list)
    errors: list[dict[str, dict[str, float]]] = field(default_factory=list)
    """Per cycle: task (parameter path) → {coordinate: error}, highest priority first."""
    solves: list[Any] = field(default_factory=list)
    events: list[tuple[float, str, str]] = field(default_factory=list)
    measured: list[dict[str, float]] = field(default_factory=list)
    """Per cycle: threshold monitor (parameter path) → the value it compared."""
    watches: list[Watch] = field(default_factory=list)
    robot: Any = None
    """The `workbench.robot.RobotDescription` of the run (None if not known)."""
    window: int | None = WINDOW
    """The last cycles kept (None: all); a whole number, 1 or more."""
    dropped: int = 0
    """Cycles dropped from the front: row ``i`` is cycle ``dropped + i`` of the run."""
    _full: ClassVar[float] = _NEVER  # the length at which append drops (set with window)

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "window":  # refused where it is set, not cycles later in append
            value = checked_window(value)
            # the length at which append drops, worked out here, not in every append
            object.__setattr__(self, "_full", _NEVER if value is None
                               else value + max(value // 10, 1))
        object.__setattr__(self, name, value)

    def append(self, time: float, path: str, q: np.ndarray, qdot: np.ndarray,
               wrench: np.ndarray, errors: dict[str, dict[str, float]], solve: Any,
               measured: dict[str, float] | None = None) -> None:
        """One cycle's row. `q` and `qdot` are copied (a driver or the solver may reuse
        its arrays); `wrench` and the errors are kept as given: the tared wrench
        (`Cycle.wrench`) and a task's ``errors`` are new objects every cycle."""
        self.time.append(time)
        self.path.append(path)
        self.q.append(q.copy())
        self.qdot.append(qdot.copy())
        self.wrench.append(wrench)
        self.errors.append(errors)
        self.solves.append(solve)
        self.measured.append(measured if measured is not None else {})
        if len(self.time) >= self._full:  # window + a tenth of it (module doc); inf: none
            self._drop(len(self.time) - (self.window or 0))

    def _drop(self, n: int) -> None:
        """Leave out the oldest `n` cycles (their rows of every per-cycle list)."""
        for rows in (self.time, self.path, self.q, self.qdot, self.wrench, self.errors,
                     self.solves, self.measured):
            del rows[:n]
        self.dropped += n

    def watch(self, found: Iterable[Watch]) -> None:
        """Keep the watches not seen yet (a skill started again adds nothing)."""
        known = {(w.monitor, w.coordinate) for w in self.watches}
        for w in found:
            if (w.monitor, w.coordinate) not in known:
                known.add((w.monitor, w.coordinate))
                self.watches.append(w)

    def levels(self, i: int) -> list[Any]:
        """The priority stack's report of cycle `i`: per level, tasks, residual, rank,
        whether it was sacrificed (computed when first asked for)."""
        return self.solves[i].levels

    def __len__(self) -> int:
        """The cycles kept (``dropped`` more ran before them)."""
        return len(self.time)

    @property
    def cycles(self) -> int:
        """The cycles recorded in all: those kept and those dropped."""
        return self.dropped + len(self.time)

    def kept(self) -> str:
        """What a title says of the window: ``""`` when every cycle is kept, else
        ``"the last 10,000 of 100,000 cycles"``."""
        if not self.dropped:
            return ""
        return f"the last {len(self.time):,} of {self.cycles:,} cycles"

    def arrays(self) -> dict[str, np.ndarray]:
        """The numeric columns as arrays (``time``, ``q``, ``qdot``, ``wrench``)."""
        n = len(self.q[0]) if self.q else 0
        return {
            "time": np.asarray(self.time),
            "q": np.asarray(self.q).reshape(-1, n),
            "qdot": np.asarray(self.qdot).reshape(-1, n),
            "wrench": np.asarray(self.wrench).reshape(-1, 6),
        }

    def tasks(self, coordinate: str | None = None) -> list[str]:
        """The tasks that ran (parameter paths, in order of first appearance), or those
        that controlled `coordinate`."""
        seen: dict[str, None] = {}
        for row in self.errors:
            for task, errs in row.items():
                if coordinate is None or coordinate in errs:
                    seen[task] = None
        return list(seen)

    def coordinates(self, task: str | None = None) -> list[str]:
        """The coordinates a task controlled (all tasks': None), in order."""
        seen: dict[str, None] = {}
        for row in self.errors:
            for name, errs in row.items():
                if task is None or name == task:
                    seen.update(dict.fromkeys(errs))
        return list(seen)

    def error(self, coordinate: str, task: str | None = None) -> np.ndarray:
        """One coordinate's task error over time, NaN where no task controlled it.

        `task` names the task (its parameter path, or any dotted end of it that
        names one task: ``above.tasks.tracking_task``); without it, each cycle's
        highest-priority task controlling `coordinate` gives the value.

        Raises:
            WorkbenchError: `task` names no task that controlled `coordinate`, or
                several.
        """
        if task is None:
            return np.array([next((e[coordinate] for e in row.values() if coordinate in e),
                                  np.nan) for row in self.errors])
        key = self.task_named(task, coordinate)
        return np.array([row[key].get(coordinate, np.nan) if key in row else np.nan
                         for row in self.errors])

    def task_named(self, task: str, coordinate: str | None = None) -> str:
        """The parameter path of the task `task` names (see `error`)."""
        known = self.tasks(coordinate)
        if task in known:
            return task
        matches = [k for k in known if k.endswith("." + task)]
        if len(matches) == 1:
            return matches[0]
        what = f" controlling '{coordinate}'" if coordinate is not None else ""
        if matches:
            raise WorkbenchError(f"task '{task}' names several tasks{what}: "
                                 f"{', '.join(matches)}", caller_place())
        raise WorkbenchError(f"no task '{task}'{what} ran; tasks{what}: "
                             f"{', '.join(known) or 'none'}", caller_place())


def checked_window(value: Any) -> int | None:
    """`value` as a trace window (a whole number of cycles, 1 or more, or None).

    Raises:
        WorkbenchError: at the Python caller's line, for anything else.
    """
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
        raise WorkbenchError(f"trace window {value!r}: give a whole number of cycles, 1 or "
                             "more (None keeps every cycle)", caller_place())
    return int(value)
