"""iTaSC tasks: constraints on coordinates, with a controller per coordinate group.

A `Task` (the paper's ``task``: ``coordinates``, ``desired``,
``controller_assignments``) constrains some of the feature coordinates of a
skill's `KinematicLoop` (or joint coordinates, `workbench.control.joint_task`).
Each cycle, given the loop's `LoopState` (and, for force control, the wrench
at the loop's feature frame), `update` produces

- ``jacobian`` (k x n_joints): the selected rows of d(chi)/dq;
- ``velocity`` (k,): the desired coordinate velocities, from the controllers;
- ``errors``: ``{coordinate: desired - actual}``. Angles (roll, pitch, yaw,
  theta, azimuth, elevation) are wrapped to [-pi, pi]; joint coordinates are
  not (a joint's range may exceed 2 pi). A force-controlled coordinate's error
  is desired - measured force (N, Nm). Monitors (``control_error_monitor``)
  read this dictionary.

The solver (`workbench.control.stack.Stack`) asks for ``J q̇ = velocity``.

From the parameter model: `workbench.spec.tasks` reads a ``task``
parameter by the paper's conventions (`workbench.model.conventions`) into a
`TaskSpec` -- undefined ``coordinates`` means all feature coordinates,
undefined ``desired`` zeros, a ``desired`` list as long as all coordinates
is indexed by name; each ``controller_assignment`` gives its controller the
task's coordinates among its own ``coordinates`` (undefined: all of the
task's) -- and checks it there, at the file:line of the element concerned.
`Task.from_spec` builds the task of a checked spec without checking again;
`Task(...)` (Python) checks its arguments.

Tasks are updated on one path, `update_tasks`: a skill's evaluation each
cycle and `Stack.update` both call it (a skill whose one task is over its first
loop and not force controlled calls that task's `update` with the loop's state,
which is all `update_tasks` does for it).

mink's conventions. `Task` is a `mink.Task`: ``compute_jacobian(configuration)``
is ``jacobian`` with one column per degree of freedom of mink's model (zero
for the gripper's), and ``compute_error(configuration)`` is
``-dt * velocity`` -- mink's first-order task dynamics ``J Δq = -gain e``
(gain 1) then ask for exactly ``J q̇ = velocity``, so `mink.solve_ik` runs the
same tasks weighted (`workbench.control.weighted`). Both read the values of
the last `update`; the configuration argument is not read again.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import mink
import numpy as np

from ..errors import WorkbenchError
from ..kinematics.indices import contiguous
from ..kinematics.loop import LoopState
from .controllers import Controller, ControllerSpec
from .controllers.force import wrench_component

ANGLES = frozenset({"roll", "pitch", "yaw", "theta", "azimuth", "elevation"})
"""Coordinates whose errors are wrapped to [-pi, pi]."""


_PI, _TWO_PI = math.pi, 2.0 * math.pi  # np.pi and 2.0 * np.pi, as Python floats


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angles mapped to [-pi, pi)."""
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


@dataclass(frozen=True)
class TaskSpec:
    """A task as a skill's spec holds it, checked (`workbench.spec.tasks`)."""

    name: str
    path: str
    where: str | None
    coordinates: tuple[str, ...]
    desired: tuple[float, ...]
    """In the order of `coordinates` (forces for force-controlled ones)."""
    controllers: tuple[ControllerSpec, ...]
    """Each with the task coordinates it is assigned, together covering each once."""


