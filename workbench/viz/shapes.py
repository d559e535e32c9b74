"""meshcat objects for what the viewer draws: MuJoCo geoms, triads, labels, arrows.

meshcat 0.3.2 has no text geometry and no capsule: a label is a PNG
(rendered with matplotlib) on a three.js ``Sprite`` (it always faces the
camera, sized in metres); a capsule is a cylinder and two spheres. Its
``Cylinder`` runs along y: a MuJoCo cylinder (along z) is turned by 90° about
x. An object's own placement goes into its ``matrix`` (column-major, as
three.js reads it), so a geom needs no scene node of its own.

Only the geoms MuJoCo's own viewer shows by default are drawn: groups 0, 1
and 2 (menagerie-style robots keep their collision copies in group 3).
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import meshcat.geometry as g
import mujoco
import numpy as np

VISIBLE_GROUPS = (0, 1, 2)
PLANE_SIZE = 3.0  # m: half-size of an infinite MuJoCo plane as drawn
AXIS_COLORS = (0xE6194B, 0x3CB44B, 0x4363D8)  # x, y, z


class Placed(g.Object):
    """A three.js object with its own pose (`matrix`, 4×4) relative to its node."""

    def __init__(self, kind: str, geometry: Any, material: Any,
                 matrix: np.ndarray | None = None, render_order: int | None = None) -> None:
        super().__init__(geometry, material)
        self._type = kind
        self.matrix = np.eye(4) if matrix is None else np.asarray(matrix, dtype=float)
        self.render_order = render_order

    def lower(self) -> dict[str, Any]:
        data = super().lower()
        data["object"]["matrix"] = self.matrix.T.ravel().tolist()  # three.js: column-major
        if self.render_order is not None:
            data["object"]["renderOrder"] = self.render_order
        return data


class SpriteMaterial(g.GenericMaterial):
    _type = "SpriteMaterial"


class Sprite(Placed):
    """A camera-facing picture (three.js ``Sprite``: it has no geometry of its own)."""

    def __init__(self, material: Any, matrix: np.ndarray) -> None:
        super().__init__("Sprite", None, material, matrix, render_order=10)

    def lower(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "metadata": {"version": 4.5, "type": "Object"}, "materials": [],
            "object": {"uuid": self.uuid, "type": "Sprite", "material": self.material.uuid,
                       "matrix": self.matrix.T.ravel().tolist(), "renderOrder": 10}}
        self.material.lower_in_object(data)
        return data


def pose_matrix(pos: np.ndarray, quat_wxyz: np.ndarray) -> np.ndarray:
    """4×4 of a position and a MuJoCo quaternion (w, x, y, z)."""
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, np.asarray(quat_wxyz, dtype=float))
    m = np.eye(4)
    m[:3, :3] = rot.reshape(3, 3)
    m[:3, 3] = pos
    return m


_Y_TO_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])  # Rx(90°)


def _translate(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def hex_color(rgba: np.ndarray) -> int:
    r, gr, b = (int(round(255 * float(np.clip(c, 0.0, 1.0)))) for c in rgba[:3])
    return (r << 16) | (gr << 8) | b


def _material(rgba: np.ndarray) -> g.MeshLambertMaterial:
    return g.MeshLambertMaterial(color=hex_color(rgba), opacity=float(rgba[3]))


def geom_rgba(model: mujoco.MjModel, i: int) -> np.ndarray:
    """The colour MuJoCo shows: the material's unless the geom sets its own."""
    mat = int(model.geom_matid[i])
    rgba = model.geom_rgba[i]
    default = np.allclose(rgba, (0.5, 0.5, 0.5, 1.0))
    return model.mat_rgba[mat] if mat >= 0 and default else rgba


def geom_objects(model: mujoco.MjModel, i: int) -> list[Placed]:
    """The meshcat objects of geom `i`, placed in its body's frame ([] if not drawn)."""
    rgba = geom_rgba(model, i)
    if int(model.geom_group[i]) not in VISIBLE_GROUPS or rgba[3] <= 0.0:
        return []
    kind = int(model.geom_type[i])
    size = model.geom_size[i]
    local = pose_matrix(model.geom_pos[i], model.geom_quat[i])
    material = _material(rgba)
    t = mujoco.mjtGeom
    if kind == t.mjGEOM_BOX:
        return [Placed("Mesh", g.Box(list(2.0 * size)), material, local)]
    if kind == t.mjGEOM_SPHERE:
        return [Placed("Mesh", g.Sphere(float(size[0])), material, local)]
    if kind == t.mjGEOM_ELLIPSOID:
        return [Placed("Mesh", g.Sphere(1.0), material, local @ np.diag([*size[:3], 1.0]))]
    if kind == t.mjGEOM_CYLINDER:
        return [Placed("Mesh", g.Cylinder(2.0 * float(size[1]), float(size[0])), material,
                       local @ _Y_TO_Z)]
    if kind == t.mjGEOM_CAPSULE:
        r, half = float(size[0]), float(size[1])
        return [Placed("Mesh", g.Cylinder(2.0 * half, r), material, local @ _Y_TO_Z),
                Placed("Mesh", g.Sphere(r), material, local @ _translate(0, 0, half)),
                Placed("Mesh", g.Sphere(r), material, local @ _translate(0, 0, -half))]
    if kind == t.mjGEOM_PLANE:
        sx, sy = (float(s) if s > 0 else PLANE_SIZE for s in size[:2])
        return [Placed("Mesh", g.Box([2 * sx, 2 * sy, 0.002]), material,
                       local @ _translate(0, 0, -0.001))]  # its top is the plane
    if kind == t.mjGEOM_MESH:
        mesh = int(model.geom_dataid[i])
        v0, nv = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
        f0, nf = int(model.mesh_faceadr[mesh]), int(model.mesh_facenum[mesh])
        geometry = g.TriangularMeshGeometry(model.mesh_vert[v0:v0 + nv],
                                            model.mesh_face[f0:f0 + nf])
        return [Placed("Mesh", geometry, material, local)]
    return []  # heightfields, SDFs: not drawn


