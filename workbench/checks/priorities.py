"""W005: two tasks at the same priority constraining the same coordinate.

The paper prioritizes a concurrency's sub-skills by their order (section IV;
DESIGN §6): a skill is one priority level, and its tasks share it. The
workbench solves them one below the other in their order, and a skill's
errors (what its monitors read) of a coordinate are those of its last task
on it (a bound's only where no other task constrains it). So, of two tasks
of one skill on the same coordinate:

- a later task never acts on it (the earlier one fixes its velocity), and
  the monitors read the later task's error, not the earlier one's;
- a ``bound_task`` after a task is sacrificed to it whenever they disagree:
  it never bounds what that task moves (the monitors read the task's error);
- a bound *before* a task is the bounded motion (the task moves within the
  bound) and is not warned about; nor are tasks of different skills (a
  ``hold_pose`` below a motion in a concurrency), at different levels by
  design.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import WorkbenchError
from ..model import conventions
from .context import Context, Warning_


def check(ctx: Context) -> Iterator[Warning_]:
    for skill in ctx.sub_skills():
        earlier: list[tuple[str, set[str]]] = []  # the equality tasks before
        every = conventions.feature_coordinates(skill)
        for task in skill["tasks"]:
            try:
                chosen = set(conventions.selected(skill, task["coordinates"]))
            except WorkbenchError:
                continue  # an error of its own, reported by the strict check
            name = str(task.id or task.path)
            bound = task.is_a("bound_task")
            for other, coordinates in earlier:
                both = [c for c in every if c in chosen & coordinates]
                if both:
                    said = ", ".join(both)
                    what = (f"the bound '{name}' is sacrificed to '{other}' whenever they "
                            f"disagree, so it never bounds {said}" if bound else
                            f"'{name}' never acts on {said}, and the skill's monitors "
                            f"read its error, not the error of '{other}'")
                    yield Warning_(
                        "W005", f"tasks '{other}' and '{name}' of {skill.path} share its "
                        f"priority and both constrain {said}: {what} (constrain each "
                        "coordinate in one task, put a bound first, or move one task "
                        "into a sub-skill of a concurrency, ordered by priority)",
                        task.where)
                    break
            if not bound:
                earlier.append((name, chosen))
