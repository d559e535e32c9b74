"""Index helpers shared by the kinematics, the control stack and the drivers."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def contiguous(index: Sequence[int] | np.ndarray) -> slice | np.ndarray:
    """`index` as a slice when its entries are consecutive and ascending, else as an
    integer array.

    Indexing a numpy array with a slice gives a view and is cheaper than fancy
    indexing, which copies; both select the same entries, so callers use the
    result as they would the indices. An empty index stays an (empty) array.
    """
    array = np.asarray(index, dtype=int).reshape(-1)
    n = len(array)
    if n and (np.diff(array) == 1).all():
        return slice(int(array[0]), int(array[0]) + n)
    return array
