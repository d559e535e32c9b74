"""Frame tree, chains and kinematic loops of workbench.kinematics.

Numeric claims are checked numerically: feature coordinates against poses read
straight from MuJoCo, Jacobians against central finite differences, wrenches
against a hand computation with numpy cross products of what a MuJoCo plant's
force/torque sensor reads.
"""

from __future__ import annotations

import importlib.util
import warnings
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from workbench.errors import WorkbenchError
from workbench.kinematics import (
    CartesianChain,
    CylindricalChain,
    FrameTree,
    JointChain,
    KinematicLoop,
    SphericalChain,
    rpy_rate_map,
)
from workbench.kinematics.rpy import COS_PITCH_DAMPED

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = 100
STEP = 1e-6
ANGLES = {"theta", "azimuth", "roll", "yaw"}  # coordinates that wrap at +-pi

# -- robots -----------------------------------------------------------------


@dataclass
class Rig:
    """A robot's kinematic model with the names a loop needs."""

    name: str
    tree: FrameTree
    base: str
    ee: str
    tool: str
    target: str
    sensor: str
    stand_ins: dict[str, tuple[str, pin.SE3]]  # temporary frames standing in for sites

    def random_q(self, rng: np.random.Generator) -> np.ndarray:
        m = self.tree.model
        ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in self.tree.joints]
        low = np.array([m.jnt_range[j, 0] if m.jnt_limited[j] else -np.pi for j in ids])
        high = np.array([m.jnt_range[j, 1] if m.jnt_limited[j] else np.pi for j in ids])
        return rng.uniform(low, high)

    def loop(self, feature: type = CartesianChain, target: str | None = None) -> KinematicLoop:
        """Listing 2's loop, with a feature chain of the given kind."""
        target = target or self.target
        return KinematicLoop(
            self.tree,
            robot_chains=[JointChain(self.base, self.ee, name="robot.chain"),
                          CartesianChain(self.ee, self.tool, "object", name="ch_tool")],
            feature_chains=[CartesianChain(self.base, target, "object", name="ch_target"),
                            feature(target, self.tool, "feature", name="ch_feature")])


ROBOTS = {
    # robot: (arm joints, base link, ee link, F/T sensor site)
    "panda": ([f"panda_joint{i}" for i in range(1, 8)], "panda_link0", "panda_flange",
              "ft_site"),
    "ur5e": ([f"ur5e_joint{i}" for i in range(1, 7)], "ur5e_base", "ur5e_flange", "ft_site"),
}


def _available_robots() -> list[str]:
    return [r for r in ROBOTS if (ROOT / "robots" / r / f"{r}.xml").exists()]


def _kinematic_model(robot: str) -> tuple[mujoco.MjModel, bool]:
    """The scene's kinematic model if the sim layer has it, else the bare robot.

    Returns the model and whether it has the tabletop's taught-frame sites.
    """
    if importlib.util.find_spec("workbench.sim.scene") is not None:
        from workbench.sim.scene import build_kinematic_model

        return build_kinematic_model(robot, "tabletop"), True
    path = ROOT / "robots" / robot / f"{robot}.xml"
    return mujoco.MjModel.from_xml_path(str(path)), False


def _rig(robot: str) -> Rig:
    joints, base, ee, sensor = ROBOTS[robot]
    model, has_scene = _kinematic_model(robot)
    tree = FrameTree(model, joints)
    stand_ins = {}
    if not has_scene:  # stand-ins for the tabletop's taught frames
        tool_body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY,
                                      int(model.site_bodyid[_site(model, sensor)]))
        stand_ins = {
            "grip_point": (tool_body, pin.SE3(np.eye(3), np.array([0, 0, 0.1]))),
            "component_1": ("world", pin.SE3(pin.rpy.rpyToMatrix(np.pi, 0, 0.3),
                                             np.array([0.5, 0.1, 0.02]))),
        }
        for name, (parent, pose) in stand_ins.items():
            tree.add_frame(name, parent, pose)
    return Rig(robot, tree, base, ee, "grip_point", "component_1", sensor, stand_ins)


