"""A skill as a state of a hierarchical statechart (DESIGN §7).

Lifecycle: ``start`` (scripts start, kinematic loops and tasks are built,
monitors reset) → ``step`` each cycle (loops evaluated, tasks updated) →
``stop`` (scripts stop, e.g. temporary frames removed). Monitors raise
events; the run processes a cycle's events one after another, each
run-to-completion, at the end of that cycle (`dispatch`).

Rules this module decides where DESIGN is silent (each pinned by a test):

- Monitors are checked in pre-order: a skill's own monitors before those of
  its active sub-skills, sub-skills in their order (a skill raises at most one
  event a cycle: its first monitor whose condition holds). The cycle's events
  are then processed one after another, each run-to-completion; an event
  whose skill was stopped (or restarted) by an earlier one is dropped.
- A skill's tasks come before its sub-skills' tasks in the priority order.
- An undefined monitor ``event`` is ``succeeded``.
- A plain ``skill`` may not hold sub-skills: compose with ``sequence_skill``,
  ``concurrency_skill`` or ``statechart_skill``.
- Everything that can be checked before a run is checked when the skill is
  built (frames, coordinates, controller parameters, transitions), so a bad
  parameter is a `WorkbenchError` at its file:line, never a failure in the loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from ..errors import WorkbenchError
from ..instantiate import implementation_class, instantiate
from ..kinematics.from_parameters import loop_from_parameters
from ..kinematics.loop import KinematicLoop

if TYPE_CHECKING:
    from ..kinematics import FrameTree
    from ..model import Parameter
    from .cycle import Cycle


@dataclass
class BuildContext:
    """What building a skill tree needs: the frame tree and the robot descriptor."""

    tree: FrameTree
    robot: Parameter
    sensor_frame: str = ""
    base_link: str = ""

    def __post_init__(self) -> None:
        # read once: the loop must not walk the parameter model every cycle
        self.sensor_frame = str(self.robot["sensor"]["site"].value)
        self.base_link = str(self.robot["base_link"].value)


def build_skill(param: Parameter, build: BuildContext, parent: Skill | None = None) -> Skill:
    """The runtime skill a skill parameter describes (its class from meta.implementation)."""
    klass = implementation_class(param)
    if klass is None or not issubclass(klass, Skill):
        raise WorkbenchError(f"{param.path} ({param.prototype}) is not a skill", param.where)
    return klass(param, build, parent)


class Skill:
    """A skill: kinematic loops, tasks, monitors, scripts; a state of the statechart."""

    def __init__(self, param: Parameter, build: BuildContext, parent: Skill | None = None) -> None:
        self.param = param
        self.build = build
        self.parent = parent
        self.label = param.id or f"{param.prototype}"
        self.path = param.path
        self.scripts = [self._component(p) for p in param["scripts"]]
        self.monitors = [self._component(p) for p in param["monitors"]]
        self.loop_params = [p for p in param["kinematic_elements"]
                            if "feature_chains" in p and "robot_chains" in p]
        self.task_params = list(param["tasks"])
        self.active = False
        self.starts = 0  # how often it started: an event of an earlier run is stale
        self.started_at = 0.0
        self.loops: list[KinematicLoop] = []
        self.tasks: list[Any] = []
        self.coordinate_names: tuple[str, ...] = ()
        self.values = np.zeros(0)
        self.jacobian = np.zeros((0, build.tree.n_joints))
        self._wrench: np.ndarray | None = None
        self._cycle: Cycle | None = None
        self.errors: dict[str, float] = {}
        self.children: list[Skill] = []
        self.raised_by: Any = None  # the monitor behind its latest event (for RunResult.cause)
        self._check()

    @classmethod
    def from_parameter(cls, param: Parameter, build: BuildContext,
                       parent: Skill | None = None) -> Skill:
        return cls(param, build, parent)

    # ------------------------------------------------------------- building
    def _component(self, param: Parameter) -> Any:
        obj = instantiate(param)
        obj.param = param
        return obj

    def _build_children(self) -> list[Skill]:
        subs = list(self.param["skills"])
        if subs:
            raise WorkbenchError(
                f"{self.path} is a plain skill with sub-skills: use sequence_skill, "
                "concurrency_skill or statechart_skill", self.param.where)
        return []

    def _check(self) -> None:
        """Build the sub-skills, then loops and tasks once, with the frames this skill's
        scripts will make standing in (its sub-skills start after them, so they may use
        them too); bind the components."""
        tree = self.build.tree
        placeholders = [f for s in self.scripts for f in s.frames() if f not in tree]
        for name in placeholders:
            tree.add_frame(name, self.build.base_link, pin.SE3.Identity())
        try:
            self.children = self._build_children()
            self._make_loops_and_tasks()
            for c in self.scripts + self.monitors:
                c.bind(self)
        finally:
            for name in reversed(placeholders):
                tree.remove_frame(name)
            self.loops, self.tasks = [], []

    def made_frames(self) -> dict[str, str]:
        """Temporary frames the scripts of this skill and its sub-skills make: name → skill."""
        out = {f: self.path for s in self.scripts for f in s.frames()}
        for child in self.children:
            out.update(child.made_frames())
        return out

    def _make_loops_and_tasks(self) -> None:
        from ..control.task import Task

        tree = self.build.tree
        self.loops = [loop_from_parameters(tree, p) for p in self.loop_params]
        names: list[str] = []
        for loop in self.loops:
            for n in loop.coordinates:
                if n in names:
                    raise WorkbenchError(f"{self.path}: coordinate '{n}' is provided by two "
                                         "kinematic loops", self.param.where)
                names.append(n)
        self.coordinate_names = tuple(names)
        if self.task_params and not self.loops:
            raise WorkbenchError(f"{self.path} has tasks but no kinematic loop",
                                 self.param.where)
        self.tasks = [Task.from_parameter(p, skill=self.param, loop=self.loops[0])
                      for p in self.task_params]

    # ------------------------------------------------------------ lifecycle
    def start(self, cycle: Cycle) -> None:
        """Scripts start, loops and tasks are built on the current frames, monitors reset."""
        self.active = True
        self.starts += 1
        self.started_at = cycle.time
        cycle.skill = self
        for s in self.scripts:
            s.start(cycle)
        self._make_loops_and_tasks()
        self.evaluate(cycle)
        for m in self.monitors:
            m.start(cycle)

    def evaluate(self, cycle: Cycle) -> None:
        """Feature coordinates, Jacobian and wrench of this cycle; tasks updated."""
        if not self.loops:
            return
        states = [loop.evaluate() for loop in self.loops]
        first = states[0]
        if len(states) == 1:
            self.values, self.jacobian = first.values, first.jacobian
        else:
            self.values = np.concatenate([s.values for s in states])
            self.jacobian = np.vstack([s.jacobian for s in states])
        self._wrench, self._cycle = None, cycle
        self.errors = {}
        for task in self.tasks:
            task.update(first, cycle.dt, self.wrench if task.needs_wrench else None)
            self.errors.update(task.errors)

    @property
    def wrench(self) -> np.ndarray | None:
        """The tared sensor wrench at the feature frame of the first loop (this cycle)."""
        if self._wrench is None and self.loops and self._cycle is not None:
            self._wrench = self.loops[0].wrench(self.build.sensor_frame, self._cycle.wrench)
        return self._wrench

    def step(self, cycle: Cycle) -> None:
        """One cycle: this skill and its active sub-skills are evaluated."""
        cycle.skill = self
        self.evaluate(cycle)
        for s in self.scripts:
            s.step(cycle)
        for child in self.active_children():
            child.step(cycle)

    def check(self, cycle: Cycle) -> list[tuple[Skill, str]]:
        """The events raised in this cycle, in pre-order: this skill's (its first
        monitor whose condition holds), then its active sub-skills'."""
        cycle.skill = self
        found: list[tuple[Skill, str]] = []
        for m in self.monitors:
            event = m.check(cycle)
            if event is not None:
                found.append((self, event))
                self.raised_by = m
                break
        for child in self.active_children():
            found.extend(child.check(cycle))
        return found

    def stop(self, cycle: Cycle) -> None:
        """Active sub-skills stop, then monitors and scripts (in reverse order)."""
        for child in self.active_children():
            child.stop(cycle)
        cycle.skill = self
        for m in reversed(self.monitors):
            m.stop(cycle)
        for s in reversed(self.scripts):
            s.stop(cycle)
        self.active = False
        self.loops, self.tasks = [], []

    # --------------------------------------------------------- composition
    def active_children(self) -> list[Skill]:
        return []

    def on_child_event(self, child: Skill, event: str, cycle: Cycle) -> str | None:
        """A sub-skill ended with `event`: handle it (None) or end this skill with an event."""
        return event

    def task_order(self) -> list[tuple[Skill, Any]]:
        """Active tasks in strict priority order: own first, then sub-skills' depth-first."""
        out = [(self, t) for t in self.tasks]
        for child in self.active_children():
            out.extend(child.task_order())
        return out

    def active_path(self) -> str:
        """``my_approach/above``: the active skills from here down (``|`` between parallel)."""
        kids = self.active_children()
        if not kids:
            return self.label
        inner = " | ".join(k.active_path() for k in kids)
        return f"{self.label}/{inner}" if len(kids) == 1 else f"{self.label}/({inner})"

    def walk(self) -> list[Skill]:
        out: list[Skill] = [self]
        for c in self.children:
            out.extend(c.walk())
        return out

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.path}>"


def dispatch(source: Skill, event: str, cycle: Cycle) -> str | None:
    """Process one event run-to-completion: up from the skill that raised it.

    Returns the event the root skill ends with, or None when some skill
    handled it (a sequence went on, a statechart took a transition).
    """
    child, parent = source, source.parent
    while parent is not None:
        result = parent.on_child_event(child, event, cycle)
        if result is None:
            return None
        event = result
        child, parent = parent, parent.parent
    return event
