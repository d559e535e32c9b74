"""The package's structure (issue: one model, one build, one world).

Three rules a maintainer relies on, checked on the source with `ast`:

- no import circles inside ``workbench/``: every import counts, type-only ones
  (``if TYPE_CHECKING:``) and imports inside functions included; importing
  ``a.b.c`` also imports the packages ``a.b`` it lies in (except packages that
  hold the importing module itself, which are already being imported);
- no module over 450 lines;
- no module reads another module's private names: ``obj._x`` is allowed only
  where ``_x`` is defined in the same module (an attribute, method or slot of
  one of its classes, or a module global), ``from m import _x`` never across
  modules.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "workbench"
MAX_LINES = 450


def _modules() -> dict[str, Path]:
    out: dict[str, Path] = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _absolute(module: str, level: int, name: str | None) -> str:
    """The absolute module named by a (possibly relative) import in `module`."""
    if level == 0:
        return name or ""
    base = module.split(".") if _is_package(module) else module.split(".")[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([name] if name else []))


def _targets(module: str, tree: ast.AST) -> set[str]:
    """Modules of ``workbench`` that `module` imports, with the packages they lie in."""
    found: set[str] = set()
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = _absolute(module, node.level, node.module)
            names = [base] + [f"{base}.{a.name}" for a in node.names]
        for name in names:
            if name in MODULES:
                found.add(name)
    own = module.split(".")
    out: set[str] = set()
    for name in found:
        parts = name.split(".")
        for i in range(2, len(parts) + 1):  # the target and the packages it lies in
            pkg = ".".join(parts[:i])
            if pkg in MODULES and own[:i] != parts[:i]:
                out.add(pkg)
    out.discard(module)
    return out


def _graph() -> dict[str, set[str]]:
    return {m: _targets(m, ast.parse(p.read_text())) for m, p in MODULES.items()}


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                return stack[stack.index(t):] + [t]
            if t not in state:
                found = visit(t)
                if found:
                    return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state:
            found = visit(m)
            if found:
                return found
    return None


def test_the_import_graph_has_no_circles() -> None:
    cycle = _cycle(_graph())
    assert cycle is None, "import circle: " + " → ".join(cycle or [])


def test_the_circle_finder_finds_a_circle() -> None:
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_module_is_over_450_lines(module: str) -> None:
    lines = len(MODULES[module].read_text().splitlines())
    assert lines <= MAX_LINES, f"{MODULES[module]} has {lines} lines"


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def _defined(tree: ast.AST) -> set[str]:
    """Private names a module defines: globals, methods, attributes set on an object,
    slots and names given to ``object.__setattr__``/``setattr``."""
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            out.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            out.add(node.id)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            out.add(node.attr)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out.add(node.target.id)
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            out.add(node.value)  # __slots__ entries, setattr names
    return {n for n in out if _private(n)}


def _violations() -> list[str]:
    trees = {m: ast.parse(p.read_text()) for m, p in MODULES.items()}
    defined = {m: _defined(t) for m, t in trees.items()}
    anywhere = set().union(*defined.values())
    out: list[str] = []
    for m, tree in trees.items():
        where = MODULES[m].relative_to(PACKAGE.parent)
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                base = _absolute(m, node.level, node.module)
                if base in MODULES and base != m:
                    for a in node.names:
                        if _private(a.name):
                            out.append(f"{where}:{node.lineno}: imports {base}.{a.name}")
            elif isinstance(node, ast.Attribute) and _private(node.attr):
                owner = node.value
                if isinstance(owner, ast.Name) and owner.id in ("self", "cls"):
                    continue
                if isinstance(owner, ast.Call) and isinstance(owner.func, ast.Name) \
                        and owner.func.id == "super":
                    continue
                if node.attr in defined[m] or node.attr not in anywhere:
                    continue  # its own, or a third-party name (sys._getframe)
                out.append(f"{where}:{node.lineno}: reads {ast.unparse(node)}")
    return out


def test_no_module_reads_another_modules_private_names() -> None:
    found = _violations()
    assert not found, "\n".join(found)
