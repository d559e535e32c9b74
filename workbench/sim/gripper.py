"""The simulated parallel gripper and its grasps.

Grasping. Each free workpiece body gets a weld equality to the robot's tool
body: the scene's own ``grasp`` weld (active at start when the scene holds a
part) and, for the other free bodies, inactive welds ``grasp_<body>``
(`add_grasp_welds`, before the plant is compiled). `Gripper.grasp(body)`
welds a body where it is now relative to the hand; `release` frees it. With
``auto_grasp`` (default) the gripper does it as a real one would by friction,
but reliably: after a closing command, once the fingers stop, a free
workpiece touching both fingers is welded; a command opening the fingers more
than `RELEASE_MARGIN` beyond the width they held the part at releases the
weld at once.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from ..errors import WorkbenchError
from ..kinematics.indices import contiguous
from ..robot.description import RobotDescription
from .scene import finger_joints

RELEASE_MARGIN = 0.001      # m of finger opening beyond the held width that releases a weld
GRIPPER_STILL = 2e-3        # m/s: fingers slower than this are not moving
GRIPPER_SETTLE = 0.02       # s after a gripper command during which it counts as moving


def add_grasp_welds(spec: mujoco.MjSpec, tool_body: str) -> None:
    """An inactive weld ``grasp_<body>`` (tool body → body) for every free body
    that has none yet; the scene's ``grasp`` weld keeps its name."""
    welded = {eq.name2 for eq in spec.equalities if eq.type == mujoco.mjtEq.mjEQ_WELD}
    for body in spec.bodies:
        free = any(j.type == mujoco.mjtJoint.mjJNT_FREE for j in body.joints)
        if free and body.name not in welded:
            spec.add_equality(name=f"grasp_{body.name}", type=mujoco.mjtEq.mjEQ_WELD,
                              objtype=mujoco.mjtObj.mjOBJ_BODY, name1=tool_body,
                              name2=body.name, active=False, solref=[0.004, 1])


class Gripper:
    """The robot's parallel gripper in the plant `model`/`data` (welds added by
    `add_grasp_welds`): finger commands, motion, and the grasp welds.

    `reset` after the plant is reset; `after_step` once per control cycle,
    after physics (it completes a pending automatic grasp).
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData,
                 robot: RobotDescription, auto_grasp: bool = True) -> None:
        self.model, self.data = model, data
        self.auto_grasp = bool(auto_grasp)
        m = model
        self._act = m.actuator(robot.gripper_actuator).id
        self.range = m.actuator_ctrlrange[self._act].copy()
        """The commandable finger openings (m): (lowest, highest)."""
        fingers = finger_joints(m, robot)
        self._qadr = [int(m.jnt_qposadr[j]) for j in fingers]
        # the fingers' positions as Python floats: a view's tolist when they are consecutive
        # (MjData's arrays never move; each data.qpos read makes a new view), else one by one
        index, qpos = contiguous(self._qadr), data.qpos
        self._finger_q: Callable[[], list[float]] = (
            qpos[index].tolist if isinstance(index, slice)
            else lambda: [qpos.item(i) for i in self._qadr])
        self._dadr = [int(m.jnt_dofadr[j]) for j in fingers]
        self._bodies = [int(m.jnt_bodyid[j]) for j in fingers]
        self._hand = m.body(robot.tool_body).id
        self._welds: dict[str, int] = {}          # free body name -> equality id
        for e in range(m.neq):
            if m.eq_type[e] == mujoco.mjtEq.mjEQ_WELD and m.eq_obj1id[e] == self._hand:
                self._welds[m.body(m.eq_obj2id[e]).name] = e
        gw = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_NUMERIC, "grasp_width")
        self._scene_grasp_width = float(m.numeric_data[m.numeric_adr[gw]]) if gw >= 0 else None

    def reset(self) -> None:
        """Take the grasp and the finger command from ``data`` (call after the plant
        was reset, its welds' poses restored)."""
        self._target = float(self.data.ctrl[self._act])
        self._time = -1.0
        self._pending = False
        held = self.held
        self._held_width = (self._scene_grasp_width if held is not None
                            and self._scene_grasp_width is not None
                            else (self.opening() if held is not None else None))

    # ------------------------------------------------------------- the fingers

    def opening(self) -> float:
        """The measured opening of each finger (m)."""
        # Python floats: the same sum as numpy's scalars, in the same order, bit for bit
        return float(sum(self._finger_q())) / len(self._qadr)

    def command(self, opening: float) -> None:
        """Command each finger's opening (m), clipped to the gripper's range.

        With a part held, opening more than `RELEASE_MARGIN` beyond the held
        width releases its weld now; with ``auto_grasp``, closing arms a grasp
        that welds a free workpiece touching both fingers once they stop."""
        lo, hi = self.range
        opening = float(np.clip(float(opening), lo, hi))
        self.data.ctrl[self._act] = opening
        self._target = opening
        self._time = float(self.data.time)
        if self._held_width is not None and opening > self._held_width + RELEASE_MARGIN:
            self.release()
        if self.auto_grasp and self.held is None and opening < self.opening() - 1e-4:
            self._pending = True

    def moving(self) -> bool:
        """Whether the fingers are still moving after the last command."""
        v = self.data.qvel
        speed = max(abs(float(v[i])) for i in self._dadr)  # any finger still moving
        if speed > GRIPPER_STILL:
            return True
        recent = self.data.time - self._time < GRIPPER_SETTLE
        return bool(recent and abs(self._target - self.opening()) > 2e-4)

    def after_step(self) -> None:
        """Weld the part the fingers closed on, once they stopped (``auto_grasp``)."""
        if self._pending and not self.moving():
            self._pending = False
            touching = self._touching_both_fingers()
            if touching is not None:
                self.grasp(touching)

    # ------------------------------------------------------------- grasps

    @property
    def workpieces(self) -> list[str]:
        """The free bodies the gripper can hold."""
        return list(self._welds)

    @property
    def held(self) -> str | None:
        """The workpiece body welded to the hand, or None."""
        for name, e in self._welds.items():
            if self.data.eq_active[e]:
                return name
        return None

    def grasp(self, body: str | None = None) -> None:
        """Weld `body` to the hand where it is now (default: the body of the
        scene's ``grasp`` weld, or the only free workpiece). Releases any other."""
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
        self.release()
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
        self._held_width = self.opening()
        self._pending = False

    def release(self) -> None:
        """Deactivate every grasp weld (the part is free)."""
        for e in self._welds.values():
            self.data.eq_active[e] = 0
        self._held_width = None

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
                   for f in self._bodies):
                return name
        return None
