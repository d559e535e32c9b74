"""The control loop (DESIGN §8): one skill tree on one robot, cycle by cycle.

`ControlLoop.step` runs one cycle at the control rate, in seven phases, each
a method of its own (what it reads and what it changes in its docstring):

1. **read** (`_read`): the robot's state (q, q̇, wrench, digital inputs) into
   the cycle -- the controller sees only what `RobotInterface.read` gives,
   never the plant -- and checked (`workbench.execution.safety`): a reading
   refused (not finite, a joint jump, the force limit) or a read that raised ends
   the run at once, as `_fail` does (`_halt`);
2. **evaluate** (`_evaluate`): the frame tree is posed at q; every active
   skill evaluates its kinematic loops and updates its tasks and controllers;
3. **check monitors** (`_check_monitors`): the events the cycle raises
   (`workbench.coordination.interpreter.raised_events`); then, when the
   active skills changed, the tasks' priority order is made again (`_order_tasks`);
4. **solve** (`_solve`): the strict-priority stack (or the weighted solver)
   finds q̇;
5. **command** (`_command`): q̇ goes to the robot -- zero if the solve failed
   or its q̇ would break a joint's velocity or position limit, and then the
   highest-priority active skill raises ``error`` instead of the cycle's other
   events -- and the cycle goes into the trace;
6. **dispatch events** (`_dispatch_events`): the cycle's events are processed
   one after another, each run-to-completion
   (`workbench.coordination.interpreter.process_events`); an event that ends
   the root skill ends the run;
7. **advance** (`_advance`): the robot and the loop's clock move on one period.

An exception of a skill's evaluation or of a monitor (phases 2-3) ends the run
with ``error`` at once (`_fail`: zero velocity, every running skill stopped, no
transition taking the event, the cycle's trace row and event recorded); the cycle
still advances. The run ends when the root skill ends with an event, or at the
timeout (`run`). A fault, an ``error`` end and `stop` set the robot's safe outputs.

``timing`` adds up wall seconds per part of the cycle, as the benchmarks read them:
``robot`` (read and its checks, advance), ``evaluate`` (phase 2), ``coordination``
(phases 3, 5, 6: monitors, priority order, command, trace, events), ``solve`` (4).

A control loop runs a skill's spec (`workbench.spec`), made from a skill parameter
(again in `refresh`, after edits) or elsewhere (`ControlLoop.from_spec`: a worker).

What raised the final event (a monitor, the solver, a script's or skill's
exception) is kept as `RunResult.cause`, with the file:line of its parameter
(`workbench.execution.cause`). The result's ground truth (frames, bodies, peak
wrench) comes from the simulated world (`workbench.sim.world.World`, the
robot's ``world``) when the robot has one.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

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
from .cause import cause_of_event, cause_of_fault, solve_failure
from .collector import collector_frozen
from .result import Cause, RunResult
from .safety import Safety, refused, set_safe_outputs
from .trace import Trace, watches_of

if TYPE_CHECKING:
    from ..control.stack import SolveResult

Observer = Callable[["ControlLoop"], None]


class ControlLoop:
    """Runs a skill parameter on a robot; `step` one cycle, or `run` to the end.

    >>> loop = ControlLoop(lib["my_lin_motion"], lib["robot"], robot, tree)   # doctest: +SKIP
    >>> result = loop.run(timeout=10.0)                                       # doctest: +SKIP

    A `workbench.Session` keeps the loop of its current run as ``session.runner``.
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
        self.trace = Trace(robot=self.spec.robot)
        self.cycle: Cycle | None = None
        self.event: str | None = None
        self.done = False
        self.cycles = 0
        self.time = 0.0
        self.observers: list[Observer] = []
        """Called with the loop after every completed cycle."""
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
        """Wall seconds per part of the cycle (module doc): robot I/O and physics, skill
        evaluation (loops, tasks, controllers), coordination (monitors, events, trace), solve."""
        self._zero = np.zeros(tree.n_joints)
        self._order: list[tuple[Skill, Any]] | None = None
        self._levels: list[list[Any]] = []
        self._path = ""
        self._keyed: list[tuple[str, Any]] = []  # each task of _order, by the trace's name
        self._sampled: list[tuple[str, Any]] = []  # threshold monitors the trace samples
        self.safety = Safety(self.spec.robot, self.dt)

    @classmethod
    def from_spec(cls, spec: SkillSpec, robot: RobotInterface, tree: FrameTree,
                  **options: Any) -> ControlLoop:
        """A loop running a spec made elsewhere (`workbench.spec.skill_spec`), e.g. in
        another process: `tree` is the frame tree of the same robot and scene."""
        return cls(spec, None, robot, tree, **options)

    # ------------------------------------------------------------------ loop
    def start(self) -> None:
        """Read the robot, tare the sensor at the current load, start the root skill."""
        state = self.robot.read()
        self.time = 0.0
        self.cycle = Cycle(time=0.0, dt=self.dt, index=0, state=state, tree=self.tree,
                           robot=self.robot, tare=state.wrench.copy())
        fault = self.safety.start(state, self.root)
        if fault is not None:  # nothing started: nothing to stop
            self._halt(fault, row=False)
            return
        self.tree.update(state.q)
        try:
            self.root.start(self.cycle)
        except Exception as err:  # noqa: BLE001 - a component's bug must not leave the robot moving
            self._fail(err)
        self._order = None

    def step(self) -> str | None:
        """One control cycle, phase by phase (module doc); returns the event the root
        ended with, if it did."""
        if self.cycle is None:
            self.start()
        if self.done:
            return self.event
        clock = _time.perf_counter
        t0 = clock()
        cycle, fault = self._read()
        t1 = clock()
        if fault is not None:
            self._halt(fault)
            self._advance()
            return self.event
        try:
            self._evaluate(cycle)
            t2 = clock()
            raised = self._check_monitors(cycle)
        except Exception as err:  # noqa: BLE001 - a monitor's or script's bug
            self._fail(err, row=True)
            self._advance()
            return self.event
        if self._order is None:  # the active skills changed
            self._order_tasks()
        t3 = clock()
        result = self._solve()
        t4 = clock()
        raised = self._command(cycle, result, raised)
        if raised:
            self._dispatch_events(cycle, raised)
        t5 = clock()
        self._advance()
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

    # ------------------------------------------------------------------ phases
    def _read(self) -> tuple[Cycle, Cause | None]:
        """Phase 1. Reads the robot (`RobotInterface.read`); changes the cycle: its
        state, time and index. Returns it and what is wrong with the reading, if anything."""
        cycle = self.cycle
        assert cycle is not None
        cycle.time = self.time
        cycle.index = self.cycles
        try:
            cycle.state = self.robot.read()
        except Exception as err:  # noqa: BLE001 - a driver's failure must not leave it moving
            return cycle, self.safety.read_failed(err, self.root, self.time, self.cycles)
        return cycle, self.safety.reading(cycle.state, self.root, self.time, self.cycles)

    def _evaluate(self, cycle: Cycle) -> None:
        """Phase 2. Reads the cycle's q; changes the frame tree (posed at q) and the
        active skills (loops evaluated, tasks and controllers updated, scripts stepped)."""
        self.tree.update(cycle.state.q)
        self.root.step(cycle)

    def _check_monitors(self, cycle: Cycle) -> list[Raised]:
        """Phase 3. Reads the active skills' monitors; returns the events they raise
        this cycle, in pre-order. Changes only what the monitors keep between checks
        (a threshold's samples) and each skill's ``raised_by``."""
        return raised_events(self.root, cycle)

    def _order_tasks(self) -> None:
        """End of phase 3, when the active skills changed (an event, a start, a refresh).
        Reads the active skills; changes the priority order of their tasks, the solver's
        levels and what the trace records: the active path, each task's name (its
        parameter path), the monitors with thresholds."""
        self._order = self.root.task_order()
        self._levels = [[task] for _skill, task in self._order]
        self._path = self.root.active_path()
        if self.record:
            self._keyed = [(_task_key(skill, task), task) for skill, task in self._order]
            self._sampled = []
            for skill in self.root.walk():
                if skill.active:
                    found, sampled = watches_of(skill)
                    self.trace.watch(found)
                    self._sampled.extend(sampled)

    def _solve(self) -> SolveResult:
        """Phase 4. Reads the tasks' levels (updated in phase 2); returns q̇ and the
        solve's status. Changes nothing but the solver's own state."""
        if self.weighted is None:
            return self.stack.solve(self._levels, self.dt, update=False)
        return self._solve_weighted()

    def _command(self, cycle: Cycle, result: SolveResult,
                 raised: list[Raised]) -> list[Raised]:
        """Phase 5. Reads the solve's result; changes the robot's command (q̇, or zero
        when the solve failed), ``last_result`` and the trace (one row: active path, q,
        q̇, tared wrench, the tasks' errors, the solve). Returns the events to dispatch:
        the raised ones, or, after a failed solve, only ``error`` from the
        highest-priority active skill (logged in the cycle)."""
        order = self._order or []  # made in phase 3
        qdot = result.qdot
        breach = self.safety.command(qdot, cycle.state.q) if result.ok else None
        if breach is not None:  # not sent: a failed solve, the reason its status
            result = refused(self._zero, breach)
        if not result.ok:
            result.status = solve_failure(order, result.status, self.cycles, self.time)
            qdot = self._zero
            culprit = order[0][0] if order else self.root
            raised = [Raised.by(culprit, ERROR, origin=result)]  # instead of any other event
            cycle.log.append(f"{self.time:.3f}: {culprit.path}: {result.status}")
        self.robot.command(qdot)
        self.last_result = result
        if self.record:  # each task's errors apart (a task's errors are new each cycle)
            errors: dict[str, dict[str, float]] = {}
            for key, task in self._keyed:  # plain loops: cheaper than comprehensions here
                errors[key] = task.errors
            measured: dict[str, float] = {}
            for path, monitor in self._sampled:
                measured[path] = monitor.measured(cycle)
            self.trace.append(self.time, self._path, cycle.state.q, qdot, cycle.wrench,
                              errors, result, measured)
        return raised

    def _dispatch_events(self, cycle: Cycle, raised: list[Raised]) -> None:
        """Phase 6. Reads the cycle's events; changes the active skills (stopped,
        started: run-to-completion, stale events dropped), the trace's events and the
        priority order. An event that ends the root ends the run: zero velocity, the
        final ``event`` and its ``cause``. A skill failing to start or stop ends it
        with ``error`` (`_fail`)."""
        try:
            final = process_events(self.root, raised, cycle, self._record_event)
        except Exception as err:  # noqa: BLE001 - a skill failed to start or stop
            self._fail(err)
            return
        if final is not None:
            assert self._last_raised is not None
            self.cause = cause_of_event(self._last_raised, self.time)
            self.robot.command(self._zero)
            if final == ERROR:  # a failed solve or a skill's error ended the run
                set_safe_outputs(self.robot, self.spec.robot, cycle, self.time)
            self.event = final
            self.done = True

    def _advance(self) -> None:
        """Phase 7. Changes the robot (`wait_cycle`: one period of physics, paced if
        asked), the cycle count and the loop's clock."""
        self.robot.wait_cycle()
        self.cycles += 1
        self.time += self.dt

    def _record_event(self, raised: Raised) -> None:
        self._last_raised = raised
        self.trace.events.append((self.time, raised.skill.path, raised.event))
        self._order = None  # the active skills change: a new priority order

    def _solve_weighted(self) -> SolveResult:
        from ..control.stack import SolveResult

        assert self.weighted is not None
        try:
            qdot = self.weighted.solve(self.weighted.weigh(self._levels), self.dt)
        except Exception as err:  # noqa: BLE001 - mink raises when its QP has no solution
            return refused(self._zero, f"mink.solve_ik failed: {err}")
        if not np.all(np.isfinite(qdot)):
            return refused(self._zero, "mink.solve_ik returned NaN")
        return SolveResult(qdot, True, "optimal (weighted)")

    def _fail(self, err: Exception, row: bool = False) -> None:
        """A skill's start, step or stop raised mid-run: `_halt` with ``error`` and the
        culprit (`cause_of_fault`); `row`: the cycle has no trace row yet."""
        cause = cause_of_fault(self.root, err, self.time)
        if not isinstance(err, WorkbenchError):
            err = WorkbenchError(f"{type(err).__name__}: {err}")
        self._halt(cause, err, row=row)

    def _halt(self, cause: Cause, err: WorkbenchError | None = None, row: bool = True) -> None:
        """End the run now with `cause`'s event: command zero velocity, stop everything
        that runs (each script still cleans up), record the event (and, with `row`, the
        cycle's trace row: zero q̇, a failed solve saying why)."""
        cycle = self.cycle
        assert cycle is not None
        self.robot.command(self._zero)
        self.cause = cause
        text = cause.describe()
        self.failure = err or WorkbenchError(text)
        cycle.log.append(f"{self.time:.3f}: {self.failure}")
        if row and self.record:
            self.trace.append(self.time, self.root.active_path(), cycle.state.q, self._zero,
                              cycle.wrench, {}, refused(self._zero, f"not solved: {text}"))
        self.trace.events.append((self.time, self.root.path, cause.event))
        for skill in reversed(self.root.walk()):
            if skill.active:
                try:
                    skill.stop(cycle)
                except Exception as again:  # noqa: BLE001 - keep stopping the others
                    cycle.log.append(f"{self.time:.3f}: while stopping: {again}")
        set_safe_outputs(self.robot, self.spec.robot, cycle, self.time)
        self.event = cause.event
        self.done = True

    # ------------------------------------------------------------------ control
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
            set_safe_outputs(self.robot, self.spec.robot, self.cycle, self.time)
            self.done = True

    def run(self, timeout: float = 30.0,
            until: Callable[[ControlLoop], bool] | None = None) -> RunResult:
        """Cycle until the root skill ends, `until` holds, or `timeout` s of robot time."""
        if self.cycle is None:
            self.start()
        limit = self.time + timeout
        self.paused = False
        with collector_frozen():
            while not self.done and self.time < limit - 1e-9:
                self.step()
                if until is not None and until(self):
                    self.paused = not self.done
                    break
        return self.result()

    def result(self) -> RunResult:
        """What ran so far: the final event and its cause, or why it has none (paused,
        stopped, timed out); durations, the trace, the world's ground truth."""
        frames: dict[str, Any] = {}
        bodies: dict[str, Any] = {}
        max_wrench: dict[str, float] = {}
        world = getattr(self.robot, "world", None)  # a simulated robot's World
        if world is not None:
            frames = {k: _pose(v) for k, v in world.truth_frames().items()}
            bodies = {k: _pose(v) for k, v in world.truth_bodies().items()}
            max_wrench = dict(world.max_wrench)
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


def _task_key(skill: Skill, task: Any) -> str:
    """A task's name in the trace: its parameter path."""
    for built, spec in zip(skill.tasks, skill.spec.tasks, strict=False):
        if built is task:
            return spec.path
    return f"{skill.path}.tasks.{task.name}"


def _pose(value: Any) -> dict[str, list[float]]:
    pos, quat = value
    return {"pos": [float(x) for x in pos], "quat": [float(x) for x in quat]}
