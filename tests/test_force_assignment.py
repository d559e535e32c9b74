"""Which coordinates of a task a force controller owns (workbench.control.task,
workbench.spec.tasks): those it is assigned track a force, the task's others their
position; a force-controlled angle is a torque (never wrapped, and a "pitch" beyond
pi/2 is allowed); a controller's bad value is refused at its line (issue 8)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.control import Task
from workbench.kinematics import FrameTree
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters


def cartesian(name: str, coordinates: str, desired: str, assignments: str) -> str:
    return f"""<clone id="{name}" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">{coordinates}</member>
        <member id="desired">{desired}</member>
        <member id="controller_assignments">{assignments}</member>
      </clone>
    </member>
  </clone>"""


def assignment(coordinates: str, controller: str) -> str:
    return (f'<clone prototype="controller_assignment"><member id="coordinates">{coordinates}'
            f'</member><member id="controller">{controller}</member></clone>')


POSITION = ('<clone prototype="position_controller"><member id="gain">2.0</member>'
            '<member id="max_velocity">1.0</member></clone>')
FORCE = ('<clone prototype="force_controller"><member id="gain">0.01</member>'
         '<member id="max_velocity">1.0</member></clone>')

SKILLS = f"""<library>
  {cartesian("mixed", "x, y, z", "0.01, 0.02, -3", assignment("x, y", POSITION)
             + assignment("z", FORCE))}
  {cartesian("force_first", "x, y, z", "-3, 0.01, 0.02", assignment("x", FORCE)
             + assignment("y, z", POSITION))}
  {cartesian("two_forces", "x, y, z", "-3, -3, 0.01", assignment("x, y", FORCE)
             + assignment("z", POSITION))}
  {cartesian("two_forces_apart", "x, y, z", "-3, 0.01, -3", assignment("x, z", FORCE)
             + assignment("y", POSITION))}
  {cartesian("twist", "yaw", "5", assignment("yaw", FORCE))}
  {cartesian("tilt_torque", "pitch", "2", assignment("pitch", FORCE))}
  {cartesian("stuck", "z", "-3", assignment("z", '''<clone prototype="force_controller">
          <member id="max_velocity">0</member>
        </clone>'''))}
</library>
"""


@pytest.fixture(scope="module")
def skills_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("force") / "force.xml"
    f.write_text(SKILLS)
    return f


@pytest.fixture(scope="module")
def library(skills_file: Path) -> wb.Library:
    return wb.load(skills_file, library=True, robot="panda")


@pytest.fixture(scope="module")
def tree(library: wb.Library) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"),
                     library["robot"]["joints"].value)
    tree.update(np.asarray(library["robot"]["home"].value, dtype=float))
    return tree


def task_of(library: wb.Library, tree: FrameTree, skill: str) -> tuple[Task, np.ndarray]:
    """The skill's task, updated with a known wrench; and the loop's values."""
    param = library[skill]
    loop = loop_from_parameters(tree, param["kinematic_elements"][0])
    task = task_from_parameters(param["tasks"]["task"], skill=param, loop=loop)
    state = loop.evaluate()
    task.update(state, 0.004, WRENCH)
    return task, dict(zip(loop.coordinates, state.values, strict=True))


WRENCH = np.array([1.0, 2.0, -1.0, 0.1, 0.2, -0.5])  # fx fy fz tx ty tz at the feature frame


@pytest.mark.parametrize("skill, force_axes", [
    ("mixed", "z"), ("force_first", "x"), ("two_forces", "xy"),
    ("two_forces_apart", "xz")])
def test_only_the_force_controllers_coordinates_track_a_force(
        library: wb.Library, tree: FrameTree, skill: str, force_axes: str) -> None:
    task, actual = task_of(library, tree, skill)
    desired = dict(zip(task.coordinates, task.desired, strict=True))
    measured = dict(zip("xyz", WRENCH[:3], strict=True))
    for c in "xyz":
        if c in force_axes:  # -3 N wanted, the wrench's component measured
            assert task.errors[c] == pytest.approx(-3.0 - measured[c])
        else:
            assert task.errors[c] == pytest.approx(desired[c] - actual[c])
    velocity = dict(zip(task.coordinates, task.velocity, strict=True))
    for c in "xyz":
        gain = 0.01 if c in force_axes else 2.0
        assert velocity[c] == pytest.approx(gain * task.errors[c])


def test_a_force_controlled_angle_is_a_torque_and_is_not_wrapped(
        library: wb.Library, tree: FrameTree) -> None:
    task, _ = task_of(library, tree, "twist")
    assert task.errors == {"yaw": pytest.approx(5.0 - WRENCH[5])}  # 5.5 Nm, beyond pi


def test_a_pitch_beyond_90_degrees_is_a_torque_when_force_controlled(
        library: wb.Library, tree: FrameTree) -> None:
    task, _ = task_of(library, tree, "tilt_torque")  # no "outside [-pi/2, pi/2]" refusal
    assert task.errors == {"pitch": pytest.approx(2.0 - WRENCH[4])}


def test_a_force_controllers_bad_value_is_refused_at_its_line(
        library: wb.Library, tree: FrameTree, skills_file: Path) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        task_of(library, tree, "stuck")
    line = next(i for i, text in enumerate(SKILLS.splitlines(), 1)
                if '<member id="max_velocity">0</member>' in text)
    assert err.value.where == f"{wb.dsl.reader.display_path(skills_file)}:{line}"
    assert err.value.message == ("stuck.tasks.task.controller_assignments[0].controller."
                                 "max_velocity: 0.0 must be > 0")
