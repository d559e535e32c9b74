"""Bounds: coordinates kept inside ``[lower, upper]``, inequality rows at a priority level.

A `BoundTask` (the DSL's ``bound_task``) asks, each cycle, for its rows
``J q̇`` to lie within the velocity damper

    [min((lower - x)·gain, max_velocity), max((upper - x)·gain, -max_velocity)]

(an infinite side stays unbounded; outside its interval a coordinate heads back
at most at `max_velocity`, inside only the damper binds). Integrated over a period ``dt`` with
``gain·dt <= 1`` the coordinate cannot cross a bound it starts inside: it
slows down as it nears one. At its level of the strict-priority stack
(`workbench.control.stack`, hierarchical method) the rows are two-sided
inequalities: a lower level moves freely inside the interval and is stopped at
its edge; a higher level that pulls the coordinate out wins, and the bound's
level is then reported sacrificed (``reason="priority"``). Inside the interval
a bound changes nothing.

``velocity`` holds the upper ends of the rows' intervals, ``velocity_lower`` the
lower ends; ``errors`` is how far each coordinate lies outside its interval
(``clip(x, lower, upper) - x``: 0 inside, positive below `lower`), so a
``control_error_monitor`` on a bound holds while the bound does.

Methods: only the hierarchical one solves inequality rows. With the
sequential method `Stack.solve` fails (zero q̇, ``ok=False``, the status naming
the task's place); the weighted one (`mink.solve_ik` has no inequalities in
its objective) fails the same way: `compute_error` and `compute_jacobian`
raise, at the task's place. A run ends with ``error`` at once, either way.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import mink
import numpy as np

from ..errors import WorkbenchError
from ..kinematics.loop import LoopState
from .task import Task, TaskSpec

_UNBOUNDED = 1e30  # DAQP's infinity: a side at or beyond it constrains nothing


@dataclass(frozen=True)
class BoundTaskSpec(TaskSpec):
    """A ``bound_task`` as a skill's spec holds it, checked (`workbench.spec.tasks`)."""

    lower: tuple[float, ...] = ()
    upper: tuple[float, ...] = ()
    gain: float = 5.0
    max_velocity: float = 0.25

    def build(self, loop: Any, *, nv: int | None = None,
              dofs: Sequence[int] | slice | None = None) -> BoundTask:
        """The task of this spec over `loop` (`Task.from_spec` calls it)."""
        task = BoundTask.__new__(BoundTask)
        task._setup_bound(loop, self.coordinates, self.lower, self.upper, self.gain,
                          self.max_velocity, self.name, self.where, nv, dofs)
        return task


