"""Base classes of monitors and scripts: the whole interface, documented where declared.

Components are built by `workbench.instantiate` from their parameter's data,
given as native keyword arguments; `instantiate` then sets ``param`` (the live
parameter) so a component can name its file:line in errors. Everything a
component needs at run time reaches it through the `Cycle` (see
`workbench.coordination.cycle`).

Lifecycle, per skill that holds the component:

- ``bind(skill)`` — once, when the skill is built (before any run): check the
  arguments against the skill (coordinates exist, lengths match) and raise a
  `WorkbenchError` at ``self.param.where`` — never fail later in the loop;
- ``start(cycle)`` — when the skill starts (scripts start, monitors reset);
- ``check(cycle)`` (monitors) — once per control cycle, after the robot state
  is read and the tasks are evaluated, before the command is sent; return the
  event name, or None;
- ``stop(cycle)`` — when the skill stops, for whatever reason.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ..errors import WorkbenchError

if TYPE_CHECKING:
    from ..coordination.cycle import Cycle
    from ..coordination.skill import Skill
    from ..model import Parameter


class Component:
    """Something a skill holds and starts/stops with itself."""

    param: Parameter | None = None

    def bind(self, skill: Skill) -> None:
        """Check the arguments against the skill that holds this component."""

    def start(self, cycle: Cycle) -> None:
        """The skill starts."""

    def stop(self, cycle: Cycle) -> None:
        """The skill stops."""

    def error(self, message: str) -> WorkbenchError:
        """A WorkbenchError at this component's element."""
        where = self.param.where if self.param is not None else None
        path = self.param.path if self.param is not None else type(self).__name__
        return WorkbenchError(f"{path}: {message}", where)

    def frames(self) -> list[str]:
        """Temporary frames this component creates at start (scripts), for checks at build."""
        return []


class Monitor(Component):
    """Watches the running skill and raises an event when its condition holds.

    `check` is called once per control cycle, after the robot state is read
    and before the command is sent. Return the event name, or None.
    An undefined ``event`` means ``succeeded``.
    """

    def __init__(self, event: str | None = None, **extra: Any) -> None:
        self.event = event or "succeeded"

    def check(self, cycle: Cycle) -> str | None:
        raise NotImplementedError


class Script(Component):
    """A supporting function: `start` when its skill starts, `stop` when it stops.

    A script may also take part in each cycle (`step`), e.g. to wait for a
    gripper; `busy` tells the skill it is not done yet.
    """

    def step(self, cycle: Cycle) -> None:
        """Called each cycle while the skill runs."""

    @property
    def busy(self) -> bool:
        return False
