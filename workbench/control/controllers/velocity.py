"""Velocity feed-forward (prototype ``velocity_feedforward_controller``).

The desired coordinate velocity is the parameter ``velocity`` (m/s or
rad/s): one value for all the bound coordinates, or one per coordinate in
the order of the task's coordinates that the assignment covers. The control
error is ignored (the task still reports it: desired - actual position).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ...errors import WorkbenchError
from .base import BadValue, Controller


class VelocityFeedforwardController(Controller):
    """``v = velocity``, whatever the error."""

    parameters = ("velocity",)

    @classmethod
    def check(cls, velocity: float | Sequence[float] | None = 0.0) -> dict[str, Any]:
        values = np.atleast_1d(np.asarray(0.0 if velocity is None else velocity,
                                          dtype=float))
        if values.ndim != 1 or values.size == 0 or not np.all(np.isfinite(values)):
            raise BadValue("velocity", f"{velocity!r} is not a list of finite numbers")
        return {"velocity": values.tolist()}

    @classmethod
    def check_coordinates(cls, arguments: dict[str, Any], coordinates: Sequence[str],
                          where: str | None = None) -> None:
        given, n = len(arguments["velocity"]), len(coordinates)
        if given not in (1, n):
            raise WorkbenchError(
                f"velocity_feedforward_controller: 'velocity' has {given} values "
                f"for {n} coordinates ({', '.join(coordinates)}); give one value or "
                f"one per coordinate", where)

    def __init__(self, velocity: float | Sequence[float] | None = 0.0) -> None:
        self.arguments = self.check(velocity=velocity)
        self.given = np.asarray(self.arguments["velocity"])
        self._velocity = self.given

    def bind(self, coordinates: Sequence[str], where: str | None = None) -> None:
        super().bind(coordinates, where)
        n = len(self.coordinates)
        self._velocity = (np.full(n, self.given[0]) if self.given.size == 1
                          else self.given.copy())

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        out[:] = self._velocity

    def __repr__(self) -> str:
        return f"VelocityFeedforwardController(velocity={self.given.tolist()})"
