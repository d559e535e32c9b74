"""Fuzzed edits from Python: random paths and values through every way of editing.

Each case makes one to three edits (item and attribute assignment, ``.value``,
``clone()`` with edits, ``lib.edit()`` groups, ``lib.temporary``) with paths that
exist, do not exist or index out of range, and values of the wrong type, NaN,
huge, nested, or strings with XML specials. Every edit applies fully (it reads
back as given and its text reads back as the same value) or raises a
WorkbenchError naming the caller's line, and a refused edit changes nothing:
the exported library is the same text (issue 14, part 2). Undoing the applied
edits gives back the library as loaded.
"""

from __future__ import annotations

import os
from decimal import Decimal
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lxml import etree

import workbench as wb
from tests.conftest import DATA
from tests.helpers.fuzz import time_bound
from workbench.dsl.values import coerce, format_value, is_basic, parse_text
from workbench.model.walk import walk

CASES = int(os.environ.get("FUZZ_EDIT_CASES", "2000"))
HERE = os.path.relpath(__file__)


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "listings.xml", robot="panda")


class Paths(list):
    """Every parameter's path in the listings (a short repr: hypothesis prints it)."""

    def __repr__(self) -> str:
        return f"<{len(self)} paths>"


@pytest.fixture(scope="module")
def base(lib: wb.Library) -> str:
    """The library's text as loaded: every case ends with it (its edits undone)."""
    return lib.export()


@pytest.fixture(scope="module")
def paths(lib: wb.Library) -> Paths:
    return Paths(v.path for k in lib.ids() for v in walk(lib[k]))


# ------------------------------------------------------------------ values
SCALARS = st.one_of(
    st.floats(), st.integers(), st.booleans(),
    st.sampled_from([1e308, -1e308, 5e-324, -0.0, 10**400, -(10**30), 2**63, 10**5000]),
    st.text(max_size=12),
    st.sampled_from(["", " ", "abc", "1.5", " 2 ", "nan", "inf", "1e309", "true", "0",
                     "1, 2", "a, b", "a,", ",", "<&>\"'", "]]>", "&lt;", "\x00", "a\rb",
                     "tab\there", "x" * 20_000, "grip_point", "robot.chain", "é中😀"]),
)
ODD = st.sampled_from([
    None, {}, {"a": 1}, set(), b"1.0", object(), 1j, Decimal("1.5"), Decimal("NaN"),
    Decimal("sNaN"), Fraction(1, 3), np.float64("nan"), np.float32(1.5), np.int64(3),
    np.bool_(True), np.array([1.0, 2.0]), np.array([[1.0]]), np.zeros(0), [1.0] * 10_000,
    (1, 2), [[1, 2], [3]], [None], ["a", ["b"]], [float("nan")], "skill", "force_controller",
    "monitor", "lin_motion",
])
VALUES = st.one_of(SCALARS, st.lists(SCALARS, max_size=4), ODD)
VIEWS = ["lib:force_controller", "lib:lin_motion", "lib:monitor", "lib:float"]


@st.composite
def a_path(draw: st.DrawFn, paths: list[str]) -> str:
    """An existing path, or one that does not exist or indexes out of range."""
    path = draw(st.sampled_from(paths))
    how = draw(st.integers(0, 5))
    if how == 0:
        path += draw(st.sampled_from([".nope", "[99]", "[-99]", "[x]", "[", "]", "..",
                                      "[0]", ".value", ".meta", ".meta.description",
                                      f"[{10**30}]", "[-1]", ". x"]))
    elif how == 1:
        path = draw(st.sampled_from(["", ".", "nope", "float", "robot", "robot.home",
                                     "lin_motion.axes", "[0]", "a[0]]", "lin_motion..axes"])
                    | st.text(max_size=10))
    return path


# ------------------------------------------------------------------ edits
# Each helper makes its edit on the line right after its `def`: the line an error must name.
def _item(lib: wb.Library, path: str, value: Any) -> None:
    lib[path] = value


def _value(lib: wb.Library, path: str, value: Any) -> None:
    lib[path].value = value


def _attribute(lib: wb.Library, path: str, value: Any) -> None:
    setattr(lib[_parent(path)], path.rsplit(".", 1)[-1], value)


def _parent_item(lib: wb.Library, path: str, value: Any) -> None:
    lib[_parent(path)][_last_key(path)] = value


def _meta(lib: wb.Library, path: str, value: Any) -> None:
    lib[path].meta["description"] = value


def _clone(lib: wb.Library, path: str, value: Any, new_id: Any) -> None:
    lib[path.split(".")[0].split("[")[0]].clone(new_id, **{_relative(path): value})


def _lib_clone(lib: wb.Library, path: str, value: Any, new_id: Any) -> None:
    lib.clone(new_id, path.split(".")[0].split("[")[0], **{_relative(path): value})


def _sub_clone(lib: wb.Library, path: str, value: Any, new_id: Any) -> None:
    lib[path].clone(new_id, tool=value)


def _group(lib: wb.Library, path: str, value: Any, other: str, second: Any) -> None:
    with lib.edit():
        lib[path] = value
        lib[other] = second


def _temporary(lib: wb.Library, path: str, value: Any, other: str, second: Any) -> None:
    with lib.temporary({path: value, other: second}):
        pass


