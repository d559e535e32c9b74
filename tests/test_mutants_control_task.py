"""Tasks made in Python: their checks, messages and places, desired values, the
columns they give mink, and the one update path (issue 8's surviving mutants of
workbench/control/task.py and joint_task.py; docs/mutation/control_coordination.md)."""

from __future__ import annotations

from typing import Any

import mink
import numpy as np
import pytest

import workbench as wb
from workbench.control import (
    Controller,
    ForceController,
    JointTask,
    PositionController,
    Task,
    VelocityFeedforwardController,
    update_tasks,
)
from workbench.kinematics import CartesianChain, FrameTree, JointChain, KinematicLoop
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters

SIX = ("x", "y", "z", "roll", "pitch", "yaw")


@pytest.fixture(scope="module")
def library() -> wb.Library:
    return wb.load(library=True, robot="panda")


@pytest.fixture(scope="module")
def home(library: wb.Library) -> np.ndarray:
    return np.asarray(library["robot"]["home"].value, dtype=float)


@pytest.fixture
def tree(library: wb.Library, home: np.ndarray) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"), library["robot"]["joints"].value)
    tree.update(home)
    return tree


def robot_chains() -> list[Any]:
    return [JointChain("panda_link0", "panda_flange"), CartesianChain("panda_flange", "grip_point")]


@pytest.fixture
def loop(tree: FrameTree) -> KinematicLoop:
    """Grip point relative to component 1: coordinates x .. yaw."""
    return KinematicLoop(tree, robot_chains(), [
        CartesianChain("panda_link0", "component_1"),
        CartesianChain("component_1", "grip_point", "feature")])


@pytest.fixture
def two_chain_loop(tree: FrameTree) -> KinematicLoop:
    """Two feature chains giving the same names: coordinates a.x .. a.yaw, b.x .. b.yaw."""
    return KinematicLoop(tree, robot_chains(), [
        CartesianChain("panda_link0", "component_1", "feature", name="a"),
        CartesianChain("component_1", "grip_point", "feature", name="b")])


def p() -> PositionController:
    return PositionController(gain=1.0, max_velocity=10.0)


# -- the checks of Task(...) ---------------------------------------------------------

def test_python_task_mistakes_are_named_with_the_task_and_its_place(loop: KinematicLoop) -> None:
    cases = [
        (["x", "q", "w"], [(["x"], p())],
         "task 'reach': unknown coordinate 'q' (the loop gives x, y, z, roll, pitch, yaw)"),
        (["x", "x"], [(["x"], p())], "task 'reach': a coordinate is listed twice"),
        (["x", "y"], [(["x"], p()), (["x", "y"], p())],
         "task 'reach': coordinate 'x' has two controllers"),
        (["x", "y", "z"], [(["x"], p())],
         "task 'reach': coordinate 'y' has no controller (no controller_assignment lists it)"),
    ]
    for coordinates, controllers, message in cases:
        with pytest.raises(wb.WorkbenchError) as err:
            Task(loop, coordinates, None, controllers, name="reach", where="cell.py:3")
        assert (err.value.message, err.value.where) == (message, "cell.py:3")


def test_a_task_without_a_name_is_called_task_in_messages(loop: KinematicLoop) -> None:
    with pytest.raises(wb.WorkbenchError, match=r"^error: task 'task': unknown coordinate 'q'"):
        Task(loop, ["q"], None, [(["q"], p())])
    assert Task(loop, ["x"], None, [(["x"], p())]).name == "task"


def test_a_controller_may_list_coordinates_the_task_does_not_constrain(
        loop: KinematicLoop) -> None:
    task = Task(loop, ["x", "y"], None,
                [(["z", "x"], PositionController(2.0, 10.0)), (["y"], p())])
    state = loop.evaluate()
    task.update(state, 0.004)
    assert task.velocity == pytest.approx(np.array([2.0, 1.0]) * -state.values[:2])


def test_a_task_keeps_its_place_for_later_messages(loop: KinematicLoop) -> None:
    task = Task(loop, ["x", "y"], None, [(["x", "y"], p())], name="reach", where="cell.py:9")
    with pytest.raises(wb.WorkbenchError) as err:
        task.set_desired([0.1, 0.2, 0.3])
    assert (err.value.message, err.value.where) == (
        "task 'reach': 3 desired values for 2 coordinates", "cell.py:9")


# -- desired values --------------------------------------------------------------------

