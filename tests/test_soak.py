"""Long runs (issue 14, part 4): a looping statechart (tests/data/soak.xml) runs
100,000 control cycles in one process with memory and the time of a cycle flat;
the trace keeps a bounded window of cycles (`workbench.execution.trace`) and the
events in full."""

from __future__ import annotations

import os
from collections.abc import Iterator

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import workbench as wb  # noqa: E402
from tests.helpers.soak import SOAK, soak  # noqa: E402
from workbench.errors import WorkbenchError  # noqa: E402
from workbench.execution import plots  # noqa: E402
from workbench.execution.trace import WINDOW, Trace  # noqa: E402

HERE = os.path.relpath(__file__)
DT = 1 / 250


@pytest.fixture(scope="module")
def library() -> wb.Library:
    return wb.load(SOAK, library=True, robot="panda")


@pytest.fixture
def session(library: wb.Library) -> Iterator[wb.Session]:
    yield wb.Session(library, scene="tabletop")


def windowed(session: wb.Session, window: int | None, seconds: float) -> wb.RunResult:
    """`seconds` of the soak (it never ends) with the trace keeping `window` cycles."""
    session.start("soak").trace.window = window
    return session.resume(timeout=seconds - DT / 2)


def per_cycle_lengths(trace: Trace) -> set[int]:
    return {len(rows) for rows in (trace.time, trace.path, trace.q, trace.qdot, trace.wrench,
                                   trace.errors, trace.solves, trace.measured)}


def test_a_looping_statechart_runs_100000_cycles_within_10_mb_and_5_percent_cpu_time_ratio(
        ) -> None:
    """400 s simulated at 250 Hz in one process, without the session's recording (its
    frames are the viz's to bound): RSS grows at most 10 MB from cycle 10,000 to the
    end, and the last 10,000 cycles take at most 5 % more CPU time than the first
    10,000 (each span's fastest block of 20 cycles, shorter than the scheduler's time
    slice: the machine is shared, and the fastest block is the least disturbed).

    The time is measured up to three times: on this virtual machine a host's load can
    slow every block of the last second of a run (the stolen time counts as the
    thread's), which a slowdown of the loop's own would not escape on a second run."""
    tries = []
    for _ in range(3):
        run = soak(100_000, recorded=False)
        assert run.memory_growth_mb <= 10.0, run.summary()
        tries.append(run.summary())
        if run.slowdown_best_pct <= 5.0:
            break
    assert run.slowdown_best_pct <= 5.0, tries
    trace = run.result.trace
    assert run.result.cycles == 100_000 and trace.cycles == 100_000
    assert len(trace) == WINDOW and trace.dropped == 100_000 - WINDOW
    assert trace.time[0] == pytest.approx((100_000 - WINDOW) * DT, abs=1e-6)
    # the chart looped all along (~1.4 s an up-and-down) and every event is kept
    assert len(trace.events) > 500
    assert trace.events[0][1:] == ("soak.skills.up", "succeeded")
    assert trace.events[-1][0] > 395.0


def test_a_trace_window_of_500_cycles_keeps_the_last_ones_and_counts_those_dropped(
        session: wb.Session) -> None:
    result = windowed(session, 500, 8.0)  # 2,000 cycles
    trace = result.trace
    assert result.cycles == 2000 and trace.cycles == 2000
    assert 500 <= len(trace) < 550 and trace.dropped == 2000 - len(trace)
    assert per_cycle_lengths(trace) == {len(trace)}
    assert trace.time[0] == pytest.approx(trace.dropped * DT, abs=1e-9)
    assert trace.time[-1] == pytest.approx(1999 * DT, abs=1e-9)
    assert trace.kept() == f"the last {len(trace):,} of 2,000 cycles"
    # the events are kept in full, those raised before the window included
    assert trace.events[0][0] < trace.time[0]
    assert [e for _t, _p, e in trace.events][:2] == ["succeeded", "succeeded"]
    # what reads the trace reads the window
    assert trace.error("z").shape == (len(trace),)
    assert trace.arrays()["q"].shape == (len(trace), 7)
    assert trace.levels(len(trace) - 1)[0].tasks


