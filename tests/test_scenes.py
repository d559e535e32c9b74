"""Scenes composed with robots: loading, settling, held workpieces, the peg's
fit, perturbation, the kinematic copy, the rail's latch, and bad names."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from workbench.errors import WorkbenchError
from workbench.robot import robot_description
from workbench.sim import (
    bodies,
    build_kinematic_model,
    build_plant,
    finger_joints,
    list_robots,
    list_scenes,
    reset_to_home,
    scene_path,
    taught_frames,
    tool_frames,
)

ROBOTS = ["panda", "ur5e"]
SCENES = ["tabletop", "peg_in_hole", "top_hat_rail", "screwdriving"]
HELD = {"peg_in_hole": "peg", "top_hat_rail": "block"}
RESTING = {"tabletop": ("component_1", "component_1"),          # body, taught frame it is at
           "screwdriving": ("screwdriver", "screwdriver_fixture")}
DESIGN_FRAMES = {
    "tabletop": ["grip_point", "component_1", "component_2"],
    "peg_in_hole": ["grip_point", "hole"],
    "top_hat_rail": ["grip_point", "rail"],
    "screwdriving": ["grip_point", "screwdriver_fixture", "screwdriver_grip",
                     "screw_1", "screw_2", "screw_3"],
}
DESIGN_BODIES = {"tabletop": ["component_1"], "peg_in_hole": ["peg", "hole_block"],
                 "top_hat_rail": ["block", "rail"], "screwdriving": ["screwdriver"]}


@pytest.fixture(scope="module")
def plants():
    return {(r, s): build_plant(r, s) for r in ROBOTS for s in SCENES}


def _pose(data, kind, name):
    obj = data.site(name) if kind == "site" else data.body(name)
    return obj.xpos.copy(), obj.xmat.reshape(3, 3).copy()


def test_catalogue():
    assert set(ROBOTS) <= set(list_robots())
    assert set(SCENES) <= set(list_scenes())
    for scene in SCENES:
        assert taught_frames(scene) == DESIGN_FRAMES[scene]
        assert bodies(scene) == DESIGN_BODIES[scene]
        assert tool_frames(scene) == ["grip_point"]


@pytest.mark.parametrize("scene", SCENES)
@pytest.mark.parametrize("robot", ROBOTS)
def test_plant_settles_with_the_arm_held_and_the_part_in_the_gripper(plants, robot, scene):
    model = plants[robot, scene]
    data = mujoco.MjData(model)
    reset_to_home(model, data)
    info = robot_description(robot)
    for frame in taught_frames(scene):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, frame) >= 0
    for body in bodies(scene):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body) >= 0
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "tool_mount") < 0
    grip = model.site("grip_point").id
    assert model.site_bodyid[grip] == model.body(info.tool_body).id

    flange0, _ = _pose(data, "body", info.ee_link)
    hand = model.body(info.tool_body).id
    held = HELD.get(scene)

    def held_in_hand():
        r = data.xmat[hand].reshape(3, 3)
        return r.T @ (data.body(held).xpos - data.xpos[hand])

    if held:
        # at start the held part sits where the weld holds it: its origin on grip_point
        assert data.eq_active[model.equality("grasp").id]
        assert np.allclose(data.body(held).xpos, data.site(grip).xpos, atol=1e-9)
        start = held_in_hand()
    for _ in range(int(5.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    flange, _ = _pose(data, "body", info.ee_link)
    assert np.linalg.norm(flange - flange0) < 1e-3
    if held:
        assert np.linalg.norm(held_in_hand() - start) < 1e-3
    else:
        # the loose part rests where it was put (the screwdriver in its fixture), the
        # gripper open and holding nothing
        body, frame = RESTING[scene]
        assert np.allclose(data.body(body).xpos, data.site(frame).xpos, atol=1e-3)
        assert not any(data.eq_active[e] for e in range(model.neq)
                       if model.eq_type[e] == mujoco.mjtEq.mjEQ_WELD)
        opening = [data.qpos[model.jnt_qposadr[j]] for j in finger_joints(model, info)]
        assert np.allclose(opening, info.gripper_open, atol=1e-3)


@pytest.mark.parametrize("scene", SCENES)
def test_scene_options_for_contact(scene):
    spec = mujoco.MjSpec.from_file(str(scene_path(scene)))
    model = spec.compile()
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert model.opt.impratio == 10
    assert 0.001 <= model.opt.timestep <= 0.002
    scene_geoms = model.geom_contype == 1
    assert (model.geom_solref[scene_geoms, 0] >= 2 * model.opt.timestep).all()
    # MuJoCo adds the margins of a pair's two geoms: a pair's margin must stay well
    # below the peg's 0.25 mm per-side clearance, or the walls squeeze it (measured:
    # 0.2 mm margins made the insertion a press fit, 46 s instead of 8 s)
    assert (2 * model.geom_margin <= 0.5 * 0.00025).all()


def test_peg_fits_the_hole(plants):
    model = plants["panda", "peg_in_hole"]
    data = mujoco.MjData(model)
    reset_to_home(model, data)
    block = model.body("hole_block").id
    rb, pb = data.xmat[block].reshape(3, 3), data.xpos[block]

    def box_in_block(geom):   # (min corner, max corner) in the block frame
        g = model.geom(geom).id
        centre = rb.T @ (data.geom_xpos[g] - pb)
        rot = rb.T @ data.geom_xmat[g].reshape(3, 3)
        half = np.abs(rot) @ model.geom_size[g]
        return centre - half, centre + half

    x_hi = box_in_block("hole_wall_px")[0][0]
    x_lo = box_in_block("hole_wall_nx")[1][0]
    y_hi = box_in_block("hole_wall_py")[0][1]
    y_lo = box_in_block("hole_wall_ny")[1][1]
    floor = box_in_block("hole_bottom")[1][2]
    top = min(box_in_block(w)[1][2] for w in ("hole_wall_px", "hole_wall_nx",
                                               "hole_wall_py", "hole_wall_ny"))
    peg = model.geom("peg").id
    assert model.geom_type[peg] == mujoco.mjtGeom.mjGEOM_BOX
    peg_width = 2 * model.geom_size[peg][:2]
    assert np.allclose(peg_width, 0.020)
    clearance = np.array([x_hi - x_lo, y_hi - y_lo]) - peg_width
    assert (clearance > 0).all() and (clearance <= 0.0005 + 1e-12).all()
    assert top == pytest.approx(0.0, abs=1e-12)        # origin at the hole entry
    assert top - floor >= 0.025
    assert 2 * model.geom_size[peg][2] > top - floor   # the peg reaches the floor
    # the hole frame is the block's nominal pose, z out of the hole
    assert np.allclose(data.site("hole").xpos, pb)
    assert np.allclose(data.site("hole").xmat.reshape(3, 3)[:, 2], [0, 0, 1])
    # grip_point is the peg's tip, z pointing back along the peg
    assert np.allclose(data.site("grip_point").xpos, data.body("peg").xpos)


@pytest.mark.parametrize("body,frame", [("hole_block", "hole"), ("peg", "grip_point")])
def test_perturbed_body_moves_while_its_taught_frame_stays(body, frame):
    nominal = mujoco.MjData(model0 := build_plant("panda", "peg_in_hole"))
    reset_to_home(model0, nominal)
    delta = np.array([0.002, -0.001, 0.0005])
    model = build_plant("panda", "peg_in_hole", perturb={body: tuple(delta)})
    data = mujoco.MjData(model)
    reset_to_home(model, data)
    assert np.allclose(data.body(body).xpos - nominal.body(body).xpos, delta, atol=1e-12)
    assert np.allclose(data.site(frame).xpos, nominal.site(frame).xpos, atol=1e-12)
    if body == "peg":   # the displaced grasp holds
        hand = model.body("panda_hand").id
        start = data.body("peg").xpos - data.xpos[hand]
        for _ in range(500):
            mujoco.mj_step(model, data)
        assert np.linalg.norm(data.body("peg").xpos - data.xpos[hand] - start) < 1e-3


@pytest.mark.parametrize("scene", SCENES)
@pytest.mark.parametrize("robot", ROBOTS)
def test_kinematic_model_is_the_robot_and_the_frames(plants, robot, scene):
    info = robot_description(robot)
    kin = build_kinematic_model(robot, scene)
    assert kin.nq == len(info.joints) + 2
    assert mujoco.mjtJoint.mjJNT_FREE not in kin.jnt_type
    for body in bodies(scene):
        assert mujoco.mj_name2id(kin, mujoco.mjtObj.mjOBJ_BODY, body) < 0
    plant = plants[robot, scene]
    kd, pd = mujoco.MjData(kin), mujoco.MjData(plant)
    reset_to_home(kin, kd)
    reset_to_home(plant, pd)
    for frame in taught_frames(scene):
        assert np.allclose(kd.site(frame).xpos, pd.site(frame).xpos, atol=1e-12), frame
        assert np.allclose(kd.site(frame).xmat, pd.site(frame).xmat, atol=1e-12), frame
    # tool frames move with q, world frames do not
    world = [f for f in taught_frames(scene) if f not in tool_frames(scene)]
    before = {f: kd.site(f).xpos.copy() for f in taught_frames(scene)}
    kd.qpos[kin.joint(info.joints[0]).qposadr[0]] += 0.3
    mujoco.mj_kinematics(kin, kd)
    assert np.linalg.norm(kd.site("grip_point").xpos - before["grip_point"]) > 0.05
    for f in world:
        assert np.allclose(kd.site(f).xpos, before[f])


def test_block_latches_onto_the_rail():
    """Press the block (weld to the mocap tool_mount of the standalone scene)
    down onto the rail: the jaws spring open, snap under the lips and hold it
    against a 20 N pull once the weld is released."""
    model = mujoco.MjModel.from_xml_path(str(scene_path("top_hat_rail")))
    data = mujoco.MjData(model)
    mount = model.body("tool_mount").mocapid[0]
    mujoco.mj_forward(model, data)
    rail_r = data.site("rail").xmat.reshape(3, 3)
    rail_q = np.zeros(4)
    mujoco.mju_mat2Quat(rail_q, rail_r.flatten())
    tool_q = np.zeros(4)
    mujoco.mju_mulQuat(tool_q, rail_q, np.array([0, 1.0, 0, 0]))
    tool_r = np.zeros(9)
    mujoco.mju_quat2Mat(tool_r, tool_q)
    latched = data.site("rail").xpos + rail_r @ [0.1, 0, 0.0075]

    def put_block(height):
        data.mocap_quat[mount] = tool_q
        data.mocap_pos[mount] = latched + [0, 0, height] - tool_r.reshape(3, 3) @ [0, 0, 0.105]

    put_block(0.02)
    data.qpos[:3] = latched + [0, 0, 0.02]
    data.qpos[3:7] = rail_q
    jaws = [model.joint(j).qposadr[0] for j in ("block_latch_p", "block_latch_n")]
    opened = 0.0
    for k in range(1300):   # 10 mm/s down, 0.3 mm overpress
        put_block(max(0.02 - 0.00002 * k, -0.0003))
        mujoco.mj_step(model, data)
        opened = max(opened, *data.qpos[jaws])
    assert opened > 0.001                       # the jaws sprang past the lips
    assert np.all(np.abs(data.qpos[jaws]) < 3e-4)  # and snapped back
    data.eq_active[model.equality("grasp").id] = 0
    block = model.body("block").id
    for _ in range(500):
        data.xfrc_applied[block, 2] = 20.0
        mujoco.mj_step(model, data)
    assert np.linalg.norm(data.body("block").xpos - latched) < 1e-3


def test_bad_names_raise_workbench_error():
    with pytest.raises(WorkbenchError, match=r"unknown robot 'kuka'.*panda.*ur5e"):
        build_plant("kuka", "tabletop")
    with pytest.raises(WorkbenchError, match=r"unknown scene 'kitchen'.*peg_in_hole"):
        build_plant("panda", "kitchen")
    with pytest.raises(WorkbenchError, match=r"unknown scene 'kitchen'"):
        build_kinematic_model("panda", "kitchen")
    with pytest.raises(WorkbenchError, match=r"unknown body 'table' in scene 'peg_in_hole'; "
                                             r"available: peg, hole_block"):
        build_plant("panda", "peg_in_hole", perturb={"table": (0, 0, 0.01)})
    with pytest.raises(WorkbenchError, match="unknown scene"):
        taught_frames("nope")
    with pytest.raises(WorkbenchError, match="unknown scene"):
        bodies("nope")
