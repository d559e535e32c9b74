"""What a run returns: the final event, durations, and a per-cycle trace for plots."""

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
        self.time.append(time)
        self.path.append(path)
        self.q.append(q.copy())
        self.qdot.append(qdot.copy())
        self.wrench.append(wrench.copy())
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


@dataclass
class RunResult:
    """The outcome of a run. ``event`` is the event the skill ended with; None when
    the run timed out, was paused at a breakpoint, or was stopped (``status``
    says which: ``ended``, ``timed out``, ``paused``, ``stopped``)."""

    event: str | None
    sim_time: float
    cycles: int
    wall_time: float
    trace: Trace
    frames: dict[str, dict[str, list[float]]] = field(default_factory=dict)
    bodies: dict[str, dict[str, list[float]]] = field(default_factory=dict)
    max_wrench: dict[str, float] = field(default_factory=dict)
    message: str | None = None
    status: str = "ended"

    @property
    def realtime_factor(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else float("inf")

    def plot(self, coordinates: list[str] | None = None) -> Any:
        """Task errors, force and q̇ over time with the events marked (a matplotlib figure)."""
        from .plot import plot_run
        return plot_run(self, coordinates)

    def to_json(self) -> dict[str, Any]:
        """The ``workbench run --json`` object (DESIGN §11)."""
        return {"event": self.event, "sim_time": round(self.sim_time, 6), "cycles": self.cycles,
                "frames": self.frames, "bodies": self.bodies, "max_wrench": self.max_wrench}

    def __repr__(self) -> str:
        ended = f"ended with '{self.event}'" if self.event else self.status
        return (f"<RunResult {ended} after {self.sim_time:.3f} s simulated, {self.cycles} cycles, "
                f"{self.realtime_factor:.1f}× real time>")
