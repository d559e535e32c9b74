"""Sweeps: a skill run many times under drawn parameters and body displacements,
on a local process pool or a dask.distributed cluster (`wb.sweep`).

- `draws.py`: grids, distributions (`Normal`, `Uniform`, `Choice`) and what each
  run is given, from the seed alone;
- `runner.py`: one run in a worker (the library rebuilt once per worker);
- `table.py`: the table (one row a run), its `Summary`, the `SweepResult`;
- `plots.py`: `SweepResult.plot`;
- `sweep.py`: `sweep` itself: checks, draws, executes, collects.

The package is ``workbench.sweeps`` (plural) so that ``wb.sweep`` stays the function:
importing a package ``workbench.sweep`` would bind the module over it. The table's
names are imported when first asked for: a worker importing `runner` does not pay
for pandas.
"""

from __future__ import annotations

from typing import Any

from .draws import Choice, Normal, Uniform
from .sweep import sweep  # after the submodule binds its name here: the function wins

__all__ = ["Choice", "Normal", "Summary", "SweepResult", "Uniform", "sweep", "wilson"]


def __getattr__(name: str) -> Any:
    if name in ("Summary", "SweepResult", "wilson"):
        from . import table
        return getattr(table, name)
    raise AttributeError(f"module 'workbench.sweeps' has no attribute '{name}'")
