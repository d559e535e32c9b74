"""A user's controller with a bug (it returns NaN), to test that a solver failure ends
the skill with ``error`` and stops the robot in the same cycle."""

from __future__ import annotations

import numpy as np

from workbench.control.controllers.position import PositionController


class NanController(PositionController):
    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        out[:] = np.nan
