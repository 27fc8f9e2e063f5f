# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Independent cross-check of the reference renderer on the demo mesh: with DOI = 1
and no boundary, VTK's ZSweep and Bunyk mappers render the same continuous image
(optical-model.md, "Comparing with VTK's own mappers"). Bound: RMSE 0.015 over RGB
(measured about 0.007 at 256x256; VTK's images are 8-bit and its integrators differ
in detail)."""

import os

import numpy as np

import hybridvolume
from hybridvolume import bench
from hvtest import check, finish

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
grid, _ = hybridvolume.read_mesh(os.environ["HYBRIDVOLUME_DEMO_MESH"])
scene = hybridvolume.load_scene(os.path.join(src, "Testing/Data/demo_tf.json"),
                                os.path.join(src, "Testing/Data/demo_camera.json"), doi="none", size=(160, 160))
scene.SetBoundaryMode(scene.BOUNDARY_NONE)
ref, _ = bench._reference_image(grid, "Temperature", scene, "reference")
ref_rgb = bench._composite(ref, scene.GetBackground())
BOUND = 0.015
for method in ("zsweep", "bunyk"):
    img, times, _ = bench._vtk_mapper_frames(grid, "Temperature", scene, method, 1)
    rmse = float(np.sqrt(((img - ref_rgb) ** 2).mean()))
    check(rmse <= BOUND, "reference renderer vs VTK %s: RMSE %.4f (bound %.3f)" % (method, rmse, BOUND))
# The comparison can fail: a wrong unit distance is seen.
scene.SetUnitDistance(scene.GetUnitDistance() * 2)
img, _, _ = bench._vtk_mapper_frames(grid, "Temperature", scene, "zsweep", 1)
rmse = float(np.sqrt(((img - ref_rgb) ** 2).mean()))
check(rmse > BOUND, "a scene with twice the unit distance differs: RMSE %.4f (> %.3f)" % (rmse, BOUND))
finish()