def _site(model: mujoco.MjModel, name: str) -> int:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, name)


@pytest.fixture(scope="session", params=_available_robots())
def rig(request: pytest.FixtureRequest) -> Rig:
    return _rig(request.param)


@pytest.fixture()
def rng() -> np.random.Generator:
    return np.random.default_rng(7)


# -- numeric helpers -----------------------------------------------------------


def _wrap(values: np.ndarray, names: tuple[str, ...]) -> np.ndarray:
    out = values.copy()
    for i, name in enumerate(names):
        if name.split(".")[-1] in ANGLES:
            out[i] = (out[i] + np.pi) % (2 * np.pi) - np.pi
    return out


def _fd_jacobian(rig: Rig, loop: KinematicLoop, q: np.ndarray) -> np.ndarray:
    """Central differences of chi over the arm joints."""
    jac = np.empty((len(loop.coordinates), len(q)))
    for i in range(len(q)):
        dq = np.zeros(len(q))
        dq[i] = STEP
        rig.tree.update(q + dq)
        plus = loop.evaluate().values
        rig.tree.update(q - dq)
        minus = loop.evaluate().values
        jac[:, i] = _wrap(plus - minus, loop.coordinates) / (2 * STEP)
    rig.tree.update(q)
    return jac


def _relative_error(jac: np.ndarray, reference: np.ndarray) -> float:
    return float(np.linalg.norm(jac - reference) / max(np.linalg.norm(reference), 1e-12))


def _regular(values: np.ndarray) -> bool:
    """Away from the rpy singularity, the angle wrap and the cylinder/sphere axis."""
    roll, pitch, yaw = values[3:6]
    return (abs(np.cos(pitch)) > 0.1 and abs(roll) < np.pi - 1e-3
            and abs(yaw) < np.pi - 1e-3)


# -- frames -------------------------------------------------------------------


def test_frame_jacobian_matches_finite_differences_of_the_pose(rig, rng):
    frames = [rig.ee, rig.tool, rig.sensor]
    for _ in range(20):
        q = rig.random_q(rng)
        rig.tree.update(q)
        for name in frames:
            jac = rig.tree.jacobian(name)
            fd = np.empty_like(jac)
            for i in range(len(q)):
                dq = np.zeros(len(q))
                dq[i] = STEP
                rig.tree.update(q + dq)
                plus = rig.tree.pose(name)
                rig.tree.update(q - dq)
                minus = rig.tree.pose(name)
                fd[:3, i] = (plus.translation - minus.translation) / (2 * STEP)
                fd[3:, i] = pin.log3(plus.rotation @ minus.rotation.T) / (2 * STEP)
            rig.tree.update(q)
            assert _relative_error(jac, fd) < 1e-6, name


def test_jacobian_has_one_column_per_arm_joint_not_the_fingers(rig):
    assert rig.tree.model.nv > rig.tree.n_joints  # the gripper's finger joints
    assert rig.tree.jacobian(rig.tool).shape == (6, rig.tree.n_joints)


def test_update_takes_arm_joints_or_the_full_qpos(rig, rng):
    q = rig.random_q(rng)
    rig.tree.update(q)
    arm_only = rig.tree.pose(rig.tool)
    full = rig.tree.data.qpos.copy()
    rig.tree.update(np.zeros(rig.tree.n_joints))
    rig.tree.update(full)
    assert np.allclose(rig.tree.q, q)
    assert rig.tree.pose(rig.tool).isApprox(arm_only, 1e-12)
    with pytest.raises(WorkbenchError, match="configuration has 3 values"):
        rig.tree.update(np.zeros(3))


