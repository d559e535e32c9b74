"""A sweep's table (one row a run), its summary, and the result users hold.

Columns, in order: ``run`` and ``draw`` (the repetition at its grid point:
runs with the same ``draw`` had the same drawn values); each parameter (by
the key it was given with); each displaced body's ``BODY.dx``, ``.dy``,
``.dz`` (m, world); ``status`` (``ended``, ``timed out`` or ``error``),
``event``, ``succeeded``, ``sim_time`` (s simulated), ``cycles``,
``peak_force`` (N) and ``peak_torque`` (N m): the peak tared contact wrench;
the outcome, where each workpiece ended: ``B in P.x``, ``.y``, ``.z`` -- body
B's final position in the frame of each displaced body P and of each fixture
(a workpiece without a joint, displaced or not) (m; for peg_in_hole
``peg in hole_block.z`` is how deep the peg's tip is in the real hole, ``.x``
and ``.y`` how far off its axis) -- and ``B.x``, ``.y``, ``.z`` (final, world);
``cause`` (the skill that raised the final event), ``message``, ``devices``
(what the scene's peripherals did, JSON) and ``wall_time`` (s; the only
column that depends on the machine).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..caller import caller_place
from ..errors import WorkbenchError
from .draws import Draw

Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a success rate (95 % by default); (0, 1) for n = 0.

    Unlike p ± z·sqrt(p(1-p)/n) it stays inside [0, 1] and is not empty at 0 or
    n successes out of a few runs."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    scale = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / scale
    half = z / scale * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def build_table(draws: list[Draw], rows: list[dict[str, Any]], meta: dict[str, Any]
                ) -> pd.DataFrame:
    """The table of `draws` and the rows their runs returned (by run index)."""
    by_run = {r["run"]: r for r in rows}
    # outcomes in the displaced bodies' frames and the fixtures'
    fixed = (b for r in rows for b in r.get("fixed", []))
    frames = list(dict.fromkeys([*meta["perturb"], *fixed]))
    records: list[dict[str, Any]] = []
    outcomes: dict[str, None] = {}  # their columns, in order (a run that raised has none)
    for d in draws:
        row = by_run.get(d.run, {"status": "error", "message": "the run returned nothing"})
        rec: dict[str, Any] = {"run": d.run, "draw": d.draw}
        rec.update(d.values)
        for body, (dx, dy, dz) in d.perturb.items():
            rec[f"{body}.dx"], rec[f"{body}.dy"], rec[f"{body}.dz"] = dx, dy, dz
        rec["status"] = row["status"]
        rec["event"] = row.get("event")
        rec["succeeded"] = row.get("event") == "succeeded"
        for key in ("sim_time", "cycles", "peak_force", "peak_torque"):
            rec[key] = row.get(key)
        measured = _outcomes(row.get("bodies") or {}, frames)
        outcomes.update(dict.fromkeys(measured))
        rec.update(measured)
        for key in ("cause", "message", "devices", "wall_time"):
            rec[key] = row.get(key)
        records.append(rec)
    tail = ["cause", "message", "devices", "wall_time"]
    head = [k for k in records[0] if k not in tail and k not in outcomes]
    table = pd.DataFrame.from_records(records).reindex(columns=[*head, *outcomes, *tail])
    table["cycles"] = table["cycles"].astype("Int64")
    table.attrs.update(meta)
    return table


def _outcomes(bodies: dict[str, dict[str, list[float]]], frames: list[str]
              ) -> dict[str, float]:
    out: dict[str, float] = {}
    for p in frames:
        if p not in bodies:
            continue
        origin = np.asarray(bodies[p]["pos"])
        rot = _matrix(bodies[p]["quat"])
        for b, pose in bodies.items():
            if b != p:
                rel = rot.T @ (np.asarray(pose["pos"]) - origin)
                for axis, v in zip("xyz", rel, strict=True):
                    out[f"{b} in {p}.{axis}"] = float(v)
    for b, pose in bodies.items():
        for axis, v in zip("xyz", pose["pos"], strict=True):
            out[f"{b}.{axis}"] = float(v)
    return out


def _matrix(quat: list[float]) -> np.ndarray:
    """The rotation of a unit quaternion (w, x, y, z), MuJoCo's order."""
    w, x, y, z = quat
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


PERCENTILES = (5, 50, 95)


