"""Chains and kinematic loops built from the parameter model (workbench.model).

A ``kinematic_loop`` parameter (skills/core/kinematics.xml) holds the lists
``robot_chains`` and ``feature_chains``; each item is a chain parameter whose
``meta.implementation`` names its class in `workbench.kinematics.chains`
(``cartesian_chain`` -> `CartesianChain`, ...), with ``base``, ``tip``,
``coordinate_type`` and, for a joint chain, ``joints``. Values are read
through ``.value`` at build time (late-bound references resolved in the
skill's scope); a chain keeps the id it has in the skill (or the reference
it was reached through, ``robot.chain``) and its file:line for errors.
"""

from __future__ import annotations

from typing import Any

from workbench.errors import WorkbenchError
from workbench.kinematics import chains
from workbench.kinematics.frames import FrameTree
from workbench.kinematics.loop import KinematicLoop

_MODULE = "workbench.kinematics.chains"


def chain_from_parameters(param: Any) -> chains.Chain:
    """The chain a chain parameter describes.

    Raises:
        WorkbenchError: at the chain's file:line, when its implementation is
            not a chain class of this package or ``base``/``tip`` is undefined.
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
    chain.frame_where = {key: param[key]._resolved().where or where for key in ("base", "tip")}
    return chain


def loop_from_parameters(tree: FrameTree, param: Any) -> KinematicLoop:
    """The kinematic loop a ``kinematic_loop`` parameter describes, over `tree`.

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
    return KinematicLoop(tree, built["robot_chains"], built["feature_chains"],
                         name=param.id or param.path, where=param.where)


def _chain_class(param: Any, label: str, where: str | None) -> type[chains.Chain]:
    names = []
    for implementation in param.meta["implementation"]:
        if "module" in implementation and "class" in implementation:
            module = implementation["module"].value
            name = implementation["class"].value
            names.append(f"{module}.{name}")
            cls = getattr(chains, name, None) if module == _MODULE else None
            if isinstance(cls, type) and issubclass(cls, chains.Chain):
                return cls
    found = f" (it names {', '.join(names)})" if names else ""
    raise WorkbenchError(f"chain {label!r}: no implementation in {_MODULE}{found}",
                         where=where)
