"""The parameter model's rules (DESIGN §3), pinned with the paper's skills."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from workbench.model import conventions


def test_copy_on_write_edit_stays_live_to_the_prototype(listings: wb.Library) -> None:
    # DESIGN §3.2: edit my_lin_motion's controller coordinates, then lin_motion's gain
    mine = listings["my_lin_motion"].tasks.tracking_task.controller_assignments[0]
    mine.coordinates = "x, y"
    proto = listings["lin_motion"].tasks.tracking_task.controller_assignments[0]
    assert proto.coordinates.value == ["x", "y", "z"]  # the prototype is never modified
    proto.controller.gain = 2.5
    assert mine.controller.gain.value == 2.5
    assert mine.coordinates.value == ["x", "y"]
    # the shadow holds only the edit
    assert "<member id=\"coordinates\">x, y</member>" in listings["my_lin_motion"].to_xml()
    assert "gain" not in listings["my_lin_motion"].to_xml()


def test_clone_parses_strings_as_dsl_and_registers_the_id(listings: wb.Library) -> None:
    s = listings["lin_motion"].clone("my_y", tool="grip_point", target="component_2",
                                     axes="y", offsets=[0.05])
    assert listings["my_y"] is not None and "my_y" in listings
    assert s.axes.value == ["y"]
    assert s.monitors.monitor.coordinates.value == ["y"]
    assert s.tasks.tracking_task.desired.value == [0.05]
    assert s.prototype == "lin_motion"


def test_clone_with_dotted_edits(listings: wb.Library) -> None:
    s = listings.clone("few", "my_lin_motion", **{"monitors.monitor.samples": 3})
    assert s.monitors.monitor.samples.value == 3
    assert listings["my_lin_motion"].monitors.monitor.samples.value == 10


def test_anonymous_inherited_item_edit_exports_by_position(listings: wb.Library,
                                                           tmp_path: Path) -> None:
    listings["my_approach"]["skills"][0]["offsets"] = "0, 0, 0.2, 0, 0, 0"
    assert listings["my_approach"].skills[0].offsets.value == [0, 0, 0.2, 0, 0, 0]
    assert listings["approach"].skills[0].offsets.reference_id == "offsets"
    xml = listings["my_approach"].to_xml()
    assert '<member index="0">' in xml
    out = tmp_path / "mine.xml"
    out.write_text("<library>\n" + xml + "\n</library>\n")
    again = wb.load(Path(__file__).parent / "data" / "listings_without_my_approach.xml", out)
    assert again["my_approach"].skills[0].offsets.value == [0, 0, 0.2, 0, 0, 0]
    assert again["my_approach"].skills[1].offsets.value is None


def test_undo_and_redo(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.offsets = 0.2
    listings.clone("other", "lin_motion", axes="x")
    assert listings.undo()
    assert "other" not in listings
    assert m.offsets.value == [0.2]
    assert listings.undo()
    assert m.offsets.value == [0.1]
    assert listings.redo()
    assert m.offsets.value == [0.2]
    assert listings.redo() and "other" in listings
    assert not listings.redo()


def test_a_failed_clone_leaves_nothing_behind(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError, match="has no member 'axis'"):
        listings.clone("typo", "lin_motion", axis="z")
    assert "typo" not in listings
    assert not listings.undo() or "typo" not in listings


def test_cached_values_are_invalidated_by_edits(tmp_path: Path) -> None:
    f = tmp_path / "deep.xml"
    rows = ['<clone id="s0" prototype="skill"><clone id="p" prototype="int">1</clone></clone>']
    rows += [f'<clone id="s{i}" prototype="s{i - 1}"/>' for i in range(1, 21)]
    f.write_text("<library>" + "".join(rows) + "</library>")
    lib = wb.load(f)
    top = lib["s20"]
    assert top.p.value == 1
    lib["s0"].p = 2
    assert top.p.value == 2 and lib["s20"]["p"].value == 2
    lib["s10"].p = 7
    assert top.p.value == 7 and lib["s9"].p.value == 2
    lib.undo()
    assert top.p.value == 2


def test_restrictions_and_visibility_are_enforced_on_edit(listings: wb.Library) -> None:
    ctrl = listings["my_lin_motion"].tasks.tracking_task.controller_assignments[0].controller
    with pytest.raises(wb.WorkbenchError, match="below the minimum 0"):
        ctrl.gain = -1
    chain = listings["my_lin_motion"].kinematic_elements[0].feature_chains.ch_feature
    with pytest.raises(wb.WorkbenchError, match="not one of object, feature"):
        chain.coordinate_type = "featur"
    with pytest.raises(wb.WorkbenchError, match="hidden"):
        chain.coordinate_names = "a, b"
    assert chain.coordinate_type.value == "feature"
    assert ctrl.gain.value == 5.0


def test_restriction_violation_in_a_file_names_its_line(tmp_path: Path) -> None:
    f = tmp_path / "neg.xml"
    f.write_text("""<library>
  <clone id="c" prototype="position_controller">
    <member id="gain">-3</member>
  </clone>
