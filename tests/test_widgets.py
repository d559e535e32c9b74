"""The panel (issue 11, parts 1 and 2): a skill's parameters as widgets that edit the
live model, and run controls that drive the panel's session.

Widgets are driven headless as a user's browser would drive them: setting a
widget's ``value`` is an entry, ``click()`` a click.
"""

from __future__ import annotations

import html
from pathlib import Path

import ipywidgets as widgets
import numpy as np
import pytest

import workbench as wb
from tests.conftest import DATA
from workbench.session import Session

GAIN = "tasks.tracking_task.controller_assignments.position.controller.gain"
MAX_VELOCITY = "tasks.tracking_task.controller_assignments.position.controller.max_velocity"
COORDINATE_NAMES = "kinematic_elements[0].feature_chains.ch_feature.coordinate_names"


def load() -> wb.Library:
    return wb.load(DATA / "usage.xml", DATA / "widgets.xml", library=True, robot="panda")


@pytest.fixture
def lib() -> wb.Library:
    return load()


@pytest.fixture
def session(lib: wb.Library) -> Session:
    return Session(lib, scene="tabletop")


@pytest.fixture
def panel(lib: wb.Library, session: Session):  # noqa: ANN201 - a wb.panel
    p = wb.panel(lib["my_lin_motion"], session=session)
    yield p
    p.close()


def height_above_component(result: wb.execution.result.RunResult) -> float:
    """z of grip_point over component_1 at the end of a run (the plant's truth)."""
    return result.frames["grip_point"]["pos"][2] - result.frames["component_1"]["pos"][2]


# ------------------------------------------------------------------ editing

def test_a_field_edits_the_live_parameter_copy_on_write_and_undo_takes_it_back(
        lib: wb.Library, panel) -> None:  # noqa: ANN001
    panel.field("offsets").value = "0.05"
    assert panel.error == ""
    assert lib["my_lin_motion"].offsets.value == [0.05]
    assert lib["lin_motion"].offsets.value is None  # the prototype is untouched
    assert '<member id="offsets">0.05</member>' in lib["my_lin_motion"].to_xml()
    assert lib.undo()
    assert lib["my_lin_motion"].offsets.value == [0.1]
    assert panel.field("offsets").value == "0.1"


def test_a_field_edit_changes_the_next_runs_outcome(panel) -> None:  # noqa: ANN001
    panel.button("run").click()
    first = panel.wait()
    assert first is not None and first.event == "succeeded"
    assert height_above_component(first) == pytest.approx(0.10, abs=1.5e-3)
    panel.field("offsets").value = "0.05"
    panel.button("run").click()
    second = panel.wait()
    assert second is not None and second.event == "succeeded"
    assert height_above_component(second) == pytest.approx(0.05, abs=1.5e-3)


@pytest.mark.parametrize(("skill", "path", "entry", "says"), [
    ("my_lin_motion", "offsets", "abc", "my_lin_motion.offsets: 'abc' is not a float"),
    ("my_lin_motion", "monitors.monitor.samples", "1.5", "'1.5' is not an int"),
    ("my_lin_motion", "offsets", "0.05, 0.1",
     "my_lin_motion.tasks.tracking_task.desired has 2 values; expected 1 (one per coordinate "
     "selected) or 6"),
    ("my_lin_motion", "monitors.monitor.errors", "0.001, 0.002",
     "my_lin_motion.monitors.monitor.errors has 2 values"),
    ("my_lin_motion", GAIN, "-1", "gain: -1.0 is below the minimum 0.0"),
    ("tuned_lin_motion", "speed", "1.5", "tuned_lin_motion.speed: 1.5 is above the maximum 1.0"),
    ("my_lin_motion", "tool", "nowhere", "my_lin_motion.tool: unknown frame 'nowhere'"),
    ("my_lin_motion", "tool", "grip_pont", "(did you mean 'grip_point'?)"),
])
def test_an_invalid_entry_sets_the_error_marks_the_row_and_leaves_the_parameter(
        lib: wb.Library, session: Session, skill: str, path: str, entry: str,
        says: str) -> None:
    p = wb.panel(lib[skill], session=session)
    before = lib[skill][path].value
    p.field(path).value = entry
    assert says in p.error
    assert says in html.unescape(p.messages.value)  # what the panel shows
    assert "wb-error" in p.row(path)._dom_classes
    assert p.field(path).layout.border  # the red frame the browser shows
    assert lib[skill][path].value == before
    assert not lib.undo()  # nothing was recorded either
    p.close()


