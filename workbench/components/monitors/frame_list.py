"""``frame_list_monitor``: whether a frame list has a current item (the choice of
a statechart that works through a list of frames;
`workbench.components.scripts.frame_list`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from ...instantiate import natives
from ..base import Monitor
from ..scripts.frame_list import LIST_PROTOTYPE, FrameListScript, check_frame_list, find_frame_list

if TYPE_CHECKING:
    from ...coordination.cycle import Cycle
    from ...coordination.skill import SkillScope
    from ...model import Parameter


class FrameListMonitor(Monitor):
    """Raises `event` (default ``next``) while the list making `frame` (the
    ``frame_list_script`` of this skill or of one enclosing it) stands on an
    item, `done_event` (default ``done``) once it has passed its last one.
    Checked after the skill's scripts started: with a ``next_frame_script`` in
    the same skill, in the cycle the skill starts."""

    DEFAULT_EVENT = "next"
    DEFAULT_DONE_EVENT = "done"

    @classmethod
    def events(cls, values: Mapping[str, Any]) -> list[str]:
        found = super().events(values)
        done = values.get("done_event") or cls.DEFAULT_DONE_EVENT
        return found if done in found else [*found, done]

    @classmethod
    def specify(cls, param: Parameter, skill: SkillScope) -> dict[str, Any]:
        arguments = natives(param)
        check_frame_list(param, skill, arguments.get("frame"))
        return arguments

    def __init__(self, frame: str, event: str | None = None,
                 done_event: str | None = None) -> None:
        super().__init__(event)
        self.frame = frame
        self.done_event = done_event or self.DEFAULT_DONE_EVENT
        self._list: FrameListScript | None = None

    def start(self, cycle: Cycle) -> None:
        self._list = find_frame_list(self.skill, self.frame)
        if self._list is None:
            raise self.error(f"no {LIST_PROTOTYPE} makes frame '{self.frame}' here")

    def check(self, cycle: Cycle) -> str | None:
        assert self._list is not None
        return self.event if self._list.current is not None else self.done_event
