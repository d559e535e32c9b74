"""``temp_frame_script`` (Listing 5): a temporary copy of a frame for the skill's lifetime."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Script, problem

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class TempFrameScript(Script):
    """At start, copies frame `source` as the new frame `frame`, fixed to `parent`
    (``hold_pose``: the tool's pose, fixed to the robot's base, so the robot keeps
    it); at stop, removes it."""

    @classmethod
    def frames_made(cls, arguments: dict[str, Any]) -> tuple[str, ...]:
        frame = arguments.get("frame")
        return (frame,) if frame else ()

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        if not all(arguments.get(k) for k in ("frame", "source", "parent")):
            raise ValueError("frame, source and parent must be defined")
        for name in (arguments["source"], arguments["parent"]):
            if name not in skill.frames:
                raise problem(param, f"unknown frame '{name}'")
        return arguments

    def __init__(self, frame: str, source: str, parent: str) -> None:
        self.frame, self.source, self.parent = frame, source, parent
        self._made = False

    def start(self, cycle: Cycle) -> None:
        if self.frame in cycle.tree:
            raise self.error(f"frame '{self.frame}' exists already")
        cycle.tree.copy_frame(self.frame, self.source, self.parent)
        self._made = True

    def stop(self, cycle: Cycle) -> None:
        if self._made:
            cycle.tree.remove_frame(self.frame)
            self._made = False
