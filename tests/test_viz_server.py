"""The viewer's server stays home (127.0.0.1, nothing left after close), its
publisher throttles, and Chromium sees what was drawn, live and offline."""

from __future__ import annotations

import base64
import math
import os
import socket
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import meshcat.geometry as g
import meshcat.transformations as tf
import numpy as np
import psutil
import pytest
import umsgpack
from meshcat.animation import Animation
from meshcat.commands import SetProperty, SetTransform
from meshcat.path import Path as MeshcatPath
from meshcat.servers.tree import find_node

from tests.browser import read_png, screenshot
from workbench.errors import WorkbenchError
from workbench.viz import MeshcatServer, Publisher, Viewer, external_urls, write_static_html
from workbench.viz.publisher import property_command, transform_command

HERE = os.path.relpath(__file__)


def listening() -> set[tuple[str, int]]:
    """(address, port) of every TCP socket this process listens on."""
    return {(c.laddr.ip, c.laddr.port) for c in psutil.Process().net_connections("tcp")
            if c.status == psutil.CONN_LISTEN}


def connections_on(port: int) -> list:
    return [c for c in psutil.Process().net_connections("tcp")
            if c.laddr and c.laddr.port == port]


def viz_threads() -> list[str]:
    return [t.name for t in threading.enumerate()
            if t.name.startswith(("meshcat-server", "workbench-viewer"))]


def live_children() -> set[int]:
    """Pids of this process's live children (other tests may leave some, e.g.
    multiprocessing's resource tracker: compare before and after)."""
    return {p.pid for p in psutil.Process().children(recursive=True)
            if p.status() != psutil.STATUS_ZOMBIE}


@pytest.fixture
def viewer():
    v = Viewer()
    yield v
    v.close()


def scene_transform(server: MeshcatServer, path: str) -> np.ndarray:
    """The transform the server holds for `path` (what a browser opened now gets)."""
    node = find_node(server._bridge.tree, [p for p in path.split("/") if p])
    return np.array(umsgpack.unpackb(node.transform)["matrix"]).reshape(4, 4).T


# -- the server stays home --------------------------------------------------

def test_the_server_listens_on_127_0_0_1_only_and_starts_no_process():
    before, children = listening(), live_children()
    server = MeshcatServer()
    try:
        opened = listening() - before
        assert opened == {("127.0.0.1", server.port), ("127.0.0.1", server.zmq_port)}
        assert not any(ip in ("0.0.0.0", "::") for ip, _ in listening())
        assert server.url == f"http://127.0.0.1:{server.port}/static/"
        assert server.zmq_url == f"tcp://127.0.0.1:{server.zmq_port}"
        assert live_children() == children
    finally:
        server.close()


def test_close_frees_both_ports_and_leaves_no_thread_or_process():
    children = live_children()
    server = MeshcatServer()
    ports = (server.port, server.zmq_port)
    server.visualizer["box"].set_object(g.Box([0.1, 0.1, 0.1]))
    server.close()
    server.close()  # idempotent
    assert not {port for _, port in listening()} & set(ports)
    assert viz_threads() == []
    assert live_children() == children
    again = MeshcatServer(*ports)  # both free again (for a server: TIME_WAIT allowed)
    again.close()


