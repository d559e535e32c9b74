"""A skill as a state of a hierarchical statechart (DESIGN §7).

Lifecycle: ``start`` (scripts start, kinematic loops are attached to the
frames as they are now, monitors reset) → ``step`` each cycle (loops
evaluated, tasks updated) → ``stop`` (scripts stop, e.g. temporary frames
removed). Which events a cycle raises and how they are processed is
`workbench.coordination.interpreter`'s (its docstring states the rules).

A skill is built once per run from its spec (`SkillSpec`, made and checked
from the parameters by `workbench.spec.skill_spec`): its loops, tasks,
monitors and scripts are built here, from the spec alone, and kept for the
run; `refresh` takes the loops and tasks of a new spec (after an edit).

Rules this module decides where DESIGN is silent (each pinned by a test):

- A skill's tasks come before its sub-skills' tasks in the priority order.
- A plain ``skill`` may not hold sub-skills: compose with ``sequence_skill``,
  ``concurrency_skill`` or ``statechart_skill`` (`holds_sub_skills`).
- Everything that can be checked before a run is checked when the spec is
  built (frames, coordinates, controller parameters, transitions, each
  component against its skill), so a bad parameter is a `WorkbenchError` at
  its file:line, never a failure in the loop.
"""

from __future__ import annotations

from collections.abc import Container
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ..control.bound_task import BoundTask
from ..control.task import Task, TaskSpec, update_tasks
from ..instantiate import Implementation
from ..kinematics.loop import KinematicLoop, LoopSpec

if TYPE_CHECKING:
    from ..kinematics import FrameTree
    from ..model import Parameter
    from ..robot import RobotDescription
    from .cycle import Cycle


# -- the spec: a skill tree as plain values ------------------------------------

@dataclass(frozen=True)
class ComponentSpec:
    """A monitor or script: its class and the (checked) arguments of its constructor."""

    implementation: Implementation
    arguments: dict[str, Any]
    frames: tuple[str, ...]
    """Temporary frames it makes when its skill starts (scripts)."""
    path: str
    where: str | None
    name: str
    """Its id, or its prototype when it has none (as messages name it)."""

    def build(self, skill: Skill) -> Any:
        """The component, bound to the skill it serves."""
        component = self.implementation.load()(**self.arguments)
        component.path, component.where, component.name = self.path, self.where, self.name
        bind = getattr(component, "bind", None)
        if bind is not None:
            bind(skill)
        return component


@dataclass(frozen=True)
class TransitionSpec:
    """``transition``: on `event` of state `source`, go to `target` or end with `outcome`."""

    source: str | None
    event: str
    target: str | None
    outcome: str | None
    path: str
    where: str | None


@dataclass(frozen=True)
class SkillSpec:
    """A skill and its sub-skills as checked values: what a run, a worker process or a
    viewer receives (picklable). Built by `workbench.spec.skill_spec`."""

    implementation: Implementation
    id: str | None
    label: str
    path: str
    where: str | None
    robot: RobotDescription
    loops: tuple[LoopSpec, ...] = ()
    coordinates: tuple[str, ...] = ()
    """The feature coordinates of all its loops, in order."""
    tasks: tuple[TaskSpec, ...] = ()
    scripts: tuple[ComponentSpec, ...] = ()
    monitors: tuple[ComponentSpec, ...] = ()
    children: tuple[SkillSpec, ...] = ()
    transitions: tuple[TransitionSpec, ...] = ()
    """Its ``transitions`` list as given."""
    table: tuple[TransitionSpec, ...] = ()
    """A statechart's: the transitions it takes, one per (state, event), ``source`` set."""
    initial: str | None = None
    initial_where: str | None = None

    def made_frames(self) -> dict[str, str]:
        """Temporary frames the scripts of this skill and its sub-skills make: name → skill."""
        out = {f: self.path for s in self.scripts for f in s.frames}
        for child in self.children:
            out.update(child.made_frames())
        return out


@dataclass
class SkillScope:
    """A skill while its spec is built: what its components check themselves against
    (`workbench.components.base.Component.specify`)."""

    param: Parameter
    path: str
    coordinates: tuple[str, ...]
    tasks: tuple[TaskSpec, ...]
    loops: tuple[LoopSpec, ...]
    frames: Container[str] = field(repr=False)
    """The frame names known there (the tree's, and those its scripts will make)."""


# -- the runtime skill -----------------------------------------------------------

@dataclass
class BuildContext:
    """What building a skill tree from its spec needs: the frame tree and the robot."""

    tree: FrameTree
    robot: RobotDescription


def build_skill(spec: SkillSpec, build: BuildContext, parent: Skill | None = None) -> Skill:
    """The runtime skill (and its sub-skills) of a checked spec."""
    return spec.implementation.load()(spec, build, parent)


