"""The tutorials in notebooks/ run top to bottom on a fresh kernel, and say
what their prose promises.

Each ``notebooks/*.py`` (jupytext percent format) is converted and executed
with nbclient in notebooks/, on the ``python3`` kernel that the project's
setup installs into the venv (``python -m ipykernel install --prefix .venv
--name python3``). Any cell error fails the test.
"""

from __future__ import annotations

import functools
import os
import sys
from pathlib import Path

import jupytext
import nbformat
import numpy as np
import pytest
from nbclient import NotebookClient

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
ALL = sorted(p.name for p in NOTEBOOKS.glob("*.py"))
os.environ.setdefault("WORKBENCH_SWEEP_RUNS", "4")  # 06_sweeps: 4 runs a study, not 100 (CI time)

# Appended to each notebook under test: the kernel must be the project's Python.
_PREFIX_PROBE = "import sys; print('kernel prefix:', sys.prefix)"


@functools.cache
def executed(name: str) -> nbformat.NotebookNode:
    """The notebook `name`, executed once per session (outputs filled in)."""
    nb = jupytext.read(NOTEBOOKS / name)
    nb.cells.append(nbformat.v4.new_code_cell(_PREFIX_PROBE))
    client = NotebookClient(nb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(NOTEBOOKS)}})
    client.execute()
    return nb


def output_of(nb: nbformat.NotebookNode, snippet: str) -> str:
    """The text output of the first code cell whose source contains `snippet`."""
    for cell in nb.cells:
        if cell.cell_type == "code" and snippet in cell.source:
            parts = []
            for out in cell.get("outputs", []):
                if out.output_type == "stream":
                    parts.append(out.text)
                elif "data" in out:
                    parts.append(out.data.get("text/plain", ""))
            return "".join(parts)
    raise AssertionError(f"no code cell contains {snippet!r}")


@pytest.mark.parametrize("name", ALL)
def test_notebook_runs_top_to_bottom_on_the_venv_kernel(name):
    nb = executed(name)
    assert output_of(nb, _PREFIX_PROBE).strip() == f"kernel prefix: {sys.prefix}"


NB01 = "01_parameter_model.py"


@pytest.fixture(scope="module")
def nb01():
    return executed(NB01)


def test_01_reads_my_lin_motion_values(nb01):
    out = output_of(nb01, "print(my.tool.value, my.target.value")
    assert out.strip() == "grip_point component_1 ['z'] [0.1]"


def test_01_monitor_coordinates_read_axes_through_the_clone(nb01):
    assert output_of(nb01, 'lib["lin_motion"].monitors.monitor.coordinates').strip() == "None"
    assert output_of(nb01, "print(my.monitors.monitor.coordinates.value)").strip() == "['z']"


def test_01_explain_names_the_reference_and_where_axes_is_set(nb01):
    out = output_of(nb01, "my.explain(")
    assert "reference 'axes'" in out
    assert "my_lin_motion.axes: set at" in out


def test_01_copy_on_write_leaves_the_prototype_alone(nb01):
    out = output_of(nb01, "monitors.monitor.samples = 3")
    assert "my_lin_motion: 3" in out
    assert "lin_motion:    10" in out


def test_01_prototype_edit_is_seen_by_clones_that_do_not_shadow_it(nb01):
    assert output_of(nb01, "monitors.monitor.errors = \"0.0005").strip() == (
        "[0.0005, 0.0005, 0.0005, 0.002, 0.002, 0.002]")
    out = output_of(nb01, "monitors.monitor.samples = 20")
    assert "my_lin_motion:        3" in out
    assert "my_approach.skills[0]: 20" in out


def test_01_refined_skill_and_its_round_trip(nb01):
    assert output_of(nb01, 'clone("lift"').strip() == "['z'] [0.05]"
    assert "<member id=\"offsets\">0.05</member>" in output_of(nb01, "print(lift.to_xml())")
    assert output_of(nb01, "TemporaryDirectory() as tmp").strip() == (
        "grip_point component_2 [0.05] ['z']")


def test_01_undo_and_redo(nb01):
    out = output_of(nb01, "lib.undo()")
    assert out.split("\n")[:3] == ["edited: [0.08]", "undone: [0.05]", "redone: [0.08]"]


