"""The live 3D viewer (meshcat on 127.0.0.1) and self-contained HTML of a scene.

Imported lazily: a session records its runs (`workbench.viz.recording`)
without importing meshcat, which only the viewer and the replay need.
"""

from __future__ import annotations

import importlib
import warnings
from typing import Any

# meshcat 0.3.2 imports pyzmq's deprecated ioloop shim: not the user's concern
warnings.filterwarnings("ignore", message="zmq.eventloop.ioloop is deprecated",
                        category=DeprecationWarning)

_EXPORTS = {"MeshcatServer": "server", "shared_server": "server", "Publisher": "publisher",
            "Viewer": "viewer", "external_urls": "static", "static_html": "static",
            "write_static_html": "static", "Recording": "recording"}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{module}"), name)
