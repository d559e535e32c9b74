"""Controllers built and bound from Python: defaults, messages and places (issue 8's
surviving mutants of workbench/control/controllers; docs/mutation/control_coordination.md)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

import workbench as wb
from workbench.control import ForceController, PositionController, VelocityFeedforwardController
from workbench.control.controllers import BadValue
from workbench.control.controllers.base import non_negative, positive
from workbench.control.controllers.force import wrench_component


def test_controllers_built_without_arguments_take_the_prototypes_defaults() -> None:
    position, force, feed = PositionController(), ForceController(), VelocityFeedforwardController()
    assert (position.gain, position.max_velocity) == (5.0, 0.25)
    assert (force.gain, force.deadband, force.max_velocity) == (0.002, 0.0, 0.05)
    out = np.empty(2)
    feed.bind(["x", "y"])
    feed.velocity(np.ones(2), 0.004, out)
    assert out.tolist() == [0.0, 0.0]


def test_an_undefined_argument_takes_the_default_too() -> None:
    # a parameter declared but left undefined reaches the constructor as None
    assert PositionController.check() == PositionController.check(gain=None, max_velocity=None) \
        == {"gain": 5.0, "max_velocity": 0.25}
    assert ForceController.check() == ForceController.check(
        gain=None, deadband=None, max_velocity=None) \
        == {"gain": 0.002, "deadband": 0.0, "max_velocity": 0.05}
    assert VelocityFeedforwardController.check() == VelocityFeedforwardController.check(None) \
        == {"velocity": [0.0]}
    position = PositionController(gain=None, max_velocity=None)
    assert (position.gain, position.max_velocity) == (5.0, 0.25)
    force = ForceController(gain=None, deadband=None, max_velocity=None)
    assert (force.gain, force.deadband, force.max_velocity) == (0.002, 0.0, 0.05)
    assert VelocityFeedforwardController(None).arguments == {"velocity": [0.0]}


def test_checked_velocities_are_floats() -> None:
    checked = VelocityFeedforwardController.check([1, 2])["velocity"]
    assert checked == [1.0, 2.0] and all(type(v) is float for v in checked)


BAD_VALUES: list[tuple[Callable[[], Any], str, str]] = [
    (lambda: PositionController(gain=-1), "gain", "-1.0 must be a finite number >= 0"),
    (lambda: PositionController(max_velocity=0), "max_velocity", "0.0 must be > 0"),
    (lambda: ForceController(gain=float("nan")), "gain", "nan must be a finite number >= 0"),
    (lambda: ForceController(deadband=-0.5), "deadband", "-0.5 must be a finite number >= 0"),
    (lambda: ForceController(max_velocity=-1), "max_velocity", "-1.0 must be > 0"),
    (lambda: VelocityFeedforwardController([0.1, float("nan")]), "velocity",
     "[0.1, nan] is not a list of finite numbers"),
    (lambda: VelocityFeedforwardController([]), "velocity", "[] is not a list of finite numbers"),
    (lambda: VelocityFeedforwardController([[0.1, 0.2]]), "velocity",
     "[[0.1, 0.2]] is not a list of finite numbers"),
    # the helpers a controller's `check` uses: no default means the value is required
    (lambda: non_negative("stiffness", None), "stiffness", "is undefined"),
    (lambda: positive("period", None), "period", "is undefined"),
]


@pytest.mark.parametrize("make, name, message", BAD_VALUES,
                         ids=[f"{n}-{m[:12]}" for _, n, m in BAD_VALUES])
def test_a_bad_constructor_argument_is_refused_naming_the_argument(
        make: Callable[[], Any], name: str, message: str) -> None:
    with pytest.raises(BadValue) as err:
        make()
    assert (err.value.name, err.value.message) == (name, message)
    assert str(err.value) == f"{name}: {message}"


def test_a_helper_with_a_default_reads_an_undefined_value_as_the_default() -> None:
    assert non_negative("gain", None, 2.0) == 2.0
    assert positive("max_velocity", None, 0.5) == 0.5


def test_a_zero_force_error_commands_no_motion() -> None:
    out = np.empty(3)
    ForceController(gain=0.01).velocity(np.array([0.0, 2.0, -2.0]), 0.004, out)
    assert out.tolist() == pytest.approx([0.0, 0.02, -0.02])


@pytest.mark.parametrize("coordinate, component", [("z", 2), ("b.z", 2), ("b.yaw", 5),
                                                   ("theta", None), ("b.theta", None)])
def test_a_chain_qualified_coordinate_pairs_with_the_wrench_like_its_plain_name(
        coordinate: str, component: int | None) -> None:
    assert wrench_component(coordinate) == component


BINDINGS: list[tuple[Callable[[], Any], list[str], str]] = [
    (lambda: ForceController(), ["z", "theta"],
     "force_controller: coordinate 'theta' pairs with no wrench component (force control "
     "pairs x-fx, y-fy, z-fz, roll-tx, pitch-ty, yaw-tz)"),
    (lambda: VelocityFeedforwardController([0.1, 0.2]), ["x", "y", "z"],
     "velocity_feedforward_controller: 'velocity' has 2 values for 3 coordinates (x, y, z); "
     "give one value or one per coordinate"),
]


@pytest.mark.parametrize("make, coordinates, message", BINDINGS, ids=["force", "velocity"])
def test_binding_a_controller_to_coordinates_it_cannot_serve_names_the_given_place(
        make: Callable[[], Any], coordinates: list[str], message: str) -> None:
    with pytest.raises(wb.WorkbenchError) as err:
        make().bind(coordinates, "cell.py:7")
    assert (err.value.message, err.value.where) == (message, "cell.py:7")
