"""What the viewer draws of a session, live and replayed (issue 10), read from the
scene tree the viewer's server keeps (what a browser opened now receives)."""

from __future__ import annotations

import base64
import os
import socket
import warnings

import mujoco
import numpy as np
import pytest
import umsgpack

import workbench as wb
from tests.conftest import DATA
from workbench.errors import WorkbenchError
from workbench.execution.control_loop import ControlLoop
from workbench.viz import Viewer, external_urls
from workbench.viz.drawing import label_places, view_axes
from workbench.viz.overlay import capture
from workbench.viz.shapes import geom_objects, hex_color, label_png

HERE = os.path.relpath(__file__)


# -- reading the viewer's scene tree ----------------------------------------------

def scene_node(viewer: Viewer, path: str):
    """The server's node at `path` (under /meshcat/workbench), None if absent."""
    node = viewer.server._bridge.tree
    for part in ["meshcat", "workbench", *path.split("/")]:
        if part not in node:
            return None
        node = node[part]
    return node


def transform(viewer: Viewer, path: str) -> np.ndarray:
    node = scene_node(viewer, path)
    assert node is not None and node.transform is not None, path
    return np.array(umsgpack.unpackb(node.transform)["matrix"]).reshape(4, 4).T


def shown(viewer: Viewer, path: str) -> bool:
    """Whether the node at `path` is visible (its last ``visible`` setting)."""
    node = scene_node(viewer, path)
    assert node is not None, path
    values = [umsgpack.unpackb(p)["value"] for p in node.properties
              if umsgpack.unpackb(p)["property"] == "visible"]
    return values[-1] if values else True


def drawn_object(viewer: Viewer, path: str) -> dict:
    node = scene_node(viewer, path)
    assert node is not None and node.object is not None, path
    return umsgpack.unpackb(node.object)["object"]


def children(viewer: Viewer, path: str) -> list[str]:
    node = scene_node(viewer, path)
    return sorted(node) if node is not None else []


def label_text_is(obj: dict, text: str) -> bool:
    """Whether a label sprite shows `text` (its picture is the one rendered for it)."""
    url = obj["images"][0]["url"]
    return url == "data:image/png;base64," + base64.b64encode(label_png(text)[0]).decode()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# -- fixtures: one viewer and one session for the module ---------------------------

@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "usage.xml", library=True, robot="panda")


@pytest.fixture(scope="module")
def viewer():
    v = Viewer()
    yield v
    v.close()


@pytest.fixture
def session(lib, viewer):
    """The module viewer's session on the tabletop, drawn afresh and idle."""
    s = wb.Session(lib, scene="tabletop", viewer=viewer)
    yield s
    viewer.frames = "active"


def stepped(session: wb.Session, skill: str, cycles: int) -> None:
    session.start(skill)
    session.step(cycles)
    assert session.viewer.publisher.flush()


# -- the scene ----------------------------------------------------------------

def test_the_robot_and_workpieces_are_drawn_from_the_plants_geoms_with_their_colours_and_sizes(
        session, viewer):
    model = session.robot.world.model
    expected: dict[str, int] = {}
    for i in range(model.ngeom):
        if model.geom_group[i] <= 2 and model.geom_rgba[i, 3] > 0:
            body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, model.geom_bodyid[i])
            capsule = model.geom_type[i] == mujoco.mjtGeom.mjGEOM_CAPSULE
            expected[body] = expected.get(body, 0) + (3 if capsule else 1)  # + 2 end caps
    assert {b: len(children(viewer, f"bodies/{b}")) for b in expected} == expected
    assert "panda_link3" in expected and "component_1" in expected  # robot and workpiece
    part = drawn_object(viewer, "bodies/component_1/0")
    geom = model.body_geomadr[model.body("component_1").id]
    assert part["materials"][0]["color"] == hex_color(model.geom_rgba[geom])
    box = part["geometries"][0]
    assert [box["width"], box["height"], box["depth"]] == pytest.approx(2 * model.geom_size[geom])


