"""``workbench plot RUN`` and ``workbench diff RUN_A RUN_B``: saved runs
(``workbench run --save RUN.parquet``, `RunResult.save`) drawn and compared.

``plot`` writes the run's plot (`RunResult.plot`: task errors, force, q̇, the
events) as a PNG, beside the run by default (``RUN`` with ``.png``).

``diff`` says which parameters of the two runs differed (``path: a -> b``),
which only one of them had (``+ path`` only in B, ``- path`` only in A), which
references resolved to another parameter (``path: refers to x -> y``), what
else of the setup differed (skill, robot, scene, rate, method, displacements),
and how the outcomes compare: event, duration, peak force, and how far apart
each final frame and body ended (position and angle). ``--json`` prints the
same as one object. Both exit 0 whatever the runs did; 2 for a file that is
not a saved run.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from .errors import WorkbenchError
from .execution.result import RunResult


def _load(path: str) -> RunResult:
    return RunResult.load(path)


def cmd_plot(args: argparse.Namespace) -> int:
    import matplotlib

    matplotlib.use("Agg")  # a file, never a window
    import matplotlib.pyplot as plt

    from .cli_args import file_target

    run = _load(args.run)
    out = file_target(args.output or str(Path(args.run).with_suffix(".png")), "-o")
    assert out is not None
    if not len(run.trace):
        raise WorkbenchError(f"{args.run}: the run has no cycle to plot (it never started)")
    fig = run.plot()
    try:
        fig.savefig(out, format="png", dpi=100)
    except OSError as err:
        raise WorkbenchError(f"cannot write {out}: {err.strerror or err}") from None
    finally:
        plt.close(fig)
    print(f"wrote the plot of {args.run} to {out}")
    return 0


def cmd_diff(args: argparse.Namespace) -> int:
    a, b = _load(args.run_a), _load(args.run_b)
    report = compare(a, b)
    report = {"a": args.run_a, "b": args.run_b, **report}
    if args.json:
        print(json.dumps(report, default=str))
    else:
        _print(report)
    return 0


SETUP = ("skill", "robot", "scene", "rate", "method", "perturb", "library")


def compare(a: RunResult, b: RunResult) -> dict[str, Any]:
    """What differed between runs `a` and `b`: parameters (``changed``: path → [a, b],
    ``added``: only in b, ``removed``: only in a; a reference that resolved to a
    changed parameter is not listed again), references that resolved elsewhere,
    the rest of the setup, and the outcomes (module doc); ``unrecorded`` names
    the runs (``A``, ``B``) that kept no setup (made outside a session)."""
    pa = a.setup.parameters if a.setup is not None else {}
    pb = b.setup.parameters if b.setup is not None else {}
    ra = a.setup.references if a.setup is not None else {}
    rb = b.setup.references if b.setup is not None else {}
    changed = {p: [pa[p], pb[p]] for p in pa if p in pb and not _same(pa[p], pb[p])}
    # a reference whose target changed follows it: the target is the difference
    changed = {p: v for p, v in changed.items()
               if not (p in ra and ra[p] == rb.get(p) and ra[p] in changed)}
    added = {p: pb[p] for p in pb if p not in pa}
    removed = {p: pa[p] for p in pa if p not in pb}
    retargeted = {p: [ra[p], rb[p]] for p in ra if p in rb and ra[p] != rb[p]}
    setup = {}
    if a.setup is not None and b.setup is not None:  # else `unrecorded` says so
        for key in SETUP:
            va, vb = getattr(a.setup, key), getattr(b.setup, key)
            if not _same(va, vb):
                setup[key] = [va, vb]
    peak = [r.max_wrench.get("force") for r in (a, b)]
    outcome = {
        "event": [a.event, b.event], "status": [a.status, b.status],
        "sim_time": [a.sim_time, b.sim_time], "peak_force": peak,
        "frames": _apart(a.frames, b.frames), "bodies": _apart(a.bodies, b.bodies),
    }
    unrecorded = [name for name, r in (("A", a), ("B", b)) if r.setup is None]
    return {"unrecorded": unrecorded,
            "parameters": {"changed": changed, "added": added, "removed": removed},
            "references": {"changed": retargeted}, "setup": setup, "outcome": outcome}


def _same(x: Any, y: Any) -> bool:
    # NaN as JSON reads it back is not equal to itself: the same value still
    if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
        return True
    if isinstance(x, list) and isinstance(y, list):
        return len(x) == len(y) and all(_same(p, q) for p, q in zip(x, y, strict=True))
    return bool(x == y)


def _apart(a: dict[str, Any], b: dict[str, Any]) -> dict[str, dict[str, float]]:
    """Per frame (or body) both runs have: how far apart it ended, in metres and
    radians (the angle of the rotation between the two)."""
    out: dict[str, dict[str, float]] = {}
    for name in a:
        if name not in b:
            continue
        pa, pb = a[name], b[name]
        distance = math.dist(pa["pos"], pb["pos"])
        dot = abs(sum(p * q for p, q in zip(pa["quat"], pb["quat"], strict=True)))
        out[name] = {"distance": distance, "angle": 2.0 * math.acos(min(dot, 1.0))}
    return out


def _print(report: dict[str, Any]) -> None:
    params = report["parameters"]
    retargeted = report["references"]["changed"]
    count = sum(len(params[k]) for k in ("changed", "added", "removed")) + len(retargeted)
    print(f"{report['a']} -> {report['b']}")
    if report["unrecorded"]:
        print(f"parameters: not recorded in {', '.join(report['unrecorded'])} "
              "(a run made outside a session)")
    elif count:
        print(f"parameters ({count} differ):")
        for path, (va, vb) in params["changed"].items():
            print(f"  {path}: {_text(va)} -> {_text(vb)}")
        for path, vb in params["added"].items():
            print(f"  + {path}: {_text(vb)}")
        for path, va in params["removed"].items():
            print(f"  - {path}: {_text(va)}")
        for path, (ta, tb) in retargeted.items():
            print(f"  {path}: refers to {ta} -> {tb}")
    else:
        print("parameters: the same")
    for key, (va, vb) in report["setup"].items():
        print(f"{key}: {_text(va)} -> {_text(vb)}")
    out = report["outcome"]
    print(f"event: {_ended(out, 0)} -> {_ended(out, 1)}")
    ta, tb = out["sim_time"]
    print(f"duration: {ta:.3f} s -> {tb:.3f} s ({tb - ta:+.3f} s)")
    fa, fb = out["peak_force"]
    if fa is not None and fb is not None:
        print(f"peak force: {fa:.2f} N -> {fb:.2f} N ({fb - fa:+.2f} N)")
    for what in ("frames", "bodies"):
        apart = out[what]
        moved = {n: d for n, d in apart.items() if d["distance"] > 1e-6 or d["angle"] > 1e-6}
        if not apart:
            continue
        if not moved:
            print(f"final {what}: the same ({len(apart)})")
            continue
        print(f"final {what} apart ({len(moved)} of {len(apart)}):")
        for name, d in sorted(moved.items(), key=lambda kv: -kv[1]["distance"]):
            print(f"  {name}: {1000 * d['distance']:.2f} mm, {math.degrees(d['angle']):.2f}°")


def _ended(outcome: dict[str, Any], i: int) -> str:
    event = outcome["event"][i]
    return event if event is not None else f"({outcome['status'][i]})"


def _text(value: Any) -> str:
    return json.dumps(value, default=str)
