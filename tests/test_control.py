"""Tasks and controllers from the parameter model (workbench.control.task, controllers)."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from workbench.control import (
    ForceController,
    JointTask,
    PositionController,
    Stack,
    Task,
    VelocityFeedforwardController,
)
from workbench.instantiate import instantiate
from workbench.kinematics import FrameTree
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters

SKILLS = """<library>
  <clone id="press" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="force_task" prototype="task">
        <member id="coordinates">z</member>
        <member id="desired">-10</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="coordinates">z</member>
            <member id="controller">
              <clone prototype="force_controller">
                <member id="gain">0.002</member>
                <member id="deadband">0.1</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="feed_and_press" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="slide_task" prototype="task">
        <member id="coordinates">x, y</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="controller">
              <clone prototype="velocity_feedforward_controller">
                <member id="velocity">0.02, -0.01</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="half_assigned" prototype="cartesian_tracking">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">x, y, z, yaw</member>
    <member id="tasks">
      <member id="tracking_task">
        <member id="controller_assignments">
          <clone id="orientation" prototype="controller_assignment">
            <member id="coordinates">pitch</member>
          </clone>
        </member>
      </member>
    </member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def skills_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("control") / "skills.xml"
    path.write_text(SKILLS)
    return path


@pytest.fixture(scope="module")
def library(skills_file) -> wb.Library:
    return wb.load(skills_file, library=True, robot="panda")


@pytest.fixture(scope="module")
def tree(library) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"),
                     library["robot"]["joints"].value)
    tree.update(np.array(library["robot"]["home"].value))
    return tree


def tracking(library, tree, name, **edits):
    skill = library["cartesian_tracking"].clone(name, tool="grip_point",
                                                target="component_1", **edits)
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    return task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop), loop


def test_listing_3s_task_gets_a_position_controller_per_group(library, tree):
    task, loop = tracking(library, tree, "t_groups", axes="z, yaw", offsets="0.1, 0")
    assert task.coordinates == ("z", "yaw")
    assert task.desired.tolist() == [0.1, 0.0]
    state = loop.evaluate()
    z, yaw = state.values[2], state.values[5]
    # near the goal both groups ask 5x the error ...
    task.set_desired([z + 0.01, yaw + 0.1])
    task.update(state, 0.004)
    assert task.velocity == pytest.approx([0.05, 0.5])
    # ... far from it, each group is bounded by its own limit: 0.25 m/s, 1 rad/s
    task.set_desired([z + 1.0, yaw - 1.0])
    task.update(state, 0.004)
    assert task.velocity == pytest.approx([0.25, -1.0])


def test_undefined_axes_mean_all_six_and_errors_are_desired_minus_actual(library, tree):
    task, loop = tracking(library, tree, "t_all")
    state = loop.evaluate()
    task.update(state, 0.004)
    assert task.coordinates == ("x", "y", "z", "roll", "pitch", "yaw")
    expected = -state.values
    expected[3:] = (expected[3:] + np.pi) % (2 * np.pi) - np.pi
    assert list(task.errors) == list(task.coordinates)
    assert np.allclose(list(task.errors.values()), expected)
    assert all(-np.pi <= task.errors[c] <= np.pi for c in ("roll", "pitch", "yaw"))
    assert np.array_equal(task.jacobian, state.jacobian)


def test_angle_errors_are_wrapped(library, tree):
    task, loop = tracking(library, tree, "t_wrap", axes="yaw")
    state = loop.evaluate()
    task.set_desired([state.values[5] + 2 * np.pi - 0.1])
    task.update(state, 0.004)
    assert task.errors["yaw"] == pytest.approx(-0.1)


def test_controllers_of_interleaved_coordinates_write_their_rows(library, tree):
    skill = library["cartesian"].clone("interleaved", tool="grip_point", target="component_1")
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    fast, slow = PositionController(2.0, 10.0), PositionController(1.0, 10.0)
    task = Task(loop, ["x", "y", "z"], [1.0, 1.0, 1.0], [(["x", "z"], fast), (["y"], slow)])
    state = loop.evaluate()
    task.update(state, 0.004)
    assert task.velocity == pytest.approx(np.array([2.0, 1.0, 2.0]) * task.error)


