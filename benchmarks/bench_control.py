"""Cost of one control cycle: kinematics + controllers + strict-priority solve.

A 3-level concurrency on the panda in the tabletop scene, as the paper's
``slide`` skill composes it: (1) a force task on z (``force_controller``),
(2) a velocity feed-forward task on x (``velocity_feedforward_controller``),
(3) a pose-holding task on all six coordinates (``position_controller``,
``cartesian_tracking``), each skill with its own kinematic loop. A cycle is
``Stack.solve(levels, dt, q=q, wrench=w)``: frame-tree update, three loop
evaluations, the wrench at the feature frame, the controllers, one
hierarchical QP, and the per-level report kept for reading later (as the
execution loop runs it; the eager report is timed too). The stack is built as
the execution loop builds it: the descriptor's position, velocity and
acceleration limits (each cycle's q̇ within a·dt of the last one applied).
10,000 cycles, each timed, at configurations of a trajectory the stack itself
commands, read with noise (1 mrad, not accumulated: the trajectory is the
commanded one, which stays within the limits).

Baselines in the same run: the sequential cascade on the same levels, and one
``mink.solve_ik`` call with the same (already updated) tasks weighted
(`workbench.control.weighted`; limits: mink's ConfigurationLimit and
VelocityLimit, no acceleration limit; solver daqp).

Each cycle is timed by the thread's CPU clock (its compute: what the cycle
costs, whatever else runs on the machine) and by the wall clock (which also
counts the time other processes hold the CPU: on this shared 2-core machine
its p99 is the scheduler's, milliseconds). A cycle during which the scheduler
switched the thread out (getrusage's context switches) starts with caches
another process filled: the p99 of the others is printed too
(``cycle_p99_quiet_us``). Goals: ``ratio_vs_mink`` ≤ 0.8, ``cycle_p99_us`` ≤
2.5 × ``cycle_median_us``.

Prints human-readable figures, then as its last line one JSON object with
``cycle_median_us``, ``cycle_p99_us``, ``ratio_vs_mink`` (CPU time: median of
the full cycle / median of mink's solve alone), the same by the wall clock
(``cycle_median_wall_us``, ``cycle_p99_wall_us``, ``ratio_vs_mink_wall``), and
the baselines' medians.
"""

from __future__ import annotations

import json
import os
import resource
import tempfile
import time
from pathlib import Path

import mink
import numpy as np

import workbench as wb
from workbench.control import Stack, Task, WeightedSolver
from workbench.kinematics import FrameTree
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters, task_from_parameters

CYCLES = 10_000
DT = 0.004

SKILLS = """<library>
  <clone id="bench_force" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">z</member>
        <member id="desired">-5</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="controller"><clone prototype="force_controller"/></member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="bench_velocity" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="task" prototype="task">
        <member id="coordinates">x</member>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="controller">
              <clone prototype="velocity_feedforward_controller">
                <member id="velocity">0.02</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <clone id="bench_hold" prototype="cartesian_tracking">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="offsets">0.1, 0.0, 0.2, 3.14159, 0, 0</member>
  </clone>
</library>
"""


def setup() -> tuple[Stack, list[list[Task]], np.ndarray]:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_skills.xml"
        path.write_text(SKILLS)
        lib = wb.load(path, library=True, robot="panda")
        tree = FrameTree(build_kinematic_model("panda", "tabletop"),
                         lib["robot"]["joints"].value)
        home = np.array(lib["robot"]["home"].value)
        tree.update(home)
        levels = []
        for skill_id, task_path in (("bench_force", ("tasks", "task")),
                                    ("bench_velocity", ("tasks", "task")),
                                    ("bench_hold", ("tasks", "tracking_task"))):
            skill = lib[skill_id]
            loop = loop_from_parameters(tree, skill["kinematic_elements"][0])
            param = skill[task_path[0]][task_path[1]]
            levels.append([task_from_parameters(param, skill=skill, loop=loop)])
        # as the control loop builds it (ControlLoop): acceleration limits, the priority
        # report kept lazily, per cycle
        stack = Stack.from_robot(lib["robot"], tree, report="lazy", acceleration=True)
        assert stack.acceleration_limit is not None
        return stack, levels, home


def percentiles(samples: list[float]) -> tuple[float, float]:
    a = np.array(samples) * 1e6
    return float(np.median(a)), float(np.percentile(a, 99))


def _switches() -> int:
    """The thread's context switches so far (voluntary and not)."""
    usage = resource.getrusage(resource.RUSAGE_THREAD)
    return usage.ru_nvcsw + usage.ru_nivcsw


class Clocks:
    """Per-sample CPU (thread) and wall seconds of what runs between `start` and `stop`,
    and whether the scheduler switched the thread out meanwhile (its caches are then
    another process's: such a cycle's CPU time says more about the machine)."""

    def __init__(self) -> None:
        self.cpu: list[float] = []
        self.wall: list[float] = []
        self.switched: list[bool] = []
        self._t = (0.0, 0.0)
        self._s = 0

    def start(self) -> None:
        self._s = _switches()
        self._t = (time.thread_time(), time.perf_counter())

    def stop(self, keep: bool) -> None:
        wall, cpu = time.perf_counter(), time.thread_time()
        if keep:
            self.cpu.append(cpu - self._t[0])
            self.wall.append(wall - self._t[1])
            self.switched.append(_switches() != self._s)

    def quiet(self) -> list[float]:
        """The CPU times of the samples the scheduler did not interrupt."""
        return [c for c, s in zip(self.cpu, self.switched, strict=True) if not s]


