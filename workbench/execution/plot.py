"""Plots of a run's trace (matplotlib): task errors, the wrench, joint velocities,
with the events marked — what a picture says better than numbers."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .trace import Trace


def plot_run(trace: Trace, event: str | None, sim_time: float,
             coordinates: list[str] | None = None) -> Any:
    """Three stacked panels: task errors, force at the sensor, commanded q̇.

    Returns the matplotlib figure (shown inline in a notebook).

    >>> result.plot(["z"])   # doctest: +SKIP
    """
    import matplotlib.pyplot as plt

    t = np.asarray(trace.time)
    names: list[str] = coordinates or sorted({c for e in trace.errors for c in e})
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 6))
    for name in names:
        axes[0].plot(t, trace.error(name), label=name)
    axes[0].set_ylabel("task error")
    if names:
        axes[0].legend(loc="upper right", fontsize="small", ncol=min(len(names), 6))
    arrays = trace.arrays()
    for i, label in enumerate(("fx", "fy", "fz")):
        axes[1].plot(t, arrays["wrench"][:, i], label=label)
    axes[1].set_ylabel("force (N), tared")
    axes[1].legend(loc="upper right", fontsize="small", ncol=3)
    axes[2].plot(t, arrays["qdot"])
    axes[2].set_ylabel("q̇ (rad/s)")
    axes[2].set_xlabel("time (s)")
    for when, path, event in trace.events:
        for a in axes:
            a.axvline(when, color="grey", lw=0.8, ls="--")
        axes[0].annotate(f"{path.rsplit('.', 1)[-1]}: {event}", (when, 1.0),
                         xycoords=("data", "axes fraction"), rotation=90, va="top",
                         ha="right", fontsize="x-small", color="grey")
    ended = event or "timeout"
    fig.suptitle(f"run ended with {ended} after {sim_time:.2f} s")
    fig.tight_layout()
    return fig
