"""Chains and kinematic loops read from the parameter model (workbench.model).

A ``kinematic_loop`` parameter (skills/core/kinematics.xml) holds the lists
``robot_chains`` and ``feature_chains``; each item is a chain parameter whose
``meta.implementation`` (its last ``python`` entry, `workbench.instantiate`)
names a chain class of `workbench.kinematics.chains` (``cartesian_chain`` ->
`CartesianChain`, ...), with ``base``, ``tip``, ``coordinate_type`` and, for a
joint chain, ``joints``. Values are read through ``.value`` (late-bound
references resolved in the skill's scope); a chain keeps the id it has in
the skill (or the reference it was reached through, ``robot.chain``) and its
file:line for errors. A chain is plain data (frames and a type): the spec
holds it as it is.

`loop_spec` checks the loop against a frame tree (frames exist, chains
connect, the loop closes: `workbench.kinematics.loop.loop_coordinates`) and
gives its `LoopSpec`; `loop_from_parameters` the loop itself, ready to
evaluate.
"""

from __future__ import annotations

from typing import Any

from ..errors import WorkbenchError
from ..instantiate import implementation
from ..kinematics import chains
from ..kinematics.frames import FrameTree
from ..kinematics.loop import KinematicLoop, LoopSpec, loop_coordinates
from ..model import Parameter


def chain_from_parameters(param: Parameter) -> chains.Chain:
    """The chain a chain parameter describes.

    Raises:
        WorkbenchError: at the chain's file:line, when its implementation is
            not a chain class or ``base``/``tip`` is undefined.
    """
    label = param.id or param.reference_id or param.path
    where = param.where
    cls = _chain_class(param, label, where)
    values = {}
    for key in ("base", "tip"):
        value = param[key].value if key in param else None
        if not value:
            raise WorkbenchError(f"chain {label!r}: {key} frame is undefined", where=where)
        values[key] = value
    coordinate_type = param["coordinate_type"].value if "coordinate_type" in param else None
    kwargs: dict[str, Any] = {"name": label, "where": where}
    if issubclass(cls, chains.JointChain) and "joints" in param:
        kwargs["joints"] = param["joints"].value
    chain = cls(values["base"], values["tip"], coordinate_type or "object", **kwargs)
    # where each frame name was given (a user's <member id="tool">, not the library's
    # reference to it), so a misspelled frame is reported at the user's line
    chain.frame_where = {key: value_where(param[key]) or where for key in ("base", "tip")}
    return chain


def loop_spec(param: Parameter, tree: FrameTree) -> LoopSpec:
    """The checked spec of the kinematic loop a ``kinematic_loop`` parameter describes.

    Every chain's problem is reported, one a line, before the loop is checked.
    """
    problems: list[WorkbenchError] = []
    built: dict[str, list[chains.Chain]] = {}
    for part in ("robot_chains", "feature_chains"):
        built[part] = []
        for item in param[part]:
            try:
                built[part].append(chain_from_parameters(item))
            except WorkbenchError as err:
                problems.extend(err.problems)
    if problems:
        raise WorkbenchError.several(problems)
    name, where = param.id or param.path, param.where
    robot, feature = tuple(built["robot_chains"]), tuple(built["feature_chains"])
    coordinates = loop_coordinates(tree, robot, feature, name=name, where=where)
    return LoopSpec(name, where, robot, feature, coordinates, param.path)


def loop_from_parameters(tree: FrameTree, param: Parameter) -> KinematicLoop:
    """The kinematic loop a ``kinematic_loop`` parameter describes, over `tree`."""
    return KinematicLoop.from_spec(loop_spec(param, tree), tree).attach()


def value_where(param: Parameter) -> str | None:
    """file:line where a value was set (a user's member, not the library's reference
    to it); None when it is undefined."""
    source = param.explain().source
    return source.where if source is not None else None


def _chain_class(param: Parameter, label: str, where: str | None) -> type[chains.Chain]:
    found = implementation(param)
    cls = found.load() if found is not None else None
    if isinstance(cls, type) and issubclass(cls, chains.Chain):
        return cls
    names = f" (it names {found.module}.{found.name})" if found is not None else ""
    raise WorkbenchError(f"chain {label!r}: no implementation in {chains.__name__}{names}",
                         where=where)
