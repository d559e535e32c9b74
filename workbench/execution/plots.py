"""Plots of a finished run (matplotlib): what a picture says better than numbers.

Each function takes a `RunResult` or its `Trace` and returns a matplotlib
figure (drawn on given axes when `ax` is passed):

- `plot_wrench`: forces and torques -- the sensor's (tared, sensor frame),
  and what each ``threshold_monitor`` measured (at its skill's feature frame)
  against its threshold, over the time its skill ran;
- `plot_task_errors`: one panel per task (named by its parameter path), its
  coordinates' |errors| with the thresholds of the ``control_error_monitor``
  of its skill (a logarithmic axis: a 0.3 m start and a 1 mm threshold both
  show, and an error is under its threshold where its line is under the dashed
  one);
- `plot_joint_velocities`: commanded q̇ per joint against the robot's limits;
- `plot_timeline`: the active skill path over time, each stretch labelled with
  the event that ended it and where the run went next (`segments`);
- `overview`: all of it in one figure, the x axes shared (what the scrubber
  shows), and `add_cursor`/`move_cursor`: a vertical line at a time on every
  axis.

The priority stack of one cycle is `workbench.execution.plots_stack.stack_report`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..kinematics.loop import WRENCH_COMPONENTS

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    from .trace import Trace, Watch

FORCES = ("fx", "fy", "fz", "force")
TORQUES = ("tx", "ty", "tz", "torque")


def trace_of(run: Any) -> Trace:
    """The trace of a `RunResult` (or the trace itself)."""
    return getattr(run, "trace", run)


def task_label(task: str) -> str:
    """A task as the active path names its skill, without the root:
    ``above: tracking_task`` for ``my_approach.skills.above.tasks.tracking_task``,
    ``screw_1/retract: tracking_task``; a root skill's task keeps the root's id."""
    skill, _sep, name = task.rpartition(".tasks.")
    if not skill:
        return task
    parts = skill.split(".skills.")
    return f"{'/'.join(parts[1:]) or parts[0]}: {name}"


def _figure(ax: Axes | None, rows: int = 1, height: float = 2.4) -> tuple[Figure, list[Axes]]:
    import matplotlib.pyplot as plt

    if ax is not None:
        return ax.figure, [ax]  # type: ignore[return-value]
    fig, axes = plt.subplots(rows, 1, sharex=True, figsize=(8, height * rows), squeeze=False)
    return fig, list(axes[:, 0])


def _span(t: np.ndarray, values: np.ndarray) -> tuple[float, float] | None:
    seen = np.flatnonzero(np.isfinite(values))
    return (float(t[seen[0]]), float(t[seen[-1]])) if seen.size else None


def _thresholds(ax: Axes, watch: Watch, span: tuple[float, float], color: Any) -> None:
    """The threshold as dashed lines over `span` (both signs for an abs_ comparison)."""
    values = [watch.threshold]
    if watch.comparison.startswith("abs_"):
        values.append(-watch.threshold)
    ax.hlines(values, *span, colors=[color], linestyles="--", lw=1.0)


def measured(trace: Trace, monitor: str) -> np.ndarray:
    """What threshold monitor `monitor` (its parameter path) measured each cycle, NaN
    while its skill did not run."""
    return np.array([row.get(monitor, np.nan) for row in trace.measured])


def wrench_rows(run: Any) -> int:
    """Panels `plot_wrench` draws: force, torque, and one for thresholds on feature
    coordinates when a monitor holds one."""
    trace = trace_of(run)
    return 2 + any(w.kind == "threshold" and w.coordinate not in FORCES + TORQUES
                   for w in trace.watches)


def plot_wrench(run: Any, axes: list[Axes] | None = None) -> Figure:
    """Forces, torques (and watched feature coordinates, `wrench_rows`): the sensor's
    wrench, thin; each threshold monitor's measurement, bold, with its threshold
    dashed in the same colour over the time its skill ran."""
    trace = trace_of(run)
    given = axes
    fig, axes = _figure(None, wrench_rows(trace)) if axes is None else (axes[0].figure, axes)
    t = np.asarray(trace.time)
    wrench = trace.arrays()["wrench"]
    panels = [(axes[0], FORCES, "force (N)"), (axes[1], TORQUES, "torque (Nm)")]
    for offset, (ax, _names, _unit) in enumerate(panels):
        for k in range(3):
            name = WRENCH_COMPONENTS[3 * offset + k]
            ax.plot(t, wrench[:, 3 * offset + k], lw=0.7, alpha=0.6, label=f"sensor {name}")
    if len(axes) > 2:
        panels.append((axes[2], (), "watched coordinate"))
    for watch in trace.watches:
        if watch.kind != "threshold":
            continue
        ax = next((a for a, names, _u in panels if watch.coordinate in names), panels[-1][0])
        if ax is axes[1] and watch.coordinate not in TORQUES:
            continue  # a feature coordinate, but no panel for them was given
        values = measured(trace, watch.monitor)
        span = _span(t, values)
        if span is not None:
            (line,) = ax.plot(t, values, lw=1.8, label=_watch_label(watch))
            _thresholds(ax, watch, span, line.get_color())
    for ax, _names, unit in panels:
        ax.set_ylabel(unit, fontsize="small")
        _legend(ax)
    axes[-1].set_xlabel("time (s)")
    if given is None:  # a figure of its own: room for the legends beside it
        fig.tight_layout()
    return fig


def _legend(ax: Axes, ncol: int = 1) -> None:
    """Beside the axis, not over the curves."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="x-small",
                  ncol=ncol, borderaxespad=0.0)


