"""The conventions of the paper's skills (DESIGN §3.7).

- undefined ``axes`` (a task's ``coordinates``) means all coordinates of the
  skill's feature chains;
- undefined ``offsets`` (a task's ``desired``) means zeros;
- a per-coordinate list (``errors``, ``desired``) as long as *all* feature
  coordinates is indexed by coordinate name; one as long as the selected
  coordinates, by position;
- (a workbench extension) a monitor's ``errors`` of a single value is the
  threshold of every watched coordinate — so one joint-space skill serves arms
  with any number of joints.

>>> conventions.errors_by_coordinate(lib["my_lin_motion"], monitor)   # doctest: +SKIP
{'z': 0.001}
"""

from __future__ import annotations

from ..errors import WorkbenchError
from .parameter import Parameter


def feature_coordinates(skill: Parameter) -> list[str]:
    """Names of the coordinates the skill's feature chains provide, in order."""
    names: list[str] = []
    for element in skill["kinematic_elements"]:
        if "feature_chains" not in element:
            continue
        for chain in element["feature_chains"]:
            if chain["coordinate_type"].value == "feature":
                names.extend(chain["coordinate_names"].value or [])
    return names


def selected(skill: Parameter, coordinates: Parameter) -> list[str]:
    """The coordinates a task or monitor selects (undefined: all of the feature chains)."""
    every = feature_coordinates(skill)
    chosen = coordinates.value
    if chosen is None:
        return every
    unknown = [c for c in chosen if c not in every]
    if unknown:
        raise WorkbenchError(
            f"{coordinates.path}: unknown coordinate '{unknown[0]}' "
            f"(the feature chains give {', '.join(every)})", _where(coordinates))
    return chosen


def per_coordinate(skill: Parameter, coordinates: Parameter, values: Parameter,
                   default: float | None = 0.0) -> dict[str, float]:
    """Values by coordinate name, by the paper's rule for list lengths."""
    chosen = selected(skill, coordinates)
    given = values.value
    if given is None:
        if default is None:
            raise WorkbenchError(f"{values.path} is undefined", _where(values))
        return {c: default for c in chosen}
    every = feature_coordinates(skill)
    if len(given) == len(chosen):
        return dict(zip(chosen, given, strict=True))
    if len(given) == len(every):
        by_name = dict(zip(every, given, strict=True))
        return {c: by_name[c] for c in chosen}
    raise WorkbenchError(
        f"{values.path} has {len(given)} values; expected {len(chosen)} (one per coordinate "
        f"selected) or {len(every)} (one per feature coordinate)", _where(values))


def desired_by_coordinate(skill: Parameter, task: Parameter) -> dict[str, float]:
    """A task's desired values (offsets) by coordinate: zeros where undefined."""
    return per_coordinate(skill, task["coordinates"], task["desired"], 0.0)


def errors_by_coordinate(skill: Parameter, monitor: Parameter) -> dict[str, float]:
    """A control-error monitor's thresholds by coordinate (one value: for all)."""
    given = monitor["errors"].value
    if given is not None and len(given) == 1:
        return dict.fromkeys(selected(skill, monitor["coordinates"]), given[0])
    return per_coordinate(skill, monitor["coordinates"], monitor["errors"], None)


def _where(param: Parameter) -> str | None:
    """Where the value was set (a user's member, not the library's reference to it)."""
    source = param.explain().source
    return source.where if source is not None and source.where else param.where
