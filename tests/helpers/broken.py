"""A user's controller with a bug (it returns NaN), to test that a solver failure ends
the skill with ``error`` and stops the robot in the same cycle."""

from __future__ import annotations

import numpy as np

from workbench.control.controllers.position import PositionController


class NanController(PositionController):
    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        out[:] = np.nan


class FailingScript:
    """A user's script whose start raises (a bug), for the runner's clean-up test."""

    param = None

    def bind(self, skill) -> None:  # noqa: ANN001
        pass

    def frames(self) -> list[str]:
        return []

    def start(self, cycle) -> None:  # noqa: ANN001
        raise RuntimeError("the gizmo is not connected")

    def step(self, cycle) -> None:  # noqa: ANN001
        pass

    def stop(self, cycle) -> None:  # noqa: ANN001
        pass
