"""``frame_list_script`` and ``next_frame_script``: one frame stands for each of a
list in turn (skills/library/assembly.xml; the screwdriving statechart).

A statechart cannot iterate over a list of frames; a frame can stand for its
current item. ``frame_list_script``, held by the statechart, makes the frame
`frame` when the statechart starts and removes it when it stops; the states
it contains target `frame`. A state holding ``next_frame_script`` (for the
same `frame`) moves the frame onto the list's next item when it starts, and
its ``frame_list_monitor`` (`workbench.components.monitors.frame_list`) then
says whether there was one. The list's place is kept by the list script, for
the whole run of the statechart that holds it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...errors import WorkbenchError
from ...instantiate import natives
from ..base import Script, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill, SkillScope
    from ...kinematics import FrameTree
    from ...model import Parameter

LIST_PROTOTYPE = "frame_list_script"


class FrameListScript(Script):
    """Makes frame `frame` (at `parent` until the first `advance`) for the skill's
    lifetime; `advance` puts it on the next of `frames`, fixed to `parent`."""

    @classmethod
    def frames_made(cls, arguments: dict[str, Any]) -> tuple[str, ...]:
        frame = arguments.get("frame")
        return (frame,) if frame else ()

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        if not arguments.get("frame") or not arguments.get("parent"):
            raise ValueError("frame and parent must be defined")
        frames = list(arguments.get("frames") or [])
        for name in [*frames, arguments["parent"]]:
            if name not in skill.frames or name == arguments["frame"]:
                if name in frames:   # named where the list was set (a reference's target)
                    source = param.explain("frames").source
                    at = f" (in {source.path})" if source and source.path != param.path \
                        else ""
                    raise WorkbenchError(f"{param.path}.frames: unknown frame '{name}'{at}",
                                         source.where if source else param.where)
                raise problem(param, f"unknown frame '{name}'")
        arguments["frames"] = frames
        return arguments

    def __init__(self, frames: list[str], frame: str, parent: str) -> None:
        self.frames, self.frame, self.parent = list(frames), frame, parent
        self.index = -1
        self._made = False

    @property
    def current(self) -> str | None:
        """The item `frame` stands for now (None before the first and after the last)."""
        return self.frames[self.index] if 0 <= self.index < len(self.frames) else None

    def start(self, cycle: Cycle) -> None:
        if self.frame in cycle.tree:
            raise self.error(f"frame '{self.frame}' exists already")
        cycle.tree.copy_frame(self.frame, self.parent, self.parent)
        self._made = True
        self.index = -1

    def advance(self, tree: FrameTree) -> str | None:
        """Put `frame` on the next item and return its name; None once the list is done."""
        self.index = min(self.index + 1, len(self.frames))
        item = self.current
        if item is not None and self._made:
            tree.remove_frame(self.frame)
            tree.copy_frame(self.frame, item, self.parent)
        return item

    def stop(self, cycle: Cycle) -> None:
        if self._made:
            cycle.tree.remove_frame(self.frame)
            self._made = False


def find_frame_list(skill: Skill, frame: str) -> FrameListScript | None:
    """The list script making `frame` in `skill` or the nearest skill enclosing it."""
    s: Skill | None = skill
    while s is not None:
        for script in s.scripts:
            if isinstance(script, FrameListScript) and script.frame == frame:
                return script
        s = s.parent
    return None


def check_frame_list(param: Parameter, skill: SkillScope, frame: str | None) -> None:
    """When the spec is built: a ``frame_list_script`` making `frame` is held by the
    skill of `param` or one enclosing it, else a `WorkbenchError` at `param`."""
    if not frame:
        raise ValueError("frame is undefined")
    p: Any = skill.param
    while p is not None:
        if "scripts" in p:
            for script in p["scripts"]:
                if script.is_a(LIST_PROTOTYPE) and "frame" in script \
                        and script["frame"].value == frame:
                    return
        p = p.enclosing
    raise problem(param, f"no {LIST_PROTOTYPE} makes frame '{frame}' in {skill.path} or "
                         "the skills enclosing it")


class NextFrameScript(Script):
    """At start, puts `frame` on the next item of the list that makes it (the
    ``frame_list_script`` of this skill or of one enclosing it)."""

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        check_frame_list(param, skill, arguments.get("frame"))
        return arguments

    def __init__(self, frame: str) -> None:
        self.frame = frame
        self.item: str | None = None

    def start(self, cycle: Cycle) -> None:
        found = find_frame_list(self.skill, self.frame)
        if found is None:
            raise self.error(f"no {LIST_PROTOTYPE} makes frame '{self.frame}' here")
        self.item = found.advance(cycle.tree)
