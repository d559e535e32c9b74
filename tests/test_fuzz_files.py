"""Fuzzed files: a mutated skill file loads (and resolves) or is refused with a
WorkbenchError at a file:line, never another exception, never a hang, and a
refused load leaves the library exactly as it was (issue 14, part 2).

Each case takes a valid file (every shipped skill file, the paper's listings),
mutates it (see `tests.helpers.fuzz`) and loads it into a library that already
holds the files it needs. Reproducible: derandomized, no example database.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import workbench as wb
from tests.helpers.fuzz import Source, mutant, sources, time_bound, unload, unplaced
from workbench.model.validate import check_references

SOURCES = sources()
CASES = 3_000  # with the edits' 2,000: 5,000 (issue 14)
SECONDS_PER_CASE = 5.0  # far beyond the slowest case seen (~0.1 s): only a hang trips it


class _Base:
    """The library a source's mutants load into, and what it read before any case."""

    def __init__(self, source: Source) -> None:
        self.lib = wb.load(*source.needs, core=False)
        self.ids = self.lib.ids()
        self.text = self.lib.export()


@pytest.fixture(scope="module")
def bases() -> dict[Path, _Base]:
    return {}


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


def _load_mutant(base: _Base, path: Path, data: bytes, done: list[str]) -> str:
    """Load one mutant into `base`; asserts the contract; 'loaded' or 'refused'."""
    lib = base.lib
    path.write_bytes(data)
    try:
        lib.load(path)
    except wb.WorkbenchError as err:
        assert not unplaced(err), (done, unplaced(err))
        assert lib.ids() == base.ids, done
        assert lib.export() == base.text, done
        return "refused"
    new = [k for k in lib.ids() if k not in base.ids]
    try:
        # what the mutant defines, resolved as `lib.check()` does (the rest was checked
        # when the base was loaded; resolving all of it again per case is 10x slower)
        problems = check_references(lib, new)
        assert all(not unplaced(p) for p in problems), (done, problems)
        for k in new:  # what a user reads next
            try:
                lib[k].value  # noqa: B018
            except wb.WorkbenchError as err:
                assert not unplaced(err), (done, str(err))
        lib.export(new)  # what loaded can be written back
    finally:
        unload(lib, path, new)
    return "loaded"


@settings(max_examples=CASES, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_a_mutated_skill_file_loads_or_is_refused_at_a_file_line_leaving_the_library_as_it_was(
        data: st.DataObject, bases: dict[Path, _Base], folder: Path) -> None:
    source = data.draw(st.sampled_from(SOURCES), label="source")
    base = bases.get(source.path)
    if base is None:
        base = bases[source.path] = _Base(source)
    mutated, done = data.draw(mutant(source), label="mutant")
    with time_bound(SECONDS_PER_CASE):
        _load_mutant(base, folder / source.path.name, mutated, done)
