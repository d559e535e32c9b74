"""What one control cycle returns (`Stack.solve`): q̇, whether it is safe, and the
per-level priority report, computed when first read."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from .solver import LevelReport, PrioritySolver


@dataclass(slots=True)
class SolveResult:
    """What one cycle commands, and why.

    ``levels`` (the per-level report) is computed when first read, from the
    rows kept with the result (copies of the hierarchical solve's stacked rows,
    made for that solve alone), and a trace or viewer that reads the report gets
    the same figures as an eager one.
    """

    qdot: np.ndarray
    """Arm joint velocities (rad/s), order of the tree's joints; zeros when not ok."""
    ok: bool
    status: str
    """``"optimal"``, or what failed (the coordination layer raises ``error``)."""
    _levels: list[LevelReport] | None = None
    # the report's inputs, until it is read: slots, not a tuple, so that a trace keeping
    # every cycle's result keeps one new object a cycle (fewer for the garbage collector)
    _solver: PrioritySolver | None = field(default=None, repr=False)
    _stacked: np.ndarray | None = field(default=None, repr=False)
    _velocity: np.ndarray | None = field(default=None, repr=False)
    _lower: np.ndarray | None = field(default=None, repr=False)  # bound rows' lower ends
    _counts: Sequence[int] = field(default=(), repr=False)
    _names: Sequence[tuple[str, ...]] = field(default=(), repr=False)

    @property
    def levels(self) -> list[LevelReport]:
        """Per task level, highest first (see `LevelReport`)."""
        if self._levels is None:
            if self._solver is None:
                self._levels = []
            else:
                stacked, velocity = self._stacked, self._velocity
                assert stacked is not None and velocity is not None
                jacobians, velocities, end = [], [], 0
                lower = self._lower
                lowers: list[np.ndarray] | None = None if lower is None else []
                for k in self._counts:  # the levels' rows, as views of the stacked ones
                    jacobians.append(stacked[end:end + k])
                    velocities.append(velocity[end:end + k])
                    if lowers is not None and lower is not None:
                        lowers.append(lower[end:end + k])
                    end += k
                self._levels = self._solver.level_reports(jacobians, velocities, self.qdot,
                                                          self._names, lowers)
                self._solver = self._stacked = self._velocity = self._lower = None
        return self._levels