def test_a_refused_entry_stays_in_its_box_until_corrected(lib: wb.Library, panel) -> None:  # noqa: ANN001
    panel.field("offsets").value = "0.05, 0.1"
    assert panel.field("offsets").value == "0.05, 0.1"  # to be corrected, not retyped
    panel.field("offsets").value = "0.05"
    assert panel.error == ""
    assert "wb-error" not in panel.row("offsets")._dom_classes
    assert lib["my_lin_motion"].offsets.value == [0.05]


def test_a_checkbox_sets_a_bool_and_shows_an_edit_from_code(lib: wb.Library,
                                                            session: Session) -> None:
    p = wb.panel(lib["tuned_lin_motion"], session=session)
    box = p.field("verbose")
    assert isinstance(box, widgets.Checkbox) and box.value is False
    box.value = True
    assert lib["tuned_lin_motion"].verbose.value is True
    lib["tuned_lin_motion"]["verbose"] = False
    assert box.value is False
    p.close()


def test_longer_axes_are_taken_and_the_offsets_row_is_marked_as_the_one_to_fix(
        lib: wb.Library, panel) -> None:  # noqa: ANN001
    panel.field("axes").value = "x, z"
    assert panel.error == ""
    assert lib["my_lin_motion"].axes.value == ["x", "z"]
    assert "desired has 1 values; expected 2" in panel.problem
    assert "wb-problem" in panel.row("offsets")._dom_classes
    panel.field("offsets").value = "0, 0.05"
    assert panel.error == "" and panel.problem == ""
    assert "wb-problem" not in panel.row("offsets")._dom_classes
    assert lib["my_lin_motion"].offsets.value == [0.0, 0.05]


def test_an_edit_from_code_or_an_undo_shows_in_the_open_panel(lib: wb.Library, panel) -> None:  # noqa: ANN001
    lib["my_lin_motion"].offsets = 0.07
    assert panel.field("offsets").value == "0.07"
    # a prototype's edit reaches the clone's row (live inheritance)
    lib["lin_motion"].monitors.monitor.samples = 20
    assert panel.field("monitors.monitor.samples").value == "20"
    lib.undo()
    lib.undo()
    assert panel.field("monitors.monitor.samples").value == "10"
    assert panel.field("offsets").value == "0.1"


def test_a_nested_parameter_replaced_from_code_shows_its_new_members(
        lib: wb.Library, panel) -> None:  # noqa: ANN001
    nested = "tasks.tracking_task.controller_assignments.position.controller"
    assert f"{nested}.deadband" not in panel.paths()
    lib["my_lin_motion"][nested] = "force_controller"
    assert f"{nested}.deadband" in panel.paths()
    assert panel.field(f"{nested}.gain").value == "0.002"  # the force controller's
    lib.undo()
    assert panel.field(f"{nested}.gain").value == "5.0"


def test_expert_rows_are_hidden_until_the_toggle_and_hidden_ones_never(panel) -> None:  # noqa: ANN001
    assert panel.row(MAX_VELOCITY).layout.display == "none"
    assert panel.row(GAIN).layout.display != "none"
    panel.button("expert").value = True
    assert panel.row(MAX_VELOCITY).layout.display != "none"
    assert COORDINATE_NAMES not in panel.paths()
    with pytest.raises(wb.WorkbenchError, match="is hidden: the panel has no field"):
        panel.field(COORDINATE_NAMES)
    panel.button("expert").value = False
    assert panel.row(MAX_VELOCITY).layout.display == "none"


def test_the_widget_follows_the_kind_and_the_restrictions(lib: wb.Library,
                                                          session: Session) -> None:
    p = wb.panel(lib["tuned_lin_motion"], session=session)
    tool = p.field("tool")
    assert isinstance(tool, widgets.Combobox)
    assert {"grip_point", "component_1", "panda_hand"} <= set(tool.options)
    kind = p.field("kinematic_elements[0].feature_chains.ch_feature.coordinate_type")
    assert isinstance(kind, widgets.Dropdown) and kind.options == ("object", "feature")
    assert isinstance(p.field("verbose"), widgets.Checkbox)
    assert isinstance(p.field("offsets"), widgets.Text)
    speed = p.row("speed")
    assert "0 … 1" in [c.value for c in speed.children[0].children if isinstance(
        c, widgets.Label)]
    assert tool.tooltip == "The tool frame that is moved (e.g. grip_point)"
    label = p.row("tool").children[0].children[0]
    assert label.value == "tool *"  # required
    # a reference is read-only and says what it stands for
    ref = p.field("tasks.tracking_task.desired")
    assert ref.disabled and ref.value == "0.1"
    p.close()