def test_the_collision_copies_of_the_robot_are_not_drawn(session, viewer):
    model = session.robot.world.model
    link = model.body("panda_link1").id
    geoms = range(model.body_geomadr[link], model.body_geomadr[link] + model.body_geomnum[link])
    assert {int(model.geom_group[i]) for i in geoms} == {2, 3}
    visual = sum(1 for i in geoms if model.geom_group[i] == 2)
    assert len(children(viewer, "bodies/panda_link1")) == visual + 2  # a capsule, a cylinder


def test_every_moving_body_is_drawn_where_the_plant_has_it_fingers_included(session, viewer):
    stepped(session, "my_approach", 300)
    data = session.robot.world.data
    for name in ("panda_link4", "panda_hand", "panda_finger_left", "panda_finger_right",
                 "component_1"):
        body = session.robot.world.model.body(name).id
        drawn = transform(viewer, f"bodies/{name}")
        assert drawn[:3, 3] == pytest.approx(data.xpos[body], abs=1e-12)
        assert drawn[:3, :3] == pytest.approx(data.xmat[body].reshape(3, 3), abs=1e-12)


def test_a_perturbed_workpiece_is_drawn_where_it_physically_is(lib, viewer):
    nominal = wb.Session(lib, scene="tabletop").robot.world.data.xpos[
        wb.Session(lib, scene="tabletop").robot.world.model.body("component_1").id].copy()
    moved = wb.Session(lib, scene="tabletop", perturb={"component_1": (0.03, -0.02, 0.0)},
                       viewer=viewer)
    drawn = transform(viewer, "bodies/component_1")[:3, 3]
    assert drawn[:2] == pytest.approx(nominal[:2] + [0.03, -0.02], abs=1e-9)
    # the taught frame stays where it was taught: the plant's workpiece moved, not the frame
    frame = transform(viewer, "frames/component_1")[:3, 3]
    assert frame[:2] == pytest.approx(moved.tree.world("component_1")[1][:2])
    assert np.linalg.norm(frame[:2] - drawn[:2]) == pytest.approx(np.hypot(0.03, 0.02), abs=1e-6)


def test_every_taught_frame_is_a_labelled_triad_while_nothing_runs(session, viewer):
    for name in session.robot.world.frames:
        assert children(viewer, f"frames/{name}") == ["x", "y", "z"]
        assert shown(viewer, f"frames/{name}")
        label = drawn_object(viewer, f"frame_labels/{name}")
        assert label["object"]["type"] == "Sprite" and label_text_is(label, name)
        at = transform(viewer, f"frame_labels/{name}")[:3, 3]
        assert at[2] > session.tree.world(name)[1][2]  # above its frame
    grip = transform(viewer, "frames/grip_point")
    rotation, origin = session.tree.world("grip_point")
    assert grip[:3, 3] == pytest.approx(origin) and grip[:3, :3] == pytest.approx(rotation)


def test_the_active_loop_is_drawn_through_its_chain_frames(session, viewer):
    stepped(session, "my_lin_motion", 20)
    tree = session.tree

    def rod_ends(path: str) -> tuple[np.ndarray, np.ndarray]:
        m = transform(viewer, path)
        return m[:3, 3], m[:3, 3] + m[:3, 1]  # a rod runs along its node's y axis

    robot = ["panda_link0", "panda_flange", "grip_point"]   # robot.chain, ch_tool
    feature = ["panda_link0", "component_1", "grip_point"]  # ch_target, ch_feature
    for side, names in (("robot", robot), ("feature", feature)):
        for j in range(2):
            start, end = rod_ends(f"loops/0/{side}/{j}")
            assert start == pytest.approx(tree.world(names[j])[1], abs=1e-9)
            assert end == pytest.approx(tree.world(names[j + 1])[1], abs=1e-9)
            assert shown(viewer, f"loops/0/{side}/{j}")
    session.run("my_lin_motion")
    assert session.viewer.publisher.flush()
    assert not shown(viewer, "loops/0/robot/0")  # nothing runs: no loop


