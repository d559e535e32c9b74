"""``temp_frame_script`` (Listing 5): a temporary copy of a frame for the skill's lifetime."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..base import Script

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import Skill


class TempFrameScript(Script):
    """At start, copies frame `source` as the new frame `frame`, fixed to `parent`
    (``hold_pose``: the tool's pose, fixed to the robot's base, so the robot keeps
    it); at stop, removes it."""

    def __init__(self, frame: str | None = None, source: str | None = None,
                 parent: str | None = None) -> None:
        if not frame or not source or not parent:
            raise ValueError("frame, source and parent must be defined")
        self.frame, self.source, self.parent = frame, source, parent
        self._made = False

    def frames(self) -> list[str]:
        return [self.frame]

    def bind(self, skill: Skill) -> None:
        tree = skill.build.tree
        for name in (self.source, self.parent):
            if name not in tree:
                raise self.error(f"unknown frame '{name}'")

    def start(self, cycle: Cycle) -> None:
        if self.frame in cycle.tree:
            raise self.error(f"frame '{self.frame}' exists already")
        cycle.tree.copy_frame(self.frame, self.source, self.parent)
        self._made = True

    def stop(self, cycle: Cycle) -> None:
        if self._made:
            cycle.tree.remove_frame(self.frame)
            self._made = False
