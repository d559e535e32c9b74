"""A meshcat server that stays home: 127.0.0.1 only, in this process.

meshcat 0.3.2's own server (`meshcat.servers.zmqserver`, spawned by every
``meshcat.Visualizer()``) listens for browsers on all interfaces, has no host
option, and outlives a killed kernel. `MeshcatServer` runs the same bridge
(`ZMQWebSocketBridge`: the scene tree, the static viewer files, the
websocket) on a thread of this process instead, with both its zmq and its
HTTP socket bound to 127.0.0.1:

- no child process at all, so nothing can be orphaned: a killed kernel takes
  the server with it, and `close()` (also run at exit) is a thread join;
- ports are chosen by the OS (race-free) unless one is asked for; a port
  already taken is a `WorkbenchError` naming it;
- the bridge also accepts ``batch``: several commands in one zmq round trip
  (their frames packed into one, `workbench.viz.publisher.pack_batch`, or as
  frames of their own), which is how `Publisher` sends a whole snapshot per
  frame.

`shared_server` keeps one server per kernel (per port asked for): every
``Visualizer()`` of meshcat would start a new one.
"""

from __future__ import annotations

import asyncio
import atexit
import contextlib
import errno
import json
import socket
import sys
import threading
from typing import Any

import tornado.httpserver
import tornado.ioloop
import tornado.netutil
import tornado.web
import zmq
from meshcat import Visualizer
from meshcat.servers.tree import SceneTree, find_node
from meshcat.servers.zmqserver import (
    VIEWER_HTML,
    VIEWER_ROOT,
    StaticFileHandlerNoCache,
    WebSocketHandler,
    ZMQWebSocketBridge,
)
from meshcat.visualizer import ViewerWindow
from zmq.eventloop.zmqstream import ZMQStream

from ..caller import caller_place
from ..errors import WorkbenchError
from .publisher import Publisher, unpack_batch

HOST = "127.0.0.1"
# A command the browser never answers (or a dead server) must not hang a cell forever.
_REQUEST_TIMEOUT_MS = 20_000
_START_TIMEOUT_S = 10.0


class _QuietWebSocket(WebSocketHandler):
    """meshcat's handler prints every browser (dis)connection to stderr, which in
    a kernel lands in whichever cell runs then."""

    def open(self) -> None:
        with self.bridge.lock:  # the scene as it is, then every change after it
            self.bridge.websocket_pool.add(self)
            self.bridge.send_scene(self)

    def on_message(self, message: Any) -> None:  # capture_image replies only
        with contextlib.suppress(Exception):
            self.bridge.send_image(json.loads(message)["data"])

    def on_close(self) -> None:
        self.bridge.websocket_pool.discard(self)


class _Bridge(ZMQWebSocketBridge):
    """meshcat's bridge on sockets bound by us (its own constructor binds the
    HTTP port on all interfaces), plus the ``batch`` command."""

    def __init__(self, zmq_socket: zmq.Socket, web_url: str) -> None:
        # Not super().__init__: it would bind its own ports.
        self.host = HOST
        self.websocket_pool: set[_QuietWebSocket] = set()
        self.app = self.make_app()
        self.zmq_socket = zmq_socket
        self.zmq_stream = ZMQStream(zmq_socket)
        self.zmq_stream.on_recv(self.handle_zmq)
        self.zmq_url = zmq_socket.getsockopt_string(zmq.LAST_ENDPOINT)
        self.web_url = web_url
        self.tree = SceneTree()
        self.batches = 0  # batches applied (the publisher's frames)
        self.ioloop = tornado.ioloop.IOLoop.current()
        # The publisher's thread applies its batches too (`deliver`): the tree and the
        # pool of browsers change under this lock only.
        self.lock = threading.RLock()

    def make_app(self) -> tornado.web.Application:
        return tornado.web.Application([
            (r"/static/(.*)", StaticFileHandlerNoCache,
             {"path": VIEWER_ROOT, "default_filename": VIEWER_HTML}),
            (r"/", _QuietWebSocket, {"bridge": self}),
        ], log_function=lambda handler: None)  # tornado logs each 404 (favicon) to stderr

    def handle_zmq(self, frames: list[bytes]) -> None:
        with self.lock:
            if frames[0] != b"batch":
                super().handle_zmq(frames)
                return
            body = unpack_batch(frames[1]) if len(frames) == 2 else frames[1:]
            if len(body) % 3:
                self.zmq_socket.send(b"error: a batch holds (type, path, data) triples")
                return
            self._forward(self._apply_all(body))
            self.zmq_socket.send(b"ok")

    def deliver(self, frames: list[bytes]) -> None:
        """A batch from the publisher's thread: applied to the tree here, forwarded
        to the browsers (if any) on the server's thread, as tornado requires."""
        with self.lock:
            forward = self._apply_all(frames)
            if forward and self.websocket_pool:
                self.ioloop.add_callback(self._forward, forward)

    def _forward(self, datas: list[bytes]) -> None:
        for websocket in list(self.websocket_pool):
            for data in datas:
                websocket.write_message(data, binary=True)

    def _apply_all(self, frames: list[bytes]) -> list[bytes]:
        """A batch's commands applied in order; returns what to forward."""
        forward = [data for i in range(0, len(frames), 3)
                   if (data := self._apply(frames[i:i + 3])) is not None]
        self.batches += 1
        return forward

    def _apply(self, frames: list[bytes]) -> bytes | None:
        """One command of a batch: what meshcat's handle_zmq does for it, without
        the reply (the same tree bookkeeping, so a browser opened later and
        `static_html()` see the latest state). Returns what to forward to the
        browsers (None: an object they have already)."""
        cmd = frames[0].decode("utf-8")
        path = [p for p in frames[1].decode("utf-8").split("/") if p]
        data = frames[2]
        node = find_node(self.tree, path)
        forward = None if cmd == "set_object" and node.object == data else data
        if cmd == "set_transform":
            node.transform = data
        elif cmd == "set_object":
            node.object = data
            node.properties = []
        elif cmd == "set_property":
            node.properties.append(data)
        elif cmd == "set_animation":
            node.animation = data
        elif cmd == "delete":
            if path:
                parent = find_node(self.tree, path[:-1])
                parent.pop(path[-1], None)
            else:
                self.tree = SceneTree()
        return forward