class Skill:
    """A skill: kinematic loops, tasks, monitors, scripts; a state of the statechart."""

    holds_sub_skills: ClassVar[bool] = False
    """Whether its ``skills`` list may hold sub-skills (the composite skills)."""

    def __init__(self, spec: SkillSpec, build: BuildContext, parent: Skill | None = None) -> None:
        self.spec = spec
        self.build = build
        self.parent = parent
        self.id = spec.id
        self.label = spec.label
        self.path = spec.path
        self.active = False
        self.starts = 0  # how often it started: an event of an earlier start is stale
        self.started_at = 0.0
        self.sensor_frame = build.robot.sensor_site
        self.values = np.zeros(0)
        self.jacobian = np.zeros((0, build.tree.n_joints))
        self._wrench: np.ndarray | None = None
        self._cycle: Cycle | None = None
        self.errors: dict[str, float] = {}
        self.raised_by: Any = None
        """The monitor behind the event `raised` returned last (for `RunResult.cause`)."""
        self._take(spec)
        self.scripts = [s.build(self) for s in spec.scripts]
        self.monitors = [m.build(self) for m in spec.monitors]
        self.children: list[Skill] = [build_skill(c, build, self) for c in spec.children]

    def _take(self, spec: SkillSpec) -> None:
        """Loops and tasks of the spec, built once (frames attached at each start)."""
        tree = self.build.tree
        self.spec = spec
        self.loops = [KinematicLoop.from_spec(loop, tree) for loop in spec.loops]
        self.coordinate_names: tuple[str, ...] = spec.coordinates
        self.tasks: list[Task] = [Task.from_spec(t, self.loops[0]) for t in spec.tasks]
        # the order the skill's errors are merged in, later ones winning: a coordinate's
        # error is its last equality task's, a bound's only where no equality task
        # constrains it (inside its interval a bound reads zero: after a tracking task on
        # the same coordinate, it would end the motion at once)
        self._error_order = ([t for t in self.tasks if isinstance(t, BoundTask)]
                             + [t for t in self.tasks if not isinstance(t, BoundTask)])
        # the usual skill: one task, over the first loop, not force controlled (no wrench)
        lone = self.tasks[0] if len(self.tasks) == 1 else None
        self._lone = (lone if lone is not None and lone.loop is self.loops[0]
                      and not lone.needs_wrench else None)

    # ------------------------------------------------------------ lifecycle
    def start(self, cycle: Cycle) -> None:
        """Scripts start, loops are attached to the current frames, monitors reset."""
        self.active = True
        self.starts += 1
        self.started_at = cycle.time
        for s in self.scripts:
            s.start(cycle)
        for loop in self.loops:
            loop.attach()
        self.evaluate(cycle)
        for m in self.monitors:
            m.start(cycle)

    def evaluate(self, cycle: Cycle) -> None:
        """Feature coordinates, Jacobian and wrench of this cycle; tasks updated."""
        loops = self.loops
        if not loops:
            return
        first = loops[0].evaluate()
        if len(loops) == 1:  # the usual skill: no list of states to make
            self.values, self.jacobian = first.values, first.jacobian
        else:
            states = [first] + [loop.evaluate() for loop in loops[1:]]
            self.values = np.concatenate([s.values for s in states])
            self.jacobian = np.vstack([s.jacobian for s in states])
        self._wrench, self._cycle = None, cycle
        tasks = self.tasks
        lone = self._lone
        if lone is not None:  # what update_tasks does for it, without its bookkeeping
            lone.update(first, cycle.dt)
        else:
            update_tasks(tasks, cycle.dt, self._task_wrench, {id(loops[0]): first})
        if len(tasks) == 1:  # a copy: a monitor may keep or change the skill's errors
            self.errors = dict(tasks[0].errors)
        else:
            errors: dict[str, float] = {}
            for task in self._error_order:
                errors.update(task.errors)
            self.errors = errors

    def _task_wrench(self, task: Task) -> np.ndarray | None:
        return self.wrench  # every task of a skill is over its first loop

    @property
    def wrench(self) -> np.ndarray | None:
        """The tared sensor wrench at the feature frame of the first loop (this cycle)."""
        if self._wrench is None and self.loops and self._cycle is not None:
            self._wrench = self.loops[0].wrench(self.sensor_frame, self._cycle.wrench)
        return self._wrench

    def step(self, cycle: Cycle) -> None:
        """One cycle: this skill and its active sub-skills are evaluated."""
        self.evaluate(cycle)
        for s in self.scripts:
            s.step(cycle)
        for child in self.active_children():
            child.step(cycle)

    def raised(self, cycle: Cycle) -> str | None:
        """The event this skill raises in this cycle: its first monitor whose
        condition holds, or None."""
        for m in self.monitors:
            event = m.check(cycle)
            if event is not None:
                self.raised_by = m
                return event
        return None

    def stop(self, cycle: Cycle) -> None:
        """Active sub-skills stop, then monitors and scripts (in reverse order)."""
        for child in self.active_children():
            child.stop(cycle)
        for m in reversed(self.monitors):
            m.stop(cycle)
        for s in reversed(self.scripts):
            s.stop(cycle)
        self.active = False

    def refresh(self, spec: SkillSpec, cycle: Cycle) -> None:
        """Take the loops and tasks of `spec` -- this skill's, re-read from the
        parameters after an edit -- and so do the sub-skills; scripts and monitors
        keep their state. A running skill is evaluated at once."""
        self._take(spec)
        if self.active:
            for loop in self.loops:
                loop.attach()
            self.evaluate(cycle)
        for child, new in zip(self.children, spec.children, strict=False):
            child.refresh(new, cycle)

    # --------------------------------------------------------- composition
    @classmethod
    def check_spec(cls, spec: SkillSpec) -> SkillSpec:
        """When the spec is built, after its sub-skills: check (and complete) what
        this kind of skill requires of its composition."""
        return spec

    def active_children(self) -> list[Skill]:
        return []

    def on_child_event(self, child: Skill, event: str, cycle: Cycle) -> str | None:
        """A sub-skill ended with `event`: handle it (None) or end this skill with an event."""
        return event

    def task_order(self) -> list[tuple[Skill, Any]]:
        """Active tasks in strict priority order: own first, then sub-skills' depth-first."""
        if not self.active:
            return []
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
