# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Renders the built-in demo scene exactly as `./hv demo` does (same command line,
OpenGL hybrid mapper) and checks the images: expected size, not empty, plausible
content, and close to the CPU reference renderer's image of the same scene."""

import os
import struct
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

from hvtest import check, finish

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
out = os.path.join(os.environ["HYBRIDVOLUME_BINARY_DIR"], "Testing", "demo")
os.makedirs(out, exist_ok=True)
png, exr, stats = (os.path.join(out, n) for n in ("demo.png", "demo.exr", "demo_stats.json"))
cmd = [sys.executable, "-m", "hybridvolume", "render", os.environ["HYBRIDVOLUME_DEMO_MESH"],
       "--array", "Temperature", "--tf", os.path.join(src, "Testing/Data/demo_tf.json"),
       "--camera", os.path.join(src, "Testing/Data/demo_camera.json"),
       "-o", png, "--exr", exr, "--stats", stats, "--backend", "opengl"]
print(" ".join(cmd))
result = subprocess.run(cmd)
check(result.returncode == 0, "demo render exits 0")

reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
dims = reader.GetOutput().GetDimensions()
check(dims[:2] == (512, 512), "PNG is 512x512 (got %s)" % (dims[:2],))
img = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).reshape(dims[1], dims[0], -1)[..., :3]
import json  # noqa: E402

with open(os.path.join(src, "Testing/Data/demo_tf.json")) as f:
    background = np.array(json.load(f).get("background", [0, 0, 0])) * 255
lit = (np.abs(img - background).max(axis=2) > 8).mean()
check(0.05 < lit < 0.95, "between 5%% and 95%% of the pixels are lit (%.1f%%)" % (100 * lit))
colours = len(np.unique(img.reshape(-1, 3) // 8, axis=0))
check(colours > 50, "the image has colour structure (%d distinct colours at 5 bits)" % colours)
hues = img.reshape(-1, 3).astype(int)
saturated = ((hues.max(axis=1) - hues.min(axis=1)) > 40).mean()
check(saturated > 0.01, "the transfer function's colours appear (%.1f%% saturated pixels)" % (100 * saturated))
# The border rows are background: the mesh is framed, not cut.
edge = np.concatenate([img[:4].reshape(-1, 3), img[-4:].reshape(-1, 3)])
check(np.abs(edge - background).max() <= 8, "top and bottom rows are background")

with open(exr, "rb") as f:
    head = f.read(4)
size = os.path.getsize(exr)
check(head == struct.pack("<I", 20000630), "EXR magic number")
# Compressed, so smaller than 512 x 512 x 16 bytes; the C++ test reads EXR files back.
check(size > 64 * 1024, "EXR holds the image data (%d bytes)" % size)
# The same scene from the CPU reference renderer: within 2/255 RMSE of the demo image.
ref = os.path.join(out, "demo_reference.png")
cmd_ref = cmd[: cmd.index("-o")] + ["-o", ref, "--backend", "reference", "--quiet"]
check(subprocess.run(cmd_ref).returncode == 0, "reference render of the demo scene exits 0")
rd = vtkPNGReader()
rd.SetFileName(ref)
rd.Update()
img_ref = vtk_to_numpy(rd.GetOutput().GetPointData().GetScalars()).reshape(dims[1], dims[0], -1)[..., :3]
rmse = float(np.sqrt(((img.astype(float) - img_ref) ** 2).mean()) / 255)
check(rmse <= 2 / 255, "demo image vs the reference renderer: RMSE %.5f (bound %.5f)" % (rmse, 2 / 255))
finish()
