"""Plots of a run (issue 11): forces against the thresholds of the monitors that
watch them, each task's errors, joint velocities against their limits, the
timeline of active skills, and the priority stack of one cycle -- read back from
the matplotlib artists drawn (Agg, no display)."""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import workbench as wb  # noqa: E402
from tests.conftest import DATA  # noqa: E402
from tests.test_trace_errors import CONTACT, HIGH, LOW, SKILLS  # noqa: E402
from workbench.errors import WorkbenchError  # noqa: E402
from workbench.execution import plots  # noqa: E402
from workbench.execution.plots_stack import cycle_at, stack_report  # noqa: E402
from workbench.robot.description import RobotDescription  # noqa: E402

HERE = os.path.relpath(__file__)


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = tmp_path_factory.mktemp("skills") / "plot_skills.xml"
    path.write_text(SKILLS)
    return wb.load(path, library=True, robot="panda")


@pytest.fixture(scope="module")
def heights(lib: wb.Library):
    return wb.Session(lib, scene="tabletop").run("two_heights", timeout=10)


@pytest.fixture(scope="module")
def touch(lib: wb.Library):
    result = wb.Session(lib, scene="tabletop").run("touch_table", timeout=10)
    assert result.event == "succeeded", result.message
    return result


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def hline_values(ax) -> list[tuple[float, float, float]]:
    """Each horizontal dashed line drawn on `ax`: (y, x from, x to)."""
    out = []
    for collection in ax.collections:
        for seg in collection.get_segments():
            (x0, y0), (x1, y1) = seg
            if y0 == y1:
                out.append((float(y0), float(x0), float(x1)))
    return out


def line(ax, label: str):
    found = [ln for ln in ax.get_lines() if ln.get_label() == label]
    assert len(found) == 1, [ln.get_label() for ln in ax.get_lines()]
    return found[0]


def test_the_force_plot_shows_what_the_contact_monitor_measured_against_its_threshold(touch):
    fig = plots.plot_wrench(touch)
    force = fig.axes[0]
    measured = line(force, "guard.contact: force |·| > 2")
    expected = np.array([row.get(CONTACT, np.nan) for row in touch.trace.measured])
    assert np.array_equal(measured.get_ydata(), expected, equal_nan=True)
    t = np.asarray(touch.trace.time)
    ran = t[np.isfinite(expected)]
    # the threshold (|f| > 2 N: both signs) over the time the touch ran, not the whole run
    assert sorted(hline_values(force)) == [(-2.0, ran[0], ran[-1]), (2.0, ran[0], ran[-1])]
    sensor = line(force, "sensor fz")
    assert np.array_equal(sensor.get_ydata(), np.asarray(touch.trace.wrench)[:, 2])


def test_each_task_has_a_panel_with_its_own_errors_and_its_monitors_threshold(heights):
    fig = plots.plot_task_errors(heights)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert titles == ["high: tracking_task", "low: tracking_task"]
    high, low = (line(ax, "z") for ax in fig.axes)
    assert high.get_ydata()[-1] < 1e-3  # met...
    assert low.get_ydata()[-1] == pytest.approx(0.1, abs=2e-3)  # ...and sacrificed
    t = heights.trace.time
    for ax in fig.axes:  # each skill's control error monitor: |z| < 1 mm
        assert hline_values(ax) == [(0.001, t[0], t[-1])]


def test_the_task_error_panels_can_be_chosen_by_task_name(heights):
    fig = plots.plot_task_errors(heights, tasks=["low.tasks.tracking_task"])
    assert [ax.get_title(loc="left") for ax in fig.axes] == ["low: tracking_task"]


def test_joint_velocities_are_drawn_against_the_robots_limits(lib, heights):
    limits = RobotDescription.from_parameter(lib["robot"]).velocity_limit
    fig = plots.plot_joint_velocities(heights)
    ax = fig.axes[0]
    qdot = np.asarray(heights.trace.qdot)
    for j, name in enumerate(lib["robot"]["joints"].value):
        assert np.array_equal(line(ax, name).get_ydata(), qdot[:, j])
    assert sorted({y for y, _a, _b in hline_values(ax)}) == sorted(
        {v for limit in limits for v in (limit, -limit)})
    peak = np.max(np.abs(qdot) / np.asarray(limits))
    assert f"{100 * peak:.0f} %" in ax.get_title(loc="left")


