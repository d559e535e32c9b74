"""What a run ran with (`RunSetup`), as a session hands it to the result: the
skill, robot, scene, rate, solver method, displacements, every resolved
parameter value of the skill's tree, where its references resolved, and the
DSL to run it again. Kept by `RunResult.setup`, saved with the run
(`workbench.execution.run_file`)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import Problems, WorkbenchError

if TYPE_CHECKING:
    from ..model import Library, Parameter


@dataclass(frozen=True)
class RunSetup:
    """What a run ran with, as a session hands it to the result: the skill (its
    parameter path), the robot, scene, control rate, solver method and
    workpiece displacements, the resolved basic value of every parameter of the
    skill's tree with the run's overrides applied (``parameters``: path → value,
    a reference's the value it resolved to), where each reference of the tree
    resolved to (``references``: path → the parameter path), which skill
    library it was loaded over (``all``: ``skills/``, ``core``: ``skills/core/``)
    and the DSL of the library's parameters that are not shipped with the
    workbench (``dsl``, ``lib.export`` of them): loaded with ``wb.load(file,
    library=library == "all", robot=robot)`` it runs again."""

    skill: str
    robot: str
    scene: str
    rate: float
    method: str = "hierarchical"
    perturb: dict[str, list[float]] = field(default_factory=dict)
    parameters: dict[str, Any] = field(default_factory=dict)
    references: dict[str, str] = field(default_factory=dict)
    library: str = "all"
    dsl: str = ""


def setup_of(library: Library, skill: Parameter, *, robot: str, scene: str, rate: float,
             method: str, perturb: dict[str, Any]) -> RunSetup:
    """The `RunSetup` of a run of `skill` now (call it while the run's overrides apply)."""
    from .. import CORE, ROBOTS, SKILLS

    skills, robots, core = SKILLS.resolve(), ROBOTS.resolve(), CORE.resolve()
    own: list[str] = []
    library_part = "core"
    # per file, not per definition: a library holds hundreds of definitions from a few
    # dozen files, and resolving a path is a system call or more
    kinds: dict[str, tuple[bool, bool]] = {}  # file → (shipped, a library skill file)
    for name in library.ids():
        node = library.definitions.get(name)
        where = getattr(node, "where", None) or ""
        if ":" not in where:
            own.append(name)
            continue
        text = where.rsplit(":", 1)[0]
        found = kinds.get(text)
        if found is None:
            file = Path(text).resolve()
            in_skills = file.is_relative_to(skills) and file != skills
            shipped = in_skills or (file.is_relative_to(robots) and file != robots)
            found = kinds[text] = (shipped, in_skills and not (file.is_relative_to(core)
                                                                and file != core))
        if not found[0]:
            own.append(name)
        elif found[1]:
            library_part = "all"  # a library skill beside the core prototypes
    top = skill.path.split(".", 1)[0].split("[", 1)[0]
    if top not in own and top in library.ids():
        own.append(top)
    values, references = parameters_of(skill)
    return RunSetup(skill=skill.path, robot=robot, scene=scene, rate=float(rate),
                    method=method,
                    perturb={b: [float(v) for v in d] for b, d in perturb.items()},
                    parameters=values, references=references, library=library_part,
                    dsl=library.export(own) if own else "")


def parameters_of(skill: Parameter) -> tuple[dict[str, Any], dict[str, str]]:
    """Every basic value of `skill`'s parameter tree as the run reads it (path →
    value: a reference to a basic value gives the value it resolves to; one that
    cannot be read is ``{"error": message}``), and where each reference of the
    tree resolves to (path → the parameter's path it stands for)."""
    from ..dsl.values import is_basic
    from ..model import walk

    values: dict[str, Any] = {}
    references: dict[str, str] = {}
    for view in walk(skill, problems=Problems()):
        try:
            if view.is_reference:
                references[view.path] = view.resolved().path
            kind = view.kind
            if kind is not None and is_basic(kind):
                values[view.path] = plain(view.value)
        except WorkbenchError as err:
            values[view.path] = {"error": err.message}
    return values, references


def plain(value: Any) -> Any:
    """`value` as JSON holds it (tuples and arrays as lists)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, tuple | list):
        return [plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if value is None or isinstance(value, bool | int | float | str):
        return value
    return str(value)


def made(cls: type, data: dict[str, Any]) -> Any:
    """A dataclass from its saved fields: those it no longer has are left out (a file
    of an older workbench), those it has since added take their defaults."""
    known = {f.name for f in dataclasses.fields(cls)}
    return cls(**{k: v for k, v in data.items() if k in known})
