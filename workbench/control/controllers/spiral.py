"""Spiral search (prototype ``spiral_controller``, skills/library/assembly.xml).

Two coordinates (``x, y`` of a plane) follow an Archimedean spiral around
their desired point ``c``, outward, counter-clockwise: ``r = b θ`` with
``b = pitch / 2 pi``, so that every point within the spiral's radius lies
within ``pitch / 2`` of the path. The path point ``p_d(θ)`` moves along the
spiral at the path speed ``speed`` (m/s); the desired velocity is the path's
velocity plus ``gain`` times the distance to the path point:

    v = speed * t(θ) + gain * (p_d(θ) - p),   dθ = speed dt / |dp_d/dθ|

with ``t`` the unit tangent and ``p = c - error`` the coordinates now. A
velocity field alone (the tangent at ``p``, no path point) was tried first:
the robot's response lag (about 25 ms here) made it spiral out 1.7 times too
fast, leaving gaps a peg stepped over; tracking a path point keeps the
spiral's shape and only delays it.

The pull back onto the path is at most ``speed``: a part held back at an
edge is pulled sideways as the path point goes round, not pushed ever harder
into the edge (a path that waited for it jammed pegs against the hole's
wall). The path starts again from the centre whenever the coordinates stand
at ``c`` (within 1e-7 m): a skill that starts again measures from where the
tool is then (its target a copy of the tool frame), so its spiral starts
again too.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ...errors import WorkbenchError
from .base import BadValue, Controller, non_negative, positive

_AT_CENTRE = 1e-7   # m: the coordinates stand at the centre (a skill started again)


class SpiralController(Controller):
    """An outward Archimedean spiral on two coordinates, tracked at constant path speed."""

    parameters = ("pitch", "speed", "gain")

    @classmethod
    def check(cls, pitch: float | None = 0.0004, speed: float | None = 0.005,
              gain: float | None = 10.0) -> dict[str, Any]:
        checked = {"pitch": positive("pitch", pitch, 0.0004),
                   "speed": positive("speed", speed, 0.005),
                   "gain": non_negative("gain", gain, 10.0)}
        for name in ("pitch", "speed"):
            if not math.isfinite(checked[name]):
                raise BadValue(name, f"{checked[name]} must be finite")
        return checked

    @classmethod
    def check_coordinates(cls, arguments: dict[str, Any], coordinates: Sequence[str],
                          where: str | None = None) -> None:
        if len(coordinates) != 2:
            raise WorkbenchError(
                f"spiral_controller: drives two coordinates (a plane, e.g. x, y), not "
                f"{len(coordinates)} ({', '.join(coordinates)})", where)

    def __init__(self, pitch: float | None = 0.0004, speed: float | None = 0.005,
                 gain: float | None = 10.0) -> None:
        self.arguments = self.check(pitch=pitch, speed=speed, gain=gain)
        self.pitch = self.arguments["pitch"]
        self.speed = self.arguments["speed"]
        self.gain = self.arguments["gain"]
        self._b = self.pitch / (2.0 * math.pi)
        self.theta = 0.0
        """The path's angle (rad): the path point is at radius ``b θ``."""

    def path_point(self) -> tuple[float, float]:
        """The path point relative to the centre (m)."""
        r = self._b * self.theta
        return r * math.cos(self.theta), r * math.sin(self.theta)

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        px, py = -float(error[0]), -float(error[1])   # relative to the centre
        if px * px + py * py < _AT_CENTRE * _AT_CENTRE:
            self.theta = 0.0
        b, theta = self._b, self.theta
        theta += self.speed * dt / (b * math.sqrt(1.0 + theta * theta))
        self.theta = theta
        dx, dy = self.path_point()
        c, s = math.cos(theta), math.sin(theta)
        tx, ty = c - theta * s, s + theta * c        # dp_d/dθ / b
        scale = self.speed / math.hypot(tx, ty)
        ex, ey = self.gain * (dx - px), self.gain * (dy - py)
        pull = math.hypot(ex, ey)
        if pull > self.speed:   # held back: pulled at most at the path speed
            ex, ey = ex * self.speed / pull, ey * self.speed / pull
        out[0] = tx * scale + ex
        out[1] = ty * scale + ey

    def __repr__(self) -> str:
        return (f"SpiralController(pitch={self.pitch}, speed={self.speed}, "
                f"gain={self.gain})")
