"""Frames, kinematic chains and kinematic loops (DESIGN section 5).

- `FrameTree` (frames.py): named frames of the controller's kinematic model
  (bodies, sites, temporary frames), their poses and Jacobians at q.
- chains.py: `CartesianChain`, `CylindricalChain`, `SphericalChain`,
  `JointChain` -- base, tip, coordinate type, feature coordinates.
- `KinematicLoop` (loop.py): robot chains + feature chains; chi, d(chi)/dq,
  and the measured wrench at the feature frame.
- rpy.py: roll-pitch-yaw and its rate map, finite at pitch = +-90 deg.
"""

from .chains import (
    CartesianChain,
    Chain,
    CylindricalChain,
    JointChain,
    PoseChain,
    SphericalChain,
)
from .frames import FrameTree
from .loop import KinematicLoop, LoopState
from .rpy import rpy_of, rpy_rate_map

__all__ = [
    "CartesianChain",
    "Chain",
    "CylindricalChain",
    "FrameTree",
    "JointChain",
    "KinematicLoop",
    "LoopState",
    "PoseChain",
    "SphericalChain",
    "rpy_of",
    "rpy_rate_map",
]
