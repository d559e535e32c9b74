"""Mistakes made in Python against the parameter model: what the user reads, where
it points (the caller's own line), and that nothing is left half-done (issue 8)."""

from __future__ import annotations

import functools
import os
import re
import sys
from pathlib import Path

import pytest

import workbench as wb
from workbench import cli

DATA = Path(__file__).parent / "data"


def raised_at(info: pytest.ExceptionInfo[BaseException]) -> str:
    """file:line of this test's own line that made the failing call (the traceback's top)."""
    tb = info.tb
    return f"{os.path.relpath(tb.tb_frame.f_code.co_filename)}:{tb.tb_lineno}"


def test_a_failed_clone_leaves_nothing_to_undo(listings: wb.Library) -> None:
    before = listings.ids()
    with pytest.raises(wb.WorkbenchError, match="has no member 'axis'"):
        listings.clone("typo", "lin_motion", axis="z")
    assert listings.ids() == before
    assert listings.undo() is False  # no empty or half step on the stack
    assert listings.redo() is False


def test_a_failed_edit_group_is_not_an_undo_step(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.offsets = 0.2
    with pytest.raises(wb.WorkbenchError, match="'abc' is not a float"):
        with listings.edit():
            m.target = "component_2"
            m.offsets = "abc"
    assert m.target.value == "component_1" and m.offsets.value == [0.2]
    assert listings.undo() is True  # the one step before the group
    assert m.offsets.value == [0.1]
    assert listings.undo() is False


def test_a_temporary_block_is_not_an_undo_step(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    with listings.temporary({"my_lin_motion.offsets": 0.05, "my_lin_motion.axes": "x"}):
        assert m.offsets.value == [0.05] and m.axes.value == ["x"]
    assert m.offsets.value == [0.1] and m.axes.value == ["z"]
    assert listings.undo() is False
    assert listings.redo() is False
    assert "offsets" in m.to_xml() and "0.05" not in m.to_xml()


def test_a_temporary_block_that_raises_restores_the_values_and_adds_no_step(
        listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    with pytest.raises(RuntimeError, match="inside"):
        with listings.temporary({"my_lin_motion.offsets": 0.05}):
            raise RuntimeError("inside")
    assert m.offsets.value == [0.1]
    assert listings.undo() is False


def test_a_failing_temporary_edit_undoes_those_before_it_and_names_the_callers_line(
        listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    with pytest.raises(wb.WorkbenchError) as err:
        with listings.temporary({"my_lin_motion.offsets": 0.05, "my_lin_motion.offset": 1}):
            pytest.fail("the block must not run")
    assert err.value.message == "'my_lin_motion' has no member 'offset' (did you mean 'offsets'?)"
    assert err.value.where == raised_at(err)
    assert m.offsets.value == [0.1]
    assert listings.undo() is False


def test_a_duplicate_clone_id_is_refused_naming_both_places(listings: wb.Library) -> None:
    existing = listings["my_lin_motion"].where
    assert existing is not None and existing.endswith("listings.xml:97")
    before = listings.ids()
    with pytest.raises(wb.WorkbenchError) as err:
        listings.clone("my_lin_motion", "lin_motion", axes="x")
    assert err.value.message == ("duplicate top-level id 'my_lin_motion' (first defined at "
                                 f"{existing}): choose another id")
    assert err.value.where == raised_at(err)
    # nothing replaced: the file's definition, with its own edits, is still the one read
    mine = listings["my_lin_motion"]
    assert mine.where == existing and mine.prototype == "lin_motion"
    assert mine.axes.value == ["z"] and mine.offsets.value == [0.1]
    assert listings.ids() == before
    assert listings.undo() is False


def test_a_duplicate_of_a_clone_made_in_python_names_the_line_that_made_it(
        listings: wb.Library) -> None:
    made_at = f"{os.path.relpath(__file__)}:{sys._getframe().f_lineno + 1}"
    listings["lin_motion"].clone("lift", axes="z", offsets=0.05)
    with pytest.raises(wb.WorkbenchError) as err:
        listings["lin_motion"].clone("lift", axes="x")
    assert err.value.message == (f"duplicate top-level id 'lift' (first defined at {made_at}): "
                                 "choose another id")
    assert err.value.where == raised_at(err)
    assert listings["lift"].axes.value == ["z"]
    assert listings.undo() is True and "lift" not in listings


def test_a_clone_may_not_take_a_built_in_primitives_name(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings.clone("float", "lin_motion")
    assert err.value.message == ("duplicate top-level id 'float' (a built-in primitive): "
                                 "choose another id")
    assert err.value.where == raised_at(err)
    assert listings["float"].kind == "float"


@pytest.mark.parametrize("bad", ["9lives", "my-skill", "", "two words"])
def test_clone_refuses_an_invalid_id_at_the_callers_line(listings: wb.Library, bad: str) -> None:
    before = listings.ids()
    with pytest.raises(wb.WorkbenchError) as err:
        listings.clone(bad, "lin_motion")
    assert err.value.message == (f"{bad!r} is not a valid id (a name: letters, digits and '_', "
                                 "not starting with a digit)")
    assert err.value.where == raised_at(err)
    assert listings.ids() == before and listings.undo() is False


def test_clone_of_an_unknown_prototype_suggests_the_near_one(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings.clone("mine", "lin_motoin")
    assert err.value.message == "unknown prototype 'lin_motoin' (did you mean 'lin_motion'?)"
    assert err.value.where == raised_at(err)
    assert "mine" not in listings


def test_a_call_reaching_the_api_through_a_library_names_the_users_line(
        listings: wb.Library) -> None:
    # singledispatch's wrapper is pure-Python standard library: its frame lies between
    # this line and the API, as a widget's callback or a test tool's wrapper would
    clone = functools.singledispatch(listings.clone)
    with pytest.raises(wb.WorkbenchError) as err:
        clone("mine", "lin_motoin")
    assert "functools" not in (err.value.where or "")
    assert err.value.where == raised_at(err)


def test_an_unknown_member_in_a_clone_names_the_callers_line(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings["lin_motion"].clone("mine", axes="z", **{"monitors.monitr.samples": 3})
    assert err.value.message == "'mine.monitors' has no member 'monitr' (did you mean 'monitor'?)"
    assert err.value.where == raised_at(err)
    assert "mine" not in listings and listings.undo() is False


def test_a_bad_value_in_a_clone_names_the_callers_line(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings.clone("mine", "lin_motion", offsets="abc")
    assert err.value.message == "mine.offsets: 'abc' is not a float (expected float_csv)"
    assert err.value.where == raised_at(err)
    assert "mine" not in listings


def test_loading_a_missing_path_names_the_callers_line(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere.xml"
    with pytest.raises(wb.WorkbenchError) as err:
        wb.load(missing)
    assert err.value.message == f"no such file or folder: {missing}"
    assert err.value.where == raised_at(err)


def test_a_load_naming_a_missing_path_loads_none_of_the_others(listings: wb.Library,
                                                               tmp_path: Path) -> None:
    extra = tmp_path / "extra.xml"
    extra.write_text('<library><clone id="extra" prototype="lin_motion"/></library>')
    files, n = listings.files, len(listings)
    with pytest.raises(wb.WorkbenchError, match="no such file or folder"):
        listings.load(extra, tmp_path / "nowhere.xml")
    assert "extra" not in listings and len(listings) == n and listings.files == files


def test_an_unknown_name_names_the_callers_line_and_suggests_a_near_one(
        listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings["lin_motin"]
    assert err.value.message == "unknown parameter 'lin_motin' (did you mean 'lin_motion'?)"
    assert err.value.where == raised_at(err)
    with pytest.raises(wb.WorkbenchError) as far:
        listings["qqqqqq"]
    assert far.value.message == "unknown parameter 'qqqqqq'"  # nothing near: no guess
    assert far.value.where == raised_at(far)


def test_an_unknown_member_names_the_callers_line(listings: wb.Library) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings["lin_motion.axs"]
    assert err.value.message == "'lin_motion' has no member 'axs' (did you mean 'axes'?)"
    assert err.value.where == raised_at(err)
    with pytest.raises(wb.WorkbenchError) as item:
        listings["my_lin_motion"].tasks.tracking_task.controller_assignments[3]
    assert item.value.message == ("'my_lin_motion.tasks.tracking_task.controller_assignments' "
                                  "has no item 3 (it has 1)")
    assert item.value.where == raised_at(item)
    # as an attribute it is an AttributeError (hasattr works), saying the same
    with pytest.raises(AttributeError) as attr:
        listings["lin_motion"].axs  # noqa: B018
    assert str(attr.value) == f"{raised_at(attr)}: error: {err.value.message}"
    assert not hasattr(listings["lin_motion"], "axs")


def test_assigning_to_an_unknown_member_changes_nothing(listings: wb.Library) -> None:
    xml = listings["my_lin_motion"].to_xml()
    with pytest.raises(wb.WorkbenchError) as err:
        listings["my_lin_motion"].axs = "x"
    assert err.value.message == "'my_lin_motion' has no member 'axs' (did you mean 'axes'?)"
    assert err.value.where == raised_at(err)
    assert listings["my_lin_motion"].to_xml() == xml and listings.undo() is False


@pytest.mark.parametrize("edit", ["value", "item"])
def test_editing_a_built_in_is_refused_saying_to_clone_it(listings: wb.Library,
                                                          edit: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        if edit == "value":
            listings["float"].value = 3.0
        else:
            listings["float"] = 3.0
    assert err.value.message == ("'float' is built in and cannot be edited: clone it "
                                 "(lib.clone('my_float', 'float')) and edit the clone")
    assert err.value.where == raised_at(err)
    assert listings["float"].value is None and listings.undo() is False


def test_assigning_to_a_list_is_refused_at_the_callers_line(listings: wb.Library) -> None:
    xml = listings["my_lin_motion"].to_xml()
    with pytest.raises(wb.WorkbenchError) as err:
        listings["my_lin_motion"].monitors = "monitor"
    assert err.value.message == ("'my_lin_motion.monitors' is a list parameter: assign to its "
                                 "members instead")
    assert err.value.where == raised_at(err)
    assert listings["my_lin_motion"].to_xml() == xml and listings.undo() is False


def test_meta_is_read_only_from_python(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    description, xml = m.meta.description.value, m.to_xml()
    with pytest.raises(wb.WorkbenchError) as err:
        m.meta.description = "mine"
    assert err.value.message == ("my_lin_motion.meta.description is meta, which is read-only "
                                 "from Python: edit <meta> in the DSL")
    assert err.value.where == raised_at(err)
    # before: a bogus <member id="@meta"> edit that no file could load back
    assert m.to_xml() == xml and "@meta" not in m.to_xml()
    assert m.meta.description.value == description and listings.undo() is False


def test_a_value_outside_its_restrictions_names_the_callers_line(listings: wb.Library) -> None:
    ctrl = listings["my_lin_motion"].tasks.tracking_task.controller_assignments[0].controller
    with pytest.raises(wb.WorkbenchError) as err:
        ctrl.gain = -1
    assert err.value.message == (f"{ctrl.path}.gain: -1.0 is below the minimum 0.0")
    assert err.value.where == raised_at(err)
    assert ctrl.gain.value == 5.0


@pytest.mark.parametrize(("ids", "message"), [
    (["lin_motoin"], "unknown parameter 'lin_motoin' (did you mean 'lin_motion'?)"),
    (["my_lin_motion", "qqqqqq"], "unknown parameter 'qqqqqq'"),
    (["float"], "'float' is built in: there is nothing to export"),
])
def test_exporting_an_unknown_id_names_the_callers_line(listings: wb.Library, ids: list[str],
                                                        message: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        listings.export(ids)
    assert err.value.message == message
    assert err.value.where == raised_at(err)


def test_only_top_level_parameters_clone_or_export(listings: wb.Library) -> None:
    monitors = listings["lin_motion"].monitors
    with pytest.raises(wb.WorkbenchError) as clone:
        monitors.clone("mine")
    assert clone.value.message == ("only top-level parameters can be cloned; "
                                   "'lin_motion.monitors' is not")
    assert clone.value.where == raised_at(clone)
    with pytest.raises(wb.WorkbenchError) as xml:
        monitors.to_xml()
    assert xml.value.where == raised_at(xml)
    with pytest.raises(wb.WorkbenchError) as diff:
        monitors.diff()
    assert diff.value.message == "diff() is for top-level parameters; 'lin_motion.monitors' is not"
    assert diff.value.where == raised_at(diff)


def test_a_view_of_an_undone_clone_says_it_no_longer_exists(listings: wb.Library) -> None:
    lift = listings["lin_motion"].clone("lift", axes="z")
    axes = lift.axes
    assert listings.undo() is True
    for view in (lift, axes):
        with pytest.raises(wb.WorkbenchError) as err:
            view.value  # noqa: B018
        assert err.value.message == "'lift' no longer exists"
        assert err.value.where == raised_at(err)


def test_a_clone_takes_its_prototype_as_a_parameter_too(listings: wb.Library) -> None:
    lift = listings.clone("lift", listings["lin_motion"], axes="z")
    assert lift.prototype == "lin_motion" and lift.axes.value == ["z"]


def test_the_command_line_is_not_a_python_caller(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    # the package's own calls (here the CLI's) must not borrow the line of whoever ran it
    assert cli.main(["show", str(tmp_path / "nowhere.xml")]) == 2
    err = capsys.readouterr().err
    assert "no such file or folder" in err
    assert not re.match(r"\S+\.py:\d+: ", err), err  # no Python file:line