def test_a_tasks_target_is_drawn_with_its_offsets_applied(session, viewer):
    stepped(session, "my_approach", 5)  # the first lin_motion: offsets 0, 0, 0.1, 0, 0, 0
    [(name, target)] = [t for t in capture(session.tree, session.runner.root, time=0.0,
                                           taught=()).targets]
    expected = np.eye(4)
    expected[:3, :3], expected[:3, 3] = session.tree.world("component_1")
    expected = expected @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1.0]])
    assert target == pytest.approx(expected, abs=1e-9)
    assert transform(viewer, f"targets/{name}") == pytest.approx(expected, abs=1e-9)
    assert label_text_is(drawn_object(viewer, f"target_labels/{name}"), f"{name} (target)")


def test_a_target_keeps_the_coordinates_its_task_leaves_free(lib):
    s = wb.Session(lib, scene="tabletop")
    s.start("my_lin_motion")  # axes z, offsets 0.1: x, y and the orientation are free
    s.step(3)
    [(_name, target)] = capture(s.tree, s.runner.root, time=0.0, taught=()).targets
    rb, pb = s.tree.world("component_1")
    rt, pt = s.tree.world("grip_point")
    local = rb.T @ (target[:3, 3] - pb)
    assert local[:2] == pytest.approx((rb.T @ (pt - pb))[:2], abs=1e-9)  # where the tool is
    assert local[2] == pytest.approx(0.1)
    assert target[:3, :3] == pytest.approx(rt, abs=1e-9)


def test_a_task_whose_every_coordinate_is_force_controlled_has_no_target_pose():
    lib = wb.load(library=True, robot="panda")
    s = wb.Session(lib, scene="peg_in_hole")
    s.start("peg_in_hole")
    s.step(1)
    while not s.active.startswith("peg_in_hole/insert"):
        s.step(25)
    names = [n for n, _ in capture(s.tree, s.runner.root, time=0.0, taught=()).targets]
    assert names == ["hold.tracking_task"]  # press's force task: no pose to draw


def test_the_wrench_is_drawn_at_the_sensor_in_world_axes(session):
    session.start("my_lin_motion")
    wrench = np.array([1.0, -2.0, 3.0, 0.1, 0.2, -0.3])
    overlay = capture(session.tree, session.runner.root, time=0.0, taught=(), wrench=wrench,
                      sensor="ft_site")
    rotation, origin = session.tree.world("ft_site")
    assert overlay.wrench[:3] == pytest.approx(origin)
    assert overlay.wrench[3:6] == pytest.approx(rotation @ wrench[:3])
    assert overlay.wrench[6:] == pytest.approx(rotation @ wrench[3:])


def test_a_push_on_the_tool_shows_as_a_force_arrow_at_the_sensor(session, viewer):
    session.start("my_lin_motion")
    session.step(1)
    assert viewer.publisher.flush()
    assert not shown(viewer, "wrench/force")  # tared at the start: nothing to show
    session.robot.apply_wrench("panda_hand", force=(0.0, 0.0, -40.0), duration=1.0)
    session.step(20)
    assert viewer.publisher.flush()
    assert shown(viewer, "wrench/force")
    force = session.runner.cycle.wrench[:3]
    assert np.linalg.norm(force) > 20.0
    shaft = transform(viewer, "wrench/force/shaft")
    rotation, origin = session.tree.world("ft_site")
    assert shaft[:3, 3] == pytest.approx(origin)
    direction = shaft[:3, 1] / np.linalg.norm(shaft[:3, 1])
    assert direction == pytest.approx(rotation @ force / np.linalg.norm(force), abs=1e-6)
    assert abs(direction[2]) > 0.9  # the push was vertical: the sensor's axes are turned