def check_bounds(name: str, coordinates: Sequence[str], lower: Sequence[float],
                 upper: Sequence[float], gain: float, max_velocity: float,
                 where: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """`lower` and `upper` as arrays, one per coordinate, or a `WorkbenchError` at `where`."""
    k = len(coordinates)
    lo = np.array(lower, dtype=float).reshape(-1)
    hi = np.array(upper, dtype=float).reshape(-1)
    for label, values in (("lower", lo), ("upper", hi)):
        if values.size != k:
            raise WorkbenchError(f"bound task '{name}': {values.size} {label} values for "
                                 f"{k} coordinates ({', '.join(coordinates)})", where)
        if np.isnan(values).any():
            raise WorkbenchError(f"bound task '{name}': a {label} value is NaN", where)
    above = np.flatnonzero(lo > hi)
    if above.size:
        i = int(above[0])
        raise WorkbenchError(f"bound task '{name}': lower {lo[i]:g} is above upper {hi[i]:g} "
                             f"for '{coordinates[i]}'", where)
    if not (np.isfinite(gain) and gain > 0):
        raise WorkbenchError(f"bound task '{name}': gain must be positive, not {gain:g}", where)
    if not max_velocity > 0:
        raise WorkbenchError(f"bound task '{name}': max_velocity must be positive, not "
                             f"{max_velocity:g}", where)
    return lo, hi


class BoundTask(Task):
    """Keeps `coordinates` of a loop within ``[lower, upper]`` (see module doc).

    Args:
        loop: as for `Task` (anything with ``coordinates`` and ``evaluate()``).
        coordinates: the bounded coordinates, among ``loop.coordinates``.
        lower, upper: one value per coordinate (``-inf`` / ``inf``: no bound).
        gain: the damper's gain (1/s): how fast a coordinate may near a bound. It
            brakes at up to gain × its speed: the default 5 follows a 0.25 m/s approach
            within the robots' acceleration limits, 20 overshoots by millimetres.
        max_velocity: the fastest a coordinate outside its interval is sent back
            (m/s or rad/s).
    """

    def __init__(self, loop: Any, coordinates: Sequence[str], lower: Sequence[float],
                 upper: Sequence[float], gain: float = 5.0, max_velocity: float = 0.25, *,
                 name: str | None = None, where: str | None = None, nv: int | None = None,
                 dofs: Sequence[int] | slice | None = None) -> None:
        name = name or "bound_task"
        coordinates = tuple(coordinates)
        known = tuple(loop.coordinates)
        missing = [c for c in coordinates if c not in known]
        if missing:
            raise WorkbenchError(f"bound task '{name}': unknown coordinate '{missing[0]}' "
                                 f"(the loop gives {', '.join(known)})", where)
        if len(set(coordinates)) != len(coordinates):
            raise WorkbenchError(f"bound task '{name}': a coordinate is listed twice", where)
        lo, hi = check_bounds(name, coordinates, lower, upper, gain, max_velocity, where)
        self._setup_bound(loop, coordinates, tuple(lo.tolist()), tuple(hi.tolist()), gain,
                          max_velocity, name, where, nv, dofs)

    def _setup_bound(self, loop: Any, coordinates: tuple[str, ...], lower: Sequence[float],
                     upper: Sequence[float], gain: float, max_velocity: float, name: str,
                     where: str | None, nv: int | None,
                     dofs: Sequence[int] | slice | None) -> None:
        self._setup(loop, coordinates, None, [], name, where, nv, dofs)
        self.lower = np.array(lower, dtype=float)
        self.upper = np.array(upper, dtype=float)
        self.gain = float(gain)
        self.max_velocity = float(max_velocity)
        k = len(coordinates)
        self.velocity_lower = np.zeros(k)
        """The lower ends of the rows' velocity intervals at the last update."""
        # an infinite side: unbounded (DAQP's infinity), not clipped to max_velocity
        self._open_low = ~np.isfinite(self.lower)
        self._open_high = ~np.isfinite(self.upper)
        self._low = np.where(self._open_low, 0.0, self.lower)
        self._high = np.where(self._open_high, 0.0, self.upper)

    def update(self, state: LoopState, dt: float, wrench: np.ndarray | None = None) -> None:
        """The rows' velocity intervals and the errors at this cycle's loop state."""
        x = state.values[self.index]
        v = self.max_velocity
        low, high = self.velocity_lower, self.velocity
        np.subtract(self._low, x, out=low)
        np.multiply(low, self.gain, out=low)
        np.minimum(low, v, out=low)  # back inside at most at max_velocity
        low[self._open_low] = -_UNBOUNDED
        np.subtract(self._high, x, out=high)
        np.multiply(high, self.gain, out=high)
        np.maximum(high, -v, out=high)
        high[self._open_high] = _UNBOUNDED
        error = self.error
        np.clip(x, self.lower, self.upper, out=error)
        np.subtract(error, x, out=error)
        self.jacobian = state.jacobian[self.index]
        self.dt = dt
        self._errors = None

    def residual(self, qdot: np.ndarray) -> float:
        """How far ``J q̇`` lies outside the rows' intervals (0: the bound holds)."""
        achieved = self.jacobian @ qdot
        out = np.maximum(achieved - self.velocity, 0.0) + np.maximum(self.velocity_lower
                                                                     - achieved, 0.0)
        return float(np.sqrt(out @ out))

    # -- mink.Task: the weighted method has no inequalities -------------------------

    def _refuse_weighted(self) -> WorkbenchError:
        return WorkbenchError(
            f"bound task '{self.name}': the weighted method (mink.solve_ik) has no inequality "
            "rows in its objective; run bounds with method='hierarchical'", self.where)

    def compute_error(self, configuration: mink.Configuration) -> np.ndarray:
        raise self._refuse_weighted()

    def compute_jacobian(self, configuration: mink.Configuration) -> np.ndarray:
        raise self._refuse_weighted()

    def __repr__(self) -> str:
        return (f"BoundTask({self.name!r}, coordinates={list(self.coordinates)}, "
                f"lower={self.lower.tolist()}, upper={self.upper.tolist()})")
