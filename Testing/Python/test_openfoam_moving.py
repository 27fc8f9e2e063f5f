# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A moving-mesh OpenFOAM case (Testing/Data/openfoam/sphere_moving: pimpleFoam with the
sphere oscillating and displacementLaplacian moving every point; make_case.sh) through
`render --time all`: the points move at every step (read here with vtkOpenFOAMReader),
so each later step is a "points" change that partitions again (one more mesh
preparation per step, in the stats), and each image equals a fresh render of that step
(max difference 0, OpenGL backend); the two backends agree on every step within the
bounds of test_polyhedra_walk.py (RMSE 1/255, no pixel off by more than 0.05)."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader
from vtkmodules.vtkIOImage import vtkPNGReader

from hvtest import check, finish

here = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(here, "..", "Data", "openfoam", "sphere_moving")
tmp = tempfile.mkdtemp(prefix="hv_openfoam_moving_")
SIZE = ["--size", "64", "64"]


def run(*args):
    p = subprocess.run([sys.executable, "-m", "hybridvolume"] + [str(a) for a in args], capture_output=True,
                       text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float) / 255.0


reader = vtkOpenFOAMReader()
reader.SetFileName(os.path.join(CASE, "system", "controlDict"))
reader.DecomposePolyhedraOff()
reader.UpdateInformation()
times = [reader.GetTimeValues().GetValue(i) for i in range(reader.GetTimeValues().GetNumberOfValues())]
points = []
for t in times:
    reader.UpdateTimeStep(t)
    points.append(vtk_to_numpy(reader.GetOutput().GetBlock(0).GetPoints().GetData()).astype(float).copy())
moved = [float(np.abs(points[k + 1] - points[k]).max()) for k in range(len(times) - 1)]
check(len(times) >= 3 and min(moved) > 0.02, "the committed case: times %s, the points move at every step (max %s)"
      % (times, [round(m, 3) for m in moved]))


def series(prefix, *options):
    png = os.path.join(tmp, prefix + ".png")
    code, _, err = run("render", CASE, "--array", "T", "--time", "all", *SIZE, "-o", png, "--stats", png + ".json",
                       "--quiet", *options)
    if code != 0:
        return None, None, err
    stats = json.load(open(png + ".json"))
    return [load(s["output"]) for s in stats["steps"]], stats, err


images, stats, err = series("gl", "--backend", "opengl", "--bricks", "400")
if images is None:
    check(False, "render --time all of the moving case (%s)" % err.strip())
else:
    steps = stats["steps"]
    check([s["time"] for s in steps] == times and [s["change"] for s in steps[1:]] == ["points"] * (len(times) - 1)
          and [s["mesh_builds"] for s in steps] == list(range(1, len(times) + 1))
          and all(s["prep_ms"]["partition"] > 0 for s in steps),
          "moved points: each step partitions again, and the stats say so (%s)"
          % [(s["time"], s["change"], s["mesh_builds"], round(s["prep_ms"]["partition"], 1)) for s in steps])
    for k, t in enumerate(times):
        fresh = os.path.join(tmp, "fresh_%d.png" % k)
        code, _, err = run("render", CASE, "--array", "T", "--time", "%r" % t, *SIZE, "--backend", "opengl",
                           "--bricks", "400", "-o", fresh, "--quiet")
        if code != 0:
            check(False, "fresh render at %g (%s)" % (t, err.strip()))
            continue
        img = load(fresh)
        diff = float(np.abs(images[k] - img).max()) * 255
        check(diff == 0 and int((img.max(axis=1) > 0.05).sum()) > 500,
              "time %g: the moved-points step is the fresh render's image (max difference %g/255, bound 0)" % (t, diff))
    change = [float(np.abs(images[k + 1] - images[k]).max()) * 255 for k in range(len(times) - 1)]
    check(min(change) > 5, "the steps' images differ (max differences %s/255)" % [round(c) for c in change])

ref, _, err_r = series("ref", "--backend", "reference", "--quality", "presentation")
gl, _, err_g = series("glp", "--backend", "opengl", "--quality", "presentation")
if ref is None or gl is None:
    check(False, "presentation series in both backends (%s %s)" % (err_r.strip(), err_g.strip()))
else:
    for k, t in enumerate(times):
        d = gl[k] - ref[k]
        rmse, worst = float(np.sqrt((d ** 2).mean())), float(np.abs(d).max())
        lit = int((ref[k].max(axis=1) > 0.05).sum())
        check(rmse <= 1 / 255 and worst <= 0.05 and lit > 500, "presentation, time %g: OpenGL as the reference "
              "(RMSE %.5f, bound %.5f; max %.3f, bound 0.05; %d lit pixels)" % (t, rmse, 1 / 255, worst, lit))
finish()
