"""workbench.robot: the joint velocity interface on the MuJoCo plant, the F/T
reading and its noise, digital IO and peripherals, test hooks, grasping, the
control rate, ground truth and headless speed."""

from __future__ import annotations

import time

import mujoco
import numpy as np
import pytest

from workbench.errors import WorkbenchError
from workbench.robot import RobotInterface, RobotState
from workbench.robot.mujoco_driver import MujocoRobot
from workbench.sim.peripherals import DelayedInput, Screwdriver

ROBOTS = ["panda", "ur5e"]
G = 9.81


def _rot(quat: np.ndarray) -> np.ndarray:
    mat = np.empty(9)
    mujoco.mju_quat2Mat(mat, quat)
    return mat.reshape(3, 3)


def _run(robot: MujocoRobot, seconds: float, qdot: np.ndarray | None = None) -> None:
    for _ in range(round(seconds * robot.rate)):
        if qdot is not None:
            robot.command(qdot)
        robot.wait_cycle()


def _goto(robot: MujocoRobot, target: np.ndarray, seconds: float = 2.0,
          site: str = "grip_point") -> None:
    """Test helper (reads the plant, as a test may): resolved-rate motion of `site`
    to `target`, orientation held."""
    m, d = robot.model, robot.data
    sid = m.site(site).id
    r0 = d.site_xmat[sid].reshape(3, 3).copy()
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for _ in range(round(seconds * robot.rate)):
        mujoco.mj_jacSite(m, d, jp, jr, sid)
        jac = np.vstack([jp, jr])[:, robot.world.arm_dofs]
        r = d.site_xmat[sid].reshape(3, 3)
        err = np.concatenate([target - d.site_xpos[sid],
                              0.5 * sum(np.cross(r[:, i], r0[:, i]) for i in range(3))])
        robot.command(np.linalg.pinv(jac) @ (4.0 * err))
        robot.wait_cycle()
    robot.command(np.zeros(robot.n))


def _world_force(robot: MujocoRobot, wrench: np.ndarray) -> np.ndarray:
    return _rot(robot.truth_pose("ft_site")[1]) @ wrench[:3]


# ------------------------------------------------------------------ interface

def test_interface_shape():
    robot = MujocoRobot()
    assert isinstance(robot, RobotInterface)
    assert robot.joints == [f"panda_joint{i}" for i in range(1, 8)]
    assert robot.rate == 250.0 and robot.period == pytest.approx(0.004)
    assert robot.substeps == 2 and robot.physics_timestep == pytest.approx(0.002)
    state = robot.read()
    assert isinstance(state, RobotState)
    assert state.time == 0.0 and state.q.shape == (7,) and state.qd.shape == (7,)
    assert state.wrench.shape == (6,) and state.inputs == {}
    assert np.allclose(state.q, robot.info.home)
    assert state.gripper == pytest.approx(0.04)          # tabletop starts open
    state.q[0] = 99.0                                     # a copy
    assert robot.read().q[0] != 99.0


@pytest.mark.parametrize("robot_name", ROBOTS)
def test_constant_joint_velocity_is_tracked(robot_name):
    robot = MujocoRobot(robot_name, "tabletop")
    qdot = np.zeros(robot.n)
    qdot[0], qdot[1], qdot[-1] = 0.3, 0.1, -0.5
    start = robot.read()
    _run(robot, 0.5, qdot)                 # past the servo's transient
    mid = robot.read()
    _run(robot, 0.5, qdot)
    end = robot.read()
    rate = (end.q - mid.q) / (end.time - mid.time)
    assert np.allclose(rate, qdot, atol=1e-4)
    assert np.allclose(end.qd, qdot, atol=1e-4)
    lag = start.q + qdot * end.time - end.q        # position behind the integrated command
    assert np.abs(lag).max() < 0.02


