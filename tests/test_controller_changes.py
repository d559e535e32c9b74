"""A position controller changed after a task took it (a gain tuned from a notebook)
controls with the new values from its next call, whatever the size of its rows."""

from __future__ import annotations

import numpy as np

from workbench.control import PositionController


def test_a_new_gain_or_bound_is_used_from_the_next_call_on_rows_of_any_size() -> None:
    c = PositionController(gain=2.0, max_velocity=0.5)
    out = np.empty(3)
    c.velocity(np.array([0.1, -0.1, 1.0]), 0.004, out)
    assert out.tolist() == [0.2, -0.2, 0.5]
    c.max_velocity = 0.1
    c.velocity(np.array([0.1, -0.1, 1.0]), 0.004, out)
    assert out.tolist() == [0.1, -0.1, 0.1]
    c.gain = 0.5
    c.velocity(np.array([0.1, -0.1, 1.0]), 0.004, out)
    assert out.tolist() == [0.05, -0.05, 0.1]
    two = np.empty(2)
    c.velocity(np.array([-1.0, 0.02]), 0.004, two)
    assert two.tolist() == [-0.1, 0.01]
