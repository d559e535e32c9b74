"""Publishing snapshots to the viewer off the control loop.

Every meshcat command is a blocking zmq round trip, far too slow for a
control cycle. The loop instead hands a snapshot (path → 4×4 transform, and
``(path, property) → value`` settings) to `Publisher.submit`, which merges it
into the pending one under a lock and returns. A background thread sends
what is pending as one ``batch`` message (one round trip) at most `rate`
times per wall second (fewer when frames are costly and the run goes flat
out: `BUDGET`); a path's latest value wins, so a slow viewer drops
intermediate frames, never the last one. `due()` tells the loop when a
snapshot would be sent soon, so it builds one only then.

A snapshot may also carry new objects (``path → meshcat object``, e.g. a
label whose text changed): they are lowered on the publishing thread, and
each batch sets its objects first, then transforms, then properties.
`send_batch` sends a list of commands in one round trip from the caller's
thread (the set-up of a scene). A batch is two zmq frames, ``batch`` and the
commands' frames packed into one (`pack_batch`).

The publisher of an in-process server (`workbench.viz.server`) hands its
batches to the server directly (`deliver`: a function of the commands'
frames), not through zmq: no packing, no round trip, and the server's thread
is woken only when a browser is connected to forward them to. Given a zmq
address instead, it sends them as ``batch`` messages.

Paths are those of ``vis[path]`` (under ``/meshcat``); one starting with
``/`` is absolute (``/Cameras/default/rotated/<object>``).
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from functools import lru_cache, partial
from typing import Any

import numpy as np
import umsgpack
import zmq

from ..caller import caller_place
from ..errors import WorkbenchError

RATE_HZ = 30.0
# The share of the wall clock a viewer's frames may cost a run going flat out (their
# drawing on the loop's thread and their sending here, in CPU seconds; the rest of
# what a frame costs, the threads' turns at the interpreter, about as much again):
# frames are spaced so that it holds (`Publisher.spend`). A run paced to real time
# waits most of each cycle anyway: it has no budget (`Publisher.budget` None).
BUDGET = 0.01
MIN_RATE_HZ = 4.0  # however slow the frames, the view keeps moving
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


_TRANSFORM_HEAD = b"\x83\xa4type\xadset_transform\xa4path"
_MATRIX_KEY = b"\xa6matrix\xdc\x00\x10"  # "matrix": an array of 16
_DOUBLES = np.dtype([("tag", "u1"), ("value", ">f8")])  # msgpack float 64: 0xcb, big-endian


def _msgpack_str(text: bytes) -> bytes:
    n = len(text)
    if n < 32:
        return bytes([0xA0 | n]) + text
    if n < 256:
        return b"\xd9" + bytes([n]) + text
    if n < 65536:
        return b"\xda" + n.to_bytes(2, "big") + text
    return b"\xdb" + n.to_bytes(4, "big") + text


@lru_cache(maxsize=4096)
def _transform_prefix(path: str) -> tuple[bytes, bytes]:
    """A path's bytes, and a ``set_transform``'s bytes up to its 16 numbers."""
    encoded = path.encode()
    return encoded, _TRANSFORM_HEAD + _msgpack_str(encoded) + _MATRIX_KEY


def transform_command(path: str, matrix: np.ndarray) -> list[bytes]:
    """The three zmq frames of a ``set_transform`` (the bytes meshcat's own sends,
    packed here without umsgpack's per-value Python: the publisher sends dozens a
    frame)."""
    return transform_commands([(path, matrix)])


def transform_commands(items: Sequence[tuple[str, np.ndarray]]) -> list[bytes]:
    """The zmq frames of several ``set_transform``s, their numbers packed at once."""
    if not items:
        return []
    values = np.empty((len(items), 16), dtype=_DOUBLES)
    values["tag"] = 0xCB
    values["value"] = np.stack([m for _, m in items]).transpose(0, 2, 1).reshape(-1, 16)
    raw = values.tobytes()
    size = 16 * _DOUBLES.itemsize
    frames: list[bytes] = []
    for i, (path, _m) in enumerate(items):
        encoded, prefix = _transform_prefix(path)
        frames += [b"set_transform", encoded, prefix + raw[i * size:(i + 1) * size]]
    return frames


def property_command(path: str, key: str, value: Any) -> list[bytes]:
    data = umsgpack.packb({"type": "set_property", "path": path, "property": key.lower(),
                           "value": _plain(value)})
    return [b"set_property", path.encode(), data]


def object_command(path: str, obj: Any) -> list[bytes]:
    """A ``set_object`` of a meshcat object (anything with ``lower()``)."""
    data = umsgpack.packb({"type": "set_object", "path": path, "object": obj.lower()})
    return [b"set_object", path.encode(), data]


def delete_command(path: str) -> list[bytes]:
    return [b"delete", path.encode(), umsgpack.packb({"type": "delete", "path": path})]


def pack_batch(frames: list[bytes]) -> bytes:
    """The commands' frames as one ``batch`` payload: each frame as its length (4
    bytes, big-endian) and its bytes. One zmq frame, not three per command: pyzmq
    sends a multipart message a frame at a time, in Python."""
    out = bytearray()
    for frame in frames:
        out += len(frame).to_bytes(4, "big")
        out += frame
    return bytes(out)


def unpack_batch(payload: bytes) -> list[bytes]:
    """The frames `pack_batch` packed."""
    frames = []
    view = memoryview(payload)
    i, end = 0, len(payload)
    while i < end:
        n = int.from_bytes(view[i:i + 4], "big")
        frames.append(bytes(view[i + 4:i + 4 + n]))
        i += 4 + n
    return frames


def send_batch(socket: zmq.Socket, commands: Iterable[list[bytes]]) -> None:
    """Send commands (each the frames of one) in one ``batch`` round trip on a REQ
    socket of the server (a ``meshcat.Visualizer``'s ``window.zmq_socket``)."""
    frames: list[bytes] = []
    for command in commands:
        frames += command
    send_frames(socket, frames)


def send_frames(socket: zmq.Socket, frames: list[bytes]) -> None:
    """The commands' frames (three each, in a row) as one ``batch`` round trip."""
    socket.send_multipart([b"batch", pack_batch(frames)])
    reply = socket.recv()
    if reply != b"ok":
        raise WorkbenchError(f"the viewer refused a batch: {reply.decode('utf-8', 'replace')}")


class Publisher:
    """Sends the latest snapshot to a meshcat server from its own thread,
    at most `rate` batches per wall second; `submit` never waits for it."""

    def __init__(self, target: str | Callable[[list[bytes]], None],
                 rate: float = RATE_HZ) -> None:
        # a zmq address to send batches to, or the in-process server's `deliver`
        self._target = target
        self._period = 1.0 / rate
        self._cost = 0.0  # CPU seconds the current frame has cost so far
        self._costs: deque[float] = deque(maxlen=9)  # what the last frames cost
        self.budget: float | None = BUDGET
        """The share of the wall clock frames may cost (None: `rate` frames a second)."""
        self._cond = threading.Condition()
        self._transforms: dict[str, np.ndarray] = {}
        self._properties: dict[tuple[str, str], Any] = {}
        self._objects: dict[str, Any] = {}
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
        return (not self._transforms and not self._properties and not self._objects
                and time.monotonic() >= self._next)

    def spend(self, seconds: float) -> None:
        """Count `seconds` of CPU spent on the current frame outside this thread
        (its drawing, on the loop's thread): the next frame waits long enough that
        frames cost at most `BUDGET` of the wall clock."""
        self._cost += seconds

    def _pending(self) -> bool:
        return bool(self._transforms or self._properties or self._objects)

    def submit(self, transforms: Mapping[str, Any] | None = None,
               properties: Mapping[tuple[str, str], Any] | None = None,
               objects: Mapping[str, Any] | None = None) -> None:
        """Hand over a snapshot (copied; objects as given, lowered later) and return
        at once."""
        copied = {}
        for path, matrix in (transforms or {}).items():
            if type(matrix) is np.ndarray and matrix.dtype == np.float64:
                m = matrix.copy()  # the usual case (a drawing's), without conversion
            else:
                m = np.array(matrix, dtype=float)
            if m.shape != (4, 4):
                raise WorkbenchError(f"the transform of '{path}' must be 4×4, not {m.shape}",
                                     where=caller_place())
            copied[absolute(path)] = m
        settings = {(absolute(p), k): _plain(v) for (p, k), v in (properties or {}).items()}
        with self._cond:
            self._check()
            idle = not self._pending()
            self._transforms.update(copied)
            self._properties.update(settings)
            self._objects.update({absolute(p): o for p, o in (objects or {}).items()})
            if idle:  # otherwise the thread is already on its way to send
                self._cond.notify_all()

    def flush(self, timeout: float = 5.0) -> bool:
        """Wait until everything handed over has reached the server (True) or `timeout`."""
        end = time.monotonic() + timeout
        with self._cond:
            while (self._pending() or self._busy) and self._error is None:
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
                                 where=caller_place())
        if self._error is not None:
            raise WorkbenchError(f"the viewer stopped receiving updates: {self._error}",
                                 where=caller_place())

    def _run(self) -> None:
        sock: zmq.Socket | None = None
        deliver = self._target
        if isinstance(deliver, str):
            sock = zmq.Context.instance().socket(zmq.REQ)
            sock.setsockopt(zmq.LINGER, 0)
            sock.setsockopt(zmq.RCVTIMEO, _REQUEST_TIMEOUT_MS)
            sock.setsockopt(zmq.SNDTIMEO, _REQUEST_TIMEOUT_MS)
            sock.connect(deliver)
            deliver = partial(send_frames, sock)
        try:
            while True:
                with self._cond:
                    while not self._closed and not self._pending():
                        self._cond.wait()
                    if self._closed:
                        return
                    delay = self._next - time.monotonic()
                    if delay > 0:  # too soon after the last frame: let snapshots merge
                        self._cond.wait(delay)
                        continue
                    transforms, self._transforms = self._transforms, {}
                    properties, self._properties = self._properties, {}
                    objects, self._objects = self._objects, {}
                    self._busy = True
                    start, drawn, self._cost = time.monotonic(), self._cost, 0.0
                cpu = time.thread_time()
                frames: list[bytes] = []
                for path, obj in objects.items():
                    frames += object_command(path, obj)
                frames += transform_commands(list(transforms.items()))
                for (path, key), value in properties.items():
                    frames += property_command(path, key, value)
                deliver(frames)
                if not objects:  # new objects (a scene, a label's picture) are one-offs
                    self._costs.append(drawn + time.thread_time() - cpu)
                # the median of the last frames, and a frame every 1/MIN_RATE_HZ s at least
                typical = sorted(self._costs)[len(self._costs) // 2] if self._costs else 0.0
                least = typical / self.budget if self.budget else 0.0
                spacing = min(max(self._period, least), 1.0 / MIN_RATE_HZ)
                with self._cond:
                    self._next = start + spacing
                    self._busy = False
                    self.sent += 1
                    self._cond.notify_all()
        except Exception as err:  # reported by the next submit
            with self._cond:
                self._error = err
                self._busy = False
                self._cond.notify_all()
        finally:
            if sock is not None:
                sock.close(linger=0)
