# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Bad input to the reference renderer: clear errors or counted warnings, never a
NaN pixel, a crash or a hang."""

import json
import math

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

import hybridvolume
import hvtest
from hvtest import check

CAM = {"position": [2.5, -2.0, 2.2], "focal_point": [0.5, 0.5, 0.5], "view_up": [0, 0, 1],
       "view_angle": 30.0, "size": [24, 24]}
TF = {"boundary": "silhouette", "focus_opacity": 0.5, "window": [0, 1]}
HEX = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


class Messages:
    def __init__(self, obj):
        self.errors, self.warnings = [], []
        obj.AddObserver("ErrorEvent", self.on_error)
        obj.AddObserver("WarningEvent", self.on_warning)

    def on_error(self, o, e, data=None):
        self.errors.append(data)

    def on_warning(self, o, e, data=None):
        self.warnings.append(data)

    on_error.CallDataType = "string0"
    on_warning.CallDataType = "string0"

    def warned(self, text):
        return any(text in (w or "") for w in self.warnings)


def run(grid, array="s", tf=TF):
    scene = hybridvolume.vtkHybridVolumeScene()
    assert scene.ParseTransferFunction(json.dumps(tf))
    assert scene.ParseCamera(json.dumps(CAM))
    r = hybridvolume.vtkHybridVolumeReferenceRenderer()
    msgs = Messages(r)
    r.SetScene(scene)
    r.SetScalarArrayName(array)
    r.SetInputData(grid)
    r.Update()
    scalars = r.GetOutput().GetPointData().GetScalars()
    img = vtk_to_numpy(scalars).reshape(24, 24, 4) if scalars else None
    return img, r, msgs


# Empty grid: a transparent image, no error.
empty = vtkUnstructuredGrid()
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints  # noqa: E402

empty.SetPoints(vtkPoints())
a = vtkDoubleArray()
a.SetName("s")
empty.GetPointData().AddArray(a)
img, r, m = run(empty)
check(img is not None and np.all(img == 0) and not m.errors, "empty grid renders a transparent image")

# Missing array: a clear error naming the arrays there are.
g = hvtest.grid_from(HEX, [(12, list(range(8)))], point_arrays={"s": [0.5] * 8})
img, r, m = run(g, array="Temperatur")
check(any("'Temperatur' not found" in (e or "") and "'s'" in (e or "") for e in m.errors),
      "missing array: error names it and lists the arrays")

# NaN and Inf scalars: transparent where undefined, counted, no NaN pixel.
vals = [0.5] * 8
vals[3] = float("nan")
vals[5] = float("inf")
g = hvtest.grid_from(HEX, [(12, list(range(8)))], point_arrays={"s": vals})
img, r, m = run(g)
check(np.isfinite(img).all() and r.GetNumberOfNaNScalars() == 2 and m.warned("2 NaN or Inf"),
      "NaN/Inf scalars: finite image, counted warning (%d)" % r.GetNumberOfNaNScalars())

# Zero-volume hexahedron (all points in one plane) beside a good one.
flat = [(x, y, 0.0) for x, y, _ in HEX]
pts = HEX + [(p[0] + 1, p[1], p[2]) for p in flat]
g = hvtest.grid_from(pts, [(12, list(range(8))), (12, list(range(8, 16)))], point_arrays={"s": [0.5] * 16})
img, r, m = run(g)
check(np.isfinite(img).all() and m.warned("degenerate"), "zero-volume cell: finite image and a warning")

# Repeated point ids: a hexahedron with a collapsed edge.
ids = [0, 1, 2, 3, 4, 5, 6, 6]
g = hvtest.grid_from(HEX, [(12, ids)], point_arrays={"s": [0.5] * 8})
img, r, m = run(g)
check(np.isfinite(img).all() and img[..., 3].max() > 0.1, "collapsed edge: finite, rendered")

# Inverted cell (mirrored point order): reoriented with a warning, same image as the good one.
good = hvtest.grid_from(HEX, [(12, list(range(8)))], point_arrays={"s": [0.5] * 8})
inverted = hvtest.grid_from(HEX, [(12, [4, 5, 6, 7, 0, 1, 2, 3])], point_arrays={"s": [0.5] * 8})
img_good, _, _ = run(good)
img_inv, r, m = run(inverted)
check(m.warned("inverted") and np.abs(img_good - img_inv).max() < 1e-6,
      "inverted cell: warning, image as the valid cell (%.1e)" % np.abs(img_good - img_inv).max())

# Non-closed polyhedron (a face missing): ignored with a warning.
faces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6]]
g = hvtest.grid_from(HEX, [(42, faces)], point_arrays={"s": [0.5] * 8})
img, r, m = run(g)
check(np.isfinite(img).all() and m.warned("not closed"), "non-closed polyhedron: ignored with a warning")

# Unsupported cells (a triangle and a quadratic tetra) mixed in: ignored with a count.
from vtkmodules.vtkCommonCore import vtkIdList  # noqa: E402

g = hvtest.grid_from(HEX + [(0.5, 0.5, 0.5), (0.2, 0.2, 0.2)], [(12, list(range(8))), (5, [0, 1, 2]),
                     (24, [0, 1, 3, 4, 8, 9, 2, 5, 6, 7])], point_arrays={"s": [0.5] * 10})
img, r, m = run(g)
check(np.isfinite(img).all() and m.warned("2 cells are not linear 3D cells"), "2D and quadratic cells: ignored, counted")

# Progress events reach observers and end at 1.
g = hvtest.grid_from(HEX, [(12, list(range(8)))], point_arrays={"s": [0.5] * 8})
scene = hybridvolume.vtkHybridVolumeScene()
scene.ParseCamera(json.dumps(CAM))
r = hybridvolume.vtkHybridVolumeReferenceRenderer()
r.SetScene(scene)
r.SetScalarArrayName("s")
r.SetInputData(g)
seen = []
r.AddObserver("ProgressEvent", lambda o, e: seen.append(o.GetProgress()))
r.Update()
check(len(seen) >= 3 and abs(max(seen) - 1.0) < 1e-9, "progress events (%d, last %.2f)" % (len(seen), seen[-1] if seen else -1))

hvtest.finish()
