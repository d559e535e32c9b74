"""Random clone-and-edit sequences keep every resolved value through XML (issue 14, part 5).

Each example clones skills of the library (with overrides), sets basic values of
random members of the clones (references among them, which become values) and
gives nested parameters new children; the clones are exported, loaded into a
fresh library, and every path of every clone must read the same there; the
fresh library's export is the same text again.
"""

from __future__ import annotations

import functools
import sys
import tempfile
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import workbench as wb
from workbench.dsl.values import is_basic, scalar_of
from workbench.model.walk import walk

BASE = wb.load(library=True, robot="panda")
# What is cloned: the skills of skills/library and skills/applications, and a few core ones.
PROTOTYPES = sorted(i for f in sorted((wb.SKILLS / "library").glob("*.xml"))
                    + sorted((wb.SKILLS / "applications").glob("*.xml"))
                    for i in BASE.ids(f))


def scalars(scalar: str) -> st.SearchStrategy[Any]:
    if scalar == "float":
        return st.one_of(st.floats(allow_nan=False), st.sampled_from([0.0, -0.0, 0.1, 1e-9]))
    if scalar == "int":
        return st.one_of(st.integers(), st.integers(-3, 30))
    if scalar == "bool":
        return st.booleans()
    return st.one_of(st.text(), st.from_regex(r"[a-z_]{1,8}", fullmatch=True))


def values(kind: str) -> st.SearchStrategy[Any]:
    scalar = scalars(scalar_of(kind))
    if kind.endswith("_csv"):
        return st.lists(scalar, min_size=1, max_size=6)
    return scalar


def basic_paths(view: wb.Parameter) -> list[tuple[str, str]]:
    """(path, kind) of every basic parameter below `view` (references too, by the kind
    they read), meta left out."""
    out = []
    for p in walk(view, problems=wb.errors.Problems()):
        try:
            kind = p.kind
        except wb.WorkbenchError:
            continue
        if kind is not None and is_basic(kind):
            out.append((p.path, kind))
    return out


def nested_paths(view: wb.Parameter) -> list[tuple[str, str]]:
    out = []
    for p in walk(view, problems=wb.errors.Problems()):
        try:
            if p.kind == "nested" and not p.is_reference and p.meta["type"].value:
                out.append((p.path, p.meta["type"].value))
        except wb.WorkbenchError:
            continue
    return out


def reading(view: wb.Parameter) -> dict[str, Any]:
    """Every path below `view`: kind, prototype, reference, and a basic one's value."""
    out: dict[str, Any] = {}
    for p in walk(view, problems=wb.errors.Problems()):
        try:
            entry: tuple[Any, ...] = (p.kind, p.prototype, p.reference_id)
            if p.kind is not None and is_basic(p.kind):
                entry += (p.value,)
        except wb.WorkbenchError as err:
            entry = ("error", err.message)
        out[p.path] = entry
    return out


@functools.cache
def children_for(declared: str) -> list[str]:
    """What a nested parameter holding a `declared` may be given: the library's kinds of it."""
    return [i for i in BASE.ids() if BASE[i].is_a(declared)]


def relative(path: str, top: str) -> str:
    return path[len(top) + 1:]


@settings(deadline=None, derandomize=True, database=None, max_examples=80,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_random_clone_and_edit_sequences_read_the_same_after_a_round_trip_through_xml(
        data: st.DataObject) -> None:
    lib = wb.load(library=True, robot="panda")
    made: list[str] = []
    for step in range(data.draw(st.integers(1, 6), label="steps")):
        action = data.draw(st.sampled_from(["clone", "set", "set", "nested", "nested"]) if made
                           else st.just("clone"), label="action")
        if action == "clone":
            proto = data.draw(st.sampled_from(PROTOTYPES + made), label="prototype")
            new = f"c{step}"
            paths = basic_paths(lib[proto])
            overrides = {}
            for path, kind in data.draw(st.lists(st.sampled_from(paths), max_size=3)
                                        if paths else st.just([]), label="overrides"):
                overrides[relative(path, proto)] = data.draw(values(kind), label=path)
            try:
                lib.clone(new, proto, **overrides)
            except wb.WorkbenchError:
                assert new not in lib      # a refused override leaves no clone behind
                continue
            made.append(new)
        elif action == "set":
            top = data.draw(st.sampled_from(made), label="clone")
            paths = basic_paths(lib[top])
            if not paths:
                continue
            path, kind = data.draw(st.sampled_from(paths), label="member")
            value = data.draw(values(kind), label="value")
            try:
                lib[path] = value
            except wb.WorkbenchError:
                continue
        else:
            top = data.draw(st.sampled_from(made), label="clone")
            paths = nested_paths(lib[top])
            if not paths:
                continue
            path, declared = data.draw(st.sampled_from(paths), label="nested")
            candidates = children_for(declared)
            try:
                lib[path] = data.draw(st.sampled_from(candidates), label="child")
            except wb.WorkbenchError:
                continue
    xml = lib.export(made)
    with tempfile.TemporaryDirectory() as folder:
        f = Path(folder) / "edited.xml"
        f.write_text(xml)
        again = wb.load(f, library=True, robot="panda")
    for top in made:
        assert reading(again[top]) == reading(lib[top]), top
    assert again.export(made) == xml


# ------------------------------------------------------------ what the examples found

@pytest.mark.parametrize("path, value", [
    ("my.tool", "grip\x08point"),                    # XML cannot hold a control character
    ("my.axes", ["x, y"]),                            # would read back as two items
    ("my.axes", [""]),                                # an empty text reads back as no value
    ("my.axes", ["z", ""]),                           # the reader strips the trailing ", "
    ("my.monitors.monitor.samples", 10 ** 5000),      # too long for Python to write
], ids=["control character", "comma in an item", "empty item", "empty last item", "huge int"])
def test_a_value_the_dsl_cannot_write_back_is_refused_at_the_callers_line(
        path: str, value: object) -> None:
    lib = wb.load(library=True, robot="panda")
    lib.clone("my", "lin_motion")
    before = lib.export(["my"])
    line = sys._getframe().f_lineno + 2
    with pytest.raises(wb.WorkbenchError) as err:
        lib[path] = value
    assert str(err.value.where).endswith(f"test_round_trip_edits.py:{line}"), str(err.value)
    assert "cannot be written" in err.value.message or "cannot write" in err.value.message
    assert lib.export(["my"]) == before


def test_a_value_in_place_of_a_reference_keeps_the_parameters_own_restrictions() -> None:
    lib = wb.load(library=True, robot="panda")
    # spiral.pitch reads the skill's pitch (unrestricted); its own type says min 0
    assert lib["spiral_search.skills.spiral.pitch"].is_reference
    with pytest.raises(wb.WorkbenchError, match="below the minimum 0"):
        lib.clone("my", "spiral_search", **{"skills.spiral.pitch": -1.0})
    assert "my" not in lib
    lib.clone("my", "spiral_search", **{"skills.spiral.pitch": 0.002})
    with tempfile.TemporaryDirectory() as folder:
        f = Path(folder) / "my.xml"
        f.write_text(lib.export(["my"]))
        assert wb.load(f, library=True, robot="panda")["my.skills.spiral.pitch"].value == 0.002
