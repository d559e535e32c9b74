"""The component library: monitors and scripts that skills are composed of.

The paper's ``component_library.*`` modules (Listing 1) are aliases of
``workbench.components.*`` (see `workbench.instantiate`).
"""

from .base import Component, Monitor, Script, problem

__all__ = ["Component", "Monitor", "Script", "problem"]
