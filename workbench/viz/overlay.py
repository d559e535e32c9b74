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

An `Overlay` is plain arrays (world frame, metres): a recording keeps them,
a viewer turns them into scene commands (`workbench.viz.drawing`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from ..kinematics import CylindricalChain, FrameTree, PoseChain, SphericalChain


@dataclass(frozen=True)
class Overlay:
    """One picture's frames, loops, targets, wrench and active path (world frame)."""

    time: float
    path: str
    """The active skill path (``""`` when nothing runs)."""
    frames: dict[str, np.ndarray]
    """Frame name → 4×4 world pose: taught and temporary frames, those the loops use."""
    used: frozenset[str]
    """The frames the active skills' loops name."""
    temporary: tuple[str, ...]
    """The temporary frames (of running scripts) there are."""
    loops: tuple[tuple[np.ndarray, np.ndarray], ...]
    """Per active loop: the robot path's points (k, 3) and the feature path's (m, 3)."""
    targets: tuple[tuple[str, np.ndarray], ...]
    """Per active task with a Cartesian target: its name and the target's 4×4."""
    wrench: np.ndarray | None
    """Sensor origin, force (N) and torque (Nm) in world axes, (9,); None before a run."""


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
    poses: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def world(name: str) -> tuple[np.ndarray, np.ndarray]:
        pose = poses.get(name)
        if pose is None:
            pose = poses[name] = tree.world(name)
        return pose

    loops: list[tuple[np.ndarray, np.ndarray]] = []
    targets: list[tuple[str, np.ndarray]] = []
    used: set[str] = set()
    for skill in skills:
        plan = _plan(skill, tree)
        used.update(plan.used)
        for robot, feature in plan.loops:
            loops.append((np.array([world(n)[1] for n in robot]),
                          np.array([world(n)[1] for n in feature])))
        for name, task, chain, names, forced in plan.targets:
            targets.append((name, _target(tree, world, task, chain, names, forced)))
    temporary = tuple(tree.temporary_frames())
    frames = {n: _matrix(*world(n))
              for n in dict.fromkeys([*taught, *temporary, *used, *extra]) if n in tree}
    arrows = None
    if wrench is not None and sensor is not None and sensor in tree:
        rotation, origin = world(sensor)
        w = np.asarray(wrench, dtype=float)
        arrows = np.concatenate([origin, rotation @ w[:3], rotation @ w[3:]])
    path = root.active_path() if skills else ""
    return Overlay(time, path, frames, frozenset(used), temporary, tuple(loops), tuple(targets),
                   arrows)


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
    return _target(tree, tree.world, task, *found, forced)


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


def _target(tree: FrameTree, world: Any, task: Any, chain: PoseChain, names: tuple[str, ...],
            forced: frozenset[str]) -> np.ndarray:
    rb, pb = world(chain.base)
    rt, pt = world(chain.tip)
    values = chain.coordinates_of(pin.SE3(rb.T @ rt, rb.T @ (pt - pb)))
    for name, desired in zip(task.coordinates, task.desired, strict=False):
        if name in names and name not in forced:
            values[names.index(name)] = desired
    rotation = rb @ pin.rpy.rpyToMatrix(*values[3:6])
    return _matrix(rotation, pb + rb @ _position(chain, values[:3]))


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
