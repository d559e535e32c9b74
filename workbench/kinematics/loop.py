"""Kinematic loop: feature coordinates chi, their Jacobian d(chi)/dq, the wrench.

The paper's Listing 2 closes a loop twice from the robot's base link to the
tool: through the robot (``robot.chain``: base_link -> ee_link, posed by q;
``ch_tool``: ee_link -> tool, an object chain) and through the task
(``ch_target``: base_link -> target, object; ``ch_feature``: target -> tool,
feature). `KinematicLoop` checks that the two paths connect chain to chain
and end at the same frame, then reads everything from a `FrameTree`: every
frame of the loop is a frame of the tree, so the object chains' transforms
are the tree's and the loop is closed by construction. (A virtual chain with
intermediate frames that exist nowhere but in the loop is not supported: give
such frames to the tree as temporary frames.)

`evaluate` (after `FrameTree.update(q)`) concatenates the coordinates of the
``feature`` chains among the loop's *feature chains*, in order; a name that
occurs in two chains is qualified with the chain's label (``ch_feature.x``).
The robot chains' coordinate type does not add coordinates: they carry the
joint coordinates q that chi is differentiated by (``robot.chain`` is declared
``feature`` in skills/core/robot.xml so that a joint-space skill can list it
among its feature chains as well: robot_chains ``[robot.chain]``,
feature_chains ``[robot.chain]`` gives chi = q).

Wrench convention. `wrench` returns the sensor's reading expressed at the
*feature frame*: origin at the tool (the tip of the last feature pose chain),
axes of the target (that chain's base). These are the axes and the reference
point of the twist that the Cartesian chain's x, y, z differentiate, so force
and velocity pair up (power = wrench . twist) and an x force task pairs with
the x coordinate. The sign is the sensor's, unchanged: MuJoCo's force/torque
sensor on a site reports the wrench that the site body's parent exerts on it
(the robot side on the tool side; a hanging tool reads +m g upward, a tool
pressing down on a table reads a downward force). Taring is the caller's.
`WRENCH_COMPONENTS` names the components (``fx`` ... ``tz``) and
`PAIRED_COORDINATES` the coordinate each pairs with (``x`` ... ``yaw``).

Built two ways: `KinematicLoop(tree, robot_chains, feature_chains)` checks the
loop (`loop_coordinates`) and is ready to evaluate; a skill builds its loops
once from its spec (`LoopSpec`, checked when the spec was built) with
`KinematicLoop.from_spec` and `attach`es them to the tree's frames each time
it starts (a frame its scripts make exists from then on).
`KinematicLoop.of_joints` gives a loop of joint coordinates alone (a posture).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin

from ..errors import WorkbenchError
from .chains import CartesianChain, Chain, CylindricalChain, JointChain, PoseChain, SphericalChain
from .frames import Frame, FrameTree

WRENCH_COMPONENTS = ("fx", "fy", "fz", "tx", "ty", "tz")
"""The components of a wrench ``[force; torque]``, in the order of `KinematicLoop.wrench`."""

PAIRED_COORDINATES = ("x", "y", "z", "roll", "pitch", "yaw")
"""The feature coordinate each wrench component pairs with (same order: x-fx, ..., yaw-tz)."""

_SHARED = (CartesianChain, CylindricalChain, SphericalChain, JointChain)
"""Chain classes whose evaluation depends on their frames alone (two loops share it)."""


class LoopState(NamedTuple):
    """The loop at one configuration: chi, its names, d(chi)/dq (n x n_joints)."""

    values: np.ndarray
    names: tuple[str, ...]
    jacobian: np.ndarray


_new_state = tuple.__new__


@dataclass(frozen=True)
class LoopSpec:
    """A kinematic loop as checked when a skill's spec is built (`workbench.spec`).

    The chains are plain data (frames and coordinate type); `coordinates` are
    the loop's feature coordinates, already qualified.
    """

    name: str | None
    where: str | None
    robot_chains: tuple[Chain, ...]
    feature_chains: tuple[Chain, ...]
    coordinates: tuple[str, ...]
    path: str = ""
    """The ``kinematic_loop`` parameter's path (for messages)."""


