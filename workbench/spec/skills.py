"""A skill parameter and its sub-skills -> `SkillSpec`, checked.

`skill_spec(param, robot, tree)` walks the skill tree once, in the order a
run would need it, and checks everything before any run:

1. each script's and monitor's implementation (allowed, importable);
2. the frames the skill's scripts will make stand in (as temporary frames of
   `tree`, removed afterwards) while the rest is checked, so its loops and
   its sub-skills may use them;
3. the sub-skills (recursively; a plain ``skill`` may hold none), then what
   the kind of skill requires of them (`Skill.check_spec`: a concurrency's
   frames, a statechart's transitions and initial state);
4. the kinematic loops (`workbench.spec.loops`) and tasks
   (`workbench.spec.tasks`);
5. each script and monitor against the skill (`Component.specify`), and its
   arguments against its constructor's signature.

A problem is a `WorkbenchError` at the file:line of the parameter concerned.
The spec holds only plain values and the robot's description: it pickles,
and `workbench.coordination.build_skill` builds the runtime skills from it in
any process.
"""

from __future__ import annotations

import inspect
from dataclasses import replace
from typing import Any

import pinocchio as pin

from ..coordination.events import SUCCEEDED
from ..coordination.skill import (
    ComponentSpec,
    Skill,
    SkillScope,
    SkillSpec,
    TransitionSpec,
)
from ..errors import WorkbenchError
from ..instantiate import Implementation, implementation, natives
from ..kinematics.frames import FrameTree
from ..model import Parameter
from ..robot.description import RobotDescription
from .loops import loop_spec
from .tasks import task_spec


def skill_spec(param: Parameter, robot: RobotDescription, tree: FrameTree) -> SkillSpec:
    """The checked spec of a skill parameter (and its sub-skills) on `robot`, whose
    frames are those of `tree` (the controller's frame tree of the scene)."""
    return _skill(param, param.id or f"{param.prototype}", robot, tree)


def _skill(param: Parameter, label: str, robot: RobotDescription,
           tree: FrameTree) -> SkillSpec:
    found = implementation(param)
    klass = found.load() if found is not None else None
    if found is None or not (isinstance(klass, type) and issubclass(klass, Skill)):
        raise WorkbenchError(f"{param.path} ({param.prototype}) is not a skill", param.where)
    scripts = [(p, _component_implementation(p)) for p in param["scripts"]]
    monitors = [(p, _component_implementation(p)) for p in param["monitors"]]
    frames = {id(p): _frames_made(p, impl) for p, impl in scripts}
    placeholders = [f for made in frames.values() for f in made if f not in tree]
    for name in placeholders:
        tree.add_frame(name, robot.base_link, pin.SE3.Identity())
    try:
        spec = SkillSpec(found, param.id, label, param.path, param.where, robot,
                         children=_children(param, klass, robot, tree),
                         transitions=tuple(_transition(t) for t in param["transitions"]),
                         initial=_value(param, "initial"),
                         initial_where=param["initial"].where if "initial" in param else None)
        spec = klass.check_spec(spec)
        spec = _loops_and_tasks(param, spec, tree)
        scope = SkillScope(param, spec.path, spec.coordinates, spec.tasks, spec.loops, tree)
        spec = replace(
            spec,
            scripts=tuple(_component(p, impl, scope, frames[id(p)]) for p, impl in scripts),
            monitors=tuple(_component(p, impl, scope, ()) for p, impl in monitors))
    finally:
        for name in reversed(placeholders):
            tree.remove_frame(name)
    return spec


def _children(param: Parameter, klass: type[Skill], robot: RobotDescription,
              tree: FrameTree) -> tuple[SkillSpec, ...]:
    subs = list(param["skills"])
    if subs and not klass.holds_sub_skills:
        raise WorkbenchError(
            f"{param.path} is a plain skill with sub-skills: use sequence_skill, "
            "concurrency_skill or statechart_skill", param.where)
    return tuple(_skill(p, p.id or f"{p.prototype}[{i}]", robot, tree)
                 for i, p in enumerate(subs))


def _loops_and_tasks(param: Parameter, spec: SkillSpec, tree: FrameTree) -> SkillSpec:
    loops = tuple(loop_spec(p, tree) for p in param["kinematic_elements"]
                  if "feature_chains" in p and "robot_chains" in p)
    names: list[str] = []
    for loop in loops:
        for n in loop.coordinates:
            if n in names:
                raise WorkbenchError(f"{spec.path}: coordinate '{n}' is provided by two "
                                     "kinematic loops", param.where)
            names.append(n)
    tasks = list(param["tasks"])
    if tasks and not loops:
        raise WorkbenchError(f"{spec.path} has tasks but no kinematic loop", param.where)
    return replace(spec, loops=loops, coordinates=tuple(names),
                   tasks=tuple(task_spec(t, param, loops[0].coordinates) for t in tasks))


def _transition(t: Parameter) -> TransitionSpec:
    return TransitionSpec(_value(t, "source"), _value(t, "event") or SUCCEEDED,
                          _value(t, "target"), _value(t, "outcome"), t.path, t.where)


def _value(param: Parameter, key: str) -> Any:
    return param[key].value if key in param else None


def _component_implementation(param: Parameter) -> Implementation:
    found = implementation(param)
    if found is None:
        raise WorkbenchError(f"{param.path} ({param.prototype}) has no python implementation",
                             param.where)
    return found


def _frames_made(param: Parameter, found: Implementation) -> tuple[str, ...]:
    made = getattr(found.load(), "frames_made", None)
    return tuple(made(natives(param))) if made is not None else ()


def _component(param: Parameter, found: Implementation, scope: SkillScope,
               frames: tuple[str, ...]) -> ComponentSpec:
    """A monitor's or script's spec: its arguments checked against the skill and
    against its constructor (`workbench.components.base`)."""
    klass = found.load()
    specify = getattr(klass, "specify", None)
    try:
        arguments = specify(param, scope) if specify is not None else natives(param)
        inspect.signature(klass).bind(**arguments)
    except WorkbenchError as err:
        if err.where is None:
            raise WorkbenchError(err.message, param.where) from None
        raise
    except (TypeError, ValueError) as err:
        raise WorkbenchError(f"{param.path}: {klass.__name__}: {err}", param.where) from None
    return ComponentSpec(found, arguments, frames, param.path, param.where,
                         param.id or str(param.prototype))
