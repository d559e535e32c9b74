"""Shared fixtures: the paper's listings loaded on the core prototypes; the panda's
strict-priority stack at its home posture on the tabletop (the solver tests)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import workbench as wb
from workbench.control import Stack
from workbench.kinematics import FrameTree
from workbench.sim.scene import build_kinematic_model

DATA = Path(__file__).parent / "data"


@pytest.fixture
def listings() -> wb.Library:
    """Listings 1–6 (verbatim, Listing 3 with its missing </member>), on skills/core.

    Function-scoped: tests edit it."""
    return wb.load(DATA / "listings.xml")


@pytest.fixture(scope="module")
def library() -> wb.Library:
    return wb.load(library=True, robot="panda")


@pytest.fixture(scope="module")
def home(library: wb.Library) -> np.ndarray:
    return np.asarray(library["robot"]["home"].value, dtype=float)


@pytest.fixture
def tree(library: wb.Library, home: np.ndarray) -> FrameTree:
    tree = FrameTree(build_kinematic_model("panda", "tabletop"),
                     library["robot"]["joints"].value)
    tree.update(home)
    return tree


@pytest.fixture
def stack(library: wb.Library, tree: FrameTree) -> Stack:
    return Stack.from_robot(library["robot"], tree)
