"""What a live viewer costs a run: the 10 s application of bench_run (nine
lin_motions shuttling between the two parts of the tabletop), headless,
without and with a `wb.Viewer` attached to the session, alternating in the
same process so that both see the same machine load.

One session runs it, with the viewer attached (``session.viewer = v``) and
detached in turn: two sessions of one scene differ by a few per cent on their
own, as much as what is measured. A cycle's time here is the wall time of the
whole ``session.run`` divided by its cycles: the loop, the observers that
record and publish the run, and the viewer's publishing thread competing for
the interpreter (the server runs in this process too, woken only for a
connected browser). No browser is connected: the server then
applies each batch to its scene tree only (a connected page adds the sending,
on the server's thread).

Prints each round, the medians, the process's CPU time per cycle as well
(every thread of it: less sensitive than the wall clock to other load on the
machine), and, last, one JSON line with ``cycle_us_without_viewer``,
``cycle_us_with_viewer`` and ``viewer_ratio`` (with / without, medians of
the wall figures). Goal: ``viewer_ratio`` < 1.05.
"""

from __future__ import annotations

import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import workbench as wb
from workbench.execution.result import RunResult

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_run import application  # noqa: E402  (the same 10 s application)

ROUNDS = 7


def timed_run(session: wb.Session) -> tuple[float, float, RunResult]:
    """Wall and CPU µs per cycle of one run of the application, and its result."""
    t0, c0 = time.perf_counter(), time.process_time()
    result = session.run("shuttle", timeout=60)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    assert result.event == "succeeded", result
    return wall / result.cycles * 1e6, cpu / result.cycles * 1e6, result


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        lib = wb.load(application(Path(tmp)), library=True, robot="panda")
    viewer = wb.Viewer()
    try:
        # One session, the viewer attached and detached between runs: two sessions of
        # the same scene differ by a few per cent on their own (where their arrays
        # lie in memory), as much as the viewer costs.
        session = wb.Session(lib, scene="tabletop", rate=250)
        for watching in (False, True):  # warm-up: first-run imports, caches, labels
            session.viewer = viewer if watching else None
            timed_run(session)
        wall: dict[bool, list[float]] = {False: [], True: []}
        cpu: dict[bool, list[float]] = {False: [], True: []}
        ends: set[tuple[str | None, int]] = set()
        sent = viewer.server.batches_received
        for i in range(ROUNDS):
            # alternate which goes first, so a drift in load favours neither
            order = [False, True]
            for watching in order if i % 2 == 0 else order[::-1]:
                session.viewer = viewer if watching else None
                us, cpu_us, result = timed_run(session)
                wall[watching].append(us)
                cpu[watching].append(cpu_us)
                ends.add((result.event, result.cycles))
            print(f"round {i + 1}: without {wall[False][-1]:.1f} µs/cycle, with viewer "
                  f"{wall[True][-1]:.1f} µs/cycle (CPU {cpu[False][-1]:.1f} / "
                  f"{cpu[True][-1]:.1f})")
        batches = viewer.server.batches_received - sent
    finally:
        viewer.close()
    assert len(ends) == 1, ends  # a viewer does not change how the run ends
    a, b = statistics.median(wall[False]), statistics.median(wall[True])
    ca, cb = statistics.median(cpu[False]), statistics.median(cpu[True])
    seconds_with = sum(wall[True]) * result.cycles / 1e6
    print(f"application: {result.sim_time:.2f} s simulated, {result.cycles} cycles at 250 Hz, "
          f"{ROUNDS} runs each way; load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores (other load blurs the wall figures)")
    print(f"median wall: without {a:.1f} µs/cycle, with viewer {b:.1f} µs/cycle "
          f"(min {min(wall[False]):.1f} / {min(wall[True]):.1f}); ratio {b / a:.3f}")
    print(f"median CPU:  without {ca:.1f} µs/cycle, with viewer {cb:.1f} µs/cycle; "
          f"ratio {cb / ca:.3f}")
    print(f"viewer: {batches} batches in {seconds_with:.2f} s of runs with it "
          f"({batches / seconds_with:.1f} per wall second)")
    print(json.dumps({"cycle_us_without_viewer": round(a, 1), "cycle_us_with_viewer": round(b, 1),
                      "viewer_ratio": round(b / a, 3)}))


if __name__ == "__main__":
    main()