def test_relative_jacobian_between_two_moving_frames_matches_finite_differences(rig, rng):
    base = mujoco.mj_id2name(rig.tree.model, mujoco.mjtObj.mjOBJ_BODY, 3)  # a mid link
    assert not rig.tree.is_fixed(base)
    for _ in range(20):
        q = rig.random_q(rng)
        rig.tree.update(q)
        jac = rig.tree.relative_jacobian(base, rig.tool)
        fd = np.empty_like(jac)
        for i in range(len(q)):
            dq = np.zeros(len(q))
            dq[i] = STEP
            rig.tree.update(q + dq)
            plus = rig.tree.relative(base, rig.tool)
            rig.tree.update(q - dq)
            minus = rig.tree.relative(base, rig.tool)
            fd[:3, i] = (plus.translation - minus.translation) / (2 * STEP)
            fd[3:, i] = pin.log3(plus.rotation @ minus.rotation.T) / (2 * STEP)
        rig.tree.update(q)
        assert _relative_error(jac, fd) < 1e-6


def test_temporary_frame_moves_with_its_parent(rig, rng):
    offset = pin.SE3(pin.rpy.rpyToMatrix(0.1, 0.2, 0.3), np.array([0.01, -0.02, 0.05]))
    rig.tree.add_frame("probe", rig.ee, offset)
    rig.tree.add_frame("probe_tip", "probe", offset)  # a temporary frame on a temporary one
    try:
        for _ in range(3):
            rig.tree.update(rig.random_q(rng))
            assert rig.tree.pose("probe").isApprox(rig.tree.pose(rig.ee) * offset, 1e-12)
            assert rig.tree.relative(rig.ee, "probe").isApprox(offset, 1e-12)
            assert rig.tree.relative("probe", "probe_tip").isApprox(offset, 1e-12)
        with pytest.raises(WorkbenchError, match="parent of 'probe_tip'"):
            rig.tree.remove_frame("probe")
    finally:
        rig.tree.remove_frame("probe_tip")
        rig.tree.remove_frame("probe")
    assert "probe" not in rig.tree and "probe" not in rig.tree.names()


def test_copy_frame_freezes_the_source_pose_relative_to_its_parent(rig, rng):
    rig.tree.update(rig.random_q(rng))
    where_tool_was = rig.tree.pose(rig.tool)
    rig.tree.copy_frame("start", rig.tool, "world")
    try:
        assert rig.tree.pose("start").isApprox(where_tool_was, 1e-12)
        rig.tree.update(rig.random_q(rng))
        assert rig.tree.pose("start").isApprox(where_tool_was, 1e-12)
        assert rig.tree.is_fixed("start")
        assert not np.any(rig.tree.jacobian("start"))
    finally:
        rig.tree.remove_frame("start")


def test_unknown_frame_names_raise_with_close_matches(rig):
    with pytest.raises(WorkbenchError, match=r"unknown frame 'grip_pont' \(did you mean "
                                             r"'grip_point'"):
        rig.tree.pose("grip_pont")
    with pytest.raises(WorkbenchError, match="unknown frame"):
        rig.tree.add_frame("x", "no_such_parent", pin.SE3.Identity())
    with pytest.raises(WorkbenchError, match="already exists"):
        rig.tree.add_frame(rig.tool, "world", pin.SE3.Identity())
    with pytest.raises(WorkbenchError, match="only temporary"):
        rig.tree.remove_frame(rig.ee)


def test_a_body_is_also_reached_with_the_body_prefix(rig):
    assert rig.tree.pose(f"body:{rig.base}").isApprox(rig.tree.pose(rig.base), 0.0)
    assert f"body:{rig.base}" not in rig.tree.names()