def loop_coordinates(tree: FrameTree, robot_chains: Sequence[Chain],
                     feature_chains: Sequence[Chain], *, name: str | None = None,
                     where: str | None = None) -> tuple[str, ...]:
    """Check a loop against `tree` and return the names of its feature coordinates.

    Raises:
        WorkbenchError: a chain names an unknown frame, a chain's base is not
            the previous chain's tip, the two paths do not end at the same
            frame, or a feature chain provides no coordinates.
    """
    robot_chains, feature_chains = tuple(robot_chains), tuple(feature_chains)
    _check_frames(tree, robot_chains + feature_chains)
    _check_connected(robot_chains, feature_chains, name, where)
    names: list[str] = []
    parts: list[tuple[Chain, slice]] = []
    for chain in feature_chains:
        if not chain.is_feature:
            continue
        if isinstance(chain, PoseChain):
            coordinates: tuple[str, ...] = chain.coordinates
        elif isinstance(chain, JointChain):
            coordinates = chain.joints or tree.joints
            _joint_selection(tree, chain, coordinates)
        else:
            raise WorkbenchError(f"chain {chain.label!r}: a {type(chain).__name__} "
                                 "provides no feature coordinates", where=chain.where)
        parts.append((chain, slice(len(names), len(names) + len(coordinates))))
        names.extend(coordinates)
    return _qualified(names, parts)


