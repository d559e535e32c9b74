"""Velocity feed-forward (prototype ``velocity_feedforward_controller``).

The desired coordinate velocity is the parameter ``velocity`` (m/s or
rad/s): one value for all the bound coordinates, or one per coordinate in
the order of the task's coordinates that the assignment covers. The control
error is ignored (the task still reports it: desired - actual position).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from workbench.control.controllers import Controller, _BadValue
from workbench.errors import WorkbenchError


class VelocityFeedforwardController(Controller):
    """``v = velocity``, whatever the error."""

    parameters = ("velocity",)

    def __init__(self, velocity: float | Sequence[float] | None = 0.0) -> None:
        values = np.atleast_1d(np.asarray(0.0 if velocity is None else velocity,
                                          dtype=float))
        if values.ndim != 1 or values.size == 0 or not np.all(np.isfinite(values)):
            raise _BadValue("velocity", f"{velocity!r} is not a list of finite numbers")
        self.given = values
        self._velocity = values

    def bind(self, coordinates: Sequence[str], where: str | None = None) -> None:
        super().bind(coordinates, where)
        n = len(self.coordinates)
        if self.given.size == 1:
            self._velocity = np.full(n, self.given[0])
        elif self.given.size == n:
            self._velocity = self.given.copy()
        else:
            raise WorkbenchError(
                f"velocity_feedforward_controller: 'velocity' has {self.given.size} values "
                f"for {n} coordinates ({', '.join(self.coordinates)}); give one value or "
                f"one per coordinate", where)

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        out[:] = self._velocity

    def __repr__(self) -> str:
        return f"VelocityFeedforwardController(velocity={self.given.tolist()})"
