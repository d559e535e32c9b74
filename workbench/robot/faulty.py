"""`FaultyRobot`: any `RobotInterface` with faults injected into its readings.

What a flaky driver does to a controller, on purpose: a NaN or infinite
wrench, joint position or joint velocity; an encoder glitch (a joint reading
jumping); a force spike. The wrapper keeps what `command` received, cycle by
cycle, so a test can assert what the robot was told in the cycle a fault
appeared::

    s = wb.Session(lib)
    s.robot = robot = FaultyRobot(s.robot)
    robot.inject("wrench", float("nan"), index=2, at_cycle=100)   # force z
    result = s.run("up_5cm")                                      # error, at 0.400 s
    robot.commanded(100)                                          # [zeros]

A fault starts at a cycle (counted from the last `reset`, by `wait_cycle`) or
at a time (the reading's ``time``) and lasts ``cycles`` cycles (None: until the
next `reset`). It fires once: `reset` (each session run starts with one)
drops the faults that have started, so the next run reads the robot as it is.

Everything else (``world``, ``description``, ``truth_frames``, ...) is the
wrapped robot's, by delegation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import WorkbenchError
from .interface import RobotInterface, RobotState

READINGS = ("q", "qd", "wrench")


@dataclass
class Fault:
    """One injected fault: `reading` (``q``, ``qd`` or ``wrench``) gets `value` at
    `index` (None: all of it) -- set, or added when `add` -- from `at_cycle` or
    `at_time` on, for `cycles` cycles (None: until the next reset)."""

    reading: str
    value: float | np.ndarray
    index: int | None = None
    add: bool = False
    at_cycle: int | None = None
    at_time: float | None = None
    cycles: int | None = 1
    started: int | None = None
    """The cycle it first applied in (None: not yet)."""

    def active(self, cycle: int, time: float) -> bool:
        if self.started is None:
            due = (cycle >= self.at_cycle if self.at_cycle is not None
                   else time >= (self.at_time or 0.0) - 1e-9)
            if not due:
                return False
            self.started = cycle
        return self.cycles is None or cycle < self.started + self.cycles

    def apply(self, state: RobotState) -> None:
        array = getattr(state, self.reading)  # the state's own copy: changed in place
        target = array if self.index is None else array[self.index:self.index + 1]
        if self.add:
            target += self.value
        else:
            target[...] = self.value


class FaultyRobot(RobotInterface):
    """`robot`, read through the faults injected (module doc); ``commands`` keeps
    ``(cycle, q̇)`` of every `command` since the last reset."""

    def __init__(self, robot: RobotInterface) -> None:
        self.robot = robot
        self.joints = list(robot.joints)
        self.rate, self.period = robot.rate, robot.period
        self.faults: list[Fault] = []
        self.broken: tuple[int, Exception] | None = None
        """``(cycle, error)``: `read` raises `error` in that cycle (`break_read`)."""
        self.commands: list[tuple[int, np.ndarray]] = []
        self.cycle = 0
        """Cycles since the last reset (`wait_cycle` calls)."""

    def __getattr__(self, name: str) -> Any:  # only for what this class lacks
        if name == "robot":  # not set yet (unpickling): no recursion
            raise AttributeError(name)
        return getattr(self.robot, name)

    # ------------------------------------------------------------- injecting
    def inject(self, reading: str, value: float | Sequence[float], *, index: int | None = None,
               add: bool = False, at_cycle: int | None = None, at_time: float | None = None,
               cycles: int | None = 1) -> Fault:
        """Arm a fault (module doc): e.g. ``inject("q", 1.0, index=3, add=True,
        at_cycle=50)`` is a 1 rad encoder jump of the fourth joint in cycle 50."""
        if reading not in READINGS:
            raise WorkbenchError(f"inject: reading '{reading}' is none of {', '.join(READINGS)}")
        if (at_cycle is None) == (at_time is None):
            raise WorkbenchError("inject: give at_cycle or at_time (one of them)")
        size = 6 if reading == "wrench" else self.n
        if index is not None and not -size <= index < size:
            raise WorkbenchError(f"inject: index {index} out of range for {reading} ({size})")
        array = np.asarray(value, dtype=float)
        if array.ndim and array.shape != (size,):
            raise WorkbenchError(f"inject: a value for {reading} is a number or {size} numbers")
        if index is not None:
            index %= size  # a slice of one from it below
        fault = Fault(reading, float(array) if not array.ndim else array.copy(), index, add,
                      at_cycle, at_time, cycles)
        self.faults.append(fault)
        return fault

    def jump(self, joint: int, by: float, **when: Any) -> Fault:
        """An encoder glitch: joint `joint`'s reading off by `by` rad (`inject`'s timing)."""
        return self.inject("q", by, index=joint, add=True, **when)

    def spike(self, force: Sequence[float], **when: Any) -> Fault:
        """A force (N, sensor frame) added to the wrench reading (`inject`'s timing)."""
        return self.inject("wrench", [*force, 0.0, 0.0, 0.0], add=True, **when)

    def break_read(self, at_cycle: int, error: Exception) -> None:
        """`read` raises `error` in cycle `at_cycle` (once: a driver losing its link)."""
        self.broken = (at_cycle, error)

    def commanded(self, cycle: int) -> list[np.ndarray]:
        """What `command` received in `cycle` (in order; several when a run ends)."""
        return [qdot for c, qdot in self.commands if c == cycle]

    # ------------------------------------------------------------- RobotInterface
    def read(self) -> RobotState:
        if self.broken is not None and self.broken[0] == self.cycle:
            error, self.broken = self.broken[1], None
            raise error
        state = self.robot.read()
        for fault in self.faults:
            if fault.active(self.cycle, state.time):
                fault.apply(state)
        return state

    def command(self, qdot: np.ndarray) -> None:
        self.commands.append((self.cycle, np.array(qdot, dtype=float)))
        self.robot.command(qdot)

    def set_output(self, name: str, value: bool) -> None:
        self.robot.set_output(name, value)

    def outputs(self) -> dict[str, bool]:
        return self.robot.outputs()

    def gripper(self, opening: float) -> None:
        self.robot.gripper(opening)

    def gripper_moving(self) -> bool:
        return self.robot.gripper_moving()

    def wait_cycle(self) -> None:
        self.robot.wait_cycle()
        self.cycle += 1

    def reset(self) -> None:
        """The wrapped robot's reset; the cycle count and the commands start again, and
        the faults that have started are dropped (those not yet due stay armed)."""
        self.robot.reset()  # type: ignore[attr-defined]
        self.cycle = 0
        self.commands = []
        self.faults = [f for f in self.faults if f.started is None]