class KinematicLoop:
    """Robot chains and feature chains closing a loop over a `FrameTree`."""

    def __init__(self, tree: FrameTree, robot_chains: Sequence[Chain],
                 feature_chains: Sequence[Chain], *, name: str | None = None,
                 where: str | None = None) -> None:
        """Validate the loop (`loop_coordinates`) and prepare its evaluation."""
        coordinates = loop_coordinates(tree, robot_chains, feature_chains, name=name,
                                       where=where)
        self._setup(tree, LoopSpec(name, where, tuple(robot_chains), tuple(feature_chains),
                                   coordinates))
        self.attach()

    @classmethod
    def from_spec(cls, spec: LoopSpec, tree: FrameTree) -> KinematicLoop:
        """The loop of a checked spec, over `tree`; `attach` it before evaluating.

        Its frames are looked up by `attach`, when the skill starts: a frame a
        script makes at that start exists from then on.
        """
        loop = cls.__new__(cls)
        loop._setup(tree, spec)
        return loop

    def _setup(self, tree: FrameTree, spec: LoopSpec) -> None:
        self.tree = tree
        self.robot_chains = spec.robot_chains
        self.feature_chains = spec.feature_chains
        self.name = spec.name
        self.where = spec.where
        self.coordinates: tuple[str, ...] = spec.coordinates
        """Names of the feature coordinates, in the order of `evaluate`'s values."""
        self._parts: list[tuple[Chain, slice, object]] = []
        self._token: int | None = None  # attached: the tree's index of its evaluations
        # one pose chain: it, its frames, the sizes of chi and d(chi)/dq
        self._single: tuple[PoseChain, Frame, Frame, int, tuple[int, int]] | None = None
        # one Cartesian chain on a fixed base: `evaluate_fixed`'s operands, made at attach
        self._fixed: tuple[Any, ...] | None = None
        self._wrench_chain = next((c for c in reversed(self.feature_chains)
                                   if c.is_feature and isinstance(c, PoseChain)), None)
        self._wrench_rows = np.empty((3, 3))  # `wrench`'s operand, filled in place
        self._wrench_frames: tuple[Frame, Frame] | None = None  # attached: its handles
        self._sensor: Frame | None = None  # the sensor's, once `wrench` looked it up

    def attach(self) -> KinematicLoop:
        """Look up the loop's frames in the tree (as they are now) for `evaluate`."""
        tree = self.tree
        self._parts = []
        start = 0
        for chain in self.feature_chains:
            if not chain.is_feature:
                continue
            if isinstance(chain, PoseChain):
                n = len(chain.coordinates)
                frames: object = (tree.frame(chain.base), tree.frame(chain.tip))
            else:
                selection = _joint_selection(tree, chain, chain.joints or tree.joints)
                n, frames = len(selection), selection
            self._parts.append((chain, slice(start, start + n), frames))
            start += n
        self._token = tree.evaluation_token(self._key())
        chain = self._wrench_chain
        self._wrench_frames = (None if chain is None else
                               (tree.frame(chain.base), tree.frame(chain.tip)))
        self._single = None
        self._fixed = None
        if len(self._parts) == 1 and isinstance(self._parts[0][0], PoseChain):
            chain, _rows, (base, tip) = self._parts[0]  # type: ignore[misc]
            n = len(self.coordinates)
            self._single = (chain, base, tip, n, (n, tree.n_joints))
            fill = tree.jacobian_fill(tip)
            if type(chain) is CartesianChain and base.fixed and fill is not None:
                # the usual motion (a tool over a taught target): its poses and the tip's
                # Jacobian rows are views the tree refreshes, fetched here once
                self._fixed = (chain, fill[0], base.rotation.T, base.translation,
                               tip.rotation, tip.translation, fill[1], fill[2], n,
                               (n, tree.n_joints))
        return self

    def _key(self) -> tuple[object, ...]:
        """What the evaluation depends on besides the configuration: loops with equal
        keys (the same coordinates from the same kinds of chain over the same frames,
        which the loop holds) share their evaluation. A chain of another class keys by
        itself (it may carry parameters of its own)."""
        parts: list[object] = []
        for chain, _rows, frames in self._parts:
            kind: object = type(chain) if type(chain) in _SHARED else chain
            if isinstance(chain, PoseChain):
                base, tip = frames  # type: ignore[misc]
                parts.append((kind, id(base), id(tip)))
            else:
                parts.append((kind, tuple(frames.tolist())))  # type: ignore[attr-defined]
        return (self.coordinates, *parts)

    @classmethod
    def of_joints(cls, tree: FrameTree, joints: Sequence[str] | None = None, *,
                  name: str = "joints") -> KinematicLoop:
        """A loop whose coordinates are arm joint positions (default: all of them):
        a joint chain as the feature chain, as ``robot.chain`` in a joint-space skill.

        Raises:
            WorkbenchError: a joint that is not an arm joint of the tree.
        """
        chain = JointChain("", "", "feature", joints=joints, name=name)
        coordinates = tuple(joints or tree.joints)
        unknown = [j for j in coordinates if j not in tree.joints]
        if unknown:
            raise WorkbenchError(f"unknown joint '{unknown[0]}' (the arm joints are "
                                 f"{', '.join(tree.joints)})")
        return cls.from_spec(LoopSpec(name, None, (chain,), (chain,), coordinates),
                             tree).attach()

    # -- evaluation -----------------------------------------------------------

    def evaluate(self) -> LoopState:
        """chi, names and d(chi)/dq at the tree's current configuration.

        The arrays are read-only, made once per configuration (`FrameTree.update`)
        and shared by the loops of the same chains and frames (the skills of a
        concurrency over one tool and target): safe to keep, the next configuration
        gets new ones.
        """
        tree = self.tree
        memo = tree.evaluations
        state = memo.get(self._token)  # type: ignore[arg-type]
        if state is not None:
            return state  # type: ignore[return-value]
        fixed = self._fixed
        if fixed is not None:  # a Cartesian chain from a fixed base to a moving model frame
            (chain, fill, base_t, base_origin, tip_rotation, tip_origin, linear, angular,
             n, shape) = fixed
            values = np.empty(n)
            jacobian = np.empty(shape)
            fill()
            chain.evaluate_fixed(base_t, base_origin, tip_rotation, tip_origin, linear,
                                 angular, values, jacobian)
        elif (single := self._single) is not None:  # one pose chain: no slicing, no dispatch
            chain, base, tip, n, shape = single
            values = np.empty(n)
            jacobian = np.empty(shape)
            base_t, world, rotation, translation = tree.relative_world_jacobian_and_pose(
                base, tip)
            chain.evaluate_world(rotation, translation, base_t, world, values, jacobian)
        else:
            n = len(self.coordinates)
            values = np.empty(n)
            jacobian = np.empty((n, tree.n_joints))
            for chain, rows, frames in self._parts:
                if isinstance(chain, PoseChain):
                    base, tip = frames  # type: ignore[misc]
                    base_t, world, rotation, translation = (
                        tree.relative_world_jacobian_and_pose(base, tip))
                    chain.evaluate_world(rotation, translation, base_t, world, values[rows],
                                         jacobian[rows])
                else:
                    selected = frames
                    values[rows] = tree.data.qpos[tree.qpos_index][selected]  # type: ignore[index]
                    jacobian[rows] = 0.0
                    jacobian[rows, selected] = np.eye(len(selected))  # type: ignore[arg-type]
        values.setflags(write=False)  # shared: nobody changes them (flags.writeable = False
        jacobian.setflags(write=False)  # costs twice as much)
        # LoopState(...) without its Python-level __new__ (0.1 us)
        state: LoopState = _new_state(LoopState, (values, self.coordinates, jacobian))
        if self._token is not None:
            memo[self._token] = state
        return state

    def feature_frame(self) -> pin.SE3:
        """World pose of the feature frame: tool origin, target axes (see module doc)."""
        chain = self._require_wrench_chain()
        rotation, _ = self.tree.world(chain.base)
        _, origin = self.tree.world(chain.tip)
        return pin.SE3(rotation, origin)

    def wrench(self, sensor_frame: str, wrench_in_sensor: np.ndarray) -> np.ndarray:
        """The sensor's wrench ``[force; torque]`` expressed at the feature frame.

        Args:
            sensor_frame: the frame of the force/torque sensor (its site).
            wrench_in_sensor: 6 values, force then torque, at the sensor origin
                in sensor axes (MuJoCo's ``force`` and ``torque`` sensors).

        Returns:
            ``[force; torque]`` (6,): force in target axes, torque about the
            tool origin in target axes.
        """
        reading = np.asarray(wrench_in_sensor, dtype=float)
        if reading.shape != (6,):
            raise WorkbenchError(f"a wrench has 6 values (force, torque), not {reading.shape}")
        tree = self.tree
        frames = self._wrench_frames
        if frames is None:  # not attached: by name
            chain = self._require_wrench_chain()
            frames = (tree.frame(chain.base), tree.frame(chain.tip))
        rotation, _ = tree.world_of(frames[0])
        _, origin = tree.world_of(frames[1])
        sensor = self._sensor
        if sensor is None or sensor.name != sensor_frame:
            sensor = tree.frame(sensor_frame)
            if sensor.kind != "temporary":  # a model frame's handle stays valid: kept
                self._sensor = sensor
        sensor_rotation, sensor_origin = tree.world_of(sensor)
        # pin.SE3's actInv then act in plain numpy, on rows: [Rs f; Rs tau; ps - pf] Rf
        # gives force, torque about the sensor and the sensor's offset, in target axes
        # (the torque about the tool adds offset x force)
        rows = self._wrench_rows
        reading.reshape(2, 3).dot(sensor_rotation.T, out=rows[:2])
        np.subtract(sensor_origin, origin, out=rows[2])
        (fx, fy, fz), (tx, ty, tz), (px, py, pz) = rows.dot(rotation).tolist()
        return np.array((fx, fy, fz, tx + (py * fz - pz * fy), ty + (pz * fx - px * fz),
                         tz + (px * fy - py * fx)))

    def _require_wrench_chain(self) -> PoseChain:
        if self._wrench_chain is None:
            raise WorkbenchError(f"kinematic loop {self.name or ''!r} has no feature pose "
                                 "chain, hence no feature frame", where=self.where)
        return self._wrench_chain


