"""``workbench run --viz`` and ``--html`` as a user types them (DESIGN §11).

Every wait on the child process is bounded: a viewer that never prints its
URL, a page that never answers or a process that ignores Ctrl-C fails the
test instead of hanging it.
"""

from __future__ import annotations

import base64
import json
import queue
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import psutil
import pytest
import umsgpack

from tests.conftest import DATA

ROOT = Path(__file__).resolve().parents[1]
USAGE = str(DATA / "usage.xml")
URL = re.compile(r"http://127\.0\.0\.1:(\d+)/\S*")
WAIT_S = 60.0  # for anything the child should do in a few seconds

# main() as `python -m workbench` calls it, then what the process still holds once it
# returned: threads besides the main one, and listening sockets.
AFTER_MAIN = """
import sys, threading, psutil
from workbench.cli import main
code = main(sys.argv[1:])
print("threads:", sorted(t.name for t in threading.enumerate()
                         if t is not threading.main_thread()), file=sys.stderr)
print("listening:", sorted(c.laddr.port for c in psutil.Process().net_connections("tcp")
                           if c.status == psutil.CONN_LISTEN), file=sys.stderr)
sys.exit(code)
"""


def workbench(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "workbench", *args], capture_output=True,
                          text=True, timeout=300, cwd=ROOT)


def forever(folder: Path) -> str:
    path = folder / "forever.xml"
    path.write_text('<library><clone id="forever" prototype="idle"/></library>')
    return str(path)


# ------------------------------------------------------------------ --html
def commands(html: str) -> list[dict]:
    """The meshcat commands a static page carries (base64 msgpack, inlined)."""
    found = re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in found]


def test_html_writes_one_self_contained_page_holding_the_scene_and_the_run(
        tmp_path: Path) -> None:
    from workbench.viz import external_urls

    out = tmp_path / "run.html"
    proc = workbench("run", USAGE, "--skill", "my_lin_motion", "--html", str(out))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("my_lin_motion: ended with 'succeeded'")
    assert f"wrote the run's replay to {out}" in proc.stderr
    html = out.read_text()
    assert external_urls(html) == []
    assert not re.search(r"""\b(?:src|href)\s*=\s*["']?(?:https?:)?//""", html)
    found = commands(html)
    drawn = [c["path"] for c in found if c["type"] == "set_object"]
    assert len(drawn) >= 10  # the robot's links, the workpieces, the frames
    assert any("component_1" in p for p in drawn)
    animations = [c for c in found if c["type"] == "set_animation"]
    assert len(animations) == 1 and animations[0]["animations"]  # the run, replayed


def test_html_of_a_run_that_times_out_is_still_written_and_exits_1(tmp_path: Path) -> None:
    out = tmp_path / "late.html"
    proc = workbench("run", forever(tmp_path), "--timeout", "0.3", "--html", str(out))
    assert proc.returncode == 1
    assert "timed out" in proc.stdout
    assert any(c["type"] == "set_animation" for c in commands(out.read_text()))


@pytest.mark.parametrize("where", ["missing/run.html", "."])
def test_html_where_no_file_can_be_written_exits_2_naming_the_path_before_running(
        tmp_path: Path, where: str) -> None:
    target = tmp_path / where
    proc = workbench("run", USAGE, "--skill", "my_lin_motion", "--html", str(target))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and f"--html {target}" in lines[0], proc.stderr
    assert proc.stdout == ""  # refused before the run, not after it
    assert not target.is_file()


