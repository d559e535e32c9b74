"""The robot MJCFs: kinematics from the published parameters, limits, sensor,
gripper and the joint velocity interface."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from workbench.robot import robot_description
from workbench.sim.scene import finger_joints

ROBOTS = ["panda", "ur5e"]


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _t(x: float, y: float, z: float) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = x, y, z
    return out


def panda_dh(q: np.ndarray) -> np.ndarray:
    """Franka's published modified (Craig) DH: RotX(alpha) TransX(a) RotZ(q) TransZ(d)."""
    a = [0, 0, 0, 0.0825, -0.0825, 0, 0.088]
    d = [0.333, 0, 0.316, 0, 0.384, 0, 0]
    alpha = [0, -np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, np.pi / 2]
    pose = np.eye(4)
    for i in range(7):
        pose = pose @ _rx(alpha[i]) @ _t(a[i], 0, 0) @ _rz(q[i]) @ _t(0, 0, d[i])
    return pose @ _t(0, 0, 0.107)


def ur5e_dh(q: np.ndarray) -> np.ndarray:
    """UR5e's published standard DH: RotZ(q) TransZ(d) TransX(a) RotX(alpha)."""
    d = [0.1625, 0, 0, 0.1333, 0.0997, 0.0996]
    a = [0, -0.425, -0.3922, 0, 0, 0]
    alpha = [np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0]
    pose = np.eye(4)
    for i in range(6):
        pose = pose @ _rz(q[i]) @ _t(0, 0, d[i]) @ _t(a[i], 0, 0) @ _rx(alpha[i])
    return pose


DH = {"panda": panda_dh, "ur5e": ur5e_dh}


def _load(robot: str) -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_path(str(robot_description(robot).model_path))
    return model, mujoco.MjData(model)


def _qadr(model: mujoco.MjModel, robot: str) -> list[int]:
    return [model.joint(j).qposadr[0] for j in robot_description(robot).joints]


@pytest.mark.parametrize("robot", ROBOTS)
def test_forward_kinematics_matches_published_dh(robot):
    model, data = _load(robot)
    info = robot_description(robot)
    lo, hi = model.jnt_range[[model.joint(j).id for j in info.joints]].T
    rng = np.random.default_rng(7)
    flange = model.body(info.ee_link).id
    for _ in range(50):
        q = rng.uniform(lo, hi)
        data.qpos[_qadr(model, robot)] = q
        mujoco.mj_kinematics(model, data)
        expected = DH[robot](q)
        assert np.allclose(data.xpos[flange], expected[:3, 3], atol=1e-9, rtol=0)
        assert np.allclose(data.xmat[flange].reshape(3, 3), expected[:3, :3], atol=1e-9, rtol=0)


@pytest.mark.parametrize("robot", ROBOTS)
def test_body_names_and_structure(robot):
    model, _ = _load(robot)
    info = robot_description(robot)
    links = ([f"panda_link{i}" for i in range(8)] if robot == "panda"
             else ["ur5e_base"] + [f"ur5e_link{i}" for i in range(1, 7)])
    for name in links + [info.ee_link, f"{robot}_ft_sensor", info.tool_body,
                         f"{robot}_finger_left", f"{robot}_finger_right"]:
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name) >= 0, name
    # the tool body hangs from the sensor body, which hangs from the flange
    sensor = model.body(f"{robot}_ft_sensor").id
    assert model.body_parentid[model.body(info.tool_body).id] == sensor
    assert model.body_parentid[sensor] == model.body(info.ee_link).id
    assert model.site_bodyid[model.site("ft_site").id] == sensor
    assert [model.actuator(i).name for i in range(model.nu)] == (
        [f"act_joint{i + 1}" for i in range(len(info.joints))] + ["gripper"])
    assert model.nq == len(info.joints) + 2
    assert len(finger_joints(model, info)) == 2


@pytest.mark.parametrize("robot", ROBOTS)
def test_visual_geoms_do_not_collide(robot):
    model, _ = _load(robot)
    visual = model.geom_group == 2
    assert visual.any()
    assert not model.geom_contype[visual].any() and not model.geom_conaffinity[visual].any()
    collision = model.geom_group == 3
    assert collision.any() and model.geom_contype[collision].all()