def test_a_trace_keeps_every_cycle_with_no_window(session: wb.Session) -> None:
    result = windowed(session, None, 4.0)
    assert len(result.trace) == 1000 and result.trace.dropped == 0
    assert result.trace.kept() == ""


def test_a_run_shorter_than_the_default_window_keeps_every_cycle(session: wb.Session) -> None:
    result = session.run("soak", timeout=2.0 - DT / 2)
    assert result.trace.window == WINDOW == 10_000
    assert len(result.trace) == 500 and result.trace.dropped == 0


def test_a_window_set_while_paused_drops_the_older_cycles_from_the_next_cycle_on(
        session: wb.Session) -> None:
    runner = session.start("soak")
    session.resume(timeout=4.0 - DT / 2)
    assert len(runner.trace) == 1000
    runner.trace.window = 100
    session.step()
    assert len(runner.trace) == 100 and runner.trace.dropped == 901
    assert per_cycle_lengths(runner.trace) == {100}


@pytest.mark.parametrize("window", [0, -5, 2.5, True, "1000"])
def test_a_trace_window_that_is_not_a_whole_number_of_cycles_is_refused_at_the_callers_line(
        session: wb.Session, window: object) -> None:
    trace = session.start("soak").trace
    with pytest.raises(WorkbenchError, match="trace window") as err:
        trace.window = window  # type: ignore[assignment]
    assert err.value.where == f"{HERE}:{err.tb.tb_lineno}"
    assert trace.window == WINDOW


def test_a_session_made_with_a_trace_window_keeps_that_many_cycles_in_each_run(
        library: wb.Library) -> None:
    s = wb.Session(library, scene="tabletop", trace_window=200)
    for _ in range(2):
        result = s.run("soak", timeout=2.0 - DT / 2)
        assert 200 <= len(result.trace) < 220 and result.trace.cycles == 500
    assert repr(result).endswith(f"; trace: the last {len(result.trace)} of 500 cycles>")
    everything = wb.Session(library, scene="tabletop", trace_window=None)
    assert len(everything.run("soak", timeout=2.0 - DT / 2).trace) == 500


@pytest.mark.parametrize("window", [0, 1.5, "all"])
def test_a_session_trace_window_that_is_not_a_whole_number_is_refused_at_the_callers_line(
        library: wb.Library, window: object) -> None:
    with pytest.raises(WorkbenchError, match="trace window") as err:
        wb.Session(library, scene="tabletop", trace_window=window)  # type: ignore[arg-type]
    assert err.value.where == f"{HERE}:{err.tb.tb_lineno}"


def test_the_rows_of_a_windowed_trace_are_those_of_the_same_cycles_of_a_full_one(
        library: wb.Library) -> None:
    full = windowed(wb.Session(library, scene="tabletop"), None, 4.0).trace
    kept = windowed(wb.Session(library, scene="tabletop"), 300, 4.0).trace
    first = kept.dropped
    assert np.array_equal(kept.arrays()["q"], full.arrays()["q"][first:])
    assert kept.path == full.path[first:]
    assert kept.events == full.events


def test_the_plots_of_a_windowed_run_say_which_cycles_they_show_and_mark_only_their_events(
        session: wb.Session) -> None:
    result = windowed(session, 500, 8.0)
    trace = result.trace
    shown = [e for e in trace.events if e[0] >= trace.time[0]]
    assert 0 < len(shown) < len(trace.events)
    kept = f"the last {len(trace):,} of 2,000 cycles"
    fig = result.plot()
    try:
        assert fig.get_suptitle() == f"run ended with timeout after 8.00 s ({kept})"
        assert len(fig.axes[0].texts) == len(shown)  # an event's label each
    finally:
        plt.close(fig)
    fig = plots.overview(result)
    try:
        assert fig.get_suptitle().endswith(f"({kept})")
    finally:
        plt.close(fig)
    # the timeline's stretches end with the events of the window, none from before it
    ended = [e for seg in plots.segments(result) for e in seg.events]
    assert ended == [(path, event) for _t, path, event in shown]