def test_01_bad_value_is_refused_and_nothing_changes(nb01):
    out = output_of(nb01, '"0.001, abc"')
    assert "'abc' is not a float" in out
    assert out.strip().endswith("[0.0005, 0.0005, 0.0005, 0.002, 0.002, 0.002]")


def test_01_listing_3_as_printed_names_file_and_line(nb01):
    out = output_of(nb01, "listings_as_printed.xml")
    assert "listings_as_printed.xml:82: error: malformed XML" in out
    assert out.strip().endswith("True")


NB02 = "02_running_skills.py"


@pytest.fixture(scope="module")
def nb02():
    return executed(NB02)


def height(out: str, label: str) -> float:
    """The number after `label` in a notebook's output, e.g. ``ending height: 0.0208 m``."""
    for line in out.splitlines():
        if line.startswith(label):
            return float(line[len(label):].split()[0])
    raise AssertionError(f"no line starting with {label!r} in {out!r}")


def test_02_my_lin_motion_succeeds_10cm_above_component_1(nb02):
    out = output_of(nb02, 'print("event:   ", result.event)')
    assert out.startswith("event:    succeeded\n")
    assert height(output_of(nb02, "def tool_in_part("), "height above the part:") == \
        pytest.approx(0.1, abs=1e-3)


def test_02_the_plot_is_shown_once_and_small(nb02):
    cell = next(c for c in nb02.cells if c.cell_type == "code" and "result.plot(" in c.source)
    images = [o for o in cell.outputs if "image/png" in o.get("data", {})]
    assert len(images) == 1
    assert "Figure size 600x400" in images[0].data["text/plain"]


def test_02_my_approach_raises_succeeded_in_above_then_onto(nb02):
    lines = output_of(nb02, "for when, skill, event in result.trace.events").splitlines()
    assert [line.split()[2:] for line in lines] == [
        ["my_approach.skills.above", "succeeded"], ["my_approach.skills.onto", "succeeded"]]
    assert output_of(nb02, "print(list(dict.fromkeys(result.trace.path)))").strip() == (
        "['my_approach/above', 'my_approach/onto']")


def test_02_breakpoint_pauses_in_onto_and_the_edit_changes_the_ending_height(nb02):
    assert output_of(nb02, 's.start("my_approach"').strip() == "before: my_approach/above"
    out = output_of(nb02, "paused = s.resume(")
    assert "paused on: succeeded" in out
    assert out.strip().endswith("active:    my_approach/onto")
    out = output_of(nb02, "result = s.resume(")
    assert out.startswith("succeeded ")
    assert height(out, "ending height:") == pytest.approx(0.02, abs=1.5e-3)


def test_02_overrides_apply_to_one_run_only(nb02):
    out = output_of(nb02, "overrides={")
    assert out.startswith("succeeded ")
    assert height(out.split(" ", 1)[1], "height:") == pytest.approx(0.05, abs=1e-3)
    assert output_of(nb02, 'print(lib["my_lin_motion"].offsets.value)').strip() == "[0.1]"


def test_02_hold_pose_deviates_less_than_1mm_under_the_push(nb02):
    assert height(output_of(nb02, "s.robot.apply_wrench("), "largest deviation:") < 1.0
    out = output_of(nb02, "peak force at the sensor")
    assert height(out, "peak force at the sensor:") > 15
    assert out.strip().endswith("False")  # the temporary frame is gone


def test_02_the_same_xml_runs_on_the_ur5e(nb02):
    out = output_of(nb02, 'robot="ur5e"')
    assert out.startswith("<Session ur5e in tabletop: idle> succeeded")
    assert height(out.splitlines()[1], "height above the part:") == pytest.approx(0.1, abs=1e-3)


def test_02_priority_report_of_one_cycle(nb02):
    out = output_of(nb02, "result_ur.trace.levels(i)")
    assert "LevelReport(level=1, tasks=('tracking_task',), rows=1, rank=1," in out
    assert "sacrificed=False" in out
    assert "rows=6, rank=6" in output_of(nb02, "held.trace.levels(")


def outputs_of(nb: nbformat.NotebookNode, snippet: str) -> list[nbformat.NotebookNode]:
    """The outputs of the first code cell whose source contains `snippet`."""
    for cell in nb.cells:
        if cell.cell_type == "code" and snippet in cell.source:
            return list(cell.get("outputs", []))
    raise AssertionError(f"no code cell contains {snippet!r}")


