"""What a run returns: the final event and what raised it, durations, a per-cycle
trace for plots, the recording that replays it in a viewer, and what it ran
with (`RunSetup`). ``result.save(path)`` keeps it all in one Parquet file and
``RunResult.load(path)`` reads it back (`workbench.execution.run_file`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..caller import caller_place
from ..errors import WorkbenchError
from .run_setup import RunSetup, made
from .trace import Trace


@dataclass(frozen=True)
class Cause:
    """What raised the event a run ended with.

    ``kind`` says who raised it: a ``monitor`` (its condition held), a
    ``script``, a ``skill`` (a composite with nothing to run ends at once), the
    ``solver`` (no joint velocity satisfied the priority stack, or the one found
    would break a joint limit), the ``robot`` (a reading that is not finite, a
    joint that jumped, a read that raised) or ``safety`` (the contact force over
    the robot's ``max_contact_force``: ``force_limit_exceeded``). ``detail`` is
    the fault's text when an exception ended the run (the event is then
    ``error``), or the solver's status. ``event`` is the event as raised; a
    statechart's transition may have turned it into another on the way up
    (``RunResult.event``). ``skill`` is the raising skill's active path
    (``pick_and_place/grasp``); ``component``, ``path`` and ``where`` name the
    component (or the skill) and the file:line of its parameter.
    """

    kind: str
    event: str
    skill: str
    time: float
    component: str | None = None
    path: str | None = None
    where: str | None = None
    detail: str | None = None

    def describe(self, final: str | None = None) -> str:
        """``skills/library/scripts.xml:73: grasp_failed raised by monitor 'stopped' of
        pick_and_place/grasp at 3.11 s``."""
        place = f"{self.where}: " if self.where else ""
        if self.kind in ("monitor", "script"):
            by = f"{self.kind} '{self.component}' of {self.skill}"
        elif self.kind == "solver":
            by = f"the solver (tasks of {self.skill})"
        else:
            by = self.skill if self.detail else f"{self.skill} (nothing to run)"
        text = f"{place}{self.event} raised by {by} at {self.time:.2f} s"
        if self.detail:
            text += f": {self.detail}"
        if final is not None and final != self.event:
            text += f"; the run ended with '{final}'"
        return text

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "event": self.event, "skill": self.skill,
                "time": round(self.time, 6), "component": self.component, "path": self.path,
                "where": self.where, "detail": self.detail}


@dataclass
class RunResult:
    """The outcome of a run. ``event`` is the event the skill ended with; None when
    the run timed out, was paused at a breakpoint, or was stopped (``status``
    says which: ``ended``, ``timed out``, ``paused``, ``stopped``). ``cause``
    says what raised the final event (None unless ended); ``message`` says it in
    one line (or where the run timed out, paused or stopped). ``recording``
    holds the run's frames for `replay` and `save_html` (a
    `workbench.viz.recording.Recording`, kept by the session; None for a loop
    run without one). ``devices`` says what the scene's peripherals did
    (`workbench.sim.world.World.devices`, filled in by the session); ``setup``
    what it ran with (`RunSetup`, filled in by the session; None for a loop run
    without one)."""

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
    cause: Cause | None = None
    recording: Any = field(default=None, repr=False, compare=False)
    devices: dict[str, dict[str, Any]] = field(default_factory=dict)
    setup: RunSetup | None = None

    @property
    def realtime_factor(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else float("inf")

    def plot(self, coordinates: list[str] | None = None) -> Any:
        """Task errors, force and q̇ over time with the events marked (a matplotlib figure)."""
        from .plot import plot_run
        return plot_run(self.trace, self.event, self.sim_time, coordinates)

    def replay(self, viewer: Any) -> None:
        """Play the run in `viewer` (a `wb.Viewer`) as an animation with its scrubber."""
        self._recorded().replay(viewer)

    def save_html(self, path: str | Path) -> Path:
        """Write the replay as one self-contained HTML file (opens offline, fetches
        nothing); returns its path."""
        return self._recorded().save_html(path)

    def save(self, path: str | Path) -> Path:
        """Write the run to one Parquet file (`workbench.execution.run_file`): the trace
        a row a cycle, and in its metadata the events, final frames, outcome, the
        recording for `replay`, and what it ran with (`setup`). A path without a
        suffix gets ``.parquet``; any other suffix is kept. Returns the path written.

        >>> result.save("runs/approach")   # doctest: +SKIP
        PosixPath('runs/approach.parquet')
        """
        from .run_file import write
        return write(self, Path(path), caller_place())

    @classmethod
    def load(cls, path: str | Path) -> RunResult:
        """A run saved with `save`, as it was: events, trace, frames, outcome, setup;
        `plot` and `replay` work on it (``wall_time`` is the original run's).

        Raises:
            WorkbenchError: naming the file: it does not exist, is not a Parquet
                file, is not a saved run, or was written by a newer workbench.
        """
        from .run_file import read
        return read(Path(path), caller_place(), cls._of_fields)

    @classmethod
    def _of_fields(cls, fields: dict[str, Any]) -> RunResult:
        cause = fields.pop("cause")
        return cls(**fields, cause=made(Cause, cause) if cause is not None else None)

    def _recorded(self) -> Any:
        if self.recording is None:
            raise WorkbenchError("this run was not recorded (run it in a wb.Session to "
                                 "replay it)", caller_place())
        return self.recording

    def to_json(self) -> dict[str, Any]:
        """The ``workbench run --json`` object (DESIGN §11); a run that did not succeed
        also has ``cause`` (`Cause.to_json`, null for a timeout) and ``message``."""
        out: dict[str, Any] = {
            "event": self.event, "sim_time": round(self.sim_time, 6), "cycles": self.cycles,
            "frames": self.frames, "bodies": self.bodies, "max_wrench": self.max_wrench,
            "devices": self.devices}
        if self.event != "succeeded":
            out["cause"] = self.cause.to_json() if self.cause is not None else None
            out["message"] = self.message
        return out

    def __repr__(self) -> str:
        ended = f"ended with '{self.event}'" if self.event else self.status
        kept = self.trace.kept()  # a long run's trace keeps its last cycles
        return (f"<RunResult {ended} after {self.sim_time:.3f} s simulated, {self.cycles} cycles, "
                f"{self.realtime_factor:.1f}× real time" + (f"; trace: {kept}>" if kept else ">"))
