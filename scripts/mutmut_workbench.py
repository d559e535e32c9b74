"""pytest plugin loaded only by `make mutate` (scripts/mutate.py puts scripts/ on sys.path).

mutmut wraps every mutated function in a trampoline that lives in mutmut's own
package. The package names the first frame outside its own API as the user's place
(`workbench.caller._API`; `workbench.model.library._NOT_USER` before it), so without
this plugin an error's place would be mutmut's trampoline, not the test's line, and
the place assertions would fail on the unmutated code. The plugin also refuses to
run when `workbench` is imported from anywhere but mutmut's `mutants/` copy (e.g. an
editable install of another checkout).
"""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

# (module, tuple of file names or prefixes whose frames are not the user's)
_SKIPPED_FRAMES = (("workbench.caller", "_API"), ("workbench.model.library", "_NOT_USER"))


def pytest_configure(config: pytest.Config) -> None:
    import mutmut.mutation.trampoline as trampoline

    import workbench

    package = Path(workbench.__file__).resolve().parent
    if package.parent.name != "mutants":
        raise pytest.UsageError(f"mutation run imports workbench from {package}, not mutants/")
    patched = False
    for module_name, attr in _SKIPPED_FRAMES:
        try:
            module = importlib.import_module(module_name)
        except ImportError:
            continue
        skipped = getattr(module, attr, None)
        if isinstance(skipped, tuple):
            if trampoline.__file__ not in skipped:
                setattr(module, attr, (*skipped, trampoline.__file__))
            patched = True
    if not patched:
        raise pytest.UsageError("no list of API frames to extend (workbench.caller._API?): "
                                "update scripts/mutmut_workbench.py")