def test_command_is_clipped_and_checked():
    robot = MujocoRobot()
    robot.command(np.full(7, 100.0))
    _run(robot, 0.3)
    assert np.allclose(robot.data.ctrl[robot.world.arm_actuators], robot.velocity_limit)
    assert np.allclose(robot.read().qd, robot.velocity_limit, rtol=0.02)
    with pytest.raises(WorkbenchError, match="shape"):
        robot.command(np.zeros(6))
    with pytest.raises(WorkbenchError, match="not finite"):
        robot.command(np.array([np.nan] + [0.0] * 6))
    assert not robot.data.ctrl[robot.world.arm_actuators].any()     # a bad command leaves zero
    with pytest.raises(WorkbenchError, match="not finite"):
        robot.command(np.array([np.inf] + [0.0] * 6))
    # finite values whose sum overflows are finite: clipped, not refused
    robot.command(np.array([1e308, 1e308, -1e308, -1e308, 0.0, 0.0, 1e308]))
    sent = robot.data.ctrl[robot.world.arm_actuators]
    assert sent.tolist() == (np.array([1, 1, -1, -1, 0, 0, 1]) * robot.velocity_limit).tolist()
    with pytest.raises(WorkbenchError, match="wrench_bias"):
        MujocoRobot(wrench_bias=[1.0, 2.0])


@pytest.mark.parametrize("robot_name,scene", [("panda", "tabletop"), ("ur5e", "tabletop"),
                                              ("panda", "peg_in_hole")])
def test_zero_command_holds_under_gravity(robot_name, scene):
    robot = MujocoRobot(robot_name, scene)
    flange = robot.truth_frames()["robot.ee_link"][0]
    _run(robot, 2.0, np.zeros(robot.n))
    assert robot.sim_time == pytest.approx(2.0)
    assert np.linalg.norm(robot.truth_frames()["robot.ee_link"][0] - flange) < 1e-3


# ------------------------------------------------------------------ wrench

def _sensor_mass(robot: MujocoRobot) -> float:
    """Mass hanging from the sensor site: the sensor body's subtree (hand, fingers)."""
    body = robot.model.site_bodyid[robot.model.site("ft_site").id]
    return float(robot.model.body_subtreemass[body])


@pytest.mark.parametrize("robot_name", ROBOTS)
def test_hanging_tool_and_part_read_plus_mg_up(robot_name):
    empty = MujocoRobot(robot_name, "tabletop")
    held = MujocoRobot(robot_name, "peg_in_hole")
    for robot in (empty, held):
        _run(robot, 0.5)
    f_empty = _world_force(empty, empty.read().wrench)
    f_held = _world_force(held, held.read().wrench)
    tool = _sensor_mass(empty)
    peg = float(held.model.body("peg").mass[0])
    assert np.allclose(f_empty, [0, 0, tool * G], atol=0.01 * tool * G)
    assert f_held[2] - f_empty[2] == pytest.approx(peg * G, rel=0.02)
    assert np.linalg.norm(f_held[:2]) < 0.05


def test_wrench_noise_is_seeded_and_bias_added():
    def readings(**kw):
        robot = MujocoRobot(wrench_noise=0.5, **kw)
        out = []
        for _ in range(200):
            robot.wait_cycle()
            out.append(robot.read().wrench)
            robot.read()                         # extra reads draw nothing
        return robot, np.array(out)

    a, wa = readings(seed=3)
    _, wb = readings(seed=3)
    _, wc = readings(seed=4)
    assert np.array_equal(wa, wb)
    assert not np.allclose(wa, wc)
    truth = a.true_wrench()
    assert np.std(wa[:, 0]) == pytest.approx(0.5, rel=0.2)
    assert np.mean(wa[:, 2]) == pytest.approx(truth[2], abs=0.15)
    # the peak is noise-free: the noiseless robot's peak
    quiet = MujocoRobot()
    _run(quiet, 200 / quiet.rate)
    assert a.max_wrench["force"] == pytest.approx(quiet.max_wrench["force"], rel=1e-9)
    bias = np.array([1.0, -2.0, 3.0, 0.1, 0.2, -0.3])
    biased = MujocoRobot(wrench_bias=bias)
    assert np.allclose(biased.read().wrench - biased.true_wrench(), bias)