</library>""")
    with pytest.raises(wb.WorkbenchError, match=r"neg.xml:3: error: .*below the minimum"):
        wb.load(f)


def test_values_strip_whitespace_and_read_bools(listings: wb.Library, tmp_path: Path) -> None:
    impl = listings["control_error_monitor"].meta.implementation[0]
    assert impl.module.value == "component_library.monitors.basic"  # Listing 1 spans lines
    f = tmp_path / "b.xml"
    f.write_text('<library><clone id="flags" prototype="bool_csv">true, FALSE, 1, 0</clone>'
                 '<clone id="n" prototype="int_csv"> 1 ,2 </clone></library>')
    lib = wb.load(f)
    assert lib["flags"].value == [True, False, True, False]
    assert lib["n"].value == [1, 2]
    lib["n"] = "3, 4"  # DSL text for a non-string basic
    assert lib["n"].value == [3, 4]


def test_children_by_item_attribute_len_and_iteration(listings: wb.Library) -> None:
    s = listings["my_lin_motion"]
    assert s["tool"].value == s.tool.value == "grip_point"
    assert s["monitors"]["monitor"] is not None
    assert len(s["monitors"]) == 1
    assert len(s.tasks.tracking_task.controller_assignments) == 1
    ids = [c.id for c in s]
    assert ids[:6] == ["kinematic_elements", "tasks", "monitors", "transitions", "scripts",
                       "skills"]
    assert set(ids[6:]) == {"tool", "target", "axes", "offsets"}
    assert len(s) == len(ids)
    with pytest.raises(AttributeError, match="did you mean 'tool'"):
        s.tol  # noqa: B018


def test_a_child_named_like_the_api_is_reached_by_item(tmp_path: Path) -> None:
    f = tmp_path / "api.xml"
    f.write_text('<library><clone id="p" prototype="dictionary">'
                 '<clone id="value" prototype="float">3</clone>'
                 '<clone id="clone" prototype="string">x</clone></clone></library>')
    lib = wb.load(f)
    p = lib["p"]
    assert p["value"].value == 3.0 and p["clone"].value == "x"
    assert p.value == {"value": 3.0, "clone": "x"}
    assert callable(p.clone)


def test_explain_names_file_line_and_prototype(listings: wb.Library) -> None:
    e = listings["my_lin_motion"].explain("monitors.monitor.coordinates")
    assert e.value == ["z"]
    assert e.steps[0].what == "reference 'axes'" and e.steps[0].prototype == "lin_motion"
    assert e.source is not None and e.source.prototype == "my_lin_motion"
    assert e.source.where is not None and e.source.where.endswith("listings.xml:100")
    assert "my_lin_motion.axes" in str(e)


def test_explain_of_a_python_edit_names_the_cell(listings: wb.Library) -> None:
    listings["my_lin_motion"].offsets = 0.3
    src = listings["my_lin_motion"].explain("offsets").source
    assert src is not None and src.where is not None and "test_model.py:" in src.where


def test_diff_lists_what_a_clone_changes(listings: wb.Library) -> None:
    changes = {c.path: (c.before, c.after) for c in listings["my_lin_motion"].diff()}
    assert changes == {
        "my_lin_motion.tool": (None, "grip_point"),
        "my_lin_motion.target": (None, "component_1"),
        "my_lin_motion.axes": (None, ["z"]),
        "my_lin_motion.offsets": (None, [0.1]),
    }
    listings["my_lin_motion"].monitors.monitor.samples = 4
    changes = {c.path: (c.before, c.after) for c in listings["my_lin_motion"].diff()}
    assert changes["my_lin_motion.monitors.monitor.samples"] == (10, 4)


def test_conventions_for_axes_offsets_errors(listings: wb.Library) -> None:
    s = listings["my_lin_motion"]
    task = s.tasks.tracking_task
    assert conventions.desired_by_coordinate(s, task) == {"z": 0.1}
    assert conventions.errors_by_coordinate(s, s.monitors.monitor) == {"z": 0.001}
    first, second = listings["my_approach"].skills
    every = ["x", "y", "z", "roll", "pitch", "yaw"]
    assert conventions.selected(second, second.tasks.tracking_task.coordinates) == every
    assert conventions.desired_by_coordinate(second, second.tasks.tracking_task) == \
        dict.fromkeys(every, 0.0)
    assert conventions.desired_by_coordinate(first, first.tasks.tracking_task)["z"] == 0.1
    bad = listings["lin_motion"].clone("bad", axes="q")
    with pytest.raises(wb.WorkbenchError, match="unknown coordinate 'q'"):
        conventions.selected(bad, bad.tasks.tracking_task.coordinates)


def test_load_of_the_same_file_twice_is_a_no_op(listings: wb.Library) -> None:
    n = len(listings)
    listings.load(Path(__file__).parent / "data" / "listings.xml")
    assert len(listings) == n


def test_a_nested_takes_a_new_child_from_python(listings: wb.Library, tmp_path: Path) -> None:
    listings.load(Path(__file__).parent.parent / "skills" / "core")  # no-op: core is loaded
    ca = listings["my_lin_motion"].tasks.tracking_task.controller_assignments[0]
    ca.controller.gain = 3.0
    ca.controller = "position_controller"  # a fresh one: the old child's edits go with it
    assert ca.controller.content.prototype == "position_controller"
    assert ca.controller.gain.value == 5.0
    with pytest.raises(wb.WorkbenchError, match="holds a controller; 'monitor' is not one"):
        ca.controller = listings["monitor"]
    xml = listings["my_lin_motion"].to_xml()
    assert '<clone prototype="position_controller"/>' in xml
    listings.undo()
    assert ca.controller.gain.value == 3.0


def test_diff_before_is_the_late_bound_value_through_the_clone(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.monitors.monitor.coordinates = "x"
    change = next(c for c in m.diff() if c.path.endswith("monitor.coordinates"))
    assert (change.before, change.after) == (["z"], ["x"])
    assert m.monitors.monitor.coordinates.value == ["x"]  # and the edit is back in place


def test_temporary_edits_leave_no_trace_even_inside_an_edit(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.offsets = 0.2
    listings.undo()
    with listings.edit():
        with listings.temporary({"my_lin_motion.offsets": 0.05}):
            assert m.offsets.value == [0.05]
    assert m.offsets.value == [0.1]
    assert listings.redo() and m.offsets.value == [0.2]  # the redo history survived


def test_an_inner_edit_group_that_fails_rolls_back_only_itself(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    with listings.edit():
        m.target = "component_2"
        with pytest.raises(wb.WorkbenchError):
            with listings.edit():
                m.axes = "x"
                m.offsets = "abc"
    assert m.axes.value == ["z"] and m.target.value == "component_2"


def test_a_nested_value_is_its_childs(listings: wb.Library) -> None:
    ca = listings["my_lin_motion"].tasks.tracking_task.controller_assignments[0]
    assert ca.controller.value == {"gain": 5.0, "max_velocity": 0.25}
    listings.load(wb.robot_descriptor("panda"))  # the whole skill's value reads robot.chain
    assert listings["my_lin_motion"].value["tool"] == "grip_point"


def test_empty_values_are_refused_rather_than_lost_on_export(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError, match="empty or undefined value cannot be set"):
        listings["my_lin_motion"].axes = []
    with pytest.raises(wb.WorkbenchError, match="empty or undefined value cannot be set"):
        listings["my_lin_motion"].tool = ""
