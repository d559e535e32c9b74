"""Base classes of monitors and scripts: the whole interface, documented where declared.

A component is described by its parameter and built from a skill's spec
(`workbench.coordination.skill.ComponentSpec`): its class and the keyword
arguments of its constructor, checked when the spec was built. Everything it
needs at run time reaches it through the skill it serves (``self.skill``)
and the `Cycle` (`workbench.coordination.cycle`).

When the skill's spec is built (before any run, class methods):

- ``specify(param, skill)`` — read the component's parameter, check it and
  its fit to the skill (``skill`` is a `SkillScope`: the skill's parameter,
  coordinates, tasks and the frame names known there), and return the
  constructor's keyword arguments (natives). Raise ``ValueError`` (reported
  as ``path: Class: message`` at the component's file:line) or a
  `WorkbenchError` (`problem`) — never fail later in the loop. The default
  passes the parameter's data as it is;
- ``frames_made(arguments)`` (scripts) — the temporary frames it will make
  when its skill starts, so that the skill's loops, and its sub-skills, may
  use them.

Per run, for the skill that holds it:

- the constructor, with the checked arguments; then ``bind(skill)`` — the
  skill it serves, kept as ``self.skill``;
- ``start(cycle)`` — when the skill starts (scripts start, monitors reset);
- ``check(cycle)`` (monitors) — once per control cycle, after the robot state
  is read and the skill's tasks are evaluated, before the command is sent;
  return the event name, or None;
- ``step(cycle)`` (scripts) — each cycle while the skill runs;
- ``stop(cycle)`` — when the skill stops, for whatever reason.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from ..coordination.events import SUCCEEDED
from ..errors import WorkbenchError
from ..instantiate import natives

if TYPE_CHECKING:
    from ..coordination.cycle import Cycle
    from ..coordination.skill import Skill, SkillScope
    from ..model import Parameter


def problem(param: Parameter, message: str) -> WorkbenchError:
    """A WorkbenchError at a component's element: ``path: message`` at its file:line."""
    return WorkbenchError(f"{param.path}: {message}", param.where)


class Component:
    """Something a skill holds and starts/stops with itself."""

    path: str = ""
    where: str | None = None
    name: str = ""
    """The component's parameter, its file:line and its id (or prototype), set when it is
    built."""

    skill: Skill

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        """The constructor's arguments, checked against the skill (see module doc)."""
        return natives(param)

    def bind(self, skill: Skill) -> None:
        """The skill this component serves."""
        self.skill = skill

    def start(self, cycle: Cycle) -> None:
        """The skill starts."""

    def stop(self, cycle: Cycle) -> None:
        """The skill stops."""

    def error(self, message: str) -> WorkbenchError:
        """A WorkbenchError at this component's element (at run time)."""
        return WorkbenchError(f"{self.path or type(self).__name__}: {message}", self.where)


class Monitor(Component):
    """Watches the skill it serves and raises an event when its condition holds.

    `check` is called once per control cycle, after the robot state is read
    and the skill's tasks are evaluated, before the command is sent. Return
    the event name, or None. An undefined ``event`` means `DEFAULT_EVENT`
    (``succeeded``, unless the class says otherwise).
    """

    DEFAULT_EVENT: ClassVar[str] = SUCCEEDED
    """The event raised when the parameter leaves ``event`` undefined."""

    def __init__(self, event: str | None = None, **extra: Any) -> None:
        self.event = event or self.DEFAULT_EVENT

    @classmethod
    def events(cls, values: Mapping[str, Any]) -> list[str]:
        """The events a monitor of this class can raise, read from its parameter's
        plain values by member id (undefined ones absent or None) without building it:
        what the static checks and the statechart diagram show. The default: its
        ``event`` (undefined: `DEFAULT_EVENT`) and every other ``*_event`` given; a
        class raising events otherwise says so here. In that order, each once."""
        found = [values.get("event") or cls.DEFAULT_EVENT]
        for key, value in values.items():
            if key.endswith("_event") and isinstance(value, str) and value \
                    and value not in found:
                found.append(value)
        return found

    def check(self, cycle: Cycle) -> str | None:
        raise NotImplementedError


class Script(Component):
    """A supporting function: `start` when its skill starts, `stop` when it stops.

    A script may also take part in each cycle (`step`), e.g. to wait for a
    gripper; `busy` tells the skill it is not done yet.
    """

    @classmethod
    def frames_made(cls, arguments: dict[str, Any]) -> tuple[str, ...]:
        """Temporary frames this script makes at start (see module doc)."""
        return ()

    def step(self, cycle: Cycle) -> None:
        """Called each cycle while the skill runs."""

    @property
    def busy(self) -> bool:
        return False
