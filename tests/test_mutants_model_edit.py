"""Python edits as a user makes them: where each lands (and is reported), what undo takes
back, what observers are told, and the errors with the caller's line (mutation pass, model)."""

from __future__ import annotations

import inspect
from pathlib import Path

import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.model.store import Changed

HERE = f"tests/{Path(__file__).name}"


def _line() -> str:
    """file:line of the caller: the place an edit made there is reported at."""
    frame = inspect.currentframe()
    assert frame is not None and frame.f_back is not None
    return f"{HERE}:{frame.f_back.f_lineno}"


@pytest.fixture
def lib() -> wb.Library:
    return wb.load(DATA / "listings.xml", robot="panda")  # to_xml() resolves references


def _fails(call, where: str, message: str) -> None:  # noqa: ANN001
    with pytest.raises(wb.WorkbenchError) as err:
        call()
    assert (err.value.message, err.value.where) == (message, where)


def test_a_deep_edit_is_placed_and_explained_at_the_callers_line(lib: wb.Library) -> None:
    m = lib["my_lin_motion"]
    m.monitors.monitor.samples = 3; here = _line()  # noqa: E702
    assert m.monitors.monitor.samples.value == 3
    assert m.monitors.where == m.monitors.monitor.where == here  # the shadows made for it
    assert str(lib.explain(m.monitors.monitor.samples)).splitlines()[1] == (
        f"  my_lin_motion.monitors.monitor.samples: set at {here} in my_lin_motion")
    assert str(lib.explain(m.monitors)).splitlines()[1] == (
        f"  my_lin_motion.monitors: defined at {here} in my_lin_motion")


def test_edits_of_anonymous_list_items_land_in_the_item_they_name(lib: wb.Library) -> None:
    a = lib["my_approach"]
    a.skills[1].monitors.monitor.samples = 4; here = _line()  # noqa: E702
    a.skills[1].monitors.monitor.errors = 0.5
    a.skills[0].monitors.monitor.samples = 6
    assert [s.monitors.monitor.samples.value for s in a.skills] == [6, 4]
    assert a.skills[1].monitors.monitor.errors.value == [0.5]
    assert a.skills[1].where == here
    assert str(lib.explain(a.skills[1])).splitlines()[1] == (
        f"  my_approach.skills[1]: defined at {here} in my_approach")
    assert a.to_xml().count('<member index="1">') == 1
    assert lib["approach"].skills[1].monitors.monitor.samples.value == 10


def test_an_edit_of_a_list_item_a_definition_holds_lands_in_that_item(lib: wb.Library) -> None:
    approach = lib["approach"]  # its two skills are its own clones
    approach.skills[1].monitors.monitor.samples = 2
    approach.skills[0].monitors.monitor.samples = 5
    assert [s.monitors.monitor.samples.value for s in approach.skills] == [5, 2]
    assert [s.monitors.monitor.samples.value for s in lib["my_approach"].skills] == [5, 2]
    assert "index=" not in approach.to_xml()


def test_undo_takes_back_the_shadows_an_edit_made(lib: wb.Library) -> None:
    m = lib["my_lin_motion"]
    before = m.to_xml()
    m.monitors.monitor.samples = 3
    assert m.to_xml() != before
    assert lib.undo()
    assert m.to_xml() == before


def test_a_nested_takes_a_new_child_at_the_callers_line_and_tells_observers(
        lib: wb.Library) -> None:
    ca = lib["my_lin_motion"].tasks.tracking_task.controller_assignments[0]
    told: list[Changed] = []
    lib.subscribe(told.append)
    ca.controller = "force_controller"; here = _line()  # noqa: E702
    assert told == [Changed("edit", ("my_lin_motion",), (ca.controller.path,))]
    assert ca.controller.content.prototype == "force_controller"
    assert ca.controller.content.where == here
    assert str(lib.explain(ca.controller.content)).splitlines()[1] == (
        f"  {ca.controller.path}: defined at {here} in my_lin_motion")
    ca.controller.gain = 0.01  # lands in the new child
    assert ca.controller.gain.value == 0.01
    assert "<member id=\"gain\">0.01</member>" in lib["my_lin_motion"].to_xml()


def test_wrong_children_for_a_nested_are_refused_at_the_callers_line(lib: wb.Library) -> None:
    ca = lib["my_lin_motion"].tasks.tracking_task.controller_assignments[0]
    path = ca.controller.path
    _fails(lambda: setattr(ca, "controller", 5), _line(),
           f"{path} is a nested parameter: give it a prototype (its name or lib[name]), not 5")
    _fails(lambda: setattr(ca, "controller", "monitor"), _line(),
           f"{path} holds a controller; 'monitor' is not one")
    assert ca.controller.content.prototype == "position_controller"


def test_empty_values_and_edits_through_references_are_refused_at_the_callers_line(
        lib: wb.Library) -> None:
    m = lib["my_lin_motion"]
    _fails(lambda: setattr(m, "offsets", []), _line(),
           "my_lin_motion.offsets: an empty or undefined value cannot be set (the DSL has no "
           "way to write it); give a value")
    chain = lib["my_lin_motion"].kinematic_elements[0].robot_chains[0]
    with pytest.raises(wb.WorkbenchError) as err:
        chain.tip = "panda_link7"
    assert err.value.where == f"{HERE}:{inspect.currentframe().f_lineno - 1}"
    assert err.value.message.startswith("robot.chain.tip is reached through the reference")


def test_a_value_for_a_reference_to_a_dictionary_is_refused(lib: wb.Library) -> None:
    chain = lib["my_lin_motion"].kinematic_elements[0].robot_chains[0]  # <reference .../>
    _fails(lambda: setattr(chain, "value", 1), _line(),
           f"'{chain.path}' is a dictionary parameter: assign to its members instead")


def test_a_value_given_to_a_reference_replaces_it(lib: wb.Library) -> None:
    first = lib["my_approach"].skills[0]
    assert first.offsets.is_reference
    first.offsets = 0.2
    assert not first.offsets.is_reference and first.offsets.value == [0.2]
    assert lib["my_approach"].offsets.value == [0, 0, 0.1, 0, 0, 0]


def test_a_clone_made_in_python_takes_edits_by_double_underscore_path(lib: wb.Library) -> None:
    c = lib.clone("mine", "lin_motion", axes="z", monitors__monitor__samples=3); here = _line()  # noqa: E501,E702
    assert c.monitors.monitor.samples.value == 3 and c.axes.value == ["z"]
    assert str(lib.explain(c)).splitlines()[1] == f"  mine: defined at {here} in mine"
    c2 = lib.clone("mine2", "lin_motion", offsets=0.25)
    assert c2.offsets.value == [0.25] and "<member id=\"offsets\">0.25</member>" in c2.to_xml()
