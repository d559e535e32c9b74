"""The simulated robot: a MuJoCo plant behind `RobotInterface` (DESIGN §8).

What the controller gets (`read`, `command`, IO, gripper) is what a real
driver gives. Everything else here is simulation-only and marked so: test
hooks (`schedule_input`, `apply_wrench`, `grasp`, `release_grasp`), the
peripherals' wiring (`set_input`, `truth_pose`) and ground truth for reports
(`truth_frames`, `truth_bodies`, `max_wrench`, `sim_time`, `cycles`).

Timing. One control cycle is ``substeps`` physics steps. The scene's timestep
(2 ms) is kept when the control period is a multiple of it (100, 125, 250,
500 Hz); otherwise the physics timestep is made finer,
``period / ceil(period / scene timestep)``, so that the control rate is
exactly the one asked for (1000 Hz → 1 ms steps; 300 Hz → 2 steps of
1.667 ms). ``physics_timestep`` and ``substeps`` say what was chosen.

Joint velocity interface. The arm's actuators are integrated-velocity servos
(``ctrl`` = joint velocity, activation = position target, clamped to the joint
range) with gravity compensation on every body: a commanded ``qdot`` is
clipped to the velocity limits (the actuators' ``ctrlrange``) and tracked with
a small lag of the position behind its integrated target; zero holds the
position.

Wrench. ``ft_force``/``ft_torque`` in the sensor site's frame, MuJoCo's sign
(a hanging tool reads +m·g along world up; gravity compensation does not
remove it). MuJoCo computes sensors inside a step, before integrating, so the
reading is one physics step (≤ 2 ms) older than ``q``. Noise (Gaussian,
``wrench_noise`` σ: a scalar for all six components or six values) and
``wrench_bias`` are added once per cycle from a generator seeded with
``seed``: the same seed gives the same readings however often `read` is
called. ``max_wrench`` tracks the noise-free peak magnitudes at every physics
step.

Grasping. Each free workpiece body gets a weld equality to the robot's tool
body: the scene's own ``grasp`` weld (active at start when the scene holds a
part) and, for the other free bodies, inactive welds ``grasp_<body>``.
`grasp(body)` welds a body where it is now relative to the hand;
`release_grasp` frees it. With ``auto_grasp`` (default) the gripper does it
as a real one would by friction, but reliably: after a closing command, once
the fingers stop, a free workpiece touching both fingers is welded; a
command opening the fingers more than ``RELEASE_MARGIN`` beyond the width
they held the part at releases the weld at once.
"""

from __future__ import annotations

import math
import time as _time
import warnings
from collections.abc import Iterable, Sequence
from typing import Protocol

import mujoco
import numpy as np

from workbench.errors import WorkbenchError
from workbench.robot.interface import RobotInterface, RobotState
from workbench.sim.scene import (
    HOME_KEY,
    _finger_joints,
    bodies,
    plant_spec,
    robot_info,
    taught_frames,
)

MIN_RATE, MAX_RATE = 100.0, 1000.0
RELEASE_MARGIN = 0.001      # m of finger opening beyond the held width that releases a weld
GRIPPER_STILL = 2e-3        # m/s: fingers slower than this are not moving
GRIPPER_SETTLE = 0.02       # s after a gripper command during which it counts as moving
EE_KEY = "robot.ee_link"    # key of the flange in truth_frames (DESIGN §11's `frames`)
_REANCHOR = 0.1             # s behind wall clock after which realtime pacing gives up catching up

Pose = tuple[np.ndarray, np.ndarray]    # position (3,), quaternion w x y z (4,)


class Peripheral(Protocol):
    """A scripted device wired to the simulated robot's digital IO.

    `update` is called at the end of every control cycle (after physics) with
    the simulation time; it may read ``robot.outputs()``, ``robot.output_since``
    and the plant (``robot.truth_pose``) and set inputs with ``robot.set_input``.
    An optional ``reset(robot)`` is called when the peripheral is attached and
    on every `MujocoRobot.reset`: declare inputs (False) and clear state there.
    """

    def update(self, robot: MujocoRobot, time: float) -> None: ...


def _quat_of_mat(mat: np.ndarray) -> np.ndarray:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(mat, dtype=float).reshape(9))
    return quat


