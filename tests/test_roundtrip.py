"""Export → load → the same resolved values, over every parameter of skills/."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import workbench as wb
from tests.conftest import DATA
from workbench.dsl.values import is_basic


def resolved(view: wb.Parameter, out: dict[str, Any]) -> dict[str, Any]:
    """Every parameter below `view` by path: its value, or what its reference reads."""
    kind = view.kind
    out[view.path] = (kind, view.prototype, view.reference_id)
    if kind is not None and is_basic(kind):
        out[view.path] += (view.value,)
    elif not view.is_reference:
        for child in view:
            resolved(child, out)
    meta = view.meta
    out[view.path + "@description"] = meta["description"].value
    return out


def snapshot(lib: wb.Library) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name in lib.ids():
        resolved(lib[name], out)
    return out


def test_every_skill_round_trips(tmp_path: Path) -> None:
    original = wb.load(library=True, robot="panda")
    assert len(original) > 30
    exported = tmp_path / "skills"
    for f in sorted(wb.SKILLS.rglob("*.xml")):
        target = exported / f.relative_to(wb.SKILLS)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(original.export(original.ids(f)))
    again = wb.Library().load(exported, wb.robot_descriptor("panda"))
    assert sorted(again.ids()) == sorted(original.ids())
    assert snapshot(again) == snapshot(original)


def test_python_edits_round_trip(listings: wb.Library, tmp_path: Path) -> None:
    listings.load(wb.robot_descriptor("panda"))
    listings.clone("lift", "lin_motion", tool="grip_point", target="component_1",
                   axes="z", offsets=0.05)
    listings["lift"].tasks.tracking_task.controller_assignments[0].controller.gain = 3.0
    listings["my_approach"].skills[1].offsets = "0, 0, 0.01, 0, 0, 0"
    listings["my_lin_motion"].monitors.monitor.samples = 7
    out = tmp_path / "all.xml"
    out.write_text(listings.export(listings.ids(DATA / "listings.xml") + ["lift"]))
    again = wb.Library().load(wb.CORE, wb.robot_descriptor("panda"), out)
    assert snapshot(again) == snapshot(listings)
    assert again["lift"].tasks.tracking_task.controller_assignments[0].controller.gain.value \
        == 3.0


def test_a_clone_exports_only_what_it_shadows(listings: wb.Library) -> None:
    xml = listings.clone("lift", "lin_motion", axes="z").to_xml()
    assert xml.strip().splitlines() == [
        '<clone id="lift" prototype="lin_motion">',
        '  <member id="axes">z</member>',
        "</clone>",
    ]
