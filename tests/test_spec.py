"""A skill's spec (workbench.spec) is what a worker process receives: it pickles, and a
fresh process builds and runs it from the spec and the scene's name alone."""

from __future__ import annotations

import multiprocessing
import pickle
from collections.abc import Iterator
from concurrent.futures import Future, ProcessPoolExecutor

import pytest

import workbench as wb
from workbench.kinematics import FrameTree
from workbench.robot import RobotDescription
from workbench.session import Session
from workbench.sim.scene import build_kinematic_model
from workbench.spec import SkillSpec, skill_spec

# the four applications of DESIGN §9, each on the robot and in the scene `make demo` uses
APPLICATIONS = [("pick_and_place", "panda", "tabletop"),
                ("peg_in_hole", "panda", "peg_in_hole"),
                ("top_hat_rail", "panda", "top_hat_rail"),
                ("screwdriving", "ur5e", "screwdriving")]
TIMEOUT = 60.0

Outcome = tuple[str | None, int, list[tuple[float, str, str]]]


def run_pickled_spec(payload: bytes, scene: str) -> Outcome:
    """In a worker: the spec and the scene's name are all it gets (no library, no XML)."""
    from workbench.execution.control_loop import ControlLoop
    from workbench.robot.mujoco_driver import MujocoRobot

    spec = pickle.loads(payload)
    assert isinstance(spec, SkillSpec)
    robot = MujocoRobot(spec.robot, scene)
    robot.reset()
    tree = FrameTree(build_kinematic_model(spec.robot, scene), spec.robot.joints)
    result = ControlLoop.from_spec(spec, robot, tree).run(TIMEOUT)
    return result.event, result.cycles, result.trace.events


@pytest.fixture(scope="module")
def libraries() -> dict[str, wb.Library]:
    return {robot: wb.load(library=True, robot=robot) for robot in ("panda", "ur5e")}


@pytest.fixture(scope="module")
def remote(libraries) -> Iterator[dict[str, Future[Outcome]]]:
    """Each application's spec, pickled here and run in a new spawned process (one per
    spec: nothing inherited from this one), while the tests run it here."""
    with ProcessPoolExecutor(max_workers=1, max_tasks_per_child=1,
                             mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {}
        for app, robot, scene in APPLICATIONS:
            lib = libraries[robot]
            description = RobotDescription.from_parameter(lib["robot"])
            tree = FrameTree(build_kinematic_model(description, scene), description.joints)
            payload = pickle.dumps(skill_spec(lib[app], description, tree))
            futures[app] = pool.submit(run_pickled_spec, payload, scene)
        yield futures


@pytest.mark.parametrize("app, robot, scene", APPLICATIONS, ids=[a for a, _r, _s in APPLICATIONS])
def test_the_pickled_spec_runs_in_a_fresh_process_to_the_same_end(
        app: str, robot: str, scene: str, libraries, remote) -> None:
    here = Session(libraries[robot], scene=scene).run(app, timeout=TIMEOUT)
    event, cycles, events = remote[app].result()
    assert here.event == "succeeded", here.message
    assert (event, cycles) == (here.event, here.cycles)
    assert events == here.trace.events  # the same skills ended, cycle for cycle


def test_an_edit_while_paused_reaches_a_sub_skill_that_starts_later(tmp_path) -> None:
    def lin(name: str, z: float) -> str:
        return (f'<clone id="{name}" prototype="lin_motion"><member id="tool">grip_point'
                '</member><member id="target">component_1</member><member id="offsets">'
                f'0, 0, {z}, 0, 0, 0</member></clone>')
    f = tmp_path / "three.xml"
    f.write_text('<library><clone id="three" prototype="sequence_skill"><member id="skills">'
                 f'{lin("up", 0.1)}{lin("mid", 0.08)}{lin("last", 0.06)}'
                 '</member></clone></library>')
    lib = wb.load(f, library=True, robot="panda")
    s = Session(lib)
    s.start("three", breakpoints=["succeeded"])
    assert s.resume(timeout=10).status == "paused" and s.active == "three/mid"
    lib["three"].skills["last"].offsets = "0, 0, 0.03, 0, 0, 0"  # not running yet
    while (result := s.resume(timeout=10)).status == "paused":
        pass
    assert result.event == "succeeded"
    s.tree.update(result.trace.q[-1])
    assert s.tree.relative("component_1", "grip_point").translation[2] == \
        pytest.approx(0.03, abs=1.5e-3)