def test_a_name_both_a_site_and_a_body_means_the_site_and_the_prefix_reaches_the_body():
    from workbench.sim.scene import build_plant

    # the tabletop's taught frame component_1 is a site beside the body component_1;
    # perturbing the body moves it off the site, so the two poses differ
    delta = np.array([0.01, -0.005, 0.0])
    model = build_plant("panda", "tabletop", perturb={"component_1": tuple(delta)})
    tree = FrameTree(model, ROBOTS["panda"][0])
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    site, body = data.site("component_1"), data.body("component_1")
    assert np.allclose(body.xpos - site.xpos, delta, atol=1e-12)
    assert np.allclose(tree.pose("component_1").translation, site.xpos, atol=1e-12)
    assert np.allclose(tree.pose("body:component_1").translation, body.xpos, atol=1e-12)


def test_unknown_arm_joint_raises_with_close_matches(rig):
    wrong = rig.tree.joints[0][:-1] + "l"
    with pytest.raises(WorkbenchError, match="unknown joint"):
        FrameTree(rig.tree.model, [wrong])


# -- chains and loops -----------------------------------------------------------


def test_cartesian_coordinates_match_the_pose_read_from_a_separate_mujoco_data(rig, rng):
    loop = rig.loop(CartesianChain)
    model = rig.tree.model
    data = mujoco.MjData(model)
    for _ in range(SAMPLES):
        q = rig.random_q(rng)
        rig.tree.update(q)
        chi = loop.evaluate().values
        data.qpos[:] = rig.tree.data.qpos
        mujoco.mj_kinematics(model, data)
        rotation_t, origin_t = _world_from(rig, data, rig.target)
        rotation_g, origin_g = _world_from(rig, data, rig.tool)
        position = rotation_t.T @ (origin_g - origin_t)
        assert np.allclose(chi[:3], position, atol=1e-12)
        assert np.allclose(pin.rpy.rpyToMatrix(chi[3:]), rotation_t.T @ rotation_g, atol=1e-12)
    assert loop.coordinates == ("x", "y", "z", "roll", "pitch", "yaw")


def _world_from(rig: Rig, data: mujoco.MjData, name: str) -> tuple[np.ndarray, np.ndarray]:
    """World pose straight from MuJoCo's arrays (temporary stand-ins composed by hand)."""
    model = rig.tree.model
    site = _site(model, name)
    if site >= 0:
        return data.site_xmat[site].reshape(3, 3), data.site_xpos[site]
    parent, pose = rig.stand_ins[name]
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, parent)
    rotation = data.xmat[body].reshape(3, 3)
    return rotation @ pose.rotation, data.xpos[body] + rotation @ pose.translation


@pytest.mark.parametrize("chain", [CartesianChain, CylindricalChain, SphericalChain])
def test_feature_jacobian_matches_central_differences(rig, rng, chain):
    loop = rig.loop(chain)
    assert loop.coordinates == chain.coordinates
    checked = 0
    while checked < SAMPLES:
        q = rig.random_q(rng)
        rig.tree.update(q)
        state = loop.evaluate()
        if not _regular(state.values):
            continue
        fd = _fd_jacobian(rig, loop, q)
        assert _relative_error(state.jacobian, fd) < 1e-6, q
        checked += 1


def test_cylindrical_and_spherical_coordinates_of_a_known_point():
    pose = pin.SE3(np.eye(3), np.array([0.3, 0.4, 1.2]))
    cylinder = CylindricalChain("a", "b", "feature").coordinates_of(pose)
    sphere = SphericalChain("a", "b", "feature").coordinates_of(pose)
    assert np.allclose(cylinder[:3], [0.5, np.arctan2(0.4, 0.3), 1.2])
    assert np.allclose(sphere[:3], [1.3, np.arctan2(0.4, 0.3), np.arctan2(1.2, 0.5)])


@pytest.mark.parametrize("chain", [CylindricalChain, SphericalChain])
def test_angles_stay_finite_on_the_axis(chain):
    for p in ([0.0, 0.0, 0.5], [1e-12, -1e-12, 0.5], [0.0, 0.0, 0.0]):
        pose = pin.SE3(np.eye(3), np.array(p))
        c = chain("a", "b", "feature")
        assert np.all(np.isfinite(c.coordinates_of(pose)))
        assert np.all(np.isfinite(c.coordinate_jacobian(pose)))


@pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2])
def test_rpy_at_pitch_90_degrees_gives_no_nan(rig, rng, pitch):
    rig.tree.update(rig.random_q(rng))
    tilt = pin.SE3(pin.rpy.rpyToMatrix(0.3, pitch, 0.2), np.zeros(3))
    rig.tree.add_frame("tilted", "world", rig.tree.pose(rig.tool) * tilt.inverse())
    try:
        state = rig.loop(CartesianChain, target="tilted").evaluate()
    finally:
        rig.tree.remove_frame("tilted")
    assert np.all(np.isfinite(state.values)) and np.all(np.isfinite(state.jacobian))
    assert state.values[4] == pytest.approx(pitch, abs=1e-7)
    # the rotation is reproduced, whatever the split between roll and yaw
    assert np.allclose(pin.rpy.rpyToMatrix(state.values[3:]), tilt.rotation, atol=1e-7)
    assert np.abs(state.jacobian).max() < 10 / COS_PITCH_DAMPED


def test_rpy_rate_map_is_exact_away_from_the_singularity_and_bounded_near_it():
    for pitch in (0.0, 0.7, -1.5, np.arccos(COS_PITCH_DAMPED)):
        rpy = np.array([0.3, pitch, -0.4])
        exact = np.linalg.inv(pin.rpy.computeRpyJacobian(rpy, pin.WORLD))
        assert np.allclose(rpy_rate_map(rpy), exact, rtol=1e-12, atol=1e-12)
    for cos_pitch in (COS_PITCH_DAMPED * 0.999, 1e-4, 1e-9, 0.0):
        rpy = np.array([0.3, np.arccos(cos_pitch), -0.4])
        assert np.abs(rpy_rate_map(rpy)).max() < 2 / COS_PITCH_DAMPED


def test_robot_chain_declared_feature_adds_no_coordinates_to_a_cartesian_loop(rig):
    loop = KinematicLoop(
        rig.tree,
        robot_chains=[JointChain(rig.base, rig.ee, "feature"), CartesianChain(rig.ee, rig.tool)],
        feature_chains=[CartesianChain(rig.base, rig.target),
                        CartesianChain(rig.target, rig.tool, "feature")])
    assert loop.coordinates == CartesianChain.coordinates


def test_joint_chain_as_feature_chain_gives_joint_coordinates(rig, rng):
    joints = rig.tree.joints[1:3]
    loop = KinematicLoop(
        rig.tree,
        robot_chains=[JointChain(rig.base, rig.ee, "feature")],
        feature_chains=[JointChain(rig.base, rig.ee, "feature", joints=joints)])
    q = rig.random_q(rng)
    rig.tree.update(q)
    state = loop.evaluate()
    assert state.names == joints
    assert np.allclose(state.values, q[1:3])
    expected = np.zeros((2, rig.tree.n_joints))
    expected[0, 1] = expected[1, 2] = 1.0
    assert np.array_equal(state.jacobian, expected)


def test_a_chain_that_does_not_connect_is_named(rig):
    with pytest.raises(WorkbenchError, match="chain 'ch_target' does not connect") as err:
        KinematicLoop(
            rig.tree,
            robot_chains=[JointChain(rig.base, rig.ee),
                          CartesianChain(rig.ee, rig.tool)],
            feature_chains=[CartesianChain(rig.ee, rig.target, name="ch_target",
                                           where="skills/x.xml:12"),
                            CartesianChain(rig.target, rig.tool, "feature")])
    assert str(err.value).startswith("skills/x.xml:12: error:")
    with pytest.raises(WorkbenchError, match="robot chain 'ch_tool' does not connect"):
        KinematicLoop(
            rig.tree,
            robot_chains=[JointChain(rig.base, rig.ee),
                          CartesianChain(rig.base, rig.tool, name="ch_tool")],
            feature_chains=[CartesianChain(rig.base, rig.target),
                            CartesianChain(rig.target, rig.tool, "feature")])


