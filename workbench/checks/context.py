"""What every warning check reads: the library, the skills given, and a scan of the
definitions (which names serve as prototypes, which references each file writes)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

from .. import SKILLS
from ..dsl.node import Node
from ..errors import WorkbenchError
from ..model import Library, Parameter, walk
from ..model.validate import missing_required
from .events import Events

_TEMPLATE_DIRS = (SKILLS.resolve() / "core", SKILLS.resolve() / "library")


@dataclass
class Warning_:
    """A problem that does not stop a load: ``file:line: warning: Wnnn: message``."""

    code: str
    message: str
    where: str | None

    def __str__(self) -> str:
        prefix = f"{self.where}: " if self.where else ""
        return f"{prefix}warning: {self.code}: {self.message}"


@dataclass
class Context:
    """The library checked, the top-level ids whose warnings are shown, the ``--scene``."""

    lib: Library
    ids: list[str]
    scene: str | None = None
    events: dict[str, Events] = field(default_factory=dict)
    """`events.ending_events`' cache, shared by the checks."""
    _missing: dict[str, list[WorkbenchError]] = field(default_factory=dict)

    def skills(self) -> Iterator[Parameter]:
        """The given top-level skills."""
        for name in self.ids:
            view = self.lib[name]
            if view.is_a("skill"):
                yield view

    def missing(self, skill: Parameter) -> list[WorkbenchError]:
        """`missing_required` of a top-level skill, computed once."""
        name = str(skill.id)
        if name not in self._missing:
            self._missing[name] = missing_required(skill)
        return self._missing[name]

    def skill_tree(self, skill: Parameter) -> Iterator[Parameter]:
        """`skill` and its sub-skills, depth-first."""
        yield from walk(skill, lambda p: list(p["skills"]) if p.is_a("skill") else [])

    def sub_skills(self) -> Iterator[Parameter]:
        """Every skill of the given skills' trees, each path once."""
        seen: set[str] = set()
        for top in self.skills():
            for skill in self.skill_tree(top):
                if skill.path not in seen:
                    seen.add(skill.path)
                    yield skill

    @cached_property
    def nodes(self) -> dict[str, list[Node]]:
        """Every definition node of every top-level id, by id (meta included)."""
        out: dict[str, list[Node]] = {}
        defs = self.lib.definitions
        for name in defs.names():
            top = defs.get(name)
            found: list[Node] = []
            stack = [top] if top is not None else []
            while stack:
                node = stack.pop()
                found.append(node)
                stack.extend(node.entries)
                if node.meta is not None:
                    stack.append(node.meta)
            out[name] = found
        return out

    @cached_property
    def prototypes(self) -> set[str]:
        """Global names some other definition uses as its prototype."""
        return {n.proto for nodes in self.nodes.values() for n in nodes if n.proto is not None}

    def template(self, name: str) -> bool:
        """A skill made to be cloned: some definition uses it as its prototype, or it is
        one of the library's core or skill library (skills/core, skills/library)."""
        if name in self.prototypes:
            return True
        node = self.lib.definitions.get(name)
        where = (node.where or "") if node is not None else ""
        if not where:
            return False
        file = Path(where.rsplit(":", 1)[0]).resolve()
        return any(d in file.parents for d in _TEMPLATE_DIRS)

    def derives_from(self, name: str, prototype: str) -> bool:
        """Whether the top-level `name`'s prototype chain holds `prototype`."""
        try:
            return any(n.id == prototype for n in self.lib.definitions.chain(name))
        except WorkbenchError:
            return False
