"""Headless execution speed: a 10 s application on the panda at 250 Hz, 2 ms physics.

Prints where a cycle's wall time goes, the real-time factor against a
baseline measured in the same run (the same physics stepped with nothing
else: the ceiling any controller can reach), and, last, one JSON line with
``realtime_factor``; ``coordination_overhead_us``, per cycle: monitors, events,
priority order, trace — without robot I/O (the command included), kinematics,
controllers, the solver, and the skills' start and stop; ``skill_switch_us``,
per cycle: the skills' start and stop on events (scripts, loops and tasks
built, monitors reset; the root's first start is outside the loop).
Goals: ≥ 10× real time (20× the aim), overhead < 50 µs.

The control loop's ``timing["coordination"]`` also holds the robot command and the
skill switches; both are timed here on the side (wrappers on the robot's
``command`` and each skill's ``start``/``stop``) and taken out of it.
"""

from __future__ import annotations

import json
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import mujoco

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


def physics_only(seconds: float) -> float:
    """Wall seconds for stepping the same plant for `seconds` with no controller."""
    from workbench.sim.scene import build_plant, reset_to_home

    model = build_plant("panda", "tabletop")
    data = mujoco.MjData(model)
    reset_to_home(model, data)
    steps = int(round(seconds / model.opt.timestep))
    t0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return time.perf_counter() - t0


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


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        lib = wb.load(application(Path(tmp)), library=True, robot="panda")
    session = wb.Session(lib, scene="tabletop", rate=250)
    best = None
    for _ in range(3):
        session.start("shuttle")
        runner = session.runner
        assert runner is not None
        runner.start()   # what run() does first: the root's start, outside the cycles
        command, switch = SideTimer(), SideTimer()
        runner.robot.command = command.wrap(runner.robot.command)  # type: ignore[method-assign]
        for skill in runner.root.walk():
            skill.start = switch.wrap(skill.start)  # type: ignore[method-assign]
            skill.stop = switch.wrap(skill.stop)  # type: ignore[method-assign]
        result = runner.run(timeout=60)
        del runner.robot.command   # the robot's own method again
        assert result.event == "succeeded", result
        if best is None or runner.wall < best[1].wall:
            best = (result, runner, command, switch)
    assert best is not None
    result, runner, command, switch = best
    n = result.cycles
    per = {k: v / n * 1e6 for k, v in runner.timing.items()}
    # the command is robot I/O, the switches are skills starting: out of coordination
    per["coordination"] -= (command.seconds + switch.seconds) / n * 1e6
    per["robot"] += command.seconds / n * 1e6
    per["skill switches"] = switch.seconds / n * 1e6
    base = physics_only(result.sim_time)
    print(f"application: {result.sim_time:.2f} s simulated in {runner.wall:.2f} s wall, "
          f"{n} cycles at 250 Hz, {len(result.trace.events)} events")
    print("per cycle (µs): " + ", ".join(f"{k} {v:.1f}" for k, v in per.items())
          + f"; total {runner.wall / n * 1e6:.1f}")
    print(f"skill switches: {switch.calls} starts and stops, "
          f"{switch.seconds / max(switch.calls, 1) * 1e3:.2f} ms each")
    print(f"real-time factor {result.realtime_factor:.1f}× (physics alone "
          f"{result.sim_time / base:.1f}×: the controller keeps "
          f"{base / runner.wall:.2f} of the ceiling)")
    print(json.dumps({"realtime_factor": round(result.realtime_factor, 2),
                      "coordination_overhead_us": round(per["coordination"], 2),
                      "skill_switch_us": round(per["skill switches"], 2),
                      "cycle_us": round(runner.wall / n * 1e6, 1),
                      "physics_only_realtime_factor": round(result.sim_time / base, 1)}))


if __name__ == "__main__":
    main()