def test_desired_values_by_name_default_to_zero_and_none_means_zeros(
        loop: KinematicLoop) -> None:
    task = Task(loop, ["x", "y", "z"], {"z": 0.3, "x": 0.1}, [(["x", "y", "z"], p())])
    assert task.desired.tolist() == [0.1, 0.0, 0.3]
    task.set_desired(None)
    assert task.desired.tolist() == [0.0, 0.0, 0.0]


# -- state before the first update ------------------------------------------------------

def test_a_task_not_yet_updated_asks_for_nothing(loop: KinematicLoop) -> None:
    task = Task(loop, ["x", "yaw"], None, [(["x", "yaw"], p())])
    assert task.errors == {"x": 0.0, "yaw": 0.0}
    assert task.velocity.tolist() == [0.0, 0.0]
    assert task.compute_error(loop.tree.configuration).tolist() == [0.0, 0.0]


# -- the columns mink sees -------------------------------------------------------------

def test_a_task_given_nv_and_dofs_puts_its_rows_in_those_columns(
        loop: KinematicLoop, library: wb.Library) -> None:
    task = Task(loop, ["x", "z"], None, [(["x", "z"], p())], nv=12, dofs=slice(3, 10))
    task.update(loop.evaluate(), 0.004)
    jac = task.compute_jacobian(loop.tree.configuration)
    assert jac.shape == (2, 12)
    assert np.array_equal(jac[:, 3:10], task.jacobian)
    assert not jac[:, :3].any() and not jac[:, 10:].any()
    # the same through the spec of a skill's task
    skill = library["cartesian_tracking"].clone("t_columns", tool="grip_point",
                                                target="component_1", axes="x, z")
    spec_loop = loop_from_parameters(loop.tree, skill["kinematic_elements"][0])
    from_spec = task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=spec_loop,
                                     nv=12, dofs=slice(3, 10))
    from_spec.update(spec_loop.evaluate(), 0.004)
    jac = from_spec.compute_jacobian(loop.tree.configuration)
    assert jac.shape == (2, 12) and np.array_equal(jac[:, 3:10], from_spec.jacobian)


def test_mink_solves_a_task_directly_for_its_velocity(loop: KinematicLoop) -> None:
    task = Task(loop, ["x", "y", "z"], None, [(["x", "y", "z"], VelocityFeedforwardController(
        [0.01, -0.02, 0.03]))])
    task.update(loop.evaluate(), 0.004)
    v = mink.solve_ik(loop.tree.configuration, [task], 0.004, "daqp", damping=1e-9)
    assert task.jacobian @ v[:7] == pytest.approx([0.01, -0.02, 0.03], abs=1e-6)


# -- update ------------------------------------------------------------------------------

class Integrator(Controller):
    """A user's controller that reads dt: it commands the error accumulated over time."""

    def __init__(self) -> None:
        self.arguments = {}
        self.total: np.ndarray | None = None

    def velocity(self, error: np.ndarray, dt: float, out: np.ndarray) -> None:
        self.total = error * dt if self.total is None else self.total + error * dt
        out[:] = self.total


def test_each_controller_gets_the_cycles_dt(loop: KinematicLoop) -> None:
    # rows of one group contiguous (x, y) and interleaved (yaw, z: rows 2 and 0)
    together, apart = Integrator(), Integrator()
    task = Task(loop, ["z", "x", "y", "yaw"], None,
                [(["x", "y"], together), (["z", "yaw"], apart)])
    state = loop.evaluate()
    task.update(state, 0.5)
    assert task.velocity == pytest.approx(0.5 * task.error)


def test_chain_qualified_angles_are_wrapped_and_qualified_forces_pair_with_the_wrench(
        two_chain_loop: KinematicLoop) -> None:
    loop = two_chain_loop
    state = loop.evaluate()
    yaw = state.values[loop.coordinates.index("b.yaw")]
    task = Task(loop, ["b.yaw", "b.z"], {"b.yaw": yaw + 2 * np.pi - 0.1, "b.z": -10.0},
                [(["b.yaw"], p()), (["b.z"], ForceController())])
    task.update(state, 0.004, np.array([0.0, 0.0, -4.0, 0.0, 0.0, 0.0]))
    assert task.errors == {"b.yaw": pytest.approx(-0.1), "b.z": pytest.approx(-6.0)}


