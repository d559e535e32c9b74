"""Tasks read from the parameter model: ``task`` parameters -> `TaskSpec`.

By the paper's conventions (`workbench.model.conventions`): undefined
``coordinates`` means all feature coordinates, undefined ``desired`` zeros, a
``desired`` list as long as all coordinates is indexed by name. Each
``controller_assignment`` gives its controller the task's coordinates among
its own ``coordinates`` (undefined: all of the task's). Everything is checked
here, each problem at the file:line of the element concerned (several
reported together): a coordinate the loop does not have, one listed twice,
assigned twice or left without a controller, a controller's bad value
(`Controller.specify`), a pitch no roll-pitch-yaw coordinate reaches.
`workbench.control.task.Task.from_spec` then builds the task without
checking again.

A ``bound_task`` (`workbench.control.bound_task`) has no controllers: its
``lower`` and ``upper`` (one value per coordinate, or one for all; undefined:
unbounded) become a `BoundTaskSpec`, refused where a value was set when a
list has the wrong length or a lower end lies above its upper end.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..control.bound_task import BoundTaskSpec, check_bounds
from ..control.controllers import Controller, ControllerSpec
from ..control.task import Task, TaskSpec
from ..errors import WorkbenchError
from ..instantiate import implementation
from ..model import Parameter, conventions
from .loops import value_where


def task_spec(param: Parameter, skill: Parameter, coordinates: tuple[str, ...]) -> TaskSpec:
    """The checked spec of a ``task`` parameter of `skill`, over a loop giving
    `coordinates`.

    Raises:
        WorkbenchError: at the file:line of the element concerned (see module
            doc); several problems are reported together.
    """
    name = param.id or param.path
    try:
        chosen = conventions.selected(skill, param["coordinates"])
    except WorkbenchError as err:
        raise _at_value(err, param["coordinates"]) from None
    bad = [c for c in chosen if c not in coordinates]
    if bad:
        raise WorkbenchError(
            f"{param['coordinates'].path}: coordinate '{bad[0]}' is not a coordinate of "
            f"the loop ({', '.join(coordinates)})", param["coordinates"].where or param.where)
    if len(set(chosen)) != len(chosen):
        twice = next(c for c in chosen if chosen.count(c) > 1)
        raise WorkbenchError(  # where the coordinates were given (the user's axes, say)
            f"task '{name}': coordinate '{twice}' is listed twice",
            value_where(param["coordinates"]) or param["coordinates"].where or param.where)
    if param.is_a("bound_task"):
        return _bound_spec(param, skill, name, tuple(chosen))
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
    controllers = _controllers(param, name, tuple(chosen), skill, coordinates)
    return TaskSpec(name, param.path, param.where, tuple(chosen),
                    tuple(float(desired.get(c, 0.0)) for c in chosen), controllers)


def task_from_parameters(param: Parameter, *, skill: Parameter, loop: Any,
                         **context: Any) -> Task:
    """The task a ``task`` parameter of `skill` describes, over `loop` (checked)."""
    return Task.from_spec(task_spec(param, skill, tuple(loop.coordinates)), loop, **context)


def _bound_spec(param: Parameter, skill: Parameter, name: str,
                chosen: tuple[str, ...]) -> BoundTaskSpec:
    ends = []
    for key, default in (("lower", -np.inf), ("upper", np.inf)):
        given = param[key].value
        try:
            if given is not None and len(given) == 1:  # one value for all coordinates
                values = dict.fromkeys(chosen, float(given[0]))
            else:
                values = conventions.per_coordinate(skill, param["coordinates"], param[key],
                                                    default)
        except WorkbenchError as err:
            raise _at_value(err, param[key]) from None
        ends.append(tuple(float(values[c]) for c in chosen))
    gain, max_velocity = param["gain"].value, param["max_velocity"].value
    lower, upper = ends
    try:
        check_bounds(name, chosen, lower, upper, gain, max_velocity)
    except WorkbenchError as err:  # at the end that was set (upper, unless only lower was)
        place = param["upper"] if param["upper"].value is not None else param["lower"]
        if "gain" in err.message or "max_velocity" in err.message:
            place = param["gain" if "gain" in err.message else "max_velocity"]
        raise WorkbenchError(err.message, value_where(place) or place.where
                             or param.where) from None
    return BoundTaskSpec(name, param.path, param.where, chosen, (0.0,) * len(chosen), (),
                         lower, upper, float(gain), float(max_velocity))


def _controllers(param: Parameter, name: str, chosen: tuple[str, ...], skill: Parameter,
                 coordinates: tuple[str, ...]) -> tuple[ControllerSpec, ...]:
    every = set(conventions.feature_coordinates(skill)) | set(coordinates)
    problems: list[WorkbenchError] = []
    specs: list[ControllerSpec] = []
    owner: dict[str, str] = {}
    for assignment in param["controller_assignments"]:
        where = assignment.where
        listed = assignment["coordinates"].value if "coordinates" in assignment else None
        names = list(chosen) if listed is None else list(listed)
        unknown = [c for c in names if c not in every]
        if unknown:
            place = assignment["coordinates"]
            problems.append(WorkbenchError(
                f"{place.path}: unknown coordinate '{unknown[0]}' (the loop gives "
                f"{', '.join(coordinates)})", place.where or where))
            continue
        mine = tuple(c for c in chosen if c in names)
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
            problems.append(WorkbenchError(f"{assignment.path}: no controller given", where))
            continue
        try:
            specs.append(_controller(content, mine, content.where or where))
        except WorkbenchError as err:
            problems.extend(err.problems)
            continue
        for c in mine:
            owner[c] = assignment.path
    uncovered = [c for c in chosen if c not in owner]
    if uncovered and not problems:
        problems.append(WorkbenchError(
            f"task '{name}': coordinate '{uncovered[0]}' has no controller (no "
            "controller_assignment lists it)", param.where))
    if problems:
        raise WorkbenchError.several(problems)
    return tuple(specs)


def _controller(param: Parameter, coordinates: tuple[str, ...],
                where: str | None) -> ControllerSpec:
    found = implementation(param)
    if found is None:
        raise WorkbenchError(f"{param.path} ({param.prototype}) has no python implementation",
                             param.where)
    cls = found.load()
    if not (isinstance(cls, type) and issubclass(cls, Controller)):
        raise WorkbenchError(f"{param.path}: {cls.__name__} is not a controller", param.where)
    try:
        arguments = cls.specify(param, coordinates, where)
    except WorkbenchError as err:
        if err.where is not None:
            raise
        raise WorkbenchError(err.message, param.where) from None
    except (TypeError, ValueError) as err:
        raise WorkbenchError(f"{param.path}: {cls.__name__}: {err}", param.where) from None
    return ControllerSpec(found, arguments, coordinates, param.path, where)


def _force_assigned(param: Parameter, coordinate: str) -> bool:
    """Whether a task's coordinate is force controlled (its desired value is a force)."""
    for assignment in param["controller_assignments"]:
        listed = assignment["coordinates"].value if "coordinates" in assignment else None
        content = assignment["controller"].content if "controller" in assignment else None
        if (listed is None or coordinate in listed) and content is not None \
                and content.is_a("force_controller"):
            return True
    return False


def _at_value(err: WorkbenchError, param: Parameter) -> WorkbenchError:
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
