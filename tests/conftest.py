"""Shared fixtures: the paper's listings loaded on the core prototypes."""

from __future__ import annotations

from pathlib import Path

import pytest

import workbench as wb

DATA = Path(__file__).parent / "data"


@pytest.fixture
def listings() -> wb.Library:
    """Listings 1–6 (verbatim, Listing 3 with its missing </member>), on skills/core.

    Function-scoped: tests edit it."""
    return wb.load(DATA / "listings.xml")
