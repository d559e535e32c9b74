"""The live 3D viewer (meshcat on 127.0.0.1) and self-contained HTML of a scene."""

import warnings

with warnings.catch_warnings():  # meshcat 0.3.2 imports pyzmq's deprecated ioloop shim
    warnings.simplefilter("ignore", DeprecationWarning)
    import meshcat  # noqa: F401

from workbench.viz.publisher import Publisher  # noqa: E402
from workbench.viz.server import MeshcatServer, shared_server  # noqa: E402
from workbench.viz.static import external_urls, static_html, write_static_html  # noqa: E402
from workbench.viz.viewer import Viewer  # noqa: E402

__all__ = ["MeshcatServer", "Publisher", "Viewer", "external_urls", "shared_server",
           "static_html", "write_static_html"]
