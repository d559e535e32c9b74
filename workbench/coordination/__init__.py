"""Coordination: skills as hierarchical statechart states (DESIGN §7)."""

from .concurrency import ConcurrencySkill
from .cycle import Cycle
from .sequence import SequenceSkill
from .skill import BuildContext, Skill, build_skill, dispatch
from .statechart import StatechartSkill

__all__ = ["BuildContext", "ConcurrencySkill", "Cycle", "SequenceSkill", "Skill",
           "StatechartSkill", "build_skill", "dispatch"]
