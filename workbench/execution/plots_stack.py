"""The priority stack of one cycle of a finished run, as a small table.

`stack_report(run, i)` reads cycle `i` of the trace (`Trace.levels`): per
level, highest priority first, its task (as the active path names its skill,
``above: tracking_task``), rows, the rank it adds in the null space of the
levels above, its residual ``||J q̇ - v||`` and whether it was sacrificed
(and why: ``priority`` -- a higher level took the freedom -- or ``limits``
-- the joint limits, above every level, did). The joint limits themselves are
not a row. A `StackReport` prints as text and shows as an HTML table in a
notebook; `cycle_at` finds the cycle of a time.
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..caller import caller_place
from ..errors import WorkbenchError
from .plots import task_label, trace_of


@dataclass(frozen=True)
class LevelRow:
    """One priority level of a cycle (`workbench.control.solver.LevelReport`)."""

    level: int
    task: str
    rows: int
    rank: int
    residual: float
    sacrificed: bool
    reason: str | None


@dataclass(frozen=True)
class StackReport:
    """Cycle `cycle` at `time`: the active path, the solve's status, its levels."""

    cycle: int
    time: float
    path: str
    status: str
    levels: tuple[LevelRow, ...]

    @property
    def text(self) -> str:
        head = f"cycle {self.cycle}, t = {self.time:.3f} s, {self.path or '(idle)'}: {self.status}"
        if not self.levels:
            return head + "\n  (no task level)"
        lines = [head]
        for r in self.levels:
            why = f"sacrificed ({r.reason})" if r.sacrificed else "met"
            lines.append(f"  {r.level}. {r.task}: rows={r.rows}, rank={r.rank}, "
                         f"residual={r.residual:.3g}, {why}")
        return "\n".join(lines)

    @property
    def html(self) -> str:
        head = html.escape(f"cycle {self.cycle}, t = {self.time:.3f} s, "
                           f"{self.path or '(idle)'}: {self.status}")
        cells = "".join(_row_html(r) for r in self.levels)
        if not self.levels:
            cells = '<tr><td colspan="6"><i>no task level</i></td></tr>'
        return ('<table class="workbench-stack" style="font-size:small">'
                f'<caption style="text-align:left">{head}</caption>'
                "<tr><th>level</th><th>task</th><th>rows</th><th>rank</th><th>residual</th>"
                f"<th></th></tr>{cells}</table>")

    def _repr_html_(self) -> str:
        return self.html

    def __str__(self) -> str:
        return self.text


def _row_html(r: LevelRow) -> str:
    style = ' style="background:#fde2e2"' if r.sacrificed else ""
    why = f"sacrificed ({html.escape(r.reason or '')})" if r.sacrificed else "met"
    return (f"<tr{style}><td>{r.level}</td><td>{html.escape(r.task)}</td><td>{r.rows}</td>"
            f"<td>{r.rank}</td><td>{r.residual:.3g}</td><td>{why}</td></tr>")


def stack_report(run: Any, i: int) -> StackReport:
    """The priority stack of cycle `i` (negative: from the end) of a run or trace."""
    trace = trace_of(run)
    n = len(trace)
    if not -n <= i < n:
        raise WorkbenchError(f"cycle {i}: the run has {n} cycles (0 to {n - 1})",
                             caller_place())
    i %= n
    levels = trace.levels(i)
    keys = list(trace.errors[i])
    named = len(keys) == len(levels) and all(
        len(lv.tasks) == 1 and (k == lv.tasks[0] or k.endswith("." + lv.tasks[0]))
        for k, lv in zip(keys, levels, strict=True))
    rows = tuple(LevelRow(lv.level, task_label(keys[j]) if named else ", ".join(lv.tasks),
                          lv.rows, lv.rank, float(lv.residual), bool(lv.sacrificed), lv.reason)
                 for j, lv in enumerate(levels))
    solve = trace.solves[i]
    return StackReport(i, float(trace.time[i]), trace.path[i],
                       str(getattr(solve, "status", "")), rows)


def cycle_at(run: Any, time: float) -> int:
    """The index of the last cycle at or before `time` (the first one before it)."""
    t = np.asarray(trace_of(run).time)
    return max(int(np.searchsorted(t, time + 1e-9, side="right")) - 1, 0)
