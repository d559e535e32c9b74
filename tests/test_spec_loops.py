"""Kinematic loops built from the library's skills (workbench.spec.loops)."""

from __future__ import annotations

import numpy as np
import pytest

import workbench as wb
from workbench.kinematics import (
    CartesianChain,
    CylindricalChain,
    FrameTree,
    JointChain,
    KinematicLoop,
    SphericalChain,
)
from workbench.sim.scene import build_kinematic_model
from workbench.spec import loop_from_parameters

JOINTS = [f"panda_joint{i}" for i in range(1, 8)]


@pytest.fixture(scope="module")
def library() -> wb.Library:
    return wb.load(library=True, robot="panda")


@pytest.fixture(scope="module")
def tree() -> FrameTree:
    return FrameTree(build_kinematic_model("panda", "tabletop"), JOINTS)


@pytest.mark.parametrize("skill, feature", [("cartesian", CartesianChain),
                                            ("cylindrical", CylindricalChain),
                                            ("spherical", SphericalChain)])
def test_a_skills_loop_is_listing_2s_loop(library, tree, skill, feature):
    mine = library[skill].clone(f"my_{skill}", tool="grip_point", target="component_1")
    loop = loop_from_parameters(tree, mine["kinematic_elements"][0])
    by_hand = KinematicLoop(
        tree,
        robot_chains=[JointChain("panda_link0", "panda_flange"),
                      CartesianChain("panda_flange", "grip_point")],
        feature_chains=[CartesianChain("panda_link0", "component_1"),
                        feature("component_1", "grip_point", "feature")])
    assert [c.label for c in loop.robot_chains + loop.feature_chains] == [
        "robot.chain", "ch_tool", "ch_target", "ch_feature"]
    assert loop.coordinates == feature.coordinates
    rng = np.random.default_rng(3)
    for _ in range(5):
        tree.update(rng.uniform(-1, 1, 7))
        got, want = loop.evaluate(), by_hand.evaluate()
        assert np.array_equal(got.values, want.values)
        assert np.array_equal(got.jacobian, want.jacobian)


def test_undefined_frames_are_reported_at_each_chain(library, tree):
    with pytest.raises(wb.WorkbenchError) as err:
        loop_from_parameters(tree, library["cartesian"]["kinematic_elements"][0])
    lines = str(err.value).splitlines()
    assert len(lines) == 3
    assert lines[0].startswith("skills/library/cartesian.xml:")
    assert "chain 'ch_tool': tip frame is undefined" in lines[0]


def test_a_misspelled_frame_is_named_with_its_chain_and_a_suggestion(library, tree):
    mine = library["cartesian"].clone("typo", tool="grip_pont", target="component_1")
    with pytest.raises(wb.WorkbenchError, match=r"chains 'ch_tool' tip, 'ch_feature' tip: "
                                                r"unknown frame 'grip_pont' \(did you mean "
                                                r"'grip_point'"):
        loop_from_parameters(tree, mine["kinematic_elements"][0])
