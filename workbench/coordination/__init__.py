"""Coordination: skills as hierarchical statechart states (DESIGN §7).

- `Skill` (skill.py): a state; its spec `SkillSpec`, built once into a
  runtime skill by `build_skill`. Composites: `SequenceSkill` (sequence.py),
  `ConcurrencySkill` (concurrency.py), `StatechartSkill` (statechart.py).
- interpreter.py: the rules of the statechart (which events a cycle raises,
  run-to-completion, stale events, how an event leaves a state), applied by
  `raised_events` and `process_events`.
- events.py: the events with a meaning of their own (`SUCCEEDED`, `ERROR`).
- `Cycle` (cycle.py): what a control cycle offers skills and components.
"""

from .concurrency import ConcurrencySkill
from .cycle import Cycle
from .events import ERROR, SUCCEEDED
from .interpreter import Raised, dispatch, process_events, raised_events
from .sequence import SequenceSkill
from .skill import (
    BuildContext,
    ComponentSpec,
    Skill,
    SkillScope,
    SkillSpec,
    TransitionSpec,
    build_skill,
)
from .statechart import StatechartSkill

__all__ = ["ERROR", "SUCCEEDED", "BuildContext", "ComponentSpec", "ConcurrencySkill", "Cycle",
           "Raised", "SequenceSkill", "Skill", "SkillScope", "SkillSpec", "StatechartSkill",
           "TransitionSpec", "build_skill", "dispatch", "process_events", "raised_events"]