def test_apply_wrench_pushes_the_hand_and_the_sensor_reads_it():
    robot = MujocoRobot("panda", "tabletop")
    _run(robot, 0.2)
    hand = robot.info.tool_body
    w0, p0 = robot.read().wrench, robot.truth_pose(hand)[0]
    robot.apply_wrench(hand, [20.0, 0, 0], duration=0.4)
    _run(robot, 0.3)
    dw = _world_force(robot, robot.read().wrench - w0)
    assert np.allclose(dw, [-20.0, 0, 0], atol=0.2)            # robot side on tool side
    assert robot.truth_pose(hand)[0][0] - p0[0] > 1e-4         # the stiff servo yields a little
    assert robot.max_wrench["force"] > 20.0
    _run(robot, 0.5)                                           # the push is over
    assert np.allclose(robot.read().wrench, w0, atol=0.05)
    assert np.linalg.norm(robot.truth_pose(hand)[0] - p0) < 1e-4
    with pytest.raises(WorkbenchError, match="unknown body"):
        robot.apply_wrench("nope", [1, 0, 0])


def test_apply_wrench_moves_a_free_workpiece():
    robot = MujocoRobot("panda", "tabletop")
    p0 = robot.truth_bodies()["component_1"][0]
    robot.apply_wrench("component_1", [0, 0, 1.0], duration=0.2)   # 2 x its weight, up
    _run(robot, 0.2)
    assert robot.truth_bodies()["component_1"][0][2] - p0[2] > 0.05


# ------------------------------------------------------------------ IO and peripherals

def test_outputs_and_scheduled_inputs():
    robot = MujocoRobot()
    robot.set_output("lamp", True)
    assert robot.outputs() == {"lamp": True}
    robot.outputs()["lamp"] = False                            # a copy
    assert robot.outputs()["lamp"]
    robot.schedule_input("part_present", True, at_time=0.1)
    robot.schedule_input("part_present", False, at_time=0.2)
    seen = []
    while robot.sim_time < 0.3 - 1e-9:
        robot.wait_cycle()
        seen.append((robot.sim_time, robot.read().inputs["part_present"]))
    rises = [t for (t, v), (_, w) in zip(seen[1:], seen[:-1], strict=True) if v and not w]
    falls = [t for (t, v), (_, w) in zip(seen[1:], seen[:-1], strict=True) if w and not v]
    assert rises == [pytest.approx(0.1)] and falls == [pytest.approx(0.2)]
    robot.reset()
    assert robot.outputs() == {} and robot.read().inputs == {}


def test_delayed_input_peripheral():
    robot = MujocoRobot(peripherals=[DelayedInput("clamp_close", "clamp_closed", delay=0.2)])
    assert robot.read().inputs == {"clamp_closed": False}
    _run(robot, 0.1)
    robot.set_output("clamp_close", True)
    t_on = robot.sim_time
    while not robot.read().inputs["clamp_closed"]:
        robot.wait_cycle()
        assert robot.sim_time < 1.0
    assert robot.sim_time - t_on == pytest.approx(0.2, abs=robot.period + 1e-9)
    robot.set_output("clamp_close", False)
    robot.wait_cycle()
    assert not robot.read().inputs["clamp_closed"]