def test_a_loop_that_does_not_close_is_an_error(rig):
    with pytest.raises(WorkbenchError, match="does not close"):
        KinematicLoop(
            rig.tree,
            robot_chains=[JointChain(rig.base, rig.ee),
                          CartesianChain(rig.ee, rig.tool)],
            feature_chains=[CartesianChain(rig.base, rig.target),
                            CartesianChain(rig.target, rig.ee, "feature")])


def test_a_chain_with_an_unknown_frame_names_chain_and_frame(rig):
    with pytest.raises(WorkbenchError, match=r"chain 'ch_feature' tip: unknown frame "
                                             r"'grip_pnt' \(did you mean 'grip_point'"):
        KinematicLoop(
            rig.tree,
            robot_chains=[JointChain(rig.base, rig.ee), CartesianChain(rig.ee, rig.tool)],
            feature_chains=[CartesianChain(rig.base, rig.target),
                            CartesianChain(rig.target, "grip_pnt", "feature",
                                           name="ch_feature")])


def test_coordinate_type_must_be_object_or_feature():
    with pytest.raises(WorkbenchError, match="coordinate_type must be"):
        CartesianChain("a", "b", "features")


# -- wrench -------------------------------------------------------------------


def test_synthetic_wrench_is_expressed_at_the_tool_in_target_axes(rig, rng):
    loop = rig.loop()
    for _ in range(10):
        rig.tree.update(rig.random_q(rng))
        reading = rng.normal(size=6)
        rotation_s, origin_s = rig.tree.world(rig.sensor)
        rotation_t, _ = rig.tree.world(rig.target)
        _, origin_g = rig.tree.world(rig.tool)
        force_world = rotation_s @ reading[:3]
        torque_world = rotation_s @ reading[3:] + np.cross(origin_s - origin_g, force_world)
        expected = np.concatenate([rotation_t.T @ force_world, rotation_t.T @ torque_world])
        assert np.allclose(loop.wrench(rig.sensor, reading), expected, atol=1e-12)


def _plant_spec(robot: str) -> tuple[mujoco.MjSpec, str]:
    """The simulated plant's spec (the sim layer's, else the bare robot) and its tool body."""
    if importlib.util.find_spec("workbench.sim.scene") is not None:
        from workbench.robot import robot_description
        from workbench.sim.scene import plant_spec

        return plant_spec(robot, "tabletop"), robot_description(robot).tool_body
    spec = mujoco.MjSpec.from_file(str(ROOT / "robots" / robot / f"{robot}.xml"))
    return spec, f"{robot}_hand"


@pytest.fixture(scope="module")
def plant_rig(rig) -> tuple[Rig, mujoco.MjModel, int]:
    """The robot as a plant with a 2 kg load hanging below the tool (off-centre)."""
    spec, tool_body = _plant_spec(rig.name)
    load = spec.body(tool_body).add_body(name="load", pos=[0.03, -0.02, 0.15])
    load.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.02, 0, 0], mass=2.0,
                  contype=0, conaffinity=0)
    with warnings.catch_warnings():  # the composer's attach warns about an empty prefix
        warnings.simplefilter("ignore", UserWarning)
        plant = spec.compile()
    return rig, plant, mujoco.mj_name2id(plant, mujoco.mjtObj.mjOBJ_BODY, "load")


def _plant_data(plant: mujoco.MjModel, joints: tuple[str, ...], q: np.ndarray
                ) -> mujoco.MjData:
    data = mujoco.MjData(plant)
    for name, value in zip(joints, q, strict=True):
        data.joint(name).qpos = value
    return data