def test_labels_of_frames_that_coincide_are_stacked_not_overlapping(session, viewer):
    stepped(session, "my_lin_motion", 5)
    labels = [transform(viewer, f"frame_labels/{n}")[:3, 3]
              for n in ("grip_point", "panda_flange", "component_1", "panda_link0")]
    at = session.tree.world("grip_point")[1]
    assert labels[0][:2] == pytest.approx(at[:2]) and labels[0][2] > at[2]
    view = label_places([(np.zeros(3), 0.2, 0.03), (np.zeros(3), 0.2, 0.03),
                         (np.array([1.0, -1.0, 0.0]), 0.2, 0.03)],
                        view_axes(np.array([2.0, 0.0, 1.0]), np.zeros(3)))
    assert view[0][2] == pytest.approx(0.035)  # above its point
    assert view[1][2] - view[0][2] >= 0.03  # the same point: one label over the other
    assert view[2][2] == pytest.approx(0.035)  # far off to the side: left where it is


def test_the_label_shows_the_active_skill_path(session, viewer):
    stepped(session, "my_approach", 300)
    active = session.active
    assert active.startswith("my_approach/")
    labels = [p for p in children(viewer, "labels") if shown(viewer, f"labels/{p}")]
    assert len(labels) == 1
    assert label_text_is(drawn_object(viewer, f"labels/{labels[0]}"), active)


def test_the_camera_frames_the_workcell_from_close_by(session, viewer):
    tree = viewer.server._bridge.tree
    camera = tree["Cameras"]["default"]["rotated"]["<object>"]
    settings = {umsgpack.unpackb(p)["property"]: umsgpack.unpackb(p)["value"]
                for p in camera.properties}
    distance = np.linalg.norm(settings["position"])
    assert 0.8 < distance < 3.0  # meshcat's default stands 3.2 m off, looking at the origin
    # the camera looks at meshcat's origin: the scene is shifted to put the workcell there
    shift = np.array(umsgpack.unpackb(tree["meshcat"]["workbench"].transform)["matrix"])[12:15]
    assert 0.1 < -shift[0] < 0.6 and 0.0 < -shift[2] < 0.6  # the robot's base is not the centre


SHAPES = """<mujoco><asset><mesh name="tetra" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/></asset>
<worldbody><body name="b" pos="0 0 1">
  <geom name="box" type="box" size="0.1 0.2 0.3" rgba="1 0 0 1"/>
  <geom name="cylinder" type="cylinder" size="0.05 0.2" pos="0.5 0 0" rgba="0 1 0 0.5"/>
  <geom name="capsule" type="capsule" size="0.05 0.2"/>
  <geom name="ellipsoid" type="ellipsoid" size="0.1 0.2 0.3"/>
  <geom name="mesh" type="mesh" mesh="tetra"/>
  <geom name="hidden" type="sphere" size="0.1" group="3"/>
  <geom name="clear" type="sphere" size="0.1" rgba="1 1 1 0"/>
</body></worldbody></mujoco>"""


def test_each_kind_of_geom_is_drawn_with_its_size_and_placement():
    model = mujoco.MjModel.from_xml_string(SHAPES)

    def drawn(name: str) -> list:
        return geom_objects(model, model.geom(name).id)

    [box] = drawn("box")
    assert [box.geometry.lengths[i] for i in range(3)] == pytest.approx([0.2, 0.4, 0.6])
    [cylinder] = drawn("cylinder")  # meshcat's runs along y: turned onto the geom's z
    assert (cylinder.geometry.height, cylinder.geometry.radiusTop) == pytest.approx((0.4, 0.05))
    assert cylinder.matrix[:3, 1] == pytest.approx([0, 0, 1]) and cylinder.matrix[0, 3] == 0.5
    assert cylinder.material.opacity == 0.5 and cylinder.material.color == 0x00FF00
    shaft, top, bottom = drawn("capsule")  # a cylinder and two end spheres
    assert (top.matrix[2, 3], bottom.matrix[2, 3]) == pytest.approx((0.2, -0.2))
    [ellipsoid] = drawn("ellipsoid")  # a unit sphere, scaled
    assert np.linalg.norm(ellipsoid.matrix[:3, :3], axis=0) == pytest.approx([0.1, 0.2, 0.3])
    [mesh] = drawn("mesh")  # from the compiled mesh's own vertices and faces
    assert mesh.geometry.vertices.shape == (4, 3) and mesh.geometry.faces.shape == (4, 3)
    assert drawn("hidden") == [] and drawn("clear") == []  # collision group, invisible