def _parent(path: str) -> str:
    return path[:-len(_last_part(path))].rstrip(".")


def _last_part(path: str) -> str:
    last = path.rsplit(".", 1)[-1]
    return last[last.index("["):] if "[" in last and not last.startswith("[") else last


def _last_key(path: str) -> str | int:
    last = _last_part(path)
    if last.startswith("[") and last.endswith("]") and last[1:-1].lstrip("-").isdigit():
        return int(last[1:-1])
    return last


def _relative(path: str) -> str:
    head, _, rest = path.partition(".")
    return rest or head


def _lines(*helpers: Any, extra: int = 0) -> set[int]:
    return {h.__code__.co_firstlineno + 1 + i for h in helpers for i in range(extra + 1)}


SIMPLE = {"item": _item, "value": _value, "attribute": _attribute,
          "parent_item": _parent_item, "meta": _meta}
NEW_IDS = st.sampled_from(["fz_new", "lin_motion", "float", "1x", "café", "", "class",
                           "a-b", "_ok"]) | st.sampled_from([None, 5])


def _text_reads_back(kind: str, native: Any) -> bool:
    """Whether the value written as DSL text (through XML) reads back the same."""
    el = etree.Element("clone")
    el.text = format_value(kind, native)
    back = etree.fromstring(etree.tostring(el)).text or ""
    return back.strip() != "" and parse_text(kind, back) == native


def _expected(view: Any, value: Any) -> tuple[str | None, Any]:
    """The kind and native an edit of `view` to `value` should read back as."""
    kind = view.kind
    if kind is None or not is_basic(kind):
        return kind, None
    try:
        return kind, coerce(kind, value)
    except Exception:  # the edit must refuse it; what coerce said does not matter here
        return kind, None


def _top(path: str) -> str:
    return path.split(".")[0].split("[")[0]


def _one_edit(lib: wb.Library, paths: list[str], data: st.DataObject) -> int:
    """One random edit; asserts the contract; returns the undo steps it added.

    What an edit may change is its paths' top-level parameters and a new clone: those
    are compared (the test compares the whole library once the case is undone)."""
    op = data.draw(st.sampled_from([*SIMPLE, "clone", "lib_clone", "sub_clone", "group",
                                    "temporary"]))
    path = data.draw(a_path(paths))
    value = data.draw(VALUES | st.sampled_from(VIEWS))
    if isinstance(value, str) and value in VIEWS:  # a top-level parameter given as the value
        value = lib[value.removeprefix("lib:")]
    if op in ("attribute", "parent_item") and "." not in path:
        op = "item"  # a top-level parameter has no parent to set it on
    extra: tuple[Any, ...] = ()
    if op in ("clone", "lib_clone", "sub_clone"):
        extra = (data.draw(NEW_IDS),)
    elif op in ("group", "temporary"):
        extra = (data.draw(a_path(paths)), data.draw(VALUES))
    ids = lib.ids()
    touched = [t for t in dict.fromkeys([_top(path), *(
        _top(x) if isinstance(x, str) else "" for x in extra)]) if t in ids]
    before = lib.export(touched)
    try:
        kind, native = _expected(lib[path], value)
    except wb.WorkbenchError:
        kind, native = None, None
    try:
        if op in SIMPLE:
            lines = _lines(SIMPLE[op])
            SIMPLE[op](lib, path, value)
        elif op in ("clone", "lib_clone", "sub_clone"):
            helper = {"clone": _clone, "lib_clone": _lib_clone, "sub_clone": _sub_clone}[op]
            lines = _lines(helper)
            helper(lib, path, value, *extra)
        else:
            helper = _group if op == "group" else _temporary
            lines = _lines(helper, extra=2) if op == "group" else _lines(helper)
            helper(lib, path, value, *extra)
    except wb.WorkbenchError as err:
        places = {p.where for p in err.problems}
        assert places <= {f"{HERE}:{n}" for n in lines}, (op, path, value, str(err))
        assert lib.export(touched) == before, (op, path, value)
        assert lib.ids() == ids
        return 0
    # every applied edit can be written
    now = lib.ids()
    lib.export([t for t in dict.fromkeys([*touched, *extra[:1]]) if t in now])
    if op == "temporary":
        assert lib.export(touched) == before, (op, path, value)
        assert lib.ids() == ids
        return 0
    if op in ("item", "value", "attribute", "parent_item") and kind is not None \
            and is_basic(kind):
        assert native is not None, (op, path, value, "applied a value coerce refuses")
        got = lib[path].value
        assert got == native, (op, path, value, got)
        assert _text_reads_back(kind, native), (op, path, value, native)
    return 1


@settings(max_examples=CASES, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                 HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_an_edit_from_python_applies_fully_or_is_refused_at_the_callers_line_changing_nothing(
        data: st.DataObject, lib: wb.Library, paths: list[str], base: str) -> None:
    steps = 0
    try:
        with time_bound(5.0):
            for _ in range(data.draw(st.integers(1, 3))):
                steps += _one_edit(lib, paths, data)
    finally:
        undone = 0
        while lib.undo():  # all of it, so that the next case starts from the loaded library
            undone += 1
    assert undone == steps  # a refused edit left no step behind
    assert lib.export() == base
