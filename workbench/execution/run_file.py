"""A recorded run in one file: Parquet (pyarrow), readable by any Parquet tool.

``result.save(path)`` writes, and ``RunResult.load(path)`` reads, one row per
control cycle of the trace as columns:

- ``time`` (s) and ``path`` (the active skill path);
- ``q/<joint>``, ``qdot/<joint>`` (rad, rad/s) and ``wrench/fx`` … ``wrench/tz``;
- ``error/<task>/<coordinate>`` (each task's desired - actual, NaN in the cycles the
  task did not run) and ``error_keys``: the cycle's task errors as indices into
  those columns, in the cycle's priority order (the order `Trace.error` reads);
- ``measured/<monitor>`` and ``measured_keys`` likewise, for threshold monitors;
- ``solve/ok``, ``solve/status`` and ``solve/levels`` (the priority stack's
  report per level: `workbench.control.solver.LevelReport`'s fields).

The file's key-value metadata holds the rest. ``workbench.run`` is a JSON
object: ``format`` (``workbench run``) and ``version`` (`VERSION`; a reader
refuses newer ones), the outcome (event, status, message, cause, sim_time,
cycles, wall_time), the events (with their times and skill paths), the final
frames and bodies (the plant's ground truth), max_wrench, devices, the
monitors' watches, the robot's description, the trace's ``window`` and the
cycles it had ``dropped`` before its first row, which columns hold what, and
``setup`` (`workbench.execution.run_setup.RunSetup`: skill, robot, scene, rate,
method, perturb, every resolved parameter value, the DSL to run it again).
``workbench.recording`` is an ``.npz`` (numpy) holding the replay's frames:
times, the plant's qpos, what each overlay drew (frame poses, loops, targets,
wrench) and the plant's compiled model (MuJoCo's binary MJB: a replay needs
the MuJoCo version that wrote it, which the metadata names).

A path without a suffix gets ``.parquet``; another suffix is kept as given.
"""

from __future__ import annotations

import dataclasses
import io
import json
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import WorkbenchError
from .run_setup import RunSetup, made, plain

FORMAT = "workbench run"
VERSION = 1
META = b"workbench.run"
RECORDING = b"workbench.recording"
WRENCH = ("fx", "fy", "fz", "tx", "ty", "tz")
SUFFIX = ".parquet"


# -- writing ------------------------------------------------------------------------

def target(path: Path) -> Path:
    """The file `save(path)` writes: `path`, with ``.parquet`` if it has no suffix."""
    return path if path.suffix else path.with_suffix(SUFFIX)


def write(result: Any, path: Path, where: str | None) -> Path:
    """Write `result` to `path` (module doc); returns the path written."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    out = target(path)
    if out.is_dir():
        raise WorkbenchError(f"cannot save the run to {out}: it is a folder", where)
    if not out.parent.is_dir():
        raise WorkbenchError(f"cannot save the run to {out}: folder {out.parent} does not "
                             "exist", where)
    table, columns = _trace_table(result.trace)
    meta = _metadata(result, columns)
    schema_meta = {META: json.dumps(meta, default=plain).encode()}
    if result.recording is not None and len(result.recording):
        schema_meta[RECORDING] = _recording_bytes(result.recording)
    try:
        # without pyarrow's own copy of the schema (ARROW:schema), which would hold the
        # metadata a second time; the columns' types read back the same from Parquet's
        with pq.ParquetWriter(out, table.schema, compression="zstd", store_schema=False) as w:
            w.write_table(table)
            w.add_key_value_metadata(schema_meta)
    except (OSError, pa.ArrowException) as err:
        raise WorkbenchError(f"cannot save the run to {out}: "
                             f"{getattr(err, 'strerror', None) or err}", where) from None
    return out


def _joint_names(trace: Any) -> list[str]:
    """The robot's joint names (``q1`` … when the trace does not know its robot)."""
    robot = trace.robot
    if robot is not None and (not len(trace.q) or len(robot.joints) == len(trace.q[0])):
        return list(robot.joints)
    return [f"q{j + 1}" for j in range(len(trace.q[0]) if len(trace.q) else 0)]