def number_after(out: str, label: str) -> float:
    """The number right after `label` anywhere in `out` (``|f| = 16.2 N``)."""
    at = out.index(label) + len(label)
    return float(out[at:].split()[0].rstrip(",:"))


WIDGET = "application/vnd.jupyter.widget-view+json"

NB03 = "03_force_skills.py"


@pytest.fixture(scope="module")
def nb03():
    return executed(NB03)


def test_03_the_guarded_approach_ends_with_its_event_once_the_force_passes_5N(nb03):
    out = output_of(nb03, 'result = s.run("touch_table"')
    assert out.startswith("succeeded after ")
    assert [line.split()[2:] for line in out.splitlines()[1:]] == [
        ["touch_table.skills.above", "succeeded"],
        ["touch_table.skills.touch.skills.guard", "succeeded"]]
    out = output_of(nb03, "contact = next(")
    assert out.startswith("force abs_greater 5.0 -> succeeded\n")
    assert number_after(out, "|f| =") > 5.0
    contact_at = number_after(out, "threshold at t =")
    raised_at = float(output_of(nb03, 'result = s.run("touch_table"').splitlines()[2].split()[0])
    assert 0 < raised_at - contact_at < 0.01  # two samples above: raised a cycle later


def test_03_each_force_plot_is_drawn_once(nb03):
    for snippet, size in (("fig.set_size_inches(8, 4)", "800x400"),
                          ("fig.set_size_inches(9, 6)", "900x600")):
        images = [o for o in outputs_of(nb03, snippet) if "image/png" in o.get("data", {})]
        assert len(images) == 1, snippet
        assert f"Figure size {size}" in images[0].data["text/plain"]


def test_03_apply_force_presses_with_10N_over_the_last_second(nb03):
    assert output_of(nb03, 'result = s.run("press_table"').startswith("succeeded after ")
    out = output_of(nb03, 'task_named("press.skills.force')
    assert number_after(out, "fz over the last second:") == pytest.approx(-10.0, abs=0.5)
    assert number_after(out, "(±") < 0.5


def test_03_peg_in_hole_with_the_hole_moved_succeeds_20mm_deep(nb03):
    assert output_of(nb03, 'perturb={"hole_block"').startswith("succeeded after ")
    assert number_after(output_of(nb03, "tip below the hole's entry"),
                        "tip below the hole's entry:") >= 20.0
    parts = output_of(nb03, "for part in segments(result)")
    assert parts.count("ended by") >= 3  # above the hole, down to the surface, ... in


def test_03_the_scrubber_shows_and_moves_the_viewer_to_the_contact(nb03):
    assert any(WIDGET in o.get("data", {}) for o in outputs_of(nb03, "scrubber(result"))
    out = output_of(nb03, "scrub.slider.value = contact_time").splitlines()
    assert out[0].endswith("abs_greater 5.0")  # the monitor watching |f|
    assert out[1].startswith("t = ") and "in the viewer" in out[1]
    assert output_of(nb03, "v.close()").strip() == "<Viewer (closed)>"


NB04 = "04_statecharts.py"


@pytest.fixture(scope="module")
def nb04():
    return executed(NB04)


def test_04_the_diagram_is_an_svg_naming_every_state_listed(nb04):
    (shown,) = [o for o in outputs_of(nb04, "chart = wb.diagram(app)") if "data" in o]
    svg = shown.data["image/svg+xml"]
    assert svg.lstrip().startswith(("<?xml", "<svg"))
    listed = output_of(nb04, "for state in chart.states").splitlines()
    assert int(listed[0].split()[0]) >= 10
    for state in listed[1:]:
        assert f">{state.strip().rsplit('/', 1)[-1]}<" in svg, state


def test_04_the_run_succeeds_and_the_highlighted_state_moved(nb04):
    outs = outputs_of(nb04, "shown.update(")
    (diagram,) = [o for o in outs if "data" in o]  # updated in place, not appended
    assert "active: screwdriving, " in diagram.data["text/plain"]
    stream = "".join(o.text for o in outs if o.output_type == "stream")
    assert stream.startswith("succeeded after ")
    assert number_after(stream, "s,") >= 20  # pauses
    visited = output_of(nb04, "for path in visited[::6]").split()
    assert len(set(visited)) >= 3
    assert all(path.startswith("screwdriving/") for path in visited)


