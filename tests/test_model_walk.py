"""The walk of the parameter tree (workbench/model/walk.py): the order every check and the
widget panel see, references shown but not entered, pruning, problems collected."""

from __future__ import annotations

import doctest
import importlib
from collections.abc import Iterable
from pathlib import Path

import pytest

import workbench as wb
from workbench.errors import Problems, WorkbenchError
from workbench.model import Parameter, children_of, walk

TREE = """<library>
<clone id="base_list" prototype="list">
  <clone prototype="float">1</clone>
  <clone id="named" prototype="float">2</clone>
</clone>
<clone id="shared" prototype="dictionary">
  <clone id="inside" prototype="float">3</clone>
</clone>
<clone id="box" prototype="dictionary">
  <clone id="content" prototype="dictionary"/>
</clone>
<clone id="tree" prototype="dictionary">
  <clone id="b" prototype="float">0</clone>
  <clone id="items" prototype="base_list">
    <clone prototype="string">appended</clone>
  </clone>
  <reference id="link" reference_id="shared"/>
  <clone id="boxed" prototype="box">
    <member id="content" reference_id="shared"/>
  </clone>
  <clone id="a" prototype="dictionary">
    <clone id="z" prototype="int">1</clone>
    <clone id="y" prototype="int">2</clone>
  </clone>
  <clone id="held" prototype="controller_assignment">
    <member id="controller"><clone prototype="position_controller"/></member>
  </clone>
</clone>
</library>
"""


@pytest.fixture
def tree(tmp_path: Path) -> Parameter:
    f = tmp_path / "tree.xml"
    f.write_text(TREE)
    return wb.load(f)["tree"]


def _paths(views: Iterable[Parameter]) -> list[str]:
    return [v.path for v in views]


def test_a_parameter_comes_before_its_children_and_children_keep_their_order(
        tree: Parameter) -> None:
    assert _paths(walk(tree)) == [
        "tree",
        "tree.b",
        "tree.items", "tree.items[0]", "tree.items.named", "tree.items[2]",
        "tree.link",
        "tree.boxed", "tree.boxed.content",
        "tree.a", "tree.a.z", "tree.a.y",  # declared order, not sorted
        "tree.held", "tree.held.coordinates",
        "tree.held.controller", "tree.held.controller.gain",
        "tree.held.controller.max_velocity",
    ]


def test_list_items_are_walked_by_position_inherited_ones_first(tree: Parameter) -> None:
    items = list(walk(tree.items))[1:]
    assert [v.value for v in items] == [1.0, 2.0, "appended"]
    assert [v.value for v in items] == [tree.items[i].value for i in range(3)]


def test_a_nested_is_walked_into_the_members_of_what_it_holds(tree: Parameter) -> None:
    controller = tree.held.controller
    assert controller.kind == "nested"
    assert _paths(children_of(controller)) == ["tree.held.controller.gain",
                                               "tree.held.controller.max_velocity"]
    assert children_of(tree.b) == []


def test_a_reference_is_yielded_but_what_it_stands_for_is_not_entered(
        tree: Parameter) -> None:
    seen = {v.path: v for v in walk(tree)}
    # a bare reference, and a member edit that makes a dictionary slot a reference
    for path in ("tree.link", "tree.boxed.content"):
        ref = seen[path]
        assert ref.is_reference and ref.reference_id == "shared"
        assert ref.keys() == ["inside"]  # it reads children, and they are not walked
        assert _paths(walk(ref)) == [path]
    assert not any("inside" in path for path in seen)


def test_a_children_function_prunes_the_descent(tree: Parameter) -> None:
    def no_lists(p: Parameter) -> list[Parameter]:
        return [] if p.kind == "list" else children_of(p)

    paths = _paths(walk(tree, no_lists))
    assert "tree.items" in paths  # the pruned parameter itself is still yielded
    assert not any(p.startswith("tree.items") and p != "tree.items" for p in paths)
    assert paths[paths.index("tree.items") + 1] == "tree.link"
    # a children function may also order the descent
    backwards = _paths(walk(tree.a, lambda p: children_of(p)[::-1]))
    assert backwards == ["tree.a", "tree.a.y", "tree.a.z"]


def _no_int_pairs(p: Parameter) -> list[Parameter]:
    kids = children_of(p)
    if len(kids) == 2 and all(k.kind == "int" for k in kids):
        raise WorkbenchError(f"{p.path} holds two ints", p.where)
    return kids


def test_an_error_while_listing_children_is_collected_and_that_subtree_skipped(
        tree: Parameter) -> None:
    found = Problems()
    paths = _paths(walk(tree, _no_int_pairs, found))
    assert [e.message for e in found.items] == ["tree.a holds two ints"]
    assert found.items[0].where.endswith("tree.xml:21")
    assert "tree.a" in paths and "tree.a.z" not in paths and "tree.a.y" not in paths
    assert paths[-1] == "tree.held.controller.max_velocity"  # the walk goes on after it


def test_without_problems_an_error_while_listing_children_propagates(
        tree: Parameter) -> None:
    with pytest.raises(WorkbenchError, match="tree.a holds two ints"):
        list(walk(tree, _no_int_pairs))


def test_the_documented_example_prints_what_it_says(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(Path(__file__).resolve().parents[1])  # the example loads tests/data/…
    # the module by name: `workbench.model.walk` is the function the package exports
    result = doctest.testmod(importlib.import_module("workbench.model.walk"))
    assert result.attempted >= 3 and result.failed == 0