def test_screwdriver_peripheral_tightens_at_a_screw_only():
    robot = MujocoRobot("panda", "screwdriving")
    screwdriver = robot.peripherals[0]
    assert isinstance(screwdriver, Screwdriver)
    assert robot.read().inputs == {"screw_tight": False}
    fixture = robot.truth_pose("screwdriver_fixture")[0]   # the screwdriver stands there
    _goto(robot, fixture + [0, 0, 0.1], 1.5)
    _goto(robot, fixture, 1.0)                              # fingers around the handle
    robot.gripper(robot.info.gripper_closed)
    _run(robot, 0.5)
    assert robot.held == "screwdriver"
    _goto(robot, fixture + [0, 0, 0.1], 1.5)                # out of the fixture
    screw = robot.truth_pose("screw_2")[0]
    _goto(robot, screw + [0.006, 0, 0.01], 1.5)          # off to the side: nothing
    robot.set_output("screwdriver_on", True)
    _run(robot, 1.0)
    assert not robot.read().inputs["screw_tight"]
    _goto(robot, screw + [0, 0, 0.001], 1.5)             # on the screw, 1 mm above the entry
    assert np.linalg.norm(robot.truth_pose("screwdriver")[0] - screw) < 0.002
    t0 = robot.sim_time
    while not robot.read().inputs["screw_tight"]:
        robot.command(np.zeros(robot.n))
        robot.wait_cycle()
        assert robot.sim_time - t0 < 2.0
    assert screwdriver.tightened == ["screw_2"]
    _run(robot, 0.2)
    assert robot.read().inputs["screw_tight"]             # stays up while on
    robot.set_output("screwdriver_on", False)
    robot.wait_cycle()
    assert not robot.read().inputs["screw_tight"]
    robot.reset()
    assert screwdriver.tightened == [] and robot.read().inputs == {"screw_tight": False}


def test_no_default_peripherals_when_given_none():
    assert MujocoRobot(scene="screwdriving", peripherals=[]).peripherals == []


# ------------------------------------------------------------------ gripper and grasp

def test_gripper_closes_on_a_part_grasps_and_releases_it():
    robot = MujocoRobot("panda", "tabletop")
    part = robot.truth_bodies()["component_1"][0]
    _goto(robot, part + [0, 0, 0.08], 1.0)
    _goto(robot, part, 1.0)
    assert robot.held is None and not robot.gripper_moving()
    robot.gripper(0.0)
    assert robot.gripper_moving()
    cycles = 0
    while robot.gripper_moving():
        robot.wait_cycle()
        cycles += 1
    assert 0 < cycles < 100
    assert robot.held == "component_1"
    assert robot.read().gripper == pytest.approx(0.015, abs=0.001)    # half the 30 mm cube
    _goto(robot, part + [0, 0, 0.1], 1.0)
    assert robot.truth_bodies()["component_1"][0][2] - part[2] > 0.09
    robot.gripper(0.04)                              # wider than held: the weld lets go
    assert robot.held is None
    _run(robot, 0.5)
    assert robot.truth_bodies()["component_1"][0][2] < part[2] + 0.001   # back on the table
    assert robot.read().gripper == pytest.approx(0.04, abs=1e-4)


def test_grasp_hooks_on_a_held_peg():
    robot = MujocoRobot("panda", "peg_in_hole")
    assert robot.held == "peg"
    robot.gripper(0.0)                                # squeezing harder keeps it
    _run(robot, 0.1)
    assert robot.held == "peg"
    robot.release_grasp()
    robot.gripper(0.04)
    _run(robot, 0.3)
    assert robot.held is None
    assert robot.truth_bodies()["peg"][0][2] < robot.truth_pose("grip_point")[0][2] - 0.05
    robot.reset()
    assert robot.held == "peg"
    assert np.allclose(robot.truth_bodies()["peg"][0], robot.truth_pose("grip_point")[0])
    with pytest.raises(WorkbenchError, match="cannot grasp"):
        robot.grasp("hole_block")


# ------------------------------------------------------------------ rate, truth, speed

@pytest.mark.parametrize("rate", [50, 99.9, 1000.1, 5000, "fast"])
def test_rate_outside_range_raises(rate):
    with pytest.raises(WorkbenchError, match="rate"):
        MujocoRobot(rate=rate)


