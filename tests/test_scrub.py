"""The scrubber (issue 11): a time slider over a finished run moves the cursor on its
plots, shows that cycle's priority stack, and draws the recorded frame of that time
in a real viewer (read back from the scene tree its server keeps)."""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import workbench as wb  # noqa: E402
from tests.test_trace_errors import SKILLS  # noqa: E402
from tests.test_viz_scene import transform  # noqa: E402
from workbench.errors import WorkbenchError  # noqa: E402
from workbench.execution.control_loop import ControlLoop  # noqa: E402
from workbench.widgets.scrub import scrubber  # noqa: E402

HERE = os.path.relpath(__file__)


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> wb.Library:
    path = tmp_path_factory.mktemp("skills") / "scrub_skills.xml"
    path.write_text(SKILLS)
    return wb.load(path, library=True, robot="panda")


@pytest.fixture(scope="module")
def touch(lib: wb.Library):
    result = wb.Session(lib, scene="tabletop").run("touch_table", timeout=10)
    assert result.event == "succeeded", result.message
    return result


@pytest.fixture(scope="module")
def viewer():
    v = wb.Viewer()
    yield v
    v.close()


def test_moving_the_slider_moves_the_cursor_and_shows_that_cycles_stack(touch):
    w = scrubber(touch)
    t = touch.trace.time
    assert w.slider.value == t[-1]  # it starts where the run ended
    assert all(list(c.get_xdata()) == [t[-1], t[-1]] for c in w.cursor)
    before = (bytes(w.picture.value), w.stack.value)
    assert "touch/move: velocity_task" in w.stack.value  # the touch: three skills together
    assert "touch/hold: tracking_task" in w.stack.value
    w.slider.value = 1.0  # the approach alone
    i = w.cycle
    assert t[i] == pytest.approx(1.0)  # the cycle at that time
    assert all(list(c.get_xdata()) == [1.0, 1.0] for c in w.cursor)
    assert bytes(w.picture.value) != before[0]
    assert bytes(w.picture.value).startswith(b"\x89PNG")
    assert w.stack.value != before[1]
    assert "above: tracking_task" in w.stack.value and "touch/" not in w.stack.value
    assert w.status.value == f"t = {t[i]:.3f} s, cycle {i}: touch_table/above"


def test_the_slider_spans_the_run_a_step_a_cycle(touch):
    w = wb.widgets.scrubber(touch)  # as the package offers it
    t = touch.trace.time
    assert (w.slider.min, w.slider.max) == (t[0], t[-1])
    assert w.slider.step == pytest.approx(t[1] - t[0])


def link_pose(recording, frame: int, body: str) -> np.ndarray:
    """Where the plant had `body` at recorded `frame` (4×4, world)."""
    data = mujoco.MjData(recording.model)
    data.qpos[:] = recording.qpos[frame]
    mujoco.mj_kinematics(recording.model, data)
    b = mujoco.mj_name2id(recording.model, mujoco.mjtObj.mjOBJ_BODY, body)
    m = np.eye(4)
    m[:3, :3] = data.xmat[b].reshape(3, 3)
    m[:3, 3] = data.xpos[b]
    return m


def test_with_a_viewer_the_slider_draws_the_robot_as_recorded_at_that_time(touch, viewer):
    rec = touch.recording
    w = scrubber(touch, viewer)
    assert w.view.shown is None  # the viewer shows the run's end already: left as it is
    for time in (0.0, 1.5):
        w.slider.value = time
        assert w.view.flush()
        k = int(np.argmin(np.abs(np.asarray(rec.times) - time)))
        assert w.view.shown == k and abs(rec.times[k] - time) <= 0.5 / rec.fps + 1e-9
        drawn = transform(viewer, "bodies/panda_link4")
        assert np.allclose(drawn, link_pose(rec, k, "panda_link4"))
        assert f"frame {k + 1}/{len(rec)} in the viewer" in w.status.value
    assert not np.allclose(drawn, link_pose(rec, 0, "panda_link4"))  # the robot moved


def test_scrubbing_in_a_viewer_a_run_that_was_not_recorded_is_refused(lib, viewer):
    s = wb.Session(lib, scene="tabletop")
    result = ControlLoop(lib["two_heights"], lib["robot"], s.robot, s.tree).run(timeout=1)
    with pytest.raises(WorkbenchError, match="not recorded") as err:
        scrubber(result, viewer)
    assert str(err.value).startswith(f"{HERE}:")
    assert scrubber(result).cycle == result.cycles - 1  # without a viewer: the plots alone


def test_the_status_of_a_windowed_run_names_the_runs_cycle_not_the_kept_row(lib):
    result = wb.Session(lib, scene="tabletop", trace_window=200).run("touch_table", timeout=10)
    trace = result.trace
    assert trace.dropped > 0
    w = scrubber(result)
    w.slider.value = trace.time[5]
    assert w.cycle == 5
    assert f"cycle {trace.dropped + 5}: " in w.status.value