@pytest.mark.parametrize("robot", ROBOTS)
def test_limits_match_descriptor(robot):
    from lxml import etree
    model, _ = _load(robot)
    info = robot_description(robot)
    root = etree.parse(str(Path(info.model_path).parent / "robot.xml")).getroot()

    def member(name):
        text = root.find(f"clone/member[@id='{name}']").text
        return np.array([float(v) for v in text.split(",")])

    jids = [model.joint(j).id for j in info.joints]
    assert np.allclose(model.jnt_range[jids, 0], member("position_lower"))
    assert np.allclose(model.jnt_range[jids, 1], member("position_upper"))
    assert np.allclose(model.jnt_actfrcrange[jids, 1], member("effort_limit"))
    assert np.allclose(model.numeric(f"{robot}_velocity_limit").data, member("velocity_limit"))
    assert np.allclose(member("home"), info.home)
    # the servo's velocity command is bounded by the velocity limit
    assert np.allclose(model.actuator_ctrlrange[: len(jids), 1], member("velocity_limit"),
                       atol=1e-3)
    if robot == "panda":
        assert np.allclose(member("effort_limit"), [87] * 4 + [12] * 3)


@pytest.mark.parametrize("robot", ROBOTS)
def test_home_holds_under_gravity(robot):
    model, data = _load(robot)
    info = robot_description(robot)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    assert np.allclose(data.qpos[_qadr(model, robot)], info.home)
    flange = model.body(info.ee_link).id
    start = data.xpos[flange].copy()
    for _ in range(int(5.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert np.linalg.norm(data.xpos[flange] - start) < 1e-3


@pytest.mark.parametrize("robot", ROBOTS)
def test_velocity_interface_tracks_command(robot):
    model, data = _load(robot)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    q0 = data.qpos[_qadr(model, robot)].copy()
    qdot = np.full(len(q0), 0.1)
    data.ctrl[: len(q0)] = qdot
    for _ in range(int(1.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    moved = data.qpos[_qadr(model, robot)] - q0
    assert np.allclose(moved, 0.1 * 1.0, atol=0.01)


@pytest.mark.parametrize("robot", ROBOTS)
def test_ft_sensor_reads_tool_weight_up(robot):
    model, data = _load(robot)
    info = robot_description(robot)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    site = model.site("ft_site").id
    force = data.sensor("ft_force").data
    world = data.site_xmat[site].reshape(3, 3) @ force
    sensor = model.body(f"{robot}_ft_sensor").id
    weight = model.body_subtreemass[sensor] * -model.opt.gravity[2]
    assert np.allclose(world, [0, 0, weight], atol=1e-3)
    assert info.tool_body == f"{robot}_hand"


@pytest.mark.parametrize("robot", ROBOTS)
def test_gripper_opens_and_closes_both_fingers(robot):
    model, data = _load(robot)
    info = robot_description(robot)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    left = model.joint(f"{robot}_finger_left").qposadr[0]
    right = model.joint(f"{robot}_finger_right").qposadr[0]
    for target in (info.gripper_closed, info.gripper_open, 0.02):
        data.ctrl[model.actuator("gripper").id] = target
        for _ in range(500):
            mujoco.mj_step(model, data)
        assert data.qpos[left] == pytest.approx(target, abs=1e-3)
        assert data.qpos[right] == pytest.approx(target, abs=1e-3)


@pytest.mark.parametrize("robot", ROBOTS)
def test_pinocchio_reads_the_mjcf(robot):
    pin = pytest.importorskip("pinocchio")
    info = robot_description(robot)
    pmodel = pin.buildModelFromMJCF(str(info.model_path))
    pdata = pmodel.createData()
    model, data = _load(robot)
    q = np.zeros(pmodel.nq)
    q[: len(info.home)] = info.home
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    pin.framesForwardKinematics(pmodel, pdata, q)
    pose = pdata.oMf[pmodel.getFrameId(info.ee_link)]
    assert np.allclose(pose.translation, data.xpos[model.body(info.ee_link).id], atol=1e-9)
