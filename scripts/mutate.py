"""Mutation testing with mutmut 3.8.1 (`make mutate`; never part of `make test`).

    python scripts/mutate.py run [NAME...]     mutate, test; NAMEs (globs too) rerun just those
    python scripts/mutate.py summary [--survivors FILE]   score per package; survivors + diffs

What is mutated, the tests and the timeouts are in [tool.mutmut] of pyproject.toml;
the state (mutants, verdicts, stats) stays in mutants/ so a later run only tests
what changed, and `run NAME...` retests survivors against a newer suite.

Two things make the pass affordable on one core (mutmut's own selection, every test
that reaches the mutated function, costs ~20 h for the ~4,600 mutants: a function is
reached by ~60 tests, most of them simulations):

- Nearest tests only. Each function is tested by the tests that call it through the
  fewest other mutated functions, fastest first, within MUTATE_BUDGET seconds of test
  time (default 0.75; "inf" runs every test that reaches it). A survivor is therefore
  "not killed by its nearest tests"; `MUTATE_BUDGET=inf ... run NAME` checks it
  against all of them. mutants/mutmut-stats.json keeps the full selection.
- Unreached mutants are not run. A mutant whose statement the suite never executes
  (line coverage of the unmutated code, subprocesses included) cannot be killed; it
  is recorded as survived without running and listed as "never executed".
"""

from __future__ import annotations

import fnmatch
import json
import math
import os
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parent
MUTANTS = Path("mutants")
NEARNESS = MUTANTS / "mutmut-nearness.json"     # function -> test -> calls in between
UNREACHED = MUTANTS / "mutmut-unreached.json"   # mutants recorded survived without a run
BUDGETS = MUTANTS / "mutmut-budgets.json"       # mutant -> MUTATE_BUDGET of its last run
COVERAGE = MUTANTS / "coverage"
STATUSES = ("killed", "survived", "timeout", "suspicious", "no tests", "segfault",
            "not checked")


def _load(path: Path, default: object) -> object:
    try:
        return json.loads(path.read_text())
    except (FileNotFoundError, json.JSONDecodeError):
        return default


def _budget() -> float:
    return float(os.environ.get("MUTATE_BUDGET", "0.75"))


def narrowed(tests_by_function: dict[str, set[str]], nearness: dict[str, dict[str, int]],
             durations: dict[str, float], budget: float) -> dict[str, set[str]]:
    """Per function, its nearest tests (fastest first among equals) within `budget` s.

    The nearest test is always kept, whatever it costs, so no function loses its tests."""
    out: dict[str, set[str]] = defaultdict(set)
    for function, tests in tests_by_function.items():
        near = nearness.get(function, {})
        ordered = sorted(tests, key=lambda t: (near.get(t, math.inf), durations.get(t, 0.0), t))
        spent = 0.0
        for test in ordered:
            cost = durations.get(test, 0.0)
            if out[function] and spent + cost > budget:
                continue
            out[function].add(test)
            spent += cost
    return out


def _record_nearness(nearness: dict[str, dict[str, int]]) -> None:
    """Make mutmut's stats run also note how directly each test reaches each function."""
    import mutmut.mutation.trampoline as trampoline
    from mutmut.core import MutmutCallStack

    record = trampoline.record_trampoline_hit

    def record_with_nearness(name: str, caller: str | None = None) -> None:
        record(name, caller)
        current = os.environ.get("PYTEST_CURRENT_TEST")   # "tests/x.py::name (call)"
        if current:
            test = current.rsplit(" ", 1)[0]
            depth = MutmutCallStack.get()[1]   # mutated functions between test and here
            per_test = nearness.setdefault(name, {})
            if depth < per_test.get(test, math.inf):
                per_test[test] = depth

    trampoline.record_trampoline_hit = record_with_nearness


