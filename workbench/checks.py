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
from .model import Library, Parameter, conventions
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
        stack: list[Parameter] = [lib[name]]
        while stack:
            v = stack.pop()
            try:
                if v.is_reference:
                    continue
                if len(v.meta["implementation"]):
                    implementation_class(v)
                if v.is_a("skill"):
                    _check_skill(v)
                if v.kind in ("dictionary", "list", "nested"):
                    stack.extend(reversed(list(v)))
            except WorkbenchError as err:
                report.add(err)
    return report.items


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
