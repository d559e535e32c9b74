"""`SweepResult.plot`: a sweep's table in four panels (matplotlib).

1. success over the first two drawn values (a displaced body's dx and dy, or
   the first parameters), a colour per final event;
2. an outcome against a drawn value: by default how far the first body ended
   off its place in the first displaced body (``B in P``'s x, y) against how
   far that body was displaced sideways;
3. the duration (s simulated) against the same value;
4. the peak contact force, a histogram of the runs that succeeded and of
   those that did not.

Lengths (columns of positions and displacements) are drawn in mm.
"""

from __future__ import annotations

import difflib
from typing import Any

import numpy as np
import pandas as pd

from ..errors import WorkbenchError

SUCCEEDED_COLOUR = "tab:green"
OTHER_COLOURS = ("tab:red", "tab:orange", "tab:purple", "tab:brown", "tab:gray", "tab:pink")


def _is_length(column: str) -> bool:
    return column.endswith((".x", ".y", ".z", ".dx", ".dy", ".dz"))


def _series(table: pd.DataFrame, column: str) -> tuple[np.ndarray, str]:
    values = pd.to_numeric(table[column], errors="coerce").to_numpy(dtype=float)
    if _is_length(column):
        return values * 1e3, f"{column} (mm)"
    return values, column


def _drawn(table: pd.DataFrame) -> list[str]:
    """The drawn columns, displacements first, then numeric parameters."""
    displaced = [f"{b}.{a}" for b in table.attrs.get("perturb", []) for a in ("dx", "dy", "dz")]
    params = [k for k in table.attrs.get("parameters", [])
              if k in table.columns and pd.api.types.is_numeric_dtype(table[k])]
    return [c for c in displaced + params if c in table.columns]


def _defaults(table: pd.DataFrame) -> tuple[tuple[np.ndarray, str], tuple[np.ndarray, str]]:
    """(outcome, against) when not given: how far the first body ended off its place
    in the first displaced body (or fixture), against that body's sideways
    displacement (or the first drawn value)."""
    bodies = table.attrs.get("perturb", [])
    inside = [c[:-2] for c in table.columns if " in " in c and c.endswith(".x")]
    if bodies:
        p = bodies[0]
        against = (np.hypot(table[f"{p}.dx"], table[f"{p}.dy"]).to_numpy(dtype=float) * 1e3,
                   f"{p} displaced sideways (mm)")
        inside = [c for c in inside if c.endswith(f" in {p}")] or inside
    else:
        drawn = _drawn(table)
        against = _series(table, drawn[0] if drawn else "run")
    if not inside:
        return _series(table, "peak_force"), against
    b = inside[0]
    off = np.hypot(pd.to_numeric(table[f"{b}.x"], errors="coerce"),
                   pd.to_numeric(table[f"{b}.y"], errors="coerce"))
    return (off.to_numpy(dtype=float) * 1e3, f"{b}: off its axis (mm)"), against


def _column(table: pd.DataFrame, name: str, where: str | None) -> str:
    if name not in table.columns:
        near = difflib.get_close_matches(name, [str(c) for c in table.columns], n=1)
        hint = f" (did you mean '{near[0]}'?)" if near else ""
        raise WorkbenchError(f"plot: the table has no column '{name}'{hint}", where)
    return name


def plot_sweep(table: pd.DataFrame, outcome: str | None = None, against: str | None = None,
               where: str | None = None) -> Any:
    """The four panels of the module doc; returns the figure."""
    import matplotlib.pyplot as plt

    y_default, x_default = _defaults(table)
    y = _series(table, _column(table, outcome, where)) if outcome else y_default
    x = _series(table, _column(table, against, where)) if against else x_default

    ok = table["succeeded"].astype(bool).to_numpy()
    ended = table["event"].where(table["event"].notna(), table["status"]).astype(str)
    others = [e for e in dict.fromkeys(ended[~ok])]
    colours = {e: OTHER_COLOURS[i % len(OTHER_COLOURS)] for i, e in enumerate(others)}

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    drawn = _drawn(table)
    sx = _series(table, drawn[0]) if drawn else _series(table, "run")
    sy = _series(table, drawn[1]) if len(drawn) > 1 else _series(table, "sim_time")

    def scatter(ax: Any, xs: tuple[np.ndarray, str], ys: tuple[np.ndarray, str]) -> None:
        ax.scatter(xs[0][ok], ys[0][ok], s=14, color=SUCCEEDED_COLOUR, label="succeeded")
        for e in others:
            sel = (ended == e).to_numpy() & ~ok
            ax.scatter(xs[0][sel], ys[0][sel], s=18, marker="x", color=colours[e], label=e)
        ax.set_xlabel(xs[1])
        ax.set_ylabel(ys[1])

    scatter(axes[0, 0], sx, sy)
    axes[0, 0].set_title("how each run ended")
    axes[0, 0].legend(fontsize="small", loc="best")
    if drawn and len(drawn) > 1 and drawn[0].endswith(".dx") and drawn[1].endswith(".dy"):
        axes[0, 0].set_aspect("equal", adjustable="datalim")
    scatter(axes[0, 1], x, y)
    axes[0, 1].set_title("outcome")
    scatter(axes[1, 0], x, _series(table, "sim_time"))
    axes[1, 0].set_ylabel("duration (s simulated)")
    axes[1, 0].set_title("how long it took")

    force = pd.to_numeric(table["peak_force"], errors="coerce").to_numpy(dtype=float)
    finite = np.isfinite(force)
    bins = np.histogram_bin_edges(force[finite], bins=min(20, max(5, int(finite.sum()) // 3))) \
        if finite.any() else 10
    axes[1, 1].hist([force[finite & ok], force[finite & ~ok]], bins=bins, stacked=True,
                    color=[SUCCEEDED_COLOUR, OTHER_COLOURS[0]],
                    label=["succeeded", "did not succeed"])
    axes[1, 1].set_xlabel("peak contact force (N)")
    axes[1, 1].set_ylabel("runs")
    axes[1, 1].set_title("peak force")
    axes[1, 1].legend(fontsize="small")
    n, k = len(table), int(ok.sum())
    fig.suptitle(f"{table.attrs.get('skill', 'sweep')}: {k} of {n} runs succeeded")
    fig.tight_layout()
    return fig