def _trace_table(trace: Any) -> tuple[Any, dict[str, Any]]:
    """The per-cycle columns, and the metadata's map of which column holds what."""
    import pyarrow as pa

    joints = _joint_names(trace)
    n = len(trace)
    arrays = trace.arrays() if n else {"q": np.zeros((0, len(joints))),
                                       "qdot": np.zeros((0, len(joints))),
                                       "wrench": np.zeros((0, 6))}
    data: dict[str, Any] = {"time": pa.array(np.asarray(trace.time, dtype=float)),
                            "path": pa.array(list(trace.path), pa.string())}
    for key in ("q", "qdot"):
        for j, name in enumerate(joints):
            data[f"{key}/{name}"] = pa.array(arrays[key][:, j])
    for j, name in enumerate(WRENCH):
        data[f"wrench/{name}"] = pa.array(arrays["wrench"][:, j])

    errors = _keyed(({(t, c): v for t, row in cycle.items() for c, v in row.items()}
                     for cycle in trace.errors), n)
    for k, (task, coordinate) in enumerate(errors.keys):
        data[f"error/{task}/{coordinate}"] = pa.array(errors.columns[k])
    data["error_keys"] = pa.array(errors.order, pa.list_(pa.int32()))
    measured = _keyed(({(m,): v for m, v in cycle.items()} for cycle in trace.measured), n)
    for k, (monitor,) in enumerate(measured.keys):
        data[f"measured/{monitor}"] = pa.array(measured.columns[k])
    data["measured_keys"] = pa.array(measured.order, pa.list_(pa.int32()))

    solves = list(trace.solves)
    data["solve/ok"] = pa.array([bool(getattr(s, "ok", True)) for s in solves], pa.bool_())
    data["solve/status"] = pa.array([str(getattr(s, "status", "")) for s in solves],
                                    pa.string())
    data["solve/levels"] = pa.array(
        [[_level(lv) for lv in getattr(s, "levels", [])] for s in solves], _levels_type())
    columns = {"joints": joints,
               "errors": [[t, c] for t, c in errors.keys],
               "measured": [m for (m,) in measured.keys]}
    return pa.table(data), columns


class _Keyed:
    """Per-cycle dictionaries as one column per key, NaN where a cycle lacks it, and
    each cycle's keys in its own order (indices into the columns)."""

    def __init__(self) -> None:
        self.keys: list[tuple[str, ...]] = []
        self.columns: list[np.ndarray] = []
        self.order: list[list[int]] = []


def _keyed(rows: Iterable[dict[tuple[str, ...], float]], n: int) -> _Keyed:
    out = _Keyed()
    index: dict[tuple[str, ...], int] = {}
    for i, row in enumerate(rows):
        order = []
        for key, value in row.items():
            k = index.get(key)
            if k is None:
                k = index[key] = len(out.keys)
                out.keys.append(key)
                out.columns.append(np.full(n, np.nan))
            out.columns[k][i] = value
            order.append(k)
        out.order.append(order)
    return out


def _level(lv: Any) -> dict[str, Any]:
    return {"level": int(lv.level), "tasks": [str(t) for t in lv.tasks], "rows": int(lv.rows),
            "rank": int(lv.rank), "residual": float(lv.residual),
            "sacrificed": bool(lv.sacrificed), "reason": lv.reason}


def _levels_type() -> Any:
    import pyarrow as pa
    return pa.list_(pa.struct([("level", pa.int32()), ("tasks", pa.list_(pa.string())),
                               ("rows", pa.int32()), ("rank", pa.int32()),
                               ("residual", pa.float64()), ("sacrificed", pa.bool_()),
                               ("reason", pa.string())]))


def _metadata(result: Any, columns: dict[str, Any]) -> dict[str, Any]:
    import mujoco

    trace = result.trace
    setup = result.setup
    recording = result.recording
    return {
        "format": FORMAT, "version": VERSION, "mujoco": mujoco.__version__,
        "event": result.event, "status": result.status, "message": result.message,
        "cause": dataclasses.asdict(result.cause) if result.cause is not None else None,
        "sim_time": result.sim_time, "cycles": result.cycles, "wall_time": result.wall_time,
        "events": [[t, p, e] for t, p, e in trace.events],
        "frames": result.frames, "bodies": result.bodies, "max_wrench": result.max_wrench,
        "devices": result.devices,
        "watches": [dataclasses.asdict(w) for w in trace.watches],
        "window": getattr(trace, "window", None), "dropped": getattr(trace, "dropped", 0),
        "robot": _description(trace.robot),
        "columns": columns,
        "setup": dataclasses.asdict(setup) if setup is not None else None,
        "recording": None if recording is None or not len(recording) else
        {"fps": recording.fps, "taught": list(recording.taught), "frames": len(recording)},
    }


def _description(robot: Any) -> dict[str, Any] | None:
    if robot is None or not dataclasses.is_dataclass(robot):
        return None
    return dataclasses.asdict(robot)


