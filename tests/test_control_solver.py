"""The strict-priority stack (workbench.control.solver, stack): priorities, limits, loops."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import workbench as wb
from workbench.control import ForceController, JointTask, PositionController, Stack, Task
from workbench.control.solver import PrioritySolver
from workbench.kinematics import FrameTree
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters

DT = 0.004


@pytest.fixture(scope="module")
def library() -> wb.Library:
    return wb.load(library=True, robot="panda")


@pytest.fixture(scope="module")
def home(library) -> np.ndarray:
    return np.array(library["robot"]["home"].value)


@pytest.fixture
def tree(library, home) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"),
                     library["robot"]["joints"].value)
    tree.update(home)
    return tree


@pytest.fixture
def stack(library, tree) -> Stack:
    return Stack.from_robot(library["robot"], tree)


def tracking(library, tree, name, **edits):
    skill = library["cartesian_tracking"].clone(name, tool="grip_point",
                                                target="component_1", **edits)
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    return task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)


@pytest.mark.parametrize("method", ["hierarchical", "sequential"])
def test_a_lower_task_never_disturbs_a_higher_one(library, tree, stack, home, method):
    stack.method = method
    high = tracking(library, tree, f"high_{method}", axes="x, y, z", offsets="0.1, 0, 0.1")
    low = tracking(library, tree, f"low_{method}", offsets="0.3, 0.2, 0.5, 1, 0, 0")
    alone = stack.solve([[high]], DT, q=home)
    both = stack.solve([[high], [low]], DT, q=home)
    assert alone.ok and both.ok
    assert np.abs(high.jacobian @ (alone.qdot - both.qdot)).max() < 1e-9
    exact = 1e-8 if method == "hierarchical" else 1e-6  # sequential: 1e-6 regularization
    assert np.abs(high.jacobian @ both.qdot - high.velocity).max() < exact
    first, second = both.levels
    assert (first.rank, first.sacrificed) == (3, False)
    assert (second.rows, second.rank, second.sacrificed, second.reason) == (6, 3, True,
                                                                           "priority")


def test_a_compatible_lower_task_is_achieved_in_the_null_space(library, tree, stack, home):
    high = tracking(library, tree, "pos", axes="x, y, z", offsets="0.1, 0, 0.1")
    low = tracking(library, tree, "rot", axes="roll, pitch, yaw", offsets="3.0, 0.1, 0.2")
    result = stack.solve([[high], [low]], DT, q=home)
    assert [lv.sacrificed for lv in result.levels] == [False, False]
    assert np.abs(low.jacobian @ result.qdot - low.velocity).max() < 1e-8


def test_free_degrees_of_freedom_stay_still(library, tree, stack, home):
    task = tracking(library, tree, "three", axes="x, y, z", offsets="0.05, 0.02, 0.1")
    result = stack.solve([[task]], DT, q=home)
    minimal = np.linalg.pinv(task.jacobian) @ task.velocity  # no limit is active here
    assert np.abs(result.qdot - minimal).max() < 1e-9


def test_the_two_methods_agree_with_limits_active():
    rng = np.random.default_rng(1)
    hier, seq = PrioritySolver(7, "hierarchical"), PrioritySolver(7, "sequential")
    for _ in range(50):
        jacs = [rng.normal(size=(k, 7)) for k in (3, 3, 4)]
        vels = [rng.normal(size=k) * 2 for k in (3, 3, 4)]
        lo, hi = -rng.uniform(0.2, 1, 7), rng.uniform(0.2, 1, 7)
        a, ok_a, _, rep_a = hier.solve(jacs, vels, lo, hi)
        b, ok_b, _, rep_b = seq.solve(jacs, vels, lo, hi)
        assert ok_a and ok_b
        assert np.abs(jacs[0] @ (a - b)).max() < 1e-4
        assert abs(rep_a[0].residual - rep_b[0].residual) < 1e-4
        assert np.all(a >= lo) and np.all(a <= hi)


def test_a_failed_solve_commands_zero_velocity(library, tree, stack, home):
    task = tracking(library, tree, "nan", axes="z")
    stack.update([[task]], DT)
    task.velocity[:] = np.nan
    result = stack.solve([[task]], DT, update=False)
    assert not result.ok and "failed" in result.status
    assert np.array_equal(result.qdot, np.zeros(7))


def test_limits_hold_over_10000_cycles_of_random_targets(library, tree, stack, home):
    robot = library["robot"]
    lower, upper = np.array(robot["position_lower"].value), np.array(robot["position_upper"].value)
    vmax = np.array(robot["velocity_limit"].value)
    posture = JointTask(tree, desired=home, controller=PositionController(20.0, np.inf))
    pose = tracking(library, tree, "random_pose")
    pose._groups[0][1].max_velocity = 5.0
    rng = np.random.default_rng(7)
    q = home.copy()
    worst_q, worst_v = -np.inf, -np.inf
    for i in range(10_000):
        if i % 40 == 0:
            posture.set_desired(rng.uniform(lower - 1.0, upper + 1.0))
            pose.set_desired(rng.uniform([-1, -1, -0.5, -4, -4, -4], [1, 1, 1.5, 4, 4, 4]))
        levels = [[posture], [pose]] if i % 80 < 40 else [[pose], [posture]]
        result = stack.solve(levels, DT, q=q)
        assert result.ok
        worst_v = max(worst_v, float(np.max(np.abs(result.qdot) - vmax)))
        q = q + result.qdot * DT
        worst_q = max(worst_q, float(np.max(q - upper)), float(np.max(lower - q)))
    assert worst_q <= 0.0 and worst_v <= 1e-12


def test_a_position_task_converges_exponentially_at_its_gain(library, tree, stack, home):
    tree.update(home)
    loop_z = tracking(library, tree, "probe", axes="z").loop.evaluate().values[2]
    task = tracking(library, tree, "settle", axes="z", offsets=str(loop_z + 0.02))
    gain = 5.0
    q = home.copy()
    errors = []
    for _ in range(500):
        stack.solve([[task]], DT, q=q)
        errors.append(task.errors["z"])
        q = q + stack.solve([[task]], DT, update=False).qdot * DT
    e0 = errors[0]
    assert e0 == pytest.approx(0.02, abs=1e-12)
    for n in (25, 50, 100, 200):
        assert errors[n] == pytest.approx(e0 * (1 - gain * DT) ** n, rel=0.01)
        assert errors[n] == pytest.approx(e0 * np.exp(-gain * n * DT), rel=0.05)
    assert abs(errors[-1]) < 1e-4


def sensor_reading(tree, loop, sensor, feature_wrench):
    """What the F/T sensor reads when the wrench at the feature frame is `feature_wrench`."""
    feature_from_sensor = loop.feature_frame().actInv(tree.pose(sensor))
    return feature_from_sensor.actInv(pin.Force(feature_wrench)).vector


def test_force_control_reaches_the_contact_force_against_a_spring(library, tree, stack, home):
    stiffness, desired = 5000.0, -10.0  # N/m; press down with 10 N (sensor sign)
    skill = library["cartesian"].clone("press_test", tool="grip_point", target="component_1")
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    start = loop.evaluate().values.copy()
    force = ForceController(gain=0.002, deadband=0.1, max_velocity=0.05)
    force.bind(["z"])
    press = Task(loop, ["z"], [desired], [(["z"], force)], name="press")
    others = ["x", "y", "roll", "pitch", "yaw"]
    hold = Task(loop, others, {c: start[i] for i, c in enumerate(loop.coordinates)},
                [(others, PositionController(5.0, 1.0))], name="hold")
    surface = start[2] - 0.005  # 5 mm below the tool
    q = home.copy()
    forces = []
    for _ in range(750):
        tree.update(q)
        z = loop.evaluate().values[2]
        fz = -stiffness * max(0.0, surface - z)  # the robot pushes the tool down on it
        reading = sensor_reading(tree, loop, stack.sensor_frame, np.array([0, 0, fz, 0, 0, 0]))
        result = stack.solve([[press], [hold]], DT, wrench=reading)
        assert result.ok
        forces.append(fz)
        q = q + result.qdot * DT
    forces = np.array(forces)
    assert abs(forces[-1] - desired) < 0.05 * abs(desired)
    assert forces.min() > desired * 1.05  # no overshoot beyond 5 %
    tail = forces[-100:]
    assert tail.max() - tail.min() < 0.01 * abs(desired)  # settled, no oscillation


@pytest.mark.parametrize("v", [0.0, -0.0, 1e-300, -1e-300, 0.5, -0.5])
@pytest.mark.parametrize("lo", [0.0, -0.0, -1.0])
@pytest.mark.parametrize("hi", [0.0, -0.0, 1.0])
def test_one_joints_qdot_is_clipped_max_then_min_signed_zeros_included(v, lo, hi):
    # numpy's clip loop in place on one element picks other signed zeros than max then
    # min: the solver clips the QP's answer as it always did
    rows = ([np.array([[1.0]])], [np.array([v])], np.array([lo]), np.array([hi]))
    qp, _ = PrioritySolver(1, "hierarchical", 1e-6)._hierarchical(*rows, (1,))
    x, ok, _, _ = PrioritySolver(1, "hierarchical", 1e-6).solve(*rows, report=False)
    assert ok
    assert x.tobytes() == np.minimum(np.maximum(qp, lo), hi).tobytes()