class Task(mink.Task):
    """Constrains `coordinates` of a loop to `desired` values through controllers.

    Args:
        loop: where the coordinates come from: anything with ``coordinates``
            (names) and ``evaluate() -> LoopState`` (a `KinematicLoop`).
        coordinates: the constrained coordinates, among ``loop.coordinates``.
        desired: their desired values (by name, or in the order of
            `coordinates`); forces for force-controlled coordinates.
        controllers: ``(coordinates, controller)`` pairs covering every
            coordinate exactly once.
        name, where: for messages and the priority-stack report.
        nv: columns of `compute_jacobian` (mink's model ``nv``); ``dofs`` the
            columns the arm joints occupy there (default: the first ones).
    """

    def __init__(self, loop: Any, coordinates: Sequence[str],
                 desired: Mapping[str, float] | Sequence[float] | None,
                 controllers: Sequence[tuple[Sequence[str], Controller]], *,
                 name: str | None = None, where: str | None = None,
                 nv: int | None = None, dofs: Sequence[int] | slice | None = None) -> None:
        name = name or "task"
        coordinates = tuple(coordinates)
        known = tuple(loop.coordinates)
        missing = [c for c in coordinates if c not in known]
        if missing:
            raise WorkbenchError(f"task '{name}': unknown coordinate '{missing[0]}' "
                                 f"(the loop gives {', '.join(known)})", where)
        if len(set(coordinates)) != len(coordinates):
            raise WorkbenchError(f"task '{name}': a coordinate is listed twice", where)
        owner: set[str] = set()
        for names, _controller in controllers:
            for c in names:
                if c not in coordinates:
                    continue
                if c in owner:
                    raise WorkbenchError(f"task '{name}': coordinate '{c}' has two "
                                         "controllers", where)
                owner.add(c)
        uncovered = [c for c in coordinates if c not in owner]
        if uncovered:
            raise WorkbenchError(f"task '{name}': coordinate '{uncovered[0]}' has no "
                                 "controller (no controller_assignment lists it)", where)
        for names, controller in controllers:  # as a spec's are (ControllerSpec.build)
            controller.bind(tuple(c for c in names if c in coordinates), where)
        self._setup(loop, coordinates, desired, controllers, name, where, nv, dofs)

    @classmethod
    def from_spec(cls, spec: TaskSpec, loop: Any, *, nv: int | None = None,
                  dofs: Sequence[int] | slice | None = None) -> Task:
        """The task of a checked spec over `loop` (whose coordinates the spec names)."""
        build = getattr(spec, "build", None)
        if build is not None:  # a variant's spec builds its own task (a BoundTaskSpec)
            return build(loop, nv=nv, dofs=dofs)
        task = cls.__new__(cls)
        controllers = [(c.coordinates, c.build()) for c in spec.controllers]
        task._setup(loop, spec.coordinates, spec.desired, controllers, spec.name, spec.where,
                    nv, dofs)
        return task

    def _setup(self, loop: Any, coordinates: tuple[str, ...],
               desired: Mapping[str, float] | Sequence[float] | None,
               controllers: Sequence[tuple[Sequence[str], Controller]], name: str,
               where: str | None, nv: int | None, dofs: Sequence[int] | slice | None) -> None:
        self.loop = loop
        self.name = name
        self.level_name = (name,)
        """The names of a level of this task alone (made once: the stack's report reads it)."""
        self.where = where
        self.coordinates: tuple[str, ...] = coordinates
        k = len(coordinates)
        super().__init__(cost=np.ones(k), gain=1.0)
        known = tuple(loop.coordinates)
        self.index = contiguous([known.index(c) for c in coordinates])
        # the task takes every row of the loop in its order: `update` reads them as they are
        self._whole = isinstance(self.index, slice) and self.index == slice(0, len(known))
        self.desired = np.zeros(k)
        self.set_desired(desired)
        self._groups: list[tuple[slice | np.ndarray, Controller]] = []
        for names, controller in controllers:
            rows = [coordinates.index(c) for c in names if c in coordinates]
            if rows:
                self._groups.append((contiguous(sorted(rows)), controller))
        force_rows = [i for rows, c in self._groups if c.quantity == "force"
                      for i in np.arange(k)[rows].tolist()]
        self._force_rows = np.array(sorted(force_rows), dtype=int)
        self._force_components = np.array(
            [wrench_component(coordinates[i]) for i in self._force_rows], dtype=int)
        self.needs_wrench = bool(force_rows)
        self._forced = bool(force_rows)  # `update`'s own (needs_wrench is public)
        self._positions = len(force_rows) < k  # rows not force controlled: desired - actual
        self._angles = contiguous([i for i, c in enumerate(coordinates)
                                   if c.rsplit(".", 1)[-1] in ANGLES
                                   and i not in set(force_rows)])
        self.jacobian = np.zeros((k, 0))
        """d(coordinates)/dq at the last update (k x n_joints)."""
        self.velocity = np.zeros(k)
        """Desired coordinate velocities at the last update."""
        self.error = np.zeros(k)
        """desired - actual (or force error) at the last update, as an array."""
        # per cycle: views of error and velocity made once (consecutive rows: a slice)
        self._wrapped: np.ndarray | None = None  # the angle errors, wrapped in place
        if isinstance(self._angles, slice):
            self._wrapped = self.error[self._angles]
        self._force: tuple[np.ndarray, np.ndarray, slice] | None = None  # consecutive
        rows, components = contiguous(self._force_rows), contiguous(self._force_components)
        if force_rows and isinstance(rows, slice) and isinstance(components, slice):
            self._force = (self.error[rows], self.desired[rows], components)
        self._calls = [(controller.velocity, self.error[rows], self.velocity[rows])
                       for rows, controller in self._groups if isinstance(rows, slice)]
        self._scattered = [(rows, controller) for rows, controller in self._groups
                           if not isinstance(rows, slice)]
        joined = _joined(self._groups, k)
        if joined is not None:  # controllers of one class as one call over all the rows
            self._calls, self._scattered = [(joined, self.error, self.velocity)], []
        self._errors: dict[str, float] | None = dict.fromkeys(coordinates, 0.0)
        self.dt = 0.0
        self._nv = nv
        if dofs is None and hasattr(loop, "tree"):
            dofs = loop.tree.dof_index
        self._dofs = dofs
        self._jac_nv: np.ndarray | None = None

    # -- every cycle -----------------------------------------------------------

    def set_desired(self, desired: Mapping[str, float] | Sequence[float] | None) -> None:
        """New desired values (by name, in order, or None: zeros)."""
        if desired is None:
            self.desired[:] = 0.0
        elif isinstance(desired, Mapping):
            for i, c in enumerate(self.coordinates):
                self.desired[i] = float(desired.get(c, 0.0))
        else:
            values = np.asarray(desired, dtype=float)
            if values.shape != self.desired.shape:
                raise WorkbenchError(f"task '{self.name}': {values.size} desired values for "
                                     f"{self.desired.size} coordinates", self.where)
            self.desired[:] = values

    def update(self, state: LoopState, dt: float, wrench: np.ndarray | None = None) -> None:
        """Rows and errors at this cycle's loop state.

        Args:
            state: the loop's evaluation (`KinematicLoop.evaluate`) this cycle.
            dt: the control period (s).
            wrench: ``[fx, fy, fz, tx, ty, tz]`` at the loop's feature frame
                (`KinematicLoop.wrench`); needed only by force control.
        """
        index = self.index
        error = self.error
        if self._whole:  # all the loop's rows, in order: no views to make
            values, jacobian = state.values, state.jacobian
        else:
            values, jacobian = state.values[index], state.jacobian[index]
        if self._positions:  # (force rows: their force error, below, replaces it)
            np.subtract(self.desired, values, out=error)
        wrapped = self._wrapped
        if wrapped is not None:  # wrap(), in place, in Python floats (half the cost of
            # three ufuncs on a few values): the same IEEE operations, and float % is
            # np.remainder (fmod, then the divisor's sign), bit for bit
            wrapped[:] = [(a + _PI) % _TWO_PI - _PI for a in wrapped.tolist()]
        elif self._angles.size:
            error[self._angles] = wrap(error[self._angles])
        if self._forced:
            if wrench is None:
                raise WorkbenchError(f"task '{self.name}' is force controlled and needs the "
                                     "wrench at the feature frame", self.where)
            force = self._force
            if force is not None:  # views: desired - measured into the error's rows
                np.subtract(force[1], wrench[force[2]], out=force[0])
            else:
                error[self._force_rows] = (self.desired[self._force_rows]
                                           - wrench[self._force_components])
        for controller_velocity, group_error, out in self._calls:
            controller_velocity(group_error, dt, out)  # views into error and velocity
        velocity = self.velocity
        for rows, controller in self._scattered:  # rows not consecutive: copies
            out = velocity[rows]
            controller.velocity(error[rows], dt, out)
            velocity[rows] = out
        self.jacobian = jacobian
        self.dt = dt
        self._errors = None  # made from `error` when read

    @property
    def errors(self) -> dict[str, float]:
        """``{coordinate: desired - actual}`` at the last update (see module doc); made
        when first read after it (a stack driven without monitors never reads it)."""
        errors = self._errors
        if errors is None:
            # one error per coordinate by construction: zip's strict check (0.15 us) spared
            errors = self._errors = dict(zip(self.coordinates,  # noqa: B905
                                             self.error.tolist()))
        return errors

    # -- mink.Task ---------------------------------------------------------------

    def compute_error(self, configuration: mink.Configuration) -> np.ndarray:
        """mink's error, ``-dt * velocity`` (see module doc)."""
        return -self.dt * self.velocity

    def compute_jacobian(self, configuration: mink.Configuration) -> np.ndarray:
        """``jacobian`` widened to mink's ``nv`` columns."""
        nv = self._nv or configuration.model.nv
        k, n = self.jacobian.shape
        if self._jac_nv is None or self._jac_nv.shape != (k, nv):
            self._jac_nv = np.zeros((k, nv))
        dofs = self._dofs if self._dofs is not None else slice(0, n)
        self._jac_nv[:, dofs] = self.jacobian
        return self._jac_nv

    def __repr__(self) -> str:
        return f"Task({self.name!r}, coordinates={list(self.coordinates)})"


