"""The garbage collector during a run (`ControlLoop.run`): `collector_frozen`."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

# Young objects the collector lets pile up during a run before it looks (Python's
# default is 700): a cycle makes hundreds (the trace's rows, the solve), so at 700 it
# ran every cycle or two and its full passes over the growing trace followed; at
# this many the run is ~7 % faster (bench_viz, both ways), and what a viewer or a
# panel allocates beside it no longer sets off extra passes.
_YOUNG_OBJECTS = 20_000


@contextmanager
def collector_frozen() -> Iterator[None]:
    """The objects made before the run (the library, the models) out of the garbage
    collector's sight while it runs: its full collections then scan only what the run
    made (a full pass over a loaded library stops a cycle for ~40 ms); and the young
    generation allowed `_YOUNG_OBJECTS` (unless set higher). The freeze is left as it
    is when something else froze objects already (``gc.freeze`` is process-wide)."""
    threshold = gc.get_threshold()
    gc.set_threshold(max(threshold[0], _YOUNG_OBJECTS), *threshold[1:])
    try:
        if gc.get_freeze_count():
            yield
            return
        gc.freeze()
        try:
            yield
        finally:
            gc.unfreeze()
    finally:
        gc.set_threshold(*threshold)