# -- which frames show ------------------------------------------------------------

def test_the_frames_setting_chooses_which_frames_show(session, viewer):
    stepped(session, "my_lin_motion", 10)
    frames = ("grip_point", "component_1", "component_2", "panda_link0", "panda_flange")
    visible = {n: shown(viewer, f"frames/{n}") for n in frames}  # "active": the loop's frames
    assert visible == {"grip_point": True, "component_1": True, "component_2": False,
                       "panda_link0": True, "panda_flange": True}
    viewer.frames = ["component_2"]
    session.step(1)
    assert viewer.publisher.flush()
    assert [n for n in frames if shown(viewer, f"frames/{n}")] == ["component_2"]
    viewer.frames = "all"
    session.step(1)
    assert viewer.publisher.flush()
    assert all(shown(viewer, f"frames/{n}") for n in frames)


def test_an_unknown_frame_to_show_is_a_workbench_error_at_the_callers_line(session, viewer):
    with pytest.raises(WorkbenchError, match=r"unknown frame 'component_3' to show \(did you "
                                             r"mean .*'component_1'") as err:
        viewer.frames = ["component_3"]
    assert str(err.value).startswith(f"{HERE}:")
    assert viewer.frames == "active"  # as it was
    other = Viewer(frames=["grip_piont"])  # nothing attached yet: checked when attached
    with pytest.raises(WorkbenchError, match="unknown frame 'grip_piont'") as err:
        wb.Session(session.library, scene="tabletop", viewer=other)
    assert str(err.value).startswith(f"{HERE}:")
    with pytest.raises(WorkbenchError, match="'active', 'all' or a list"):
        viewer.frames = "everything"
    assert session.run("my_lin_motion").event == "succeeded"  # the run is unaffected


# -- live updates -----------------------------------------------------------------

def test_a_run_with_a_viewer_ends_as_the_same_run_without_one(lib, viewer):
    plain = wb.Session(lib, scene="tabletop")
    watched = wb.Session(lib, scene="tabletop", viewer=viewer)
    a, b = plain.run("my_approach"), watched.run("my_approach")
    assert (a.event, a.cycles) == (b.event, b.cycles) == ("succeeded", a.cycles)
    assert np.array_equal(a.trace.q[-1], b.trace.q[-1])
    assert a.frames == b.frames


def test_a_running_session_sends_at_most_30_frames_a_second_never_one_a_cycle(
        session, viewer, monkeypatch):
    from workbench.viz.live import LiveView

    built = []
    publish = LiveView.publish
    monkeypatch.setattr(LiveView, "publish", lambda self, loop=None: (built.append(1),
                                                                      publish(self, loop)))
    before = viewer.server.batches_received
    result = session.run("my_approach")
    assert viewer.publisher.flush()
    sent = viewer.server.batches_received - before
    assert 1 <= sent <= 30 * result.wall_time + 3
    assert len(built) <= sent + 3 < result.cycles / 20  # snapshots only when a frame is due


def test_a_viewer_set_while_a_run_is_paused_follows_the_rest_of_it(lib, viewer, monkeypatch):
    from workbench.viz.live import LiveView

    built = []
    publish = LiveView.publish
    monkeypatch.setattr(LiveView, "publish", lambda self, loop=None: (built.append(loop),
                                                                      publish(self, loop)))
    # 30 frames a second, not fewer as a costly frame in a run going flat out would
    # have it: the rest of the run takes a tenth of a second here
    monkeypatch.setattr("workbench.viz.live.BUDGET", None)
    s = wb.Session(lib, scene="tabletop")
    s.start("my_approach")
    s.step(10)
    s.viewer = viewer
    s.step(200)
    assert viewer.publisher.flush()
    assert transform(viewer, "bodies/panda_link4")[:3, 3] == pytest.approx(
        s.robot.world.data.xpos[s.robot.world.model.body("panda_link4").id])
    during = len(built)
    s.resume()
    assert len(built) - during >= 2  # while it ran, not only once it ended
    s.start("my_approach")
    s.step(10)
    s.viewer = None
    during = len(built)
    s.resume()
    assert len(built) == during  # detached: nothing drawn


