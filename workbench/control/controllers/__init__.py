"""Controllers: the desired velocity of each coordinate a task assigns them.

Each controller is a prototype in the library (``skills/core/task.xml``:
``position_controller``; ``skills/core/controllers.xml``:
``velocity_feedforward_controller``, ``force_controller``) whose
``meta.implementation`` names a class here:

- `PositionController` (position.py): ``v = clip(gain * e, max_velocity)``;
- `VelocityFeedforwardController` (velocity.py): ``v = velocity``;
- `ForceController` (force.py): admittance, ``v = clip(gain * deadband(e_f),
  max_velocity)`` with ``e_f`` the force error.

The interface, called by `workbench.control.task.Task`:

- `bind(coordinates, where)` -- once, when a task takes the controller for
  these coordinates (in the task's order): check per-coordinate parameters
  (a list as long as the coordinates, a force-controllable coordinate) and
  preallocate. Raise `WorkbenchError` at `where` (the assignment's place).
- `velocity(error, dt, out)` -- every cycle: `error` is desired - actual of
  the bound coordinates (position units: m, rad; for a controller whose
  `quantity` is ``"force"``: N and Nm, desired force - measured force);
  write the desired coordinate velocities (m/s, rad/s) into `out`.

A controller is built from its parameter by `from_parameter` (what
`workbench.instantiate.instantiate` calls), which reports a bad value at the
file:line of the value that is wrong.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np

from workbench.errors import WorkbenchError


class Controller:
    """Maps the control error of its coordinates to desired coordinate velocities."""

    quantity: ClassVar[str] = "position"
    """What `velocity` gets as error: ``"position"`` or ``"force"`` (see module doc)."""

    parameters: ClassVar[tuple[str, ...]] = ()
    """Constructor arguments read from the controller's parameter."""

    coordinates: tuple[str, ...] = ()

    @classmethod
    def from_parameter(cls, param: Any, **context: Any) -> Controller:
        """The controller a parameter describes; a bad value is reported at its place."""
        kwargs = {}
        for name in cls.parameters:
            if name in param:
                kwargs[name] = param[name].value
        try:
            return cls(**kwargs)
        except _BadValue as err:
            child = param[err.name] if err.name in param else param
            raise WorkbenchError(f"{child.path}: {err.message}", child.where) from None

    def bind(self, coordinates: Sequence[str], where: str | None = None) -> None:
        """Take these coordinates (see module doc)."""
        self.coordinates = tuple(coordinates)

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        """Write the desired velocities of the bound coordinates into `out`."""
        raise NotImplementedError


class _BadValue(ValueError):
    """A constructor argument out of range; `from_parameter` adds the place."""

    def __init__(self, name: str, message: str) -> None:
        super().__init__(f"{name}: {message}")
        self.name = name
        self.message = message


def non_negative(name: str, value: float | None, default: float | None = None) -> float:
    """`value` as a float >= 0 (a finite number), else `_BadValue` naming `name`."""
    if value is None:
        if default is None:
            raise _BadValue(name, "is undefined")
        value = default
    value = float(value)
    if not np.isfinite(value) or value < 0.0:
        raise _BadValue(name, f"{value} must be a finite number >= 0")
    return value


def positive(name: str, value: float | None, default: float | None = None) -> float:
    """`value` as a float > 0 (inf allowed: no bound), else `_BadValue`."""
    if value is None:
        if default is None:
            raise _BadValue(name, "is undefined")
        value = default
    value = float(value)
    if np.isnan(value) or value <= 0.0:
        raise _BadValue(name, f"{value} must be > 0")
    return value


from workbench.control.controllers.force import ForceController  # noqa: E402
from workbench.control.controllers.position import PositionController  # noqa: E402
from workbench.control.controllers.velocity import VelocityFeedforwardController  # noqa: E402

__all__ = ["Controller", "ForceController", "PositionController",
           "VelocityFeedforwardController"]
