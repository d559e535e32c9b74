"""Controllers: the desired velocity of each coordinate a task assigns them.

Each controller is a prototype in the library (``skills/core/task.xml``:
``position_controller``; ``skills/core/controllers.xml``:
``velocity_feedforward_controller``, ``force_controller``) whose
``meta.implementation`` names a class here:

- `PositionController` (position.py): ``v = clip(gain * e, max_velocity)``;
- `VelocityFeedforwardController` (velocity.py): ``v = velocity``;
- `ForceController` (force.py): admittance, ``v = clip(gain * deadband(e_f),
  max_velocity)`` with ``e_f`` the force error.

The interface they share is `Controller` (base.py).
"""

from .base import BadValue, Controller, ControllerSpec
from .force import ForceController
from .position import PositionController
from .velocity import VelocityFeedforwardController

__all__ = ["BadValue", "Controller", "ControllerSpec", "ForceController", "PositionController",
           "VelocityFeedforwardController"]