def test_with_realtime_the_robot_moves_at_its_real_speed_in_the_viewer(lib, viewer):
    s = wb.Session(lib, scene="tabletop", realtime=True, viewer=viewer)
    result = s.run("my_approach", timeout=0.6)
    assert result.status == "timed out"
    assert 0.8 < result.realtime_factor < 1.1


def test_two_sessions_share_a_viewer_which_shows_the_last_one_run(lib, viewer):
    table = wb.Session(lib, scene="tabletop", viewer=viewer)
    pegs = wb.Session(wb.load(library=True, robot="panda"), scene="peg_in_hole", viewer=viewer)
    assert scene_node(viewer, "bodies/peg") is not None
    assert scene_node(viewer, "bodies/component_1") is None
    table.run("my_lin_motion")
    assert scene_node(viewer, "bodies/component_1") is not None
    assert scene_node(viewer, "bodies/peg") is None
    assert pegs.viewer is table.viewer
    table.start("my_approach")
    again = wb.Session(pegs.library, scene="peg_in_hole", viewer=viewer)  # drawn over it
    table.step(100)  # a session not shown does not draw into the other's scene
    assert viewer.publisher.flush()
    link = again.robot.world.model.body("panda_link4").id
    assert transform(viewer, "bodies/panda_link4")[:3, 3] == pytest.approx(
        again.robot.world.data.xpos[link])


def test_a_cell_run_again_reuses_the_kernels_viewer(lib, viewer):
    again = Viewer()
    assert again.server is viewer.server and again.url == viewer.url
    s = wb.Session(lib, scene="tabletop", viewer=again)
    assert s.run("my_lin_motion").event == "succeeded"


def test_a_closed_viewer_is_refused_when_attached(lib):
    closed = Viewer(port=free_port())
    closed.close()
    with pytest.raises(WorkbenchError, match="viewer was closed") as err:
        wb.Session(lib, scene="tabletop", viewer=closed)
    assert str(err.value).startswith(f"{HERE}:")
    s = wb.Session(lib, scene="tabletop")
    with pytest.raises(WorkbenchError, match="viewer was closed") as err:
        s.viewer = closed
    assert str(err.value).startswith(f"{HERE}:") and s.viewer is None
    with pytest.raises(WorkbenchError, match="takes a wb.Viewer"):
        s.viewer = "http://127.0.0.1:7000"


def test_a_viewer_closed_during_a_run_stops_drawing_and_the_run_ends_as_without(lib):
    own = Viewer(port=free_port())
    s = wb.Session(lib, scene="tabletop", viewer=own)
    s.observers.append(lambda loop: own.close() if loop.cycles == 100 else None)
    with pytest.warns(RuntimeWarning, match="viewer was closed"):
        result = s.run("my_approach")
    expected = wb.Session(lib, scene="tabletop").run("my_approach")
    assert (result.event, result.cycles) == (expected.event, expected.cycles)
    assert np.array_equal(result.trace.q[-1], expected.trace.q[-1])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no second warning on the next run
        assert s.run("my_lin_motion").event == "succeeded"


def test_a_port_taken_by_something_else_leaves_the_session_to_run_without_a_viewer(lib):
    with socket.socket() as other:
        other.bind(("127.0.0.1", 0))
        other.listen()
        with pytest.raises(WorkbenchError, match="already taken"):
            Viewer(port=other.getsockname()[1])
    assert wb.Session(lib, scene="tabletop").run("my_lin_motion").event == "succeeded"


