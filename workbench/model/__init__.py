"""The prototype-based parameter model (DESIGN §3)."""

from .library import Library
from .parameter import Parameter
from .store import Changed, Definitions
from .walk import children_of, walk

__all__ = ["Changed", "Definitions", "Library", "Parameter", "children_of", "walk"]
