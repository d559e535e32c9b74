"""The per-cycle record of a run (time, active skill path, q, q̇, wrench, task errors,
solver report) and its events, for plots."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class Trace:
    """Per control cycle: time, active skill path, q, commanded q̇, tared wrench,
    task errors, the solve (`levels(i)`: the priority stack's report), and the
    events raised (``(time, skill path, event)``)."""

    time: list[float] = field(default_factory=list)
    path: list[str] = field(default_factory=list)
    q: list[np.ndarray] = field(default_factory=list)
    qdot: list[np.ndarray] = field(default_factory=list)
    wrench: list[np.ndarray] = field(default_factory=list)
    errors: list[dict[str, float]] = field(default_factory=list)
    solves: list[Any] = field(default_factory=list)
    events: list[tuple[float, str, str]] = field(default_factory=list)

    def append(self, time: float, path: str, q: np.ndarray, qdot: np.ndarray,
               wrench: np.ndarray, errors: dict[str, float], solve: Any) -> None:
        """One cycle's row. `q` and `qdot` are copied (a driver or the solver may reuse
        its arrays); `wrench` is kept as given: the tared wrench (`Cycle.wrench`) is
        a new array every time it is read."""
        self.time.append(time)
        self.path.append(path)
        self.q.append(q.copy())
        self.qdot.append(qdot.copy())
        self.wrench.append(wrench)
        self.errors.append(errors)
        self.solves.append(solve)

    def levels(self, i: int) -> list[Any]:
        """The priority stack's report of cycle `i`: per level, tasks, residual, rank,
        whether it was sacrificed (computed when first asked for)."""
        return self.solves[i].levels

    def __len__(self) -> int:
        return len(self.time)

    def arrays(self) -> dict[str, np.ndarray]:
        """The numeric columns as arrays (``time``, ``q``, ``qdot``, ``wrench``)."""
        n = len(self.q[0]) if self.q else 0
        return {
            "time": np.asarray(self.time),
            "q": np.asarray(self.q).reshape(-1, n),
            "qdot": np.asarray(self.qdot).reshape(-1, n),
            "wrench": np.asarray(self.wrench).reshape(-1, 6),
        }

    def error(self, coordinate: str) -> np.ndarray:
        """One coordinate's task error over time (NaN where no task controlled it)."""
        return np.array([e.get(coordinate, np.nan) for e in self.errors])


