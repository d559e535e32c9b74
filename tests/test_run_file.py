"""Recorded runs (issue 13, part 3): a run saved to one Parquet file loads back as the
same `RunResult` -- events, trace, frames, what it ran with -- and plots, replays
and reproduces from it; files that are no saved run are refused, naming the file."""

from __future__ import annotations

import json
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
import pytest  # noqa: E402
import umsgpack  # noqa: E402

import workbench as wb  # noqa: E402
from tests.conftest import DATA  # noqa: E402
from tests.test_trace_errors import CONTACT, HIGH, LOW, SKILLS  # noqa: E402
from workbench.control.stack import SolveResult  # noqa: E402
from workbench.errors import WorkbenchError  # noqa: E402
from workbench.execution.plots_stack import stack_report  # noqa: E402
from workbench.execution.result import RunResult  # noqa: E402
from workbench.execution.trace import Trace  # noqa: E402
from workbench.viz.replay import animated  # noqa: E402

HERE = os.path.relpath(__file__)


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = tmp_path_factory.mktemp("skills") / "run_file_skills.xml"
    path.write_text(SKILLS)
    return wb.load(DATA / "usage.xml", path, library=True, robot="panda")


@pytest.fixture(scope="module")
def touch(lib: wb.Library) -> RunResult:
    """Down onto the table until 2 N: a threshold monitor's measured values, a force."""
    result = wb.Session(lib, scene="tabletop").run("touch_table", timeout=10)
    assert result.event == "succeeded", result.message
    return result


