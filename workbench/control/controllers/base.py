"""The interface of controllers, called by `workbench.control.task.Task`.

- `check(**given)` (class method) -- the constructor's arguments, checked
  (finite, in range) and completed with defaults; raise `BadValue` naming the
  argument. The constructor calls it (a controller built in Python is
  checked too), and so does `specify`, without building anything.
- `check_coordinates(arguments, coordinates, where)` (class method) -- check
  per-coordinate parameters against the coordinates a task assigns (a list
  as long as the coordinates, a force-controllable coordinate); raise
  `WorkbenchError` at `where` (the assignment's place).
- `specify(param, coordinates, where)` (class method) -- when a skill's spec
  is built: both checks, a bad value reported at the file:line of the value
  that is wrong; returns the arguments kept in the spec (`ControllerSpec`).
- `bind(coordinates, where)` -- once, when a task takes the controller for
  these coordinates (in the task's order): check them (`check_coordinates`)
  and preallocate.
- `velocity(error, dt, out)` -- every cycle: `error` is desired - actual of
  the bound coordinates (position units: m, rad; for a controller whose
  `quantity` is ``"force"``: N and Nm, desired force - measured force);
  write the desired coordinate velocities (m/s, rad/s) into `out`.

`from_parameter` (what `workbench.instantiate.instantiate` calls) builds a
controller from its parameter alone.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ...errors import WorkbenchError

if TYPE_CHECKING:
    from ...instantiate import Implementation
    from ...model import Parameter


@dataclass(frozen=True)
class ControllerSpec:
    """A controller as a skill's spec holds it: its class, checked arguments, and
    the task coordinates it is assigned."""

    implementation: Implementation
    arguments: dict[str, Any]
    coordinates: tuple[str, ...]
    path: str
    where: str | None

    def build(self) -> Controller:
        """The controller, bound to its coordinates."""
        controller = self.implementation.load()(**self.arguments)
        controller.bind(self.coordinates, self.where)
        return controller


class Controller:
    """Maps the control error of its coordinates to desired coordinate velocities."""

    quantity: ClassVar[str] = "position"
    """What `velocity` gets as error: ``"position"`` or ``"force"`` (see module doc)."""

    parameters: ClassVar[tuple[str, ...]] = ()
    """Constructor arguments read from the controller's parameter."""

    coordinates: tuple[str, ...] = ()

    arguments: dict[str, Any] = {}  # noqa: RUF012 - read only; each instance sets its own
    """The checked constructor arguments (`check`), for `bind`."""

    @classmethod
    def check(cls, **given: Any) -> dict[str, Any]:
        """The constructor's arguments, checked and completed (see module doc)."""
        return given

    @classmethod
    def check_coordinates(cls, arguments: dict[str, Any], coordinates: Sequence[str],
                          where: str | None = None) -> None:
        """Check the arguments against the assigned coordinates (see module doc)."""

    @classmethod
    def specify(cls, param: Parameter, coordinates: Sequence[str],
                where: str | None = None) -> dict[str, Any]:
        """The checked arguments a parameter gives, for these coordinates."""
        arguments = cls._checked(param)
        cls.check_coordinates(arguments, coordinates, where)
        return arguments

    @classmethod
    def from_parameter(cls, param: Parameter, **context: Any) -> Controller:
        """The controller a parameter describes; a bad value is reported at its place."""
        return cls(**cls._checked(param))

    @classmethod
    def _checked(cls, param: Parameter) -> dict[str, Any]:
        given = {name: param[name].value for name in cls.parameters if name in param}
        try:
            return cls.check(**given)
        except BadValue as err:
            child = param[err.name] if err.name in param else param
            raise WorkbenchError(f"{child.path}: {err.message}", child.where) from None

    def bind(self, coordinates: Sequence[str], where: str | None = None) -> None:
        """Take these coordinates (see module doc)."""
        self.check_coordinates(self.arguments, coordinates, where)
        self.coordinates = tuple(coordinates)

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        """Write the desired velocities of the bound coordinates into `out`."""
        raise NotImplementedError

    @classmethod
    def joined(cls, groups: Sequence[tuple[slice | np.ndarray, Controller]], size: int
               ) -> Callable[[np.ndarray, float, np.ndarray], None] | None:
        """One ``velocity(error, dt, out)`` over all `size` rows of a task for several
        controllers of this class (each with its task rows, together covering every row
        once) that gives each row what its own controller would, or None (then each
        controller is called on its rows). A task asks once, when it is built."""
        return None


class BadValue(ValueError):
    """A constructor argument out of range, named; `specify` adds the place."""

    def __init__(self, name: str, message: str) -> None:
        super().__init__(f"{name}: {message}")
        self.name = name
        self.message = message


def non_negative(name: str, value: float | None, default: float | None = None) -> float:
    """`value` as a float >= 0 (a finite number), else `BadValue` naming `name`."""
    if value is None:
        if default is None:
            raise BadValue(name, "is undefined")
        value = default
    value = float(value)
    if not np.isfinite(value) or value < 0.0:
        raise BadValue(name, f"{value} must be a finite number >= 0")
    return value


def positive(name: str, value: float | None, default: float | None = None) -> float:
    """`value` as a float > 0 (inf allowed: no bound), else `BadValue`."""
    if value is None:
        if default is None:
            raise BadValue(name, "is undefined")
        value = default
    value = float(value)
    if np.isnan(value) or value <= 0.0:
        raise BadValue(name, f"{value} must be > 0")
    return value