def _recording_bytes(recording: Any) -> bytes:
    """The replay's frames as an ``.npz``: times, qpos, each overlay's index (JSON) and
    numbers (one float array), the plant's MJB."""
    import mujoco

    index: list[dict[str, Any]] = []
    numbers: list[np.ndarray] = []
    for overlay in recording.overlays:
        frames = overlay.frames
        numbers.extend(np.asarray(m, dtype=float).ravel() for m in frames.values())
        loops = []
        for robot, feature in overlay.loops:
            loops.append([len(robot), len(feature)])
            numbers += [np.asarray(robot, dtype=float).ravel(),
                        np.asarray(feature, dtype=float).ravel()]
        numbers.extend(np.asarray(m, dtype=float).ravel() for _n, m in overlay.targets)
        if overlay.wrench is not None:
            numbers.append(np.asarray(overlay.wrench, dtype=float).ravel())
        index.append({"time": overlay.time, "path": overlay.path, "used": sorted(overlay.used),
                      "temporary": list(overlay.temporary), "frames": list(frames),
                      "loops": loops, "targets": [n for n, _m in overlay.targets],
                      "wrench": overlay.wrench is not None})
    model = np.zeros(mujoco.mj_sizeModel(recording.model), np.uint8)
    mujoco.mj_saveModel(recording.model, None, model)
    buffer = io.BytesIO()
    np.savez_compressed(buffer, times=np.asarray(recording.times, dtype=float),
                        qpos=np.asarray(recording.qpos, dtype=float),
                        index=np.array(json.dumps(index)),
                        numbers=np.concatenate(numbers) if numbers else np.zeros(0),
                        model=model)
    return buffer.getvalue()


# -- reading ------------------------------------------------------------------------

