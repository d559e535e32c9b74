"""The control loop's safety checks, each cycle (`workbench.execution.control_loop`).

After each read, before anything uses it (`Safety.reading`):

- a joint position, joint velocity or wrench reading that is NaN or infinite,
  or a joint position that moved farther since the last cycle than the joint
  can (velocity limit × period × `JUMP_MARGIN`: an encoder glitch), ends the
  run with ``error``;
- a force over the robot's ``max_contact_force`` (N; the force the sensor reads,
  tared at the run's start, as the monitors and ``max_wrench`` read it) ends it
  with `FORCE_LIMIT_EXCEEDED`.

Before each command (`Safety.command`): a solved q̇ over a joint's velocity
limit, or taking a joint past a position limit (heading out), is not sent --
the loop fails the solve with the reason instead (zero velocity, ``error``).

Each check is a quick test first (a few ufuncs over arrays made once, one
reduction each: a few µs a cycle); only when one fails does the slow path work
out what failed, as a `Cause` (kind ``robot`` or ``safety``, at the robot
descriptor's file:line) or a reason, naming the reading, the joint, the value
and the cycle.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..coordination import ERROR, Skill
from .result import Cause

if TYPE_CHECKING:
    from ..control.stack import SolveResult
    from ..robot import RobotDescription, RobotState

FORCE_LIMIT_EXCEEDED = "force_limit_exceeded"
"""The event a run ends with when the tared force passes ``robot.max_contact_force``."""
JUMP_MARGIN = 2.0
"""A joint reading may move at most velocity limit × period × this in one cycle (the
servo's overshoot and a push stay well within it; an encoder glitch does not)."""
VELOCITY_TOLERANCE = 1e-3
"""A commanded q̇ may pass a joint's velocity limit by this fraction (the QP's tolerance)."""
POSITION_TOLERANCE = 1e-3
"""rad: a commanded q̇ may take a joint this far past a position limit in a cycle."""

_WRENCH = ("fx", "fy", "fz", "tx", "ty", "tz")
_READINGS = (("q", "joint position"), ("qd", "joint velocity"), ("wrench", "wrench"))
_sum = np.add.reduce  # the ufunc's reduce: no wrapper (a.sum() costs 2x)
_largest = np.maximum.reduce


def refused(zero: np.ndarray, status: str) -> SolveResult:
    """A solve's result replaced: zero q̇, failed, `status` saying why."""
    from ..control.stack import SolveResult
    return SolveResult(zero.copy(), False, status)


def when(index: int, time: float) -> str:
    """The end of every fault's text: the cycle, and what the robot was told."""
    return f"in cycle {index} ({time:.3f} s); zero velocity commanded"


class Safety:
    """The checks of one run of `robot` at period `dt` (module doc)."""

    def __init__(self, robot: RobotDescription, dt: float) -> None:
        self.robot, self.dt = robot, dt
        n = len(robot.joints)
        self._readings = np.zeros(n + 6)  # q̇ and the wrench side by side: one sum
        self._qd, self._wrench = self._readings[:n], self._readings[n:]
        self._last_q = np.zeros(n)
        self._moved = np.zeros(n)
        velocity = np.asarray(robot.velocity_limit, dtype=float)
        self._jump = velocity * dt * JUMP_MARGIN
        force = robot.max_contact_force
        self._force2 = math.inf if force is None else force * force
        self._tare = (0.0, 0.0, 0.0)
        self._speed = velocity * (1.0 + VELOCITY_TOLERANCE)
        self._lower = np.asarray(robot.position_lower, dtype=float) - POSITION_TOLERANCE
        self._upper = np.asarray(robot.position_upper, dtype=float) + POSITION_TOLERANCE
        self._reach = np.zeros(n)  # q + q̇ dt
        self._past = np.zeros((2, n))  # rows: how far past the upper, the lower limit

    def start(self, state: RobotState, root: Skill) -> Cause | None:
        """The run's first reading: where the joints are, the force tared away; what
        is wrong with it (`reading`), if anything."""
        self._last_q[:] = state.q
        self._tare = tuple(float(x) for x in state.wrench[:3])  # type: ignore[assignment]
        return self.reading(state, root, 0.0, 0)

    def reading(self, state: RobotState, root: Skill, time: float,
                index: int) -> Cause | None:
        """None, or what is wrong with `state` (module doc). The joints' moves against
        their limit (NaN fails it too), q̇ and the wrench finite as one sum, the tared
        force's square against the limit's."""
        moved = self._moved
        np.subtract(state.q, self._last_q, out=moved)
        np.abs(moved, out=moved)
        np.subtract(moved, self._jump, out=moved)
        ok = _largest(moved) <= 0.0  # False for NaN
        self._qd[:] = state.qd
        w = self._wrench
        w[:] = state.wrench
        if not (ok and math.isfinite(_sum(self._readings))):
            fault = self._reading_fault(state, root, time, index)
            if fault is not None:
                return fault
        self._last_q[:] = state.q
        tx, ty, tz = self._tare
        fx, fy, fz = w[0] - tx, w[1] - ty, w[2] - tz
        if fx * fx + fy * fy + fz * fz > self._force2:
            return self._force_fault(np.array([fx, fy, fz]), root, time, index)
        return None

    def read_failed(self, err: Exception, root: Skill, time: float, index: int) -> Cause:
        """The driver's ``read()`` raised."""
        return self._robot_cause(root, "read", time, f"the robot's read() raised "
                                 f"{type(err).__name__}: {err} {when(index, time)}")

    def command(self, qdot: np.ndarray, q: np.ndarray) -> str | None:
        """None, or why `qdot` may not be sent from `q` (module doc)."""
        reach = self._reach
        np.abs(qdot, out=reach)
        np.subtract(reach, self._speed, out=reach)
        if _largest(reach) <= 0.0:
            np.multiply(qdot, self.dt, out=reach)
            np.add(reach, q, out=reach)
            past = self._past
            np.subtract(reach, self._upper, out=past[0])
            np.subtract(self._lower, reach, out=past[1])
            if _largest(past, None) <= 0.0:
                return None
        return self._breach(qdot, q)

    # ------------------------------------------------------------- the slow paths
    def _reading_fault(self, state: RobotState, root: Skill, time: float,
                       index: int) -> Cause | None:
        """The entries that are not finite, else the joints that jumped; None when
        nothing is wrong (the quick test's sum overflowed)."""
        robot = self.robot
        for name, label in _READINGS:
            values = np.asarray(getattr(state, name), dtype=float)
            bad = np.flatnonzero(~np.isfinite(values))
            if bad.size:
                names = _WRENCH if name == "wrench" else robot.joints
                listed = ", ".join(f"{names[i]} = {values[i]}" for i in bad)
                return self._robot_cause(root, name, time, f"the robot's {label} reading is "
                                         f"not finite: {listed} {when(index, time)}")
        previous, jump = self._last_q, self._jump
        moved = np.abs(np.asarray(state.q, dtype=float) - previous)
        far = np.flatnonzero(moved > jump)
        if not far.size:
            return None
        listed = ", ".join(
            f"{robot.joints[i]} by {moved[i]:.4f} rad ({previous[i]:.4f} -> {state.q[i]:.4f}; "
            f"it can move {jump[i]:.4f} rad: {robot.velocity_limit[i]:g} rad/s x {self.dt:g} "
            f"s x {JUMP_MARGIN:g})" for i in far)
        return self._robot_cause(root, "q", time, "the robot's joint position reading jumped "
                                 f"farther than the joint can move in one cycle: {listed} "
                                 f"{when(index, time)}")

    def _force_fault(self, force: np.ndarray, root: Skill, time: float, index: int) -> Cause:
        robot = self.robot
        detail = (f"the force at the wrist, {float(np.linalg.norm(force)):.1f} N (fx, fy, "
                  f"fz = {force[0]:.1f}, {force[1]:.1f}, {force[2]:.1f}), is over the robot's "
                  f"max_contact_force {robot.max_contact_force:g} N {when(index, time)}")
        return Cause("safety", FORCE_LIMIT_EXCEEDED, root.active_path(), time,
                     "max_contact_force", "robot.max_contact_force",
                     robot.max_contact_force_where or robot.where, detail)

    def _breach(self, qdot: np.ndarray, q: np.ndarray) -> str | None:
        """Which joints' limits `qdot` breaks; None when none (heading back into the
        limits from outside is allowed)."""
        robot, found = self.robot, []
        for i, joint in enumerate(robot.joints):
            v, lo, hi = qdot[i], robot.position_lower[i], robot.position_upper[i]
            to = q[i] + v * self.dt
            if not abs(v) <= self._speed[i]:  # NaN too
                found.append(f"{joint} at {v:.4f} rad/s is over its velocity limit "
                             f"{robot.velocity_limit[i]:g} rad/s")
            elif ((v > 0.0 and to > hi + POSITION_TOLERANCE)
                  or (v < 0.0 and to < lo - POSITION_TOLERANCE)):
                limit = hi if v > 0.0 else lo
                found.append(f"{joint} at {v:.4f} rad/s would go from {q[i]:.4f} to "
                             f"{to:.4f} rad, past its position limit {limit:g} rad")
        if not found:
            return None
        return f"the commanded joint velocity breaks a limit: {'; '.join(found)}"

    def _robot_cause(self, root: Skill, reading: str, time: float, detail: str) -> Cause:
        return Cause("robot", ERROR, root.active_path(), time, reading, "robot",
                     self.robot.where, detail)