def _joined(groups: Sequence[tuple[slice | np.ndarray, Controller]], k: int
            ) -> Callable[[np.ndarray, float, np.ndarray], None] | None:
    """`Controller.joined` of a task's controllers when there are several, all of one
    class; else None."""
    if len(groups) < 2:
        return None
    kind = type(groups[0][1])
    if any(type(controller) is not kind for _rows, controller in groups):
        return None
    return kind.joined(groups, k)


def update_tasks(tasks: Iterable[Task], dt: float,
                 wrench: Callable[[Task], np.ndarray | None] | None = None,
                 states: dict[int, LoopState] | None = None) -> None:
    """Update each task at this cycle's state of its loop (the tree already posed).

    The one path by which tasks are updated. Each loop is evaluated once
    (tasks sharing a loop share the evaluation); `states` may hold loops
    evaluated already (by ``id(loop)``) and receives the others. `wrench(task)`
    gives the wrench at the feature frame of the task's loop, asked only for a
    force-controlled task.
    """
    states = {} if states is None else states
    for task in tasks:
        loop = task.loop
        state = states.get(id(loop))
        if state is None:
            state = states[id(loop)] = loop.evaluate()
        feature_wrench = None
        if task.needs_wrench:
            if wrench is None:
                raise WorkbenchError(f"task '{task.name}' is force controlled and needs the "
                                     "wrench at the feature frame", task.where)
            feature_wrench = wrench(task)
        task.update(state, dt, feature_wrench)
