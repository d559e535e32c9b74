"""The control loop (DESIGN §8): one skill tree on one robot, cycle by cycle.

Each cycle, at the control rate:

1. read the robot (q, q̇, wrench, digital inputs) and pose the frame tree;
2. every active skill evaluates its kinematic loops and updates its tasks;
3. monitors are checked (pre-order, see `workbench.coordination.skill`);
4. the strict-priority stack solves for q̇ — on failure q̇ = 0 this same cycle
   and the event ``error`` is raised by the highest-priority active skill;
5. q̇ is commanded; the first event of the cycle is processed
   run-to-completion (skills stop, the next ones start);
6. the robot advances one period (physics substeps; paced to real time if asked).

The run ends when the root skill ends with an event, or at the timeout.
The controller sees only what `RobotInterface.read` gives, never the plant.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..coordination import BuildContext, Cycle, Skill, build_skill, dispatch
from ..errors import WorkbenchError
from ..kinematics import FrameTree
from ..model import Parameter
from ..robot import RobotInterface
from .result import RunResult, Trace

Observer = Callable[["Runner"], None]


class Runner:
    """Runs a skill parameter on a robot; `step` one cycle, or `run` to the end.

    >>> runner = Runner(lib["my_lin_motion"], lib["robot"], robot, tree)   # doctest: +SKIP
    >>> result = runner.run(timeout=10.0)                                    # doctest: +SKIP
    """

    def __init__(self, skill: Parameter, robot_param: Parameter, robot: RobotInterface,
                 tree: FrameTree, *, method: str = "hierarchical", record: bool = True,
                 report_levels: bool = False) -> None:
        from ..control.stack import Stack

        self.robot = robot
        self.tree = tree
        self.record = record
        self.build = BuildContext(tree, robot_param)
        self.root: Skill = build_skill(skill, self.build)
        self.stack = Stack.from_robot(robot_param, tree, method=method, report=report_levels)
        self.dt = robot.period
        self.trace = Trace()
        self.cycle: Cycle | None = None
        self.event: str | None = None
        self.done = False
        self.cycles = 0
        self.time = 0.0
        self.observers: list[Observer] = []
        self.last_qdot = np.zeros(tree.n_joints)
        self.last_levels: list[Any] = []
        self.wall = 0.0
        self._zero = np.zeros(tree.n_joints)

    # ------------------------------------------------------------------ loop
    def start(self) -> None:
        """Read the robot, tare the sensor at the current load, start the root skill."""
        state = self.robot.read()
        self.tree.update(state.q)
        self.time = 0.0
        self.cycle = Cycle(time=0.0, dt=self.dt, index=0, state=state, tree=self.tree,
                           robot=self.robot, tare=state.wrench.copy())
        self.root.start(self.cycle)

    def step(self) -> str | None:
        """One control cycle; returns the event the root ended with, if it did."""
        if self.done:
            return self.event
        t0 = _time.perf_counter()
        if self.cycle is None:
            self.start()
        cycle = self.cycle
        assert cycle is not None
        state = self.robot.read()
        cycle.state = state
        cycle.time = self.time
        cycle.index = self.cycles
        self.tree.update(state.q)
        self.root.step(cycle)
        found = self.root.check(cycle)
        order = self.root.task_order()
        levels = [[task] for _skill, task in order]
        result = self.stack.solve(levels, self.dt, update=False)
        qdot = result.qdot
        if not result.ok:
            qdot = self._zero
            culprit = order[0][0] if order else self.root
            found = (culprit, "error")
            cycle.log.append(f"{self.time:.3f}: {culprit.path}: {result.status}")
        self.robot.command(qdot)
        self.last_qdot = qdot
        self.last_levels = result.levels
        if self.record:
            errors: dict[str, float] = {}
            for _s, task in order:
                errors.update(task.errors)
            self.trace.append(self.time, self.root.active_path(), state.q, qdot,
                              cycle.wrench, errors, result.levels)
        if found is not None:
            source, event = found
            self.trace.events.append((self.time, source.path, event))
            final = dispatch(source, event, cycle)
            if final is not None:
                self.root.stop(cycle)
                self.robot.command(self._zero)
                self.event = final
                self.done = True
        self.robot.wait_cycle()
        self.cycles += 1
        self.time += self.dt
        self.wall += _time.perf_counter() - t0
        for observer in self.observers:
            observer(self)
        return self.event if self.done else None

    def stop(self) -> None:
        """Stop the running skills now (scripts clean up), command zero velocity."""
        if self.cycle is not None and not self.done:
            self.root.stop(self.cycle)
            self.robot.command(self._zero)
            self.done = True

    def run(self, timeout: float = 30.0,
            until: Callable[[Runner], bool] | None = None) -> RunResult:
        """Cycle until the root skill ends, `until` holds, or `timeout` s of robot time."""
        if self.cycle is None:
            self.start()
        limit = self.time + timeout
        while not self.done and self.time < limit - 1e-9:
            self.step()
            if until is not None and until(self):
                break
        return self.result()

    def result(self) -> RunResult:
        frames: dict[str, Any] = {}
        bodies: dict[str, Any] = {}
        max_wrench: dict[str, float] = {}
        truth = getattr(self.robot, "truth_frames", None)
        if truth is not None:
            frames = {k: _pose(v) for k, v in truth().items()}
            bodies = {k: _pose(v) for k, v in self.robot.truth_bodies().items()}  # type: ignore[attr-defined]
            max_wrench = dict(self.robot.max_wrench)  # type: ignore[attr-defined]
        message = None
        if not self.done:
            message = f"timed out after {self.time:.3f} s in {self.root.active_path()}"
        return RunResult(self.event if self.done else None, self.time, self.cycles, self.wall,
                         self.trace, frames, bodies, max_wrench, message)


def _pose(value: Any) -> dict[str, list[float]]:
    pos, quat = value
    return {"pos": [float(x) for x in pos], "quat": [float(x) for x in quat]}


def check_frames(skill: Skill, tree: FrameTree) -> None:
    """Every frame a skill tree names exists (raised at build already; kept for tools)."""
    for s in skill.walk():
        for loop in s.loops:
            for chain in (*loop.robot_chains, *loop.feature_chains):
                for name in (chain.base, chain.tip):
                    if name not in tree:
                        raise WorkbenchError(f"unknown frame '{name}'", chain.where)
