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

Each check is a quick test first, over arrays made once: a reading is one
concatenation compared with the last, scaled, and one sum of squares (`Safety`'s
``__init__`` says how; NaN and inf propagate into it), a command one dot
product: six numpy calls a cycle in all, ~3 µs (2 % of a cycle). Only when a quick test
fails is each part checked, and only on a fault does the slow path work out
what failed, as a `Cause` (kind ``robot`` or ``safety``, at the robot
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
    from ..coordination import Cycle
    from ..robot import RobotDescription, RobotInterface, RobotState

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
_concatenate, _subtract, _multiply = np.concatenate, np.subtract, np.multiply
_largest = np.maximum.reduce  # the ufunc's reduce: no wrapper (a.max() costs 2x)
# (and a.dot(a) for a sum of squares: half the cost of a @ a on a few numbers)
_NIL = 1e-300  # the scale of what is only checked to be finite: inf stays inf (0 x inf warns)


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
        n = self._n = len(robot.joints)
        velocity = np.asarray(robot.velocity_limit, dtype=float)
        lower = np.asarray(robot.position_lower, dtype=float)
        upper = np.asarray(robot.position_upper, dtype=float)
        self._jump = velocity * dt * JUMP_MARGIN
        self._speed = velocity * (1.0 + VELOCITY_TOLERANCE)
        self._inverse_speed = 1.0 / self._speed
        self._slowest2 = float(np.min(self._speed)) ** 2
        # A reading goes into one array, [q, q̇, wrench, q], and is compared with a
        # reference: the last good one's q and q̇, the tare and the joints' mid-range
        # (only its q and q̇ rewritten, in place): scaled, its entries are each joint's
        # move over its jump limit, ~0 for q̇ and the torque (NaN or inf for NaN or inf),
        # the tared force over the limit, and each joint's offset from mid-range over the
        # part of its half range a cycle at full speed cannot leave ("far": no command
        # within the velocity limits can take it past a position limit).
        force = robot.max_contact_force
        half = (upper - lower) / 2.0
        room = np.maximum(half - self._speed * dt, 1e-12)  # a narrow joint: never far
        self._scale = np.concatenate((1.0 / self._jump, np.full(n, _NIL),
                                      np.full(3, _NIL if force is None else 1.0 / force),
                                      np.full(3, _NIL), 1.0 / room))
        self._now = np.zeros(3 * n + 6)  # this reading
        self._last = np.zeros(3 * n + 6)  # the last good one's q, q̇; the tare, the mid-range
        self._last[2 * n + 6:] = (upper + lower) / 2.0  # (the tare's force set at start)
        # views made once: the part of a good reading that is the next one's reference
        self._now_head, self._last_head = self._now[:2 * n], self._last[:2 * n]
        self._scaled = np.zeros(3 * n + 6)
        self._checked = self._scaled[:2 * n + 6]  # moves, q̇, wrench: one sum of squares
        self._moves = self._scaled[:n]
        self._force = self._scaled[2 * n:2 * n + 3]
        self._offsets = self._scaled[2 * n + 6:]
        self._far = False
        self._lower = lower - POSITION_TOLERANCE
        self._upper = upper + POSITION_TOLERANCE
        self._command = np.zeros(n)
        self._past = np.zeros((2, n))  # rows: how far past the upper, the lower limit

    def start(self, state: RobotState, root: Skill) -> Cause | None:
        """The run's first reading: where the joints are, the force tared away; what
        is wrong with it (`reading`), if anything."""
        last = self._last
        last[:self._n], last[self._n:2 * self._n] = state.q, state.qd
        last[2 * self._n:2 * self._n + 3] = state.wrench[:3]
        with np.errstate(invalid="ignore"):  # inf - inf: compared with itself, once
            return self.reading(state, root, 0.0, 0)

    def reading(self, state: RobotState, root: Skill, time: float,
                index: int) -> Cause | None:
        """None, or what is wrong with `state` (module doc): one sum of squares of the
        scaled array (__init__) at most 1 passes it, the joints far from their limits;
        above, each part is checked (`_parts`)."""
        q = state.q
        now, scaled = self._now, self._scaled
        _concatenate((q, state.qd, state.wrench, q), out=now)
        _subtract(now, self._last, scaled)  # the ufuncs bound once, out positional: cheaper
        _multiply(scaled, self._scale, scaled)
        if scaled.dot(scaled) <= 1.0:  # False for NaN
            self._far = True
        else:  # a fault; or moving fast, a large force, a joint off mid-range
            fault = self._parts(state, root, time, index)
            if fault is not None:
                return fault
        self._last_head[...] = self._now_head  # the next reading's reference: q, q̇
        return None

    def _parts(self, state: RobotState, root: Skill, time: float,
               index: int) -> Cause | None:
        """`reading` past its quick test: the moves, q̇ and wrench (one sum of squares
        again, then each move), the force, the joints' offsets from mid-range."""
        checked = self._checked
        squares = checked.dot(checked)
        if not squares <= 1.0:
            if not (math.isfinite(squares) and _largest(np.abs(self._moves)) <= 1.0):
                fault = self._reading_fault(state, root, time, index)
                if fault is not None:
                    return fault
            force = self._force
            if force.dot(force) > 1.0:
                tare = self._last[2 * self._n:2 * self._n + 3]
                return self._force_fault(state.wrench[:3] - tare, root, time, index)
        offsets = self._offsets
        self._far = offsets.dot(offsets) <= 1.0  # each at most 1 (a sum)
        return None

    def read_failed(self, err: Exception, root: Skill, time: float, index: int) -> Cause:
        """The driver's ``read()`` raised."""
        return self._robot_cause(root, "read", time, f"the robot's read() raised "
                                 f"{type(err).__name__}: {err} {when(index, time)}")

    def command(self, qdot: np.ndarray, q: np.ndarray) -> str | None:
        """None, or why `qdot` may not be sent from `q` (module doc): a norm under the
        lowest velocity limit passes it, far from the position limits (`reading`); else
        each joint is checked."""
        if qdot.dot(qdot) <= self._slowest2 and self._far:  # False for NaN
            return None
        scaled = self._command
        np.multiply(qdot, self._inverse_speed, out=scaled)
        np.abs(scaled, out=scaled)
        if _largest(scaled) <= 1.0:  # False for NaN
            reach = self._command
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
        previous, jump = self._last[:self._n], self._jump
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


def set_safe_outputs(robot: RobotInterface, description: RobotDescription, cycle: Cycle,
                     time: float) -> None:
    """The descriptor's ``safe_outputs`` set (a tool's power off), after the skills
    stopped: the run ended on a fault or with ``error``, or was stopped, at `time`. Each
    is logged in the cycle; one that cannot be set does not keep the others from being set."""
    for name, value in description.safe_outputs:
        try:
            robot.set_output(name, value)
        except Exception as err:  # noqa: BLE001 - set the others still
            cycle.log.append(f"{time:.3f}: safe output '{name}' not set: {err}")
            continue
        cycle.log.append(f"{time:.3f}: safe output '{name}' set to {str(value).lower()}")
