"""From parameters to runtime objects (paper, section III.C; DESIGN §1, §4).

A parameter's ``meta.implementation`` lists how it can be instantiated; the
workbench uses the ``python`` entry: the class ``class`` in module ``module``.
One rule for every builder (skills, chains, tasks' controllers, monitors,
scripts): a derived prototype's ``<member id="implementation">`` appends to
the list it inherits, so the **last** ``python`` entry -- the most derived
one -- is used (`python_implementation`).

Only classes in allowed packages may be named — the packages of the
component library, `ALLOWED_PACKAGES` (the paper's ``component_library.*`` is
an alias of ``workbench.components.*``, `ALIASES`), and packages a user allows
explicitly with `allow_package` (undone with `disallow_package`, or for a
block with `allowing_package`); `allowed_packages()` lists them all. Anything
else (``os``, ``subprocess``, the workbench's viewer or command line, a user
module not allowed, a relative import) is refused with a `WorkbenchError` at
the implementation's file:line, before anything is imported; and the class
must be defined in an allowed package, not merely imported into one (a
component module's ``Path`` is pathlib's).

A parameter naming a file to write (a log script's ``file``) goes through
`output_path`: from a DSL file only a file below the working folder.

A skill's spec (`workbench.spec`) records each class as an `Implementation`
(module and class names, checked here): a worker process that receives the
spec imports the class from it.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .errors import WorkbenchError
from .model import Parameter
from .model.inheritance import decisive

ALLOWED_PACKAGES: tuple[str, ...] = (
    "workbench.components", "workbench.control", "workbench.coordination",
    "workbench.kinematics")
"""Where implementations may come from without `allow_package`: monitors and scripts,
tasks and controllers, skills and statecharts, chains. Not the rest of the workbench
(its viewer opens a socket, its command line writes files)."""
ALIASES: dict[str, str] = {"component_library": "workbench.components"}
"""Module names of the paper (Listing 1), mapped onto ours."""
_ALLOWED: set[str] = set(ALLOWED_PACKAGES)


def allow_package(name: str) -> None:
    """Allow implementations from package `name` (and its sub-modules).

    >>> wb.instantiate.allow_package("my_company.monitors")   # doctest: +SKIP
    """
    _check_name(name)
    _ALLOWED.add(name)


def disallow_package(name: str) -> None:
    """Refuse implementations from package `name` again (allowed with `allow_package`).

    The component library (`ALLOWED_PACKAGES`, or ``workbench`` holding them)
    cannot be disallowed; a package not allowed is left as it is.
    """
    _check_name(name)
    if any(_within(p, name) or _within(name, p) for p in ALLOWED_PACKAGES):
        raise WorkbenchError(f"the component library '{name}' cannot be disallowed")
    _ALLOWED.discard(name)


@contextmanager
def allowing_package(name: str) -> Iterator[None]:
    """Allow package `name` inside a ``with`` block only; a package allowed
    before the block stays allowed after it.

    >>> with wb.instantiate.allowing_package("my_company.monitors"):   # doctest: +SKIP
    ...     session.run("my_skill")
    """
    _check_name(name)
    already = name in _ALLOWED
    _ALLOWED.add(name)
    try:
        yield
    finally:
        if not already:
            _ALLOWED.discard(name)


def _is_dotted_name(name: object) -> bool:
    """``a.b.c`` of identifiers: no relative import (``.os``), no path, no empty part."""
    return isinstance(name, str) and bool(name) and all(
        part.isidentifier() for part in name.split("."))


def _check_name(name: str) -> None:
    if not _is_dotted_name(name):
        raise WorkbenchError(f"'{name}' is not a package name")


def allowed_packages() -> list[str]:
    """The packages implementations may come from now: `ALLOWED_PACKAGES`, those
    allowed with `allow_package`, and the aliases of `ALIASES`."""
    return sorted(_ALLOWED | set(ALIASES))


def module_name(module: str) -> str:
    """The module actually imported for an implementation's `module` (aliases applied)."""
    head, _, rest = module.partition(".")
    if head in ALIASES:
        return ALIASES[head] + ("." + rest if rest else "")
    return module


