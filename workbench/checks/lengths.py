"""W009: a csv whose length does not match the coordinates (``axes``) it is for.

The strict check already refuses a task's ``desired`` (``offsets``) and a
control-error monitor's ``errors`` of the wrong length (errors). What only a
run would find, and `workbench check` warns about:

- a ``velocity_feedforward_controller``'s ``velocity``: one value for all its
  coordinates, or one per coordinate assigned to it (the task's coordinates
  among the assignment's ``coordinates``);
- a ``bound_task``'s ``lower`` and ``upper``: one for all, or one per
  coordinate of the task.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import WorkbenchError
from ..model import Parameter, conventions
from .context import Context, Warning_


def check(ctx: Context) -> Iterator[Warning_]:
    seen: set[str] = set()
    for top in ctx.skills():
        for skill in ctx.skill_tree(top):
            if skill.path in seen:
                continue
            seen.add(skill.path)
            for task in skill["tasks"]:
                try:
                    chosen = conventions.selected(skill, task["coordinates"])
                except WorkbenchError:
                    continue  # an error of its own, reported by the strict check
                if task.is_a("bound_task"):
                    for end in ("lower", "upper"):
                        if end in task:
                            yield from _length(task[end], chosen, "coordinate of the task")
                    continue
                for assignment in task["controller_assignments"]:
                    controller = (assignment["controller"].content
                                  if "controller" in assignment else None)
                    if controller is None or "velocity" not in controller \
                            or not controller.is_a("velocity_feedforward_controller"):
                        continue
                    own = assignment["coordinates"].value if "coordinates" in assignment \
                        else None
                    assigned = [c for c in chosen if own is None or c in own]
                    yield from _length(controller["velocity"], assigned,
                                       "coordinate assigned to it")


def _length(values: Parameter, coordinates: list[str], each: str) -> Iterator[Warning_]:
    given = values.value
    if given is None or len(given) in (1, len(coordinates)):
        return
    source = values.explain().source
    where = source.where if source is not None and source.where else values.where
    yield Warning_("W009", f"{values.path} has {len(given)} values for "
                   f"{len(coordinates)} coordinates ({', '.join(coordinates)}): give one for "
                   f"all, or one per {each}", where)