@dataclass(frozen=True)
class BodyShapes:
    """A body of the model and the objects drawn for its geoms."""

    body: int
    name: str
    objects: tuple[Placed, ...]


def model_shapes(model: mujoco.MjModel) -> list[BodyShapes]:
    """Every body with something drawn, in body order."""
    out: list[BodyShapes] = []
    for b in range(model.nbody):
        start, count = int(model.body_geomadr[b]), int(model.body_geomnum[b])
        objects = [o for i in range(start, start + count) for o in geom_objects(model, i)]
        if objects:
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or f"body{b}"
            out.append(BodyShapes(b, name, tuple(objects)))
    return out


# -- markers -----------------------------------------------------------------

def _flat(color: int, opacity: float = 1.0) -> g.MeshBasicMaterial:
    return g.MeshBasicMaterial(color=color, opacity=opacity)


def triad(length: float = 0.09, radius: float = 0.0035,
          colors: tuple[int, int, int] = AXIS_COLORS) -> list[tuple[str, Placed]]:
    """Three coloured rods along x, y, z (named ``x``, ``y``, ``z``); lines would be
    one pixel wide in WebGL."""
    rod = g.Cylinder(length, radius)
    along_y = _translate(0, length / 2, 0)
    turns = {"x": np.array([[0.0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
             "y": np.eye(4), "z": _Y_TO_Z}
    return [(axis, Placed("Mesh", rod, _flat(color), turns[axis] @ along_y))
            for axis, color in zip("xyz", colors, strict=True)]


def rod(color: int, radius: float, opacity: float = 1.0) -> Placed:
    """A rod from the node's origin to (0, 1, 0): its node's scale along y sets its length."""
    return Placed("Mesh", g.Cylinder(1.0, radius), _flat(color, opacity), _translate(0, 0.5, 0))


def cone(color: int, radius: float, height: float) -> Placed:
    """An arrow head from the node's origin along y."""
    return Placed("Mesh", g.Cylinder(height, radiusTop=0.0, radiusBottom=radius),
                  _flat(color), _translate(0, height / 2, 0))


def ball(color: int, radius: float, opacity: float = 1.0) -> Placed:
    return Placed("Mesh", g.Sphere(radius), _flat(color, opacity))


def label(text: str, height: float = 0.03, offset: tuple[float, float, float] = (0, 0, 0)
          ) -> Sprite:
    """`text` on a camera-facing sprite `height` m tall, centred at `offset`."""
    png, (w, h) = label_png(text)
    material = SpriteMaterial(map=g.ImageTexture(image=g.PngImage(png)), transparent=True,
                              depthTest=False, sizeAttenuation=True)
    matrix = _translate(*offset) @ np.diag([height * w / h, height, 1.0, 1.0])
    return Sprite(material, matrix)


def label_width(text: str, height: float) -> float:
    """The width (m) of the label of `text` drawn `height` m tall."""
    _png, (w, h) = label_png(text)
    return height * w / h


@lru_cache(maxsize=512)
def label_png(text: str) -> tuple[bytes, tuple[int, int]]:
    """`text`, dark on a light rounded box, as PNG bytes and its size in pixels."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(1, 1), dpi=100)
    FigureCanvasAgg(fig)
    shown = fig.text(0.5, 0.5, text, fontsize=28, color="#1a1a1a", ha="center", va="center",
                     bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": "#777777",
                           "alpha": 0.85})
    fig.canvas.draw()
    box = shown.get_bbox_patch().get_window_extent()
    w, h = int(np.ceil(box.width)) + 4, int(np.ceil(box.height)) + 4
    fig.set_size_inches(w / 100, h / 100)
    out = io.BytesIO()
    fig.savefig(out, format="png", transparent=True, dpi=100)
    return out.getvalue(), (w, h)