def test_a_process_ending_with_its_viewer_open_closes_it_at_exit():
    # atexit runs last-registered first: this handler sees the viewer after its own close
    code = ("import atexit\n"
            "import meshcat.geometry as g\n"
            "from workbench.viz import Viewer\n"
            "atexit.register(lambda: print('closed at exit:', v.closed, flush=True))\n"
            "v = Viewer(); v.visualizer['box'].set_object(g.Box([1, 1, 1]))\n"
            "print(v.server.port, flush=True)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60, cwd=Path(__file__).parents[1])
    assert done.returncode == 0, done.stderr
    port, closed = done.stdout.splitlines()
    assert closed == "closed at exit: True"
    assert done.stderr == ""
    MeshcatServer(port=int(port)).close()  # its port is free again

def test_close_drops_a_connected_browser_and_its_socket(viewer):
    port = viewer.server.port
    client = socket.create_connection(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    client.sendall((f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                    f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                    "Sec-WebSocket-Version: 13\r\n\r\n").encode())
    client.settimeout(5)
    assert b"101 Switching Protocols" in client.recv(4096)
    assert connections_on(port)
    viewer.close()  # this client never answers the close frame
    assert connections_on(port) == []
    client.close()


def test_a_second_viewer_in_the_same_process_shows_the_same_scene_and_closes_with_it():
    first = Viewer()
    second = Viewer()
    try:
        assert second.url == first.url
        second.visualizer["box"].set_object(g.Box([0.1, 0.1, 0.1]))
        first.visualizer["box"].set_transform(tf.translation_matrix([0.0, 0.5, 0.0]))
        assert scene_transform(first.server, "meshcat/box")[1, 3] == 0.5
        first.close()
        assert second.closed
        third = Viewer()  # a fresh server once the kernel's was closed
        try:
            assert not third.closed
            third.visualizer["box"].set_object(g.Box([0.1, 0.1, 0.1]))
            assert third.server is not first.server
        finally:
            third.close()
    finally:
        first.close()


def test_asking_again_for_the_port_of_our_own_viewer_reuses_it():
    with socket.socket() as s:  # a port free now
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    first = Viewer(port=port)
    try:
        again = Viewer(port=port)  # a notebook cell run twice
        assert again.server is first.server
        assert again.url == f"http://127.0.0.1:{port}/static/"
    finally:
        first.close()


@pytest.mark.parametrize("address", ["127.0.0.1", "0.0.0.0"])
def test_a_port_taken_by_something_else_is_a_workbench_error_naming_it(address):
    before = listening()
    with socket.socket() as other:
        other.bind((address, 0))
        other.listen()
        port = other.getsockname()[1]
        with pytest.raises(WorkbenchError) as err:
            Viewer(port=port)
        assert f"port {port}" in str(err.value) and "already taken" in str(err.value)
        assert str(err.value).startswith(f"{HERE}:")
        with pytest.raises(WorkbenchError, match=f"port {port} .*zmq.* already taken"):
            MeshcatServer(zmq_port=port)
    assert listening() == before  # the half-started server let go of its other port
    assert viz_threads() == []


def test_a_port_that_is_no_port_is_refused():
    with pytest.raises(WorkbenchError, match="1..65535"):
        Viewer(port=70000)


def test_a_closed_viewer_raises_a_workbench_error_on_use(viewer, tmp_path):
    publisher = viewer.publisher
    viewer.close()
    for use in (lambda: viewer.url, lambda: viewer.visualizer, lambda: viewer.publisher,
                lambda: viewer.save_html(tmp_path / "x.html"),
                lambda: publisher.submit({"box": np.eye(4)})):
        with pytest.raises(WorkbenchError, match="viewer was closed") as err:
            use()
        assert str(err.value).startswith(f"{HERE}:")
    assert "closed" in viewer._repr_html_() and "iframe" not in viewer._repr_html_()


def test_the_viewer_shows_inline_as_an_iframe_of_its_page(viewer):
    shown = viewer._repr_html_()
    assert f'<iframe src="{viewer.url}"' in shown
    assert repr(viewer) == f"<Viewer {viewer.url}>"


# -- publishing off the control loop ------------------------------------------

def test_publisher_commands_are_the_bytes_meshcat_itself_sends():
    m = tf.rotation_matrix(0.3, [0, 0, 1]) @ tf.translation_matrix([0.1, 0.2, 0.3])
    ours = transform_command("/meshcat/box", m)
    theirs = SetTransform(m, MeshcatPath(("meshcat", "box"))).lower()
    assert ours == [b"set_transform", b"/meshcat/box", umsgpack.packb(theirs)]
    prop = SetProperty("visible", False, MeshcatPath(("meshcat", "box"))).lower()
    assert property_command("/meshcat/box", "visible", False)[2] == umsgpack.packb(prop)


def test_a_thousand_snapshots_in_a_second_reach_the_server_in_at_most_30_batches(viewer):
    server, publisher = viewer.server, viewer.publisher
    viewer.visualizer["box"].set_object(g.Box([0.1, 0.1, 0.1]))
    start = time.monotonic()
    for i in range(1000):
        publisher.submit({"box": tf.translation_matrix([i / 1000, 0, 0])})
        time.sleep(0.001)
    assert publisher.flush()
    elapsed = time.monotonic() - start
    sent = server.batches_received
    assert sent == publisher.sent
    assert 5 <= sent <= math.ceil(elapsed * 30) + 1
    assert scene_transform(server, "meshcat/box")[0, 3] == 0.999  # the latest one won


def test_snapshots_merge_per_path_and_carry_properties(viewer):
    server, publisher = viewer.server, viewer.publisher
    publisher.submit({"a": tf.translation_matrix([1, 0, 0])})
    publisher.submit({"b": tf.translation_matrix([0, 2, 0]), "a": tf.translation_matrix([3, 0, 0])},
                     {("b", "visible"): np.bool_(False)})
    publisher.submit({"/Cameras/default": tf.translation_matrix([0, 0, 4])})
    assert publisher.flush()
    assert scene_transform(server, "meshcat/a")[0, 3] == 3
    assert scene_transform(server, "meshcat/b")[1, 3] == 2
    assert scene_transform(server, "Cameras/default")[2, 3] == 4
    node = find_node(server._bridge.tree, ["meshcat", "b"])
    assert umsgpack.unpackb(node.properties[-1])["value"] is False


def test_a_snapshot_that_is_not_4x4_is_refused_at_the_callers_line(viewer):
    with pytest.raises(WorkbenchError, match="'box' must be 4×4") as err:
        viewer.publisher.submit({"box": np.eye(3)})
    assert str(err.value).startswith(f"{HERE}:")


def test_handing_over_a_snapshot_costs_a_fraction_of_one_meshcat_round_trip(viewer):
    vis, publisher = viewer.visualizer["box"], viewer.publisher
    snapshot = {f"link{i}": np.eye(4) for i in range(10)}

    def median_time(action, n=200) -> float:
        times = []
        for _ in range(n):
            t = time.perf_counter()
            action()
            times.append(time.perf_counter() - t)
        return float(np.median(times))

    handover = median_time(lambda: publisher.submit(snapshot))
    round_trips = median_time(lambda: [vis.set_transform(np.eye(4)) for _ in range(10)], n=50)
    assert handover < 0.25 * round_trips


def test_due_says_when_a_snapshot_would_be_sent_at_once(viewer):
    publisher = Publisher(viewer.server.zmq_url, rate=2.0)  # a frame every 0.5 s
    try:
        assert publisher.due()
        publisher.submit({"box": np.eye(4)})
        assert publisher.flush()
        assert not publisher.due()  # the frame was just used
        time.sleep(0.6)
        assert publisher.due()
    finally:
        publisher.close()

def test_frames_that_cost_more_are_spaced_so_the_viewer_keeps_to_its_budget(viewer):
    publisher = Publisher(viewer.server.zmq_url)  # 30 a second when frames are cheap
    try:
        publisher.spend(0.002)  # a frame whose drawing took 2 ms: 1 % allows one per 0.2 s
        publisher.submit({"box": np.eye(4)})
        assert publisher.flush()
        time.sleep(0.1)
        assert not publisher.due()  # a 30 Hz period is long past, the budget's is not
        time.sleep(0.2)
        assert publisher.due()
    finally:
        publisher.close()


def test_a_snapshot_is_the_publishers_once_handed_over(viewer):
    publisher = viewer.publisher
    publisher.submit({"box": np.eye(4)})  # sent now: the next one waits for its frame
    matrix = tf.translation_matrix([0.25, 0, 0])
    publisher.submit({"box": matrix})
    matrix[0, 3] = 9.0  # the caller reuses its array at once (a control loop does)
    assert publisher.flush()
    assert scene_transform(viewer.server, "meshcat/box")[0, 3] == 0.25

def test_close_stops_the_publishing_thread(viewer):
    publisher = viewer.publisher
    publisher.submit({"box": np.eye(4)})
    assert publisher.alive
    viewer.close()
    assert not publisher.alive
    assert viz_threads() == []


# -- self-contained HTML ----------------------------------------------------

def test_the_static_page_fetches_nothing_from_elsewhere(viewer, tmp_path):
    viewer.visualizer["box"].set_object(g.Box([0.1, 0.1, 0.1]))
    page = write_static_html(viewer, tmp_path / "scene.html").read_text(encoding="utf-8")
    assert "MeshCat.Viewer" in page and len(page) > 500_000  # the viewer's JS is inlined
    assert external_urls(page) == []
    # the check itself sees what a browser would fetch
    assert external_urls('<script src="https://cdn.example/x.js">') == ["https://cdn.example/x.js"]
    assert external_urls("<link href='//fonts.example/f.css'>") == ["//fonts.example/f.css"]
    assert external_urls('fetch("http://a.example/y")') == ["http://a.example/y"]


def test_an_animation_goes_into_the_static_page_only(viewer, tmp_path):
    vis = viewer.visualizer
    vis["box"].set_object(g.Box([0.1, 0.1, 0.1]))
    anim = Animation()
    with anim.at_frame(vis, 0) as frame:
        frame["box"].set_transform(tf.translation_matrix([0, 0, 0]))
    plain = viewer.static_html()
    animated = viewer.save_html(tmp_path / "anim.html", anim).read_text(encoding="utf-8")
    assert animated.count('fetch("data:') == plain.count('fetch("data:') + 1
    assert find_node(viewer.server._bridge.tree, []).animation is None  # live scene untouched


# -- what a browser shows ---------------------------------------------------

def red(picture: np.ndarray) -> np.ndarray:
    """Pixels of the red box (lit: bright red, little green and blue)."""
    r, gr, b = picture[..., 0], picture[..., 1], picture[..., 2]
    return (r > 0.5) & (gr < 0.25) & (b < 0.25)


def draw_box_and_triad(vis) -> None:
    vis["box"].set_object(g.Box([0.5, 0.5, 0.5]), g.MeshLambertMaterial(color=0xff0000))
    vis["triad"].set_object(g.triad(0.6))
    vis["triad"].set_transform(tf.translation_matrix([0, 0.8, 0]))


@pytest.fixture(scope="module")
def pictures(tmp_path_factory) -> dict[str, np.ndarray | Path]:
    """Chromium's screenshots: an empty scene and the drawn one live (two
    servers), then the drawn one's static file with no server running, and an
    animated one. Two at a time: the machine has two cores."""
    out = tmp_path_factory.mktemp("shots")
    empty, drawn = MeshcatServer(), Viewer()
    try:
        draw_box_and_triad(drawn.visualizer)
        with ThreadPoolExecutor(2) as pool:
            list(pool.map(screenshot, [empty.url, drawn.url],
                          [out / "empty.png", out / "live.png"]))
        page = drawn.save_html(out / "scene.html")
        anim = Animation()
        with anim.at_frame(drawn.visualizer, 0) as frame:
            frame["box"].set_transform(tf.translation_matrix([0, 0, 0]))
        with anim.at_frame(drawn.visualizer, 30) as frame:  # 1 s later
            frame["box"].set_transform(tf.translation_matrix([0, -1.2, 0]))
        animated = drawn.save_html(out / "animated.html", anim)
    finally:
        empty.close()
        drawn.close()
    assert not {port for _, port in listening()} & {drawn.server.port}
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(screenshot, [page, animated], [out / "static.png", out / "animated.png"]))
    return {name: read_png(out / f"{name}.png") for name in
            ("empty", "live", "static", "animated")} | {"dir": out}


def test_chromium_shows_the_box_and_the_triad_drawn_on_the_live_page(pictures):
    empty, live = pictures["empty"], pictures["live"]
    assert live.shape == (600, 800, 3)
    assert red(empty).mean() < 1e-4
    assert red(live).mean() > 0.005  # the box: about 1 % of the picture
    changed = np.abs(live - empty).max(axis=2) > 0.15
    assert (changed & ~red(live)).sum() > 100  # the triad's lines, off the box


def test_the_static_file_shows_the_same_picture_with_no_server_running(pictures):
    live, static = pictures["live"], pictures["static"]
    assert red(static).mean() > 0.005
    assert (np.abs(static - live).max(axis=2) > 0.05).mean() < 0.001


def test_the_static_file_plays_its_animation(pictures):
    live, animated = pictures["live"], pictures["animated"]
    cols_live = np.nonzero(red(live))[1]
    cols_anim = np.nonzero(red(animated))[1]
    assert cols_anim.size > 0.5 * cols_live.size
    assert cols_anim.mean() < cols_live.mean() - 100  # moved to -y: left in the picture

