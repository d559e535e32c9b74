"""Undo and redo as a notebook user leans on them (workbench.model.history): the exact
answers of `undo()`/`redo()`, a redone step undone again, a new edit ending the redo
history, a group undone as one step (issue 8)."""

from __future__ import annotations

import workbench as wb


def test_undo_and_redo_answer_true_only_when_they_did_something(
        listings: wb.Library) -> None:
    assert listings.undo() is False and listings.redo() is False
    listings["my_lin_motion"].offsets = 0.2
    assert listings.redo() is False  # nothing undone yet
    assert listings.undo() is True
    assert listings.undo() is False
    assert listings.redo() is True
    assert listings.redo() is False


def test_a_redone_step_can_be_undone_again(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.offsets = 0.2
    m.offsets = 0.3
    assert listings.undo() and listings.undo()
    assert listings.redo() and m.offsets.value == [0.2]
    assert listings.undo() is True
    assert m.offsets.value == [0.1]
    assert listings.redo() and listings.redo() and m.offsets.value == [0.3]
    assert listings.undo() is True and m.offsets.value == [0.2]


def test_a_new_edit_after_an_undo_ends_the_redo_history(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    m.offsets = 0.2
    assert listings.undo() and m.offsets.value == [0.1]
    m.target = "component_2"
    assert listings.redo() is False
    assert m.offsets.value == [0.1] and m.target.value == "component_2"


def test_an_edit_group_is_undone_and_redone_as_one_step(listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    with listings.edit():
        m.offsets = 0.2
        m.target = "component_2"
    assert listings.undo() is True
    assert (m.offsets.value, m.target.value) == ([0.1], "component_1")
    assert listings.undo() is False
    assert listings.redo() is True
    assert (m.offsets.value, m.target.value) == ([0.2], "component_2")


def test_a_group_setting_one_value_twice_is_undone_to_the_value_before_it(
        listings: wb.Library) -> None:
    m = listings["my_lin_motion"]
    with listings.edit():
        m.offsets = 0.2
        m.offsets = 0.3
    assert listings.undo() is True
    assert m.offsets.value == [0.1]  # the edits undone last first
    assert listings.redo() is True
    assert m.offsets.value == [0.3]
