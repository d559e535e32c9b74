"""The prototype-based parameter model (DESIGN §3)."""

from .library import Library
from .parameter import Parameter
from .store import Changed, Definitions

__all__ = ["Changed", "Definitions", "Library", "Parameter"]
