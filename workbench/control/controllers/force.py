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

import numpy as np

from workbench.control.controllers import Controller, non_negative, positive
from workbench.errors import WorkbenchError

WRENCH_COMPONENT = {"x": 0, "y": 1, "z": 2, "roll": 3, "pitch": 4, "yaw": 5}
"""Which component of ``[fx, fy, fz, tx, ty, tz]`` pairs with a coordinate."""


def wrench_component(coordinate: str) -> int | None:
    """Index of the wrench component pairing with `coordinate` (``ch.x`` too)."""
    return WRENCH_COMPONENT.get(coordinate.rsplit(".", 1)[-1])


class ForceController(Controller):
    """Admittance: desired velocity from the force error."""

    quantity = "force"
    parameters = ("gain", "deadband", "max_velocity")

    def __init__(self, gain: float | None = 0.002, deadband: float | None = 0.0,
                 max_velocity: float | None = 0.05) -> None:
        self.gain = non_negative("gain", gain, 0.002)
        self.deadband = non_negative("deadband", deadband, 0.0)
        self.max_velocity = positive("max_velocity", max_velocity, 0.05)

    def bind(self, coordinates: Sequence[str], where: str | None = None) -> None:
        super().bind(coordinates, where)
        bad = [c for c in self.coordinates if wrench_component(c) is None]
        if bad:
            raise WorkbenchError(
                f"force_controller: coordinate '{bad[0]}' pairs with no wrench component "
                "(force control pairs x-fx, y-fy, z-fz, roll-tx, pitch-ty, yaw-tz)", where)

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        np.abs(error, out=out)
        out -= self.deadband
        np.maximum(out, 0.0, out=out)
        out *= np.sign(error)
        out *= self.gain
        np.clip(out, -self.max_velocity, self.max_velocity, out=out)

    def __repr__(self) -> str:
        return (f"ForceController(gain={self.gain}, deadband={self.deadband}, "
                f"max_velocity={self.max_velocity})")
