"""The trace keeps each task's errors apart (issue 11): two tasks on coordinates of the
same name -- here two skills of a concurrency, both on ``z`` -- each keep theirs, and
what threshold monitors measured is recorded while their skill runs."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.errors import WorkbenchError

HERE = os.path.relpath(__file__)

SKILLS = """<library>
  <!-- two heights for one tool: high (10 cm) outranks low (20 cm), which is sacrificed -->
  <clone id="two_heights" prototype="concurrency_skill">
    <member id="skills">
      <clone id="high" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="axes">z</member>
        <member id="offsets">0.1</member>
      </clone>
      <clone id="low" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="axes">z</member>
        <member id="offsets">0.2</member>
      </clone>
    </member>
  </clone>
  <!-- 1 cm above the table, then down at 20 mm/s until |f| > 2 N -->
  <clone id="touch_table" prototype="sequence_skill">
    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="offsets">0, 0, 0.01, 0, 0, 0</member>
      </clone>
      <clone id="touch" prototype="guarded_approach">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
        <member id="velocity">-0.02</member>
        <member id="threshold">2.0</member>
      </clone>
    </member>
  </clone>
</library>
"""

HIGH = "two_heights.skills.high.tasks.tracking_task"
LOW = "two_heights.skills.low.tasks.tracking_task"
CONTACT = "touch_table.skills.touch.skills.guard.monitors.contact"


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = Path(tmp_path_factory.mktemp("skills")) / "trace_skills.xml"
    path.write_text(SKILLS)
    return wb.load(path, library=True, robot="panda")


@pytest.fixture(scope="module")
def heights(lib: wb.Library):
    result = wb.Session(lib, scene="tabletop").run("two_heights", timeout=10)
    assert result.event == "succeeded", result.message
    return result


def test_two_tasks_on_z_keep_their_own_errors_the_met_one_and_the_sacrificed_one(heights):
    trace = heights.trace
    assert trace.tasks("z") == [HIGH, LOW]
    assert all(list(row) == [HIGH, LOW] for row in trace.errors)  # highest priority first
    high, low = trace.error("z", task=HIGH), trace.error("z", task=LOW)
    assert abs(high[-1]) < 1e-3  # high reached its 10 cm...
    assert low[-1] == pytest.approx(0.1, abs=2e-3)  # ...so low stays 10 cm short of its 20
    assert np.all(low - high == pytest.approx(0.1))  # the same z, targets 10 cm apart


def test_without_a_task_named_a_coordinates_error_is_the_highest_priority_tasks(heights):
    trace = heights.trace
    assert np.array_equal(trace.error("z"), trace.error("z", task=HIGH))
    # the run ended when high's error fell under its monitor's threshold: what it shows
    assert abs(trace.error("z")[-1]) < 1e-3


def test_a_task_is_named_by_its_parameter_path_or_any_end_of_it(heights):
    trace = heights.trace
    assert trace.task_named("low.tasks.tracking_task") == LOW
    assert np.array_equal(trace.error("z", task="high.tasks.tracking_task"),
                          trace.error("z", task=HIGH))


def test_a_task_name_that_fits_several_tasks_is_refused_listing_them(heights):
    with pytest.raises(WorkbenchError, match="names several tasks") as err:
        heights.trace.error("z", task="tracking_task")
    assert str(err.value).startswith(f"{HERE}:")
    assert HIGH in str(err.value) and LOW in str(err.value)


def test_a_task_that_never_ran_is_refused_naming_those_that_did(heights):
    with pytest.raises(WorkbenchError, match="no task 'middle.tasks.tracking_task'") as err:
        heights.trace.error("z", task="middle.tasks.tracking_task")
    assert str(err.value).startswith(f"{HERE}:")
    assert f"{HIGH}, {LOW}" in str(err.value)


def test_a_coordinate_no_task_controlled_reads_nan(heights):
    assert np.all(np.isnan(heights.trace.error("x")))


def test_a_threshold_monitors_measurement_is_recorded_while_its_skill_runs(lib):
    result = wb.Session(lib, scene="tabletop").run("touch_table", timeout=10)
    assert result.event == "succeeded", result.message
    trace = result.trace
    (watch,) = [w for w in trace.watches if w.kind == "threshold"]
    assert (watch.monitor, watch.coordinate, watch.threshold, watch.comparison) == (
        CONTACT, "force", 2.0, "abs_greater")
    values = np.array([row.get(CONTACT, np.nan) for row in trace.measured])
    touching = np.array(["/touch/" in p for p in trace.path])
    assert np.all(np.isnan(values[~touching])) and np.all(np.isfinite(values[touching]))
    assert values[-1] > 2.0 and np.all(values[touching][:-5] < 2.0)  # the contact ended it


def test_a_control_error_monitors_thresholds_are_watches_of_its_skill(heights):
    watched = {(w.skill, w.coordinate): w.threshold for w in heights.trace.watches
               if w.kind == "control_error"}
    assert watched == {("two_heights.skills.high", "z"): 0.001,
                       ("two_heights.skills.low", "z"): 0.001}