@pytest.fixture(scope="module")
def saved(touch: RunResult, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return touch.save(tmp_path_factory.mktemp("runs") / "touch.parquet")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_a_saved_run_loads_back_with_the_same_events_trace_and_frames(touch, saved):
    back = wb.RunResult.load(saved)
    assert back.trace.events == touch.trace.events and len(back.trace.events) == 2
    for key, column in touch.trace.arrays().items():
        assert np.array_equal(back.trace.arrays()[key], column), key
    assert back.trace.path == touch.trace.path
    assert back.trace.errors == touch.trace.errors  # each task's errors, in priority order
    assert back.trace.measured == touch.trace.measured
    assert any(CONTACT in row for row in back.trace.measured)  # the force the guard watched
    assert back.trace.watches == touch.trace.watches and back.trace.robot == touch.trace.robot
    assert (back.event, back.status, back.message, back.cause) == \
        (touch.event, touch.status, touch.message, touch.cause)
    assert (back.sim_time, back.cycles, back.wall_time) == \
        (touch.sim_time, touch.cycles, touch.wall_time)
    assert back.frames == touch.frames and back.bodies == touch.bodies
    assert back.max_wrench == touch.max_wrench and back.max_wrench["force"] > 2.0
    assert back.setup == touch.setup


def test_the_priority_stack_of_a_cycle_reads_the_same_from_the_file(touch, saved):
    back = RunResult.load(saved)
    for i in (0, len(touch.trace) // 2, -1):
        assert stack_report(back, i) == stack_report(touch, i)
    assert [s.status for s in back.trace.solves] == [s.status for s in touch.trace.solves]


def test_two_tasks_of_one_cycle_keep_their_priority_order_when_it_changes(tmp_path):
    trace = Trace()
    rows = [{HIGH: {"z": 0.1}, LOW: {"z": 0.2, "x": 0.0}}, {LOW: {"x": 0.3, "z": 0.4}},
            {LOW: {"z": 0.5}, HIGH: {"z": float("nan")}}]
    for i, row in enumerate(rows):
        q = np.full(7, 0.1 * i)
        trace.append(0.004 * i, "two_heights", q, -q, np.arange(6.0) + i, row,
                     SolveResult(-q, True, "optimal"), {CONTACT: 1.5 * i} if i else {})
    run = RunResult("succeeded", 0.012, 3, 0.001, trace)
    back = RunResult.load(run.save(tmp_path / "order.parquet"))
    assert [list(r) for r in back.trace.errors] == [[HIGH, LOW], [LOW], [LOW, HIGH]]
    assert [list(r[LOW]) for r in back.trace.errors] == [["z", "x"], ["x", "z"], ["z"]]
    assert back.trace.error("z")[2] == 0.5  # the highest-priority task of that cycle
    assert np.isnan(back.trace.errors[2][HIGH]["z"])  # an error NaN, not a task left out
    assert back.trace.measured == [{}, {CONTACT: 1.5}, {CONTACT: 3.0}]
    assert back.trace.robot is None and back.setup is None and back.recording is None


def test_the_saved_parameters_are_those_the_run_ran_with_overrides_included(lib):
    result = wb.Session(lib, scene="tabletop").run(
        "my_lin_motion", timeout=10, overrides={"my_lin_motion.offsets": 0.05})
    assert result.event == "succeeded"
    setup = result.setup
    assert setup is not None and setup.skill == "my_lin_motion"
    assert (setup.robot, setup.scene, setup.rate, setup.library) == \
        ("panda", "tabletop", 250.0, "all")
    assert setup.parameters["my_lin_motion.offsets"] == [0.05]
    assert lib["my_lin_motion"].offsets.value == [0.1]  # the override was for that run only
    # the monitor's coordinates are late bound through the clone's axes: the resolved value
    assert setup.parameters["my_lin_motion.monitors.monitor.coordinates"] == ["z"]
    assert setup.references["my_lin_motion.monitors.monitor.coordinates"] == "my_lin_motion.axes"
    assert setup.references["my_lin_motion.kinematic_elements[0].robot_chains[0]"] == \
        "robot.chain"


def test_a_saved_runs_dsl_runs_again_to_the_same_end(lib, tmp_path):
    first = wb.Session(lib, scene="tabletop").run(
        "my_lin_motion", timeout=10, overrides={"my_lin_motion.offsets": 0.05})
    back = RunResult.load(first.save(tmp_path / "first.parquet"))
    assert back.setup is not None
    source = tmp_path / "reproduced.xml"
    source.write_text(back.setup.dsl)
    again_lib = wb.load(source, library=back.setup.library == "all", robot=back.setup.robot)
    again = wb.Session(again_lib, scene=back.setup.scene, rate=back.setup.rate).run(
        back.setup.skill, timeout=10)
    assert again.event == back.event and again.cycles == back.cycles
    end, end_again = back.frames["grip_point"]["pos"], again.frames["grip_point"]["pos"]
    assert np.allclose(end, end_again, atol=1e-9)  # the 5 cm offset came along


def test_save_adds_parquet_to_a_path_without_a_suffix_and_keeps_any_other(touch, tmp_path):
    assert touch.save(tmp_path / "plain") == tmp_path / "plain.parquet"
    assert (tmp_path / "plain.parquet").is_file()
    assert touch.save(str(tmp_path / "kept.run")) == tmp_path / "kept.run"
    assert RunResult.load(tmp_path / "kept.run").event == "succeeded"


def test_the_file_is_plain_parquet_a_table_tool_reads_as_columns(touch, saved):
    table = pd.read_parquet(saved)
    assert len(table) == len(touch.trace)
    assert np.array_equal(table["time"], touch.trace.time)
    assert np.array_equal(table["wrench/fz"], touch.trace.arrays()["wrench"][:, 2])
    joint = touch.trace.robot.joints[3]
    assert np.array_equal(table[f"q/{joint}"], touch.trace.arrays()["q"][:, 3])
    assert f"measured/{CONTACT}" in table.columns
    meta = json.loads(pq.read_schema(saved).metadata[b"workbench.run"])
    assert meta["format"] == "workbench run" and meta["version"] == 1
    assert [tuple(e) for e in meta["events"]] == touch.trace.events


def test_a_loaded_run_plots_the_same_lines(touch, saved):
    back = RunResult.load(saved)
    mine, theirs = back.plot(), touch.plot()
    for a, b in zip(mine.axes, theirs.axes, strict=True):
        assert len(a.lines) == len(b.lines) > 0
        for la, lb in zip(a.lines, b.lines, strict=True):
            assert np.array_equal(la.get_xydata(), lb.get_xydata(), equal_nan=True)
    assert mine.texts[0].get_text() == theirs.texts[0].get_text()


def test_a_loaded_run_replays_as_the_recorded_one_did(touch, saved):
    back = RunResult.load(saved)
    assert len(back.recording) == len(touch.recording) > 10
    _d, commands, animation = animated(back.recording, "active")
    _d, commands_then, animation_then = animated(touch.recording, "active")
    # the scene as set up: the same nodes, placed the same (objects differ in their uuids)
    assert [c[:2] for c in commands] == [c[:2] for c in commands_then]
    assert [c for c in commands if c[0] != b"set_object"] == \
        [c for c in commands_then if c[0] != b"set_object"]
    assert umsgpack.packb(animation.lower()) == umsgpack.packb(animation_then.lower())


def test_a_loaded_run_plays_in_a_real_viewer(saved):
    back = RunResult.load(saved)
    viewer = wb.Viewer()
    try:
        back.replay(viewer)
        command = umsgpack.unpackb(viewer.server._bridge.tree.animation)
    finally:
        viewer.close()
    clips = {a["path"].removeprefix("/meshcat/workbench/"): a["clip"]
             for a in command["animations"]}
    link = {t["name"]: t for t in clips["bodies/panda_link4"]["tracks"]}
    fps = clips["bodies/panda_link4"]["fps"]
    assert link[".position"]["keys"][-1]["time"] / fps == pytest.approx(back.sim_time)


def test_a_run_that_timed_out_saves_and_loads_as_timed_out(lib, tmp_path):
    result = wb.Session(lib, scene="tabletop").run("two_heights", timeout=0.1)
    back = RunResult.load(result.save(tmp_path / "short"))
    assert (back.event, back.status) == (None, "timed out")
    assert back.message == result.message and back.message.startswith("timed out")
    assert [list(r) for r in back.trace.errors] == [[HIGH, LOW]] * len(result.trace)


def test_saving_into_a_missing_folder_is_an_error_at_the_callers_line(touch, tmp_path):
    with pytest.raises(WorkbenchError, match="folder .* does not exist") as err:
        touch.save(tmp_path / "nowhere" / "run.parquet")
    assert str(err.value).startswith(f"{HERE}:")
    assert not (tmp_path / "nowhere").exists()


# -- files that are no saved run ----------------------------------------------------

def refused(path: Path, match: str) -> str:
    with pytest.raises(WorkbenchError, match=match) as err:
        RunResult.load(path)
    text = str(err.value)
    assert text.startswith(f"{HERE}:") and str(path) in text
    return text


def test_a_file_that_is_not_parquet_is_refused_naming_it(tmp_path):
    path = tmp_path / "notes.parquet"
    path.write_text("not a table\n")
    refused(path, "is not a Parquet file")
    refused(tmp_path / "missing.parquet", "no such run file")


def test_a_parquet_file_of_something_else_is_not_a_workbench_run(tmp_path):
    path = tmp_path / "prices.parquet"
    pd.DataFrame({"time": [0.0, 1.0], "price": [3.0, 4.0]}).to_parquet(path)
    refused(path, "is not a workbench run")


def rewritten(saved: Path, out: Path, meta: bytes) -> Path:
    table = pq.read_table(saved)
    old = dict(table.schema.metadata)
    old[b"workbench.run"] = meta
    pq.write_table(table.replace_schema_metadata(old), out)
    return out


def test_a_run_saved_by_a_newer_workbench_says_so(saved, tmp_path):
    meta = json.loads(pq.read_schema(saved).metadata[b"workbench.run"])
    meta["version"] = 2
    path = rewritten(saved, tmp_path / "future.parquet", json.dumps(meta).encode())
    text = refused(path, "saved by a newer workbench")
    assert "version 2" in text


def test_a_run_with_damaged_metadata_is_refused(saved, tmp_path):
    refused(rewritten(saved, tmp_path / "cut.parquet", b'{"format": "workbench run", "ver'),
            "metadata is damaged")
    meta = json.loads(pq.read_schema(saved).metadata[b"workbench.run"])
    del meta["events"]
    refused(rewritten(saved, tmp_path / "no_events.parquet", json.dumps(meta).encode()),
            "is a damaged workbench run")
    table = pq.read_table(saved)
    short = table.drop_columns(["error_keys"])
    pq.write_table(short.replace_schema_metadata(table.schema.metadata),
                   tmp_path / "no_column.parquet")
    refused(tmp_path / "no_column.parquet", "is a damaged workbench run")

