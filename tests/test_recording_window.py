"""A long run's recording keeps the frames of its trace's window only (memory stays
flat, issue 14's long runs)."""

from __future__ import annotations

import workbench as wb
from tests.conftest import DATA


def test_the_recording_of_a_run_with_a_trace_window_starts_where_the_trace_does() -> None:
    lib = wb.load(DATA / "usage.xml", library=True, robot="panda")
    result = wb.Session(lib, trace_window=200).run("my_lin_motion", timeout=10)
    assert result.event == "succeeded" and result.trace.dropped > 0
    frames = result.recording.times
    first = result.trace.time[0]
    # no frame older than the oldest cycle kept; one frame period (1/30 s) at most after it
    assert frames[0] >= first and frames[0] - first <= 1 / 30 + 1e-9
    assert frames[-1] == result.sim_time or abs(frames[-1] - result.trace.time[-1]) < 1e-9


def test_a_run_without_dropped_cycles_keeps_every_frame_from_the_start() -> None:
    lib = wb.load(DATA / "usage.xml", library=True, robot="panda")
    result = wb.Session(lib).run("my_lin_motion", timeout=10)
    assert result.trace.dropped == 0
    assert result.recording.times[0] == 0.0
    assert len(result.recording.times) >= 30 * result.sim_time - 2
