# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run by test_paraview_headless.py in bin/hv-pvbatch or bin/hv-pvpython: the demo scene
on a "Hybrid Volume" display, one screenshot (argv[1]); prints the class of the view's
render window and of the process window behind it (pvbatch)."""
import json
import os
import sys

from paraview import simple as pvs

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
tf = json.load(open(os.path.join(src, "Testing/Data/demo_tf.json")))
cam = json.load(open(os.path.join(src, "Testing/Data/demo_camera.json")))
if pvs.servermanager.ProxyManager().GetPrototypeProxy("representations", "HybridVolumeRepresentation") is None:
    sys.exit("FAIL: the plugin is not loaded at start (PV_PLUGIN_PATH of the launcher)")

reader = pvs.XMLUnstructuredGridReader(FileName=[os.environ["HYBRIDVOLUME_DEMO_MESH"]])
view = pvs.CreateView("RenderView")
view.ViewSize = [160, 120]
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = tf["background"]
display = pvs.Show(reader, view)
display.SetRepresentationType("Hybrid Volume")
pvs.ColorBy(display, ("POINTS", "Temperature"))
lut = pvs.GetColorTransferFunction("Temperature")
lo, hi = tf["window"]
lut.ColorSpace = "RGB"
lut.AutomaticRescaleRangeMode = "Never"
lut.RGBPoints = [v for x, r, g, b in tf["colormap"] for v in (lo + x * (hi - lo), r, g, b)]
display.DOIArray = tf["doi"]
display.OpacityUnitDistance = tf["unit_distance"]
view.CameraPosition = cam["position"]
view.CameraFocalPoint = cam["focal_point"]
view.CameraViewUp = cam["view_up"]
view.CameraViewAngle = cam["view_angle"]
pvs.SaveScreenshot(sys.argv[1], view, ImageResolution=[160, 120])
window = view.GetRenderWindow()
print("window:", window.GetClassName())
try:
    from paraview.modules.vtkRemotingViews import vtkPVProcessWindow
    process = vtkPVProcessWindow.GetRenderWindow() if window.IsA("vtkGenericOpenGLRenderWindow") else None
except ImportError:
    process = None
print("process window:", process.GetClassName() if process else "none")
pvs.Delete(display)
del view