def test_the_provenance_toggle_shows_where_the_value_comes_from(panel) -> None:  # noqa: ANN001
    row = panel.row("offsets")
    assert len(row.children) == 1  # shown on demand only
    row.children[0].children[-1].value = True
    shown = row.children[1].value
    assert "usage.xml:8" in shown and "my_lin_motion" in shown
    panel.field("offsets").value = "0.05"
    assert "test_widgets.py:" in row.children[1].value  # the edit's place: this line


def test_a_panel_without_a_session_edits_but_has_no_run_controls(lib: wb.Library) -> None:
    p = wb.panel(lib["my_lin_motion"])
    assert isinstance(p.field("tool"), widgets.Text)  # no session: no frames to offer
    p.field("offsets").value = "0.02"
    assert lib["my_lin_motion"].offsets.value == [0.02]
    with pytest.raises(wb.WorkbenchError, match="run controls need a session"):
        p.button("run")
    p.close()


def test_field_names_a_path_the_skill_lacks_at_the_callers_line(panel) -> None:  # noqa: ANN001
    with pytest.raises(wb.WorkbenchError) as err:
        panel.field("ofsets")
    assert "did you mean 'offsets'" in str(err.value)
    assert "test_widgets.py:" in str(err.value.where)
    assert panel.field("my_lin_motion.offsets") is panel.field("offsets")


def test_closing_the_panel_stops_following_the_library(lib: wb.Library,
                                                       session: Session) -> None:
    p = wb.panel(lib["my_lin_motion"], session=session)
    box = p.field("offsets")
    p.close()
    lib["my_lin_motion"].offsets = 0.07
    assert box.value == "0.1"


def test_a_large_application_builds_a_group_when_it_is_opened() -> None:
    lib = wb.load(library=True, robot="panda")
    p = wb.panel(lib["screwdriving"])
    few = len(p.form.rows())
    first = next(iter(p.form.root.groups.values()))
    assert first.content.children == ()  # closed: nothing made inside yet
    first.box.selected_index = 0
    assert first.content.children
    assert few < 20
    p.close()


# ------------------------------------------------------------------ running

def test_run_button_runs_the_session_and_updates_the_status(panel) -> None:  # noqa: ANN001
    seen: list[str] = []
    panel.controls.status_interval = 0  # every slice
    panel.controls.status.observe(lambda c: seen.append(c["new"]), "value")
    panel.button("run").click()
    result = panel.wait()
    assert result is not None and result.event == "succeeded"
    running = [s for s in seen if "running my_lin_motion" in s]
    assert len(running) >= 5
    times = [float(s.split("t = ")[1].split(" s")[0]) for s in running]
    assert times == sorted(times) and times[-1] > times[0]
    assert panel.status.startswith("ended with 'succeeded' · t = ")
    assert panel.result is result
    assert panel.views.plots.children  # the run's plots


def test_rows_are_disabled_while_it_runs_and_pause_and_stop_work(lib: wb.Library,
                                                                 panel) -> None:  # noqa: ANN001
    panel.field("monitors.monitor.errors").value = "1e-9"  # never converges: runs on
    panel.button("run").click()
    assert panel.field("offsets").disabled
    assert panel.button("run").disabled and not panel.button("pause").disabled
    panel.field("offsets").value = "0.3"  # made anyway (from code): not taken
    assert lib["my_lin_motion"].offsets.value == [0.1]
    assert panel.field("offsets").value == "0.1"
    panel.button("pause").click()
    assert panel.wait(30) is None  # paused, not ended
    assert panel.status.startswith("paused my_lin_motion")
    assert not panel.field("offsets").disabled
    assert panel.button("run").description == "resume"
    panel.button("stop").click()
    assert panel.result is not None and panel.result.status == "stopped"
    assert panel.result.sim_time < 29  # long before its timeout


