"""A plant's scene in meshcat: set up once, then updated from poses and overlays.

Everything is drawn under ``/meshcat/workbench`` (`ROOT`):

- ``bodies/<body>``: each body of the plant's MuJoCo model with its geoms
  (`workbench.viz.shapes`), posed from ``data.xpos``/``xmat`` -- the model
  the simulation steps, so a perturbed workpiece is drawn where it is;
- ``frames/<name>``, ``frame_labels/<name>``: a triad per shown frame, its
  label above its origin (stacked where frames coincide: `label_places`);
- ``loops/<k>/robot/<j>``, ``loops/<k>/feature/<j>``: rods along each active
  loop's robot path (orange) and feature path (blue);
- ``targets/<skill.task>``, ``target_labels/<skill.task>``: a task's target
  pose (a yellow ball, a small triad) and its label;
- ``wrench/force``, ``wrench/torque``: arrows at the sensor (0.01 m per N,
  0.1 m per Nm), drawn above 0.5 N and 0.05 Nm;
- ``labels/<k>``: the active skill path, a label above the workcell (one node
  per path shown so far, the current one visible: a replay toggles them).

The camera. meshcat 0.3.2 has no ``set_cam_pos`` and its camera always looks
at the origin of the world: the root is shifted so that the workcell's
centre (the robot and the workpieces at set-up) is that origin, and the
camera (``/Cameras/default/rotated/<object>``, whose axes are three.js's y-up
ones) is put where that box fills most of the view. meshcat's grid and axes
are hidden: the plant's floor and table are drawn.

A `Drawing` remembers what the scene holds (nodes made, visibility, the last
transforms sent) so that an update sends only what changed; `setup` starts
that record afresh. Nodes that come and go (frames, loop rods, targets,
labels) are made when first needed and hidden, not deleted, when not.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from functools import lru_cache
from typing import Any

import mujoco
import numpy as np

from . import shapes
from .overlay import Overlay
from .publisher import delete_command, object_command, property_command, transform_command

ROOT = "workbench"
ROBOT_PATH_COLOR = 0xF28C28
FEATURE_PATH_COLOR = 0x1E88E5
TARGET_COLOR = 0xF5C518
FORCE_COLOR, TORQUE_COLOR = 0xD81B60, 0x8E24AA
FORCE_SCALE, TORQUE_SCALE = 0.01, 0.1  # m per N, m per Nm
FORCE_MIN, TORQUE_MIN = 0.5, 0.05
FRAME_LABEL, TARGET_LABEL, PATH_LABEL = 0.03, 0.025, 0.05  # m: label heights
LOOK_HEIGHT = 0.35  # the camera looks at this fraction of the workcell's height
FOV_DEG = 40.0  # narrower than meshcat's 75°: less distortion, labels of even size
VIEW_DIRECTION = np.array([0.8, -1.0, 0.6])  # from the workcell's centre to the camera

Commands = list[list[bytes]]


@lru_cache(maxsize=4096)
def node(*parts: str) -> str:
    """The scene path of a node under `ROOT` (a ``/`` in a name would nest it)."""
    return "/".join([ROOT, *(p.replace("/", "_") for p in parts)])


def select_frames(setting: str | Sequence[str], overlay: Overlay,
                  taught: Iterable[str]) -> list[str]:
    """The frames `setting` shows in `overlay`: ``"all"`` (taught, temporary and
    those the loops use), ``"active"`` (those the active skills use; all taught
    and temporary frames when nothing runs) or the listed names."""
    known = overlay.frames
    if isinstance(setting, str):
        base = [n for n in [*taught, *overlay.temporary] if n in known]
        if setting == "all":
            return list(dict.fromkeys([*base, *sorted(overlay.used)]))
        if not overlay.path:
            return base
        return [n for n in known if n in overlay.used]
    return [n for n in setting if n in known]


class Drawing:
    """The scene of a plant model (see module doc)."""

    def __init__(self, model: mujoco.MjModel, taught: Sequence[str]) -> None:
        self.model = model
        self.taught = tuple(taught)
        self.bodies = shapes.model_shapes(model)
        fixed = model.body_weldid
        self.moving = [b for b in self.bodies if fixed[b.body] != 0]
        self._moving_ids = np.array([b.body for b in self.moving], dtype=int)
        self._moving_paths = [node("bodies", b.name) for b in self.moving]
        self.center = np.zeros(3)
        self.radius = 1.0
        self.view = view_axes(np.array([3.0, 0.0, 1.0]), self.center)  # set by setup
        self._reset()

    def _reset(self) -> None:
        self._sent: dict[str, bytes] = {}  # path → the bytes of the matrix last sent
        self._visible: dict[str, bool] = {}
        self._nodes: set[str] = set()
        self._hideable: list[str] = []  # the overlay's nodes, hidden unless shown
        self._labels: dict[str, str] = {}  # active path → its label's node
        self.new_nodes: list[str] = []
        """The nodes the last `update` made (a replay hides them until then)."""

    # -- set-up -------------------------------------------------------------
    def setup(self, data: mujoco.MjData) -> Commands:
        """The commands that draw the scene afresh (the plant posed as in `data`)."""
        self._reset()
        self.center, self.radius = self._workcell(data)
        out: Commands = [delete_command("/meshcat/" + ROOT)]
        for body in self.bodies:
            for k, obj in enumerate(body.objects):
                out.append(object_command(_abs(node("bodies", body.name, str(k))), obj))
            out.append(transform_command(_abs(node("bodies", body.name)),
                                         _body_matrix(data, body.body)))
        shift = np.eye(4)
        shift[:3, 3] = -self.center
        out.append(transform_command("/meshcat/" + ROOT, shift))
        for part, color in (("force", FORCE_COLOR), ("torque", TORQUE_COLOR)):
            out.append(object_command(_abs(node("wrench", part, "shaft")),
                                      shapes.rod(color, 0.005)))
            out.append(object_command(_abs(node("wrench", part, "head")),
                                      shapes.cone(color, 0.012, 0.03)))
            out.append(property_command(_abs(node("wrench", part)), "visible", False))
            self._visible[node("wrench", part)] = False
        distance = 1.0 * self.radius / np.tan(np.radians(FOV_DEG / 2))
        x, y, z = distance * VIEW_DIRECTION / np.linalg.norm(VIEW_DIRECTION)
        self.view = view_axes(self.center + (x, y, z), self.center)
        out.append(transform_command("/Cameras/default", np.eye(4)))
        camera = "/Cameras/default/rotated/<object>"
        out.append(property_command(camera, "position", [x, z, -y]))  # three.js y-up axes
        out.append(property_command(camera, "fov", FOV_DEG))
        out.append(property_command("/Grid", "visible", False))
        out.append(property_command("/Axes", "visible", False))
        return out

    def _workcell(self, data: mujoco.MjData) -> tuple[np.ndarray, float]:
        """The point the camera looks at and the radius it must see: the box around
        the bodies that are not the world's (the robot, the workpieces) and the
        taught frames, looked at low (the work is done near the table, not at the
        robot's shoulder)."""
        m = self.model
        lows, highs = [], []
        for body in self.bodies:
            if body.body == 0:
                continue
            start, count = int(m.body_geomadr[body.body]), int(m.body_geomnum[body.body])
            for i in range(start, start + count):
                if int(m.geom_group[i]) in shapes.VISIBLE_GROUPS:
                    r = float(m.geom_rbound[i])
                    lows.append(data.geom_xpos[i] - r)
                    highs.append(data.geom_xpos[i] + r)
        for name in self.taught:
            site = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, name)
            if site >= 0:
                lows.append(data.site_xpos[site] - 0.05)
                highs.append(data.site_xpos[site] + 0.05)
        if not lows:
            return np.zeros(3), 1.0
        low, high = np.min(lows, axis=0), np.max(highs, axis=0)
        center = (low + high) / 2
        center[2] = low[2] + LOOK_HEIGHT * (high[2] - low[2])
        return center, max(float(np.linalg.norm(high - low)) / 2, 0.1)

    # -- updates ------------------------------------------------------------
    def body_transforms(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """Path → 4×4 of every moving body (those welded to the world never move)."""
        ids = self._moving_ids
        m = np.zeros((len(ids), 4, 4))
        m[:, :3, :3] = data.xmat[ids].reshape(-1, 3, 3)
        m[:, :3, 3] = data.xpos[ids]
        m[:, 3, 3] = 1.0
        return dict(zip(self._moving_paths, m, strict=True))

    def update(self, transforms: dict[str, np.ndarray], overlay: Overlay | None,
               frames: Sequence[str]) -> tuple[dict[str, np.ndarray],
                                               dict[tuple[str, str], Any], dict[str, Any]]:
        """What changed since the last update: (transforms, properties, new objects)
        for `Publisher.submit`. `transforms` are the bodies'; `frames` those to show."""
        props: dict[tuple[str, str], Any] = {}
        objects: dict[str, Any] = {}
        self.new_nodes = []
        poses = dict(transforms)
        if overlay is not None:
            self._overlay(overlay, frames, poses, props, objects)
        changed = {}
        sent = self._sent
        for path, matrix in poses.items():
            raw = matrix.tobytes()  # one bytes compare, not an array compare per pose
            if sent.get(path) != raw:
                changed[path] = matrix
                sent[path] = raw
        return changed, props, objects

    def _show(self, path: str, visible: bool, props: dict[tuple[str, str], Any]) -> None:
        if self._visible.get(path, True) != visible:
            self._visible[path] = visible
            props[(path, "visible")] = visible

    def _made(self, path: str) -> bool:
        """Whether node `path` exists; if not, it counts as made now."""
        if path in self._nodes:
            return True
        self._nodes.add(path)
        self.new_nodes.append(path)
        if path.startswith(_HIDEABLE):
            self._hideable.append(path)
        return False

    def _hide_others(self, shown: set[str], props: dict[tuple[str, str], Any]) -> None:
        """Show the overlay's nodes in `shown`, hide the rest (frames, labels, loops,
        targets no longer in use)."""
        for path in self._hideable:
            self._show(path, path in shown, props)

    def _overlay(self, overlay: Overlay, frames: Sequence[str], poses: dict[str, np.ndarray],
                 props: dict[tuple[str, str], Any], objects: dict[str, Any]) -> None:
        shown: set[str] = set()
        tags: list[tuple[str, np.ndarray, float]] = []  # label node, the point it names, width
        for name in frames:
            path, tag = node("frames", name), node("frame_labels", name)
            if not self._made(path):
                objects.update({f"{path}/{axis}": obj for axis, obj in shapes.triad()})
            if not self._made(tag):
                objects[tag] = shapes.label(name, FRAME_LABEL)
            poses[path] = overlay.frames[name]
            tags.append((tag, overlay.frames[name][:3, 3], shapes.label_width(name, FRAME_LABEL)))
            shown.update((path, tag))
        for k, (robot, feature) in enumerate(overlay.loops):
            for side, points, color in (("robot", robot, ROBOT_PATH_COLOR),
                                        ("feature", feature, FEATURE_PATH_COLOR)):
                for j in range(len(points) - 1):
                    path = node("loops", str(k), side, str(j))
                    if not self._made(path):
                        objects[path] = shapes.rod(color, 0.004)
                    poses[path] = rod_matrix(points[j], points[j + 1])
                    shown.add(path)
        for name, matrix in overlay.targets:
            path, tag = node("targets", name), node("target_labels", name)
            if not self._made(path):
                objects[path + "/ball"] = shapes.ball(TARGET_COLOR, 0.008)
                objects.update({f"{path}/{axis}": obj for axis, obj in shapes.triad(0.05, 0.0018)})
            if not self._made(tag):
                objects[tag] = shapes.label(f"{name} (target)", TARGET_LABEL)
            poses[path] = matrix
            tags.append((tag, matrix[:3, 3],
                         shapes.label_width(f"{name} (target)", TARGET_LABEL)))
            shown.update((path, tag))
        places = label_places([(p, w, TARGET_LABEL if "target" in t else FRAME_LABEL)
                               for t, p, w in tags], self.view)
        for (tag, _p, _w), at in zip(tags, places, strict=True):
            poses[tag] = _translation(at)
        text = overlay.path or "idle"
        path = self._labels.setdefault(text, node("labels", str(len(self._labels))))
        if not self._made(path):
            objects[path] = shapes.label(text, PATH_LABEL)
            poses[path] = _translation(self.center + [0, 0, 0.75 * self.radius])
        shown.add(path)
        self._hide_others(shown, props)
        self._wrench(overlay.wrench, poses, props)

    def _wrench(self, wrench: np.ndarray | None, poses: dict[str, np.ndarray],
                props: dict[tuple[str, str], Any]) -> None:
        for part, vector, scale, least in (
                ("force", None if wrench is None else wrench[3:6], FORCE_SCALE, FORCE_MIN),
                ("torque", None if wrench is None else wrench[6:9], TORQUE_SCALE, TORQUE_MIN)):
            path = node("wrench", part)
            size = 0.0 if vector is None else float(np.linalg.norm(vector))
            self._show(path, size > least, props)
            if size > least:
                assert wrench is not None and vector is not None
                shaft, head = arrow_matrices(wrench[:3], vector * scale, 0.03)
                poses[path + "/shaft"] = shaft
                poses[path + "/head"] = head


def view_axes(eye: np.ndarray, center: np.ndarray) -> np.ndarray:
    """The camera at `eye` looking at `center`: rows eye, forward, right, up."""
    forward = (center - eye) / np.linalg.norm(center - eye)
    right = np.cross(forward, (0.0, 0.0, 1.0))
    right /= np.linalg.norm(right)
    return np.array([eye, forward, right, np.cross(right, forward)])


def label_places(labels: Sequence[tuple[np.ndarray, float, float]], view: np.ndarray,
                 lift: float = 0.035, step: float = 0.01) -> list[np.ndarray]:
    """Where labels (the point each names, its width and height, m) go: `lift` m
    above the point, raised by `step` while it would cover a label placed before,
    seen by the camera `view` (`view_axes`). Frames that coincide (a tool at its
    target) keep readable labels, in the default view."""
    # plain floats: a few labels a frame, and numpy per 3-vector costs more than the math
    (ex, ey, ez), forward, right, up = (tuple(map(float, row)) for row in view)

    def box(x: float, y: float, z: float, width: float, height: float
            ) -> tuple[float, float, float, float]:
        dx, dy, dz = x - ex, y - ey, z - ez
        depth = dx * forward[0] + dy * forward[1] + dz * forward[2]
        across = dx * right[0] + dy * right[1] + dz * right[2]
        above = dx * up[0] + dy * up[1] + dz * up[2]
        return across / depth, above / depth, width / depth, height / depth

    placed: list[tuple[float, float, float, float]] = []
    out = []
    for point, width, height in labels:
        x, y, z = (float(c) for c in point)
        z += lift
        for _ in range(200):  # 2 m at most
            bx, by, bw, bh = box(x, y, z, width, height)
            if not any(abs(bx - x2) < (bw + w2) / 2 and abs(by - y2) < 1.1 * (bh + h2) / 2
                       for x2, y2, w2, h2 in placed):
                break
            z += step
        placed.append(box(x, y, z, width, height))
        out.append(np.array([x, y, z]))
    return out


_HIDEABLE = tuple(f"{ROOT}/{prefix}/" for prefix in (
    "frames", "frame_labels", "loops", "targets", "target_labels", "labels"))


def _abs(path: str) -> str:
    return "/meshcat/" + path


_IDENTITY = np.eye(4)


def _translation(p: Sequence[float]) -> np.ndarray:
    m = _IDENTITY.copy()
    m[:3, 3] = p
    return m


def _body_matrix(data: mujoco.MjData, body: int) -> np.ndarray:
    m = _IDENTITY.copy()
    m[:3, :3] = data.xmat[body].reshape(3, 3)
    m[:3, 3] = data.xpos[body]
    return m


def _turn_y_to(u: np.ndarray) -> np.ndarray:
    """A rotation taking the y axis onto the unit vector `u`."""
    c = float(u[1])
    if c < -1.0 + 1e-9:
        return np.diag([1.0, -1.0, -1.0])
    v = np.array([u[2], 0.0, -u[0]])  # y × u
    k = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + k + k @ k / (1.0 + c)


def rod_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The node transform that stretches a `shapes.rod` from `a` to `b`."""
    d = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    length = float(np.linalg.norm(d))
    m = _IDENTITY.copy()
    if length > 1e-9:
        m[:3, :3] = _turn_y_to(d / length) * (1.0, length, 1.0)  # · diag(1, length, 1)
    else:
        m[:3, :3] = np.diag([1.0, 1e-9, 1.0])
    m[:3, 3] = a
    return m


def arrow_matrices(origin: np.ndarray, vector: np.ndarray, head: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Shaft and head transforms of an arrow `vector` long from `origin`."""
    length = float(np.linalg.norm(vector))
    u = vector / length
    tip = origin + u * max(length - head, 1e-6)
    head_m = _IDENTITY.copy()
    head_m[:3, :3] = _turn_y_to(u)
    head_m[:3, 3] = tip
    return rod_matrix(origin, tip), head_m
