"""Headless execution speed: a 10 s application on the panda at 250 Hz, 2 ms physics.

Prints where a cycle's wall time goes, the real-time factor against a
baseline measured in the same run (the same physics stepped with nothing
else: the ceiling any controller can reach), and, last, one JSON line with
``realtime_factor``; ``controller_share`` = real-time factor / physics-only
real-time factor (what share of the ceiling the controller keeps; goal ≥ 0.35);
``io_only_share``, the same share for the robot interface driven with no controller
(each cycle a read, the run's own q̇ commanded, the physics): the most any controller
can keep; and
``controller_share_cpu``, the same ratio by the CPU time of the thread (the physics
baseline's over the run's: what other processes take of the machine left out);
``coordination_overhead_us``, per cycle: monitors, events,
priority order, trace — without robot I/O (the command included), kinematics,
controllers, the solver, and the skills' start and stop; ``skill_switch_us``,
per cycle: the skills' start and stop on events (scripts, loops and tasks
built, monitors reset; the root's first start is outside the loop);
``p999_us_1khz``: the same application at 1 kHz (as ``workbench run --rate
1000``), the 99.9th percentile of a cycle's compute -- CPU time of the thread,
the simulated physics (``wait_cycle``) left out, as on a real arm -- goal
< 1000 µs; the same percentile by the wall clock (which counts the time other
processes hold the CPU) and with the physics are printed beside it.
Goals: ≥ 10× real time (20× the aim), overhead < 50 µs.

The runs and the physics-only baseline alternate, 3 times each, and the
fastest of each is kept: this machine is shared, so figures drift with its
load (printed), and the same-run ratio is the figure to compare.

The control loop's ``timing["coordination"]`` also holds the robot command and the
skill switches; both are timed here on the side (wrappers on the robot's
``command`` and each skill's ``start``/``stop``) and taken out of it.

    python benchmarks/bench_run.py [--rate HZ]   # the rate of the main runs (250)
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

import workbench as wb

MOVES = [("component_1", "0, 0, 0.1, 0, 0, 0"), ("component_1", "0, 0, 0.02, 0, 0, 0"),
         ("component_1", "0, 0, 0.1, 0, 0, 0"), ("component_2", "0, 0, 0.1, 0, 0, 0"),
         ("component_2", "0, 0, 0.02, 0, 0, 0"), ("component_2", "0, 0, 0.1, 0, 0, 0")]


def application(folder: Path, moves: int = 9) -> Path:
    """A sequence of `moves` lin_motions shuttling between the two components (~10 s)."""
    items = []
    for i in range(moves):
        target, offsets = MOVES[i % len(MOVES)]
        items.append(f'<clone id="m{i}" prototype="lin_motion">'
                     '<member id="tool">grip_point</member>'
                     f'<member id="target">{target}</member>'
                     f'<member id="offsets">{offsets}</member></clone>')
    path = folder / "bench_app.xml"
    path.write_text('<library><clone id="shuttle" prototype="sequence_skill">'
                    '<member id="skills">' + "".join(items) + "</member></clone></library>")
    return path


def physics_only(seconds: float) -> tuple[float, float]:
    """Wall and CPU (thread) seconds for stepping the same plant for `seconds` with no
    controller."""
    from workbench.sim.scene import build_plant, reset_to_home

    model = build_plant("panda", "tabletop")
    data = mujoco.MjData(model)
    reset_to_home(model, data)
    steps = int(round(seconds / model.opt.timestep))
    t0, c0 = time.perf_counter(), time.thread_time()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return time.perf_counter() - t0, time.thread_time() - c0


class SideTimer:
    """Wall seconds spent in wrapped calls, outermost calls only (a composite's
    start calls its children's)."""

    def __init__(self) -> None:
        self.seconds = 0.0
        self.calls = 0
        self._depth = 0

    def wrap(self, fn: Callable[..., Any]) -> Callable[..., Any]:
        clock = time.perf_counter

        def timed(*args: Any, **kwargs: Any) -> Any:
            self._depth += 1
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                self._depth -= 1
                if self._depth == 0:
                    self.seconds += clock() - t0
                    self.calls += 1
        return timed


def one_run(session: wb.Session) -> tuple[Any, Any, SideTimer, SideTimer, float]:
    """The application once: its result and loop, the command's and the switches' time,
    and the CPU (thread) seconds of its cycles."""
    session.start("shuttle")
    runner = session.runner
    assert runner is not None
    runner.start()   # what run() does first: the root's start, outside the cycles
    command, switch = SideTimer(), SideTimer()
    runner.robot.command = command.wrap(runner.robot.command)  # type: ignore[method-assign]
    for skill in runner.root.walk():
        skill.start = switch.wrap(skill.start)  # type: ignore[method-assign]
        skill.stop = switch.wrap(skill.stop)  # type: ignore[method-assign]
    c0 = time.thread_time()
    result = runner.run(timeout=60)
    cpu = time.thread_time() - c0
    del runner.robot.command   # the robot's own method again
    assert result.event == "succeeded", result
    return result, runner, command, switch, cpu


def cycle_percentiles(lib: wb.Library, rate: float, q: float = 99.9) -> dict[str, float]:
    """Percentile `q` (µs) of a cycle at `rate`: compute (thread CPU time, physics left
    out), by the wall clock (physics left out), and compute with the physics. The run
    is `ControlLoop.run`'s, the session's observers included (its recorder); an observer
    of its own, called last after each cycle, reads the clocks."""
    session = wb.Session(lib, scene="tabletop", rate=rate)
    session.start("shuttle")
    runner = session.runner
    assert runner is not None
    runner.start()
    robot = runner.robot
    physics = [0.0, 0.0]  # this cycle's wait_cycle: CPU, wall
    wait = robot.wait_cycle
    cpu_clock, wall_clock = time.thread_time, time.perf_counter

    def timed_wait() -> None:
        c0, w0 = cpu_clock(), wall_clock()
        wait()
        physics[0], physics[1] = cpu_clock() - c0, wall_clock() - w0

    compute: list[float] = []
    wall: list[float] = []
    with_physics: list[float] = []
    last = [cpu_clock(), wall_clock()]

    def observe(_runner: Any) -> None:
        c, w = cpu_clock(), wall_clock()
        compute.append(c - last[0] - physics[0])
        wall.append(w - last[1] - physics[1])
        with_physics.append(c - last[0])
        last[0], last[1] = cpu_clock(), wall_clock()  # the observer's own time left out

    robot.wait_cycle = timed_wait  # type: ignore[method-assign]
    runner.observers.append(observe)  # last: after the session's recorder
    runner.run(timeout=60.0)
    del robot.wait_cycle
    assert runner.event == "succeeded", runner.event
    return {name: float(np.percentile(np.array(samples) * 1e6, q))
            for name, samples in (("compute", compute), ("wall", wall),
                                  ("with_physics", with_physics))} | {
        "cycles": len(compute), "median_compute": float(np.median(compute) * 1e6)}


def io_only(session: wb.Session, qdots: list[np.ndarray]) -> float:
    """Wall seconds for driving the plant through the robot interface with no controller:
    each cycle a `read`, the `command` of the run's own q̇ of that cycle (the same motion,
    so the same physics) and `wait_cycle`. Its share of the physics-only ceiling is the
    most any controller on this interface can keep."""
    session.start("shuttle")
    runner = session.runner
    assert runner is not None
    runner.start()
    robot = runner.robot
    read, command, wait = robot.read, robot.command, robot.wait_cycle
    t0 = time.perf_counter()
    for qdot in qdots:
        read()
        command(qdot)
        wait()
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rate", type=float, default=250.0, metavar="HZ",
                        help="control rate of the main runs (default 250)")
    rate = parser.parse_args().rate
    with tempfile.TemporaryDirectory() as tmp:
        lib = wb.load(application(Path(tmp)), library=True, robot="panda")
    session = wb.Session(lib, scene="tabletop", rate=rate)
    best = None
    base = base_cpu = run_cpu = io = float("inf")
    for _ in range(3):   # runs and the physics baseline alternate: both see the same load
        found = one_run(session)
        if best is None or found[1].wall < best[1].wall:
            best = found
        run_cpu = min(run_cpu, found[4])
        wall, cpu = physics_only(found[0].sim_time)
        base, base_cpu = min(base, wall), min(base_cpu, cpu)
        io = min(io, io_only(session, found[0].trace.qdot))
    assert best is not None
    result, runner, command, switch, _cpu = best
    n = result.cycles
    per = {k: v / n * 1e6 for k, v in runner.timing.items()}
    # the command is robot I/O, the switches are skills starting: out of coordination
    per["coordination"] -= (command.seconds + switch.seconds) / n * 1e6
    per["robot"] += command.seconds / n * 1e6
    per["skill switches"] = switch.seconds / n * 1e6
    physics_factor = result.sim_time / base
    share = result.realtime_factor / physics_factor
    io_share = base / io  # the ceiling of the robot interface: its I/O, no controller
    share_cpu = base_cpu / run_cpu  # the same ratio by CPU time: the machine's other load out
    fast = cycle_percentiles(lib, 1000.0)
    print(f"application: {result.sim_time:.2f} s simulated in {runner.wall:.2f} s wall, "
          f"{n} cycles at {rate:g} Hz, {len(result.trace.events)} events")
    print("per cycle (µs): " + ", ".join(f"{k} {v:.1f}" for k, v in per.items())
          + f"; total {runner.wall / n * 1e6:.1f}")
    print(f"skill switches: {switch.calls} starts and stops, "
          f"{switch.seconds / max(switch.calls, 1) * 1e3:.2f} ms each")
    print(f"real-time factor {result.realtime_factor:.1f}× (physics alone "
          f"{physics_factor:.1f}×: the controller keeps {share:.2f} of the ceiling; by CPU "
          f"time {share_cpu:.2f})")
    print(f"the robot interface alone (read, the run's q̇ commanded, physics; no controller):"
          f" {io / n * 1e6:.1f} µs a cycle, {io_share:.2f} of the ceiling; the controller's "
          f"{(runner.wall - io) / n * 1e6:.1f} µs a cycle take the rest")
    print(f"at 1 kHz, {fast['cycles']} cycles: compute median {fast['median_compute']:.0f} µs, "
          f"p99.9 {fast['compute']:.0f} µs (wall {fast['wall']:.0f} µs; with the physics "
          f"{fast['with_physics']:.0f} µs)")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores "
          "(other load blurs the wall figures)")
    print(json.dumps({"realtime_factor": round(result.realtime_factor, 2),
                      "controller_share": round(share, 3),
                      "controller_share_cpu": round(share_cpu, 3),
                      "coordination_overhead_us": round(per["coordination"], 2),
                      "skill_switch_us": round(per["skill switches"], 2),
                      "cycle_us": round(runner.wall / n * 1e6, 1),
                      "physics_only_realtime_factor": round(physics_factor, 1),
                      "io_only_share": round(io_share, 3),
                      "p999_us_1khz": round(fast["compute"], 1),
                      "p999_wall_us_1khz": round(fast["wall"], 1)}))


if __name__ == "__main__":
    main()
