"""Components for the fault tests (tests/test_faults.py): a monitor and a script whose
code raises mid-run, a controller that goes NaN after a while, and a script that
holds a digital output on while its skill runs (its stop resets it)."""

from __future__ import annotations

from typing import Any

import numpy as np

from workbench.components.base import Monitor, Script
from workbench.control.controllers.position import PositionController


class RaisingMonitor(Monitor):
    """Checks nothing until `at` s of the run, then raises (a user's bug)."""

    def __init__(self, at: float = 0.0, event: str | None = None, **extra: Any) -> None:
        super().__init__(event)
        self.at = float(at)

    def check(self, cycle: Any) -> str | None:
        if cycle.time >= self.at - 1e-9:
            raise ZeroDivisionError(f"the user's monitor divided by zero at {cycle.time:.3f} s")
        return None


class RaisingScript(Script):
    """Steps quietly until `at` s of the run, then raises (a user's bug)."""

    def __init__(self, at: float = 0.0, **extra: Any) -> None:
        self.at = float(at)

    def step(self, cycle: Any) -> None:
        if cycle.time >= self.at - 1e-9:
            raise KeyError("gizmo")


class OutputWhileRunning(Script):
    """Output `output` on while the skill runs, off when it stops (however it stops)."""

    def __init__(self, output: str = "lamp", **extra: Any) -> None:
        self.output = str(output)

    def start(self, cycle: Any) -> None:
        cycle.robot.set_output(self.output, True)

    def stop(self, cycle: Any) -> None:
        cycle.robot.set_output(self.output, False)


class LateNanController(PositionController):
    """A position controller whose output turns NaN after `AFTER` cycles (calls)."""

    AFTER = 50

    def __init__(self, gain: float | None = 5.0, max_velocity: float | None = 0.25) -> None:
        super().__init__(gain, max_velocity)
        self.calls = 0

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        self.calls += 1
        if self.calls > self.AFTER:
            out[:] = np.nan
        else:
            super().velocity(error, dt, out)