def _static_reading(data: mujoco.MjData) -> np.ndarray:
    """What the F/T sensor reads with the robot held still (zero acceleration).

    Contacts are off: a random configuration may put the arm through the table.
    """
    plant = data.model
    flags = plant.opt.disableflags
    plant.opt.disableflags = flags | mujoco.mjtDisableBit.mjDSBL_CONTACT
    try:
        mujoco.mj_forward(plant, data)
    finally:
        plant.opt.disableflags = flags
    data.qacc[:] = 0.0
    mujoco.mj_rnePostConstraint(plant, data)
    mujoco.mj_sensorAcc(plant, data)
    return np.concatenate([data.sensor("ft_force").data, data.sensor("ft_torque").data])


def test_hanging_mass_reads_its_weight_at_the_feature_frame(plant_rig, rng):
    rig, plant, _ = plant_rig
    loop = rig.loop()
    sensor_site = _site(plant, rig.sensor)
    child = int(plant.site_bodyid[sensor_site])
    for _ in range(5):
        q = rig.random_q(rng)
        rig.tree.update(q)
        data = _plant_data(plant, rig.tree.joints, q)
        reading = _static_reading(data)
        # by hand: everything below the sensor hangs on it, weight at its centre of mass
        mass = plant.body_subtreemass[child]
        centre = data.subtree_com[child]
        support = -mass * plant.opt.gravity  # the robot holds the load up: +m g upward
        assert np.linalg.norm(reading[:3]) == pytest.approx(mass * 9.81)
        rotation_t, _ = rig.tree.world(rig.target)
        _, origin_g = rig.tree.world(rig.tool)
        expected = np.concatenate([rotation_t.T @ support,
                                   rotation_t.T @ np.cross(centre - origin_g, support)])
        assert np.allclose(loop.wrench(rig.sensor, reading), expected, atol=1e-9)


def test_offset_push_on_the_tool_reads_at_the_feature_frame(plant_rig, rng):
    rig, plant, load = plant_rig
    loop = rig.loop()
    gravity = plant.opt.gravity.copy()
    plant.opt.gravity[:] = 0.0
    try:
        for _ in range(5):
            q = rig.random_q(rng)
            rig.tree.update(q)
            push = rng.normal(size=3) * 10.0
            data = _plant_data(plant, rig.tree.joints, q)
            data.xfrc_applied[load, :3] = push  # at the load's centre of mass
            reading = _static_reading(data)
            # by hand: the robot resists the push, -F, with the push's moment
            point = data.xipos[load]
            rotation_t, _ = rig.tree.world(rig.target)
            _, origin_g = rig.tree.world(rig.tool)
            expected = np.concatenate([rotation_t.T @ -push,
                                       rotation_t.T @ np.cross(point - origin_g, -push)])
            assert np.allclose(loop.wrench(rig.sensor, reading), expected, atol=1e-9)
    finally:
        plant.opt.gravity[:] = gravity


def test_stepped_plant_holding_a_mass_reads_its_weight_at_the_feature_frame(plant_rig):
    """The sensor as the simulation delivers it: servos hold the arm at home under load."""
    rig, plant, _ = plant_rig
    loop = rig.loop()
    data = mujoco.MjData(plant)
    mujoco.mj_resetDataKeyframe(plant, data, 0)
    for _ in range(1000):  # 2 s: the servos settle under the load
        mujoco.mj_step(plant, data)
    q = np.array([data.joint(j).qpos[0] for j in rig.tree.joints])
    rig.tree.update(q)
    reading = np.concatenate([data.sensor("ft_force").data, data.sensor("ft_torque").data])
    child = int(plant.site_bodyid[_site(plant, rig.sensor)])
    support = -plant.body_subtreemass[child] * plant.opt.gravity
    rotation_t, _ = rig.tree.world(rig.target)
    _, origin_g = rig.tree.world(rig.tool)
    expected = np.concatenate([rotation_t.T @ support,
                               rotation_t.T @ np.cross(data.subtree_com[child] - origin_g,
                                                       support)])
    assert np.allclose(loop.wrench(rig.sensor, reading), expected, atol=1e-3)