def _within(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def _is_allowed(module: str) -> bool:
    return any(_within(module, p) for p in _ALLOWED)


def python_implementation(param: Parameter) -> tuple[str, str, str | None] | None:
    """(module, class, file:line) of the parameter's Python implementation, or None.

    A derived prototype's ``<member id="implementation">`` appends to the list it
    inherits, so the last ``python`` entry — the most derived one — is used.
    """
    impl = param.meta["implementation"]
    for item in reversed(list(impl)):
        if item.prototype == "python" or ("module" in item and "class" in item):
            module = item["module"].value
            cls = item["class"].value
            where = item["module"].where or item.where
            if not module or not cls:
                raise WorkbenchError(f"{param.path}: python implementation needs a module and "
                                     "a class", item.where)
            return module, cls, where
    return None


@dataclass(frozen=True)
class Implementation:
    """A checked Python implementation: the module to import and the class in it."""

    module: str
    """The module imported (aliases applied)."""
    name: str
    where: str | None = None

    def load(self) -> type:
        """The class (the module is imported if it is not yet)."""
        return getattr(importlib.import_module(self.module), self.name)


def implementation_class(param: Parameter) -> type | None:
    """The class a parameter names, imported only if its package is allowed."""
    found = implementation(param)
    return None if found is None else found.load()


def implementation(param: Parameter) -> Implementation | None:
    """The parameter's Python implementation, checked: allowed, importable, a class.

    None when the parameter has no ``python`` entry.
    """
    found = python_implementation(param)
    if found is None:
        return None
    module, cls, where = found
    if not _is_dotted_name(module):
        raise WorkbenchError(f"implementation module '{module}' of {param.path} is not a "
                             "module name (names with dots between them, no relative import)",
                             where)
    if not (isinstance(cls, str) and cls.isidentifier() and not cls.startswith("_")):
        raise WorkbenchError(f"implementation class '{cls}' of {param.path} is not a class "
                             "name (one name, not starting with '_')", where)
    real = module_name(module)
    if not _is_allowed(real):
        raise WorkbenchError(
            f"implementation '{module}.{cls}' of {param.path} is outside the allowed packages "
            f"({', '.join(allowed_packages())}); allow it with "
            f"workbench.instantiate.allow_package('{module.split('.')[0]}')", where)
    try:
        mod = importlib.import_module(real)
    except ImportError as err:
        raise WorkbenchError(f"implementation module '{module}' of {param.path} cannot be "
                             f"imported: {err}", where) from None
    klass = getattr(mod, cls, None)
    if not isinstance(klass, type):
        raise WorkbenchError(f"module '{module}' has no class '{cls}' (for {param.path})",
                             where)
    if not _is_allowed(klass.__module__):
        # imported into an allowed module from elsewhere: the class is not the library's
        raise WorkbenchError(
            f"implementation '{module}.{cls}' of {param.path} is {klass.__module__}."
            f"{klass.__qualname__}, outside the allowed packages "
            f"({', '.join(allowed_packages())})", where)
    return Implementation(real, cls, where)


def natives(param: Parameter) -> dict[str, Any]:
    """A dictionary parameter's data as constructor arguments (Python natives)."""
    return {child.id: child.value for child in param if child.id is not None}


def instantiate(param: Parameter, **context: Any) -> Any:
    """Build the object a parameter describes, from the parameter alone
    (``instantiate(lib["force_controller"])``).

    A class that reads its parameter itself defines ``from_parameter(param,
    **context)`` (controllers do); any other gets the parameter's data as
    native keyword arguments. Constructor errors are reported at the
    parameter's file:line. Inside a skill, objects are built from the skill's
    spec instead (`workbench.spec`), where each is checked against its skill.
    """
    klass = implementation_class(param)
    if klass is None:
        raise WorkbenchError(f"{param.path} ({param.prototype}) has no python implementation",
                             param.where)
    factory = getattr(klass, "from_parameter", None)
    try:
        if factory is not None:
            return factory(param, **context)
        return klass(**natives(param), **context)
    except WorkbenchError as err:
        if err.where is None:
            raise WorkbenchError(err.message, param.where) from None
        raise
    except (TypeError, ValueError) as err:
        raise WorkbenchError(f"{param.path}: {klass.__name__}: {err}", param.where) from None


def output_path(param: Parameter) -> Path | None:
    """The file a parameter names for the workbench to write (a log script's ``file``),
    checked; None when it is undefined.

    A value set from Python is the user's own choice and may name any path. A
    value from a DSL file (a file may come from anyone) must name a file below the
    working folder, links followed (``..``, an absolute path elsewhere or a link
    out of it are refused at the line that set it).
    """
    value = param.value
    if value is None:
        return None
    stated = decisive(param.resolved().layers())
    path = Path(str(value))
    if stated is not None and stated.from_python:
        return path
    where = stated.where if stated is not None else param.where
    folder = Path.cwd().resolve()
    if not (folder / path).resolve().is_relative_to(folder):  # '..', absolute, a link out
        raise WorkbenchError(
            f"{param.path}: '{value}' is outside the working folder: a file a DSL file names "
            "is written below the working folder only; set another path from Python", where)
    return folder / path
