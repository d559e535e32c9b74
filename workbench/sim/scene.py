"""Compose a robot with a scene into MuJoCo models (DESIGN §9).

Two models come out of one robot and one scene:

- `build_plant(robot, scene, perturb)`: the simulated plant — the robot, the
  table and workpieces, the taught frames. Only the simulation reads it.
- `build_kinematic_model(robot, scene)`: a kinematic copy for the controller
  (mink's `Configuration`) — the robot and every taught-frame site, no
  workpiece bodies, no free joints, nothing that moves unless the robot does.

Conventions the robot and scene files follow (robots/README-level facts,
written here because this module relies on them):

- A robot lives in ``robots/<name>/`` with a DSL descriptor ``robot.xml``
  and the MJCF it names, read once into a `RobotDescription`
  (`workbench.robot.description`; every function here takes one or a robot
  name). The MJCF's custom text ``tool_body`` names the tool body
  (``<robot>_hand``): the gripper's palm, child of the F/T sensor body.
  Tool frame convention: z along the approach direction, fingers open along
  ±y, fingertip pads at z = 0.07 .. 0.10 — the same on every robot, so
  scenes are robot-agnostic. Joints of the MJCF that are not in ``joints``
  are the gripper's fingers.
- A scene is ``robots/scenes/<name>.xml``, a standalone MJCF (it compiles and
  simulates alone). Custom texts ``taught_frames`` and ``bodies`` list the
  taught frames (sites) and the workpiece bodies. World-fixed taught frames
  are sites directly in the worldbody, separate from the bodies, so a
  perturbed body leaves them at their nominal poses. The body ``tool_mount``
  stands for the robot's tool body: its sites (the tool frames, e.g.
  ``grip_point``) are re-parented onto the robot's tool body, same local pose;
  it may hold only sites.
- A held workpiece is a free body with a ``weld`` equality between
  ``tool_mount`` (body1) and it (body2) whose ``relpose`` is the workpiece's
  pose in the tool frame. The composer points the weld at the robot's tool
  body, places the workpiece where the weld holds it with the robot at home,
  and the custom numeric ``grasp_width`` (opening of each finger, m) closes
  the fingers on it at start (gripper command ``closed``); without it the
  gripper starts ``open``.
- The robot's base sits at the world origin (the table top is z = 0).

Both models carry a keyframe ``home``: the robot at its home posture (servo
targets too, ctrl zero), workpieces at their start poses. Use
`reset_to_home(model, data)`.
"""

from __future__ import annotations

import difflib
import warnings
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import mujoco
import numpy as np

from ..errors import WorkbenchError
from ..robot.description import (
    ROBOTS_DIR,
    RobotDescription,
    list_robots,
    robot_description,
    robot_dir,
)

SCENES_DIR = ROBOTS_DIR / "scenes"
TOOL_MOUNT = "tool_mount"
HOME_KEY = "home"

Robot = str | RobotDescription   # a robot's name in robots/, or its description

__all__ = ["HOME_KEY", "Robot", "bodies", "build_kinematic_model", "build_plant",
           "finger_joints", "list_robots", "list_scenes", "plant_spec", "reset_to_home",
           "robot_dir", "scene_path", "taught_frames", "tool_frames"]


# ---------------------------------------------------------------- catalogue

def _description(robot: Robot) -> RobotDescription:
    return robot if isinstance(robot, RobotDescription) else robot_description(robot)


def list_scenes() -> list[str]:
    """Names of the scenes in ``robots/scenes/``."""
    return sorted(p.stem for p in SCENES_DIR.glob("*.xml"))


def _unknown(kind: str, name: str, available: list[str]) -> WorkbenchError:
    return WorkbenchError(f"unknown {kind} '{name}'; available: {', '.join(available)}")


def scene_path(name: str) -> Path:
    """The MJCF file of scene `name`."""
    if name not in list_scenes():
        raise _unknown("scene", name, list_scenes())
    return SCENES_DIR / f"{name}.xml"


