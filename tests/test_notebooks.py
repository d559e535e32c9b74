"""The tutorials in notebooks/ run top to bottom on a fresh kernel, and say
what their prose promises.

Each ``notebooks/*.py`` (jupytext percent format) is converted and executed
with nbclient in notebooks/, on the ``python3`` kernel that the project's
setup installs into the venv (``python -m ipykernel install --prefix .venv
--name python3``). Any cell error fails the test.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import jupytext
import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
ALL = sorted(p.name for p in NOTEBOOKS.glob("*.py"))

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
