"""The simulated world: a robot in its scene as a MuJoCo plant (DESIGN §8–9).

`World` owns the plant (``model``, ``data``) and everything that happens in
it: physics stepping, the gripper and its grasp welds (`workbench.sim.gripper`),
pushes on bodies, the digital IO wiring seen from the devices' side, the
scripted peripherals (`workbench.sim.peripherals`), realtime pacing and the
ground truth for reports (`truth_pose`, `truth_frames`, `truth_bodies`,
`true_wrench`, `max_wrench`, `devices`). A driver (`workbench.robot.mujoco_driver`)
gives the controller what a real robot would, through `RobotInterface`; the
controller never reads the world.

Timing. One control cycle (`step`) is ``substeps`` physics steps. The
scene's timestep (2 ms) is kept when the control period is a multiple of it
(100, 125, 250, 500 Hz); otherwise the physics timestep is made finer,
``period / ceil(period / scene timestep)``, so that the control rate is
exactly the one asked for (1000 Hz → 1 ms steps; 300 Hz → 2 steps of
1.667 ms). ``physics_timestep`` and ``substeps`` say what was chosen.

Joint velocity servos. The arm's actuators are integrated-velocity servos
(``ctrl`` = joint velocity, activation = position target, clamped to the joint
range) with gravity compensation on every body: a velocity set with
`set_arm_velocity` is tracked with a small lag of the position behind its
integrated target; zero holds the position.

Wrench. The F/T sensor (``robot.sensor.force|torque``) reads in the sensor
site's frame, MuJoCo's sign (a hanging tool reads +m·g along world up;
gravity compensation does not remove it). MuJoCo computes sensors inside a
step, before integrating, so the reading is one physics step (≤ 2 ms) older
than ``q``. `true_wrench` is that reading. ``max_wrench`` tracks, at every
physics step, the peak magnitudes of the *tared* reading (DESIGN §11: what
the part feels, the tool's weight left out): the reading less the one at
`reset` (the robot still at home), as the control loop tares the sensor
at the start of a run (`workbench.coordination.cycle.Cycle.wrench`).

Devices. `devices` reports what the peripherals did, for ``run --json``
(`workbench.sim.peripherals.Peripheral`: a ``name`` and a ``report()``).

Order within `step`: pushes applied, physics, scheduled inputs, a pending
automatic grasp, peripherals (`Peripheral.update`), pacing.
"""

from __future__ import annotations

import math
import time as _time
import warnings
from collections.abc import Iterable, Sequence

import mujoco
import numpy as np

from ..errors import WorkbenchError
from ..kinematics.indices import contiguous
from ..robot.description import RobotDescription, robot_description
from .gripper import Gripper, add_grasp_welds
from .peripherals import Peripheral, Pose, default_peripherals
from .scene import (
    HOME_KEY,
    Robot,
    bodies,
    plant_spec,
    taught_frames,
)

MIN_RATE, MAX_RATE = 100.0, 1000.0
EE_KEY = "robot.ee_link"    # key of the flange in truth_frames (DESIGN §11's `frames`)
_REANCHOR = 0.1             # s behind wall clock after which realtime pacing gives up catching up


def _quat_of_mat(mat: np.ndarray) -> np.ndarray:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(mat, dtype=float).reshape(9))
    return quat


def check_rate(rate: object) -> float:
    """`rate` (Hz) as a float within `MIN_RATE`..`MAX_RATE`, else `WorkbenchError`."""
    try:
        value = float(rate)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise WorkbenchError(f"control rate must be a number, not {rate!r}") from None
    if not (MIN_RATE <= value <= MAX_RATE):
        raise WorkbenchError(f"control rate {value:g} Hz is outside "
                             f"{MIN_RATE:g}-{MAX_RATE:g} Hz")
    return value


