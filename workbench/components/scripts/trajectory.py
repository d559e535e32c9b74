"""``trajectory_script``: a skill's motion as a jerk-limited trajectory (ruckig).

At start the script reads where its skill's task coordinates are and where
the task's desired values (as the parameters state them) want them, and
plans a trajectory between the two, at rest at both ends, within
``max_velocity``, ``max_acceleration`` and ``max_jerk`` (each one value for
every coordinate, one per task coordinate, or one per feature coordinate,
indexed by name: the paper's rule for ``errors``). The coordinates are phase
synchronized, so a Cartesian motion is a straight line and a joint motion
a synchronized point-to-point.

Each cycle it advances the trajectory one control period (online, with
ruckig's `update`) and

- sets the task's desired values to the next sample, so the position
  controller's error is the distance to the trajectory, not to the target;
- adds the feed-forward velocity that carries the coordinates from this
  sample to the next in one period, ``(p[n+1] - p[n]) / dt``, to the task's
  velocity, after the controllers computed it (a skill's scripts step after
  its tasks are updated): the position controller only corrects what the
  robot did not follow.

It is `busy` until the trajectory has ended; a ``trajectory_error_monitor``
(`workbench.components.monitors.trajectory`) waits for that before it
judges the errors. An edit while the skill runs (a new target) plans again
online, from the trajectory's present position, velocity and acceleration.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
import ruckig

from ...control.task import ANGLES
from ...errors import WorkbenchError
from ...spec.loops import value_where
from ..base import Script, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter

LIMITS = ("max_velocity", "max_acceleration", "max_jerk")


class TrajectoryScript(Script):
    """Moves its skill's (first) task along a ruckig trajectory to the task's desired
    values (module doc)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        if not skill.tasks or not skill.loops:
            raise problem(param, f"{skill.path} has no task to move along a trajectory")
        task = skill.tasks[0]
        forced = [c for controller in task.controllers
                  if controller.implementation.load().quantity != "position"
                  for c in controller.coordinates]
        if forced:
            raise problem(param, f"coordinate '{forced[0]}' of {task.path} is not position "
                                 "controlled: a trajectory sets positions")
        arguments: dict[str, Any] = {
            name: cls._limits(param, name, task.coordinates, skill.coordinates)
            for name in LIMITS}
        arguments["angles"] = [c.rsplit(".", 1)[-1] in ANGLES for c in task.coordinates]
        return arguments

    @staticmethod
    def _limits(param: Parameter, name: str, chosen: tuple[str, ...],
                every: tuple[str, ...]) -> list[float]:
        """One limit per task coordinate, by the paper's rule for list lengths."""
        if name not in param:
            raise problem(param, f"'{name}' is missing")
        child = param[name]
        given = child.value
        where = value_where(child) or child.where
        if given is None:
            raise WorkbenchError(f"{child.path} is undefined", where)
        values = [given] if isinstance(given, (int, float)) else list(given)
        if len(values) == 1:
            values = values * len(chosen)
        elif len(values) != len(chosen):
            if len(values) != len(every):
                raise WorkbenchError(
                    f"{child.path} has {len(values)} values; expected 1, {len(chosen)} (one "
                    f"per task coordinate) or {len(every)} (one per feature coordinate)",
                    where)
            by_name = dict(zip(every, values, strict=True))
            values = [by_name[c] for c in chosen]
        for v in values:
            if not (math.isfinite(float(v)) and float(v) > 0.0):
                raise WorkbenchError(f"{child.path}: {v} must be a finite number > 0", where)
        return [float(v) for v in values]

    def __init__(self, max_velocity: list[float], max_acceleration: list[float],
                 max_jerk: list[float], angles: list[bool]) -> None:
        self.max_velocity = max_velocity
        self.max_acceleration = max_acceleration
        self.max_jerk = max_jerk
        self.angles = np.asarray(angles, dtype=bool)
        n = len(angles)
        self.position = np.zeros(n)
        """The trajectory's sample the task's desired values hold now."""
        self.target = np.zeros(n)
        self.finished = True
        self._made = 0
        self._feedforward = np.zeros(n)
        self._otg: Any = None
        self._input: Any = None
        self._output: Any = None

    @property
    def busy(self) -> bool:
        """The trajectory has not ended yet."""
        return not self.finished

    def start(self, cycle: Cycle) -> None:
        skill = self.skill
        loop = skill.loops[0]
        task = skill.tasks[0]
        # the loop is attached after the scripts start (a script may make its frames)
        values = np.asarray(loop.attach().evaluate().values)
        names = list(loop.coordinates)
        now = values[[names.index(c) for c in task.coordinates]]
        n = now.size
        self._otg = ruckig.Ruckig(n, cycle.dt)
        self._input = ruckig.InputParameter(n)
        self._output = ruckig.OutputParameter(n)
        inp = self._input
        inp.max_velocity = self.max_velocity
        inp.max_acceleration = self.max_acceleration
        inp.max_jerk = self.max_jerk
        # phase synchronized: every coordinate the same profile, scaled (a straight line)
        inp.synchronization = ruckig.Synchronization.Phase
        self._plan(task, now, np.zeros(n), np.zeros(n))

    def _plan(self, task: Any, position: np.ndarray, velocity: np.ndarray,
              acceleration: np.ndarray) -> None:
        """A trajectory from this state to the task's stated desired values."""
        stated = np.asarray(self.skill.spec.tasks[0].desired, dtype=float)
        # angles the short way round (the task wraps their errors too)
        turn = stated - position
        turn[self.angles] = (turn[self.angles] + np.pi) % (2.0 * np.pi) - np.pi
        self.target = position + turn
        inp = self._input
        inp.current_position = position.tolist()
        inp.current_velocity = velocity.tolist()
        inp.current_acceleration = acceleration.tolist()
        inp.target_position = self.target.tolist()
        inp.target_velocity = [0.0] * position.size
        inp.target_acceleration = [0.0] * position.size
        self.position = position.copy()
        self.finished = False
        self._made = id(task)
        task.set_desired(self.position)

    def step(self, cycle: Cycle) -> None:
        skill = self.skill
        task = skill.tasks[0]
        if id(task) != self._made:
            # an edit built new tasks with the stated (target) values: plan again from
            # where the trajectory is, and evaluate the new task at its sample
            inp = self._input
            self._plan(task, self.position, np.asarray(inp.current_velocity),
                       np.asarray(inp.current_acceleration))
            skill.evaluate(cycle)
        if self.finished:
            return
        result = self._otg.update(self._input, self._output)
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise self.error(f"ruckig could not plan the trajectory ({result.name})")
        out = self._output
        following = np.asarray(out.new_position)
        if result == ruckig.Result.Finished:
            following = self.target.copy()  # exactly the target, not ruckig's last sample
            self.finished = True
        # this cycle's command carries the coordinates to the next sample in one period
        np.subtract(following, self.position, out=self._feedforward)
        self._feedforward /= cycle.dt
        task.velocity += self._feedforward
        out.pass_to_input(self._input)
        self.position = following
        task.set_desired(following)
