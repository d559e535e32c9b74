"""The events the workbench itself raises or defaults to (DESIGN §7).

A monitor's ``event`` (and a statechart's ``outcome``) may be any name the
DSL gives; these are the ones with a meaning of their own.
"""

SUCCEEDED = "succeeded"
"""A skill reached its goal: an undefined monitor ``event`` or transition ``event``
means this one; a sequence goes on to its next sub-skill on it."""

ERROR = "error"
"""The run failed: the solver found no command, or a skill failed to start or stop."""

THRESHOLD_REACHED = "threshold_reached"
"""What a ``threshold_monitor`` raises unless its ``event`` says otherwise."""

GRASP_FAILED = "grasp_failed"
"""What a ``gripper_monitor`` raises when the fingers closed on nothing (``missed_event``)."""
