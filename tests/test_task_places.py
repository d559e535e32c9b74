"""A task's mistakes are refused before a run at the line of the element concerned
(workbench.spec.tasks): a coordinate listed twice, one with two controllers, an
assignment without a controller, a desired list of the wrong length, an unknown axis
(issue 8)."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from workbench.dsl.reader import display_path
from workbench.session import Session

SKILLS = """<library>
  <clone id="twice_listed" prototype="cartesian_tracking">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z, z</member>
  </clone>
  <clone id="two_controllers" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">z</member>
        <member id="controller_assignments">
          <clone id="first" prototype="controller_assignment"><member id="coordinates">z</member>
            <member id="controller"><clone prototype="position_controller"/></member></clone>
          <clone id="second" prototype="controller_assignment"><member id="coordinates">z</member>
            <member id="controller"><clone prototype="position_controller"/></member></clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="no_controller" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">z</member>
        <member id="controller_assignments">
          <clone id="empty" prototype="controller_assignment">
            <member id="coordinates">z</member></clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="short_offsets" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <member id="offsets">0.1, 0.2</member>
  </clone>
  <clone id="bad_axis" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">q</member>
  </clone>
</library>
"""


@pytest.fixture(scope="module")
def skills_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("places") / "places.xml"
    f.write_text(SKILLS)
    return f


@pytest.fixture(scope="module")
def session(skills_file: Path) -> Session:
    return Session(wb.load(skills_file, library=True, robot="panda"))


def at(f: Path, needle: str) -> str:
    """file:line of the only line of `f` holding `needle`."""
    lines = [i for i, text in enumerate(SKILLS.splitlines(), 1) if needle in text]
    assert len(lines) == 1, (needle, lines)
    return f"{display_path(f)}:{lines[0]}"


def refused(session: Session, skill: str) -> wb.WorkbenchError:
    with pytest.raises(wb.WorkbenchError) as err:
        session.start(skill)
    return err.value


def test_a_coordinate_with_two_controllers_is_refused_at_the_second_assignment(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "two_controllers")
    assert err.message == ("two_controllers.tasks.task.controller_assignments.second: "
                           "coordinate 'z' already has a controller "
                           "(two_controllers.tasks.task.controller_assignments.first)")
    assert err.where == at(skills_file, 'id="second"')


def test_an_assignment_without_a_controller_is_refused_at_its_line(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "no_controller")
    assert err.message == "no_controller.tasks.task.controller_assignments.empty: no " \
        "controller given"
    assert err.where == at(skills_file, 'id="empty"')


def test_offsets_of_the_wrong_length_are_refused_where_they_were_given(
        session: Session, skills_file: Path) -> None:
    err = refused(session, "short_offsets")
    assert err.message == ("short_offsets.tasks.tracking_task.desired has 2 values; expected "
                           "1 (one per coordinate selected) or 6 (one per feature coordinate)")
    assert err.where == at(skills_file, "0.1, 0.2")


def test_an_unknown_axis_is_refused_where_it_was_given(session: Session,
                                                       skills_file: Path) -> None:
    err = refused(session, "bad_axis")
    assert err.message == ("bad_axis.tasks.tracking_task.coordinates: unknown coordinate 'q' "
                           "(the feature chains give x, y, z, roll, pitch, yaw)")
    assert err.where == at(skills_file, '<member id="axes">q')


def test_an_axis_listed_twice_is_refused_naming_the_task(session: Session) -> None:
    err = refused(session, "twice_listed")
    assert err.message == "task 'tracking_task': coordinate 'z' is listed twice"
    assert err.where is not None


def test_an_axis_listed_twice_is_refused_where_the_axes_were_given(
        session: Session, skills_file: Path) -> None:
    assert refused(session, "twice_listed").where == at(skills_file, "z, z")
