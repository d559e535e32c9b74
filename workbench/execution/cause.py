"""What raised the event a run ended with (`RunResult.cause`).

The control loop asks here once the run has ended: `cause_of_event` for an event a
monitor, a composite skill or the solver raised, `cause_of_fault` for an
exception of a skill's start, step or stop (the innermost script, monitor or
skill of the tree in the traceback is the culprit).

`solve_failure` says why a solve failed, for its status. The causes of the
loop's safety checks (a reading, the force limit) are made in
`workbench.execution.safety`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..coordination import ERROR, Raised, Skill
from ..errors import WorkbenchError
from .result import Cause
from .safety import when


def label_path(skill: Skill) -> str:
    """``pick_and_place/grasp``: the labels from the root down to `skill`."""
    labels: list[str] = []
    s: Skill | None = skill
    while s is not None:
        labels.append(s.label)
        s = s.parent
    return "/".join(reversed(labels))


def cause_of_event(raised: Raised, time: float) -> Cause:
    """The cause of a raised event: its monitor, the solve that failed, or, with
    neither, the skill itself (a composite with nothing to run)."""
    source, event, origin = raised.skill, raised.event, raised.origin
    skill = label_path(source)
    if origin is None:
        return Cause("skill", event, skill, time, source.label, source.path, source.spec.where)
    if not hasattr(origin, "where"):  # a SolveResult
        return Cause("solver", event, skill, time, None, source.path, source.spec.where,
                     str(origin.status))
    return Cause("monitor", event, skill, time, origin.name, origin.path, origin.where)


def cause_of_fault(root: Skill, err: Exception, time: float) -> Cause:
    """The cause of a run ended by an exception: the innermost script, monitor or
    skill of the tree in the traceback (else the root)."""
    kinds: dict[int, tuple[str, Skill, Any]] = {}
    for skill in root.walk():
        kinds[id(skill)] = ("skill", skill, skill)
        kinds.update((id(m), ("monitor", skill, m)) for m in skill.monitors)
        kinds.update((id(s), ("script", skill, s)) for s in skill.scripts)
    found: tuple[str, Skill, Any] | None = None
    tb = err.__traceback__
    while tb is not None:  # outermost first: the last match is the innermost
        found = kinds.get(id(tb.tb_frame.f_locals.get("self")), found)
        tb = tb.tb_next
    kind, skill, obj = found or ("skill", root, root)
    where = obj.spec.where if kind == "skill" else obj.where
    if isinstance(err, WorkbenchError):
        detail = err.message if err.where in (None, where) else str(err)
    else:
        detail = f"{type(err).__name__}: {err}"
    name = skill.label if kind == "skill" else obj.name
    return Cause(kind, ERROR, label_path(skill), time, name, obj.path, where, detail)


def solve_failure(order: list[tuple[Skill, Any]], status: str, index: int,
                  time: float) -> str:
    """A failed solve's status with the cycle, and the tasks whose rows are not finite
    (a controller's or a loop's NaN, what the solver cannot say)."""
    culprits = []
    for _skill, task in order:
        rows = (getattr(task, "velocity", None), getattr(task, "jacobian", None))
        if any(r is not None and not np.isfinite(r).all() for r in rows):
            place = f" ({task.where})" if getattr(task, "where", None) else ""
            culprits.append(f"task '{task.name}'{place}")
    found = f"; not finite: the rows of {', '.join(culprits)}" if culprits else ""
    return f"{status}{found} {when(index, time)}"

