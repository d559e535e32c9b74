"""Long runs (issue 14): 100,000 control cycles of a looping statechart in one process.

The skill is ``soak`` of ``tests/data/soak.xml`` (up to 15 cm above component_1,
5 cm down from there, up again, ... forever) run by a `wb.Session` on the
panda at 250 Hz: 100,000 cycles are 400 s simulated, in one run. It runs
twice: as a session runs it (recorded for replay: the viewer's frames kept
by the session) and without the recording (the control loop and its trace
alone). An observer of the control loop notes the process's CPU time
(``time.process_time``: the machine is shared, the wall clock counts the
other processes) every 20 cycles, and the resident memory (RSS, after a
full garbage collection) at the end of the first 10,000 cycles and at the
end.

Prints, per run, the mean CPU time of a cycle per 10,000 cycles, the trace's
window and dropped cycles, the recording's frames, and, last, one JSON line:
``cycles``; ``memory_growth_mb``: RSS at the end minus RSS after the first
10,000 cycles, in MB of 2**20 bytes (``memory_basis``: ``rss``);
``slowdown_pct``: the mean CPU time of a cycle over the last 10,000 cycles
against the first 10,000, in %; ``slowdown_best_pct``: the same with each
span's fastest block of 20 cycles (what the machine's load disturbs least:
what the test holds to) -- of the recorded run, and the same three of the
run without recording under ``unrecorded``. Goals: growth <= 10 MB,
slowdown <= 5 %.

``--tracemalloc`` runs the soaks under `tracemalloc` instead (slower: the
times are not comparable; ``memory_growth_mb`` is then what tracemalloc
counts) and prints the allocation sites that grew most between cycle 10,000
and the end: where any growth per cycle comes from.

    python benchmarks/bench_soak.py [--cycles N] [--tracemalloc] [--top K]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the soak is the tests'

from tests.helpers.soak import BLOCK, SPAN, Soak, soak  # noqa: E402


def _report(name: str, run: Soak, top: int) -> dict[str, Any]:
    trace = run.result.trace
    frames = len(run.result.recording) if run.result.recording is not None else 0
    print(f"{name}: {run.cycles} cycles at {run.rate:g} Hz ({run.cycles / run.rate:.0f} s "
          f"simulated), {len(trace.events)} events; trace: {len(trace)} cycles kept (window "
          f"{trace.window}), {trace.dropped} dropped; recording: {frames} frames")
    per = SPAN // BLOCK
    means = [sum(run.block_cpu[i:i + per]) / SPAN * 1e6
             for i in range(0, len(run.block_cpu), per)]
    print("  mean CPU time of a cycle per 10,000 cycles (us): "
          + " ".join(f"{m:.1f}" for m in means))
    summary = run.summary()
    if run.snapshots:
        first, end = run.snapshots
        print(f"  tracemalloc growth from cycle {SPAN} to the end, by place:")
        for stat in end.compare_to(first, "lineno")[:top]:
            print(f"  {stat.size_diff / 1024:+9.1f} KiB {stat.count_diff:+8d} blocks  "
                  f"{stat.traceback}")
        growth = (sum(s.size for s in end.statistics("filename"))
                  - sum(s.size for s in first.statistics("filename")))
        summary["memory_growth_mb"] = round(growth / 2**20, 2)
    else:
        print(f"  RSS: {run.rss_first / 2**20:.1f} MB after {SPAN} cycles, "
              f"{run.rss_end / 2**20:.1f} MB at the end")
    print(f"  growth {summary['memory_growth_mb']} MB, slowdown {summary['slowdown_pct']} % "
          f"(best blocks {summary['slowdown_best_pct']} %)")
    return summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", type=int, default=100_000)
    parser.add_argument("--tracemalloc", action="store_true",
                        help="find what grows (slower; no timing figures)")
    parser.add_argument("--top", type=int, default=15, help="places printed (--tracemalloc)")
    args = parser.parse_args()
    recorded = _report("session (recorded)", soak(args.cycles, trace_alloc=args.tracemalloc),
                       args.top)
    loop = _report("loop and trace (not recorded)",
                   soak(args.cycles, recorded=False, trace_alloc=args.tracemalloc), args.top)
    summary = dict(recorded)
    summary["unrecorded"] = {k: loop[k] for k in
                             ("memory_growth_mb", "slowdown_pct", "slowdown_best_pct")}
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