def test_the_timeline_shows_each_active_path_and_the_event_that_ended_it(touch):
    (above, down) = plots.segments(touch)
    (t_above, _p, _e), (t_end, _p2, _e2) = touch.trace.events
    assert (above.path, above.start, above.end, above.next) == (
        "touch_table/above", 0.0, t_above, "touch_table/touch/(move | hold | guard)")
    assert above.ended_by() == ("above: succeeded → touch_table/touch/(move | hold | guard)")
    assert (down.start, down.end, down.next) == (t_above + touch.trace.time[1], t_end, None)
    assert down.ended_by() == "guard: succeeded"
    ax = plots.plot_timeline(touch).axes[0]
    assert [tick.get_text() for tick in ax.get_yticklabels()] == [
        "above", "touch/(move | hold | guard)"]
    assert [text.get_text() for text in ax.texts] == ["above: succeeded", "guard: succeeded"]


def test_a_statecharts_transition_ends_one_stretch_and_starts_the_next():
    result = wb.Session(wb.load(DATA / "execution.xml", library=True, robot="panda")).run(
        "chart", timeout=5)
    assert [(s.path, s.ended_by()) for s in plots.segments(result)] == [
        ("chart/a", "a: succeeded → chart/b"), ("chart/b", "b: succeeded")]


def test_the_overview_draws_every_panel_on_one_time_axis_with_a_cursor(touch):
    fig = plots.overview(touch)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert titles[-1] == "active skills" and any("task errors" in t for t in titles)
    cursor = plots.add_cursor(fig, 1.0)
    assert len(cursor) == len(fig.axes) == 5  # forces, torques, errors, q̇, timeline
    plots.move_cursor(cursor, 2.5)
    assert all(list(c.get_xdata()) == [2.5, 2.5] for c in cursor)
    assert "run ended with succeeded" in fig.get_suptitle()


def test_result_plot_keeps_working_with_a_line_per_task(heights):
    fig = heights.plot(["z"])
    labels = [ln.get_label() for ln in fig.axes[0].get_lines()]
    assert [k for k in labels if not k.startswith("_")] == [  # _: the events' lines
        "high: tracking_task", "low: tracking_task"]
    assert np.array_equal(line(fig.axes[0], "low: tracking_task").get_ydata(),
                          heights.trace.error("z", task=LOW), equal_nan=True)


def test_the_stack_report_names_each_level_and_what_was_sacrificed(heights):
    report = stack_report(heights, -1)
    assert (report.cycle, report.path) == (len(heights.trace) - 1, "two_heights/(high | low)")
    (first, second) = report.levels
    assert (first.task, first.sacrificed) == ("high: tracking_task", False)
    assert (second.task, second.sacrificed, second.reason, second.rank) == (
        "low: tracking_task", True, "priority", 0)
    assert second.residual > 0.05 > first.residual
    assert "2. low: tracking_task: rows=1, rank=0" in report.text
    assert report.html.count("<tr") == 3 and "sacrificed (priority)" in report.html
    assert report._repr_html_() == report.html
    assert HIGH.endswith(first.task.split(": ")[1])


def test_the_stack_report_of_a_cycle_out_of_range_is_refused_at_the_callers_line(heights):
    with pytest.raises(WorkbenchError, match="the run has") as err:
        stack_report(heights, len(heights.trace))
    assert str(err.value).startswith(f"{HERE}:")


def test_cycle_at_finds_the_cycle_of_a_time(heights):
    t = heights.trace.time
    assert cycle_at(heights, t[10]) == 10
    assert cycle_at(heights, (t[10] + t[11]) / 2) == 10
    assert cycle_at(heights, -1.0) == 0 and cycle_at(heights, 99.0) == len(t) - 1