@dataclass(frozen=True)
class _Site:
    name: str
    pos: np.ndarray
    quat: np.ndarray
    size: np.ndarray
    rgba: np.ndarray
    group: int
    type: int


@dataclass(frozen=True)
class _SceneInfo:
    taught_frames: tuple[str, ...]
    bodies: tuple[str, ...]
    world_sites: tuple[_Site, ...]   # taught frames fixed in the world
    tool_sites: tuple[_Site, ...]    # sites of tool_mount: move with the tool
    grasp_width: float | None


def _texts(spec: mujoco.MjSpec) -> dict[str, str]:
    return {t.name: t.data for t in spec.texts}


@cache
def _scene_info(name: str) -> _SceneInfo:
    path = scene_path(name)
    spec = mujoco.MjSpec.from_file(str(path))
    model = spec.compile()   # resolves every way of writing an orientation
    texts = _texts(spec)
    frames = tuple(texts.get("taught_frames", "").split())
    bodies_ = tuple(texts.get("bodies", "").split())
    numerics = {n.name: list(n.data) for n in spec.numerics}
    width = numerics.get("grasp_width", [None])[0]

    def site(sid: int) -> _Site:
        return _Site(model.site(sid).name, model.site_pos[sid].copy(),
                     model.site_quat[sid].copy(), model.site_size[sid].copy(),
                     model.site_rgba[sid].copy(), int(model.site_group[sid]),
                     int(model.site_type[sid]))

    mount = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, TOOL_MOUNT)
    world, tool = [], []
    for frame in frames:
        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, frame)
        if sid < 0:
            raise WorkbenchError(f"taught frame '{frame}' is not a site", where=str(path))
        parent = model.site_bodyid[sid]
        if parent == 0:
            world.append(site(sid))
        elif parent == mount:
            tool.append(site(sid))
        else:
            raise WorkbenchError(f"taught frame '{frame}' must be a worldbody site or a site of "
                                 f"'{TOOL_MOUNT}', not of body '{model.body(parent).name}'",
                                 where=str(path))
    for body in bodies_:
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body) < 0:
            raise WorkbenchError(f"scene body '{body}' does not exist", where=str(path))
    return _SceneInfo(frames, bodies_, tuple(world), tuple(tool),
                      None if width is None else float(width))


def taught_frames(scene: str) -> list[str]:
    """Taught frames of `scene` (sites), DESIGN §9's names."""
    return list(_scene_info(scene).taught_frames)


def tool_frames(scene: str) -> list[str]:
    """The taught frames of `scene` that move with the robot's tool."""
    return [s.name for s in _scene_info(scene).tool_sites]


def bodies(scene: str) -> list[str]:
    """Workpiece bodies of `scene`, DESIGN §9's names (what ``--perturb`` moves)."""
    return list(_scene_info(scene).bodies)


def check_bodies(scene: str, names: Iterable[str], option: str,
                 where: str | None = None) -> None:
    """Refuse a body `scene` does not have (of a perturbation given as `option`), with
    the closest name and the scene's bodies."""
    known = bodies(scene)
    for body in names:
        if body not in known:
            near = difflib.get_close_matches(str(body), known, n=1)
            hint = f"did you mean '{near[0]}'? " if near else ""
            raise WorkbenchError(f"{option}: scene '{scene}' has no body '{body}' ({hint}"
                                 f"bodies: {', '.join(known)})", where)


# ---------------------------------------------------------------- composition

def _add_site(body: mujoco.MjsBody, s: _Site) -> None:
    body.add_site(name=s.name, pos=s.pos, quat=s.quat, size=s.size, rgba=s.rgba,
                  group=s.group, type=mujoco.mjtGeom(s.type))


