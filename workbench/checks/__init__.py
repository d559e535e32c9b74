"""Static checks of `workbench check`, beyond resolving every reference.

Errors (`static_problems`), for everything loaded: every ``meta.implementation``
names an allowed, importable class; every task's coordinates exist in its
skill's feature chains, and its ``desired`` list has a length the paper's
conventions accept; the same for a control-error monitor's ``errors``.

Warnings (`warnings`), only for the top-level parameters of the files named
on the command line, each ``file:line: warning: Wnnn: message`` at the
offending element; one module a check, its definition in its docstring and
in ``workbench check --explain CODE`` (`codes`):

- W001 a required parameter undefined (not for templates: a skill used as a
  prototype, or one of the library's core and skill library);
- W002 a skill that can never end (`ending`, on `events`' reading of the
  coordination rules);
- W003 an event no transition handles where the statechart expects an
  outcome, W004 a transition that can never fire (`transitions`);
- W005 two tasks at the same priority on one coordinate (`priorities`);
- W006 a frame the ``--scene`` does not have (`frames`);
- W007 a controller without gains (`gains`);
- W008 a parameter defined and never referenced (`unread`);
- W009 a csv whose length does not match its coordinates (`lengths`);
- W010 a task coordinate no controller covers (`coverage`).

The checks read parameters only (no spec is built, nothing runs): the whole
shipped library checks in a fraction of a second.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator

from ..errors import Problems, WorkbenchError
from ..instantiate import implementation_class
from ..model import Library, Parameter, children_of, conventions, walk
from . import coverage, ending, frames, gains, lengths, priorities, transitions, unread
from .codes import CODES, explain
from .context import Context, Warning_

__all__ = ["CODES", "Warning_", "explain", "static_problems", "warnings"]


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


def warnings(lib: Library, ids: list[str], scene: str | None = None) -> list[Warning_]:
    """Every warning (W001-W010) about the top-level parameters `ids`, in code order;
    the frames (W006) only when a `scene` is given. A warning at one place is given once
    (a template and its clone, both checked, share the template's lines)."""
    ctx = Context(lib, ids, scene)
    found: list[Warning_] = []
    seen: set[tuple[str, str | None, str]] = set()
    for check in _CHECKS:
        for w in check(ctx):
            key = (w.code, w.where, w.message if w.where is None else "")
            if key not in seen:
                seen.add(key)
                found.append(w)
    return found


def _required(ctx: Context) -> Iterator[Warning_]:
    """W001 for every skill given missing a required value, but for templates."""
    for view in ctx.skills():
        if ctx.template(str(view.id)):
            continue
        for err in ctx.missing(view):
            yield Warning_("W001", f"{err.message}: {view.id} cannot run as it is", err.where)


_CHECKS: tuple[Callable[[Context], Iterable[Warning_]], ...] = (
    _required, ending.check, transitions.unhandled, transitions.never_fire, priorities.check,
    frames.check, gains.check, unread.check, lengths.check, coverage.check)