def read(path: Path, where: str | None, build: Callable[[dict[str, Any]], Any]) -> Any:
    """The run saved in `path` (module doc): `build` makes it of the `RunResult`'s
    fields (the cause as its fields, or None); the recording is set on it after."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    if not path.exists():
        raise WorkbenchError(f"no such run file: {path}", where)
    if path.is_dir():
        raise WorkbenchError(f"{path} is a folder, not a saved run", where)
    try:
        table = pq.read_table(path)
    except (pa.ArrowException, OSError) as err:
        raise WorkbenchError(f"{path} is not a Parquet file ({_first_line(err)}); a saved "
                             "run is written by result.save() or workbench run --save",
                             where) from None
    raw = table.schema.metadata or {}
    if META not in raw:
        raise WorkbenchError(f"{path} is not a workbench run: a Parquet file without the "
                             f"'{META.decode()}' metadata result.save() writes", where)
    try:
        meta = json.loads(raw[META])
        if not isinstance(meta, dict) or meta.get("format") != FORMAT:
            raise ValueError("not a workbench run object")
        version = meta.get("version")
        if not isinstance(version, int):
            raise ValueError("no format version")
    except (ValueError, UnicodeDecodeError) as err:
        raise WorkbenchError(f"{path} is not a workbench run: its '{META.decode()}' "
                             f"metadata is damaged ({err})", where) from None
    if version > VERSION:
        raise WorkbenchError(f"{path} was saved by a newer workbench (run file version "
                             f"{version}; this one reads up to {VERSION}): update the "
                             "workbench to load it", where)
    try:
        result = build(_fields(table, meta))
        if RECORDING in raw and meta.get("recording"):
            result.recording = _recording(raw[RECORDING], meta)
    except WorkbenchError as err:
        raise WorkbenchError(f"{path}: {err.message}", where) from None
    except (KeyError, TypeError, ValueError, IndexError, pa.ArrowException) as err:
        raise WorkbenchError(f"{path} is a damaged workbench run ({type(err).__name__}: "
                             f"{_first_line(err)})", where) from None
    return result


def _first_line(err: BaseException) -> str:
    return (str(err).strip().splitlines() or [type(err).__name__])[0]


def _fields(table: Any, meta: dict[str, Any]) -> dict[str, Any]:
    from ..control.solver import LevelReport
    from ..control.stack import SolveResult
    from ..robot.description import RobotDescription
    from .trace import Trace, Watch

    columns = meta["columns"]
    joints = columns["joints"]
    col = {name: table.column(name) for name in table.column_names}

    def numbers(name: str) -> np.ndarray:
        return col[name].to_numpy(zero_copy_only=False).astype(float, copy=False)

    n = table.num_rows
    trace = Trace()
    trace.time = numbers("time").tolist()
    trace.path = [str(p) for p in col["path"].to_pylist()]
    q = np.column_stack([numbers(f"q/{j}") for j in joints]) if joints else np.zeros((n, 0))
    qdot = (np.column_stack([numbers(f"qdot/{j}") for j in joints]) if joints
            else np.zeros((n, 0)))
    wrench = np.column_stack([numbers(f"wrench/{c}") for c in WRENCH])
    trace.q = list(q)
    trace.qdot = list(qdot)
    trace.wrench = list(wrench)

    error_keys = [tuple(k) for k in columns["errors"]]
    errors = [numbers(f"error/{t}/{c}") for t, c in error_keys]
    trace.errors = []
    for i, order in enumerate(col["error_keys"].to_pylist()):
        row: dict[str, dict[str, float]] = {}
        for k in order:
            task, coordinate = error_keys[k]
            row.setdefault(task, {})[coordinate] = float(errors[k][i])
        trace.errors.append(row)
    monitors = list(columns["measured"])
    measured = [numbers(f"measured/{m}") for m in monitors]
    trace.measured = [{monitors[k]: float(measured[k][i]) for k in order}
                      for i, order in enumerate(col["measured_keys"].to_pylist())]
    ok = col["solve/ok"].to_pylist()
    status = col["solve/status"].to_pylist()
    levels = col["solve/levels"].to_pylist()
    trace.solves = [SolveResult(trace.qdot[i], bool(ok[i]), str(status[i]),
                                [LevelReport(lv["level"], tuple(lv["tasks"]), lv["rows"],
                                             lv["rank"], lv["residual"], lv["sacrificed"],
                                             lv["reason"]) for lv in levels[i]])
                    for i in range(n)]
    trace.events = [(float(t), str(p), str(e)) for t, p, e in meta["events"]]
    trace.watches = [made(Watch, w) for w in meta["watches"]]
    robot = meta.get("robot")
    if robot is not None:
        # JSON gave lists for the tuples: the joint vectors, the safe outputs' pairs
        trace.robot = made(RobotDescription, {k: _tuples(v) for k, v in robot.items()})
    if "window" in meta:  # the trace's window as the run kept it, and the cycles before it
        trace.window = meta["window"]
        trace.dropped = int(meta.get("dropped", 0))
    cause = meta.get("cause")
    setup = meta.get("setup")
    return {"event": meta["event"], "sim_time": float(meta["sim_time"]),
            "cycles": int(meta["cycles"]), "wall_time": float(meta["wall_time"]),
            "trace": trace, "frames": meta["frames"], "bodies": meta["bodies"],
            "max_wrench": meta["max_wrench"], "message": meta["message"],
            "status": meta["status"], "cause": cause, "devices": meta["devices"],
            "setup": made(RunSetup, setup) if setup is not None else None}


class StoredOverlay:
    """An overlay read back from a file: what `workbench.viz.overlay.Overlay` gives a
    drawing (frames, loops, targets, wrench, active path), as arrays."""

    def __init__(self, time: float, path: str, used: frozenset[str], temporary: tuple[str, ...],
                 frames: dict[str, np.ndarray],
                 loops: tuple[tuple[np.ndarray, np.ndarray], ...],
                 targets: tuple[tuple[str, np.ndarray], ...], wrench: np.ndarray | None) -> None:
        self.time = time
        self.path = path
        self.used = used
        self.temporary = temporary
        self.frames = frames
        self.loops = loops
        self.targets = targets
        self.wrench = wrench


def _recording(blob: bytes, meta: dict[str, Any]) -> Any:
    import mujoco

    from ..viz.recording import Recording

    with np.load(io.BytesIO(blob), allow_pickle=False) as npz:
        times, qpos, numbers = npz["times"], npz["qpos"], npz["numbers"]
        index = json.loads(str(npz["index"]))
        mjb = npz["model"].tobytes()
    try:
        model = mujoco.MjModel.from_binary_path("run.mjb", {"run.mjb": mjb})
    except Exception as err:  # noqa: BLE001 - MuJoCo raises plain exceptions for a bad MJB
        raise WorkbenchError(f"its replay's model (MuJoCo {meta.get('mujoco')}) cannot be "
                             f"read by MuJoCo {mujoco.__version__}: {_first_line(err)}") from None
    at = 0

    def take(count: int) -> np.ndarray:
        nonlocal at
        if at + count > numbers.size:
            raise ValueError("the replay's overlay numbers end early")
        chunk = numbers[at:at + count]
        at += count
        return chunk

    overlays = []
    for item in index:
        frames = {name: take(16).reshape(4, 4) for name in item["frames"]}
        loops = tuple((take(3 * r).reshape(r, 3), take(3 * f).reshape(f, 3))
                      for r, f in item["loops"])
        targets = tuple((name, take(16).reshape(4, 4)) for name in item["targets"])
        wrench = take(9) if item["wrench"] else None
        overlays.append(StoredOverlay(float(item["time"]), str(item["path"]),
                                      frozenset(item["used"]), tuple(item["temporary"]),
                                      frames, loops, targets, wrench))
    info = meta["recording"]
    if not (len(times) == len(qpos) == len(overlays)):
        raise ValueError("the replay's times, poses and overlays differ in number")
    return Recording(model, tuple(info["taught"]), float(info["fps"]),
                     [float(t) for t in times], list(qpos), overlays)


def _tuples(value: Any) -> Any:
    """JSON's lists as tuples, nested ones too."""
    return tuple(_tuples(v) for v in value) if isinstance(value, list) else value