# -- recorded runs ----------------------------------------------------------------

def test_every_run_is_recorded_at_about_30_frames_a_simulated_second(lib):
    s = wb.Session(lib, scene="tabletop")
    result = s.run("my_approach")
    rec = result.recording
    assert 28 <= len(rec) / result.sim_time <= 32
    assert rec.times[0] == 0.0 and rec.times[-1] == pytest.approx(result.sim_time)
    assert np.array_equal(rec.qpos[-1], s.robot.world.data.qpos)  # the plant, at the end
    paths = [o.path for o in rec.overlays]
    assert paths[0].startswith("my_approach/") and paths[-1] == ""  # ended: nothing runs
    assert rec.model is s.robot.world.model


def test_replay_plays_the_run_as_a_scrubbable_animation(lib, viewer):
    result = wb.Session(lib, scene="tabletop").run("my_approach")
    result.replay(viewer)
    root = viewer.server._bridge.tree
    command = umsgpack.unpackb(root.animation)
    clips = {a["path"].removeprefix("/meshcat/workbench/"): a["clip"]
             for a in command["animations"]}
    link = {t["name"]: t for t in clips["bodies/panda_link4"]["tracks"]}
    assert set(link) == {".position", ".quaternion"}
    fps = clips["bodies/panda_link4"]["fps"]
    assert link[".position"]["keys"][-1]["time"] / fps == pytest.approx(result.sim_time)
    rods = [c for p, c in clips.items() if p.startswith("loops/")]
    assert rods and all(".scale" in {t["name"] for t in c["tracks"]} for c in rods)
    labels = [c for p, c in clips.items() if p.startswith("labels/")]
    assert len(labels) >= 3  # a label per active path, shown in turn
    assert all(".visible" in {t["name"] for t in c["tracks"]} for c in labels)
    assert command["options"]["play"] is True
    for path, clip in clips.items():  # a track holds its first key before it: key it at 0
        for track in clip["tracks"]:
            if track["name"] == ".visible":
                assert track["keys"][0]["time"] == 0.0, path
    flange = {t["name"]: t for t in clips["frame_labels/panda_flange"]["tracks"]}[".visible"]
    assert [k["value"] for k in flange["keys"]][0] is True  # shown while the loop runs...
    assert [k["value"] for k in flange["keys"]][-1] is False  # ...hidden once it ended


def test_save_html_writes_one_self_contained_page_and_leaves_no_server(lib, tmp_path):
    import psutil

    result = wb.Session(lib, scene="tabletop").run("my_lin_motion")
    before = {c.laddr.port for c in psutil.Process().net_connections("tcp")
              if c.status == psutil.CONN_LISTEN}
    page = result.save_html(tmp_path / "run.html")
    after = {c.laddr.port for c in psutil.Process().net_connections("tcp")
             if c.status == psutil.CONN_LISTEN}
    assert after == before
    html = page.read_text(encoding="utf-8")
    assert external_urls(html) == [] and "MeshCat.Viewer" in html
    assert html.count('fetch("data:') > 50  # the scene's commands and the animation, inlined


def test_a_run_without_a_recording_cannot_be_replayed(lib, viewer):
    s = wb.Session(lib, scene="tabletop")
    loop = ControlLoop(lib["my_lin_motion"], lib["robot"], s.robot, s.tree)
    result = loop.run(timeout=5)
    with pytest.raises(WorkbenchError, match="not recorded") as err:
        result.replay(viewer)
    assert str(err.value).startswith(f"{HERE}:")


def test_replaying_in_a_closed_viewer_is_a_workbench_error(lib):
    result = wb.Session(lib, scene="tabletop").run("my_lin_motion")
    closed = Viewer(port=free_port())
    closed.close()
    with pytest.raises(WorkbenchError, match="viewer was closed") as err:
        result.replay(closed)
    assert str(err.value).startswith(f"{HERE}:")
