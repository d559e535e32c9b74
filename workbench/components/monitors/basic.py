"""The paper's module name for the basic monitors (Listing 1:
``component_library.monitors.basic``), an alias of the modules here."""

from .control_error import ControlErrorMonitor
from .digital_input import DigitalInputMonitor
from .distance import DistanceMonitor
from .duration import DurationMonitor
from .frame_in_box import FrameInBoxMonitor
from .threshold import ThresholdMonitor

__all__ = ["ControlErrorMonitor", "DigitalInputMonitor", "DistanceMonitor", "DurationMonitor",
           "FrameInBoxMonitor", "ThresholdMonitor"]