def _watch_label(watch: Watch) -> str:
    sign = {"greater": ">", "less": "<", "abs_greater": "|·| >", "abs_less": "|·| <"}
    return (f"{watch.skill.rsplit('.', 1)[-1]}.{watch.name}: {watch.coordinate} "
            f"{sign.get(watch.comparison, watch.comparison)} {watch.threshold:g}")


def plot_task_errors(run: Any, tasks: list[str] | None = None) -> Figure:
    """One panel per task (all, or those named as `Trace.error` takes them): each
    coordinate's |error| (desired - actual) while the task ran, and the control error
    monitor's thresholds of its skill dashed in the same colour."""
    trace = trace_of(run)
    names = [trace.task_named(n) for n in (trace.tasks() if tasks is None else tasks)]
    fig, axes = _figure(None, max(len(names), 1), 1.8)
    t = np.asarray(trace.time)
    for ax, task in zip(axes, names, strict=False):
        draw_task(ax, trace, task, t)
        ax.set_title(task_label(task), fontsize="small", loc="left")
        _legend(ax, 2)
    if not names:
        axes[0].text(0.5, 0.5, "no task ran", transform=axes[0].transAxes, ha="center")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    return fig


TINY = 1e-7
"""|error| below this is drawn at it (a logarithmic axis has no zero)."""


def draw_task(ax: Axes, trace: Trace, task: str, t: np.ndarray,
              color: Any = None) -> None:
    """A task's |error| per coordinate on `ax` (logarithmic), the thresholds of its
    skill's control error monitor dashed. With `color`, all in that colour, labelled
    once by the task; else a colour and a label per coordinate."""
    skill = task.rpartition(".tasks.")[0]
    for k, coordinate in enumerate(trace.coordinates(task)):
        values = trace.error(coordinate, task)
        label = (task_label(task) if k == 0 else None) if color is not None else coordinate
        (line,) = ax.plot(t, np.maximum(np.abs(values), TINY), lw=1.0, color=color,
                          label=label)
        span = _span(t, values)
        for watch in trace.watches:
            if (watch.kind == "control_error" and watch.skill == skill
                    and watch.coordinate == coordinate and span is not None):
                ax.hlines(watch.threshold, *span, colors=[line.get_color()],
                          linestyles="--", lw=1.0)
    ax.set_yscale("log")
    ax.set_ylabel("|error|", fontsize="small")


