"""peg_in_hole survives a hole that is not where it was taught (issue 12): it searches
and complies, judges the insertion by where the peg went, and names what went wrong
when it fails -- checked on the plant's truth, on both robots."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import workbench as wb
from workbench.session import Session

ROBOTS = ["panda", "ur5e"]
SIDEWAYS = [(-0.001, 0.0), (0.0, 0.0), (0.0, 0.001)]   # m, across the hole, both axes
HEIGHTS = [-0.002, 0.0, 0.002]                          # m, along it
GRID = [(dx, dy, dz) for (dx, dy), dz in itertools.product(SIDEWAYS, HEIGHTS)]


@pytest.fixture(scope="module", params=ROBOTS)
def lib(request: pytest.FixtureRequest) -> wb.Library:
    return wb.load(library=True, robot=request.param)


def peg_in_block(result: wb.RunResult) -> np.ndarray:
    """The peg's tip in the hole block's frame (the block is not rotated)."""
    return np.asarray(result.bodies["peg"]["pos"]) - np.asarray(result.bodies["hole_block"]["pos"])


@pytest.mark.parametrize("offset", GRID, ids=[f"{dx * 1e3:+.0f},{dy * 1e3:+.0f},{dz * 1e3:+.0f}mm"
                                              for dx, dy, dz in GRID])
def test_the_peg_goes_20mm_into_a_displaced_hole_within_10s(lib: wb.Library,
                                                            offset: tuple) -> None:
    s = Session(lib, scene="peg_in_hole", perturb={"hole_block": offset})
    result = s.run("peg_in_hole", timeout=10)
    assert result.event == "succeeded", result.message      # and within 10 s simulated
    tip = peg_in_block(result)
    assert tip[2] <= -0.020                                 # 20 mm into the real hole
    assert np.linalg.norm(tip[:2]) < 0.0005                 # inside it
    if offset[:2] != (0.0, 0.0):                            # it had to search for it
        assert any(p == "peg_in_hole.skills.search.skills.spiral" and e == "succeeded"
                   for _t, p, e in result.trace.events)


def test_a_hole_beyond_the_search_ends_hole_not_found_on_the_surface(lib: wb.Library) -> None:
    s = Session(lib, scene="peg_in_hole", perturb={"hole_block": (0.004, 0.0, 0.0)})
    result = s.run("peg_in_hole", timeout=10)
    assert result.event == "hole_not_found", result.message
    assert result.cause is not None and result.cause.skill == "peg_in_hole/search/spiral"
    tip = peg_in_block(result)
    assert tip[2] > -0.0005                                 # still on the block's surface
    moved = np.asarray(result.frames["grip_point"]["pos"][:2]) - [0.5, 0.0]
    assert 0.0015 < np.abs(moved).max() < 0.003             # it searched about 2 mm out


def test_a_peg_that_stops_short_of_the_depth_ends_jammed(lib: wb.Library) -> None:
    # asked for 50 mm in a 30 mm hole: it bottoms out and stops going in
    s = Session(lib, scene="peg_in_hole")
    result = s.run("peg_in_hole", timeout=10, overrides={"peg_in_hole.end_z": -0.05})
    assert result.event == "jammed", result.message
    assert result.cause is not None and result.cause.skill == "peg_in_hole/insert/press"
    assert peg_in_block(result)[2] == pytest.approx(-0.030, abs=0.001)   # on the bottom
