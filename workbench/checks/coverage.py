"""W010: a task coordinate that no controller covers.

A task of a skill given (not a template) selects coordinates (its
``coordinates``, or all its skill's feature coordinates) that none of its
``controller_assignments`` lists: the run refuses the skill when it starts
("coordinate 'roll' has no controller"). The paper's Listing 6 is such a skill
as printed: its orientation controller is elided ("... controller for
orientation"). Bound tasks have no controllers and are not concerned; a task
whose coordinates are not known (an unresolved reference, an unknown
coordinate) is the strict check's error, not this warning.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import WorkbenchError
from ..model import Parameter, conventions
from .context import Context, Warning_


def _uncovered(skill: Parameter, task: Parameter) -> list[str]:
    try:
        chosen = conventions.selected(skill, task["coordinates"])
    except WorkbenchError:
        return []
    covered: set[str] = set()
    for assignment in task["controller_assignments"]:
        listed = assignment["coordinates"].value if "coordinates" in assignment else None
        covered.update(chosen if listed is None else listed)
    return [c for c in chosen if c not in covered]


def check(ctx: Context) -> Iterator[Warning_]:
    """One warning a task definition, naming every skill given that cannot run for it."""
    found: dict[str | None, tuple[str, list[str], list[str]]] = {}
    for top in ctx.skills():
        if ctx.template(str(top.id)):
            continue
        for skill in ctx.skill_tree(top):
            for task in skill["tasks"]:
                if not task.is_a("task") or task.is_a("bound_task"):
                    continue
                missing = _uncovered(skill, task)
                if not missing:
                    continue
                _, known, tops = found.setdefault(task.where, (str(task.id), [], []))
                known.extend(c for c in missing if c not in known)
                if str(top.id) not in tops:
                    tops.append(str(top.id))
    for where, (name, missing, tops) in found.items():
        yield Warning_("W010", f"task '{name}': coordinates {', '.join(missing)} have no "
                       f"controller (no controller_assignment lists them): {', '.join(tops)} "
                       "cannot run as it is", where)
