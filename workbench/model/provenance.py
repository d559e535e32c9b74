"""Provenance records (DESIGN §3.8): what `explain()` and `diff()` answer.

Plain data; `explain.py` computes them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass
class Step:
    """One definition read on the way to a value."""

    path: str
    what: str          # "reference 'axes'", "value", "defined", …
    where: str | None  # file:line
    prototype: str | None  # the top-level definition that holds it

    def __str__(self) -> str:
        by = f" in {self.prototype}" if self.prototype else ""
        at = f" at {self.where}" if self.where else ""
        return f"{self.path}: {self.what}{at}{by}"


@dataclass
class Explanation:
    """The answer of `Parameter.explain()`: the value, and the steps that gave it."""

    path: str
    value: Any
    steps: list[Step]

    @property
    def source(self) -> Step | None:
        """The step that set the value (None when undefined)."""
        for step in reversed(self.steps):
            if step.what.startswith("set"):
                return step
        return None

    def __str__(self) -> str:
        lines = [f"{self.path} = {self.value!r}"]
        lines += [f"  {'→ ' if i else ''}{s}" for i, s in enumerate(self.steps)]
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_pretty_(self, p: Any, cycle: bool) -> None:
        p.text(str(self))


@dataclass
class Change:
    """One edit a clone makes against its prototype."""

    path: str
    before: Any
    after: Any
    where: str | None

    def __str__(self) -> str:
        return f"{self.path}: {self.before!r} → {self.after!r}  ({self.where})"
