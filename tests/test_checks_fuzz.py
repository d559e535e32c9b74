"""The warnings of `workbench check` on fuzzed skill files: a mutated file that loads
and passes the strict check gets its warnings (or a WorkbenchError at a file:line),
never another exception, never a hang.

The mutants are those of the fuzz tests (`tests.helpers.fuzz`), of the shipped
skill files and the paper's listings: statecharts with transitions deleted or
moved, monitors without events, tasks duplicated, values of the wrong type.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import workbench as wb
from tests.helpers.fuzz import Source, mutant, sources, time_bound, unload, unplaced
from workbench.checks import CODES, static_problems, warnings
from workbench.model.validate import check_references

SOURCES = sources()
CASES = 600  # about a sixth load and pass the strict check: their warnings are read
SECONDS_PER_CASE = 5.0  # far beyond a case's time (~0.05 s): only a hang trips it


@pytest.fixture(scope="module")
def bases() -> dict[Path, wb.Library]:
    return {}


@settings(max_examples=CASES, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_a_mutated_file_that_loads_gets_its_warnings_or_an_error_at_a_file_line(
        data: st.DataObject, bases: dict[Path, wb.Library],
        tmp_path_factory: pytest.TempPathFactory) -> None:
    source: Source = data.draw(st.sampled_from(SOURCES), label="source")
    lib = bases.get(source.path)
    if lib is None:
        lib = bases[source.path] = wb.load(*source.needs, core=False)
    raw, done = data.draw(mutant(source), label="mutant")
    path = tmp_path_factory.getbasetemp() / "checks_fuzz" / source.path.name
    path.parent.mkdir(exist_ok=True)
    path.write_bytes(raw)
    before = set(lib.ids())
    try:
        lib.load(path)
    except wb.WorkbenchError:
        return  # refused: the fuzz tests check how
    new = [k for k in lib.ids() if k not in before]
    try:
        if check_references(lib, new) or static_problems(lib, new):
            return  # errors: `workbench check` stops before the warnings
        with time_bound(SECONDS_PER_CASE):
            try:
                found = warnings(lib, new)
            except wb.WorkbenchError as err:
                assert not unplaced(err), (done, unplaced(err))
                return
        for w in found:
            assert w.code in CODES and w.message, (done, str(w))
            assert w.where is None or ":" in w.where, (done, str(w))
    finally:
        unload(lib, path, new)