# ------------------------------------------------------------------- --viz
class Child:
    """A running ``workbench`` process whose output lines are read as they come."""

    def __init__(self, *args: str) -> None:
        self.proc = subprocess.Popen([sys.executable, *args], cwd=ROOT, text=True,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.lines: queue.Queue[tuple[str, str]] = queue.Queue()
        self.seen: list[tuple[str, str]] = []
        for name, stream in (("out", self.proc.stdout), ("err", self.proc.stderr)):
            threading.Thread(target=self._read, args=(name, stream), daemon=True).start()

    def _read(self, name: str, stream) -> None:  # noqa: ANN001
        for line in stream:
            self.lines.put((name, line.rstrip("\n")))

    def wait_for(self, pattern: str, timeout: float = WAIT_S) -> tuple[str, re.Match[str]]:
        """The first line (from either stream) matching `pattern`: (stream, match).
        Lines read while waiting for an earlier pattern count too: the two streams
        arrive through two threads, in either order."""
        for name, line in self.seen:
            found = re.search(pattern, line)
            if found:
                return name, found
        end = time.monotonic() + timeout
        while True:
            left = end - time.monotonic()
            try:
                name, line = self.lines.get(timeout=max(left, 0.01))
            except queue.Empty:
                raise AssertionError(f"no line matching {pattern!r} within {timeout} s; "
                                     f"seen: {self.seen}") from None
            self.seen.append((name, line))
            found = re.search(pattern, line)
            if found:
                return name, found

    def interrupt(self, timeout: float = WAIT_S) -> int:
        """Ctrl-C; the exit code, once the process has ended."""
        self.proc.send_signal(signal.SIGINT)
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            raise AssertionError(f"still running {timeout} s after SIGINT") from None

    def rest(self) -> list[tuple[str, str]]:
        """Every line read so far and what was left (call once the process ended)."""
        time.sleep(0.2)  # the reader threads catch up with the closed pipes
        while not self.lines.empty():
            self.seen.append(self.lines.get())
        return self.seen

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(10)


@pytest.fixture
def child():
    made: list[Child] = []

    def start(*args: str) -> Child:
        made.append(Child(*args))
        return made[-1]

    yield start
    for c in made:
        c.kill()


def refused(port: int) -> bool:
    with socket.socket() as sock:
        sock.settimeout(5)
        return sock.connect_ex(("127.0.0.1", port)) != 0


def test_viz_prints_a_local_url_keeps_the_page_up_after_the_run_and_ctrl_c_exits_0(
        child) -> None:
    c = child("-m", "workbench", "run", USAGE, "--skill", "my_lin_motion", "--viz")
    stream, url = c.wait_for(URL.pattern)
    assert stream == "out"
    port = int(url.group(1))
    started = time.monotonic()
    c.wait_for(r"^my_lin_motion: ended with 'succeeded' after 2\.\d+ s")
    # paced to real time: the 2 s of robot time took about that long on the wall clock
    assert time.monotonic() - started > 1.5
    c.wait_for(r"stays open at http://127\.0\.0\.1:\d+/.*Ctrl-C")
    time.sleep(0.5)
    assert c.proc.poll() is None  # waits for Ctrl-C
    with urllib.request.urlopen(url.group(0), timeout=WAIT_S) as page:
        assert page.status == 200 and "meshcat" in page.read().decode().lower()
    listens = [conn.laddr for conn in psutil.Process(c.proc.pid).net_connections("tcp")
               if conn.status == psutil.CONN_LISTEN]
    assert listens and {addr.ip for addr in listens} == {"127.0.0.1"}
    assert port in {addr.port for addr in listens}
    assert c.interrupt() == 0
    assert all(refused(addr.port) for addr in listens)


def test_viz_exit_code_is_the_runs_and_nothing_is_left_once_the_viewer_closed(
        child, tmp_path: Path) -> None:
    c = child("-c", AFTER_MAIN, "run", forever(tmp_path), "--timeout", "0.5", "--viz",
              "--json")
    stream, _ = c.wait_for(URL.pattern)
    assert stream == "err"  # stdout holds the JSON object only
    c.wait_for("Ctrl-C")
    assert c.interrupt() == 1
    lines = c.rest()
    out = [line for name, line in lines if name == "out"]
    assert len(out) == 1 and json.loads(out[0])["event"] is None
    err = [line for name, line in lines if name == "err"]
    assert any("timed out" in line for line in err)
    assert "threads: []" in err and "listening: []" in err


def test_ctrl_c_during_a_viz_run_closes_the_viewer_and_exits_130(child, tmp_path: Path) -> None:
    c = child("-m", "workbench", "run", forever(tmp_path), "--timeout", "300", "--viz")
    _, url = c.wait_for(URL.pattern)
    time.sleep(1.0)  # into the run
    assert c.interrupt() == 130
    assert ("err", "interrupted") in c.rest()
    assert refused(int(url.group(1)))
