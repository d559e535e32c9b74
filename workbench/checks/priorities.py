"""W005: two tasks at the same priority constraining the same coordinate.

The paper prioritizes a concurrency's sub-skills by their order (section IV;
DESIGN §6): a skill is one priority level, and its tasks share it. The
workbench solves them one below the other in their order, so of two tasks of
one skill that constrain the same coordinate the later one never acts on it
-- an equal priority that silently is not. Tasks of different skills (a
``hold_pose`` below a motion) are at different levels by design and not
warned about; nor is a ``bound_task``, whose inequality rows coexist with a
task on the same coordinate.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import WorkbenchError
from ..model import conventions
from .context import Context, Warning_


def check(ctx: Context) -> Iterator[Warning_]:
    seen: set[str] = set()
    for top in ctx.skills():
        for skill in ctx.skill_tree(top):
            if skill.path in seen:
                continue
            seen.add(skill.path)
            earlier: list[tuple[str, set[str]]] = []
            for task in skill["tasks"]:
                if task.is_a("bound_task"):
                    continue
                try:
                    chosen = set(conventions.selected(skill, task["coordinates"]))
                except WorkbenchError:
                    continue  # an error of its own, reported by the strict check
                name = str(task.id or task.path)
                for other, coordinates in earlier:
                    both = [c for c in conventions.feature_coordinates(skill)
                            if c in chosen & coordinates]
                    if both:
                        yield Warning_(
                            "W005", f"tasks '{other}' and '{name}' of {skill.path} share its "
                            f"priority and both constrain {', '.join(both)}: '{name}' never "
                            "acts on them (constrain each coordinate once, or move one task "
                            "into a sub-skill of a concurrency, ordered by priority)",
                            task.where)
                        break
                earlier.append((name, chosen))
