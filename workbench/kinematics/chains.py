"""Kinematic chains: a base frame, a tip frame, and maybe feature coordinates.

A chain runs from its `base` frame to its `tip` frame. Its `coordinate_type`
says what it is in a kinematic loop (DESIGN section 5):

- ``"object"``: a known transform (a robot chain posed by the joints, a tool
  mounted on the flange, a taught target in the world);
- ``"feature"``: it provides feature coordinates chi, the quantities tasks
  constrain.

A pose chain's coordinates are a function of the relative pose
``T_base_tip = (R, p)``. `coordinate_jacobian` gives d(chi)/d(twist) for the
twist ``[dp/dt; omega]``: ``dp/dt`` the rate of ``p`` (tip origin seen from the
base, base axes) and ``omega`` the relative angular velocity in base axes --
what `FrameTree.relative_jacobian` maps joint velocities to. The loop chains
the two into d(chi)/dq.

All pose chains end with ``roll, pitch, yaw`` of ``R`` in the base axes
(`workbench.kinematics.rpy`: finite at pitch = +-90 deg, rate map damped
there). Their first three coordinates:

- `CartesianChain`: ``x, y, z`` = p.
- `CylindricalChain`: ``r, theta, z`` about the base's z axis: ``r`` the
  distance from that axis, ``theta = atan2(y, x)`` in [-pi, pi].
- `SphericalChain`: ``r, azimuth, elevation``: ``r = |p|``, ``azimuth =
  atan2(y, x)``, ``elevation = atan2(z, hypot(x, y))`` in [-pi/2, pi/2].

On the axis (``hypot(x, y) -> 0``) theta and azimuth are undefined; their
rows use ``1 / (rho^2 + AXIS_DAMPING^2)`` in place of ``1 / rho^2``, so they
stay finite (bounded by ``1 / (2 AXIS_DAMPING)``) and, at 1 cm from the axis,
within 1e-6 relative of the exact derivative. At the origin the same holds
for the ``r`` row.

`JointChain` stands for the robot's joint chain: its coordinates are arm
joint positions (by joint name), its Jacobian a selection of joints.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from ..errors import WorkbenchError
from .rpy import rpy_of, rpy_rate_map

COORDINATE_TYPES = ("object", "feature")

AXIS_DAMPING = 1e-5
"""Metres; regularizes the angle rows of cylindrical/spherical chains on their axis."""


class Chain:
    """A chain from `base` to `tip`, an ``object`` or a ``feature`` chain.

    `name` (the chain's id in a skill) and `where` (its file:line) only serve
    error messages.
    """

    coordinates: tuple[str, ...] = ()
    """Names of the feature coordinates this kind of chain provides, in order."""

    def __init__(self, base: str, tip: str, coordinate_type: str = "object", *,
                 name: str | None = None, where: str | None = None) -> None:
        if coordinate_type not in COORDINATE_TYPES:
            raise WorkbenchError(
                f"chain {name or type(self).__name__!r}: coordinate_type must be "
                f"'object' or 'feature', not {coordinate_type!r}", where=where)
        self.base = base
        self.tip = tip
        self.coordinate_type = coordinate_type
        self.name = name
        self.where = where
        self.frame_where: dict[str, str | None] = {}  # where base/tip were given, if known

    @property
    def is_feature(self) -> bool:
        """Whether this chain provides feature coordinates."""
        return self.coordinate_type == "feature"

    @property
    def label(self) -> str:
        """How error messages name the chain."""
        return self.name or f"{type(self).__name__}({self.base} -> {self.tip})"

    def __repr__(self) -> str:
        return (f"{type(self).__name__}({self.base!r}, {self.tip!r}, "
                f"{self.coordinate_type!r}{', name=' + repr(self.name) if self.name else ''})")


class PoseChain(Chain):
    """A chain whose coordinates are a function of ``T_base_tip``: 3 of position, rpy."""

    def coordinates_of(self, pose: pin.SE3) -> np.ndarray:
        """Feature coordinates chi of the relative pose ``T_base_tip``."""
        values = np.empty(6)
        jac = np.empty((6, 0))
        self.evaluate(pose.rotation, pose.translation, jac, values, jac)
        return values

    def coordinate_jacobian(self, pose: pin.SE3) -> np.ndarray:
        """d(chi)/d(twist), 6 x 6, at the relative pose ``T_base_tip``."""
        values = np.empty(6)
        jac = np.empty((6, 6))
        self.evaluate(pose.rotation, pose.translation, np.eye(6), values, jac)
        return jac

    def evaluate(self, rotation: np.ndarray, translation: np.ndarray,
                 twist_jacobian: np.ndarray, values: np.ndarray,
                 jacobian: np.ndarray) -> None:
        """Fill chi and ``d(chi)/d(twist) @ twist_jacobian`` in place.

        The fast form the loop uses: `twist_jacobian` (6 x n) maps some
        velocity (joint velocities, or the twist itself with the identity) to
        the twist of ``T_base_tip``; `jacobian` (6 x n) receives the product.
        """
        rpy = rpy_of(rotation)
        values[3:] = rpy
        # ndarray.dot: np.dot's product without its __array_function__ dispatch (~0.15 us)
        rpy_rate_map(rpy).dot(twist_jacobian[3:], out=jacobian[3:])  # no temporary
        self._position(translation, twist_jacobian[:3], values, jacobian)

    def evaluate_world(self, rotation: np.ndarray, translation: np.ndarray,
                       base_t: np.ndarray, world_jacobian: np.ndarray, values: np.ndarray,
                       jacobian: np.ndarray) -> None:
        """`evaluate` with ``twist_jacobian`` given as ``R_base^T`` (`base_t`) and the
        relative Jacobian in world axes (`FrameTree.relative_world_jacobian_and_pose`):
        each half turned into base axes by its own product, the linear one into
        `jacobian` where it can (no reshape, no copy): the same products."""
        rpy = rpy_of(rotation)
        values[3:] = rpy
        rpy_rate_map(rpy).dot(base_t.dot(world_jacobian[3:]), out=jacobian[3:])
        self._position_world(translation, base_t, world_jacobian[:3], values, jacobian)

    def _position(self, p: np.ndarray, twist_jacobian: np.ndarray,
                  values: np.ndarray, jacobian: np.ndarray) -> None:
        """Fill ``values[:3]`` and ``jacobian[:3] = d(chi[:3])/dp @ twist_jacobian``."""
        raise NotImplementedError

    def _position_world(self, p: np.ndarray, base_t: np.ndarray,
                        world_jacobian: np.ndarray, values: np.ndarray,
                        jacobian: np.ndarray) -> None:
        """`_position` with ``twist_jacobian = base_t @ world_jacobian``."""
        self._position(p, base_t.dot(world_jacobian), values, jacobian)


class CartesianChain(PoseChain):
    """Cartesian feature coordinates: the tip's position and rpy in the base frame."""

    coordinates = ("x", "y", "z", "roll", "pitch", "yaw")

    def _position(self, p: np.ndarray, twist_jacobian: np.ndarray,
                  values: np.ndarray, jacobian: np.ndarray) -> None:
        values[:3] = p
        jacobian[:3] = twist_jacobian

    def _position_world(self, p: np.ndarray, base_t: np.ndarray,
                        world_jacobian: np.ndarray, values: np.ndarray,
                        jacobian: np.ndarray) -> None:
        values[:3] = p
        base_t.dot(world_jacobian, out=jacobian[:3])

    def evaluate_fixed(self, base_t: np.ndarray, base_origin: np.ndarray,
                       tip_rotation: np.ndarray, tip_origin: np.ndarray, linear: np.ndarray,
                       angular: np.ndarray, values: np.ndarray, jacobian: np.ndarray) -> None:
        """`evaluate_world` for a base that never moves, from the world poses of base
        (``R_base^T``, origin) and tip and the tip's world Jacobian rows (`linear`,
        `angular`; `FrameTree.jacobian_fill`): the products of
        `FrameTree.relative_world_jacobian_and_pose` and `evaluate_world`, the
        translation straight into `values`."""
        base_t.dot(tip_origin - base_origin, out=values[:3])
        rpy = rpy_of(base_t.dot(tip_rotation))
        values[3:] = rpy
        rpy_rate_map(rpy).dot(base_t.dot(angular), out=jacobian[3:])
        base_t.dot(linear, out=jacobian[:3])


class CylindricalChain(PoseChain):
    """Cylindrical coordinates about the base's z axis, then rpy."""

    coordinates = ("r", "theta", "z", "roll", "pitch", "yaw")

    def _position(self, p: np.ndarray, twist_jacobian: np.ndarray,
                  values: np.ndarray, jacobian: np.ndarray) -> None:
        x, y, z = p
        rho_sq = x * x + y * y
        rho = np.sqrt(rho_sq)
        values[0] = rho
        values[1] = np.arctan2(y, x)
        values[2] = z
        inv_rho = rho / (rho_sq + AXIS_DAMPING ** 2)
        inv_rho_sq = 1.0 / (rho_sq + AXIS_DAMPING ** 2)
        d = np.array([[x * inv_rho, y * inv_rho, 0.0],
                      [-y * inv_rho_sq, x * inv_rho_sq, 0.0],
                      [0.0, 0.0, 1.0]])
        jacobian[:3] = d.dot(twist_jacobian)


class SphericalChain(PoseChain):
    """Spherical coordinates (azimuth about the base's z, elevation from its xy plane), rpy."""

    coordinates = ("r", "azimuth", "elevation", "roll", "pitch", "yaw")

    def _position(self, p: np.ndarray, twist_jacobian: np.ndarray,
                  values: np.ndarray, jacobian: np.ndarray) -> None:
        x, y, z = p
        rho_sq = x * x + y * y
        rho = np.sqrt(rho_sq)
        r_sq = rho_sq + z * z
        r = np.sqrt(r_sq)
        values[0] = r
        values[1] = np.arctan2(y, x)
        values[2] = np.arctan2(z, rho)
        eps_sq = AXIS_DAMPING ** 2
        inv_r = r / (r_sq + eps_sq)
        inv_rho_sq = 1.0 / (rho_sq + eps_sq)
        # d(elevation)/dp = (-x z / rho, -y z / rho, rho) / r^2
        k = z * rho / ((rho_sq + eps_sq) * (r_sq + eps_sq))
        inv_r_sq = 1.0 / (r_sq + eps_sq)
        d = np.array([[x * inv_r, y * inv_r, z * inv_r],
                      [-y * inv_rho_sq, x * inv_rho_sq, 0.0],
                      [-x * k, -y * k, rho * inv_r_sq]])
        jacobian[:3] = d.dot(twist_jacobian)


class JointChain(Chain):
    """The robot's joint chain from `base` to `tip`, posed by the arm joints.

    As a ``feature`` chain its coordinates are the positions of `joints`
    (default: all the frame tree's arm joints), named by joint.
    """

    def __init__(self, base: str, tip: str, coordinate_type: str = "object", *,
                 joints: Sequence[str] | None = None, name: str | None = None,
                 where: str | None = None) -> None:
        super().__init__(base, tip, coordinate_type, name=name, where=where)
        self.joints: tuple[str, ...] | None = None if joints is None else tuple(joints)
        self.coordinates = self.joints or ()

    def __repr__(self) -> str:
        text = super().__repr__()
        return text[:-1] + f", joints={self.joints!r})" if self.joints else text