def test_position_controller_is_proportional_and_bounded():
    c = PositionController(gain=4.0, max_velocity=0.1)
    out = np.empty(3)
    c.velocity(np.array([0.01, -0.2, 0.5]), 0.004, out)
    assert out.tolist() == pytest.approx([0.04, -0.1, 0.1])


def test_velocity_feedforward_task_commands_its_velocity(library, tree):
    skill = library["feed_and_press"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    task = task_from_parameters(skill["tasks"]["slide_task"], skill=skill, loop=loop)
    task.update(loop.evaluate(), 0.004)
    assert task.velocity.tolist() == [0.02, -0.01]
    one = VelocityFeedforwardController(0.03)
    one.bind(["x", "y", "z"])
    out = np.empty(3)
    one.velocity(np.zeros(3), 0.004, out)
    assert out.tolist() == [0.03] * 3


def test_force_task_pairs_z_with_fz_at_the_feature_frame(library, tree):
    skill = library["press"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    task = task_from_parameters(skill["tasks"]["force_task"], skill=skill, loop=loop)
    assert task.needs_wrench
    task.update(loop.evaluate(), 0.004, np.array([1.0, 2.0, -4.0, 0.0, 0.0, 0.0]))
    assert task.errors == {"z": pytest.approx(-6.0)}  # desired -10 N, measured -4 N
    # moving down (-z) presses harder: positive gain, deadband subtracted
    assert task.velocity[0] == pytest.approx(-0.002 * (6.0 - 0.1))
    with pytest.raises(wb.WorkbenchError, match="needs the wrench"):
        task.update(loop.evaluate(), 0.004)


def test_force_controller_deadband_and_bound():
    c = ForceController(gain=0.01, deadband=0.5, max_velocity=0.02)
    out = np.empty(4)
    c.velocity(np.array([0.3, -0.3, 1.5, -10.0]), 0.004, out)
    assert out.tolist() == pytest.approx([0.0, 0.0, 0.01, -0.02])


def test_controllers_are_instantiated_from_their_prototypes(library):
    assert isinstance(instantiate(library["position_controller"]), PositionController)
    assert isinstance(instantiate(library["velocity_feedforward_controller"]),
                      VelocityFeedforwardController)
    force = instantiate(library["force_controller"])
    assert isinstance(force, ForceController)
    # the prototype's defaults in effect: 1 N off asks 2 mm/s, no deadband, at most 5 cm/s
    out = np.empty(3)
    force.velocity(np.array([1.0, -0.01, 100.0]), 0.004, out)
    assert out == pytest.approx([0.002, -0.00002, 0.05])


def test_joint_task_holds_a_posture(library, tree):
    home = library["robot"]["home"].value
    task = JointTask.posture(tree, [h + 0.1 for h in home], gain=2.0)
    stack = Stack.from_robot(library["robot"], tree)
    result = stack.solve([[task]], 0.004, q=np.array(home))
    assert task.errors == pytest.approx(dict.fromkeys(tree.joints, 0.1))
    assert result.qdot == pytest.approx(np.full(7, 0.2))


def test_task_is_a_mink_task_asking_for_its_velocity(library, tree):
    task, loop = tracking(library, tree, "t_mink", axes="x, z", offsets="0.1, 0.2")
    task.update(loop.evaluate(), 0.004)
    jac = task.compute_jacobian(tree.configuration)
    assert jac.shape == (2, tree.model.nv)
    assert np.array_equal(jac[:, :7], task.jacobian) and not jac[:, 7:].any()
    assert np.array_equal(task.compute_error(tree.configuration), -0.004 * task.velocity)


# -- bad parameters: WorkbenchError at the element's file:line ------------------

def load_bad(tmp_path, text):
    path = tmp_path / "bad.xml"
    path.write_text(f"<library>\n{text}\n</library>\n")
    return path, wb.load(path, library=True, robot="panda")


def test_a_negative_gain_is_refused_at_its_line(tmp_path):
    path = tmp_path / "bad.xml"
    path.write_text("""<library>
<clone id="bad_gain" prototype="cartesian_tracking">
  <member id="tasks"><member id="tracking_task"><member id="controller_assignments">
    <member id="position"><member id="controller">
      <clone prototype="position_controller">
        <member id="gain">-1</member>
      </clone>
    </member></member>
  </member></member></member>
</clone>
</library>
""")
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(path, library=True, robot="panda")
    assert "bad.xml:6:" in str(err.value) and "below the minimum" in str(err.value)
    with pytest.raises(ValueError, match="gain"):
        ForceController(gain=-0.1)


def test_an_unknown_coordinate_is_named_with_its_line(tmp_path, tree):
    path, lib = load_bad(tmp_path, """<clone id="bad_axes" prototype="cartesian_tracking">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="axes">q</member>
</clone>""")
    skill = lib["bad_axes"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)
    assert "bad.xml:5:" in str(err.value) and "unknown coordinate 'q'" in str(err.value)


def test_a_desired_list_of_the_wrong_length_is_named_with_its_line(tmp_path, tree):
    path, lib = load_bad(tmp_path, """<clone id="bad_offsets" prototype="cartesian_tracking">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="axes">z</member>
  <member id="offsets">0.1, 0.2</member>
</clone>""")
    skill = lib["bad_offsets"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)
    assert "bad.xml:6:" in str(err.value) and "has 2 values" in str(err.value)


def test_a_coordinate_without_controller_is_an_error_at_the_task(library, tree, skills_file):
    skill = library["half_assigned"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)
    assert "coordinate 'yaw' has no controller" in str(err.value)
    assert "skills.xml:46:" in str(err.value)  # the task's (most derived) line


def test_an_assignment_naming_a_foreign_coordinate_is_an_error(tmp_path, tree):
    path, lib = load_bad(tmp_path, """<clone id="bad_assignment" prototype="cartesian_tracking">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="tasks"><member id="tracking_task"><member id="controller_assignments">
    <member id="position">
      <member id="coordinates">x, y, q</member>
    </member>
  </member></member></member>
</clone>""")
    skill = lib["bad_assignment"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        task_from_parameters(skill["tasks"]["tracking_task"], skill=skill, loop=loop)
    assert "bad.xml:7:" in str(err.value) and "unknown coordinate 'q'" in str(err.value)


def test_force_control_of_an_angle_without_wrench_pair_is_refused(tmp_path, tree):
    path, lib = load_bad(tmp_path, """<clone id="bad_force" prototype="cylindrical">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="tasks">
    <clone id="t" prototype="task">
      <member id="coordinates">theta</member>
      <member id="controller_assignments">
        <clone prototype="controller_assignment">
          <member id="controller"><clone prototype="force_controller"/></member>
        </clone>
      </member>
    </clone>
  </member>
</clone>""")
    skill = lib["bad_force"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        task_from_parameters(skill["tasks"]["t"], skill=skill, loop=loop)
    assert "bad.xml:10:" in str(err.value) and "'theta' pairs with no wrench" in str(err.value)


def test_a_velocity_list_of_the_wrong_length_is_refused(tmp_path, tree):
    path, lib = load_bad(tmp_path, """<clone id="bad_velocity" prototype="cartesian">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="tasks">
    <clone id="t" prototype="task">
      <member id="coordinates">x, y, z</member>
      <member id="controller_assignments">
        <clone prototype="controller_assignment">
          <member id="controller">
            <clone prototype="velocity_feedforward_controller">
              <member id="velocity">0.1, 0.2</member>
            </clone>
          </member>
        </clone>
      </member>
    </clone>
  </member>
</clone>""")
    skill = lib["bad_velocity"]
    loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
    with pytest.raises(wb.WorkbenchError) as err:
        task_from_parameters(skill["tasks"]["t"], skill=skill, loop=loop)
    assert "bad.xml:" in str(err.value) and "'velocity' has 2 values" in str(err.value)
