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

From the parameter model (`Task.from_parameter(param, skill=..., loop=...)`),
by the paper's conventions (`workbench.model.conventions`): undefined
``coordinates`` means all feature coordinates, undefined ``desired`` zeros, a
``desired`` list as long as all coordinates is indexed by name. Each
``controller_assignment`` gives its controller the task's coordinates among
its own ``coordinates`` (undefined: all of the task's). A coordinate named by
an assignment that the loop does not have, one assigned twice, or a task
coordinate left without a controller is a `WorkbenchError` at the place of
the element concerned, at instantiation, never in the loop.

mink's conventions. `Task` is a `mink.Task`: ``compute_jacobian(configuration)``
is ``jacobian`` with one column per degree of freedom of mink's model (zero
for the gripper's), and ``compute_error(configuration)`` is
``-dt * velocity`` -- mink's first-order task dynamics ``J Δq = -gain e``
(gain 1) then ask for exactly ``J q̇ = velocity``, so `mink.solve_ik` runs the
same tasks weighted (`workbench.control.weighted`). Both read the values of
the last `update`; the configuration argument is not read again.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import mink
import numpy as np

from workbench.control.controllers import Controller
from workbench.control.controllers.force import wrench_component
from workbench.errors import WorkbenchError
from workbench.kinematics.loop import LoopState

ANGLES = frozenset({"roll", "pitch", "yaw", "theta", "azimuth", "elevation"})
"""Coordinates whose errors are wrapped to [-pi, pi]."""


def _force_assigned(param: Any, coordinate: str) -> bool:
    """Whether a task's coordinate is force controlled (its desired value is a torque)."""
    for assignment in param["controller_assignments"]:
        listed = assignment["coordinates"].value if "coordinates" in assignment else None
        content = assignment["controller"].content if "controller" in assignment else None
        if (listed is None or coordinate in listed) and content is not None \
                and content.is_a("force_controller"):
            return True
    return False


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angles mapped to [-pi, pi)."""
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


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
        self.loop = loop
        self.name = name or "task"
        self.where = where
        self.coordinates: tuple[str, ...] = tuple(coordinates)
        k = len(self.coordinates)
        super().__init__(cost=np.ones(k), gain=1.0)
        known = tuple(loop.coordinates)
        missing = [c for c in self.coordinates if c not in known]
        if missing:
            raise WorkbenchError(f"task '{self.name}': unknown coordinate '{missing[0]}' "
                                 f"(the loop gives {', '.join(known)})", where)
        if len(set(self.coordinates)) != k:
            raise WorkbenchError(f"task '{self.name}': a coordinate is listed twice", where)
        self.index = _as_slice([known.index(c) for c in self.coordinates])
        self.desired = np.zeros(k)
        self.set_desired(desired)
        self._groups: list[tuple[np.ndarray, Controller]] = []
        owner: dict[str, Controller] = {}
        for names, controller in controllers:
            rows = [self.coordinates.index(c) for c in names if c in self.coordinates]
            for c in names:
                if c not in self.coordinates:
                    continue
                if c in owner:
                    raise WorkbenchError(f"task '{self.name}': coordinate '{c}' has two "
                                         "controllers", where)
                owner[c] = controller
            if rows:
                self._groups.append((_as_slice(sorted(rows)), controller))
        uncovered = [c for c in self.coordinates if c not in owner]
        if uncovered:
            raise WorkbenchError(f"task '{self.name}': coordinate '{uncovered[0]}' has no "
                                 "controller (no controller_assignment lists it)", where)
        force_rows = [i for rows, c in self._groups if c.quantity == "force"
                      for i in range(k)[rows]]
        self._force_rows = np.array(sorted(force_rows), dtype=int)
        self._force_components = np.array(
            [wrench_component(self.coordinates[i]) for i in self._force_rows], dtype=int)
        self.needs_wrench = bool(force_rows)
        self._angles = np.array([i for i, c in enumerate(self.coordinates)
                                 if c.rsplit(".", 1)[-1] in ANGLES
                                 and i not in set(force_rows)], dtype=int)
        self.jacobian = np.zeros((k, 0))
        """d(coordinates)/dq at the last update (k x n_joints)."""
        self.velocity = np.zeros(k)
        """Desired coordinate velocities at the last update."""
        self.error = np.zeros(k)
        """desired - actual (or force error) at the last update, as an array."""
        self.errors: dict[str, float] = dict.fromkeys(self.coordinates, 0.0)
        """``{coordinate: desired - actual}`` at the last update (see module doc)."""
        self.dt = 0.0
        self._nv = nv
        if dofs is None and hasattr(loop, "tree"):
            dofs = loop.tree._dof_index
        self._dofs = dofs
        self._jac_nv: np.ndarray | None = None

    # -- construction from the parameter model -------------------------------

    @classmethod
    def from_parameter(cls, param: Any, *, skill: Any, loop: Any, **context: Any) -> Task:
        """The task a ``task`` parameter of `skill` describes, over `loop`.

        Raises:
            WorkbenchError: at the file:line of the element concerned (see
                module doc); several problems are reported together.
        """
        from workbench.instantiate import instantiate
        from workbench.model import conventions

        name = param.id or param.path
        try:
            coordinates = conventions.selected(skill, param["coordinates"])
        except WorkbenchError as err:
            raise _at_value(err, param["coordinates"]) from None
        known = set(loop.coordinates)
        bad = [c for c in coordinates if c not in known]
        if bad:
            raise WorkbenchError(
                f"{param['coordinates'].path}: coordinate '{bad[0]}' is not a coordinate of "
                f"the loop ({', '.join(loop.coordinates)})",
                param["coordinates"].where or param.where)
        try:
            desired = conventions.desired_by_coordinate(skill, param)
        except WorkbenchError as err:
            raise _at_value(err, param["desired"]) from None
        pitch = desired.get("pitch")
        if pitch is not None and abs(pitch) > np.pi / 2 and not _force_assigned(param, "pitch"):
            # rpy's pitch lies in [-pi/2, pi/2]: such a target could never be reached
            raise _at_value(WorkbenchError(
                f"{param['desired'].path}: a pitch of {pitch:g} rad lies outside "
                "[-pi/2, pi/2], where roll-pitch-yaw coordinates never reach it; give the "
                "same orientation with |pitch| <= pi/2 (roll and yaw turned by pi)"),
                param["desired"]) from None
        every = set(conventions.feature_coordinates(skill)) | known
        problems: list[WorkbenchError] = []
        controllers: list[tuple[list[str], Controller]] = []
        owner: dict[str, str] = {}
        for assignment in param["controller_assignments"]:
            where = assignment.where
            listed = assignment["coordinates"].value if "coordinates" in assignment else None
            names = list(coordinates) if listed is None else list(listed)
            unknown = [c for c in names if c not in every]
            if unknown:
                place = assignment["coordinates"]
                problems.append(WorkbenchError(
                    f"{place.path}: unknown coordinate '{unknown[0]}' (the loop gives "
                    f"{', '.join(loop.coordinates)})", place.where or where))
                continue
            mine = [c for c in coordinates if c in names]
            twice = [c for c in mine if c in owner]
            if twice:
                problems.append(WorkbenchError(
                    f"{assignment.path}: coordinate '{twice[0]}' already has a controller "
                    f"({owner[twice[0]]})", where))
                continue
            if not mine:
                continue
            content = assignment["controller"].content if "controller" in assignment else None
            if content is None:
                problems.append(WorkbenchError(f"{assignment.path}: no controller given",
                                               where))
                continue
            try:
                controller = instantiate(content)
                if not isinstance(controller, Controller):
                    raise WorkbenchError(f"{content.path}: {type(controller).__name__} is not "
                                         "a controller", content.where)
                controller.bind(mine, content.where or where)
            except WorkbenchError as err:
                problems.extend(err.problems)
                continue
            for c in mine:
                owner[c] = assignment.path
            controllers.append((mine, controller))
        uncovered = [c for c in coordinates if c not in owner]
        if uncovered and not problems:
            problems.append(WorkbenchError(
                f"task '{name}': coordinate '{uncovered[0]}' has no controller (no "
                "controller_assignment lists it)", param.where))
        if problems:
            raise WorkbenchError.several(problems)
        return cls(loop, coordinates, desired, controllers, name=name, where=param.where,
                   **context)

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
        np.subtract(self.desired, state.values[index], out=error)
        if self._angles.size:
            error[self._angles] = wrap(error[self._angles])
        if self._force_rows.size:
            if wrench is None:
                raise WorkbenchError(f"task '{self.name}' is force controlled and needs the "
                                     "wrench at the feature frame", self.where)
            error[self._force_rows] = (self.desired[self._force_rows]
                                       - wrench[self._force_components])
        velocity = self.velocity
        for rows, controller in self._groups:
            if isinstance(rows, slice):
                controller.velocity(error[rows], dt, velocity[rows])  # a view
            else:
                out = velocity[rows]
                controller.velocity(error[rows], dt, out)
                velocity[rows] = out
        self.jacobian = state.jacobian[index]
        self.dt = dt
        self.errors = dict(zip(self.coordinates, error.tolist(), strict=True))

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


def _at_value(err: WorkbenchError, param: Any) -> WorkbenchError:
    """`err` placed where the offending value was set (a reference's target).

    The conventions report a reference's own line (``coordinates -> axes`` in
    the library's skill); the user's mistake is where ``axes`` was given.
    """
    try:
        source = param.explain().source
    except WorkbenchError:
        source = None
    where = source.where if source is not None else None
    if where is None or where == err.where:
        return err
    return WorkbenchError(f"{err.message} (read through {param.path} at {err.where})", where)


def _as_slice(index: list[int]) -> slice | np.ndarray:
    """A slice (views, no copies) when the indices are consecutive, else an index array."""
    if index and index == list(range(index[0], index[0] + len(index))):
        return slice(index[0], index[0] + len(index))
    return np.array(index, dtype=int)