def plot_joint_velocities(run: Any, ax: Axes | None = None) -> Figure:
    """Commanded q̇ per joint (rad/s), its velocity limits dashed in the same colour."""
    trace = trace_of(run)
    standalone = ax is None
    fig, (ax,) = _figure(ax, 1, 3.0)
    t = np.asarray(trace.time)
    qdot = trace.arrays()["qdot"]
    robot = trace.robot
    names = list(robot.joints) if robot is not None else [f"q{j + 1}" for j in
                                                          range(qdot.shape[1])]
    for j in range(qdot.shape[1]):
        (line,) = ax.plot(t, qdot[:, j], lw=1.0, label=names[j])
        if robot is not None and t.size:
            limit = robot.velocity_limit[j]
            ax.hlines([limit, -limit], t[0], t[-1], colors=[line.get_color()],
                      linestyles="--", lw=0.8)
    if robot is not None and qdot.size:
        ratio = np.max(np.abs(qdot) / np.asarray(robot.velocity_limit))
        ax.set_title(f"joint velocities (limits dashed): the peak at {100 * ratio:.0f} % "
                     "of its limit", fontsize="small", loc="left")
    ax.set_ylabel("q̇ (rad/s)", fontsize="small")
    _legend(ax)
    if standalone:  # a figure of its own: room for the legends beside it
        fig.tight_layout()
    return fig


@dataclass(frozen=True)
class Segment:
    """A stretch of the run with one active skill path, and what ended it."""

    path: str
    start: float
    end: float
    """The time of its last cycle."""
    events: tuple[tuple[str, str], ...]
    """``(skill parameter path, event)`` raised in its last cycle (none: it ran to
    the end of the trace)."""
    next: str | None
    """The active path after it (None: the run ended or stopped there)."""

    def ended_by(self) -> str:
        """``above: succeeded → my_approach/onto``."""
        if not self.events:
            return "…"
        said = ", ".join(f"{s.rsplit('.', 1)[-1]}: {e}" for s, e in self.events)
        return f"{said} → {self.next}" if self.next else said


def segments(run: Any) -> list[Segment]:
    """The run as stretches of one active path, each ended by the events of its last
    cycle (a transition back to the same state starts a new stretch too)."""
    trace = trace_of(run)
    t = np.asarray(trace.time)
    if not t.size:
        return []
    by_cycle: dict[int, list[tuple[str, str]]] = {}
    for when, skill, event in trace.events:  # the cycle the event was raised in
        i = int(np.searchsorted(t, when + 1e-9, side="right")) - 1
        if i < 0 and trace.dropped:  # raised in a cycle the trace's window left out
            continue
        by_cycle.setdefault(max(i, 0), []).append((skill, event))
    out: list[Segment] = []
    start = 0
    paths = trace.path
    for i in range(len(t)):
        last = i == len(t) - 1
        if last or i in by_cycle or paths[i + 1] != paths[i]:
            nxt = None if last else paths[i + 1]
            out.append(Segment(paths[i], float(t[start]), float(t[i]),
                               tuple(by_cycle.get(i, ())), nxt))
            start = i + 1
    return out


def plot_timeline(run: Any, ax: Axes | None = None) -> Figure:
    """One row per active path, a bar per stretch, the events that ended it at its end
    (the next stretch's row says where the run went)."""
    trace = trace_of(run)
    parts = segments(trace)
    rows = list(dict.fromkeys(s.path for s in parts))
    standalone = ax is None
    fig, (ax,) = _figure(ax, 1, 0.6 + 0.22 * len(rows))
    dt = trace.time[1] - trace.time[0] if len(trace.time) > 1 else 0.0
    for s in parts:
        y = rows.index(s.path)
        ax.broken_barh([(s.start, s.end - s.start + dt)], (y - 0.35, 0.7),
                       facecolors=f"C{y % 10}", alpha=0.7)
        if s.events:
            text = ", ".join(f"{k.rsplit('.', 1)[-1]}: {e}" for k, e in s.events)
            ax.annotate(text, (s.end + dt, y), fontsize="x-small", va="center",
                        xytext=(3, 0), textcoords="offset points")
    ax.set_yticks(range(len(rows)), [_short(r) for r in rows], fontsize="x-small")
    ax.set_ylim(len(rows) - 0.5, -0.5)
    ax.set_xlabel("time (s)")
    ax.set_title("active skills", fontsize="small", loc="left")
    if standalone:  # a figure of its own: room for the legends beside it
        fig.tight_layout()
    return fig


