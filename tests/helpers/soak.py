"""The soak of issue 14 (long runs), shared by tests/test_soak.py and
benchmarks/bench_soak.py: the looping chart ``soak`` of tests/data/soak.xml
run for 100,000 cycles in one session, its CPU time noted every `BLOCK`
cycles and its memory after the first `SPAN` cycles and at the end (RSS, or
tracemalloc snapshots). What the figures mean: benchmarks/bench_soak.py."""

from __future__ import annotations

import gc
import time
import tracemalloc
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import psutil

import workbench as wb
from workbench.execution.control_loop import ControlLoop
from workbench.execution.trace import WINDOW
from workbench.viz.recording import Recorder

SOAK = Path(__file__).resolve().parent.parent / "data" / "soak.xml"
BLOCK = 20
"""Cycles between two readings of the CPU clock: a block (~3 ms) is shorter than the
scheduler's time slice, so some run undisturbed by the other processes."""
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
         trace_window: int | None = WINDOW, trace_alloc: bool = False) -> Soak:
    """Run ``soak`` for `cycles` cycles in a new session and measure it (module doc).

    `recorded`: with the session's recording of the run (the frames a replay
    draws); without it, only the control loop and its trace. `trace_window`:
    the session's ``trace_window``.
    """
    if cycles < 2 * SPAN or cycles % BLOCK:
        raise ValueError(f"cycles: a multiple of {BLOCK}, at least {2 * SPAN}")
    lib = wb.load(SOAK, library=True, robot="panda")
    s = wb.Session(lib, scene="tabletop", rate=rate, trace_window=trace_window)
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
