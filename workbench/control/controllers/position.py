"""Proportional position control (prototype ``position_controller``).

``v = clip(gain * e, -max_velocity, max_velocity)`` per coordinate, with
``e = desired - actual``. Closed through an exact velocity interface this is
first-order: ``e(t) = e0 exp(-gain t)`` while unsaturated (sampled at dt:
``e_n = e0 (1 - gain dt)^n``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .base import Controller, non_negative, positive


class PositionController(Controller):
    """``v = clip(gain * error, max_velocity)``."""

    parameters = ("gain", "max_velocity")

    @classmethod
    def check(cls, gain: float | None = 5.0, max_velocity: float | None = 0.25
              ) -> dict[str, Any]:
        return {"gain": non_negative("gain", gain, 5.0),
                "max_velocity": positive("max_velocity", max_velocity, 0.25)}

    def __init__(self, gain: float | None = 5.0, max_velocity: float | None = 0.25) -> None:
        self.arguments = self.check(gain=gain, max_velocity=max_velocity)
        self.gain = self.arguments["gain"]
        self.max_velocity = self.arguments["max_velocity"]

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        np.multiply(error, self.gain, out=out)
        # np.clip's Python wrapper costs ~4x these two ufuncs (the same values)
        np.maximum(out, -self.max_velocity, out=out)
        np.minimum(out, self.max_velocity, out=out)

    def __repr__(self) -> str:
        return f"PositionController(gain={self.gain}, max_velocity={self.max_velocity})"
