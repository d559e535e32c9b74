"""Admittance force control (prototype ``force_controller``).

The desired value of a force-controlled coordinate is a force (N) or torque
(Nm); the measured one is the component of the wrench at the loop's feature
frame (`KinematicLoop.wrench`: origin at the tool, axes of the target) that
pairs with the coordinate: x-fx, y-fy, z-fz, roll-tx, pitch-ty, yaw-tz.

``e_f = desired - measured``; inside ``deadband`` it counts as zero, outside
the deadband is subtracted (no jump at its edge):
``v = clip(gain * sign(e_f) * max(|e_f| - deadband, 0), max_velocity)``.

Sign convention, the sensor's: MuJoCo's force/torque sensor reads the wrench
that the robot side exerts on the tool side, so a tool pressing down on a
table reads a *downward* force (fz < 0 in a target frame with z up). That is
the force the robot applies to the environment through the tool (after
taring), so moving along a direction raises the reading along it, and a
positive gain is stable: to press down with 10 N on a z-up target, the
desired fz is -10. Against a surface of stiffness k the loop's rate is
``gain * k`` (1/s); it settles without overshoot when ``gain * k * dt < 1``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ...errors import WorkbenchError
from ...kinematics.loop import PAIRED_COORDINATES
from .base import Controller, non_negative, positive


def wrench_component(coordinate: str) -> int | None:
    """Index in ``[fx, fy, fz, tx, ty, tz]`` of the component pairing with `coordinate`
    (``ch.x`` too), or None (`workbench.kinematics.loop.PAIRED_COORDINATES`)."""
    name = coordinate.rsplit(".", 1)[-1]
    return PAIRED_COORDINATES.index(name) if name in PAIRED_COORDINATES else None


class ForceController(Controller):
    """Admittance: desired velocity from the force error."""

    quantity = "force"
    parameters = ("gain", "deadband", "max_velocity")

    @classmethod
    def check(cls, gain: float | None = 0.002, deadband: float | None = 0.0,
              max_velocity: float | None = 0.05) -> dict[str, Any]:
        return {"gain": non_negative("gain", gain, 0.002),
                "deadband": non_negative("deadband", deadband, 0.0),
                "max_velocity": positive("max_velocity", max_velocity, 0.05)}

    @classmethod
    def check_coordinates(cls, arguments: dict[str, Any], coordinates: Sequence[str],
                          where: str | None = None) -> None:
        bad = [c for c in coordinates if wrench_component(c) is None]
        if bad:
            raise WorkbenchError(
                f"force_controller: coordinate '{bad[0]}' pairs with no wrench component "
                "(force control pairs x-fx, y-fy, z-fz, roll-tx, pitch-ty, yaw-tz)", where)

    def __init__(self, gain: float | None = 0.002, deadband: float | None = 0.0,
                 max_velocity: float | None = 0.05) -> None:
        self.arguments = self.check(gain=gain, deadband=deadband, max_velocity=max_velocity)
        self.gain = self.arguments["gain"]
        self.deadband = self.arguments["deadband"]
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
        if self.deadband == 0.0:  # sign(e) * max(|e| - 0, 0) is e itself, exactly
            np.multiply(error, operands[1], out=out)
        else:
            np.abs(error, out=out)
            out -= self.deadband
            np.maximum(out, 0.0, out=out)
            out *= np.sign(error)
            out *= operands[1]
        np.maximum(out, operands[2], out=out)  # np.clip, without its wrapper
        np.minimum(out, operands[3], out=out)

    def __repr__(self) -> str:
        return (f"ForceController(gain={self.gain}, deadband={self.deadband}, "
                f"max_velocity={self.max_velocity})")
