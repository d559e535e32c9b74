"""The paper's listings file, verbatim, through every command with ``--library core``
(it defines its own ``cartesian``, ``lin_motion``, … which clash with skills/)."""

from __future__ import annotations

import json

from lxml import etree

from tests.conftest import DATA
from tests.test_cli import workbench

LISTINGS = str(DATA / "listings.xml")


def test_the_listings_clash_with_the_library_unless_only_the_core_is_loaded() -> None:
    clash = workbench("show", LISTINGS, "--skill", "my_lin_motion")
    assert clash.returncode == 2
    assert "listings.xml:32: error: duplicate top-level id 'cartesian'" in clash.stderr


def test_check_show_and_export_take_the_listings_verbatim_on_the_core() -> None:
    checked = workbench("check", LISTINGS, "--library", "core")
    assert checked.returncode == 0, checked.stderr
    assert "all references resolved" in checked.stdout
    shown = workbench("show", LISTINGS, "--library", "core", "--skill", "my_lin_motion")
    assert shown.returncode == 0, shown.stderr
    # Listing 2's late binding: the monitor's coordinates come from my_lin_motion's axes
    assert any(line.strip().startswith("coordinates → axes = ['z']")
               for line in shown.stdout.splitlines()), shown.stdout
    exported = workbench("export", LISTINGS, "--library", "core", "--skill", "my_lin_motion")
    assert exported.returncode == 0, exported.stderr
    root = etree.fromstring(exported.stdout.encode())
    assert [el.get("id") for el in root] == ["my_lin_motion"]
    assert root[0].get("prototype") == "lin_motion"


def test_run_takes_listing_2s_skill_to_its_frame_on_the_core() -> None:
    ran = workbench("run", LISTINGS, "--library", "core", "--skill", "my_lin_motion", "--json")
    assert ran.returncode == 0, ran.stderr
    out = json.loads(ran.stdout)
    assert out["event"] == "succeeded"
    # 0.1 m above component_1 along z (Listing 2's axes and offsets; x, y are free),
    # within the monitor's 1 mm
    grip, comp = out["frames"]["grip_point"]["pos"], out["frames"]["component_1"]["pos"]
    assert abs((grip[2] - comp[2]) - 0.1) < 0.0015