# -- validation ---------------------------------------------------------------

def _check_frames(tree: FrameTree, chains: tuple[Chain, ...]) -> None:
    # one problem per misspelled name and place: a frame given once (a skill's
    # `target`) and used by two chains is one mistake, reported once
    problems: dict[tuple[str | None, str], tuple[list[str], WorkbenchError]] = {}
    for chain in chains:
        for role in ("base", "tip"):
            frame = getattr(chain, role)
            try:
                tree.check(frame)
            except WorkbenchError as err:
                given = chain.frame_where.get(role, chain.where)
                via = f" (in chain at {chain.where})" if given != chain.where else ""
                key = (given, frame)
                if key in problems:
                    problems[key][0].append(f"{chain.label!r} {role}")
                    continue
                problems[key] = ([f"{chain.label!r} {role}"], WorkbenchError(
                    f"{err.message}{via}", where=given))
    if problems:
        raise WorkbenchError.several([
            WorkbenchError(f"chain{'s' if len(uses) > 1 else ''} {', '.join(uses)}: "
                           f"{err.message}", err.where)
            for uses, err in problems.values()])


def _check_connected(robot_chains: tuple[Chain, ...], feature_chains: tuple[Chain, ...],
                     name: str | None, where: str | None) -> None:
    if not robot_chains or not feature_chains:
        raise WorkbenchError(f"kinematic loop {name or ''!r} needs robot chains "
                             "and feature chains", where=where)
    root = robot_chains[0].base
    ends = []
    for kind, chains in (("robot", robot_chains), ("feature", feature_chains)):
        frame, previous = root, None
        for chain in chains:
            if chain.base != frame:
                after = (f"the tip of {previous.label!r}" if previous
                         else "the robot's base, where the loop starts")
                raise WorkbenchError(
                    f"{kind} chain {chain.label!r} does not connect: its base is "
                    f"{chain.base!r}, but {after} is {frame!r}", where=chain.where)
            frame, previous = chain.tip, chain
        ends.append((frame, previous))
    (robot_end, robot_last), (feature_end, feature_last) = ends
    if robot_end != feature_end:
        raise WorkbenchError(
            f"kinematic loop {name or ''!r} does not close: the robot chains end at "
            f"{robot_end!r} ({robot_last.label!r}), the feature chains at "
            f"{feature_end!r} ({feature_last.label!r})",
            where=feature_last.where or where)


def _joint_selection(tree: FrameTree, chain: JointChain, joints: Sequence[str]) -> np.ndarray:
    index = {j: i for i, j in enumerate(tree.joints)}
    missing = [j for j in joints if j not in index]
    if missing:
        raise WorkbenchError(f"chain {chain.label!r}: {', '.join(map(repr, missing))} "
                             f"not among the arm joints {', '.join(tree.joints)}",
                             where=chain.where)
    return np.array([index[j] for j in joints], dtype=int)


def _qualified(names: list[str], parts: list[tuple[Chain, slice]]) -> tuple[str, ...]:
    """Names, with ``label.`` in front of those that occur in more than one chain."""
    result = list(names)
    for chain, rows in parts:
        for i in range(rows.start, rows.stop):
            if names.count(names[i]) > 1:
                result[i] = f"{chain.label}.{names[i]}"
    return tuple(result)
