"""W009: a csv whose length does not match the coordinates (``axes``) it is for.

The strict check already refuses a task's ``desired`` (``offsets``) and a
control-error monitor's ``errors`` of the wrong length (errors). What only a
run would find, and `workbench check` warns about:

- a ``velocity_feedforward_controller``'s ``velocity``: one value for all its
  coordinates, or one per coordinate assigned to it (the task's coordinates
  among the assignment's ``coordinates``);
- a ``bound_task``'s ``lower`` and ``upper``: one for all, one per
  coordinate of the task, or one per feature coordinate;
- a ``trajectory_script``'s limits (``max_velocity``, ``max_acceleration``,
  ``max_jerk``): one for all, one per coordinate of the skill's first task (the
  one it moves), or one per feature coordinate.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import WorkbenchError
from ..model import Parameter, conventions
from ..spec.loops import value_where
from .context import Context, Warning_


def check(ctx: Context) -> Iterator[Warning_]:
    for skill in ctx.sub_skills():
        yield from _trajectories(skill)
        for task in skill["tasks"]:
            try:
                chosen = conventions.selected(skill, task["coordinates"])
            except WorkbenchError:
                continue  # an error of its own, reported by the strict check
            if task.is_a("bound_task"):
                for end in ("lower", "upper"):
                    if end in task:
                        # as the run takes them: one, one per coordinate of the task,
                        # or one per feature coordinate (conventions.per_coordinate)
                        yield from _length(task[end], chosen,
                                           conventions.feature_coordinates(skill),
                                           "coordinate of the task")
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
                yield from _length(controller["velocity"], assigned, [],
                                   "coordinate assigned to it")


_LIMITS = ("max_velocity", "max_acceleration", "max_jerk")


def _trajectories(skill: Parameter) -> Iterator[Warning_]:
    """A trajectory script's limits against the first task's coordinates (it moves that one)."""
    tasks = list(skill["tasks"])
    scripts = [s for s in skill["scripts"] if s.is_a("trajectory_script")]
    if not tasks or not scripts:
        return
    try:
        chosen = conventions.selected(skill, tasks[0]["coordinates"])
    except WorkbenchError:
        return  # an error of its own, reported by the strict check
    every = conventions.feature_coordinates(skill)
    for script in scripts:
        for name in _LIMITS:
            if name in script:
                yield from _length(script[name], chosen, every, "coordinate of the task "
                                   f"it moves, or one per feature coordinate ({len(every)})")


def _length(values: Parameter, coordinates: list[str], every: list[str],
            each: str) -> Iterator[Warning_]:
    """W009 unless `values` has 1 value, one per coordinate, or one per `every` (if given)."""
    given = values.value
    if not isinstance(given, list) or len(given) in (1, len(coordinates)) \
            or (every and len(given) == len(every)):
        return
    where = value_where(values) or values.where
    yield Warning_("W009", f"{values.path} has {len(given)} values for "
                   f"{len(coordinates)} coordinates ({', '.join(coordinates)}): give one for "
                   f"all, or one per {each}", where)
