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
        self._operands: tuple[Any, ...] = (None,)

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        # gain and bounds as arrays (a ufunc converts a scalar operand every call), made
        # again when the gain, the bound or the size changes
        key = (self.gain, self.max_velocity, out.shape)
        operands = self._operands
        if operands[0] != key:
            operands = self._operands = (key, np.full(out.shape, self.gain),
                                         np.full(out.shape, -self.max_velocity),
                                         np.full(out.shape, self.max_velocity))
        np.multiply(error, operands[1], out=out)
        # np.clip's Python wrapper costs ~4x these two ufuncs (the same values)
        np.maximum(out, operands[2], out=out)
        np.minimum(out, operands[3], out=out)

    def __repr__(self) -> str:
        return f"PositionController(gain={self.gain}, max_velocity={self.max_velocity})"