def test_04_the_timeline_is_plotted_and_each_stretch_says_what_ended_it(nb04):
    images = [o for o in outputs_of(nb04, "fig.set_size_inches(9, 5)")
              if "image/png" in o.get("data", {})]
    assert len(images) == 1
    lines = output_of(nb04, "parts = segments(result)").splitlines()
    assert all(": succeeded → " in line or ": next → " in line for line in lines[:-1])
    assert number_after(lines[-1], "…") > 10


def test_04_the_screwdriver_drives_the_screws_listed_in_order(nb04):
    screws = output_of(nb04, 'print("screws:"').strip().splitlines()[-1]
    assert screws == "screws: ['screw_1', 'screw_2', 'screw_3']"
    assert output_of(nb04, 'print(result.devices["screwdriver"])').strip() == (
        "{'driven': ['screw_1', 'screw_2', 'screw_3']}")
    out = output_of(nb04, 'app.screws = "screw_3, screw_1"').splitlines()
    assert out[0].startswith("succeeded after ")
    assert out[1] == "{'driven': ['screw_3', 'screw_1']}"
    first = number_after(output_of(nb04, "shown.update("), "succeeded after")
    assert number_after(out[0], "succeeded after") < first
    assert output_of(nb04, "wb.diagram(app).svg == chart.svg").splitlines()[0] == "True"


NB05 = "05_widgets_and_export.py"


@pytest.fixture(scope="module")
def nb05():
    return executed(NB05)


def test_05_the_panel_is_shown_as_a_widget(nb05):
    outs = outputs_of(nb05, "p = wb.panel(")
    assert any(WIDGET in o.get("data", {}) for o in outs)


def test_05_a_refused_entry_says_why_and_leaves_the_offsets_as_they_were(nb05):
    out = output_of(nb05, 'p.field("offsets").value = "0, 0, 0.05"\n').splitlines()
    assert "has 3 values; expected 6" in out[0]
    assert out[1] == "[0.0, 0.0, 0.1, 0.0, 0.0, 0.0]"


def test_05_entries_in_the_panel_edit_the_skill(nb05):
    assert output_of(nb05, 'p.field("offsets").value = "0, 0, 0.05, 0, 0, 0"').strip() == (
        "[0.0, 0.0, 0.05, 0.0, 0.0, 0.0] ''")
    assert output_of(nb05, "SPEED = ").splitlines() == [
        "row shown: False", "row shown: True", "0.05 ''"]


def test_05_the_run_button_runs_the_tuned_skill_onto_the_part(nb05):
    out = output_of(nb05, 'p.button("run").click()').splitlines()
    assert out[0].startswith("ended with 'succeeded' · t = ")
    assert out[1].startswith("succeeded after ")
    where = output_of(nb05, "def position(").split(":", 1)[1]
    assert np.abs(np.array(where.strip(" []\n").split(), dtype=float)).max() < 1e-3


def test_05_the_export_states_only_what_my_approach_states(nb05):
    xml = output_of(nb05, "path = p.export(")
    assert xml.count("<clone ") == 1
    assert '<clone id="my_approach" prototype="approach">' in xml
    assert '<member id="offsets">0.0, 0.0, 0.05, 0.0, 0.0, 0.0</member>' in xml
    assert '<member id="max_velocity">0.05</member>' in xml
    diff = output_of(nb05, 'lib["my_approach"].diff()').splitlines()
    assert len(diff) == 4


def test_05_the_export_loaded_in_a_fresh_library_runs_the_same(nb05):
    tuned = output_of(nb05, 'p.button("run").click()').splitlines()[1]
    out = output_of(nb05, "fresh = wb.load(path").splitlines()
    assert out[0] == tuned  # event, simulated time, cycles
    assert number_after(out[1], "largest difference of a frame's position:") <= 1e-9


def test_05_an_edit_from_code_and_its_undo_show_in_the_open_panel(nb05):
    assert output_of(nb05, 'offsets = "0, 0, 0.08, 0, 0, 0"').splitlines() == [
        "edited: 0.0, 0.0, 0.08, 0.0, 0.0, 0.0", "undone: 0.0, 0.0, 0.05, 0.0, 0.0, 0.0"]
    assert output_of(nb05, "path.unlink()").strip() == "False"