def _attach(parent: mujoco.MjSpec, child: mujoco.MjSpec, body: str) -> None:
    """Attach `child`'s body (and its actuators, sensors, ...) at the world origin,
    keeping every name (MuJoCo warns about the empty prefix; we never save)."""
    previous = mujoco.get_mju_user_warning()
    unexpected: list[str] = []
    mujoco.set_mju_user_warning(
        lambda msg: None if "empty prefix" in msg else unexpected.append(msg))
    try:
        parent.worldbody.add_frame().attach_body(child.body(body), "", "")
    finally:
        mujoco.set_mju_user_warning(previous)
    if unexpected:
        raise WorkbenchError("; ".join(unexpected))


def _compile(spec: mujoco.MjSpec) -> mujoco.MjModel:
    with warnings.catch_warnings():   # the empty-prefix warning again, see _attach
        warnings.filterwarnings("ignore", message=".*empty prefix.*")
        return spec.compile()


def _robot_spec(info: RobotDescription) -> mujoco.MjSpec:
    spec = mujoco.MjSpec.from_file(info.model_path)
    for name in (info.base_link, info.ee_link, info.tool_body):
        if spec.body(name) is None:
            raise WorkbenchError(f"robot '{info.name}' has no body '{name}'",
                                 where=info.model_path)
    return spec


def finger_joints(model: mujoco.MjModel, info: RobotDescription) -> list[int]:
    """Joint ids of the fingers: robot joints below the tool body."""
    tool = model.body(info.tool_body).id
    out = []
    for j in range(model.njnt):
        b = model.jnt_bodyid[j]
        while b not in (0, tool):
            b = model.body_parentid[b]
        if b == tool and model.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE:
            out.append(j)
    return out


def _set_home(model: mujoco.MjModel, data: mujoco.MjData, info: RobotDescription,
              finger: float) -> None:
    """Robot at home (fingers at `finger`), everything else at qpos0; servo targets
    (integrator activations) at the joint positions, ctrl zero."""
    data.qpos[:] = model.qpos0
    for name, q in zip(info.joints, info.home, strict=True):
        data.qpos[model.joint(name).qposadr[0]] = q
    for j in finger_joints(model, info):
        data.qpos[model.jnt_qposadr[j]] = finger
    data.qvel[:] = 0
    data.ctrl[:] = 0
    data.act[:] = 0
    for a in range(model.nu):
        if model.actuator_actadr[a] >= 0 and model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            data.act[model.actuator_actadr[a]] = data.qpos[
                model.jnt_qposadr[model.actuator_trnid[a, 0]]]
    mujoco.mj_kinematics(model, data)


def _add_home_key(spec: mujoco.MjSpec, info: RobotDescription, finger: float,
                  gripper_ctrl: float) -> mujoco.MjModel:
    for key in list(spec.keys):
        spec.delete(key)
    model = _compile(spec)
    data = mujoco.MjData(model)
    _set_home(model, data, info, finger)
    data.ctrl[model.actuator(info.gripper_actuator).id] = gripper_ctrl
    spec.add_key(name=HOME_KEY, qpos=data.qpos.copy(), qvel=data.qvel.copy(),
                 act=data.act.copy(), ctrl=data.ctrl.copy())
    return _compile(spec)


def _check_robot_scene(robot: Robot, scene: str) -> tuple[RobotDescription, _SceneInfo]:
    info = _description(robot)
    return info, _scene_info(scene)


