"""Sweep throughput: the same sweep on a local process pool of 1 worker and of 2.

peg_in_hole (scene peg_in_hole, panda), the hole displaced by normal draws of
0.5 mm sideways, `--runs` runs, seed 0: once with ``workers=1``, once with
``workers=2``, the wall time of each from the call to the table (the pool's
start, the workers' imports and library loads included: what a user waits
for). The two tables must be the same (they are checked). With `--rounds` > 1
the two alternate and the fastest of each is kept: this machine is shared,
so figures drift with its load (printed).

Last, one JSON line: ``runs``, ``seconds_1_worker``, ``seconds_2_workers``,
``speedup_2_workers`` (1 worker's time over 2's). Goal: >= 1.7 on 2 cores.

    python benchmarks/bench_sweep.py [--runs N] [--rounds R]
"""

from __future__ import annotations

import argparse
import json
import os
import time
from typing import TYPE_CHECKING

import workbench as wb

if TYPE_CHECKING:  # the spawned workers import this file again: pandas only where used
    import pandas as pd

    from workbench.sweeps import SweepResult


def timed(lib: wb.Library, runs: int, workers: int) -> tuple[float, SweepResult]:
    start = time.perf_counter()
    result = wb.sweep(lib["peg_in_hole"], scene="peg_in_hole", runs=runs, seed=0,
                      perturb={"hole_block": (0.0005, 0.0005, 0.0)}, workers=workers,
                      progress=False)
    return time.perf_counter() - start, result


def main() -> None:
    import pandas as pd

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=64)
    parser.add_argument("--rounds", type=int, default=1)
    args = parser.parse_args()
    lib = wb.load(library=True, robot="panda")
    best: dict[int, float] = {}
    tables: dict[int, pd.DataFrame] = {}
    for _ in range(args.rounds):
        for workers in (1, 2):
            seconds, result = timed(lib, args.runs, workers)
            best[workers] = min(best.get(workers, seconds), seconds)
            tables[workers] = result.table.drop(columns="wall_time")
            print(f"{workers} worker(s): {seconds:.2f} s for {args.runs} runs "
                  f"(load average {os.getloadavg()[0]:.2f})", flush=True)
    pd.testing.assert_frame_equal(tables[1], tables[2])
    s = result.summary()
    print(f"peg_in_hole, hole sigma 0.5 mm sideways: {s.succeeded}/{s.runs} succeeded")
    print(json.dumps({"runs": args.runs, "seconds_1_worker": round(best[1], 3),
                      "seconds_2_workers": round(best[2], 3),
                      "speedup_2_workers": round(best[1] / best[2], 3)}))


if __name__ == "__main__":
    main()
