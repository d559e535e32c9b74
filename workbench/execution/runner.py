"""The control loop (DESIGN §8): one skill tree on one robot, cycle by cycle.

Each cycle, at the control rate:

1. read the robot (q, q̇, wrench, digital inputs) and pose the frame tree;
2. every active skill evaluates its kinematic loops and updates its tasks;
3. monitors are checked (`workbench.coordination.interpreter.raised_events`);
4. the strict-priority stack solves for q̇ — on failure q̇ = 0 this same cycle
   and the event ``error`` is raised by the highest-priority active skill;
5. q̇ is commanded; the cycle's events are processed one after another,
   each run-to-completion (`workbench.coordination.interpreter.process_events`);
6. the robot advances one period (physics substeps; paced to real time if asked).

The run ends when the root skill ends with an event, or at the timeout.
The controller sees only what `RobotInterface.read` gives, never the plant.

A runner runs a skill's spec (`workbench.spec`): given a skill parameter it
makes the spec itself (and makes it again in `refresh`, after edits);
`Runner.from_spec` runs a spec made elsewhere (a worker process).

What raised the final event (a monitor, the solver, a script's or skill's
exception) is kept as `RunResult.cause`, with the file:line of its parameter
(`workbench.execution.cause`).
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..coordination import (
    ERROR,
    BuildContext,
    Cycle,
    Raised,
    Skill,
    SkillSpec,
    build_skill,
    process_events,
    raised_events,
)
from ..errors import WorkbenchError
from ..kinematics import FrameTree
from ..model import Parameter
from ..robot import RobotDescription, RobotInterface
from ..spec import skill_spec
from .cause import cause_of_event, cause_of_fault
from .result import Cause, RunResult, Trace

Observer = Callable[["Runner"], None]


class Runner:
    """Runs a skill parameter on a robot; `step` one cycle, or `run` to the end.

    >>> runner = Runner(lib["my_lin_motion"], lib["robot"], robot, tree)   # doctest: +SKIP
    >>> result = runner.run(timeout=10.0)                                    # doctest: +SKIP
    """

    def __init__(self, skill: Parameter | SkillSpec, robot_param: Parameter | None,
                 robot: RobotInterface, tree: FrameTree, *, method: str = "hierarchical",
                 record: bool = True, report_levels: bool | str = "lazy") -> None:
        from ..control.stack import Stack

        self.robot = robot
        self.tree = tree
        self.record = record
        self.source = skill if isinstance(skill, Parameter) else None
        """The skill parameter the spec is made from (None: a spec made elsewhere)."""
        if isinstance(skill, SkillSpec):
            self.spec = skill
        else:
            if robot_param is None:
                raise WorkbenchError(f"{skill.path}: a skill parameter runs with the robot's "
                                     "parameter (lib['robot'])")
            self.spec = skill_spec(skill, RobotDescription.from_parameter(robot_param), tree)
        self.build = BuildContext(tree, self.spec.robot)
        self.root: Skill = build_skill(self.spec, self.build)
        if method not in ("hierarchical", "sequential", "weighted"):
            raise WorkbenchError(f"solver method '{method}': use hierarchical, sequential or "
                                 "weighted")
        self.stack = Stack.from_robot(self.spec.robot, tree, report=report_levels,
                                      acceleration=True,
                                      method="sequential" if method == "sequential"
                                      else "hierarchical")
        self.weighted = None
        if method == "weighted":  # for comparison: the same tasks through mink.solve_ik
            from ..control.weighted import WeightedSolver
            self.weighted = WeightedSolver(self.stack)
        self.dt = robot.period
        self.trace = Trace()
        self.cycle: Cycle | None = None
        self.event: str | None = None
        self.done = False
        self.cycles = 0
        self.time = 0.0
        self.observers: list[Observer] = []
        self.paused = False
        self.stopped_in: str | None = None
        self.failure: WorkbenchError | None = None
        self.cause: Cause | None = None
        """What raised the event the run ended with."""
        self._last_raised: Raised | None = None
        """What made the run end with ``error`` when a skill failed to start or stop."""
        self.last_result: Any = None
        self.wall = 0.0
        self.timing = dict.fromkeys(("robot", "evaluate", "coordination", "solve"), 0.0)
        """Wall seconds per part of the cycle: robot I/O and physics, skill evaluation
        (loops, tasks, controllers), coordination (monitors, events, trace), solve."""
        self._zero = np.zeros(tree.n_joints)
        self._order: list[tuple[Skill, Any]] | None = None
        self._levels: list[list[Any]] = []
        self._path = ""

    @classmethod
    def from_spec(cls, spec: SkillSpec, robot: RobotInterface, tree: FrameTree,
                  **options: Any) -> Runner:
        """A runner of a spec made elsewhere (`workbench.spec.skill_spec`), e.g. in
        another process: `tree` is the frame tree of the same robot and scene."""
        return cls(spec, None, robot, tree, **options)

    # ------------------------------------------------------------------ loop
    def start(self) -> None:
        """Read the robot, tare the sensor at the current load, start the root skill."""
        state = self.robot.read()
        self.tree.update(state.q)
        self.time = 0.0
        self.cycle = Cycle(time=0.0, dt=self.dt, index=0, state=state, tree=self.tree,
                           robot=self.robot, tare=state.wrench.copy())
        try:
            self.root.start(self.cycle)
        except Exception as err:  # noqa: BLE001 - a component's bug must not leave the robot moving
            self._fail(err)
        self._order = None

    def step(self) -> str | None:
        """One control cycle; returns the event the root ended with, if it did."""
        if self.done:
            return self.event
        clock = _time.perf_counter
        t0 = clock()
        if self.cycle is None:
            self.start()
        cycle = self.cycle
        assert cycle is not None
        state = self.robot.read()
        cycle.state = state
        cycle.time = self.time
        cycle.index = self.cycles
        t1 = clock()
        self.tree.update(state.q)
        try:
            self.root.step(cycle)
            t2 = clock()
            found = raised_events(self.root, cycle)
        except Exception as err:  # noqa: BLE001 - a monitor's or script's bug
            self._fail(err)
            self.robot.wait_cycle()
            self.cycles += 1
            self.time += self.dt
            return self.event
        if self._order is None:  # the active skills changed: new priority order
            self._order = self.root.task_order()
            self._levels = [[task] for _skill, task in self._order]
            self._path = self.root.active_path()
        order = self._order
        t3 = clock()
        result = (self.stack.solve(self._levels, self.dt, update=False) if self.weighted is None
                  else self._solve_weighted())
        t4 = clock()
        qdot = result.qdot
        if not result.ok:
            qdot = self._zero
            culprit = order[0][0] if order else self.root
            found = [Raised.by(culprit, ERROR, origin=result)]  # instead of any other event
            cycle.log.append(f"{self.time:.3f}: {culprit.path}: {result.status}")
        self.robot.command(qdot)
        self.last_result = result
        if self.record:
            errors: dict[str, float] = {}
            for _s, task in order:
                errors.update(task.errors)
            self.trace.append(self.time, self._path, state.q, qdot, cycle.wrench, errors,
                              result)
        if found:
            try:
                final = process_events(self.root, found, cycle, self._record_event)
            except Exception as err:  # noqa: BLE001 - a skill failed to start or stop
                self._fail(err)
                final = None
            if final is not None:
                assert self._last_raised is not None
                self.cause = cause_of_event(self._last_raised, self.time)
                self.robot.command(self._zero)
                self.event = final
                self.done = True
        t5 = clock()
        self.robot.wait_cycle()
        self.cycles += 1
        self.time += self.dt
        t6 = clock()
        timing = self.timing
        timing["robot"] += (t1 - t0) + (t6 - t5)
        timing["evaluate"] += t2 - t1
        timing["coordination"] += (t3 - t2) + (t5 - t4)
        timing["solve"] += t4 - t3
        self.wall += t6 - t0
        for observer in self.observers:
            observer(self)
        return self.event if self.done else None

    def _record_event(self, raised: Raised) -> None:
        self._last_raised = raised
        self.trace.events.append((self.time, raised.skill.path, raised.event))
        self._order = None  # the active skills change: a new priority order

    def _solve_weighted(self) -> Any:
        from ..control.stack import SolveResult

        assert self.weighted is not None
        try:
            qdot = self.weighted.solve(self.weighted.weigh(self._levels), self.dt)
        except Exception as err:  # noqa: BLE001 - mink raises when its QP has no solution
            return SolveResult(self._zero.copy(), False, f"mink.solve_ik failed: {err}")
        if not np.all(np.isfinite(qdot)):
            return SolveResult(self._zero.copy(), False, "mink.solve_ik returned NaN")
        return SolveResult(qdot, True, "optimal (weighted)")

    def _fail(self, err: Exception) -> None:
        """A skill's start, step or stop raised mid-run: command zero velocity, stop
        everything that runs (each script still cleans up), end the run with ``error``."""
        cycle = self.cycle
        assert cycle is not None
        self.robot.command(self._zero)
        self.cause = cause_of_fault(self.root, err, self.time)
        if not isinstance(err, WorkbenchError):
            err = WorkbenchError(f"{type(err).__name__}: {err}")
        self.failure = err
        cycle.log.append(f"{self.time:.3f}: {err}")
        self.trace.events.append((self.time, self.root.path, ERROR))
        for skill in reversed(self.root.walk()):
            if skill.active:
                try:
                    skill.stop(cycle)
                except Exception as again:  # noqa: BLE001 - keep stopping the others
                    cycle.log.append(f"{self.time:.3f}: while stopping: {again}")
        self.event = ERROR
        self.done = True

    def refresh(self) -> None:
        """Re-read the parameters (after edits while paused): the spec is made again
        and the skills take its loops and tasks; scripts and monitors keep their state."""
        if self.cycle is None or self.done:
            return
        if self.source is not None:
            self.spec = skill_spec(self.source, self.spec.robot, self.tree)
        self.root.refresh(self.spec, self.cycle)
        self._order = None

    def stop(self) -> None:
        """Stop the running skills now (scripts clean up), command zero velocity."""
        if self.cycle is not None and not self.done:
            self.stopped_in = self.root.active_path()
            self.root.stop(self.cycle)
            self.robot.command(self._zero)
            self.done = True

    def run(self, timeout: float = 30.0,
            until: Callable[[Runner], bool] | None = None) -> RunResult:
        """Cycle until the root skill ends, `until` holds, or `timeout` s of robot time."""
        if self.cycle is None:
            self.start()
        limit = self.time + timeout
        self.paused = False
        while not self.done and self.time < limit - 1e-9:
            self.step()
            if until is not None and until(self):
                self.paused = not self.done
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
        message = self.cause.describe(self.event) if self.cause is not None else None
        status = "ended"
        if self.stopped_in is not None:
            status, message = "stopped", f"stopped after {self.time:.3f} s in {self.stopped_in}"
        elif self.paused:
            status = "paused"
            message = f"paused after {self.time:.3f} s in {self.root.active_path()}"
        elif not self.done:
            status = "timed out"
            message = f"timed out after {self.time:.3f} s in {self.root.active_path()}"
        return RunResult(self.event, self.time, self.cycles, self.wall, self.trace, frames,
                         bodies, max_wrench, message, status,
                         self.cause if status == "ended" else None)


def _pose(value: Any) -> dict[str, list[float]]:
    pos, quat = value
    return {"pos": [float(x) for x in pos], "quat": [float(x) for x in quat]}