def plant_spec(robot: Robot, scene: str,
               perturb: dict[str, tuple[float, float, float]] | None = None) -> mujoco.MjSpec:
    """The plant as an `MjSpec` (see `build_plant`), for callers that add to it."""
    info, sinfo = _check_robot_scene(robot, scene)
    perturb = dict(perturb or {})
    for body in perturb:
        if body not in sinfo.bodies:
            raise WorkbenchError(f"unknown body '{body}' in scene '{scene}'; "
                                 f"available: {', '.join(sinfo.bodies)}")
    offsets = {b: np.asarray(d, dtype=float).reshape(3) for b, d in perturb.items()}

    spec = mujoco.MjSpec.from_file(str(scene_path(scene)))
    _attach(spec, _robot_spec(info), info.base_link)
    tool = spec.body(info.tool_body)

    # Held workpieces: welds between tool_mount and a body.
    held: dict[str, mujoco.MjsEquality] = {}
    for eq in spec.equalities:
        if eq.type != mujoco.mjtEq.mjEQ_WELD or TOOL_MOUNT not in (eq.name1, eq.name2):
            continue
        if eq.name2 == TOOL_MOUNT:
            raise WorkbenchError(f"weld '{eq.name}': put '{TOOL_MOUNT}' as body1",
                                 where=str(scene_path(scene)))
        eq.name1 = info.tool_body   # before tool_mount goes: deleting it deletes its welds
        held[eq.name2] = eq

    mount = spec.body(TOOL_MOUNT)
    if mount is not None:
        if mount.first_body() is not None or mount.first_geom() is not None:
            raise WorkbenchError(f"'{TOOL_MOUNT}' may hold only sites",
                                 where=str(scene_path(scene)))
        spec.delete(mount)
    for s in sinfo.tool_sites:
        _add_site(tool, s)

    finger = sinfo.grasp_width if sinfo.grasp_width is not None else info.gripper_open
    if held:
        model = _compile(spec)
        data = mujoco.MjData(model)
        _set_home(model, data, info, finger)
        hand = model.body(info.tool_body).id
        hp, hq = data.xpos[hand].copy(), data.xquat[hand].copy()
        hr = data.xmat[hand].reshape(3, 3)
        for name, eq in held.items():
            rel_pos, rel_quat = np.array(eq.data[3:6]), np.array(eq.data[6:10])
            pos = hp + hr @ rel_pos + offsets.pop(name, np.zeros(3))
            quat = np.zeros(4)
            mujoco.mju_mulQuat(quat, hq, rel_quat)
            body = spec.body(name)
            body.pos, body.quat = pos, quat
            data_ = np.array(eq.data)
            data_[3:6] = hr.T @ (pos - hp)   # the weld holds it where it now is
            eq.data = data_
    for name, d in offsets.items():
        body = spec.body(name)
        body.pos = np.asarray(body.pos) + d   # workpiece bodies hang from the world

    gripper_ctrl = info.gripper_closed if sinfo.grasp_width is not None else info.gripper_open
    _add_home_key(spec, info, finger, gripper_ctrl)
    return spec


def build_plant(robot: Robot, scene: str,
                perturb: dict[str, tuple[float, float, float]] | None = None) -> mujoco.MjModel:
    """The simulated plant: `robot` in `scene` with its workpieces and taught frames.

    `perturb` maps workpiece bodies to a world displacement (m); the taught
    frames stay at their nominal poses. A perturbed held workpiece moves
    relative to the gripper (the weld holds it where it is displaced to).
    Unknown names raise `WorkbenchError`.
    """
    return _compile(plant_spec(robot, scene, perturb))


def build_kinematic_model(robot: Robot, scene: str) -> mujoco.MjModel:
    """The controller's kinematic copy: `robot` plus every taught-frame site of
    `scene` (world ones fixed, tool ones on the tool body); no workpieces, no free
    joints. ``nq`` = arm joints + fingers."""
    info, sinfo = _check_robot_scene(robot, scene)
    spec = _robot_spec(info)
    for s in sinfo.world_sites:
        _add_site(spec.worldbody, s)
    tool = spec.body(info.tool_body)
    for s in sinfo.tool_sites:
        _add_site(tool, s)
    finger = sinfo.grasp_width if sinfo.grasp_width is not None else info.gripper_open
    gripper_ctrl = info.gripper_closed if sinfo.grasp_width is not None else info.gripper_open
    return _add_home_key(spec, info, finger, gripper_ctrl)


def reset_to_home(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Reset `data` to the model's ``home`` keyframe and run forward."""
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, HOME_KEY)
    if key < 0:
        raise WorkbenchError(f"model has no keyframe '{HOME_KEY}'")
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
