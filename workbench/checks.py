"""Static checks of `workbench check`, beyond resolving every reference.

What can be known without a scene or a run:

- every ``meta.implementation`` names an allowed, importable class;
- every task's coordinates exist in its skill's feature chains, and its
  ``desired`` list has a length the paper's conventions accept; the same for a
  control-error monitor's ``errors``;
- (warning ``W001``) a skill defined in the files given on the command line
  leaves a required parameter undefined, so it cannot run as it is.
"""

from __future__ import annotations

from dataclasses import dataclass

from .errors import Problems, WorkbenchError
from .instantiate import implementation_class
from .model import Library, Parameter, children_of, conventions, walk
from .model.validate import missing_required


@dataclass
class Warning_:
    """A problem that does not stop a load: ``file:line: warning: Wnnn: message``."""

    code: str
    message: str
    where: str | None

    def __str__(self) -> str:
        prefix = f"{self.where}: " if self.where else ""
        return f"{prefix}warning: {self.code}: {self.message}"


def static_problems(lib: Library, ids: list[str]) -> list[WorkbenchError]:
    """Errors in the given top-level parameters that a run would meet."""
    report = Problems()
    for name in ids:
        for _ in walk(lib[name], _checked_children, report):
            pass  # the checks run as each view's children are listed
    return report.items


def _checked_children(view: Parameter) -> list[Parameter]:
    """A view's checks, then its children: a failing check skips the view's subtree."""
    if len(view.meta["implementation"]):
        implementation_class(view)
    if view.is_a("skill"):
        _check_skill(view)
    return children_of(view)


def _check_skill(skill: Parameter) -> None:
    if not conventions.feature_coordinates(skill):
        return
    for task in skill["tasks"]:
        conventions.desired_by_coordinate(skill, task)
    for monitor in skill["monitors"]:
        if "errors" in monitor and "coordinates" in monitor and monitor["errors"].value:
            conventions.errors_by_coordinate(skill, monitor)


def warnings(lib: Library, ids: list[str]) -> list[Warning_]:
    """W001 for every runnable-looking skill (given by the user) missing a required value."""
    out: list[Warning_] = []
    for name in ids:
        view = lib[name]
        if not view.is_a("skill"):
            continue
        for err in missing_required(view):
            out.append(Warning_("W001", f"{err.message}: {name} cannot run as it is",
                                err.where))
    return out
