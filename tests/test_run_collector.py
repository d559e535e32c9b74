"""While a run cycles, what existed before it is out of the garbage collector's sight
(a full collection over a loaded library would stop a cycle for tens of ms); after
it, everything is collectable again, and someone else's freeze is left alone."""

from __future__ import annotations

import gc

import pytest

import workbench as wb
from workbench.execution.control_loop import ControlLoop
from workbench.session import Session

MOVE = """<library><clone id="move" prototype="lin_motion">
  <member id="tool">grip_point</member><member id="target">component_1</member>
  <member id="offsets">0, 0, 0.1, 0, 0, 0</member></clone></library>"""


@pytest.fixture(scope="module")
def session(tmp_path_factory: pytest.TempPathFactory) -> Session:
    path = tmp_path_factory.mktemp("collector") / "move.xml"
    path.write_text(MOVE)
    return Session(wb.load(path, library=True, robot="panda"), scene="tabletop")


def test_a_run_cycles_with_the_objects_made_before_it_frozen_and_frees_them_after(
        session: Session) -> None:
    assert gc.get_freeze_count() == 0
    frozen: list[int] = []
    session.observers.append(lambda loop: frozen.append(gc.get_freeze_count()))
    try:
        result = session.run("move", timeout=0.2)
    finally:
        session.observers.clear()
    assert result.cycles == len(frozen) > 0
    assert min(frozen) > 0  # every cycle ran with the earlier objects frozen
    assert gc.get_freeze_count() == 0  # and none are left frozen


def test_a_run_leaves_a_freeze_made_before_it_as_it_was(session: Session) -> None:
    gc.freeze()
    try:
        loop = session.start("move")
        assert isinstance(loop, ControlLoop)
        loop.run(timeout=0.02)
        assert gc.get_freeze_count() > 0  # not unfrozen by the run
    finally:
        gc.unfreeze()


def test_a_run_lets_young_objects_pile_up_before_collecting_and_restores_the_threshold(
        session: Session) -> None:
    before = gc.get_threshold()
    seen: list[tuple[int, int, int]] = []
    session.observers.append(lambda loop: seen.append(gc.get_threshold()))
    try:
        session.run("move", timeout=0.1)
        gc.set_threshold(50_000, before[1], before[2])  # a user's own, higher: kept
        session.run("move", timeout=0.1)
    finally:
        session.observers.clear()
        after = gc.get_threshold()
        gc.set_threshold(*before)
    assert seen and seen[0] == (20_000, before[1], before[2])  # not a collection a cycle
    assert seen[-1][0] == 50_000
    assert after == (50_000, before[1], before[2])  # each run restored what it found
