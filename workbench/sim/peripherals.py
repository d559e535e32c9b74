"""Scripted peripherals: simulated devices wired to the robot's digital IO.

A peripheral stands for hardware around the robot (a screwdriver's
controller, a conveyor, a PLC): it watches the robot's outputs and the plant
and raises inputs, as the real device would. It is part of the simulated
world (`workbench.sim.world.World`), not of the controller, so it may read
the plant's ground truth (``world.truth_pose``).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np

_EPS = 1e-9
Pose = tuple[np.ndarray, np.ndarray]    # position (3,), quaternion w x y z (4,)


class Wiring(Protocol):
    """What a peripheral sees of the world: the robot's digital IO, from the
    device's side, and the plant's poses (`workbench.sim.world.World` is one)."""

    def outputs(self) -> dict[str, bool]:
        """The robot's digital outputs as last set."""

    def output_since(self, name: str) -> float | None:
        """The time output `name` took its current value (None if never set)."""

    def read_input(self, name: str) -> bool:
        """The robot's digital input `name` (False if undeclared)."""

    def set_input(self, name: str, value: bool) -> None:
        """Drive the robot's digital input `name`."""

    def truth_pose(self, name: str) -> Pose:
        """World pose of a site or body of the plant."""


class Peripheral(Protocol):
    """A scripted device wired to the simulated robot's digital IO.

    `update` is called at the end of every control cycle (after physics) with
    the simulation time; it may read ``world.outputs()``, ``world.output_since``
    and the plant (``world.truth_pose``) and set inputs with ``world.set_input``.
    An optional ``reset(world)`` is called when the peripheral is attached and
    on every reset of the world: declare inputs (False) and clear state there.
    A device that reports what it did (``run --json``'s ``devices``) has a
    ``name`` and a ``report()`` returning a JSON-able dictionary
    (`workbench.sim.world.World.devices`).
    """

    def update(self, world: Wiring, time: float) -> None: ...


def _rot(quat: np.ndarray) -> np.ndarray:
    w, x, y, z = quat
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


class Screwdriver:
    """A screwdriver controller: while output `output` is on and the tool tip has
    stayed within tolerance of one of the `targets` for `tighten_time` seconds,
    input `input` is raised; it stays up until the output goes off.

    Tolerance, in the target frame (z along the screw axis): the tip's offset
    across the axis ≤ `lateral_tol`, along it |dz| ≤ `axial_tol`, and (unless
    `angle_tol` is None) the angle between the tool's z and the target's z ≤
    `angle_tol` rad. Leaving the tolerance before the time is up restarts the
    count.

    `tool` is a site or body of the plant. The default, body ``screwdriver``
    (origin at its bit tip, z up the shaft as ``grip_point``'s), is the
    physical bit: a screw is only driven by a screwdriver that is really there,
    so a perturbed grasp or a dropped screwdriver does not tighten at the
    taught place. Give ``tool="grip_point"`` to check the taught tool frame.

    `tightened` lists the targets driven since reset, in order, once per
    drive (a screw driven twice is listed twice); `report` gives it as
    ``{"driven": [...]}`` under the device name ``screwdriver``.
    """

    name = "screwdriver"

    def __init__(self, output: str = "screwdriver_on", input: str = "screw_tight",
                 tool: str = "screwdriver",
                 targets: Sequence[str] = ("screw_1", "screw_2", "screw_3"),
                 lateral_tol: float = 0.002, axial_tol: float = 0.003,
                 angle_tol: float | None = 0.1, tighten_time: float = 0.5) -> None:
        self.output, self.input, self.tool = output, input, tool
        self.targets = tuple(targets)
        self.lateral_tol, self.axial_tol = float(lateral_tol), float(axial_tol)
        self.angle_tol = None if angle_tol is None else float(angle_tol)
        self.tighten_time = float(tighten_time)
        self.tightened: list[str] = []
        self._clear()

    def _clear(self) -> None:
        self._target: str | None = None
        self._since = 0.0

    def reset(self, world: Wiring) -> None:
        world.set_input(self.input, False)
        self.tightened = []
        self._clear()

    def report(self) -> dict[str, list[str]]:
        """``{"driven": [...]}``: the screws tightened since reset, in order."""
        return {"driven": list(self.tightened)}

    def at_target(self, world: Wiring) -> str | None:
        """The target the tool tip is within tolerance of, or None."""
        pos, quat = world.truth_pose(self.tool)
        axis = _rot(quat)[:, 2]
        for name in self.targets:
            tpos, tquat = world.truth_pose(name)
            r = _rot(tquat)
            d = r.T @ (pos - tpos)
            if np.hypot(d[0], d[1]) > self.lateral_tol + _EPS or abs(d[2]) > self.axial_tol + _EPS:
                continue
            if self.angle_tol is not None:
                angle = np.arccos(np.clip(axis @ r[:, 2], -1.0, 1.0))
                if angle > self.angle_tol:
                    continue
            return name
        return None

    def update(self, world: Wiring, time: float) -> None:
        on = world.outputs().get(self.output, False)
        inputs_up = world.read_input(self.input)
        if not on:
            if inputs_up:
                world.set_input(self.input, False)
            self._clear()
            return
        if inputs_up:
            return
        target = self.at_target(world)
        if target is None:
            self._clear()
            return
        if target != self._target:
            self._target, self._since = target, time
            return
        if time - self._since >= self.tighten_time - _EPS:
            world.set_input(self.input, True)   # stays up until the output goes off
            self.tightened.append(target)


class DelayedInput:
    """Input `input` rises `delay` s after output `output` rises (and stays on),
    and falls `fall_delay` s after it falls — a device acknowledging a command
    (a clamp closing, a feeder presenting a part)."""

    def __init__(self, output: str, input: str, delay: float,
                 fall_delay: float = 0.0) -> None:
        self.output, self.input = output, input
        self.delay, self.fall_delay = float(delay), float(fall_delay)

    def reset(self, world: Wiring) -> None:
        world.set_input(self.input, False)

    def update(self, world: Wiring, time: float) -> None:
        on = world.outputs().get(self.output, False)
        since = world.output_since(self.output)
        if since is None:
            return
        wait = self.delay if on else self.fall_delay
        if time - since >= wait - _EPS and world.read_input(self.input) != on:
            world.set_input(self.input, on)


def default_peripherals(scene: str) -> list[Peripheral]:
    """The devices a scene comes with: the screwdriving scene's `Screwdriver`."""
    if scene == "screwdriving":
        return [Screwdriver()]
    return []
