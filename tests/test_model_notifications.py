"""Observers of the library (workbench.model.store): a panel or a viewer subscribes
and is told once after every load, edit, undo, redo and temporary block, with
the top-level ids and paths that changed; never for a failed edit; reading tells
nobody and changes nothing."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb
from workbench.model import Changed


class Recorder:
    """An observer that keeps what it was told, and what the library read then."""

    def __init__(self, lib: wb.Library, path: str | None = None) -> None:
        self.told: list[Changed] = []
        self.seen: list[object] = []
        self.lib, self.path = lib, path

    def __call__(self, changed: Changed) -> None:
        self.told.append(changed)
        if self.path is not None:
            self.seen.append(self.lib[self.path].value)

    def actions(self) -> list[tuple[str, tuple[str, ...], tuple[str, ...]]]:
        return [(c.action, c.ids, c.paths) for c in self.told]


@pytest.fixture
def told(listings: wb.Library) -> Recorder:
    recorder = Recorder(listings)
    listings.subscribe(recorder)
    return recorder


def test_an_edit_from_code_tells_the_observer_once_with_its_id_and_path(
        listings: wb.Library, told: Recorder) -> None:
    listings["my_lin_motion"].monitors.monitor.samples = 20  # creates two shadows, sets one value
    assert told.actions() == [("edit", ("my_lin_motion",),
                               ("my_lin_motion.monitors.monitor.samples",))]


def test_the_observer_reads_the_library_as_it_is_after_the_change(
        listings: wb.Library) -> None:
    seen = Recorder(listings, "my_lin_motion.offsets")
    listings.subscribe(seen)
    listings["my_lin_motion.offsets"] = 0.3
    listings.undo()
    assert seen.seen == [[0.3], [0.1]]


def test_a_group_of_edits_is_one_notification_naming_every_parameter_it_edited(
        listings: wb.Library, told: Recorder) -> None:
    with listings.edit():
        listings["my_lin_motion.offsets"] = 0.2
        listings["lin_motion.monitors.monitor.samples"] = 7
        listings["my_lin_motion.offsets"] = 0.3
    assert told.actions() == [("edit", ("my_lin_motion", "lin_motion"),
                               ("my_lin_motion.offsets", "lin_motion.monitors.monitor.samples"))]


def test_undo_and_redo_each_tell_what_they_changed(listings: wb.Library,
                                                   told: Recorder) -> None:
    listings["my_lin_motion.offsets"] = 0.2
    assert listings.undo() and listings.redo()
    assert told.actions() == [(action, ("my_lin_motion",), ("my_lin_motion.offsets",))
                              for action in ("edit", "undo", "redo")]


def test_undo_and_redo_with_nothing_to_do_tell_nobody(listings: wb.Library,
                                                      told: Recorder) -> None:
    assert not listings.undo() and not listings.redo()
    assert told.told == []


def test_a_clone_with_edits_is_one_notification_naming_the_new_id(
        listings: wb.Library, told: Recorder) -> None:
    listings["lin_motion"].clone("lift", axes="z", offsets=0.1)
    assert told.actions() == [("edit", ("lift",), ("lift", "lift.axes", "lift.offsets"))]


def test_loading_a_file_tells_the_ids_it_defines(listings: wb.Library, told: Recorder,
                                                tmp_path: Path) -> None:
    f = tmp_path / "mine.xml"
    f.write_text('<library><clone id="up" prototype="lin_motion"/>'
                 '<clone id="down" prototype="lin_motion"/></library>')
    listings.load(f)
    listings.load(f)  # already loaded: nothing new, nothing to tell
    assert told.actions() == [("load", ("up", "down"), ("up", "down"))]


def test_a_failed_load_tells_nobody(listings: wb.Library, told: Recorder,
                                    tmp_path: Path) -> None:
    f = tmp_path / "bad.xml"
    f.write_text('<library><clone id="up" prototype="lin_motoin"/></library>')
    with pytest.raises(wb.WorkbenchError, match="unknown prototype 'lin_motoin'"):
        listings.load(f)
    assert told.told == []


def test_a_temporary_block_tells_once_when_applied_and_once_when_reverted(
        listings: wb.Library, told: Recorder) -> None:
    edits = {"my_lin_motion.offsets": 0.05, "lin_motion.monitors.monitor.samples": 9}
    with listings.temporary(edits):
        inside = told.actions()
    changed = (("my_lin_motion", "lin_motion"), tuple(edits))
    assert inside == [("temporary", *changed)]
    assert told.actions() == [("temporary", *changed), ("revert", *changed)]


def test_a_failed_edit_tells_nobody(listings: wb.Library, told: Recorder) -> None:
    m = listings["my_lin_motion"]
    with pytest.raises(wb.WorkbenchError, match="is not a float"):
        m.offsets = "abc"
    with pytest.raises(wb.WorkbenchError, match="has no member"):
        m.monitors.monitor.sampels = 3
    with pytest.raises(wb.WorkbenchError, match="is not a float"):
        with listings.edit():  # its first edit is undone with it
            m.offsets = 0.2
            m.offsets = "abc"
    with pytest.raises(wb.WorkbenchError, match="has no member 'axis'"):
        listings.clone("typo", "lin_motion", axis="z")
    with pytest.raises(wb.WorkbenchError, match="is not a float"):
        with listings.temporary({"my_lin_motion.offsets": 0.2, "lin_motion.offsets": "x"}):
            pass
    assert told.told == []
    assert m.offsets.value == [0.1]


def test_an_unsubscribed_observer_is_told_nothing_more(listings: wb.Library) -> None:
    first, second = Recorder(listings), Recorder(listings)
    unsubscribe = listings.subscribe(first)
    listings.subscribe(second)
    listings["my_lin_motion.offsets"] = 0.2
    unsubscribe()
    unsubscribe()  # twice is harmless
    listings.undo()
    assert [c.action for c in first.told] == ["edit"]
    assert [c.action for c in second.told] == ["edit", "undo"]


def test_an_observer_that_raises_does_not_break_the_edit_nor_the_others(
        listings: wb.Library) -> None:
    def broken(changed: Changed) -> None:
        raise RuntimeError("panel bug")

    listings.subscribe(broken)
    after = Recorder(listings)
    listings.subscribe(after)
    with pytest.warns(RuntimeWarning, match="raised RuntimeError: panel bug; the edit of "
                                            "my_lin_motion stands"):
        listings["my_lin_motion.offsets"] = 0.2
    assert listings["my_lin_motion.offsets"].value == [0.2]  # the edit stands
    assert [c.action for c in after.told] == ["edit"]        # the next observer was told
    with pytest.warns(RuntimeWarning, match="the undo of my_lin_motion stands"):
        assert listings.undo()  # the step reached the undo stack
    assert listings["my_lin_motion.offsets"].value == [0.1]


def test_reading_tells_nobody_and_changes_no_definition() -> None:
    lib = wb.load(Path(__file__).parent / "data" / "listings.xml", robot="panda")
    mine = lib["my_lin_motion"]
    mine.monitors.monitor.coordinates = "x"
    told = Recorder(lib)
    lib.subscribe(told)
    generation = lib.generation
    changes = {c.path: c.before for c in mine.diff()}  # "before" is read, not made
    assert changes["my_lin_motion.monitors.monitor.coordinates"] == ["z"]
    assert mine.explain("monitors.monitor.coordinates").source is not None
    assert lib.check(strict=True) == []
    assert mine.value is not None and lib.export(["my_lin_motion"])
    assert lib.generation == generation
    assert told.told == []


def test_every_change_moves_the_generation(listings: wb.Library) -> None:
    seen = [listings.generation]
    listings["my_lin_motion.offsets"] = 0.2
    seen.append(listings.generation)
    listings.undo()
    seen.append(listings.generation)
    listings.redo()
    seen.append(listings.generation)
    assert seen == sorted(set(seen))  # strictly increasing
