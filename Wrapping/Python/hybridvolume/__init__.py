# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""HybridVolume: hybrid brick raycasting of mixed-cell unstructured grids.

The wrapped VTK classes of the HybridVolume modules are importable from this
package (``from hybridvolume import vtkHybridVolumeScene``), next to small helpers.
"""

# The render window without X first (built where VTK has none of its own): importing
# it selects the EGL window when there is no DISPLAY (or HYBRIDVOLUME_OPENGL_WINDOW=egl),
# before any window is made.
try:
    from .HybridVolumeRenderingEGL import *  # noqa: F401,F403
except ImportError:  # this VTK renders without X by itself
    pass
from .HybridVolumeFilters import *  # noqa: F401,F403
from .HybridVolumeRendering import *  # noqa: F401,F403
# The OpenGL implementation: importing it registers vtkOpenGLHybridVolumeMapper as
# the object-factory override, so vtkHybridVolumeMapper() renders.
from .HybridVolumeRenderingOpenGL2 import *  # noqa: F401,F403

__version__ = "0.1.0"


def wrapped_classes():
    """Names of every wrapped VTK class the package provides."""
    import importlib

    names = []
    for name in ("HybridVolumeFilters", "HybridVolumeRendering", "HybridVolumeRenderingOpenGL2",
                 "HybridVolumeRenderingEGL"):
        try:
            module = importlib.import_module("." + name, __name__)
        except ImportError:  # RenderingEGL: not built where VTK renders without X itself
            continue
        names.extend(n for n in dir(module) if n.startswith("vtk"))
    return sorted(names)


from .errors import UserError  # noqa: E402,F401
from .io import read_mesh  # noqa: E402,F401
from .scene import load_scene, parse_brush, render_array  # noqa: E402,F401
