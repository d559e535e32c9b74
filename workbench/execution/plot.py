"""`RunResult.plot`: a run's trace in three panels (matplotlib) -- each task's errors,
the wrench, joint velocities -- with the events marked. The plots of
`workbench.execution.plots` say more (thresholds, limits, a timeline)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .plots import task_label

if TYPE_CHECKING:
    from .trace import Trace


def plot_run(trace: Trace, event: str | None, sim_time: float,
             coordinates: list[str] | None = None) -> Any:
    """Three stacked panels: task errors (a line per task and coordinate, only those of
    `coordinates` if given), force at the sensor, commanded q̇.

    Returns the matplotlib figure (shown inline in a notebook).

    >>> result.plot(["z"])   # doctest: +SKIP
    """
    import matplotlib.pyplot as plt

    t = np.asarray(trace.time)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 6))
    lines = [(task, c) for task in trace.tasks() for c in trace.coordinates(task)
             if coordinates is None or c in coordinates]
    tasks = list(dict.fromkeys(task for task, _c in lines))
    for task, c in lines:
        if len(tasks) == 1:  # a line per coordinate
            axes[0].plot(t, trace.error(c, task), label=c)
            continue
        k = tasks.index(task)  # a colour per task, named once
        first = (task, c) == next(line for line in lines if line[0] == task)
        axes[0].plot(t, trace.error(c, task), color=f"C{k % 10}",
                     label=task_label(task) if first else None)
    axes[0].set_ylabel("task error")
    if lines:
        axes[0].legend(loc="upper right", fontsize="x-small", ncol=2 if len(tasks) > 1 else 6)
    arrays = trace.arrays()
    for i, label in enumerate(("fx", "fy", "fz")):
        axes[1].plot(t, arrays["wrench"][:, i], label=label)
    axes[1].set_ylabel("force (N), tared")
    axes[1].legend(loc="upper right", fontsize="small", ncol=3)
    axes[2].plot(t, arrays["qdot"])
    axes[2].set_ylabel("q̇ (rad/s)")
    axes[2].set_xlabel("time (s)")
    for when, path, raised in trace.events:
        if trace.dropped and when < t[0]:  # raised in a cycle the trace's window left out
            continue
        for a in axes:
            a.axvline(when, color="grey", lw=0.8, ls="--")
        axes[0].annotate(f"{path.rsplit('.', 1)[-1]}: {raised}", (when, 1.0),
                         xycoords=("data", "axes fraction"), rotation=90, va="top",
                         ha="right", fontsize="x-small", color="grey")
    kept = trace.kept()  # a long run's trace keeps its last cycles: say so
    fig.suptitle(f"run ended with {event or 'timeout'} after {sim_time:.2f} s"
                 + (f" ({kept})" if kept else ""))
    fig.tight_layout()
    return fig
