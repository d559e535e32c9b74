"""Long runs (issue 14): 100,000 control cycles of a looping statechart in one process.

The skill is ``soak`` of ``tests/data/soak.xml`` (up to 15 cm above component_1,
5 cm down from there, up again, ... forever) run by a `wb.Session` on the
panda at 250 Hz: 100,000 cycles are 400 s simulated, in one run. It runs
twice: as a session runs it (recorded for replay: the viewer's frames kept
by the session) and without the recording (the control loop and its trace
alone). An observer of the control loop notes the process's CPU time
(``time.process_time``: the machine is shared, the wall clock counts the
other processes) every 100 cycles, and the resident memory (RSS, after a
full garbage collection) at the end of the first 10,000 cycles and at the
end.

Prints, per run, the mean CPU time of a cycle per 10,000 cycles, the trace's
window and dropped cycles, the recording's frames, and, last, one JSON line:
``cycles``; ``memory_growth_mb``: RSS at the end minus RSS after the first
10,000 cycles, in MB of 2**20 bytes (``memory_basis``: ``rss``);
``slowdown_pct``: the mean CPU time of a cycle over the last 10,000 cycles
against the first 10,000, in %; ``slowdown_best_pct``: the same with each
span's fastest block of 100 cycles (what the machine's load disturbs least:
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
import gc
import json
import time
import tracemalloc
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import psutil

import workbench as wb
from workbench.execution.control_loop import ControlLoop
from workbench.viz.recording import Recorder

SOAK = Path(__file__).resolve().parent.parent / "tests" / "data" / "soak.xml"
BLOCK = 100
"""Cycles between two readings of the CPU clock."""
SPAN = 10_000
"""The first and the last this many cycles are compared."""


@dataclass
class Soak:
    """What a soak measured (`soak`)."""

    cycles: int
    rate: float
    block_cpu: list[float] = field(default_factory=list)
    """CPU seconds of each block of `BLOCK` cycles, in order."""
    rss_first: int = 0
    """Resident bytes after the first `SPAN` cycles (after a full collection)."""
    rss_end: int = 0
    snapshots: list[Any] = field(default_factory=list)
    """With tracemalloc: the snapshots after the first `SPAN` cycles and at the end."""
    result: Any = None
    """The run's `RunResult` (its trace holds the kept window)."""

    @property
    def memory_growth_mb(self) -> float:
        return (self.rss_end - self.rss_first) / 2**20

    def _span(self, first: bool) -> list[float]:
        n = SPAN // BLOCK
        return self.block_cpu[:n] if first else self.block_cpu[-n:]

    @property
    def slowdown_pct(self) -> float:
        """Mean CPU time of a cycle, the last `SPAN` cycles against the first, in %."""
        return 100.0 * (sum(self._span(False)) / sum(self._span(True)) - 1.0)

    @property
    def slowdown_best_pct(self) -> float:
        """The same with each span's fastest block of `BLOCK` cycles (the least disturbed
        by the machine's load: the ratio a test can hold to on a shared machine)."""
        return 100.0 * (min(self._span(False)) / min(self._span(True)) - 1.0)

    def summary(self) -> dict[str, Any]:
        return {"cycles": self.cycles, "memory_growth_mb": round(self.memory_growth_mb, 2),
                "slowdown_pct": round(self.slowdown_pct, 2),
                "slowdown_best_pct": round(self.slowdown_best_pct, 2),
                "memory_basis": "tracemalloc" if self.snapshots else "rss"}


def _rss() -> int:
    gc.collect()
    return int(psutil.Process().memory_info().rss)


def soak(cycles: int = 100_000, rate: float = 250.0, *, recorded: bool = True,
         trace_window: int | None | str = "default", trace_alloc: bool = False) -> Soak:
    """Run ``soak`` for `cycles` cycles in a new session and measure it (module doc).

    `recorded`: with the session's recording of the run (the frames a replay
    draws); without it, only the control loop and its trace. `trace_window`:
    the trace's window for this run (``"default"``: `workbench.execution.trace.WINDOW`).
    """
    if cycles < 2 * SPAN or cycles % BLOCK:
        raise ValueError(f"cycles: a multiple of {BLOCK}, at least {2 * SPAN}")
    lib = wb.load(SOAK, library=True, robot="panda")
    s = wb.Session(lib, scene="tabletop", rate=rate)
    out = Soak(cycles, rate)
    last = [time.process_time()]

    def observe(loop: ControlLoop) -> None:
        if loop.cycles % BLOCK:
            return
        now = time.process_time()
        out.block_cpu.append(now - last[0])
        if loop.cycles == SPAN or loop.cycles == cycles:
            if trace_alloc:
                gc.collect()
                out.snapshots.append(tracemalloc.take_snapshot())
            else:
                setattr(out, "rss_first" if loop.cycles == SPAN else "rss_end", _rss())
        last[0] = time.process_time()  # the measuring itself left out

    runner = s.start("soak")
    if not recorded:
        runner.observers = [o for o in runner.observers if not isinstance(o, Recorder)]
    if trace_window != "default":
        runner.trace.window = trace_window  # type: ignore[assignment]
    runner.observers.append(observe)
    if trace_alloc:
        tracemalloc.start(8)
    try:
        # half a period short of the last cycle's end: exactly `cycles` cycles
        out.result = s.resume(timeout=(cycles - 0.5) / rate)
    finally:
        if trace_alloc:
            tracemalloc.stop()
    if out.result.cycles != cycles or out.result.status != "timed out":
        raise RuntimeError(f"the soak ended early: {out.result!r} ({out.result.message})")
    return out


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