class World:
    """`robot` (a name or its `RobotDescription`) in `scene`, stepped one control
    period (1 / `rate` s) at a time.

    `perturb` displaces workpiece bodies (world m) while taught frames stay
    nominal. `peripherals`: scripted IO devices (`Peripheral`); ``None`` means
    the scene's defaults (`default_peripherals`), ``[]`` none. `auto_grasp`:
    see `workbench.sim.gripper`. `realtime` paces `step` to the wall clock
    (settable later).

    Public state: ``model``, ``data`` (the plant); ``description``; ``rate``,
    ``period``, ``substeps``, ``physics_timestep``; the arm's ``arm_qpos``,
    ``arm_dofs``, ``arm_actuators`` (indices into qpos, qvel, ctrl: slices
    when consecutive), ``velocity_limit`` (n,) and ``position_limits`` (n, 2)
    from the plant's actuators and joints; ``gripper`` (`Gripper`);
    ``frames`` and ``bodies`` (the scene's taught frames and workpieces);
    ``peripherals``; ``overruns`` (times realtime pacing fell behind).
    """

    def __init__(self, robot: Robot = "panda", scene: str = "tabletop", rate: float = 250.0,
                 perturb: dict[str, tuple[float, float, float]] | None = None,
                 peripherals: Iterable[Peripheral] | None = None,
                 auto_grasp: bool = True, realtime: bool = False) -> None:
        rate = check_rate(rate)
        info = robot if isinstance(robot, RobotDescription) else robot_description(robot)
        self.description = info
        self.robot_name, self.scene_name = info.name, scene

        spec = plant_spec(info, scene, perturb)
        add_grasp_welds(spec, info.tool_body)
        with warnings.catch_warnings():   # MjSpec's empty-prefix warning of the attach
            warnings.filterwarnings("ignore", message=".*empty prefix.*")
            self.model: mujoco.MjModel = spec.compile()
        self.data: mujoco.MjData = mujoco.MjData(self.model)
        m = self.model

        scene_dt = float(m.opt.timestep)
        period = 1.0 / rate
        self.substeps = max(1, math.ceil(period / scene_dt - 1e-9))
        if abs(self.substeps * scene_dt - period) > 1e-12:
            m.opt.timestep = period / self.substeps
        self.physics_timestep = float(m.opt.timestep)
        self.rate, self.period = rate, period

        # ---- the arm
        jids = [m.joint(j).id for j in info.joints]
        acts = []
        for name, j in zip(info.joints, jids, strict=True):
            found = [a for a in range(m.nu) if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT
                     and m.actuator_trnid[a, 0] == j]
            if len(found) != 1:
                raise WorkbenchError(f"robot '{info.name}': joint '{name}' needs exactly one "
                                     f"actuator, has {len(found)}")
            acts.append(found[0])
        self.arm_qpos = contiguous([m.jnt_qposadr[j] for j in jids])
        self.arm_dofs = contiguous([m.jnt_dofadr[j] for j in jids])
        self.arm_actuators = contiguous(acts)
        self.velocity_limit = np.abs(m.actuator_ctrlrange[acts, 1]).copy()
        self.position_limits = m.jnt_range[jids].copy()   # (n, 2)

        # ---- sensor, gripper, frames, bodies
        if info.sensor_force is None or info.sensor_torque is None:
            raise WorkbenchError(f"robot '{info.name}' names no force/torque sensor "
                                 "(robot.sensor.force, robot.sensor.torque)", info.where)
        self._f_adr = m.sensor_adr[m.sensor(info.sensor_force).id]
        self._t_adr = m.sensor_adr[m.sensor(info.sensor_torque).id]
        self._wsl = contiguous(np.r_[self._f_adr:self._f_adr + 3, self._t_adr:self._t_adr + 3])
        self.wrench_index = self._wsl
        """Where ``data.sensordata`` holds the F/T reading ``[force; torque]``."""
        # the data's sensor and control arrays fetched once (each attribute read makes a new view)
        self._sensordata: np.ndarray = self.data.sensordata
        self._ctrl: np.ndarray = self.data.ctrl
        # the F/T reading as Python floats, per physics step: a view's tolist when the
        # reading is consecutive (MjData's arrays never move), else the gather's
        sensed = self._sensordata[self._wsl]
        self._wrench_floats = (sensed.tolist if isinstance(self._wsl, slice)
                               else lambda: self._sensordata[self._wsl].tolist())
        self.gripper = Gripper(m, self.data, info, auto_grasp)
        self._ee = m.body(info.ee_link).id
        self.frames = taught_frames(scene)
        self.bodies = bodies(scene)
        self._frame_ids = {f: m.site(f).id for f in self.frames}
        self._body_ids = {b: m.body(b).id for b in self.bodies}
        self._eq_data0 = m.eq_data.copy()
        self._lookup: dict[str, tuple[str, int]] = {}

        self._realtime = bool(realtime)
        self.peripherals: list[Peripheral] = list(
            default_peripherals(scene) if peripherals is None else peripherals)
        self.reset()

    # ------------------------------------------------------------- lifecycle

    def reset(self) -> None:
        """Back to the start: home posture, scene's grasp, time 0, IO cleared,
        scheduled inputs and pushes dropped, peaks zeroed, peripherals reset."""
        m, d = self.model, self.data
        m.eq_data[:] = self._eq_data0
        key = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, HOME_KEY)
        mujoco.mj_resetDataKeyframe(m, d, key)
        mujoco.mj_forward(m, d)
        self._outputs: dict[str, bool] = {}
        self._output_since: dict[str, float] = {}
        self._inputs: dict[str, bool] = {}
        self._schedule: list[tuple[float, int, str, bool]] = []
        self._pushes: list[tuple[int, np.ndarray, float]] = []
        self._pushed_bodies: set[int] = set()
        self._cycles = 0
        self._max_force = 0.0
        self._max_torque = 0.0
        self._tare = self.data.sensordata[self._wsl].tolist()   # at home: the tool's weight
        self.gripper.reset()
        self._anchor: tuple[float, float] | None = None
        self.overruns = 0
        for p in self.peripherals:
            self._reset_peripheral(p)

    def _reset_peripheral(self, p: Peripheral) -> None:
        reset = getattr(p, "reset", None)
        if callable(reset):
            reset(self)

    def add_peripheral(self, peripheral: Peripheral) -> None:
        """Attach a scripted IO device."""
        self.peripherals.append(peripheral)
        self._reset_peripheral(peripheral)

    @property
    def realtime(self) -> bool:
        """Whether `step` paces to the wall clock."""
        return self._realtime

    @realtime.setter
    def realtime(self, value: bool) -> None:
        self._realtime = bool(value)
        self._anchor = None

    def step(self) -> None:
        """One control period: pushes, physics, inputs, grasp, peripherals, pacing."""
        m, d = self.model, self.data
        if self._pushes or self._pushed_bodies:
            self._apply_pushes()
        # the peaks of the tared reading after every physics step (`max_wrench`), tracked
        # here in locals: no call and no attribute written per step (~0.15 µs each)
        mj_step, wrench = mujoco.mj_step, self._wrench_floats
        bx, by, bz, cx, cy, cz = self._tare
        peak_force, peak_torque = self._max_force, self._max_torque
        for _ in range(self.substeps):
            mj_step(m, d)
            fx, fy, fz, tx, ty, tz = wrench()
            fx, fy, fz, tx, ty, tz = fx - bx, fy - by, fz - bz, tx - cx, ty - cy, tz - cz
            f2 = fx * fx + fy * fy + fz * fz
            t2 = tx * tx + ty * ty + tz * tz
            if f2 > peak_force * peak_force:
                peak_force = math.sqrt(f2)
            if t2 > peak_torque * peak_torque:
                peak_torque = math.sqrt(t2)
        self._max_force, self._max_torque = peak_force, peak_torque
        self._cycles += 1
        schedule = self._schedule
        if schedule:  # the clock read only when something needs it
            now = float(d.time)
            while schedule and schedule[0][0] <= now + 1e-9:
                _, _, name, value = schedule.pop(0)
                self._inputs[name] = value
        self.gripper.after_step()
        if self.peripherals or self._realtime:
            now = float(d.time)
            for p in self.peripherals:
                p.update(self, now)
            if self._realtime:
                self._pace(now)

    # ------------------------------------------------------------- the arm's servos

    def set_arm_velocity(self, qdot: np.ndarray) -> None:
        """Set the arm servos' velocity targets (rad/s, joint order of the
        description), held until the next call; the plant clamps to its ranges."""
        self._ctrl[self.arm_actuators] = qdot

    # ------------------------------------------------------------- digital IO

    def set_output(self, name: str, value: bool) -> None:
        """The robot sets digital output `name` (devices see it at their next update)."""
        value = bool(value)
        if self._outputs.get(name) != value:
            self._output_since[name] = float(self.data.time)
        self._outputs[name] = value

    def outputs(self) -> dict[str, bool]:
        """The digital outputs as last set (a copy)."""
        return dict(self._outputs)

    def output_since(self, name: str) -> float | None:
        """The time output `name` took its current value (None if never set)."""
        return self._output_since.get(name)

    def inputs(self) -> dict[str, bool]:
        """The digital inputs now (a copy)."""
        return dict(self._inputs)

    def set_input(self, name: str, value: bool) -> None:
        """A device (peripheral, test) sets digital input `name` now."""
        self._inputs[name] = bool(value)

    def read_input(self, name: str) -> bool:
        """Digital input `name` now (False if undeclared)."""
        return self._inputs.get(name, False)

    def schedule_input(self, name: str, value: bool, at_time: float) -> None:
        """Input `name` takes `value` at the end of the first cycle whose time is
        ≥ `at_time` (s since reset). Declares the input (False) if new."""
        self._inputs.setdefault(name, False)
        self._schedule.append((float(at_time), len(self._schedule), name, bool(value)))
        self._schedule.sort()

    # ------------------------------------------------------------- pushes

    def apply_wrench(self, body: str, force: Sequence[float],
                     torque: Sequence[float] = (0.0, 0.0, 0.0), duration: float = 0.1) -> None:
        """Push `body` with `force` (N) and `torque` (Nm), world frame, at its
        centre of mass (MuJoCo's ``xfrc_applied``), from the next cycle for
        `duration` s (whole cycles; ``math.inf``: until `clear_wrenches`). Several
        pushes on a body add up."""
        bid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, body)
        if bid <= 0:
            raise WorkbenchError(f"unknown body '{body}'")
        w = np.concatenate([np.asarray(force, dtype=float).reshape(3),
                            np.asarray(torque, dtype=float).reshape(3)])
        self._pushes.append((bid, w, float(self.data.time) + float(duration)))
        self._pushed_bodies.add(bid)

    def clear_wrenches(self) -> None:
        """End every push now."""
        for b in self._pushed_bodies:
            self.data.xfrc_applied[b] = 0.0
        self._pushes, self._pushed_bodies = [], set()

    def _apply_pushes(self) -> None:
        if not self._pushes and not self._pushed_bodies:
            return
        d = self.data
        now = float(d.time)
        for b in self._pushed_bodies:
            d.xfrc_applied[b] = 0.0
        self._pushes = [p for p in self._pushes if now < p[2] - 1e-9]
        self._pushed_bodies = {b for b, _, _ in self._pushes}
        for b, w, _ in self._pushes:
            d.xfrc_applied[b] += w

    # ------------------------------------------------------------- pacing

    def _pace(self, now: float) -> None:
        wall = _time.perf_counter()
        if self._anchor is None:
            self._anchor = (wall, now)
            return
        target = self._anchor[0] + (now - self._anchor[1])
        if target > wall:
            _time.sleep(target - wall)
        elif wall - target > _REANCHOR:
            self.overruns += 1
            self._anchor = (wall, now)

    # ------------------------------------------------------------- ground truth

    def true_wrench(self) -> np.ndarray:
        """The F/T sensor's noise- and bias-free reading ``[force; torque]`` (a copy)."""
        return self._sensordata[self._wsl].copy()

    @property
    def max_wrench(self) -> dict[str, float]:
        """Peak noise-free |force| (N) and |torque| (Nm) of the tared sensor reading
        (less the reading at reset) since reset, over every physics step."""
        return {"force": self._max_force, "torque": self._max_torque}

    def devices(self) -> dict[str, dict[str, object]]:
        """What the peripherals did since reset, by device name: each one's
        ``report()`` (``{"screwdriver": {"driven": ["screw_1", ...]}}``); devices
        without a ``name`` and ``report`` are left out."""
        out: dict[str, dict[str, object]] = {}
        for p in self.peripherals:
            name, report = getattr(p, "name", None), getattr(p, "report", None)
            if name and callable(report):
                out[str(name)] = report()
        return out

    def truth_pose(self, name: str) -> Pose:
        """World pose of site or body `name` (sites first)."""
        d = self.data
        found = self._lookup.get(name)
        if found is None:
            m = self.model
            sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, name)
            bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
            found = ("site", sid) if sid >= 0 else ("body", bid) if bid >= 0 else ("", -1)
            self._lookup[name] = found
        kind, i = found
        if kind == "site":
            return d.site_xpos[i].copy(), _quat_of_mat(d.site_xmat[i])
        if kind == "body":
            return d.xpos[i].copy(), d.xquat[i].copy()
        raise WorkbenchError(f"no site or body '{name}' in the plant")

    def truth_frames(self) -> dict[str, Pose]:
        """World pose of every taught frame of the scene (where the application
        believes things are; world ones stay nominal under `perturb`) and of the
        flange under ``"robot.ee_link"``."""
        d = self.data
        out = {f: (d.site_xpos[s].copy(), _quat_of_mat(d.site_xmat[s]))
               for f, s in self._frame_ids.items()}
        out[EE_KEY] = (d.xpos[self._ee].copy(), d.xquat[self._ee].copy())
        return out

    def truth_bodies(self) -> dict[str, Pose]:
        """World pose of every workpiece body of the scene."""
        d = self.data
        return {b: (d.xpos[i].copy(), d.xquat[i].copy()) for b, i in self._body_ids.items()}

    @property
    def sim_time(self) -> float:
        """Simulated seconds since reset."""
        return float(self.data.time)

    @property
    def cycles(self) -> int:
        """Control cycles since reset."""
        return self._cycles