def _line_coverage(selection: list[str]) -> dict[str, tuple[set[int], set[int]] | None]:
    """(statements, executed) lines of each mutated file, from one run of the selection
    on the unmutated sources; subprocesses (the CLI tests) are measured too."""
    from mutmut.configuration import config

    COVERAGE.mkdir(parents=True, exist_ok=True)
    for old in COVERAGE.glob(".coverage*"):
        old.unlink()
    rc = COVERAGE / "coveragerc"
    sources = ",".join(str(p) for p in config().source_paths)   # only_mutate may name files
    rc.write_text(f"[run]\nparallel = True\ndata_file = {(COVERAGE / '.coverage').resolve()}\n"
                  f"source = {sources}\n")
    env = dict(os.environ, COVERAGE_PROCESS_START=str(rc.resolve()))
    env.pop("MUTANT_UNDER_TEST", None)
    cmd = [sys.executable, "-m", "coverage", "run", f"--rcfile={rc}", "-m", "pytest", "-q",
           "-p", "no:cacheprovider", *selection]
    print("line coverage of the unmutated code:", " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL)
    if proc.returncode != 0:
        raise SystemExit(f"the suite fails on the unmutated code (pytest exit {proc.returncode})")
    subprocess.run([sys.executable, "-m", "coverage", "combine", f"--rcfile={rc}", "-q"],
                   env=env, check=True)

    import coverage

    cov = coverage.Coverage(config_file=str(rc))
    cov.load()
    measured = set(cov.get_data().measured_files())
    out: dict[str, tuple[set[int], set[int]] | None] = {}
    for path in _mutated_files():
        if str(path.resolve()) not in measured:   # unknown: its mutants are all run
            out[str(path)] = None
            continue
        _, statements, _, missing, _ = cov.analysis2(str(path.resolve()))
        out[str(path)] = (set(statements), set(statements) - set(missing))
    if not any(out.values()):   # e.g. another checkout's workbench was imported
        raise SystemExit("line coverage measured none of the mutated files")
    return out


def _mutated_files() -> list[Path]:
    from mutmut.utils.file_utils import walk_mutatable_files

    return sorted(walk_mutatable_files())


def statement_spans(path: Path) -> dict[str, tuple[int, int]]:
    """Lines of the statement (a compound statement's header) each mutant of `path` changes.

    Replays mutmut's own enumeration (same visitor, same order, same names)."""
    import libcst as cst
    from libcst.metadata import MetadataWrapper, ParentNodeProvider, PositionProvider
    from mutmut.mutation import file_mutation as fm
    from mutmut.mutation.trampoline_templates import mangle_function_name
    from mutmut.utils.format_utils import get_mutant_name

    class Located(fm.MutationVisitor):
        METADATA_DEPENDENCIES = (*fm.MutationVisitor.METADATA_DEPENDENCIES, ParentNodeProvider)

        def __init__(self, *args: object) -> None:
            super().__init__(*args)
            self.spans: list[tuple[int, int]] = []

        def _create_mutations(self, node: cst.CSTNode) -> None:
            before = len(self.mutations)
            super()._create_mutations(node)
            if len(self.mutations) > before:
                self.spans += [self._span(node)] * (len(self.mutations) - before)

        def _span(self, node: cst.CSTNode) -> tuple[int, int]:
            while not isinstance(node, cst.SimpleStatementLine | cst.BaseCompoundStatement):
                parent = self.get_metadata(ParentNodeProvider, node, None)
                if parent is None:
                    break
                node = parent
            pos = self.get_metadata(PositionProvider, node)
            if isinstance(node, cst.BaseCompoundStatement) and node.body.body:
                first = self.get_metadata(PositionProvider, node.body.body[0])
                return pos.start.line, max(pos.start.line, first.start.line - 1)
            return pos.start.line, pos.end.line

    code = path.read_text()
    wrapper = MetadataWrapper(cst.parse_module(code))
    visitor = Located(fm.mutation_operators, fm.get_ignored_lines(str(path), code, wrapper))
    wrapper.visit(visitor)

    owner: dict[int, str | None] = {}   # top-level function node -> its class, as mutmut names
    for stmt in wrapper.module.body:
        if isinstance(stmt, cst.FunctionDef):
            owner[id(stmt)] = None
        elif isinstance(stmt, cst.ClassDef) and isinstance(stmt.body, cst.IndentedBlock):
            for method in stmt.body.body:
                if isinstance(method, cst.FunctionDef):
                    owner[id(method)] = stmt.name.value
    numbered: Counter[int] = Counter()
    out = {}
    for mutation, span in zip(visitor.mutations, visitor.spans, strict=True):
        function = mutation.contained_by_top_level_function
        if function is None or id(function) not in owner:
            continue
        numbered[id(function)] += 1
        mangled = mangle_function_name(name=function.name.value, class_name=owner[id(function)])
        name = get_mutant_name(path, f"{mangled}__mutmut_{numbered[id(function)]}")
        out[name] = span
    return out


def _mark_unreached(selection: list[str], tests_by_function: dict[str, set[str]]) -> None:
    """Record as survived, without a run, the unchecked mutants the suite never executes.

    Mutants of functions no test calls are left to mutmut, which says "no tests"."""
    from mutmut.mutation.data import SourceFileMutationData
    from mutmut.utils.format_utils import mangled_name_from_mutant_name

    pending = {}
    for path in _mutated_files():
        data = SourceFileMutationData(path=path)
        data.load()
        if any(code is None for code in data.exit_code_by_key.values()):
            pending[path] = data
    if not pending:
        return
    lines = _line_coverage(selection)
    unreached = set(_load(UNREACHED, []))
    for path, data in pending.items():
        measured = lines[str(path)]
        if measured is None:
            continue
        statements, executed = measured
        spans = statement_spans(path)
        if set(spans) != set(data.exit_code_by_key):
            print(f"    {path}: cannot locate its mutants (mutmut changed?); all are run")
            continue
        for name, (first, last) in spans.items():
            span = statements & set(range(first, last + 1))
            tested = tests_by_function.get(mangled_name_from_mutant_name(name))
            if data.exit_code_by_key[name] is None and tested and span and not span & executed:
                data.exit_code_by_key[name] = 0
                unreached.add(name)
        data.save()
    UNREACHED.write_text(json.dumps(sorted(unreached), indent=1))
    print(f"    {len(unreached)} mutants in statements the suite never executes: "
          "recorded survived without a run", flush=True)


def _note_budget(names: list[str]) -> None:
    """Remember the budget of each mutant this run tests (the summary says what ran)."""
    from mutmut.mutation.data import SourceFileMutationData

    budgets = _load(BUDGETS, {})
    for path in _mutated_files():
        data = SourceFileMutationData(path=path)
        data.load()
        for name, code in data.exit_code_by_key.items():
            if any(fnmatch.fnmatch(name, n) for n in names) if names else code is None:
                budgets[name] = _budget()
    BUDGETS.write_text(json.dumps(budgets, indent=0))


def run(names: list[str]) -> None:
    sys.path.insert(0, str(SCRIPTS))   # pytest_add_cli_args loads -p mutmut_workbench
    import mutmut.__main__ as mm
    from mutmut.configuration import config
    from mutmut.state import state

    nearness: dict[str, dict[str, int]] = _load(NEARNESS, {})  # type: ignore[assignment]
    _record_nearness(nearness)

    collect_stats = mm.run_stats_collection

    def run_stats_collection(runner: object, tests: object = None) -> None:
        collect_stats(runner, tests)
        NEARNESS.write_text(json.dumps(nearness))

    collect_or_load = mm.collect_or_load_stats

    def collect_or_load_stats(runner: object, **kwargs: object) -> None:
        collect_or_load(runner, **kwargs)
        if names:   # a rerun of named mutants: forget they were never executed
            unreached = set(_load(UNREACHED, []))
            kept = (u for u in unreached if not any(fnmatch.fnmatch(u, n) for n in names))
            UNREACHED.write_text(json.dumps(sorted(kept), indent=1))
        elif os.environ.get("MUTATE_SKIP_UNREACHED", "1") == "1":
            _mark_unreached(config().pytest_add_cli_args_test_selection,
                            state().tests_by_mangled_function_name)
        _note_budget(names)
        st = state()
        before = sum(map(len, st.tests_by_mangled_function_name.values()))
        st.tests_by_mangled_function_name = narrowed(
            st.tests_by_mangled_function_name, nearness, st.duration_by_test, _budget())
        after = sum(map(len, st.tests_by_mangled_function_name.values()))
        print(f"    nearest tests within {_budget()} s per function: {after} of {before} "
              "function-test pairs", flush=True)

    mm.run_stats_collection = run_stats_collection
    mm.collect_or_load_stats = collect_or_load_stats
    children = os.environ.get("MUTATE_CHILDREN", "1")
    mm.cli.main(args=["run", "--max-children", children, *names], standalone_mode=False)


def summary(survivors: Path | None) -> None:
    from mutmut.mutation.data import SourceFileMutationData
    from mutmut.mutation.diff_apply import get_diff_for_mutant
    from mutmut.stats import status_by_exit_code
    from mutmut.utils.format_utils import mangled_name_from_mutant_name

    unreached = set(_load(UNREACHED, []))
    stats = _load(MUTANTS / "mutmut-stats.json", {})
    full = {f: set(t) for f, t in stats.get("tests_by_mangled_function_name", {}).items()}
    tested = {f for f, t in full.items() if t}
    durations, nearness = stats.get("duration_by_test", {}), _load(NEARNESS, {})
    budgets = _load(BUDGETS, {})
    selections: dict[float, dict[str, set[str]]] = {}

    def unrun(name: str) -> int:
        """How many tests reaching the mutant's function its last run left out."""
        budget = budgets.get(name, math.inf)
        if budget not in selections:
            selections[budget] = narrowed(full, nearness, durations, budget)
        function = mangled_name_from_mutant_name(name)
        return len(full.get(function, set()) - selections[budget].get(function, set()))

    notes: dict[str, str] = {}
    counts: dict[str, Counter[str]] = defaultdict(Counter)
    left: dict[str, dict[Path, list[str]]] = defaultdict(lambda: defaultdict(list))
    for path in _mutated_files():
        data = SourceFileMutationData(path=path)
        data.load()
        package = "/".join(path.parts[:2])
        for name, code in sorted(data.exit_code_by_key.items()):
            status = status_by_exit_code[code]
            if name in unreached and mangled_name_from_mutant_name(name) not in tested:
                status = "no tests"   # recorded survived by an older scripts/mutate.py
            counts[package][status] += 1
            if status == "survived" and name in unreached:
                counts[package]["never executed"] += 1
                notes[name] = "never executed"
            elif status == "survived" and (n := unrun(name)):
                counts[package]["nearest tests only"] += 1
                notes[name] = f"nearest tests only: {n} more reach it"
            elif status == "survived":
                notes[name] = "every test reaching it ran"
            if status != "killed":
                left[status][path].append(name)
    used = ", ".join(f"{b:g} s" for b in sorted(set(budgets.values()))) or "?"
    print(f"\nmutation score per package (nearest tests within {used} per function)")
    total: Counter[str] = Counter()
    for package in sorted(counts):
        c = counts[package]
        total.update(c)
        _print_row(package, c)
    _print_row("all", total)
    if survivors is None:
        return
    with survivors.open("w") as out:
        out.write("# mutants not killed, by status and file (`mutmut show NAME` for one diff)\n")
        out.write("# [never executed]: the suite never runs the mutated statement\n")
        out.write("# [nearest tests only: N more reach it]: N slower/farther tests were not run\n")
        out.write("# [every test reaching it ran]: no test outside notebooks/lab kills it\n")
        for status in STATUSES[1:]:
            for path, mutant_names in sorted(left[status].items()):
                out.write(f"\n## {status}: {path} ({len(mutant_names)})\n")
                for name in mutant_names:
                    mark = f" [{notes[name]}]" if name in notes else ""
                    out.write(f"\n{name}{mark}\n")
                    out.write(get_diff_for_mutant(name, path=path) + "\n")
    print(f"survivors and their diffs: {survivors}")


def _print_row(package: str, c: Counter[str]) -> None:
    n = sum(c[s] for s in STATUSES)
    score = c["killed"] / n if n else 0.0
    rest = ", ".join(f"{s} {c[s]}" for s in STATUSES[2:] if c[s])
    print(f"  {package:24} killed {c['killed']:4} / {n:4} ({score:6.1%}), survived "
          f"{c['survived']:4} (never executed {c['never executed']}, nearest tests only "
          f"{c['nearest tests only']}){', ' + rest if rest else ''}")


def main(argv: list[str]) -> None:
    if argv[:1] == ["run"]:
        run(argv[1:])
    elif argv[:1] == ["summary"]:
        to = argv[argv.index("--survivors") + 1] if "--survivors" in argv else None
        summary(Path(to) if to else None)
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
