"""The built-in meta dictionary (DESIGN §3.10) as a user reads it: every member's value,
prototype, place and provenance, for a parameter that edits no meta (mutation pass, model)."""

from __future__ import annotations

import pytest

import workbench as wb
from tests.conftest import DATA

BUILTIN = "<built-in>"

# path under `float.meta`: (value, prototype, how `explain` says it is defined)
META_BASE = {
    "description": (None, "string", "undefined; declared"),
    "implementation": ([], "list", "defined"),
    "type": (None, "string", "undefined; declared"),
    "restrictions": ({"enum": None, "min": None, "max": None, "required": False},
                     "dictionary", "defined"),
    "restrictions.enum": (None, "string_csv", "undefined; declared"),
    "restrictions.min": (None, "float", "undefined; declared"),
    "restrictions.max": (None, "float", "undefined; declared"),
    "restrictions.required": (False, "bool", "set"),
    "visibility": ("basic", "string", "set"),
    # the meta of `visibility` itself restricts it to the four visibilities
    "visibility.meta.restrictions": ({"enum": ["required", "basic", "expert", "hidden"],
                                      "min": None, "max": None, "required": False},
                                     "dictionary", "defined"),
    "visibility.meta.restrictions.enum": (["required", "basic", "expert", "hidden"],
                                          "string_csv", "set"),
    "visibility.meta.visibility": ("basic", "string", "set"),
}


@pytest.fixture(scope="module")
def lib() -> wb.Library:
    return wb.load(DATA / "listings.xml")


def _read(lib: wb.Library, path: str) -> wb.Parameter:
    view = lib["float"].meta
    for part in path.split("."):
        view = view.meta if part == "meta" else view[part]
    return view


@pytest.mark.parametrize("path", list(META_BASE))
def test_each_built_in_meta_member_reads_its_value_prototype_and_built_in_place(
        lib: wb.Library, path: str) -> None:
    value, prototype, how = META_BASE[path]
    view = _read(lib, path)
    assert view.value == value
    assert type(view.value) is type(value)  # False, not None: `required` is stated
    assert view.prototype == prototype
    assert view.where == BUILTIN
    assert str(lib.explain(view)).splitlines() == [
        f"float.meta.{path} = {value!r}", f"  float.meta.{path}: {how} at {BUILTIN} in meta"]


def test_the_meta_dictionary_is_a_built_in_dictionary_of_five_members(lib: wb.Library) -> None:
    meta = lib["float"].meta
    assert meta.keys() == ["description", "implementation", "type", "restrictions",
                           "visibility"]
    assert (meta.kind, meta.prototype, meta.where) == ("dictionary", "dictionary", BUILTIN)
    vmeta = meta["visibility"].meta
    assert (vmeta.kind, vmeta.prototype, vmeta.where) == ("dictionary", "dictionary", BUILTIN)
    assert str(lib.explain(vmeta)).splitlines()[1] == (
        f"  float.meta.visibility.meta: defined at {BUILTIN} in meta")


def test_each_primitive_is_its_own_built_in_prototype(lib: wb.Library) -> None:
    for kind in ("float", "int", "bool", "string", "string_csv", "float_csv", "dictionary",
                 "list", "nested"):
        p = lib[kind]
        assert (p.kind, p.prototype, p.where, p.id) == (kind, kind, BUILTIN, kind)
        assert str(lib.explain(p)).splitlines()[1].endswith(f"at {BUILTIN} in {kind}")
