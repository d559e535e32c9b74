"""Named frames of the controller's kinematic model, and temporary frames.

A `FrameTree` wraps a `mink.Configuration` built on a *kinematic* MuJoCo model
(the controller's copy, never the simulated plant). Its frames are

- the model's bodies and sites, by name (robot links such as ``panda_link0``,
  the flange site ``panda_flange``, taught-frame sites such as ``grip_point``
  or ``component_1``). A site and a body may share a name (a taught frame
  ``component_1`` beside a body ``component_1``): the name then means the
  site, and the body is reached as ``body:component_1``;
- temporary frames added at run time (`add_frame`, `copy_frame`), each fixed
  relative to a parent frame and moving with it, removed with `remove_frame`.

Only the arm joints named at construction are controlled coordinates:
`jacobian` has one column per arm joint, in the order given; other joints
(gripper fingers) keep whatever position `update` last set and have no column.

Velocity convention: a frame's Jacobian maps arm joint velocities to the
frame's spatial velocity ``[v; omega]`` (6 x n): ``v`` is the velocity of the
frame's origin and ``omega`` its angular velocity, both in world axes
(MuJoCo's ``mj_jac``, pinocchio's ``LOCAL_WORLD_ALIGNED``).

`update` runs ``mj_kinematics`` and ``mj_comPos`` only -- what poses and
Jacobians need -- not ``mj_makeConstraint`` as `mink.Configuration.update`
does for models with equality constraints (the Panda's finger coupling).
It also empties ``evaluations``, what kinematic loops evaluated at the
configuration before (loops of the same chains share one evaluation a cycle).
Call ``configuration.update()`` if mink's equality tasks share the tree's
configuration.

MuJoCo was measured faster here than a pinocchio model of the same MJCF once
the Python overhead is counted (both a few microseconds), and it keeps every
site, world-fixed ones included, so the tree uses MuJoCo through mink.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from functools import partial

import mink
import mujoco
import numpy as np
import pinocchio as pin

from ..errors import WorkbenchError
from .indices import contiguous

_BODY_PREFIX = "body:"
# MuJoCo's functions, looked up once (called every cycle)
_kinematics, _com_pos, _jac = mujoco.mj_kinematics, mujoco.mj_comPos, mujoco.mj_jac


@dataclass(slots=True)
class Frame:
    """One named frame: a model body or site, or a temporary frame.

    A handle from `FrameTree.frame`: hold it to skip the name lookup on every
    cycle (`FrameTree.relative_jacobian_and_pose`). Its fields are the tree's
    bookkeeping; read poses through the tree, not from them.

    `rotation` and `translation` are the pose relative to `anchor`, or the
    world pose when `anchor` is None: for model frames, views into the MuJoCo
    data (refreshed by every `FrameTree.update`); for a temporary frame on a
    moving parent, its fixed pose in the nearest model frame it hangs from
    (one composition per lookup, however deep the temporary frames nest); for
    one that never moves, its world pose, computed once.
    """

    name: str
    kind: str  # "body", "site" or "temporary"
    body: int  # the MuJoCo body this frame moves with
    fixed: bool  # welded to the world: never moves, zero Jacobian
    rotation: np.ndarray
    translation: np.ndarray
    parent: Frame | None = None  # temporary frames: the frame they were added to
    anchor: Frame | None = None  # the model frame the pose is relative to


class FrameTree:
    """Named frames over a kinematic MuJoCo model, posed by the arm's joints.

    Call `update(q)` once per control cycle; `pose`, `relative` and
    `jacobian` then read the frames at that configuration.
    """

    def __init__(self, model: mujoco.MjModel | mink.Configuration,
                 joints: Sequence[str]) -> None:
        """Build the tree.

        Args:
            model: the controller's kinematic model, or a mink configuration of it.
            joints: names of the arm joints, the controlled coordinates, in order.
        """
        if isinstance(model, mink.Configuration):
            self.configuration = model
        else:
            self.configuration = mink.Configuration(model)
        self.model = self.configuration.model
        self.data = self.configuration.data
        m = self.model
        self.joints: tuple[str, ...] = tuple(joints)
        self._n_joints = len(self.joints)
        joint_ids = []
        for name in self.joints:
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
            if jid < 0:
                known = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j)
                         for j in range(m.njnt)]
                raise WorkbenchError(f"unknown joint {name!r}{_suggest(name, known)}")
            if int(m.jnt_type[jid]) not in (int(mujoco.mjtJoint.mjJNT_HINGE),
                                            int(mujoco.mjtJoint.mjJNT_SLIDE)):
                raise WorkbenchError(f"joint {name!r} is not a hinge or slide joint")
            joint_ids.append(jid)
        qpos = np.array([m.jnt_qposadr[j] for j in joint_ids], dtype=int)
        dofs = np.array([m.jnt_dofadr[j] for j in joint_ids], dtype=int)
        self._qpos_index: slice | np.ndarray = contiguous(qpos)
        self._dof_index: slice | np.ndarray = contiguous(dofs)
        self._jac_buffer = np.zeros((6, m.nv))  # mj_jac's [jacp; jacr]
        # its views, made once: mj_jac's two outputs, and the arm's columns when consecutive
        self._jac_rows = (self._jac_buffer[:3], self._jac_buffer[3:])
        self._jac_arm = (self._jac_buffer[:, self._dof_index]
                         if isinstance(self._dof_index, slice) else None)
        self._qpos = self.data.qpos  # views into the MuJoCo data, fetched once
        weld = m.body_weldid
        body_rotations = self.data.xmat.reshape(m.nbody, 3, 3)
        site_rotations = self.data.site_xmat.reshape(m.nsite, 3, 3)
        self._frames: dict[str, Frame] = {}
        for b in range(m.nbody):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
            if name:
                frame = Frame(name, "body", b, bool(weld[b] == 0), body_rotations[b],
                               self.data.xpos[b])
                self._frames[name] = frame
                self._frames[_BODY_PREFIX + name] = frame
        for i in range(m.nsite):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_SITE, i)
            if name:
                body = int(m.site_bodyid[i])
                self._frames[name] = Frame(name, "site", body, bool(weld[body] == 0),
                                            site_rotations[i], self.data.site_xpos[i])
        self.evaluations: dict[int, object] = {}
        """What was evaluated at the current configuration, by `evaluation_token`
        (kinematic loops of the same chains share one evaluation a cycle); emptied by
        `update` and when a frame is removed."""
        self._tokens: dict[tuple[object, ...], int] = {}
        self._issued = 0
        self.update()

    def evaluation_token(self, key: tuple[object, ...]) -> int:
        """A number for `key` (what an evaluation depends on besides the configuration,
        frames by their ``id``), the same for equal keys, never reused: the index of
        `evaluations`. A removed frame's keys are forgotten (its id may come again)."""
        token = self._tokens.get(key)
        if token is None:
            token = self._tokens[key] = self._issued
            self._issued += 1
        return token

    # -- configuration -------------------------------------------------------

    @property
    def n_joints(self) -> int:
        """Number of arm joints (Jacobian columns)."""
        return len(self.joints)

    @property
    def qpos_index(self) -> slice | np.ndarray:
        """Where the arm joints' positions are in the model's ``qpos``, in the order of
        `joints` (a slice when they are consecutive): ``tree.data.qpos[tree.qpos_index]``
        are the arm joint positions."""
        return self._qpos_index

    @property
    def dof_index(self) -> slice | np.ndarray:
        """Where the arm joints' velocities are among the model's ``nv`` dofs, in the
        order of `joints`: the columns of a full (6 x nv) Jacobian that `jacobian`
        keeps."""
        return self._dof_index

    @property
    def q(self) -> np.ndarray:
        """Current arm joint positions (a copy)."""
        return self._qpos[self._qpos_index].copy()

    def update(self, q: np.ndarray | None = None) -> None:
        """Set the configuration and recompute the frames.

        Args:
            q: the arm joint positions (``n_joints`` values, order of `joints`),
                or a full ``qpos`` of the model (gripper joints included);
                None recomputes at the current configuration.
        """
        if q is not None:
            n = len(q)
            if n == self._n_joints:
                self._qpos[self._qpos_index] = q
            elif n == self.model.nq:
                self._qpos[:] = q
            else:
                raise WorkbenchError(
                    f"configuration has {n} values; expected {len(self.joints)} "
                    f"arm joints or the model's {self.model.nq} positions")
        model, data = self.model, self.data
        _kinematics(model, data)
        _com_pos(model, data)  # cdof, subtree_com: for mj_jac
        self.evaluations.clear()

    # -- frames ---------------------------------------------------------------

    def __contains__(self, name: object) -> bool:
        return name in self._frames

    def __iter__(self) -> Iterator[str]:
        """Frame names (the ``body:`` aliases left out)."""
        return (n for n in self._frames if not n.startswith(_BODY_PREFIX))

    def names(self) -> list[str]:
        """All frame names, model frames first, then temporary ones."""
        return list(self)

    def temporary_frames(self) -> list[str]:
        """Names of the temporary frames, in the order they were added."""
        return [n for n, f in self._frames.items() if f.kind == "temporary"]

    @contextmanager
    def without_temporary_frames(self, hide: bool = True) -> Iterator[None]:
        """The tree for a moment as a reset leaves it (no temporary frames), then as it
        was: the same frames, in the same order (a paused run's scripts still own them)."""
        saved = {n: f for n, f in self._frames.items() if f.kind == "temporary"} if hide else {}
        for name in saved:
            del self._frames[name]
        try:
            yield
        finally:
            self._frames.update(saved)

    def is_fixed(self, name: str) -> bool:
        """Whether the frame stays put whatever the joints do (welded to the world)."""
        return self._frame(name).fixed

    def add_frame(self, name: str, parent: str, pose: pin.SE3) -> None:
        """Add a temporary frame at `pose` relative to `parent`, moving with it."""
        if name in self._frames:
            raise WorkbenchError(f"frame {name!r} already exists")
        up = self._frame(parent)
        rotation, translation = np.array(pose.rotation), np.array(pose.translation)
        if up.fixed:  # never moves: keep the world pose
            anchor = None
            rotation, translation = _compose(*self.world_of(up), rotation, translation)
        elif up.anchor is None:  # a moving model frame
            anchor = up
        else:  # a temporary frame on a moving one: hang from its model frame
            anchor = up.anchor
            rotation, translation = _compose(up.rotation, up.translation, rotation,
                                             translation)
        self._frames[name] = Frame(name, "temporary", up.body, up.fixed, rotation,
                                    translation, up, anchor)

    def copy_frame(self, name: str, source: str, parent: str) -> None:
        """Add a temporary frame at `source`'s current world pose, fixed to `parent`.

        Typical use: freeze where a moving tool is now, relative to the world or
        to a workpiece, as the reference of a relative motion.
        """
        self.add_frame(name, parent, self.relative(parent, source))

    def remove_frame(self, name: str) -> None:
        """Remove a temporary frame (model frames cannot be removed)."""
        frame = self._frame(name)
        if frame.kind != "temporary":
            raise WorkbenchError(f"frame {name!r} belongs to the model; only temporary "
                                 "frames can be removed")
        children = [n for n, f in self._frames.items() if f.parent is frame]
        if children:
            raise WorkbenchError(f"frame {name!r} is the parent of "
                                 f"{', '.join(map(repr, children))}; remove those first")
        del self._frames[name]
        self.evaluations.clear()
        gone = id(frame)
        self._tokens = {k: t for k, t in self._tokens.items()
                        if not any(isinstance(part, tuple) and gone in part for part in k)}

    def check(self, name: str) -> None:
        """Raise `WorkbenchError` (with close matches) if `name` is not a frame."""
        self._frame(name)

    def frame(self, name: str) -> Frame:
        """The handle of frame `name`, for `relative_jacobian_and_pose`.

        A handle stays valid while its frame exists (a removed temporary frame's
        handle must not be used). Raises `WorkbenchError` with close matches for
        an unknown name.
        """
        return self._frame(name)

    # -- poses and Jacobians --------------------------------------------------

    def pose(self, name: str) -> pin.SE3:
        """World pose of a frame at the current configuration."""
        rotation, translation = self.world(name)
        return pin.SE3(rotation, translation)

    def relative(self, base: str, tip: str) -> pin.SE3:
        """Pose of `tip` in `base` (``T_base_tip``)."""
        rb, pb = self.world(base)
        rt, pt = self.world(tip)
        return pin.SE3(rb.T @ rt, rb.T @ (pt - pb))

    def world(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """World rotation (3x3) and origin (3,) of a frame, as numpy arrays.

        The fast form of `pose`; for model frames the arrays are read-only
        views into the model data, valid until the next `update`.
        """
        frame = self._frame(name)
        return self.world_of(frame)

    @staticmethod
    def world_of(frame: Frame) -> tuple[np.ndarray, np.ndarray]:
        """`world` of a handle (`frame`), without the name lookup: the per-cycle form."""
        anchor = frame.anchor
        if anchor is None:
            return frame.rotation, frame.translation
        return _compose(anchor.rotation, anchor.translation, frame.rotation,
                        frame.translation)

    def jacobian(self, name: str) -> np.ndarray:
        """World-aligned frame Jacobian ``[v; omega]`` (6 x n_joints) of a frame."""
        frame = self._frame(name)
        return np.array(self._jacobian(frame, self.world_of(frame)[1]))

    def _jacobian(self, frame: Frame, origin: np.ndarray) -> np.ndarray:
        if frame.fixed:
            return np.zeros((6, len(self.joints)))
        jacp, jacr = self._jac_rows
        _jac(self.model, self.data, jacp, jacr, origin, frame.body)
        arm = self._jac_arm
        if arm is not None:
            return arm
        return self._jac_buffer[:, self._dof_index]  # a copy: the arm's dofs not consecutive

    def jacobian_fill(self, frame: Frame
                      ) -> tuple[Callable[[], None], np.ndarray, np.ndarray] | None:
        """For a per-cycle caller (a kinematic loop): ``(fill, linear, angular)``, where
        ``fill()`` computes the world-aligned Jacobian of the moving model frame `frame`
        (a handle, as `jacobian`'s) and leaves it in `linear` and `angular` (3 x
        n_joints views of the tree's buffer, valid until the next Jacobian it computes);
        None for a frame that does not move, a temporary frame, or arm joints whose dofs
        are not consecutive. ``fill`` is MuJoCo's ``mj_jac`` with its arguments bound
        (no Python call): the same call as `jacobian` makes."""
        arm = self._jac_arm
        if frame.fixed or frame.kind == "temporary" or arm is None:
            return None
        jacp, jacr = self._jac_rows
        fill = partial(_jac, self.model, self.data, jacp, jacr, frame.translation, frame.body)
        return fill, arm[:3], arm[3:]

    def relative_jacobian(self, base: str, tip: str) -> np.ndarray:
        """Jacobian (6 x n_joints) of the motion of `tip` relative to `base`.

        Maps arm joint velocities to ``[dp/dt; omega]`` of ``T_base_tip = (R, p)``:
        ``dp/dt`` is the rate of the translation p (tip origin seen from the
        base, in base axes) and ``omega = (dR/dt R^T)^v`` the relative angular
        velocity, in base axes. This is the twist that the chains'
        ``coordinate_jacobian`` expects.
        """
        jac, _, _ = self.relative_jacobian_and_pose(self._frame(base), self._frame(tip))
        return jac

    def relative_jacobian_and_pose(self, base: Frame, tip: Frame
                                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """`relative_jacobian` of `tip` in `base`, and ``T_base_tip`` as (rotation
        3x3, translation (3,)), from handles (`frame`): the per-cycle form for
        callers that evaluate the same pair every cycle (kinematic loops).

        The arrays are new on every call.
        """
        base_t, world, rotation, translation = self.relative_world_jacobian_and_pose(base, tip)
        n = len(self.joints)
        # rotate the linear and the angular rows into base axes, in one product
        jac = np.matmul(base_t, world.reshape(2, 3, n)).reshape(6, n)
        return jac, rotation, translation

    def relative_world_jacobian_and_pose(self, base: Frame, tip: Frame
                                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                    np.ndarray]:
        """`relative_jacobian_and_pose` before its Jacobian is turned into base axes:
        ``(R_base^T, W, rotation, translation)`` with `relative_jacobian` = ``R_base^T``
        times each half (linear rows, angular rows) of ``W`` (6 x n, world axes), for a
        caller that multiplies it by a map of its own first (`PoseChain.evaluate_world`).

        ``W`` is valid until the next Jacobian the tree computes (with a fixed base, a
        view of its buffer); the rotation and translation are new on every call.
        """
        # `world_of` of each, inline (a model frame: its own arrays)
        rb, pb = ((base.rotation, base.translation) if base.anchor is None
                  else self.world_of(base))
        rt, pt = (tip.rotation, tip.translation) if tip.anchor is None else self.world_of(tip)
        offset = pt - pb
        if base.fixed:
            world = self._jacobian(tip, pt)
        else:
            jb = self._jacobian(base, pb).copy()
            world = self._jacobian(tip, pt) - jb
            # less the velocity of the base-fixed point at the tip, v_b + omega_b x offset:
            # omega_b x offset = -[offset]x omega_b (np.cross costs ~25 us here)
            world[:3] += pin.skew(offset).dot(jb[3:])
        rbt = rb.T  # ndarray.dot: np.dot's product without its dispatch (~0.15 us a call)
        return rbt, world, rbt.dot(rt), rbt.dot(offset)

    def _frame(self, name: str) -> Frame:
        try:
            return self._frames[name]
        except (KeyError, TypeError):
            raise WorkbenchError(f"unknown frame {name!r}{_suggest(name, self.names())}"
                                 ) from None


def _compose(r1: np.ndarray, p1: np.ndarray, r2: np.ndarray, p2: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray]:
    """``(r1, p1) * (r2, p2)`` as rotation and translation."""
    return r1.dot(r2), p1 + r1.dot(p2)


def _suggest(name: object, known: Sequence[str | None]) -> str:
    """`` (did you mean 'a', 'b'?)`` for close matches, else a few known names."""
    candidates = [k for k in known if k]
    close = difflib.get_close_matches(str(name), candidates, n=3, cutoff=0.6)
    if close:
        return f" (did you mean {', '.join(map(repr, close))}?)"
    shown = ", ".join(candidates[:12]) + (", ..." if len(candidates) > 12 else "")
    return f"; known: {shown}"

