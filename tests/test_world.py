"""workbench.sim.world: the simulated world stands without a driver — stepping,
its servos, IO wiring and peripherals, ground truth."""

from __future__ import annotations

import numpy as np
import pytest

from workbench.robot import robot_description
from workbench.sim.peripherals import DelayedInput
from workbench.sim.world import World


def test_a_world_steps_one_control_period_and_tracks_its_servo_velocity():
    world = World("ur5e", "tabletop", rate=500)
    q0 = world.data.qpos[world.arm_qpos].copy()
    assert np.allclose(q0, robot_description("ur5e").home)
    qdot = np.zeros(6)
    qdot[0] = 0.2
    world.set_arm_velocity(qdot)
    for _ in range(250):
        world.step()
    assert world.cycles == 250 and world.sim_time == pytest.approx(0.5)
    moved = world.data.qpos[world.arm_qpos] - q0
    assert moved[0] == pytest.approx(0.1, abs=0.01) and np.abs(moved[1:]).max() < 1e-3


def test_a_peripheral_sees_the_world_outputs_and_drives_its_inputs():
    world = World(peripherals=[DelayedInput("clamp_close", "clamp_closed", delay=0.1)])
    assert world.inputs() == {"clamp_closed": False}
    world.set_output("clamp_close", True)
    while not world.read_input("clamp_closed"):
        world.step()
        assert world.sim_time < 1.0
    assert world.sim_time == pytest.approx(0.1, abs=world.period + 1e-9)
    world.reset()
    assert world.outputs() == {} and world.inputs() == {"clamp_closed": False}


def test_a_world_takes_a_description_and_reports_its_truth():
    world = World(robot_description("panda"), "peg_in_hole")
    assert world.gripper.held == "peg"
    frames, bodies = world.truth_frames(), world.truth_bodies()
    assert set(frames) == {"grip_point", "hole", "robot.ee_link"}
    assert set(bodies) == {"peg", "hole_block"}
    assert np.allclose(bodies["peg"][0], frames["grip_point"][0], atol=1e-9)
    # the peak is of the tared reading (DESIGN §11): the held peg's weight is not a contact
    assert np.linalg.norm(world.true_wrench()[:3]) > 5.0
    assert world.max_wrench == {"force": 0.0, "torque": 0.0}