@dataclass
class Summary:
    """How a sweep went: ``succeeded`` of ``runs`` (``rate``, its 95 % Wilson
    ``interval``), the final ``events`` counted (``timed out`` and ``error`` for
    runs that ended without one), ``duration`` (s simulated, of the runs that
    succeeded) and ``peak_force`` (N, of every run that ran) at the 5th, 50th and
    95th percentiles, and, for a sweep over grids, the same rate per grid point
    (``points``: the grid values, ``runs``, ``succeeded``, ``rate``, ``interval``)."""

    runs: int
    succeeded: int
    rate: float
    interval: tuple[float, float]
    events: dict[str, int]
    duration: dict[str, float | None]
    peak_force: dict[str, float | None]
    points: list[dict[str, Any]] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {"runs": self.runs, "succeeded": self.succeeded, "rate": self.rate,
                "interval": list(self.interval), "events": self.events,
                "duration": self.duration, "peak_force": self.peak_force,
                "points": [{**p, "interval": list(p["interval"])} for p in self.points]}

    def __str__(self) -> str:
        lo, hi = self.interval
        lines = [f"succeeded {self.succeeded} of {self.runs} runs: {self.rate:.1%} "
                 f"(95 % interval {lo:.1%} - {hi:.1%})",
                 "events: " + ", ".join(f"{e} {n}" for e, n in self.events.items()),
                 f"duration (s, succeeded runs): {_percentiles(self.duration)}",
                 f"peak force (N): {_percentiles(self.peak_force)}"]
        for p in self.points:
            values = ", ".join(f"{k}={v!r}" for k, v in p["values"].items())
            plo, phi = p["interval"]
            lines.append(f"  {values}: {p['succeeded']}/{p['runs']} {p['rate']:.1%} "
                         f"({plo:.1%} - {phi:.1%})")
        return "\n".join(lines)

    __repr__ = __str__


def _percentiles(values: dict[str, float | None]) -> str:
    return ", ".join(f"{k} {v:.3g}" if v is not None else f"{k} -" for k, v in values.items())


def summarize(table: pd.DataFrame) -> Summary:
    ok = table["succeeded"].astype(bool)
    n, k = len(table), int(ok.sum())
    ended = table["event"].where(table["event"].notna(), table["status"])
    events = {str(e): int(c) for e, c in ended.value_counts(sort=True).items()}
    points = []
    grid = [g for g in table.attrs.get("grid", []) if g in table.columns]
    if grid:
        for _p, group in table.groupby(table["run"] // max(int(table.attrs["runs"]), 1)):
            gk = int(group["succeeded"].sum())
            points.append({"values": {g: _scalar(group[g].iloc[0]) for g in grid},
                           "runs": len(group), "succeeded": gk,
                           "rate": gk / len(group), "interval": wilson(gk, len(group))})
    return Summary(runs=n, succeeded=k, rate=k / n if n else 0.0, interval=wilson(k, n),
                   events=events,
                   duration=_quantiles(table.loc[ok, "sim_time"]),
                   peak_force=_quantiles(table.loc[table["status"] != "error", "peak_force"]),
                   points=points)


def _scalar(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


def _quantiles(values: pd.Series) -> dict[str, float | None]:
    v = pd.to_numeric(values, errors="coerce").dropna().to_numpy(dtype=float)
    if not len(v):
        return {f"p{q}": None for q in PERCENTILES}
    return {f"p{q}": float(np.percentile(v, q)) for q in PERCENTILES}


class SweepResult:
    """What `workbench.sweeps.sweep` returns: ``table`` (a pandas DataFrame, one
    row a run, columns in the module doc), `summary`, `plot` and `save`.

    ``table.attrs`` says how it was made (``skill``, ``scene``, ``robot``,
    ``seed``, ``runs`` per grid point, ``parameters``, ``grid``, ``perturb``) and
    goes with it into the Parquet file; `SweepResult.load` reads one back."""

    def __init__(self, table: pd.DataFrame) -> None:
        self.table = table

    def summary(self) -> Summary:
        """Success rate with its 95 % Wilson interval, events, duration and force
        percentiles (and the rate per grid point)."""
        return summarize(self.table)

    def plot(self, outcome: str | None = None, against: str | None = None) -> Any:
        """Four panels (a matplotlib figure): success over the first two drawn values,
        an outcome against the drawn displacement (`outcome`, `against`: columns;
        by default how far the first body ended off its place in the first
        displaced body, and how deep, against the size of its displacement),
        and the peak force histogram."""
        from .plots import plot_sweep
        return plot_sweep(self.table, outcome, against, caller_place())

    def save(self, path: str | Path) -> Path:
        """Write the table (and how it was made) as Parquet; returns the path."""
        out = Path(path)
        try:
            self.table.to_parquet(out, index=False)
        except OSError as err:
            raise WorkbenchError(f"cannot write {out}: {err.strerror or err}",
                                 caller_place()) from None
        return out

    @classmethod
    def load(cls, path: str | Path) -> SweepResult:
        """A saved sweep's table, read back."""
        try:
            table = pd.read_parquet(path)
        except (OSError, ValueError) as err:
            raise WorkbenchError(f"cannot read the sweep {path}: {err}", caller_place()) from None
        return cls(table)

    def __repr__(self) -> str:
        s = self.summary()
        return (f"<SweepResult {self.table.attrs.get('skill')}: {s.succeeded}/{s.runs} "
                f"succeeded>")


def devices(value: str | None) -> dict[str, Any]:
    """A row's ``devices`` column as the dict it was."""
    return json.loads(value) if value else {}
