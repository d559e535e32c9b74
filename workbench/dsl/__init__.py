"""The XML DSL: hardened reading with file:line, minimal writing back."""

from .reader import read_bytes, read_file
from .writer import library_to_xml, node_to_xml

__all__ = ["read_file", "read_bytes", "node_to_xml", "library_to_xml"]
