"""The prototype-based parameter model (DESIGN §3)."""

from .library import Library
from .parameter import Parameter

__all__ = ["Library", "Parameter"]
