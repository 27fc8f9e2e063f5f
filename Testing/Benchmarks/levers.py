#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The OpenGL mapper's levers on one mesh, in one process: frame time and RMSE (0-255)
against the converged reference (the CPU reference backend at its `reference` quality,
cached next to the mesh) for each variant, and projected tetra's for the ratio. Run with
Debian's /usr/bin/python3, PYTHONPATH=$(cat build/python_dir.txt) and a DISPLAY:

  levers.py MESH ARRAY TF CAMERA "pt;still;still,TextureBudget=0;presentation,InterpolationScheme=2"

A variant is a preset (interactive, still, presentation, reference) and optional
`Name=value` settings, each a mapper setter (mapper.SetName(value)); `pt` is
vtkProjectedTetrahedraMapper. The scenes of bench_foreign.py (OUT/scenes/) fit.
"""
import os
import statistics
import sys

import numpy as np

import hybridvolume
from hybridvolume import bench
from hybridvolume.glrender import GLRenderer
from vtkmodules.util.numpy_support import vtk_to_numpy


def main():
    if len(sys.argv) < 6:
        print(__doc__)
        return 2
    mesh, array, tf, camera, variants = sys.argv[1:6]
    size = int(os.environ.get("HV_LEVERS_SIZE", "256"))
    grid, _ = hybridvolume.read_mesh(mesh)
    scene = hybridvolume.load_scene(tf, camera, size=(size, size))
    scene.SetBoundaryMode(scene.BOUNDARY_NONE)  # VTK's mappers draw no boundary
    background = scene.GetBackground()
    cached = "%s.%s.%d.reference.npy" % (os.path.splitext(mesh)[0], os.path.basename(tf), size)
    if os.path.exists(cached):
        reference = np.load(cached)
    else:
        image, _ = bench._reference_image(grid, array, scene, "reference")
        reference = bench._composite(image, background)
        np.save(cached, reference)

    def rmse(image):
        return 255.0 * float(np.sqrt(((image - reference) ** 2).mean()))

    print("%s: %d cells, %dx%d" % (mesh, grid.GetNumberOfCells(), size, size), flush=True)
    for variant in variants.split(";"):
        if variant == "pt":
            image, times, _ = bench._vtk_mapper_frames(grid, array, scene, "projected-tetra", 2)
            print("  %-55s %.3f s  RMSE %.2f" % ("projected tetra", statistics.median(times), rmse(image)),
                  flush=True)
            continue
        parts = variant.split(",")
        gl = GLRenderer(grid, array, scene, parts[0])
        for setting in parts[1:]:
            name, value = setting.split("=")
            getattr(gl.mapper, "Set" + name)(float(value) if "." in value or "e" in value else int(value))
        first = gl.render()
        times = [gl.render() for _ in range(2)]
        rgba = vtk_to_numpy(gl.image().GetPointData().GetScalars()).reshape(size, size, 4).astype(float)
        st = gl.mapper.GetLastRenderStatistics()
        print("  %-55s %.3f s (first %.3f s)  RMSE %.2f  walked %d of %d bricks, %d linear cells, "
              "%d accurate structured (max error %.3g, scene %.3g)" % (
                  variant, statistics.median(times), first, rmse(bench._composite(rgba, background)),
                  st.GetLastNumberOfWalkedBricks(), st.GetLastNumberOfBricks(), st.GetNumberOfLinearCells(),
                  st.GetNumberOfAccurateStructuredBricks(), st.GetMaxStructuredError(),
                  st.GetStructuredSceneError()), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