def _short(path: str) -> str:
    """An active path without its root (every row has it): ``touch/(move | hold)``."""
    return path.split("/", 1)[1] if "/" in path else (path or "(idle)")


def overview(run: Any, title: str | None = None, fig: Figure | None = None) -> Figure:
    """Forces, torques (watched coordinates), the task errors (a colour per task),
    q̇ against its limits and the timeline, on one time axis. Drawn in `fig` when
    given (a figure pyplot does not manage: the scrubber's), else in a new pyplot
    figure."""
    trace = trace_of(run)
    wrench = wrench_rows(trace)
    paths = max(len(dict.fromkeys(s.path for s in segments(trace))), 1)
    heights = [1.8] * wrench + [2.4, 2.0, 0.6 + 0.22 * paths]
    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure()
    fig.set_size_inches(10, sum(heights))
    axes = fig.subplots(len(heights), 1, sharex=True, gridspec_kw={"height_ratios": heights})
    plot_wrench(trace, list(axes[:wrench]))
    t = np.asarray(trace.time)
    errors = axes[wrench]
    for k, task in enumerate(trace.tasks()):
        draw_task(errors, trace, task, t, color=f"C{k % 10}")
    errors.set_title("task errors (dashed: the thresholds of their monitors)",
                     fontsize="small", loc="left")
    _legend(errors)
    plot_joint_velocities(trace, axes[wrench + 1])
    plot_timeline(trace, axes[-1])
    for ax in axes[:-1]:
        ax.set_xlabel("")
    if title is None and hasattr(run, "sim_time"):
        title = f"run ended with {run.event or run.status} after {run.sim_time:.2f} s"
        if trace.kept():  # a long run's trace keeps its last cycles: say so
            title += f" ({trace.kept()})"
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def add_cursor(fig: Figure, time: float) -> list[Line2D]:
    """A vertical line at `time` on every axis of `fig` (twin axes share theirs)."""
    seen: set[tuple[float, ...]] = set()
    out = []
    for ax in fig.axes:
        place = tuple(np.round(ax.get_position().bounds, 6))
        if place in seen:  # a twin of an axis already marked
            continue
        seen.add(place)
        out.append(ax.axvline(time, color="red", lw=1.0))
    return out


def move_cursor(lines: list[Line2D], time: float) -> None:
    """The cursor lines (`add_cursor`) to `time`."""
    for line in lines:
        line.set_xdata([time, time])


class CursorPicture:
    """A figure with a cursor that moves cheaply: the figure is drawn once, then each
    `png(time)` puts the cursor lines (`add_cursor`) on a copy of that picture and
    encodes it (what a slider needs: no redraw of every curve per step)."""

    def __init__(self, fig: Figure, time: float = 0.0, dpi: float = 72) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        fig.set_dpi(dpi)
        self.figure = fig
        self.canvas = FigureCanvasAgg(fig)
        self.cursor = add_cursor(fig, time)
        for line in self.cursor:
            line.set_animated(True)  # left out of the background
        self.canvas.draw()
        self._background = self.canvas.copy_from_bbox(fig.bbox)
        self.time = time

    def png(self, time: float) -> bytes:
        """The picture with the cursor at `time`, as PNG bytes."""
        import io

        from matplotlib.image import imsave

        move_cursor(self.cursor, time)
        self.time = time
        self.canvas.restore_region(self._background)
        for line in self.cursor:
            line.axes.draw_artist(line)
        out = io.BytesIO()
        imsave(out, np.asarray(self.canvas.buffer_rgba()), format="png")
        return out.getvalue()
