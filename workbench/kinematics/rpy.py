"""Roll-pitch-yaw angles of a rotation and the rate map near their singularity.

Convention (pinocchio's): ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``, angles from
`pin.rpy.matrixToRpy` with roll, yaw in [-pi, pi] and pitch in [-pi/2, pi/2].
The angular velocity that goes with them is ``omega = (dR/dt R^T)^v``,
expressed in the *base* axes of the rotation (pinocchio's ``WORLD`` rpy
Jacobian): ``omega = E(rpy) @ d(rpy)/dt``.

Singularity (pitch = +-90 deg). There roll and yaw turn about the same axis:
only ``roll - yaw`` (pitch = +90 deg) or ``roll + yaw`` (pitch = -90 deg) is
determined by the rotation. What this module does there:

- The angles stay finite: `rpy_of` reports pinocchio's split, which
  reproduces the rotation exactly but whose roll/yaw split is arbitrary when
  ``|cos(pitch)|`` is at rounding level.
- The rate map ``E^-1`` is exact while ``|cos(pitch)| >= COS_PITCH_DAMPED``
  (pitch further than about 0.57 deg from +-90 deg). Closer than that, it is a
  damped least-squares inverse ``E^T (E E^T + lambda^2 I)^-1`` whose damping
  grows smoothly from 0 at the threshold to ``DAMPING`` at the singularity, so
  every entry stays finite and bounded (about ``1 / COS_PITCH_DAMPED``): a
  rotation about the common roll/yaw axis is then split between roll and yaw
  rates, and the one that no rpy rate can produce gives (nearly) none.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

COS_PITCH_DAMPED = 1e-2
"""Below this ``|cos(pitch)|`` the rpy rate map is damped (see module docstring)."""

DAMPING = 1e-2
"""Damping of the rpy rate map exactly at pitch = +-90 deg."""

_WORLD = pin.ReferenceFrame.WORLD
# pinocchio's functions, looked up once (called every cycle)
_matrix_to_rpy = pin.rpy.matrixToRpy
_rpy_jacobian_inverse = pin.rpy.computeRpyJacobianInverse
_cos = math.cos


def rpy_of(rotation: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw of a 3x3 rotation matrix (never NaN)."""
    return _matrix_to_rpy(rotation)


def rpy_rate_map(rpy: np.ndarray) -> np.ndarray:
    """3x3 map from angular velocity (base axes) to d(rpy)/dt.

    Exact inverse of pinocchio's WORLD rpy Jacobian away from pitch = +-90 deg,
    damped least squares within ``COS_PITCH_DAMPED`` of it (finite everywhere).
    """
    cos_pitch = abs(_cos(rpy[1]))
    if cos_pitch >= COS_PITCH_DAMPED:
        return _rpy_jacobian_inverse(rpy, _WORLD)
    e = pin.rpy.computeRpyJacobian(rpy, _WORLD)
    ratio = cos_pitch / COS_PITCH_DAMPED
    damping_sq = DAMPING * DAMPING * (1.0 - ratio * ratio)
    return e.T @ np.linalg.inv(e @ e.T + damping_sq * np.eye(3))
