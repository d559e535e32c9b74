"""One run of a sweep, in a worker process (a local pool's or a dask worker's).

A worker is given what it needs to rebuild the library, not live objects: a
`LibrarySource` (the files the library was loaded from, or, once it has been
edited in Python, its whole exported DSL text) and plain values. It loads
each source once (a cache per thread: runs in the same thread reuse the
library, and the session's overrides are undone after each run), builds a
fresh `Session` with the run's displacements, runs the skill with the run's
overrides, and returns a plain row. A run that raises becomes a row with
status ``error`` and the message: one bad run does not end the sweep.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import ROOT
from ..errors import WorkbenchError
from ..model import Library

ERROR = "error"


@dataclass(frozen=True)
class LibrarySource:
    """How a worker rebuilds a library: its `files` in load order (relative to the
    repository when inside it, so that a worker elsewhere finds its own copy), or
    its exported `text` when it has edits the files do not have."""

    files: tuple[str, ...] = ()
    text: str | None = None

    @classmethod
    def of(cls, lib: Library) -> LibrarySource:
        """The files, when loading them again gives this library; else its text."""
        text = lib.export()
        files = tuple(str(f) for f in lib.files)
        try:
            same = Library().load(*files).export() == text
        except Exception:  # noqa: BLE001 - a file changed or went since: the text is the truth
            same = False
        if not same:
            return cls(text=text)
        return cls(files=tuple(_relative(Path(f)) for f in files))

    def load(self) -> Library:
        if self.text is None:
            return Library().load(*(ROOT / f for f in self.files))
        digest = hashlib.sha1(self.text.encode()).hexdigest()[:10]
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / f"sweep-{digest}.xml"  # named in the runs' messages
            path.write_text(self.text)
            return Library().load(path)


def _relative(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(ROOT))
    except ValueError:
        return str(path)


@dataclass(frozen=True)
class RunTask:
    """Everything one run needs, picklable: the library, the skill's path in it,
    the scene and rate, the timeout (s simulated), the run's overrides
    (``{path: value}``) and displacements (``{body: (dx, dy, dz)}``, m)."""

    index: int
    source: LibrarySource
    skill: str
    scene: str
    rate: float
    timeout: float
    overrides: dict[str, Any]
    perturb: dict[str, tuple[float, float, float]]


_local = threading.local()


def _library(source: LibrarySource) -> Library:
    cache: dict[LibrarySource, Library] = getattr(_local, "libraries", None) or {}
    _local.libraries = cache
    lib = cache.get(source)
    if lib is None:
        if len(cache) >= 4:  # a long-lived worker serving many sweeps
            cache.pop(next(iter(cache)))
        lib = cache[source] = source.load()
    return lib


def run_one(task: RunTask) -> dict[str, Any]:
    """Run `task` and return its row: ``run``, ``status``, ``event``, ``sim_time``,
    ``cycles``, ``peak_force``, ``peak_torque``, ``bodies`` (final world poses),
    ``fixed`` (those of them without a joint), ``devices`` (JSON), ``cause``,
    ``message``, ``wall_time``."""
    start = time.perf_counter()
    try:
        from ..session import Session

        lib = _library(task.source)
        session = Session(lib, scene=task.scene, rate=task.rate, perturb=task.perturb or None)
        result = session.run(task.skill, timeout=task.timeout, overrides=task.overrides)
    except Exception as err:  # noqa: BLE001 - any fault of one run is that run's row
        text = str(err) if isinstance(err, WorkbenchError) else f"{type(err).__name__}: {err}"
        return {"run": task.index, "status": ERROR, "message": text,
                "wall_time": time.perf_counter() - start}
    return {
        "run": task.index, "status": result.status, "event": result.event,
        "sim_time": result.sim_time, "cycles": result.cycles,
        "peak_force": result.max_wrench.get("force"),
        "peak_torque": result.max_wrench.get("torque"),
        "bodies": result.bodies, "fixed": _fixed(session, result.bodies),
        "devices": json.dumps(result.devices, sort_keys=True),
        "cause": result.cause.skill if result.cause is not None else None,
        "message": result.message, "wall_time": time.perf_counter() - start}


def _fixed(session: Any, bodies: dict[str, Any]) -> list[str]:
    """The workpieces that are part of the scene's fixtures (no joint: a hole block,
    a rail), the frames the others' outcomes are measured in."""
    model = session.robot.world.model
    return [b for b in bodies if int(model.body(b).jntnum[0]) == 0]
