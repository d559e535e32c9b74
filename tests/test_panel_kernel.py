"""The panel in a real Jupyter kernel: a run started from the panel leaves the kernel
free, so a pause click -- a comm message from the browser -- arrives and is obeyed
while the skill runs (issue 11; `workbench.widgets.panel_run`)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest
from jupyter_client.manager import start_new_kernel

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def kernel() -> Iterator[object]:
    manager, client = start_new_kernel(kernel_name="python3", cwd=str(ROOT))
    try:
        yield client
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


def run(client, code: str) -> str:  # noqa: ANN001 - a BlockingKernelClient
    """Execute `code`; its printed output (an error fails the test)."""
    out: list[str] = []

    def collect(msg: dict) -> None:
        if msg["msg_type"] == "stream":
            out.append(msg["content"]["text"])
        elif msg["msg_type"] == "error":
            out.append("\n".join(msg["content"]["traceback"]))

    reply = client.execute_interactive(code, timeout=120, output_hook=collect)
    assert reply["content"]["status"] == "ok", "".join(out)
    return "".join(out)


def test_a_pause_click_from_the_browser_arrives_while_the_panel_runs(kernel) -> None:  # noqa: ANN001
    ids = json.loads(run(kernel, """
import json, workbench as wb
lib = wb.load("tests/data/usage.xml", library=True, robot="panda")
s = wb.Session(lib)
p = wb.panel(lib["my_lin_motion"], session=s)
p.field("monitors.monitor.errors").value = "1e-9"   # never converges: runs its 30 s
p.button("run").click()
print(json.dumps({"pause": p.button("pause").model_id}))
"""))
    # what the browser sends when the pause button is clicked
    msg = kernel.session.msg("comm_msg", {"comm_id": ids["pause"], "data": {
        "method": "custom", "content": {"event": "click"}}})
    kernel.shell_channel.send(msg)
    out = run(kernel, """
result = p.wait(60)
print(result is None, p.status.split(" · ")[0], s.runner.time < 29)
p.button("stop").click(); print(p.result.status)
""")
    assert out.split() == ["True", "paused", "my_lin_motion", "True", "stopped"]
