"""Publishing snapshots to the viewer off the control loop.

Every meshcat command is a blocking zmq round trip, far too slow for a
control cycle. The loop instead hands a snapshot (path → 4×4 transform, and
``(path, property) → value`` settings) to `Publisher.submit`, which merges it
into the pending one under a lock and returns. A background thread sends
what is pending as one ``batch`` message (one round trip) at most `rate`
times per wall second; a path's latest value wins, so a slow viewer drops
intermediate frames, never the last one. `due()` tells the loop when a
snapshot would be sent soon, so it builds one only then.

Paths are those of ``vis[path]`` (under ``/meshcat``); one starting with
``/`` is absolute (``/Cameras/default/rotated/<object>``).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Mapping
from typing import Any

import numpy as np
import umsgpack
import zmq

from workbench.errors import WorkbenchError
from workbench.viz._place import user_place

RATE_HZ = 30.0
_REQUEST_TIMEOUT_MS = 20_000


def absolute(path: str) -> str:
    """The scene path meshcat uses for `path` (``"robot/link1"`` → ``/meshcat/robot/link1``)."""
    return path if path.startswith("/") else "/meshcat/" + path.strip("/")


def _plain(value: Any) -> Any:
    """A value msgpack can carry (numpy arrays and scalars become lists and floats)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def transform_command(path: str, matrix: np.ndarray) -> list[bytes]:
    """The three zmq frames of a ``set_transform`` (the bytes meshcat's own sends)."""
    data = umsgpack.packb({"type": "set_transform", "path": path,
                           "matrix": matrix.T.ravel().tolist()})
    return [b"set_transform", path.encode(), data]


def property_command(path: str, key: str, value: Any) -> list[bytes]:
    data = umsgpack.packb({"type": "set_property", "path": path, "property": key.lower(),
                           "value": _plain(value)})
    return [b"set_property", path.encode(), data]


class Publisher:
    """Sends the latest snapshot to a meshcat server from its own thread,
    at most `rate` batches per wall second; `submit` never waits for it."""

    def __init__(self, zmq_url: str, rate: float = RATE_HZ) -> None:
        self._zmq_url = zmq_url
        self._period = 1.0 / rate
        self._cond = threading.Condition()
        self._transforms: dict[str, np.ndarray] = {}
        self._properties: dict[tuple[str, str], Any] = {}
        self._next = 0.0  # monotonic time before which nothing is sent
        self._busy = False
        self._closed = False
        self._error: BaseException | None = None
        self.sent = 0  # batches sent
        self._thread = threading.Thread(target=self._run, name="workbench-viewer-publisher",
                                        daemon=True)
        self._thread.start()

    @property
    def closed(self) -> bool:
        return self._closed

    @property
    def alive(self) -> bool:
        """Whether the sending thread runs."""
        return self._thread.is_alive()

    def due(self) -> bool:
        """True when a snapshot handed over now would be sent at once (nothing
        pending, the last frame a period ago): build one only then."""
        return (not self._transforms and not self._properties
                and time.monotonic() >= self._next)

    def submit(self, transforms: Mapping[str, Any] | None = None,
               properties: Mapping[tuple[str, str], Any] | None = None) -> None:
        """Hand over a snapshot (copied) and return at once."""
        copied = {}
        for path, matrix in (transforms or {}).items():
            m = np.array(matrix, dtype=float)
            if m.shape != (4, 4):
                raise WorkbenchError(f"the transform of '{path}' must be 4×4, not {m.shape}",
                                     where=user_place())
            copied[absolute(path)] = m
        settings = {(absolute(p), k): _plain(v) for (p, k), v in (properties or {}).items()}
        with self._cond:
            self._check()
            idle = not self._transforms and not self._properties
            self._transforms.update(copied)
            self._properties.update(settings)
            if idle:  # otherwise the thread is already on its way to send
                self._cond.notify_all()

    def flush(self, timeout: float = 5.0) -> bool:
        """Wait until everything handed over has reached the server (True) or `timeout`."""
        end = time.monotonic() + timeout
        with self._cond:
            while (self._transforms or self._properties or self._busy) and self._error is None:
                left = end - time.monotonic()
                if left <= 0 or self._closed:
                    return False
                self._cond.wait(left)
            return self._error is None

    def close(self) -> None:
        """Stop the thread (what is pending is dropped). Idempotent."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()
        if self._thread is not threading.current_thread():
            self._thread.join(5.0)

    def _check(self) -> None:
        if self._closed:
            raise WorkbenchError("the viewer was closed; open a new one with wb.Viewer()",
                                 where=user_place())
        if self._error is not None:
            raise WorkbenchError(f"the viewer stopped receiving updates: {self._error}",
                                 where=user_place())

    def _run(self) -> None:
        sock = zmq.Context.instance().socket(zmq.REQ)
        sock.setsockopt(zmq.LINGER, 0)
        sock.setsockopt(zmq.RCVTIMEO, _REQUEST_TIMEOUT_MS)
        sock.setsockopt(zmq.SNDTIMEO, _REQUEST_TIMEOUT_MS)
        sock.connect(self._zmq_url)
        try:
            while True:
                with self._cond:
                    while not self._closed and not (self._transforms or self._properties):
                        self._cond.wait()
                    if self._closed:
                        return
                    delay = self._next - time.monotonic()
                    if delay > 0:  # too soon after the last frame: let snapshots merge
                        self._cond.wait(delay)
                        continue
                    transforms, self._transforms = self._transforms, {}
                    properties, self._properties = self._properties, {}
                    self._busy = True
                    self._next = time.monotonic() + self._period
                frames = [b"batch"]
                for path, matrix in transforms.items():
                    frames += transform_command(path, matrix)
                for (path, key), value in properties.items():
                    frames += property_command(path, key, value)
                sock.send_multipart(frames)
                reply = sock.recv()
                if reply != b"ok":
                    raise RuntimeError(reply.decode("utf-8", "replace"))
                with self._cond:
                    self._busy = False
                    self.sent += 1
                    self._cond.notify_all()
        except Exception as err:  # reported by the next submit
            with self._cond:
                self._error = err
                self._busy = False
                self._cond.notify_all()
        finally:
            sock.close(linger=0)