def test_stop_ends_a_running_run(panel) -> None:  # noqa: ANN001
    panel.field("monitors.monitor.errors").value = "1e-9"
    panel.button("run").click()
    panel.button("stop").click()
    result = panel.wait(30)
    assert result is not None and result.status == "stopped"
    assert panel.status.startswith("stopped")


def test_step_runs_the_cycles_asked_for(panel) -> None:  # noqa: ANN001
    panel.controls.cycles.value = 10
    panel.button("step").click()
    assert panel.status.startswith("paused my_lin_motion · t = 0.040 s")
    panel.button("step").click()
    assert "t = 0.080 s" in panel.status
    panel.button("stop").click()
    assert panel.result.status == "stopped"


def test_a_breakpoint_pauses_with_the_state_highlighted_and_run_resumes(
        lib: wb.Library, session: Session) -> None:
    from workbench.widgets.diagram import ACTIVE_FILL

    p = wb.panel(lib["my_approach"], session=session)
    assert "<svg" in p.views.diagram.value and ACTIVE_FILL not in p.views.diagram.value
    breakpoints = p.controls.breakpoints
    assert "succeeded" in breakpoints.options
    breakpoints.value = ("succeeded",)
    p.button("run").click()
    assert p.wait() is None
    assert p.status.startswith("paused on 'succeeded' my_approach/onto")
    assert ACTIVE_FILL in p.views.diagram.value
    # edited in the panel while paused, taken when resumed (as Session.resume does)
    p.field("skills.onto.offsets").value = "0, 0, 0.02, 0, 0, 0"
    assert p.error == ""
    p.button("run").click()
    result = p.wait()
    assert result is not None and result.event == "succeeded"
    assert height_above_component(result) == pytest.approx(0.02, abs=1.5e-3)
    p.close()


def test_a_missing_required_value_is_marked_and_nothing_runs(lib: wb.Library,
                                                             session: Session) -> None:
    bare = lib["lin_motion"].clone("bare", target="component_1", axes="z")
    p = wb.panel(bare, session=session)
    p.button("run").click()
    assert "'bare.tool' is required but undefined" in p.error
    assert "wb-error" in p.row("tool")._dom_classes
    assert p.wait() is None and session.runner is None
    p.field("tool").value = "grip_point"
    assert "wb-error" not in p.row("tool")._dom_classes
    p.close()


def test_export_writes_only_the_clones_own_edits_and_loads_back_to_the_same_run(
        panel, session: Session, tmp_path: Path) -> None:  # noqa: ANN001
    panel.field("offsets").value = "0.05"
    panel.views.export_path.value = str(tmp_path / "mine.xml")
    panel.button("export").click()
    text = (tmp_path / "mine.xml").read_text()
    assert '<clone id="my_lin_motion" prototype="lin_motion">' in text
    assert '<member id="offsets">0.05</member>' in text
    assert text.count("<clone ") == 1  # nothing of lin_motion's own definition
    assert "mine.xml" in panel.views.exported.value and "offsets" in panel.views.exported.value
    fresh = wb.load(tmp_path / "mine.xml", library=True, robot="panda")
    again = Session(fresh).run("my_lin_motion")
    here = session.run("my_lin_motion")
    assert (again.event, again.cycles) == (here.event, here.cycles)
    assert np.allclose(again.frames["grip_point"]["pos"], here.frames["grip_point"]["pos"])


def test_an_export_that_cannot_be_written_sets_the_error(panel, tmp_path: Path) -> None:  # noqa: ANN001
    panel.views.export_path.value = str(tmp_path / "no" / "such" / "mine.xml")
    panel.button("export").click()
    assert panel.error.startswith(f"cannot write {tmp_path / 'no' / 'such' / 'mine.xml'}")


def test_a_breakpoint_chosen_while_paused_is_obeyed_when_resumed(lib: wb.Library,
                                                                 session: Session) -> None:
    p = wb.panel(lib["my_approach"], session=session)
    p.button("step").click()  # started, paused after the first cycles, no breakpoint
    p.controls.breakpoints.value = ("succeeded",)
    p.button("run").click()
    assert p.wait() is None
    assert p.status.startswith("paused on 'succeeded' my_approach/onto")
    p.close()
