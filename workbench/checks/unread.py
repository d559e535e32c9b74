"""W008: a parameter defined and never referenced.

Two cases, both read from the definitions as written (no false positive on
the shipped library, which `workbench check skills` shows):

- a **skill's own parameter**: a basic member a top-level skill declares (a
  ``clone``/``type`` its prototype does not have, such as ``above`` of
  ``drive_screw``) that no reference reads -- none in the skill itself, and
  none in a skill derived from it (a clone may be the one reading it). A
  skill that names its own implementation is exempt: its class reads its
  members in Python (``statechart_skill``'s ``initial``);
- a **top-level value**: a basic parameter defined at the top level (not a
  skill), that no reference anywhere names and no definition uses as its
  prototype.

Sub-skills' members, monitors', scripts' and controllers' members are read
by their classes and are not checked.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cached_property

from ..dsl.node import CLONE, TYPE
from ..dsl.values import is_basic
from ..instantiate import python_implementation
from ..model import Parameter
from .context import Context, Warning_


class _References:
    """The first name of every reference, by top-level id of the definition writing it."""

    def __init__(self, ctx: Context) -> None:
        self.ctx = ctx

    @cached_property
    def by_top(self) -> dict[str, set[str]]:
        return {name: {n.ref.split(".")[0] for n in nodes if n.ref}
                for name, nodes in self.ctx.nodes.items()}

    @cached_property
    def anywhere(self) -> set[str]:
        return {r for refs in self.by_top.values() for r in refs}

    def read_in(self, skill: str) -> set[str]:
        """Names read by references in `skill` and in the skills derived from it."""
        out: set[str] = set()
        for name, refs in self.by_top.items():
            if name == skill or self.ctx.derives_from(name, skill):
                out |= refs
        return out


def check(ctx: Context) -> Iterator[Warning_]:
    refs = _References(ctx)
    for name in ctx.ids:
        view = ctx.lib[name]
        if view.is_a("skill"):
            yield from _skill_members(ctx, view, refs)
        elif _is_basic(view) and name not in ctx.prototypes and name not in refs.anywhere:
            yield Warning_("W008", f"{name} ({view.prototype}) is defined but nothing "
                           "references it", view.where)


def _skill_members(ctx: Context, skill: Parameter, refs: _References) -> Iterator[Warning_]:
    node = ctx.lib.definitions.get(str(skill.id))
    proto = skill.prototype
    if node is None or proto is None or proto not in ctx.lib:
        return
    base = ctx.lib[proto]
    if python_implementation(skill) != python_implementation(base):
        return  # its own class may read its members
    read: set[str] | None = None
    for entry in node.entries:
        if entry.tag not in (CLONE, TYPE) or entry.id is None or entry.id in base:
            continue
        member = skill[entry.id]
        if not _is_basic(member):
            continue
        read = refs.read_in(str(skill.id)) if read is None else read
        if entry.id not in read:
            yield Warning_("W008", f"{member.path} ({member.prototype}) is declared but no "
                           f"reference reads it (nothing in {skill.id} or the skills made "
                           "from it uses its value)", entry.where)


def _is_basic(view: Parameter) -> bool:
    kind = view.kind
    return kind is not None and is_basic(kind) and not view.is_reference
