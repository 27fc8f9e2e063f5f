# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""One camera model for both renderers (Filters/Core/hvCamera.h): a non-square image with
vtkCamera's horizontal view angle renders the same with the OpenGL mapper and the CPU
reference renderer (RMSE at most 1/255, as the other backend comparisons), and differs
from the vertical view angle's image (the flag is read). The reference renderer once
ignored it."""

import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import hybridvolume
from hybridvolume.glrender import GLRenderer
from hvtest import check, finish

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
grid, _ = hybridvolume.read_mesh(os.environ["HYBRIDVOLUME_DEMO_MESH"])


def images(horizontal):
    scene = hybridvolume.load_scene(os.path.join(src, "Testing/Data/demo_tf.json"),
                                    os.path.join(src, "Testing/Data/demo_camera.json"), size=(120, 64))
    scene.GetCamera().SetUseHorizontalViewAngle(horizontal)
    ref = hybridvolume.render_array(grid, "Temperature", scene, quality="still")
    gl = GLRenderer(grid, "Temperature", scene, "still")
    gl.render()
    image = gl.image()
    w, h = image.GetDimensions()[:2]
    rgba = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4)[::-1].astype(float)
    return ref, rgba


ref_h, gl_h = images(True)
ref_v, _ = images(False)
rmse = float(np.sqrt(((ref_h - gl_h) ** 2).mean()))
check(ref_h.shape == gl_h.shape and rmse <= 1 / 255,
      "horizontal view angle, 120x64: OpenGL vs reference RMSE %.2e (bound %.4f)" % (rmse, 1 / 255))
diff = float(np.sqrt(((ref_h - ref_v) ** 2).mean()))
check(diff > 0.01, "the horizontal angle changes the view (RMSE %.4f to the vertical angle's image)" % diff)
finish()
