"""Wall time per control cycle of the simulated robot (workbench.robot.mujoco_driver.MujocoRobot).

Prints, per robot and scene at 250 Hz (2 ms physics, 2 substeps) and at other
rates: µs per cycle of read + command + wait_cycle, against the baseline of
bare ``mujoco.mj_step`` calls for the same physics in the same run, and the
real-time factor of a headless run; last, one JSON line with, per row
``<robot>_<scene>_<rate>``: ``_bare_us`` (mj_step alone), ``_cycle_us``
(read + command + wait_cycle) and ``_realtime_factor`` (period / cycle).

    .venv/bin/python benchmarks/bench_sim.py
"""

from __future__ import annotations

import json
import time

import mujoco
import numpy as np

from workbench.robot.mujoco_driver import MujocoRobot

CYCLES = 2500


def bare_steps(robot: MujocoRobot, cycles: int) -> float:
    m, d = robot.model, robot.data
    robot.reset()
    start = time.perf_counter()
    for _ in range(cycles):
        mujoco.mj_step(m, d, robot.substeps)
    return time.perf_counter() - start


def interface_loop(robot: MujocoRobot, cycles: int, moving: bool) -> float:
    robot.reset()
    qdot = np.zeros(robot.n)
    if moving:
        qdot[0] = 0.2
    start = time.perf_counter()
    for _ in range(cycles):
        robot.read()
        robot.command(qdot)
        robot.wait_cycle()
    return time.perf_counter() - start


def main() -> None:
    figures: dict[str, float] = {}
    print(f"{'robot':6} {'scene':13} {'rate':>5} {'sub':>3} {'bare µs':>8} {'cycle µs':>9} "
          f"{'ratio':>6} {'x real':>7}")
    for robot_name, scene, rate in [("panda", "tabletop", 250), ("ur5e", "tabletop", 250),
                                    ("panda", "peg_in_hole", 250),
                                    ("panda", "screwdriving", 250),
                                    ("panda", "tabletop", 100), ("panda", "tabletop", 1000)]:
        robot = MujocoRobot(robot_name, scene, rate=rate)
        interface_loop(robot, 200, True)             # warm up
        bare = min(bare_steps(robot, CYCLES) for _ in range(3)) / CYCLES
        loop = min(interface_loop(robot, CYCLES, True) for _ in range(3)) / CYCLES
        print(f"{robot_name:6} {scene:13} {rate:5d} {robot.substeps:3d} {bare * 1e6:8.1f} "
              f"{loop * 1e6:9.1f} {loop / bare:6.2f} {robot.period / loop:7.0f}")
        row = f"{robot_name}_{scene}_{rate}"
        figures[f"{row}_bare_us"] = round(bare * 1e6, 1)
        figures[f"{row}_cycle_us"] = round(loop * 1e6, 1)
        figures[f"{row}_realtime_factor"] = round(robot.period / loop, 1)
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