class MujocoRobot(RobotInterface):
    """`robot` in `scene`, simulated by MuJoCo, driven at `rate` Hz.

    `perturb` displaces workpiece bodies (world m) while taught frames stay
    nominal. `peripherals`: scripted IO devices (`Peripheral`); ``None`` means
    the scene's defaults (`workbench.robot.peripherals.default_peripherals`),
    ``[]`` none. `realtime` paces `wait_cycle` to the wall clock (settable
    later); headless runs go as fast as the CPU allows.

    Attributes besides `RobotInterface`'s: ``velocity_limit`` (n,) and
    ``position_limits`` (n, 2) — what a driver's datasheet gives; ``substeps``,
    ``physics_timestep``; ``info`` (the robot's `RobotInfo`). ``model`` and
    ``data`` are the plant: simulation, tests and reports only, never the
    controller.
    """

    def __init__(self, robot: str = "panda", scene: str = "tabletop", rate: float = 250.0,
                 perturb: dict[str, tuple[float, float, float]] | None = None,
                 wrench_noise: float | Sequence[float] = 0.0,
                 wrench_bias: np.ndarray | Sequence[float] | None = None,
                 seed: int = 0, realtime: bool = False,
                 peripherals: Iterable[Peripheral] | None = None,
                 auto_grasp: bool = True) -> None:
        try:
            rate = float(rate)
        except (TypeError, ValueError):
            raise WorkbenchError(f"control rate must be a number, not {rate!r}") from None
        if not (MIN_RATE <= rate <= MAX_RATE):
            raise WorkbenchError(f"control rate {rate:g} Hz is outside "
                                 f"{MIN_RATE:g}-{MAX_RATE:g} Hz")
        self.robot_name, self.scene_name = robot, scene
        self.info = robot_info(robot)
        self.joints = list(self.info.joints)
        self.seed = int(seed)
        self.auto_grasp = bool(auto_grasp)

        spec = plant_spec(robot, scene, perturb)
        self._add_welds(spec, self.info.tool_body)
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
        jids = [m.joint(j).id for j in self.joints]
        self._qadr = np.array([m.jnt_qposadr[j] for j in jids])
        self._dadr = np.array([m.jnt_dofadr[j] for j in jids])
        acts = []
        for name, j in zip(self.joints, jids, strict=True):
            found = [a for a in range(m.nu) if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT
                     and m.actuator_trnid[a, 0] == j]
            if len(found) != 1:
                raise WorkbenchError(f"robot '{robot}': joint '{name}' needs exactly one "
                                     f"actuator, has {len(found)}")
            acts.append(found[0])
        self._acts = np.array(acts)
        self._qsl = self._as_slice(self._qadr)
        self._dsl = self._as_slice(self._dadr)
        self._asl = self._as_slice(self._acts)
        self.velocity_limit = np.abs(m.actuator_ctrlrange[self._acts, 1]).copy()
        self._vneg = -self.velocity_limit
        self.position_limits = m.jnt_range[jids].copy()   # (n, 2)

        # ---- gripper, sensor, frames, bodies
        self._grip_act = m.actuator(self.info.gripper_actuator).id
        self._grip_range = m.actuator_ctrlrange[self._grip_act].copy()
        fingers = _finger_joints(m, self.info)
        self._finger_qadr = [int(m.jnt_qposadr[j]) for j in fingers]
        self._finger_dadr = [int(m.jnt_dofadr[j]) for j in fingers]
        self._finger_bodies = [int(m.jnt_bodyid[j]) for j in fingers]
        self._f_adr = m.sensor_adr[m.sensor("ft_force").id]
        self._t_adr = m.sensor_adr[m.sensor("ft_torque").id]
        self._wsl = self._as_slice(np.r_[self._f_adr:self._f_adr + 3, self._t_adr:self._t_adr + 3])
        self._ee = m.body(self.info.ee_link).id
        self._hand = m.body(self.info.tool_body).id
        self.frames = taught_frames(scene)
        self.bodies = bodies(scene)
        self._frame_ids = {f: m.site(f).id for f in self.frames}
        self._body_ids = {b: m.body(b).id for b in self.bodies}
        self._welds = {}          # free body name -> equality id
        for e in range(m.neq):
            if m.eq_type[e] == mujoco.mjtEq.mjEQ_WELD and m.eq_obj1id[e] == self._hand:
                self._welds[m.body(m.eq_obj2id[e]).name] = e
        self._eq_data0 = m.eq_data.copy()
        self._lookup: dict[str, tuple[str, int]] = {}
        gw = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_NUMERIC, "grasp_width")
        self._scene_grasp_width = float(m.numeric_data[m.numeric_adr[gw]]) if gw >= 0 else None

        # ---- noise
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

        self._realtime = bool(realtime)
        if peripherals is None:
            from workbench.robot.peripherals import default_peripherals
            peripherals = default_peripherals(scene)
        self.peripherals: list[Peripheral] = list(peripherals)
        self.reset()

    # ------------------------------------------------------------- building

    @staticmethod
    def _as_slice(idx: np.ndarray) -> slice | np.ndarray:
        """A slice for consecutive indices (cheaper to read), else the indices."""
        if len(idx) and (np.diff(idx) == 1).all():
            return slice(int(idx[0]), int(idx[-1]) + 1)
        return idx

    @staticmethod
    def _add_welds(spec: mujoco.MjSpec, tool_body: str) -> None:
        """An inactive weld ``grasp_<body>`` (tool body → body) for every free body
        that has none yet; the scene's ``grasp`` weld keeps its name."""
        welded = {eq.name2 for eq in spec.equalities if eq.type == mujoco.mjtEq.mjEQ_WELD}
        for body in spec.bodies:
            free = any(j.type == mujoco.mjtJoint.mjJNT_FREE for j in body.joints)
            if free and body.name not in welded:
                spec.add_equality(name=f"grasp_{body.name}", type=mujoco.mjtEq.mjEQ_WELD,
                                  objtype=mujoco.mjtObj.mjOBJ_BODY, name1=tool_body,
                                  name2=body.name, active=False, solref=[0.004, 1])

    # ------------------------------------------------------------- lifecycle

    def reset(self) -> None:
        """Back to the start: home posture, scene's grasp, time 0, IO cleared,
        scheduled inputs and pushes dropped, peaks zeroed, noise re-seeded,
        peripherals reset."""
        m, d = self.model, self.data
        m.eq_data[:] = self._eq_data0
        key = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, HOME_KEY)
        mujoco.mj_resetDataKeyframe(m, d, key)
        mujoco.mj_forward(m, d)
        self._rng = np.random.default_rng(self.seed)
        self._outputs: dict[str, bool] = {}
        self._output_since: dict[str, float] = {}
        self._inputs: dict[str, bool] = {}
        self._schedule: list[tuple[float, int, str, bool]] = []
        self._pushes: list[tuple[int, np.ndarray, float]] = []
        self._pushed_bodies: set[int] = set()
        self._cycles = 0
        self._max_force = 0.0
        self._max_torque = 0.0
        self._grip_target = float(d.ctrl[self._grip_act])
        self._grip_time = -1.0
        self._grasp_pending = False
        held = self.held
        self._held_width = (self._scene_grasp_width if held is not None
                            and self._scene_grasp_width is not None
                            else (self._opening() if held is not None else None))
        self._anchor: tuple[float, float] | None = None
        self.overruns = 0
        self._track_peak()
        self._sample_wrench()
        for p in self.peripherals:
            self._reset_peripheral(p)

    def _reset_peripheral(self, p: Peripheral) -> None:
        reset = getattr(p, "reset", None)
        if callable(reset):
            reset(self)

    def add_peripheral(self, peripheral: Peripheral) -> None:
        """Attach a scripted IO device (sim only)."""
        self.peripherals.append(peripheral)
        self._reset_peripheral(peripheral)

    @property
    def realtime(self) -> bool:
        """Whether `wait_cycle` paces to the wall clock."""
        return self._realtime

    @realtime.setter
    def realtime(self, value: bool) -> None:
        self._realtime = bool(value)
        self._anchor = None

    # ------------------------------------------------------------- RobotInterface

    def read(self) -> RobotState:
        d = self.data
        return RobotState(d.time, d.qpos[self._qsl].copy(), d.qvel[self._dsl].copy(),
                          self._wrench.copy(), dict(self._inputs), self._opening())

    def command(self, qdot: np.ndarray) -> None:
        qdot = np.asarray(qdot, dtype=float)
        if qdot.shape != self._vneg.shape:
            raise WorkbenchError(f"joint velocity command must have shape ({len(self.joints)},), "
                                 f"not {qdot.shape}")
        if not math.isfinite(float(qdot.sum())):   # any NaN or ±inf
            self.data.ctrl[self._asl] = 0.0
            raise WorkbenchError("joint velocity command is not finite; commanded zero")
        self.data.ctrl[self._asl] = np.minimum(np.maximum(qdot, self._vneg), self.velocity_limit)

    def set_output(self, name: str, value: bool) -> None:
        value = bool(value)
        if self._outputs.get(name) != value:
            self._output_since[name] = float(self.data.time)
        self._outputs[name] = value

    def outputs(self) -> dict[str, bool]:
        return dict(self._outputs)

    def gripper(self, opening: float) -> None:
        """Command each finger's opening (m), clipped to the gripper's range.

        Sim: with a part held, opening more than `RELEASE_MARGIN` beyond the held
        width releases its weld now; with ``auto_grasp``, closing arms a grasp that
        welds a free workpiece touching both fingers once they stop."""
        lo, hi = self._grip_range
        opening = float(np.clip(float(opening), lo, hi))
        self.data.ctrl[self._grip_act] = opening
        self._grip_target = opening
        self._grip_time = float(self.data.time)
        if self._held_width is not None and opening > self._held_width + RELEASE_MARGIN:
            self.release_grasp()
        if self.auto_grasp and self.held is None and opening < self._opening() - 1e-4:
            self._grasp_pending = True

    def gripper_moving(self) -> bool:
        v = self.data.qvel
        speed = max(abs(float(v[i])) for i in self._finger_dadr)  # any finger still moving
        if speed > GRIPPER_STILL:
            return True
        recent = self.data.time - self._grip_time < GRIPPER_SETTLE
        return bool(recent and abs(self._grip_target - self._opening()) > 2e-4)

    def wait_cycle(self) -> None:
        m, d = self.model, self.data
        self._apply_pushes()
        for _ in range(self.substeps):
            mujoco.mj_step(m, d)
            self._track_peak()
        self._cycles += 1
        now = float(d.time)
        while self._schedule and self._schedule[0][0] <= now + 1e-9:
            _, _, name, value = self._schedule.pop(0)
            self._inputs[name] = value
        if self._grasp_pending and not self.gripper_moving():
            self._grasp_pending = False
            touching = self._touching_both_fingers()
            if touching is not None:
                self.grasp(touching)
        for p in self.peripherals:
            p.update(self, now)
        self._sample_wrench()
        if self._realtime:
            self._pace(now)

    # ------------------------------------------------------------- internals

    def _opening(self) -> float:
        q = self.data.qpos
        return float(sum(q[i] for i in self._finger_qadr)) / len(self._finger_qadr)

    def _track_peak(self) -> None:
        s = self.data.sensordata
        fx, fy, fz = s[self._f_adr:self._f_adr + 3].tolist()
        tx, ty, tz = s[self._t_adr:self._t_adr + 3].tolist()
        f2 = fx * fx + fy * fy + fz * fz
        t2 = tx * tx + ty * ty + tz * tz
        if f2 > self._max_force * self._max_force:
            self._max_force = math.sqrt(f2)
        if t2 > self._max_torque * self._max_torque:
            self._max_torque = math.sqrt(t2)

    def _true_wrench(self) -> np.ndarray:
        return self.data.sensordata[self._wsl].copy()

    def _sample_wrench(self) -> None:
        w = self._true_wrench()
        w += self._bias
        if self._noise.any():
            w += self._rng.normal(0.0, 1.0, 6) * self._noise
        self._wrench = w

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

    def _touching_both_fingers(self) -> str | None:
        m, d = self.model, self.data
        n = d.ncon
        if n == 0:
            return None
        pair = m.geom_bodyid[d.contact.geom[:n]]        # (n, 2) body ids
        for name, e in self._welds.items():
            b = m.eq_obj2id[e]
            if all(((pair[:, 0] == f) & (pair[:, 1] == b)).any()
                   or ((pair[:, 1] == f) & (pair[:, 0] == b)).any()
                   for f in self._finger_bodies):
                return name
        return None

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

    # ------------------------------------------------------------- sim-only hooks

    def set_input(self, name: str, value: bool) -> None:
        """Sim only (peripherals, tests): set digital input `name` now."""
        self._inputs[name] = bool(value)

    def read_input(self, name: str) -> bool:
        """Sim only: digital input `name` now (False if undeclared)."""
        return self._inputs.get(name, False)

    def output_since(self, name: str) -> float | None:
        """Sim only: the time output `name` took its current value (None if never set)."""
        return self._output_since.get(name)

    def schedule_input(self, name: str, value: bool, at_time: float) -> None:
        """Test hook: input `name` takes `value` at the end of the first cycle whose
        time is ≥ `at_time` (s since reset). Declares the input (False) if new."""
        self._inputs.setdefault(name, False)
        self._schedule.append((float(at_time), len(self._schedule), name, bool(value)))
        self._schedule.sort()

    def apply_wrench(self, body: str, force: Sequence[float],
                     torque: Sequence[float] = (0.0, 0.0, 0.0), duration: float = 0.1) -> None:
        """Test hook: push `body` with `force` (N) and `torque` (Nm), world frame,
        at its centre of mass (MuJoCo's ``xfrc_applied``), from the next cycle for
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
        """Test hook: end every push now."""
        for b in self._pushed_bodies:
            self.data.xfrc_applied[b] = 0.0
        self._pushes, self._pushed_bodies = [], set()

    @property
    def held(self) -> str | None:
        """Sim only: the workpiece body welded to the hand, or None."""
        for name, e in self._welds.items():
            if self.data.eq_active[e]:
                return name
        return None

    def grasp(self, body: str | None = None) -> None:
        """Sim hook: weld `body` to the hand where it is now (default: the body of
        the scene's ``grasp`` weld, or the only free workpiece). Releases any other."""
        if body is None:
            default = [n for n, e in self._welds.items()
                       if self.model.equality(e).name == "grasp"] or list(self._welds)
            if len(default) != 1:
                raise WorkbenchError("grasp(): name the body; free workpieces: "
                                     + ", ".join(self._welds))
            body = default[0]
        if body not in self._welds:
            raise WorkbenchError(f"cannot grasp '{body}'; free workpieces: "
                                 + (", ".join(self._welds) or "none"))
        self.release_grasp()
        m, d = self.model, self.data
        e, b, h = self._welds[body], m.body(body).id, self._hand
        rh = d.xmat[h].reshape(3, 3)
        m.eq_data[e, 0:3] = 0.0
        m.eq_data[e, 3:6] = rh.T @ (d.xpos[b] - d.xpos[h])
        inv = np.empty(4)
        mujoco.mju_negQuat(inv, d.xquat[h])
        rel = np.empty(4)
        mujoco.mju_mulQuat(rel, inv, d.xquat[b])
        m.eq_data[e, 6:10] = rel
        d.eq_active[e] = 1
        self._held_width = self._opening()
        self._grasp_pending = False

    def release_grasp(self) -> None:
        """Sim hook: deactivate every grasp weld (the part is free)."""
        for e in self._welds.values():
            self.data.eq_active[e] = 0
        self._held_width = None

    # ------------------------------------------------------------- ground truth

    def truth_pose(self, name: str) -> Pose:
        """Sim only: world pose of site or body `name` (sites first)."""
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
        """Ground truth: world pose of every taught frame of the scene (where the
        application believes things are; world ones stay nominal under `perturb`)
        and of the flange under ``"robot.ee_link"``."""
        d = self.data
        out = {f: (d.site_xpos[s].copy(), _quat_of_mat(d.site_xmat[s]))
               for f, s in self._frame_ids.items()}
        out[EE_KEY] = (d.xpos[self._ee].copy(), d.xquat[self._ee].copy())
        return out

    def truth_bodies(self) -> dict[str, Pose]:
        """Ground truth: world pose of every workpiece body of the scene."""
        d = self.data
        return {b: (d.xpos[i].copy(), d.xquat[i].copy()) for b, i in self._body_ids.items()}

    @property
    def max_wrench(self) -> dict[str, float]:
        """Peak noise-free |force| (N) and |torque| (Nm) at the sensor since reset,
        over every physics step."""
        return {"force": self._max_force, "torque": self._max_torque}

    @property
    def sim_time(self) -> float:
        """Simulated seconds since reset."""
        return float(self.data.time)

    @property
    def cycles(self) -> int:
        """Control cycles since reset."""
        return self._cycles

    def true_wrench(self) -> np.ndarray:
        """Sim only: the noise- and bias-free wrench reading."""
        return self._true_wrench()
