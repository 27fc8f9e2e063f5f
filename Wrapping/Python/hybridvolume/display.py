# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""One X display connection per process, opened with retries, for every render
window the package makes.

Why: on a shared Xvfb a few new connections in a hundred are refused, and VTK's X
window aborts the process when its own XOpenDisplay fails (it opens one per window).
Opening the display once, retrying, and handing it to each window (SetDisplayId)
removes both the abort and the per-window connections.
"""

import ctypes
import ctypes.util
import os
import time

_display = None


def shared_display():
    """The process's X display as VTK's pointer string, or None without X."""
    global _display
    if _display is None and os.environ.get("DISPLAY"):
        name = ctypes.util.find_library("X11") or "libX11.so.6"
        try:
            x11 = ctypes.CDLL(name)
        except OSError:
            return None
        x11.XOpenDisplay.restype = ctypes.c_void_p
        x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
        for _ in range(50):
            d = x11.XOpenDisplay(None)
            if d:
                _display = "_%016x_p_void" % d
                break
            time.sleep(0.1)
    return _display


def new_render_window(width, height):
    """An off-screen vtkRenderWindow on the shared display."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

    window = vtkRenderWindow()
    d = shared_display()
    if d:
        window.SetDisplayId(d)
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    return window