def _taken(port: int, what: str, err: Exception) -> WorkbenchError:
    if getattr(err, "errno", None) == errno.EADDRINUSE:
        return WorkbenchError(
            f"port {port} on {HOST} ({what}) is already taken by something else; "
            "ask for another port, or none for a free one", where=caller_place())
    return WorkbenchError(f"cannot listen on {HOST}:{port} ({what}): {err}",
                          where=caller_place())


def _check_port(port: int | None, what: str) -> None:
    if port is not None and (isinstance(port, bool) or not isinstance(port, int)
                             or not 1 <= port <= 65535):
        raise WorkbenchError(f"{what} port must be a whole number in 1..65535, got {port!r}",
                             where=caller_place())


class MeshcatServer:
    """A running meshcat server on 127.0.0.1 (one thread of this process).

    `url` is the page to open; `zmq_url` what a ``meshcat.Visualizer(zmq_url=...)``
    connects to; `visualizer` one already connected; `publisher` sends
    throttled snapshots from its own thread. `close()` stops it all and frees
    both ports; it is idempotent and also runs at exit.
    """

    def __init__(self, port: int | None = None, zmq_port: int | None = None) -> None:
        _check_port(port, "HTTP")
        _check_port(zmq_port, "zmq")
        self._lock = threading.Lock()
        self._closed = False
        self._failure: BaseException | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._bridge: _Bridge | None = None
        self._started = threading.Event()
        # Bind here, in the caller's thread, so a taken port raises at the caller.
        try:
            self._http_sockets = tornado.netutil.bind_sockets(
                port or 0, address=HOST, family=socket.AF_INET)
        except OSError as err:
            raise _taken(port or 0, "HTTP", err) from None
        self.port: int = self._http_sockets[0].getsockname()[1]
        # A context of its own: terminating it in close() waits until the listening
        # socket is really closed (zmq closes sockets on its I/O thread, later).
        self._context = zmq.Context()
        self._zmq_socket = self._context.socket(zmq.REP)
        self._zmq_socket.setsockopt(zmq.LINGER, 0)
        try:
            if zmq_port is None:
                self.zmq_port: int = self._zmq_socket.bind_to_random_port(f"tcp://{HOST}")
            else:
                self._zmq_socket.bind(f"tcp://{HOST}:{zmq_port}")
                self.zmq_port = zmq_port
        except zmq.ZMQError as err:
            self._release_sockets()
            raise _taken(zmq_port or 0, "zmq", err) from None
        self._url = f"http://{HOST}:{self.port}/static/"
        self._zmq_url = f"tcp://{HOST}:{self.zmq_port}"
        self._thread = threading.Thread(target=self._serve, name=f"meshcat-server-{self.port}",
                                        daemon=True)
        self._thread.start()
        if not self._started.wait(_START_TIMEOUT_S) or self._failure is not None:
            self._closed = True
            self._shutdown_thread()
            self._release_sockets()
            raise WorkbenchError(f"the meshcat server did not start: {self._failure}",
                                 where=caller_place())
        self._visualizer = _connect(self._zmq_url, self._url)
        assert self._bridge is not None
        self._publisher = Publisher(self._bridge.deliver)
        self.owner: object | None = None
        """The drawing the scene shows now (`workbench.viz.live.LiveView` sets it)."""
        atexit.register(self.close)

    # -- what users read --------------------------------------------------
    @property
    def closed(self) -> bool:
        return self._closed

    @property
    def url(self) -> str:
        self._check_open()
        return self._url

    @property
    def zmq_url(self) -> str:
        self._check_open()
        return self._zmq_url

    @property
    def visualizer(self) -> Visualizer:
        """A ``meshcat.Visualizer`` connected to this server (use it from one thread)."""
        self._check_open()
        return self._visualizer

    @property
    def publisher(self) -> Publisher:
        self._check_open()
        return self._publisher

    @property
    def batches_received(self) -> int:
        """How many snapshot batches the server has applied (the publisher's frames)."""
        return self._bridge.batches if self._bridge is not None else 0

    def static_html(self) -> str:
        """The scene as one self-contained page (meshcat's viewer JS inlined)."""
        return self.visualizer.static_html()

    def close(self) -> None:
        """Stop the publisher and the server, free both ports. Idempotent."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
        atexit.unregister(self.close)
        _forget(self)
        self._publisher.close()
        self._visualizer.window.zmq_socket.close(linger=0)
        self._shutdown_thread()
        self._release_sockets()

    def __repr__(self) -> str:
        state = "closed" if self._closed else self._url
        return f"<MeshcatServer {state}>"

    # -- inside -----------------------------------------------------------
    def _check_open(self) -> None:
        if self._closed:
            raise WorkbenchError("the viewer was closed; open a new one with wb.Viewer()",
                                 where=caller_place())

    def _serve(self) -> None:
        loop = asyncio.new_event_loop()
        asyncio.set_event_loop(loop)
        self._loop = loop
        try:
            loop.run_until_complete(self._main())
        finally:
            loop.close()

    async def _main(self) -> None:
        try:
            self._stop = asyncio.Event()
            self._bridge = _Bridge(self._zmq_socket, self._url)
            http = tornado.httpserver.HTTPServer(self._bridge.app)
            http.add_sockets(self._http_sockets)
        except BaseException as err:  # reported to the constructor, which raises
            self._failure = err
            self._started.set()
            return
        self._started.set()
        await self._stop.wait()
        http.stop()
        await self._close_websockets()
        with contextlib.suppress(asyncio.TimeoutError):
            await asyncio.wait_for(http.close_all_connections(), 2.0)
        self._bridge.zmq_stream.close(linger=0)

    async def _close_websockets(self) -> None:
        """Close open browser connections: politely, then by force (an open
        connection keeps its socket after the loop has ended)."""
        assert self._bridge is not None
        open_ = [(ws, ws.ws_connection) for ws in list(self._bridge.websocket_pool)]
        for ws, _ in open_:
            ws.close()
        for _ in range(20):
            if not self._bridge.websocket_pool:
                break
            await asyncio.sleep(0.025)
        for _, protocol in open_:
            stream = getattr(protocol, "stream", None)
            if stream is not None and not stream.closed():
                stream.close()

    def _shutdown_thread(self) -> None:
        loop, stop = self._loop, self._stop
        if loop is not None and stop is not None and not loop.is_closed():
            with contextlib.suppress(RuntimeError):  # the loop ended meanwhile
                loop.call_soon_threadsafe(stop.set)
        self._thread.join(10.0)
        if self._thread.is_alive():
            print(f"workbench: the meshcat server thread on port {self.port} did not stop",
                  file=sys.stderr)

    def _release_sockets(self) -> None:
        for sock in self._http_sockets:
            sock.close()
        if not self._zmq_socket.closed:
            self._zmq_socket.close(linger=0)
        self._context.term()


def _connect(zmq_url: str, web_url: str) -> Visualizer:
    """A Visualizer on our server. Built by hand: meshcat's own constructor prints
    the URL and opens (and leaks) a first zmq socket to ask the server for it."""
    window = ViewerWindow.__new__(ViewerWindow)
    window.server_proc = None
    window.zmq_url = zmq_url
    window.web_url = web_url
    window.connect_zmq()
    window.zmq_socket.setsockopt(zmq.LINGER, 0)
    window.zmq_socket.setsockopt(zmq.RCVTIMEO, _REQUEST_TIMEOUT_MS)
    window.zmq_socket.setsockopt(zmq.SNDTIMEO, _REQUEST_TIMEOUT_MS)
    return Visualizer(window=window)


# One server per kernel (per port asked for): reused by every Viewer() of the process.
_shared: dict[int | None, MeshcatServer] = {}
_shared_lock = threading.Lock()


def shared_server(port: int | None = None) -> MeshcatServer:
    """The process's open server (on `port` if given), started when there is none.

    A server of ours already on that port is reused, so re-running a notebook
    cell does not trip over its own earlier viewer.
    """
    with _shared_lock:
        for key, server in list(_shared.items()):
            if server.closed:
                del _shared[key]
        if port is None and None in _shared:
            return _shared[None]
        if port is not None:
            for server in _shared.values():
                if server.port == port:
                    return server
        server = MeshcatServer(port=port)
        _shared[port] = server
        return server


def _forget(server: MeshcatServer) -> None:
    with _shared_lock:
        for key, known in list(_shared.items()):
            if known is server:
                del _shared[key]
