"""What the viewer draws over the bodies, read from a running control loop.

`capture` reads, through public API only, what one picture shows beside the
plant's bodies: the frames (taught ones, the temporary frames of the running
scripts, and any asked for), which frames the active skills use, each active
skill's kinematic loop as two polylines through its chain frames (the robot
path base → ee → tool and the feature path base → target → tool), the
target pose of each active task (its desired coordinates applied to the
current pose: force-controlled coordinates keep their measured value), the
tared wrench at the sensor in world axes, and the active skill path. It
reads the controller's frame tree as the loop left it (posed at the q the
cycle read); it changes nothing.

An `Overlay` holds what was read as plain arrays (world frame, metres): the
poses of the frames it names (copied), the frame names of each loop, each
task's desired values. What is drawn from them (4×4 frames, loop polylines,
target poses) is computed when first asked for: a recording keeps thirty
overlays a simulated second of every run and draws few of them.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
import pinocchio as pin

from ..kinematics import CylindricalChain, FrameTree, PoseChain, SphericalChain

Pose = tuple[np.ndarray, np.ndarray]  # rotation (3×3), origin (3,), world frame
_FIXED: weakref.WeakKeyDictionary[FrameTree, dict[str, Pose]] = weakref.WeakKeyDictionary()
"""Per frame tree, the poses of its model frames welded to the world (they never move)."""


@dataclass(frozen=True)
class _TargetOf:
    """A task's target as read: the chain it drives, the loop's names of the chain's
    coordinates, the task's coordinates and desired values, those force-controlled."""

    name: str
    chain: PoseChain
    names: tuple[str, ...]
    coordinates: tuple[str, ...]
    desired: np.ndarray
    forced: frozenset[str]


class Overlay:
    """One picture's frames, loops, targets, wrench and active path (world frame)."""

    def __init__(self, time: float, path: str, poses: dict[str, Pose], used: frozenset[str],
                 temporary: tuple[str, ...], shown: tuple[str, ...],
                 loops: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...],
                 targets: tuple[_TargetOf, ...], wrench: np.ndarray | None) -> None:
        self.time = time
        self.path = path
        """The active skill path (``""`` when nothing runs)."""
        self.used = used
        """The frames the active skills' loops name."""
        self.temporary = temporary
        """The temporary frames (of running scripts) there are."""
        self.wrench = wrench
        """Sensor origin, force (N) and torque (Nm) in world axes, (9,); None before a run."""
        self._poses = poses
        self._shown = shown
        self._loops = loops
        self._targets = targets

    @cached_property
    def frames(self) -> dict[str, np.ndarray]:
        """Frame name → 4×4 world pose: taught and temporary frames, those the loops use."""
        return {n: _matrix(*self._poses[n]) for n in self._shown}

    @cached_property
    def loops(self) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
        """Per active loop: the robot path's points (k, 3) and the feature path's (m, 3)."""
        return tuple((np.array([self._poses[n][1] for n in robot]),
                      np.array([self._poses[n][1] for n in feature]))
                     for robot, feature in self._loops)

    @cached_property
    def targets(self) -> tuple[tuple[str, np.ndarray], ...]:
        """Per active task with a Cartesian target: its name and the target's 4×4."""
        return tuple((t.name, _target(self._poses, t)) for t in self._targets)


def active_skills(root: Any) -> list[Any]:
    """The active skills from `root` down, parents first."""
    out: list[Any] = []
    todo = [root] if root is not None and root.active else []
    while todo:
        skill = todo.pop(0)
        out.append(skill)
        todo.extend(skill.active_children())
    return out


def capture(tree: FrameTree, root: Any, *, time: float, taught: Iterable[str],
            wrench: np.ndarray | None = None, sensor: str | None = None,
            extra: Iterable[str] = ()) -> Overlay:
    """The overlay of the loop whose skill tree is `root` (None: nothing runs).

    `wrench` is the tared sensor reading (force, torque in the sensor frame
    `sensor`); `extra` names frames to include whether used or not.
    """
    skills = active_skills(root)
    loops: list[tuple[tuple[str, ...], tuple[str, ...]]] = []
    targets: list[_TargetOf] = []
    used: set[str] = set()
    for skill in skills:
        plan = _plan(skill, tree)
        used.update(plan.used)
        loops.extend(lp for lp in plan.loops if all(n in tree for n in lp[0] + lp[1]))
        for name, task, chain, names, forced in plan.targets:
            targets.append(_TargetOf(name, chain, names, task.coordinates, task.desired.copy(),
                                     forced))
    temporary = tuple(tree.temporary_frames())
    shown = tuple(n for n in dict.fromkeys([*taught, *temporary, *used, *extra]) if n in tree)
    needed = set(shown) | {t.chain.base for t in targets} | {t.chain.tip for t in targets}
    fixed = _FIXED.setdefault(tree, {})
    poses = {}
    for name in needed:
        pose = fixed.get(name)
        if pose is None:
            rotation, origin = tree.world(name)
            pose = (rotation.copy(), origin.copy())  # model frames' are views
            if name not in temporary and tree.is_fixed(name):
                fixed[name] = pose  # welded to the world: read once
        poses[name] = pose
    arrows = None
    if wrench is not None and sensor is not None and sensor in tree:
        rotation, origin = tree.world(sensor)
        w = np.asarray(wrench, dtype=float)
        arrows = np.concatenate([origin, rotation @ w[:3], rotation @ w[3:]])
    path = root.active_path() if skills else ""
    return Overlay(time, path, poses, frozenset(used), temporary, shown, tuple(loops),
                   tuple(targets), arrows)


