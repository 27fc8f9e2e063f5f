# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch and pvpython without X: bin/hv-pvbatch and bin/hv-pvpython with no DISPLAY
render the "Hybrid Volume" representation through the EGL window and save a screenshot
that shows the volume; with a DISPLAY (the suite's pass under X) the same screenshots
through GLX, which the EGL ones must equal within 1/255 per channel (same Mesa
rasterizer; measured 0)."""
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

binary = os.environ["HYBRIDVOLUME_BINARY_DIR"]
here = os.path.dirname(os.path.abspath(__file__))
tmp = tempfile.mkdtemp(prefix="hv_pvheadless_")
failures = []


def check(ok, what):
    print(("OK   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def load(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[..., :3].astype(float)


def shot(program, window, *flags):
    """(image or None, the script's output) of bin/hv-<program> under `window` (egl or x)."""
    env = dict(os.environ)
    env["HYBRIDVOLUME_OPENGL_WINDOW"] = window
    if window == "egl":
        env.pop("DISPLAY", None)
    path = os.path.join(tmp, "%s_%s.png" % (program, window))
    p = subprocess.run([os.path.join(binary, "bin", "hv-" + program), *flags,
                        os.path.join(here, "paraview_headless_shot.py"), path],
                       capture_output=True, text=True, env=env, timeout=300)
    out = p.stdout + p.stderr
    errors = [l for l in out.splitlines() if "ERR|" in l or "FAIL" in l or "Traceback" in l]
    check(p.returncode == 0 and not errors and os.path.exists(path),
          "hv-%s %s(%s window): exit %d, no error lines %r" % (program, " ".join(flags) + " " if flags else "", window,
                                                              p.returncode, errors[:3]))
    return (load(path) if os.path.exists(path) else None), out


images = {}
for program in ("pvbatch", "pvpython"):
    # pvpython as ParaView's offscreen users run it (its views then ask ParaView for an
    # offscreen window, which is ours too).
    image, out = shot(program, "egl", *(["--force-offscreen-rendering"] if program == "pvpython" else []))
    images[program, "egl"] = image
    egl_window = "window: vtkHybridVolumeEGLRenderWindow" in out or "process window: vtkHybridVolumeEGLRenderWindow" in out
    check(egl_window, "hv-%s without DISPLAY renders through the EGL window (%s)" % (
        program, "; ".join(l for l in out.splitlines() if "window:" in l)))
    if image is not None:
        background = image[0, 0]
        lit = (np.abs(image - background).max(axis=2) > 12).mean()
        check(lit > 0.05, "hv-%s EGL screenshot shows the volume (%.0f%% of the pixels off the background)" % (
            program, 100 * lit))
    if os.environ.get("DISPLAY"):
        image_x, _ = shot(program, "x")
        if image is not None and image_x is not None:
            diff = np.abs(image - image_x).max()
            check(diff <= 1.0, "hv-%s: EGL vs GLX screenshot, max difference %.1f/255 (bound 1)" % (program, diff))
if images.get(("pvbatch", "egl")) is not None and images.get(("pvpython", "egl")) is not None:
    diff = np.abs(images["pvbatch", "egl"] - images["pvpython", "egl"]).max()
    check(diff <= 1.0, "pvbatch and pvpython EGL screenshots agree: max difference %.1f/255 (bound 1)" % diff)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