@pytest.mark.parametrize("rate,substeps,dt", [(100, 5, 0.002), (500, 1, 0.002),
                                              (1000, 1, 0.001), (300, 2, 1 / 600)])
def test_rate_sets_exact_period(rate, substeps, dt):
    robot = MujocoRobot(rate=rate)
    assert robot.substeps == substeps and robot.physics_timestep == pytest.approx(dt)
    _run(robot, 0.1)
    assert robot.cycles == round(0.1 * rate)
    assert robot.sim_time == pytest.approx(0.1)


def test_perturb_moves_the_body_not_the_taught_frame():
    nominal = MujocoRobot("panda", "tabletop")
    delta = np.array([0.01, -0.005, 0.0])
    moved = MujocoRobot("panda", "tabletop", perturb={"component_1": tuple(delta)})
    body0, body1 = nominal.truth_bodies()["component_1"], moved.truth_bodies()["component_1"]
    assert np.allclose(body1[0] - body0[0], delta, atol=1e-12)
    frames0, frames1 = nominal.truth_frames(), moved.truth_frames()
    assert set(frames1) == {"grip_point", "component_1", "component_2", "robot.ee_link"}
    for name in frames0:
        assert np.allclose(frames1[name][0], frames0[name][0], atol=1e-12), name
        assert np.allclose(frames1[name][1], frames0[name][1], atol=1e-12), name
    assert np.allclose(frames1["component_1"][0], body0[0], atol=1e-12)
    assert np.isclose(np.linalg.norm(frames1["robot.ee_link"][1]), 1.0)
    with pytest.raises(WorkbenchError):
        MujocoRobot("panda", "tabletop", perturb={"nope": (0, 0, 0)})


def test_truth_pose_of_a_name_both_a_site_and_a_body_is_the_site():
    # component_1 is the taught frame (site) and the workpiece (body); perturbed apart
    delta = np.array([0.01, -0.005, 0.0])
    robot = MujocoRobot("panda", "tabletop", perturb={"component_1": tuple(delta)})
    site, body = robot.truth_frames()["component_1"], robot.truth_bodies()["component_1"]
    assert np.allclose(body[0] - site[0], delta, atol=1e-12)
    assert np.allclose(robot.truth_pose("component_1")[0], site[0], atol=1e-12)


def test_realtime_pacing():
    robot = MujocoRobot(realtime=True)
    start = time.perf_counter()
    _run(robot, 0.2)
    assert time.perf_counter() - start >= 0.19


def test_headless_run_is_faster_than_real_time():
    robot = MujocoRobot("panda", "tabletop", rate=250)
    zero = np.zeros(robot.n)
    start = time.perf_counter()
    for _ in range(2500):
        robot.read()
        robot.command(zero)
        robot.wait_cycle()
    wall = time.perf_counter() - start
    assert robot.sim_time == pytest.approx(10.0)
    # generous: the plant runs ~15-90x real time here; twice real time still
    # fails if a command or cycle waited as much as 2 ms (a 4 ms sleep gives 1x)
    assert wall < 0.5 * robot.sim_time, (
        f"10 s simulated took {wall:.2f} s wall ({robot.sim_time / wall:.1f}x real time)")


@pytest.mark.parametrize("index", [slice(2, 5), np.array([1, 4, 7])])
def test_a_reading_is_a_copy_of_the_plants_joints_contiguous_or_not(index) -> None:
    # the shipped robots' joints are contiguous in MjData (the slice's view copied); a
    # model whose arm joints are not gets the same values by a gather
    from workbench.robot.mujoco_driver import _copier

    plant = np.arange(10.0)
    copy = _copier(plant, index)
    first = copy()
    assert first.tolist() == plant[index].tolist()
    plant[:] = -1.0  # the plant moves on: the reading taken stays, the next one follows
    assert first.tolist() == np.arange(10.0)[index].tolist()
    assert copy().tolist() == [-1.0] * 3