def main() -> None:
    stack, levels, home = setup()
    weighted = WeightedSolver(stack)
    tasks = weighted.weigh(levels)
    rng = np.random.default_rng(0)
    wrench = np.zeros(6)
    q = home.copy()
    ours = {method: Clocks() for method in ("hierarchical", "sequential", "eager")}
    mink_times = Clocks()
    sacrificed = 0
    failures = 0
    mink_failures = 0
    statuses: dict[str, int] = {}
    for i in range(CYCLES + 200):
        wrench[:] = rng.normal(0.0, 1.0, 6)
        wrench[2] -= 4.0
        q_now = q + rng.normal(0.0, 1e-3, 7)
        applied = stack.previous.copy()   # the last q̇ applied: each method starts from it
        for method in ("sequential", "eager", "hierarchical"):  # the default last: applied
            stack.solver.method = "sequential" if method == "sequential" else "hierarchical"
            stack.report = True if method == "eager" else "lazy"
            stack.previous[:] = applied
            ours[method].start()
            result = stack.solve(levels, DT, q=q_now, wrench=wrench)
            ours[method].stop(i >= 200)
        # the tasks are updated at q_now: the weighted solve of the same cycle
        mink_times.start()
        try:
            weighted.solve(tasks, DT)
        except mink.NoSolutionFound:   # mink's limits are infeasible past a joint limit
            mink_failures += i >= 200
        mink_times.stop(i >= 200)
        if i >= 200:
            sacrificed += sum(lv.sacrificed for lv in result.levels)
            if not result.ok:
                failures += 1
                statuses[result.status] = statuses.get(result.status, 0) + 1
        q = q + result.qdot * DT   # the commanded trajectory; the noise is the reading's
    hier_med, hier_p99 = percentiles(ours["hierarchical"].cpu)
    seq_med, seq_p99 = percentiles(ours["sequential"].cpu)
    eager_med, eager_p99 = percentiles(ours["eager"].cpu)
    mink_med, mink_p99 = percentiles(mink_times.cpu)
    wall_med, wall_p99 = percentiles(ours["hierarchical"].wall)
    quiet = ours["hierarchical"].quiet()
    quiet_med, quiet_p99 = percentiles(quiet)
    mink_wall_med, mink_wall_p99 = percentiles(mink_times.wall)
    print(f"control cycle, panda, 3 levels (force z, velocity x, hold 6), acceleration-limited, "
          f"{CYCLES} cycles; CPU time (the wall clock's in brackets)")
    print(f"  hierarchical (DAQP break_points): median {hier_med:7.1f} us, p99 {hier_p99:7.1f} us"
          f"  [{wall_med:.1f}, {wall_p99:.1f}]")
    print(f"  same, report computed eagerly:    median {eager_med:7.1f} us, "
          f"p99 {eager_p99:7.1f} us")
    print(f"  sequential (cascade of QPs):      median {seq_med:7.1f} us, p99 {seq_p99:7.1f} us")
    print(f"  mink.solve_ik, weighted (alone):  median {mink_med:7.1f} us, p99 {mink_p99:7.1f} us"
          f"  [{mink_wall_med:.1f}, {mink_wall_p99:.1f}]")
    print(f"  ratio full cycle / mink solve_ik: {hier_med / mink_med:.2f} "
          f"[{wall_med / mink_wall_med:.2f}]; p99 / median {hier_p99 / hier_med:.2f} "
          f"[{wall_p99 / wall_med:.2f}]")
    print(f"  cycles not switched out by the scheduler ({len(quiet)} of {CYCLES}): median "
          f"{quiet_med:.1f} us, p99 {quiet_p99:.1f} us ({quiet_p99 / quiet_med:.2f}x)")
    print(f"  failed solves (hierarchical): {failures} {statuses}, mink: {mink_failures}; "
          f"sacrificed levels: {sacrificed / CYCLES:.2f} per cycle")
    print(f"  load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(json.dumps({"cycle_median_us": round(hier_med, 1), "cycle_p99_us": round(hier_p99, 1),
                      "ratio_vs_mink": round(hier_med / mink_med, 3),
                      "cycle_median_wall_us": round(wall_med, 1),
                      "cycle_p99_wall_us": round(wall_p99, 1),
                      "cycle_p99_quiet_us": round(quiet_p99, 1),
                      "quiet_cycles": len(quiet),
                      "ratio_vs_mink_wall": round(wall_med / mink_wall_med, 3),
                      "sequential_median_us": round(seq_med, 1),
                      "eager_report_median_us": round(eager_med, 1),
                      "mink_median_us": round(mink_med, 1)}))

if __name__ == "__main__":
    main()
