"""The MuJoCo driver: `RobotInterface` over the simulated world (DESIGN §8).

`MujocoRobot` gives the controller what a real driver gives — `read` (joint
positions and velocities, the wrist wrench with the sensor's noise and bias,
digital inputs, the gripper's opening), `command`, `set_output`, `gripper`,
`wait_cycle` — from a `workbench.sim.world.World`, its ``world``. The world
holds the plant, the IO wiring, peripherals and ground truth.

Wrench. ``read().wrench`` is the world's sensor reading (`World.true_wrench`)
plus noise (Gaussian, ``wrench_noise`` σ: a scalar for all six components or
six values) and ``wrench_bias``, drawn once per cycle from a generator seeded
with ``seed``: the same seed gives the same readings however often `read` is
called.

The simulation-only hooks of the world that tests, notebooks and benchmarks
use (pushes, grasps, scheduled inputs, ground truth, ``model``/``data``) are
also reachable here (``robot.apply_wrench``, ``robot.truth_frames``, …); they
delegate to ``robot.world``, which has the rest (``realtime``, ``overruns``,
the IO wiring seen from the devices' side, …), and are no part of
`RobotInterface`. The control loop takes a run's ground truth from
``robot.world`` itself.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterable, Sequence

import mujoco
import numpy as np

from ..control.clip import clip
from ..errors import WorkbenchError
from ..sim.peripherals import Peripheral, Pose
from ..sim.world import World
from .description import RobotDescription
from .interface import RobotInterface, RobotState


class MujocoRobot(RobotInterface):
    """`robot` (a name or its `RobotDescription`) in `scene`, simulated by MuJoCo,
    driven at `rate` Hz.

    `perturb`, `peripherals`, `auto_grasp` and `realtime` are the world's
    (`workbench.sim.world.World`); `wrench_noise`, `wrench_bias` and `seed` the
    sensor's (module doc).

    Attributes besides `RobotInterface`'s: ``velocity_limit`` (n,) and
    ``position_limits`` (n, 2) — what a driver's datasheet gives;
    ``description`` (also ``info``); ``world``.
    """

    def __init__(self, robot: str | RobotDescription = "panda", scene: str = "tabletop",
                 rate: float = 250.0,
                 perturb: dict[str, tuple[float, float, float]] | None = None,
                 wrench_noise: float | Sequence[float] = 0.0,
                 wrench_bias: np.ndarray | Sequence[float] | None = None,
                 seed: int = 0, realtime: bool = False,
                 peripherals: Iterable[Peripheral] | None = None,
                 auto_grasp: bool = True) -> None:
        self.world = World(robot, scene, rate, perturb, peripherals, auto_grasp, realtime)
        world = self.world
        self.description = self.info = world.description
        self.robot_name, self.scene_name = world.robot_name, world.scene_name
        self.joints = list(self.description.joints)
        self.rate, self.period = world.rate, world.period
        self.velocity_limit = world.velocity_limit.copy()
        self.position_limits = world.position_limits.copy()
        self._vneg = -self.velocity_limit
        self._data = world.data
        # per cycle: the data's arrays fetched once (each attribute read makes a new view)
        self._qpos, self._qvel = world.data.qpos, world.data.qvel
        self._sensordata, self._wsl = world.data.sensordata, world.wrench_index
        self._clipped = np.zeros(len(self.joints))  # the command, clipped (held by the world)
        # read's copies: a slice's view copied (MjData's arrays never move), else a gather
        self._copy_q = _copier(self._qpos, world.arm_qpos)
        self._copy_qd = _copier(self._qvel, world.arm_dofs)
        self._gripper = world.gripper
        self.seed = int(seed)
        try:
            noise = np.broadcast_to(np.asarray(wrench_noise, dtype=float), (6,)).copy()
            bias = (np.zeros(6) if wrench_bias is None
                    else np.asarray(wrench_bias, dtype=float).reshape(6).copy())
        except ValueError as err:
            raise WorkbenchError(f"wrench_noise is a number or 6 numbers, wrench_bias 6 "
                                 f"numbers: {err}") from None
        if not (noise >= 0).all():
            raise WorkbenchError("wrench_noise must be >= 0")
        self._noise, self._bias = noise, bias
        self._noisy = bool(noise.any())
        self._start_sensor()

    def reset(self) -> None:
        """Back to the start (`World.reset`), the sensor's noise re-seeded."""
        self.world.reset()
        self._start_sensor()

    def _start_sensor(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        self._sample_wrench()

    def _sample_wrench(self) -> None:
        # the world's reading (`World.true_wrench`) plus the bias, in one operation
        w = np.add(self._sensordata[self._wsl], self._bias)
        if self._noisy:
            w += self._rng.normal(0.0, 1.0, 6) * self._noise
        self._wrench = w

    # ------------------------------------------------------------- RobotInterface

    def read(self) -> RobotState:
        return RobotState(self._data.time, self._copy_q(), self._copy_qd(), self._wrench.copy(),
                          self.world.inputs(), self._gripper.opening())

    def command(self, qdot: np.ndarray) -> None:
        qdot = np.asarray(qdot, dtype=float)
        if qdot.shape != self._vneg.shape:
            raise WorkbenchError(f"joint velocity command must have shape ({len(self.joints)},), "
                                 f"not {qdot.shape}")
        # any NaN or ±inf: a sum of Python floats costs a third of np.add.reduce's (a
        # sum that overflows from finite values is settled by the exact test)
        if not (math.isfinite(sum(qdot.tolist())) or bool(np.isfinite(qdot).all())):
            self.world.set_arm_velocity(np.zeros(len(self.joints)))
            raise WorkbenchError("joint velocity command is not finite; commanded zero")
        clipped = self._clipped
        clip(qdot, self._vneg, self.velocity_limit, out=clipped)  # max then min, one call
        self.world.set_arm_velocity(clipped)

    def set_output(self, name: str, value: bool) -> None:
        self.world.set_output(name, value)

    def outputs(self) -> dict[str, bool]:
        return self.world.outputs()

    def gripper(self, opening: float) -> None:
        """Command each finger's opening (m), clipped to the gripper's range
        (grasping: `workbench.sim.gripper`)."""
        self._gripper.command(opening)

    def gripper_moving(self) -> bool:
        return self._gripper.moving()

    def wait_cycle(self) -> None:
        self.world.step()
        self._sample_wrench()

    # ------------------------------------------------------------- the world's, by delegation
    # Simulation only, for tests, notebooks and benchmarks: the world's state and test
    # hooks they use on the robot; everything else is on ``robot.world``.

    @property
    def model(self) -> mujoco.MjModel:
        """The plant's model (simulation, tests and reports only)."""
        return self.world.model

    @property
    def data(self) -> mujoco.MjData:
        """The plant's data (simulation, tests and reports only)."""
        return self.world.data

    @property
    def substeps(self) -> int:
        return self.world.substeps

    @property
    def physics_timestep(self) -> float:
        return self.world.physics_timestep

    @property
    def peripherals(self) -> list[Peripheral]:
        return self.world.peripherals

    def schedule_input(self, name: str, value: bool, at_time: float) -> None:
        self.world.schedule_input(name, value, at_time)

    def apply_wrench(self, body: str, force: Sequence[float],
                     torque: Sequence[float] = (0.0, 0.0, 0.0), duration: float = 0.1) -> None:
        self.world.apply_wrench(body, force, torque, duration)

    @property
    def held(self) -> str | None:
        return self._gripper.held

    def grasp(self, body: str | None = None) -> None:
        self._gripper.grasp(body)

    def release_grasp(self) -> None:
        self._gripper.release()

    def truth_pose(self, name: str) -> Pose:
        return self.world.truth_pose(name)

    def truth_frames(self) -> dict[str, Pose]:
        return self.world.truth_frames()

    def truth_bodies(self) -> dict[str, Pose]:
        return self.world.truth_bodies()

    def true_wrench(self) -> np.ndarray:
        return self.world.true_wrench()

    @property
    def max_wrench(self) -> dict[str, float]:
        return self.world.max_wrench

    @property
    def sim_time(self) -> float:
        return self.world.sim_time

    @property
    def cycles(self) -> int:
        return self.world.cycles


def _copier(array: np.ndarray, index: slice | np.ndarray) -> Callable[[], np.ndarray]:
    """A call giving a copy of ``array[index]``: the view's ``copy`` for a slice (one
    call, no view made each time), else the gather (a copy already)."""
    if isinstance(index, slice):
        return array[index].copy
    return functools.partial(np.take, array, index)