@dataclass(frozen=True)
class _Plan:
    """What a skill's loops and tasks name, read once per skill (and again after a
    refresh gave it new loops and tasks)."""

    loops: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...]
    used: frozenset[str]
    targets: tuple[tuple[str, Any, PoseChain, tuple[str, ...], frozenset[str]], ...]


_PLANS: dict[int, tuple[Any, Any, _Plan]] = {}  # id(skill) → (its loops, tasks, plan)


def _plan(skill: Any, tree: FrameTree) -> _Plan:
    known = _PLANS.get(id(skill))
    if known is not None and known[0] is skill.loops and known[1] is skill.tasks:
        return known[2]
    loops, used = [], set()
    for loop in skill.loops:
        robot, feature = _path(loop.robot_chains), _path(loop.feature_chains)
        used.update(robot + feature)
        if len(robot) > 1 and len(feature) > 1 and all(f in tree for f in robot + feature):
            loops.append((tuple(robot), tuple(feature)))
    targets = []
    for task, spec in zip(skill.tasks, skill.spec.tasks, strict=False):
        found = _target_chain(tree, task)
        if found is not None:
            forced = _force_coordinates(spec)
            if any(c in found[1] and c not in forced for c in task.coordinates):
                targets.append((f"{skill.label}.{task.name}", task, *found, forced))
    plan = _Plan(tuple(loops), frozenset(used), tuple(targets))
    if len(_PLANS) > 1024:
        _PLANS.clear()
    _PLANS[id(skill)] = (skill.loops, skill.tasks, plan)
    return plan


def _path(chains: Iterable[Any]) -> list[str]:
    """The frames a list of chains runs through: the first base, then each tip."""
    out: list[str] = []
    for chain in chains:
        if not chain.base or not chain.tip:  # a joint loop's chain names no frames
            return []
        if not out:
            out.append(chain.base)
        out.append(chain.tip)
    return out


def _matrix(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    m = np.empty((4, 4))
    m[:3, :3] = rotation
    m[:3, 3] = translation
    m[3] = (0.0, 0.0, 0.0, 1.0)
    return m


# -- task targets ---------------------------------------------------------------

def task_target(tree: FrameTree, task: Any, spec: Any) -> np.ndarray | None:
    """World pose where `task` drives the tool: the current pose of the loop's last
    feature pose chain with the task's desired coordinates put in (its offsets),
    force-controlled ones left as measured. None for a task on no pose chain, or
    with no position-controlled coordinate on it."""
    found = _target_chain(tree, task)
    if found is None:
        return None
    forced = _force_coordinates(spec)
    if not any(c in found[1] and c not in forced for c in task.coordinates):
        return None
    chain, names = found
    poses = {n: tree.world(n) for n in (chain.base, chain.tip)}
    return _target(poses, _TargetOf("", chain, names, task.coordinates, task.desired, forced))


def _target_chain(tree: FrameTree, task: Any) -> tuple[PoseChain, tuple[str, ...]] | None:
    """The last feature pose chain of the task's loop and the loop's names of its
    coordinates."""
    loop = task.loop
    chains = [c for c in getattr(loop, "feature_chains", ()) if c.is_feature]
    if not chains or not isinstance(chains[-1], PoseChain):
        return None
    chain = chains[-1]
    names = _chain_names(loop, chain, tree)
    if names is None or chain.base not in tree or chain.tip not in tree:
        return None
    return chain, tuple(names)


def _target(poses: dict[str, Pose], t: _TargetOf) -> np.ndarray:
    rb, pb = poses[t.chain.base]
    rt, pt = poses[t.chain.tip]
    values = t.chain.coordinates_of(pin.SE3(rb.T @ rt, rb.T @ (pt - pb)))
    for name, desired in zip(t.coordinates, t.desired, strict=False):
        if name in t.names and name not in t.forced:
            values[t.names.index(name)] = desired
    rotation = rb @ pin.rpy.rpyToMatrix(*values[3:6])
    return _matrix(rotation, pb + rb @ _position(t.chain, values[:3]))


def _chain_names(loop: Any, chain: Any, tree: FrameTree) -> list[str] | None:
    """The loop's names of `chain`'s coordinates (qualified where the loop qualifies)."""
    start = 0
    for c in loop.feature_chains:
        if not c.is_feature:
            continue
        n = len(c.coordinates) if isinstance(c, PoseChain) else len(c.joints or tree.joints)
        if c is chain:
            return list(loop.coordinates[start:start + n])
        start += n
    return None


def _position(chain: PoseChain, values: np.ndarray) -> np.ndarray:
    a, b, c = (float(v) for v in values)
    if isinstance(chain, CylindricalChain):  # r, theta, z
        return np.array([a * np.cos(b), a * np.sin(b), c])
    if isinstance(chain, SphericalChain):  # r, azimuth, elevation
        return a * np.array([np.cos(c) * np.cos(b), np.cos(c) * np.sin(b), np.sin(c)])
    return np.array([a, b, c])  # CartesianChain's x, y, z (and any other pose chain's)


_FORCED: dict[int, tuple[Any, frozenset[str]]] = {}  # id(task spec) → (spec, coordinates)


def _force_coordinates(spec: Any) -> frozenset[str]:
    """The coordinates a force controller drives (their desired values are forces)."""
    if spec is None:
        return frozenset()
    known = _FORCED.get(id(spec))
    if known is not None and known[0] is spec:
        return known[1]
    out: set[str] = set()
    for controller in spec.controllers:
        if getattr(controller.implementation.load(), "quantity", "position") == "force":
            out.update(controller.coordinates)
    if len(_FORCED) > 512:
        _FORCED.clear()
    _FORCED[id(spec)] = (spec, frozenset(out))
    return _FORCED[id(spec)][1]
