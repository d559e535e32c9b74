"""An edit reached through a reference, however deep below it, is refused at the
caller's line, and nothing changes: it would land in the referenced parameter,
for everyone that uses it."""

from __future__ import annotations

import inspect

import pytest

import workbench as wb
from tests.conftest import DATA


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "shared_reference.xml", library=True, robot="panda")


def _line() -> int:
    frame = inspect.currentframe()
    assert frame is not None and frame.f_back is not None
    return frame.f_back.f_lineno


def test_a_nested_four_levels_below_a_reference_is_not_replaced(lib: wb.Library) -> None:
    position = lib["user"].tasks.tracking_task.controller_assignments.position
    before = lib["shared_tasks"].tasks.tracking_task.controller_assignments.position
    kind = before.controller.prototype
    with pytest.raises(wb.WorkbenchError) as err:
        line = _line() + 1
        position.controller = "force_controller"
    assert err.value.where.endswith(f"tests/test_model_reference_edits.py:{line}")
    assert ("shared_tasks.tasks.tracking_task.controller_assignments.position.controller is "
            "reached through the reference 'shared_tasks.tasks' of user.tasks") in err.value.message
    assert before.controller.prototype == kind  # the shared task keeps its controller
    assert not lib.undo()


def test_a_value_five_levels_below_a_reference_is_not_edited(lib: wb.Library) -> None:
    gain = lib["shared_tasks"].tasks.tracking_task.controller_assignments.position.controller
    value = gain.max_velocity.value
    controller = lib["user"].tasks.tracking_task.controller_assignments.position.controller
    with pytest.raises(wb.WorkbenchError) as err:
        line = _line() + 1
        controller.max_velocity = 0.1
    assert err.value.where.endswith(f"tests/test_model_reference_edits.py:{line}")
    assert "is reached through the reference 'shared_tasks.tasks' of user.tasks" in \
        err.value.message
    assert gain.max_velocity.value == value
