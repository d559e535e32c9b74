"""Proportional position control (prototype ``position_controller``).

``v = clip(gain * e, -max_velocity, max_velocity)`` per coordinate, with
``e = desired - actual``. Closed through an exact velocity interface this is
first-order: ``e(t) = e0 exp(-gain t)`` while unsaturated (sampled at dt:
``e_n = e0 (1 - gain dt)^n``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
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

    @classmethod
    def joined(cls, groups: Sequence[tuple[slice | np.ndarray, Controller]], size: int
               ) -> Callable[[np.ndarray, float, np.ndarray], None] | None:
        # a task's position and orientation controllers in one call: the same product
        # and bounds per row, three ufuncs over all rows instead of three per controller
        if cls is not PositionController or any("velocity" in vars(c) for _, c in groups):
            return None  # a subclass or a replaced method: its own calls
        covered = np.zeros(size, dtype=int)
        for rows, _controller in groups:
            covered[rows] += 1
        if not np.all(covered == 1):
            return None
        return _Joined(groups, size)

    def __repr__(self) -> str:
        return f"PositionController(gain={self.gain}, max_velocity={self.max_velocity})"


class _Joined:
    """Position controllers of one task as one `velocity` over all its rows.

    Each row's gain and bounds are its controller's, read again when a controller's
    `gain` or `max_velocity` changes (as `PositionController.velocity` does)."""

    __slots__ = ("_gain", "_high", "_low", "_seen")

    def __init__(self, groups: Sequence[tuple[slice | np.ndarray, Controller]],
                 size: int) -> None:
        self._gain, self._low, self._high = np.empty(size), np.empty(size), np.empty(size)
        self._seen: list[tuple[Any, Any, Any, slice | np.ndarray]] = [
            (controller, None, None, rows) for rows, controller in groups]

    def __call__(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        for controller, gain, bound, _rows in self._seen:
            if controller.gain != gain or controller.max_velocity != bound:
                self._refresh()
                break
        np.multiply(error, self._gain, out=out)
        np.maximum(out, self._low, out=out)
        np.minimum(out, self._high, out=out)

    def _refresh(self) -> None:
        seen = []
        for controller, _gain, _bound, rows in self._seen:
            gain, bound = controller.gain, controller.max_velocity
            self._gain[rows] = gain  # as np.full(n, gain): the float, unchanged
            self._low[rows] = -bound
            self._high[rows] = bound
            seen.append((controller, gain, bound, rows))
        self._seen = seen
