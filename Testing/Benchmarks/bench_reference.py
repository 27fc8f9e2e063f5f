# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmark of the CPU reference renderer (prints a table; not a test).

Rays per second and samples per second for each interpolation scheme and quality,
and, as a baseline run in the same process, VTK's vtkUnstructuredGridVolumeZSweepMapper
(the VTK CPU mapper that takes any linear cell) on the same mesh and view.

    PYTHONPATH=$(cat build/python_dir.txt) VTK_SMP_BACKEND_IN_USE=STDThread \\
      xvfb-run -a /usr/bin/python3 Testing/Benchmarks/bench_reference.py build/data/demo.vtu
"""

import json
import os
import sys
import time

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty, vtkColorTransferFunction
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridVolumeZSweepMapper
from vtkmodules.vtkCommonCore import vtkSMPTools
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import hybridvolume

mesh = sys.argv[1] if len(sys.argv) > 1 else "build/data/demo.vtu"
size = int(sys.argv[2]) if len(sys.argv) > 2 else 256
src = os.path.dirname(os.path.abspath(__file__)) + "/../Data"
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(mesh)
reader.Update()
grid = reader.GetOutput()
print("mesh %s: %d cells, %d points; %dx%d; SMP backend %s, %d threads" % (
    mesh, grid.GetNumberOfCells(), grid.GetNumberOfPoints(), size, size,
    vtkSMPTools.GetBackend(), vtkSMPTools.GetEstimatedNumberOfThreads()))

scene = hybridvolume.vtkHybridVolumeScene()
scene.LoadTransferFunction(os.path.join(src, "demo_tf.json"))
cam = json.load(open(os.path.join(src, "demo_camera.json")))
cam["size"] = [size, size]
scene.ParseCamera(json.dumps(cam))
scene.SetDOIJSON("")  # DOI = 1, so the VTK mapper renders the same optical model

# Baseline: ZSweep, the same transfer function as a vtkVolumeProperty (extinction opacity).
import math  # noqa: E402

rng = grid.GetPointData().GetArray("Temperature").GetRange()
lo, hi = scene.GetWindow()
prop = vtkVolumeProperty()
ctf = vtkColorTransferFunction()
otf = vtkPiecewiseFunction()
cmap = scene.GetColorMap()
for i in range(cmap.GetSize()):
    n = [0.0] * 6
    cmap.GetNodeValue(i, n)
    ctf.AddRGBPoint(lo + n[0] * (hi - lo), n[1], n[2], n[3])
a = -math.log(1 - scene.GetFocusOpacity())
otf.AddPoint(rng[0], a)
otf.AddPoint(rng[1], a)
prop.SetColor(ctf)
prop.SetScalarOpacity(otf)
prop.SetScalarOpacityUnitDistance(scene.GetEffectiveUnitDistance(grid.GetBounds()))
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(size, size)
ren = vtkRenderer()
window.AddRenderer(ren)
camera = ren.GetActiveCamera()
camera.SetPosition(cam["position"])
camera.SetFocalPoint(cam["focal_point"])
camera.SetViewUp(cam["view_up"])
camera.SetViewAngle(cam["view_angle"])
mapper = vtkUnstructuredGridVolumeZSweepMapper()
mapper.SetInputData(grid)
mapper.SetScalarModeToUsePointFieldData()
mapper.SelectScalarArray("Temperature")
vol = vtkVolume()
vol.SetMapper(mapper)
vol.SetProperty(prop)
ren.AddVolume(vol)
window.Render()  # first frame builds its structures
t = time.perf_counter()
window.Render()
zsweep = time.perf_counter() - t

rows = []
for scheme_name, scheme in (("mvc", 0), ("isoparametric", 1), ("linear", 2)):
    for quality, (ll, lc, converge) in (("still", (0.25, 1 / 16, False)), ("reference", (0.25, 1 / 16, True))):
        r = hybridvolume.vtkHybridVolumeReferenceRenderer()
        r.SetScene(scene)
        r.SetScalarArrayName("Temperature")
        r.SetInterpolationScheme(scheme)
        r.SetMeanValueSpacing(ll)
        r.SetLinearSpacing(lc)
        r.SetConverge(converge)
        r.SetInputData(grid)
        t = time.perf_counter()
        r.Update()
        total = time.perf_counter() - t
        render = r.GetLastRenderSeconds()
        rows.append((scheme_name, quality, total, render, r.GetNumberOfRays() / render,
                     r.GetNumberOfSamples() / render, r.GetNumberOfInterpolatedSamples() / render,
                     r.GetLastRefinements(), total / zsweep))

print()
print("| scheme | quality | total s | render s | rays/s | samples/s | scheme samples/s | refinements | time / ZSweep |")
print("|---|---|---|---|---|---|---|---|---|")
for row in rows:
    print("| %s | %s | %.2f | %.2f | %.3g | %.3g | %.3g | %d | %.2f |" % row)
print("\nbaseline vtkUnstructuredGridVolumeZSweepMapper: %.2f s per frame (same view, DOI = 1)" % zsweep)