def test_a_force_task_updated_without_the_wrench_is_refused_at_its_place(
        loop: KinematicLoop) -> None:
    task = Task(loop, ["z"], [-10.0], [(["z"], ForceController())], name="press",
                where="cell.py:4")
    message = "task 'press' is force controlled and needs the wrench at the feature frame"
    with pytest.raises(wb.WorkbenchError) as err:
        task.update(loop.evaluate(), 0.004)
    assert (err.value.message, err.value.where) == (message, "cell.py:4")
    with pytest.raises(wb.WorkbenchError) as err:
        update_tasks([task], 0.004)
    assert (err.value.message, err.value.where) == (message, "cell.py:4")


def test_update_tasks_uses_the_states_given_and_returns_those_it_evaluated(
        loop: KinematicLoop, two_chain_loop: KinematicLoop, home: np.ndarray) -> None:
    first = Task(loop, ["x"], None, [(["x"], p())])
    second = Task(two_chain_loop, ["b.x"], None, [(["b.x"], p())])
    before = loop.evaluate()
    loop.tree.update(home + 0.1)   # the given state is of the pose before
    states = {id(loop): before}
    update_tasks([first, second], 0.004, states=states)
    assert first.errors["x"] == pytest.approx(-before.values[0])
    assert set(states) == {id(loop), id(two_chain_loop)}
    assert second.errors["b.x"] == pytest.approx(-states[id(two_chain_loop)].values[6])
    assert states[id(two_chain_loop)].values[6] != pytest.approx(before.values[0])


# -- joint tasks ----------------------------------------------------------------------

def test_a_joint_task_without_a_controller_moves_each_joint_at_its_error(
        tree: FrameTree, home: np.ndarray) -> None:
    task = JointTask(tree, desired=list(home + 3.0))
    assert task.name == "joint_task"
    task.update(task.loop.evaluate(), 0.004)
    assert task.velocity == pytest.approx(np.full(7, 3.0))  # gain 1, no velocity bound
    posture = JointTask.posture(tree, list(home + 0.5))
    posture.update(posture.loop.evaluate(), 0.004)
    assert posture.name == "posture" and posture.velocity == pytest.approx(np.full(7, 0.5))


def test_a_joint_task_with_a_controller_it_cannot_serve_is_refused_at_its_place(
        tree: FrameTree) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        JointTask(tree, controller=VelocityFeedforwardController([0.1, 0.2]), where="cell.py:5")
    assert err.value.where == "cell.py:5" and "'velocity' has 2 values for 7" in err.value.message
    with pytest.raises(wb.WorkbenchError) as err:
        JointTask(tree, desired=[0.0], where="cell.py:6")
    assert (err.value.message, err.value.where) == (
        "task 'joint_task': 1 desired values for 7 coordinates", "cell.py:6")


def test_a_joint_task_gives_mink_the_arm_columns(tree: FrameTree, home: np.ndarray) -> None:
    task = JointTask(tree, desired=list(home))
    task.update(task.loop.evaluate(), 0.004)
    jac = task.compute_jacobian(tree.configuration)
    assert jac.shape == (7, tree.model.nv) and np.array_equal(jac[:, :7], np.eye(7))


class SliderLoop:
    """A user's own loop (the Task API takes anything with `coordinates` and
    `evaluate()`): one coordinate, moved by joint 2 of 3, no frame tree."""

    coordinates = ("s",)

    def evaluate(self) -> Any:
        from workbench.kinematics.loop import LoopState
        return LoopState(np.array([0.25]), self.coordinates, np.array([[0.0, 1.0, 0.0]]))


def test_a_loop_without_a_frame_tree_fills_the_first_columns(tree: FrameTree) -> None:
    task = Task(SliderLoop(), ["s"], [1.0], [(["s"], p())])
    task.update(task.loop.evaluate(), 0.004)
    assert task.velocity.tolist() == [0.75]
    jac = task.compute_jacobian(tree.configuration)   # mink's model: 9 columns
    assert jac.tolist() == [[0.0, 1.0, 0.0] + [0.0] * (tree.model.nv - 3)]


def test_a_task_made_in_python_refuses_a_controller_that_cannot_serve_its_coordinates(
        loop: KinematicLoop) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        Task(loop, ["x", "y", "z"], None, [(["x", "y", "z"], VelocityFeedforwardController(
            [0.1, 0.2]))], name="push", where="cell.py:4")
    assert err.value.where == "cell.py:4"
    assert err.value.message == (
        "velocity_feedforward_controller: 'velocity' has 2 values for 3 coordinates "
        "(x, y, z); give one value or one per coordinate")
    task = Task(loop, ["x", "y"], None, [(["x", "y"], VelocityFeedforwardController([0.1, 0.2]))])
    task.update(task.loop.evaluate(), 0.004)
    assert task.velocity == pytest.approx([0.1, 0.2])
