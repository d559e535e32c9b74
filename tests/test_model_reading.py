"""Reading the parameter model as a notebook user does (workbench.model): the keys and
membership of lists and nesteds, the provenance text of `explain()` and `diff()`, and
the strict check resolving references inside list items and nesteds (issue 8)."""

from __future__ import annotations

import sys
from pathlib import Path

import workbench as wb
from tests.conftest import DATA
from workbench.dsl.reader import display_path

LISTINGS = display_path(DATA / "listings.xml")


def test_a_list_has_the_keys_of_its_items_with_an_id_and_holds_its_indices(
        listings: wb.Library) -> None:
    tasks = listings["my_lin_motion"].tasks
    assert tasks.keys() == ["tracking_task"]
    assert "tracking_task" in tasks and "tracking" not in tasks
    assignments = tasks.tracking_task.controller_assignments  # one item, without an id
    assert assignments.keys() == [] and len(assignments) == 1
    assert 0 in assignments and 1 not in assignments
    assert "0" not in assignments and None not in assignments  # type: ignore[operator]


def test_a_nested_has_the_keys_of_what_it_holds(listings: wb.Library) -> None:
    controller = listings["my_lin_motion"].tasks.tracking_task.controller_assignments[0] \
        .controller
    assert controller.keys() == ["gain", "max_velocity"]
    assert "gain" in controller and "samples" not in controller


def test_a_value_has_no_keys(listings: wb.Library) -> None:
    offsets = listings["my_lin_motion"].offsets
    assert offsets.keys() == [] and "x" not in offsets and 0 not in offsets


def test_explain_shows_each_reference_hop_then_where_the_value_was_set(
        listings: wb.Library) -> None:
    assert str(listings["my_approach"].explain("skills[0].tool")) == (
        "my_approach.skills[0].tool = 'grip_point'\n"
        f"  my_approach.skills[0].tool: reference 'tool' at {LISTINGS}:122 in approach\n"
        f"  → my_approach.tool: set at {LISTINGS}:135 in my_approach")


def test_explain_of_an_undefined_value_names_where_it_was_declared(
        listings: wb.Library) -> None:
    assert str(listings["my_approach"].explain("skills[0].monitors.monitor.coordinates")) == (
        "my_approach.skills[0].monitors.monitor.coordinates = None\n"
        "  my_approach.skills[0].monitors.monitor.coordinates: reference 'axes' at "
        f"{LISTINGS}:88 in lin_motion\n"
        f"  → my_approach.skills[0].axes: undefined; declared at {LISTINGS}:63 in "
        "cartesian_tracking")


def test_explain_of_a_dictionary_names_where_it_was_defined(listings: wb.Library) -> None:
    text = str(listings["my_lin_motion"].explain("tasks.tracking_task"))
    assert text.splitlines()[1] == (f"  my_lin_motion.tasks.tracking_task: defined at "
                                    f"{LISTINGS}:67 in cartesian_tracking")


def test_diff_prints_before_after_and_the_place_of_each_edit(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.monitors.monitor.samples = 4
    edited_at = sys._getframe().f_lineno - 1
    lines = [str(c) for c in m.diff()]
    assert lines[:4] == [
        f"my_lin_motion.tool: None → 'grip_point'  ({LISTINGS}:98)",
        f"my_lin_motion.target: None → 'component_1'  ({LISTINGS}:99)",
        f"my_lin_motion.axes: None → ['z']  ({LISTINGS}:100)",
        f"my_lin_motion.offsets: None → [0.1]  ({LISTINGS}:101)"]
    assert lines[4].startswith("my_lin_motion.monitors.monitor.samples: 10 → 4  (")
    assert lines[4].endswith(f"test_model_reading.py:{edited_at})")  # this test's edit


BROKEN = """<library>
  <clone id="broken" prototype="sequence_skill">
    <member id="skills">
      <clone id="inner" prototype="lin_motion">
        <member id="tool" reference_id="no_such_tool"/>
        <member id="tasks">
          <clone id="t" prototype="task">
            <member id="controller_assignments">
              <clone prototype="controller_assignment">
                <member id="controller">
                  <clone prototype="position_controller">
                    <member id="gain" reference_id="no_such_gain"/>
                  </clone>
                </member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
      <reference reference_id="no_such_skill"/>
    </member>
  </clone>
</library>
"""


def test_the_strict_check_finds_broken_references_in_list_items_and_nesteds(
        tmp_path: Path) -> None:
    f = tmp_path / "broken.xml"
    f.write_text(BROKEN)
    lib = wb.load(f, library=True, robot="panda")  # references resolve lazily: it loads
    at = display_path(f)
    problems = [(p.where, p.message.split(";")[0]) for p in lib.check()]
    assert problems == [
        (f"{at}:5", "reference 'no_such_tool' not found"),   # a member of a list item
        (f"{at}:12", "reference 'no_such_gain' not found"),  # in a nested, lists deep
        (f"{at}:20", "reference 'no_such_skill' not found")]  # a list item itself
